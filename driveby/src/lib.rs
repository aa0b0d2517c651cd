//! The `driveby` co-simulation master: loads the HalfCar, Track, Road,
//! Bridge and ProfileEstimator FMUs through the `fmi` crate, runs the
//! paper's road, track and damage cases and the bridge case, and writes
//! CSV, JSON and figures; and turns recorded passes into profiles,
//! condition reports, surveys and soft zones (in-process).
//!
//! The simulation goes through the FMUs' C API only. The core library is
//! used in-process for parameter types, for the monolithic reference that
//! the track report compares against, and, with `--method kalman`, for the
//! offline smoothers that give a whole pass its profile (configured with
//! the same parameters as the estimator FMU: see `estimation`).

#![forbid(unsafe_code)]

pub mod batch;
pub mod bridge;
pub mod calibrate;
pub mod cases;
pub mod change;
pub mod coach_cosim;
pub mod condition;
pub mod cosim;
pub mod estimation;
pub mod field;
pub mod fmu;
pub mod output;
pub mod pass_files;
pub mod plot;
pub mod run;
pub mod sensitivity;
pub mod stiffness;
pub mod survey;
pub mod train;

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can stop a run, each a one-line message.
#[derive(Debug, Error)]
pub enum Error {
    /// An FMU file is not where it was looked for.
    #[error("{0}: FMU not found (build them with ./build_fmu.sh, or pass --fmu-dir)")]
    MissingFmu(PathBuf),
    /// The importer could not load an FMU.
    #[error("cannot load {path}: {message}")]
    Load {
        /// The FMU file.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// An FMI call returned an error.
    #[error("{fmu}: {call} failed: {message}")]
    Call {
        /// Which FMU.
        fmu: String,
        /// Which function.
        call: &'static str,
        /// The FMU's log message.
        message: String,
    },
    /// The FMU lacks a variable the master needs.
    #[error("{fmu} has no variable {name}")]
    NoVariable {
        /// Which FMU.
        fmu: String,
        /// The variable.
        name: String,
    },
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

/// The application layer's errors are the master's own two kinds.
impl From<driveby_app::Error> for Error {
    fn from(e: driveby_app::Error) -> Self {
        match e {
            driveby_app::Error::Input(m) => Error::Input(m),
            // A setting is an option here: named as the user typed it.
            driveby_app::Error::Setting { name, message } => {
                Error::Input(format!("--{} {message}", name.replace('_', "-")))
            }
            driveby_app::Error::Output { path, message } => Error::Output { path, message },
        }
    }
}
