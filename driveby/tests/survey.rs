//! `driveby survey`: eight passes of one road whose odometers disagree,
//! made by the finer truth and the sensor model (not by the estimators'
//! model), aligned and fused.

mod common;
use common::driveby;

use std::path::{Path, PathBuf};

use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, band_pass, remove_polynomial, rms, BAND};
use driveby_core::vehicle::sensors::{Sensors, SpeedProfile, Truth};
use driveby_core::HalfCarParams;
use measured::record;

const DT: f64 = 1e-3;
const NOISE: (f64, f64) = (0.01, 1e-4);
/// Each pass's odometer: x_true = offset + scale · x_recorded (the first is true).
const ODOMETERS: [(f64, f64); 8] = [
    (0.0, 1.0),
    (3.2, 1.004),
    (-4.1, 0.996),
    (5.5, 1.005),
    (-2.3, 0.995),
    (1.7, 1.002),
    (-6.0, 0.998),
    (4.4, 1.003),
];

fn out(name: &str) -> PathBuf {
    common::fresh_dir("survey", name)
}

fn road() -> Profile {
    RoadSpec {
        length: 150.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap()
}

/// Pass `i`: 100 m at 20 m/s from a start that differs by up to 3 m,
/// its own noise, positions as its odometer records them.
fn write_pass(road: &Profile, i: usize, dir: &Path) -> PathBuf {
    let params = HalfCarParams::ROAD;
    let m = common::noisy_ride(
        params,
        road,
        (params.wheelbase() + 1.0 + 0.4 * i as f64, 5.0),
        20,
        NOISE,
        100 + 2 * i as u64,
    );
    let (offset, scale) = ODOMETERS[i];
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..m.t.len() {
        s += &format!(
            "{},{},{},{}\n",
            m.t[k],
            m.acc_s[k],
            m.pitch_rate[k],
            (m.x_front[k] - offset) / scale
        );
    }
    let path = dir.join(format!("pass{}.csv", i + 1));
    std::fs::write(&path, s).unwrap();
    path
}

fn columns(path: &Path, wanted: &[&str]) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let index: Vec<usize> = wanted
        .iter()
        .map(|w| header.iter().position(|h| h == w).unwrap())
        .collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    index
        .iter()
        .map(|&c| {
            rows.iter()
                .map(|r| r[c].parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

/// Band error (% of the truth's band RMS) of `y` at true positions `x`
/// within [lo, hi].
fn error_in(road: &Profile, x: &[f64], y: &[f64], (lo, hi): (f64, f64)) -> f64 {
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(y)
        .filter(|(x, _)| **x >= lo && **x <= hi)
        .map(|(x, y)| (*x, *y))
        .unzip();
    let truth: Vec<f64> = xs.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let (e, t) = band_error(&xs, &ys, &truth, 0.02, BAND).unwrap();
    100.0 * e / t
}

#[test]
fn eight_passes_with_odometer_errors_align_and_fuse() {
    let dir = out("eight");
    let road = road();
    let passes: Vec<PathBuf> = (0..8).map(|i| write_pass(&road, i, &dir)).collect();
    let noise = [
        "--noise-acc",
        "0.01",
        "--noise-pitch-rate",
        "1e-4",
        "--quiet",
    ];
    let report = dir.join("report");
    let mut args: Vec<&str> = vec!["survey"];
    args.extend(passes.iter().map(|p| p.to_str().unwrap()));
    args.extend(noise);
    let o = driveby(&args, &report);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("survey.json")).unwrap())
            .unwrap();
    let (mut worst_offset, mut worst_scale): (f64, f64) = (0.0, 0.0);
    for (i, p) in json["passes"].as_array().unwrap().iter().enumerate() {
        let (offset, scale) = (
            p["offset_m"].as_f64().unwrap(),
            p["scale"].as_f64().unwrap(),
        );
        eprintln!(
            "pass {}: offset {offset:+.4} m (true {:+.1}), scale {scale:.6} (true {})",
            i + 1,
            ODOMETERS[i].0,
            ODOMETERS[i].1
        );
        worst_offset = worst_offset.max((offset - ODOMETERS[i].0).abs());
        worst_scale = worst_scale.max((scale - ODOMETERS[i].1).abs());
    }

    // Where all eight passes are: their true coverages' intersection.
    let fused = columns(&report.join("survey.profile.csv"), &["x", "y", "passes"]);
    let common: Vec<f64> = fused[0]
        .iter()
        .zip(&fused[2])
        .filter(|(_, n)| **n == 8.0)
        .map(|(x, _)| *x)
        .collect();
    let span = (common[0], common[common.len() - 1]);
    let fused_error = error_in(&road, &fused[0], &fused[1], span);
    // Each pass alone (the survey writes its estimate, made as `estimate`
    // makes it), put at its true positions.
    let single: Vec<f64> = passes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let stem = p.file_stem().unwrap().to_str().unwrap();
            let e = columns(&report.join(format!("{stem}.profile.csv")), &["x", "y"]);
            let (offset, scale) = ODOMETERS[i];
            let x: Vec<f64> = e[0].iter().map(|x| offset + scale * x).collect();
            error_in(&road, &x, &e[1], span)
        })
        .collect();
    let mean_single = single.iter().sum::<f64>() / single.len() as f64;
    let bar = 1.3 / 8f64.sqrt() * mean_single;
    eprintln!(
        "survey over {:.1}-{:.1} m: offsets within {worst_offset:.4} m, scales within {worst_scale:.1e}; \
         fused band error {fused_error:.3} %, single passes {single:.3?} % (mean {mean_single:.3} %, bar {bar:.3} %)",
        span.0, span.1
    );
    record("survey_offsets", format!("{worst_offset:.3} m"));
    record("survey_scales", format!("{worst_scale:.1e}"));
    record("survey_fused", format!("{fused_error:.2} %"));
    record("survey_single", format!("{mean_single:.2} %"));
    record("survey_ratio", format!("{:.2}", fused_error / mean_single));
    // The fused profile's spread (its standard error from the passes'
    // scatter) against its actual band error, both RMS over the span.
    let spread = columns(&report.join("survey.profile.csv"), &["x", "y", "spread"]);
    let inside = |x: &f64| *x >= span.0 && *x <= span.1;
    let (xs, ys): (Vec<f64>, Vec<f64>) = spread[0]
        .iter()
        .zip(&spread[1])
        .filter(|(x, _)| inside(x))
        .map(|(x, y)| (*x, *y))
        .unzip();
    let truth: Vec<f64> = xs.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let (actual, _) = band_error(&xs, &ys, &truth, 0.02, BAND).unwrap();
    let s: Vec<f64> = spread[0]
        .iter()
        .zip(&spread[2])
        .filter(|(x, _)| inside(x))
        .map(|(_, s)| *s)
        .collect();
    let claimed = (s.iter().map(|v| v * v).sum::<f64>() / s.len() as f64).sqrt();
    eprintln!("fused profile: spread {claimed:.2e} m against its band error {actual:.2e} m");
    record("survey_spread", format!("{:.2}", claimed / actual));
    // Measured 1.6: the spread errs on the safe side (the passes' scatter
    // also holds what the fused mean averages out of them unequally).
    assert!(
        claimed / actual > 0.8 && claimed / actual < 3.2,
        "{claimed} {actual}"
    );
    assert!(worst_offset < 0.05, "{worst_offset}");
    assert!(fused_error <= bar, "{fused_error} > {bar}");
    for f in [
        "survey.profile.csv",
        "survey.json",
        "survey.png",
        "survey.profile.condition.csv",
        "survey.profile.png",
        "pass8.profile.csv",
    ] {
        assert!(report.join(f).is_file(), "{f}");
    }
}

