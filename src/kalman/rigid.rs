//! The joint smoother for a rigid road: one profile under both axles.
//!
//! The state carries the vehicle and the profile at every front-axle sample
//! between the rear and the front axle (a delay line of
//! ⌈wheelbase / (speed·dt)⌉ + 1 points, 247 states on the road case), so the
//! rear axle's input is the front axle's estimate a wheelbase later. The
//! filter costs O(n²) per sample through the structure of the transition (a
//! shift and eight dense vehicle rows). Smoothing is the Bryson–Frazier
//! (adjoint) form of the RTS smoother, x_s(k) = x_p(k) + P_p(k) λ_k with
//! λ_k = Hᵀ S_k⁻¹ ν_k + (I − K_k H)ᵀ Aᵀ λ_(k+1): it needs no inverse of a
//! covariance and, since each profile point is read once, only one row of
//! P_p(k) per sample.

use nalgebra::{Matrix4, Vector2, Vector4};

use crate::halfcar::{HalfCar, HalfCarError, HalfCarParams};
use crate::kalman::{KalmanError, KalmanParams, Model};
use crate::newmark::{Constants, NewmarkError};

/// The smallest noise standard deviations [`smooth_rigid_road`] works with:
/// bounce acceleration m/s², pitch rate rad/s.
pub const RIGID_NOISE_FLOOR: (f64, f64) = (1e-4, 1e-6);

/// One profile under both axles of a vehicle on a rigid road, smoothed
/// over the whole pass from samples at uniform steps `dt` (the delay line
/// is in samples). The vehicle starts at rest on a profile of mean
/// `y_start`. Returns (y_1, y_2) at every sample, the rear interpolated in
/// the one smoothed profile.
///
/// Noise standard deviations below [`RIGID_NOISE_FLOOR`] are taken as the
/// floor: with less, the 247-state covariance loses definiteness to
/// round-off (noise-free data still come out within 3e-7 m in the band).
pub fn smooth_rigid_road(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    dt: f64,
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: f64,
) -> Result<Vec<(f64, f64)>, KalmanError> {
    let nt = acc_s.len();
    if pitch_rate.len() != nt {
        return Err(HalfCarError::SampleCount {
            what: "pitch_rate",
            expected: nt,
            got: pitch_rate.len(),
        }
        .into());
    }
    kalman.validate()?;
    let kalman = KalmanParams {
        noise_acc: kalman.noise_acc.max(RIGID_NOISE_FLOOR.0),
        noise_pitch_rate: kalman.noise_pitch_rate.max(RIGID_NOISE_FLOOR.1),
        ..kalman
    };
    let line = DelayLine::new(params, gamma, kalman, dt)?;
    if nt == 0 {
        return Ok(Vec::new());
    }
    let (mut x, mut p) = line.prior(y_start)?;
    let (x0, p0) = (x.clone(), p.clone());
    let mut record = Record::new(nt, line.n);
    let mut scratch = vec![0.0; line.n * line.n];
    for k in 1..nt {
        for (name, value) in [("acc_s", acc_s[k]), ("pitch_rate", pitch_rate[k])] {
            if !value.is_finite() {
                return Err(KalmanError::Sample { name, value });
            }
        }
        let overflow = KalmanError::Overflow {
            acc_s: acc_s[k],
            pitch_rate: pitch_rate[k],
        };
        line.predict(&mut x, &mut p, &mut scratch);
        record.front_pred[k] = x[line.front];
        record.front_rows[k * line.n..(k + 1) * line.n]
            .copy_from_slice(&p[line.front * line.n..(line.front + 1) * line.n]);
        line.update(k, [acc_s[k], pitch_rate[k]], &mut x, &mut p, &mut record)
            .ok_or(overflow.clone())?;
        if !(x.iter().all(|v| v.is_finite()) && p[line.front * line.n + line.front].is_finite()) {
            return Err(overflow);
        }
    }
    let profile = line.smooth(&record, &x0, &p0);
    if !profile.iter().all(|v| v.is_finite()) {
        return Err(KalmanError::Overflow {
            acc_s: f64::NAN,
            pitch_rate: f64::NAN,
        });
    }
    Ok(line.axles(&profile, nt))
}

