//! The vehicle's parameters from a pass over a surveyed section: maximum
//! likelihood on the forward model, by Levenberg–Marquardt with exact
//! sensitivities.
//!
//! Over a section whose profile is known, the half-car's response is a
//! function of its parameters alone (and of the state it entered the
//! section in). With white sensor noise of standard deviations σ_a, σ_r the
//! likelihood is maximal where Σ (r_a/σ_a)² + Σ (r_r/σ_r)² is least, r the
//! measured minus the modelled bounce acceleration and pitch rate: a
//! nonlinear least-squares problem in a dozen unknowns. Levenberg–Marquardt
//! solves it in a few iterations from Table 1, and its Gauss–Newton matrix
//! at the solution is the Fisher information, which gives the standard
//! errors and the combinations the data determine. (EM with the Kalman
//! smoother would also give the maximum but converges linearly and needs
//! the smoother at every step; here the profile is known, so nothing is
//! hidden but the entry state, which is four displacements and four
//! velocities fitted with the rest.)
//!
//! The sensitivities are exact for the discrete model: differentiating
//! M ü + C u̇ + K u = K_t y by a parameter p gives the same equation for
//! ∂u/∂p under the force ∂K_t/∂p y − ∂M/∂p ü − ∂C/∂p u̇ − ∂K/∂p u, and
//! Newmark's relations between u, u̇, ü are linear and parameter-free, so
//! the same integrator run on that force is the derivative of the run.
//!
//! What the data cannot determine: scaling every mass, stiffness and
//! damping by one factor leaves the response unchanged, so one of them
//! must be held (by default the body mass m_s; a weighbridge knows it).
//! The wheelbase D_1 + D_2 is held too (it places the rear axle's profile);
//! D_1 then moves the centre of gravity along it. The profile estimators
//! are invariant under the same scaling, so a vehicle calibrated with a
//! wrong m_s estimates the same profile.
//!
//! The forward model rides a rigid surface: on a railway track it ignores
//! the rail's deflection under the wheel, which a surveyed (unloaded) rail
//! geometry does not contain.

use nalgebra::{DMatrix, DVector, Matrix4, SymmetricEigen, Vector4};
use serde::Serialize;
use thiserror::Error;

use crate::estimate::kalman::RigidPass;
use crate::numerics::invalid::Invalid;
use crate::numerics::lm::Damping;
use crate::profile::road::{Profile, ProfileError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};

/// Errors of the calibration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CalibrateError {
    /// Too short a pass for the unknowns.
    #[error("{got} samples: a calibration needs at least {need} (20 per unknown, and 1 s)")]
    TooFewSamples {
        /// Samples given.
        got: usize,
        /// Samples needed.
        need: usize,
    },
    /// The series differ in length.
    #[error("{what}: {got} samples, expected {expected} (as x_front)")]
    SampleCount {
        /// Which series.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The positions' length.
        expected: usize,
    },
    /// A sample is NaN or infinite.
    #[error("sample {index}: {what} = {value} is not finite")]
    NotFinite {
        /// Which series.
        what: &'static str,
        /// 0-based sample index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// An axle leaves the surveyed profile.
    #[error(
        "the {axle} axle is at {x:.3} m at sample {index}, outside the surveyed profile \
         [{start:.3}, {end:.3}] m: cut the pass to the section"
    )]
    OutsideProfile {
        /// "front" or "rear".
        axle: &'static str,
        /// 0-based sample index.
        index: usize,
        /// Its position, m.
        x: f64,
        /// The survey's first x, m.
        start: f64,
        /// Its last x, m.
        end: f64,
    },
    /// A parameter name not in Table 1.
    #[error("unknown vehicle parameter {0} (expected one of m_s, I_s, m_u1, m_u2, K_s1, K_s2, C_s1, C_s2, K_t1, K_t2, D_1, D_2)")]
    UnknownParameter(String),
    /// An option broke its rule.
    #[error("{0}")]
    Option(Invalid),
    /// No mass, stiffness or damping is held: the common scale is free.
    #[error(
        "no mass, stiffness or damping is held fixed: scaling all of them by one factor \
         does not change the response, so one must be fixed (m_s by default)"
    )]
    ScaleFree,
    /// The fit found no minimum.
    #[error("the fit did not converge in {iterations} iterations; least determined: {weakest}")]
    NotConverged {
        /// Iterations run.
        iterations: usize,
        /// The least determined combination, as text.
        weakest: String,
    },
    /// The data leave a combination of parameters undetermined.
    #[error(
        "this pass does not determine {combination} (relative standard error {std:.2}): \
         fix one of its parameters (--fix NAME) or use a longer or rougher section"
    )]
    Undetermined {
        /// The combination, as text.
        combination: String,
        /// Its relative standard error.
        std: f64,
    },
    /// The vehicle model refused a parameter set or a step.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// The profile failed.
    #[error(transparent)]
    Profile(#[from] ProfileError),
}

