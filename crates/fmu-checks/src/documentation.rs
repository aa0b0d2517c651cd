//! `documentation/index.html` inside each FMU, generated so that it
//! cannot drift: the interface table from the variable table (the same
//! rows as docs/fmus.md's), the communication-point semantics, the FMI 2
//! variant's differences and the model's assumptions from the reference's
//! own sections, and a minimal fmpy
//! example from the table's inputs and outputs. Committed as
//! `modelDescription/<modelIdentifier>/documentation/index.html`; build_fmu.sh packs it.

use fmu_export::variables::Causality;
use fmu_export::Model;

/// The page of `M`, with the docs/fmus.md bullets of "## Model and assumptions"
/// whose bold lead is one of `assumptions` (`"Vehicle"`, `"Track"`, …).
pub fn page<M: Model>(readme: &str, assumptions: &[&str]) -> Result<String, String> {
    let info = M::INFO;
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:60em;margin:auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;\
         vertical-align:top}}code,pre{{background:#f3f3f3}}</style></head>\n<body>\n\
         <h1>{name}</h1>\n<p>{description}. FMI 3.0 Co-Simulation, and an FMI 2.0 variant \
         with the same interface (below); modelIdentifier <code>{id}</code>; default step \
         {step} s. This page is all the FMU needs beside it: generated from the FMU's own \
         variable table and the model text of its reference.</p>\n",
        name = escape(info.name),
        description = escape(info.description),
        id = escape(info.identifier),
        step = info.default_step,
    );
    html += "<h2>Interface</h2>\n";
    html += &markdown(&fmu_export::xml::interface_table::<M>());
    html += "<h2>Parameters and the values they take</h2>\n<p>What the FMU's own check accepts \
             (asked of the check itself, each parameter alone from the start values); a value \
             outside is refused with fmi3Error when it is set, and the parameter keeps its \
             value.</p>\n<table><tr><th>name</th><th>unit</th><th>start</th>\
             <th>accepted</th><th>description</th></tr>\n";
    for (name, rule) in accepted::<M>() {
        let v = M::VARIABLES
            .iter()
            .find(|v| v.name == name)
            .expect("a variable of the table");
        let start = match v.start {
            fmu_export::variables::Start::F64(x) => format!("{x:?}"),
            _ => String::new(),
        };
        html += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(name),
            escape(v.unit.unwrap_or("")),
            escape(&start),
            escape(&rule),
            escape(v.description)
        );
    }
    html += "</table>\n";
    html +=
        "<h2>Units</h2>\n<table><tr><th>unit</th><th>quantity</th><th>kg, m, s, rad</th></tr>\n";
    for u in info.units {
        html += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td></tr>\n",
            escape(u.name),
            escape(u.quantity),
            u.base
        );
    }
    html += "</table>\n<h2>Model and assumptions</h2>\n<ul>\n";
    let model_section = section(readme, "## Model and assumptions")?;
    for lead in assumptions {
        let bullet = bullets(&model_section)
            .into_iter()
            .find(|b| b.starts_with(&format!("- **{lead}")))
            .ok_or_else(|| {
                format!("docs/fmus.md's Model and assumptions has no bullet **{lead}**")
            })?;
        html += &format!("<li>{}</li>\n", inline(bullet.trim_start_matches("- ")));
    }
    html += "</ul>\n<h2>Communication-point semantics</h2>\n";
    html += &markdown(&section_body(readme, "## Communication-point semantics")?);
    // The reference's FMI 2 bullets (types, structure, calls): one page for both FMUs.
    html += "<h2>The FMI 2.0 variant</h2>\n<ul>\n";
    for bullet in bullets(&section(readme, "### FMI 2.0 variants")?) {
        html += &format!("<li>{}</li>\n", inline(bullet.trim_start_matches("- ")));
    }
    html += "</ul>\n<h2>A minimal example (fmpy)</h2>\n<pre><code>";
    html += &escape(&example::<M>());
    html += "</code></pre>\n<h2>Reference</h2>\n<p>";
    html += &escape(PAPER);
    html += "</p>\n</body></html>\n";
    if let Some(path) = repository_path(&html) {
        return Err(format!(
            "{}'s page names {path}, which a holder of the .fmu cannot open: say it in words in docs/fmus.md",
            info.name
        ));
    }
    Ok(html)
}

