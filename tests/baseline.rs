//! The cross-entropy baseline (feature `baseline`) on the first metres of
//! the paper's road case: without a prior it drifts off the profile, with
//! the smoothness prior it recovers it. scripts/test.sh runs these with
//! `--features baseline`.
#![cfg(feature = "baseline")]

use driveby_core::estimate::baseline::{estimate, CrossEntropy};
use driveby_core::estimate::kalman::KalmanParams;
use driveby_core::vehicle::halfcar::HalfCarParams;

mod common;
use common::{road_case, DT, SPEED};

/// RMS error of both axles over the first `metres` of the road case, the
/// profile's RMS there, and the forward simulations CE ran.
fn ce_error(metres: f64, ce: &CrossEntropy) -> (f64, f64, usize) {
    let case = road_case();
    let n = (metres / (SPEED * DT)).round() as usize + 1;
    let (y1, y2) = (&case.y1[..n], &case.y2[..n]);
    let r = estimate(
        HalfCarParams::ROAD,
        0.5,
        &case.t[..n],
        &case.acc[..n],
        &case.rate[..n],
        (y1[0], y2[0]),
        ce,
    )
    .unwrap();
    let sq: f64 = r
        .profile
        .iter()
        .zip(y1.iter().zip(y2))
        .map(|((a, b), (c, d))| (a - c).powi(2) + (b - d).powi(2))
        .sum();
    let rms_err = (sq / (2 * n) as f64).sqrt();
    let rms = (y1.iter().chain(y2).map(|y| y * y).sum::<f64>() / (2 * n) as f64).sqrt();
    (rms_err, rms, r.forward_simulations)
}

/// The ISO 8608 prior the Kalman estimator uses, per time point of the road case.
fn increment_std() -> f64 {
    (KalmanParams::default().increment_variance_per_metre() * SPEED * DT).sqrt()
}

#[test]
fn ce_with_the_smoothness_prior_recovers_the_road() {
    let ce = CrossEntropy {
        prior: Some((1e-4, increment_std())),
        ..CrossEntropy::default()
    };
    let (err, rms, sims) = ce_error(3.0, &ce);
    // Measured: 0.85 % of the profile RMS over 3 m (1.0 % over 10 m; over
    // 100 m 3.3 %, 0.7 % in the 1-30 m band: examples/baseline.rs).
    measured::record("baseline_prior", format!("{:.2} %", 100.0 * err / rms));
    assert!(
        err < 0.02 * rms,
        "CE error {err:.3e} m on a {rms:.3e} m profile"
    );
    assert!(sims > 100_000, "{sims} forward simulations");
}

#[test]
fn plain_ce_drifts_further_than_with_the_prior() {
    let plain = ce_error(3.0, &CrossEntropy::default()).0;
    let prior = ce_error(
        3.0,
        &CrossEntropy {
            prior: Some((1e-4, increment_std())),
            ..CrossEntropy::default()
        },
    )
    .0;
    // Measured: 2.3e-4 m against 9.1e-6 m.
    measured::record("baseline_plain", format!("{} m", measured::sci(plain, 2)));
    measured::record("baseline_ratio", format!("{:.0}×", plain / prior));
    assert!(
        plain > 3.0 * prior,
        "plain {plain:.3e} m, with prior {prior:.3e} m"
    );
}
