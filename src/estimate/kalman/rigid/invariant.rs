//! The joint smoother's filter on a time-invariant pass (uniform spacing:
//! constant speed) by the Chandrasekhar recursions of Morf, Sidhu and
//! Kailath: the gain without the covariance.
//!
//! With A, H, Q and R the same at every sample, the change of the
//! predicted covariance δ_k = P_(k+1) − P_k obeys
//! δ_(k+1) = A L_k (δ_k − δ_k Hᵀ S_(k+1)⁻¹ H δ_k) L_kᵀ Aᵀ, L_k = I − K_k H,
//! so its rank never grows. The prior (the car at rest on a random walk
//! that shifts along the line) is nearly shift-invariant: δ has a rank α
//! of 4–12 (more with a moving start and the biases), and δ = Y M Yᵀ
//! (Y n × α, M α × α) carries P Hᵀ, S and the front row of P from sample
//! to sample in O(n α) where the covariance costs O(n²).
//!
//! The gain does not settle: the constant biases' variances fall as 1/k,
//! and the profile's level is not observable (its variance grows). So
//! every sample's gain is kept, as the covariance filter keeps its.

use nalgebra::{DMatrix, Matrix2, Vector2};

use super::{dot, symmetrise, Backward, DelayLine, Sparse, StepRows};

/// Relative size below which a part of δ is round-off.
const NEGLIGIBLE: f64 = 1e-14;

/// Entries of Y below this are set to zero: the parts of δ that decay
/// would otherwise go on to subnormal numbers, which are slow. Their
/// contribution to δ, y² M, is then below 1e-300 of M.
const UNDERFLOW: f64 = 1e-150;

/// What the invariant filter hands the backward pass, per sample k ≥ 1.
pub(super) struct Forward {
    // The gain K_k (its two columns, n each) and row `front` of P_p(k),
    // from sample 1 on.
    gains: Vec<f64>,
    front_rows: Vec<f64>,
    // S_k⁻¹ ν_k, S_k⁻¹ (for the variance) and x_p(k)[front] at every sample.
    scaled_innovation: Vec<[f64; 2]>,
    s_inv: Vec<Matrix2<f64>>,
    front_pred: Vec<f64>,
    /// The rank of δ at the start.
    pub(super) rank: usize,
}

