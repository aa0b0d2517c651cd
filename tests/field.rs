//! Estimators on data their own model did not make: the half-car ridden
//! over the road with 20 internal steps per 1 ms sensor period, sampled by
//! a sensor model (noise, bias), at constant and variable speed. Errors
//! are the band RMS (1–30 m) of the estimate against the true profile, in
//! % of the true profile's band RMS.

use driveby_core::estimate::inverse::estimate_profile;
use driveby_core::estimate::kalman::{
    smooth_profile_pass, smooth_rigid_pass, BiasPrior, KalmanParams, RigidOptions, RigidPass,
};
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{Measured, Sensor, Sensors, SpeedProfile, Truth};
use measured::{record, sci};

const DT: f64 = 1e-3;
const SUBSTEPS: usize = 20;
const PARAMS: HalfCarParams = HalfCarParams::ROAD;

fn road() -> Profile {
    RoadSpec {
        length: 130.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap()
}

/// 20 m/s for 5 s, or 10 → 25 → 12 m/s over 6 s (108 m).
fn speed(variable: bool) -> (SpeedProfile, f64) {
    if variable {
        (
            SpeedProfile::new(vec![0.0, 3.0, 6.0], vec![10.0, 25.0, 12.0]).unwrap(),
            6.0,
        )
    } else {
        (SpeedProfile::constant(20.0).unwrap(), 5.0)
    }
}

fn sensors(noise: (f64, f64), bias: (f64, f64)) -> Sensors {
    Sensors {
        acc: Sensor {
            noise: noise.0,
            bias: bias.0,
            ..Sensor::default()
        },
        pitch_rate: Sensor {
            noise: noise.1,
            bias: bias.1,
            ..Sensor::default()
        },
        seed: 21,
    }
}

fn pass(road: &Profile, variable: bool, s: Sensors) -> Measured {
    let (speed, duration) = speed(variable);
    let truth = Truth {
        params: PARAMS,
        profile: road,
        speed: &speed,
        x_start: PARAMS.wheelbase() + 1.0,
        duration,
        dt: DT,
        substeps: SUBSTEPS,
    }
    .run()
    .unwrap();
    s.measure(&truth, DT).unwrap()
}

/// Band error of the front axle's estimate, % of the band RMS.
fn front_error(road: &Profile, x: &[f64], y: &[f64]) -> f64 {
    let truth: Vec<f64> = x.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let (e, t) = band_error(x, y, &truth, 0.02, BAND).unwrap();
    100.0 * e / t
}

fn kalman(noise: (f64, f64)) -> KalmanParams {
    KalmanParams {
        noise_acc: noise.0.max(1e-4),
        noise_pitch_rate: noise.1.max(1e-6),
        ..KalmanParams::default()
    }
}

fn with_bias(k: KalmanParams, bias: BiasPrior) -> KalmanParams {
    KalmanParams { bias, ..k }
}

/// The joint smoother's band error on its own profile points (those under
/// the front axle during the pass).
fn joint(road: &Profile, m: &Measured, noise: (f64, f64), bias: BiasPrior) -> (f64, (f64, f64)) {
    let rp = RigidPass {
        dt: DT,
        x_front: &m.x_front,
        acc_s: &m.acc_s,
        pitch_rate: &m.pitch_rate,
    };
    let options = RigidOptions::default();
    let k = with_bias(kalman(noise), bias);
    let est = smooth_rigid_pass(PARAMS, 0.5, k, &rp, 0.0, options).unwrap();
    let ys: Vec<f64> = est.axles.iter().map(|a| a.0).collect();
    (front_error(road, &m.x_front, &ys), est.bias)
}

fn per_axle(road: &Profile, m: &Measured, noise: (f64, f64), bias: BiasPrior) -> f64 {
    let est = smooth_profile_pass(
        PARAMS,
        0.5,
        with_bias(kalman(noise), bias),
        &m.t,
        &m.x_front,
        &m.acc_s,
        &m.pitch_rate,
        (0.0, 0.0),
        false,
    )
    .unwrap();
    let ys: Vec<f64> = est.iter().map(|s| s.smoothed.0).collect();
    front_error(road, &m.x_front, &ys)
}

fn direct(road: &Profile, m: &Measured) -> (f64, f64) {
    let est = estimate_profile(PARAMS, 0.5, &m.t, &m.acc_s, &m.pitch_rate, m.y_true[0]).unwrap();
    let ys: Vec<f64> = est.iter().map(|a| a.0).collect();
    let max = ys
        .iter()
        .zip(&m.y_true)
        .map(|(e, t)| (e - t.0).abs())
        .fold(0.0, f64::max);
    (front_error(road, &m.x_front, &ys), max)
}

const BIAS: (f64, f64) = (0.05, 5e-4);
const BIAS_PRIOR: BiasPrior = BiasPrior {
    acc_std: 0.1,
    pitch_rate_std: 1e-3,
    acc_walk: 0.0,
    pitch_rate_walk: 0.0,
};

/// Prints a band error (%) and records it under `key` for the result tables.
fn report(key: &str, what: &str, value: f64, bar: f64) {
    eprintln!("{what}: {value:.3} % (bar {bar} %)");
    record(key, shown(value));
}

/// A percentage with three significant digits at most.
fn shown(p: f64) -> String {
    match p {
        p if p < 1.0 => format!("{p:.3} %"),
        p if p < 10.0 => format!("{p:.2} %"),
        p if p < 100.0 => format!("{p:.1} %"),
        p => format!("{p:.0} %"),
    }
}

#[test]
fn the_direct_method_fails_on_finer_truth_and_the_smoothers_do_not() {
    let road = road();
    let m = pass(&road, false, sensors((0.0, 0.0), (0.0, 0.0)));
    let (d, dmax) = direct(&road, &m);
    // The error is a sawtooth at half the sampling rate, growing along the
    // pass (the inverse's roots at -1 fed by the model mismatch): out of
    // the band, but 60 times the profile's band RMS at the end of the
    // record, where the band filter's mirror breaks its phase and leaks it
    // into the band. The mean of neighbouring samples cancels it.
    let est = estimate_profile(PARAMS, 0.5, &m.t, &m.acc_s, &m.pitch_rate, m.y_true[0]).unwrap();
    let mid = |v: Vec<f64>| -> Vec<f64> { v.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect() };
    let averaged = front_error(
        &road,
        &mid(m.x_front.clone()),
        &mid(est.iter().map(|a| a.0).collect()),
    );
    eprintln!(
        "direct on finer truth: max error {dmax:.3} m; band error {d:.2} % as it is (the sawtooth's leak), {averaged:.3} % after a two-sample mean"
    );
    record("field_direct_max", format!("{dmax:.3} m"));
    record("field_direct_band", shown(d));
    record("field_direct_mean", shown(averaged));
    // Measured 0.108 m, 12.8 %, 0.035 %.
    assert!(
        dmax > 0.05 && d > 6.0 && averaged < 0.07,
        "{dmax} {d} {averaged}"
    );
    // Measured 0.047 % and 0.052 %.
    let pa = per_axle(&road, &m, (0.0, 0.0), BiasPrior::default());
    report(
        "field_per_axle_noise_free",
        "per-axle smoother, noise-free, 20 m/s",
        pa,
        0.1,
    );
    assert!(pa < 0.1);
    let (j, _) = joint(&road, &m, (0.0, 0.0), BiasPrior::default());
    report(
        "field_joint_noise_free",
        "joint smoother, noise-free, 20 m/s",
        j,
        0.1,
    );
    assert!(j < 0.1);
}

#[test]
fn variable_speed_noise_free_and_noisy() {
    let road = road();
    let m = pass(&road, true, sensors((0.0, 0.0), (0.0, 0.0)));
    // Measured 0.065 %.
    let (j, _) = joint(&road, &m, (0.0, 0.0), BiasPrior::default());
    report(
        "field_joint_speed",
        "joint smoother, noise-free, 10 -> 25 -> 12 m/s",
        j,
        0.13,
    );
    assert!(j < 0.13);
    let noise = (0.001, 1e-5);
    let m = pass(&road, true, sensors(noise, (0.0, 0.0)));
    // Measured 0.37 %, per axle 0.85 %.
    let (j, _) = joint(&road, &m, noise, BiasPrior::default());
    report(
        "field_joint_speed_noise",
        "joint smoother, 0.001 m/s2 / 1e-5 rad/s, variable speed",
        j,
        0.75,
    );
    assert!(j < 0.75);
    let pa = per_axle(&road, &m, noise, BiasPrior::default());
    report(
        "field_per_axle_speed_noise",
        "per-axle smoother, the same",
        pa,
        1.7,
    );
    assert!(pa < 1.7);
}

#[test]
fn bias_states_absorb_a_constant_sensor_bias() {
    let road = road();
    let noise = (0.01, 1e-4);
    let m = pass(&road, false, sensors(noise, BIAS));
    // Measured 59 % without bias states, 2.3 % with; biases found
    // 0.0504 m/s2 and 5.2e-4 rad/s.
    let (plain, _) = joint(&road, &m, noise, BiasPrior::default());
    report(
        "field_joint_bias_plain",
        "joint smoother, noise 0.01 / 1e-4 and bias, no bias states",
        plain,
        30.0,
    );
    assert!(plain > 30.0);
    let (j, b) = joint(&road, &m, noise, BIAS_PRIOR);
    report("field_joint_bias", "the same with bias states", j, 4.6);
    eprintln!("biases found: {:.4} m/s2, {:.3e} rad/s", b.0, b.1);
    record("field_biases_found", format!("{:.4}, {}", b.0, sci(b.1, 3)));
    assert!(j < 4.6);
    assert!(
        (b.0 / BIAS.0 - 1.0).abs() < 0.05 && (b.1 / BIAS.1 - 1.0).abs() < 0.1,
        "{b:?}"
    );
}

#[test]
fn bias_at_variable_speed_within_the_targets() {
    let road = road();
    let noise = (0.01, 1e-4);
    let biased = pass(&road, true, sensors(noise, BIAS));
    let clean = pass(&road, true, sensors(noise, (0.0, 0.0)));
    // Measured 3.07 % with the bias, 2.20 % without it (no bias states):
    // 1.40 times. The targets: 5 %, and 1.5 times.
    let (j, _) = joint(&road, &biased, noise, BIAS_PRIOR);
    let (base, _) = joint(&road, &clean, noise, BiasPrior::default());
    report(
        "field_joint_bias_speed",
        "joint smoother with bias states, bias, variable speed",
        j,
        5.0,
    );
    report(
        "field_joint_speed_clean",
        "joint smoother, no bias, variable speed",
        base,
        4.4,
    );
    record("field_joint_bias_ratio", format!("{:.2}", j / base));
    assert!(j < 5.0 && base < 4.4);
    assert!(j / base < 1.5, "{}", j / base);
}

#[test]
fn the_posterior_standard_deviation_covers_the_error() {
    let road = road();
    let noise = (0.01, 1e-4);
    let m = pass(&road, true, sensors(noise, BIAS));
    let rp = RigidPass {
        dt: DT,
        x_front: &m.x_front,
        acc_s: &m.acc_s,
        pitch_rate: &m.pitch_rate,
    };
    let options = RigidOptions {
        with_std: true,
        ..RigidOptions::default()
    };
    let k = with_bias(kalman(noise), BIAS_PRIOR);
    let est = smooth_rigid_pass(PARAMS, 0.5, k, &rp, 0.0, options).unwrap();
    assert_eq!(est.y_std.len(), est.y.len());
    let z: Vec<f64> = est
        .x
        .iter()
        .zip(&est.y)
        .zip(&est.y_std)
        .map(|((x, y), s)| (y - road.elevation(*x).unwrap()) / s)
        .collect();
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    let (lo, hi) = est
        .y_std
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), s| (a.min(*s), b.max(*s)));
    eprintln!("error / posterior std: RMS {rms:.3}; std from {lo:.2e} to {hi:.2e} m");
    record("field_error_over_std", format!("{rms:.2}"));
    // Measured 0.34, the std 1.00-1.03 cm: the level is not observable, so
    // the prior's 1 cm on it dominates. The std covers the error (< 1) and
    // is not wildly pessimistic.
    assert!(rms > 0.17 && rms < 1.0, "{rms}");
}

