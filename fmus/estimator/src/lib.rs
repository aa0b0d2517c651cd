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

use driveby_core::inverse::{DirectInverse, Estimate};
use driveby_core::kalman::{KalmanEstimate, KalmanEstimator, KalmanParams, KalmanTrial};
use driveby_core::VehicleState;
use fmu_export::{
    export_fmu, EnumerationType, Kind, Model, ModelInfo, Point, Start, Values, Variable,
};
use fmu_shared::{Vehicle, VEHICLE};

const Y_START: u32 = 16;
const ACC: u32 = 18;
const RATE: u32 = 19;
const INPUTS: &[u32] = &[ACC, RATE];
const OUT: u32 = 20;
const METHOD: u32 = 28;
const KALMAN: u32 = 29;
const SMOOTH_OUT: u32 = 34;
const T_ESTIMATE: u32 = 37;
const METHOD_CODE: u32 = 38;
const SAMPLE_DELAY: u32 = 39;

// The method in force: `method_code` when set (importers without
// Enumerations, such as Ecos, cannot write `method`), else `method`.
fn method(values: &Values) -> i64 {
    match values.i32(METHOD_CODE) {
        0 => values.i64(METHOD),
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
    // How long after it was taken a sample arrives, s.
    delay: f64,
}

fn kalman_params(values: &Values, speed: f64) -> KalmanParams {
    KalmanParams {
        noise_acc: values.f64(KALMAN),
        noise_pitch_rate: values.f64(KALMAN + 1),
        prior_gd_n0: values.f64(KALMAN + 2),
        initial_std: values.f64(KALMAN + 4),
        speed,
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
    };
    const VARIABLES: &'static [Variable] = &[
        Variable::TIME,
        VEHICLE[0],
        VEHICLE[1],
        VEHICLE[2],
        VEHICLE[3],
        VEHICLE[4],
        VEHICLE[5],
        VEHICLE[6],
        VEHICLE[7],
        VEHICLE[8],
        VEHICLE[9],
        VEHICLE[10],
        VEHICLE[11],
        VEHICLE[12],
        VEHICLE[13],
        VEHICLE[14],
        Variable::parameter(
            "y_1_start",
            0.0,
            Some("m"),
            "Initial profile under axle 1 (vehicle at rest on it; the prior mean for kalman)",
        ),
        Variable::parameter("y_2_start", 0.0, Some("m"), "Initial profile under axle 2"),
        Variable::input(
            "acc_s",
            0.0,
            "m/s2",
            "Measured sprung-mass bounce acceleration",
        ),
        Variable::input(
            "pitch_rate",
            0.0,
            "rad/s",
            "Measured sprung-mass pitch rate",
        ),
        Variable::output(
            "y_1",
            "m",
            "Estimated profile under axle 1 (kalman: the filter's, lag-free)",
            INPUTS,
        ),
        Variable::output("y_2", "m", "Estimated profile under axle 2", INPUTS),
        Variable::output("u_s", "m", "Sprung-mass bounce displacement", INPUTS),
        Variable::output("theta_s", "rad", "Sprung-mass pitch", INPUTS),
        Variable::output("u_u1", "m", "Axle 1 displacement", INPUTS),
        Variable::output("u_u2", "m", "Axle 2 displacement", INPUTS),
        Variable::output("x_1", "m", "Position of axle 1 (leading)", &[]),
        Variable::output("x_2", "m", "Position of axle 2", &[]),
        Variable::enumeration("method", &METHODS, DIRECT, "Estimation method"),
        Variable::parameter(
            "noise_acc",
            0.01,
            Some("m/s2"),
            "kalman: standard deviation of the bounce acceleration noise",
        ),
        Variable::parameter(
            "noise_pitch_rate",
            1e-4,
            Some("rad/s"),
            "kalman: standard deviation of the pitch-rate noise",
        ),
        Variable::parameter(
            "prior_Gd_n0",
            8e-6,
            Some("m3"),
            "kalman: ISO 8608 G_d(0.1 /m) of the profile prior (waviness 2, a random walk)",
        ),
        Variable::parameter(
            "lag",
            2.0,
            Some("s"),
            "kalman: lag of the fixed-lag smoother outputs",
        ),
        Variable::parameter(
            "y_start_std",
            0.01,
            Some("m"),
            "kalman: standard deviation of the unknown initial profile",
        ),
        Variable::output(
            "y_1_smooth",
            "m",
            "Smoothed profile under axle 1 at t_smooth (direct: y_1)",
            INPUTS,
        ),
        Variable::output(
            "y_2_smooth",
            "m",
            "Smoothed profile under axle 2 at t_smooth",
            INPUTS,
        ),
        Variable::output(
            "t_smooth",
            "s",
            "Time of the smoothed outputs: time - lag, or the start time before that \
             (direct: time)",
            &[],
        ),
        Variable::output(
            "t_estimate",
            "s",
            "Time of y_1, y_2, the state and position outputs: the current time once the \
             sample is set, the previous communication point while it is held after a step",
            &[],
        ),
        Variable::parameter(
            "method_code",
            0.0,
            None,
            "The method as an integer, for importers without Enumerations: 1 direct, 2 kalman \
             (0: as `method` says)",
        )
        .with_start(Kind::Int32, Start::I32(0)),
        Variable::parameter(
            "sample_delay",
            0.0,
            Some("s"),
            "How long after it was taken a sample is set (one step when fed from HalfCar in a \
             master that reads outputs before it sets inputs, like Ecos; a logger's latency): \
             the estimate is of that earlier time, and t_estimate says so",
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        let code = values.i32(METHOD_CODE);
        if !(0..=2).contains(&code) {
            return Err(format!(
                "method_code = {code} must be 0 (as method says), 1 (direct) or 2 (kalman)"
            ));
        }
        let vehicle = Vehicle::read(values, 1)?;
        kalman_params(values, vehicle.speed)
            .validate()
            .map_err(|e| e.to_string())?;
        let delay = values.f64(SAMPLE_DELAY);
        if !(delay.is_finite() && delay >= 0.0) {
            return Err(format!("sample_delay = {delay} must be finite and >= 0"));
        }
        let lag = values.f64(KALMAN + 3);
        if !(lag.is_finite() && lag >= 0.0) {
            return Err(format!("lag = {lag} must be finite and >= 0"));
        }
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        let vehicle = Vehicle::read(values, 1)?;
        let y_start = (values.f64(Y_START), values.f64(Y_START + 1));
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
                values.f64(KALMAN + 3),
            )
            .map_err(|e| e.to_string())?;
            Engine::Kalman {
                estimator: Box::new(estimator),
                trial: None,
            }
        };
        Ok(Self {
            engine,
            vehicle,
            delay: values.f64(SAMPLE_DELAY),
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let now = v.f64(0);
        // The sample belongs to `sample_delay` before now; until that is
        // past the start, the vehicle is still at rest where it started.
        let elapsed = point.elapsed - self.delay;
        let dt = point.dt.filter(|h| elapsed > 0.5 * h);
        // A held sample is one the estimator has already used: the outputs
        // keep that estimate and its t_estimate (on entry, `v` holds them),
        // and the trial that a doStep without a new sample would commit
        // reuses it.
        let hold = point.dt.is_some() && point.inputs_held();
        let (acc, rate) = (v.f64(ACC), v.f64(RATE));
        let elapsed = elapsed.max(0.0);
        let x = self.vehicle.positions(elapsed);
        let now = now - point.elapsed + elapsed;
        match &mut self.engine {
            Engine::Direct { inverse, trial } => {
                **trial = match dt {
                    None => inverse.initial(),
                    Some(h) => inverse.trial(h, acc, rate).map_err(|e| e.to_string())?,
                };
                if !hold {
                    let y = (trial.y_1, trial.y_2);
                    write_outputs(v, y, &trial.state, x, (y.0, y.1, now));
                }
            }
            Engine::Kalman { estimator, trial } => {
                let e: KalmanEstimate = match dt {
                    None => {
                        *trial = None;
                        estimator.initial()
                    }
                    Some(h) => {
                        let t = estimator.trial(h, acc, rate).map_err(|e| e.to_string())?;
                        let e = *t.estimate();
                        *trial = Some(Box::new(t));
                        e
                    }
                };
                if !hold {
                    let t_smooth = now - (elapsed - e.t_smooth);
                    let smooth = (e.y_1_smooth, e.y_2_smooth, t_smooth);
                    write_outputs(v, (e.y_1, e.y_2), &e.state, x, smooth);
                }
            }
        }
        if !hold {
            v.set_f64(T_ESTIMATE, now);
        }
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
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
        match &self.engine {
            Engine::Direct { inverse, .. } => inverse.state().to_array().to_vec(),
            Engine::Kalman { estimator, .. } => estimator.save_state(),
        }
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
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
        Ok(())
    }
}

// The outputs in value-reference order; the state is borrowed, not copied
// (a copy of it cost more than the writes).
fn write_outputs(
    v: &mut Values,
    y: (f64, f64),
    s: &VehicleState,
    x: [f64; 2],
    smooth: (f64, f64, f64),
) {
    v.set_f64s(OUT, &[y.0, y.1, s.u[0], s.u[1], s.u[2], s.u[3], x[0], x[1]]);
    v.set_f64s(SMOOTH_OUT, &[smooth.0, smooth.1, smooth.2]);
}

export_fmu!(EstimatorFmu);
