//! modelDescription.xml written from the variable table (quick-xml + serde),
//! so the table is the one source of truth for the interface.

pub mod fmi2;

use serde::Serialize;

use crate::variables::{Causality, Kind, Start};
use crate::{Model, LOG_CATEGORIES};

// Variables refer to their unit's Float64Type by declaredType rather than
// carrying `unit` themselves: both are standard, and importers whose
// parsers know only the first (the `fmi` crate 0.8) read the FMUs too.

fn type_of<M: Model>(unit: &str) -> Option<&'static str> {
    M::INFO
        .units
        .iter()
        .find(|u| u.name == unit)
        .map(|u| u.quantity)
}
#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Description {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@instantiationToken")]
    token: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@generationTool")]
    tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(rename = "TypeDefinitions")]
    types: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    experiment: Experiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    identifier: &'static str,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@hasEventMode")]
    event_mode: bool,
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional_derivatives: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "Float64Type")]
    types: Vec<Float64Type>,
    #[serde(rename = "EnumerationType")]
    enumerations: Vec<EnumerationTypeXml>,
}

#[derive(Serialize)]
struct EnumerationTypeXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct Item {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@value")]
    value: i64,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct Float64Type {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@quantity")]
    quantity: &'static str,
    #[serde(rename = "@unit")]
    unit: &'static str,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct Experiment {
    #[serde(rename = "@startTime")]
    start: f64,
    #[serde(rename = "@stepSize")]
    step: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
enum ScalarVariable {
    Float64(Attributes),
    Int32(Attributes),
    Int64(Attributes),
    UInt64(Attributes),
    Enumeration(Attributes),
    String(StringVariable),
}

#[derive(Serialize)]
struct Attributes {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct StringVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "Start")]
    start: StringStart,
}

#[derive(Serialize)]
struct StringStart {
    #[serde(rename = "@value")]
    value: &'static str,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "$value")]
    entries: Vec<Unknown>,
}

#[derive(Serialize)]
enum Unknown {
    Output(Dependencies),
    InitialUnknown(Dependencies),
}

#[derive(Serialize)]
struct Dependencies {
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@dependencies")]
    dependencies: String,
    #[serde(rename = "@dependenciesKind")]
    kinds: String,
}

/// Formats a start value so that it parses back to the same f64.
fn number(x: f64) -> String {
    format!("{x:?}")
}

/// The model description of `M`, as the XML text of modelDescription.xml.
pub fn model_description<M: Model>() -> String {
    let info = M::INFO;
    let mut variables = Vec::new();
    let mut entries = Vec::new();
    let mut initial = Vec::new();
    let mut used_units: Vec<&str> = Vec::new();
    let mut enumerations = Vec::new();
    for (vr, v) in M::VARIABLES.iter().enumerate() {
        let vr = vr as u32;
        let causality = v.causality.as_str();
        let variability = v.variability.as_str();
        let start = match v.start {
            Start::None => None,
            Start::F64(x) => Some(number(x)),
            Start::I32(x) => Some(x.to_string()),
            Start::I64(x) => Some(x.to_string()),
            Start::U64(x) => Some(x.to_string()),
            Start::Str(_) => None,
        };
        if let Some(u) = v.unit {
            if !used_units.contains(&u) {
                used_units.push(u);
            }
        }
        let attributes = Attributes {
            name: v.name,
            vr,
            description: v.description,
            causality,
            variability,
            declared_type: v.unit.and_then(type_of::<M>),
            start,
        };
        variables.push(match v.kind {
            Kind::Float64 => ScalarVariable::Float64(attributes),
            Kind::Int32 => ScalarVariable::Int32(Attributes {
                declared_type: None,
                ..attributes
            }),
            Kind::Int64 => ScalarVariable::Int64(Attributes {
                declared_type: None,
                ..attributes
            }),
            Kind::UInt64 => ScalarVariable::UInt64(Attributes {
                declared_type: None,
                ..attributes
            }),
            Kind::Enumeration(ty) => {
                if !enumerations
                    .iter()
                    .any(|e: &EnumerationTypeXml| e.name == ty.name)
                {
                    enumerations.push(EnumerationTypeXml {
                        name: ty.name,
                        items: ty
                            .items
                            .iter()
                            .map(|&(name, value, description)| Item {
                                name,
                                value,
                                description,
                            })
                            .collect(),
                    });
                }
                ScalarVariable::Enumeration(Attributes {
                    declared_type: Some(ty.name),
                    ..attributes
                })
            }
            Kind::String => ScalarVariable::String(StringVariable {
                name: v.name,
                vr,
                description: v.description,
                causality,
                variability,
                start: StringStart {
                    value: match v.start {
                        Start::Str(s) => s,
                        _ => "",
                    },
                },
            }),
        });
        if v.causality == Causality::Output {
            let deps = |list: &[u32]| {
                (
                    list.iter()
                        .map(u32::to_string)
                        .collect::<Vec<_>>()
                        .join(" "),
                    vec!["dependent"; list.len()].join(" "),
                )
            };
            let (dependencies, kinds) = deps(v.depends_on);
            entries.push(Unknown::Output(Dependencies {
                vr,
                dependencies,
                kinds,
            }));
            // At initialisation an output depends on the same inputs and on
            // every parameter.
            let mut known: Vec<u32> = v.depends_on.to_vec();
            known.extend(
                M::VARIABLES
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| p.causality == Causality::Parameter)
                    .map(|(i, _)| i as u32),
            );
            known.sort_unstable();
            let (dependencies, kinds) = deps(&known);
            initial.push(Unknown::InitialUnknown(Dependencies {
                vr,
                dependencies,
                kinds,
            }));
        }
    }
    entries.extend(initial);
    let used: Vec<_> = M::INFO
        .units
        .iter()
        .filter(|u| used_units.contains(&u.name))
        .map(|u| (u.name, u.base, u.quantity))
        .collect();
    let units = used
        .iter()
        .map(|(name, [kg, m, s, rad], _)| Unit {
            name,
            base: BaseUnit {
                kg: *kg,
                m: *m,
                s: *s,
                rad: *rad,
            },
        })
        .collect();
    let types = used
        .iter()
        .map(|(unit, _, name)| Float64Type {
            name,
            quantity: name,
            unit,
        })
        .collect();
    let description = Description {
        fmi_version: "3.0",
        model_name: info.name,
        token: info.token,
        description: info.description,
        tool: format!("driveby fmu-export {}", env!("CARGO_PKG_VERSION")),
        naming: "flat",
        co_simulation: CoSimulation {
            identifier: info.identifier,
            variable_step: true,
            get_set_state: true,
            serialize_state: true,
            once_per_process: false,
            event_mode: false,
            intermediate_update: false,
            directional_derivatives: !M::AFFINE_INPUTS.is_empty(),
        },
        units: UnitDefinitions { units },
        types: TypeDefinitions {
            types,
            enumerations,
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(name, description)| Category { name, description })
                .collect(),
        },
        experiment: Experiment {
            start: 0.0,
            step: info.default_step,
        },
        variables: ModelVariables { variables },
        structure: ModelStructure { entries },
    };
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut ser = quick_xml::se::Serializer::new(&mut out);
    ser.indent(' ', 2);
    description
        .serialize(ser)
        .expect("the description serialises: it is plain strings and numbers");
    out.push('\n');
    out
}

