//! The surface a vehicle rides on: road profiles (ISO 8608 spectra, random
//! phases, the tyre patch) and rail geometry (the FRA track classes).
//!
//! May use [`crate::numerics`] and [`crate::signal`].

pub mod geometry;
pub mod road;
