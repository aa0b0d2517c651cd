//! Repository checks of the FMUs, for their tests only (never in an FMU
//! binary): the committed `modelDescription/*.xml` and the README's
//! interface tables are what the variable tables write.

#![forbid(unsafe_code)]

use fmu_export::Model;

pub mod documentation;

/// Compares `terminalsAndIcons/<modelIdentifier>.xml` with what the
/// terminal table writes (and that every member names one variable of
/// `M`'s); `UPDATE_MODEL_DESCRIPTION=1` rewrites it.
pub fn check_terminals<M: Model>() -> Result<(), String> {
    let Some(xml) = fmu_export::xml::terminals_and_icons::<M>() else {
        return Err(format!("{} declares no terminals", M::INFO.name));
    };
    let top = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path = top
        .join("terminalsAndIcons")
        .join(format!("{}.xml", M::INFO.identifier));
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::create_dir_all(top.join("terminalsAndIcons")).map_err(|e| e.to_string())?;
        return std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed =
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != xml {
        return Err(format!(
            "{} differs from the terminal table; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it",
            path.display()
        ));
    }
    Ok(())
}

/// Compares `documentation/<modelIdentifier>.html` with what
/// [`documentation::page`] writes from the table and the README (the
/// `assumptions` bullets); `UPDATE_MODEL_DESCRIPTION=1` rewrites it.
pub fn check_documentation<M: Model>(assumptions: &[&str]) -> Result<(), String> {
    let top = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(top.join("README.md")).map_err(|e| e.to_string())?;
    let html = documentation::page::<M>(&readme, assumptions)?;
    let path = top
        .join("documentation")
        .join(format!("{}.html", M::INFO.identifier));
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::create_dir_all(top.join("documentation")).map_err(|e| e.to_string())?;
        return std::fs::write(&path, html).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed =
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != html {
        return Err(format!(
            "{} differs from the table and README.md; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it",
            path.display()
        ));
    }
    Ok(())
}

/// Compares `modelDescription/<modelIdentifier>.xml` at the workspace top
/// with what the table writes; with `UPDATE_MODEL_DESCRIPTION=1` in the
/// environment it rewrites the file instead.
pub fn check_committed<M: Model>() -> Result<(), String> {
    fmu_export::xml::check_table::<M>()?;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription")
        .join(format!("{}.xml", M::INFO.identifier));
    let xml = fmu_export::xml::model_description::<M>();
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        return std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed =
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != xml {
        return Err(format!(
            "{} differs from the variable table; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it",
            path.display()
        ));
    }
    Ok(())
}

/// Checks that README.md at the workspace top shows `M`'s interface table
/// under `### <modelName>`; with `UPDATE_MODEL_DESCRIPTION=1` it rewrites
/// that table instead, or adds the section for a new FMU at the end of
/// "## FMU interfaces".
pub fn check_readme<M: Model>() -> Result<(), String> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let heading = format!("### {}\n\n", M::INFO.name);
    let update = std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some();
    let Some(found) = text.find(&heading) else {
        if !update {
            return Err(format!(
                "README.md has no section {}; run UPDATE_MODEL_DESCRIPTION=1 cargo test to add it",
                heading.trim()
            ));
        }
        // A new FMU: its section goes at the end of "## FMU interfaces".
        let section = text
            .find("## FMU interfaces\n")
            .ok_or("README.md has no section ## FMU interfaces")?;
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
        "README.md's {} table differs from the variable table; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it:\n{table}",
        M::INFO.name
    ))
}