/// A combination of log-parameters determined with relative standard
/// error above this is refused as undetermined.
pub const UNDETERMINED_STD: f64 = 0.5;

// A relative standard error this large means the data say nothing at all.
const NO_INFORMATION_STD: f64 = 1e3;

/// How the calibration runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CalibrateOptions {
    /// Table 1 names held at the start vehicle's values (`D_2` is always
    /// held through the wheelbase). At least one mass, stiffness or
    /// damping must be among them.
    pub fixed: Vec<String>,
    /// Internal model steps per sample (the data come from a continuous
    /// vehicle; Newmark's error falls with the square of the step).
    pub substeps: usize,
    /// Sensor white-noise standard deviations (m/s², rad/s): the weights,
    /// or the starting weights when `estimate_noise`.
    pub noise: (f64, f64),
    /// Re-estimate the noise from the fit's residuals until it settles
    /// (the maximum of the likelihood over the noise too).
    pub estimate_noise: bool,
    /// Most Levenberg–Marquardt iterations (over all noise updates).
    pub max_iterations: usize,
}

impl Default for CalibrateOptions {
    fn default() -> Self {
        Self {
            fixed: vec!["m_s".into()],
            substeps: 4,
            noise: (0.01, 1e-4),
            estimate_noise: true,
            max_iterations: 200,
        }
    }
}

/// One parameter's estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterEstimate {
    /// Table 1 name.
    pub name: &'static str,
    /// The start value.
    pub start: f64,
    /// The estimate.
    pub value: f64,
    /// Its standard error (0 for a held parameter).
    pub std_error: f64,
    /// Whether it was fitted.
    pub free: bool,
}

/// A combination of the free parameters' logarithms, an eigenvector of
/// their information matrix (the entry state and the biases marginalised).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Combination {
    /// The relative standard error of the combination.
    pub std: f64,
    /// The unit-norm weights of ln p, largest first (those above 0.1).
    pub weights: Vec<(&'static str, f64)>,
}

impl Combination {
    /// As text: `0.71 ln K_t1 − 0.70 ln m_u1`.
    pub fn text(&self) -> String {
        let mut s = String::new();
        for (i, (name, w)) in self.weights.iter().enumerate() {
            let sign = if *w < 0.0 { "-" } else { "+" };
            if i == 0 {
                s.push_str(&format!(
                    "{}{:.2} ln {name}",
                    if *w < 0.0 { "-" } else { "" },
                    w.abs()
                ));
            } else {
                s.push_str(&format!(" {sign} {:.2} ln {name}", w.abs()));
            }
        }
        s
    }
}

/// The calibrated vehicle and how well the pass determines it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Calibration {
    /// The calibrated parameters.
    #[serde(skip)]
    pub params: HalfCarParams,
    /// Every Table 1 parameter: start, estimate, standard error.
    pub parameters: Vec<ParameterEstimate>,
    /// The sensors' constant biases (m/s², rad/s), fitted with the rest.
    pub bias: (f64, f64),
    /// Their standard errors.
    pub bias_std: (f64, f64),
    /// The noise the weights assume at the end (the residuals' RMS when
    /// estimated).
    pub noise: (f64, f64),
    /// RMS of the residuals, m/s² and rad/s.
    pub residual_rms: (f64, f64),
    /// Lag-one autocorrelation of each channel's residuals: near 0 when
    /// the model explains everything but white noise.
    pub residual_lag1: (f64, f64),
    /// The combinations of free parameters, least determined first.
    pub combinations: Vec<Combination>,
    /// Levenberg–Marquardt iterations.
    pub iterations: usize,
    /// Residuals per sample (acceleration, pitch rate).
    #[serde(skip)]
    pub residuals: Vec<(f64, f64)>,
}

