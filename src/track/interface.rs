//! Interface-Jacobian coupling of a vehicle and a track at their wheel
//! contacts (Sadjina et al. 2017): each unit is linear within a step, so
//! each one's outputs are an affine function of its inputs, and the
//! contact condition (profile = rail displacement) closes in one linear
//! solve (2×2 for the half-car, 4×4 for the coach) instead of a
//! fixed-point iteration. Both units solve the same problem
//! from what they exchange, so both find the same contact state.

use nalgebra::{DMatrix, DVector, Matrix2, Vector2};
use thiserror::Error;

/// Errors of the contact solve.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum InterfaceError {
    /// I − ∂w/∂F · ∂F/∂y has no inverse: the coupled step is not unique.
    #[error("the coupled contact problem is singular (I - dw/dF * dF/dy has no inverse)")]
    Singular,
    /// A sensitivity or value is NaN or infinite.
    #[error("the coupling data are not finite")]
    NotFinite,
    /// The two maps are not square maps of the same number of contacts.
    #[error("the coupling maps are not of one size")]
    Shape,
}

/// What a structure's prepared step gives at its load points (the rail's,
/// the bridge's): the deflection under each load with every force zero,
/// and the compliance between the points, so that for downward forces F
/// the deflections are w_i = z0_i − Σ_j H_ij F_j. Written once for every
/// structure with the contact interface.
#[derive(Debug, Clone, Default)]
pub struct LoadPoints {
    z0: Vec<f64>,
    // H_ij, row-major, symmetric.
    compliance: Vec<f64>,
}

/// Why forces do not fit the prepared load points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadError {
    /// Forces for another number of loads than were prepared.
    Count {
        /// Loads prepared.
        expected: usize,
        /// Forces given.
        got: usize,
    },
    /// A force is NaN or infinite.
    NotFinite(f64),
}

impl LoadPoints {
    /// Sets the free deflections `z0` and the compliance, H_ij =
    /// `entry(i, j)` for j ≤ i (the rest by symmetry), reusing the buffers.
    pub fn set(&mut self, z0: impl IntoIterator<Item = f64>, entry: impl Fn(usize, usize) -> f64) {
        self.z0.clear();
        self.z0.extend(z0);
        let m = self.z0.len();
        self.compliance.clear();
        self.compliance.resize(m * m, 0.0);
        for i in 0..m {
            for j in 0..=i {
                let h = entry(i, j);
                self.compliance[i * m + j] = h;
                self.compliance[j * m + i] = h;
            }
        }
    }

    /// The free deflections z0 and the compliance H (row-major, m/N).
    pub fn free_and_compliance(&self) -> (&[f64], &[f64]) {
        (&self.z0, &self.compliance)
    }

    /// Refuses forces of the wrong count or that are not finite.
    pub fn check(&self, forces: &[f64]) -> Result<(), LoadError> {
        if forces.len() != self.z0.len() {
            return Err(LoadError::Count {
                expected: self.z0.len(),
                got: forces.len(),
            });
        }
        match forces.iter().find(|f| !f.is_finite()) {
            Some(f) => Err(LoadError::NotFinite(*f)),
            None => Ok(()),
        }
    }

    /// The deflection under each load for `forces` ([`Self::check`]ed).
    pub fn deflections(&self, forces: &[f64]) -> Vec<f64> {
        let m = forces.len();
        (0..m)
            .map(|i| {
                self.z0[i]
                    - (0..m)
                        .map(|j| self.compliance[i * m + j] * forces[j])
                        .sum::<f64>()
            })
            .collect()
    }
}

/// One unit's outputs at the contacts as an affine function of its
/// inputs there: `out(input) = value + slope · (input − at)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineMap {
    /// The outputs at `at`.
    pub value: Vector2<f64>,
    /// ∂out/∂input.
    pub slope: Matrix2<f64>,
    /// The inputs at which the outputs are `value`.
    pub at: Vector2<f64>,
}

impl AffineMap {
    /// The outputs for `input`.
    pub fn eval(&self, input: &Vector2<f64>) -> Vector2<f64> {
        self.value + self.slope * (input - self.at)
    }
}

/// The contact state (profile y under each wheel, wheel forces F) that
/// satisfies both the vehicle's `forces` map F(y) and the track's
/// `displacements` map w(F), with y = w.
pub fn solve_contact(
    forces: &AffineMap,
    displacements: &AffineMap,
) -> Result<(Vector2<f64>, Vector2<f64>), InterfaceError> {
    let wide = |m: &AffineMap| AffineMaps {
        value: DVector::from_column_slice(m.value.as_slice()),
        slope: DMatrix::from_column_slice(2, 2, m.slope.as_slice()),
        at: DVector::from_column_slice(m.at.as_slice()),
    };
    let (y, f) = solve_contacts(&wide(forces), &wide(displacements))?;
    Ok((
        Vector2::from_column_slice(y.as_slice()),
        Vector2::from_column_slice(f.as_slice()),
    ))
}

