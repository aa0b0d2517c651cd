//! `driveby estimate --vehicle coach` on recorded passes of the bogie
//! coach: the coach ridden 10× finer than read over FRA class 6 geometry,
//! its sensors with field noise (0.01 m/s², 1e-4 rad/s), written as a
//! logger would (columns in its own order, a column the coach does not
//! know, a speed column). Errors are the band RMS (1–30 m) of the profile
//! CSV against the true line, a cubic removed from the error first.

mod common;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use common::{driveby_quiet, fresh_dir};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::Profile;
use driveby_core::signal::band::{band_pass, remove_polynomial, rms, BAND};
use driveby_core::vehicle::description::Description;
use driveby_core::vehicle::ride::ride_over;
use measured::record;

fn out(name: &str) -> PathBuf {
    fresh_dir("coach", name)
}

fn rail() -> Profile {
    GeometrySpec {
        class: 6,
        length: 1200.0,
        seed: 5,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap()
}

/// 25 m/s, up to 35 m/s over 10–20 s, then on.
fn speed(t: f64) -> f64 {
    25.0 + 10.0 * ((t - 10.0) / 10.0).clamp(0.0, 1.0)
}

/// A logger's CSV of the coach's `columns` (any of its sensors) over the
/// rail from the leading wheel at `x0` for `seconds`: `time`, the columns
/// in reverse order, `temperature` (not the coach's), `speed`.
fn coach_csv(dir: &Path, name: &str, columns: &[&str], x0: f64, seconds: f64) -> PathBuf {
    let coach = Description::coach();
    let r = ride_over(&coach, &rail(), x0, seconds, 1e-3, 10, speed).unwrap();
    let index: Vec<usize> = columns
        .iter()
        .rev()
        .map(|c| coach.sensors.iter().position(|s| s.name() == *c).unwrap())
        .collect();
    let noisy: Vec<Vec<f64>> = index
        .iter()
        .map(|&i| {
            let std = if coach.sensors[i].name().starts_with("pitch_rate") {
                1e-4
            } else {
                0.01
            };
            let n = white_noise(40 + i as u64, std, r.t.len());
            r.readings[i].iter().zip(n).map(|(a, b)| a + b).collect()
        })
        .collect();
    let mut s = String::from("time");
    for &i in &index {
        s += ",";
        s += coach.sensors[i].name();
    }
    s += ",temperature,speed\n";
    for k in 0..r.t.len() {
        let _ = write!(s, "{}", r.t[k]);
        for series in &noisy {
            let _ = write!(s, ",{}", series[k]);
        }
        let _ = writeln!(s, ",21.5,{}", r.speed[k]);
    }
    let path = dir.join(format!("{name}.csv"));
    std::fs::write(&path, s).unwrap();
    path
}

const BOGIES: [&str; 6] = [
    "acc_s",
    "pitch_rate",
    "acc_bogie_1",
    "acc_bogie_2",
    "pitch_rate_bogie_1",
    "pitch_rate_bogie_2",
];

/// The band error, %, of a profile CSV against the rail over [from, to].
fn band_error(profile: &Path, from: f64, to: f64) -> f64 {
    let rail = rail();
    let text = std::fs::read_to_string(profile).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header, ["x", "y", "y_std", "y_hp"]);
    let (mut err, mut truth) = (Vec::new(), Vec::new());
    let mut dx = 0.0;
    let mut last = f64::NAN;
    for l in lines {
        let f: Vec<f64> = l
            .split(',')
            .map(|v| v.parse().unwrap_or(f64::NAN))
            .collect();
        if f[0] >= from && f[0] <= to {
            let t = rail.elevation(f[0]).unwrap();
            err.push(f[1] - t);
            truth.push(t);
            dx = f[0] - last;
        }
        last = f[0];
    }
    let e = band_pass(&remove_polynomial(&err, 3), dx, BAND.0, BAND.1).unwrap();
    let t = band_pass(&truth, dx, BAND.0, BAND.1).unwrap();
    100.0 * rms(&e) / rms(&t)
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_coachs_recorded_pass_gives_its_line_from_the_columns_it_has() {
    let dir = out("estimate");
    let (x0, seconds) = (30.0, 36.0);
    let pass = coach_csv(&dir, "coach", &BOGIES, x0, seconds);
    let est = dir.join("est");
    let o = driveby_quiet(
        &[
            "estimate",
            pass.to_str().unwrap(),
            "--vehicle",
            "coach",
            "--x-start",
            "30",
        ],
        &est,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j = json(&est.join("coach.json"));
    let v = &j["vehicle"];
    assert_eq!(v["name"], "coach");
    let used: Vec<&str> = v["sensors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    let mut expected = BOGIES.to_vec();
    expected.sort();
    let mut sorted = used.clone();
    sorted.sort();
    assert_eq!(sorted, expected);
    assert_eq!(
        v["absent"],
        serde_json::json!(["acc_axle_1", "acc_axle_2", "acc_axle_3", "acc_axle_4"])
    );
    // Each sensor's noise from the data, within 10 % of the truth.
    for s in v["sensors"].as_array().unwrap() {
        let truth = if s["name"].as_str().unwrap().starts_with("pitch_rate") {
            1e-4
        } else {
            0.01
        };
        let found = s["noise"].as_f64().unwrap();
        assert_eq!(s["source"], "estimated_from_the_data");
        assert!((found / truth - 1.0).abs() < 0.1, "{s}");
    }
    let end = j["x_front_m"][1].as_f64().unwrap();
    // 1.1 km at 25-35 m/s, positions from the speed column.
    assert!(end - x0 > 1050.0, "{end}");
    let band = band_error(&est.join("coach.profile.csv"), x0 + 30.0, end - 30.0);
    let first = band_error(&est.join("coach.profile.csv"), x0 - 21.56, x0 + 50.0);
    eprintln!(
        "estimate --vehicle coach, body and bogie sensors: band error {band:.3} %, first 50 m {first:.3} %, entry {}",
        j["entry"]
    );
    record("coach_cli_band", format!("{band:.2} %"));
    record("coach_cli_first", format!("{first:.2} %"));
    // Measured 0.28 % and 0.47 %.
    assert!(band < 0.6 && first < 0.95, "{band} {first}");
    assert!(est.join("coach.png").is_file());
}

#[test]
fn a_coach_pass_with_the_body_sensors_alone_is_refused_in_one_line() {
    let dir = out("body");
    let pass = coach_csv(&dir, "body", &["acc_s", "pitch_rate"], 30.0, 2.0);
    let o = driveby_quiet(
        &["estimate", pass.to_str().unwrap(), "--vehicle", "coach"],
        &dir.join("est"),
    );
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("acc_s, pitch_rate")
            && err.contains("cannot tell the surface under each of the 4 wheels apart"),
        "{err}"
    );
    assert!(!dir.join("est").join("body.profile.csv").exists());
    // A file with none of the coach's columns: one line naming them.
    let none = dir.join("none.csv");
    std::fs::write(&none, "time,speed,acc_z\n0,20,0\n0.001,20,0\n").unwrap();
    let o = driveby_quiet(
        &["estimate", none.to_str().unwrap(), "--vehicle", "coach"],
        &dir.join("est"),
    );
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("none of the coach's sensor columns"), "{err}");
}

#[test]
fn batch_takes_coach_passes() {
    let dir = out("batch");
    let passes = dir.join("passes");
    std::fs::create_dir_all(&passes).unwrap();
    let axles = [
        "acc_s",
        "pitch_rate",
        "acc_axle_1",
        "acc_axle_2",
        "acc_axle_3",
        "acc_axle_4",
    ];
    coach_csv(&passes, "a", &BOGIES, 30.0, 6.0);
    coach_csv(&passes, "b", &axles, 30.0, 6.0);
    let o = driveby_quiet(
        &[
            "batch",
            passes.to_str().unwrap(),
            "--vehicle",
            "coach",
            "--x-start",
            "30",
        ],
        &dir.join("est"),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Measured over 60-150 m: 0.54 % with the bogies' sensors, 0.73 % with
    // the axle boxes' (see tests/coach.rs for why these cost).
    for (stem, absent, bound) in [("a", 4, 1.1), ("b", 4, 1.5)] {
        let j = json(&dir.join("est").join(format!("{stem}.json")));
        assert_eq!(j["vehicle"]["absent"].as_array().unwrap().len(), absent);
        let band = band_error(
            &dir.join("est").join(format!("{stem}.profile.csv")),
            60.0,
            150.0,
        );
        eprintln!("batch --vehicle coach {stem}: band error {band:.3} %");
        assert!(band < bound, "{stem}: {band}");
    }
}

#[test]
fn driveby_train_finds_the_soft_zone_from_the_bogie_sensors() {
    let dir = out("train");
    let fmus = std::env::var("FMU_DIR")
        .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu").into());
    let o = driveby_quiet(&["train", "--fmu-dir", &fmus], &dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j = json(&dir.join("train.json"));
    let zone = |z: &serde_json::Value| {
        (
            z["start"].as_f64().unwrap(),
            z["end"].as_f64().unwrap(),
            z["loss"].as_f64().unwrap(),
        )
    };
    let truth = zone(&j["true_zone"]);
    eprintln!("train, the true line's zone {truth:.3?}");
    for set in j["sets"].as_array().unwrap() {
        let name = set["name"].as_str().unwrap();
        let band = set["band_error_pct"].as_f64().unwrap();
        let (start, end, loss) = zone(&set["zone"]);
        let ends = (start - 60.0).abs().max((end - 65.0).abs());
        eprintln!(
            "train, {name}: zone {start:.2}-{end:.2} m, loss {loss:.3}, band error {band:.2} %"
        );
        record(&format!("train_{name}_ends"), format!("{ends:.2} m"));
        record(
            &format!("train_{name}_loss"),
            format!("{:.0} %", 100.0 * loss),
        );
        record(&format!("train_{name}_band"), format!("{band:.2} %"));
        if name != "body" {
            // Measured: the ends within 0.19 m, the loss 0.46 (the true
            // line's 0.46: the curve is a long zone's), band error 0.18 %.
            assert!(
                ends < 0.4 && (loss - 0.5).abs() < 0.09 && band < 0.4,
                "{set}"
            );
        }
    }
    for f in [
        "train_healthy.pass.csv",
        "train_damaged.pass.csv",
        "train.png",
        "train.svg",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    // The damaged pass is a recorded pass `estimate --vehicle coach` reads.
    let o = driveby_quiet(
        &[
            "estimate",
            dir.join("train_damaged.pass.csv").to_str().unwrap(),
            "--vehicle",
            "coach",
        ],
        &dir.join("est"),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let e = json(&dir.join("est").join("train_damaged.pass.json"));
    assert_eq!(e["vehicle"]["sensors"].as_array().unwrap().len(), 10);
}

/// The coach's pass as a real logger gives it, as the half-car's is tested
/// (`recorded.rs`): time stamps jittered by up to 10 % of the period (the
/// samples taken then), 40 samples lost (1 m at 25 m/s, under a bogie's
/// wheelbase), and the position from a 10 Hz GPS (blank between fixes)
/// in place of the speed column. The gap's filled samples are left out of
/// the smoother (`DescribedPass::missing`).
#[test]
fn a_coach_loggers_pass_with_jitter_a_gap_and_gps_is_resampled_and_estimated() {
    let dir = out("logger");
    let (x0, seconds) = (30.0, 12.0);
    let clean = coach_csv(&dir, "clean", &BOGIES, x0, seconds);
    let text = std::fs::read_to_string(&clean).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let speed = header.iter().position(|c| *c == "speed").unwrap();
    let sensors: Vec<usize> = (1..header.len())
        .filter(|&c| header[c] != "speed" && header[c] != "temperature")
        .collect();
    // The leading wheelset's travel, the speed's exact integral (linear
    // over each sample), from x0.
    let mut position = vec![x0];
    for k in 1..rows.len() {
        let step = 0.5 * (rows[k - 1][speed] + rows[k][speed]) * (rows[k][0] - rows[k - 1][0]);
        position.push(position[k - 1] + step);
    }
    let at = |column: &dyn Fn(usize) -> f64, t: f64| {
        let k = ((t / 1e-3).floor() as usize).min(rows.len() - 2);
        let s = t / 1e-3 - k as f64;
        column(k) + s * (column(k + 1) - column(k))
    };
    let mut csv = String::from("time");
    for &c in &sensors {
        csv += ",";
        csv += header[c];
    }
    csv += ",position\n";
    for k in 0..rows.len() - 1 {
        if (4000..4040).contains(&k) {
            continue;
        }
        let t = 1e-3 * (k as f64 + 0.1 * (((k * 7919) % 11) as f64 / 5.0 - 1.0)).max(0.0);
        csv += &format!("{t}");
        for &c in &sensors {
            csv += &format!(",{}", at(&|k| rows[k][c], t));
        }
        if k.is_multiple_of(100) {
            csv += &format!(",{}\n", at(&|k| position[k], t));
        } else {
            csv += ",\n";
        }
    }
    let logger = dir.join("logger.csv");
    std::fs::write(&logger, csv).unwrap();
    let est = |file: &Path, to: &str| {
        let o = driveby_quiet(
            &[
                "estimate",
                file.to_str().unwrap(),
                "--vehicle",
                "coach",
                "--x-start",
                "30",
            ],
            &dir.join(to),
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    est(&logger, "logger");
    est(&clean, "clean");
    let j = json(&dir.join("logger").join("logger.json"));
    let fixes = j["timing"]["fixes"].as_u64().unwrap_or(0);
    let end = j["x_front_m"][1].as_f64().unwrap();
    let (from, to) = (x0 + 30.0, end - 30.0);
    let logged = band_error(&dir.join("logger").join("logger.profile.csv"), from, to);
    let plain = band_error(&dir.join("clean").join("clean.profile.csv"), from, to);
    eprintln!(
        "a coach logger's pass ({fixes} GPS fixes): band error {logged:.3} % (the clean pass {plain:.3} %)"
    );
    record("coach_logger_band", format!("{logged:.2} %"));
    record("coach_logger_clean_band", format!("{plain:.2} %"));
    assert_eq!(j["timing"]["resampled"], true);
    assert_eq!(j["timing"]["gaps"][0]["missing"], 40);
    // 120 fixes at 10 Hz, one lost in the gap.
    assert_eq!(fixes, 119);
    // Measured 0.51 % against 0.25 % clean: the jitter and the GPS cost
    // nothing (0.256 and 0.255 % alone), the gap the rest, its metre left
    // to the model (the resampling's filling trusted as readings gave
    // 1.4 %).
    assert!(logged < 1.1 && plain < 0.55, "{logged} {plain}");
}