/// The linear model over the delay line: points i = 0 (oldest) … np − 1
/// (the front axle); the rear axle sits at the constant local position
/// np − 1 − delay, between points 0 and 1.
struct DelayLine {
    model: Model,
    params: HalfCarParams,
    gamma: f64,
    consts: Constants,
    k_eff_inv: Matrix4<f64>,
    np: usize,
    // rear = (1 − frac) p_0 + frac p_1
    frac: f64,
    n: usize,
    front: usize,
    // The vehicle rows of A, sparse; the profile rows are a shift (row
    // 8 + i reads column 9 + i, the front row itself).
    vehicle_rows: Vec<Vec<(usize, f64)>>,
    // The response to a unit increment of the front point.
    b: Vec<f64>,
    // The increment variance per sample.
    q: f64,
}

/// What the backward pass needs of each sample.
struct Record {
    // The gain of each of the two scalar updates, n each.
    gains: Vec<f64>,
    // Their innovations over their variances.
    scaled_innovation: Vec<f64>,
    // Row `front` of P_p(k) and x_p(k)[front].
    front_rows: Vec<f64>,
    front_pred: Vec<f64>,
}

impl Record {
    fn new(nt: usize, n: usize) -> Self {
        Self {
            gains: vec![0.0; nt * 2 * n],
            scaled_innovation: vec![0.0; nt * 2],
            front_rows: vec![0.0; nt * n],
            front_pred: vec![0.0; nt],
        }
    }
}

impl DelayLine {
    fn new(
        params: HalfCarParams,
        gamma: f64,
        kalman: KalmanParams,
        dt: f64,
    ) -> Result<Self, KalmanError> {
        let model = Model::new(params, gamma, kalman)?;
        let consts = model.newmark.constants(dt)?;
        let delay = params.wheelbase() / (kalman.speed * dt);
        if !(delay.is_finite() && delay < 1e5) {
            return Err(KalmanError::Parameter {
                name: "speed",
                value: kalman.speed,
                rule: "such that the wheelbase spans at most 1e5 samples",
            });
        }
        let np = delay.ceil() as usize + 1;
        let k_eff = model.k + consts.a0 * model.m + consts.a1 * model.c;
        let k_eff_inv = k_eff
            .cholesky()
            .map(|ch| ch.inverse())
            .ok_or(NewmarkError::Step(dt))?;
        let mut line = Self {
            model,
            params,
            gamma,
            consts,
            k_eff_inv,
            np,
            frac: (np - 1) as f64 - delay,
            n: 8 + np,
            front: 8 + np - 1,
            vehicle_rows: vec![Vec::new(); 8],
            b: Vec::new(),
            q: kalman.increment_variance_per_metre() * kalman.speed * dt,
        };
        let mut unit = vec![0.0; line.n];
        for c in 0..line.n {
            unit[c] = 1.0;
            let col = line.step(&unit, 0.0);
            unit[c] = 0.0;
            for (r, row) in line.vehicle_rows.iter_mut().enumerate() {
                if col[r] != 0.0 {
                    row.push((c, col[r]));
                }
            }
        }
        line.b = line.step(&vec![0.0; line.n], 1.0);
        Ok(line)
    }

    fn rear(&self, x: &[f64]) -> f64 {
        (1.0 - self.frac) * x[8] + self.frac * x[9]
    }

    /// The profile row that row r of A reads.
    fn src(&self, r: usize) -> usize {
        if r < self.front {
            r + 1
        } else {
            self.front
        }
    }

    /// One step of the linear model on a state, the front point moving on
    /// by the increment w.
    fn step(&self, x: &[f64], w: f64) -> Vec<f64> {
        let (m, c) = (&self.model, &self.consts);
        let (n, front) = (self.n, self.front);
        let u = Vector4::from_column_slice(&x[0..4]);
        let v = Vector4::from_column_slice(&x[4..8]);
        let a = m.acceleration(&u, &v, &Vector2::new(x[front], self.rear(x)));
        let mut next = vec![0.0; n];
        next[8..front].copy_from_slice(&x[9..n]);
        next[front] = x[front] + w;
        let f = self.params.interaction_force(next[front], self.rear(&next));
        let inertia = v.zip_map(&a, |v, a| c.inertia_increment_history(v, a));
        let damping = v.zip_map(&a, |v, a| c.damping_increment_history(v, a));
        let du = self.k_eff_inv * (f - m.k * u + m.m * inertia + m.c * damping);
        for i in 0..4 {
            next[i] = u[i] + du[i];
            next[4 + i] = c.velocity_from_displacement(du[i], 0.0, v[i], a[i]);
        }
        next
    }

