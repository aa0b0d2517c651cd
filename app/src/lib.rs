//! The drive-by application layer: what the `driveby` CLI and the Python
//! wheel share above the physics core, and nothing of the FMUs or the
//! figures (no `fmi`, no `plotters`: the wheel builds without libclang
//! and fontconfig).
//!
//! - [`recorded`]: a recorded pass read from CSV (or columns), checked,
//!   resampled and placed along the line; [`table`] the CSV reader under it.
//! - [`estimate`]: the estimate pipeline of a pass, its options
//!   ([`estimate::EstimateSettings`], the one options type of CLI and
//!   wheel) and its summary and CSV.
//! - [`ride`]: a ride of any length, in sections when it is long: the
//!   memory is that of one section.
//! - [`vehicle`]: Table 1 overrides from a file or name–value pairs.
//! - [`simulate`]: a simulated pass from a finer truth and a sensor model.
//! - [`progress`]: the progress bar of a long pass.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod described;
mod error;
pub mod estimate;
pub mod progress;
pub mod recorded;
pub mod ride;
pub mod simulate;
pub mod table;
pub mod vehicle;

pub use error::Error;
