//! One filter step (predict, Joseph-form update) and the smoother map it
//! leaves: the affine backward step x_s(k) = c + G x_s(k+1).

use super::*;

/// One backward smoother step x_s(k) = c + G x_s(k+1).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Affine {
    pub(super) c: State,
    pub(super) g: Cov,
}

impl Affine {
    /// `self ∘ inner`.
    pub(super) fn after(&self, inner: &Affine) -> Affine {
        Affine {
            c: self.c + self.g * inner.c,
            g: self.g * inner.g,
        }
    }

    pub(super) fn apply(&self, z: &State) -> State {
        self.c + self.g * z
    }

    pub(super) fn to_vec(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.c.as_slice());
        out.extend_from_slice(self.g.as_slice());
    }

    pub(super) fn from_slice(s: &[f64]) -> Affine {
        Affine {
            c: State::from_column_slice(&s[..STATE_SIZE]),
            g: Cov::from_column_slice(&s[STATE_SIZE..STATE_SIZE + STATE_SIZE * STATE_SIZE]),
        }
    }
}

pub(super) const AFFINE_LEN: usize = STATE_SIZE + STATE_SIZE * STATE_SIZE;

/// The filter's state at one time point.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Filtered {
    pub(super) x: State,
    pub(super) p: Cov,
}

/// What one filter step leaves: the filtered point, the smoother map back
/// to the previous point (when asked for), the predicted covariance and
/// the log-likelihood of the step's innovation, −½ (ln det S + νᵀ S⁻¹ ν).
pub(super) struct Step {
    pub(super) filtered: Filtered,
    pub(super) map: Option<Affine>,
    pub(super) p_pred: Cov,
    pub(super) log_likelihood: f64,
}

/// One filter step: predict with the transition, update with the two
/// measurements (Joseph form), the profile having moved on by `distance`
/// metres (its increment variance is per metre), and, if `with_map`, the smoother map back to
/// the previous point (a third of the step's cost, and unused when no
/// smoothing reaches back that far). Pure: the previous point is not changed.
pub(super) fn filter_step(
    model: &mut Model,
    prev: &Filtered,
    dt: f64,
    distance: f64,
    acc_s: f64,
    pitch_rate: f64,
    with_map: bool,
) -> Result<Step, KalmanError> {
    for (name, value) in [("acc_s", acc_s), ("pitch_rate", pitch_rate)] {
        if !value.is_finite() {
            return Err(KalmanError::Sample { name, value });
        }
    }
    let tr = model.transition(dt)?;
    let q = model.kalman.increment_variance_per_metre() * distance;
    let x_p = tr.a * prev.x;
    let ap = tr.a * prev.p;
    let mut p_p = ap * tr.a.transpose() + tr.b * tr.b.transpose() * q;
    let walk = model.bias_walk(dt);
    p_p[(10, 10)] += walk.0;
    p_p[(11, 11)] += walk.1;
    let p_p = symmetric(p_p);

    let (h, r) = (&model.h, &model.r);
    let ph = p_p * h.transpose();
    let s = symmetric2(h * ph + r);
    // S is at least R, positive definite: Cholesky always succeeds on
    // finite numbers.
    let overflow = KalmanError::Overflow { acc_s, pitch_rate };
    let s_chol = s.cholesky().ok_or(overflow.clone())?;
    let gain = s_chol.solve(&ph.transpose()).transpose();
    let innovation = Vector2::new(acc_s, pitch_rate) - h * x_p;
    let log_likelihood = -0.5
        * (2.0 * s_chol.l().diagonal().map(f64::ln).sum()
            + innovation.dot(&s_chol.solve(&innovation)));
    let x = x_p + gain * innovation;
    let ikh = Cov::identity() - gain * h;
    let p = symmetric(ikh * p_p * ikh.transpose() + gain * r * gain.transpose());
    if !(x.iter().all(|v| v.is_finite()) && p.iter().all(|v| v.is_finite())) {
        return Err(overflow);
    }
    let filtered = Filtered { x, p };
    if !with_map {
        return Ok(Step {
            filtered,
            map: None,
            p_pred: p_p,
            log_likelihood,
        });
    }

    // Smoother gain G = P_f Aᵀ P_p⁻¹, by solving P_p Gᵀ = A P_f; P_p can
    // be near-singular (the level of the profile is unobservable), so a
    // failed Cholesky falls back to a least-squares SVD solve. Without
    // biases their rows and columns are zero: the solve is over the rest,
    // and they stay 0.
    let g_t = if model.kalman.bias.any() {
        solve_gain(&p_p, &ap).ok_or(overflow.clone())?
    } else {
        let block = p_p.fixed_view::<UNBIASED, UNBIASED>(0, 0).into_owned();
        let rhs = ap.fixed_view::<UNBIASED, STATE_SIZE>(0, 0).into_owned();
        let part = solve_gain_unbiased(&block, &rhs).ok_or(overflow.clone())?;
        let mut g_t = Cov::zeros();
        g_t.fixed_view_mut::<UNBIASED, STATE_SIZE>(0, 0)
            .copy_from(&part);
        g_t
    };
    let g = g_t.transpose();
    let map = Affine {
        c: prev.x - g * x_p,
        g,
    };
    if !(map.g.iter().all(|v| v.is_finite()) && map.c.iter().all(|v| v.is_finite())) {
        return Err(overflow);
    }
    Ok(Step {
        filtered,
        map: Some(map),
        p_pred: p_p,
        log_likelihood,
    })
}

/// X with P X = R for a symmetric positive (semi)definite P: Cholesky, or
/// a least-squares SVD solve where Cholesky fails. (nalgebra's SVD is not
/// generic over a const size: one function per size.)
macro_rules! solve_gain {
    ($name:ident, $n:expr) => {
        fn $name(
            p: &SMatrix<f64, $n, $n>,
            rhs: &SMatrix<f64, $n, STATE_SIZE>,
        ) -> Option<SMatrix<f64, $n, STATE_SIZE>> {
            match p.cholesky() {
                Some(ch) => Some(ch.solve(rhs)),
                None => p.svd(true, true).solve(rhs, 1e-14 * p.norm()).ok(),
            }
        }
    };
}
solve_gain!(solve_gain, STATE_SIZE);
solve_gain!(solve_gain_unbiased, UNBIASED);

pub(super) fn symmetric(p: Cov) -> Cov {
    (p + p.transpose()) * 0.5
}

pub(super) fn symmetric2(p: Matrix2<f64>) -> Matrix2<f64> {
    (p + p.transpose()) * 0.5
}
