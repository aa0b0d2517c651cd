//! Signals along a pass: the wavelength band errors are judged in, band
//! filters and resampling, robust statistics and the edges of a zone.
//!
//! May use [`crate::numerics`].

pub mod band;
pub mod stats;
pub mod zones;
