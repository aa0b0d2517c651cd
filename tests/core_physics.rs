//! The physics bars of the core, each asserting numbers.

use driveby_core::estimate::inverse::{estimate_profile, DirectInverse};
use driveby_core::profile::road::RoadSpec;
use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::rail::{Track, TrackParams};
use driveby_core::track::window::DEFAULT_HALF_LENGTH;
use driveby_core::vehicle::halfcar::{simulate_rigid, HalfCar, HalfCarParams, VehicleState};
use measured::{record, sci};
use nalgebra::Vector4;

/// Asserts `actual` within `rel` of `expected`; returns the relative error.
fn assert_rel(actual: f64, expected: f64, rel: f64, what: &str) -> f64 {
    let e = (actual - expected).abs() / expected.abs();
    assert!(
        e <= rel,
        "{what}: {actual} vs {expected} (rel {e:.2e} > {rel:.0e})"
    );
    e
}

fn listed(xs: &[f64], decimals: usize) -> String {
    let cells: Vec<String> = xs.iter().map(|x| format!("{x:.decimals$}")).collect();
    cells.join(", ")
}

#[test]
fn natural_frequencies_match_table_1_models() {
    // The paper's frequencies are given to 4 digits: the bar is their rounding.
    let mut worst: f64 = 0.0;
    let road = HalfCarParams::ROAD.natural_frequencies();
    for (f, e) in road.iter().zip([1.002, 1.546, 8.834, 10.214]) {
        worst = worst.max(assert_rel(*f, e, 1e-3, "road preset frequency"));
    }
    let track = HalfCarParams::TRACK.natural_frequencies();
    for (f, e) in track.iter().zip([1.142, 2.154, 8.844, 10.242]) {
        worst = worst.max(assert_rel(*f, e, 1e-3, "track preset frequency"));
    }
    record("freq_road", listed(road.as_slice(), 3));
    record("freq_track", listed(track.as_slice(), 3));
    record("freq_worst", format!("{:.2} %", worst * 100.0));
}

#[test]
fn static_wheel_loads_and_track_deflection_match_winkler() {
    let w = HalfCarParams::TRACK.static_wheel_loads(9.81);
    assert_rel(w[0], 9.81 * (16_200.0 * 0.5 + 700.0), 1e-14, "W_1");
    assert_rel(w[1], 9.81 * (16_200.0 * 0.5 + 1_100.0), 1e-14, "W_2");

    let p = TrackParams::default();
    let mut track = Track::new(p, 0.5).unwrap();
    assert_eq!(track.elements(), 234);
    let load = 86.3e3;
    let kf = p.k_support / p.sleeper_spacing;
    let beta = (kf / (4.0 * p.ei)).powf(0.25);
    let winkler = load * beta / (2.0 * kf);
    // Under a sleeper and midway between two: the discrete supports differ
    // from Winkler's continuous bed by a few per cent.
    let mut worst: f64 = 0.0;
    let mut ws = vec![];
    for x in [70.2, 70.5] {
        track.rest_under(&[x], &[load]).unwrap();
        let w = -track.displacement_at(x).unwrap();
        worst = worst.max(assert_rel(w, winkler, 0.03, "static deflection"));
        assert!((w - 0.54e-3).abs() < 0.02e-3, "about 0.54 mm, got {w}");
        ws.push(w * 1e3);
    }
    record("winkler_worst", format!("{:.1} %", worst * 100.0));
    record("winkler_w", listed(&ws, 3));
}

#[test]
fn undamped_half_car_conserves_energy() {
    let p = HalfCarParams {
        c_s1: 0.0,
        c_s2: 0.0,
        ..HalfCarParams::ROAD
    };
    // Released from rest at a displaced shape, with the acceleration the
    // equation of motion gives there (M ü = −K u).
    let u = Vector4::new(0.01, 0.002, -0.003, 0.004);
    let released = VehicleState {
        u,
        v: Vector4::zeros(),
        a: -(p.mass_matrix().try_inverse().unwrap() * p.stiffness_matrix() * u),
    };
    let mut car = HalfCar::new(p, 0.5).unwrap();
    car.set_state(released);
    let e0 = car.energy(car.state());
    let mut worst: f64 = 0.0;
    for _ in 0..10_000 {
        let s = car.step(1e-3, 0.0, 0.0).unwrap();
        worst = worst.max((car.energy(&s) - e0).abs() / e0);
    }
    record("energy_halfcar", sci(worst, 1));
    assert!(worst < 5e-12, "energy drift {worst:e}");
    // Numerical damping (gamma > 0.5) must lose energy: the check can fail.
    let mut damped = HalfCar::new(p, 0.6).unwrap();
    damped.set_state(released);
    for _ in 0..10_000 {
        damped.step(1e-3, 0.0, 0.0).unwrap();
    }
    assert!(damped.energy(damped.state()) < 0.99 * e0);
}

