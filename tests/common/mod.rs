//! The paper's road case, shared by the test files that estimate it.
#![allow(dead_code)] // each test file uses a part

use driveby_core::profile::road::RoadSpec;
use driveby_core::vehicle::halfcar::{simulate_rigid, HalfCarParams};

pub const DT: f64 = 1e-3;
pub const SPEED: f64 = 20.0;

/// The road case: front axle from wheelbase + 1 m over 100 m at 20 m/s.
pub struct RoadCase {
    pub t: Vec<f64>,
    pub x1: Vec<f64>,
    pub x2: Vec<f64>,
    pub y1: Vec<f64>,
    pub y2: Vec<f64>,
    pub acc: Vec<f64>,
    pub rate: Vec<f64>,
}

pub fn road_case() -> RoadCase {
    let params = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().unwrap();
    let x0 = params.wheelbase() + 1.0;
    let t: Vec<f64> = (0..=5000).map(|k| k as f64 * DT).collect();
    let x1: Vec<f64> = t.iter().map(|t| x0 + SPEED * t).collect();
    let x2: Vec<f64> = x1.iter().map(|x| x - params.wheelbase()).collect();
    let y1: Vec<f64> = x1.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let y2: Vec<f64> = x2.iter().map(|x| road.elevation(*x).unwrap()).collect();
    let states = simulate_rigid(params, 0.5, &t, &y1, &y2).unwrap();
    RoadCase {
        acc: states.iter().map(|s| s.acc_s()).collect(),
        rate: states.iter().map(|s| s.pitch_rate()).collect(),
        t,
        x1,
        x2,
        y1,
        y2,
    }
}
