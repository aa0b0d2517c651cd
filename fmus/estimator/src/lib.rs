//! ProfileEstimator FMU: the paper's direct inverse method. Fed with the
//! measured bounce acceleration and pitch rate at each communication point,
//! it returns the profile under each axle at that same point.

use driveby_core::inverse::{DirectInverse, Estimate};
use driveby_core::VehicleState;
use fmu_export::{export_fmu, Model, ModelInfo, Values, Variable};
use fmu_shared::{Vehicle, VEHICLE};

const Y_START: u32 = 16;
const ACC: u32 = 18;
const RATE: u32 = 19;
const INPUTS: &[u32] = &[ACC, RATE];
const OUT: u32 = 20;

/// The ProfileEstimator FMU's model.
#[derive(Clone)]
pub struct EstimatorFmu {
    inverse: DirectInverse,
    vehicle: Vehicle,
    trial: Estimate,
}

impl Model for EstimatorFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "ProfileEstimator",
        identifier: "ProfileEstimator",
        token: "{e8f2b6a1-4d7c-4a39-9c1e-5b8d3f0a7d04}",
        description: "Direct calculation of the road or loaded track profile from measured \
                      bounce acceleration and pitch rate (Newmark-beta run backwards)",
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
            "Initial profile under axle 1 (vehicle at rest on it)",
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
        Variable::output("y_1", "m", "Estimated profile under axle 1", INPUTS),
        Variable::output("y_2", "m", "Estimated profile under axle 2", INPUTS),
        Variable::output("u_s", "m", "Sprung-mass bounce displacement", INPUTS),
        Variable::output("theta_s", "rad", "Sprung-mass pitch", INPUTS),
        Variable::output("u_u1", "m", "Axle 1 displacement", INPUTS),
        Variable::output("u_u2", "m", "Axle 2 displacement", INPUTS),
        Variable::output("x_1", "m", "Position of axle 1 (leading)", &[]),
        Variable::output("x_2", "m", "Position of axle 2", &[]),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        Vehicle::read(values, 1).map(|_| ())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        let vehicle = Vehicle::read(values, 1)?;
        let (y1, y2) = (values.f64(Y_START), values.f64(Y_START + 1));
        let inverse =
            DirectInverse::new(vehicle.params, vehicle.gamma, y1, y2).map_err(|e| e.to_string())?;
        Ok(Self {
            trial: inverse.initial(),
            inverse,
            vehicle,
        })
    }

    fn calculate(&mut self, v: &mut Values, dt: Option<f64>, elapsed: f64) -> Result<(), String> {
        let e = match dt {
            None => self.inverse.initial(),
            Some(h) => self
                .inverse
                .trial(h, v.f64(ACC), v.f64(RATE))
                .map_err(|e| e.to_string())?,
        };
        let x = self.vehicle.positions(elapsed);
        let s = &e.state;
        let outputs = [e.y_1, e.y_2, s.u[0], s.u[1], s.u[2], s.u[3], x[0], x[1]];
        for (i, value) in outputs.into_iter().enumerate() {
            v.set_f64(OUT + i as u32, value);
        }
        self.trial = e;
        Ok(())
    }

    fn commit(&mut self) {
        self.inverse.commit(&self.trial);
    }

    fn save_state(&self) -> Vec<f64> {
        self.inverse.state().to_array().to_vec()
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        let s = VehicleState::from_slice(state).ok_or("vehicle state must be 12 finite numbers")?;
        self.inverse.set_state(s);
        Ok(())
    }
}

export_fmu!(EstimatorFmu);
