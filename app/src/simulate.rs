//! A simulated recorded pass: what the `field` case and the wheel's
//! `simulate_pass` ride, a truth finer than the sensor sampled by a sensor
//! model the estimators do not share.

use driveby_core::profile::road::Profile;
use driveby_core::vehicle::sensors::{Sensors, SpeedProfile, Truth};
use driveby_core::HalfCarParams;

use crate::recorded::Pass;
use crate::Error;

/// A simulated recorded pass: the field case's truth (the half-car at
/// `substeps` internal steps per sensor period, from rest in static
/// equilibrium) sampled by `sensors`, and the true profile under each axle
/// at every sample.
#[derive(Debug, Clone)]
pub struct Simulated {
    /// What the estimators see (positions measured, not integrated).
    pub pass: Pass,
    /// The true profile under the front and the rear axle, m.
    pub y_true: Vec<(f64, f64)>,
}

/// Simulates the pass of `params` over `profile` from `x.0` to `x.1` (front
/// axle, m) at `speed`, sampled every `dt` s. The `field` case and the
/// Python module both make their passes here.
pub fn simulate_pass(
    params: HalfCarParams,
    profile: &Profile,
    speed: &SpeedProfile,
    x: (f64, f64),
    dt: f64,
    substeps: usize,
    sensors: &Sensors,
) -> Result<Simulated, Error> {
    let (x_start, x_end) = x;
    let duration = (time_to(speed, x_end - x_start)? / dt).floor() * dt;
    let truth = Truth {
        params,
        profile,
        speed,
        x_start,
        duration,
        dt,
        substeps,
    }
    .run()
    .map_err(|e| Error::Input(format!("field truth: {e}")))?;
    let m = sensors
        .measure(&truth, dt)
        .map_err(|e| Error::Input(format!("field sensors: {e}")))?;
    let speeds: Vec<f64> = m.t.iter().map(|t| speed.speed(*t)).collect();
    let pass = Pass {
        dt,
        t: m.t,
        x_front: m.x_front,
        speed: speeds,
        acc_s: m.acc_s,
        pitch_rate: m.pitch_rate,
        position_from_speed: false,
        timing: Default::default(),
    };
    Ok(Simulated {
        pass,
        y_true: m.y_true,
    })
}

/// The time at which a vehicle at speed `speed` has travelled `distance`;
/// an error if it never does (a speed profile that ends standing).
pub fn time_to(speed: &SpeedProfile, distance: f64) -> Result<f64, Error> {
    let mut hi = 1.0;
    while speed.distance(hi) < distance {
        hi *= 2.0;
        if hi > 1e9 {
            return Err(Error::Setting {
                name: "speed_profile",
                message: format!(
                    "never takes the vehicle the case's {distance} m (it ends standing)"
                ),
            });
        }
    }
    let mut lo = 0.0;
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if speed.distance(mid) < distance {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}
