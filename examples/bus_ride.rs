//! A bus's ride as a fleet records it, written as a pass CSV for `driveby
//! estimate` (the benchmarks' long rides): the road half-car over an ISO
//! 8608 class A road (a 2 km random-phase profile, periodic, repeated),
//! 1 kHz sensors with noise and bias, and a stop every kilometre: 20 m/s,
//! braking at 5 m/s² to a standstill, 8 s standing, pulling away at 3 m/s².
//! The recorder starts while the bus drives (the first 5 s are cut off).
//!
//! `cargo run --release --example bus_ride -- KM OUT.csv [SUBSTEPS]`

use std::fmt::Write as _;
use std::io::Write as _;

use driveby_core::halfcar::HalfCarParams;
use driveby_core::road::{Profile, RoadSpec};
use driveby_core::sensors::{Sensor, Sensors, SpeedProfile, Truth};

/// One kilometre's cycle of (time, speed) corners, s and m/s: cruise
/// 50 s, brake 4 s, stand 8 s, pull away 20/3 s.
fn route(km: f64) -> SpeedProfile {
    let cycle = [(50.0, 20.0), (4.0, 0.0), (8.0, 0.0), (20.0 / 3.0, 20.0)];
    let (mut t, mut v) = (vec![0.0], vec![20.0]);
    // Each cycle covers 1000 + 40 + 66.7 m.
    for _ in 0..(km.ceil() as usize) {
        for (dt, speed) in cycle {
            t.push(t[t.len() - 1] + dt);
            v.push(speed);
        }
    }
    SpeedProfile::new(t, v).expect("a valid route")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let km: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5.0);
    let out = args.get(2).map_or("bus_ride.csv", |s| s.as_str());
    let substeps: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(4);
    let params = HalfCarParams::ROAD;
    let tile = RoadSpec {
        length: 2000.0,
        ..RoadSpec::default()
    }
    .generate()
    .expect("a valid road");
    let length = km * 1000.0 + 100.0;
    let (tx, ty) = (tile.xs(), tile.ys());
    let per = tx.len() - 1;
    let points = (length / 2000.0).ceil() as usize * per + 1;
    let x: Vec<f64> = (0..points)
        .map(|i| (i / per) as f64 * 2000.0 + tx[i % per])
        .collect();
    let y: Vec<f64> = (0..points).map(|i| ty[i % per]).collect();
    let road = Profile::new(x, y).expect("a valid profile");
    let speed = route(km);
    let dt = 1e-3;
    let cut = 5.0;
    // The time to cover `km` (cycles of 1106.7 m in 68.7 s).
    let cycles = km * 1000.0 / (1000.0 + 40.0 + 200.0 / 3.0);
    let duration = cut + cycles * (50.0 + 4.0 + 8.0 + 20.0 / 3.0);
    let truth = Truth {
        params,
        profile: &road,
        speed: &speed,
        x_start: params.wheelbase() + 1.0,
        duration,
        dt,
        substeps,
    }
    .run()
    .expect("the ride simulates");
    let sensor = |noise, bias| Sensor {
        noise,
        bias,
        ..Sensor::default()
    };
    let m = Sensors {
        acc: sensor(0.01, 0.05),
        pitch_rate: sensor(1e-4, 5e-4),
        seed: 7,
    }
    .measure(&truth, dt)
    .expect("the sensors sample");
    drop(truth);
    let k0 = (cut / dt).round() as usize;
    let mut text = String::from("time,acc_s,pitch_rate,position,y_1_true\n");
    for k in k0..m.t.len() {
        let _ = writeln!(
            text,
            "{:.3},{},{},{},{}",
            m.t[k] - m.t[k0],
            m.acc_s[k],
            m.pitch_rate[k],
            m.x_front[k],
            m.y_true[k].0
        );
    }
    std::fs::File::create(out)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .expect("the CSV is written");
    println!(
        "{{\"samples\": {}, \"km\": {:.3}, \"duration_s\": {:.1}}}",
        m.t.len() - k0,
        (m.x_front[m.t.len() - 1] - m.x_front[k0]) / 1000.0,
        m.t[m.t.len() - 1] - m.t[k0]
    );
}
