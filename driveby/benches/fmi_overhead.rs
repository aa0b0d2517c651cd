//! Cost of one communication step through the C API (set inputs, doStep,
//! get outputs) for each FMU, from Rust through the `fmi` importer, beside
//! the core's own cost for the same step. Needs the built FMUs
//! (./build_fmu.sh; FMU_DIR overrides the folder).

use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use driveby::fmu::Unit;
use driveby_core::estimate::inverse::DirectInverse;
use driveby_core::estimate::kalman::{KalmanEstimator, KalmanParams};
use driveby_core::profile::road::RoadSpec;
use driveby_core::track::rail::{Track, TrackParams};
use driveby_core::{HalfCar, HalfCarParams};

const DT: f64 = 1e-3;

fn fmu_dir() -> PathBuf {
    std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")))
}

fn started(name: &str) -> Unit {
    let kalman = name == "ProfileEstimator-kalman";
    let name = if kalman { "ProfileEstimator" } else { name };
    let mut u = Unit::load(&fmu_dir(), name).unwrap();
    if kalman {
        u.set_i64("method", 2).unwrap();
    }
    if name == "Track" {
        u.set(&[("x_1", 30.0), ("x_2", 21.74), ("F_1", 86e3), ("F_2", 90e3)])
            .unwrap();
    }
    if name == "Road" {
        u.set(&[("x_1", 10.0), ("x_2", 5.25)]).unwrap();
    }
    u.enter_init(0.0).unwrap();
    u.exit_init().unwrap();
    u
}

/// The inputs of 4096 points, computed before timing (sin and cos would
/// otherwise be a good part of what is timed).
fn table(f: fn(usize) -> [f64; 4]) -> Vec<[f64; 4]> {
    (0..4096).map(f).collect()
}

/// Times `n` communication steps of one FMU, continuing its run.
fn fmu_steps(
    u: &mut Unit,
    k: &mut usize,
    n: u64,
    inputs: &[u32],
    outputs: &[u32; 2],
    x: &[[f64; 4]],
) -> Duration {
    let start = Instant::now();
    for _ in 0..n {
        u.step(*k as f64 * DT, DT).unwrap();
        *k += 1;
        u.set_vr(inputs, &x[*k % 4096][..inputs.len()]).unwrap();
        black_box(u.get_vr(outputs).unwrap());
    }
    start.elapsed()
}

fn car_inputs(k: usize) -> [f64; 4] {
    [
        1e-3 * (0.013 * k as f64).sin(),
        5e-4 * (0.007 * k as f64).cos(),
        0.0,
        0.0,
    ]
}

fn est_inputs(k: usize) -> [f64; 4] {
    [
        0.05 * (0.011 * k as f64).sin(),
        1e-3 * (0.017 * k as f64).cos(),
        0.0,
        0.0,
    ]
}

fn track_inputs(k: usize) -> [f64; 4] {
    // Back and forth over 20-120 m so a long run stays on the rail.
    let x = 70.0 + 50.0 * (1e-4 * k as f64).sin();
    [x, x - 8.26, 86e3, 90e3]
}

fn road_inputs(k: usize) -> [f64; 4] {
    let x = 55.0 + 45.0 * (1e-4 * k as f64).sin();
    [x, x - 4.75, 0.0, 0.0]
}

fn benches(c: &mut Criterion) {
    driveby::fmu::install_logger();
    let mut g = c.benchmark_group("fmi_step");
    for (name, ins, outs, f) in [
        (
            "HalfCar",
            ["y_1", "y_2", "", ""],
            ["acc_s", "pitch_rate"],
            car_inputs as fn(usize) -> [f64; 4],
        ),
        (
            "ProfileEstimator",
            ["acc_s", "pitch_rate", "", ""],
            ["y_1", "y_2"],
            est_inputs,
        ),
        (
            "Track",
            ["x_1", "x_2", "F_1", "F_2"],
            ["w_1", "w_2"],
            track_inputs,
        ),
        ("Road", ["x_1", "x_2", "", ""], ["y_1", "y_2"], road_inputs),
        (
            "ProfileEstimator-kalman",
            ["acc_s", "pitch_rate", "", ""],
            ["y_1_smooth", "y_2_smooth"],
            est_inputs,
        ),
    ] {
        let mut u = started(name);
        let names: Vec<&str> = ins.iter().copied().filter(|s| !s.is_empty()).collect();
        let inputs: Vec<u32> = names.iter().map(|n| u.vrs([n]).unwrap()[0]).collect();
        let outputs = u.vrs(outs).unwrap();
        let (mut k, x) = (0, table(f));
        g.bench_function(name, |b| {
            b.iter_custom(|n| fmu_steps(&mut u, &mut k, n, &inputs, &outputs, &x))
        });
    }
    g.finish();

    // The core's cost for the same steps and the same outputs (the HalfCar
    // FMU also hands out its wheel forces, for coupling to a track).
    let mut g = c.benchmark_group("core_step");
    let mut car = HalfCar::new(HalfCarParams::TRACK, 0.5).unwrap();
    let loads = HalfCarParams::TRACK.static_wheel_loads(9.81);
    let mut k = 0usize;
    let (car_x, est_x, track_x, road_x) = (
        table(car_inputs),
        table(est_inputs),
        table(track_inputs),
        table(road_inputs),
    );
    g.bench_function("HalfCar", |b| {
        b.iter(|| {
            k += 1;
            let y = car_x[k % 4096];
            let s = car.step(DT, y[0], y[1]).unwrap();
            black_box((car.wheel_forces(&s, y[0], y[1], &loads), s))
        })
    });
    let mut inv = DirectInverse::new(HalfCarParams::TRACK, 0.5, 0.0, 0.0).unwrap();
    g.bench_function("ProfileEstimator", |b| {
        b.iter(|| {
            k += 1;
            let m = est_x[k % 4096];
            black_box(inv.step(DT, m[0], m[1]).unwrap())
        })
    });
    let mut kalman = KalmanEstimator::new(
        HalfCarParams::TRACK,
        0.5,
        KalmanParams::default(),
        (0.0, 0.0),
        2.0,
    )
    .unwrap();
    g.bench_function("ProfileEstimator-kalman", |b| {
        b.iter(|| {
            k += 1;
            let m = est_x[k % 4096];
            black_box(kalman.step(DT, m[0], m[1]).unwrap())
        })
    });
    let mut track = Track::new(TrackParams::default(), 0.5).unwrap();
    g.bench_function("Track", |b| {
        b.iter(|| {
            k += 1;
            let x = track_x[k % 4096];
            black_box(track.step(DT, &x[..2], &x[2..]).unwrap())
        })
    });
    let road = RoadSpec::default().generate().unwrap();
    g.bench_function("Road", |b| {
        b.iter(|| {
            k += 1;
            let x = road_x[k % 4096];
            black_box((road.elevation(x[0]).unwrap(), road.elevation(x[1]).unwrap()))
        })
    });
    g.finish();
}

criterion_group! {
    name = overhead;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(2)).warm_up_time(Duration::from_millis(500));
    targets = benches
}
criterion_main!(overhead);
