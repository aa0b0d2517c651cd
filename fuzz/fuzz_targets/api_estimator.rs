#![no_main]
//! Random call sequences against the estimator FMU's C API.
use estimator_fmu::fmi3_exports as e;
type M = estimator_fmu::EstimatorFmu;
include!("../api.rs");
