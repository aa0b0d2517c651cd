//! Calibration without a survey: on a rigid road both axles ride one
//! profile, so the per-axle estimates must agree a wheelbase apart.
//!
//! For a trial vehicle, the per-axle Kalman smoother (which lets the two
//! profiles differ) estimates the profile under each axle; the mismatch
//! is the front estimate minus the rear one at the same x, in the 1–30 m
//! band. With the true vehicle it is estimation noise only; a wrong one
//! distorts each axle's estimate differently. Levenberg–Marquardt on the
//! band-passed mismatch, with forward-difference derivatives (each
//! evaluation is a smoother run; exact sensitivities of a smoother are
//! not worth their code here), finds the vehicle that makes the axles
//! agree. What this determines is measured, not assumed: the result holds
//! the eigen-combinations of the mismatch's curvature, and the tests
//! compare the recovered parameters with the truth. They find the body's
//! parameters and not the wheels': the criterion is biased, since a wrong
//! vehicle can smooth the two estimates into closer agreement than the
//! true one gives.
//!
//! The common scale of the masses, stiffnesses and dampings is free here
//! as in [`crate::identify::calibrate`]: one of them is held.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::estimate::kalman::{smooth_profile_pass, KalmanParams, RigidPass};
use crate::identify::calibrate::{
    eigen_combinations, free_parameters, params_at, CalibrateError, Combination, ParameterEstimate,
};
use crate::numerics::invalid::Invalid;
use crate::numerics::lm::Damping;
use crate::signal::band::{band_pass, resample, BAND};
use crate::vehicle::halfcar::HalfCarParams;

/// How the survey-free calibration runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConsistencyOptions {
    /// Table 1 names held at the start values (as for [`crate::identify::calibrate`]).
    pub fixed: Vec<String>,
    /// The per-axle smoother's statistical model (noise, profile prior).
    pub kalman: KalmanParams,
    /// Most Levenberg–Marquardt iterations.
    pub max_iterations: usize,
    /// Spacing of the mismatch's grid, m.
    pub dx: f64,
}

impl Default for ConsistencyOptions {
    fn default() -> Self {
        Self {
            fixed: vec!["m_s".into()],
            kalman: KalmanParams::default(),
            max_iterations: 30,
            dx: 0.05,
        }
    }
}

/// The vehicle that makes the axles agree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Consistency {
    /// The parameters found.
    #[serde(skip)]
    pub params: HalfCarParams,
    /// Every Table 1 parameter: start, value; `std_error` from the
    /// mismatch's curvature with one independent sample per half of the
    /// band's shortest wave (an approximation: the band-passed mismatch
    /// is correlated over that length).
    pub parameters: Vec<ParameterEstimate>,
    /// Band RMS of the mismatch with the start vehicle, m.
    pub mismatch_start: f64,
    /// And with the one found, m.
    pub mismatch: f64,
    /// The combinations, least determined first (same approximation).
    pub combinations: Vec<Combination>,
    /// Iterations.
    pub iterations: usize,
}

