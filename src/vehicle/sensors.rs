//! Field data that the estimator's own model did not make: a truth finer
//! than the sensor, and the sensor that samples it.
//!
//! Every estimator inverts the half-car discretised at the sensor's
//! period. Data made by that same discretisation are an inverse crime: the
//! inverse is exact by construction. Here the car rides the profile with
//! [`Truth::substeps`] internal steps per sensor period (Newmark's error
//! falls with the square of the step), at a speed that may vary
//! ([`SpeedProfile`]), and a [`Sensor`] turns that continuous-like truth
//! into samples: point sampling or the mean over the sample interval,
//! white noise, constant and random-walk bias, scale-factor error and
//! quantisation.

use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::numerics::random::SplitMix64;
use crate::profile::road::{Profile, ProfileError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams};

/// Errors of the truth and the sensor model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SensorError {
    /// A parameter broke its rule.
    #[error("{0}")]
    Parameter(Invalid),
    /// The speed profile is malformed.
    #[error("speed profile point {index}: {message}")]
    Speed {
        /// 0-based index of the point.
        index: usize,
        /// What is wrong with it.
        message: String,
    },
    /// The vehicle failed.
    #[error(transparent)]
    Vehicle(#[from] HalfCarError),
    /// The pass leaves the profile.
    #[error(transparent)]
    Profile(#[from] ProfileError),
}

/// A speed that is linear in time between given points and constant
/// before the first and after the last: what a speed log gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedProfile {
    t: Vec<f64>,
    v: Vec<f64>,
}

impl SpeedProfile {
    /// One constant speed, m/s.
    pub fn constant(speed: f64) -> Result<Self, SensorError> {
        Self::new(vec![0.0], vec![speed])
    }

    /// Speeds `v` (m/s, finite and ≥ 0: the car may stand) at times `t`
    /// (s, strictly increasing).
    pub fn new(t: Vec<f64>, v: Vec<f64>) -> Result<Self, SensorError> {
        if t.is_empty() || t.len() != v.len() {
            return Err(SensorError::Speed {
                index: 0,
                message: format!(
                    "{} times and {} speeds: need as many, at least one",
                    t.len(),
                    v.len()
                ),
            });
        }
        for i in 0..t.len() {
            if !(t[i].is_finite() && v[i].is_finite() && v[i] >= 0.0) {
                return Err(SensorError::Speed {
                    index: i,
                    message: format!(
                        "time {} s, speed {} m/s: need finite values and a speed ≥ 0",
                        t[i], v[i]
                    ),
                });
            }
            if i > 0 && t[i] <= t[i - 1] {
                return Err(SensorError::Speed {
                    index: i,
                    message: format!(
                        "time {} s does not increase (previous {} s)",
                        t[i],
                        t[i - 1]
                    ),
                });
            }
        }
        Ok(Self { t, v })
    }

    /// The speed at time `t`, m/s.
    pub fn speed(&self, t: f64) -> f64 {
        let (ts, vs) = (&self.t, &self.v);
        let n = ts.len();
        if t <= ts[0] {
            return vs[0];
        }
        if t >= ts[n - 1] {
            return vs[n - 1];
        }
        let i = ts.partition_point(|&ti| ti <= t) - 1;
        vs[i] + (vs[i + 1] - vs[i]) * (t - ts[i]) / (ts[i + 1] - ts[i])
    }

    /// The distance travelled from time 0 to `t` (exact for the piecewise
    /// linear speed: the trapezoidal rule over its pieces).
    pub fn distance(&self, t: f64) -> f64 {
        self.integral_to(t) - self.integral_to(0.0)
    }

    // ∫ v from t[0] to `t` (negative before t[0]).
    fn integral_to(&self, t: f64) -> f64 {
        let (ts, vs) = (&self.t, &self.v);
        if t <= ts[0] {
            return vs[0] * (t - ts[0]);
        }
        let mut s = 0.0;
        for i in 0..ts.len() {
            let (t0, v0) = (ts[i], vs[i]);
            if i + 1 == ts.len() || t <= ts[i + 1] {
                return s + 0.5 * (v0 + self.speed(t)) * (t - t0);
            }
            s += 0.5 * (v0 + vs[i + 1]) * (ts[i + 1] - t0);
        }
        s
    }
}

