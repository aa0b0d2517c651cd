//! `driveby calibrate`: the command around the core's calibration (whose
//! numbers are `tests/calibrate.rs`'s), as an engineer uses it: a recorded
//! pass of a worn vehicle over a surveyed section, written here from the
//! finer truth, then `driveby estimate --vehicle-params vehicle.toml` on a
//! pass over a road the calibration never saw.

mod common;
use common::driveby_quiet;

use std::path::{Path, PathBuf};

use driveby_app::vehicle::load_overrides;
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::HalfCarParams;
use measured::record;

fn out(name: &str) -> PathBuf {
    common::fresh_dir("calibrate", name)
}

/// Table 1's road vehicle with a 5 % payload and worn suspension and tyres.
fn worn() -> HalfCarParams {
    let t = HalfCarParams::ROAD;
    HalfCarParams {
        m_s: t.m_s * 1.05,
        i_s: t.i_s * 1.05,
        k_s1: t.k_s1 * 0.93,
        k_s2: t.k_s2 * 0.9,
        c_s1: t.c_s1 * 1.1,
        c_s2: t.c_s2 * 0.92,
        k_t1: t.k_t1 * 1.04,
        k_t2: t.k_t2 * 0.955,
        ..t
    }
}

fn road(seed: u64) -> Profile {
    RoadSpec {
        seed,
        length: 130.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap()
}

/// Writes the road as a survey (x, y) over [from, to].
fn write_survey(dir: &Path, road: &Profile, (from, to): (f64, f64)) -> PathBuf {
    let mut s = String::from("x,y\n");
    for (x, y) in road.xs().iter().zip(road.ys()) {
        if (from..=to).contains(x) {
            s += &format!("{x},{y}\n");
        }
    }
    let path = dir.join("survey.csv");
    std::fs::write(&path, s).unwrap();
    path
}

/// A pass at 20 m/s with the front axle in (from, to], noisy sensors, in
/// the `estimate` format with a position column.
fn write_pass(
    dir: &Path,
    name: &str,
    road: &Profile,
    (from, to): (f64, f64),
    seed: u64,
) -> PathBuf {
    let v = worn();
    let x_start = v.wheelbase() + 1.0;
    let m = common::noisy_ride(
        v,
        road,
        (x_start, (to - x_start) / 20.0),
        20,
        (0.01, 1e-4),
        seed,
    );
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..m.t.len() {
        if m.x_front[k] > from && m.x_front[k] <= to {
            s += &format!(
                "{},{},{},{}\n",
                m.t[k], m.acc_s[k], m.pitch_rate[k], m.x_front[k]
            );
        }
    }
    let path = dir.join(name);
    std::fs::write(&path, s).unwrap();
    path
}

fn args(v: &[&dyn std::fmt::Display]) -> Vec<String> {
    v.iter().map(|a| a.to_string()).collect()
}

/// Band error (% of the road's) of `estimate`'s profile of `pass`.
fn estimate_band_error(pass: &Path, road: &Profile, extra: &[String], dir: &Path) -> f64 {
    let mut a = args(&[&"estimate", &pass.display()]);
    a.extend_from_slice(extra);
    let o = driveby_quiet(&a, dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stem = pass.file_stem().unwrap().to_string_lossy();
    let text = std::fs::read_to_string(dir.join(format!("{stem}.profile.csv"))).unwrap();
    let (mut x, mut y) = (vec![], vec![]);
    for l in text.lines().skip(1) {
        let f: Vec<f64> = l.split(',').take(2).map(|v| v.parse().unwrap()).collect();
        x.push(f[0]);
        y.push(f[1]);
    }
    let truth: Vec<f64> = x.iter().map(|&x| road.elevation(x).unwrap()).collect();
    let (e, t) = band_error(&x, &y, &truth, x[1] - x[0], BAND).unwrap();
    100.0 * e / t
}

#[test]
fn a_calibrated_vehicle_file_serves_estimate_on_the_next_road() {
    let dir = out("workflow");
    let section = (10.0 + worn().wheelbase(), 110.0 + worn().wheelbase());
    let known = road(3);
    let survey = write_survey(
        &dir,
        &known,
        (section.0 - worn().wheelbase() - 1.0, section.1 + 1.0),
    );
    let pass = write_pass(&dir, "known.csv", &known, section, 31);
    let o = driveby_quiet(
        &args(&[
            &"calibrate",
            &pass.display(),
            &"--known-profile",
            &survey.display(),
        ]),
        &dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "vehicle.toml",
        "calibration.json",
        "calibration.csv",
        "calibration.png",
        "calibration.svg",
    ] {
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    // vehicle.toml is what the JSON reports, in the names
    // --vehicle-params takes.
    let toml = dir.join("vehicle.toml");
    let calibrated = load_overrides(HalfCarParams::TRACK, &toml).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("calibration.json")).unwrap())
            .unwrap();
    let reported = &json["calibration"]["parameters"];
    let scale = HalfCarParams::ROAD.m_s / worn().m_s;
    for (i, (name, value)) in calibrated.named().iter().enumerate() {
        assert_eq!(reported[i]["name"], *name);
        // serde_json parses floats to within an ulp (exact needs its
        // float_roundtrip feature); the TOML holds Rust's exact repr.
        let json_value = reported[i]["value"].as_f64().unwrap();
        assert!(
            (json_value / value - 1.0).abs() < 1e-15,
            "{name}: {json_value} {value}"
        );
        let truth = worn().named()[i].1 * if name.starts_with('D') { 1.0 } else { scale };
        // Measured within 0.5 %.
        assert!(
            (value / truth - 1.0).abs() < 0.01,
            "{name}: {value} vs {truth}"
        );
    }
    assert!(json["held_note"].as_str().unwrap().contains("m_s = 16200"));
    let csv = std::fs::read_to_string(dir.join("calibration.csv")).unwrap();
    assert_eq!(
        csv.lines().next(),
        Some("time,x_front,acc_s,acc_s_model,pitch_rate,pitch_rate_model")
    );
    assert_eq!(
        csv.lines().count(),
        json["samples"].as_u64().unwrap() as usize + 1
    );

    let unknown = road(4);
    let next = write_pass(&dir, "next.csv", &unknown, (15.0, 120.0), 41);
    let with_file = estimate_band_error(
        &next,
        &unknown,
        &args(&[&"--vehicle-params", &toml.display(), &"--moving-start"]),
        &dir,
    );
    let with_table1 = estimate_band_error(&next, &unknown, &args(&[&"--moving-start"]), &dir);
    eprintln!("estimate on the next road: calibrated {with_file:.2} %, Table 1 {with_table1:.2} %");
    record("calibrate_cli_band_calibrated", format!("{with_file:.2} %"));
    record("calibrate_cli_band_table1", format!("{with_table1:.1} %"));
    assert!(
        with_file < 10.0 && with_table1 > 3.0 * with_file,
        "{with_file} {with_table1}"
    );
}

#[test]
fn bad_calibrations_are_one_line_and_exit_1() {
    let dir = out("errors");
    let known = road(3);
    let section = (20.0, 90.0);
    let pass = write_pass(&dir, "known.csv", &known, section, 31);
    let short_survey = write_survey(&dir, &known, (30.0, 100.0));
    let p = pass.display();
    let s = short_survey.display();
    let few = dir.join("few.csv");
    let text = std::fs::read_to_string(&pass).unwrap();
    std::fs::write(&few, text.lines().take(200).collect::<Vec<_>>().join("\n")).unwrap();
    let f = few.display();
    let cases: [(Vec<String>, &str); 5] = [
        (args(&[&"calibrate", &p]), "--known-profile"),
        (
            args(&[&"calibrate", &p, &"--known-profile", &s]),
            "outside the surveyed profile",
        ),
        (
            args(&[&"calibrate", &f, &"--known-profile", &s]),
            "at least",
        ),
        (
            args(&[&"calibrate", &p, &"--known-profile", &s, &"--fix", &"m_x=3"]),
            "unknown vehicle parameter m_x",
        ),
        (
            args(&[
                &"calibrate",
                &p,
                &"--known-profile",
                &s,
                &"--noise-acc",
                &"0.01",
            ]),
            "give both --noise-acc and --noise-pitch-rate",
        ),
    ];
    for (a, expected) in cases {
        let o = driveby_quiet(&a, &dir);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{a:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{a:?}: {err}");
        assert!(err.contains(expected), "{a:?}: {err}");
    }
    assert!(!dir.join("vehicle.toml").exists());
}

#[test]
fn a_pass_cut_from_a_ride_is_estimated_right_by_default() {
    // A pass cut out of a ride starts with the car in motion. A prior of
    // rest in static equilibrium (--start rest) is wrong for its first
    // second, and the bias states take up the misfit: 0.27 m of drift,
    // biases of 0.017 m/s² and 1e-3 rad/s found on unbiased sensors. The
    // default entry prior on a road, the car's stationary response to the
    // profile prior, and --moving-start's broad one both free it.
    let dir = out("moving");
    let unknown = road(4);
    let next = write_pass(&dir, "next.csv", &unknown, (15.0, 120.0), 41);
    let toml = dir.join("true.toml");
    let v = worn();
    std::fs::write(
        &toml,
        v.named()
            .iter()
            .map(|(n, x)| format!("{n} = {x:?}\n"))
            .collect::<String>(),
    )
    .unwrap();
    let vehicle = args(&[&"--vehicle-params", &toml.display()]);
    let with = |extra: &str| {
        let mut a = vehicle.clone();
        a.extend(extra.split_whitespace().map(String::from));
        estimate_band_error(&next, &unknown, &a, &dir)
    };
    let default = with("");
    let rest = with("--start rest");
    let moving = with("--moving-start");
    eprintln!(
        "a pass entered moving: {default:.2} % by default (stationary), {moving:.2} % with the moving prior, {rest:.1} % with rest"
    );
    record("estimate_default_entry", format!("{default:.2} %"));
    record("estimate_moving_entry", format!("{moving:.2} %"));
    record("estimate_rest_entry_on_moving", format!("{rest:.0} %"));
    // Measured 2.5 % (moving) and 95 % (rest).
    assert!(default < 5.0 && moving < 5.0, "{default} {moving}");
    assert!(rest > 10.0 * default, "{default} {rest}");
}

#[test]
fn calibrate_self_needs_no_survey_and_says_what_it_cannot_find() {
    let dir = out("self");
    let unknown = road(4);
    let pass = write_pass(&dir, "ride.csv", &unknown, (15.0, 120.0), 41);
    let o = driveby_quiet(&args(&[&"calibrate", &pass.display(), &"--self"]), &dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("calibration.json")).unwrap())
            .unwrap();
    let c = &json["consistency"];
    let (before, after) = (
        c["mismatch_start"].as_f64().unwrap(),
        c["mismatch"].as_f64().unwrap(),
    );
    eprintln!("--self: mismatch {before:.3e} -> {after:.3e} m");
    // Measured 5.5e-4 -> 1.5e-4 m in the core's test of the same road.
    assert!(after < 0.5 * before, "{before} {after}");
    assert!(json["caution"].as_str().unwrap().contains("biased"));
    let v = load_overrides(HalfCarParams::ROAD, &dir.join("vehicle.toml")).unwrap();
    let scale = HalfCarParams::ROAD.m_s / worn().m_s;
    // The body is found (the core test measured I_s within 0.44 %).
    assert!(
        (v.i_s / (worn().i_s * scale) - 1.0).abs() < 0.02,
        "{}",
        v.i_s
    );
    let survey = write_survey(&dir, &unknown, (0.0, 130.0));
    let o = driveby_quiet(
        &args(&[
            &"calibrate",
            &pass.display(),
            &"--self",
            &"--known-profile",
            &survey.display(),
        ]),
        &dir,
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--self"), "{err}");
}
