//! Passes over a real road the way fleets record them: the half-car rides
//! a public 544 m profiler record (tests/data/profile_1.y) with 20
//! internal steps per 1 ms sensor period, and the recorder starts while it
//! is driving (the first seconds of the ride are cut off), at constant and
//! varying speed, with noisy biased sensors. Errors are the 1–30 m band
//! RMS of the estimate's error against the true profile, in % of the true
//! profile's band RMS, over the whole pass and per 50 m window; a cubic is
//! removed from the error first (a constant bias is a vertical curve, a
//! parabola of profile: unobservable).

use driveby_core::assess::condition::road_condition;
use driveby_core::estimate::kalman::{
    bias_uncertainty, smooth_profile_pass, smooth_rigid_pass, BiasPrior, KalmanParams,
    RigidOptions, RigidPass, Start,
};
use driveby_core::profile::road::Profile;
use driveby_core::signal::band::{band_pass, remove_polynomial, resample, rms, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{FinePass, Measured, Sensors, SpeedProfile, Truth};
use measured::record;

const DT: f64 = 1e-3;
const SUBSTEPS: usize = 20;
const PARAMS: HalfCarParams = HalfCarParams::ROAD;
const GRID: f64 = 0.02;
const BIAS_PRIOR: BiasPrior = BiasPrior {
    acc_std: 0.1,
    pitch_rate_std: 1e-3,
    acc_walk: 0.0,
    pitch_rate_walk: 0.0,
};

/// The real record, from x = 0, its first elevation subtracted.
fn real_road() -> Profile {
    let text = include_str!("data/profile_1.y");
    let y: Vec<f64> = text.lines().map(|l| l.trim().parse().unwrap()).collect();
    let x = (0..y.len()).map(|i| 0.25 * i as f64).collect();
    let y0 = y[0];
    Profile::new(x, y.iter().map(|v| v - y0).collect()).unwrap()
}

/// A ride from rest at wheelbase + 1 m; `cut` s of it dropped at the start.
fn ride(road: &Profile, speed: &SpeedProfile, duration: f64, cut: f64) -> Measured {
    recorded_ride(road, speed, duration, cut, 0.0, DT)
}

/// [`ride`] with the accelerometer `offset` m ahead of the centre of
/// gravity: it reads ü_s + e θ̈_s (θ̈ by central differences of the fine
/// truth's pitch rate), sampled every `dt` s (the truth at 50 µs steps:
/// 20 a sample at 1 kHz).
fn recorded_ride(
    road: &Profile,
    speed: &SpeedProfile,
    duration: f64,
    cut: f64,
    offset: f64,
    dt: f64,
) -> Measured {
    let substeps = (dt / DT * SUBSTEPS as f64).round() as usize;
    let truth = Truth {
        params: PARAMS,
        profile: road,
        speed,
        x_start: PARAMS.wheelbase() + 1.0,
        duration,
        dt,
        substeps,
    }
    .run()
    .unwrap();
    let h = dt / substeps as f64;
    let n = truth.pitch_rate.len();
    let truth = FinePass {
        acc_s: (0..n)
            .map(|k| {
                let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                let pitch_acc = (truth.pitch_rate[b] - truth.pitch_rate[a]) / ((b - a) as f64 * h);
                truth.acc_s[k] + offset * pitch_acc
            })
            .collect(),
        ..truth
    };
    let sensors = Sensors::noisy_biased(5);
    let m = sensors.measure(&truth, dt).unwrap();
    let k0 = (cut / dt).round() as usize;
    let t0 = m.t[k0];
    Measured {
        t: m.t[k0..].iter().map(|t| t - t0).collect(),
        x_front: m.x_front[k0..].to_vec(),
        acc_s: m.acc_s[k0..].to_vec(),
        pitch_rate: m.pitch_rate[k0..].to_vec(),
        y_true: m.y_true[k0..].to_vec(),
    }
}

fn kalman(start: Start) -> KalmanParams {
    kalman_at(start, 0.0)
}

fn kalman_at(start: Start, sensor_offset: f64) -> KalmanParams {
    KalmanParams {
        sensor_offset,
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        bias: BIAS_PRIOR,
        start,
        ..KalmanParams::default()
    }
}

/// The front axle's profile of the joint (rigid-road) smoother, and the
/// entry prior it used.
fn joint(m: &Measured, start: Start) -> (Vec<f64>, Start) {
    joint_with(m, kalman(start))
}

/// The joint smoother's view of a ride: its samples at the sample period
/// (the recorded times are its multiples).
fn rigid(m: &Measured) -> RigidPass<'_> {
    RigidPass {
        dt: m.t[1] - m.t[0],
        x_front: &m.x_front,
        acc_s: &m.acc_s,
        pitch_rate: &m.pitch_rate,
    }
}

