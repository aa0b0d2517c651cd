//! The application layer's error: one line, naming the file, sample or
//! setting at fault.

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can stop an estimate, each a one-line message.
#[derive(Debug, Error)]
pub enum Error {
    /// Bad input files or values.
    #[error("{0}")]
    Input(String),
    /// A setting out of its range, named by its field in the settings
    /// (`grid`, `per_wheel`, `noise_acc`, ...), so that each front end names
    /// it in its own words: the CLI as its flag (`--grid`), the wheel as its
    /// keyword (`grid`). Displayed with the field's name.
    #[error("{name} {message}")]
    Setting {
        /// The field of the settings.
        name: &'static str,
        /// What is wrong, to follow the name ("must be > 0, got -1").
        message: String,
    },
    /// Writing an output failed.
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}
