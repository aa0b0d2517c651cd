//! ProfileEstimator FMU: the profile under each axle from the measured
//! bounce acceleration and pitch rate, at each communication point.
//! `method = direct` is the paper's direct inverse (exact on noise-free
//! data); `method = kalman` the Kalman filter with a fixed-lag RTS
//! smoother for noisy sensors.
//!
//! Sample-and-hold: after a step, until the master sets the next sample,
//! the outputs hold the estimate of the last committed sample and
//! `t_estimate` says its time; a master that sets and then reads at a
//! point gets that point's estimate (`t_estimate` = time).

use driveby_core::estimate::inverse::{DirectInverse, Estimate};
use driveby_core::estimate::kalman::{
    BiasPrior, KalmanEstimate, KalmanEstimator, KalmanParams, KalmanTrial, Start as Entry,
};
use driveby_core::VehicleState;
use fmu_export::{
    export_fmu, EnumerationType, Kind, Model, ModelInfo, Point, Start, Terminal, Values, Variable,
};
use fmu_shared::{Travel, Vehicle};

const INPUTS: &[u32] = &[Var::acc_s.vr(), Var::pitch_rate.vr(), Var::speed.vr()];
const SPEED: &[u32] = &[Var::speed.vr()];

// The method in force: `method_code` when set (importers without
// Enumerations, such as Ecos, cannot write `method`), else `method`.
fn method(values: &Values) -> i64 {
    match values.i32(Var::method_code.vr()) {
        0 => values.i64(Var::method.vr()),
        code => i64::from(code),
    }
}

const DIRECT: i64 = 1;
const METHODS: EnumerationType = EnumerationType {
    name: "EstimationMethod",
    items: &[
        (
            "direct",
            DIRECT,
            "The paper's direct inverse: exact on noise-free data, unstable on noise",
        ),
        (
            "kalman",
            2,
            "Kalman filter and fixed-lag RTS smoother for noisy sensors",
        ),
    ],
};