#[test]
fn undamped_rail_conserves_energy() {
    let p = TrackParams {
        length: 30.0,
        ..TrackParams::default()
    };
    let mut track = Track::new(p, 0.5).unwrap();
    // Released from the static shape under a load that is then removed.
    // The first step removes the load; from then on nothing does work.
    track.rest_under(&[15.0], &[1e5]).unwrap();
    track.step(1e-4, &[15.0], &[0.0]).unwrap();
    let e0 = track.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..10_000 {
        track.step(1e-4, &[15.0], &[0.0]).unwrap();
        worst = worst.max((track.energy() - e0).abs() / e0);
    }
    record("energy_rail", sci(worst, 1));
    assert!(worst < 5e-12, "energy drift {worst:e}");
}

/// The paper's road case: class A, 20 m/s, front axle over 100 m.
fn road_case(times: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let params = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().unwrap();
    let x0 = params.wheelbase() + 1.0;
    let y1: Vec<f64> = times
        .iter()
        .map(|t| road.elevation(x0 + 20.0 * t).unwrap())
        .collect();
    let y2: Vec<f64> = times
        .iter()
        .map(|t| road.elevation(x0 + 20.0 * t - params.wheelbase()).unwrap())
        .collect();
    (times.to_vec(), y1, y2)
}

