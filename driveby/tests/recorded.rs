//! Field passes and recorded data: the `field` case and `driveby estimate`
//! (in-process estimators, no FMU).

mod common;
use common::driveby;

use std::path::{Path, PathBuf};
use std::process::Command;

use driveby::cosim::{Options, RoadOptions};
use driveby::estimation::Estimation;
use driveby::field::{field, FieldOptions};
use driveby_app::estimate::Method;
use driveby_app::recorded::read_speed_profile;
use driveby_core::estimate::kalman::BiasPrior;
use driveby_core::signal::band::{band_error, BAND};
use measured::record;

fn out(name: &str) -> PathBuf {
    common::fresh_dir("recorded", name)
}

fn options(noise: (f64, f64)) -> Options {
    Options {
        fmu_dir: PathBuf::from("/nonexistent"),
        speed: 20.0,
        dt: 1e-3,
        x_start: None,
        x_end: None,
        vehicle_file: None,
        progress: false,
        speed_profile: None,
        estimation: Estimation {
            method: Method::Kalman,
            noise_acc: noise.0,
            noise_pitch_rate: noise.1,
            seed: 1,
            ..Estimation::default()
        },
    }
}

fn road() -> RoadOptions {
    RoadOptions {
        gd_n0: 8e-6,
        seed: 1,
        profile: None,
    }
}

fn field_options(bias: (f64, f64)) -> FieldOptions {
    FieldOptions {
        truth_substeps: 20,
        bias,
        bias_prior: BiasPrior {
            acc_std: 0.1,
            pitch_rate_std: 1e-3,
            ..BiasPrior::default()
        },
        grid: 0.02,
    }
}

fn percent(r: &driveby::field::FieldReport, method: &str) -> f64 {
    r.methods
        .iter()
        .find(|m| m.method == method)
        .unwrap_or_else(|| panic!("no {method}"))
        .band_error_percent
}

#[test]
fn field_case_with_biased_sensors() {
    let dir = out("field-bias");
    let r = field(
        &options((0.01, 1e-4)),
        &road(),
        &field_options((0.05, 5e-4)),
        &dir,
    )
    .unwrap();
    for m in &r.methods {
        eprintln!("field, bias: {} {:.3} %", m.method, m.band_error_percent);
    }
    for (key, method) in [
        ("joint", "joint kalman (bias states)"),
        ("joint_no_bias", "joint kalman, no bias states"),
        ("per_axle", "per-axle kalman (bias states)"),
        ("direct", "direct"),
    ] {
        let e = percent(&r, method);
        let shown = if e >= 100.0 {
            format!("{e:.1e} %")
        } else if e >= 10.0 {
            format!("{e:.0} %")
        } else {
            format!("{e:.2} %")
        };
        record(&format!("field_bias_{key}"), shown);
    }
    // Measured 1.95 %, 65 %, 5.3 % (244 % before it had bias states), 8.5e3 %.
    assert!(percent(&r, "joint kalman (bias states)") < 4.0);
    assert!(percent(&r, "joint kalman, no bias states") > 30.0);
    assert!(percent(&r, "per-axle kalman (bias states)") < 10.6);
    assert!(percent(&r, "direct") > 1000.0);
    let b = r.bias_found.unwrap();
    assert!(
        (b.0 / 0.05 - 1.0).abs() < 0.05 && (b.1 / 5e-4 - 1.0).abs() < 0.1,
        "{b:?}"
    );
    for f in ["field.pass.csv", "field.json", "field.png", "field.svg"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
}

#[test]
fn field_case_at_variable_speed() {
    let dir = out("field-speed");
    let speed = dir.join("speed.csv");
    std::fs::write(&speed, "time,speed\n0,10\n3,25\n6,12\n").unwrap();
    let o = Options {
        speed_profile: Some(read_speed_profile(&speed).unwrap()),
        ..options((0.001, 1e-5))
    };
    let r = field(&o, &road(), &field_options((0.0, 0.0)), &dir).unwrap();
    for m in &r.methods {
        eprintln!(
            "field, variable speed: {} {:.3} %",
            m.method, m.band_error_percent
        );
    }
    assert!((r.speed_min_max.0 - 10.0).abs() < 0.1 && r.speed_min_max.1 > 24.0);
    // Measured 0.48 % (bias states on, no bias), 0.37 % without them.
    assert!(percent(&r, "joint kalman (bias states)") < 1.0);
    assert!(percent(&r, "joint kalman, no bias states") < 0.75);
}

/// Rows of a CSV with a header, as numbers (empty fields NaN).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|f| f.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    (header, rows)
}