fmu_shared::vehicle_variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        ..VEHICLE,
        y_1_start = Variable::parameter(
            "y_1_start",
            0.0,
            Some("m"),
            "Initial profile under axle 1 (vehicle at rest on it; the prior mean for kalman)",
        ),
        y_2_start = Variable::parameter("y_2_start", 0.0, Some("m"), "Initial profile under axle 2"),
        acc_s = Variable::input(
            "acc_s",
            0.0,
            "m/s2",
            "Measured sprung-mass bounce acceleration",
        ),
        pitch_rate = Variable::input(
            "pitch_rate",
            0.0,
            "rad/s",
            "Measured sprung-mass pitch rate",
        ),
        y_1 = Variable::output(
            "y_1",
            "m",
            "Estimated profile under axle 1 (kalman: the filter's, lag-free)",
            INPUTS,
        ),
        y_2 = Variable::output("y_2", "m", "Estimated profile under axle 2", INPUTS),
        u_s = Variable::output("u_s", "m", "Sprung-mass bounce displacement", INPUTS),
        theta_s = Variable::output("theta_s", "rad", "Sprung-mass pitch", INPUTS),
        u_u1 = Variable::output("u_u1", "m", "Axle 1 displacement", INPUTS),
        u_u2 = Variable::output("u_u2", "m", "Axle 2 displacement", INPUTS),
        x_1 = Variable::output("x_1", "m", "Position of axle 1 (leading)", SPEED),
        x_2 = Variable::output("x_2", "m", "Position of axle 2", SPEED),
        method = Variable::enumeration("method", &METHODS, DIRECT, "Estimation method"),
        noise_acc = Variable::parameter(
            "noise_acc",
            0.01,
            Some("m/s2"),
            "kalman: standard deviation of the bounce acceleration noise",
        ),
        noise_pitch_rate = Variable::parameter(
            "noise_pitch_rate",
            1e-4,
            Some("rad/s"),
            "kalman: standard deviation of the pitch-rate noise",
        ),
        prior_Gd_n0 = Variable::parameter(
            "prior_Gd_n0",
            8e-6,
            Some("m3"),
            "kalman: ISO 8608 G_d(0.1 /m) of the profile prior (waviness 2, a random walk)",
        ),
        lag = Variable::parameter(
            "lag",
            2.0,
            Some("s"),
            "kalman: lag of the fixed-lag smoother outputs",
        ),
        y_start_std = Variable::parameter(
            "y_start_std",
            0.01,
            Some("m"),
            "kalman: standard deviation of the unknown initial profile",
        ),
        y_1_smooth = Variable::output(
            "y_1_smooth",
            "m",
            "Smoothed profile under axle 1 at t_smooth, stitched: the previous point's plus the \
             rise between the two in the newest smoother (its level wanders; direct: y_1)",
            INPUTS,
        ),
        y_2_smooth = Variable::output(
            "y_2_smooth",
            "m",
            "Smoothed profile under axle 2 at t_smooth",
            INPUTS,
        ),
        t_smooth = Variable::output(
            "t_smooth",
            "s",
            "Time of the smoothed outputs: time - lag, or the start time before that \
             (direct: time)",
            &[],
        ),
        t_estimate = Variable::output(
            "t_estimate",
            "s",
            "Time of y_1, y_2, the state and position outputs: the current time once the \
             sample is set, the previous communication point while it is held after a step",
            &[],
        ),
        method_code = Variable::parameter(
            "method_code",
            0.0,
            None,
            "The method as an integer, for importers without Enumerations: 1 direct, 2 kalman \
             (0: as `method` says)",
        )
        .with_start(Kind::Int32, Start::I32(0)),
        sample_delay = Variable::parameter(
            "sample_delay",
            0.0,
            Some("s"),
            "How long after it was taken a sample is set (one step when fed from HalfCar in a \
             master that reads outputs before it sets inputs, like Ecos; a logger's latency): \
             the estimate is of that earlier time, and t_estimate says so",
        ),
        bias_acc_std = Variable::parameter(
            "bias_acc_std",
            0.0,
            Some("m/s2"),
            "kalman: prior standard deviation of the accelerometer's bias, a state of the \
             filter (0 with bias_acc_walk 0: none)",
        ),
        bias_pitch_rate_std = Variable::parameter(
            "bias_pitch_rate_std",
            0.0,
            Some("rad/s"),
            "kalman: prior standard deviation of the gyroscope's bias",
        ),
        bias_acc_walk = Variable::parameter(
            "bias_acc_walk",
            0.0,
            None,
            "kalman: random-walk density of the accelerometer's bias, m/s2 per sqrt(s)",
        ),
        bias_pitch_rate_walk = Variable::parameter(
            "bias_pitch_rate_walk",
            0.0,
            None,
            "kalman: random-walk density of the gyroscope's bias, rad/s per sqrt(s)",
        ),
    }
}

/// The estimator behind the FMU and its last trial.
#[derive(Clone)]
enum Engine {
    Direct {
        inverse: Box<DirectInverse>,
        trial: Box<Estimate>,
    },
    Kalman {
        estimator: Box<KalmanEstimator>,
        trial: Option<Box<KalmanTrial>>,
    },
}

/// The ProfileEstimator FMU's model.
#[derive(Clone)]
pub struct EstimatorFmu {
    engine: Engine,
    vehicle: Vehicle,
    // Where the car was at the committed sample, and at the pending one.
    travel: Travel,
    travel_trial: Travel,
    // How long after it was taken a sample arrives, s.
    delay: f64,
}

