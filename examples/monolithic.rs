//! Writes the core's reference solutions as CSV, for tests of co-simulation
//! masters in other languages:
//!
//! - `track [DAMAGE_LOSS [GEOMETRY_CLASS]]` (the default): the monolithic
//!   vehicle–track solution of the paper's track case (track preset,
//!   20 m/s, Δt = 1 ms, axle 1 from 20 m to 110 m on a 140 m undamped
//!   track; flat, or the FRA class's geometry of seed 1 as the Track FMU
//!   makes it); w is the rail top, deflection plus geometry;
//! - `road`: the half-car of the road preset at 20 m/s over `driveby
//!   road`'s generated road (seed 1, class A, 106.75 m), axle 1 from
//!   5.75 m over 100 m, Δt = 1 ms: the profile under each axle and the
//!   response;
//! - `bridge`: the half-car of the road preset at 20 m/s over the default
//!   bridge (a 20 m span from 20 m on the line, 2 % damping) on flat rigid
//!   ground, axle 1 from 5.75 m for 2.5 s, Δt = 1 ms, car and deck solved
//!   together each step: the deflection under each wheel and the response;
//! - `bridge road`: the same over the class A road of seed 1 (60 m long,
//!   as the Road FMU makes it with `length = 60`), on the approach, the
//!   deck and the exit alike: w is the road plus the deflection.
//!
//! `cargo run --release --example monolithic -- [track [LOSS [CLASS]] | road | bridge [road]] > reference.csv`

use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::RoadSpec;
use driveby_core::track::bridge::{ride, BridgeParams};
use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::halfcar::simulate_rigid;
use driveby_core::HalfCarParams;

fn fail(message: String) -> ! {
    eprintln!("monolithic: {message}");
    std::process::exit(1);
}

fn track(loss: f64, class: u8) {
    let params = CoupledParams {
        track: TrackParams {
            damage_loss: loss,
            ..TrackParams::default()
        },
        ..CoupledParams::default()
    };
    let geometry = (class > 0).then(|| {
        GeometrySpec {
            class,
            length: params.track.length,
            ..GeometrySpec::default()
        }
        .generate()
        .unwrap_or_else(|e| fail(e.to_string()))
    });
    let mut sim = Coupled::with_geometry(params, geometry).unwrap_or_else(|e| fail(e.to_string()));
    println!("t,x_1,x_2,w_1,w_2,F_1,F_2,acc_s,pitch_rate");
    let mut s = *sim.sample();
    for k in 0..=4500 {
        if k > 0 {
            s = sim.step(1e-3).unwrap_or_else(|e| fail(e.to_string()));
        }
        println!(
            "{},{},{},{},{},{},{},{},{}",
            s.t,
            s.x[0],
            s.x[1],
            s.profile()[0],
            s.profile()[1],
            s.force[0],
            s.force[1],
            s.vehicle.acc_s(),
            s.vehicle.pitch_rate()
        );
    }
}

fn road() {
    let p = HalfCarParams::ROAD;
    let (speed, dt, x0) = (20.0, 1e-3, p.wheelbase() + 1.0);
    // `driveby road`'s road: as long as the front axle's end + 1 m.
    let profile = RoadSpec {
        length: x0 + 100.0 + 1.0,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap_or_else(|e| fail(e.to_string()));
    let t: Vec<f64> = (0..=5000).map(|k| k as f64 * dt).collect();
    let under = |offset: f64| -> Vec<f64> {
        t.iter()
            .map(|t| profile.elevation(x0 - offset + speed * t))
            .collect::<Result<_, _>>()
            .unwrap_or_else(|e| fail(e.to_string()))
    };
    let (y_1, y_2) = (under(0.0), under(p.wheelbase()));
    let states = simulate_rigid(p, 0.5, &t, &y_1, &y_2).unwrap_or_else(|e| fail(e.to_string()));
    println!("t,x_1,x_2,y_1,y_2,acc_s,pitch_rate");
    for (k, s) in states.iter().enumerate() {
        let x_1 = x0 + speed * t[k];
        println!(
            "{},{},{},{},{},{},{}",
            t[k],
            x_1,
            x_1 - p.wheelbase(),
            y_1[k],
            y_2[k],
            s.acc_s(),
            s.pitch_rate()
        );
    }
}

/// The length of the road of `bridge road`, m: past the front axle's last
/// position (5.75 m + 50 m).
const BRIDGE_ROAD_LENGTH: f64 = 60.0;

fn bridge(on_road: bool) {
    let p = HalfCarParams::ROAD;
    let road = on_road
        .then(|| {
            RoadSpec {
                length: BRIDGE_ROAD_LENGTH,
                ..RoadSpec::default()
            }
            .generate()
        })
        .transpose()
        .unwrap_or_else(|e| fail(e.to_string()));
    let samples = ride(
        p,
        BridgeParams::default(),
        road.as_ref(),
        20.0,
        p.wheelbase() + 1.0,
        (1e-3, 2500),
        9.81,
    )
    .unwrap_or_else(|e| fail(e.to_string()));
    println!("t,x_1,x_2,w_1,w_2,F_1,F_2,acc_s,pitch_rate,w_mid");
    for s in samples {
        println!(
            "{},{},{},{},{},{},{},{},{},{}",
            s.t,
            s.x[0],
            s.x[1],
            s.w[0],
            s.w[1],
            s.force[0],
            s.force[1],
            s.acc_s,
            s.pitch_rate,
            s.w_mid
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |s: &String| {
        s.parse::<f64>()
            .unwrap_or_else(|e| fail(format!("DAMAGE_LOSS must be a number: {e}")))
    };
    let class = |s: &String| {
        s.parse::<u8>()
            .unwrap_or_else(|e| fail(format!("GEOMETRY_CLASS must be 0 to 6: {e}")))
    };
    match args.first().map(String::as_str) {
        None | Some("track") => track(
            args.get(1).map(number).unwrap_or(0.0),
            args.get(2).map(class).unwrap_or(0),
        ),
        Some("road") => road(),
        Some("bridge") => bridge(args.get(1).is_some_and(|a| a == "road")),
        // The first form of the command took the loss alone.
        Some(_) => track(number(&args[0]), 0),
    }
}