/// `driveby field`'s pass (biased noisy sensors) written into `dir`.
fn field_pass(dir: &Path) -> PathBuf {
    field_pass_with(dir, &[])
}

/// [`field_pass`] with more of `field`'s options.
fn field_pass_with(dir: &Path, more: &[&str]) -> PathBuf {
    let mut args = vec![
        "field",
        "--quiet",
        "--add-noise-acc",
        "0.01",
        "--add-noise-pitch-rate",
        "1e-4",
        "--bias-acc",
        "0.05",
        "--bias-pitch-rate",
        "5e-4",
    ];
    args.extend_from_slice(more);
    let o = driveby(&args, dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    dir.join("field.pass.csv")
}

#[test]
fn estimate_a_recorded_pass() {
    let dir = out("estimate");
    let pass = field_pass(&dir);
    let est = dir.join("est");
    // No --noise-*: the noise comes from the data.
    let o = driveby(&["estimate", pass.to_str().unwrap()], &est);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(said.contains("estimated from the data"), "{said}");
    let (header, rows) = read_csv(&est.join("field.pass.profile.csv"));
    assert_eq!(header, ["x", "y", "y_std", "y_hp"]);
    let x: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(rows.iter().all(|r| r.iter().all(|v| v.is_finite())));
    assert!(x.windows(2).all(|w| ((w[1] - w[0]) - 0.02).abs() < 1e-9));
    let band = field_band_error(&est.join("field.pass.profile.csv"), &pass);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(est.join("field.pass.json")).unwrap())
            .unwrap();
    let noise = json["noise_acc"][0].as_f64().unwrap();
    eprintln!(
        "estimate: band error {band:.3} %, noise_acc from the data {noise:.4e} (true 0.01), biases {}",
        json["bias_estimate"]
    );
    record("estimate_band", format!("{band:.1} %"));
    record("estimate_noise", format!("{noise:.4} m/s²"));
    // Measured 1.9 %; the noise 0.0095.
    assert!(band < 4.0);
    assert_eq!(json["noise_acc"][1], "estimated_from_the_data");
    assert!((noise / 0.01 - 1.0).abs() < 0.1, "{noise}");
    assert!(est.join("field.pass.png").is_file() && est.join("field.pass.svg").is_file());
    // The default line (a point every 8 cm at 20 m/s and 1 kHz, not every
    // sample's) takes the covariance filter, with the two bias states.
    assert_eq!(json["joint_filter"], "covariance");
    // The default entry prior found the simulation's start at rest.
    assert_eq!(json["entry"], "rest");
    // Each bias with its standard deviation, the truth within 3 of them;
    // at constant speed the gyroscope's is not separable from a vertical
    // curve, and the report says so on a line of its own.
    let u = &json["bias_uncertainty"];
    for (sensor, truth) in [("acc", 0.05), ("pitch_rate", 5e-4)] {
        let value = u[sensor]["value"].as_f64().unwrap();
        let std = u[sensor]["std"].as_f64().unwrap();
        eprintln!(
            "bias {sensor}: {value:.3e} +- {std:.1e} (true {truth}), separable {}",
            u[sensor]["separable"]
        );
        assert!(
            (value - truth).abs() < 3.0 * std,
            "{sensor}: {value} +- {std}"
        );
    }
    assert_eq!(u["pitch_rate"]["separable"], false);
    assert!(said.contains(" +- "), "{said}");
    assert!(
        said.lines()
            .any(|l| l.contains("gyroscope") && l.contains("not separable")),
        "{said}"
    );
    // --no-std: the same profile (the same filter and adjoint, bit for
    // bit), y_std left empty.
    let lean = dir.join("lean");
    let o = driveby(&["estimate", pass.to_str().unwrap(), "--no-std"], &lean);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, lean_rows) = read_csv(&lean.join("field.pass.profile.csv"));
    assert_eq!(header, ["x", "y", "y_std", "y_hp"]);
    assert_eq!(lean_rows.len(), rows.len());
    for (a, b) in lean_rows.iter().zip(&rows) {
        assert_eq!((a[0], a[1]), (b[0], b[1]));
        assert!(a[2].is_nan());
    }
}

