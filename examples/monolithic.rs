//! Writes the monolithic vehicle–track reference (the paper's track case:
//! track preset, 20 m/s, Δt = 1 ms, axle 1 from 20 m to 110 m on a 140 m
//! track) as CSV, for tests of co-simulation masters in other languages.
//!
//! `cargo run --release --example monolithic -- [DAMAGE_LOSS] > reference.csv`

use driveby_core::coupled::{Coupled, CoupledParams};
use driveby_core::track::TrackParams;

fn main() {
    let loss: f64 = match std::env::args().nth(1).map(|s| s.parse()) {
        None => 0.0,
        Some(Ok(x)) => x,
        Some(Err(e)) => {
            eprintln!("monolithic: DAMAGE_LOSS must be a number: {e}");
            std::process::exit(2);
        }
    };
    let params = CoupledParams {
        track: TrackParams {
            damage_loss: loss,
            ..TrackParams::default()
        },
        ..CoupledParams::default()
    };
    let mut sim = match Coupled::new(params) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("monolithic: {e}");
            std::process::exit(1);
        }
    };
    println!("t,x_1,x_2,w_1,w_2,F_1,F_2,acc_s,pitch_rate");
    let mut s = *sim.sample();
    for k in 0..=4500 {
        if k > 0 {
            s = sim.step(1e-3).expect("the run stays on the rail");
        }
        println!(
            "{},{},{},{},{},{},{},{},{}",
            s.t,
            s.x[0],
            s.x[1],
            s.w[0],
            s.w[1],
            s.force[0],
            s.force[1],
            s.vehicle.acc_s(),
            s.vehicle.pitch_rate()
        );
    }
}
