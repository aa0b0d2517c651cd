//! A Kalman filter and Rauch–Tung–Striebel smoother for the profile under
//! each axle, over the same Newmark half-car transition as the forward
//! model: the estimator for real, noisy sensors.
//!
//! The paper's direct method (see [`crate::estimate::inverse`]) is exact on
//! noise-free data but, with γ = ½, its recursions have roots at −1 and
//! integrate measurement noise without bound. Here the forward model is
//! used as the linear state-space model it is:
//!
//! - state x = {u, u̇, y, b} (the 4 displacements, the 4 velocities, the
//!   profile under each axle and the two sensors' biases). Newmark's
//!   acceleration is not a state: it is fixed by the equation of motion
//!   M ü = T y − C u̇ − K u;
//! - transition: one Newmark step with the profile advanced by a random
//!   walk in space (an ISO 8608 road with waviness w = 2 is a Wiener process
//!   with increment variance 2π² n0² G_d(n0) per metre);
//! - the biases: each a constant of unknown value plus a random walk
//!   ([`BiasPrior`]; all zero by default, and then they stay 0);
//! - measurements: ü_s + e θ̈_s + b_acc (the accelerometer e m ahead of
//!   the centre of gravity, M ü = −(C u̇ + K u) on the body's rows) and
//!   θ̇_s + b_rate,
//!   with white noise of the given standard deviations;
//! - prior: the vehicle at rest in static equilibrium on an unknown initial
//!   profile (mean `y_start`, standard deviation `initial_std`).
//!
//! Accelerations carry no information on the absolute level of the profile
//! nor on its longest wavelengths: the estimate is good in a band (see
//! [`crate::signal::band`]), and drifts outside it within the prior's freedom.
//!
//! The smoother's backward step x_s(k) = c_k + G_k x_s(k+1) is an affine
//! map known as soon as step k+1 is filtered, so the offline RTS smoother
//! and the fixed-lag smoother ([`KalmanEstimator`]) share it; the fixed
//! lag composes the maps in a two-stack queue, O(1) amortised per step
//! whatever the lag.
//!
//! On a rigid road the two axles ride one profile: [`smooth_rigid_road`]
//! carries that profile between the axles as a delay line and smooths it
//! once, for both.

use nalgebra::{Matrix2, Matrix4, SMatrix, SVector, Vector2, Vector4};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::numerics::newmark::{Newmark, NewmarkError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};

mod bias;
pub mod described;
mod filter;
mod lag;
mod model;
mod offline;
mod rigid;
mod streaming;
#[cfg(test)]
mod tests;

use crate::numerics::invalid::Invalid;
pub use bias::{bias_uncertainty, BiasFound, BiasUncertainty, VERTICAL_CURVE_STD};
use filter::*;
use lag::*;
pub(crate) use model::Model;
pub use offline::{smooth_profile, smooth_profile_pass, Smoothed};
pub use rigid::{
    smooth_rigid_pass, smooth_rigid_pass_reporting, smooth_rigid_road, RigidFilter, RigidOptions,
    RigidPass, RigidProfile, LINE_SPACING, RIGID_NOISE_FLOOR,
};
pub use streaming::{KalmanEstimate, KalmanEstimator, KalmanTrial};

/// Size of the filter state {u (4), u̇ (4), y (2), b (2)}.
pub const STATE_SIZE: usize = 12;

/// The states without the biases: what the filter solves with when the
/// biases are off (their covariance is then zero).
const UNBIASED: usize = 10;

type State = SVector<f64, STATE_SIZE>;
type Cov = SMatrix<f64, STATE_SIZE, STATE_SIZE>;
type Input = SMatrix<f64, STATE_SIZE, 2>;
type Observation = SMatrix<f64, 2, STATE_SIZE>;

/// Errors of the Kalman estimator.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum KalmanError {
    /// A filter parameter broke its rule.
    #[error("Kalman parameter {0}")]
    Parameter(Invalid),
    /// Bad vehicle parameters or sample series.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// Bad γ or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// A measured sample is NaN or infinite.
    #[error("measured {name} = {value} is not finite")]
    Sample {
        /// `acc_s` or `pitch_rate`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The front axle's positions do not increase strictly.
    #[error("front-axle position {value} m at sample {index} does not increase from {previous} m: the speed must stay > 0")]
    Position {
        /// 0-based sample index.
        index: usize,
        /// The position there, m.
        value: f64,
        /// The position at the sample before, m.
        previous: f64,
    },
    /// The samples drove the filter out of the floating-point range.
    #[error("the samples acc_s = {acc_s:e}, pitch_rate = {pitch_rate:e} give a non-finite estimate: they are out of any physical range")]
    Overflow {
        /// The bounce acceleration given.
        acc_s: f64,
        /// The pitch rate given.
        pitch_rate: f64,
    },
}

