//! A ride over an FRA class 6 line at 30 m/s, as a logger records it (a
//! pass CSV for `driveby estimate`): of the bogie coach (its car body's and
//! bogie frames' sensors, `--vehicle coach`) or of the paper's track
//! half-car over the same line (`--vehicle track`). The benchmarks' fleet
//! cost of the coach against the half-car.
//!
//! `cargo run --release --example coach_ride -- KM OUT.csv [coach|halfcar]`

use std::fmt::Write as _;
use std::io::Write as _;

use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::vehicle::description::Description;
use driveby_core::vehicle::ride::ride_over;
use driveby_core::HalfCarParams;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let km: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let out = args.get(2).map_or("coach_ride.csv", |s| s.as_str());
    let vehicle = args.get(3).map_or("coach", |s| s.as_str());
    let mut d = match vehicle {
        "coach" => Description::coach(),
        "halfcar" => Description::half_car(&HalfCarParams::TRACK),
        other => {
            eprintln!("coach_ride: vehicle {other:?}: expected coach or halfcar");
            std::process::exit(1);
        }
    };
    d.sensors.retain(|s| !s.name().starts_with("acc_axle"));
    let (speed, x0) = (30.0, 30.0);
    let rail = GeometrySpec {
        class: 6,
        length: km * 1000.0 + 2.0 * x0,
        seed: 3,
        ..GeometrySpec::default()
    }
    .generate()
    .expect("the geometry is generated");
    let seconds = km * 1000.0 / speed;
    let r =
        ride_over(&d, &rail, x0, seconds, 1e-3, 4, |_| speed).expect("the ride stays on the line");
    let noisy: Vec<Vec<f64>> = d
        .sensors
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let std = if s.name().starts_with("pitch_rate") {
                1e-4
            } else {
                0.01
            };
            let n = white_noise(7 + i as u64, std, r.t.len());
            r.readings[i].iter().zip(n).map(|(a, b)| a + b).collect()
        })
        .collect();
    let mut text = String::from("time,position");
    for s in &d.sensors {
        text += ",";
        text += s.name();
    }
    text += "\n";
    for k in 0..r.t.len() {
        let _ = write!(text, "{:.3},{}", r.t[k], r.x_lead[k]);
        for series in &noisy {
            let _ = write!(text, ",{}", series[k]);
        }
        text += "\n";
    }
    std::fs::File::create(out)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .expect("the CSV is written");
    println!(
        "{{\"samples\": {}, \"km\": {km}, \"vehicle\": \"{vehicle}\", \"sensors\": {}}}",
        r.t.len(),
        d.sensors.len()
    );
}
