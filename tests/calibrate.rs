//! Calibration of the vehicle from a pass over a surveyed section. The
//! passes come from the finer truth (20 internal steps per 1 ms sample)
//! through the sensor model, as in tests/field.rs; the vehicle that makes
//! them is not Table 1's: it carries a payload and its parts are worn.

use driveby_core::estimate::kalman::{smooth_rigid_pass, KalmanParams, RigidOptions, RigidPass};
use driveby_core::identify::calibrate::{
    calibrate, CalibrateError, CalibrateOptions, Calibration, ParameterEstimate,
};
use driveby_core::identify::consistency::{calibrate_without_survey, ConsistencyOptions};
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{Measured, Sensor, Sensors, SpeedProfile, Truth};
use measured::{record, sci};

const DT: f64 = 1e-3;
const NOISE: (f64, f64) = (0.01, 1e-4);

/// The vehicle as it is: 5 % payload on the body (mass and pitch inertia),
/// suspension stiffness and damping 6–12 % off, tyres 4–5 % off.
fn worn() -> HalfCarParams {
    let t = HalfCarParams::ROAD;
    HalfCarParams {
        m_s: t.m_s * 1.05,
        i_s: t.i_s * 1.05,
        k_s1: t.k_s1 * 0.92,
        k_s2: t.k_s2 * 0.89,
        c_s1: t.c_s1 * 0.88,
        c_s2: t.c_s2 * 1.06,
        k_t1: t.k_t1 * 0.955,
        k_t2: t.k_t2 * 1.05,
        ..t
    }
}

fn road(seed: u64, length: f64) -> Profile {
    RoadSpec {
        seed,
        length,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap()
}

/// A pass of `vehicle` at 20 m/s over `road` from x = 5 m, cut to the
/// samples with the rear axle past `from` and the front axle before `to`:
/// the car enters the section moving, not at rest.
fn pass(vehicle: HalfCarParams, road: &Profile, from: f64, to: f64, seed: u64) -> Measured {
    sensed_pass(vehicle, road, (from, to), sensors(NOISE, (0.0, 0.0), seed))
}

fn sensors(noise: (f64, f64), bias: (f64, f64), seed: u64) -> Sensors {
    let sensor = |noise, bias| Sensor {
        noise,
        bias,
        ..Sensor::default()
    };
    Sensors {
        acc: sensor(noise.0, bias.0),
        pitch_rate: sensor(noise.1, bias.1),
        seed,
    }
}

fn sensed_pass(
    vehicle: HalfCarParams,
    road: &Profile,
    (from, to): (f64, f64),
    sensors: Sensors,
) -> Measured {
    let speed = SpeedProfile::constant(20.0).unwrap();
    let x_start = vehicle.wheelbase() + 1.0;
    let truth = Truth {
        params: vehicle,
        profile: road,
        speed: &speed,
        x_start,
        duration: (to - x_start) / 20.0,
        dt: DT,
        substeps: 20,
    }
    .run()
    .unwrap();
    let m = sensors.measure(&truth, DT).unwrap();
    let keep: Vec<usize> = (0..m.t.len())
        .filter(|&k| m.x_front[k] - vehicle.wheelbase() >= from && m.x_front[k] <= to)
        .collect();
    m.samples(&keep)
}

fn rigid(m: &Measured) -> RigidPass<'_> {
    RigidPass {
        dt: DT,
        x_front: &m.x_front,
        acc_s: &m.acc_s,
        pitch_rate: &m.pitch_rate,
    }
}

/// Band error (% of the road's band RMS) of the joint smoother assuming `assumed`.
fn band_error_percent(m: &Measured, road: &Profile, assumed: HalfCarParams) -> f64 {
    let kalman = KalmanParams {
        noise_acc: NOISE.0,
        noise_pitch_rate: NOISE.1,
        ..KalmanParams::default()
    };
    let e = smooth_rigid_pass(
        assumed,
        0.5,
        kalman,
        &rigid(m),
        0.0,
        RigidOptions::default(),
    )
    .unwrap();
    let y: Vec<f64> = e.axles.iter().map(|a| a.0).collect();
    let truth: Vec<f64> = m
        .x_front
        .iter()
        .map(|&x| road.elevation(x).unwrap())
        .collect();
    let (e, t) = band_error(&m.x_front, &y, &truth, 0.02, BAND).unwrap();
    100.0 * e / t
}

