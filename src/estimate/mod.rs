//! The profile from a vehicle's response: the paper's direct inverse
//! (Newmark-β run backwards; [`described`] for any described vehicle whose
//! sensors determine its wheels), the Kalman/RTS smoother for noisy, biased
//! sensors, and the cross-entropy optimisation the direct method replaces
//! (feature `baseline`).
//!
//! May use the layers below: numerics, signal, profile, vehicle, track.

#[cfg(feature = "baseline")]
pub mod baseline;
pub mod described;
pub mod inverse;
pub mod kalman;