/// The statistical model of the measurements and of the profile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KalmanParams {
    /// Standard deviation of the bounce acceleration noise, m/s².
    pub noise_acc: f64,
    /// Standard deviation of the pitch-rate noise, rad/s.
    pub noise_pitch_rate: f64,
    /// ISO 8608 G_d(n0) of the profile prior, m³ (waviness 2).
    #[serde(rename = "prior_Gd_n0")]
    pub prior_gd_n0: f64,
    /// Reference spatial frequency n0, cycle/m.
    pub n_0: f64,
    /// Vehicle speed, m/s: turns the profile's spatial random walk into time.
    pub speed: f64,
    /// Standard deviation of the unknown initial profile, m.
    pub initial_std: f64,
    /// The sensors' biases (none by default).
    pub bias: BiasPrior,
    /// How the vehicle enters the first sample.
    pub start: Start,
    /// Where the accelerometer sits on the body, m from the centre of
    /// gravity towards the front axle: it reads ü_s + e θ̈_s (0: at the
    /// centre of gravity).
    pub sensor_offset: f64,
}

/// The vehicle's state at the first sample, as the prior has it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// At rest in static equilibrium on the profile: a simulation's start.
    #[default]
    Rest,
    /// Moving: displacements off equilibrium and velocities of
    /// [`MOVING_ENTRY_STD`] beside the profile's own (a recorded pass cut
    /// out of a ride). A rest prior on such a pass is wrong in its first
    /// second, and a bias state then takes up the misfit. On a pass that
    /// does start at rest this prior costs accuracy (band error 1.9 → 3.7 %
    /// on the field pass): it is too broad.
    Moving,
    /// Either: the car's stationary response to the profile prior at the
    /// first sample's speed ([`stationary_deviation`]). A car in motion on
    /// a road of the prior's roughness is a sample of it, and so is one at
    /// rest in equilibrium (its mean), so it suits passes cut out of rides
    /// and passes from rest alike.
    Stationary,
    /// Decided from the data: the joint rigid-road smoother filters the
    /// first [`DETECT_SECONDS`] of the pass from [`Start::Rest`] and from
    /// [`Start::Stationary`] and keeps the prior under which those samples
    /// are the more likely (the marginal likelihood of the innovations).
    /// A pass from rest then keeps the rest prior's accuracy (and, at
    /// constant speed, its fast filter), a pass cut out of a ride gets the
    /// stationary one. The fixed-lag estimator ([`KalmanEstimator`], the
    /// FMU's) runs both over those seconds and keeps the more likely; the
    /// offline per-axle smoother takes it as [`Start::Rest`].
    Detect,
}

/// How much of a pass [`Start::Detect`] filters twice to decide, s: the
/// body's entry transient has decayed well within it.
pub const DETECT_SECONDS: f64 = 2.0;

/// The covariance of the car's state off static equilibrium,
/// z = {u − S y, u̇} (S the static influence of the profile under the
/// axles), in steady motion at `speed` over two profiles that are
/// independent Wiener processes in space of increment variance
/// `q_per_metre` (an ISO 8608 road of waviness 2): in time ẏ is white of
/// intensity q V under each axle, and ż = F z + G ẏ with
/// F = [[0, I], [−M⁻¹K, −M⁻¹C]], G = [−S; 0]. Σ solves the Lyapunov
/// equation F Σ + Σ Fᵀ + q V G Gᵀ = 0 (the 64 × 64 Kronecker system; the
/// car's damping makes F stable).
pub fn stationary_deviation(
    params: &HalfCarParams,
    q_per_metre: f64,
    speed: f64,
) -> Result<SMatrix<f64, 8, 8>, KalmanError> {
    let car = HalfCar::new(*params, 0.5)?;
    let (m, c, k) = (
        params.mass_matrix(),
        params.damping_matrix(),
        params.stiffness_matrix(),
    );
    let m_inv = Matrix4::from_diagonal(&m.diagonal().map(|x| 1.0 / x));
    let mut f = SMatrix::<f64, 8, 8>::zeros();
    f.fixed_view_mut::<4, 4>(0, 4)
        .copy_from(&Matrix4::identity());
    f.fixed_view_mut::<4, 4>(4, 0).copy_from(&(-m_inv * k));
    f.fixed_view_mut::<4, 4>(4, 4).copy_from(&(-m_inv * c));
    let mut g = SMatrix::<f64, 8, 2>::zeros();
    g.fixed_view_mut::<4, 2>(0, 0)
        .copy_from(&(-car.static_influence()));
    let rhs = g * g.transpose() * (-q_per_metre * speed);
    // vec(F Σ + Σ Fᵀ) = (I ⊗ F + F ⊗ I) vec(Σ), column-major vec.
    let eye = SMatrix::<f64, 8, 8>::identity();
    let mut big = nalgebra::DMatrix::<f64>::zeros(64, 64);
    for a in 0..8 {
        for b in 0..8 {
            for i in 0..8 {
                for j in 0..8 {
                    big[(a * 8 + i, b * 8 + j)] +=
                        eye[(a, b)] * f[(i, j)] + f[(a, b)] * eye[(i, j)];
                }
            }
        }
    }
    let v = nalgebra::DVector::from_column_slice(rhs.as_slice());
    let sol = big.lu().solve(&v).ok_or(KalmanError::Parameter(Invalid {
        name: "speed",
        value: speed,
        rule: "one at which the car's stationary response exists",
    }))?;
    let sigma = SMatrix::<f64, 8, 8>::from_column_slice(sol.as_slice());
    Ok((sigma + sigma.transpose()) * 0.5)
}

