#![no_main]
//! Random bytes into the halfcar FMU's fmi3DeserializeFMUState.
use halfcar_fmu::fmi3_exports as e;
type M = halfcar_fmu::HalfCarFmu;
include!("../deserialize.rs");