fn round_trip_error(t: &[f64], y1: &[f64], y2: &[f64]) -> f64 {
    let params = HalfCarParams::ROAD;
    let states = simulate_rigid(params, 0.5, t, y1, y2).unwrap();
    let acc: Vec<f64> = states.iter().map(|s| s.acc_s()).collect();
    let rate: Vec<f64> = states.iter().map(|s| s.pitch_rate()).collect();
    let est = estimate_profile(params, 0.5, t, &acc, &rate, (y1[0], y2[0])).unwrap();
    est.iter()
        .zip(y1.iter().zip(y2))
        .map(|((e1, e2), (a, b))| (e1 - a).abs().max((e2 - b).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn road_round_trip_recovers_the_profile() {
    let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
    let (t, y1, y2) = road_case(&t);
    let rms = (y1.iter().map(|y| y * y).sum::<f64>() / y1.len() as f64).sqrt();
    assert!(rms > 1e-3 && rms < 1e-2, "class A profile RMS {rms}");
    let err = round_trip_error(&t, &y1, &y2);
    eprintln!("road round trip: max error {err:.3e} m, profile RMS {rms:.3e} m");
    record("roundtrip_core", sci(err, 2));
    assert!(err <= 1e-8, "max error {err:e}");
}

#[test]
fn road_round_trip_with_variable_steps() {
    // Steps cycling through 0.5, 1.3, 0.9, 2 ms over the same 5 s.
    let mut t: Vec<f64> = vec![0.0];
    let steps: [f64; 4] = [0.5e-3, 1.3e-3, 0.9e-3, 2.0e-3];
    while *t.last().unwrap() < 5.0 {
        let dt: f64 = steps[t.len() % 4];
        let next: f64 = t[t.len() - 1] + dt;
        t.push(next.min(5.0));
    }
    let (t, y1, y2) = road_case(&t);
    let err = round_trip_error(&t, &y1, &y2);
    eprintln!("road round trip, variable steps: max error {err:.3e} m");
    record("roundtrip_core_steps", sci(err, 2));
    assert!(err <= 1e-8, "max error {err:e}");
}

/// Monolithic run, front axle from 20 m to 110 m at 20 m/s, 1 ms steps.
fn track_run(track: TrackParams) -> Vec<driveby_core::track::coupled::CoupledSample> {
    let mut sim = Coupled::new(CoupledParams {
        track,
        ..CoupledParams::default()
    })
    .unwrap();
    let mut out = vec![*sim.sample()];
    for _ in 0..4500 {
        out.push(sim.step(1e-3).unwrap());
    }
    out
}

fn estimate(samples: &[driveby_core::track::coupled::CoupledSample]) -> Vec<(f64, f64)> {
    let s0 = &samples[0];
    let mut inv = DirectInverse::new(HalfCarParams::TRACK, 0.5, s0.w[0], s0.w[1]).unwrap();
    let mut out = vec![(s0.w[0], s0.w[1])];
    for k in 1..samples.len() {
        let dt = samples[k].t - samples[k - 1].t;
        let e = inv
            .step(
                dt,
                samples[k].vehicle.acc_s(),
                samples[k].vehicle.pitch_rate(),
            )
            .unwrap();
        out.push((e.y_1, e.y_2));
    }
    out
}

#[test]
fn track_round_trip_recovers_the_loaded_profile() {
    let run = track_run(TrackParams::default());
    let w0 = run[0].w[0];
    assert!((w0 + 0.54e-3).abs() < 0.02e-3, "static deflection {w0}");
    let est = estimate(&run);
    let err = run
        .iter()
        .zip(&est)
        .map(|(s, e)| (s.w[0] - e.0).abs().max((s.w[1] - e.1).abs()))
        .fold(0.0, f64::max);
    eprintln!("track round trip: max error {err:.3e} m");
    record("roundtrip_track_core", sci(err, 2));
    assert!(err <= 3e-13, "max error {err:e}");
}

#[test]
fn damage_zone_shows_in_the_profile_difference() {
    let healthy = estimate(&track_run(TrackParams::default()));
    let damaged_run = track_run(TrackParams::paper_damaged());
    let damaged = estimate(&damaged_run);
    for axle in 0..2 {
        let diff: Vec<(f64, f64)> = damaged_run
            .iter()
            .zip(healthy.iter().zip(&damaged))
            .map(|(s, (h, d))| {
                let pick = |p: &(f64, f64)| if axle == 0 { p.0 } else { p.1 };
                (s.x[axle], pick(d) - pick(h))
            })
            .collect();
        let peak = diff.iter().map(|d| d.1).fold(0.0, f64::min);
        eprintln!("damage, axle {}: peak {:.4} mm", axle + 1, peak * 1e3);
        assert!(
            (-0.45e-3..=-0.3e-3).contains(&peak),
            "axle {} peak {peak}",
            axle + 1
        );
        for (x, d) in &diff {
            if *d < 0.5 * peak {
                assert!((59.4..=65.6).contains(x), "axle {} at {x}: {d}", axle + 1);
            }
        }
        // The zone is found at both ends, not just somewhere inside.
        let inside: Vec<f64> = diff
            .iter()
            .filter(|d| d.1 < 0.5 * peak)
            .map(|d| d.0)
            .collect();
        assert!(inside[0] < 60.6 && *inside.last().unwrap() > 64.4);
    }
}

fn periodogram(y: &[f64], dx: f64, k: usize) -> f64 {
    let n = y.len();
    let (mut re, mut im) = (0.0, 0.0);
    for (j, yj) in y.iter().enumerate() {
        let a = -2.0 * std::f64::consts::PI * (k * j) as f64 / n as f64;
        re += yj * a.cos();
        im += yj * a.sin();
    }
    // One-sided PSD estimate, m³.
    2.0 * (re * re + im * im) * dx * dx / (n as f64 * dx)
}

#[test]
fn iso_8608_periodogram_follows_the_psd() {
    // Each component has the amplitude sqrt(2 G_d(n_k) Δn) at a frequency
    // that is periodic on the profile, so the periodogram of one period
    // equals G_d(n_k) in every bin, for every seed: exact to round-off.
    let base = RoadSpec {
        length: 100.0,
        ..RoadSpec::default()
    };
    let mut worst = 0.0f64;
    for seed in 0..5 {
        let spec = RoadSpec { seed, ..base };
        let p = spec.generate_raw().unwrap();
        let y = &p.ys()[..p.ys().len() - 1]; // one period: [0, length)
        for k in 1..=1000 {
            let n = k as f64 / 100.0;
            let ratio = periodogram(y, spec.dx, k) / base.psd(n);
            worst = worst.max((ratio - 1.0).abs());
        }
    }
    eprintln!("ISO 8608 periodogram: worst |ratio - 1| {worst:.1e} over 5 seeds, 0.01-10 /m");
    record("iso8608_periodogram", sci(worst, 2));
    // Measured 4.8e-11 (the smallest bins hold ~1e-9 of the largest's power).
    assert!(worst <= 1.2e-10, "{worst:e}");
    let a = base.generate().unwrap();
    assert_eq!(a, base.generate().unwrap());
    assert_ne!(a, RoadSpec { seed: 2, ..base }.generate().unwrap());
}

fn windowed_run(
    track: TrackParams,
    half: Option<f64>,
) -> Vec<driveby_core::track::coupled::CoupledSample> {
    windowed_run_for(track, half, 4500)
}

/// The rail with γ = 0.51 (a moving window needs γ > 0.5), the car with 0.5.
fn windowed_run_for(
    track: TrackParams,
    half: Option<f64>,
    steps: usize,
) -> Vec<driveby_core::track::coupled::CoupledSample> {
    let mut sim = Coupled::new(CoupledParams {
        track,
        window_half_length: half,
        rail_gamma: 0.51,
        ..CoupledParams::default()
    })
    .unwrap();
    let mut out = vec![*sim.sample()];
    for _ in 0..steps {
        out.push(sim.step(1e-3).unwrap());
    }
    out
}

#[test]
fn a_window_following_the_vehicle_matches_the_whole_line() {
    let damped = TrackParams {
        c_support: 2e4,
        ..TrackParams::default()
    };
    let max_diff = |a: &[driveby_core::track::coupled::CoupledSample],
                    b: &[driveby_core::track::coupled::CoupledSample]| {
        a.iter()
            .zip(b)
            .map(|(a, b)| (a.w[0] - b.w[0]).abs().max((a.w[1] - b.w[1]).abs()))
            .fold(0.0, f64::max)
    };
    // With support damping, what leaves the wheels dies out before either
    // boundary: the 30 m window is the whole line to round-off.
    for track in [
        damped,
        TrackParams {
            damage_loss: 0.5,
            ..damped
        },
    ] {
        let d = max_diff(
            &windowed_run(track, None),
            &windowed_run(track, Some(DEFAULT_HALF_LENGTH)),
        );
        eprintln!(
            "window 30 m vs whole line, c_support 2e4 (loss {}): {d:.3e} m",
            track.damage_loss
        );
        record(
            &format!("window_damped_loss{}", track.damage_loss),
            sci(d, 2),
        );
        assert!(d <= 6e-14, "{d:e}");
    }
    // Undamped (the default), the rail rings above its cut-off frequency and
    // the ringing depends on where the rail ends, for the whole line too.
    let d = max_diff(
        &windowed_run(TrackParams::default(), None),
        &windowed_run(TrackParams::default(), Some(DEFAULT_HALF_LENGTH)),
    );
    eprintln!("window 30 m vs whole line, undamped: {d:.3e} m");
    record("window_undamped", sci(d, 2));
    assert!(d <= 3e-8, "{d:e}");
    // Over a 1 km line the windowed run stays bounded: the loaded profile
    // keeps within its sleeper ripple of the static 0.54 mm.
    let long = TrackParams {
        length: 1000.0,
        ..TrackParams::default()
    };
    let run = windowed_run_for(long, Some(DEFAULT_HALF_LENGTH), 45_000);
    let dev = run
        .iter()
        .map(|s| (s.w[0] + 0.535e-3).abs())
        .fold(0.0, f64::max);
    eprintln!("window 30 m over 900 m of a 1 km line: max |w_1 + 0.535 mm| = {dev:.3e} m");
    assert!(dev < 2e-5, "{dev:e}");
    // With gamma = 0.5 for the rail the window is refused (it would grow).
    assert!(Coupled::new(CoupledParams {
        track: long,
        window_half_length: Some(40.0),
        ..CoupledParams::default()
    })
    .is_err());
    // A window too short to hold the static response is visibly wrong.
    let d = max_diff(
        &windowed_run(damped, None),
        &windowed_run(damped, Some(0.6)),
    );
    assert!(d > 1e-6, "{d:e}");
}
