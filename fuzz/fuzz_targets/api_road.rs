#![no_main]
//! Random call sequences against the road FMU's C API.
use road_fmu::fmi3_exports as e;
type M = road_fmu::RoadFmu;
include!("../api.rs");