/// The band error (% of the truth's) of an estimate's profile CSV against
/// the true profile in a field pass file (position column 4, truth 5).
fn field_band_error(profile: &Path, pass: &Path) -> f64 {
    let (_, rows) = read_csv(profile);
    let x: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let y: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let (_, p) = read_csv(pass);
    let (px, py): (Vec<f64>, Vec<f64>) = p.iter().map(|r| (r[4], r[5])).unzip();
    let truth: Vec<f64> = x
        .iter()
        .map(|&x| {
            let i = px.partition_point(|&v| v <= x).clamp(1, px.len() - 1);
            let s = (x - px[i - 1]) / (px[i] - px[i - 1]);
            py[i - 1] + s * (py[i] - py[i - 1])
        })
        .collect();
    let (e, t) = band_error(&x, &y, &truth, 0.02, BAND).unwrap();
    100.0 * e / t
}

#[test]
fn a_real_loggers_pass_is_resampled_and_estimated() {
    // The field pass as a real logger gives it: time stamps jittered by up
    // to 10 % of the period (the samples taken then), 40 samples lost
    // (0.8 m at 20 m/s, under the wheelbase), and the position from a
    // 10 Hz GPS (blank between fixes), no speed column.
    let dir = out("logger");
    let pass = field_pass(&dir);
    let (_, rows) = read_csv(&pass);
    let at = |c: usize, t: f64| {
        let k = ((t / 1e-3).floor() as usize).min(rows.len() - 2);
        let s = t / 1e-3 - k as f64;
        rows[k][c] + s * (rows[k + 1][c] - rows[k][c])
    };
    let mut csv = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..rows.len() - 1 {
        if (2000..2040).contains(&k) {
            continue;
        }
        let t = 1e-3 * (k as f64 + 0.1 * (((k * 7919) % 11) as f64 / 5.0 - 1.0)).max(0.0);
        let x = if k.is_multiple_of(100) {
            format!("{}", at(4, t))
        } else {
            String::new()
        };
        csv.push_str(&format!("{t},{},{},{x}\n", at(1, t), at(2, t)));
    }
    let logger = dir.join("logger.csv");
    std::fs::write(&logger, csv).unwrap();
    let est = dir.join("est");
    let o = driveby(&["estimate", logger.to_str().unwrap(), "--quiet"], &est);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(est.join("logger.json")).unwrap()).unwrap();
    let timing = &json["timing"];
    assert_eq!(timing["resampled"], true);
    assert_eq!(timing["gaps"][0]["missing"], 40);
    // 50 fixes at 10 Hz, one lost in the gap.
    assert_eq!(timing["fixes"], 49);
    let logged = field_band_error(&est.join("logger.profile.csv"), &pass);
    let clean_dir = dir.join("clean");
    let o = driveby(&["estimate", pass.to_str().unwrap(), "--quiet"], &clean_dir);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let clean = field_band_error(&clean_dir.join("field.pass.profile.csv"), &pass);
    eprintln!("a real logger's pass: band error {logged:.2} % (the clean pass {clean:.2} %)");
    record("logger_band", format!("{logged:.2} %"));
    record("logger_clean_band", format!("{clean:.2} %"));
    // Measured 3.0 % against 1.9 % clean.
    assert!(
        logged < 6.1 && logged < 2.0 * clean.max(1.0),
        "{logged} {clean}"
    );
    // A gap longer than the wheelbase's travel (6 m against 4.75 m) is
    // refused, naming the sample.
    let text = std::fs::read_to_string(&logger).unwrap();
    let cut: Vec<&str> = text
        .lines()
        .enumerate()
        .filter(|(i, _)| !(3000..3300).contains(i))
        .map(|(_, l)| l)
        .collect();
    let long = dir.join("long_gap.csv");
    std::fs::write(&long, cut.join("\n")).unwrap();
    let o = driveby(
        &["estimate", long.to_str().unwrap(), "--quiet"],
        &dir.join("long"),
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("samples missing") && err.contains("wheelbase"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn the_sensor_offset_enters_the_model_and_a_bad_one_is_refused() {
    let dir = out("offset");
    let pass = field_pass(&dir);
    let run = |offset: &str, name: &str| {
        driveby(
            &[
                "estimate",
                pass.to_str().unwrap(),
                "--quiet",
                "--sensor-offset",
                offset,
            ],
            &dir.join(name),
        )
    };
    let o = run("-0.8", "behind");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("behind/field.pass.json")).unwrap())
            .unwrap();
    assert_eq!(json["options"]["sensor_offset"], -0.8);
    // The field pass's accelerometer is at the centre of gravity: taken
    // 0.8 m behind it, the profile is off.
    let centre = run("0", "centre");
    assert!(centre.status.success());
    let off = field_band_error(&dir.join("behind/field.pass.profile.csv"), &pass);
    let right = field_band_error(&dir.join("centre/field.pass.profile.csv"), &pass);
    eprintln!("sensor offset -0.8 m on a pass measured at the centre of gravity: {off:.1} % (at 0: {right:.2} %)");
    assert!(off > 2.0 * right, "{off} {right}");
    let o = run("nan", "bad");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("sensor_offset") && err.trim().lines().count() == 1,
        "{err}"
    );
    assert!(!dir.join("bad/field.pass.json").exists());
}

