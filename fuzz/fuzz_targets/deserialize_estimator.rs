#![no_main]
//! Random bytes into the estimator FMU's fmi3DeserializeFMUState.
use estimator_fmu::fmi3_exports as e;
type M = estimator_fmu::EstimatorFmu;
include!("../deserialize.rs");
