//! The Kalman/RTS estimator on the paper's road case with sensor noise:
//! its accuracy, and the fixed lag against the offline smoother.

use driveby_core::estimate::inverse::estimate_profile;
use driveby_core::estimate::kalman::{
    smooth_profile, smooth_rigid_pass, KalmanEstimator, KalmanParams, RigidOptions, RigidPass,
};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::road::RoadSpec;
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::vehicle::halfcar::{simulate_rigid, HalfCarParams};

use measured::{record, sci};

mod common;
use common::{road_case, RoadCase, DT, SPEED};

/// Two axles' errors as the result tables show them: metres, or % of `truth`.
fn metres(err: [f64; 2]) -> String {
    format!("{} / {} m", sci(err[0], 2), sci(err[1], 2))
}

fn percent(err: [f64; 2], truth: [f64; 2], decimals: usize) -> String {
    let p = |a: usize| 100.0 * err[a] / truth[a];
    format!("{:.decimals$} / {:.decimals$} %", p(0), p(1))
}

fn noisy(signal: &[f64], std: f64, seed: u64) -> Vec<f64> {
    signal
        .iter()
        .zip(white_noise(seed, std, signal.len()))
        .map(|(s, n)| s + n)
        .collect()
}

fn kalman(noise_acc: f64, noise_rate: f64) -> KalmanParams {
    KalmanParams {
        noise_acc,
        noise_pitch_rate: noise_rate,
        ..KalmanParams::default()
    }
}

/// Band RMS of the error of each axle, and of the true profile, m.
fn band_errors(case: &RoadCase, est: &[(f64, f64)]) -> ([f64; 2], [f64; 2]) {
    let mut err = [0.0; 2];
    let mut truth = [0.0; 2];
    for a in 0..2 {
        let (x, y) = if a == 0 {
            (&case.x1, &case.y1)
        } else {
            (&case.x2, &case.y2)
        };
        let e: Vec<f64> = est.iter().map(|p| if a == 0 { p.0 } else { p.1 }).collect();
        (err[a], truth[a]) = band_error(x, &e, y, 0.02, BAND).unwrap();
    }
    (err, truth)
}

fn smoothed(case: &RoadCase, k: KalmanParams, acc: &[f64], rate: &[f64]) -> Vec<(f64, f64)> {
    smooth_profile(HalfCarParams::ROAD, 0.5, k, &case.t, acc, rate, (0.0, 0.0))
        .unwrap()
        .iter()
        .map(|s| s.smoothed)
        .collect()
}

#[test]
fn noise_free_kalman_and_direct_recover_the_band() {
    let case = road_case();
    let est = smoothed(&case, kalman(1e-6, 1e-8), &case.acc, &case.rate);
    let (err, truth) = band_errors(&case, &est);
    eprintln!(
        "noise-free kalman: band error {:.3e} / {:.3e} m, band RMS {:.3e} / {:.3e} m",
        err[0], err[1], truth[0], truth[1]
    );
    let direct = estimate_profile(
        HalfCarParams::ROAD,
        0.5,
        &case.t,
        &case.acc,
        &case.rate,
        (case.y1[0], case.y2[0]),
    )
    .unwrap();
    let (derr, _) = band_errors(&case, &direct);
    eprintln!(
        "noise-free direct: band error {:.3e} / {:.3e} m",
        derr[0], derr[1]
    );
    record("kalman_noise_free", metres(err));
    record("direct_noise_free", metres(derr));
    // Measured 5.8e-8 / 2.3e-8 m (kalman), 4.9e-12 / 1.9e-12 m (direct).
    let (kbar, dbar) = ([1.2e-7, 4.6e-8], [1e-11, 4e-12]);
    for a in 0..2 {
        assert!(err[a] <= kbar[a], "kalman axle {}: {}", a + 1, err[a]);
        assert!(derr[a] <= dbar[a], "direct axle {}: {}", a + 1, derr[a]);
    }
}

