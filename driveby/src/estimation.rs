//! How the profile is calculated from the 'measured' signals: the sensor
//! noise added to them, the ProfileEstimator's method, and the report of
//! the error in the 1–30 m band.
//!
//! `direct` and `damped` take the estimator FMU's outputs as they come.
//! `kalman` runs the FMU with its fixed-lag smoother, and takes the pass's
//! profile from the core's offline RTS smoother over the same samples (a
//! fixed lag leaves the last `lag` seconds of a pass unsmoothed); the
//! report says how far the FMU's fixed-lag outputs are from it. On a road
//! the pass is then smoothed once more with the core's joint rigid-road
//! smoother, which knows the rear axle rides the front one's profile a
//! wheelbase later, and that is the pass's profile.

use driveby_core::signal::band::{band_error, BAND};

use driveby_core::estimate::kalman::{
    smooth_profile_pass, smooth_rigid_pass, KalmanParams, RigidOptions, RigidPass,
};
use driveby_core::numerics::random::white_noise;
use driveby_core::HalfCarParams;
use serde::Serialize;

use driveby_app::estimate::{Method, KALMAN_GAMMA, KALMAN_Y_START};

use crate::fmu::Unit;
use crate::run::{Run, Sample};
use crate::Error;

/// The estimation options of a run.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Estimation {
    /// Method.
    pub method: Method,
    /// Standard deviation of the white noise added to the bounce acceleration, m/s².
    pub noise_acc: f64,
    /// Standard deviation of the white noise added to the pitch rate, rad/s.
    pub noise_pitch_rate: f64,
    /// Seed of the noise.
    pub seed: u64,
    /// Lag of the FMU's fixed-lag smoother, s (kalman).
    pub lag: f64,
    /// G_d(n0) of the profile prior, m³ (kalman; None: the case's default).
    pub prior_gd_n0: Option<f64>,
    /// γ of the damped direct method.
    pub damped_gamma: f64,
}

impl Default for Estimation {
    fn default() -> Self {
        Self {
            method: Method::Direct,
            noise_acc: 0.0,
            noise_pitch_rate: 0.0,
            seed: 1,
            lag: 2.0,
            prior_gd_n0: None,
            damped_gamma: 0.6,
        }
    }
}

/// The noise standard deviations the filter assumes when none is added:
/// it needs some, and these are far below any sensor.
const NOISE_FLOOR: (f64, f64) = (1e-6, 1e-8);

