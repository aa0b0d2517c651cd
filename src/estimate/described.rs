//! The paper's direct inverse for any described vehicle
//! ([`crate::vehicle::description`]): the surface under each wheel from
//! the sensors' readings, one sample at a time, wherever the sensors
//! determine it.
//!
//! Each step solves, for the displacement increment Δu of every degree of
//! freedom and the surface y under every wheel, the equations of motion at
//! t + Δt in the Newmark step's own form (what the forward model solves
//! for Δu given y),
//!
//! K̄ Δu − K_w y = M(a2 u̇ + a3 ü) + C(a4 u̇ + a5 ü) − K u,
//!
//! beside what each sensor read: an accelerometer's row s on
//! ü(t + Δt) = a0 Δu − a2 u̇ − a3 ü, a rate gyro's on
//! u̇(t + Δt) = a1 Δu − a4 u̇ − a5 ü. That is n + sensors equations in
//! n + wheels unknowns, solved by least squares (exactly when the readings
//! are a forward model's), and determined only if the stacked matrix has
//! full column rank: on the paper's half-car (two sensors, two wheels) it
//! is square and its solution the paper's eqs 9–23; on a bogie coach a
//! bogie frame's accelerometer and gyro determine its two wheelsets, the
//! car body's sensors alone do not (see [`DescribedInverse::new`]).
//!
//! With γ = ½ the recursion is the paper's: exact on a forward model's
//! readings, unbounded with noise (the smoothers are for that).

use nalgebra::{DMatrix, DVector};
use thiserror::Error;

use crate::numerics::newmark::{Constants, Newmark, NewmarkError};
use crate::vehicle::description::{Description, DescriptionError, State, Vehicle, VehicleError};

/// What stops the described inverse.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DescribedInverseError {
    /// The description cannot be assembled.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// The Newmark scheme refused γ or the step.
    #[error(transparent)]
    Newmark(#[from] NewmarkError),
    /// The vehicle's forward model refused its start.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The sensors do not determine every wheel's surface.
    #[error(
        "the sensors ({sensors}) do not determine the surface under each of the {wheels} wheels \
         sample by sample: the step's equations have rank {rank} of {unknowns}; the direct \
         method needs a bogie frame's accelerometer and gyro (or an axle box's accelerometer) \
         over each wheel, or use the smoother"
    )]
    Undetermined {
        /// The sensors there are.
        sensors: String,
        /// How many wheels.
        wheels: usize,
        /// The rank of the step's equations.
        rank: usize,
        /// Their unknowns: degrees of freedom plus wheels.
        unknowns: usize,
    },
    /// A reading per sensor, each finite, is needed.
    #[error("a sample needs {sensors} finite readings, one a sensor (got {got:?})")]
    Reading {
        /// How many sensors.
        sensors: usize,
        /// What was given.
        got: Vec<f64>,
    },
    /// The readings overflowed the estimate.
    #[error("the readings {0:?} give a non-finite estimate: they are out of any physical range")]
    Overflow(Vec<f64>),
}

/// The direct inverse of a described vehicle: its state, and the step's
/// least-squares solution for the step size last used.
#[derive(Debug, Clone)]
pub struct DescribedInverse {
    vehicle: Vehicle,
    newmark: Newmark,
    state: State,
    // The step size, its constants, the row scales and the pseudo-inverse.
    system: Option<(Constants, DVector<f64>, DMatrix<f64>)>,
    // The scaled step equations' condition number.
    condition: f64,
}

/// The relative singular value below which the step's equations are taken
/// as rank-deficient: far above round-off (1e-16) and far below the
/// weakest determined direction of the presets (the coach's bogie pitch,
/// about 1e-7 of the largest with the rows scaled to unit length).
const RANK_TOLERANCE: f64 = 1e-10;

impl DescribedInverse {
    /// The inverse of `description` with Newmark γ `gamma`, the vehicle at
    /// rest on the surface `y_start` (one height a wheel). Refuses a sensor
    /// set that does not determine each wheel's surface, checked on the
    /// step of size `dt` (the rank does not depend on it for a physical
    /// step).
    pub fn new(
        description: Description,
        gamma: f64,
        y_start: &[f64],
        dt: f64,
    ) -> Result<Self, DescribedInverseError> {
        let mut vehicle = Vehicle::new(description, gamma)?;
        vehicle.rest_on(y_start)?;
        let mut inverse = Self {
            state: vehicle.state().clone(),
            newmark: Newmark::new(gamma)?,
            vehicle,
            system: None,
            condition: f64::NAN,
        };
        inverse.prepare(dt)?;
        Ok(inverse)
    }

