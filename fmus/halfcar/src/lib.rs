//! HalfCar FMU: the 4-DOF half-car of Table 1. Its inputs are the surface
//! elevation under each axle (a road, or the rail displacement at the
//! contact point), so it couples to any track or road model.
//!
//! After a step, until the master sets inputs, the body's outputs
//! (`acc_s` .. `u_u2`) are those of the committed state (at `t_outputs`), while
//! `F_1`, `F_2` are the pending step's forces with the held profile
//! `y_ref`, and `dF_dy` how they change with it: F(y) = F + dF_dy (y − y_ref). A track that publishes its own map (`dw_dF`,
//! `F_ref`) closes the contact in one exchange; left unconnected, those
//! inputs are zero and `y_1`, `y_2` are taken as they are.

use driveby_core::track::interface::{solve_contact, AffineMap};
use driveby_core::{HalfCar, VehicleState};
use fmu_export::{export_fmu, Model, ModelInfo, Point, Terminal, Values, Variable};
use fmu_shared::{Travel, Vehicle};
use nalgebra::{Matrix2, Vector2};

// Every input: the outputs that depend on them depend on all.
const INPUTS: &[u32] = &[
    Var::y_1.vr(),
    Var::y_2.vr(),
    Var::dw_dF_11.vr(),
    Var::dw_dF_12.vr(),
    Var::dw_dF_21.vr(),
    Var::dw_dF_22.vr(),
    Var::F_1_ref.vr(),
    Var::F_2_ref.vr(),
];

const SPEED: &[u32] = &[Var::speed.vr()];

fmu_shared::vehicle_variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        ..VEHICLE,
        g = Variable::parameter("g", 9.81, Some("m/s2"), "Gravity (static wheel loads)"),
        y_1 = Variable::input(
            "y_1",
            0.0,
            "m",
            "Surface elevation under axle 1 (up positive)",
        ),
        y_2 = Variable::input(
            "y_2",
            0.0,
            "m",
            "Surface elevation under axle 2 (up positive)",
        ),
        acc_s = Variable::output("acc_s", "m/s2", "Sprung-mass bounce acceleration", INPUTS),
        pitch_rate = Variable::output("pitch_rate", "rad/s", "Sprung-mass pitch rate", INPUTS),
        u_s = Variable::output("u_s", "m", "Sprung-mass bounce displacement", INPUTS),
        theta_s = Variable::output(
            "theta_s",
            "rad",
            "Sprung-mass pitch (front up positive)",
            INPUTS,
        ),
        u_u1 = Variable::output("u_u1", "m", "Axle 1 displacement", INPUTS),
        u_u2 = Variable::output("u_u2", "m", "Axle 2 displacement", INPUTS),
        x_1 = Variable::output("x_1", "m", "Position of axle 1 (leading)", SPEED),
        x_2 = Variable::output("x_2", "m", "Position of axle 2", SPEED),
        F_1 = Variable::output(
            "F_1",
            "N",
            "Force of wheel 1 on the surface, down positive",
            INPUTS,
        ),
        F_2 = Variable::output(
            "F_2",
            "N",
            "Force of wheel 2 on the surface, down positive",
            INPUTS,
        ),
        axle_speed = Variable::output(
            "axle_speed",
            "m/s",
            "Speed of the axles along the line (for the speed input of Road and Track)",
            SPEED,
        ),
        t_outputs = Variable::output(
            "t_outputs",
            "s",
            "Time of acc_s .. u_u2: the current time once inputs are set, the previous \
             communication point while they are held after a step (F_1, F_2 are always the \
             current step's, for the profile y_ref)",
            &[],
        ),
        dF_dy_11 = Variable::output("dF_dy_11", "N/m", "dF_1/dy_1 of the pending step", &[]),
        dF_dy_12 = Variable::output("dF_dy_12", "N/m", "dF_1/dy_2 of the pending step", &[]),
        dF_dy_21 = Variable::output("dF_dy_21", "N/m", "dF_2/dy_1 of the pending step", &[]),
        dF_dy_22 = Variable::output("dF_dy_22", "N/m", "dF_2/dy_2 of the pending step", &[]),
        y_1_ref = Variable::output(
            "y_1_ref",
            "m",
            "Profile under axle 1 that F_1, F_2 are for (the held one after a step): \
             F(y) = F + dF_dy (y - y_ref)",
            INPUTS,
        ),
        y_2_ref = Variable::output(
            "y_2_ref",
            "m",
            "Profile under axle 2 that F_1, F_2 are for",
            INPUTS,
        ),
        dw_dF_11 = Variable::input(
            "dw_dF_11",
            0.0,
            "m/N",
            "Track's dw_1/dF_1 (from its dw_dF_11; 0 when unconnected: y taken as it is)",
        ),
        dw_dF_12 = Variable::input("dw_dF_12", 0.0, "m/N", "Track's dw_1/dF_2"),
        dw_dF_21 = Variable::input("dw_dF_21", 0.0, "m/N", "Track's dw_2/dF_1"),
        dw_dF_22 = Variable::input("dw_dF_22", 0.0, "m/N", "Track's dw_2/dF_2"),
        F_1_ref = Variable::input(
            "F_1_ref",
            0.0,
            "N",
            "Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)",
        ),
        F_2_ref = Variable::input("F_2_ref", 0.0, "N", "Track's F_2_ref"),
    }
}