#[test]
fn noisy_road_profile_within_the_band_bars() {
    let case = road_case();
    // Measured 4.60 / 2.25 % and 1.08 / 0.47 % of the band RMS.
    for (na, nr, bar) in [(0.01, 1e-4, [0.092, 0.045]), (0.001, 1e-5, [0.022, 0.0095])] {
        let acc = noisy(&case.acc, na, 11);
        let rate = noisy(&case.rate, nr, 12);
        let est = smoothed(&case, kalman(na, nr), &acc, &rate);
        let (err, truth) = band_errors(&case, &est);
        let direct =
            estimate_profile(HalfCarParams::ROAD, 0.5, &case.t, &acc, &rate, (0.0, 0.0)).unwrap();
        let (derr, _) = band_errors(&case, &direct);
        eprintln!(
            "noise {na}/{nr}: kalman band error {:.2} % / {:.2} %, direct {:.2e} % / {:.2e} %",
            100.0 * err[0] / truth[0],
            100.0 * err[1] / truth[1],
            100.0 * derr[0] / truth[0],
            100.0 * derr[1] / truth[1]
        );
        let damped =
            estimate_profile(HalfCarParams::ROAD, 0.6, &case.t, &acc, &rate, (0.0, 0.0)).unwrap();
        let (gerr, _) = band_errors(&case, &damped);
        eprintln!(
            "noise {na}/{nr}: damped direct (gamma 0.6) {:.2} % / {:.2} %",
            100.0 * gerr[0] / truth[0],
            100.0 * gerr[1] / truth[1]
        );
        record(&format!("kalman_per_axle_{na}"), percent(err, truth, 2));
        for a in 0..2 {
            assert!(err[a] <= bar[a] * truth[a], "axle {}: {}", a + 1, err[a]);
            // The direct method integrates the noise: orders of magnitude off.
            assert!(derr[a] > 100.0 * truth[a], "direct axle {}", a + 1);
        }
    }
}

#[test]
fn fixed_lag_outputs_match_the_offline_smoother() {
    let case = road_case();
    let (na, nr) = (0.01, 1e-4);
    let acc = noisy(&case.acc, na, 21);
    let rate = noisy(&case.rate, nr, 22);
    let k = kalman(na, nr);
    let offline = smoothed(&case, k, &acc, &rate);
    let mut est = KalmanEstimator::new(HalfCarParams::ROAD, 0.5, k, (0.0, 0.0), 2.0).unwrap();
    let mut lagged = vec![None; case.t.len()];
    for i in 1..case.t.len() {
        let e = est.step(DT, acc[i], rate[i]).unwrap();
        let j = (e.t_smooth / DT).round() as usize;
        assert!((e.t_smooth - j as f64 * DT).abs() < 1e-9);
        assert!((case.t[i] - e.t_smooth - 2.0).abs() < 1e-9 || e.t_smooth == 0.0);
        lagged[j] = Some((e.y_1_smooth, e.y_2_smooth));
    }
    assert!(est.window_len() <= 2001);
    // Every point up to 2 s before the end has its fixed-lag value.
    let n = lagged.iter().take_while(|v| v.is_some()).count();
    assert_eq!(n, case.t.len() - 2000);
    let diff: Vec<(f64, f64)> = lagged[..n]
        .iter()
        .zip(&offline)
        .map(|(l, o)| (l.unwrap().0 - o.0, l.unwrap().1 - o.1))
        .collect();
    let sub = RoadCase {
        t: case.t[..n].to_vec(),
        x1: case.x1[..n].to_vec(),
        x2: case.x2[..n].to_vec(),
        y1: vec![0.0; n],
        y2: vec![0.0; n],
        acc: vec![],
        rate: vec![],
    };
    let (d, _) = band_errors(&sub, &diff);
    let (_, truth) = band_errors(&case, &offline);
    eprintln!(
        "fixed lag 2 s vs offline: band difference {:.3e} / {:.3e} m, band RMS {:.3e} / {:.3e} m",
        d[0], d[1], truth[0], truth[1]
    );
    record("kalman_lag_vs_offline", percent(d, truth, 2));
    // Measured 0.84 / 0.89 % of the band RMS.
    for a in 0..2 {
        assert!(d[a] <= 0.018 * truth[a], "axle {}: {}", a + 1, d[a]);
    }
}