/// Finds the vehicle whose front and rear profile estimates of `pass`
/// (at times `t`) agree a wheelbase apart, from `start`.
pub fn calibrate_without_survey(
    start: HalfCarParams,
    t: &[f64],
    pass: &RigidPass,
    options: &ConsistencyOptions,
) -> Result<Consistency, CalibrateError> {
    start.validate()?;
    let free = free_parameters(&options.fixed)?;
    let wheelbase = start.wheelbase();
    let n = pass.x_front.len();
    let span =
        pass.x_front.last().copied().unwrap_or(0.0) - pass.x_front.first().copied().unwrap_or(0.0);
    if n < 1000 {
        return Err(CalibrateError::TooFewSamples { got: n, need: 1000 });
    }
    // The mismatch is band-passed: the stretch both axles rode must hold
    // the band's longest wave with room for the filter's ends.
    if span.is_nan() || span < wheelbase + 4.0 * BAND.1 / 3.0 {
        return Err(CalibrateError::Option(Invalid {
            name: "pass length (m)",
            value: span,
            rule: "at least the wheelbase + 40 m, for the 1-30 m band",
        }));
    }
    let mismatch = |theta: &[f64]| -> Option<DVector<f64>> {
        let params = params_at(start, &free, theta).ok()?;
        mismatch_of(params, t, pass, options).ok()
    };
    let mut theta: Vec<f64> = free.iter().map(|&i| start.named()[i].1.ln()).collect();
    let mut r = mismatch(&theta).ok_or(CalibrateError::NotConverged {
        iterations: 0,
        weakest: "the start vehicle's smoother failed".into(),
    })?;
    let mismatch_start = rms(&r);
    let mut damping = Damping::new(1e-2, 1e8);
    let mut iterations = 0;
    let h = 1e-4;
    let jacobian = |theta: &[f64], r: &DVector<f64>| -> Option<DMatrix<f64>> {
        let mut jac = DMatrix::zeros(r.len(), theta.len());
        for j in 0..theta.len() {
            let mut t2 = theta.to_vec();
            t2[j] += h;
            let r2 = mismatch(&t2)?;
            jac.set_column(j, &((r2 - r) / h));
        }
        Some(jac)
    };
    let mut jac = jacobian(&theta, &r).ok_or(CalibrateError::NotConverged {
        iterations: 0,
        weakest: "a derivative's smoother failed".into(),
    })?;
    loop {
        let cost = r.norm_squared();
        let jtj = jac.transpose() * &jac;
        let jtr = jac.transpose() * &r;
        iterations += 1;
        let step = damping.step(&jtj, &jtr).map(|s| -s);
        let trial = step.as_ref().map(|s| {
            theta
                .iter()
                .zip(s.iter())
                .map(|(a, b)| a + b)
                .collect::<Vec<f64>>()
        });
        let better = trial
            .as_ref()
            .and_then(|t| mismatch(t).map(|r2| (t.clone(), r2)))
            .filter(|(_, r2)| r2.norm_squared() < cost);
        match better {
            Some((t2, r2)) => {
                let gain = (cost - r2.norm_squared()) / cost;
                theta = t2;
                r = r2;
                damping.accept();
                if gain < 1e-6 {
                    break;
                }
                jac = jacobian(&theta, &r).ok_or(CalibrateError::NotConverged {
                    iterations,
                    weakest: "a derivative's smoother failed".into(),
                })?;
            }
            None if damping.exhausted() => break,
            None => damping.reject(),
        }
        if iterations >= options.max_iterations {
            break;
        }
    }
    let params = params_at(start, &free, &theta)?;
    // The band-passed mismatch is correlated over about half the band's
    // shortest wave: count one independent value per that length, each of
    // the residuals' variance RSS/N: information = JᵀJ N_eff / RSS.
    let independent = (r.len() as f64 * options.dx / (0.5 * BAND.0)).max(1.0);
    let info = jac.transpose() * &jac * (independent / r.norm_squared().max(1e-300));
    let cov = info.clone().try_inverse();
    let named = params.named();
    let start_named = start.named();
    let parameters = (0..12)
        .map(|i| {
            let col = free.iter().position(|&f| f == i);
            let std_error = match (&cov, col) {
                (Some(c), Some(j)) => named[i].1 * c[(j, j)].max(0.0).sqrt(),
                _ => 0.0,
            };
            ParameterEstimate {
                name: named[i].0,
                start: start_named[i].1,
                value: named[i].1,
                std_error,
                free: col.is_some(),
            }
        })
        .collect();
    Ok(Consistency {
        params,
        parameters,
        mismatch_start,
        mismatch: rms(&r),
        combinations: eigen_combinations(&info, &free),
        iterations,
    })
}

fn rms(r: &DVector<f64>) -> f64 {
    (r.norm_squared() / r.len().max(1) as f64).sqrt()
}

/// Front minus rear estimate at the same x, band-passed, on a grid of
/// `options.dx` over the stretch both axles rode.
fn mismatch_of(
    params: HalfCarParams,
    t: &[f64],
    pass: &RigidPass,
    options: &ConsistencyOptions,
) -> Result<DVector<f64>, CalibrateError> {
    let s = smooth_profile_pass(
        params,
        0.5,
        options.kalman,
        t,
        pass.x_front,
        pass.acc_s,
        pass.pitch_rate,
        (0.0, 0.0),
        false,
    )
    .map_err(|e| CalibrateError::NotConverged {
        iterations: 0,
        weakest: e.to_string(),
    })?;
    let wheelbase = params.wheelbase();
    let x1 = pass.x_front;
    let x2: Vec<f64> = x1.iter().map(|x| x - wheelbase).collect();
    let y1: Vec<f64> = s.iter().map(|v| v.smoothed.0).collect();
    let y2: Vec<f64> = s.iter().map(|v| v.smoothed.1).collect();
    let front = resample(x1, &y1, options.dx).map_err(|_| CalibrateError::TooFewSamples {
        got: x1.len(),
        need: 4,
    })?;
    let rear = resample(&x2, &y2, options.dx).map_err(|_| CalibrateError::TooFewSamples {
        got: x1.len(),
        need: 4,
    })?;
    // Front grid starts at x1[0], rear at x1[0] − wheelbase: shift the rear
    // by the whole grid steps of the wheelbase, the rest by interpolation.
    let shift = wheelbase / options.dx;
    let whole = shift.floor() as usize;
    let frac = shift - whole as f64;
    let m = front.len().min(rear.len().saturating_sub(whole + 1));
    let d: Vec<f64> = (0..m)
        .map(|i| {
            let j = i + whole;
            front[i] - (rear[j] + frac * (rear[j + 1] - rear[j]))
        })
        .collect();
    let b =
        band_pass(&d, options.dx, BAND.0, BAND.1).map_err(|_| CalibrateError::TooFewSamples {
            got: d.len(),
            need: 4,
        })?;
    Ok(DVector::from_vec(b))
}
