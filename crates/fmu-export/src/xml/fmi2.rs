//! The FMI 2.0 modelDescription.xml of a model, from the same variable
//! table as the FMI 3 one: Float64 is Real, Int32, UInt64 and Int64 are
//! Integer (32 bits in FMI 2: larger values are refused at the setter),
//! an Enumeration is an FMI 2 Enumeration SimpleType, and the model
//! structure names variables by their 1-based index, which is the value
//! reference + 1 because the table is in value-reference order.

use super::{number, type_of};
use crate::variables::{Causality, Kind, Start};
use crate::{Model, LOG_CATEGORIES};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

// The 1-based indices of ModelStructure, space-separated.
fn indices(vrs: &[u32]) -> String {
    vrs.iter()
        .map(|vr| (vr + 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn unknown(vr: u32, depends_on: &[u32]) -> String {
    format!(
        "      <Unknown index=\"{}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>\n",
        vr + 1,
        indices(depends_on),
        vec!["dependent"; depends_on.len()].join(" ")
    )
}

/// The FMI 2.0 model description of `M`, as the XML text of its
/// modelDescription.xml (the FMU `build_fmu.sh` writes to `fmi2/`).
pub fn model_description<M: Model>() -> String {
    let info = M::INFO;
    let vars = M::VARIABLES;
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x += &format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" \
         generationTool=\"driveby fmu-export {}\" variableNamingConvention=\"flat\" \
         numberOfEventIndicators=\"0\">\n",
        esc(info.name),
        esc(info.token),
        esc(info.description),
        env!("CARGO_PKG_VERSION")
    );
    x += &format!(
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
         providesDirectionalDerivative=\"{}\"/>\n",
        esc(info.identifier),
        !M::AFFINE_INPUTS.is_empty()
    );
    let used: Vec<_> = info
        .units
        .iter()
        .filter(|u| vars.iter().any(|v| v.unit == Some(u.name)))
        .collect();
    x += "  <UnitDefinitions>\n";
    for u in &used {
        let [kg, m, s, rad] = u.base;
        let mut base = String::new();
        for (name, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if e != 0 {
                base += &format!(" {name}=\"{e}\"");
            }
        }
        x += &format!(
            "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n    </Unit>\n",
            esc(u.name)
        );
    }
    x += "  </UnitDefinitions>\n  <TypeDefinitions>\n";
    for u in &used {
        x += &format!(
            "    <SimpleType name=\"{0}\">\n      <Real quantity=\"{0}\" unit=\"{1}\"/>\n    </SimpleType>\n",
            esc(u.quantity),
            esc(u.name)
        );
    }
    let mut enumerations: Vec<&str> = Vec::new();
    for v in vars {
        let Kind::Enumeration(ty) = v.kind else {
            continue;
        };
        if enumerations.contains(&ty.name) {
            continue;
        }
        enumerations.push(ty.name);
        x += &format!(
            "    <SimpleType name=\"{}\">\n      <Enumeration>\n",
            esc(ty.name)
        );
        for (name, value, description) in ty.items {
            x += &format!(
                "        <Item name=\"{}\" value=\"{value}\" description=\"{}\"/>\n",
                esc(name),
                esc(description)
            );
        }
        x += "      </Enumeration>\n    </SimpleType>\n";
    }
    x += "  </TypeDefinitions>\n  <LogCategories>\n";
    for (name, description) in LOG_CATEGORIES {
        x += &format!(
            "    <Category name=\"{}\" description=\"{}\"/>\n",
            esc(name),
            esc(description)
        );
    }
    x += &format!(
        "  </LogCategories>\n  <DefaultExperiment startTime=\"0.0\" stepSize=\"{}\"/>\n  <ModelVariables>\n",
        number(info.default_step)
    );
    for (vr, v) in vars.iter().enumerate() {
        let causality = v.causality.as_str();
        let variability = v.variability.as_str();
        // Parameters are exact; outputs calculated (the default for both,
        // written out for readers that do not apply defaults).
        let initial = match v.causality {
            Causality::Parameter => " initial=\"exact\"",
            Causality::Output => " initial=\"calculated\"",
            _ => "",
        };
        let start = match v.start {
            Start::None => String::new(),
            Start::F64(s) => format!(" start=\"{}\"", number(s)),
            Start::I32(s) => format!(" start=\"{s}\""),
            Start::I64(s) => format!(" start=\"{s}\""),
            Start::U64(s) => format!(" start=\"{s}\""),
            Start::Str(s) => format!(" start=\"{}\"", esc(s)),
        };
        let element = match v.kind {
            Kind::Float64 => {
                let unit = match v.unit.and_then(|u| type_of::<M>(u).map(|t| (u, t))) {
                    Some((u, t)) => format!(" declaredType=\"{}\" unit=\"{}\"", esc(t), esc(u)),
                    None => String::new(),
                };
                format!("<Real{unit}{start}/>")
            }
            Kind::Int32 | Kind::Int64 => format!("<Integer{start}/>"),
            Kind::UInt64 => format!("<Integer min=\"0\"{start}/>"),
            Kind::Enumeration(ty) => {
                format!("<Enumeration declaredType=\"{}\"{start}/>", esc(ty.name))
            }
            Kind::String => format!("<String{start}/>"),
        };
        x += &format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" description=\"{}\" \
             causality=\"{causality}\" variability=\"{variability}\"{initial}>\n      {element}\n    </ScalarVariable>\n",
            esc(v.name),
            esc(v.description)
        );
    }
    x += "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
    let outputs: Vec<(u32, &crate::Variable)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| (vr as u32, v))
        .collect();
    for (vr, v) in &outputs {
        let mut deps = v.depends_on.to_vec();
        deps.sort_unstable();
        x += &unknown(*vr, &deps);
    }
    x += "    </Outputs>\n    <InitialUnknowns>\n";
    // At initialisation an output depends on the same inputs and on every
    // parameter (all of them initial = exact, so knowns there).
    for (vr, v) in &outputs {
        let mut known: Vec<u32> = v.depends_on.to_vec();
        known.extend(
            vars.iter()
                .enumerate()
                .filter(|(_, p)| p.causality == Causality::Parameter)
                .map(|(i, _)| i as u32),
        );
        known.sort_unstable();
        x += &unknown(*vr, &known);
    }
    x += "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
    x
}
