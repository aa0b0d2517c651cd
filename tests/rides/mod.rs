//! A bus's ride as a fleet records it, shared by `tests/long_ride.rs` and
//! `examples/bus_ride.rs`: the road half-car over an ISO 8608 class A
//! road (a 2 km random-phase profile, periodic, repeated), 1 kHz sensors
//! with noise and bias, and a stop every kilometre: 20 m/s, braking at
//! 5 m/s² to a standstill, 8 s standing, pulling away at 3 m/s². The
//! recorder starts while the bus drives (the first 5 s are cut off).

use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{Measured, Sensor, Sensors, SpeedProfile, Truth};

/// The sensor period, s.
pub const DT: f64 = 1e-3;

/// One kilometre's cycle of (duration, speed at its end), s and m/s:
/// cruise 50 s, brake 4 s, stand 8 s, pull away 20/3 s (1106.7 m).
const CYCLE: [(f64, f64); 4] = [(50.0, 20.0), (4.0, 0.0), (8.0, 0.0), (20.0 / 3.0, 20.0)];

/// The speed over `cycles` cycles.
fn route(cycles: usize) -> SpeedProfile {
    let (mut t, mut v) = (vec![0.0], vec![20.0]);
    for _ in 0..cycles {
        for (dt, speed) in CYCLE {
            t.push(t[t.len() - 1] + dt);
            v.push(speed);
        }
    }
    SpeedProfile::new(t, v).expect("a valid route")
}

/// The class A road over `length` m: a 2 km tile (its cosines are
/// periodic in it) repeated.
fn road(length: f64) -> Profile {
    let tile = RoadSpec {
        length: 2000.0,
        ..RoadSpec::default()
    }
    .generate()
    .expect("a valid road");
    let (tx, ty) = (tile.xs(), tile.ys());
    let per = tx.len() - 1;
    let points = (length / 2000.0).ceil() as usize * per + 1;
    let x = (0..points)
        .map(|i| (i / per) as f64 * 2000.0 + tx[i % per])
        .collect();
    let y = (0..points).map(|i| ty[i % per]).collect();
    Profile::new(x, y).expect("a valid profile")
}

/// A ride of about `km` km (the truth at `substeps` internal steps a
/// sample), times from 0 at the recorder's start.
pub fn bus_ride(km: f64, substeps: usize) -> Measured {
    let params = HalfCarParams::ROAD;
    let cut = 5.0;
    let cycle: f64 = CYCLE.iter().map(|c| c.0).sum();
    let cycles = km * 1000.0 / (1000.0 + 40.0 + 200.0 / 3.0);
    let profile = road(km * 1000.0 + 100.0);
    let speed = route(cycles.ceil() as usize);
    let truth = Truth {
        params,
        profile: &profile,
        speed: &speed,
        x_start: params.wheelbase() + 1.0,
        duration: cut + cycles * cycle,
        dt: DT,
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
    .measure(&truth, DT)
    .expect("the sensors sample");
    let k0 = (cut / DT).round() as usize;
    let keep: Vec<usize> = (k0..m.t.len()).collect();
    let mut ride = m.samples(&keep);
    let t0 = ride.t[0];
    for t in &mut ride.t {
        *t -= t0;
    }
    ride
}
