//! The smoother for any described vehicle ([`crate::vehicle::description`]):
//! the surface under each wheel from noisy sensors, and the one line of
//! track or road they all rode.
//!
//! The model is the forward model's own Newmark step on the assembled
//! matrices, as the half-car's smoothers take it ([`super`]):
//!
//! - state x = {u, u̇, y}: every degree of freedom, its rate and the
//!   surface under each wheel (the acceleration follows from the equation
//!   of motion, M ü = K_w y − C u̇ − K u);
//! - each wheel's surface a random walk in space of the prior's increment
//!   variance per metre ([`KalmanParams::increment_variance_per_metre`]),
//!   independent of the others: the wheels' shared line is not in the
//!   model, so the sensors must determine each wheel on its own (a bogie
//!   frame's accelerometer and gyro, or axle boxes; see
//!   [`Description::check_observes_each_wheel`]);
//! - each sensor's row of the state, with white noise: `noise_acc` for
//!   every accelerometer, `noise_pitch_rate` for every gyro.
//!
//! The filter takes the readings one sensor at a time (scalar updates, so
//! no matrix is inverted) and the smoother is the Bryson–Frazier (adjoint)
//! form, x_s(k) = x_p(k) + P_p(k) λ_k: forward it keeps, a sample, each
//! update's gain and weighted innovation and the wheels' rows of P_p,
//! O(n · sensors) numbers, not a covariance.
//!
//! The wheels' smoothed surfaces are then one line: each wheel's at its own
//! positions (the leading wheel's less its distance behind it), moved onto
//! the leading wheel's level and longest waves (each wheel's are its own
//! and not observable), and averaged on a uniform grid where the wheels
//! have run.

use nalgebra::{DMatrix, DVector};
use thiserror::Error;

use crate::estimate::kalman::{KalmanError, KalmanParams, Start, DETECT_SECONDS};
use crate::numerics::invalid::Invalid;
use crate::numerics::newmark::{Newmark, NewmarkError};
use crate::vehicle::description::{Assembled, Description, DescriptionError};

/// A recorded pass of a described vehicle: samples at uniform steps `dt`.
#[derive(Debug, Clone, Copy)]
pub struct DescribedPass<'a> {
    /// Sample period, s.
    pub dt: f64,
    /// The leading wheel's position at each sample, m (non-decreasing: the
    /// vehicle may stop).
    pub x_lead: &'a [f64],
    /// Each sensor's readings, in the description's order of sensors.
    pub readings: &'a [&'a [f64]],
    /// Each sensor's noise standard deviation, in the same order (None:
    /// the smoother's `noise_acc` for every accelerometer and
    /// `noise_pitch_rate` for every gyro).
    pub noise: Option<&'a [f64]>,
    /// Samples that were not measured (a logger's gap, filled by
    /// resampling): true where the readings are to be left out, so the
    /// model carries the state across instead of trusting the filling
    /// (None: every sample measured).
    pub missing: Option<&'a [bool]>,
}

/// What [`smooth_described_pass`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct DescribedProfile {
    /// The smoothed surface under each wheel at every sample, wheels in
    /// the description's order.
    pub wheels: Vec<Vec<f64>>,
    /// Each wheel's distance behind the leading one, m.
    pub behind: Vec<f64>,
    /// The one line: uniform positions, m, from where the last wheel stood
    /// at the start to where the leading one ended.
    pub x: Vec<f64>,
    /// The line's height at `x`, m: the mean of the wheels that ran there.
    pub y: Vec<f64>,
    /// Where every wheel ran, m: from the leading wheel's start to the
    /// last wheel's end (empty, start > end, on a pass shorter than the
    /// vehicle). Outside it fewer wheels make the line, and at its ends
    /// each wheel's surface has only its filter's look from one side.
    pub every_wheel: (f64, f64),
    /// The entry prior used ([`Start::Detect`] says which it chose).
    pub start: Start,
    /// Each sensor's smoothed bias at the first sample, in the
    /// description's order (m/s² or rad/s; empty unless `kalman.bias`
    /// models them). At constant speed a constant bias is a vertical
    /// curve of the line and only the prior bounds it; a stop or a change
    /// of speed tells them apart.
    pub biases: Vec<f64>,
}