/// The method's source, cited on every page.
pub const PAPER: &str = "The vehicle model (Table 1), the Newmark-β scheme and the direct \
    inverse (equations 1-23) are those of the paper \"Drive-by damage monitoring of transport \
    infrastructure using direct calculation of the profile\", which computes the road or loaded \
    track profile from a vehicle's bounce acceleration and pitch rate with Newmark-β run \
    backwards and finds a local loss of track stiffness in it.";

/// The first path into the repository that `html` names (a source file, a
/// page of the manual, a test), if any: the page travels inside the FMU,
/// without the repository.
pub fn repository_path(html: &str) -> Option<String> {
    const TOPS: [&str; 9] = [
        "src/",
        "docs/",
        "tests/",
        "crates/",
        "fmus/",
        "scripts/",
        "driveby/",
        "app/",
        "examples/",
    ];
    let words = html.split(|c: char| c.is_whitespace() || "<>()\"',;`".contains(c));
    words
        .filter(|w| !w.is_empty())
        .find(|w| {
            TOPS.iter().any(|t| w.starts_with(t))
                || [".rs", ".md", ".py", ".sh"].iter().any(|e| w.ends_with(e))
        })
        .map(str::to_string)
}

/// A run of the FMU with fmpy at its start values: one second, the outputs.
pub fn example<M: Model>() -> String {
    let info = M::INFO;
    let outputs: Vec<String> = M::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| format!("'{}'", v.name))
        .collect();
    let inputs: Vec<&str> = M::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name)
        .collect();
    format!(
        "from fmpy import simulate_fmu\n\n\
         # Every parameter and input at its start value; inputs ({inputs}) may come\n\
         # from another FMU or from `input=` (a structured array with a 'time' column).\n\
         result = simulate_fmu('{id}.fmu', stop_time=1.0, output_interval={step},\n\
         \x20                     output=[{outputs}])\n\
         print(result[-1])\n",
        id = info.identifier,
        step = info.default_step,
        inputs = if inputs.is_empty() {
            "none".to_string()
        } else {
            inputs.join(", ")
        },
        outputs = outputs.join(", "),
    )
}

/// The lines of the reference's section `heading` (to the next heading of its level).
fn section(readme: &str, heading: &str) -> Result<String, String> {
    let start = readme
        .find(heading)
        .ok_or_else(|| format!("docs/fmus.md has no section {heading}"))?;
    let rest = &readme[start + heading.len()..];
    let rest = &rest[rest.find('\n').map_or(rest.len(), |i| i + 1)..];
    let level = heading.split(' ').next().unwrap_or("##");
    let end = rest
        .lines()
        .scan(0usize, |at, l| {
            let here = *at;
            *at += l.len() + 1;
            Some((here, l))
        })
        .find(|(_, l)| {
            let hashes = l.split(' ').next().unwrap_or("");
            !hashes.is_empty() && hashes.chars().all(|c| c == '#') && hashes.len() <= level.len()
        })
        .map_or(rest.len(), |(i, _)| i);
    Ok(rest[..end].to_string())
}

/// The section's text before its first subsection.
fn section_body(readme: &str, heading: &str) -> Result<String, String> {
    let s = section(readme, heading)?;
    let end = s.find("\n### ").map_or(s.len(), |i| i + 1);
    Ok(s[..end].to_string())
}

/// The bullets of a Markdown list, each with its continuation lines joined.
fn bullets(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for line in text.lines() {
        if line.starts_with("- ") {
            out.push(line.to_string());
        } else if line.starts_with("  ") && !out.is_empty() {
            let last = out.last_mut().expect("checked");
            last.push(' ');
            last.push_str(line.trim());
        }
    }
    out
}

