//! A bus's 5 km ride (`tests/rides`: a stop every kilometre, the recorder
//! started in motion, noisy biased sensors) through the joint smoother
//! with `driveby estimate`'s defaults (detected entry, bias states, the
//! 8 cm line, the backward pass in blocks). The band error in every
//! 500 m window, a cubic removed from each (a constant bias is a vertical
//! curve): no drift along the ride, none at the stops.

mod rides;

use driveby_core::estimate::kalman::{
    smooth_rigid_pass, BiasPrior, KalmanParams, RigidOptions, RigidPass, Start,
};
use driveby_core::signal::band::{band_pass, remove_polynomial, resample, rms, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use measured::record;

const GRID: f64 = 0.02;

#[test]
fn a_bus_ride_of_five_kilometres_with_four_stops() {
    let m = rides::bus_ride(5.0, 4);
    let stops = m.x_front.windows(2001).filter(|w| w[0] == w[2000]).count();
    // Four stops of 8 s: 6000 windows of 2 s standing each.
    assert!(stops >= 4 * 5900, "{stops} standing windows of 2 s");
    let pass = RigidPass {
        dt: rides::DT,
        x_front: &m.x_front,
        acc_s: &m.acc_s,
        pitch_rate: &m.pitch_rate,
    };
    let kalman = KalmanParams {
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        bias: BiasPrior {
            acc_std: 0.1,
            pitch_rate_std: 1e-3,
            acc_walk: 0.0,
            pitch_rate_walk: 0.0,
        },
        start: Start::Detect,
        ..KalmanParams::default()
    };
    let p = smooth_rigid_pass(
        HalfCarParams::ROAD,
        0.5,
        kalman,
        &pass,
        0.0,
        RigidOptions::default(),
    )
    .unwrap();
    // The profile as a function of x: the samples where the bus moved on.
    let keep: Vec<usize> = (0..m.t.len())
        .filter(|&k| k == 0 || m.x_front[k] > m.x_front[k - 1])
        .collect();
    let x: Vec<f64> = keep.iter().map(|&k| m.x_front[k]).collect();
    let truth: Vec<f64> = keep.iter().map(|&k| m.y_true[k].0).collect();
    let err: Vec<f64> = keep.iter().map(|&k| p.axles[k].0 - m.y_true[k].0).collect();
    let (e, t) = (
        resample(&x, &err, GRID).unwrap(),
        resample(&x, &truth, GRID).unwrap(),
    );
    let per = (500.0 / GRID).round() as usize;
    let windows: Vec<f64> = (0..e.len() / per)
        .map(|w| {
            let r = w * per..(w + 1) * per;
            let eb = band_pass(&remove_polynomial(&e[r.clone()], 3), GRID, BAND.0, BAND.1).unwrap();
            let tb = band_pass(&t[r], GRID, BAND.0, BAND.1).unwrap();
            100.0 * rms(&eb) / rms(&tb)
        })
        .collect();
    let (lo, hi) = windows
        .iter()
        .fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
    eprintln!(
        "a bus's 5 km ride, {} samples, entry {:?}: 500 m windows {:?}",
        m.t.len(),
        p.start,
        windows
            .iter()
            .map(|v| format!("{v:.2}"))
            .collect::<Vec<_>>()
    );
    record("long_ride", format!("{lo:.1}–{hi:.1} %"));
    // Measured 1.1–1.4 % (the same in Python on the CLI's profile CSV).
    assert_eq!(windows.len(), 10);
    assert!(hi < 2.9, "{windows:?}");
    assert!(hi < 2.0 * lo, "drift along the ride: {windows:?}");
}
