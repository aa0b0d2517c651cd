//! What a co-simulation gives: one sample per communication point, and the
//! errors of the calculated profile over a run.

use std::time::Duration;

use serde::Serialize;

/// The state of the co-simulation at one communication point.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Axle positions, m.
    pub x: [f64; 2],
    /// True profile under each axle (road, or rail displacement), m.
    pub y_true: [f64; 2],
    /// Profile calculated by the estimator, m (kalman: the offline smoother's).
    pub y_est: [f64; 2],
    /// The estimator FMU's y_1, y_2 at this point (kalman: the filter's).
    pub y_filter: [f64; 2],
    /// kalman: the FMU's fixed-lag smoothed profile for this point.
    pub y_lagged: Option<[f64; 2]>,
    /// 'Measured' bounce acceleration (with the added noise), m/s².
    pub acc_s: f64,
    /// 'Measured' pitch rate (with the added noise), rad/s.
    pub pitch_rate: f64,
    /// Wheel forces on the surface, N.
    pub force: [f64; 2],
    /// u_s, θ_s, u_u1, u_u2 of the HalfCar FMU.
    pub vehicle: [f64; 4],
    /// Coupling passes at this point (1 for road runs).
    pub passes: usize,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Run {
    /// One sample per communication point, the start included.
    pub samples: Vec<Sample>,
    /// Wall time of the co-simulation loop.
    pub wall: Duration,
}

impl Run {
    /// Largest |y_est − y_true| under each axle, m.
    pub fn max_error(&self) -> [f64; 2] {
        let mut e = [0.0f64; 2];
        for s in &self.samples {
            for (i, ei) in e.iter_mut().enumerate() {
                *ei = ei.max((s.y_est[i] - s.y_true[i]).abs());
            }
        }
        e
    }

    /// RMS of y_est − y_true under each axle, m.
    pub fn rms_error(&self) -> [f64; 2] {
        let n = self.samples.len().max(1) as f64;
        let mut e = [0.0; 2];
        for s in &self.samples {
            for (i, ei) in e.iter_mut().enumerate() {
                *ei += (s.y_est[i] - s.y_true[i]).powi(2);
            }
        }
        e.map(|x| (x / n).sqrt())
    }
}