    /// The car at rest on the profile, which is a random walk backwards
    /// from the front point (standard deviation initial_std there).
    fn prior(&self, y_start: f64) -> Result<(Vec<f64>, Vec<f64>), KalmanError> {
        let (n, np, front, frac) = (self.n, self.np, self.front, self.frac);
        let car = HalfCar::new(self.params, self.gamma)?;
        let s_inf = car.static_influence();
        // state = G z, z = (y_front, w_1, …): point i is y_front plus the
        // increments ahead of it; the vehicle follows statically.
        let mut g = vec![0.0; n * np];
        for i in 0..np {
            g[(8 + i) * np] = 1.0;
            for j in (i + 1)..np {
                g[(8 + i) * np + (np - j)] = 1.0;
            }
        }
        for c in 0..np {
            let (y1, y2) = (
                g[front * np + c],
                (1.0 - frac) * g[8 * np + c] + frac * g[9 * np + c],
            );
            let u = s_inf * Vector2::new(y1, y2);
            for r in 0..4 {
                g[r * np + c] = u[r];
            }
        }
        let initial = self.model.kalman.initial_std.powi(2);
        let var: Vec<f64> = (0..np)
            .map(|c| if c == 0 { initial } else { self.q })
            .collect();
        let mut p = vec![0.0; n * n];
        for r1 in 0..n {
            for r2 in 0..n {
                p[r1 * n + r2] = (0..np)
                    .map(|c| g[r1 * np + c] * var[c] * g[r2 * np + c])
                    .sum();
            }
        }
        let mut x = vec![0.0; n];
        let s0 = car.static_state(y_start, y_start)?;
        x[..4].copy_from_slice(s0.u.as_slice());
        for xi in &mut x[8..] {
            *xi = y_start;
        }
        Ok((x, p))
    }

    /// x = A x; P = A P Aᵀ + q b bᵀ, through the structure (`t` is n × n
    /// scratch).
    fn predict(&self, x: &mut Vec<f64>, p: &mut [f64], t: &mut [f64]) {
        let n = self.n;
        *x = self.step(x, 0.0);
        for r in 0..n {
            let row = &mut t[r * n..(r + 1) * n];
            if r < 8 {
                row.fill(0.0);
                for &(c, a) in &self.vehicle_rows[r] {
                    for (tj, pj) in row.iter_mut().zip(&p[c * n..(c + 1) * n]) {
                        *tj += a * pj;
                    }
                }
            } else {
                row.copy_from_slice(&p[self.src(r) * n..(self.src(r) + 1) * n]);
            }
        }
        for i in 0..n {
            let ti = &t[i * n..(i + 1) * n];
            let pi = &mut p[i * n..(i + 1) * n];
            for r in 0..n {
                pi[r] = if r < 8 {
                    self.vehicle_rows[r]
                        .iter()
                        .map(|&(c, a)| a * ti[c])
                        .sum::<f64>()
                } else {
                    ti[self.src(r)]
                } + self.q * self.b[i] * self.b[r];
            }
        }
        symmetrise(p, n);
    }

