//! The wheel (python/) builds on this crate, not on the CLI's: nothing in
//! its dependency tree needs libclang (bindgen under `fmi`) or fontconfig
//! (plotters' fonts), so `pip install` needs no system packages.

use std::process::Command;

#[test]
fn the_wheel_needs_no_fmi_nor_plotters() {
    let manifest = concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.toml");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let o = Command::new(cargo)
        .args(["tree", "--offline", "--manifest-path", manifest])
        .args([
            "-p",
            "driveby-python",
            "-e",
            "normal,build",
            "--prefix",
            "none",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tree = String::from_utf8_lossy(&o.stdout);
    let crates: Vec<&str> = tree.lines().filter_map(|l| l.split(' ').next()).collect();
    assert!(crates.contains(&"driveby-app"), "{tree}");
    for foreign in [
        "fmi",
        "fmi-sys",
        "bindgen",
        "clang-sys",
        "plotters",
        "yeslogic-fontconfig-sys",
        "driveby",
    ] {
        assert!(
            !crates.contains(&foreign),
            "the wheel pulls in {foreign}:\n{tree}"
        );
    }
}
