//! Repository checks of the FMUs, for their tests only (never in an FMU
//! binary): each FMU's committed interface files (`modelDescription/<modelIdentifier>/`:
//! the model descriptions, terminals and documentation page) and the
//! interface tables of docs/fmus.md are what the variable tables write
//! ([`fmu_tests!`] runs them all).

#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

use fmu_export::Model;

pub mod documentation;

/// Compares `path` with `text`, written from `source`; with
/// `UPDATE_MODEL_DESCRIPTION=1` in the environment it writes the file
/// instead.
fn check_file(path: &Path, text: &str, source: &str) -> Result<(), String> {
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        return std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()));
    }
    let committed =
        std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if committed != text {
        return Err(format!(
            "{} differs from {source}; run UPDATE_MODEL_DESCRIPTION=1 cargo test to rewrite it",
            path.display()
        ));
    }
    Ok(())
}

/// The workspace top.
fn top() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `modelDescription/<modelIdentifier>/`: where `M`'s generated interface
/// files sit, laid out as its archive (build_fmu.sh packs them from there).
pub fn interface_folder<M: Model>() -> PathBuf {
    top().join("modelDescription").join(M::INFO.identifier)
}

/// Compares `<fmu>/terminalsAndIcons/terminalsAndIcons.xml` (`fmu` the FMU's
/// [`interface_folder`], laid out as its archive) with what the terminal table
/// writes (its members are value references of `M`'s variables, so each
/// names one); `UPDATE_MODEL_DESCRIPTION=1` rewrites it.
pub fn check_terminals<M: Model>(fmu: &Path) -> Result<(), String> {
    let Some(xml) = fmu_export::xml::terminals_and_icons::<M>() else {
        return Err(format!("{} declares no terminals", M::INFO.name));
    };
    let path = fmu.join("terminalsAndIcons/terminalsAndIcons.xml");
    check_file(&path, &xml, "the terminal table")
}

/// Compares `<fmu>/documentation/index.html` with what
/// [`documentation::page`] writes from the table and the FMU reference
/// (`docs/fmus.md`, its `assumptions` bullets); `UPDATE_MODEL_DESCRIPTION=1`
/// rewrites it.
pub fn check_documentation<M: Model>(fmu: &Path, assumptions: &[&str]) -> Result<(), String> {
    let reference = std::fs::read_to_string(top().join(REFERENCE)).map_err(|e| e.to_string())?;
    let html = documentation::page::<M>(&reference, assumptions)?;
    let path = fmu.join("documentation/index.html");
    check_file(&path, &html, "the table and docs/fmus.md")
}

/// Compares `<fmu>/modelDescription.xml` (FMI 3) and
/// `<fmu>/fmi2/modelDescription.xml` (FMI 2) with what the table writes;
/// with `UPDATE_MODEL_DESCRIPTION=1` in the environment it rewrites them
/// instead.
pub fn check_committed<M: Model>(fmu: &Path) -> Result<(), String> {
    fmu_export::xml::check_table::<M>()?;
    let xml = fmu_export::xml::model_description::<M>();
    check_file(
        &fmu.join("modelDescription.xml"),
        &xml,
        "the variable table",
    )?;
    let xml = fmu_export::xml::fmi2::model_description::<M>();
    check_file(
        &fmu.join("fmi2/modelDescription.xml"),
        &xml,
        "the variable table",
    )
}

/// Every check of an FMU crate's generated files and C signatures, as its
/// unit tests: `#[cfg(test)] fmu_checks::fmu_tests!(RoadFmu, ["Units and
/// signs", "Road"]);` in the crate's `lib.rs`, the list naming the bullets
/// of docs/fmus.md's "Model and assumptions" its documentation page
/// carries. The crate needs `fmu-checks` and `fmi-sys` as dev-dependencies.
#[macro_export]
macro_rules! fmu_tests {
    ($m:ty, [$($assumption:literal),* $(,)?]) => {
        /// The FMU's generated files are what its table writes; every export
        /// has its FMI signature.
        mod fmu_checks_generated {
            use super::*;

            fn folder() -> ::std::path::PathBuf {
                $crate::interface_folder::<$m>()
            }

            #[test]
            fn committed_model_description_matches_the_table() {
                $crate::check_committed::<$m>(&folder()).unwrap();
            }

            #[test]
            fn reference_interface_table_matches_the_table() {
                $crate::check_reference::<$m>().unwrap();
            }

            #[test]
            fn documentation_page_matches_the_table_and_the_reference() {
                $crate::check_documentation::<$m>(&folder(), &[$($assumption),*]).unwrap();
            }

            #[test]
            fn terminals_match_the_table() {
                $crate::check_terminals::<$m>(&folder()).unwrap();
            }

            mod signatures {
                use crate as fmu;
                // fmu-checks' own file, compiled in the FMU crate that
                // invokes this (`fmus/<name>/`), where the exports are.
                include!(concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/../../crates/fmu-checks/signatures.rs"
                ));
            }
        }
    };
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