/// The real 544 m profiler record of tests/data, from x = 0.
fn real_road() -> Profile {
    let text = include_str!("../../tests/data/profile_1.y");
    let y: Vec<f64> = text.lines().map(|l| l.trim().parse().unwrap()).collect();
    let y0 = y[0];
    Profile::new(
        (0..y.len()).map(|i| 0.25 * i as f64).collect(),
        y.iter().map(|v| v - y0).collect(),
    )
    .unwrap()
}

/// A ride over `road` from rest at 5.75 m at `speed` for `duration` s, its
/// first `cut` seconds dropped (the recorder started while driving), its
/// positions off by `gps` m (a GPS's offset), with biased noisy sensors.
fn write_ride(
    road: &Profile,
    name: &str,
    (speed, cut, duration, gps): (f64, f64, f64, f64),
    seed: u64,
    dir: &Path,
) -> PathBuf {
    write_ride_odometer(road, name, (speed, cut, duration), (-gps, 1.0), seed, dir)
}

/// `driveby survey --quiet` of `passes` into `report`: its JSON.
fn survey_of(passes: &[PathBuf], report: &Path) -> serde_json::Value {
    let mut args: Vec<&str> = vec!["survey", "--quiet"];
    args.extend(passes.iter().map(|p| p.to_str().unwrap()));
    let o = driveby(&args, report);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(report.join("survey.json")).unwrap()).unwrap()
}