fn joint_with(m: &Measured, kalman: KalmanParams) -> (Vec<f64>, Start) {
    let pass = rigid(m);
    let est = smooth_rigid_pass(PARAMS, 0.5, kalman, &pass, 0.0, RigidOptions::default()).unwrap();
    (est.axles.iter().map(|a| a.0).collect(), est.start)
}

/// The front axle's profile of the per-axle smoother.
fn per_axle(m: &Measured, start: Start) -> Vec<f64> {
    smooth_profile_pass(
        PARAMS,
        0.5,
        kalman(start),
        &m.t,
        &m.x_front,
        &m.acc_s,
        &m.pitch_rate,
        (0.0, 0.0),
        false,
    )
    .unwrap()
    .iter()
    .map(|s| s.smoothed.0)
    .collect()
}

/// Band error (%) over the whole pass and per 50 m window.
fn errors(road: &Profile, m: &Measured, est: &[f64]) -> (f64, Vec<f64>) {
    let truth: Vec<f64> = m
        .x_front
        .iter()
        .map(|x| road.elevation(*x).unwrap())
        .collect();
    let err: Vec<f64> = est.iter().zip(&truth).map(|(e, t)| e - t).collect();
    let e = band_pass(
        &remove_polynomial(&resample(&m.x_front, &err, GRID).unwrap(), 3),
        GRID,
        BAND.0,
        BAND.1,
    )
    .unwrap();
    let t = band_pass(
        &resample(&m.x_front, &truth, GRID).unwrap(),
        GRID,
        BAND.0,
        BAND.1,
    )
    .unwrap();
    let per = (50.0 / GRID).round() as usize;
    let windows = (0..e.len() / per)
        .map(|w| {
            let r = w * per..(w + 1) * per;
            100.0 * rms(&e[r.clone()]) / rms(&t[r])
        })
        .collect();
    (100.0 * rms(&e) / rms(&t), windows)
}

/// The IRI of each 100 m section of the estimate and of the truth, on
/// the output grid: the largest relative difference.
fn iri_error(road: &Profile, m: &Measured, est: &[f64]) -> f64 {
    let grid: Vec<f64> = {
        let (a, b) = (m.x_front[0], m.x_front[m.x_front.len() - 1]);
        let n = ((b - a) / GRID).floor() as usize + 1;
        (0..n).map(|i| a + i as f64 * GRID).collect()
    };
    let e = resample(&m.x_front, est, GRID).unwrap();
    let t: Vec<f64> = grid.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let ours = road_condition(&grid, &e, 100.0).unwrap();
    let truth = road_condition(&grid, &t, 100.0).unwrap();
    ours.iter()
        .zip(&truth)
        .map(|(a, b)| (a.iri / b.iri - 1.0).abs())
        .fold(0.0, f64::max)
}

/// One pass through the joint smoother with `start`: the whole pass's
/// band error, its first 50 m window's, the largest interior window's
/// (neither end), and the worst 100 m section's IRI error (all %).
fn judged(road: &Profile, m: &Measured, start: Start, name: &str) -> [f64; 4] {
    judged_as(road, m, start, name).0
}

/// [`judged`], and the entry prior the smoother used.
fn judged_as(road: &Profile, m: &Measured, start: Start, name: &str) -> ([f64; 4], Start) {
    let (est, used) = joint(m, start);
    let (all, w) = errors(road, m, &est);
    let interior = w[1..w.len() - 1].iter().copied().fold(0.0, f64::max);
    let iri = 100.0 * iri_error(road, m, &est);
    eprintln!(
        "{name}, joint smoother, {start:?} ({used:?}): whole {all:.2} %, first 50 m {:.2} %, interior up to {interior:.2} %, 100 m IRI within {iri:.2} %; windows {:?}",
        w[0],
        w.iter().map(|v| format!("{v:.1}")).collect::<Vec<_>>()
    );
    ([all, w[0], interior, iri], used)
}

fn constant() -> SpeedProfile {
    SpeedProfile::constant(20.0).unwrap()
}

