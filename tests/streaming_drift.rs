//! The fixed-lag estimator (the ProfileEstimator FMU's Kalman mode) and the
//! offline per-axle smoother along a 1 km pass of the finer truth over an
//! ISO 8608 class A road, in 50 m windows. Errors are the 1–30 m band RMS
//! of the error in each window (a cubic removed) over the truth's there,
//! in %. The fixed lag's output is stitched (each point the previous one
//! plus the rise between them in the newest smoother): taken from each
//! newest smoother as it is, it lost accuracy along a noisy pass (7.5 %
//! in the first 50 m, 20–107 % after 150 m) where the offline smoother
//! does not.

use driveby_core::estimate::kalman::{
    smooth_profile_pass, BiasPrior, KalmanEstimator, KalmanParams, Start,
};
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_pass, remove_polynomial, resample, rms, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{Measured, Sensor, Sensors, SpeedProfile, Truth};
use measured::record;

const PARAMS: HalfCarParams = HalfCarParams::ROAD;
const DT: f64 = 1e-3;
const LAG: f64 = 2.0;
/// The sensor-bias states of `driveby estimate`'s defaults.
const BIAS_STATES: BiasPrior = BiasPrior {
    acc_std: 0.1,
    pitch_rate_std: 1e-3,
    acc_walk: 0.0,
    pitch_rate_walk: 0.0,
};

fn windows(x: &[f64], est: &[f64], truth: &[f64]) -> Vec<f64> {
    let grid = 0.02;
    let e: Vec<f64> = est.iter().zip(truth).map(|(a, b)| a - b).collect();
    let e = resample(x, &e, grid).unwrap();
    let t = resample(x, truth, grid).unwrap();
    let per = (50.0 / grid) as usize;
    (0..e.len() / per)
        .map(|w| {
            let r = w * per..(w + 1) * per;
            let eb = band_pass(&remove_polynomial(&e[r.clone()], 3), grid, BAND.0, BAND.1).unwrap();
            let tb = band_pass(&t[r], grid, BAND.0, BAND.1).unwrap();
            100.0 * rms(&eb) / rms(&tb)
        })
        .collect()
}