impl DelayLine<'_> {
    /// Whether the transition is the same at every sample: the spacing
    /// uniform and the rear axle at the same place within the line, both
    /// to 1e-6 of a spacing.
    pub(super) fn invariant(&self) -> bool {
        let nt = self.x_front.len();
        // Every sample a point: the line shifts at every step.
        if nt < 3 || self.points.len() != nt {
            return false;
        }
        let s0 = self.spacing0;
        let uniform = self
            .x_front
            .windows(2)
            .all(|w| ((w[1] - w[0]) - s0).abs() <= 1e-6 * s0);
        let first = self.rear_weights(0);
        uniform
            && (0..nt).all(|k| {
                let w = self.rear_weights(k);
                w[0].0 == first[0].0 && (w[1].1 - first[1].1).abs() <= 1e-6
            })
    }

    /// The filter over a time-invariant pass from the prior (x0, P0):
    /// P_1 and P_2 densely, then the recursions. None if an innovation
    /// variance is not positive or a value not finite.
    pub(super) fn forward_invariant(
        &self,
        acc_s: &[f64],
        pitch_rate: &[f64],
        x0: &[f64],
        p0: &[f64],
    ) -> Option<Forward> {
        let (n, nt, f) = (self.n, acc_s.len(), self.front);
        let rows = self.step_rows(0);
        let h = [self.h_row(0), self.h_row(1)];
        let r = Matrix2::new(self.model.r[(0, 0)], 0.0, 0.0, self.model.r[(1, 1)]);
        let mut x = x0.to_vec();
        let mut p = p0.to_vec();
        self.predict(0, &mut x, &mut p);
        // P_1 Hᵀ and S_1; then δ_1 = P_2 − P_1 from P_1⁺ densely.
        let mut ph = [vec![0.0; n], vec![0.0; n]];
        for (m, col) in ph.iter_mut().enumerate() {
            for (i, c) in col.iter_mut().enumerate() {
                *c = h[m].iter().map(|&(j, v)| p[i * n + j] * v).sum();
            }
        }
        let mut s = innovation_variance(&h, &ph, r);
        let s_inv = s.try_inverse()?;
        let mut delta = p.clone();
        for i in 0..n {
            let a = s_inv * Vector2::new(ph[0][i], ph[1][i]);
            for j in 0..n {
                delta[i * n + j] -= a[0] * ph[0][j] + a[1] * ph[1][j];
            }
        }
        let mut dummy = vec![0.0; n];
        // The prediction keeps the symmetry it is given.
        symmetrise(&mut delta, n);
        self.predict(1, &mut dummy, &mut delta);
        for (d, p) in delta.iter_mut().zip(&p) {
            *d -= p;
        }
        // δ is a difference of covariances: below this it is their round-off.
        let floor = 64.0 * f64::EPSILON * p.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let mut factor = Factor::new(&delta, n, floor);
        let rank = factor.alpha;
        drop(delta);
        let mut row = p[f * n..(f + 1) * n].to_vec();
        drop(p);

        let mut out = Forward {
            gains: Vec::with_capacity(2 * n * nt),
            front_rows: Vec::with_capacity(n * nt),
            scaled_innovation: vec![[0.0; 2]; nt],
            s_inv: vec![Matrix2::zeros(); nt],
            front_pred: vec![0.0; nt],
            rank,
        };
        let mut gain = [vec![0.0; n], vec![0.0; n]];
        for k in 1..nt {
            let s_inv = s.try_inverse()?;
            let [gain0, gain1] = &mut gain;
            for ((g0, g1), (p0, p1)) in gain0
                .iter_mut()
                .zip(gain1.iter_mut())
                .zip(ph[0].iter().zip(&ph[1]))
            {
                *g0 = s_inv[(0, 0)] * p0 + s_inv[(0, 1)] * p1;
                *g1 = s_inv[(1, 0)] * p0 + s_inv[(1, 1)] * p1;
            }
            out.gains.extend_from_slice(&gain[0]);
            out.gains.extend_from_slice(&gain[1]);
            out.front_rows.extend_from_slice(&row);
            let hx = Vector2::new(dot_sparse(&h[0], &x), dot_sparse(&h[1], &x));
            let nu = Vector2::new(acc_s[k], pitch_rate[k]) - hx;
            let s_nu = s_inv * nu;
            out.scaled_innovation[k] = [s_nu[0], s_nu[1]];
            out.s_inv[k] = s_inv;
            out.front_pred[k] = x[f];
            for (i, xi) in x.iter_mut().enumerate() {
                *xi += gain[0][i] * nu[0] + gain[1][i] * nu[1];
            }
            if !x.iter().all(|v| v.is_finite()) {
                return None;
            }
            if k + 1 == nt {
                break;
            }
            self.apply(&rows, &mut x);
            factor.step(self, &rows, &h, &gain, &mut s, &mut ph, &mut row)?;
        }
        Some(out)
    }

    /// The backward pass over an invariant filter's record: as
    /// [`DelayLine::smooth`], with the joint update. The variance (with
    /// `with_std`) keeps the covariance filter's O(n²) Λ: the adjoint's
    /// covariance has no low-rank change (the gains vary).
    pub(super) fn smooth_invariant(
        &self,
        forward: &Forward,
        x0: &[f64],
        p0: &[f64],
        with_std: bool,
    ) -> Backward {
        let (n, np) = (self.n, self.np);
        let nt = forward.front_pred.len();
        let rows = self.step_rows(0);
        let h = [self.h_row(0), self.h_row(1)];
        let mut y = vec![0.0; nt + np - 1];
        let mut var = if with_std {
            vec![0.0; nt + np - 1]
        } else {
            Vec::new()
        };
        let mut lambda = vec![0.0; n];
        let mut u = vec![0.0; n];
        // Λ, n × n scratch and Λ K (n × 2), only with_std.
        let (mut big, mut t) = if with_std {
            (vec![0.0; n * n], vec![0.0; n * n])
        } else {
            (Vec::new(), Vec::new())
        };
        for k in (1..nt).rev() {
            if k + 1 < nt {
                self.transpose_apply(&rows, &lambda, &mut u);
                if with_std {
                    self.congruence(&rows, &mut big, &mut t);
                }
            } else {
                u.fill(0.0);
            }
            let at = k - 1;
            let g = &forward.gains[at * 2 * n..(at + 1) * 2 * n];
            let si = forward.scaled_innovation[k];
            // λ = u + Hᵀ (S⁻¹ν − Kᵀ u).
            let d: [f64; 2] = std::array::from_fn(|m| {
                si[m]
                    - g[m * n..(m + 1) * n]
                        .iter()
                        .zip(&u)
                        .map(|(a, b)| a * b)
                        .sum::<f64>()
            });
            lambda.copy_from_slice(&u);
            for (m, hm) in h.iter().enumerate() {
                for &(c, hc) in hm {
                    lambda[c] += hc * d[m];
                }
            }
            let row = &forward.front_rows[at * n..(at + 1) * n];
            y[k + np - 1] =
                forward.front_pred[k] + row.iter().zip(&lambda).map(|(a, b)| a * b).sum::<f64>();
            if with_std {
                let (gain0, gain1) = g.split_at(n);
                let quad = through_joint_update(
                    &mut big,
                    &mut t,
                    [gain0, gain1],
                    &h,
                    forward.s_inv[k],
                    row,
                );
                var[k + np - 1] = row[self.front] - quad;
            }
        }
        self.transpose_apply(&rows, &lambda, &mut u);
        if with_std {
            self.congruence(&rows, &mut big, &mut t);
        }
        let (bias, bias_std) = self.at_start(&u, x0, p0, &big, &mut y, &mut var);
        Backward {
            y,
            var,
            bias,
            bias_std,
        }
    }
}