/// [`write_ride`] with its positions from an odometer that says x where
/// the truth is `offset + scale · x`.
fn write_ride_odometer(
    road: &Profile,
    name: &str,
    (speed, cut, duration): (f64, f64, f64),
    (offset, scale): (f64, f64),
    seed: u64,
    dir: &Path,
) -> PathBuf {
    let params = HalfCarParams::ROAD;
    let speed = SpeedProfile::constant(speed).unwrap();
    let truth = Truth {
        params,
        profile: road,
        speed: &speed,
        x_start: params.wheelbase() + 1.0,
        duration,
        dt: DT,
        substeps: 20,
    }
    .run()
    .unwrap();
    let m = Sensors::noisy_biased(seed).measure(&truth, DT).unwrap();
    let k0 = (cut / DT).round() as usize;
    let path = dir.join(name);
    std::fs::write(
        &path,
        common::recorder_csv(&m, k0, |x| (x - offset) / scale),
    )
    .unwrap();
    path
}

/// [`error_in`] with a cubic removed from the error first: over a long
/// span a constant bias's vertical curve would leak into the band through
/// the mirror's kink, and it is not observable.
fn long_error_in(road: &Profile, x: &[f64], y: &[f64], (lo, hi): (f64, f64)) -> f64 {
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(y)
        .filter(|(x, y)| **x >= lo && **x <= hi && y.is_finite())
        .map(|(x, y)| (*x, *y))
        .unzip();
    let truth: Vec<f64> = xs.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let n = xs.len();
    let err: Vec<f64> = ys.iter().zip(&truth).map(|(a, b)| a - b).collect();
    let rest = remove_polynomial(&err, 3);
    let dx = (xs[n - 1] - xs[0]) / (n - 1) as f64;
    let e = band_pass(&rest, dx, BAND.0, BAND.1).unwrap();
    let t = band_pass(&truth, dx, BAND.0, BAND.1).unwrap();
    100.0 * rms(&e) / rms(&t)
}

