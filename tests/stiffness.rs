//! Stiffness separated from geometry on passes the estimator never saw the
//! inside of: the monolithic vehicle–track solver rides an FRA geometry
//! over a soft zone, noisy sensors record it, a Kalman smoother estimates
//! each pass (each wheel's own loaded profile, or one under both axles),
//! and `stiffness::separate` splits the loaded profiles of a light and a
//! heavy wagon into geometry and support stiffness.

use driveby_core::assess::condition::D1;
use driveby_core::assess::stiffness::{
    separate, ComplianceCurve, LoadedProfile, SeparateOptions, SoftZone, StiffnessMap,
};
use driveby_core::estimate::kalman::{
    smooth_profile_pass, smooth_rigid_pass, BiasPrior, KalmanParams, RigidFilter, RigidOptions,
    RigidPass,
};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::Profile;
use driveby_core::signal::band::{band_pass, rms};
use driveby_core::track::coupled::{Coupled, CoupledParams, CoupledSample};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::halfcar::HalfCarParams;
use measured::record;

const DT: f64 = 1e-3;
const STEPS: usize = 4500;
const G: f64 = 9.81;

/// The paper's track vehicle with its body mass set for a mean axle load
/// of `load` N (its inertia scaled alike): an empty or a loaded wagon.
fn wagon(load: f64) -> HalfCarParams {
    let base = HalfCarParams::TRACK;
    let m_s = 2.0 * (load / G - 0.5 * (base.m_u1 + base.m_u2));
    HalfCarParams {
        m_s,
        i_s: base.i_s * m_s / base.m_s,
        ..base
    }
}

fn track(loss: f64) -> TrackParams {
    TrackParams {
        damage_start: 60.0,
        damage_end: 65.0,
        damage_loss: loss,
        ..TrackParams::default()
    }
}

/// How a pass's loaded profiles are estimated.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Estimator {
    /// Each wheel's own (the per-axle smoother): two profiles, each at its
    /// wheel's static load.
    PerWheel,
    /// One under both axles (the joint smoother, the track's default in
    /// `estimate`), at their mean load.
    Joint,
}

impl Estimator {
    /// Each as `driveby estimate --vehicle track` runs it (sensors 0.01
    /// m/s² and 1e-4 rad/s, a start at rest): one profile under both axles
    /// with the CLI's defaults (its track prior, 3e-7 m³, and sensor-bias
    /// states of 0.1 m/s² and 1e-3 rad/s); each wheel's own as
    /// `--per-wheel` with no bias states (its prior, 8e-6 m³). The old
    /// flat-rail prior, 3e-8 m³, also located 8/8 with one profile but
    /// could not follow class-6 geometry with each wheel's own (0/8
    /// found); 8e-6 with one profile gave 6/8 and two false zones.
    fn kalman(self) -> KalmanParams {
        match self {
            Estimator::Joint => KalmanParams {
                prior_gd_n0: 3e-7,
                bias: BiasPrior {
                    acc_std: 0.1,
                    pitch_rate_std: 1e-3,
                    acc_walk: 0.0,
                    pitch_rate_walk: 0.0,
                },
                ..KalmanParams::default()
            },
            Estimator::PerWheel => KalmanParams::default(),
        }
    }
}

/// The monolithic solver's run of one wagon over the geometry.
fn ride(vehicle: HalfCarParams, geometry: &Profile, loss: f64) -> Vec<CoupledSample> {
    let params = CoupledParams {
        vehicle,
        track: track(loss),
        ..CoupledParams::default()
    };
    let mut sim = Coupled::with_geometry(params, Some(geometry.clone())).unwrap();
    let mut run = vec![*sim.sample()];
    for _ in 0..STEPS {
        run.push(sim.step(DT).unwrap());
    }
    run
}