#[test]
fn variable_steps_keep_the_noise_free_band_error() {
    // Steps cycling through 0.5, 1.3, 0.9, 2 ms over the same 5 s.
    let params = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().unwrap();
    let steps = [0.5e-3, 1.3e-3, 0.9e-3, 2.0e-3];
    let mut t = vec![0.0];
    while *t.last().unwrap() < 5.0 {
        let next: f64 = t[t.len() - 1] + steps[t.len() % 4];
        t.push(next.min(5.0));
    }
    let x0 = params.wheelbase() + 1.0;
    let x1: Vec<f64> = t.iter().map(|t| x0 + SPEED * t).collect();
    let x2: Vec<f64> = x1.iter().map(|x| x - params.wheelbase()).collect();
    let y1: Vec<f64> = x1.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let y2: Vec<f64> = x2.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let states = simulate_rigid(params, 0.5, &t, &y1, &y2).unwrap();
    let acc: Vec<f64> = states.iter().map(|s| s.acc_s()).collect();
    let rate: Vec<f64> = states.iter().map(|s| s.pitch_rate()).collect();
    let est = smooth_profile(params, 0.5, kalman(1e-6, 1e-8), &t, &acc, &rate, (0.0, 0.0)).unwrap();
    let e1: Vec<f64> = est.iter().map(|s| s.smoothed.0).collect();
    let e2: Vec<f64> = est.iter().map(|s| s.smoothed.1).collect();
    let (err1, _) = band_error(&x1, &e1, &y1, 0.02, BAND).unwrap();
    let (err2, _) = band_error(&x2, &e2, &y2, 0.02, BAND).unwrap();
    eprintln!("noise-free kalman, variable steps: band error {err1:.3e} / {err2:.3e} m");
    // Measured 6.5e-8 / 2.5e-8 m.
    assert!(err1 <= 1.3e-7 && err2 <= 5.1e-8);
}

#[test]
fn joint_rigid_road_smoother_beats_the_per_axle_one() {
    // The delay-line smoother: one profile under both axles.
    let case = road_case();
    // Measured: 3.1e-7 / 7.1e-8 m noise-free; 1.64 / 1.46 % and 0.26 / 0.15 %.
    for (na, nr, bar) in [
        (1e-6, 1e-8, [6.2e-7, 1.4e-7]),
        (0.01, 1e-4, [0.033, 0.029]),
        (0.001, 1e-5, [0.0052, 0.003]),
    ] {
        let noise_free = na < 1e-5;
        let (acc, rate) = if noise_free {
            (case.acc.clone(), case.rate.clone())
        } else {
            (noisy(&case.acc, na, 11), noisy(&case.rate, nr, 12))
        };
        let k = kalman(na, nr);
        // Noise-free, the model's own data: every sample a point of the
        // line, so the model is exact (the default line, a point every
        // 8 cm, interpolates the profile between them: 1.2e-6 m here).
        let options = RigidOptions {
            line_spacing: if noise_free {
                0.0
            } else {
                RigidOptions::default().line_spacing
            },
            ..RigidOptions::default()
        };
        let x: Vec<f64> = (0..acc.len()).map(|i| i as f64 * SPEED * DT).collect();
        let pass = RigidPass {
            dt: DT,
            x_front: &x,
            acc_s: &acc,
            pitch_rate: &rate,
        };
        let joint: Vec<(f64, f64)> =
            smooth_rigid_pass(HalfCarParams::ROAD, 0.5, k, &pass, 0.0, options)
                .unwrap()
                .axles;
        let (err, truth) = band_errors(&case, &joint);
        let (per_axle, _) = band_errors(&case, &smoothed(&case, k, &acc, &rate));
        eprintln!(
            "noise {na}/{nr}: joint rigid-road smoother {:.3e} / {:.3e} m ({:.2} / {:.2} %), per axle {:.2} / {:.2} %",
            err[0],
            err[1],
            100.0 * err[0] / truth[0],
            100.0 * err[1] / truth[1],
            100.0 * per_axle[0] / truth[0],
            100.0 * per_axle[1] / truth[1]
        );
        if noise_free {
            record("joint_noise_free", metres(err));
        } else {
            record(&format!("joint_{na}"), percent(err, truth, 2));
        }
        for a in 0..2 {
            if noise_free {
                assert!(err[a] <= bar[a], "axle {}: {}", a + 1, err[a]);
            } else {
                assert!(err[a] <= bar[a] * truth[a], "axle {}: {}", a + 1, err[a]);
                assert!(err[a] < per_axle[a], "axle {}", a + 1);
            }
        }
    }
}
