//! Coach FMU: the Manchester Benchmark coach (Iwnicki 1998) in the pitch
//! plane, a car body on two bogies on four wheelsets
//! ([`Description::coach_of`]). Its inputs are the surface under each
//! wheelset (a road, or the rail's displacement at the contact), leading
//! first, so it couples to any track or road model; its outputs are the
//! sensors of a train in service (car body, bogie frames, axle boxes).
//!
//! It follows HalfCar's rules: after a step, until the master sets inputs,
//! the sensors are those of the committed state (at `t_outputs`), while
//! `F_1` … `F_4` are the pending step's forces with the held profile
//! `y_ref`, and `dF_dy` how they change with it: F(y) = F + dF_dy (y −
//! y_ref). A track that publishes its own map (`dw_dF`, `F_ref`) closes
//! the contact in one exchange; left unconnected, those inputs are zero
//! and `y_1` … `y_4` are taken as they are.

use driveby_core::track::described::static_wheel_loads;
use driveby_core::track::interface::{solve_contacts, AffineMaps};
use driveby_core::vehicle::description::{CoachParams, Description, State, Vehicle};
use fmu_export::{export_fmu, Model, ModelInfo, Point, Terminal, Values, Variable};
use fmu_shared::{Travel, VEHICLE};
use nalgebra::{DMatrix, DVector};

/// The wheelsets.
const WHEELS: usize = 4;

// The track's map as the coach takes it: one block (read row by row).
const TRACK_MAP: [u32; 20] = [
    Var::dw_dF_11.vr(),
    Var::dw_dF_12.vr(),
    Var::dw_dF_13.vr(),
    Var::dw_dF_14.vr(),
    Var::dw_dF_21.vr(),
    Var::dw_dF_22.vr(),
    Var::dw_dF_23.vr(),
    Var::dw_dF_24.vr(),
    Var::dw_dF_31.vr(),
    Var::dw_dF_32.vr(),
    Var::dw_dF_33.vr(),
    Var::dw_dF_34.vr(),
    Var::dw_dF_41.vr(),
    Var::dw_dF_42.vr(),
    Var::dw_dF_43.vr(),
    Var::dw_dF_44.vr(),
    Var::F_1_ref.vr(),
    Var::F_2_ref.vr(),
    Var::F_3_ref.vr(),
    Var::F_4_ref.vr(),
];
const _: () = fmu_export::check_block(&TRACK_MAP);

// Every input: the outputs that depend on them depend on all.
const INPUTS: &[u32] = &fmu_shared::concat::<4, 20, 24>(
    [Var::y_1.vr(), Var::y_2.vr(), Var::y_3.vr(), Var::y_4.vr()],
    TRACK_MAP,
);

const SPEED: &[u32] = &[Var::speed.vr()];

