//! The structure under the wheels: the rail as Hermite beams on springs,
//! its window moving with the vehicle, the monolithic vehicle–track
//! reference solution and the one-exchange coupling through the interface
//! Jacobians, and a bridge (a beam on supports, in its modes).
//!
//! May use the layers below: numerics, signal, profile, vehicle.

pub mod beam;
pub mod bridge;
pub mod coupled;
pub mod described;
pub mod interface;
pub mod rail;
pub mod window;
