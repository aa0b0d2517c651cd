//! What the CLI tests share: running the `driveby` binary.
#![allow(dead_code)] // each test file uses its own part

use std::ffi::OsStr;
use std::path::Path;
use std::process::{Command, Output};

/// `driveby <args> --out <out>`, its output captured.
pub fn driveby<S: AsRef<OsStr>>(args: &[S], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_driveby"))
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// The same with `--quiet`: no progress bars on stderr.
pub fn driveby_quiet<S: AsRef<OsStr>>(args: &[S], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_driveby"))
        .args(args)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .output()
        .unwrap()
}