/// Calibrates the vehicle from `pass` over the surveyed `profile`,
/// starting from `start` (Table 1 or a guess).
pub fn calibrate(
    start: HalfCarParams,
    pass: &RigidPass,
    profile: &Profile,
    options: &CalibrateOptions,
) -> Result<Calibration, CalibrateError> {
    let problem = Problem::new(start, pass, profile, options)?;
    problem.solve()
}

const NAMES: [&str; 12] = [
    "m_s", "I_s", "m_u1", "m_u2", "K_s1", "K_s2", "C_s1", "C_s2", "K_t1", "K_t2", "D_1", "D_2",
];
const GAMMA: f64 = 0.5;
// χ² units: a change of 1 moves a parameter by one standard error.
const CONVERGED_CHI2: f64 = 1e-6;
// The entry state (4 displacements, 4 velocities) and the two biases.
const NUISANCE: usize = 10;

/// The fixed data of one calibration.
struct Problem<'a> {
    start: HalfCarParams,
    pass: &'a RigidPass<'a>,
    options: &'a CalibrateOptions,
    /// Indices (in [`NAMES`]) of the fitted parameters.
    free: Vec<usize>,
    /// The profile under each axle at every internal step.
    y: Vec<(f64, f64)>,
    /// Internal step, s.
    h: f64,
}

/// A point of the search: the parameters and the nuisance values.
#[derive(Clone)]
struct Point {
    theta: DVector<f64>,
}

/// The model's outputs at the samples and its states at every internal step.
struct Run {
    predicted: Vec<(f64, f64)>,
    states: Vec<VehicleState>,
}

