//! The paper's direct inverse method (section 3, eqs 9–23): the profile
//! under each axle from the measured sprung-mass bounce acceleration and
//! pitch rate, one sample at a time.
//!
//! The scheme is exact on noise-free data produced by the same Newmark
//! forward model. With γ = ½ its recursions have roots on the unit circle,
//! so measurement noise is not damped: this is the paper's method, not a
//! filter.

use nalgebra::{Matrix4, Vector4};
use thiserror::Error;

use crate::numerics::newmark::{Newmark, NewmarkError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};

/// Errors of the direct inverse.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InverseError {
    /// Bad vehicle parameters.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// Bad γ or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// The samples overflowed the estimate (they are far outside any
    /// physical range).
    #[error("the samples acc_s = {acc_s:e}, pitch_rate = {pitch_rate:e} give a non-finite estimate: they are out of any physical range")]
    Overflow {
        /// The bounce acceleration given.
        acc_s: f64,
        /// The pitch rate given.
        pitch_rate: f64,
    },
    /// A measured sample is NaN or infinite.
    #[error("measured {name} = {value} is not finite")]
    Sample {
        /// `acc_s` or `pitch_rate`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}

/// One estimate: the profile under each axle and the vehicle state behind it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Profile under axle 1, m (eq 23).
    pub y_1: f64,
    /// Profile under axle 2, m (eq 23).
    pub y_2: f64,
    /// The reconstructed vehicle state.
    pub state: VehicleState,
}

/// The streaming direct estimator: a committed vehicle state, a trial step
/// per measured sample, and a commit.
#[derive(Debug, Clone)]
pub struct DirectInverse {
    params: HalfCarParams,
    newmark: Newmark,
    m: Matrix4<f64>,
    c: Matrix4<f64>,
    k: Matrix4<f64>,
    state: VehicleState,
    y_start: (f64, f64),
}

impl DirectInverse {
    /// An estimator whose vehicle starts at rest in static equilibrium on
    /// the initial profile (y_1,start, y_2,start).
    pub fn new(
        params: HalfCarParams,
        gamma: f64,
        y_1_start: f64,
        y_2_start: f64,
    ) -> Result<Self, InverseError> {
        let car = HalfCar::new(params, gamma)?;
        let state = car.static_state(y_1_start, y_2_start)?;
        Ok(Self {
            params,
            newmark: car.newmark(),
            m: params.mass_matrix(),
            c: params.damping_matrix(),
            k: params.stiffness_matrix(),
            state,
            y_start: (y_1_start, y_2_start),
        })
    }

    /// The committed state.
    pub fn state(&self) -> &VehicleState {
        &self.state
    }

    /// Replaces the committed state (FMU restore).
    pub fn set_state(&mut self, state: VehicleState) {
        self.state = state;
    }

    /// The estimate at the start: the initial profile and its static state.
    pub fn initial(&self) -> Estimate {
        Estimate {
            y_1: self.y_start.0,
            y_2: self.y_start.1,
            state: self.state,
        }
    }

