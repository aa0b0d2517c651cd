//! The 4-DOF half-car of section 2.1 (eqs 1–7): parameters, matrices and
//! the forward Newmark step on a given surface profile.
//!
//! Degrees of freedom u = {u_s, θ_s, u_u1, u_u2}, measured from the static
//! equilibrium on a flat surface at y = 0, upward positive, θ_s positive
//! when the front (axle 1, at +D_1) rises. Gravity therefore appears only in
//! the wheel forces on the surface, F_i = W_i + K_t,i (y_i − u_ui).

use nalgebra::{Matrix2, Matrix4, Matrix4x2, Vector2, Vector4};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::numerics::newmark::{Constants, Newmark, NewmarkError};

/// Errors of the half-car model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HalfCarError {
    /// A parameter broke its physical rule.
    #[error("half-car parameter {0}")]
    Parameter(Invalid),
    /// An input sample is NaN or infinite.
    #[error("half-car input {name} = {value} is not finite")]
    Input {
        /// The input's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The sample series given to a batch solver differ in length.
    #[error("{what}: expected {expected} samples, got {got}")]
    SampleCount {
        /// Which series is short or long.
        what: &'static str,
        /// Its expected length (that of the time series).
        expected: usize,
        /// Its actual length.
        got: usize,
    },
    /// Bad Newmark constant or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
}

/// The properties of Table 1. Field names in serde form follow the FMU
/// variable names (`m_s`, `I_s`, `K_s1`, …).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalfCarParams {
    /// Body (sprung) mass m_s, kg.
    pub m_s: f64,
    /// Pitch moment of inertia I_s, kg m².
    #[serde(rename = "I_s")]
    pub i_s: f64,
    /// Axle (unsprung) mass of axle 1, kg.
    pub m_u1: f64,
    /// Axle (unsprung) mass of axle 2, kg.
    pub m_u2: f64,
    /// Suspension stiffness of axle 1, N/m.
    #[serde(rename = "K_s1")]
    pub k_s1: f64,
    /// Suspension stiffness of axle 2, N/m.
    #[serde(rename = "K_s2")]
    pub k_s2: f64,
    /// Suspension damping of axle 1, N s/m.
    #[serde(rename = "C_s1")]
    pub c_s1: f64,
    /// Suspension damping of axle 2, N s/m.
    #[serde(rename = "C_s2")]
    pub c_s2: f64,
    /// Tyre stiffness of axle 1, N/m.
    #[serde(rename = "K_t1")]
    pub k_t1: f64,
    /// Tyre stiffness of axle 2, N/m.
    #[serde(rename = "K_t2")]
    pub k_t2: f64,
    /// Distance of axle 1 (the leading one) ahead of the centre of gravity, m.
    #[serde(rename = "D_1")]
    pub d_1: f64,
    /// Distance of axle 2 behind the centre of gravity, m.
    #[serde(rename = "D_2")]
    pub d_2: f64,
}