impl Estimation {
    /// Checks the options.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("noise-acc", self.noise_acc),
            ("noise-pitch-rate", self.noise_pitch_rate),
            ("lag", self.lag),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Input(format!(
                    "--{name} must be finite and >= 0, got {v}"
                )));
            }
        }
        if let Some(g) = self.prior_gd_n0 {
            if !(g.is_finite() && g > 0.0) {
                return Err(Error::Input(format!(
                    "--prior-gd must be finite and > 0, got {g}"
                )));
            }
        }
        if !(self.damped_gamma.is_finite() && self.damped_gamma > 0.5 && self.damped_gamma <= 1.0) {
            return Err(Error::Input(format!(
                "--damped-gamma must be in (0.5, 1], got {}",
                self.damped_gamma
            )));
        }
        Ok(())
    }

    /// The filter's model: the added noise (or the floor), and the prior.
    pub fn kalman_params(&self, speed: f64, default_prior: f64) -> KalmanParams {
        KalmanParams {
            noise_acc: self.noise_acc.max(NOISE_FLOOR.0),
            noise_pitch_rate: self.noise_pitch_rate.max(NOISE_FLOOR.1),
            prior_gd_n0: self.prior_gd_n0.unwrap_or(default_prior),
            speed,
            ..KalmanParams::default()
        }
    }

    /// Seeded sensor noise for `n` points: (bounce acceleration, pitch
    /// rate). The start (the static rest) is taken as known.
    pub fn noise(&self, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut acc = white_noise(
            self.seed.wrapping_mul(2).wrapping_add(101),
            self.noise_acc,
            n,
        );
        let mut rate = white_noise(
            self.seed.wrapping_mul(2).wrapping_add(102),
            self.noise_pitch_rate,
            n,
        );
        if n > 0 {
            acc[0] = 0.0;
            rate[0] = 0.0;
        }
        (acc, rate)
    }

    /// Sets up the ProfileEstimator for the method. The direct methods
    /// start from the true profile at the start, as the paper does; the
    /// filter does not know it.
    pub fn configure(
        &self,
        est: &mut Unit,
        y_start: [f64; 2],
        speed: f64,
        default_prior: f64,
    ) -> Result<(), Error> {
        match self.method {
            Method::Direct | Method::Damped => {
                est.set(&[("y_1_start", y_start[0]), ("y_2_start", y_start[1])])?;
                if self.method == Method::Damped {
                    est.set(&[("gamma", self.damped_gamma)])?;
                }
            }
            Method::Kalman => {
                let k = self.kalman_params(speed, default_prior);
                est.set_i64("method", 2)?;
                est.set(&[
                    ("noise_acc", k.noise_acc),
                    ("noise_pitch_rate", k.noise_pitch_rate),
                    ("prior_Gd_n0", k.prior_gd_n0),
                    ("lag", self.lag),
                    ("gamma", KALMAN_GAMMA),
                    ("y_1_start", KALMAN_Y_START[0]),
                    ("y_2_start", KALMAN_Y_START[1]),
                ])?;
            }
        }
        Ok(())
    }
}

/// The estimator's outputs the master reads at each point.
pub const OUTPUTS: [&str; 5] = ["y_1", "y_2", "y_1_smooth", "y_2_smooth", "t_smooth"];

/// The estimation part of a run's report.
#[derive(Debug, Clone, Serialize)]
pub struct EstimationReport {
    /// The options.
    #[serde(flatten)]
    pub options: Estimation,
    /// The wavelength band of the errors below, m.
    pub band_m: (f64, f64),
    /// RMS of the calculated − true profile in the band, per axle, m.
    pub band_error_m: [f64; 2],
    /// RMS of the true profile in the band, per axle, m.
    pub band_rms_m: [f64; 2],
    /// The band error relative to the band RMS, per axle, %.
    pub band_error_percent: [f64; 2],
    /// kalman: the FMU's fixed-lag outputs against the offline smoother,
    /// band RMS of the difference over the points they cover, % of band_rms.
    pub fixed_lag_vs_offline_percent: Option<[f64; 2]>,
    /// kalman on a road: the band error of the per-axle smoother, which
    /// does not use the rear axle's delay, %.
    pub per_axle_band_error_percent: Option<[f64; 2]>,
}