    /// The estimate at t + Δt from the samples at t + Δt, without changing
    /// the committed state.
    pub fn trial(&self, dt: f64, acc_s: f64, pitch_rate: f64) -> Result<Estimate, InverseError> {
        for (name, value) in [("acc_s", acc_s), ("pitch_rate", pitch_rate)] {
            if !value.is_finite() {
                return Err(InverseError::Sample { name, value });
            }
        }
        let c = self.newmark.constants(dt)?;
        let p = &self.params;
        let s = &self.state;
        let (d1, d2, l) = (p.d_1, p.d_2, p.wheelbase());

        // Sprung mass: eqs 9–12, as increments (see Constants::advance).
        let du_s = c.increment_from_acceleration(acc_s, s.v[0], s.a[0]);
        let u_s = s.u[0] + du_s;
        let v_s = c.velocity(s.v[0], s.a[0], acc_s);
        let dth = c.increment_from_velocity(pitch_rate, s.v[1], s.a[1]);
        let th = s.u[1] + dth;
        let th_dd = c.acceleration_from_increment(dth, s.v[1], s.a[1]);

        // Axle 1: eq 17, from D_2·(13) + (14), which eliminates axle 2,
        // solved for the increment Δu_u1: eq 17 minus l(K_s1 + a1 C_s1) u_u1.
        let du_u1 = (d2 * p.m_s * acc_s
            + p.i_s * th_dd
            + l * p.c_s1 * (v_s + d1 * pitch_rate + c.damping_increment_history(s.v[2], s.a[2]))
            + l * p.k_s1 * (u_s + d1 * th - s.u[2]))
            / (l * (p.k_s1 + c.a1 * p.c_s1));
        // Axle 2: the same elimination with D_1·(13) − (14).
        let du_u2 = (d1 * p.m_s * acc_s - p.i_s * th_dd
            + l * p.c_s2 * (v_s - d2 * pitch_rate + c.damping_increment_history(s.v[3], s.a[3]))
            + l * p.k_s2 * (u_s - d2 * th - s.u[3]))
            / (l * (p.k_s2 + c.a1 * p.c_s2));

        // Axles: eqs 18–19.
        let mut next = *s;
        next.u[0] = u_s;
        next.v[0] = v_s;
        next.a[0] = acc_s;
        next.u[1] = th;
        next.v[1] = pitch_rate;
        next.a[1] = th_dd;
        for (i, du) in [(2, du_u1), (3, du_u2)] {
            let (mut u, mut v, mut a) = (s.u[i], s.v[i], s.a[i]);
            c.advance(du, &mut u, &mut v, &mut a);
            next.u[i] = u;
            next.v[i] = v;
            next.a[i] = a;
        }

        // Eqs 20–22 give f_v = K̄u − M(a0u + a2u̇ + a3ü) − C(a1u + a4u̇ + a5ü),
        // which is M ü + C u̇ + K u at t + Δt; this form avoids subtracting
        // the large a0·M terms from each other.
        let f = self.interaction_force(&next);
        let (y_1, y_2) = (f[2] / p.k_t1, f[3] / p.k_t2);
        if !(y_1.is_finite() && y_2.is_finite() && next.to_array().iter().all(|x| x.is_finite())) {
            return Err(InverseError::Overflow { acc_s, pitch_rate });
        }
        Ok(Estimate {
            y_1,
            y_2,
            state: next,
        })
    }

    /// Accepts an estimate's state as the committed one.
    pub fn commit(&mut self, estimate: &Estimate) {
        self.state = estimate.state;
    }

    /// Trial and commit in one.
    pub fn step(&mut self, dt: f64, acc_s: f64, pitch_rate: f64) -> Result<Estimate, InverseError> {
        let e = self.trial(dt, acc_s, pitch_rate)?;
        self.commit(&e);
        Ok(e)
    }

    fn interaction_force(&self, s: &VehicleState) -> Vector4<f64> {
        self.m * s.a + self.c * s.v + self.k * s.u
    }
}

/// Runs the direct method over whole sample series at time points `t`
/// (`t[0]` is the start, where the car rests on (y_1,start, y_2,start)).
/// Returns (y_1, y_2) at every time point.
pub fn estimate_profile(
    params: HalfCarParams,
    gamma: f64,
    t: &[f64],
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: (f64, f64),
) -> Result<Vec<(f64, f64)>, InverseError> {
    HalfCarError::check_counts(
        t.len(),
        &[("acc_s", acc_s.len()), ("pitch_rate", pitch_rate.len())],
    )?;
    let mut inv = DirectInverse::new(params, gamma, y_start.0, y_start.1)?;
    let mut out = Vec::with_capacity(t.len());
    if t.is_empty() {
        return Ok(out);
    }
    out.push(y_start);
    for k in 1..t.len() {
        let e = inv.step(t[k] - t[k - 1], acc_s[k], pitch_rate[k])?;
        out.push((e.y_1, e.y_2));
    }
    Ok(out)
}
