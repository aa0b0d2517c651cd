//! The monolithic vehicle–track solver on long lines, with and without the
//! window that follows the vehicle: wall time and real-time factor (simulated
//! seconds per wall second). Prints one JSON object per line.
//!
//! `cargo run --release --example long_line -- [LINE_KM] [TRAVEL_M] [HALF_M]`

use std::time::Instant;

use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::rail::TrackParams;

fn run(length: f64, travel: f64, half: Option<f64>) -> (f64, usize) {
    let mut sim = Coupled::new(CoupledParams {
        track: TrackParams {
            length,
            ..TrackParams::default()
        },
        window_half_length: half,
        // A moving window needs gamma > 0.5 for the rail; both runs use it.
        rail_gamma: 0.51,
        ..CoupledParams::default()
    })
    .expect("valid case");
    let steps = (travel / 0.02).round() as usize;
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(1e-3).expect("on the rail");
    }
    (start.elapsed().as_secs_f64(), steps)
}

fn main() {
    let arg = |i: usize, d: f64| {
        std::env::args()
            .nth(i)
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let (km, travel, half) = (arg(1, 10.0), arg(2, 9_950.0), arg(3, 30.0));
    let length = km * 1000.0;
    let travel = travel.min(length - 30.0);
    for (label, h) in [("window", Some(half)), ("whole_line", None)] {
        // The whole 10 km line costs ~1 ms a step: time a short stretch of it.
        let t = if h.is_none() && length > 2000.0 {
            travel.min(100.0)
        } else {
            travel
        };
        let (wall, steps) = run(length, t, h);
        println!(
            "{{\"line_m\": {length}, \"model\": \"{label}\", \"half_m\": {}, \"steps\": {steps}, \"wall_s\": {wall:e}, \
             \"ns_per_step\": {:e}, \"real_time_factor\": {:e}}}",
            h.unwrap_or(0.0),
            wall * 1e9 / steps as f64,
            steps as f64 * 1e-3 / wall
        );
    }
}
