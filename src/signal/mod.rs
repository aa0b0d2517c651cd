//! Signals along a pass: the wavelength band errors are judged in, band
//! filters and resampling, a short record's strongest frequency, robust
//! statistics and the edges of a zone.
//!
//! May use [`crate::numerics`].

pub mod band;
pub mod spectrum;
pub mod stats;
pub mod zones;
