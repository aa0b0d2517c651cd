//! What a wrong vehicle costs: the 1–30 m band error of each estimator
//! when it assumes one Table 1 parameter off by a fraction while the
//! vehicle that made the data has them all exact. The data come from the
//! finer truth (20 internal steps per 1 ms sample) through the sensor
//! model, as in the field tests, on the road vehicle over an ISO 8608
//! class A road at 20 m/s.

use driveby_core::estimate::inverse::estimate_profile;
use driveby_core::estimate::kalman::{
    smooth_profile_pass, smooth_rigid_pass, KalmanParams, RigidOptions, RigidPass,
};
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::vehicle::halfcar::HalfCarParams;
use driveby_core::vehicle::sensors::{Measured, Sensor, Sensors, SpeedProfile, Truth};
use serde::Serialize;

use crate::Error;

const DT: f64 = 1e-3;

/// The estimators compared.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Estimator {
    /// The paper's direct inverse, its output averaged over two samples
    /// (which removes the half-sampling-rate sawtooth that finer-truth data
    /// excite in it).
    Direct,
    /// The per-axle Kalman filter and smoother.
    Kalman,
    /// The joint rigid-road smoother (one profile under both axles).
    Joint,
}

impl Estimator {
    /// All three.
    pub const ALL: [Estimator; 3] = [Estimator::Direct, Estimator::Kalman, Estimator::Joint];

    /// The name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Estimator::Direct => "direct",
            Estimator::Kalman => "kalman",
            Estimator::Joint => "joint",
        }
    }
}

/// One recorded pass and the road under it.
pub struct Pass {
    /// The road.
    pub road: Profile,
    /// What the sensors gave.
    pub measured: Measured,
    /// The sensor noise (standard deviations), 0 for none.
    pub noise: (f64, f64),
}

/// A pass of `duration` s of the Table 1 road vehicle over a class A road,
/// with sensor noise `noise` (seeded).
pub fn pass(duration: f64, noise: (f64, f64)) -> Result<Pass, Error> {
    let params = HalfCarParams::ROAD;
    let road = RoadSpec {
        length: params.wheelbase() + 1.0 + 20.0 * duration + 10.0,
        ..RoadSpec::default()
    }
    .generate()
    .map_err(|e| Error::Input(e.to_string()))?;
    let speed = SpeedProfile::constant(20.0).map_err(|e| Error::Input(e.to_string()))?;
    let truth = Truth {
        params,
        profile: &road,
        speed: &speed,
        x_start: params.wheelbase() + 1.0,
        duration,
        dt: DT,
        substeps: 20,
    }
    .run()
    .map_err(|e| Error::Input(e.to_string()))?;
    let sensor = |noise| Sensor {
        noise,
        ..Sensor::default()
    };
    let measured = Sensors {
        acc: sensor(noise.0),
        pitch_rate: sensor(noise.1),
        seed: 21,
    }
    .measure(&truth, DT)
    .map_err(|e| Error::Input(e.to_string()))?;
    Ok(Pass {
        road,
        measured,
        noise,
    })
}

/// Table 1's road vehicle with parameter `index` (in [`HalfCarParams::named`]
/// order) scaled by 1 + `error`.
pub fn perturbed(index: usize, error: f64) -> HalfCarParams {
    let mut v = HalfCarParams::ROAD.named().map(|(_, v)| v);
    v[index] *= 1.0 + error;
    HalfCarParams::from_array(v)
}

/// Band error (% of the road's band RMS) of `estimator` assuming `assumed`.
pub fn band_error_percent(
    p: &Pass,
    estimator: Estimator,
    assumed: HalfCarParams,
) -> Result<f64, Error> {
    let m = &p.measured;
    let fail = |e: String| Error::Input(format!("sensitivity: {e}"));
    let kalman = KalmanParams {
        noise_acc: p.noise.0.max(1e-4),
        noise_pitch_rate: p.noise.1.max(1e-6),
        ..KalmanParams::default()
    };
    let (x, y): (Vec<f64>, Vec<f64>) = match estimator {
        Estimator::Direct => {
            let e = estimate_profile(assumed, 0.5, &m.t, &m.acc_s, &m.pitch_rate, m.y_true[0])
                .map_err(|e| fail(e.to_string()))?;
            let mid =
                |v: &[f64]| -> Vec<f64> { v.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect() };
            let ys: Vec<f64> = e.iter().map(|a| a.0).collect();
            (mid(&m.x_front), mid(&ys))
        }
        Estimator::Kalman => {
            let e = smooth_profile_pass(
                assumed,
                0.5,
                kalman,
                &m.t,
                &m.x_front,
                &m.acc_s,
                &m.pitch_rate,
                (0.0, 0.0),
                false,
            )
            .map_err(|e| fail(e.to_string()))?;
            (m.x_front.clone(), e.iter().map(|s| s.smoothed.0).collect())
        }
        Estimator::Joint => {
            let rp = RigidPass {
                dt: DT,
                x_front: &m.x_front,
                acc_s: &m.acc_s,
                pitch_rate: &m.pitch_rate,
            };
            let e = smooth_rigid_pass(assumed, 0.5, kalman, &rp, 0.0, RigidOptions::default())
                .map_err(|e| fail(e.to_string()))?;
            (m.x_front.clone(), e.axles.iter().map(|a| a.0).collect())
        }
    };
    let truth: Vec<f64> = x
        .iter()
        .map(|x| p.road.elevation(*x))
        .collect::<Result<_, _>>()
        .map_err(|e| fail(e.to_string()))?;
    let (e, t) = band_error(&x, &y, &truth, 0.02, BAND).map_err(|e| fail(e.to_string()))?;
    Ok(100.0 * e / t)
}
