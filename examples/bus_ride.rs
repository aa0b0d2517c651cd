//! A bus's ride as a fleet records it (`tests/rides`), written as a pass
//! CSV for `driveby estimate`: the benchmarks' long rides.
//!
//! `cargo run --release --example bus_ride -- KM OUT.csv [SUBSTEPS]`

use std::fmt::Write as _;
use std::io::Write as _;

#[path = "../tests/rides/mod.rs"]
mod rides;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let km: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5.0);
    let out = args.get(2).map_or("bus_ride.csv", |s| s.as_str());
    let substeps: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(4);
    let m = rides::bus_ride(km, substeps);
    let mut text = String::from("time,acc_s,pitch_rate,position,y_1_true\n");
    for k in 0..m.t.len() {
        let _ = writeln!(
            text,
            "{:.3},{},{},{},{}",
            m.t[k], m.acc_s[k], m.pitch_rate[k], m.x_front[k], m.y_true[k].0
        );
    }
    std::fs::File::create(out)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .expect("the CSV is written");
    let n = m.t.len();
    println!(
        "{{\"samples\": {}, \"km\": {:.3}, \"duration_s\": {:.1}}}",
        n,
        (m.x_front[n - 1] - m.x_front[0]) / 1000.0,
        m.t[n - 1]
    );
}