/// Completes a run's profile from what the estimator FMU gave (`raw`, the
/// [`OUTPUTS`] at each point): kept as it is for the direct methods, the
/// offline smoother's (on a road the joint one) for kalman; and reports the band
/// errors. `rigid` says the two axles ride one profile (a road).
pub fn finish(
    run: &mut Run,
    raw: &[[f64; 5]],
    e: &Estimation,
    params: HalfCarParams,
    speed: f64,
    default_prior: f64,
    rigid: bool,
) -> Result<EstimationReport, Error> {
    let n = run.samples.len();
    let dt = if n > 1 {
        run.samples[1].t - run.samples[0].t
    } else {
        1.0
    };
    let mut lag_percent = None;
    let mut per_axle = None;
    if e.method == Method::Kalman {
        // The fixed-lag value of point j arrives when t_smooth = t_j.
        let t0 = run.samples[0].t;
        for r in raw {
            let j = ((r[4] - t0) / dt).round();
            if j >= 0.0 && (j as usize) < n {
                run.samples[j as usize].y_lagged = Some([r[2], r[3]]);
            }
        }
        let k = e.kalman_params(speed, default_prior);
        let t: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
        // The front axle's positions as HalfCar reported them: the speed
        // may vary.
        let x_front: Vec<f64> = run.samples.iter().map(|s| s.x[0]).collect();
        let acc: Vec<f64> = run.samples.iter().map(|s| s.acc_s).collect();
        let rate: Vec<f64> = run.samples.iter().map(|s| s.pitch_rate).collect();
        let y0 = (KALMAN_Y_START[0], KALMAN_Y_START[1]);
        let smoothed = smooth_profile_pass(
            params,
            KALMAN_GAMMA,
            k,
            &t,
            &x_front,
            &acc,
            &rate,
            y0,
            false,
        )
        .map_err(|err| Error::Input(format!("kalman smoother: {err}")))?;
        for (s, p) in run.samples.iter_mut().zip(&smoothed) {
            s.y_est = [p.smoothed.0, p.smoothed.1];
        }
        let covered = run
            .samples
            .iter()
            .take_while(|s| s.y_lagged.is_some())
            .count();
        let (_, truth) = band_errors(run, |s| s.y_est)?;
        if covered >= 8 {
            let sub = Run {
                samples: run.samples[..covered].to_vec(),
                wall: run.wall,
            };
            let (d, _) =
                band_errors_against(&sub, |s| s.y_lagged.unwrap_or_default(), |s| s.y_est)?;
            lag_percent = Some([100.0 * d[0] / truth[0], 100.0 * d[1] / truth[1]]);
        }
        if rigid {
            let (before, _) = band_errors(run, |s| s.y_est)?;
            per_axle = Some([100.0 * before[0] / truth[0], 100.0 * before[1] / truth[1]]);
            let pass = RigidPass {
                dt,
                x_front: &x_front,
                acc_s: &acc,
                pitch_rate: &rate,
            };
            let joint = smooth_rigid_pass(
                params,
                KALMAN_GAMMA,
                k,
                &pass,
                y0.0,
                RigidOptions::default(),
            )
            .map_err(|err| Error::Input(format!("kalman rigid-road smoother: {err}")))?
            .axles;
            for (s, p) in run.samples.iter_mut().zip(joint) {
                s.y_est = [p.0, p.1];
            }
        }
    }
    let (err, truth) = band_errors(run, |s| s.y_est)?;
    Ok(EstimationReport {
        options: *e,
        band_m: BAND,
        band_error_m: err,
        band_rms_m: truth,
        band_error_percent: [100.0 * err[0] / truth[0], 100.0 * err[1] / truth[1]],
        fixed_lag_vs_offline_percent: lag_percent,
        per_axle_band_error_percent: per_axle,
    })
}

/// Band RMS of `estimate − y_true` and of `y_true`, per axle.
pub fn band_errors(
    run: &Run,
    estimate: impl Fn(&Sample) -> [f64; 2],
) -> Result<([f64; 2], [f64; 2]), Error> {
    band_errors_against(run, estimate, |s| s.y_true)
}

fn band_errors_against(
    run: &Run,
    estimate: impl Fn(&Sample) -> [f64; 2],
    truth: impl Fn(&Sample) -> [f64; 2],
) -> Result<([f64; 2], [f64; 2]), Error> {
    let mut err = [0.0; 2];
    let mut rms = [0.0; 2];
    let s = &run.samples;
    if s.len() < 8 {
        return Err(Error::Input(
            "the pass is too short for band errors (8 points at least)".into(),
        ));
    }
    let dx = (s[s.len() - 1].x[0] - s[0].x[0]) / (s.len() - 1) as f64;
    for a in 0..2 {
        let x: Vec<f64> = s.iter().map(|p| p.x[a]).collect();
        let est: Vec<f64> = s.iter().map(|p| estimate(p)[a]).collect();
        let tru: Vec<f64> = s.iter().map(|p| truth(p)[a]).collect();
        (err[a], rms[a]) = band_error(&x, &est, &tru, dx, BAND)
            .map_err(|e| Error::Input(format!("band error: {e}")))?;
    }
    Ok((err, rms))
}
