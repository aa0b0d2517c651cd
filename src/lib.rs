//! Drive-by infrastructure monitoring: the physics core.
//!
//! The pieces of the paper "Drive-by damage monitoring of transport
//! infrastructure using direct calculation of the profile", kept apart in
//! the OpenSees manner and stacked in layers. Each layer may use only the
//! layers listed above it here (`tests/layers.rs` keeps it so):
//!
//! - [`numerics`]: the Newmark-β integrator, the banded solver,
//!   Levenberg–Marquardt, the random generator. Uses nothing else.
//! - [`signal`]: wavelength bands, resampling, robust statistics, zone
//!   edges. Uses numerics.
//! - [`profile`]: road profiles (ISO 8608) and rail geometry (FRA).
//! - [`vehicle`]: the half-car and its sensors.
//! - [`track`]: the rail on springs, its moving window, the monolithic
//!   vehicle–track reference and the interface Jacobians.
//! - [`estimate`]: the paper's direct inverse, the Kalman/RTS smoother, the
//!   cross-entropy baseline.
//! - [`assess`]: what owners act on: IRI, ISO class and EN 13848 bands,
//!   soft-zone and stiffness detection, surveys of many passes, change.
//! - [`identify`]: the vehicle's parameters from a surveyed section or from
//!   the agreement of its two axles.
//!
//! `assess` and `identify` are the top and do not use each other.
//!
//! Conventions: SI units, displacements upward positive, forces of a wheel
//! on the surface downward positive.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod assess;
pub mod estimate;
pub mod identify;
pub mod numerics;
pub mod profile;
pub mod signal;
pub mod track;
pub mod vehicle;

pub use estimate::inverse::{DirectInverse, Estimate, InverseError};
pub use numerics::newmark::{Constants, Newmark, NewmarkError};
pub use vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};