/// 12 → 24 → 15 m/s over 25 s (470 m).
fn varying() -> SpeedProfile {
    SpeedProfile::new(vec![0.0, 12.0, 25.0], vec![12.0, 24.0, 15.0]).unwrap()
}

#[test]
fn a_pass_from_rest_keeps_its_accuracy_under_the_detected_prior() {
    let road = real_road();
    let m = ride(&road, &constant(), 25.0, 0.0);
    let rest = judged(&road, &m, Start::Rest, "from rest, 20 m/s");
    let stationary = judged(&road, &m, Start::Stationary, "from rest, 20 m/s");
    // The record starts on a 1.4 % grade, which the rest prior's random
    // walk explains worse than the stationary prior's free entry: the
    // first 2 s are the more likely under the latter (the CLI's field
    // pass, on a generated road, keeps rest: `driveby/tests/recorded.rs`).
    let (detected, chose) = judged_as(&road, &m, Start::Detect, "from rest, 20 m/s");
    assert_eq!(chose, Start::Stationary);
    assert_eq!(detected, stationary);
    record("real_rest_rest", format!("{:.2} %", rest[0]));
    record("real_rest_stationary", format!("{:.2} %", stationary[0]));
    record(
        "real_rest_stationary_iri",
        format!("{:.2} %", stationary[3]),
    );
    // Measured 0.37 % at rest, 0.40 % stationary; first 50 m 0.18 %.
    assert!(stationary[0] < 0.8 && stationary[1] < 0.4, "{stationary:?}");
    assert!(stationary[0] < 1.2 * rest[0], "{stationary:?} {rest:?}");
    // 100 m IRI within 0.17 % either way.
    assert!(stationary[3] < 0.4, "{stationary:?}");
}

#[test]
fn a_recording_that_starts_standing_enters_at_rest() {
    // Standing for 3 s, then pulling away at 4 m/s² to 20 m/s: the first
    // 2 s, where the entry is decided, have no travel and no profile to be
    // likely under either prior (this was an error: "travel = 0").
    let road = real_road();
    let speed = SpeedProfile::new(vec![0.0, 3.0, 8.0], vec![0.0, 0.0, 20.0]).unwrap();
    let m = ride(&road, &speed, 25.0, 0.0);
    let (est, chose) = joint(&m, Start::Detect);
    assert_eq!(chose, Start::Rest);
    let (mm, e) = moving(&m, &est);
    let (all, _) = errors(&road, &mm, &e);
    eprintln!("standing 3 s, then 20 m/s: band error {all:.2} %");
    // Measured 0.39 %.
    assert!(all < 1.0, "{all}");
}

#[test]
fn a_pass_cut_out_of_a_ride_is_detected_and_gets_the_stationary_prior() {
    let road = real_road();
    let m = ride(&road, &constant(), 25.0, 5.0);
    let rest = judged(&road, &m, Start::Rest, "cut out of a ride, 20 m/s");
    let stationary = judged(&road, &m, Start::Stationary, "cut out of a ride, 20 m/s");
    record(
        "real_cut_rest",
        format!("{:.1} % (first 50 m {:.0} %)", rest[0], rest[1]),
    );
    record(
        "real_cut_stationary",
        format!("{:.2} % (first 50 m {:.2} %)", stationary[0], stationary[1]),
    );
    record("real_cut_stationary_iri", format!("{:.2} %", stationary[3]));
    // Measured: rest 17.7 % (45 % in the first 50 m), stationary 0.55 %
    // (0.44 %, interior up to 0.77 %).
    assert!(rest[1] > 20.0, "the rest prior is wrong here: {rest:?}");
    assert!(stationary[0] < 1.1 && stationary[1] < 0.9, "{stationary:?}");
    assert!(stationary[1] < 2.0 * stationary[2], "{stationary:?}");
    // 100 m IRI within 0.17 % (38 % at rest).
    assert!(stationary[3] < 0.4, "{stationary:?}");
}

