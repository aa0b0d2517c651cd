//! Drive-by infrastructure monitoring: the physics core.
//!
//! The pieces of the paper "Drive-by damage monitoring of transport
//! infrastructure using direct calculation of the profile", kept apart in
//! the OpenSees manner: the vehicle model ([`halfcar`]), the time
//! integrator ([`newmark`], the only place that computes Newmark
//! constants), the rail model ([`track`], with its banded solver in
//! [`banded`]), the surface profile ([`road`]), the paper's direct inverse
//! ([`inverse`]), the Kalman/RTS estimator for noisy sensors ([`kalman`],
//! its errors judged in the wavelength band of [`band`]) and the
//! monolithic vehicle–track reference ([`coupled`]), the soft-zone
//! detection in calculated loaded profiles ([`damage`]), the rail's own
//! geometry from the FRA spectra ([`geometry`]), and the one-exchange
//! coupling of a vehicle and a track through their interface Jacobians
//! ([`interface`]), and field data that the estimators' own model did not
//! make: a finer truth and a sensor model ([`sensors`]), and the indices
//! owners act on: IRI, ISO 8608 class, EN 13848 bands ([`condition`]), over
//! many passes aligned and fused ([`survey`]), and the vehicle's parameters
//! from a pass over a surveyed section ([`calibrate`]) or, in part, from the
//! agreement of its two axles ([`consistency`]).
//!
//! Conventions: SI units, displacements upward positive, forces of a wheel
//! on the surface downward positive.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod band;
pub mod banded;
#[cfg(feature = "baseline")]
pub mod baseline;
pub mod calibrate;
pub mod change;
pub mod condition;
pub mod consistency;
pub mod coupled;
pub mod damage;
pub mod geometry;
pub mod halfcar;
pub mod interface;
pub mod inverse;
pub mod kalman;
pub mod newmark;

pub mod road;
pub mod sensors;
pub mod stiffness;
pub mod survey;
pub mod track;
pub mod window;

pub use halfcar::{HalfCar, HalfCarError, HalfCarParams, VehicleState};
pub use inverse::{DirectInverse, Estimate, InverseError};
pub use newmark::{Constants, Newmark, NewmarkError};
