#![no_main]
//! Random bytes into the road FMU's fmi3DeserializeFMUState.
use road_fmu::fmi3_exports as e;
type M = road_fmu::RoadFmu;
include!("../deserialize.rs");
