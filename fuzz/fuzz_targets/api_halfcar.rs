#![no_main]
//! Random call sequences against the halfcar FMU's C API.
use halfcar_fmu::fmi3_exports as e;
type M = halfcar_fmu::HalfCarFmu;
include!("../api.rs");