    /// The state after the last sample.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The condition number of the step's equations (rows scaled to unit
    /// length) at the step size last used: how much a sample's round-off
    /// or noise is amplified in that step's solution (and γ = ½ carries it
    /// on undamped).
    pub fn condition(&self) -> f64 {
        self.condition
    }

    /// The step's equations for step size `dt`, scaled row by row, and
    /// their pseudo-inverse; an error if they are not of full column rank.
    fn prepare(&mut self, dt: f64) -> Result<(), DescribedInverseError> {
        if self.system.as_ref().is_some_and(|(c, _, _)| c.dt == dt) {
            return Ok(());
        }
        let c = self.newmark.constants(dt)?;
        let m = self.vehicle.model();
        let (n, w, s) = (m.dofs.len(), m.wheel_input.ncols(), m.reads_rate.len());
        let k_eff = &m.stiffness + &m.mass * c.a0 + &m.damping * c.a1;
        let mut a = DMatrix::zeros(n + s, n + w);
        a.view_mut((0, 0), (n, n)).copy_from(&k_eff);
        a.view_mut((0, n), (n, w)).copy_from(&(-&m.wheel_input));
        for i in 0..s {
            let factor = if m.reads_rate[i] { c.a1 } else { c.a0 };
            for j in 0..n {
                a[(n + i, j)] = factor * m.sensor_rows[(i, j)];
            }
        }
        // Rows of unit length: the motion's rows are of order a0·mass, the
        // sensors' of a0; the rank is judged on the matrix's shape, not
        // its units (and a consistent system's solution is unchanged).
        let scales = DVector::from_fn(n + s, |i, _| 1.0 / a.row(i).norm());
        for i in 0..n + s {
            a.row_mut(i).scale_mut(scales[i]);
        }
        let svd = a.svd(true, true);
        let top = svd.singular_values.max();
        let rank = svd
            .singular_values
            .iter()
            .filter(|&&v| v > RANK_TOLERANCE * top)
            .count();
        if rank < n + w {
            let names: Vec<&str> = self
                .vehicle
                .description()
                .sensors
                .iter()
                .map(|s| s.name())
                .collect();
            return Err(DescribedInverseError::Undetermined {
                sensors: names.join(", "),
                wheels: w,
                rank,
                unknowns: n + w,
            });
        }
        let least = svd.singular_values.min();
        self.condition = top / least;
        let pinv = svd
            .pseudo_inverse(RANK_TOLERANCE * top)
            .expect("the SVD was computed with both factors");
        self.system = Some((c, scales, pinv));
        Ok(())
    }

    /// One sample `readings` (one a sensor, in the description's order) a
    /// step `dt` after the last: the surface under each wheel then, and the
    /// state advanced.
    pub fn step(&mut self, dt: f64, readings: &[f64]) -> Result<Vec<f64>, DescribedInverseError> {
        let sensors = self.vehicle.model().reads_rate.len();
        if readings.len() != sensors || !readings.iter().all(|v| v.is_finite()) {
            return Err(DescribedInverseError::Reading {
                sensors,
                got: readings.to_vec(),
            });
        }
        self.prepare(dt)?;
        let (c, scales, pinv) = self.system.as_ref().expect("prepared");
        let m = self.vehicle.model();
        let s = &self.state;
        let n = m.dofs.len();
        let inertia = s.v.zip_map(&s.a, |v, a| c.inertia_increment_history(v, a));
        let damping = s.v.zip_map(&s.a, |v, a| c.damping_increment_history(v, a));
        let motion = &m.mass * &inertia + &m.damping * &damping - &m.stiffness * &s.u;
        let mut b = DVector::zeros(n + sensors);
        b.rows_mut(0, n).copy_from(&motion);
        for i in 0..sensors {
            let row = m.sensor_rows.row(i).transpose();
            let history = if m.reads_rate[i] { &damping } else { &inertia };
            b[n + i] = readings[i] + row.dot(history);
        }
        let b = b.component_mul(scales);
        let x = pinv * b;
        let mut next = s.clone();
        for i in 0..n {
            let (mut u, mut v, mut a) = (next.u[i], next.v[i], next.a[i]);
            c.advance(x[i], &mut u, &mut v, &mut a);
            (next.u[i], next.v[i], next.a[i]) = (u, v, a);
        }
        let y: Vec<f64> = x.rows(n, x.len() - n).iter().copied().collect();
        if !(y.iter().all(|v| v.is_finite()) && next.u.iter().all(|v| v.is_finite())) {
            return Err(DescribedInverseError::Overflow(readings.to_vec()));
        }
        self.state = next;
        Ok(y)
    }
}