impl<'a> Problem<'a> {
    fn new(
        start: HalfCarParams,
        pass: &'a RigidPass<'a>,
        profile: &Profile,
        options: &'a CalibrateOptions,
    ) -> Result<Self, CalibrateError> {
        start.validate()?;
        let n = pass.x_front.len();
        for (what, len) in [
            ("acc_s", pass.acc_s.len()),
            ("pitch_rate", pass.pitch_rate.len()),
        ] {
            if len != n {
                return Err(CalibrateError::SampleCount {
                    what,
                    got: len,
                    expected: n,
                });
            }
        }
        for (what, v) in [
            ("x_front", pass.x_front),
            ("acc_s", pass.acc_s),
            ("pitch_rate", pass.pitch_rate),
        ] {
            if let Some(index) = v.iter().position(|x| !x.is_finite()) {
                return Err(CalibrateError::NotFinite {
                    what,
                    index,
                    value: v[index],
                });
            }
        }
        if !(pass.dt.is_finite() && pass.dt > 0.0) {
            return Err(CalibrateError::Option(Invalid {
                name: "dt",
                value: pass.dt,
                rule: "finite and > 0",
            }));
        }
        if !(1..=100).contains(&options.substeps) {
            return Err(CalibrateError::Option(Invalid {
                name: "substeps",
                value: options.substeps as f64,
                rule: "in 1..=100",
            }));
        }
        for (name, value) in [
            ("noise_acc", options.noise.0),
            ("noise_pitch_rate", options.noise.1),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CalibrateError::Option(Invalid {
                    name,
                    value,
                    rule: "finite and > 0",
                }));
            }
        }
        let free = free_parameters(&options.fixed)?;
        let need = (20 * (free.len() + NUISANCE)).max((1.0 / pass.dt).ceil() as usize);
        if n < need {
            return Err(CalibrateError::TooFewSamples { got: n, need });
        }
        let s = options.substeps;
        let wheelbase = start.wheelbase();
        let (first, last) = profile.span();
        let mut y = Vec::with_capacity((n - 1) * s + 1);
        for k in 0..n {
            for (axle, x) in [
                ("front", pass.x_front[k]),
                ("rear", pass.x_front[k] - wheelbase),
            ] {
                if x < first || x > last {
                    return Err(CalibrateError::OutsideProfile {
                        axle,
                        index: k,
                        x,
                        start: first,
                        end: last,
                    });
                }
            }
        }
        for k in 0..n {
            let steps = if k + 1 < n { s } else { 1 };
            for i in 0..steps {
                // The position is linear in time within a sample period.
                let x = if i == 0 {
                    pass.x_front[k]
                } else {
                    let f = i as f64 / s as f64;
                    pass.x_front[k] + f * (pass.x_front[k + 1] - pass.x_front[k])
                };
                y.push((profile.elevation(x)?, profile.elevation(x - wheelbase)?));
            }
        }
        Ok(Self {
            start,
            pass,
            options,
            free,
            y,
            h: pass.dt / s as f64,
        })
    }

    fn samples(&self) -> usize {
        self.pass.x_front.len()
    }

    /// The parameters of a point (D_2 follows D_1 along the wheelbase).
    fn params(&self, p: &Point) -> Result<HalfCarParams, HalfCarError> {
        params_at(self.start, &self.free, p.theta.as_slice())
    }

    fn nuisance(&self, p: &Point) -> (f64, f64, Vector4<f64>, Vector4<f64>) {
        let o = self.free.len();
        let t = &p.theta;
        (
            t[o],
            t[o + 1],
            Vector4::new(t[o + 2], t[o + 3], t[o + 4], t[o + 5]),
            Vector4::new(t[o + 6], t[o + 7], t[o + 8], t[o + 9]),
        )
    }

    /// The start: the start vehicle at rest in equilibrium on the entry
    /// profile, no bias.
    fn start_point(&self) -> Result<Point, CalibrateError> {
        let car = HalfCar::new(self.start, GAMMA)?;
        let rest = car.static_state(self.y[0].0, self.y[0].1)?;
        let mut theta: Vec<f64> = self
            .free
            .iter()
            .map(|&i| self.start.named()[i].1.ln())
            .collect();
        theta.extend([0.0, 0.0]);
        theta.extend(rest.u.iter());
        theta.extend([0.0; 4]);
        Ok(Point {
            theta: DVector::from_vec(theta),
        })
    }

    /// Runs the model from the state (u0, v0) on the known profile.
    fn run(&self, params: HalfCarParams, p: &Point) -> Result<Run, HalfCarError> {
        let (b_acc, b_rate, u0, v0) = self.nuisance(p);
        let mut car = HalfCar::new(params, GAMMA)?;
        let (m, c, k) = (
            params.mass_matrix(),
            params.damping_matrix(),
            params.stiffness_matrix(),
        );
        let (y1, y2) = self.y[0];
        let f0 = params.interaction_force(y1, y2);
        let a0 = solve_diagonal(&m, f0 - c * v0 - k * u0);
        car.set_state(VehicleState {
            u: u0,
            v: v0,
            a: a0,
        });
        let mut states = Vec::with_capacity(self.y.len());
        states.push(*car.state());
        for &(y1, y2) in &self.y[1..] {
            states.push(car.step(self.h, y1, y2)?);
        }
        let predicted = self
            .sample_states(&states)
            .map(|s| (s.acc_s() + b_acc, s.pitch_rate() + b_rate))
            .collect();
        Ok(Run { predicted, states })
    }

    fn sample_states<'s>(
        &self,
        states: &'s [VehicleState],
    ) -> impl Iterator<Item = &'s VehicleState> + 's {
        states.iter().step_by(self.options.substeps)
    }

    /// The weighted residuals (measured − modelled)/σ, accelerations first.
    fn residuals(&self, run: &Run, noise: (f64, f64)) -> DVector<f64> {
        let n = self.samples();
        DVector::from_fn(2 * n, |i, _| {
            if i < n {
                (self.pass.acc_s[i] - run.predicted[i].0) / noise.0
            } else {
                (self.pass.pitch_rate[i - n] - run.predicted[i - n].1) / noise.1
            }
        })
    }

    /// ∂(modelled)/∂θ, weighted by 1/σ: the Jacobian of −residuals.
    fn jacobian(
        &self,
        params: HalfCarParams,
        run: &Run,
        noise: (f64, f64),
    ) -> Result<DMatrix<f64>, HalfCarError> {
        let n = self.samples();
        let o = self.free.len();
        let mut jac = DMatrix::zeros(2 * n, o + NUISANCE);
        let m = params.mass_matrix();
        let (c, k) = (params.damping_matrix(), params.stiffness_matrix());
        let values = params.named();
        for (col, &i) in self.free.iter().enumerate() {
            let d = params.derivative(i).expect("D_2 is never free");
            // d/d ln p = p d/dp.
            let scale = values[i].1;
            let force = |n: usize| -> Vector4<f64> {
                let s = &run.states[n];
                let (y1, y2) = self.y[n];
                let kt = Vector4::new(0.0, 0.0, d.kt[0] * y1, d.kt[1] * y2);
                scale * (kt - d.m * s.a - d.c * s.v - d.k * s.u)
            };
            let first = VehicleState {
                a: solve_diagonal(&m, force(0)),
                ..VehicleState::default()
            };
            self.put(
                &mut jac,
                col,
                &self.forced_run(params, first, force)?,
                noise,
            );
        }
        put_constant(&mut jac, o, 0..n, 1.0 / noise.0);
        put_constant(&mut jac, o + 1, n..2 * n, 1.0 / noise.1);
        for i in 0..4 {
            let e = Vector4::from_fn(|r, _| f64::from(u8::from(r == i)));
            let from_u = VehicleState {
                u: e,
                a: solve_diagonal(&m, -(k * e)),
                ..VehicleState::default()
            };
            let from_v = VehicleState {
                v: e,
                a: solve_diagonal(&m, -(c * e)),
                ..VehicleState::default()
            };
            self.put(
                &mut jac,
                o + 2 + i,
                &self.forced_run(params, from_u, |_| Vector4::zeros())?,
                noise,
            );
            self.put(
                &mut jac,
                o + 6 + i,
                &self.forced_run(params, from_v, |_| Vector4::zeros())?,
                noise,
            );
        }
        Ok(jac)
    }

    /// Writes a response's sampled outputs, weighted, into column `col`.
    fn put(&self, jac: &mut DMatrix<f64>, col: usize, states: &[VehicleState], noise: (f64, f64)) {
        let n = self.samples();
        for (row, s) in self.sample_states(states).enumerate() {
            jac[(row, col)] = s.acc_s() / noise.0;
            jac[(n + row, col)] = s.pitch_rate() / noise.1;
        }
    }

    /// The model's linear response from `first` under the force `f(step)`.
    fn forced_run(
        &self,
        params: HalfCarParams,
        first: VehicleState,
        f: impl Fn(usize) -> Vector4<f64>,
    ) -> Result<Vec<VehicleState>, HalfCarError> {
        let mut car = HalfCar::new(params, GAMMA)?;
        car.set_state(first);
        let mut states = Vec::with_capacity(self.y.len());
        states.push(first);
        for step in 1..self.y.len() {
            states.push(car.step_forced(self.h, f(step))?);
        }
        Ok(states)
    }

    fn solve(&self) -> Result<Calibration, CalibrateError> {
        let mut point = self.start_point()?;
        let mut noise = self.options.noise;
        let mut iterations = 0;
        let mut damping = Damping::new(1e-3, 1e12);
        loop {
            let params = self.params(&point)?;
            let run = self.run(params, &point)?;
            let r = self.residuals(&run, noise);
            let cost = r.norm_squared();
            let jac = self.jacobian(params, &run, noise)?;
            let jtj = jac.transpose() * &jac;
            let jtr = jac.transpose() * &r;
            // No information at all on a combination (a flat road, a
            // parameter the motion never exercises): no iteration can help.
            if let Some(c) = self
                .combinations(&jtj)
                .first()
                .filter(|c| c.std.is_nan() || c.std >= NO_INFORMATION_STD)
            {
                return Err(CalibrateError::Undetermined {
                    combination: c.text(),
                    std: c.std,
                });
            }
            // Gauss–Newton's predicted decrease of χ²: below CONVERGED_CHI2
            // the point is the minimum to far better than its standard errors.
            let predicted = jtj
                .clone()
                .cholesky()
                .map_or(f64::INFINITY, |ch| jtr.dot(&ch.solve(&jtr)));
            if predicted <= CONVERGED_CHI2 {
                // With the noise estimated, the likelihood's maximum over σ
                // is the residuals' RMS: refit at those weights until settled.
                let rms = residual_rms(self, &run);
                let settled =
                    (rms.0 / noise.0 - 1.0).abs() < 1e-3 && (rms.1 / noise.1 - 1.0).abs() < 1e-3;
                if !self.options.estimate_noise || settled {
                    // The run and Jacobian of the converged point serve the report.
                    return self.report(point, params, run, &jtj, noise, iterations);
                }
                noise = (rms.0.max(1e-12), rms.1.max(1e-15));
                continue;
            }
            loop {
                if iterations >= self.options.max_iterations || damping.exhausted() {
                    return self.not_converged(&jtj, iterations);
                }
                iterations += 1;
                let Some(step) = damping.step(&jtj, &jtr) else {
                    damping.reject();
                    continue;
                };
                let trial = Point {
                    theta: &point.theta + &step,
                };
                let better = self.params(&trial).ok().and_then(|p| {
                    let run = self.run(p, &trial).ok()?;
                    (self.residuals(&run, noise).norm_squared() < cost).then_some(())
                });
                if better.is_some() {
                    damping.accept();
                    point = trial;
                    break;
                }
                damping.reject();
            }
        }
    }

    fn not_converged(
        &self,
        jtj: &DMatrix<f64>,
        iterations: usize,
    ) -> Result<Calibration, CalibrateError> {
        let weakest = self
            .combinations(jtj)
            .first()
            .map(Combination::text)
            .unwrap_or_default();
        Err(CalibrateError::NotConverged {
            iterations,
            weakest,
        })
    }

    /// The eigen-combinations of the free log-parameters' information with
    /// the nuisance values marginalised (their Schur complement).
    fn combinations(&self, jtj: &DMatrix<f64>) -> Vec<Combination> {
        let o = self.free.len();
        let a = jtj.view((0, 0), (o, o));
        let b = jtj.view((0, o), (o, NUISANCE));
        let d = jtj.view((o, o), (NUISANCE, NUISANCE)).clone_owned();
        let Some(d_inv) = d.try_inverse() else {
            return Vec::new();
        };
        eigen_combinations(&(a - b * d_inv * b.transpose()), &self.free)
    }

    fn report(
        &self,
        point: Point,
        params: HalfCarParams,
        run: Run,
        jtj: &DMatrix<f64>,
        noise: (f64, f64),
        iterations: usize,
    ) -> Result<Calibration, CalibrateError> {
        let combinations = self.combinations(jtj);
        if let Some(c) = combinations
            .first()
            .filter(|c| c.std.is_nan() || c.std > UNDETERMINED_STD)
        {
            return Err(CalibrateError::Undetermined {
                combination: c.text(),
                std: c.std,
            });
        }
        let cov = jtj
            .clone()
            .try_inverse()
            .ok_or_else(|| CalibrateError::Undetermined {
                combination: "the entry state and the biases".into(),
                std: f64::INFINITY,
            })?;
        let std = |j: usize| cov[(j, j)].max(0.0).sqrt();
        let start = self.start.named();
        let parameters = params
            .named()
            .iter()
            .enumerate()
            .map(|(i, &(name, value))| {
                let col = self.free.iter().position(|&f| f == i);
                // D_2 = wheelbase − D_1: the same absolute error.
                let std_error = match (col, i) {
                    (Some(j), _) => value * std(j),
                    (None, 11) => self
                        .free
                        .iter()
                        .position(|&f| f == 10)
                        .map_or(0.0, |j| params.d_1 * std(j)),
                    _ => 0.0,
                };
                ParameterEstimate {
                    name,
                    start: start[i].1,
                    value,
                    std_error,
                    free: col.is_some() || (i == 11 && self.free.contains(&10)),
                }
            })
            .collect();
        let o = self.free.len();
        let (b_acc, b_rate, _, _) = self.nuisance(&point);
        let residuals: Vec<(f64, f64)> = run
            .predicted
            .iter()
            .enumerate()
            .map(|(k, p)| (self.pass.acc_s[k] - p.0, self.pass.pitch_rate[k] - p.1))
            .collect();
        let lag1 = |f: fn(&(f64, f64)) -> f64| -> f64 {
            let v: Vec<f64> = residuals.iter().map(f).collect();
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let var: f64 = v.iter().map(|x| (x - mean).powi(2)).sum();
            let cov: f64 = v.windows(2).map(|w| (w[0] - mean) * (w[1] - mean)).sum();
            if var > 0.0 {
                cov / var
            } else {
                0.0
            }
        };
        Ok(Calibration {
            params,
            parameters,
            bias: (b_acc, b_rate),
            bias_std: (std(o), std(o + 1)),
            noise,
            residual_rms: residual_rms(self, &run),
            residual_lag1: (lag1(|r| r.0), lag1(|r| r.1)),
            combinations,
            iterations,
            residuals,
        })
    }
}

