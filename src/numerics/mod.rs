//! Numerical building blocks with no physics of their own: the Newmark-β
//! constants and step, the banded symmetric solver, a Levenberg–Marquardt
//! loop and the random generator every synthetic input draws from.
//!
//! Uses nothing else in the crate.

pub mod banded;
pub mod invalid;
pub mod lm;
pub mod newmark;
pub mod random;
