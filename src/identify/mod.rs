//! The vehicle's own parameters: from a pass over a surveyed section
//! (calibration) or, in part, from the agreement of its two axles
//! (consistency).
//!
//! May use every layer except [`crate::assess`].

pub mod calibrate;
pub mod consistency;
