//! The bogie coach's loaded profile from its sensors, on data the
//! estimator's model did not make: the coach ([`Description::coach`])
//! stepped 10× finer than its sensors read, over FRA class 6 geometry, the
//! readings with field noise (0.01 m/s², 1e-4 rad/s), smoothed by
//! [`smooth_described_pass`]. Errors are the band RMS (1–30 m) of the
//! estimate against the true line, in % of the line's band RMS, each with
//! a cubic removed first (a profile's level and vertical curve are not
//! observable from accelerations).

use driveby_core::assess::condition::rail_condition;
use driveby_core::estimate::kalman::described::{
    smooth_described_pass, DescribedPass, DescribedSmootherError,
};
use driveby_core::estimate::kalman::{BiasPrior, KalmanParams, Start};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::{fra_random_walk_gd, GeometrySpec};
use driveby_core::profile::road::Profile;
use driveby_core::signal::band::{band_pass, remove_polynomial, rms, BAND};
use driveby_core::vehicle::description::Description;
use driveby_core::vehicle::ride::ride_over;
use measured::record;

/// The CLI's bias prior (`estimate`'s default): constants of 0.1 m/s² and
/// 1e-3 rad/s.
const BIAS_PRIOR: BiasPrior = BiasPrior {
    acc_std: 0.1,
    pitch_rate_std: 1e-3,
    acc_walk: 0.0,
    pitch_rate_walk: 0.0,
};

const DT: f64 = 1e-3;
const SUBSTEPS: usize = 10;
/// The field's noise: accelerometers m/s², gyros rad/s.
const NOISE: (f64, f64) = (0.01, 1e-4);

/// The coach's sensor sets of issue 40: (a) the car body's, (b) with the
/// bogie frames', (c) with the four axle boxes'.
const BODY: [&str; 2] = ["acc_s", "pitch_rate"];
const BOGIES: [&str; 4] = [
    "acc_bogie_1",
    "acc_bogie_2",
    "pitch_rate_bogie_1",
    "pitch_rate_bogie_2",
];
const AXLES: [&str; 4] = ["acc_axle_1", "acc_axle_2", "acc_axle_3", "acc_axle_4"];

fn coach_with(sensors: &[&str]) -> Description {
    let mut d = Description::coach();
    d.sensors.retain(|s| sensors.contains(&s.name()));
    d
}

fn sets() -> [(&'static str, Vec<&'static str>); 3] {
    let b: Vec<_> = BODY.iter().chain(&BOGIES).copied().collect();
    let c: Vec<_> = b.iter().chain(&AXLES).copied().collect();
    [("body", BODY.to_vec()), ("bogies", b), ("axle_boxes", c)]
}

