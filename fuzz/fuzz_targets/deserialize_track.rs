#![no_main]
//! Random bytes into the track FMU's fmi3DeserializeFMUState.
use track_fmu::fmi3_exports as e;
type M = track_fmu::TrackFmu;
include!("../deserialize.rs");