/// One pass of the wagon: its estimated loaded profiles, each with its
/// static load; sensors 0.01 m/s² and 1e-4 rad/s. With `seed` None the
/// two wheels' true loaded profiles, not estimated.
fn pass(
    vehicle: HalfCarParams,
    geometry: &Profile,
    loss: f64,
    seed: Option<u64>,
    estimator: Estimator,
) -> Vec<LoadedProfile> {
    let run = ride(vehicle, geometry, loss);
    let kalman = estimator.kalman();
    let n = run.len();
    let Some(seed) = seed else {
        let w = vehicle.static_wheel_loads(G);
        return [0, 1]
            .map(|i| LoadedProfile {
                x: run.iter().map(|s| s.x[i]).collect(),
                y: run.iter().map(|s| s.profile()[i]).collect(),
                load: w[i],
            })
            .into();
    };
    let na = white_noise(seed, kalman.noise_acc, n);
    let np = white_noise(seed + 1000, kalman.noise_pitch_rate, n);
    let t: Vec<f64> = run.iter().map(|s| s.t).collect();
    let x1: Vec<f64> = run.iter().map(|s| s.x[0]).collect();
    let acc: Vec<f64> = run
        .iter()
        .zip(&na)
        .map(|(s, e)| s.vehicle.acc_s() + e)
        .collect();
    let rate: Vec<f64> = run
        .iter()
        .zip(&np)
        .map(|(s, e)| s.vehicle.pitch_rate() + e)
        .collect();
    let w = vehicle.static_wheel_loads(G);
    if estimator == Estimator::Joint {
        let pass = RigidPass {
            dt: DT,
            x_front: &x1,
            acc_s: &acc,
            pitch_rate: &rate,
        };
        let p =
            smooth_rigid_pass(vehicle, 0.5, kalman, &pass, 0.0, RigidOptions::default()).unwrap();
        // The default line, a point every 8 cm: the covariance filter.
        assert_eq!(p.filter, RigidFilter::Covariance);
        // From the front axle's start, as `estimate` writes it: the points
        // under the car at the start only the rear axle has seen.
        let k0 = p.x.partition_point(|x| *x < x1[0]);
        return vec![LoadedProfile {
            x: p.x[k0..].to_vec(),
            y: p.y[k0..].to_vec(),
            load: 0.5 * (w[0] + w[1]),
        }];
    }
    // The level of the line is unknown to a field pass: start from 0.
    let est = smooth_profile_pass(
        vehicle,
        0.5,
        kalman,
        &t,
        &x1,
        &acc,
        &rate,
        (0.0, 0.0),
        false,
    )
    .unwrap();
    let axle = |i: usize| LoadedProfile {
        x: run.iter().map(|s| s.x[i]).collect(),
        y: est
            .iter()
            .map(|e| if i == 0 { e.smoothed.0 } else { e.smoothed.1 })
            .collect(),
        load: w[i],
    };
    vec![axle(0), axle(1)]
}

struct Outcome {
    map: StiffnessMap,
    /// D1 error of the recovered geometry over the true D1 RMS.
    geometry_d1: f64,
    /// The same with the light pass's loaded profile taken as geometry.
    naive_d1: f64,
}

/// `per_load` passes of each wagon, 60 and 120 kN, over the geometry of
/// `class` (each its own noise, seeds from `seed`; None: the true profiles).
fn run_passes(
    class: u8,
    loss: f64,
    seed: Option<u64>,
    per_load: u64,
    estimator: Estimator,
) -> Outcome {
    let geometry = GeometrySpec {
        class,
        ..GeometrySpec::default()
    }
    .generate()
    .unwrap();
    let mut profiles: Vec<LoadedProfile> = Vec::new();
    for k in 0..per_load {
        // Pass k of a draw takes seeds no other draw's pass takes.
        let s = seed.map(|s| 2 * s + 11 + 1000 * k);
        profiles.extend(pass(wagon(60e3), &geometry, loss, s, estimator));
        profiles.extend(pass(
            wagon(120e3),
            &geometry,
            loss,
            s.map(|s| s + 1),
            estimator,
        ));
    }
    let naive = profiles[0].clone();
    let curve = ComplianceCurve::for_track(&track(0.0)).unwrap();
    let map = separate(&profiles, &curve, &SeparateOptions::default()).unwrap();
    let dx = map.x[1] - map.x[0];
    let truth: Vec<f64> = map
        .x
        .iter()
        .map(|&x| geometry.elevation(x).unwrap())
        .collect();
    let d1 = |y: &[f64]| band_pass(y, dx, D1.0, D1.1).unwrap();
    let true_d1 = d1(&truth);
    let err = |y: &[f64]| {
        let e: Vec<f64> = d1(y).iter().zip(&true_d1).map(|(a, b)| a - b).collect();
        rms(&e) / rms(&true_d1)
    };
    let naive_y = {
        let mut i = 0;
        map.x
            .iter()
            .map(|&x| {
                while naive.x[i + 1] < x {
                    i += 1;
                }
                let t = (x - naive.x[i]) / (naive.x[i + 1] - naive.x[i]);
                naive.y[i] + t * (naive.y[i + 1] - naive.y[i])
            })
            .collect::<Vec<_>>()
    };
    Outcome {
        geometry_d1: err(&map.geometry),
        naive_d1: err(&naive_y),
        map,
    }
}

fn describe(class: u8, o: &Outcome) {
    eprintln!(
        "class {class}: geometry D1 error {:.2} % (loaded profile as geometry: {:.2} %); scatter {:.2e} m/N ({:.1} % of nominal {:.3e}); zones {:?}",
        100.0 * o.geometry_d1,
        100.0 * o.naive_d1,
        o.map.compliance_std,
        100.0 * o.map.compliance_std / o.map.nominal_compliance,
        o.map.nominal_compliance,
        o.map.zones
    );
}