/// What stops the described smoother, each naming what is wrong.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DescribedSmootherError {
    /// The description cannot be assembled.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// A filter parameter broke its rule.
    #[error(transparent)]
    Kalman(#[from] KalmanError),
    /// Bad γ or step size.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// One series of readings a sensor is needed, each as long as the
    /// positions.
    #[error("the pass has {got} series of readings for {sensors} sensors and {samples} positions (each series as long)")]
    Readings {
        /// The sensors of the description.
        sensors: usize,
        /// The series given.
        got: usize,
        /// The positions given.
        samples: usize,
    },
    /// A reading or position is NaN or infinite.
    #[error("{name} = {value} at sample {index} is not finite")]
    Sample {
        /// The sensor's name, or `position`.
        name: String,
        /// 0-based sample index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The leading wheel moved backwards.
    #[error("leading-wheel position {value} m at sample {index} is less than {previous} m before it: the vehicle must not reverse")]
    Position {
        /// 0-based sample index.
        index: usize,
        /// The position there, m.
        value: f64,
        /// The position at the sample before, m.
        previous: f64,
    },
    /// The readings drove the filter out of the floating-point range.
    #[error(
        "the readings at sample {0} give a non-finite estimate: they are out of any physical range"
    )]
    Overflow(usize),
}

/// The line's grid step by default: the leading wheel's mean travel a
/// sample, but not below this, m.
pub const LEAST_GRID_STEP: f64 = 1e-3;

/// Prior standard deviations of a moving entry off static equilibrium, a
/// degree of freedom: bounce m, pitch rad, then their rates per s, broad
/// against a rail vehicle's motion (mm and cm/s) so the first samples
/// decide them (the half-car's [`super::MOVING_ENTRY_STD`] likewise).
const MOVING_STD: [f64; 4] = [0.01, 0.01, 0.2, 0.1];

/// The linear state-space model of a described vehicle.
struct Model {
    /// Degrees of freedom.
    n: usize,
    /// Wheels.
    w: usize,
    /// Transition of the step `dt`: x(k+1) = A x(k) + B Δy.
    a: DMatrix<f64>,
    /// Its input: the wheels' surface increments.
    b: DMatrix<f64>,
    /// Each sensor's row of the state.
    h: DMatrix<f64>,
    /// Each sensor's noise variance.
    r: Vec<f64>,
    /// The static influence K⁻¹ K_w of the wheels' surface on u.
    static_influence: DMatrix<f64>,
    /// Whether each degree of freedom is a pitch.
    pitch: Vec<bool>,
    /// The assembled matrices.
    assembled: Assembled,
    /// Bias states: one a sensor after the wheels' (0 when
    /// `kalman.bias` is off), each its prior variance and its random
    /// walk's variance a step.
    biases: usize,
    bias_prior: Vec<f64>,
    bias_walk: Vec<f64>,
}

