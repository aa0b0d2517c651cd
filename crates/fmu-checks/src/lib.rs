//! Repository checks of the FMUs, for their tests only (never in an FMU
//! binary): the committed `modelDescription/*.xml` and the interface tables of
//! docs/fmus.md are what the variable tables write.

#![forbid(unsafe_code)]

use fmu_export::Model;

pub mod documentation;

/// Compares `<folder>/<name>` at the workspace top with `text`, written
/// from `source`; with `UPDATE_MODEL_DESCRIPTION=1` in the environment it
/// writes the file instead.
fn check_file(folder: &str, name: &str, text: &str, source: &str) -> Result<(), String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(folder);
    let path = dir.join(name);
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        return std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed =
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != text {
        return Err(format!(
            "{} differs from {source}; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it",
            path.display()
        ));
    }
    Ok(())
}

/// Compares `terminalsAndIcons/<modelIdentifier>.xml` with what the
/// terminal table writes (its members are value references of `M`'s
/// variables, so each names one); `UPDATE_MODEL_DESCRIPTION=1` rewrites it.
pub fn check_terminals<M: Model>() -> Result<(), String> {
    let Some(xml) = fmu_export::xml::terminals_and_icons::<M>() else {
        return Err(format!("{} declares no terminals", M::INFO.name));
    };
    let name = format!("{}.xml", M::INFO.identifier);
    check_file("terminalsAndIcons", &name, &xml, "the terminal table")
}

/// Compares `documentation/<modelIdentifier>.html` with what
/// [`documentation::page`] writes from the table and the FMU reference
/// (`docs/fmus.md`, its `assumptions` bullets); `UPDATE_MODEL_DESCRIPTION=1`
/// rewrites it.
pub fn check_documentation<M: Model>(assumptions: &[&str]) -> Result<(), String> {
    let top = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let reference = std::fs::read_to_string(top.join(REFERENCE)).map_err(|e| e.to_string())?;
    let html = documentation::page::<M>(&reference, assumptions)?;
    let name = format!("{}.html", M::INFO.identifier);
    check_file("documentation", &name, &html, "the table and docs/fmus.md")
}

/// Compares `modelDescription/<modelIdentifier>.xml` (FMI 3) and
/// `modelDescription/fmi2/<modelIdentifier>.xml` (FMI 2) at the workspace
/// top with what the table writes; with `UPDATE_MODEL_DESCRIPTION=1` in the
/// environment it rewrites the file instead.
pub fn check_committed<M: Model>() -> Result<(), String> {
    fmu_export::xml::check_table::<M>()?;
    let xml = fmu_export::xml::model_description::<M>();
    let name = format!("{}.xml", M::INFO.identifier);
    check_file("modelDescription", &name, &xml, "the variable table")?;
    let xml = fmu_export::xml::fmi2::model_description::<M>();
    check_file("modelDescription/fmi2", &name, &xml, "the variable table")
}

/// The FMU reference: the models, the exchange semantics and every FMU's
/// interface table.
pub const REFERENCE: &str = "docs/fmus.md";

/// Checks that the FMU reference (`docs/fmus.md`) shows `M`'s interface
/// table under `### <modelName>`; with `UPDATE_MODEL_DESCRIPTION=1` it
/// rewrites that table instead, or adds the section for a new FMU at the
/// end of "## FMU interfaces".
pub fn check_reference<M: Model>() -> Result<(), String> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(REFERENCE);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let heading = format!("### {}\n\n", M::INFO.name);
    let update = std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some();
    let Some(found) = text.find(&heading) else {
        if !update {
            return Err(format!(
                "{REFERENCE} has no section {}; run UPDATE_MODEL_DESCRIPTION=1 cargo test to add it",
                heading.trim()
            ));
        }
        // A new FMU: its section goes at the end of "## FMU interfaces".
        let section = text
            .find("## FMU interfaces\n")
            .ok_or(format!("{REFERENCE} has no section ## FMU interfaces"))?;
        let end = text[section + 1..]
            .find("\n## ")
            .map_or(text.len(), |i| section + 2 + i);
        let table = fmu_export::xml::interface_table::<M>();
        let new = format!("{}{heading}{table}\n{}", &text[..end], &text[end..]);
        return std::fs::write(&path, new).map_err(|e| format!("{}: {e}", path.display()));
    };
    let at = found + heading.len();
    let len: usize = text[at..]
        .split_inclusive('\n')
        .take_while(|l| l.starts_with('|'))
        .map(str::len)
        .sum();
    let table = fmu_export::xml::interface_table::<M>();
    if text[at..at + len] == table {
        return Ok(());
    }
    if update {
        let new = format!("{}{table}{}", &text[..at], &text[at + len..]);
        return std::fs::write(&path, new).map_err(|e| format!("{}: {e}", path.display()));
    }
    Err(format!(
        "{REFERENCE}'s {} table differs from the variable table; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it:\n{table}",
        M::INFO.name
    ))
}
