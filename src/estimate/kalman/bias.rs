//! How well a pass tells the sensors' constant biases.
//!
//! At constant speed v a constant accelerometer bias b_a and gyroscope
//! bias b_r are exactly what a vertical curve of curvature κ gives the
//! body (a parabola of profile: ü_s = κ v², θ̇_s = κ v), so the pass cannot
//! tell them apart; a stop or a change of speed can. The joint smoother's
//! profile prior (a random walk in height) makes a long, steady curvature
//! improbable, so its posterior puts the curve into the biases with a
//! standard deviation that ignores it: on a real road record at 20 m/s it
//! missed by 70 of its own standard deviations. The report adds what a
//! vertical curve of the size real lines have would move the estimate:
//! the smoother's bias estimate is linear in the samples, so a curve κ
//! (unseen by its model) shifts it by g κ, g the biases it finds on the
//! noise-free response to a unit curve along the pass's own positions
//! (one more smoother run, without y_std). Then
//! σ² = σ_smoother² + (g σ_κ)². A bias is separable from the curve on this
//! pass where σ is a tenth of its prior's or less: the pass has told it.
//! On the real record's passes (`tests/real_road.rs`) g is 399.95 ≈ v² and
//! 19.998 ≈ v at a constant 20 m/s, 228 and 15 at 12 → 24 → 15 m/s, and
//! 1.6 and 0.26 with an 8 s stop.

use serde::Serialize;

use super::rigid::{smooth_rigid_pass, RigidOptions, RigidPass, RigidProfile};
use super::{KalmanError, KalmanParams};
use crate::vehicle::halfcar::{HalfCar, HalfCarParams};

/// The standard deviation of a line's mean vertical curvature over a
/// pass, 1/m: a 10 km radius, the order of the sag and crest curves of
/// roads and main-line railways (design minima of a few to 25 km).
pub const VERTICAL_CURVE_STD: f64 = 1e-4;

/// One bias as a pass tells it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BiasFound {
    /// The smoother's estimate (m/s² or rad/s).
    pub value: f64,
    /// The smoother's posterior standard deviation, given its profile prior.
    pub smoother_std: f64,
    /// What a unit curvature (1/m) of the line moves the estimate by.
    pub curve_gain: f64,
    /// The standard deviation with the vertical curve's part:
    /// √(smoother_std² + (curve_gain · [`VERTICAL_CURVE_STD`])²).
    pub std: f64,
    /// Whether the pass separates the bias from a vertical curve: `std` is
    /// at most a tenth of the prior's (a bias the model holds at 0, prior
    /// 0, is separable by assumption).
    pub separable: bool,
}

/// Both sensors' biases as the pass tells them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BiasUncertainty {
    /// The accelerometer's, m/s².
    pub acc: BiasFound,
    /// The gyroscope's, rad/s.
    pub pitch_rate: BiasFound,
}

/// The biases of `found` (a [`smooth_rigid_pass`] of `pass` with `kalman`
/// and y_std) with their uncertainty; None if `found` has no y_std (its
/// posterior needs the backward information matrix) or `kalman` models no
/// bias.
pub fn bias_uncertainty(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    pass: &RigidPass,
    found: &RigidProfile,
) -> Result<Option<BiasUncertainty>, KalmanError> {
    let Some(smoother_std) = found.bias_std else {
        return Ok(None);
    };
    let prior = (kalman.bias.acc_std, kalman.bias.pitch_rate_std);
    if prior == (0.0, 0.0) {
        return Ok(None);
    }
    let n = pass.acc_s.len();
    if n < 2 {
        return Ok(None);
    }
    // The noise-free response to y = κ (x − x_0)² / 2, level where the
    // pass enters (a grade there is the entry prior's to take: the rest
    // entry holds the car still on a level profile, and a curve centred
    // elsewhere would enter the rest prior as a jolt it is not), κ small
    // enough to keep the heights near the real ones' round-off.
    let kappa = 1e-6;
    let c = pass.x_front[0];
    let wheelbase = params.wheelbase();
    let y = |x: f64| 0.5 * kappa * (x - c).powi(2);
    let mut car = HalfCar::new(params, gamma)?;
    let x0 = pass.x_front[0];
    car.rest_on(y(x0), y(x0 - wheelbase))?;
    let e = kalman.sensor_offset;
    let read = |s: &crate::vehicle::halfcar::VehicleState| (s.acc_s() + e * s.a[1], s.pitch_rate());
    let mut acc = Vec::with_capacity(n);
    let mut rate = Vec::with_capacity(n);
    let (a, r) = read(car.state());
    acc.push(a);
    rate.push(r);
    for &x in &pass.x_front[1..] {
        let s = car.step(pass.dt, y(x), y(x - wheelbase))?;
        let (a, r) = read(&s);
        acc.push(a);
        rate.push(r);
    }
    let curve = RigidPass {
        dt: pass.dt,
        x_front: pass.x_front,
        acc_s: &acc,
        pitch_rate: &rate,
    };
    // The same smoother with the entry it chose, on the curve alone.
    let on_curve = smooth_rigid_pass(
        params,
        gamma,
        KalmanParams {
            start: found.start,
            ..kalman
        },
        &curve,
        y(x0),
        RigidOptions {
            with_std: false,
            ..RigidOptions::default()
        },
    )?;
    let one = |value: f64, smoother_std: f64, on_curve: f64, prior: f64| {
        let curve_gain = on_curve / kappa;
        let std = smoother_std.hypot(curve_gain * VERTICAL_CURVE_STD);
        BiasFound {
            value,
            smoother_std,
            curve_gain,
            std,
            separable: std <= 0.1 * prior,
        }
    };
    Ok(Some(BiasUncertainty {
        acc: one(found.bias.0, smoother_std.0, on_curve.bias.0, prior.0),
        pitch_rate: one(found.bias.1, smoother_std.1, on_curve.bias.1, prior.1),
    }))
}