/// The fitted parameters' indices (in [`HalfCarParams::named`] order) when
/// `fixed` are held: never D_2 (the wheelbase is held), and not all of the
/// masses, stiffnesses and dampings (their common scale is free).
pub(crate) fn free_parameters(fixed: &[String]) -> Result<Vec<usize>, CalibrateError> {
    let mut held = [false; 12];
    held[11] = true;
    for name in fixed {
        let i = NAMES
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| CalibrateError::UnknownParameter(name.clone()))?;
        // Holding either distance holds both: the wheelbase is held.
        held[if i == 11 { 10 } else { i }] = true;
    }
    if (0..10).all(|i| !held[i]) {
        return Err(CalibrateError::ScaleFree);
    }
    Ok((0..11).filter(|&i| !held[i]).collect())
}

/// `start` with the `free` parameters at exp(`log_values`) (the first
/// `free.len()` of them), D_2 following D_1 along the wheelbase.
pub(crate) fn params_at(
    start: HalfCarParams,
    free: &[usize],
    log_values: &[f64],
) -> Result<HalfCarParams, HalfCarError> {
    let mut v = start.named().map(|(_, v)| v);
    for (j, &i) in free.iter().enumerate() {
        v[i] = log_values[j].exp();
    }
    v[11] = start.wheelbase() - v[10];
    let params = HalfCarParams::from_array(v);
    params.validate()?;
    Ok(params)
}

