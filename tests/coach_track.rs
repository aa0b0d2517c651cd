//! The coach on the FE rail ([`DescribedTrack`]): the half-car through it
//! is the half-car's own monolithic solver ([`Coupled`]) to round-off, and
//! the coach's loaded profiles, estimated from its noisy sensors, find a
//! soft zone of the support as the paper's half-car's do
//! (`tests/stiffness.rs`): a tare and a loaded coach over the same FRA
//! class 6 line, their lines separated into geometry and compliance.

use driveby_core::assess::damage::changed_zone;
use driveby_core::assess::stiffness::{ComplianceCurve, LoadedProfile};
use driveby_core::estimate::kalman::described::{smooth_described_pass, DescribedPass};
use driveby_core::estimate::kalman::{KalmanParams, Start};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::{fra_random_walk_gd, GeometrySpec};
use driveby_core::profile::road::Profile;
use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::described::{static_wheel_loads, DescribedTrack};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::description::Description;
use measured::record;

const DT: f64 = 1e-3;
const G: f64 = 9.81;

fn geometry() -> Profile {
    GeometrySpec {
        class: 6,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap()
}

fn track(loss: f64) -> TrackParams {
    TrackParams {
        damage_start: 60.0,
        damage_end: 65.0,
        damage_loss: loss,
        ..TrackParams::default()
    }
}

#[test]
fn the_half_car_on_the_rail_is_the_half_cars_own_monolithic_solver() {
    let params = CoupledParams {
        track: track(0.5),
        ..CoupledParams::default()
    };
    let mut own = Coupled::with_geometry(params, Some(geometry())).unwrap();
    let d = Description::half_car(&params.vehicle);
    let w = static_wheel_loads(&d, G).unwrap();
    let expected = params.vehicle.static_wheel_loads(G);
    for j in 0..2 {
        assert!(
            (w[j] / expected[j] - 1.0).abs() < 1e-12,
            "{w:?} {expected:?}"
        );
    }
    let mut described = DescribedTrack::new(
        d,
        params.track,
        Some(geometry()),
        params.x_start,
        G,
        1.0,
        0.5,
        None,
    )
    .unwrap();
    let (mut profile, mut acc, mut rate) = (0.0f64, 0.0f64, 0.0f64);
    let (mut profile_scale, mut acc_scale) = (0.0f64, 0.0f64);
    let steps = 4000;
    for _ in 0..steps {
        let a = own.step(DT).unwrap();
        let b = described.step(DT, a.x[0]).unwrap();
        for j in 0..2 {
            profile = profile.max((a.profile()[j] - b.profile()[j]).abs());
            profile_scale = profile_scale.max(a.profile()[j].abs());
        }
        acc = acc.max((a.vehicle.acc_s() - b.readings[0]).abs());
        rate = rate.max((a.vehicle.pitch_rate() - b.readings[1]).abs());
        acc_scale = acc_scale.max(a.vehicle.acc_s().abs());
    }
    eprintln!(
        "half-car, described vs its own solver over {steps} steps: profile {profile:.2e} m (of {profile_scale:.2e}), acc_s {acc:.2e} m/s² (of {acc_scale:.2e}), pitch rate {rate:.2e} rad/s"
    );
    // Round-off: the two assemble and solve in other orders (the contact's
    // 1e6-1e9 N/m against millimetres), carried by the undamped rail.
    let bound = |scale: f64| 1e4 * f64::EPSILON * scale * (steps as f64).sqrt();
    assert!(profile < bound(profile_scale), "{profile:e}");
    assert!(acc < bound(acc_scale), "{acc:e}");
    assert!(rate < bound(acc_scale), "{rate:e}");
}

/// The coach with its car body's mass (and pitch inertia with it) at
/// `body_mass` kg: tare 32 t, loaded more.
fn coach(body_mass: f64) -> Description {
    let mut d = Description::coach();
    let body = &mut d.bodies[0];
    body.pitch_inertia *= body_mass / body.mass;
    body.mass = body_mass;
    d
}

/// The bogie coach's set: the car body's and the bogie frames' sensors.
fn with_bogie_sensors(mut d: Description) -> Description {
    d.sensors.retain(|s| !s.name().starts_with("acc_axle"));
    d
}

/// One pass of `description` over the line with `loss` at 20 m/s, the
/// leading wheel from 30 m for 4 s: each wheel's true loaded profile, and
/// the sensors' readings with field noise (`seed`).
struct CoachPass {
    x_lead: Vec<f64>,
    /// [wheel][sample].
    profiles: Vec<Vec<f64>>,
    readings: Vec<Vec<f64>>,
}

fn coach_pass(description: &Description, loss: f64, seed: u64) -> CoachPass {
    let mut sim = DescribedTrack::new(
        description.clone(),
        track(loss),
        Some(geometry()),
        30.0,
        G,
        2.0,
        0.5,
        None,
    )
    .unwrap();
    let wheels = description.wheels.len();
    let mut p = CoachPass {
        x_lead: Vec::new(),
        profiles: vec![Vec::new(); wheels],
        readings: vec![Vec::new(); description.sensors.len()],
    };
    let mut push = |s: &driveby_core::track::described::DescribedTrackSample| {
        p.x_lead.push(s.x[0]);
        for (j, y) in s.profile().into_iter().enumerate() {
            p.profiles[j].push(y);
        }
        for (i, r) in s.readings.iter().enumerate() {
            p.readings[i].push(*r);
        }
    };
    push(sim.sample());
    for k in 1..=4000 {
        push(sim.step(DT, 30.0 + 20.0 * k as f64 * DT).unwrap());
    }
    for (i, sensor) in description.sensors.iter().enumerate() {
        let std = if sensor.name().starts_with("pitch_rate") {
            1e-4
        } else {
            0.01
        };
        let n = white_noise(seed + 17 * i as u64, std, p.readings[i].len());
        for (r, e) in p.readings[i].iter_mut().zip(n) {
            *r += e;
        }
    }
    p
}

/// The rail's share of the wheels' mean static load, N.
fn rail_load(description: &Description) -> f64 {
    let w = static_wheel_loads(description, G).unwrap();
    0.5 * w.iter().sum::<f64>() / w.len() as f64
}

/// The line a pass's sensors give (the described smoother, from rest).
fn estimated_line(description: &Description, p: &CoachPass) -> (LoadedProfile, (f64, f64)) {
    let series: Vec<&[f64]> = p.readings.iter().map(|r| r.as_slice()).collect();
    let pass = DescribedPass {
        dt: DT,
        x_lead: &p.x_lead,
        readings: &series,
        noise: None,
        missing: None,
    };
    let kalman = KalmanParams {
        prior_gd_n0: fra_random_walk_gd(6, 0.1),
        start: Start::Rest,
        ..KalmanParams::default()
    };
    let found = smooth_described_pass(description, 0.5, kalman, &pass, 0.0).unwrap();
    let line = LoadedProfile {
        x: found.x,
        y: found.y,
        load: rail_load(description),
    };
    (line, found.every_wheel)
}

/// Each wheel's true loaded profile, at its own positions.
fn true_lines(description: &Description, p: &CoachPass) -> Vec<LoadedProfile> {
    let lead = description.wheels[0].x;
    let w = static_wheel_loads(description, G).unwrap();
    description
        .wheels
        .iter()
        .enumerate()
        .map(|(j, wheel)| LoadedProfile {
            x: p.x_lead.iter().map(|x| x - (lead - wheel.x)).collect(),
            y: p.profiles[j].clone(),
            load: 0.5 * w[j],
        })
        .collect()
}

/// The line of the wheels' true loaded profiles (their mean where they
/// ran) on the grid of `like`.
fn true_line(description: &Description, p: &CoachPass, like: &LoadedProfile) -> Vec<f64> {
    let lines = true_lines(description, p);
    like.x
        .iter()
        .map(|&x| {
            let v: Vec<f64> = lines
                .iter()
                .filter_map(|l| {
                    let i = l.x.partition_point(|v| *v < x);
                    (i > 0 && i < l.x.len()).then(|| {
                        let t = (x - l.x[i - 1]) / (l.x[i] - l.x[i - 1]);
                        l.y[i - 1] + t * (l.y[i] - l.y[i - 1])
                    })
                })
                .collect();
            v.iter().sum::<f64>() / v.len().max(1) as f64
        })
        .collect()
}

/// The soft zone in the change from the healthy to the damaged pass,
/// searched where every wheel ran (the line's ends are fewer wheels'
/// looks, each from one side).
fn zone_of(
    x: &[f64],
    healthy: &[f64],
    damaged: &[f64],
    load: f64,
    (from, to): (f64, f64),
) -> Option<(f64, f64, f64)> {
    let (a, b) = (
        x.partition_point(|v| *v < from),
        x.partition_point(|v| *v <= to),
    );
    let curve = ComplianceCurve::for_track(&track(0.0)).unwrap();
    changed_zone(&x[a..b], &healthy[a..b], &damaged[a..b], load, &curve)
        .map(|z| (z.start, z.end, z.loss))
}

#[test]
fn the_soft_zone_from_a_healthy_and_a_damaged_pass_of_the_coach() {
    let tare = coach(32_000.0);
    let load = rail_load(&tare);
    let sets: [(&str, Description); 3] = [
        ("body", {
            let mut d = tare.clone();
            d.sensors
                .retain(|s| s.name() == "acc_s" || s.name() == "pitch_rate");
            d
        }),
        ("bogies", with_bogie_sensors(tare.clone())),
        ("axle_boxes", tare.clone()),
    ];
    for loss in [0.3, 0.5] {
        let healthy = coach_pass(&tare, 0.0, 1);
        let damaged = coach_pass(&tare, loss, 2);
        let mut found = Vec::new();
        for (name, d) in &sets {
            // The passes' readings of this set's sensors.
            let pick = |p: &CoachPass| CoachPass {
                x_lead: p.x_lead.clone(),
                profiles: p.profiles.clone(),
                readings: tare
                    .sensors
                    .iter()
                    .zip(&p.readings)
                    .filter(|(s, _)| d.sensors.contains(s))
                    .map(|(_, r)| r.clone())
                    .collect(),
            };
            let (h, every) = estimated_line(d, &pick(&healthy));
            let (g, _) = estimated_line(d, &pick(&damaged));
            let z = zone_of(&h.x, &h.y, &g.y, load, every);
            if found.is_empty() {
                let th = true_line(&tare, &healthy, &h);
                let tg = true_line(&tare, &damaged, &h);
                found.push(("true", zone_of(&h.x, &th, &tg, load, every)));
            }
            found.push((name, z));
        }
        for (name, z) in &found {
            eprintln!(
                "coach, {:.0} % loss over 60-65 m, {name}: zone {z:.3?} (start, end, loss)",
                100.0 * loss
            );
            if let Some((start, end, l)) = z {
                let ends = (start - 60.0).abs().max((end - 65.0).abs());
                record(
                    &format!("coach_zone_{name}_{:.0}_ends", 100.0 * loss),
                    format!("{ends:.2} m"),
                );
                record(
                    &format!("coach_zone_{name}_{:.0}_loss", 100.0 * loss),
                    format!("{:.0} %", 100.0 * l),
                );
            }
        }
        // The body's sensors alone are reported, not held to the bounds
        // (each wheel is not observable from them).
        for (name, z) in found.iter().filter(|(name, _)| *name != "body") {
            let (start, end, l) = z.unwrap_or_else(|| panic!("{name}: no zone"));
            let ends = (start - 60.0).abs().max((end - 65.0).abs());
            // Measured: the ends within 0.25 m (30 %) and 0.21 m (50 %), the
            // loss 0.266 and 0.457 from the bogies' sensors (0.267, 0.457
            // with the axle boxes'); from the true profiles 0.267 and 0.458:
            // the compliance curve is a long zone's, and a 5 m zone's
            // middle deflects less.
            assert!(ends < 0.5, "{name}: {z:?}");
            assert!((l - loss).abs() < 0.09, "{name}: {z:?}");
        }
    }
}