/// How the truth is made: the car, the profile it rides, the sensor period
/// and the internal steps per period.
#[derive(Debug, Clone)]
pub struct Truth<'a> {
    /// The vehicle.
    pub params: HalfCarParams,
    /// The rigid profile both axles ride.
    pub profile: &'a Profile,
    /// The speed over time.
    pub speed: &'a SpeedProfile,
    /// Front-axle position at t = 0, m.
    pub x_start: f64,
    /// Length of the pass, s.
    pub duration: f64,
    /// Sensor period, s.
    pub dt: f64,
    /// Internal steps per sensor period (1 is the estimator's own
    /// discretisation: an inverse crime).
    pub substeps: usize,
}

/// The truth at every internal step: times, front-axle positions, the
/// profile under each axle and the body's bounce acceleration and pitch rate.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FinePass {
    /// Time, s.
    pub t: Vec<f64>,
    /// Front-axle position, m.
    pub x_front: Vec<f64>,
    /// Profile under the front and the rear axle, m.
    pub y: Vec<(f64, f64)>,
    /// Bounce acceleration, m/s².
    pub acc_s: Vec<f64>,
    /// Pitch rate, rad/s.
    pub pitch_rate: Vec<f64>,
    /// Internal steps per sensor period.
    pub substeps: usize,
}

impl FinePass {
    /// Every `substeps`-th point: the sensor instants.
    pub fn at_samples<T: Copy>(&self, values: &[T]) -> Vec<T> {
        values.iter().step_by(self.substeps).copied().collect()
    }
}

impl Truth<'_> {
    /// Runs the half-car (Newmark, γ = ½) at `dt / substeps` from rest in
    /// static equilibrium on the profile at the start.
    pub fn run(&self) -> Result<FinePass, SensorError> {
        for (name, value) in [("dt", self.dt), ("duration", self.duration)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SensorError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite and > 0",
                }));
            }
        }
        if !(1..=1000).contains(&self.substeps) {
            return Err(SensorError::Parameter(Invalid {
                name: "substeps",
                value: self.substeps as f64,
                rule: "in 1..=1000",
            }));
        }
        let periods = (self.duration / self.dt + 1e-9).floor() as usize;
        let n = periods * self.substeps + 1;
        if n > 50_000_000 {
            return Err(SensorError::Parameter(Invalid {
                name: "duration",
                value: self.duration,
                rule: "at most 5e7 internal steps long",
            }));
        }
        let h = self.dt / self.substeps as f64;
        let wheelbase = self.params.wheelbase();
        let mut car = HalfCar::new(self.params, 0.5)?;
        let mut pass = FinePass {
            substeps: self.substeps,
            ..FinePass::default()
        };
        for i in 0..n {
            let t = i as f64 * h;
            let x = self.x_start + self.speed.distance(t);
            let y = (
                self.profile.elevation(x)?,
                self.profile.elevation(x - wheelbase)?,
            );
            let state = if i == 0 {
                car.rest_on(y.0, y.1)?;
                *car.state()
            } else {
                car.step(h, y.0, y.1)?
            };
            pass.t.push(t);
            pass.x_front.push(x);
            pass.y.push(y);
            pass.acc_s.push(state.acc_s());
            pass.pitch_rate.push(state.pitch_rate());
        }
        Ok(pass)
    }
}

/// How a sensor turns its continuous input into a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Sampling {
    /// The value at the sample instant.
    #[default]
    Point,
    /// The mean over the sample interval (an integrating ADC, or a
    /// sensor's anti-alias filter at its simplest).
    Average,
}

/// One sensor channel's errors. The sample is
/// q((1 + scale_error) s + bias + b_walk(t) + noise), q the quantiser.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensor {
    /// Point or averaging sampling.
    pub sampling: Sampling,
    /// Standard deviation of the white noise.
    pub noise: f64,
    /// Constant bias.
    pub bias: f64,
    /// Random-walk bias density, per √s (its standard deviation after t
    /// seconds is `bias_walk` √t).
    pub bias_walk: f64,
    /// Relative scale-factor error.
    pub scale_error: f64,
    /// Quantisation step (0: none).
    pub quantum: f64,
}