#[test]
fn a_survey_of_rides_cut_out_where_the_recorders_started() {
    // Four rides of one line over a real road, each recorder started while
    // driving at another place, 18-22 m/s, GPS positions off by up to 4 m:
    // `survey` with its defaults.
    let dir = out("rides");
    let road = real_road();
    // (speed m/s, cut s, duration s, GPS offset m): the first is the reference.
    let rides = [
        (20.0, 2.0, 25.0, 0.0),
        (18.0, 5.0, 28.0, 3.0),
        (22.0, 3.5, 23.0, -4.0),
        (19.0, 8.0, 27.0, 2.0),
    ];
    let passes: Vec<PathBuf> = rides
        .iter()
        .enumerate()
        .map(|(i, &ride)| {
            write_ride(
                &road,
                &format!("ride{}.csv", i + 1),
                ride,
                40 + i as u64,
                &dir,
            )
        })
        .collect();
    let report = dir.join("report");
    let json = survey_of(&passes, &report);
    let mut worst_offset: f64 = 0.0;
    for (i, p) in json["passes"].as_array().unwrap().iter().enumerate() {
        let offset = p["offset_m"].as_f64().unwrap();
        // Recorded x = true + gps; the survey maps onto the first pass's.
        let truth = -rides[i].3;
        eprintln!("ride {}: offset {offset:+.3} m (true {truth:+.1})", i + 1);
        worst_offset = worst_offset.max((offset - truth).abs());
    }
    let fused = columns(&report.join("survey.profile.csv"), &["x", "y", "passes"]);
    let all = |n: f64| -> (f64, f64) {
        let xs: Vec<f64> = fused[0]
            .iter()
            .zip(&fused[2])
            .filter(|(_, c)| **c >= n)
            .map(|(x, _)| *x)
            .collect();
        (xs[0], xs[xs.len() - 1])
    };
    let span = all(4.0);
    let whole = all(1.0);
    let fused_error = long_error_in(&road, &fused[0], &fused[1], span);
    let fused_whole = long_error_in(&road, &fused[0], &fused[1], whole);
    let fused_first = long_error_in(&road, &fused[0], &fused[1], (whole.0, whole.0 + 50.0));
    let single: Vec<f64> = passes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let stem = p.file_stem().unwrap().to_str().unwrap();
            let e = columns(&report.join(format!("{stem}.profile.csv")), &["x", "y"]);
            let x: Vec<f64> = e[0].iter().map(|x| x - rides[i].3).collect();
            long_error_in(&road, &x, &e[1], span)
        })
        .collect();
    let mean_single = single.iter().sum::<f64>() / single.len() as f64;
    eprintln!(
        "survey of rides over {:.1}-{:.1} m (all four), {:.1}-{:.1} m (any): offsets within {worst_offset:.3} m; \
         fused {fused_error:.2} % where all four are, {fused_whole:.2} % over all, first 50 m {fused_first:.2} %; \
         each ride alone {single:.2?} % (mean {mean_single:.2} %)",
        span.0, span.1, whole.0, whole.1
    );
    record("rides_offsets", format!("{worst_offset:.3} m"));
    record("rides_fused", format!("{fused_error:.2} %"));
    record(
        "rides_fused_whole",
        format!("{fused_whole:.2} % (first 50 m {fused_first:.2} %)"),
    );
    record("rides_single", format!("{mean_single:.2} %"));
    record("rides_ratio", format!("{:.2}", fused_error / mean_single));
    // Measured: offsets within 0.002 m; fused 0.20 % where all four are
    // (0.50 of one ride's mean: 1/√4), 0.62 % over all, 1.9 % in the first
    // 50 m (one pass there, entering after its cut); each ride alone
    // 0.31-0.49 %. Before the alignment took a cubic off the difference:
    // 0.028 m, 0.43 %.
    assert!(worst_offset < 0.005, "{worst_offset}");
    assert!(
        fused_error < 1.3 / 2.0 * mean_single,
        "{fused_error} {mean_single}"
    );
    assert!(
        fused_whole < 1.3 && fused_first < 4.1,
        "{fused_whole} {fused_first}"
    );
}