impl Model {
    fn new(
        description: &Description,
        gamma: f64,
        kalman: &KalmanParams,
        dt: f64,
    ) -> Result<Self, DescribedSmootherError> {
        kalman.validate()?;
        let assembled = description.assemble()?;
        let consts = Newmark::new(gamma)?.constants(dt)?;
        let (n, w) = (assembled.dofs.len(), description.wheels.len());
        let sensors = description.sensors.len();
        let biases = if kalman.bias.any() { sensors } else { 0 };
        let size = 2 * n + w + biases;
        let (m, c, k, kw) = (
            &assembled.mass,
            &assembled.damping,
            &assembled.stiffness,
            &assembled.wheel_input,
        );
        let m_inv = DMatrix::from_diagonal(&m.diagonal().map(|x| 1.0 / x));
        // ü = E x with E = M⁻¹ [−K, −C, K_w].
        let mut e = DMatrix::zeros(n, size);
        e.view_mut((0, 0), (n, n)).copy_from(&(-&m_inv * k));
        e.view_mut((0, n), (n, n)).copy_from(&(-&m_inv * c));
        e.view_mut((0, 2 * n), (n, w)).copy_from(&(&m_inv * kw));
        let mut h = DMatrix::zeros(sensors, size);
        let mut r = Vec::with_capacity(sensors);
        let (mut bias_prior, mut bias_walk) = (Vec::new(), Vec::new());
        let bias = &kalman.bias;
        for i in 0..sensors {
            let row = assembled.sensor_rows.row(i);
            let (noise, std, walk) = if assembled.reads_rate[i] {
                h.view_mut((i, n), (1, n)).copy_from(&row);
                (
                    kalman.noise_pitch_rate,
                    bias.pitch_rate_std,
                    bias.pitch_rate_walk,
                )
            } else {
                h.row_mut(i).copy_from(&(row * &e));
                (kalman.noise_acc, bias.acc_std, bias.acc_walk)
            };
            r.push(noise * noise);
            if biases > 0 {
                // Each sensor reads its own bias on top.
                h[(i, 2 * n + w + i)] = 1.0;
                bias_prior.push(std * std);
                bias_walk.push(walk * walk * dt);
            }
        }
        let k_eff = k + m * consts.a0 + c * consts.a1;
        let k_eff_inv = k_eff.cholesky().ok_or(NewmarkError::Step(dt))?.inverse();
        // One Newmark step of the forward model (linear in x and Δy).
        let step = |x: &DVector<f64>, dy: &DVector<f64>| -> DVector<f64> {
            let u = x.rows(0, n);
            let v = x.rows(n, n);
            let acc = &e * x;
            let y_new = x.rows(2 * n, w) + dy;
            let inertia = v.zip_map(&acc, |v, a| consts.inertia_increment_history(v, a));
            let damping = v.zip_map(&acc, |v, a| consts.damping_increment_history(v, a));
            let du = &k_eff_inv * (kw * &y_new - k * u + m * inertia + c * damping);
            let mut next = DVector::zeros(size);
            for i in 0..n {
                let (mut ui, mut vi, mut ai) = (u[i], v[i], acc[i]);
                consts.advance(du[i], &mut ui, &mut vi, &mut ai);
                next[i] = ui;
                next[n + i] = vi;
            }
            next.rows_mut(2 * n, w).copy_from(&y_new);
            // The biases stay (their walk is process noise).
            next.rows_mut(2 * n + w, biases)
                .copy_from(&x.rows(2 * n + w, biases));
            next
        };
        let mut a = DMatrix::zeros(size, size);
        for j in 0..size {
            let mut unit = DVector::zeros(size);
            unit[j] = 1.0;
            a.set_column(j, &step(&unit, &DVector::zeros(w)));
        }
        let mut b = DMatrix::zeros(size, w);
        for j in 0..w {
            let mut unit = DVector::zeros(w);
            unit[j] = 1.0;
            b.set_column(j, &step(&DVector::zeros(size), &unit));
        }
        let static_influence = assembled.static_response();
        let pitch = assembled
            .dofs
            .iter()
            .map(|d| d.ends_with("pitch"))
            .collect();
        Ok(Self {
            n,
            w,
            a,
            b,
            h,
            r,
            static_influence,
            pitch,
            assembled,
            biases,
            bias_prior,
            bias_walk,
        })
    }

    fn size(&self) -> usize {
        2 * self.n + self.w + self.biases
    }

    /// The prior at the first sample: static equilibrium on a surface of
    /// mean `y_start` and standard deviation `initial_std` under each
    /// wheel, plus the entry's deviation from it.
    fn prior(
        &self,
        kalman: &KalmanParams,
        start: Start,
        y_start: f64,
        speed: f64,
    ) -> Result<(DVector<f64>, DMatrix<f64>), DescribedSmootherError> {
        let (n, w, size) = (self.n, self.w, self.size());
        let mut s = DMatrix::zeros(size, w);
        s.view_mut((0, 0), (n, w)).copy_from(&self.static_influence);
        s.view_mut((2 * n, 0), (w, w))
            .copy_from(&DMatrix::identity(w, w));
        let x = &s * DVector::from_element(w, y_start);
        let mut p = &s * s.transpose() * kalman.initial_std.powi(2);
        for (i, v) in self.bias_prior.iter().enumerate() {
            let j = 2 * n + w + i;
            p[(j, j)] = *v;
        }
        match start {
            Start::Rest | Start::Detect => {}
            Start::Moving => {
                for i in 0..n {
                    let j = usize::from(self.pitch[i]);
                    p[(i, i)] += MOVING_STD[j].powi(2);
                    p[(n + i, n + i)] += MOVING_STD[2 + j].powi(2);
                }
            }
            Start::Stationary => {
                let sigma =
                    self.stationary_deviation(kalman.increment_variance_per_metre(), speed)?;
                let mut block = p.view_mut((0, 0), (2 * n, 2 * n));
                block += sigma;
            }
        }
        Ok((x, p))
    }