    /// The two measurements of sample k one after the other (R is
    /// diagonal, so this is the joint update), each in Joseph form through
    /// its rank-1 structure: scalar innovation variances stay positive
    /// where a 2×2 one loses definiteness to round-off. None if one does
    /// not.
    fn update(
        &self,
        k: usize,
        z: [f64; 2],
        x: &mut [f64],
        p: &mut [f64],
        record: &mut Record,
    ) -> Option<()> {
        let n = self.n;
        for (m, z) in z.into_iter().enumerate() {
            let hm: Vec<f64> = (0..8).map(|c| self.model.h[(m, c)]).collect();
            let ph: Vec<f64> = (0..n)
                .map(|i| (0..8).map(|c| p[i * n + c] * hm[c]).sum())
                .collect();
            let r_m = self.model.r[(m, m)];
            let s_m = (0..8).map(|c| hm[c] * ph[c]).sum::<f64>() + r_m;
            if !(s_m.is_finite() && s_m > 0.0) {
                return None;
            }
            let gain: Vec<f64> = ph.iter().map(|v| v / s_m).collect();
            let nu = z - (0..8).map(|c| hm[c] * x[c]).sum::<f64>();
            for (xi, g) in x.iter_mut().zip(&gain) {
                *xi += g * nu;
            }
            // (I − k h) P (I − k h)ᵀ + r k kᵀ: LP = P − k (h P), then
            // LP − (LP hᵀ) kᵀ, then + r k kᵀ.
            for i in 0..n {
                for j in 0..n {
                    p[i * n + j] -= gain[i] * ph[j];
                }
            }
            let lph: Vec<f64> = (0..n)
                .map(|i| (0..8).map(|c| p[i * n + c] * hm[c]).sum())
                .collect();
            for i in 0..n {
                for j in 0..n {
                    p[i * n + j] += -lph[i] * gain[j] + r_m * gain[i] * gain[j];
                }
            }
            symmetrise(p, n);
            record.gains[(k * 2 + m) * n..(k * 2 + m + 1) * n].copy_from_slice(&gain);
            record.scaled_innovation[k * 2 + m] = nu / s_m;
        }
        Some(())
    }

    /// The backward pass: the adjoint λ and the smoothed front point of
    /// every sample; the points behind the front at the start come from
    /// x_s(0) = x_0 + P_0 λ_0. Global points −(np − 1) … nt − 1.
    fn smooth(&self, record: &Record, x0: &[f64], p0: &[f64]) -> Vec<f64> {
        let (n, np) = (self.n, self.np);
        let nt = record.front_pred.len();
        let mut profile = vec![0.0; nt + np - 1];
        let mut lambda = vec![0.0; n];
        let mut u = vec![0.0; n];
        for k in (0..nt).rev() {
            // u = Aᵀ λ_(k+1) (zero past the end).
            u.fill(0.0);
            if k + 1 < nt {
                for (r, row) in self.vehicle_rows.iter().enumerate() {
                    for &(c, a) in row {
                        u[c] += a * lambda[r];
                    }
                }
                for r in 8..n {
                    u[self.src(r)] += lambda[r];
                }
            }
            if k == 0 {
                // No measurement at the start.
                for i in 0..np {
                    let row = &p0[(8 + i) * n..(9 + i) * n];
                    profile[i] = x0[8 + i] + row.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>();
                }
                break;
            }
            // Through the two scalar updates, the last one first.
            for m in [1, 0] {
                let g = &record.gains[(k * 2 + m) * n..(k * 2 + m + 1) * n];
                let kt: f64 = g.iter().zip(&u).map(|(a, b)| a * b).sum();
                let d = record.scaled_innovation[k * 2 + m] - kt;
                for (c, uc) in u.iter_mut().enumerate().take(8) {
                    *uc += self.model.h[(m, c)] * d;
                }
            }
            std::mem::swap(&mut lambda, &mut u);
            let row = &record.front_rows[k * n..(k + 1) * n];
            profile[k + np - 1] =
                record.front_pred[k] + row.iter().zip(&lambda).map(|(a, b)| a * b).sum::<f64>();
        }
        profile
    }

    /// (y_1, y_2) at every sample: the front axle at sample k is point k,
    /// the rear one np − 1 − frac points behind it, interpolated.
    fn axles(&self, profile: &[f64], nt: usize) -> Vec<(f64, f64)> {
        let (np, frac) = (self.np, self.frac);
        (0..nt)
            .map(|k| {
                let j = k + np - 1;
                let y2 = (1.0 - frac) * profile[j + 1 - np] + frac * profile[j + 2 - np];
                (profile[j], y2)
            })
            .collect()
    }
}

fn symmetrise(p: &mut [f64], n: usize) {
    for i in 0..n {
        for j in (i + 1)..n {
            let m = 0.5 * (p[i * n + j] + p[j * n + i]);
            p[i * n + j] = m;
            p[j * n + i] = m;
        }
    }
}