/// Checks the table itself: unique names, a unit for every Float64 but
/// `time`'s own, value references in order, start values where required.
pub fn check_table<M: Model>() -> Result<(), String> {
    let vars = M::VARIABLES;
    if vars.first().map(|v| v.name) != Some("time") {
        return Err("value reference 0 must be time".into());
    }
    for (i, v) in vars.iter().enumerate() {
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(format!("{} is declared twice", v.name));
        }
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        if needs_start == matches!(v.start, Start::None) {
            return Err(format!("{}: start value given or missing wrongly", v.name));
        }
        if let Some(u) = v.unit {
            if type_of::<M>(u).is_none() {
                return Err(format!("{}: unit {u} is not defined", v.name));
            }
        }
        for &d in v.depends_on {
            match vars.get(d as usize) {
                Some(w) if w.causality == Causality::Input => {}
                _ => return Err(format!("{}: dependency {d} is not an input", v.name)),
            }
        }
    }
    Ok(())
}

/// The interface table of `M` in Markdown, as docs/fmus.md shows it: one row
/// per variable but `time`, written from the same table as the XML.
pub fn interface_table<M: Model>() -> String {
    let mut out = String::from(
        "| vr | name | causality | type | unit | start | description |\n|---|---|---|---|---|---|---|\n",
    );
    for (vr, v) in M::VARIABLES.iter().enumerate().skip(1) {
        let causality = v.causality.as_str();
        let kind = match v.kind {
            Kind::Float64 => "Float64".to_string(),
            Kind::Int32 => "Int32".to_string(),
            Kind::Int64 => "Int64".to_string(),
            Kind::UInt64 => "UInt64".to_string(),
            Kind::String => "String".to_string(),
            Kind::Enumeration(ty) => format!("Enumeration: {}", ty.listing()),
        };
        let start = match (v.start, v.kind) {
            (Start::None, _) => "-".to_string(),
            (Start::F64(x), _) => number(x),
            (Start::I32(x), _) => x.to_string(),
            (Start::I64(x), Kind::Enumeration(ty)) => ty
                .items
                .iter()
                .find(|(_, value, _)| *value == x)
                .map(|(name, _, _)| format!("{x} ({name})"))
                .unwrap_or_else(|| x.to_string()),
            (Start::I64(x), _) => x.to_string(),
            (Start::U64(x), _) => x.to_string(),
            (Start::Str(""), _) => "(empty)".to_string(),
            (Start::Str(s), _) => s.to_string(),
        };
        out += &format!(
            "| {vr} | `{}` | {causality} | {kind} | {} | {start} | {} |\n",
            v.name,
            v.unit.unwrap_or("-"),
            v.description
        );
    }
    out
}

/// terminalsAndIcons.xml of `M` (None without terminals): every terminal,
/// its members by variable name with
/// variableKind `signal` and the `bus` rule (members match by name; a
/// peer may lack some, as a road has no force). No GraphicalRepresentation
/// (optional; the icon is terminalsAndIcons/icon.png and icon.svg):
/// fmu-manipulation-toolbox 2.0 reads the root's first child as Terminals.
pub fn terminals_and_icons<M: Model>() -> Option<String> {
    if M::TERMINALS.is_empty() {
        return None;
    }
    let esc = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
    };
    let mut x = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n",
    );
    for t in M::TERMINALS {
        x += &format!(
            "    <Terminal name=\"{}\" matchingRule=\"bus\" terminalKind=\"{}\" description=\"{}\">\n",
            esc(t.name),
            esc(t.kind),
            esc(t.description)
        );
        for m in t.members {
            let v = &M::VARIABLES[m.vr as usize];
            x += &format!(
                "      <TerminalMemberVariable variableName=\"{}\" memberName=\"{}\" variableKind=\"signal\"/>\n",
                esc(v.name),
                esc(m.member)
            );
        }
        x += "    </Terminal>\n";
    }
    x += "  </Terminals>\n</fmiTerminalsAndIcons>\n";
    Some(x)
}