fn relative_errors(c: &Calibration, truth: HalfCarParams) -> Vec<(&'static str, f64)> {
    // m_s is held at Table 1's: the rest come out scaled by m_s(T1)/m_s(true).
    let scale = HalfCarParams::ROAD.m_s / truth.m_s;
    c.parameters
        .iter()
        .zip(truth.named())
        .map(|(p, (name, t))| {
            let expected = if name.starts_with('D') { t } else { t * scale };
            (name, p.value / expected - 1.0)
        })
        .collect()
}

/// The section the calibration pass rides: 100 m of an ISO 8608 class A
/// road whose profile is known, the rear axle on it throughout.
fn survey() -> (Profile, (f64, f64)) {
    let from = 10.0;
    (road(3, 130.0), (from, from + 100.0 + worn().wheelbase()))
}

fn options() -> CalibrateOptions {
    CalibrateOptions::default()
}

fn free_z_scores(c: &Calibration, truth: HalfCarParams) -> Vec<f64> {
    c.parameters
        .iter()
        .zip(relative_errors(c, truth))
        .filter(|(p, _)| p.free)
        .map(|(p, (_, e))| e * p.value / p.std_error)
        .collect()
}

#[test]
fn derivatives_are_those_of_the_matrices() {
    let p = worn();
    let values = p.named().map(|(_, v)| v);
    for i in 0..11 {
        let d = p.derivative(i).unwrap();
        // Central differences are exact for the matrices' entries, which
        // are at most quadratic in any parameter (D_1 with D_2 = L − D_1).
        let at = |s: f64| {
            let mut v = values;
            let h = 1e-3 * values[i];
            v[i] += s * h;
            if i == 10 {
                v[11] -= s * h;
            }
            let q = HalfCarParams::from_array(v);
            (
                q.mass_matrix(),
                q.damping_matrix(),
                q.stiffness_matrix(),
                q.tyre_stiffness(),
                h,
            )
        };
        let (plus, minus) = (at(1.0), at(-1.0));
        let h2 = 2.0 * plus.4;
        let worst = [
            ((plus.0 - minus.0) / h2 - d.m).amax() / p.mass_matrix().amax(),
            ((plus.1 - minus.1) / h2 - d.c).amax() / p.damping_matrix().amax(),
            ((plus.2 - minus.2) / h2 - d.k).amax() / p.stiffness_matrix().amax(),
            ((plus.3 - minus.3) / h2 - d.kt).amax() / p.tyre_stiffness().amax(),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        assert!(worst < 1e-9, "{}: {worst}", p.named()[i].0);
    }
    assert!(p.derivative(11).is_none());
}

#[test]
fn the_model_steps_are_fine_enough() {
    // Noise-free finer-truth data: what is left is the model's own
    // discretisation against the 20-substep truth.
    let (survey, section) = survey();
    let m = sensed_pass(worn(), &survey, section, sensors((0.0, 0.0), (0.0, 0.0), 1));
    let worst = |substeps| {
        let o = CalibrateOptions {
            substeps,
            estimate_noise: false,
            ..options()
        };
        let c = calibrate(HalfCarParams::ROAD, &rigid(&m), &survey, &o).unwrap();
        relative_errors(&c, worn())
            .iter()
            .map(|e| e.1.abs())
            .fold(0.0, f64::max)
    };
    let (one, four) = (worst(1), worst(4));
    eprintln!("largest parameter error, noise-free: 1 substep {one:.2e}, 4 substeps {four:.2e}");
    record("calibrate_substeps_1", sci(one, 2));
    record("calibrate_substeps_4", sci(four, 2));
    // Measured 5.9e-4 and 4.5e-5: Newmark's error falls with h².
    assert!(
        one < 1.2e-3 && four < 1e-4 && four < one / 5.0,
        "{one} {four}"
    );
}

#[test]
fn calibrated_vehicle_estimates_the_next_road_as_well_as_the_true_one() {
    // A payload and worn parts, sensors 0.01 m/s² and 1e-4
    // rad/s with biases, one 100 m pass over a surveyed section; then a
    // second pass over a road the calibration never saw.
    let (survey, section) = survey();
    let bias = (0.05, 5e-4);
    let cal_pass = sensed_pass(worn(), &survey, section, sensors(NOISE, bias, 31));
    let c = calibrate(HalfCarParams::ROAD, &rigid(&cal_pass), &survey, &options()).unwrap();
    eprintln!(
        "{} iterations, noise {:.3e} {:.3e}, residual lag-1 {:.3} {:.3}",
        c.iterations, c.noise.0, c.noise.1, c.residual_lag1.0, c.residual_lag1.1
    );
    let errors = relative_errors(&c, worn());
    for (p, e) in c.parameters.iter().zip(&errors) {
        eprintln!(
            "{:5} {:12.5e} ± {:9.2e} (Table 1 {:12.5e}): {:+.3} % of the scaled truth",
            p.name,
            p.value,
            p.std_error,
            p.start,
            100.0 * e.1
        );
    }
    for k in c.combinations.iter().take(3) {
        eprintln!("least determined: {:.4} of {}", k.std, k.text());
    }
    let worst = errors.iter().map(|e| e.1.abs()).fold(0.0, f64::max);
    // Measured 0.42 %.
    assert!(worst < 0.01, "{errors:?}");
    // The noise and the biases are found: measured within 2 % and 1.1 σ.
    assert!((c.noise.0 / NOISE.0 - 1.0).abs() < 0.04 && (c.noise.1 / NOISE.1 - 1.0).abs() < 0.04);
    assert!(
        (c.bias.0 - bias.0).abs() < 3.0 * c.bias_std.0,
        "{:?} ± {:?}",
        c.bias,
        c.bias_std
    );
    assert!(
        (c.bias.1 - bias.1).abs() < 3.0 * c.bias_std.1,
        "{:?} ± {:?}",
        c.bias,
        c.bias_std
    );
    // White residuals: the model explains all but the noise.
    assert!(c.residual_lag1.0.abs() < 0.05 && c.residual_lag1.1.abs() < 0.05);

    let unknown = road(4, 130.0);
    let next = pass(worn(), &unknown, 10.0, 120.0, 41);
    let with_true = band_error_percent(&next, &unknown, worn());
    let with_cal = band_error_percent(&next, &unknown, c.params);
    let with_t1 = band_error_percent(&next, &unknown, HalfCarParams::ROAD);
    eprintln!("second pass, band error: true vehicle {with_true:.2} %, calibrated {with_cal:.2} %, Table 1 {with_t1:.2} %");
    record("calibrate_band_true", format!("{with_true:.2} %"));
    record("calibrate_band_calibrated", format!("{with_cal:.2} %"));
    record("calibrate_band_table1", format!("{with_t1:.1} %"));
    record(
        "calibrate_worst_parameter",
        format!("{:.2} %", 100.0 * worst),
    );
    // Measured 1.00×: the calibrated vehicle is as good as the true one.
    assert!(with_cal < 1.1 * with_true, "{with_cal} vs {with_true}");
    // Measured 11×.
    assert!(with_t1 > 5.0 * with_cal, "{with_t1} vs {with_cal}");
}

#[test]
fn standard_errors_are_honest() {
    // Over five noise seeds the errors divided by the reported standard
    // errors should look like a unit normal.
    let (survey, section) = survey();
    let mut z = Vec::new();
    for seed in [31, 51, 61, 71, 81] {
        let m = pass(worn(), &survey, section.0, section.1, seed);
        let c = calibrate(HalfCarParams::ROAD, &rigid(&m), &survey, &options()).unwrap();
        z.extend(free_z_scores(&c, worn()));
    }
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    let max = z.iter().map(|v| v.abs()).fold(0.0, f64::max);
    eprintln!("{} z-scores: RMS {rms:.2}, largest {max:.2}", z.len());
    record("calibrate_z_rms", format!("{rms:.2}"));
    assert!(rms > 0.5 && rms < 1.6 && max < 4.0, "{z:?}");
}

#[test]
fn one_held_parameter_sets_the_scale_and_nothing_else() {
    let (survey, section) = survey();
    let m = pass(worn(), &survey, section.0, section.1, 31);
    let by_mass = calibrate(HalfCarParams::ROAD, &rigid(&m), &survey, &options()).unwrap();
    let by_tyre = calibrate(
        HalfCarParams::ROAD,
        &rigid(&m),
        &survey,
        &CalibrateOptions {
            fixed: vec!["K_t2".into()],
            ..options()
        },
    )
    .unwrap();
    // The two maxima are one another scaled: every mass, stiffness and
    // damping by the same ratio, the distances unchanged.
    let ratios: Vec<f64> = by_mass.parameters[..10]
        .iter()
        .zip(&by_tyre.parameters[..10])
        .map(|(a, b)| b.value / a.value)
        .collect();
    let (lo, hi) = ratios
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), r| (l.min(*r), h.max(*r)));
    eprintln!("scale ratios {lo:.8}–{hi:.8}");
    record("calibrate_scale_spread", sci(hi / lo - 1.0, 1));
    assert!(hi / lo - 1.0 < 1e-5, "{ratios:?}");
    assert!((by_mass.params.d_1 / by_tyre.params.d_1 - 1.0).abs() < 1e-6);
    let nothing = calibrate(
        HalfCarParams::ROAD,
        &rigid(&m),
        &survey,
        &CalibrateOptions {
            fixed: vec!["D_1".into()],
            ..options()
        },
    );
    assert_eq!(nothing.unwrap_err(), CalibrateError::ScaleFree);
}