impl HalfCarError {
    /// Checks that every series (name, length) has `expected` samples.
    pub fn check_counts(expected: usize, series: &[(&'static str, usize)]) -> Result<(), Self> {
        match series.iter().find(|(_, got)| *got != expected) {
            Some(&(what, got)) => Err(Self::SampleCount {
                what,
                expected,
                got,
            }),
            None => Ok(()),
        }
    }
}

impl HalfCarParams {
    /// Table 1, "Half-Car and track model" column.
    pub const TRACK: Self = Self {
        m_s: 16_200.0,
        i_s: 111_193.0,
        m_u1: 700.0,
        m_u2: 1_100.0,
        k_s1: 4.0e5,
        k_s2: 1.0e6,
        c_s1: 1.0e4,
        c_s2: 2.0e4,
        k_t1: 1.75e6,
        k_t2: 3.5e6,
        d_1: 4.13,
        d_2: 4.13,
    };

    /// Table 1, "Half-Car and road model" column.
    pub const ROAD: Self = Self {
        i_s: 93_457.0,
        d_1: 2.375,
        d_2: 2.375,
        ..Self::TRACK
    };

    /// The parameters with their FMU names, in the interface order.
    pub fn named(&self) -> [(&'static str, f64); 12] {
        [
            ("m_s", self.m_s),
            ("I_s", self.i_s),
            ("m_u1", self.m_u1),
            ("m_u2", self.m_u2),
            ("K_s1", self.k_s1),
            ("K_s2", self.k_s2),
            ("C_s1", self.c_s1),
            ("C_s2", self.c_s2),
            ("K_t1", self.k_t1),
            ("K_t2", self.k_t2),
            ("D_1", self.d_1),
            ("D_2", self.d_2),
        ]
    }

    /// The parameters from values in the order of [`Self::named`].
    pub fn from_array(v: [f64; 12]) -> Self {
        let [m_s, i_s, m_u1, m_u2, k_s1, k_s2, c_s1, c_s2, k_t1, k_t2, d_1, d_2] = v;
        Self {
            m_s,
            i_s,
            m_u1,
            m_u2,
            k_s1,
            k_s2,
            c_s1,
            c_s2,
            k_t1,
            k_t2,
            d_1,
            d_2,
        }
    }

    /// Masses, stiffnesses and lengths finite and > 0; dampings finite and ≥ 0.
    pub fn validate(&self) -> Result<(), HalfCarError> {
        for (name, value) in self.named() {
            let damping = name.starts_with("C_");
            let ok = value.is_finite() && if damping { value >= 0.0 } else { value > 0.0 };
            if !ok {
                let rule = if damping {
                    "finite and >= 0"
                } else {
                    "finite and > 0"
                };
                return Err(HalfCarError::Parameter(Invalid { name, value, rule }));
            }
        }
        Ok(())
    }

    /// Axle spacing D_1 + D_2, m: x_2 = x_1 − wheelbase.
    pub fn wheelbase(&self) -> f64 {
        self.d_1 + self.d_2
    }

    /// Tyre stiffnesses {K_t1, K_t2}.
    pub fn tyre_stiffness(&self) -> Vector2<f64> {
        Vector2::new(self.k_t1, self.k_t2)
    }

    /// Mass matrix M_v (eq 5).
    pub fn mass_matrix(&self) -> Matrix4<f64> {
        Matrix4::from_diagonal(&Vector4::new(self.m_s, self.i_s, self.m_u1, self.m_u2))
    }

    /// Damping matrix C_v (eq 6).
    pub fn damping_matrix(&self) -> Matrix4<f64> {
        suspension_matrix(self.c_s1, self.c_s2, self.d_1, self.d_2)
    }

    /// Stiffness matrix K_v (eq 7): the suspension pattern of eq 6 plus the
    /// tyre springs on the axle diagonal.
    pub fn stiffness_matrix(&self) -> Matrix4<f64> {
        let mut k = suspension_matrix(self.k_s1, self.k_s2, self.d_1, self.d_2);
        k[(2, 2)] += self.k_t1;
        k[(3, 3)] += self.k_t2;
        k
    }

    /// Interaction force vector f_v = {0, 0, K_t1 y_1, K_t2 y_2} (eqs 3–4).
    pub fn interaction_force(&self, y_1: f64, y_2: f64) -> Vector4<f64> {
        Vector4::new(0.0, 0.0, self.k_t1 * y_1, self.k_t2 * y_2)
    }

    /// Static wheel loads W_1, W_2 in N for gravity `g`.
    pub fn static_wheel_loads(&self, g: f64) -> Vector2<f64> {
        let l = self.wheelbase();
        Vector2::new(
            g * (self.m_s * self.d_2 / l + self.m_u1),
            g * (self.m_s * self.d_1 / l + self.m_u2),
        )
    }

    /// Undamped natural frequencies in Hz, ascending.
    pub fn natural_frequencies(&self) -> [f64; 4] {
        // M is diagonal: M^-1/2 K M^-1/2 is symmetric with the same eigenvalues as M^-1 K.
        let m = self.mass_matrix().diagonal().map(|x| 1.0 / x.sqrt());
        let s = Matrix4::from_diagonal(&m);
        let a = s * self.stiffness_matrix() * s;
        let mut w2: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
        w2.sort_by(f64::total_cmp);
        let mut f = [0.0; 4];
        for (fi, l) in f.iter_mut().zip(w2) {
            *fi = l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
        }
        f
    }
}

/// How M_v, C_v, K_v and the interaction force change with one parameter:
/// ∂/∂p of M ü + C u̇ + K u = diag(0, 0, K_t1, K_t2) {0, 0, y_1, y_2}.
/// The matrices are linear in every mass, stiffness and damping, so these
/// are exact; `D_1` moves the centre of gravity along a fixed wheelbase
/// (D_2 = wheelbase − D_1: the axles' spacing places the rear profile).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamDerivative {
    /// ∂M_v/∂p.
    pub m: Matrix4<f64>,
    /// ∂C_v/∂p.
    pub c: Matrix4<f64>,
    /// ∂K_v/∂p.
    pub k: Matrix4<f64>,
    /// ∂{K_t1, K_t2}/∂p: the interaction force's change per unit profile.
    pub kt: Vector2<f64>,
}

impl HalfCarParams {
    /// The derivative of the model's matrices with respect to parameter
    /// `index` of [`Self::named`]; `None` for `D_2` (the wheelbase is held,
    /// so D_2 is not free beside D_1) and out-of-range indices.
    pub fn derivative(&self, index: usize) -> Option<ParamDerivative> {
        let zero = Matrix4::zeros();
        let mut d = ParamDerivative {
            m: zero,
            c: zero,
            k: zero,
            kt: Vector2::zeros(),
        };
        let (d1, d2) = (self.d_1, self.d_2);
        match index {
            0..=3 => d.m[(index, index)] = 1.0,
            4 => d.k = suspension_matrix(1.0, 0.0, d1, d2),
            5 => d.k = suspension_matrix(0.0, 1.0, d1, d2),
            6 => d.c = suspension_matrix(1.0, 0.0, d1, d2),
            7 => d.c = suspension_matrix(0.0, 1.0, d1, d2),
            8 | 9 => {
                d.k[(index - 6, index - 6)] = 1.0;
                d.kt[index - 8] = 1.0;
            }
            10 => {
                d.k = suspension_d1_derivative(self.k_s1, self.k_s2, d1, d2);
                d.c = suspension_d1_derivative(self.c_s1, self.c_s2, d1, d2);
            }
            _ => return None,
        }
        Some(d)
    }
}

/// ∂/∂D_1 of [`suspension_matrix`] with D_1 + D_2 held.
fn suspension_d1_derivative(s1: f64, s2: f64, d1: f64, d2: f64) -> Matrix4<f64> {
    let c = s1 + s2;
    Matrix4::new(
        0.0,
        c,
        0.0,
        0.0,
        c,
        2.0 * (d1 * s1 - d2 * s2),
        -s1,
        -s2,
        0.0,
        -s1,
        0.0,
        0.0,
        0.0,
        -s2,
        0.0,
        0.0,
    )
}

/// The pattern shared by C_v and the suspension part of K_v (eqs 6–7).
fn suspension_matrix(s1: f64, s2: f64, d1: f64, d2: f64) -> Matrix4<f64> {
    let c = d1 * s1 - d2 * s2;
    Matrix4::new(
        s1 + s2,
        c,
        -s1,
        -s2,
        c,
        d1 * d1 * s1 + d2 * d2 * s2,
        -d1 * s1,
        d2 * s2,
        -s1,
        -d1 * s1,
        s1,
        0.0,
        -s2,
        d2 * s2,
        0.0,
        s2,
    )
}

/// Displacements, velocities and accelerations of the four DOFs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleState {
    /// u = {u_s, θ_s, u_u1, u_u2}.
    pub u: Vector4<f64>,
    /// u̇.
    pub v: Vector4<f64>,
    /// ü.
    pub a: Vector4<f64>,
}

impl VehicleState {
    /// Sprung-mass bounce acceleration ü_s, the 'measured' signal.
    pub fn acc_s(&self) -> f64 {
        self.a[0]
    }

