//! The structure under the wheels: the rail as Hermite beams on springs,
//! its window moving with the vehicle, the monolithic vehicle–track
//! reference solution and the one-exchange coupling through the interface
//! Jacobians.
//!
//! May use the layers below: numerics, signal, profile, vehicle.

pub mod coupled;
pub mod interface;
pub mod rail;
pub mod window;