/// What eight noise draws give on one geometry class.
struct Tally {
    /// Draws whose only zone has both ends within 0.6 m of 60 m and 65 m.
    located: usize,
    /// Draws with the zone found at all (overlapping 60-65 m).
    found: usize,
    /// Zones reported away from 60-65 m, over all draws.
    false_zones: usize,
    /// Worst |loss − 0.3| of the zones found.
    loss_error: f64,
    /// Worst geometry D1 error, and the worst of the loaded profile taken as geometry.
    geometry_d1: f64,
    naive_d1: f64,
}

fn tally(class: u8, per_load: u64, estimator: Estimator) -> Tally {
    let draws = 8;
    let mut t = Tally {
        located: 0,
        found: 0,
        false_zones: 0,
        loss_error: 0.0,
        geometry_d1: 0.0,
        naive_d1: 0.0,
    };
    for seed in 0..draws {
        let o = run_passes(class, 0.3, Some(seed), per_load, estimator);
        describe(class, &o);
        let (hit, away): (Vec<&SoftZone>, Vec<&SoftZone>) = o
            .map
            .zones
            .iter()
            .partition(|z| z.end > 60.0 && z.start < 65.0);
        t.false_zones += away.len();
        if let Some(z) = hit.first() {
            t.found += 1;
            t.loss_error = t.loss_error.max((z.loss - 0.3).abs());
            if hit.len() == 1 && (z.start - 60.0).abs() <= 0.6 && (z.end - 65.0).abs() <= 0.6 {
                t.located += 1;
            }
        }
        t.geometry_d1 = t.geometry_d1.max(o.geometry_d1);
        t.naive_d1 = t.naive_d1.max(o.naive_d1);
    }
    eprintln!(
        "{estimator:?}, class {class}: located {}/{draws}, found {}/{draws}, false zones {}, loss error {:.3}, geometry D1 {:.2} % (loaded profile {:.2} %)",
        t.located,
        t.found,
        t.false_zones,
        t.loss_error,
        100.0 * t.geometry_d1,
        100.0 * t.naive_d1
    );
    t
}

#[test]
fn true_loaded_profiles_give_the_zone_and_its_loss() {
    // The method's own error, without the estimator and its noise: the
    // dynamic wheel loads taken as static, the rail's dynamics.
    let o = run_passes(6, 0.3, None, 1, Estimator::PerWheel);
    describe(6, &o);
    assert_eq!(o.map.zones.len(), 1, "{:?}", o.map.zones);
    let z = o.map.zones[0];
    let ends = (z.start - 60.0).abs().max((z.end - 65.0).abs());
    record("stiffness_true_ends", format!("{ends:.2} m"));
    record("stiffness_true_loss", format!("{:.1} %", 100.0 * z.loss));
    record(
        "stiffness_true_scatter",
        format!(
            "{:.1} %",
            100.0 * o.map.compliance_std / o.map.nominal_compliance
        ),
    );
    // Measured: ends within 0.30 m, 30.1 %, scatter 2.1 % of the nominal compliance.
    assert!(ends < 0.6, "{z:?}");
    assert!((z.loss - 0.3).abs() < 0.01, "{z:?}");
    assert!(o.geometry_d1 < 0.01, "{}", o.geometry_d1);
}

#[test]
fn two_noisy_passes_find_a_30_percent_loss_under_class_6_geometry() {
    // One profile under both axles of each wagon.
    let t = tally(6, 1, Estimator::Joint);
    record("stiffness_6_located", format!("{}/8", t.located));
    record("stiffness_6_found", format!("{}/8", t.found));
    record("stiffness_6_false", t.false_zones.to_string());
    record("stiffness_6_loss", format!("{:.2}", t.loss_error));
    record(
        "stiffness_6_geometry",
        format!("{:.1} %", 100.0 * t.geometry_d1),
    );
    record("stiffness_6_naive", format!("{:.1} %", 100.0 * t.naive_d1));
    // Measured: located 8/8, found 8/8, no false zone, loss within 0.080,
    // geometry D1 within 2.5 % (the loaded profile as it is: 3.2 %). On
    // 40 more draws (seeds 100-107 to 500-507): located 37/40, found
    // 40/40, no false zone (the flat rail's prior, 3e-8: 40/40 located, a
    // geometry D1 error of 3.2 %; 8e-6: 6/8 and two false zones here).
    assert!(t.located >= 7, "{}", t.located);
    assert!(t.found >= 7, "{}", t.found);
    assert_eq!(t.false_zones, 0);
    assert!(t.loss_error < 0.17, "{}", t.loss_error);
    assert!(t.geometry_d1 < 0.07, "{}", t.geometry_d1);
}