fmu_export::variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        m_body = Variable::parameter("m_body", MANCHESTER.body_mass, Some("kg"), "Car body mass"),
        I_body = Variable::parameter("I_body", MANCHESTER.body_pitch_inertia, Some("kg.m2"), "Car body pitch moment of inertia"),
        m_bogie = Variable::parameter("m_bogie", MANCHESTER.bogie_mass, Some("kg"), "Bogie frame mass (each)"),
        I_bogie = Variable::parameter("I_bogie", MANCHESTER.bogie_pitch_inertia, Some("kg.m2"), "Bogie frame pitch moment of inertia (each)"),
        m_wheelset = Variable::parameter("m_wheelset", MANCHESTER.wheelset_mass, Some("kg"), "Wheelset mass (each)"),
        K_primary = Variable::parameter("K_primary", MANCHESTER.primary_stiffness, Some("N/m"), "Primary suspension stiffness a wheelset"),
        C_primary = Variable::parameter("C_primary", MANCHESTER.primary_damping, Some("N.s/m"), "Primary suspension damping a wheelset"),
        K_secondary = Variable::parameter("K_secondary", MANCHESTER.secondary_stiffness, Some("N/m"), "Secondary suspension stiffness a bogie"),
        C_secondary = Variable::parameter("C_secondary", MANCHESTER.secondary_damping, Some("N.s/m"), "Secondary suspension damping a bogie"),
        bogie_wheelbase = Variable::parameter("bogie_wheelbase", MANCHESTER.bogie_wheelbase, Some("m"), "Distance between a bogie's wheelsets"),
        bogie_spacing = Variable::parameter("bogie_spacing", MANCHESTER.bogie_spacing, Some("m"), "Distance between the bogie centres"),
        K_contact = Variable::parameter("K_contact", MANCHESTER.contact_stiffness, Some("N/m"), "Wheel-rail contact stiffness a wheelset (both rails; a linearised Hertz contact)"),
        speed = VEHICLE[12],
        x_start = Variable::parameter(
            "x_start",
            0.0,
            Some("m"),
            "Position of wheelset 1 (leading) at the start time",
        ),
        gamma = VEHICLE[14],
        g = Variable::parameter("g", 9.81, Some("m/s2"), "Gravity (static wheel loads)"),
        rails = Variable::parameter(
            "rails",
            0.0,
            None,
            "How many rails share each wheelset's force: F_1 .. F_4 and their map are a rail's \
             (2: a Track of one rail; 1: the wheelset's whole force, for a road or a rail model \
             that carries both)",
        )
        .with_start(fmu_export::Kind::Int32, fmu_export::Start::I32(2)),
        y_1 = Variable::input("y_1", 0.0, "m", "Surface elevation under wheelset 1 (up positive)"),
        y_2 = Variable::input("y_2", 0.0, "m", "Surface elevation under wheelset 2 (up positive)"),
        y_3 = Variable::input("y_3", 0.0, "m", "Surface elevation under wheelset 3 (up positive)"),
        y_4 = Variable::input("y_4", 0.0, "m", "Surface elevation under wheelset 4 (up positive)"),
        acc_s = Variable::output("acc_s", "m/s2", "Car body bounce acceleration at its centre", INPUTS),
        pitch_rate = Variable::output("pitch_rate", "rad/s", "Car body pitch rate", INPUTS),
        acc_bogie_1 = Variable::output("acc_bogie_1", "m/s2", "Leading bogie frame's bounce acceleration at its centre", INPUTS),
        pitch_rate_bogie_1 = Variable::output("pitch_rate_bogie_1", "rad/s", "Leading bogie frame's pitch rate", INPUTS),
        acc_bogie_2 = Variable::output("acc_bogie_2", "m/s2", "Trailing bogie frame's bounce acceleration at its centre", INPUTS),
        pitch_rate_bogie_2 = Variable::output("pitch_rate_bogie_2", "rad/s", "Trailing bogie frame's pitch rate", INPUTS),
        acc_axle_1 = Variable::output("acc_axle_1", "m/s2", "Axle box acceleration of wheelset 1", INPUTS),
        acc_axle_2 = Variable::output("acc_axle_2", "m/s2", "Axle box acceleration of wheelset 2", INPUTS),
        acc_axle_3 = Variable::output("acc_axle_3", "m/s2", "Axle box acceleration of wheelset 3", INPUTS),
        acc_axle_4 = Variable::output("acc_axle_4", "m/s2", "Axle box acceleration of wheelset 4", INPUTS),
        x_1 = Variable::output("x_1", "m", "Position of wheelset 1 (leading)", SPEED),
        x_2 = Variable::output("x_2", "m", "Position of wheelset 2", SPEED),
        x_3 = Variable::output("x_3", "m", "Position of wheelset 3", SPEED),
        x_4 = Variable::output("x_4", "m", "Position of wheelset 4", SPEED),
        F_1 = Variable::output("F_1", "N", "Force of wheelset 1 on each of its rails (the whole wheelset's with rails = 1), down positive", INPUTS),
        F_2 = Variable::output("F_2", "N", "Force of wheelset 2 on each of its rails (the whole wheelset's with rails = 1), down positive", INPUTS),
        F_3 = Variable::output("F_3", "N", "Force of wheelset 3 on each of its rails (the whole wheelset's with rails = 1), down positive", INPUTS),
        F_4 = Variable::output("F_4", "N", "Force of wheelset 4 on each of its rails (the whole wheelset's with rails = 1), down positive", INPUTS),
        axle_speed = Variable::output(
            "axle_speed",
            "m/s",
            "Speed of the wheelsets along the line (for the speed input of Road and Track)",
            SPEED,
        ),
        t_outputs = Variable::output(
            "t_outputs",
            "s",
            "Time of the sensors' outputs: the current time once inputs are set, the previous \
             communication point while they are held after a step (F_1 .. F_4 are always the \
             current step's, for the profile y_ref)",
            &[],
        ),
        dF_dy_11 = Variable::output("dF_dy_11", "N/m", "dF_1/dy_1 of the pending step", &[]),
        dF_dy_12 = Variable::output("dF_dy_12", "N/m", "dF_1/dy_2 of the pending step", &[]),
        dF_dy_13 = Variable::output("dF_dy_13", "N/m", "dF_1/dy_3 of the pending step", &[]),
        dF_dy_14 = Variable::output("dF_dy_14", "N/m", "dF_1/dy_4 of the pending step", &[]),
        dF_dy_21 = Variable::output("dF_dy_21", "N/m", "dF_2/dy_1 of the pending step", &[]),
        dF_dy_22 = Variable::output("dF_dy_22", "N/m", "dF_2/dy_2 of the pending step", &[]),
        dF_dy_23 = Variable::output("dF_dy_23", "N/m", "dF_2/dy_3 of the pending step", &[]),
        dF_dy_24 = Variable::output("dF_dy_24", "N/m", "dF_2/dy_4 of the pending step", &[]),
        dF_dy_31 = Variable::output("dF_dy_31", "N/m", "dF_3/dy_1 of the pending step", &[]),
        dF_dy_32 = Variable::output("dF_dy_32", "N/m", "dF_3/dy_2 of the pending step", &[]),
        dF_dy_33 = Variable::output("dF_dy_33", "N/m", "dF_3/dy_3 of the pending step", &[]),
        dF_dy_34 = Variable::output("dF_dy_34", "N/m", "dF_3/dy_4 of the pending step", &[]),
        dF_dy_41 = Variable::output("dF_dy_41", "N/m", "dF_4/dy_1 of the pending step", &[]),
        dF_dy_42 = Variable::output("dF_dy_42", "N/m", "dF_4/dy_2 of the pending step", &[]),
        dF_dy_43 = Variable::output("dF_dy_43", "N/m", "dF_4/dy_3 of the pending step", &[]),
        dF_dy_44 = Variable::output("dF_dy_44", "N/m", "dF_4/dy_4 of the pending step", &[]),
        y_1_ref = Variable::output("y_1_ref", "m", "Profile under wheelset 1 that F_1 .. F_4 are for (the held one after a step): F(y) = F + dF_dy (y - y_ref)", INPUTS),
        y_2_ref = Variable::output("y_2_ref", "m", "Profile under wheelset 2 that F_1 .. F_4 are for (the held one after a step)", INPUTS),
        y_3_ref = Variable::output("y_3_ref", "m", "Profile under wheelset 3 that F_1 .. F_4 are for (the held one after a step)", INPUTS),
        y_4_ref = Variable::output("y_4_ref", "m", "Profile under wheelset 4 that F_1 .. F_4 are for (the held one after a step)", INPUTS),
        dw_dF_11 = Variable::input("dw_dF_11", 0.0, "m/N", "Track's dw_1/dF_1 (0 when unconnected: y taken as it is)"),
        dw_dF_12 = Variable::input("dw_dF_12", 0.0, "m/N", "Track's dw_1/dF_2"),
        dw_dF_13 = Variable::input("dw_dF_13", 0.0, "m/N", "Track's dw_1/dF_3"),
        dw_dF_14 = Variable::input("dw_dF_14", 0.0, "m/N", "Track's dw_1/dF_4"),
        dw_dF_21 = Variable::input("dw_dF_21", 0.0, "m/N", "Track's dw_2/dF_1"),
        dw_dF_22 = Variable::input("dw_dF_22", 0.0, "m/N", "Track's dw_2/dF_2"),
        dw_dF_23 = Variable::input("dw_dF_23", 0.0, "m/N", "Track's dw_2/dF_3"),
        dw_dF_24 = Variable::input("dw_dF_24", 0.0, "m/N", "Track's dw_2/dF_4"),
        dw_dF_31 = Variable::input("dw_dF_31", 0.0, "m/N", "Track's dw_3/dF_1"),
        dw_dF_32 = Variable::input("dw_dF_32", 0.0, "m/N", "Track's dw_3/dF_2"),
        dw_dF_33 = Variable::input("dw_dF_33", 0.0, "m/N", "Track's dw_3/dF_3"),
        dw_dF_34 = Variable::input("dw_dF_34", 0.0, "m/N", "Track's dw_3/dF_4"),
        dw_dF_41 = Variable::input("dw_dF_41", 0.0, "m/N", "Track's dw_4/dF_1"),
        dw_dF_42 = Variable::input("dw_dF_42", 0.0, "m/N", "Track's dw_4/dF_2"),
        dw_dF_43 = Variable::input("dw_dF_43", 0.0, "m/N", "Track's dw_4/dF_3"),
        dw_dF_44 = Variable::input("dw_dF_44", 0.0, "m/N", "Track's dw_4/dF_4"),
        F_1_ref = Variable::input("F_1_ref", 0.0, "N", "Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)"),
        F_2_ref = Variable::input("F_2_ref", 0.0, "N", "Track's F_2_ref"),
        F_3_ref = Variable::input("F_3_ref", 0.0, "N", "Track's F_3_ref"),
        F_4_ref = Variable::input("F_4_ref", 0.0, "N", "Track's F_4_ref"),
    }
}