fn geometry(length: f64, seed: u64) -> Profile {
    GeometrySpec {
        class: 6,
        length,
        seed,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap()
}

/// The readings of `description`'s sensors, with noise, and the leading
/// wheel's positions, over `rail` at the leading wheel's speed `speed(t)`
/// from `x0` for `seconds`, the truth stepped 10× finer than it is read.
fn ride(
    description: &Description,
    rail: &Profile,
    x0: f64,
    seconds: f64,
    speed: impl Fn(f64) -> f64,
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut r = ride_over(description, rail, x0, seconds, DT, SUBSTEPS, speed).unwrap();
    for (i, sensor) in description.sensors.iter().enumerate() {
        let std = if sensor.name().starts_with("pitch_rate") {
            NOISE.1
        } else {
            NOISE.0
        };
        let noise = white_noise(100 + i as u64, std, r.readings[i].len());
        for (v, e) in r.readings[i].iter_mut().zip(noise) {
            *v += e;
        }
    }
    (r.x_lead, r.readings)
}

fn kalman(start: Start) -> KalmanParams {
    KalmanParams {
        noise_acc: NOISE.0,
        noise_pitch_rate: NOISE.1,
        // FRA class 6's long-wave asymptote as the prior.
        prior_gd_n0: fra_random_walk_gd(6, 0.1),
        n_0: 0.1,
        speed: 30.0,
        start,
        ..KalmanParams::default()
    }
}

/// The band error, %, of the line (x, y) against `rail` over [from, to],
/// a cubic removed from the error first.
/// The worst relative difference, %, of EN 13848's D1 standard deviation
/// per 200 m section between the line `y` on `x` and the true line, each
/// as `condition --kind rail` computes it over [from, to].
fn d1_error(rail: &Profile, x: &[f64], y: &[f64], from: f64, to: f64) -> f64 {
    let (a, b) = (
        x.partition_point(|v| *v < from),
        x.partition_point(|v| *v <= to),
    );
    let truth: Vec<f64> = x[a..b]
        .iter()
        .map(|&xi| rail.elevation(xi).unwrap())
        .collect();
    let (found, _, _) = rail_condition(&x[a..b], &y[a..b], 200.0).unwrap();
    let (want, _, _) = rail_condition(&x[a..b], &truth, 200.0).unwrap();
    assert_eq!(found.len(), want.len());
    found
        .iter()
        .zip(&want)
        .map(|(f, w)| 100.0 * (f.sd_d1 / w.sd_d1 - 1.0).abs())
        .fold(0.0, f64::max)
}

fn band_error_over(rail: &Profile, x: &[f64], y: &[f64], from: f64, to: f64) -> f64 {
    let (mut err, mut truth) = (Vec::new(), Vec::new());
    for (&xi, &yi) in x.iter().zip(y) {
        if xi >= from && xi <= to {
            let t = rail.elevation(xi).unwrap();
            err.push(yi - t);
            truth.push(t);
        }
    }
    let dx = x[1] - x[0];
    let e = band_pass(&remove_polynomial(&err, 3), dx, BAND.0, BAND.1).unwrap();
    let t = band_pass(&truth, dx, BAND.0, BAND.1).unwrap();
    100.0 * rms(&e) / rms(&t)
}

/// Each wheel's band error, %, over the samples where it ran in
/// [from, to].
fn wheel_errors(
    rail: &Profile,
    positions: &[f64],
    behind: &[f64],
    wheels: &[Vec<f64>],
    from: f64,
    to: f64,
) -> Vec<f64> {
    wheels
        .iter()
        .zip(behind)
        .map(|(y, b)| {
            let x: Vec<f64> = positions.iter().map(|p| p - b).collect();
            band_error_over(rail, &x, y, from, to)
        })
        .collect()
}

#[test]
fn the_coachs_line_from_a_finer_truth_with_field_noise_at_30_m_s_over_1_km() {
    let rail = geometry(1100.0, 7);
    let (x0, seconds) = (40.0, 1000.0 / 30.0);
    let mut found = Vec::new();
    let mut d1s = Vec::new();
    for (name, set) in sets() {
        let coach = coach_with(&set);
        let (positions, readings) = ride(&coach, &rail, x0, seconds, |_| 30.0);
        let series: Vec<&[f64]> = readings.iter().map(|r| r.as_slice()).collect();
        let pass = DescribedPass {
            dt: DT,
            x_lead: &positions,
            readings: &series,
            noise: None,
            missing: None,
        };
        let y_start = rail.elevation(x0).unwrap();
        let p = smooth_described_pass(&coach, 0.5, kalman(Start::Rest), &pass, y_start).unwrap();
        let (from, to) = (x0 + 30.0, x0 + 970.0);
        let line = band_error_over(&rail, &p.x, &p.y, from, to);
        let wheels = wheel_errors(&rail, &positions, &p.behind, &p.wheels, from, to);
        let d1 = d1_error(&rail, &p.x, &p.y, from, to);
        eprintln!(
            "coach, {name} sensors: line {line:.3} %, wheels {wheels:.3?} %, EN 13848 D1 SD per 200 m worst {d1:.2} %"
        );
        record(&format!("coach_{name}_band"), format!("{line:.2} %"));
        record(&format!("coach_{name}_d1"), format!("{d1:.1} %"));
        found.push(line);
        d1s.push(d1);
    }
    // EN 13848's D1 standard deviation per 200 m, as `condition --kind
    // rail` reports it from the line, against the true line's: measured
    // worst section 29 % (body), 0.08 % (bogies), 0.47 % (axle boxes).
    assert!(d1s[1] < 0.2 && d1s[2] < 1.0, "{d1s:?}");
    // Measured: the body's two sensors 34 % (each wheel 50 %): four
    // wheels' surfaces from two readings are not determined, and the
    // smoother's wheels are independent (the delays between them that
    // would tie them are not in its model); with the bogies' 0.23 %; with
    // the axle boxes' too 0.45 % (see the ride's test for why more
    // sensors cost).
    assert!(found[0] > 15.0 && found[0] < 70.0, "{found:?}");
    assert!(found[1] < 0.5, "{found:?}");
    assert!(found[2] < 0.9, "{found:?}");
}

#[test]
fn a_pass_with_a_reading_missing_or_not_finite_is_one_error_naming_it() {
    let coach = coach_with(&sets()[1].1);
    let x: Vec<f64> = (0..100).map(|k| k as f64 * 0.03).collect();
    let zeros = vec![0.0; 100];
    let mut bad = zeros.clone();
    bad[40] = f64::NAN;
    let mut series: Vec<&[f64]> = vec![&zeros; 6];
    let pass = DescribedPass {
        dt: DT,
        x_lead: &x,
        readings: &series[..5],
        noise: None,
        missing: None,
    };
    let e = smooth_described_pass(&coach, 0.5, kalman(Start::Rest), &pass, 0.0).unwrap_err();
    assert!(
        matches!(
            e,
            DescribedSmootherError::Readings {
                sensors: 6,
                got: 5,
                ..
            }
        ),
        "{e}"
    );
    series[3] = &bad;
    let pass = DescribedPass {
        dt: DT,
        x_lead: &x,
        readings: &series,
        noise: None,
        missing: None,
    };
    let e = smooth_described_pass(&coach, 0.5, kalman(Start::Rest), &pass, 0.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "pitch_rate_bogie_1 = NaN at sample 40 is not finite"
    );
}

/// 30 m/s, braking to a stop at 10–20 s, standing 5 s, then up to 40 m/s
/// by 35 s and on: 1.4 km in 52 s.
fn with_a_stop(t: f64) -> f64 {
    match t {
        t if t < 10.0 => 30.0,
        t if t < 20.0 => 30.0 * (20.0 - t) / 10.0,
        t if t < 25.0 => 0.0,
        t if t < 35.0 => 40.0 * (t - 25.0) / 10.0,
        _ => 40.0,
    }
}

#[test]
fn the_coachs_line_on_a_pass_cut_out_of_a_ride_with_a_stop() {
    let rail = geometry(1500.0, 11);
    let (x0, seconds, cut) = (40.0, 52.0, 5000);
    let mut found = Vec::new();
    for (name, set) in sets().into_iter().skip(1) {
        let coach = coach_with(&set);
        let (positions, readings) = ride(&coach, &rail, x0, seconds, with_a_stop);
        // The pass begins 5 s into the ride, at 30 m/s.
        let positions = &positions[cut..];
        let series: Vec<&[f64]> = readings.iter().map(|r| &r[cut..]).collect();
        let pass = DescribedPass {
            dt: DT,
            x_lead: positions,
            readings: &series,
            noise: None,
            missing: None,
        };
        let p = smooth_described_pass(&coach, 0.5, kalman(Start::Detect), &pass, 0.0).unwrap();
        let (from, to) = (positions[0] + 30.0, positions[positions.len() - 1] - 30.0);
        let line = band_error_over(&rail, &p.x, &p.y, from, to);
        let first = band_error_over(&rail, &p.x, &p.y, positions[0] - 21.56, positions[0] + 50.0);
        eprintln!(
            "coach cut out of a ride with a stop, {name} sensors: line {line:.3} %, first 50 m {first:.3} %, entry {:?}",
            p.start
        );
        record(&format!("coach_ride_{name}_band"), format!("{line:.2} %"));
        record(&format!("coach_ride_{name}_first"), format!("{first:.2} %"));
        assert_eq!(p.start, Start::Stationary);
        found.push((line, first));
    }
    // Measured: with the bogies' sensors 0.32 % (the first 50 m 0.76 %),
    // with the axle boxes' too 1.03 % (0.60 %): at 40 m/s a 1 m wave is
    // 40 Hz, and the axle boxes read the wheelsets' hop on the contact,
    // which the 1 ms Newmark step resolves less well than the 0.1 ms truth.
    assert!(found[0].0 < 0.65 && found[0].1 < 1.4, "{found:?}");
    assert!(found[1].0 < 2.1 && found[1].1 < 1.2, "{found:?}");
}

/// The field's biases (0.05 m/s², 5e-4 rad/s, the signs alternating) on
/// the ride with a stop, the bogies' set: without bias states the line is
/// lost; with the CLI's bias prior the stop tells each sensor's bias from
/// a vertical curve.
#[test]
fn biased_sensors_on_a_ride_with_a_stop() {
    let rail = geometry(1500.0, 11);
    let (x0, seconds, cut) = (40.0, 52.0, 5000);
    let coach = coach_with(&sets()[1].1);
    let (positions, mut readings) = ride(&coach, &rail, x0, seconds, with_a_stop);
    for (i, (series, sensor)) in readings.iter_mut().zip(&coach.sensors).enumerate() {
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        let b = if sensor.name().starts_with("pitch_rate") {
            5e-4
        } else {
            0.05
        };
        for v in series.iter_mut() {
            *v += sign * b;
        }
    }
    let positions = &positions[cut..];
    let series: Vec<&[f64]> = readings.iter().map(|r| &r[cut..]).collect();
    let pass = DescribedPass {
        dt: DT,
        x_lead: positions,
        readings: &series,
        noise: None,
        missing: None,
    };
    let (from, to) = (positions[0] + 30.0, positions[positions.len() - 1] - 30.0);
    let truth: Vec<f64> = coach
        .sensors
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sign * if s.name().starts_with("pitch_rate") {
                5e-4
            } else {
                0.05
            }
        })
        .collect();
    let mut found = Vec::new();
    for modelled in [false, true] {
        let k = KalmanParams {
            bias: if modelled {
                BIAS_PRIOR
            } else {
                BiasPrior::default()
            },
            ..kalman(Start::Detect)
        };
        let p = smooth_described_pass(&coach, 0.5, k, &pass, 0.0).unwrap();
        let line = band_error_over(&rail, &p.x, &p.y, from, to);
        eprintln!("coach, biased bogie sensors, ride with a stop, bias states {modelled}: line {line:.3} %, entry {:?}, biases {:?}", p.start, p.biases);
        found.push((line, p.biases));
    }
    record("coach_biased_unmodelled", format!("{:.0} %", found[0].0));
    record("coach_biased_band", format!("{:.2} %", found[1].0));
    // Measured: 105 % without bias states; 0.31 % with them, each bias
    // within 6.3e-5 m/s² and 3.4e-6 rad/s of the truth.
    assert!(found[0].0 > 50.0, "{found:?}");
    assert!(found[1].0 < 0.62, "{found:?}");
    for ((b, t), s) in found[1].1.iter().zip(&truth).zip(&coach.sensors) {
        let bound = if s.name().starts_with("pitch_rate") {
            7e-6
        } else {
            1.3e-4
        };
        assert!((b - t).abs() < bound, "{}: {b} against {t}", s.name());
    }
}
