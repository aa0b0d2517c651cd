#![no_main]
//! Random call sequences against the track FMU's C API.
use track_fmu::fmi3_exports as e;
type M = track_fmu::TrackFmu;
include!("../api.rs");