fn pass(noise: (f64, f64), bias: (f64, f64)) -> Measured {
    let road = RoadSpec {
        length: 1100.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap();
    pass_over(&road, 52.0, noise, bias)
}

/// The public profiler record (tests/data/profile_1.y, 544 m at 0.25 m).
fn real_road() -> Profile {
    let y: Vec<f64> = include_str!("data/profile_1.y")
        .lines()
        .map(|l| l.trim().parse().unwrap())
        .collect();
    let x = (0..y.len()).map(|i| 0.25 * i as f64).collect();
    Profile::new(x, y.iter().map(|v| v - y[0]).collect()).unwrap()
}

/// A ride of `duration` s at 20 m/s over `road` from rest at wheelbase + 1 m.
fn pass_over(road: &Profile, duration: f64, noise: (f64, f64), bias: (f64, f64)) -> Measured {
    let speed = SpeedProfile::constant(20.0).unwrap();
    let truth = Truth {
        params: PARAMS,
        profile: road,
        speed: &speed,
        x_start: PARAMS.wheelbase() + 1.0,
        duration,
        dt: DT,
        substeps: 20,
    }
    .run()
    .unwrap();
    let sensor = |noise, bias| Sensor {
        noise,
        bias,
        ..Sensor::default()
    };
    Sensors {
        acc: sensor(noise.0, bias.0),
        pitch_rate: sensor(noise.1, bias.1),
        seed: 3,
    }
    .measure(&truth, DT)
    .unwrap()
}

/// Windows of the fixed-lag and of the lag-free output, the largest
/// difference of the lag-free output from the offline filter's, and the
/// offline smoother's windows.
fn stream(m: &Measured, kalman: KalmanParams) -> (Vec<f64>, Vec<f64>, f64, Vec<f64>) {
    let lag = LAG;
    let y_true: Vec<f64> = m.y_true.iter().map(|y| y.0).collect();
    let mut est = KalmanEstimator::new(PARAMS, 0.5, kalman, (0.0, 0.0), lag).unwrap();
    let mut lagged = vec![0.0; m.t.len()];
    let mut filtered = vec![0.0];
    for k in 1..m.t.len() {
        let e = est
            .step(m.t[k] - m.t[k - 1], m.acc_s[k], m.pitch_rate[k])
            .unwrap();
        filtered.push(e.y_1);
        lagged[(e.t_smooth / DT).round() as usize] = e.y_1_smooth;
    }
    let offline = smooth_profile_pass(
        PARAMS,
        0.5,
        kalman,
        &m.t,
        &m.x_front,
        &m.acc_s,
        &m.pitch_rate,
        (0.0, 0.0),
        false,
    )
    .unwrap();
    let smoothed: Vec<f64> = offline.iter().map(|s| s.smoothed.0).collect();
    let apart = offline
        .iter()
        .zip(&filtered)
        .skip(1)
        .map(|(o, f)| (o.filtered.0 - f).abs())
        .fold(0.0, f64::max);
    // The last lag's points have no smoothed value yet.
    let n = m.t.len() - (lag / DT) as usize - 1;
    (
        windows(&m.x_front[..n], &lagged[..n], &y_true[..n]),
        windows(&m.x_front, &filtered, &y_true),
        apart,
        windows(&m.x_front, &smoothed, &y_true),
    )
}

fn shown(w: &[f64]) -> Vec<String> {
    w.iter().map(|v| format!("{v:.2}")).collect()
}

#[test]
fn along_a_kilometre() {
    let kalman = KalmanParams {
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        speed: 20.0,
        ..KalmanParams::default()
    };
    let worst = |w: &[f64]| w.iter().copied().fold(0.0, f64::max);
    // Noise-free sensors: the fixed lag is the offline smoother's
    // accuracy in every window.
    let clean = pass((0.0, 0.0), (0.0, 0.0));
    let (lagged, _, apart, _) = stream(
        &clean,
        KalmanParams {
            noise_acc: 1e-4,
            noise_pitch_rate: 1e-6,
            ..kalman
        },
    );
    eprintln!("noise-free, fixed lag: {:?}", shown(&lagged));
    assert!(worst(&lagged) < 0.2, "{lagged:?}");
    assert!(apart < 1e-9, "{apart}");
    // Noisy sensors: the fixed lag holds the offline smoother's accuracy
    // over the kilometre; the lag-free output is the offline filter's
    // recursion, the causal filter's error at the newest point.
    let noisy = pass((0.01, 1e-4), (0.0, 0.0));
    let (lagged, filtered, apart, rts) = stream(&noisy, kalman);
    eprintln!("noisy, offline smoother: {:?}", shown(&rts));
    eprintln!("noisy, fixed lag: {:?}", shown(&lagged));
    eprintln!("noisy, lag-free: {:?}", shown(&filtered));
    // The same with biased sensors and the bias states.
    let biased = pass((0.01, 1e-4), (0.05, 5e-4));
    let with_bias = KalmanParams {
        bias: BIAS_STATES,
        ..kalman
    };
    let (lagged_b, _, _, rts_b) = stream(&biased, with_bias);
    eprintln!("biased, bias states, offline smoother: {:?}", shown(&rts_b));
    eprintln!("biased, bias states, fixed lag: {:?}", shown(&lagged_b));
    let range = |w: &[f64]| {
        format!(
            "{:.1}–{:.1} %",
            w.iter().copied().fold(f64::MAX, f64::min),
            worst(w)
        )
    };
    record(
        "stream_km",
        format!(
            "offline smoother {}; fixed lag {} ({:.1} % in the first 50 m); with a bias and the bias states {} (offline {}); lag-free {:.0} → up to {:.0} %",
            range(&rts),
            range(&lagged),
            lagged[0],
            range(&lagged_b),
            range(&rts_b),
            filtered[0],
            worst(&filtered)
        ),
    );
    // Measured: the offline smoother 2.9–7.7 %, the fixed lag 2.9–8.4 %
    // (7.6 % in the first 50 m), within 1.09× of the offline smoother's
    // window in every window.
    assert!(worst(&rts) < 2.0 * rts[0], "{rts:?}");
    assert!(worst(&lagged) < 2.0 * lagged[0], "{lagged:?}");
    for (l, r) in lagged.iter().zip(&rts) {
        assert!(*l < 1.2 * r, "{lagged:?} {rts:?}");
    }
    for (l, r) in lagged_b.iter().zip(&rts_b) {
        assert!(*l < 1.5 * r, "{lagged_b:?} {rts_b:?}");
    }
    assert!(worst(&lagged_b) < 2.0 * lagged_b[0], "{lagged_b:?}");
    assert!(apart < 1e-9, "{apart}");
}

#[test]
fn over_the_real_road_with_a_bias() {
    // The profiler record with biased noisy sensors, the bias states on.
    let m = pass_over(&real_road(), 26.0, (0.01, 1e-4), (0.05, 5e-4));
    let kalman = KalmanParams {
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        speed: 20.0,
        bias: BIAS_STATES,
        ..KalmanParams::default()
    };
    let (lagged, _, _, rts) = stream(&m, kalman);
    eprintln!("real road, biased, offline smoother: {:?}", shown(&rts));
    eprintln!("real road, biased, fixed lag: {:?}", shown(&lagged));
    let worst = |w: &[f64]| w.iter().copied().fold(0.0, f64::max);
    record(
        "stream_real",
        format!(
            "{:.1} % in the first 50 m, {:.1} and {:.1} % in the next two while the bias is learnt, then no window over {:.1} %",
            lagged[0],
            lagged[1],
            lagged[2],
            worst(&lagged[3..])
        ),
    );
    // Measured 2.6 %, then 6.4 and 12.5 % (the offline smoother 2.2 and
    // 2.4 %: it knows the bias from the whole pass), then 1.8-4.4 %. Not
    // within 2x the first while the bias is learnt (the first 7 s); after
    // it within 1.7x of the offline smoother's window.
    assert!(worst(&lagged) < 25.0, "{lagged:?}");
    assert!(worst(&lagged[3..]) <= 2.0 * lagged[0], "{lagged:?}");
    for (l, r) in lagged[3..].iter().zip(&rts[3..]) {
        assert!(*l < 3.0 * r, "{lagged:?} {rts:?}");
    }
}

/// The fixed lag's output per sample and the entry it ended with.
fn lagged_series(m: &Measured, kalman: KalmanParams) -> (Vec<f64>, Start) {
    let mut est = KalmanEstimator::new(PARAMS, 0.5, kalman, (0.0, 0.0), LAG).unwrap();
    let mut lagged = vec![f64::NAN; m.t.len()];
    for k in 1..m.t.len() {
        let e = est
            .step(m.t[k] - m.t[k - 1], m.acc_s[k], m.pitch_rate[k])
            .unwrap();
        lagged[(e.t_smooth / DT).round() as usize] = e.y_1_smooth;
    }
    (lagged, est.entry())
}

#[test]
fn the_entry_is_decided_from_the_first_two_seconds() {
    // A pass from rest and the same cut 5 s into the ride (the recorder
    // started while driving), biased noisy sensors, the bias states on.
    let whole = pass((0.01, 1e-4), (0.05, 5e-4));
    let k0 = 5000;
    let cut = Measured {
        t: whole.t[k0..].iter().map(|t| t - whole.t[k0]).collect(),
        x_front: whole.x_front[k0..].to_vec(),
        acc_s: whole.acc_s[k0..].to_vec(),
        pitch_rate: whole.pitch_rate[k0..].to_vec(),
        y_true: whole.y_true[k0..].to_vec(),
    };
    let kalman = |start| KalmanParams {
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        speed: 20.0,
        start,
        bias: BIAS_STATES,
        ..KalmanParams::default()
    };
    let mut firsts = Vec::new();
    for (name, m, right) in [
        ("from rest", &whole, Start::Rest),
        ("cut 5 s into the ride", &cut, Start::Stationary),
    ] {
        let (detected, entry) = lagged_series(m, kalman(Start::Detect));
        assert_eq!(entry, right, "{name}");
        // Every smoothed output comes after the decision (the lag is the
        // detection's 2 s): the chosen entry's outputs bit for bit.
        let (chosen, _) = lagged_series(m, kalman(right));
        let n = m.t.len() - (LAG / DT) as usize - 1;
        assert_eq!(detected[..n], chosen[..n], "{name}");
        let (rest, _) = lagged_series(m, kalman(Start::Rest));
        let y_true: Vec<f64> = m.y_true.iter().map(|y| y.0).collect();
        let w = |y: &[f64]| windows(&m.x_front[..n], &y[..n], &y_true[..n]);
        let (d, r) = (w(&detected), w(&rest));
        eprintln!(
            "{name}: the first 50 m {:.2} % detected ({entry:?}), {:.2} % from rest; windows {:?}",
            d[0],
            r[0],
            shown(&d)
        );
        firsts.push((d[0], r[0]));
    }
    record(
        "stream_entry",
        format!(
            "{:.1} % from rest, {:.1} % cut out of a ride (the rest entry: {:.0} %)",
            firsts[0].0, firsts[1].0, firsts[1].1
        ),
    );
    // Measured 7.9 % and 8.7 % (the rest entry on the cut pass: 30 %).
    assert!(firsts[1].0 < 2.0 * firsts[0].0, "{firsts:?}");
    assert!(firsts[1].1 > 2.0 * firsts[1].0, "{firsts:?}");
}