#[test]
fn converges_from_a_start_twenty_percent_off() {
    let (survey, section) = survey();
    let m = pass(worn(), &survey, section.0, section.1, 31);
    let reference = calibrate(HalfCarParams::ROAD, &rigid(&m), &survey, &options()).unwrap();
    let mut v = HalfCarParams::ROAD.named().map(|(_, v)| v);
    for (i, x) in v.iter_mut().enumerate().skip(1).take(9) {
        *x *= if i % 2 == 0 { 1.2 } else { 0.8 };
    }
    let far = calibrate(
        HalfCarParams::from_array(v),
        &rigid(&m),
        &survey,
        &options(),
    )
    .unwrap();
    for (a, b) in reference.parameters.iter().zip(&far.parameters) {
        assert!(
            (a.value / b.value - 1.0).abs() < 1e-6,
            "{}: {} {}",
            a.name,
            a.value,
            b.value
        );
    }
}

#[test]
fn bad_passes_get_typed_errors() {
    let (survey, section) = survey();
    let m = pass(worn(), &survey, section.0, section.1, 31);
    let short = road(3, 100.0);
    let e = calibrate(HalfCarParams::ROAD, &rigid(&m), &short, &options()).unwrap_err();
    assert!(
        matches!(e, CalibrateError::OutsideProfile { axle: "front", .. }),
        "{e}"
    );
    let few = RigidPass {
        x_front: &m.x_front[..300],
        acc_s: &m.acc_s[..300],
        pitch_rate: &m.pitch_rate[..300],
        ..rigid(&m)
    };
    let e = calibrate(HalfCarParams::ROAD, &few, &survey, &options()).unwrap_err();
    assert!(
        matches!(e, CalibrateError::TooFewSamples { got: 300, .. }),
        "{e}"
    );
    let mut nan = m.acc_s.clone();
    nan[7] = f64::NAN;
    let bad = RigidPass {
        acc_s: &nan,
        ..rigid(&m)
    };
    let e = calibrate(HalfCarParams::ROAD, &bad, &survey, &options()).unwrap_err();
    assert!(
        matches!(e, CalibrateError::NotFinite { index: 7, .. }),
        "{e}"
    );
    let o = CalibrateOptions {
        fixed: vec!["m_x".into()],
        ..options()
    };
    let e = calibrate(HalfCarParams::ROAD, &rigid(&m), &survey, &o).unwrap_err();
    assert!(e.to_string().contains("m_x"), "{e}");
    // A flat road excites nothing: the fit cannot find the tyres.
    let flat = Profile::new(vec![0.0, 200.0], vec![0.0, 0.0]).unwrap();
    let still = sensed_pass(worn(), &flat, section, sensors(NOISE, (0.0, 0.0), 5));
    let e = calibrate(HalfCarParams::ROAD, &rigid(&still), &flat, &options()).unwrap_err();
    eprintln!("flat road: {e}");
    assert!(
        matches!(
            e,
            CalibrateError::Undetermined { .. } | CalibrateError::NotConverged { .. }
        ),
        "{e}"
    );
    assert!(e.to_string().contains(" ln "), "{e}");
}

