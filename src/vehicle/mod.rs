//! The vehicle: its description (bodies, suspensions, wheels, sensors;
//! the half-car and the Manchester coach as presets), the paper's half-car
//! (its matrices and Newmark step) and the sensors that record it (a finer
//! truth, noise, bias, jitter).
//!
//! May use [`crate::numerics`], [`crate::signal`] and [`crate::profile`].

pub mod description;
pub mod halfcar;
pub mod ride;
pub mod sensors;