/// Prior standard deviations of a moving entry: u − u_static
/// {u_s m, θ_s rad, u_u1 m, u_u2 m}, then u̇ (per s). Broad against a car's
/// motion on ISO 8608 class A–C roads (body mm and cm/s, axles cm/s), so
/// the first samples decide them.
pub const MOVING_ENTRY_STD: [f64; 8] = [0.01, 0.01, 0.01, 0.01, 0.2, 0.1, 0.5, 0.5];

/// The sensors' biases as the smoothers model them: each a constant of
/// unknown value (prior standard deviation) plus a random walk (density
/// per √s). All zero (the default): unbiased sensors.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BiasPrior {
    /// Prior standard deviation of the accelerometer's bias, m/s².
    pub acc_std: f64,
    /// Prior standard deviation of the gyroscope's bias, rad/s.
    pub pitch_rate_std: f64,
    /// Random-walk density of the accelerometer's bias, m/s² per √s.
    pub acc_walk: f64,
    /// Random-walk density of the gyroscope's bias, rad/s per √s.
    pub pitch_rate_walk: f64,
}

impl BiasPrior {
    /// Every value finite and ≥ 0.
    pub fn validate(&self) -> Result<(), KalmanError> {
        for (name, value) in [
            ("bias_acc_std", self.acc_std),
            ("bias_pitch_rate_std", self.pitch_rate_std),
            ("bias_acc_walk", self.acc_walk),
            ("bias_pitch_rate_walk", self.pitch_rate_walk),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(KalmanError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite and >= 0",
                }));
            }
        }
        Ok(())
    }

    /// Whether any bias is modelled.
    pub fn any(&self) -> bool {
        *self != Self::default()
    }
}

impl Default for KalmanParams {
    fn default() -> Self {
        Self {
            noise_acc: 0.01,
            noise_pitch_rate: 1e-4,
            prior_gd_n0: 8e-6,
            n_0: 0.1,
            speed: 20.0,
            initial_std: 0.01,
            bias: BiasPrior::default(),
            start: Start::Rest,
            sensor_offset: 0.0,
        }
    }
}

impl KalmanParams {
    /// Every value finite and > 0 (the bias prior's ≥ 0).
    pub fn validate(&self) -> Result<(), KalmanError> {
        self.bias.validate()?;
        if !self.sensor_offset.is_finite() {
            return Err(KalmanError::Parameter(Invalid {
                name: "sensor_offset",
                value: self.sensor_offset,
                rule: "finite",
            }));
        }
        for (name, value) in [
            ("noise_acc", self.noise_acc),
            ("noise_pitch_rate", self.noise_pitch_rate),
            ("prior_Gd_n0", self.prior_gd_n0),
            ("n_0", self.n_0),
            ("speed", self.speed),
            ("initial_std", self.initial_std),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(KalmanError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite and > 0",
                }));
            }
        }
        Ok(())
    }

    /// Increment variance of the profile per metre travelled, m²/m:
    /// 2π² n0² G_d(n0) for waviness 2.
    pub fn increment_variance_per_metre(&self) -> f64 {
        2.0 * std::f64::consts::PI.powi(2) * self.n_0 * self.n_0 * self.prior_gd_n0
    }
}