    /// Pitch rate θ̇_s, the other 'measured' signal.
    pub fn pitch_rate(&self) -> f64 {
        self.v[1]
    }

    /// u, u̇, ü as 12 numbers (for saving a state).
    pub fn to_array(&self) -> [f64; 12] {
        std::array::from_fn(|i| [&self.u, &self.v, &self.a][i / 4][i % 4])
    }

    /// The inverse of [`Self::to_array`]; None unless 12 finite numbers.
    pub fn from_slice(x: &[f64]) -> Option<Self> {
        if x.len() != 12 || !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(Self {
            u: Vector4::from_column_slice(&x[0..4]),
            v: Vector4::from_column_slice(&x[4..8]),
            a: Vector4::from_column_slice(&x[8..12]),
        })
    }

    /// Advances every DOF by the increments `du` with the constants `c`.
    pub fn advanced(&self, c: &Constants, du: Vector4<f64>) -> Self {
        let mut next = *self;
        for i in 0..4 {
            let (mut u, mut v, mut a) = (next.u[i], next.v[i], next.a[i]);
            c.advance(du[i], &mut u, &mut v, &mut a);
            next.u[i] = u;
            next.v[i] = v;
            next.a[i] = a;
        }
        next
    }
}

/// The effective system of one step size: K̄⁻¹ (eq 20) and the response
/// to a unit profile under each axle.
#[derive(Debug, Clone, Copy)]
struct StepSystem {
    consts: Constants,
    k_eff_inv: Matrix4<f64>,
    influence: Matrix4x2<f64>,
}

/// The half-car as a forward model: a committed state and trial steps.
///
/// `trial` solves the step from the committed state without changing it,
/// so a co-simulation master may solve the same step again with other
/// inputs; `commit` accepts a trial state.
#[derive(Debug, Clone)]
pub struct HalfCar {
    params: HalfCarParams,
    newmark: Newmark,
    m: Matrix4<f64>,
    c: Matrix4<f64>,
    k: Matrix4<f64>,
    k_inv: Matrix4<f64>,
    state: VehicleState,
    system: Option<StepSystem>,
}

impl HalfCar {
    /// A half-car at rest in static equilibrium on a flat profile y = 0.
    pub fn new(params: HalfCarParams, gamma: f64) -> Result<Self, HalfCarError> {
        params.validate()?;
        let newmark = Newmark::new(gamma)?;
        let k = params.stiffness_matrix();
        // K_v is positive definite for positive stiffnesses and lengths.
        let k_inv = k
            .cholesky()
            .map(|ch| ch.inverse())
            .ok_or(HalfCarError::Parameter(Invalid {
                name: "K_s1",
                value: params.k_s1,
                rule: "such that K_v is positive definite",
            }))?;
        Ok(Self {
            params,
            newmark,
            m: params.mass_matrix(),
            c: params.damping_matrix(),
            k,
            k_inv,
            state: VehicleState::default(),
            system: None,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &HalfCarParams {
        &self.params
    }

    /// The Newmark scheme.
    pub fn newmark(&self) -> Newmark {
        self.newmark
    }

    /// The committed state.
    pub fn state(&self) -> &VehicleState {
        &self.state
    }

    /// Replaces the committed state (free vibration tests, FMU restore).
    pub fn set_state(&mut self, state: VehicleState) {
        self.state = state;
    }

    /// The static equilibrium K u = f on the profile (y_1, y_2), at rest.
    pub fn static_state(&self, y_1: f64, y_2: f64) -> Result<VehicleState, HalfCarError> {
        check_finite("y_1", y_1)?;
        check_finite("y_2", y_2)?;
        Ok(VehicleState {
            u: self.k_inv * self.params.interaction_force(y_1, y_2),
            ..VehicleState::default()
        })
    }

    /// Puts the car at rest in static equilibrium on (y_1, y_2).
    pub fn rest_on(&mut self, y_1: f64, y_2: f64) -> Result<(), HalfCarError> {
        self.state = self.static_state(y_1, y_2)?;
        Ok(())
    }

    /// The static response to a unit profile under each axle (K⁻¹ f per unit y).
    pub fn static_influence(&self) -> Matrix4x2<f64> {
        self.k_inv.fixed_columns::<2>(2) * Matrix2::from_diagonal(&self.params.tyre_stiffness())
    }

    // Makes sure `self.system` holds the effective system of `dt`.
    fn ensure_system(&mut self, dt: f64) -> Result<(), HalfCarError> {
        if self.system.as_ref().is_some_and(|s| s.consts.dt == dt) {
            return Ok(());
        }
        let consts = self.newmark.constants(dt)?;
        let k_eff = self.k + consts.a0 * self.m + consts.a1 * self.c;
        let k_eff_inv = k_eff
            .cholesky()
            .map(|ch| ch.inverse())
            .ok_or(HalfCarError::Newmark(NewmarkError::Step(dt)))?;
        let influence =
            k_eff_inv.fixed_columns::<2>(2) * Matrix2::from_diagonal(&self.params.tyre_stiffness());
        let s = StepSystem {
            consts,
            k_eff_inv,
            influence,
        };
        self.system = Some(s);
        Ok(())
    }

    /// The step's displacement increment with y = 0 (from the committed
    /// state alone) and the increment per unit profile under each axle, so
    /// that u(t + Δt) − u(t) = free + influence · y. The monolithic solver
    /// couples these to the rail.
    pub fn step_response(
        &mut self,
        dt: f64,
    ) -> Result<(Constants, Vector4<f64>, Matrix4x2<f64>), HalfCarError> {
        self.ensure_system(dt)?;
        let s = self.system.as_ref().expect("ensured above");
        let (c, st) = (&s.consts, &self.state);
        // Increment form: K̄ Δu = f − K u + M(a2 u̇ + a3 ü) + C(a4 u̇ + a5 ü).
        let inertia =
            st.v.zip_map(&st.a, |v, a| c.inertia_increment_history(v, a));
        let damping =
            st.v.zip_map(&st.a, |v, a| c.damping_increment_history(v, a));
        let free = s.k_eff_inv * (self.m * inertia + self.c * damping - self.k * st.u);
        Ok((s.consts, free, s.influence))
    }

    /// The state at t + Δt on the profile (y_1, y_2) at t + Δt, from the
    /// committed state; the committed state is unchanged.
    pub fn trial(&mut self, dt: f64, y_1: f64, y_2: f64) -> Result<VehicleState, HalfCarError> {
        check_finite("y_1", y_1)?;
        check_finite("y_2", y_2)?;
        let (c, free, influence) = self.step_response(dt)?;
        let du = free + influence * Vector2::new(y_1, y_2);
        Ok(self.state.advanced(&c, du))
    }

    /// The state at t + Δt under the external force `f` at t + Δt (in
    /// place of the profile's K_t y), committed. The same Newmark step as
    /// [`Self::step`]: the response of a parameter sensitivity or of an
    /// initial condition runs through it.
    pub fn step_forced(&mut self, dt: f64, f: Vector4<f64>) -> Result<VehicleState, HalfCarError> {
        if let Some(i) = f.iter().position(|v| !v.is_finite()) {
            return Err(HalfCarError::Input {
                name: ["f_s", "f_theta", "f_u1", "f_u2"][i],
                value: f[i],
            });
        }
        let (c, free, _) = self.step_response(dt)?;
        let s = self.system.as_ref().expect("ensured by step_response");
        let du = free + s.k_eff_inv * f;
        self.state = self.state.advanced(&c, du);
        Ok(self.state)
    }

    /// ∂F/∂y: how the wheel forces of [`HalfCar::wheel_forces`] change with
    /// the profile under each axle, for the step of size `dt` from any
    /// committed state (`None`: the static equilibrium). The step is
    /// linear and time-invariant, so this depends on `dt` alone:
    /// ∂F_i/∂y_j = K_t,i (δ_ij − ∂u_ui/∂y_j).
    pub fn force_sensitivity(&mut self, dt: Option<f64>) -> Result<Matrix2<f64>, HalfCarError> {
        let influence = match dt {
            None => self.static_influence(),
            Some(h) => self.step_response(h)?.2,
        };
        let kt = self.params.tyre_stiffness();
        Ok(Matrix2::from_fn(|i, j| {
            kt[i] * (f64::from(u8::from(i == j)) - influence[(2 + i, j)])
        }))
    }

    /// Accepts a state as the committed one.
    pub fn commit(&mut self, state: VehicleState) {
        self.state = state;
    }

    /// Trial and commit in one.
    pub fn step(&mut self, dt: f64, y_1: f64, y_2: f64) -> Result<VehicleState, HalfCarError> {
        let s = self.trial(dt, y_1, y_2)?;
        self.commit(s);
        Ok(s)
    }

    /// Force of each wheel on the surface, downward positive, with the
    /// static wheel loads `w` ([`HalfCarParams::static_wheel_loads`], which
    /// the caller computes once): F_i = W_i + K_t,i (y_i − u_ui).
    pub fn wheel_forces(
        &self,
        state: &VehicleState,
        y_1: f64,
        y_2: f64,
        w: &Vector2<f64>,
    ) -> Vector2<f64> {
        let kt = self.params.tyre_stiffness();
        Vector2::new(
            w[0] + kt[0] * (y_1 - state.u[2]),
            w[1] + kt[1] * (y_2 - state.u[3]),
        )
    }

    /// Mechanical energy ½u̇ᵀMu̇ + ½uᵀKu of a state.
    pub fn energy(&self, state: &VehicleState) -> f64 {
        0.5 * state.v.dot(&(self.m * state.v)) + 0.5 * state.u.dot(&(self.k * state.u))
    }
}

fn check_finite(name: &'static str, value: f64) -> Result<(), HalfCarError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(HalfCarError::Input { name, value })
    }
}

/// Runs the half-car over a rigid profile sampled at the time points
/// `t[0] < t[1] < …`, starting at rest in static equilibrium on
/// (`y_1[0]`, `y_2[0]`). Returns the state at every time point.
pub fn simulate_rigid(
    params: HalfCarParams,
    gamma: f64,
    t: &[f64],
    y_1: &[f64],
    y_2: &[f64],
) -> Result<Vec<VehicleState>, HalfCarError> {
    HalfCarError::check_counts(t.len(), &[("y_1", y_1.len()), ("y_2", y_2.len())])?;
    let mut car = HalfCar::new(params, gamma)?;
    let mut out = Vec::with_capacity(t.len());
    if t.is_empty() {
        return Ok(out);
    }
    car.rest_on(y_1[0], y_2[0])?;
    out.push(*car.state());
    for k in 1..t.len() {
        out.push(car.step(t[k] - t[k - 1], y_1[k], y_2[k])?);
    }
    Ok(out)
}