    /// The covariance of {u − S y, u̇} in steady motion at `speed` over
    /// wheels' surfaces that are independent Wiener processes in space
    /// (the half-car's [`super::stationary_deviation`], for any vehicle):
    /// F Σ + Σ Fᵀ + q V G Gᵀ = 0 with F = [[0, I], [−M⁻¹K, −M⁻¹C]] and
    /// G = [−S; 0], solved as its Kronecker system.
    fn stationary_deviation(
        &self,
        q_per_metre: f64,
        speed: f64,
    ) -> Result<DMatrix<f64>, DescribedSmootherError> {
        let n = self.n;
        let a = &self.assembled;
        let m_inv = DMatrix::from_diagonal(&a.mass.diagonal().map(|x| 1.0 / x));
        let mut f = DMatrix::zeros(2 * n, 2 * n);
        f.view_mut((0, n), (n, n))
            .copy_from(&DMatrix::identity(n, n));
        f.view_mut((n, 0), (n, n))
            .copy_from(&(-&m_inv * &a.stiffness));
        f.view_mut((n, n), (n, n))
            .copy_from(&(-&m_inv * &a.damping));
        let mut g = DMatrix::zeros(2 * n, self.w);
        g.view_mut((0, 0), (n, self.w))
            .copy_from(&(-&self.static_influence));
        let rhs = &g * g.transpose() * (-q_per_metre * speed);
        let d = 2 * n;
        // vec(F Σ + Σ Fᵀ) = (I ⊗ F + F ⊗ I) vec(Σ), column-major vec.
        let mut big = DMatrix::zeros(d * d, d * d);
        for col in 0..d {
            for i in 0..d {
                for j in 0..d {
                    big[(col * d + i, col * d + j)] += f[(i, j)];
                    big[(col * d + i, j * d + i)] += f[(col, j)];
                }
            }
        }
        let v = DVector::from_column_slice(rhs.as_slice());
        let sol = big.lu().solve(&v).ok_or(KalmanError::Parameter(Invalid {
            name: "speed",
            value: speed,
            rule: "one at which the vehicle's stationary response exists",
        }))?;
        let sigma = DMatrix::from_column_slice(d, d, sol.as_slice());
        Ok((&sigma + sigma.transpose()) * 0.5)
    }
}

/// Samples a block of the backward pass: the filter keeps its state at
/// each block's start and, going backwards, runs each block again keeping
/// its records, so a pass of any length needs the records of one block
/// (about 11 MB on the coach with ten sensors) and a state a block.
pub const BLOCK_SAMPLES: usize = 4096;

/// The filter's state at a sample, before its readings: the predicted
/// mean and covariance.
#[derive(Clone)]
struct Predicted {
    x: DVector<f64>,
    p: DMatrix<f64>,
}

/// The Kalman filter of a described vehicle over a pass.
struct Filter<'a> {
    model: &'a Model,
    pass: &'a DescribedPass<'a>,
    /// Each sensor's noise variance.
    r: Vec<f64>,
    /// The wheels' increment variance per metre.
    q: f64,
    bbt: DMatrix<f64>,
    at: DMatrix<f64>,
    ht: DMatrix<f64>,
    scratch: DMatrix<f64>,
    ph: DVector<f64>,
}

