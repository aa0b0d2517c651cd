//! The filter and RTS smoother over a whole recorded pass.

use super::*;

/// The offline result at every time point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smoothed {
    /// Filtered (causal) profile (y_1, y_2), m.
    pub filtered: (f64, f64),
    /// RTS-smoothed profile (y_1, y_2), m.
    pub smoothed: (f64, f64),
    /// Posterior standard deviation of the smoothed profile (y_1, y_2), m,
    /// when asked for: the level of a profile is not observable, so the
    /// prior's freedom on it dominates.
    pub smoothed_std: Option<(f64, f64)>,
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
    smooth_profile_pass(
        params, gamma, kalman, t, &x, acc_s, pitch_rate, y_start, false,
    )
}

/// [`smooth_profile`] at any speed: `x_front` is the front axle's position
/// at each time point (non-decreasing: where the car stands, the profile
/// under it takes no increment while the ride goes on); the profile's increment
/// variance is per metre travelled between them. With `with_std`, also the
/// smoothed covariance (about triples the cost: three more 12 × 12
/// products a step, and two covariances a step kept).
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
    with_std: bool,
) -> Result<Vec<Smoothed>, KalmanError> {
    HalfCarError::check_counts(
        t.len(),
        &[
            ("acc_s", acc_s.len()),
            ("pitch_rate", pitch_rate.len()),
            ("x_front", x_front.len()),
        ],
    )?;
    let mut model = Model::new(params, gamma, kalman)?;
    if t.is_empty() {
        return Ok(Vec::new());
    }
    // The entry's speed: of the first step (the constant speed's for one sample).
    let speed0 = if t.len() > 1 && t[1] > t[0] {
        (x_front[1] - x_front[0]) / (t[1] - t[0])
    } else {
        kalman.speed
    };
    let (x, p) = model.prior(y_start, speed0)?;
    let mut current = Filtered { x, p };
    let mut filtered = vec![(x[8], x[9])];
    let mut maps = Vec::with_capacity(t.len());
    // P_f(k) and P_p(k + 1), for the smoothed covariance
    // P_s(k) = P_f(k) + G_k (P_s(k + 1) − P_p(k + 1)) G_kᵀ.
    let mut covariances = Vec::new();
    if with_std {
        covariances.push((current.p, Cov::zeros()));
    }
    for k in 1..t.len() {
        let distance = x_front[k] - x_front[k - 1];
        if !(distance.is_finite() && distance >= 0.0) {
            return Err(KalmanError::Position {
                index: k,
                value: x_front[k],
                previous: x_front[k - 1],
            });
        }
        let Step {
            filtered: next,
            map,
            p_pred,
            ..
        } = filter_step(
            &mut model,
            &current,
            t[k] - t[k - 1],
            distance,
            acc_s[k],
            pitch_rate[k],
            true,
        )?;
        filtered.push((next.x[8], next.x[9]));
        if with_std {
            covariances[k - 1].1 = p_pred;
            covariances.push((next.p, Cov::zeros()));
        }
        maps.push(map.expect("filter_step makes the map when asked"));
        current = next;
    }
    let mut out = vec![
        Smoothed {
            filtered: (0.0, 0.0),
            smoothed: (0.0, 0.0),
            smoothed_std: None,
        };
        t.len()
    ];
    let mut z = current.x;
    let mut p_s = current.p;
    for k in (0..t.len()).rev() {
        if k < t.len() - 1 {
            z = maps[k].apply(&z);
            if with_std {
                let (p_f, p_pred) = &covariances[k];
                let g = &maps[k].g;
                p_s = symmetric(p_f + g * (p_s - p_pred) * g.transpose());
            }
        }
        out[k] = Smoothed {
            filtered: filtered[k],
            smoothed: (z[8], z[9]),
            smoothed_std: with_std
                .then(|| (p_s[(8, 8)].max(0.0).sqrt(), p_s[(9, 9)].max(0.0).sqrt())),
        };
    }
    Ok(out)
}