impl Sensor {
    /// Checks the parameters: finite, noise, walk and quantum ≥ 0, scale
    /// error > −1.
    pub fn validate(&self) -> Result<(), SensorError> {
        for (name, value) in [
            ("noise", self.noise),
            ("bias_walk", self.bias_walk),
            ("quantum", self.quantum),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SensorError::Parameter(Invalid {
                    name,
                    value,
                    rule: "finite and >= 0",
                }));
            }
        }
        if !self.bias.is_finite() {
            return Err(SensorError::Parameter(Invalid {
                name: "bias",
                value: self.bias,
                rule: "finite",
            }));
        }
        if !(self.scale_error.is_finite() && self.scale_error > -1.0) {
            return Err(SensorError::Parameter(Invalid {
                name: "scale_error",
                value: self.scale_error,
                rule: "finite and > -1",
            }));
        }
        Ok(())
    }

    /// Samples the fine series `fine` (internal steps of `substeps` per
    /// sensor period `dt`) at every sensor instant. The noise and the walk
    /// come from a SplitMix64 stream of `seed`.
    pub fn sample(
        &self,
        fine: &[f64],
        substeps: usize,
        dt: f64,
        seed: u64,
    ) -> Result<Vec<f64>, SensorError> {
        self.validate()?;
        let mut rng = SplitMix64(seed);
        let mut walk = 0.0;
        let samples =
            (fine.len().saturating_sub(1)) / substeps.max(1) + usize::from(!fine.is_empty());
        let mut out = Vec::with_capacity(samples);
        for k in 0..samples {
            let i = k * substeps;
            let s = match self.sampling {
                Sampling::Point => fine[i],
                // The trapezoidal mean over (t_k − dt, t_k]; the first
                // sample has no interval before it.
                Sampling::Average if k > 0 => {
                    let piece = &fine[i - substeps..=i];
                    (piece.iter().sum::<f64>() - 0.5 * (piece[0] + piece[substeps]))
                        / substeps as f64
                }
                Sampling::Average => fine[i],
            };
            if k > 0 {
                walk += self.bias_walk * dt.sqrt() * rng.normal();
            }
            let v = (1.0 + self.scale_error) * s + self.bias + walk + self.noise * rng.normal();
            out.push(if self.quantum > 0.0 {
                (v / self.quantum).round() * self.quantum
            } else {
                v
            });
        }
        Ok(out)
    }
}

/// The two channels of the instrumented vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensors {
    /// The bounce accelerometer, m/s².
    pub acc: Sensor,
    /// The pitch gyroscope, rad/s.
    pub pitch_rate: Sensor,
    /// Seed of the noise and the walks (the gyroscope takes `seed + 1`).
    pub seed: u64,
}

/// A recorded pass: what the estimators see.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Measured {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Front-axle position at each sample, m.
    pub x_front: Vec<f64>,
    /// Measured bounce acceleration, m/s².
    pub acc_s: Vec<f64>,
    /// Measured pitch rate, rad/s.
    pub pitch_rate: Vec<f64>,
    /// The true profile under each axle at each sample, m.
    pub y_true: Vec<(f64, f64)>,
}

impl Measured {
    /// The samples at indices `keep` (increasing), as a pass of their own.
    pub fn samples(&self, keep: &[usize]) -> Measured {
        let pick = |v: &[f64]| keep.iter().map(|&k| v[k]).collect();
        Measured {
            t: pick(&self.t),
            x_front: pick(&self.x_front),
            acc_s: pick(&self.acc_s),
            pitch_rate: pick(&self.pitch_rate),
            y_true: keep.iter().map(|&k| self.y_true[k]).collect(),
        }
    }
}

impl Sensors {
    /// The field pass's noisy, biased sensors, the ones every recorded-pass
    /// figure is measured with: white noise of 0.01 m/s² and 1e-4 rad/s,
    /// constant biases of 0.05 m/s² and 5e-4 rad/s.
    pub fn noisy_biased(seed: u64) -> Self {
        let sensor = |noise, bias| Sensor {
            noise,
            bias,
            ..Sensor::default()
        };
        Self {
            acc: sensor(0.01, 0.05),
            pitch_rate: sensor(1e-4, 5e-4),
            seed,
        }
    }