impl<'a> Filter<'a> {
    fn new(model: &'a Model, pass: &'a DescribedPass<'a>, r: Vec<f64>, q: f64) -> Self {
        let size = model.size();
        Self {
            model,
            pass,
            r,
            q,
            bbt: &model.b * model.b.transpose(),
            at: model.a.transpose(),
            ht: model.h.transpose(),
            scratch: DMatrix::zeros(size, size),
            ph: DVector::zeros(size),
        }
    }

    /// What a sample of the records holds: the wheels' predicted surface,
    /// their rows of P_p, then each update's gain and weighted innovation.
    fn stride(&self) -> usize {
        let (w, size) = (self.model.w, self.model.size());
        w + w * size + self.r.len() * (size + 1)
    }

    /// Filters samples `from..to` from `state` (predicted at `from`),
    /// leaving it predicted at `to`; keeps each sample's records in
    /// `records` if given; returns the log-likelihood of the innovations.
    fn run(
        &mut self,
        state: &mut Predicted,
        from: usize,
        to: usize,
        mut records: Option<&mut Vec<f64>>,
    ) -> Result<f64, DescribedSmootherError> {
        let (n, w) = (self.model.n, self.model.w);
        let mut log_likelihood = 0.0;
        for k in from..to {
            let Predicted { x, p } = state;
            if let Some(rec) = records.as_deref_mut() {
                rec.extend(x.rows(2 * n, w).iter());
                for j in 0..w {
                    rec.extend(p.row(2 * n + j).iter());
                }
            }
            let measured = !self.pass.missing.is_some_and(|m| m[k]);
            for i in 0..self.r.len() {
                if !measured {
                    // No update: a zero gain and innovation, which the
                    // backward pass takes as none.
                    if let Some(rec) = records.as_deref_mut() {
                        rec.extend(std::iter::repeat_n(0.0, self.ph.len() + 1));
                    }
                    continue;
                }
                let h = self.ht.column(i);
                p.mul_to(&h, &mut self.ph);
                let s = h.dot(&self.ph) + self.r[i];
                let nu = self.pass.readings[i][k] - h.dot(x);
                if !(s.is_finite() && nu.is_finite()) {
                    return Err(DescribedSmootherError::Overflow(k));
                }
                log_likelihood -= 0.5 * (s.ln() + nu * nu / s);
                x.axpy(nu / s, &self.ph, 1.0);
                p.ger(-1.0 / s, &self.ph, &self.ph, 1.0);
                if let Some(rec) = records.as_deref_mut() {
                    rec.extend(self.ph.iter().map(|v| v / s));
                    rec.push(nu / s);
                }
            }
            // On to the next sample.
            if k + 1 < self.pass.x_lead.len() {
                *x = &self.model.a * &*x;
                self.scratch.gemm(1.0, &self.model.a, p, 0.0);
                p.gemm(1.0, &self.scratch, &self.at, 0.0);
                let travel = self.pass.x_lead[k + 1] - self.pass.x_lead[k];
                *p += &self.bbt * (self.q * travel);
                let b0 = 2 * n + w;
                for (i, v) in self.model.bias_walk.iter().enumerate() {
                    p[(b0 + i, b0 + i)] += v;
                }
                let sym = (&*p + p.transpose()) * 0.5;
                *p = sym;
            }
        }
        Ok(log_likelihood)
    }
}

/// The backward pass over one block's records, samples `from..` (as many
/// as the records hold), the adjoint λ carried in from the block after:
/// x_s(k) = x_p(k) + P_p(k) λ_k with, each update's adjoint the last
/// first, λ ← hᵀ ν/s + (I − k h)ᵀ λ, and λ_k ← Aᵀ λ_k between samples.
fn smooth_block(
    model: &Model,
    stride: usize,
    records: &[f64],
    from: usize,
    lambda: &mut DVector<f64>,
    wheels: &mut [Vec<f64>],
) {
    let (w, size, sensors) = (model.w, model.size(), model.h.nrows());
    let at = model.a.transpose();
    let mut carried = DVector::<f64>::zeros(size);
    let count = records.len() / stride;
    for local in (0..count).rev() {
        let k = from + local;
        let rec = &records[local * stride..(local + 1) * stride];
        if k + 1 < wheels[0].len() {
            at.mul_to(lambda, &mut carried);
            std::mem::swap(lambda, &mut carried);
        }
        let updates = &rec[w + w * size..];
        for i in (0..sensors).rev() {
            let u = &updates[i * (size + 1)..(i + 1) * (size + 1)];
            let (gain, weighted) = (&u[..size], u[size]);
            let k_lambda: f64 = gain.iter().zip(lambda.iter()).map(|(g, l)| g * l).sum();
            for (l, hj) in lambda.iter_mut().zip(model.h.row(i).iter()) {
                *l += hj * (weighted - k_lambda);
            }
        }
        for (j, wheel) in wheels.iter_mut().enumerate() {
            let row = &rec[w + j * size..w + (j + 1) * size];
            let correction: f64 = row.iter().zip(lambda.iter()).map(|(a, b)| a * b).sum();
            wheel[k] = rec[j] + correction;
        }
    }
}