/// The errors of `ps` against `truth` scaled to Table 1's m_s, by name.
fn errors_by_name(ps: &[ParameterEstimate], truth: HalfCarParams) -> Vec<(&'static str, f64)> {
    let scale = HalfCarParams::ROAD.m_s / truth.m_s;
    ps.iter()
        .zip(truth.named())
        .map(|(p, (name, t))| {
            let expected = if name.starts_with('D') { t } else { t * scale };
            (name, p.value / expected - 1.0)
        })
        .collect()
}

#[test]
fn without_a_survey_the_axles_agreement_finds_the_body_not_the_wheels() {
    // Measured: one 110 m pass over a road nobody
    // surveyed, the vehicle that makes the per-axle estimates agree a
    // wheelbase apart.
    let unknown = road(4, 130.0);
    let m = pass(worn(), &unknown, 10.0, 120.0, 41);
    let o = ConsistencyOptions {
        kalman: KalmanParams {
            noise_acc: NOISE.0,
            noise_pitch_rate: NOISE.1,
            ..KalmanParams::default()
        },
        ..ConsistencyOptions::default()
    };
    let c = calibrate_without_survey(HalfCarParams::ROAD, &m.t, &rigid(&m), &o).unwrap();
    let errors = errors_by_name(&c.parameters, worn());
    for (p, (_, e)) in c.parameters.iter().zip(&errors) {
        eprintln!(
            "{:5} {:12.5e}: {:+.2} % of the scaled truth",
            p.name,
            p.value,
            100.0 * e
        );
    }
    let scale = HalfCarParams::ROAD.m_s / worn().m_s;
    let mut v = worn().named().map(|(_, v)| v);
    v.iter_mut().take(10).for_each(|x| *x *= scale);
    let at_truth = calibrate_without_survey(
        HalfCarParams::from_array(v),
        &m.t,
        &rigid(&m),
        &ConsistencyOptions {
            max_iterations: 1,
            ..o.clone()
        },
    )
    .unwrap()
    .mismatch_start;
    let other = road(5, 130.0);
    let next = pass(worn(), &other, 10.0, 120.0, 51);
    let with_true = band_error_percent(&next, &other, worn());
    let with_self = band_error_percent(&next, &other, c.params);
    let with_t1 = band_error_percent(&next, &other, HalfCarParams::ROAD);
    eprintln!(
        "mismatch: Table 1 {:.3e} m, found {:.3e} m, the truth {at_truth:.3e} m; next road: true {with_true:.2} %, self {with_self:.2} %, Table 1 {with_t1:.1} %",
        c.mismatch_start, c.mismatch
    );
    let pct = |name: &str| {
        let e = errors.iter().find(|e| e.0 == name).unwrap().1;
        format!("{:+.1} %", 100.0 * e)
    };
    record(
        "self_body",
        format!(
            "I_s {}, K_s2 {}, D_1 {}",
            pct("I_s"),
            pct("K_s2"),
            pct("D_1")
        ),
    );
    record(
        "self_wheels",
        format!(
            "m_u1 {}, K_t1 {}, C_s1 {}",
            pct("m_u1"),
            pct("K_t1"),
            pct("C_s1")
        ),
    );
    record("self_mismatch_found", sci(c.mismatch, 2));
    record("self_mismatch_truth", sci(at_truth, 2));
    record("self_band_true", format!("{with_true:.1} %"));
    record("self_band_self", format!("{with_self:.1} %"));
    record("self_band_table1", format!("{with_t1:.0} %"));
    let err = |name: &str| errors.iter().find(|e| e.0 == name).unwrap().1.abs();
    // The body: measured within 0.44 %.
    assert!(
        err("I_s") < 0.01 && err("K_s2") < 0.01 && err("D_1") < 0.01,
        "{errors:?}"
    );
    // The wheels are not found (measured m_u1 −24 %, K_t1 −20 %): the
    // criterion is biased, a wrong vehicle makes the estimates agree
    // better than the true one does (measured 1.50e-4 against 1.74e-4 m).
    assert!(c.mismatch < at_truth, "{} {at_truth}", c.mismatch);
    // Still far better than Table 1 on the next road (measured 12.9 %
    // against 48 %), and short of a survey's calibration (true 5.5 %).
    assert!(
        with_self < 0.5 * with_t1 && with_self > 1.25 * with_true,
        "{with_self}"
    );
}
