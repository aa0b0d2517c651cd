//! Tests of the estimator's pieces.

use super::*;
use crate::road::white_noise;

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
fn bad_parameters_and_samples_are_typed_errors() {
    let p = HalfCarParams::ROAD;
    let k = KalmanParams {
        noise_acc: 0.0,
        ..KalmanParams::default()
    };
    assert!(matches!(
        KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), 2.0),
        Err(KalmanError::Parameter {
            name: "noise_acc",
            ..
        })
    ));
    let k = KalmanParams::default();
    assert!(matches!(
        KalmanEstimator::new(p, 0.5, k, (0.0, 0.0), -1.0),
        Err(KalmanError::Parameter { name: "lag", .. })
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
    assert_eq!(e.save_state(), before);
}