#[test]
fn per_axle_bias_states_absorb_the_bias_too() {
    let road = road();
    let noise = (0.01, 1e-4);
    let m = pass(&road, false, sensors(noise, BIAS));
    let plain = per_axle(&road, &m, noise, BiasPrior::default());
    let biased = per_axle(&road, &m, noise, BIAS_PRIOR);
    let clean = per_axle(
        &road,
        &pass(&road, false, sensors(noise, (0.0, 0.0))),
        noise,
        BiasPrior::default(),
    );
    // Measured 221 %, 4.93 % and 4.91 % (1.004 times).
    report(
        "field_per_axle_bias_plain",
        "per-axle smoother, noise and bias, no bias states",
        plain,
        100.0,
    );
    report(
        "field_per_axle_bias",
        "the same with bias states",
        biased,
        9.8,
    );
    report(
        "field_per_axle_clean",
        "per-axle smoother, the same noise, no bias",
        clean,
        9.8,
    );
    record(
        "field_per_axle_bias_ratio",
        format!("{:.3}", biased / clean),
    );
    assert!(
        plain > 100.0 && biased < 9.8 && clean < 9.8,
        "{plain} {biased} {clean}"
    );
    assert!(biased < 1.5 * clean, "{biased} {clean}");
}

#[test]
fn fixed_lag_bias_states_absorb_the_bias() {
    // The streaming estimator (the FMU's) has only the data up to 2 s after
    // each point; its stitched output (each point the last one plus the
    // rise between them in the newest smoother) keeps the offline
    // smoother's shape all the same.
    use driveby_core::estimate::kalman::KalmanEstimator;
    let road = road();
    let noise = (0.01, 1e-4);
    let m = pass(&road, false, sensors(noise, BIAS));
    let fixed_lag = |bias: BiasPrior| -> f64 {
        let k = with_bias(kalman(noise), bias);
        let mut e = KalmanEstimator::new(PARAMS, 0.5, k, (0.0, 0.0), 2.0).unwrap();
        let mut lagged = vec![f64::NAN; m.t.len()];
        for i in 1..m.t.len() {
            let est = e.step(DT, m.acc_s[i], m.pitch_rate[i]).unwrap();
            lagged[(est.t_smooth / DT).round() as usize] = est.y_1_smooth;
        }
        let n = lagged.iter().take_while(|v| v.is_finite()).count();
        front_error(&road, &m.x_front[..n], &lagged[..n])
    };
    let (plain, biased) = (fixed_lag(BiasPrior::default()), fixed_lag(BIAS_PRIOR));
    // Measured 155 % and 7.3 % (the offline smoother: 221 % and 4.9 %;
    // the unstitched output: 149 % and 26 %).
    report(
        "field_lag_bias_plain",
        "fixed lag 2 s, noise and bias, no bias states",
        plain,
        75.0,
    );
    report("field_lag_bias", "the same with bias states", biased, 14.5);
    assert!(plain > 75.0 && biased < 14.5 && biased < plain / 10.0);
}