/// [`AffineMap`] at any number of contacts (a coach's four wheelsets).
#[derive(Debug, Clone, PartialEq)]
pub struct AffineMaps {
    /// The outputs at `at`.
    pub value: DVector<f64>,
    /// ∂out/∂input.
    pub slope: DMatrix<f64>,
    /// The inputs at which the outputs are `value`.
    pub at: DVector<f64>,
}

impl AffineMaps {
    /// The outputs for `input`.
    pub fn eval(&self, input: &DVector<f64>) -> DVector<f64> {
        &self.value + &self.slope * (input - &self.at)
    }
}

/// [`solve_contact`] at any number of contacts: the profile under each
/// wheel and the wheels' forces.
pub fn solve_contacts(
    forces: &AffineMaps,
    displacements: &AffineMaps,
) -> Result<(DVector<f64>, DVector<f64>), InterfaceError> {
    let finite = |m: &AffineMaps| {
        m.value
            .iter()
            .chain(m.slope.iter())
            .chain(m.at.iter())
            .all(|x| x.is_finite())
    };
    if !(finite(forces) && finite(displacements)) {
        return Err(InterfaceError::NotFinite);
    }
    let n = forces.value.len();
    let square =
        |m: &AffineMaps| m.slope.shape() == (n, n) && m.value.len() == n && m.at.len() == n;
    if !(square(forces) && square(displacements)) {
        return Err(InterfaceError::Shape);
    }
    // y = w_b + J_T (F_a + J_H (y − y_a) − F_b)
    //   ⇔ (I − J_T J_H) y = w_b + J_T (F_a − J_H y_a − F_b)
    let (jh, jt) = (&forces.slope, &displacements.slope);
    let a = DMatrix::identity(n, n) - jt * jh;
    let b = &displacements.value + jt * (&forces.value - jh * &forces.at - &displacements.at);
    let y = a.lu().solve(&b).ok_or(InterfaceError::Singular)?;
    let f = forces.eval(&y);
    if !(y.iter().chain(f.iter()).all(|x| x.is_finite())) {
        return Err(InterfaceError::Singular);
    }
    Ok((y, f))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_contact_state_satisfies_both_maps() {
        let forces = AffineMap {
            value: Vector2::new(8.0e4, 1.2e5),
            slope: Matrix2::new(1.7e6, -2.0e4, -3.0e4, 3.4e6),
            at: Vector2::new(1e-3, -2e-3),
        };
        let displacements = AffineMap {
            value: Vector2::new(-1e-3, -1.5e-3),
            slope: Matrix2::new(-1.1e-8, -1e-10, -1e-10, -1.1e-8),
            at: Vector2::new(7e4, 1.1e5),
        };
        let (y, f) = solve_contact(&forces, &displacements).unwrap();
        let (fy, wf) = (forces.eval(&y), displacements.eval(&f));
        assert!((fy - f).norm() <= 1e-9 * f.norm());
        assert!((wf - y).norm() <= 1e-15, "{:e}", (wf - y).norm());
    }

    #[test]
    fn a_zero_track_slope_takes_the_displacements_as_they_are() {
        let forces = AffineMap {
            value: Vector2::new(1.0, 2.0),
            slope: Matrix2::new(3.0, 0.0, 0.0, 4.0),
            at: Vector2::zeros(),
        };
        let displacements = AffineMap {
            value: Vector2::new(0.5, -0.25),
            slope: Matrix2::zeros(),
            at: Vector2::new(9.0, 9.0),
        };
        let (y, _) = solve_contact(&forces, &displacements).unwrap();
        assert_eq!(y, displacements.value);
    }

    #[test]
    fn singular_and_non_finite_problems_are_errors() {
        let forces = AffineMap {
            value: Vector2::zeros(),
            slope: Matrix2::identity(),
            at: Vector2::zeros(),
        };
        let mut displacements = forces;
        assert_eq!(
            solve_contact(&forces, &displacements),
            Err(InterfaceError::Singular)
        );
        displacements.value[0] = f64::NAN;
        assert_eq!(
            solve_contact(&forces, &displacements),
            Err(InterfaceError::NotFinite)
        );
    }
}