    /// The samples the sensors give of the fine truth, sensor period `dt`.
    pub fn measure(&self, pass: &FinePass, dt: f64) -> Result<Measured, SensorError> {
        let s = pass.substeps;
        Ok(Measured {
            t: pass.at_samples(&pass.t),
            x_front: pass.at_samples(&pass.x_front),
            acc_s: self.acc.sample(&pass.acc_s, s, dt, self.seed)?,
            pitch_rate: self.pitch_rate.sample(
                &pass.pitch_rate,
                s,
                dt,
                self.seed.wrapping_add(1),
            )?,
            y_true: pass.at_samples(&pass.y),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_the_exact_integral_of_a_piecewise_linear_speed() {
        let v = SpeedProfile::new(vec![0.0, 2.0, 4.0], vec![10.0, 20.0, 20.0]).unwrap();
        assert_eq!(v.distance(2.0), 30.0);
        assert_eq!(v.distance(1.0), 0.5 * (10.0 + 15.0));
        assert_eq!(v.distance(5.0), 30.0 + 60.0);
        assert_eq!(v.speed(3.0), 20.0);
        assert!(SpeedProfile::new(vec![0.0, 0.0], vec![1.0, 1.0]).is_err());
        assert!(SpeedProfile::new(vec![0.0], vec![-1.0]).is_err());
        assert!(SpeedProfile::new(vec![0.0], vec![f64::NAN]).is_err());
        // A stop: the distance stands still while the speed is 0.
        let stop = SpeedProfile::new(vec![0.0, 1.0, 3.0, 4.0], vec![2.0, 0.0, 0.0, 2.0]).unwrap();
        assert_eq!(stop.distance(1.0), stop.distance(3.0));
        assert_eq!(stop.distance(4.0), 2.0);
        assert!(SpeedProfile::new(vec![0.0, 1.0], vec![1.0]).is_err());
    }

    #[test]
    fn a_sensor_adds_what_it_is_told() {
        let fine: Vec<f64> = (0..=40).map(|i| i as f64).collect();
        let point = Sensor {
            bias: 0.5,
            scale_error: 0.1,
            ..Sensor::default()
        };
        assert_eq!(
            point.sample(&fine, 10, 0.01, 1).unwrap(),
            vec![0.5, 11.5, 22.5, 33.5, 44.5]
        );
        let avg = Sensor {
            sampling: Sampling::Average,
            ..Sensor::default()
        };
        assert_eq!(
            avg.sample(&fine, 10, 0.01, 1).unwrap(),
            vec![0.0, 5.0, 15.0, 25.0, 35.0]
        );
        let q = Sensor {
            quantum: 4.0,
            ..Sensor::default()
        };
        assert_eq!(
            q.sample(&fine, 10, 0.01, 1).unwrap(),
            vec![0.0, 12.0, 20.0, 32.0, 40.0]
        );
        assert!(Sensor {
            noise: -1.0,
            ..Sensor::default()
        }
        .sample(&fine, 10, 0.01, 1)
        .is_err());
        assert!(Sensor {
            scale_error: -1.0,
            ..Sensor::default()
        }
        .validate()
        .is_err());
    }

    #[test]
    fn noise_and_walk_have_their_standard_deviations() {
        let fine = vec![0.0; 200_001];
        let white = Sensor {
            noise: 0.01,
            ..Sensor::default()
        }
        .sample(&fine, 1, 1e-3, 7)
        .unwrap();
        let std = (white.iter().map(|v| v * v).sum::<f64>() / white.len() as f64).sqrt();
        assert!((std / 0.01 - 1.0).abs() < 0.01, "{std}");
        // The walk's increments over one period have std bias_walk √dt.
        let walk = Sensor {
            bias_walk: 0.1,
            ..Sensor::default()
        }
        .sample(&fine, 1, 1e-3, 7)
        .unwrap();
        let inc: Vec<f64> = walk.windows(2).map(|w| w[1] - w[0]).collect();
        let std = (inc.iter().map(|v| v * v).sum::<f64>() / inc.len() as f64).sqrt();
        assert!((std / (0.1 * 1e-3f64.sqrt()) - 1.0).abs() < 0.01, "{std}");
    }
}
