//! Core costs: the direct inverse per sample, the rigid-profile forward
//! model per step, the FE track per step and the monolithic solver per
//! step. Each benchmark runs a batch of N steps; scripts/bench.sh divides.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use driveby_core::estimate::inverse::DirectInverse;
use driveby_core::estimate::kalman::{
    smooth_profile, smooth_rigid_pass, BiasPrior, KalmanEstimator, KalmanParams, RigidFilter,
    RigidOptions, RigidPass,
};
use driveby_core::profile::road::RoadSpec;
use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::rail::{Track, TrackParams};
use driveby_core::vehicle::halfcar::{simulate_rigid, HalfCar, HalfCarParams};

const N: usize = 5000;

fn road_samples() -> (Vec<f64>, Vec<f64>) {
    let p = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().unwrap();
    let x0 = p.wheelbase() + 1.0;
    let y1 = (0..N)
        .map(|k| road.elevation(x0 + 0.02 * k as f64).unwrap())
        .collect();
    let y2 = (0..N)
        .map(|k| {
            road.elevation(x0 + 0.02 * k as f64 - p.wheelbase())
                .unwrap()
        })
        .collect();
    (y1, y2)
}

fn benches(c: &mut Criterion) {
    let p = HalfCarParams::ROAD;
    let (y1, y2) = road_samples();
    let t: Vec<f64> = (0..N).map(|k| k as f64 * 1e-3).collect();
    let states = simulate_rigid(p, 0.5, &t, &y1, &y2).unwrap();
    let acc: Vec<f64> = states.iter().map(|s| s.acc_s()).collect();
    let rate: Vec<f64> = states.iter().map(|s| s.pitch_rate()).collect();

    c.bench_function("inverse_5000_samples", |b| {
        b.iter(|| {
            let mut inv = DirectInverse::new(p, 0.5, y1[0], y2[0]).unwrap();
            for k in 1..N {
                black_box(inv.step(1e-3, acc[k], rate[k]).unwrap());
            }
        })
    });
    // The filter alone (lag 0), with the 2 s fixed lag, and the offline
    // filter + RTS smoother over the pass.
    for lag in [0.0, 2.0] {
        c.bench_function(&format!("kalman_lag_{lag}s_5000_samples"), |b| {
            b.iter(|| {
                let mut k =
                    KalmanEstimator::new(p, 0.5, KalmanParams::default(), (0.0, 0.0), lag).unwrap();
                for i in 1..N {
                    black_box(k.step(1e-3, acc[i], rate[i]).unwrap());
                }
            })
        });
    }
    c.bench_function("kalman_offline_smoother_5000_samples", |b| {
        b.iter(|| {
            black_box(
                smooth_profile(p, 0.5, KalmanParams::default(), &t, &acc, &rate, (0.0, 0.0))
                    .unwrap(),
            )
        })
    });
    // The same pass through the covariance filter, and through the
    // invariant one with `driveby estimate`'s bias prior (rank 6, not 4),
    // on the line of every sample's point (n = 257); and on the default
    // line, a point every 8 cm (the covariance filter, n = 72).
    let x: Vec<f64> = (0..N).map(|k| 0.02 * k as f64).collect();
    let pass = RigidPass {
        dt: 1e-3,
        x_front: &x,
        acc_s: &acc,
        pitch_rate: &rate,
    };
    let every_sample = RigidOptions {
        line_spacing: 0.0,
        ..RigidOptions::default()
    };
    let covariance = RigidOptions {
        covariance: true,
        ..every_sample
    };
    let with_std = RigidOptions {
        with_std: true,
        ..every_sample
    };
    let biased = KalmanParams {
        bias: BiasPrior {
            acc_std: 0.1,
            pitch_rate_std: 1e-3,
            acc_walk: 0.0,
            pitch_rate_walk: 0.0,
        },
        ..KalmanParams::default()
    };
    for (name, kalman, options, rank) in [
        (
            "kalman_rigid_road_5000_samples",
            KalmanParams::default(),
            every_sample,
            Some(4),
        ),
        (
            "kalman_rigid_road_covariance_5000_samples",
            KalmanParams::default(),
            covariance,
            None,
        ),
        (
            "kalman_rigid_road_biased_5000_samples",
            biased,
            every_sample,
            Some(6),
        ),
        (
            "kalman_rigid_road_default_line_5000_samples",
            biased,
            RigidOptions::default(),
            None,
        ),
        (
            "kalman_rigid_road_default_line_std_5000_samples",
            biased,
            RigidOptions {
                with_std: true,
                ..RigidOptions::default()
            },
            None,
        ),
        (
            "kalman_rigid_road_biased_std_5000_samples",
            biased,
            with_std,
            Some(6),
        ),
        (
            "kalman_rigid_road_covariance_std_5000_samples",
            biased,
            RigidOptions {
                covariance: true,
                ..with_std
            },
            None,
        ),
    ] {
        let run = || smooth_rigid_pass(p, 0.5, kalman, &pass, 0.0, options).unwrap();
        assert_eq!(
            run().filter,
            rank.map_or(RigidFilter::Covariance, |rank| RigidFilter::Invariant {
                rank
            })
        );
        c.bench_function(name, |b| b.iter(|| black_box(run())));
    }
    c.bench_function("forward_rigid_5000_steps", |b| {
        b.iter(|| {
            let mut car = HalfCar::new(p, 0.5).unwrap();
            for k in 1..N {
                black_box(car.step(1e-3, y1[k], y2[k]).unwrap());
            }
        })
    });
    let mut track = Track::new(TrackParams::default(), 0.5).unwrap();
    assert_eq!(track.elements(), 234);
    track.step(1e-3, &[20.0, 11.74], &[86e3, 90e3]).unwrap();
    c.bench_function("track_234_elements_1000_steps", |b| {
        b.iter_batched(
            || track.clone(),
            |mut tr| {
                for k in 1..=1000 {
                    let x = 20.0 + 0.02 * k as f64;
                    black_box(tr.step(1e-3, &[x, x - 8.26], &[86e3, 90e3]).unwrap());
                }
            },
            BatchSize::LargeInput,
        )
    });
    // Longer lines, whole and in a 30 m window (rail gamma 0.51).
    for (km, steps) in [(1.0, 100usize), (10.0, 10)] {
        let mut long = Track::new(
            TrackParams {
                length: km * 1000.0,
                ..TrackParams::default()
            },
            0.5,
        )
        .unwrap();
        // Factorise K̄ outside the timing, as after a run's first step.
        long.step(1e-3, &[500.0, 491.74], &[86e3, 90e3]).unwrap();
        c.bench_function(&format!("track_{km}km_whole_{steps}_steps"), |b| {
            b.iter_batched(
                || long.clone(),
                |mut tr| {
                    for k in 1..=steps {
                        let x = 500.0 + 0.02 * k as f64;
                        black_box(tr.step(1e-3, &[x, x - 8.26], &[86e3, 90e3]).unwrap());
                    }
                },
                BatchSize::LargeInput,
            )
        });
    }
    let windowed = Coupled::new(CoupledParams {
        track: TrackParams {
            length: 10_000.0,
            ..TrackParams::default()
        },
        window_half_length: Some(driveby_core::track::window::DEFAULT_HALF_LENGTH),
        rail_gamma: 0.51,
        ..CoupledParams::default()
    })
    .unwrap();
    c.bench_function("monolithic_10km_window_1000_steps", |b| {
        b.iter_batched(
            || windowed.clone(),
            |mut sim| {
                for _ in 0..1000 {
                    black_box(sim.step(1e-3).unwrap());
                }
            },
            BatchSize::LargeInput,
        )
    });
    let coupled = Coupled::new(CoupledParams::default()).unwrap();
    c.bench_function("monolithic_1000_steps", |b| {
        b.iter_batched(
            || coupled.clone(),
            |mut sim| {
                for _ in 0..1000 {
                    black_box(sim.step(1e-3).unwrap());
                }
            },
            BatchSize::LargeInput,
        )
    });
}

criterion_group! {
    name = core;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3));
    targets = benches
}
criterion_main!(core);
