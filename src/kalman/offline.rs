//! The filter and RTS smoother over a whole recorded pass.

use super::*;

/// The offline result at every time point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smoothed {
    /// Filtered (causal) profile (y_1, y_2), m.
    pub filtered: (f64, f64),
    /// RTS-smoothed profile (y_1, y_2), m.
    pub smoothed: (f64, f64),
    /// Posterior standard deviation of the smoothed profile (y_1, y_2), m:
    /// the level of a profile is not observable, so the prior's freedom on
    /// it dominates.
    pub smoothed_std: (f64, f64),
}

/// The Kalman filter and RTS smoother over whole sample series at time
/// points `t` (`t[0]` is the start, where the car rests on the unknown
/// initial profile of mean `y_start`), at the constant `kalman.speed`.
pub fn smooth_profile(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    t: &[f64],
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: (f64, f64),
) -> Result<Vec<Smoothed>, KalmanError> {
    kalman.validate()?;
    let x: Vec<f64> = t.iter().map(|t| t * kalman.speed).collect();
    smooth_profile_pass(params, gamma, kalman, t, &x, acc_s, pitch_rate, y_start)
}

/// [`smooth_profile`] at any speed: `x_front` is the front axle's position
/// at each time point (strictly increasing); the profile's increment
/// variance is per metre travelled between them.
#[allow(clippy::too_many_arguments)]
pub fn smooth_profile_pass(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    t: &[f64],
    x_front: &[f64],
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: (f64, f64),
) -> Result<Vec<Smoothed>, KalmanError> {
    for (what, got) in [
        ("acc_s", acc_s.len()),
        ("pitch_rate", pitch_rate.len()),
        ("x_front", x_front.len()),
    ] {
        if got != t.len() {
            return Err(HalfCarError::SampleCount {
                what,
                expected: t.len(),
                got,
            }
            .into());
        }
    }
    let mut model = Model::new(params, gamma, kalman)?;
    if t.is_empty() {
        return Ok(Vec::new());
    }
    let (x, p) = model.prior(y_start)?;
    let mut current = Filtered { x, p };
    let mut filtered = vec![(x[8], x[9])];
    let mut maps = Vec::with_capacity(t.len());
    // P_f(k) and P_p(k + 1), for the smoothed covariance
    // P_s(k) = P_f(k) + G_k (P_s(k + 1) − P_p(k + 1)) G_kᵀ.
    let mut covariances = vec![(current.p, Cov::zeros())];
    for k in 1..t.len() {
        let distance = x_front[k] - x_front[k - 1];
        if !(distance.is_finite() && distance > 0.0) {
            return Err(KalmanError::Position {
                index: k,
                value: x_front[k],
                previous: x_front[k - 1],
            });
        }
        let (next, map, p_pred) = filter_step(
            &mut model,
            &current,
            t[k] - t[k - 1],
            distance,
            acc_s[k],
            pitch_rate[k],
            true,
        )?;
        filtered.push((next.x[8], next.x[9]));
        covariances[k - 1].1 = p_pred;
        covariances.push((next.p, Cov::zeros()));
        maps.push(map.expect("filter_step makes the map when asked"));
        current = next;
    }
    let mut out = vec![
        Smoothed {
            filtered: (0.0, 0.0),
            smoothed: (0.0, 0.0),
            smoothed_std: (0.0, 0.0),
        };
        t.len()
    ];
    let mut z = current.x;
    let mut p_s = current.p;
    for k in (0..t.len()).rev() {
        if k < t.len() - 1 {
            z = maps[k].apply(&z);
            let (p_f, p_pred) = &covariances[k];
            let g = &maps[k].g;
            p_s = symmetric(p_f + g * (p_s - p_pred) * g.transpose());
        }
        out[k] = Smoothed {
            filtered: filtered[k],
            smoothed: (z[8], z[9]),
            smoothed_std: (p_s[(8, 8)].max(0.0).sqrt(), p_s[(9, 9)].max(0.0).sqrt()),
        };
    }
    Ok(out)
}