/// The wheels' smoothed surfaces at every sample: the filter forward,
/// keeping its state at each block's start, then block by block backwards.
/// Returns them, and the biases at the first sample (x_s(0) = x_p(0) +
/// P_p(0) λ_0 on their rows; empty without bias states).
fn smooth(
    mut filter: Filter,
    prior: Predicted,
) -> Result<(Vec<Vec<f64>>, Vec<f64>), DescribedSmootherError> {
    let samples = filter.pass.x_lead.len();
    let first = prior.clone();
    let mut starts = Vec::with_capacity(samples / BLOCK_SAMPLES + 1);
    let mut state = prior;
    for from in (0..samples).step_by(BLOCK_SAMPLES) {
        starts.push(state.clone());
        filter.run(&mut state, from, (from + BLOCK_SAMPLES).min(samples), None)?;
    }
    let stride = filter.stride();
    let mut records = Vec::with_capacity(stride * BLOCK_SAMPLES.min(samples));
    let mut wheels = vec![vec![0.0; samples]; filter.model.w];
    let mut lambda = DVector::zeros(filter.model.size());
    for (b, start) in starts.into_iter().enumerate().rev() {
        let from = b * BLOCK_SAMPLES;
        let mut state = start;
        records.clear();
        filter.run(
            &mut state,
            from,
            (from + BLOCK_SAMPLES).min(samples),
            Some(&mut records),
        )?;
        smooth_block(
            filter.model,
            stride,
            &records,
            from,
            &mut lambda,
            &mut wheels,
        );
    }
    let b0 = 2 * filter.model.n + filter.model.w;
    let biases = (0..filter.model.biases)
        .map(|i| first.x[b0 + i] + first.p.row(b0 + i).transpose().dot(&lambda))
        .collect();
    Ok((wheels, biases))
}

fn check(description: &Description, pass: &DescribedPass) -> Result<(), DescribedSmootherError> {
    let samples = pass.x_lead.len();
    let sensors = description.sensors.len();
    let noise_ok = pass.noise.is_none_or(|n| n.len() == sensors);
    let missing_ok = pass.missing.is_none_or(|m| m.len() == samples);
    if !noise_ok
        || !missing_ok
        || pass.readings.len() != sensors
        || pass.readings.iter().any(|r| r.len() != samples)
    {
        return Err(DescribedSmootherError::Readings {
            sensors,
            got: pass.readings.len(),
            samples,
        });
    }
    for (index, &value) in pass.x_lead.iter().enumerate() {
        if !value.is_finite() {
            return Err(DescribedSmootherError::Sample {
                name: "position".into(),
                index,
                value,
            });
        }
        if index > 0 && value < pass.x_lead[index - 1] {
            return Err(DescribedSmootherError::Position {
                index,
                value,
                previous: pass.x_lead[index - 1],
            });
        }
    }
    for &value in pass.noise.unwrap_or_default() {
        if !(value.is_finite() && value > 0.0) {
            return Err(KalmanError::Parameter(Invalid {
                name: "noise",
                value,
                rule: "finite and > 0, a sensor",
            })
            .into());
        }
    }
    for (sensor, series) in description.sensors.iter().zip(pass.readings) {
        if let Some((index, &value)) = series.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(DescribedSmootherError::Sample {
                name: sensor.name().into(),
                index,
                value,
            });
        }
    }
    Ok(())
}