#[test]
fn a_pass_cut_out_of_a_ride_at_varying_speed() {
    let road = real_road();
    let m = ride(&road, &varying(), 25.0, 5.0);
    let rest = judged(&road, &m, Start::Rest, "cut out of a ride, 12-24-15 m/s");
    let stationary = judged(
        &road,
        &m,
        Start::Stationary,
        "cut out of a ride, 12-24-15 m/s",
    );
    record(
        "real_vary_rest",
        format!("{:.1} % (first 50 m {:.1} %)", rest[0], rest[1]),
    );
    record(
        "real_vary_stationary",
        format!(
            "{:.2} % (first 50 m {:.1} %, interior up to {:.1} %)",
            stationary[0], stationary[1], stationary[2]
        ),
    );
    record(
        "real_vary_stationary_iri",
        format!("{:.2} %", stationary[3]),
    );
    // Measured: rest 3.8 % (8.7 % first), stationary 2.2 % (4.3 % first,
    // interior up to 2.2 %).
    assert!(stationary[0] < 4.4 && stationary[1] < 8.6, "{stationary:?}");
    assert!(stationary[1] < rest[1], "{stationary:?} {rest:?}");
    // 100 m IRI within 0.25 % (5.3 % at rest).
    assert!(stationary[3] < 0.5, "{stationary:?}");
}

#[test]
fn the_per_axle_smoother_at_varying_speed_keeps_the_rest_prior() {
    // Why a track (the per-axle smoother) keeps the rest prior by default:
    // with bias states, a free entry trades the biases against the start
    // at varying speed, on the whole pass.
    let road = real_road();
    let m = ride(&road, &varying(), 25.0, 5.0);
    let mut out = Vec::new();
    for start in [Start::Rest, Start::Stationary] {
        let (all, w) = errors(&road, &m, &per_axle(&m, start));
        eprintln!("cut out of a ride, 12-24-15 m/s, per-axle smoother, {start:?}: whole {all:.2} %, first 50 m {:.2} %", w[0]);
        out.push(all);
    }
    record(
        "real_vary_per_axle",
        format!("{:.1} % / {:.1} %", out[0], out[1]),
    );
    // Measured 3.1 % at rest, 9.8 % stationary.
    assert!(out[0] < 6.2 && out[1] > 1.5 * out[0], "{out:?}");
    // At constant speed the stationary entry helps it (when asked for).
    let m = ride(&road, &constant(), 25.0, 5.0);
    let (rest, _) = errors(&road, &m, &per_axle(&m, Start::Rest));
    let (stationary, _) = errors(&road, &m, &per_axle(&m, Start::Stationary));
    eprintln!(
        "cut out of a ride, 20 m/s, per-axle smoother: rest {rest:.2} %, stationary {stationary:.2} %"
    );
    record(
        "real_cut_per_axle",
        format!("{rest:.1} → {stationary:.1} %"),
    );
    // Measured 3.0 → 2.3 %.
    assert!(stationary < rest && stationary < 4.6, "{rest} {stationary}");
}

#[test]
fn an_accelerometer_away_from_the_centre_of_gravity() {
    // 1.2 m ahead of it (a floor-mounted logger), a pass cut out of a ride.
    let road = real_road();
    let m = recorded_ride(&road, &constant(), 25.0, 5.0, 1.2, DT);
    let mut out = Vec::new();
    for assumed in [1.2, 0.0] {
        let (est, _) = joint_with(&m, kalman_at(Start::Detect, assumed));
        let (all, w) = errors(&road, &m, &est);
        eprintln!(
            "accelerometer 1.2 m ahead, taken at {assumed} m: whole {all:.2} %, first 50 m {:.2} %",
            w[0]
        );
        out.push(all);
    }
    record("real_offset", format!("{:.2} % / {:.0} %", out[0], out[1]));
    // Measured 0.69 % taken where it is (0.55 % for one at the centre of
    // gravity), 11 % taken at the centre.
    assert!(out[0] < 1.4, "{out:?}");
    assert!(out[1] > 5.0 * out[0], "{out:?}");
}

#[test]
fn sample_rates_from_100_hz_to_2_khz() {
    // A pass cut out of a ride at 20 m/s, recorded at each rate (the truth
    // at 50 µs steps, the joint smoother with the default entry).
    let road = real_road();
    let speed = constant();
    let (mut shown, mut errs) = (Vec::new(), Vec::new());
    for rate in [100.0, 500.0, 1000.0, 2000.0] {
        let m = recorded_ride(&road, &speed, 25.0, 5.0, 0.0, 1.0 / rate);
        let (y, start) = joint(&m, Start::Detect);
        let (all, w) = errors(&road, &m, &y);
        eprintln!(
            "{rate} Hz: whole {all:.2} %, first 50 m {:.2} % ({start:?})",
            w[0]
        );
        shown.push(format!("{rate:.0} Hz {all:.2} %"));
        errs.push(all);
    }
    record("real_rates", shown.join(", "));
    // Measured 3.45, 0.76, 0.55, 0.35 %: at 100 Hz the 0.2 m spacing holds
    // the band's 1 m waves in 5 samples, and the model's 10 ms Newmark step
    // is coarse against the wheel hop.
    for (e, bar) in errs.iter().zip([6.9, 1.5, 1.1, 0.7]) {
        assert!(*e < bar, "{errs:?}");
    }
}