#[test]
fn estimate_on_a_track_gives_one_profile_or_each_wheels() {
    let dir = out("estimate-track");
    let pass = dir.join("p.csv");
    // A car at rest on a flat track, moving at 20 m/s: the profile is 0.
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..2000 {
        s += &format!("{},0,0,{}\n", k as f64 * 1e-3, k as f64 * 0.02);
    }
    std::fs::write(&pass, s).unwrap();
    // By default one profile under both axles, by the covariance filter
    // (the default line's points are 8 cm apart: 0.02 m steps are not all
    // points).
    let o = driveby(
        &[
            "estimate",
            pass.to_str().unwrap(),
            "--vehicle",
            "track",
            "--quiet",
        ],
        &dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_csv(&dir.join("p.profile.csv"));
    assert_eq!(header, ["x", "y", "y_std", "y_hp"]);
    assert!(rows.iter().all(|r| r[1].abs() < 1e-9 && r[2] > 0.0));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("p.json")).unwrap()).unwrap();
    assert_eq!(summary["joint_filter"], "covariance");
    // --per-wheel: each wheel's own.
    let wheels = dir.join("wheels");
    let o = driveby(
        &[
            "estimate",
            pass.to_str().unwrap(),
            "--vehicle",
            "track",
            "--per-wheel",
            "--quiet",
        ],
        &wheels,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_csv(&wheels.join("p.profile.csv"));
    assert_eq!(header, ["x", "y", "y_std", "y_2", "y_hp"]);
    assert!(rows.iter().all(|r| r[1].abs() < 1e-9 && r[2] > 0.0));
    // The rear wheel (8.26 m behind) covers the first 40 - 8.26 m only.
    let covered = rows.iter().filter(|r| r[3].is_finite()).count();
    assert!(
        (covered as f64 * 0.02 - (40.0 - 8.26)).abs() < 0.1,
        "{covered}"
    );
    // On a road it is refused: its axles ride one profile.
    let o = driveby(
        &["estimate", pass.to_str().unwrap(), "--per-wheel", "--quiet"],
        &dir.join("road"),
    );
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--per-wheel is for a track"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    // A setting out of range is named as the user typed it: its flag.
    for (arg, expected) in [
        ("--grid=0", "--grid must be > 0"),
        ("--noise-acc=-1", "--noise-acc must be finite and > 0"),
    ] {
        let o = driveby(
            &["estimate", pass.to_str().unwrap(), arg, "--quiet"],
            &dir.join("road"),
        );
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(expected), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

#[test]
fn bad_pass_files_are_one_line_and_write_nothing() {
    let dir = out("bad");
    let good = |k: usize| format!("{},0.1,0.01,20", k as f64 * 1e-3);
    let file = |name: &str, rows: Vec<String>| -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, rows.join("\n")).unwrap();
        p
    };
    let header = "time,acc_s,pitch_rate,speed".to_string();
    let with = |k: usize, row: &str| -> Vec<String> {
        std::iter::once(header.clone())
            .chain((0..100).map(|i| if i == k { row.to_string() } else { good(i) }))
            .collect()
    };
    let cases = [
        (
            file("missing.csv", vec!["time,acc_s,speed".into(), good(0)]),
            "no column `pitch_rate`",
        ),
        (file("header.csv", vec![header.clone()]), "0 data rows"),
        (
            file("text.csv", with(10, "0.010,x,0.01,20")),
            "line 12: column `acc_s`",
        ),
        (
            file("nan.csv", with(10, "0.010,NaN,0.01,20")),
            "line 12: column `acc_s`: NaN is not finite",
        ),
        (
            file("time.csv", with(10, "0.009,0.1,0.01,20")),
            "line 12: column `time`",
        ),
        (file("uneven.csv", with(10, "0.0105,0.1,0.01,20")), "jitter"),
        (
            file("reverse.csv", with(10, "0.010,0.1,0.01,-1")),
            "line 12: column `speed`: -1 m/s; the speed must be ≥ 0",
        ),
    ];
    let est = dir.join("out");
    for (path, expect) in &cases {
        let o = driveby(&["estimate", path.to_str().unwrap()], &est);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expect), "{err} (expected {expect})");
        assert!(
            !est.exists() || std::fs::read_dir(&est).unwrap().next().is_none(),
            "wrote files"
        );
    }
    record("estimate_bad_kinds", cases.len());
}

