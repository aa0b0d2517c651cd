//! Tests of the estimator's pieces.

use super::*;
use crate::numerics::random::white_noise;

fn random_affine(seed: u64) -> Affine {
    let r = white_noise(seed, 0.3, AFFINE_LEN);
    Affine::from_slice(&r)
}

#[test]
fn window_composition_matches_stepping_back_one_map_at_a_time() {
    let mut w = Window::default();
    let mut all: Vec<Entry> = Vec::new();
    let z = State::from_column_slice(&white_noise(99, 1.0, STATE_SIZE));
    for k in 0..200u64 {
        let e = Entry {
            t: k as f64 * 0.1,
            map: random_affine(k + 1),
        };
        all.push(e.clone());
        w.push(e);
        // A lag of 2.35 s, and an uneven one now and then.
        let keep_from = k as f64 * 0.1 - if k % 7 == 0 { 0.95 } else { 2.35 };
        w.pop_before(keep_from);
        all.retain(|e| e.t >= keep_from);
        assert_eq!(w.len(), all.len());
        // Query for a deeper lag too, which falls back to single steps.
        for q in [keep_from, keep_from + 0.55] {
            let (got, t) = w.smooth_back(q, z);
            let mut want = z;
            let mut t_want = None;
            for e in all.iter().rev().take_while(|e| e.t >= q) {
                want = e.map.apply(&want);
                t_want = Some(e.t);
            }
            assert_eq!(t, t_want);
            let err = (got - want).norm() / (1.0 + want.norm());
            assert!(err < 1e-12, "step {k}: {err:e}");
        }
    }
}

fn noisy_run(est: &mut KalmanEstimator, from: usize, to: usize) -> Vec<KalmanEstimate> {
    let acc = white_noise(5, 0.05, to);
    let rate = white_noise(6, 1e-3, to);
    (from..to)
        .map(|i| est.step(1e-3, acc[i], rate[i]).unwrap())
        .collect()
}

#[test]
fn restored_state_continues_bit_identically() {
    let p = HalfCarParams::ROAD;
    let k = KalmanParams::default();
    let mut a = KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 0.7).unwrap();
    noisy_run(&mut a, 0, 1500);
    let saved = a.save_state();
    let first = noisy_run(&mut a, 1500, 3000);
    let mut b = KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 0.7).unwrap();
    b.load_state(&saved).unwrap();
    let second = noisy_run(&mut b, 1500, 3000);
    assert_eq!(first, second);
    assert_eq!(a.save_state(), b.save_state());
    // Bad blobs are refused and change nothing.
    let before = b.save_state();
    assert!(b.load_state(&saved[..saved.len() - 1]).is_err());
    let mut bad = saved.clone();
    bad[3] = f64::NAN;
    assert!(b.load_state(&bad).is_err());
    assert_eq!(b.save_state(), before);
}

#[test]
fn a_state_saved_while_the_entry_is_decided_continues_bit_identically() {
    let p = HalfCarParams::ROAD;
    let k = KalmanParams {
        start: Start::Detect,
        ..KalmanParams::default()
    };
    let mut a = KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 0.7).unwrap();
    noisy_run(&mut a, 0, 1200);
    assert_eq!(a.entry(), Start::Detect);
    let saved = a.save_state();
    let first = noisy_run(&mut a, 1200, 3000);
    // Decided after 2 s.
    assert_ne!(a.entry(), Start::Detect);
    let mut b = KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 0.7).unwrap();
    b.load_state(&saved).unwrap();
    assert_eq!(b.entry(), Start::Detect);
    let second = noisy_run(&mut b, 1200, 3000);
    assert_eq!(first, second);
    assert_eq!(a.save_state(), b.save_state());
    assert_eq!(a.entry(), b.entry());
    // A state with the contender loads only into a detecting estimator.
    let mut rest = KalmanEstimator::new(p, 0.5, KalmanParams::default(), (0.0, 0.0), 0.7).unwrap();
    assert!(rest.load_state(&saved).is_err());
    assert!(b.load_state(&saved[..saved.len() - 1]).is_err());
}