/// The HalfCar FMU's model.
#[derive(Clone)]
pub struct HalfCarFmu {
    car: HalfCar,
    vehicle: Vehicle,
    // Static wheel loads for the parameter g.
    loads: Vector2<f64>,
    trial: VehicleState,
    // Where the car is: committed, and at the pending point.
    travel: Travel,
    travel_trial: Travel,
    // ∂F/∂y of the step size it was computed for (the step is
    // time-invariant, so it changes only with the step size).
    sensitivity: Option<(Option<f64>, Matrix2<f64>)>,
}

impl Model for HalfCarFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "HalfCar",
        identifier: "HalfCar",
        token: "{5b0c3c52-8f0e-4d7a-9a51-1d2f6a0c4b01}",
        description: "4-DOF half-car (Table 1) of the drive-by monitoring paper; \
                      wheels couple to any track or road model",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    // The step is linear in the profile (with or without the track's map).
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[(Var::y_1.vr(), 1.0), (Var::y_2.vr(), 1.0)];

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "contact_1",
            CONTACT,
            "Wheel 1 on the surface: connect to a Track or Road contact_1",
            {
                position: Var::x_1,
                force: Var::F_1,
                surface: Var::y_1,
                surface_ref: Var::y_1_ref,
                dF_dy_1: Var::dF_dy_11,
                dF_dy_2: Var::dF_dy_12,
                force_ref: Var::F_1_ref,
                dw_dF_1: Var::dw_dF_11,
                dw_dF_2: Var::dw_dF_12,
            }
        ),
        fmu_shared::terminal!(
            "contact_2",
            CONTACT,
            "Wheel 2 on the surface: connect to a Track or Road contact_2",
            {
                position: Var::x_2,
                force: Var::F_2,
                surface: Var::y_2,
                surface_ref: Var::y_2_ref,
                dF_dy_1: Var::dF_dy_21,
                dF_dy_2: Var::dF_dy_22,
                force_ref: Var::F_2_ref,
                dw_dF_1: Var::dw_dF_21,
                dw_dF_2: Var::dw_dF_22,
            }
        ),
        fmu_shared::terminal!(
            "travel",
            TRAVEL,
            "The axles' speed along the line, for the surface's and the estimator's speed",
            {
                speed: Var::axle_speed,
            }
        ),
        fmu_shared::terminal!(
            "sensors",
            SENSORS,
            "The body's bounce acceleration and pitch rate, for the ProfileEstimator",
            {
                acc_s: Var::acc_s,
                pitch_rate: Var::pitch_rate,
            }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        Vehicle::read(values, Var::m_s.vr())?;
        let g = values.f64(Var::g.vr());
        if !(g.is_finite() && g >= 0.0) {
            return Err(format!("g = {g} must be finite and >= 0"));
        }
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        Self::validate(values)?;
        let vehicle = Vehicle::read(values, Var::m_s.vr())?;
        let car = HalfCar::new(vehicle.params, vehicle.gamma).map_err(|e| e.to_string())?;
        Ok(Self {
            trial: *car.state(),
            travel: vehicle.start(),
            travel_trial: vehicle.start(),
            car,
            loads: vehicle.params.static_wheel_loads(values.f64(Var::g.vr())),
            vehicle,
            sensitivity: None,
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let dt = point.dt;
        let jh = self.sensitivity(dt)?;
        // The profile: as given, or the contact state with the track's map.
        let given = Vector2::new(v.f64(Var::y_1.vr()), v.f64(Var::y_2.vr()));
        const _: () = fmu_export::check_block(&[
            Var::dw_dF_11.vr(),
            Var::dw_dF_12.vr(),
            Var::dw_dF_21.vr(),
            Var::dw_dF_22.vr(),
        ]);
        let jt = fmu_shared::matrix(v, Var::dw_dF_11.vr());
        let y = if jt == Matrix2::zeros() {
            given
        } else {
            let track = AffineMap {
                value: given,
                slope: jt,
                at: Vector2::new(v.f64(Var::F_1_ref.vr()), v.f64(Var::F_2_ref.vr())),
            };
            let free = self.forces_for(dt, &Vector2::zeros())?;
            let forces = AffineMap {
                value: free,
                slope: jh,
                at: Vector2::zeros(),
            };
            solve_contact(&forces, &track).map_err(|e| e.to_string())?.0
        };
        // Written straight into `trial`: a local copy of the state cost more
        // than the outputs.
        self.trial = match dt {
            None => self.car.static_state(y[0], y[1]),
            Some(h) => self.car.trial(h, y[0], y[1]),
        }
        .map_err(|e| e.to_string())?;
        let f = self.car.wheel_forces(&self.trial, y[0], y[1], &self.loads);
        let speed = v.f64(Var::speed.vr());
        self.travel_trial = self.travel.step(dt, speed, self.vehicle.speed)?;
        let x = self.vehicle.positions(&self.travel_trial, point.elapsed);
        let now = v.f64(0);
        // Held inputs: the body's outputs are those of the committed state
        // (the last doStep's point, h ago); the forces are the pending
        // step's with the held profile, the best guess a plain exchange
        // can pass on.
        let (s, t_outputs) = match dt {
            Some(h) if point.inputs_held() => (self.car.state(), now - h),
            _ => (&self.trial, now),
        };
        fmu_export::set_outputs!(v,
            Var::acc_s => s.acc_s(),
            Var::pitch_rate => s.pitch_rate(),
            Var::u_s => s.u[0],
            Var::theta_s => s.u[1],
            Var::u_u1 => s.u[2],
            Var::u_u2 => s.u[3],
            Var::x_1 => x[0],
            Var::x_2 => x[1],
            Var::F_1 => f[0],
            Var::F_2 => f[1],
            Var::axle_speed => self.travel_trial.speed,
            Var::t_outputs => t_outputs,
            Var::dF_dy_11 => jh[(0, 0)],
            Var::dF_dy_12 => jh[(0, 1)],
            Var::dF_dy_21 => jh[(1, 0)],
            Var::dF_dy_22 => jh[(1, 1)],
            Var::y_1_ref => y[0],
            Var::y_2_ref => y[1],
        );
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        self.car.commit(self.trial);
        self.travel = self.travel_trial;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        let mut s = self.car.state().to_array().to_vec();
        s.extend(self.travel.to_array());
        s
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        let bad = "state must be 14 finite numbers (the vehicle's 12, distance and speed)";
        if state.len() != 14 {
            return Err(bad.into());
        }
        let s = VehicleState::from_slice(&state[..12]).ok_or(bad)?;
        let travel = Travel::from_slice(&state[12..]).ok_or(bad)?;
        self.car.set_state(s);
        self.trial = s;
        self.travel = travel;
        self.travel_trial = travel;
        Ok(())
    }
}

impl HalfCarFmu {
    // ∂F/∂y for the step `dt`, computed once per step size.
    fn sensitivity(&mut self, dt: Option<f64>) -> Result<Matrix2<f64>, String> {
        match self.sensitivity {
            Some((at, jh)) if at == dt => Ok(jh),
            _ => {
                let jh = self.car.force_sensitivity(dt).map_err(|e| e.to_string())?;
                self.sensitivity = Some((dt, jh));
                Ok(jh)
            }
        }
    }

    // The wheel forces of the step `dt` on the profile `y`.
    fn forces_for(&mut self, dt: Option<f64>, y: &Vector2<f64>) -> Result<Vector2<f64>, String> {
        let s = match dt {
            None => self.car.static_state(y[0], y[1]),
            Some(h) => self.car.trial(h, y[0], y[1]),
        }
        .map_err(|e| e.to_string())?;
        Ok(self.car.wheel_forces(&s, y[0], y[1], &self.loads))
    }
}

export_fmu!(HalfCarFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(HalfCarFmu, ["Units and signs", "Vehicle", "Newmark"]);