/// Λ ← Lᵀ Λ L + Hᵀ S⁻¹ H for the joint update, L = I − K H, H sparse:
/// Lᵀ Λ L = Λ − Hᵀ (Λ K)ᵀ − (Λ K) H + Hᵀ (Kᵀ Λ K) H (`scratch` holds
/// Λ K and L v, 3n). Returns vᵀ Λ v after the update, from the same pass
/// over Λ: (L v)ᵀ Λ (L v) + (H v)ᵀ S⁻¹ (H v).
fn through_joint_update(
    big: &mut [f64],
    scratch: &mut [f64],
    gain: [&[f64]; 2],
    h: &[Sparse; 2],
    s_inv: Matrix2<f64>,
    v: &[f64],
) -> f64 {
    let n = gain[0].len();
    let (w, lv) = scratch[..3 * n].split_at_mut(2 * n);
    let hv = Vector2::new(dot_sparse(&h[0], v), dot_sparse(&h[1], v));
    for (i, l) in lv.iter_mut().enumerate() {
        *l = v[i] - gain[0][i] * hv[0] - gain[1][i] * hv[1];
    }
    let (w0, w1) = w.split_at_mut(n);
    let mut quad = hv.dot(&(s_inv * hv));
    for (i, (a, b)) in w0.iter_mut().zip(w1.iter_mut()).enumerate() {
        let li = &big[i * n..(i + 1) * n];
        *a = dot(li, gain[0]);
        *b = dot(li, gain[1]);
        quad += lv[i] * dot(li, lv);
    }
    let w = [&*w0, &*w1];
    let kwk = Matrix2::from_fn(|a, b| gain[a].iter().zip(w[b]).map(|(x, y)| x * y).sum());
    for (m, hm) in h.iter().enumerate() {
        for &(c, hc) in hm {
            for (j, wj) in w[m].iter().enumerate() {
                big[c * n + j] -= hc * wj;
                big[j * n + c] -= wj * hc;
            }
        }
    }
    let centre = kwk + s_inv;
    for (m1, h1) in h.iter().enumerate() {
        for (m2, h2) in h.iter().enumerate() {
            for &(c1, a) in h1 {
                for &(c2, b) in h2 {
                    big[c1 * n + c2] += a * b * centre[(m1, m2)];
                }
            }
        }
    }
    // The update takes Λ symmetric: an antisymmetric round-off part would
    // grow under it, about 6 % a sample here. Only this block's sums may
    // come out in another order on the two sides.
    let support: Vec<usize> = h.iter().flatten().map(|&(c, _)| c).collect();
    for &c1 in &support {
        for &c2 in &support {
            let m = 0.5 * (big[c1 * n + c2] + big[c2 * n + c1]);
            big[c1 * n + c2] = m;
            big[c2 * n + c1] = m;
        }
    }
    quad
}

fn dot_sparse(row: &[(usize, f64)], x: &[f64]) -> f64 {
    row.iter().map(|&(c, v)| v * x[c]).sum()
}

/// H P Hᵀ + R from the two columns of P Hᵀ.
fn innovation_variance(h: &[Sparse; 2], ph: &[Vec<f64>; 2], r: Matrix2<f64>) -> Matrix2<f64> {
    let mut s = r;
    for a in 0..2 {
        for b in 0..2 {
            s[(a, b)] += dot_sparse(&h[a], &ph[b]);
        }
    }
    0.5 * (s + s.transpose())
}

/// δ_k = Y M Yᵀ: Y n × α column by column, M α × α.
struct Factor {
    y: Vec<f64>,
    m: DMatrix<f64>,
    alpha: usize,
}