/// The Markdown the reference uses here, as HTML: paragraphs, tables, lists.
fn markdown(text: &str) -> String {
    let mut html = String::new();
    for block in text.split("\n\n").map(str::trim).filter(|b| !b.is_empty()) {
        if block.starts_with('|') {
            html += "<table>\n";
            for (i, row) in block.lines().enumerate() {
                if i == 1 {
                    continue; // the |---| line
                }
                let tag = if i == 0 { "th" } else { "td" };
                let cells: Vec<&str> = row.trim().trim_matches('|').split(" | ").collect();
                html += "<tr>";
                for c in cells {
                    html += &format!("<{tag}>{}</{tag}>", inline(c.trim()));
                }
                html += "</tr>\n";
            }
            html += "</table>\n";
        } else if block.starts_with("- ") {
            html += "<ul>\n";
            for b in bullets(block) {
                html += &format!("<li>{}</li>\n", inline(b.trim_start_matches("- ")));
            }
            html += "</ul>\n";
        } else {
            html += &format!("<p>{}</p>\n", inline(&block.replace('\n', " ")));
        }
    }
    html
}

/// Inline Markdown: `code`, **bold**, [text](link) as text, escaped.
fn inline(text: &str) -> String {
    let mut out = String::new();
    let (mut code, mut bold) = (false, false);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '`' => {
                out += if code { "</code>" } else { "<code>" };
                code = !code;
            }
            '*' if !code && chars.peek() == Some(&'*') => {
                chars.next();
                out += if bold { "</strong>" } else { "<strong>" };
                bold = !bold;
            }
            '\\' if chars.peek() == Some(&'|') => {}
            _ => out += &escape(&c.to_string()),
        }
    }
    out
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// What `M`'s own parameter check accepts for each of its Float64
/// parameters, from the check itself: each parameter alone is set to
/// probe values (the others at their start values) and the first refusal
/// that names it gives the rule in the check's own words (`finite and >
/// 0`); a parameter refused only through another's rule is bounded by that
/// one; one no probe breaks accepts any finite value.
pub fn accepted<M: Model>() -> Vec<(&'static str, String)> {
    use fmu_export::variables::Kind;
    use fmu_export::Values;
    const PROBES: [f64; 8] = [-1.0, 0.0, 1.0, -1e12, 1e12, 1e-300, 1e300, -1e300];
    let start = Values::from_table(M::VARIABLES);
    M::VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter && v.kind == Kind::Float64)
        .map(|(vr, v)| {
            let refusals: Vec<String> = PROBES
                .iter()
                .filter_map(|&x| {
                    let mut values = start.clone();
                    values.set_f64(vr as u32, x);
                    M::validate(&values).err()
                })
                .collect();
            let names_it = |m: &&String| {
                [" =", " must"]
                    .iter()
                    .any(|s| m.contains(&format!("{}{s}", v.name)))
                    || m.starts_with(&format!("{} ", v.name))
            };
            let rule_of = |m: &str| {
                let rule = m.split_once("must be ").map_or(m, |(_, r)| r);
                rule.split(", got ")
                    .next()
                    .unwrap_or(rule)
                    .trim_end_matches('.')
                    .to_string()
            };
            let rule = match (refusals.iter().find(names_it), refusals.first()) {
                (Some(m), _) => rule_of(m),
                (None, Some(other)) => {
                    // "... NAME = value is invalid: must be RULE": NAME's rule.
                    let name = other
                        .split_once(" =")
                        .and_then(|(head, _)| head.split_whitespace().last())
                        .unwrap_or("another parameter");
                    format!("as {name}'s rule allows ({name}: {})", rule_of(other))
                }
                (None, None) => "any finite value".to_string(),
            };
            (v.name, rule)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::repository_path;

    #[test]
    fn a_path_into_the_repository_is_found() {
        for (text, found) in [
            (
                "<li>see <code>src/track/bridge.rs</code></li>",
                Some("src/track/bridge.rs"),
            ),
            (
                "the bridge table of docs/bridge.md.",
                Some("docs/bridge.md."),
            ),
            ("(tests/bridge.rs)", Some("tests/bridge.rs")),
            ("simulate_fmu('Bridge.fmu', stop_time=1.0)", None),
            ("m/s, N/m and kg.m2 are units", None),
        ] {
            assert_eq!(repository_path(text).as_deref(), found, "{text}");
        }
    }
}
