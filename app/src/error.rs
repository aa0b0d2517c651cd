//! The application layer's error: one line, naming the file, sample or
//! option at fault.

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can stop an estimate, each a one-line message.
#[derive(Debug, Error)]
pub enum Error {
    /// Bad options or input files.
    #[error("{0}")]
    Input(String),
    /// Writing an output failed.
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}
