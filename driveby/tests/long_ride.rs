//! A ride longer than a section (`driveby_app::ride::SECTION_ROWS`)
//! through the CLI: `estimate` writes its files as the sections finish,
//! places a speed column's ride as one, names the file's own line of a
//! fault in any section and leaves nothing behind; `batch` takes it too.

mod common;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use common::{driveby_quiet, fresh_dir};
use driveby_core::profile::road::RoadSpec;

/// 70 s at 20 m/s, 1 kHz (four sections of 17 501 samples and their
/// margins), with a position or a speed column.
fn write_ride(dir: &Path, name: &str, speed_column: bool) -> PathBuf {
    let road = RoadSpec {
        length: 1500.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap();
    let m = common::noisy_ride(
        driveby_core::HalfCarParams::ROAD,
        &road,
        (10.0, 70.0),
        1,
        (0.01, 1e-4),
        5,
    );
    let mut s = String::from(if speed_column {
        "time,acc_s,pitch_rate,speed\n"
    } else {
        "time,acc_s,pitch_rate,position\n"
    });
    for k in 0..m.t.len() {
        let place = if speed_column { 20.0 } else { m.x_front[k] };
        let _ = writeln!(
            s,
            "{:.3},{},{},{place}",
            m.t[k], m.acc_s[k], m.pitch_rate[k]
        );
    }
    let path = dir.join(name);
    std::fs::write(&path, s).unwrap();
    path
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_long_ride_is_estimated_in_sections_and_written_whole() {
    let dir = fresh_dir("long_ride", "sections");
    let ride = write_ride(&dir, "ride.csv", false);
    let out = dir.join("out");
    let o = driveby_quiet(&["estimate".as_ref(), ride.as_os_str()], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = json(&out.join("ride.json"));
    let sections = s["sections"].as_array().unwrap();
    assert_eq!(sections.len(), 4, "{s}");
    assert_eq!(s["samples"].as_u64(), Some(70_001));
    for f in ["ride.profile.csv", "ride.png", "ride.svg"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("ride.profile.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("x,y,y_std,y_hp"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len() as u64, s["grid_m"][2].as_u64().unwrap());
    // One point every 2 cm, in order, each a number (y_std with y_std).
    for w in rows.windows(2) {
        let (a, b): (f64, f64) = (w[0][0].parse().unwrap(), w[1][0].parse().unwrap());
        assert!((b - a - 0.02).abs() < 1e-9, "{a} {b}");
    }
    assert!(rows
        .iter()
        .all(|r| r.len() == 4 && r.iter().all(|v| v.parse::<f64>().unwrap().is_finite())));
    // Nothing left half-written.
    assert!(std::fs::read_dir(&out).unwrap().all(|e| !e
        .unwrap()
        .file_name()
        .to_string_lossy()
        .starts_with('.')));
    // A speed column: the positions carried from section to section, so
    // the ride ends where the whole integral puts it.
    let by_speed = write_ride(&dir, "speed.csv", true);
    let o = driveby_quiet(&["estimate".as_ref(), by_speed.as_os_str()], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let x = &json(&out.join("speed.json"))["x_front_m"];
    let end = x[1].as_f64().unwrap() - x[0].as_f64().unwrap();
    assert!((end - 1400.0).abs() < 1e-6, "{end}");
    // `batch` takes it the same way.
    let passes = dir.join("passes");
    std::fs::create_dir_all(&passes).unwrap();
    std::fs::copy(&ride, passes.join("ride.csv")).unwrap();
    let batch = dir.join("batch");
    let o = driveby_quiet(&["batch".as_ref(), passes.as_os_str()], &batch);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let b = json(&batch.join("ride.json"));
    assert_eq!(b["sections"].as_array().map(Vec::len), Some(4));
    assert_eq!(b["band_rms_m"], s["band_rms_m"]);
}

#[test]
fn a_fault_in_a_later_section_names_the_files_line_and_writes_nothing() {
    let dir = fresh_dir("long_ride", "fault");
    let ride = write_ride(&dir, "ride.csv", false);
    let text = std::fs::read_to_string(&ride).unwrap();
    // Line 65 001 (the header is line 1): in the third section.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let fields: Vec<&str> = lines[65_000].split(',').collect();
    lines[65_000] = format!("{},x,{},{}", fields[0], fields[2], fields[3]);
    std::fs::write(&ride, lines.join("\n") + "\n").unwrap();
    let out = dir.join("out");
    let o = driveby_quiet(&["estimate".as_ref(), ride.as_os_str()], &out);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("line 65001") && err.contains("acc_s") && err.contains("\"x\""),
        "{err}"
    );
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none());
}

#[test]
fn a_long_loggers_ride_with_gps_fixes_counts_each_fix_once() {
    // The speed on every 100th row only (a 10 Hz GPS beside 1 kHz
    // sensors) and the time stamps jittered by up to 5 % of the period:
    // four sections, each resampled and filled on its own.
    let dir = fresh_dir("long_ride", "gps");
    let ride = write_ride(&dir, "ride.csv", true);
    let text = std::fs::read_to_string(&ride).unwrap();
    let mut out = String::new();
    for (i, line) in text.lines().enumerate() {
        if i == 0 {
            out += line;
            out += "\n";
            continue;
        }
        let k = i - 1;
        let f: Vec<&str> = line.split(',').collect();
        let t: f64 = f[0].parse::<f64>().unwrap() + 5e-5 * ((k % 3) as f64 - 1.0);
        let speed = if k % 100 == 0 { f[3] } else { "" };
        let _ = writeln!(out, "{t:.5},{},{},{speed}", f[1], f[2]);
    }
    std::fs::write(&ride, out).unwrap();
    let report = dir.join("out");
    let o = driveby_quiet(&["estimate".as_ref(), ride.as_os_str()], &report);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = json(&report.join("ride.json"));
    assert_eq!(s["sections"].as_array().map(Vec::len), Some(4));
    assert_eq!(s["timing"]["fixes"].as_u64(), Some(701), "{}", s["timing"]);
    assert_eq!(s["timing"]["resampled"].as_bool(), Some(true));
    let x = &s["x_front_m"];
    let travel = x[1].as_f64().unwrap() - x[0].as_f64().unwrap();
    // 20 m/s for the span of the jittered stamps (70 s less 0.05 ms at
    // most at either end), the speed carried between fixes and sections.
    assert!((travel - 1400.0).abs() < 3e-3, "{travel}");
}

#[test]
fn a_long_ride_that_never_moves_is_one_line_and_writes_nothing() {
    let dir = fresh_dir("long_ride", "standing");
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..40_000 {
        let _ = writeln!(s, "{:.3},0.001,0.00001,5", k as f64 * 1e-3);
    }
    let ride = dir.join("standing.csv");
    std::fs::write(&ride, s).unwrap();
    let out = dir.join("out");
    let o = driveby_quiet(&["estimate".as_ref(), ride.as_os_str()], &out);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("too little for a profile"), "{err}");
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none());
}
