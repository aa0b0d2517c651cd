//! The core's layers use only the layers below them (see `src/lib.rs` and
//! `docs/architecture.md`): every `crate::<layer>` path outside test code
//! points down the stack or within its own layer.

use std::path::{Path, PathBuf};

/// Each layer and the layers it may use, bottom first.
const LAYERS: &[(&str, &[&str])] = &[
    ("numerics", &[]),
    ("signal", &["numerics"]),
    ("profile", &["numerics", "signal"]),
    ("vehicle", &["numerics", "signal", "profile"]),
    ("track", &["numerics", "signal", "profile", "vehicle"]),
    (
        "estimate",
        &["numerics", "signal", "profile", "vehicle", "track"],
    ),
    (
        "assess",
        &[
            "numerics", "signal", "profile", "vehicle", "track", "estimate",
        ],
    ),
    (
        "identify",
        &[
            "numerics", "signal", "profile", "vehicle", "track", "estimate",
        ],
    ),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file that is not a test and not a comment.
fn code(text: &str) -> String {
    let body = text.split("#[cfg(test)]").next().unwrap_or("");
    body.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The layer named right after each `crate::` in `code`.
fn arrows(code: &str) -> Vec<String> {
    code.match_indices("crate::")
        .map(|(at, m)| {
            code[at + m.len()..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect()
        })
        .collect()
}

#[test]
fn every_arrow_points_down() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let (mut checked, mut wrong) = (0, Vec::new());
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let mut parts = rel.components();
        let first = parts
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .into_owned();
        if parts.next().is_none() || rel.ends_with("tests.rs") {
            continue; // lib.rs (the root re-exports) and test-only files
        }
        let (_, may_use) = LAYERS
            .iter()
            .find(|(name, _)| *name == first)
            .unwrap_or_else(|| panic!("{}: a folder that is no layer", rel.display()));
        for target in arrows(&code(&std::fs::read_to_string(file).unwrap())) {
            checked += 1;
            if target != first && !may_use.contains(&target.as_str()) {
                wrong.push(format!("{} uses crate::{target}", rel.display()));
            }
        }
    }
    assert!(wrong.is_empty(), "upward arrows:\n{}", wrong.join("\n"));
    // The scan saw the imports it exists to check.
    assert!(checked > 30, "only {checked} arrows found");
}

#[test]
fn every_top_level_module_is_a_layer() {
    let lib =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).unwrap();
    let modules: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    let mut layers: Vec<&str> = LAYERS.iter().map(|(n, _)| *n).collect();
    layers.sort_unstable();
    assert_eq!(modules, layers);
}