impl Factor {
    /// The factor of a symmetric n × n matrix of low rank: pivoted
    /// Gram–Schmidt on its columns spans its range, the eigenvalues of
    /// its compression give M; parts below [`NEGLIGIBLE`] of the largest,
    /// or below `floor` (the round-off of the matrix), are dropped.
    fn new(d: &[f64], n: usize, floor: f64) -> Self {
        let column = |j: usize| -> Vec<f64> { (0..n).map(|i| d[i * n + j]).collect() };
        let norm2 = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>();
        let mut residual: Vec<f64> = (0..n).map(|j| norm2(&column(j))).collect();
        let scale = residual.iter().cloned().fold(0.0, f64::max).sqrt();
        let mut basis: Vec<Vec<f64>> = Vec::new();
        let mut images: Vec<Vec<f64>> = Vec::new();
        let project_out = |basis: &[Vec<f64>], v: &mut Vec<f64>| {
            for _ in 0..2 {
                for q in basis {
                    let c: f64 = q.iter().zip(v.iter()).map(|(a, b)| a * b).sum();
                    for (vi, qi) in v.iter_mut().zip(q) {
                        *vi -= c * qi;
                    }
                }
            }
        };
        let mut exact = false;
        while basis.len() < n {
            let (j, _) = residual
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .expect("n > 0");
            let mut v = column(j);
            project_out(&basis, &mut v);
            let norm = norm2(&v).sqrt();
            if norm.is_nan() || norm <= floor.max(NEGLIGIBLE * scale) {
                // The downdated norms lose their digits as they fall:
                // recompute them once before deciding the range is spanned.
                if exact {
                    break;
                }
                for (jj, r) in residual.iter_mut().enumerate() {
                    let mut c = column(jj);
                    project_out(&basis, &mut c);
                    *r = norm2(&c);
                }
                exact = true;
                continue;
            }
            exact = false;
            v.iter_mut().for_each(|x| *x /= norm);
            let image: Vec<f64> = (0..n)
                .map(|i| {
                    d[i * n..(i + 1) * n]
                        .iter()
                        .zip(&v)
                        .map(|(a, b)| a * b)
                        .sum()
                })
                .collect();
            for (rj, dj) in residual.iter_mut().zip(&image) {
                *rj -= dj * dj;
            }
            residual[j] = 0.0;
            basis.push(v);
            images.push(image);
        }
        let r = basis.len();
        let b = DMatrix::from_fn(r, r, |a, c| {
            let x: f64 = basis[a].iter().zip(&images[c]).map(|(p, q)| p * q).sum();
            let y: f64 = basis[c].iter().zip(&images[a]).map(|(p, q)| p * q).sum();
            0.5 * (x + y)
        });
        let eig = b.symmetric_eigen();
        let largest = eig.eigenvalues.abs().max();
        let kept: Vec<usize> = (0..r)
            .filter(|&i| eig.eigenvalues[i].abs() > floor.max(NEGLIGIBLE * largest))
            .collect();
        let alpha = kept.len();
        let mut y = vec![0.0; n * alpha];
        for (e, &col) in kept.iter().enumerate() {
            for (a, q) in basis.iter().enumerate() {
                let w = eig.eigenvectors[(a, col)];
                for (yi, qi) in y[e * n..(e + 1) * n].iter_mut().zip(q) {
                    *yi += w * qi;
                }
            }
        }
        let m = DMatrix::from_fn(alpha, alpha, |a, c| {
            if a == c {
                eig.eigenvalues[kept[a]]
            } else {
                0.0
            }
        });
        Self { y, m, alpha }
    }