/// A bus's ride: 20 m/s, braking at 5 m/s² to a standstill, 8 s
/// standing, pulling away at 3 m/s² to 15 m/s (427 m in 37 s).
fn with_a_stop() -> SpeedProfile {
    SpeedProfile::new(
        vec![0.0, 10.0, 14.0, 22.0, 27.0],
        vec![20.0, 20.0, 0.0, 0.0, 15.0],
    )
    .unwrap()
}

/// The samples of `m` (and of an estimate on them) where the car has
/// moved on since the previous one: the profile as a function of x.
fn moving(m: &Measured, est: &[f64]) -> (Measured, Vec<f64>) {
    let keep: Vec<usize> = (0..m.t.len())
        .filter(|&k| k == 0 || m.x_front[k] > m.x_front[k - 1])
        .collect();
    (m.samples(&keep), keep.iter().map(|&k| est[k]).collect())
}

#[test]
fn a_ride_that_stops_and_pulls_away() {
    let road = real_road();
    let m = ride(&road, &with_a_stop(), 37.0, 5.0);
    let standing = m.x_front.windows(2).filter(|w| w[1] == w[0]).count();
    assert!(standing > 7000, "{standing} samples standing");
    let mut out = Vec::new();
    for (name, est) in [
        ("joint smoother, default entry", joint(&m, Start::Detect).0),
        ("per-axle smoother", per_axle(&m, Start::Rest)),
    ] {
        // Under a standing car the profile does not move on: exactly in
        // the joint smoother (its line keeps the point); in the per-axle
        // one (its state is the profile under the axle) to the round-off
        // of its RTS gain P_f Aᵀ P_p⁻¹, which is A⁻¹ only up to the
        // predicted covariance's conditioning: measured 2.1e-10 m over the
        // 8000 samples, against a band RMS of millimetres.
        let stop = m.x_front.windows(2).position(|w| w[1] == w[0]).unwrap();
        let still = (stop..stop + standing)
            .map(|k| (est[k] - est[stop]).abs())
            .fold(0.0, f64::max);
        assert!(still <= 1e-9, "{name}: {still:e}");
        let (mm, e) = moving(&m, &est);
        let (all, w) = errors(&road, &mm, &e);
        let iri = 100.0 * iri_error(&road, &mm, &e);
        eprintln!(
            "a stop of 8 s at {:.0} m, {name}: whole {all:.2} %, 100 m IRI within {iri:.2} %; windows {:?}",
            m.x_front[stop],
            w.iter().map(|v| format!("{v:.1}")).collect::<Vec<_>>()
        );
        out.push((all, w, iri));
    }
    let (joint_all, joint_w, joint_iri) = &out[0];
    let worst = joint_w.iter().copied().fold(0.0, f64::max);
    // A crawl instead: 8 s at 2 m/s (a queue), the line thinned to a
    // point every half median step.
    let crawl = SpeedProfile::new(
        vec![0.0, 10.0, 14.0, 22.0, 27.0],
        vec![20.0, 20.0, 2.0, 2.0, 15.0],
    )
    .unwrap();
    let c = ride(&road, &crawl, 30.0, 5.0);
    let (crawl_all, crawl_w) = errors(&road, &c, &joint(&c, Start::Detect).0);
    eprintln!(
        "a crawl of 8 s at 2 m/s, joint smoother: whole {crawl_all:.2} %; windows {:?}",
        crawl_w
            .iter()
            .map(|v| format!("{v:.1}"))
            .collect::<Vec<_>>()
    );
    record(
        "real_stop",
        format!("{joint_all:.2} % (no 50 m window over {worst:.1} %), 100 m IRI within {joint_iri:.2} %"),
    );
    record("real_crawl", format!("{crawl_all:.2} %"));
    record("real_stop_per_axle", format!("{:.0} %", out[1].0));
    // Measured: joint 0.44 % (no 50 m window over 0.6 %), 100 m IRI within
    // 0.05 %; the crawl 2.43 % (windows up to 0.9 %). The targets of a
    // pass: whole ≤ 3 %, every 100 m IRI within 2 %.
    assert!(*joint_all < 0.9 && worst < 1.2, "{joint_all} {joint_w:?}");
    assert!(*joint_iri < 0.1, "{joint_iri}");
    assert!(
        crawl_all < 4.9 && crawl_w.iter().all(|w| *w < 1.8),
        "{crawl_w:?}"
    );
    // A known limit, in docs/estimate.md: the per-axle smoother (the track's
    // default) does not hold through braking at 5 m/s², stop or not
    // (measured 52 % with the stop; braking to 8 m/s 30 %, to a 2 m/s
    // crawl 231 %; the stationary entry 8.6, 11, 35 %). Its bar only
    // catches it getting worse.
    assert!(out[1].0 < 104.0, "{:?}", out[1]);
}

