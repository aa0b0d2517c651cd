//! Every FMU that fmus/manifest lists is whole: its crate, its checks
//! (`fmu_checks::fmu_tests!`, which compare its generated files with its
//! table), the generated files build_fmu.sh packs (in
//! `modelDescription/<modelIdentifier>/`), and its section of the FMU
//! reference; and every FMU crate under fmus/ is listed, and every folder
//! of modelDescription/ is a listed FMU's.

use std::path::{Path, PathBuf};

fn top() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// (modelIdentifier, folder, library) of each manifest line.
fn listed() -> Vec<(String, String, String)> {
    let text = std::fs::read_to_string(top().join("fmus/manifest")).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(
                f.len(),
                4,
                "fmus/manifest: {l:?}: modelIdentifier folder library icon"
            );
            (f[0].to_string(), f[1].to_string(), f[2].to_string())
        })
        .collect()
}

#[test]
fn every_listed_fmu_is_whole() {
    let reference = std::fs::read_to_string(top().join("docs/fmus.md")).unwrap();
    let fmus = listed();
    assert!(fmus.len() >= 4, "{fmus:?}");
    for (id, folder, lib) in &fmus {
        let dir = top().join("fmus").join(folder);
        let cargo = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        assert!(
            cargo.contains(&format!("name = \"fmu-{folder}\"")),
            "{folder}: package"
        );
        assert!(
            cargo.contains(&format!("name = \"{lib}\"")),
            "{folder}: library {lib}"
        );
        let src = std::fs::read_to_string(dir.join("src/lib.rs")).unwrap();
        assert!(src.contains("export_fmu!("), "{folder}: no export_fmu!");
        assert!(
            src.contains("fmu_checks::fmu_tests!("),
            "{folder}: no fmu_checks::fmu_tests!"
        );
        // The generated interface files sit at the top, apart from the code.
        let interface = top().join("modelDescription").join(id);
        for file in [
            "modelDescription.xml",
            "fmi2/modelDescription.xml",
            "documentation/index.html",
            "terminalsAndIcons/terminalsAndIcons.xml",
            "terminalsAndIcons/icon.png",
            "terminalsAndIcons/icon.svg",
        ] {
            assert!(
                interface.join(file).is_file(),
                "modelDescription/{id}/{file} is missing"
            );
            assert!(
                !dir.join(file).exists(),
                "fmus/{folder}/{file}: generated files belong in modelDescription/{id}/"
            );
        }
        let xml = std::fs::read_to_string(interface.join("modelDescription.xml")).unwrap();
        assert!(
            xml.contains(&format!("modelIdentifier=\"{id}\"")),
            "modelDescription/{id}/modelDescription.xml is not {id}'s"
        );
        let name = xml
            .split("modelName=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .unwrap();
        assert!(
            reference.contains(&format!("\n### {name}\n")),
            "docs/fmus.md has no section ### {name}"
        );
    }
}

#[test]
fn every_fmu_crate_is_listed() {
    let folders: Vec<String> = listed().into_iter().map(|(_, f, _)| f).collect();
    for entry in std::fs::read_dir(top().join("fmus")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        // fmus/shared is a library the FMUs share, not an FMU.
        if path.join("Cargo.toml").is_file() && name != "shared" {
            assert!(
                folders.contains(&name),
                "fmus/{name} is an FMU crate fmus/manifest does not list"
            );
        }
    }
}

#[test]
fn every_interface_folder_is_a_listed_fmu() {
    let ids: Vec<String> = listed().into_iter().map(|(id, _, _)| id).collect();
    for entry in std::fs::read_dir(top().join("modelDescription")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            ids.contains(&name),
            "modelDescription/{name} is no FMU that fmus/manifest lists"
        );
    }
}