#[test]
fn a_pass_with_a_stop_is_estimated_and_lists_the_stop() {
    // The field case's car brakes at 10 m/s² from 20 m/s to a standstill,
    // stands 8 s and pulls away at 5 m/s² to 15 m/s (biased noisy sensors,
    // the finer truth).
    let dir = out("stop");
    let speed = dir.join("speed.csv");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&speed, "time,speed\n0,20\n2,20\n4,0\n12,0\n15,15\n").unwrap();
    let pass = field_pass_with(&dir, &["--speed-profile", speed.to_str().unwrap()]);
    let est = dir.join("est");
    let o = driveby(&["estimate", pass.to_str().unwrap(), "--quiet"], &est);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(est.join("field.pass.json")).unwrap())
            .unwrap();
    let stops = json["stops"].as_array().unwrap();
    assert_eq!(stops.len(), 1, "{stops:?}");
    let (t, duration, x) = (
        stops[0]["t_s"].as_f64().unwrap(),
        stops[0]["duration_s"].as_f64().unwrap(),
        stops[0]["x_m"].as_f64().unwrap(),
    );
    // Below 0.1 m/s from 3.99 s to 12.02 s, at 60 m from the start.
    assert!(
        (t - 3.99).abs() < 0.01 && (duration - 8.03).abs() < 0.01,
        "{t} {duration}"
    );
    let x_start = json["x_front_m"][0].as_f64().unwrap();
    assert!((x - x_start - 60.0).abs() < 0.01, "{x}");
    let band = field_band_error(&est.join("field.pass.profile.csv"), &pass);
    eprintln!("a pass with an 8 s stop: band error {band:.2} %, {stops:?}");
    record("stop_band", format!("{band:.2} %"));
    // Measured below; the field pass without the stop 1.9 %.
    assert!(band < 4.0, "{band}");
}

