//! The Levenberg–Marquardt damping shared by the least-squares fits: the
//! damped normal equations and the schedule of their damping. Each fit
//! keeps its own residuals, Jacobian and stopping rule.

use nalgebra::{DMatrix, DVector};

/// The damping λ of the normal equations (JᵀJ + λ diag JᵀJ) δ = Jᵀr,
/// scaled by the diagonal (Marquardt's form, so the step does not depend
/// on the parameters' units): tenfold up after a rejected step, tenfold
/// down after an accepted one.
#[derive(Debug, Clone, Copy)]
pub struct Damping {
    lambda: f64,
    ceiling: f64,
}

/// The smallest damping: the step is then Gauss–Newton's to 1e-9.
const FLOOR: f64 = 1e-9;

impl Damping {
    /// Starts at `lambda`; past `ceiling` the fit has no downhill step left.
    pub fn new(lambda: f64, ceiling: f64) -> Self {
        Self { lambda, ceiling }
    }

    /// The damped step δ for the normal matrix `jtj` and gradient `jtr`,
    /// or `None` where the damped matrix is not positive definite.
    pub fn step(&self, jtj: &DMatrix<f64>, jtr: &DVector<f64>) -> Option<DVector<f64>> {
        let mut a = jtj.clone();
        for i in 0..a.nrows() {
            a[(i, i)] += self.lambda * jtj[(i, i)].max(1e-300);
        }
        a.cholesky().map(|ch| ch.solve(jtr))
    }

    /// A step lowered the cost: trust the quadratic model more.
    pub fn accept(&mut self) {
        self.lambda = (self.lambda / 10.0).max(FLOOR);
    }

    /// A step failed: trust the quadratic model less.
    pub fn reject(&mut self) {
        self.lambda *= 10.0;
    }

    /// The damping has passed its ceiling: no step will lower the cost.
    pub fn exhausted(&self) -> bool {
        self.lambda > self.ceiling
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_fit_is_solved_by_the_damped_steps() {
        // r = y − (a + b x) at a, b = 0; the minimum is a = 1, b = 2.
        let x: Vec<f64> = (0..10).map(f64::from).collect();
        let jac = DMatrix::from_fn(10, 2, |i, j| if j == 0 { 1.0 } else { x[i] });
        let mut theta = DVector::zeros(2);
        let mut damping = Damping::new(1e-3, 1e12);
        for _ in 0..20 {
            let r = DVector::from_fn(10, |i, _| 1.0 + 2.0 * x[i] - theta[0] - theta[1] * x[i]);
            let step = damping.step(&(jac.transpose() * &jac), &(jac.transpose() * &r));
            theta += step.unwrap();
            damping.accept();
        }
        assert!((theta[0] - 1.0).abs() < 1e-12 && (theta[1] - 2.0).abs() < 1e-12);
        let mut d = Damping::new(1e-9, 1e-8);
        d.reject();
        d.reject();
        assert!(d.exhausted());
    }
}