fn kalman_params(values: &Values, speed: f64) -> KalmanParams {
    KalmanParams {
        noise_acc: values.f64(Var::noise_acc.vr()),
        noise_pitch_rate: values.f64(Var::noise_pitch_rate.vr()),
        prior_gd_n0: values.f64(Var::prior_Gd_n0.vr()),
        initial_std: values.f64(Var::y_start_std.vr()),
        speed,
        bias: BiasPrior {
            acc_std: values.f64(Var::bias_acc_std.vr()),
            pitch_rate_std: values.f64(Var::bias_pitch_rate_std.vr()),
            acc_walk: values.f64(Var::bias_acc_walk.vr()),
            pitch_rate_walk: values.f64(Var::bias_pitch_rate_walk.vr()),
        },
        // From rest or in motion, decided over the first 2 s.
        start: Entry::Detect,
        ..KalmanParams::default()
    }
}

impl Model for EstimatorFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "ProfileEstimator",
        identifier: "ProfileEstimator",
        token: "{e8f2b6a1-4d7c-4a39-9c1e-5b8d3f0a7d04}",
        description: "Road or loaded track profile from measured bounce acceleration and pitch \
                      rate: the paper's direct Newmark-beta inverse, or a Kalman filter with a \
                      fixed-lag RTS smoother for noisy sensors",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "sensors",
            SENSORS,
            "The measured body motion: connect to a HalfCar sensors",
            {
                acc_s: Var::acc_s,
                pitch_rate: Var::pitch_rate,
            }
        ),
        fmu_shared::terminal!(
            "travel",
            TRAVEL,
            "The vehicle's speed",
            {
                speed: Var::speed,
            }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        let code = values.i32(Var::method_code.vr());
        if !(0..=2).contains(&code) {
            return Err(format!(
                "method_code = {code} must be 0 (as method says), 1 (direct) or 2 (kalman)"
            ));
        }
        let vehicle = Vehicle::read(values, Var::m_s.vr())?;
        kalman_params(values, vehicle.speed)
            .validate()
            .map_err(|e| e.to_string())?;
        let delay = values.f64(Var::sample_delay.vr());
        if !(delay.is_finite() && delay >= 0.0) {
            return Err(format!("sample_delay = {delay} must be finite and >= 0"));
        }
        let lag = values.f64(Var::lag.vr());
        if !(lag.is_finite() && lag >= 0.0) {
            return Err(format!("lag = {lag} must be finite and >= 0"));
        }
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        let vehicle = Vehicle::read(values, Var::m_s.vr())?;
        let y_start = (
            values.f64(Var::y_1_start.vr()),
            values.f64(Var::y_2_start.vr()),
        );
        let engine = if method(values) == DIRECT {
            let inverse = DirectInverse::new(vehicle.params, vehicle.gamma, y_start.0, y_start.1)
                .map_err(|e| e.to_string())?;
            Engine::Direct {
                trial: Box::new(inverse.initial()),
                inverse: Box::new(inverse),
            }
        } else {
            let estimator = KalmanEstimator::new(
                vehicle.params,
                vehicle.gamma,
                kalman_params(values, vehicle.speed),
                y_start,
                values.f64(Var::lag.vr()),
            )
            .map_err(|e| e.to_string())?;
            Engine::Kalman {
                estimator: Box::new(estimator),
                trial: None,
            }
        };
        Ok(Self {
            engine,
            travel: vehicle.start(),
            travel_trial: vehicle.start(),
            vehicle,
            delay: values.f64(Var::sample_delay.vr()),
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        // The sample belongs to `sample_delay` before now; until that is
        // past the start, the vehicle is still at rest where it started.
        let since_start = point.elapsed - self.delay;
        let dt = point.dt.filter(|h| since_start > 0.5 * h);
        let elapsed = since_start.max(0.0);
        // The time the estimate is of.
        let t_sample = v.f64(0) - point.elapsed + elapsed;
        // A held sample is one the estimator has already used: the outputs
        // keep that estimate and its t_estimate (on entry, `v` holds them),
        // and the trial that a doStep without a new sample would commit
        // reuses it.
        let hold = point.dt.is_some() && point.inputs_held();
        let (acc, rate) = (v.f64(Var::acc_s.vr()), v.f64(Var::pitch_rate.vr()));
        // The speed comes with the sample (a measurement of the same time).
        let speed = v.f64(Var::speed.vr());
        self.travel_trial = self.travel.step(dt, speed, self.vehicle.speed)?;
        let x = self.vehicle.positions(&self.travel_trial, elapsed);
        // Over the step: the mean speed times its length.
        let distance = dt.map_or(0.0, |h| 0.5 * (self.travel.speed + speed) * h);
        match &mut self.engine {
            Engine::Direct { inverse, trial } => {
                **trial = match dt {
                    None => inverse.initial(),
                    Some(h) => inverse.trial(h, acc, rate).map_err(|e| e.to_string())?,
                };
                if !hold {
                    let y = (trial.y_1, trial.y_2);
                    write_outputs(v, y, &trial.state, x, (y.0, y.1, t_sample));
                }
            }
            Engine::Kalman { estimator, trial } => {
                let e: KalmanEstimate = match dt {
                    None => {
                        *trial = None;
                        estimator.initial()
                    }
                    Some(h) => {
                        let t = estimator
                            .trial_over(h, distance, acc, rate)
                            .map_err(|e| e.to_string())?;
                        let e = *t.estimate();
                        *trial = Some(Box::new(t));
                        e
                    }
                };
                if !hold {
                    let t_smooth = t_sample - (elapsed - e.t_smooth);
                    let smooth = (e.y_1_smooth, e.y_2_smooth, t_smooth);
                    write_outputs(v, (e.y_1, e.y_2), &e.state, x, smooth);
                }
            }
        }
        if !hold {
            v.set_f64(Var::t_estimate.vr(), t_sample);
        }
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        self.travel = self.travel_trial;
        match &mut self.engine {
            Engine::Direct { inverse, trial } => inverse.commit(trial),
            Engine::Kalman { estimator, trial } => {
                if let Some(t) = trial.take() {
                    estimator.commit(*t);
                }
            }
        }
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        let mut s = self.travel.to_array().to_vec();
        s.extend(match &self.engine {
            Engine::Direct { inverse, .. } => inverse.state().to_array().to_vec(),
            Engine::Kalman { estimator, .. } => estimator.save_state(),
        });
        s
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        // Distance and speed first, then the engine's state.
        let travel = state
            .get(..2)
            .and_then(Travel::from_slice)
            .ok_or("state must start with a finite distance and speed")?;
        let state = &state[2..];
        match &mut self.engine {
            Engine::Direct { inverse, .. } => {
                let s = VehicleState::from_slice(state)
                    .ok_or("vehicle state must be 12 finite numbers")?;
                inverse.set_state(s);
            }
            Engine::Kalman { estimator, trial } => {
                estimator.load_state(state)?;
                *trial = None;
            }
        }
        self.travel = travel;
        self.travel_trial = travel;
        Ok(())
    }
}

// The outputs; the state is borrowed, not copied (a copy of it cost more
// than the writes).
fn write_outputs(
    v: &mut Values,
    y: (f64, f64),
    s: &VehicleState,
    x: [f64; 2],
    smooth: (f64, f64, f64),
) {
    fmu_export::set_outputs!(v,
        Var::y_1 => y.0,
        Var::y_2 => y.1,
        Var::u_s => s.u[0],
        Var::theta_s => s.u[1],
        Var::u_u1 => s.u[2],
        Var::u_u2 => s.u[3],
        Var::x_1 => x[0],
        Var::x_2 => x[1],
    );
    fmu_export::set_outputs!(v,
        Var::y_1_smooth => smooth.0,
        Var::y_2_smooth => smooth.1,
        Var::t_smooth => smooth.2,
    );
}

export_fmu!(EstimatorFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(
    EstimatorFmu,
    ["Units and signs", "Vehicle", "Inverse", "Newmark"]
);