#[test]
fn each_wheels_own_profile_is_noisier_on_a_smooth_line() {
    let t = tally(6, 1, Estimator::PerWheel);
    record("stiffness_6_wheel_located", format!("{}/8", t.located));
    record("stiffness_6_wheel_found", format!("{}/8", t.found));
    record("stiffness_6_wheel_false", t.false_zones.to_string());
    // Measured: located 5/8, found 6/8, no false zone (8 more draws:
    // 6/8, 7/8): each wheel's profile drifts on its own.
    assert!(t.located >= 3, "{}", t.located);
    assert!(t.found >= 5, "{}", t.found);
    assert_eq!(t.false_zones, 0);
}

#[test]
fn detection_degrades_on_rougher_geometry() {
    for class in [5u8, 4] {
        for (name, estimator) in [("joint", Estimator::Joint), ("wheel", Estimator::PerWheel)] {
            let t = tally(class, 1, estimator);
            let key = |what: &str| format!("stiffness_{class}_{name}_{what}");
            record(&key("located"), format!("{}/8", t.located));
            record(&key("found"), format!("{}/8", t.found));
            record(&key("false"), t.false_zones.to_string());
            assert_eq!(t.false_zones, 0);
            // Measured: one profile under both axles finds 3/8 on class
            // 5, 0/8 on class 4 (the axles' loaded profiles part: next
            // test); each wheel's own finds 6/8 on both.
            match (estimator, class) {
                // Below class 6's 8/8: it degrades.
                (Estimator::Joint, 5) => assert!(t.found <= 6, "{}", t.found),
                (Estimator::Joint, _) => assert!(t.found <= 2, "{}", t.found),
                (Estimator::PerWheel, _) => assert!(t.found >= 4, "{}", t.found),
            }
        }
    }
}

#[test]
fn the_axles_loaded_profiles_part_on_rougher_geometry() {
    // Why one profile under both axles fails there: the dynamic wheel
    // loads, larger on rougher geometry, deflect the rail differently
    // under the two axles at one point.
    let mut last = 0.0;
    for class in [6u8, 5, 4] {
        let geometry = GeometrySpec {
            class,
            ..GeometrySpec::default()
        }
        .generate()
        .unwrap();
        let run = ride(wagon(60e3), &geometry, 0.3);
        let rear_x: Vec<f64> = run.iter().map(|s| s.x[1]).collect();
        let rear_y: Vec<f64> = run.iter().map(|s| s.profile()[1]).collect();
        let diff: Vec<f64> = run
            .iter()
            .filter(|s| s.x[0] > rear_x[0] + 10.0 && s.x[0] < rear_x[rear_x.len() - 1])
            .map(|s| {
                let i = rear_x.partition_point(|x| *x < s.x[0]);
                let t = (s.x[0] - rear_x[i - 1]) / (rear_x[i] - rear_x[i - 1]);
                s.profile()[0] - (rear_y[i - 1] + t * (rear_y[i] - rear_y[i - 1]))
            })
            .collect();
        let mean = diff.iter().sum::<f64>() / diff.len() as f64;
        let centred: Vec<f64> = diff.iter().map(|d| d - mean).collect();
        let spread = rms(&centred);
        record(
            &format!("stiffness_{class}_axle_difference"),
            format!("{spread:.1e} m"),
        );
        // Measured: 1.2e-5, 2.9e-5, 4.7e-5 m (the zone's 30 % in a 60 kN
        // wheel's deflection: 1.1e-4 m).
        assert!(spread > 1.3 * last, "class {class}: {spread:.2e}");
        assert!(spread < 1e-4, "class {class}: {spread:.2e}");
        last = spread;
    }
}

#[test]
fn four_passes_locate_it_more_often() {
    // Two passes of each wagon: the compliance's noise falls by √2.
    let t = tally(6, 2, Estimator::PerWheel);
    record("stiffness_6x2_located", format!("{}/8", t.located));
    record("stiffness_6x2_found", format!("{}/8", t.found));
    record("stiffness_6x2_false", t.false_zones.to_string());
    // Measured: located 8/8, found 8/8, no false zone (two passes: 5/8, 6/8).
    assert!(t.located >= 5, "{}", t.located);
    assert!(t.found >= 7, "{}", t.found);
    assert_eq!(t.false_zones, 0);
    let joint = tally(6, 2, Estimator::Joint);
    record(
        "stiffness_6x2_joint_located",
        format!("{}/8", joint.located),
    );
    record("stiffness_6x2_joint_found", format!("{}/8", joint.found));
    // Measured: located 8/8, found 8/8 (two passes: 8/8, 8/8).
    assert!(joint.located >= 3, "{}", joint.located);
    assert!(joint.found >= 7, "{}", joint.found);
    assert_eq!(joint.false_zones, 0);
}