/// The coach's parameters as the table starts them (Iwnicki 1998).
const MANCHESTER: CoachParams = CoachParams::MANCHESTER;

/// The Coach FMU's model.
#[derive(Clone)]
pub struct CoachFmu {
    vehicle: Vehicle,
    // The start: speed and where the leading wheelset was.
    speed: f64,
    x_start: f64,
    // Each wheelset's distance behind the leading one, m.
    behind: [f64; WHEELS],
    // Static wheel loads for the parameter g (a wheelset's).
    loads: Vec<f64>,
    // How many rails share a wheelset's force.
    rails: f64,
    trial: State,
    travel: Travel,
    travel_trial: Travel,
    // ∂F/∂y of the step size it was computed for.
    sensitivity: Option<(Option<f64>, DMatrix<f64>)>,
}

/// The vehicle block's `speed`, `x_start` and `gamma` and the coach's own
/// rows, read by name.
fn params(values: &Values) -> CoachParams {
    CoachParams {
        body_mass: values.f64(Var::m_body.vr()),
        body_pitch_inertia: values.f64(Var::I_body.vr()),
        bogie_mass: values.f64(Var::m_bogie.vr()),
        bogie_pitch_inertia: values.f64(Var::I_bogie.vr()),
        wheelset_mass: values.f64(Var::m_wheelset.vr()),
        primary_stiffness: values.f64(Var::K_primary.vr()),
        primary_damping: values.f64(Var::C_primary.vr()),
        secondary_stiffness: values.f64(Var::K_secondary.vr()),
        secondary_damping: values.f64(Var::C_secondary.vr()),
        bogie_wheelbase: values.f64(Var::bogie_wheelbase.vr()),
        bogie_spacing: values.f64(Var::bogie_spacing.vr()),
        contact_stiffness: values.f64(Var::K_contact.vr()),
    }
}