/// The eigen-combinations of an information matrix of the `free`
/// parameters' logarithms, least determined first.
pub(crate) fn eigen_combinations(info: &DMatrix<f64>, free: &[usize]) -> Vec<Combination> {
    let o = free.len();
    let eig = SymmetricEigen::new(0.5 * (info + info.transpose()));
    let mut out: Vec<Combination> = (0..o)
        .map(|j| {
            let v = eig.eigenvectors.column(j);
            let mut weights: Vec<(&'static str, f64)> = (0..o)
                .filter(|&i| v[i].abs() > 0.1)
                .map(|i| (NAMES[free[i]], v[i]))
                .collect();
            weights.sort_by(|x, y| y.1.abs().total_cmp(&x.1.abs()));
            if weights.first().is_some_and(|w| w.1 < 0.0) {
                weights.iter_mut().for_each(|w| w.1 = -w.1);
            }
            let lambda = eig.eigenvalues[j];
            Combination {
                std: if lambda > 0.0 {
                    lambda.sqrt().recip()
                } else {
                    f64::INFINITY
                },
                weights,
            }
        })
        .collect();
    out.sort_by(|x, y| y.std.total_cmp(&x.std));
    out
}

fn residual_rms(problem: &Problem, run: &Run) -> (f64, f64) {
    let n = problem.samples() as f64;
    let (mut a, mut r) = (0.0, 0.0);
    for (k, p) in run.predicted.iter().enumerate() {
        a += (problem.pass.acc_s[k] - p.0).powi(2);
        r += (problem.pass.pitch_rate[k] - p.1).powi(2);
    }
    ((a / n).sqrt(), (r / n).sqrt())
}

fn put_constant(jac: &mut DMatrix<f64>, col: usize, rows: std::ops::Range<usize>, v: f64) {
    for row in rows {
        jac[(row, col)] = v;
    }
}

/// M⁻¹ f for the diagonal mass matrix.
fn solve_diagonal(m: &Matrix4<f64>, f: Vector4<f64>) -> Vector4<f64> {
    Vector4::from_fn(|i, _| f[i] / m[(i, i)])
}