/// A recorded pass of the track vehicle over FRA class 6 geometry (a main
/// line, 1200 m), the truth at 20 internal steps a sample on rigid ground
/// (its loaded profile is the geometry), noisy biased sensors, written as
/// a logger's CSV with the front axle's position: `cut` s of the ride
/// dropped at the start.
fn write_track_ride(
    path: &Path,
    speed: &driveby_core::vehicle::sensors::SpeedProfile,
    duration: f64,
    cut: f64,
) -> driveby_core::profile::road::Profile {
    use driveby_core::profile::geometry::GeometrySpec;
    use driveby_core::vehicle::halfcar::HalfCarParams;
    use driveby_core::vehicle::sensors::{Sensors, Truth};
    let geometry = GeometrySpec {
        class: 6,
        length: 1200.0,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap();
    let params = HalfCarParams::TRACK;
    let truth = Truth {
        params,
        profile: &geometry,
        speed,
        x_start: params.wheelbase() + 1.0,
        duration,
        dt: 1e-3,
        substeps: 20,
    }
    .run()
    .unwrap();
    let sensors = Sensors::noisy_biased(5);
    let m = sensors.measure(&truth, 1e-3).unwrap();
    let k0 = (cut / 1e-3_f64).round() as usize;
    std::fs::write(path, common::recorder_csv(&m, k0, |x| x)).unwrap();
    geometry
}

/// The 1–30 m band error (%) of an estimate's `y` against the geometry,
/// a cubic removed from the error first (a constant bias is a vertical
/// curve): over the whole profile and per 50 m window.
fn geometry_error(csv: &Path, geometry: &driveby_core::profile::road::Profile) -> (f64, Vec<f64>) {
    use driveby_core::signal::band::{band_pass, remove_polynomial, rms};
    let (header, rows) = read_csv(csv);
    assert_eq!(&header[..2], ["x", "y"]);
    let dx = rows[1][0] - rows[0][0];
    let truth: Vec<f64> = rows
        .iter()
        .map(|r| geometry.elevation(r[0]).unwrap())
        .collect();
    let err: Vec<f64> = rows.iter().zip(&truth).map(|(r, t)| r[1] - t).collect();
    let e = band_pass(&remove_polynomial(&err, 3), dx, BAND.0, BAND.1).unwrap();
    let t = band_pass(&truth, dx, BAND.0, BAND.1).unwrap();
    let per = (50.0 / dx).round() as usize;
    let windows = (0..e.len() / per)
        .map(|w| {
            let r = w * per..(w + 1) * per;
            100.0 * rms(&e[r.clone()]) / rms(&t[r])
        })
        .collect();
    (100.0 * rms(&e) / rms(&t), windows)
}

#[test]
fn track_passes_as_fleets_record_them_with_the_defaults() {
    use driveby_core::vehicle::sensors::SpeedProfile;
    let dir = out("track-rides");
    let rides = [
        (
            "from rest, 20 m/s",
            SpeedProfile::constant(20.0).unwrap(),
            30.0,
            0.0,
        ),
        (
            "cut out of a ride, 20 m/s",
            SpeedProfile::constant(20.0).unwrap(),
            30.0,
            5.0,
        ),
        (
            "cut out, 12 -> 24 -> 15 m/s",
            SpeedProfile::new(vec![0.0, 12.0, 25.0], vec![12.0, 24.0, 15.0]).unwrap(),
            30.0,
            5.0,
        ),
        (
            "cut out, braking at 5 m/s^2 to an 8 s stop, on to 15 m/s",
            SpeedProfile::new(
                vec![0.0, 10.0, 14.0, 22.0, 27.0],
                vec![20.0, 20.0, 0.0, 0.0, 15.0],
            )
            .unwrap(),
            40.0,
            5.0,
        ),
    ];
    let mut joint = Vec::new();
    let mut wheels = Vec::new();
    for (i, (name, speed, duration, cut)) in rides.iter().enumerate() {
        let pass = dir.join(format!("ride{i}.csv"));
        let geometry = write_track_ride(&pass, speed, *duration, *cut);
        for (flags, into) in [(&[][..], &mut joint), (&["--per-wheel"][..], &mut wheels)] {
            let est = dir.join(format!("ride{i}{}", flags.len()));
            let mut args = vec!["estimate", pass.to_str().unwrap(), "--vehicle", "track"];
            args.extend_from_slice(flags);
            args.extend(["--no-std", "--quiet"]);
            let o = driveby(&args, &est);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let (all, w) = geometry_error(&est.join(format!("ride{i}.profile.csv")), &geometry);
            let interior = w[1..w.len() - 1].iter().copied().fold(0.0, f64::max);
            eprintln!(
                "track, {name}, estimate {flags:?}: whole {all:.2} %, first 50 m {:.2} %, interior up to {interior:.2} %",
                w[0]
            );
            into.push((all, w[0], interior));
        }
    }
    let range = |v: &[(f64, f64, f64)], f: fn(&(f64, f64, f64)) -> f64| {
        let (lo, hi) = v
            .iter()
            .map(f)
            .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
        format!("{lo:.1}–{hi:.1} %")
    };
    record("track_rides_whole", range(&joint, |r| r.0));
    record("track_rides_first", range(&joint, |r| r.1));
    record("track_rides_per_wheel", range(&wheels, |r| r.0));
    // Measured (one profile under both axles, the defaults): whole 0.7-1.0
    // %, the first 50 m 0.6-1.5 %, no interior window over 1.9 %. The
    // targets: whole <= 3 %, the first 50 m no worse than 2x the interior.
    for (all, first, interior) in &joint {
        assert!(*all < 2.0, "{joint:?}");
        assert!(*first <= 2.0 * interior, "{joint:?}");
    }
    // Each wheel's own (`--per-wheel`) does not hold through a moving start,
    // varying speed and braking: measured 3.4-9.2 %.
    for ((a, _, _), (w, _, _)) in joint.iter().zip(&wheels) {
        assert!(w > a, "{joint:?} {wheels:?}");
    }
}

#[test]
fn the_help_gives_estimates_own_defaults() {
    // A user who trusts `estimate --help` gets what `estimate` does: the
    // positions of a speed-column pass from 0, one profile under both
    // axles on a track, the detected entry.
    let o = Command::new(env!("CARGO_BIN_EXE_driveby"))
        .args(["estimate", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    for says in [
        "--x-start <X_START> Front-axle position at the first sample, m, for a pass with a \
         speed column (a position column gives its own) [default: 0]",
        "default: detect",
        "--per-wheel",
        "track: 3e-7",
    ] {
        assert!(help.contains(says), "{says}: {help}");
    }
    // It lists only what estimate reads, and what it does not read is refused.
    for foreign in [
        "--coupling",
        "--damage-loss",
        "--track-length",
        "--fmu-dir",
        "--speed ",
    ] {
        assert!(!help.contains(foreign), "{foreign}: {help}");
    }
    let o = Command::new(env!("CARGO_BIN_EXE_driveby"))
        .args(["estimate", "pass.csv", "--coupling", "jacobi"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("unexpected argument '--coupling'"), "{err}");
}