    /// From δ_k to δ_(k+1): S, P Hᵀ and the front row of P become sample
    /// k + 1's; `gain` is K_k. None if S stops being positive definite.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        line: &DelayLine,
        rows: &StepRows,
        h: &[Sparse; 2],
        gain: &[Vec<f64>; 2],
        s: &mut Matrix2<f64>,
        ph: &mut [Vec<f64>; 2],
        row: &mut [f64],
    ) -> Option<()> {
        let (n, alpha, f) = (line.n, self.alpha, line.front);
        let y = &mut self.y;
        // H Y (2 × α), then M (HY)ᵀ (α × 2) and the front row's weights.
        let hy = DMatrix::from_fn(2, alpha, |m, a| {
            h[m].iter().map(|&(c, v)| v * y[a * n + c]).sum()
        });
        let my = &self.m * hy.transpose();
        let w = &self.m * DMatrix::from_fn(alpha, 1, |a, _| y[a * n + f]);
        let ds = &hy * &my;
        // P Hᵀ += Y (M (HY)ᵀ), row += Y (M Y[f]ᵀ), then Y ← Y − K (HY):
        // axpys over whole columns.
        let [ph0, ph1] = ph;
        for (a, col) in y.chunks_exact_mut(n).enumerate() {
            let (c0, c1, cw) = (my[(a, 0)], my[(a, 1)], w[a]);
            let (b0, b1) = (hy[(0, a)], hy[(1, a)]);
            for ((((v, p0), p1), r), (g0, g1)) in col
                .iter_mut()
                .zip(ph0.iter_mut())
                .zip(ph1.iter_mut())
                .zip(row.iter_mut())
                .zip(gain[0].iter().zip(&gain[1]))
            {
                *p0 += *v * c0;
                *p1 += *v * c1;
                *r += *v * cw;
                let next = *v - (g0 * b0 + g1 * b1);
                *v = if next.abs() < UNDERFLOW { 0.0 } else { next };
            }
        }
        // Y ← A (L_k Y), column by column.
        for col in y.chunks_exact_mut(n) {
            line.apply(rows, col);
        }
        *s += Matrix2::new(ds[(0, 0)], ds[(0, 1)], ds[(1, 0)], ds[(1, 1)]);
        *s = 0.5 * (*s + s.transpose());
        if !(s[(0, 0)] > 0.0 && s.determinant() > 0.0) {
            return None;
        }
        // M ← M − M (HY)ᵀ S_(k+1)⁻¹ (HY) M.
        let s_inv = s.try_inverse()?;
        let s_inv = DMatrix::from_fn(2, 2, |i, j| s_inv[(i, j)]);
        self.m -= &my * s_inv * my.transpose();
        self.m = 0.5 * (&self.m + self.m.transpose());
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::*;
    use super::{dot_sparse, through_joint_update};
    use crate::numerics::random::white_noise;
    use crate::profile::road::RoadSpec;
    use crate::signal::band::{band_error, BAND};
    use crate::vehicle::halfcar::simulate_rigid;

    /// The road case at 20 m/s, 1 kHz (n = 257), sensors with noise of
    /// 0.01 m/s² and 1e-4 rad/s and an accelerometer bias of 0.02 m/s²:
    /// positions, acc_s, pitch rate, the profile under the front axle.
    fn pass(samples: usize) -> [Vec<f64>; 4] {
        let p = HalfCarParams::ROAD;
        let road = RoadSpec {
            length: 0.02 * samples as f64 + 10.0,
            ..RoadSpec::default()
        }
        .generate()
        .unwrap();
        let x0 = p.wheelbase() + 1.0;
        let x: Vec<f64> = (0..samples).map(|k| x0 + 0.02 * k as f64).collect();
        let y1: Vec<f64> = x.iter().map(|x| road.elevation(*x).unwrap()).collect();
        let y2: Vec<f64> = x
            .iter()
            .map(|x| road.elevation(x - p.wheelbase()).unwrap())
            .collect();
        let t: Vec<f64> = (0..samples).map(|k| k as f64 * 1e-3).collect();
        let states = simulate_rigid(p, 0.5, &t, &y1, &y2).unwrap();
        let na = white_noise(3, 0.01, samples);
        let nr = white_noise(4, 1e-4, samples);
        let acc = states
            .iter()
            .zip(&na)
            .map(|(s, e)| s.acc_s() + 0.02 + e)
            .collect();
        let rate = states
            .iter()
            .zip(&nr)
            .map(|(s, e)| s.pitch_rate() + e)
            .collect();
        [x, acc, rate, y1]
    }

    /// A of the step `rows`, n × n row-major, from its action on unit vectors.
    fn dense_transition(line: &DelayLine, rows: &StepRows) -> Vec<f64> {
        let n = line.n;
        let mut a = vec![0.0; n * n];
        for j in 0..n {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            line.apply(rows, &mut e);
            for i in 0..n {
                a[i * n + j] = e[i];
            }
        }
        a
    }

    /// Fixed pseudo-random entries in [−0.5, 0.5).
    fn value(i: usize) -> f64 {
        ((i * 7919 % 1009) as f64 / 1009.0) - 0.5
    }

    /// A pass sampled at 1 kHz.
    fn at_1khz<'a>(x: &'a [f64], acc: &'a [f64], rate: &'a [f64]) -> RigidPass<'a> {
        RigidPass {
            dt: 1e-3,
            x_front: x,
            acc_s: acc,
            pitch_rate: rate,
        }
    }

    /// Both filters on one pass: the band errors (fast, covariance) and
    /// of their difference over the band RMS of the truth, and the rank.
    fn both(kalman: KalmanParams, samples: usize) -> ([f64; 3], usize) {
        let [x, acc, rate, truth] = pass(samples);
        let pass = at_1khz(&x, &acc, &rate);
        let line = DelayLine::new(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.0).unwrap();
        assert!(line.invariant());
        let (x0, p0) = line.prior(0.0).unwrap();
        let forward = line.forward_invariant(&acc, &rate, &x0, &p0).unwrap();
        let fast = line.smooth_invariant(&forward, &x0, &p0, false).y;
        let dense = line
            .filter_and_smooth(&acc, &rate, &x0, &p0, false, &mut |_| {})
            .unwrap();
        let front = |y: &[f64]| y[line.np - 1..].to_vec();
        let (fast_err, rms) = band_error(&x, &front(&fast), &truth, 0.02, BAND).unwrap();
        let (dense_err, _) = band_error(&x, &front(&dense.y), &truth, 0.02, BAND).unwrap();
        let diff: Vec<f64> = fast.iter().zip(&dense.y).map(|(a, b)| a - b).collect();
        let zero = vec![0.0; x.len()];
        let (diff_err, _) = band_error(&x, &front(&diff), &zero, 0.02, BAND).unwrap();
        (
            [fast_err / rms, dense_err / rms, diff_err / rms],
            forward.rank,
        )
    }

    #[test]
    fn invariant_filter_gives_the_covariance_filters_profile() {
        let bias = BiasPrior {
            acc_std: 0.1,
            pitch_rate_std: 1e-3,
            acc_walk: 0.0,
            pitch_rate_walk: 0.0,
        };
        let walk = BiasPrior {
            acc_walk: 1e-3,
            pitch_rate_walk: 1e-5,
            ..bias
        };
        // (start, bias, measured band difference / band RMS, rank). The
        // difference is round-off's: summing the prediction's vehicle
        // block in another order moved these between 1.6e-5 and 2.3e-4,
        // 3.4e-6 and 1.0e-5, 1.0e-3 and 2.1e-3, 1.7e-6 and 1.1e-5 (the
        // truncated δ's tail sits at its floor); measured here, the last.
        for (start, bias, measured, rank) in [
            (Start::Rest, BiasPrior::default(), 2.3e-4, 4),
            (Start::Rest, bias, 3.4e-6, 6),
            (Start::Moving, bias, 2.1e-3, 12),
            (Start::Rest, walk, 1.1e-5, 6),
        ] {
            let kalman = KalmanParams {
                noise_acc: 0.01,
                noise_pitch_rate: 1e-4,
                speed: 20.0,
                bias,
                start,
                ..KalmanParams::default()
            };
            let ([fast, dense, diff], got) = both(kalman, 5000);
            eprintln!(
                "{start:?}, {bias:?}: band error {:.4} % (covariance filter {:.4} %), difference {diff:.2e}, rank {got}",
                100.0 * fast,
                100.0 * dense
            );
            assert_eq!(got, rank);
            assert!(diff <= 2.0 * measured, "{diff:e}");
        }
    }

    /// The joint update of Λ against its definition on one quadratic
    /// form: vᵀ Λ⁺ v = (L v)ᵀ Λ (L v) + (H v)ᵀ S⁻¹ (H v).
    #[test]
    fn joint_update_is_the_congruence_by_l_plus_the_information() {
        use nalgebra::{Matrix2, Vector2};
        let n = 7;
        let value = |i: usize| ((i * 7919 % 101) as f64 / 101.0) - 0.5;
        let a: Vec<f64> = (0..n * n).map(value).collect();
        // Λ = A Aᵀ, symmetric.
        let mut big: Vec<f64> = (0..n * n)
            .map(|ij| (0..n).map(|k| a[ij / n * n + k] * a[ij % n * n + k]).sum())
            .collect();
        let before = big.clone();
        let g0: Vec<f64> = (0..n).map(|i| value(i + 50)).collect();
        let g1: Vec<f64> = (0..n).map(|i| value(i + 60)).collect();
        let v: Vec<f64> = (0..n).map(|i| value(i + 70)).collect();
        let rows: [&[(usize, f64)]; 2] = [&[(1, 0.7), (3, -1.2)], &[(2, 0.4), (3, 0.5), (6, 1.0)]];
        let h = rows.map(|row| {
            let mut sparse = Sparse::default();
            row.iter().for_each(|&e| sparse.push(e));
            sparse
        });
        let s_inv = Matrix2::new(2.0, 0.3, 0.3, 1.5);
        let hv = Vector2::new(dot_sparse(&h[0], &v), dot_sparse(&h[1], &v));
        let lv: Vec<f64> = (0..n)
            .map(|i| v[i] - g0[i] * hv[0] - g1[i] * hv[1])
            .collect();
        let expected = quadratic_form(&before, &lv) + hv.dot(&(s_inv * hv));
        let mut scratch = vec![0.0; 3 * n];
        let returned = through_joint_update(&mut big, &mut scratch, [&g0, &g1], &h, s_inv, &v);
        let got = quadratic_form(&big, &v);
        assert!(
            (got - expected).abs() <= 1e-14 * expected.abs(),
            "{got} {expected}"
        );
        assert!(
            (returned - expected).abs() <= 1e-14 * expected.abs(),
            "{returned}"
        );
    }

    /// The structured Aᵀ Λ A against the product with A built densely
    /// from its action on unit vectors, and bitwise symmetric.
    #[test]
    fn congruence_is_the_dense_product() {
        let [x, acc, rate, _] = pass(400);
        let kalman = KalmanParams {
            speed: 20.0,
            ..KalmanParams::default()
        };
        let pass = at_1khz(&x, &acc, &rate);
        let line = DelayLine::new(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.0).unwrap();
        let n = line.n;
        let rows = line.step_rows(0);
        let a = dense_transition(&line, &rows);
        let mut big: Vec<f64> = (0..n * n)
            .map(|ij| value(ij / n + ij % n) + value((ij / n) * (ij % n)))
            .collect();
        let before = big.clone();
        let mut t = vec![0.0; n * n];
        line.congruence(&rows, &mut big, &mut t);
        let mut worst = 0.0f64;
        for c in 0..n {
            for d in 0..n {
                let dense: f64 = (0..n)
                    .flat_map(|r| (0..n).map(move |s| (r, s)))
                    .filter(|&(r, s)| a[r * n + c] != 0.0 && a[s * n + d] != 0.0)
                    .map(|(r, s)| a[r * n + c] * before[r * n + s] * a[s * n + d])
                    .sum();
                worst = worst.max((big[c * n + d] - dense).abs());
                assert_eq!(big[c * n + d].to_bits(), big[d * n + c].to_bits());
            }
        }
        assert!(worst <= 1e-12, "{worst:e}");
    }

    #[test]
    fn prediction_and_update_are_the_dense_formulas() {
        let [x, acc, rate, _] = pass(400);
        let kalman = KalmanParams {
            speed: 20.0,
            bias: BiasPrior {
                acc_std: 0.1,
                pitch_rate_std: 1e-3,
                acc_walk: 1e-3,
                pitch_rate_walk: 1e-5,
            },
            ..KalmanParams::default()
        };
        let pass = at_1khz(&x, &acc, &rate);
        let line = DelayLine::new(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.0).unwrap();
        let n = line.n;
        let rows = line.step_rows(0);
        let a = dense_transition(&line, &rows);
        // A symmetric, positive P: B Bᵀ of a fixed B.
        let b: Vec<f64> = (0..n * n).map(value).collect();
        let mut p: Vec<f64> = (0..n * n)
            .map(|ij| (0..n).map(|k| b[ij / n * n + k] * b[ij % n * n + k]).sum())
            .collect();
        let before = p.clone();
        let mut state = vec![0.0; n];
        line.predict(0, &mut state, &mut p);
        let mut q = vec![0.0; n * n];
        for &(i, bi) in &rows.b {
            for &(j, bj) in &rows.b {
                q[i * n + j] += rows.q * bi * bj;
            }
        }
        q[line.bias_acc * n + line.bias_acc] += 1e-6 * 1e-3;
        q[line.bias_rate * n + line.bias_rate] += 1e-10 * 1e-3;
        let product = |l: &[f64], r: &[f64]| -> Vec<f64> {
            (0..n * n)
                .map(|ij| (0..n).map(|k| l[ij / n * n + k] * r[k * n + ij % n]).sum())
                .collect()
        };
        let transpose =
            |m: &[f64]| -> Vec<f64> { (0..n * n).map(|ij| m[ij % n * n + ij / n]).collect() };
        let dense: Vec<f64> = product(&product(&a, &before), &transpose(&a))
            .iter()
            .zip(&q)
            .map(|(apa, q)| apa + q)
            .collect();
        let scale = dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = |got: &[f64], want: &[f64]| {
            got.iter()
                .zip(want)
                .fold(0.0f64, |m, (g, w)| m.max((g - w).abs()))
                / scale
        };
        let symmetric =
            |m: &[f64]| (0..n * n).all(|ij| m[ij].to_bits() == m[ij % n * n + ij / n].to_bits());
        // Measured: 1.7e-16 of P's largest entry, the update likewise.
        assert!(worst(&p, &dense) <= 4e-16, "{:e}", worst(&p, &dense));
        assert!(symmetric(&p));
        // The two scalar updates against Joseph's form, densely.
        let mut want = p.clone();
        for m in 0..2 {
            let mut h = vec![0.0; n];
            for &(c, v) in &line.h_row(m) {
                h[c] = v;
            }
            let ph: Vec<f64> = (0..n)
                .map(|i| (0..n).map(|j| want[i * n + j] * h[j]).sum())
                .collect();
            let r = line.model.r[(m, m)];
            let s = h.iter().zip(&ph).map(|(h, p)| h * p).sum::<f64>() + r;
            let g: Vec<f64> = ph.iter().map(|v| v / s).collect();
            let l: Vec<f64> = (0..n * n)
                .map(|ij| f64::from(u8::from(ij / n == ij % n)) - g[ij / n] * h[ij % n])
                .collect();
            want = product(&product(&l, &want), &transpose(&l));
            for (ij, w) in want.iter_mut().enumerate() {
                *w += r * g[ij / n] * g[ij % n];
            }
        }
        let mut record = Record::new(1, 2, n);
        line.update(1, [0.1, 0.01], &mut state, &mut p, Some(&mut record))
            .unwrap();
        assert!(worst(&p, &want) <= 4e-16, "{:e}", worst(&p, &want));
        assert!(symmetric(&p));
    }

    #[test]
    fn invariant_filter_gives_the_covariance_filters_variance() {
        let [x, acc, rate, _] = pass(3000);
        let bias = BiasPrior {
            acc_std: 0.1,
            pitch_rate_std: 1e-3,
            acc_walk: 0.0,
            pitch_rate_walk: 0.0,
        };
        // (bias, measured largest |Δσ| / σ), round-off's as for the
        // profile (7.1e-8 to 1.0e-6, 1.4e-6 to 4.0e-6).
        for (bias, measured) in [(BiasPrior::default(), 1.0e-6), (bias, 1.4e-6)] {
            let kalman = KalmanParams {
                noise_acc: 0.01,
                noise_pitch_rate: 1e-4,
                speed: 20.0,
                bias,
                ..KalmanParams::default()
            };
            let run = |covariance: bool| {
                let pass = at_1khz(&x, &acc, &rate);
                let options = RigidOptions {
                    with_std: true,
                    covariance,
                    line_spacing: 0.0,
                };
                smooth_rigid_pass(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.0, options).unwrap()
            };
            let (fast, dense) = (run(false), run(true));
            assert!(matches!(fast.filter, RigidFilter::Invariant { .. }));
            assert_eq!(dense.filter, RigidFilter::Covariance);
            assert_eq!(fast.y_std.len(), dense.y_std.len());
            let worst = fast
                .y_std
                .iter()
                .zip(&dense.y_std)
                .map(|(a, b)| (a - b).abs() / b)
                .fold(0.0, f64::max);
            let (lo, hi) = dense
                .y_std
                .iter()
                .fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
            eprintln!(
                "{bias:?}: sigma {lo:.4e} .. {hi:.4e} m, largest relative difference {worst:.2e}"
            );
            assert!(worst <= 2.0 * measured, "{worst:e}");
        }
    }

    #[test]
    fn the_covariance_filter_takes_what_the_invariant_one_cannot() {
        let [x, acc, rate, _] = pass(600);
        let kalman = KalmanParams {
            noise_acc: 0.01,
            noise_pitch_rate: 1e-4,
            speed: 20.0,
            ..KalmanParams::default()
        };
        let run = |x: &[f64], options: RigidOptions| {
            let pass = at_1khz(x, &acc, &rate);
            smooth_rigid_pass(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.0, options)
                .unwrap()
                .filter
        };
        let every_sample = RigidOptions {
            line_spacing: 0.0,
            ..RigidOptions::default()
        };
        let std = RigidOptions {
            with_std: true,
            ..every_sample
        };
        let forced = RigidOptions {
            covariance: true,
            ..every_sample
        };
        assert_eq!(run(&x, every_sample), RigidFilter::Invariant { rank: 4 });
        assert_eq!(run(&x, std), RigidFilter::Invariant { rank: 4 });
        // The default line (a point every 8 cm here, not every sample's) is
        // not the time-invariant model.
        assert_eq!(run(&x, RigidOptions::default()), RigidFilter::Covariance);
        assert_eq!(run(&x, forced), RigidFilter::Covariance);
        // The track vehicle's wheelbase, 8.26 m, is 413 spacings at 20 m/s
        // and 1 kHz: the rear axle sits on a point, just before it by
        // round-off on some samples.
        let on_points: Vec<f64> = (0..x.len()).map(|k| 20.0 + k as f64 * 0.02).collect();
        let track = at_1khz(&on_points, &acc, &rate);
        let line = DelayLine::new(HalfCarParams::TRACK, 0.5, kalman, &track, 0.0).unwrap();
        assert!(line.rear.iter().all(|b| b.frac == 0.0));
        assert!(line.invariant());
        let moving = KalmanParams {
            start: Start::Moving,
            ..kalman
        };
        let pass = at_1khz(&x, &acc, &rate);
        let options = RigidOptions::default();
        let p = smooth_rigid_pass(HalfCarParams::ROAD, 0.5, moving, &pass, 0.0, options).unwrap();
        assert_eq!(p.filter, RigidFilter::Covariance);
        // A speed 1 % higher over the second half.
        let varying: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(k, &x)| x + 0.0002 * k.saturating_sub(300) as f64)
            .collect();
        assert_eq!(run(&varying, every_sample), RigidFilter::Covariance);
    }

    #[test]
    fn the_backward_pass_in_blocks_is_the_whole_passs_bit_for_bit() {
        // A pass at varying speed with biases and y_std, in blocks of 700
        // samples (the last one short) and in one.
        let [x, acc, rate, _] = pass(3000);
        let varying: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(k, &x)| x + 1e-6 * (k * k) as f64 / 3000.0)
            .collect();
        let kalman = KalmanParams {
            noise_acc: 0.01,
            noise_pitch_rate: 1e-4,
            bias: BiasPrior {
                acc_std: 0.1,
                pitch_rate_std: 1e-3,
                acc_walk: 1e-3,
                pitch_rate_walk: 0.0,
            },
            ..KalmanParams::default()
        };
        let pass = at_1khz(&varying, &acc, &rate);
        let line = DelayLine::new(HalfCarParams::ROAD, 0.5, kalman, &pass, 0.05).unwrap();
        let (x0, p0) = line.prior(0.0).unwrap();
        let run = |block| {
            line.filter_and_smooth_in(&acc, &rate, &x0, &p0, true, block, &mut |_| {})
                .unwrap()
        };
        let (whole, blocks) = (run(usize::MAX / 2), run(700));
        assert_eq!(whole.y, blocks.y);
        assert_eq!(whole.var, blocks.var);
        assert_eq!(whole.bias, blocks.bias);
    }
}
