//! What an estimated profile tells an owner: IRI, ISO 8608 class and
//! EN 13848 bands, soft zones in loaded profiles and their stiffness loss,
//! many passes aligned and fused into a survey, and change between
//! surveys.
//!
//! May use every layer except [`crate::identify`].

pub mod change;
pub mod condition;
pub mod damage;
pub mod stiffness;
pub mod survey;