#[test]
fn bad_surveys_are_one_line_and_write_nothing() {
    let dir = out("bad");
    let road = road();
    let good = write_pass(&road, 0, &dir);
    let profile = |name: &str, from: f64, nan: bool| -> PathBuf {
        let mut s = String::from("x,y\n");
        for k in 0..3000 {
            let x = from + k as f64 * 0.02;
            let y = if nan && k == 7 {
                "NaN".to_string()
            } else {
                road.elevation(x.min(149.0)).unwrap().to_string()
            };
            s += &format!("{x},{y}\n");
        }
        let p = dir.join(name);
        std::fs::write(&p, s).unwrap();
        p
    };
    let nan = profile("nan.csv", 10.0, true);
    // 60 m of profile 70 m away from the pass: no overlap within 10 m.
    let far = profile("far.csv", 180.0, false);
    let cases: [(Vec<&Path>, &str); 3] = [
        (vec![good.as_path()], "required"),
        (vec![good.as_path(), nan.as_path()], "NaN"),
        (
            vec![good.as_path(), far.as_path()],
            "far.csv: overlaps the reference",
        ),
    ];
    let report = dir.join("report");
    for (inputs, expect) in &cases {
        let mut args = vec!["survey", "--quiet"];
        args.extend(inputs.iter().map(|p| p.to_str().unwrap()));
        let o = driveby(&args, &report);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{err}");
        assert!(err.contains(expect), "{err} (expected {expect})");
        if *expect != "required" {
            assert_eq!(o.status.code(), Some(1), "{err}");
            assert_eq!(err.lines().count(), 1, "{err}");
        }
        assert!(!report.exists() || std::fs::read_dir(&report).unwrap().next().is_none());
    }
}

#[test]
fn two_rides_of_three_kilometres_with_an_odometer_off() {
    // A road of 3.2 km (a Wiener process of a class A road's increments: a
    // sum of cosines this long costs minutes), two rides at 20 m/s with
    // biased noisy sensors, the second's odometer 2 m and 0.4 % off (12 m
    // of drift over the ride): `survey` with its defaults places it in
    // windows first.
    let dir = out("long");
    let road = driveby_core::profile::road::wiener_road(21, 8e-6, 0.02, 3200.0).unwrap();
    let odometers = [(0.0, 1.0), (2.0, 1.004)];
    let passes: Vec<PathBuf> = odometers
        .iter()
        .enumerate()
        .map(|(i, &odometer)| {
            let name = format!("ride{}.csv", i + 1);
            write_ride_odometer(
                &road,
                &name,
                (20.0, 0.0, 150.0),
                odometer,
                60 + i as u64,
                &dir,
            )
        })
        .collect();
    let report = dir.join("report");
    let json = survey_of(&passes, &report);
    let p = &json["passes"][1];
    let (offset, scale) = (
        p["offset_m"].as_f64().unwrap(),
        p["scale"].as_f64().unwrap(),
    );
    // Over the ride the alignment's error in metres, at its far end.
    let far = ((offset - odometers[1].0) + (scale - odometers[1].1) * 3000.0).abs();
    let fused = columns(&report.join("survey.profile.csv"), &["x", "y"]);
    let fused_error = long_error_in(&road, &fused[0], &fused[1], (100.0, 2900.0));
    let single = long_error_in(
        &road,
        &columns(&report.join("ride1.profile.csv"), &["x", "y"])[0],
        &columns(&report.join("ride1.profile.csv"), &["x", "y"])[1],
        (100.0, 2900.0),
    );
    eprintln!(
        "3 km rides: offset {offset:.4} m (true 2), scale {scale:.6} (true 1.004), {far:.4} m off at 3 km; fused {fused_error:.2} %, the first ride alone {single:.2} %"
    );
    record("survey_long", format!("{far:.3} m"));
    record(
        "survey_long_fused",
        format!("{fused_error:.2} % against {single:.2} %"),
    );
    // Measured: 0.018 m off at 3 km; fused 1.00 % against 1.34 % for the
    // first ride alone (0.75 of it; 1/√2 = 0.71).
    assert!(far < 0.04, "{far}");
    assert!(
        fused_error < 1.3 / 2f64.sqrt() * single,
        "{fused_error} {single}"
    );
}
