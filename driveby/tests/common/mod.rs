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

/// A fresh, empty folder for the test `name` of the test file `file` (the
/// process id in its name, so concurrent runs do not meet).
pub fn fresh_dir(file: &str, name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("driveby-{file}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The sensors of `params` riding `road` at a constant 20 m/s from
/// `x_start` for `duration` s: the finer truth (`substeps` a 1 ms sample),
/// white noise of `noise` (m/s², rad/s) drawn with `seed`, no bias.
pub fn noisy_ride(
    params: driveby_core::HalfCarParams,
    road: &driveby_core::profile::road::Profile,
    (x_start, duration): (f64, f64),
    substeps: usize,
    noise: (f64, f64),
    seed: u64,
) -> driveby_core::vehicle::sensors::Measured {
    use driveby_core::vehicle::sensors::{Sensor, Sensors, SpeedProfile, Truth};
    let speed = SpeedProfile::constant(20.0).unwrap();
    let truth = Truth {
        params,
        profile: road,
        speed: &speed,
        x_start,
        duration,
        dt: 1e-3,
        substeps,
    }
    .run()
    .unwrap();
    let sensor = |noise| Sensor {
        noise,
        ..Sensor::default()
    };
    Sensors {
        acc: sensor(noise.0),
        pitch_rate: sensor(noise.1),
        seed,
    }
    .measure(&truth, 1e-3)
    .unwrap()
}

/// A recorder's CSV of the samples `m` from `k0` on, as a logger that
/// started there writes it: time from 0, the position as `odometer` reads
/// the true one.
pub fn recorder_csv(
    m: &driveby_core::vehicle::sensors::Measured,
    k0: usize,
    odometer: impl Fn(f64) -> f64,
) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for k in k0..m.t.len() {
        let _ = writeln!(
            s,
            "{},{},{},{}",
            m.t[k] - m.t[k0],
            m.acc_s[k],
            m.pitch_rate[k],
            odometer(m.x_front[k])
        );
    }
    s
}