fn description(values: &Values) -> Result<Description, String> {
    let p = params(values);
    let (b, s) = (p.bogie_wheelbase, p.bogie_spacing);
    if !(b.is_finite() && b > 0.0 && s.is_finite() && s > b) {
        return Err(format!(
            "bogie_wheelbase = {b} and bogie_spacing = {s} must be finite with 0 < bogie_wheelbase < bogie_spacing"
        ));
    }
    let d = Description::coach_of(&p);
    d.validate().map_err(|e| e.to_string())?;
    Ok(d)
}

impl Model for CoachFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Coach",
        identifier: "Coach",
        token: "{c0ac4e5b-3d1f-4b8e-9a7c-6f2e1d0b9a41}",
        description: "The Manchester Benchmark bogie coach (Iwnicki 1998) in the pitch plane: \
                      car body, two bogies, four wheelsets; they couple to any track or road model",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    // The step is linear in the profile (with or without the track's map).
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[
        (Var::y_1.vr(), 1.0),
        (Var::y_2.vr(), 1.0),
        (Var::y_3.vr(), 1.0),
        (Var::y_4.vr(), 1.0),
    ];

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "contact_1",
            CONTACT,
            "Wheelset 1 (leading) on the surface: its position, force and the surface under it",
            { position: Var::x_1, force: Var::F_1, surface: Var::y_1 }
        ),
        fmu_shared::terminal!(
            "contact_2",
            CONTACT,
            "Wheelset 2 on the surface",
            { position: Var::x_2, force: Var::F_2, surface: Var::y_2 }
        ),
        fmu_shared::terminal!(
            "contact_3",
            CONTACT,
            "Wheelset 3 on the surface",
            { position: Var::x_3, force: Var::F_3, surface: Var::y_3 }
        ),
        fmu_shared::terminal!(
            "contact_4",
            CONTACT,
            "Wheelset 4 on the surface",
            { position: Var::x_4, force: Var::F_4, surface: Var::y_4 }
        ),
        fmu_shared::terminal!(
            "travel",
            TRAVEL,
            "The wheelsets' speed along the line, for the surface's speed",
            { speed: Var::axle_speed }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        description(values)?;
        let gamma = values.f64(Var::gamma.vr());
        driveby_core::Newmark::new(gamma).map_err(|e| e.to_string())?;
        let g = values.f64(Var::g.vr());
        if !(g.is_finite() && g >= 0.0) {
            return Err(format!("g = {g} must be finite and >= 0"));
        }
        let rails = values.i32(Var::rails.vr());
        if !matches!(rails, 1 | 2) {
            return Err(format!("rails = {rails} must be 1 or 2"));
        }
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        Self::validate(values)?;
        let d = description(values)?;
        let rails = f64::from(values.i32(Var::rails.vr()));
        let loads = static_wheel_loads(&d, values.f64(Var::g.vr())).map_err(|e| e.to_string())?;
        let lead = d.wheels[0].x;
        let behind = std::array::from_fn(|j| lead - d.wheels[j].x);
        let vehicle = Vehicle::new(d, values.f64(Var::gamma.vr())).map_err(|e| e.to_string())?;
        let speed = values.f64(Var::speed.vr());
        let start = Travel { excess: 0.0, speed };
        Ok(Self {
            trial: vehicle.state().clone(),
            vehicle,
            speed,
            x_start: values.f64(Var::x_start.vr()),
            behind,
            loads,
            rails,
            travel: start,
            travel_trial: start,
            sensitivity: None,
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let dt = point.dt;
        let jh = self.sensitivity(dt)?;
        // The profile: as given, or the contact state with the track's map.
        let given = DVector::from_fn(WHEELS, |i, _| v.f64(Var::y_1.vr() + i as u32));
        const _: () =
            fmu_export::check_block(&[Var::y_1.vr(), Var::y_2.vr(), Var::y_3.vr(), Var::y_4.vr()]);
        let jt = DMatrix::from_fn(WHEELS, WHEELS, |i, j| {
            v.f64(Var::dw_dF_11.vr() + (WHEELS * i + j) as u32)
        });
        let y = if jt.iter().all(|x| *x == 0.0) {
            given
        } else {
            let track = AffineMaps {
                value: given,
                slope: jt,
                at: DVector::from_fn(WHEELS, |i, _| v.f64(Var::F_1_ref.vr() + i as u32)),
            };
            let zero = DVector::zeros(WHEELS);
            let free = DVector::from_vec(self.forces_for(dt, &zero)?);
            let forces = AffineMaps {
                value: free,
                slope: jh.clone(),
                at: zero,
            };
            solve_contacts(&forces, &track)
                .map_err(|e| e.to_string())?
                .0
        };
        self.trial = self.state_for(dt, &y)?;
        let f = self.rail_forces(&self.trial, &y);
        self.travel_trial = self.travel.step(dt, v.f64(Var::speed.vr()), self.speed)?;
        let x_lead = self.x_start + self.speed * point.elapsed + self.travel_trial.excess;
        let x: [f64; WHEELS] = std::array::from_fn(|j| x_lead - self.behind[j]);
        let now = v.f64(0);
        // Held inputs: the sensors are those of the committed state (the
        // last doStep's point, h ago); the forces are the pending step's
        // with the held profile, the best guess a plain exchange can pass on.
        let (s, t_outputs) = match dt {
            Some(h) if point.inputs_held() => (self.vehicle.state(), now - h),
            _ => (&self.trial, now),
        };
        let r = self.vehicle.read(s);
        fmu_export::set_outputs!(v,
            Var::acc_s => r[0],
            Var::pitch_rate => r[1],
            Var::acc_bogie_1 => r[2],
            Var::pitch_rate_bogie_1 => r[3],
            Var::acc_bogie_2 => r[4],
            Var::pitch_rate_bogie_2 => r[5],
            Var::acc_axle_1 => r[6],
            Var::acc_axle_2 => r[7],
            Var::acc_axle_3 => r[8],
            Var::acc_axle_4 => r[9],
            Var::x_1 => x[0],
            Var::x_2 => x[1],
            Var::x_3 => x[2],
            Var::x_4 => x[3],
            Var::F_1 => f[0],
            Var::F_2 => f[1],
            Var::F_3 => f[2],
            Var::F_4 => f[3],
            Var::axle_speed => self.travel_trial.speed,
            Var::t_outputs => t_outputs,
            Var::dF_dy_11 => jh[(0, 0)],
            Var::dF_dy_12 => jh[(0, 1)],
            Var::dF_dy_13 => jh[(0, 2)],
            Var::dF_dy_14 => jh[(0, 3)],
            Var::dF_dy_21 => jh[(1, 0)],
            Var::dF_dy_22 => jh[(1, 1)],
            Var::dF_dy_23 => jh[(1, 2)],
            Var::dF_dy_24 => jh[(1, 3)],
            Var::dF_dy_31 => jh[(2, 0)],
            Var::dF_dy_32 => jh[(2, 1)],
            Var::dF_dy_33 => jh[(2, 2)],
            Var::dF_dy_34 => jh[(2, 3)],
            Var::dF_dy_41 => jh[(3, 0)],
            Var::dF_dy_42 => jh[(3, 1)],
            Var::dF_dy_43 => jh[(3, 2)],
            Var::dF_dy_44 => jh[(3, 3)],
            Var::y_1_ref => y[0],
            Var::y_2_ref => y[1],
            Var::y_3_ref => y[2],
            Var::y_4_ref => y[3],
        );
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        self.vehicle
            .set_state(self.trial.clone())
            .map_err(|e| e.to_string())?;
        self.travel = self.travel_trial;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        let s = self.vehicle.state();
        let mut out: Vec<f64> = s.u.iter().chain(&s.v).chain(&s.a).copied().collect();
        out.extend(self.travel.to_array());
        out
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        let n = self.vehicle.model().dofs.len();
        let bad = || {
            format!(
                "state must be {} finite numbers (u, u', u'' of the {n} degrees of freedom, distance and speed)",
                3 * n + 2
            )
        };
        if state.len() != 3 * n + 2 || !state.iter().all(|x| x.is_finite()) {
            return Err(bad());
        }
        let s = State {
            u: DVector::from_column_slice(&state[..n]),
            v: DVector::from_column_slice(&state[n..2 * n]),
            a: DVector::from_column_slice(&state[2 * n..3 * n]),
        };
        let travel = Travel::from_slice(&state[3 * n..]).ok_or_else(bad)?;
        self.vehicle
            .set_state(s.clone())
            .map_err(|e| e.to_string())?;
        self.trial = s;
        self.travel = travel;
        self.travel_trial = travel;
        Ok(())
    }
}

impl CoachFmu {
    // ∂F/∂y for the step `dt`, computed once per step size.
    fn sensitivity(&mut self, dt: Option<f64>) -> Result<DMatrix<f64>, String> {
        match &self.sensitivity {
            Some((at, jh)) if *at == dt => Ok(jh.clone()),
            _ => {
                let jh = self
                    .vehicle
                    .force_sensitivity(dt)
                    .map_err(|e| e.to_string())?
                    / self.rails;
                self.sensitivity = Some((dt, jh.clone()));
                Ok(jh)
            }
        }
    }

    // The state of the step `dt` (None: static equilibrium) on `y`.
    fn state_for(&mut self, dt: Option<f64>, y: &DVector<f64>) -> Result<State, String> {
        match dt {
            None => self.vehicle.static_state(y.as_slice()),
            Some(h) => self.vehicle.trial(h, y.as_slice()),
        }
        .map_err(|e| e.to_string())
    }

    // The rail forces of the step `dt` on the profile `y`.
    fn forces_for(&mut self, dt: Option<f64>, y: &DVector<f64>) -> Result<Vec<f64>, String> {
        let s = self.state_for(dt, y)?;
        Ok(self.rail_forces(&s, y))
    }

    // A rail's share of each wheelset's force in `state` on the profile `y`.
    fn rail_forces(&self, state: &State, y: &DVector<f64>) -> Vec<f64> {
        self.vehicle
            .contact_forces(state, y.as_slice(), &self.loads)
            .iter()
            .map(|f| f / self.rails)
            .collect()
    }
}

export_fmu!(CoachFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(CoachFmu, ["Units and signs", "Coach", "Newmark"]);
