//! Newmark-β time integration (eq 8 of the paper), shared by every forward
//! solver and by the direct inverse.
//!
//! The paper ties β to γ by β = ¼(½ + γ)², which is unconditionally stable
//! for every γ ≥ ½ and adds numerical damping for γ > ½. The constants are
//! recomputed for every step size, so a different Δt at each step is exact:
//! the scheme only carries (u, u̇, ü) from one step to the next.

use thiserror::Error;

/// Errors of the Newmark scheme.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NewmarkError {
    /// γ must be finite and in [0.5, 1]: below ½ the scheme is not
    /// unconditionally stable, above 1 it damps everything away.
    #[error("Newmark gamma must be finite and in [0.5, 1], got {0}")]
    Gamma(f64),
    /// The step size must be finite and strictly positive.
    #[error("time step must be finite and > 0, got {0}")]
    Step(f64),
}

/// The Newmark-β scheme for one value of γ (β follows from it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    gamma: f64,
    beta: f64,
}

impl Newmark {
    /// The scheme for `gamma`, with β = ¼(½ + γ)².
    pub fn new(gamma: f64) -> Result<Self, NewmarkError> {
        if !(gamma.is_finite() && (0.5..=1.0).contains(&gamma)) {
            return Err(NewmarkError::Gamma(gamma));
        }
        Ok(Self {
            gamma,
            beta: 0.25 * (0.5 + gamma) * (0.5 + gamma),
        })
    }

    /// γ of this scheme.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// β of this scheme.
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// The integration constants a0…a7 of eq 8 for one step of size `dt`.
    pub fn constants(&self, dt: f64) -> Result<Constants, NewmarkError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(NewmarkError::Step(dt));
        }
        let (g, b) = (self.gamma, self.beta);
        Ok(Constants {
            dt,
            a0: 1.0 / (b * dt * dt),
            a1: g / (b * dt),
            a2: 1.0 / (b * dt),
            a3: 1.0 / (2.0 * b) - 1.0,
            a4: g / b - 1.0,
            a5: dt / 2.0 * (g / b - 2.0),
            a6: (1.0 - g) * dt,
            a7: g * dt,
        })
    }
}

/// The constants a0…a7 of eq 8 for one step, and the scalar relations of
/// the scheme between the state at t and at t + Δt. Vector solvers apply
/// them component by component.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct Constants {
    /// The step size these constants were made for.
    pub dt: f64,
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    pub a6: f64,
    pub a7: f64,
}

impl Constants {
    /// ü at t + Δt from u at t + Δt (eq 12, eq 18).
    #[inline]
    pub fn acceleration(&self, u_new: f64, u: f64, v: f64, a: f64) -> f64 {
        self.a0 * (u_new - u) - self.a2 * v - self.a3 * a
    }

    /// u̇ at t + Δt from ü at t + Δt (eq 10, eq 19).
    #[inline]
    pub fn velocity(&self, v: f64, a: f64, a_new: f64) -> f64 {
        v + self.a6 * a + self.a7 * a_new
    }

    /// u̇ at t + Δt from u at t + Δt (eq 16).
    #[inline]
    pub fn velocity_from_displacement(&self, u_new: f64, u: f64, v: f64, a: f64) -> f64 {
        self.a1 * (u_new - u) - self.a4 * v - self.a5 * a
    }

    /// u at t + Δt from ü at t + Δt (eq 9): eq 12 solved for u.
    #[inline]
    pub fn displacement_from_acceleration(&self, a_new: f64, u: f64, v: f64, a: f64) -> f64 {
        (a_new + self.a2 * v + self.a3 * a) / self.a0 + u
    }

    /// u at t + Δt from u̇ at t + Δt (eq 11): eq 16 solved for u.
    #[inline]
    pub fn displacement_from_velocity(&self, v_new: f64, u: f64, v: f64, a: f64) -> f64 {
        (v_new + self.a4 * v + self.a5 * a) / self.a1 + u
    }