/// The surface under each wheel of a described vehicle, smoothed over the
/// whole pass, and the one line they rode. The vehicle enters the first
/// sample as `kalman.start` says, on a surface of mean `y_start`
/// ([`Start::Detect`] filters the first [`DETECT_SECONDS`] from rest and
/// from the stationary prior and keeps the more likely). `kalman.speed`
/// is the stationary prior's speed; the pass's positions give the rest.
pub fn smooth_described_pass(
    description: &Description,
    gamma: f64,
    kalman: KalmanParams,
    pass: &DescribedPass,
    y_start: f64,
) -> Result<DescribedProfile, DescribedSmootherError> {
    check(description, pass)?;
    let model = Model::new(description, gamma, &kalman, pass.dt)?;
    if !(pass.dt.is_finite() && pass.dt > 0.0) {
        return Err(NewmarkError::Step(pass.dt).into());
    }
    let samples = pass.x_lead.len();
    let q = kalman.increment_variance_per_metre();
    let r: Vec<f64> = match pass.noise {
        Some(noise) => noise.iter().map(|s| s * s).collect(),
        None => model.r.clone(),
    };
    let predicted = |start| -> Result<Predicted, DescribedSmootherError> {
        let (x, p) = model.prior(&kalman, start, y_start, kalman.speed)?;
        Ok(Predicted { x, p })
    };
    let start = match kalman.start {
        Start::Detect => {
            let until = ((DETECT_SECONDS / pass.dt).round() as usize).min(samples);
            let mut best = (Start::Rest, f64::NEG_INFINITY);
            for start in [Start::Rest, Start::Stationary] {
                let mut filter = Filter::new(&model, pass, r.clone(), q);
                let l = filter.run(&mut predicted(start)?, 0, until, None)?;
                if l > best.1 {
                    best = (start, l);
                }
            }
            best.0
        }
        other => other,
    };
    let (wheels, biases) = smooth(Filter::new(&model, pass, r, q), predicted(start)?)?;
    let lead = description
        .wheels
        .iter()
        .map(|w| w.x)
        .fold(f64::NEG_INFINITY, f64::max);
    let behind: Vec<f64> = description.wheels.iter().map(|w| lead - w.x).collect();
    let (x, y) = one_line(pass.x_lead, &wheels, &behind);
    let most = behind.iter().copied().fold(0.0, f64::max);
    Ok(DescribedProfile {
        wheels,
        every_wheel: (pass.x_lead[0], pass.x_lead[samples - 1] - most),
        behind,
        x,
        y,
        start,
        biases,
    })
}

/// How far the wheels' relative drift is fitted over, m: each wheel's
/// unobservable level and longest waves are its own, so before the mean
/// each is moved onto the leading wheel's by their difference's local
/// straight line over this length (longer than the band's 30 m by far, so
/// the band is the wheels' own).
pub const ALIGNMENT_LENGTH: f64 = 100.0;

/// The wheels' surfaces as one line on a uniform grid: at each point the
/// mean of the wheels whose positions cover it, each first moved onto the
/// leading wheel's by their difference's local straight line over
/// [`ALIGNMENT_LENGTH`] (where a wheel runs before the leading one has,
/// at the start, by the first such line's value).
fn one_line(x_lead: &[f64], wheels: &[Vec<f64>], behind: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (Some(&first), Some(&last)) = (x_lead.first(), x_lead.last()) else {
        return (Vec::new(), Vec::new());
    };
    let most = behind.iter().copied().fold(0.0, f64::max);
    let step = ((last - first) / (x_lead.len().max(2) - 1) as f64).max(LEAST_GRID_STEP);
    let from = first - most;
    let points = ((last - from) / step).floor() as usize + 1;
    let on_grid: Vec<Vec<Option<f64>>> = wheels
        .iter()
        .zip(behind)
        .map(|(wheel, &b)| {
            let mut cursor = 0;
            (0..points)
                .map(|i| at_position(x_lead, b, wheel, from + i as f64 * step, &mut cursor))
                .collect()
        })
        .collect();
    let reference = behind
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(j, _)| j);
    let half = ((0.5 * ALIGNMENT_LENGTH / step).round() as usize).max(1);
    let shifts: Vec<Vec<f64>> = on_grid
        .iter()
        .enumerate()
        .map(|(j, wheel)| {
            if j == reference {
                vec![0.0; points]
            } else {
                drift(wheel, &on_grid[reference], half)
            }
        })
        .collect();
    let mut x = Vec::with_capacity(points);
    let mut y = Vec::with_capacity(points);
    for i in 0..points {
        let (mut sum, mut count) = (0.0, 0usize);
        for (wheel, shift) in on_grid.iter().zip(&shifts) {
            if let Some(v) = wheel[i] {
                sum += v - shift[i];
                count += 1;
            }
        }
        if count > 0 {
            x.push(from + i as f64 * step);
            y.push(sum / count as f64);
        }
    }
    (x, y)
}