#[test]
fn bad_parameters_and_samples_are_typed_errors() {
    let p = HalfCarParams::ROAD;
    let k = KalmanParams {
        noise_acc: 0.0,
        ..KalmanParams::default()
    };
    assert!(matches!(
        KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 2.0),
        Err(KalmanError::Parameter(Invalid {
            name: "noise_acc",
            ..
        }))
    ));
    let k = KalmanParams::default();
    assert!(matches!(
        KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), -1.0),
        Err(KalmanError::Parameter(Invalid { name: "lag", .. }))
    ));
    let mut e = KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 2.0).unwrap();
    let before = e.save_state();
    assert!(matches!(
        e.trial(1e-3, f64::NAN, 0.0),
        Err(KalmanError::Sample { name: "acc_s", .. })
    ));
    assert!(matches!(
        e.trial(0.0, 0.0, 0.0),
        Err(KalmanError::Newmark(_))
    ));
    assert!(matches!(
        e.trial(1e-3, 1e308, 0.0),
        Err(KalmanError::Overflow { .. })
    ));
    // Reversing is refused; standing (no distance) is a step like any.
    assert!(matches!(
        e.trial_over(1e-3, -1e-3, 0.0, 0.0),
        Err(KalmanError::Parameter(Invalid { name: "speed", .. }))
    ));
    assert_eq!(e.save_state(), before);
    for _ in 0..2000 {
        let t = e.trial_over(1e-3, 0.0, 0.01, 1e-4).unwrap();
        assert!(t.estimate().y_1.is_finite() && t.estimate().y_1_smooth.is_finite());
        e.commit(t);
    }
}

#[test]
fn the_stationary_entry_is_the_cars_spread_over_a_road_of_the_prior() {
    // The half-car run 200 s over a generated ISO 8608 road of the prior's
    // G_d (waviness 2, no tyre-patch smoothing): the sample covariance of
    // its state off static equilibrium against the Lyapunov solution.
    use crate::profile::road::RoadSpec;
    use crate::vehicle::halfcar::simulate_rigid;
    let params = HalfCarParams::ROAD;
    let kalman = KalmanParams::default();
    let (speed, dt, n) = (20.0, 1e-3, 200_000);
    let road = RoadSpec {
        gd_n0: kalman.prior_gd_n0,
        length: speed * n as f64 * dt + 20.0,
        smoothing_length: 0.0,
        dx: 0.04,
        n_max: 5.0,
        seed: 11,
        ..RoadSpec::default()
    }
    .generate()
    .unwrap();
    let x0 = params.wheelbase() + 1.0;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let y1: Vec<f64> = t
        .iter()
        .map(|t| road.elevation(x0 + speed * t).unwrap())
        .collect();
    let y2: Vec<f64> = t
        .iter()
        .map(|t| road.elevation(x0 + speed * t - params.wheelbase()).unwrap())
        .collect();
    let states = simulate_rigid(params, 0.5, &t, &y1, &y2).unwrap();
    let s_inf = HalfCar::new(params, 0.5).unwrap().static_influence();
    // Past the start's transient (20 s).
    let z: Vec<SVector<f64, 8>> = states
        .iter()
        .enumerate()
        .skip(20_000)
        .map(|(k, st)| {
            let d = st.u - s_inf * Vector2::new(y1[k], y2[k]);
            SVector::<f64, 8>::from_iterator(d.iter().chain(st.v.iter()).copied())
        })
        .collect();
    let mean = z.iter().fold(SVector::<f64, 8>::zeros(), |a, b| a + b) / z.len() as f64;
    let cov = z.iter().fold(SMatrix::<f64, 8, 8>::zeros(), |a, v| {
        a + (v - mean) * (v - mean).transpose()
    }) / z.len() as f64;
    let sigma =
        stationary_deviation(&params, kalman.increment_variance_per_metre(), speed).unwrap();
    let ratios: Vec<f64> = (0..8)
        .map(|i| (cov[(i, i)] / sigma[(i, i)]).sqrt())
        .collect();
    eprintln!("simulated / stationary standard deviations: {ratios:.3?}");
    // The Lyapunov equation's residual, to round-off of its terms.
    let mut f = SMatrix::<f64, 8, 8>::zeros();
    let m_inv = Matrix4::from_diagonal(&params.mass_matrix().diagonal().map(|x| 1.0 / x));
    f.fixed_view_mut::<4, 4>(0, 4)
        .copy_from(&Matrix4::identity());
    f.fixed_view_mut::<4, 4>(4, 0)
        .copy_from(&(-m_inv * params.stiffness_matrix()));
    f.fixed_view_mut::<4, 4>(4, 4)
        .copy_from(&(-m_inv * params.damping_matrix()));
    let mut g = SMatrix::<f64, 8, 2>::zeros();
    g.fixed_view_mut::<4, 2>(0, 0).copy_from(&(-s_inf));
    let q = kalman.increment_variance_per_metre() * speed;
    let residual = f * sigma + sigma * f.transpose() + g * g.transpose() * q;
    let scale = (f * sigma).abs().max();
    assert!(
        residual.abs().max() < 1e3 * f64::EPSILON * scale,
        "{residual}"
    );
    // Measured within 18 % (the road's waves stop at 5 cycles/m and
    // 100 m, the prior's do not; 180 s is a finite sample).
    for r in &ratios {
        assert!((r - 1.0).abs() < 0.35, "{ratios:?}");
    }
}
