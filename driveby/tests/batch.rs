//! `driveby batch`: a folder of passes estimated several at once gives, for
//! every pass, the files `driveby estimate` gives (byte for byte), and a
//! bad pass among them is reported without stopping the others. The
//! passes have a speed column only: their integrated end position lands a
//! round-off short of the output grid's last point, which `estimate`
//! refused as "not finite" until this test found it.

mod common;
use common::driveby_quiet;

use std::path::{Path, PathBuf};

use driveby_core::profile::road::RoadSpec;
use driveby_core::HalfCarParams;

fn out(name: &str) -> PathBuf {
    common::fresh_dir("batch", name)
}

/// A 2 s pass at 20 m/s over road `seed`, noisy sensors, speed column.
fn write_pass(dir: &Path, seed: u64) -> PathBuf {
    let params = HalfCarParams::ROAD;
    let road = RoadSpec {
        seed,
        length: 60.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap();
    let m = common::noisy_ride(
        params,
        &road,
        (params.wheelbase() + 1.0, 2.0),
        4,
        (0.01, 1e-4),
        seed,
    );
    let mut s = String::from("time,acc_s,pitch_rate,speed\n");
    for k in 0..m.t.len() {
        s += &format!("{},{},{},20\n", m.t[k], m.acc_s[k], m.pitch_rate[k]);
    }
    let path = dir.join(format!("pass-{seed}.csv"));
    std::fs::write(&path, s).unwrap();
    path
}

#[test]
fn a_batch_gives_what_estimate_gives_and_reports_the_bad_pass() {
    let dir = out("passes");
    let passes: Vec<PathBuf> = (1..=5).map(|s| write_pass(&dir, s)).collect();
    std::fs::write(dir.join("broken.csv"), "time,acc_s\n0,1\n").unwrap();
    let d = dir.to_str().unwrap();
    let two = out("two");
    let o = driveby_quiet(&["batch", d, "--jobs", "2"], &two);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("1 of 6 passes failed") && err.contains("broken.csv"),
        "{err}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(two.join("batch.json")).unwrap()).unwrap();
    let listed = json["passes"].as_array().unwrap();
    assert_eq!(listed.len(), 6);
    assert_eq!(json["failed"], 1);
    assert!(listed[0]["pass"].as_str().unwrap().ends_with("broken.csv"));
    assert!(listed[0]["error"].as_str().unwrap().contains("broken.csv"));
    let one = out("one");
    let o = driveby_quiet(&["batch", d, "--jobs", "1"], &one);
    assert_eq!(o.status.code(), Some(1));
    for p in &passes {
        let stem = p.file_stem().unwrap().to_str().unwrap();
        let single = out(&format!("single-{stem}"));
        let o = driveby_quiet(&["estimate", p.to_str().unwrap()], &single);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let name = format!("{stem}.profile.csv");
        let expected = std::fs::read(single.join(&name)).unwrap();
        assert_eq!(
            std::fs::read(two.join(&name)).unwrap(),
            expected,
            "{name}, 2 jobs"
        );
        assert_eq!(
            std::fs::read(one.join(&name)).unwrap(),
            expected,
            "{name}, 1 job"
        );
        assert!(
            !two.join(format!("{stem}.png")).exists(),
            "no figures unless --figures"
        );
    }
}

#[test]
fn bad_batches_are_one_line_and_exit_1() {
    let empty = out("empty");
    let dir = out("same");
    write_pass(&dir, 1);
    for (args, o, expected) in [
        (
            vec!["batch", empty.to_str().unwrap()],
            out("o1"),
            "no .csv pass file",
        ),
        (
            vec!["batch", dir.to_str().unwrap()],
            dir.clone(),
            "must not be the pass folder",
        ),
        (
            vec!["batch", dir.to_str().unwrap(), "--jobs", "0"],
            out("o2"),
            "--jobs must be at least 1",
        ),
    ] {
        let r = driveby_quiet(&args, &o);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}