    /// ü at t + Δt from the displacement increment Δu (eq 12 with
    /// Δu = u(t + Δt) − u(t) given directly: the solvers work with
    /// increments so no O(|u|·ε) cancellation is amplified by a0).
    #[inline]
    pub fn acceleration_from_increment(&self, du: f64, v: f64, a: f64) -> f64 {
        self.a0 * du - self.a2 * v - self.a3 * a
    }

    /// Δu from ü at t + Δt (eq 9 as an increment).
    #[inline]
    pub fn increment_from_acceleration(&self, a_new: f64, v: f64, a: f64) -> f64 {
        (a_new + self.a2 * v + self.a3 * a) / self.a0
    }

    /// Δu from u̇ at t + Δt (eq 11 as an increment).
    #[inline]
    pub fn increment_from_velocity(&self, v_new: f64, v: f64, a: f64) -> f64 {
        (v_new + self.a4 * v + self.a5 * a) / self.a1
    }

    /// The inertia part a2 u̇ + a3 ü of the history force in increment form:
    /// K̄ Δu = f(t + Δt) − K u + M(a2 u̇ + a3 ü) + C(a4 u̇ + a5 ü).
    #[inline]
    pub fn inertia_increment_history(&self, v: f64, a: f64) -> f64 {
        self.a2 * v + self.a3 * a
    }

    /// The damping part a4 u̇ + a5 ü of the history force in increment form.
    #[inline]
    pub fn damping_increment_history(&self, v: f64, a: f64) -> f64 {
        self.a4 * v + self.a5 * a
    }

    /// Advances one degree of freedom by the increment `du`, updating its
    /// displacement, velocity and acceleration in place.
    #[inline]
    pub fn advance(&self, du: f64, u: &mut f64, v: &mut f64, a: &mut f64) {
        let a_new = self.acceleration_from_increment(du, *v, *a);
        *v = self.velocity(*v, *a, a_new);
        *a = a_new;
        *u += du;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn average_acceleration_constants() {
        let c = Newmark::new(0.5).unwrap().constants(0.01).unwrap();
        assert!((c.a0 - 4.0e4).abs() < 1e-9);
        assert!((c.a1 - 200.0).abs() < 1e-12);
        assert!((c.a2 - 400.0).abs() < 1e-12);
        assert!((c.a3 - 1.0).abs() < 1e-15);
        assert!((c.a4 - 1.0).abs() < 1e-15);
        assert!(c.a5.abs() < 1e-15);
        assert!((c.a6 - 0.005).abs() < 1e-15);
        assert!((c.a7 - 0.005).abs() < 1e-15);
    }

    #[test]
    fn inverse_relations_undo_forward_ones() {
        let c = Newmark::new(0.6).unwrap().constants(0.003).unwrap();
        let (u, v, a, u_new) = (0.2, -1.5, 3.0, 0.19);
        let a_new = c.acceleration(u_new, u, v, a);
        let v_new = c.velocity_from_displacement(u_new, u, v, a);
        assert!((c.velocity(v, a, a_new) - v_new).abs() < 1e-12);
        assert!((c.displacement_from_acceleration(a_new, u, v, a) - u_new).abs() < 1e-14);
        assert!((c.displacement_from_velocity(v_new, u, v, a) - u_new).abs() < 1e-14);
    }

    #[test]
    fn bad_gamma_and_step_are_typed_errors() {
        assert_eq!(Newmark::new(0.4), Err(NewmarkError::Gamma(0.4)));
        assert!(matches!(
            Newmark::new(f64::NAN),
            Err(NewmarkError::Gamma(_))
        ));
        let n = Newmark::new(0.5).unwrap();
        assert_eq!(n.constants(0.0), Err(NewmarkError::Step(0.0)));
        assert!(matches!(
            n.constants(f64::INFINITY),
            Err(NewmarkError::Step(_))
        ));
    }
}