/// The local straight line, fitted over `half` points each side, of
/// `wheel − reference` where both are on the grid, at each point: a
/// wheel's drift from the reference is slow, and a line (not a mean)
/// follows it to the ends of where the two meet without lagging, so the
/// mean of the wheels does not step where one of them stops. Where too
/// few of them meet, the nearest fit's line extended (0 if they never do).
fn drift(wheel: &[Option<f64>], reference: &[Option<f64>], half: usize) -> Vec<f64> {
    let n = wheel.len();
    // Prefix sums of 1, i, i², d and i·d where the difference d exists,
    // i counted from the middle of the grid (for round-off).
    let mid = (n / 2) as f64;
    let mut sums = vec![[0.0f64; 5]; n + 1];
    for i in 0..n {
        let mut next = sums[i];
        if let (Some(a), Some(b)) = (wheel[i], reference[i]) {
            let (u, d) = (i as f64 - mid, a - b);
            for (s, v) in next.iter_mut().zip([1.0, u, u * u, d, u * d]) {
                *s += v;
            }
        }
        sums[i + 1] = next;
    }
    // Each point's local line as (value at u = 0, slope), None where too
    // few differences fall in its window.
    let lines: Vec<Option<(f64, f64)>> = (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(n));
            let w: Vec<f64> = (0..5).map(|j| sums[b][j] - sums[a][j]).collect();
            let (c, su, suu, sd, sud) = (w[0], w[1], w[2], w[3], w[4]);
            if c <= half as f64 {
                return None;
            }
            let (mu, md) = (su / c, sd / c);
            let var = suu / c - mu * mu;
            let slope = if var > 0.0 {
                (sud / c - mu * md) / var
            } else {
                0.0
            };
            Some((md - slope * mu, slope))
        })
        .collect();
    let Some(first) = lines.iter().position(Option::is_some) else {
        return vec![0.0; n];
    };
    // Beyond the last fitted point the nearest fit's line goes on (not its
    // value held): a bias of a bogie's gyro makes its wheels drift apart
    // linearly, and a held value would step where the wheels' count does.
    let mut nearest = lines[first];
    (0..n)
        .map(|i| {
            if lines[i].is_some() {
                nearest = lines[i];
            }
            let (at_zero, slope) = nearest.unwrap_or((0.0, 0.0));
            at_zero + slope * (i as f64 - mid)
        })
        .collect()
}

/// A wheel's surface at position `p` (its positions the leading wheel's
/// less `behind`), linear between samples; `None` outside them. `cursor`
/// carries the search from one increasing `p` to the next.
fn at_position(x_lead: &[f64], behind: f64, y: &[f64], p: f64, cursor: &mut usize) -> Option<f64> {
    let pos = |k: usize| x_lead[k] - behind;
    let n = x_lead.len();
    if p < pos(0) || p > pos(n - 1) {
        return None;
    }
    while *cursor + 1 < n && pos(*cursor + 1) < p {
        *cursor += 1;
    }
    let k = *cursor;
    if k + 1 >= n {
        return Some(y[n - 1]);
    }
    let (a, b) = (pos(k), pos(k + 1));
    if b <= a {
        return Some(y[k + 1]);
    }
    let t = ((p - a) / (b - a)).clamp(0.0, 1.0);
    Some(y[k] + t * (y[k + 1] - y[k]))
}