/// The biases as `estimate` reports them, on passes over the real record
/// whose sensors carry 0.05 m/s² and 5e-4 rad/s: at constant speed a
/// constant bias is a vertical curve (unobservable), so the smoother's own
/// posterior misses the truth by tens of its standard deviations; with
/// the vertical curve's part the truth is within 3 of them on every pass,
/// and only the pass with a stop is reported separable.
#[test]
fn the_biases_are_reported_with_their_uncertainty() {
    let road = real_road();
    let truth = (0.05, 5e-4);
    let passes = [
        (
            "from rest, 20 m/s",
            ride(&road, &constant(), 25.0, 0.0),
            20.0,
        ),
        (
            "cut out of a ride, 20 m/s",
            ride(&road, &constant(), 25.0, 5.0),
            20.0,
        ),
        (
            "12 -> 24 -> 15 m/s",
            ride(&road, &varying(), 25.0, 5.0),
            0.0,
        ),
        (
            "with an 8 s stop",
            ride(&road, &with_a_stop(), 37.0, 5.0),
            0.0,
        ),
    ];
    for (key, (name, m, constant_speed)) in ["rest", "cut", "varying", "stop"].iter().zip(&passes) {
        let pass = rigid(m);
        let options = RigidOptions {
            with_std: true,
            ..RigidOptions::default()
        };
        let k = kalman(Start::Detect);
        let found = smooth_rigid_pass(PARAMS, 0.5, k, &pass, 0.0, options).unwrap();
        let u = bias_uncertainty(PARAMS, 0.5, k, &pass, &found)
            .unwrap()
            .unwrap();
        let mut line = Vec::new();
        for (b, truth, unit) in [(u.acc, truth.0, "m/s2"), (u.pitch_rate, truth.1, "rad/s")] {
            let z = (b.value - truth) / b.std;
            let z_smoother = (b.value - truth) / b.smoother_std;
            eprintln!(
                "{name}: {:.4e} +- {:.2e} {unit} (smoother alone +- {:.2e}: {z_smoother:.0} sigma off; curve gain {:.3}), {z:.2} sigma off, separable {}",
                b.value, b.std, b.smoother_std, b.curve_gain, b.separable
            );
            // Measured |z| 0.23-0.88 on every pass and sensor.
            assert!(z.abs() < 3.0, "{name} {unit}: {z}");
            line.push(format!(
                "{:.3e} ± {:.1e} ({:+.0} %){}",
                b.value,
                b.std,
                100.0 * (b.value / truth - 1.0),
                if b.separable { "" } else { ", not separable" }
            ));
            if *key == "stop" {
                assert!(b.separable, "{name} {unit}");
            } else {
                assert!(!b.separable, "{name} {unit}");
            }
            if *constant_speed > 0.0 {
                // At constant speed a curve κ is the biases κ v², κ v:
                // measured 399.95 and 19.998 at 20 m/s (1.2e-4 under).
                let v = *constant_speed;
                let full = if unit == "m/s2" { v * v } else { v };
                assert!(
                    (b.curve_gain / full - 1.0).abs() < 1e-3,
                    "{name}: {}",
                    b.curve_gain
                );
                // The smoother alone: 49-76 of its standard deviations off
                // (35-39 at varying speed, 3-7 with the stop).
                assert!(z_smoother.abs() > 10.0, "{name}: {z_smoother}");
            }
        }
        record(&format!("bias_{key}_acc"), &line[0]);
        record(&format!("bias_{key}_rate"), &line[1]);
    }
}
