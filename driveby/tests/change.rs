//! `driveby change`: the command around the core's comparison (whose
//! numbers on simulated campaigns are `tests/change.rs`'s), on two survey
//! profiles written here: a line's geometry with each survey's own noise
//! and odometer, the later one with a 6 m sink.

mod common;
use common::driveby_quiet;

use std::path::{Path, PathBuf};

use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;

const DX: f64 = 0.02;
const NOISE: f64 = 3e-5;

fn out(name: &str) -> PathBuf {
    common::fresh_dir("change", name)
}

/// A survey profile of 200 m of class 6 geometry read by an odometer with
/// x_true = offset + scale · x, its noise, and a `sink` m deep at 120–126 m.
fn write_survey(dir: &Path, name: &str, offset: f64, scale: f64, seed: u64, sink: f64) -> PathBuf {
    let line = GeometrySpec {
        length: 220.0,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap();
    let n = (190.0 / DX) as usize;
    let noise = white_noise(seed, NOISE, n);
    let mut s = String::from("x,y,y_std,passes,spread\n");
    for (i, e) in noise.iter().enumerate() {
        let x = 5.0 + i as f64 * DX;
        let t = offset + scale * x;
        let y = line.elevation(t).unwrap()
            + e
            + if (120.0..126.0).contains(&t) {
                -sink
            } else {
                0.0
            };
        s += &format!("{x},{y},,8,{NOISE}\n");
    }
    let path = dir.join(name);
    std::fs::write(&path, s).unwrap();
    path
}

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("change.json")).unwrap()).unwrap()
}

#[test]
fn a_sink_is_reported_where_it_is_and_an_unchanged_line_is_not() {
    let dir = out("sink");
    let earlier = write_survey(&dir, "earlier.csv", 0.0, 1.0, 1, 0.0);
    let later = write_survey(&dir, "later.csv", -1.5, 1.002, 2, 3e-4);
    let same = write_survey(&dir, "same.csv", -1.5, 1.002, 3, 0.0);
    let args = |l: &Path| {
        vec![
            "change".to_string(),
            earlier.display().to_string(),
            l.display().to_string(),
            "--section".into(),
            "50".into(),
        ]
    };
    let run = |l: &Path, o: &Path| {
        let a = args(l);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let r = driveby_quiet(&a, o);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        report(o)
    };
    let changed = run(&later, &dir.join("changed"));
    let changes = changed["changes"].as_array().unwrap();
    eprintln!(
        "offset {} scale {}; changes {changes:?}",
        changed["offset_m"], changed["scale"]
    );
    assert_eq!(changes.len(), 1, "{changes:?}");
    let (start, end) = (
        changes[0]["start"].as_f64().unwrap(),
        changes[0]["end"].as_f64().unwrap(),
    );
    // x_earlier = offset + scale · x_later: the later odometer's −1.5 m and
    // 0.2 % come back as they were made (the earlier one reads true).
    assert!((changed["offset_m"].as_f64().unwrap() + 1.5).abs() < 0.02);
    assert!((changed["scale"].as_f64().unwrap() - 1.002).abs() < 1e-4);
    assert!(
        (start - 120.0).abs() < 0.5 && (end - 126.0).abs() < 0.5,
        "{start} {end}"
    );
    assert!((changes[0]["peak"].as_f64().unwrap() + 3e-4).abs() < 5e-5);
    let sections = changed["sections"].as_array().unwrap();
    let flagged: Vec<f64> = sections
        .iter()
        .filter(|s| s["changes"].as_u64() == Some(1))
        .map(|s| s["start"].as_f64().unwrap())
        .collect();
    assert_eq!(flagged.len(), 1, "{sections:?}");
    for f in ["change.csv", "change.json", "change.png", "change.svg"] {
        assert!(dir.join("changed").join(f).exists(), "{f}");
    }

    let unchanged = run(&same, &dir.join("unchanged"));
    assert_eq!(unchanged["changes"].as_array().unwrap().len(), 0);
}

#[test]
fn a_profile_without_spread_is_one_line_and_exit_1() {
    let dir = out("bad");
    let earlier = write_survey(&dir, "earlier.csv", 0.0, 1.0, 1, 0.0);
    let plain = dir.join("plain.csv");
    std::fs::write(&plain, "x,y\n0,0\n0.02,0\n0.04,0\n0.06,0\n0.08,0\n").unwrap();
    let o = dir.join("report");
    let r = driveby_quiet(
        &["change", earlier.to_str().unwrap(), plain.to_str().unwrap()],
        &o,
    );
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(1));
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("spread"), "{err}");
    assert!(!o.join("change.json").exists());
}
