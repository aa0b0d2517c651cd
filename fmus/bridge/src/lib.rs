//! Bridge FMU: an Euler–Bernoulli beam on point supports (one span, or
//! continuous over up to four) with rigid ground before and after it,
//! under two moving wheel loads, or four (`loads = 4`: a coach's
//! wheelsets, with the road's `r_3`, `r_4`). Its contact interface is the Track FMU's,
//! so HalfCar couples to it the same way: `w_1`, `w_2` and their map
//! `dw_dF`, `F_ref` out; the vehicle's `dF_dy`, `y_ref` in, so one exchange
//! is exact. The road's height under each wheel (`r_1`, `r_2`, from a
//! Road) lies on the deck and off it alike. Besides, what sensors on the
//! bridge would read: the first span's midspan deflection and
//! acceleration, and the support reactions.

use driveby_core::track::bridge::{Bridge, BridgeParams, MAX_SPANS};
use fmu_export::{export_fmu, Kind, Model, ModelInfo, Point, Start, Terminal, Values, Variable};
use nalgebra::{DVector, Matrix2, Vector2};

// The contact inputs, for fmu_shared's surface logic.
const SURFACE: fmu_shared::SurfaceInputs = fmu_shared::SurfaceInputs::new(
    [Var::x_1.vr(), Var::x_2.vr()],
    [Var::F_1.vr(), Var::F_2.vr()],
    Var::speed.vr(),
    [
        Var::dF_dy_11.vr(),
        Var::dF_dy_12.vr(),
        Var::dF_dy_21.vr(),
        Var::dF_dy_22.vr(),
    ],
    [Var::y_1_ref.vr(), Var::y_2_ref.vr()],
);

// Every input, the contact's and the road's: the outputs that depend on
// them depend on all.
const INPUTS: &[u32] = &fmu_shared::concat::<13, 20, 33>(
    fmu_shared::concat::<11, 2, 13>(SURFACE.all(), [Var::r_1.vr(), Var::r_2.vr()]),
    fmu_shared::concat::<18, 2, 20>(Var::FOUR_LOAD_INPUTS, [Var::r_3.vr(), Var::r_4.vr()]),
);

// The road's height under each of four loads.
const ROAD: [u32; 4] = [Var::r_1.vr(), Var::r_2.vr(), Var::r_3.vr(), Var::r_4.vr()];

fmu_shared::surface_variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        start = Variable::parameter(
            "start",
            20.0,
            Some("m"),
            "Position of the first support on the line (the approach lies before it)",
        ),
        span_1 = Variable::parameter("span_1", 20.0, Some("m"), "Length of the first span"),
        span_2 = Variable::parameter(
            "span_2",
            0.0,
            Some("m"),
            "Length of the second span, continuous over the support (0: none)",
        ),
        span_3 = Variable::parameter("span_3", 0.0, Some("m"), "Length of the third span (0: none)"),
        span_4 = Variable::parameter("span_4", 0.0, Some("m"), "Length of the fourth span (0: none)"),
        EI = Variable::parameter("EI", 2.55e10, Some("N.m2"), "Bending stiffness of the deck"),
        mass = Variable::parameter("mass", 12_500.0, Some("kg/m"), "Mass per length of the deck"),
        zeta_1 = Variable::parameter(
            "zeta_1",
            0.02,
            None,
            "Damping ratio of the first mode (Rayleigh damping through zeta_1 and zeta_2)",
        ),
        zeta_2 = Variable::parameter("zeta_2", 0.02, None, "Damping ratio of the second mode"),
        damage_start = Variable::parameter(
            "damage_start",
            0.0,
            Some("m"),
            "Start of the damaged stretch, on the line",
        ),
        damage_end = Variable::parameter("damage_end", 0.0, Some("m"), "End of the damaged stretch"),
        damage_loss = Variable::parameter(
            "damage_loss",
            0.0,
            None,
            "Fraction of EI lost over the damaged stretch, [0, 1)",
        ),
        elements_per_span = Variable::parameter(
            "elements_per_span",
            0.0,
            None,
            "Beam elements per span",
        )
        .with_start(Kind::Int32, Start::I32(40)),
        gamma = Variable::parameter(
            "gamma",
            0.5,
            None,
            "Newmark gamma (beta = (0.5 + gamma)^2 / 4)",
        ),
        ..SURFACE(
            INPUTS,
            "Surface under load 1, up positive: the road's r_1 plus the deck's deflection \
             (0 on the approach and the exit)",
            "Surface under load 2: r_2 plus the deflection",
        ),
        w_mid = Variable::output(
            "w_mid",
            "m",
            "Deflection at the first span's middle, up positive",
            INPUTS,
        ),
        a_mid = Variable::output(
            "a_mid",
            "m/s2",
            "Vertical acceleration at the first span's middle",
            INPUTS,
        ),
        r_1 = Variable::input(
            "r_1",
            0.0,
            "m",
            "The road's height at x_1, on the approach, the deck and the exit alike \
             (connect a Road's y_1; 0: a flat line): w_1 is it plus the deflection",
        ),
        r_2 = Variable::input("r_2", 0.0, "m", "The road's height at x_2 (a Road's y_2)"),
        R_1 = Variable::output(
            "R_1",
            "N",
            "Reaction of the first support (at start), upward on the deck positive",
            INPUTS,
        ),
        R_2 = Variable::output("R_2", "N", "Reaction of the second support", INPUTS),
        R_3 = Variable::output("R_3", "N", "Reaction of the third support (0 with one span)", INPUTS),
        R_4 = Variable::output("R_4", "N", "Reaction of the fourth support (0 with fewer spans)", INPUTS),
        R_5 = Variable::output("R_5", "N", "Reaction of the fifth support (0 with fewer spans)", INPUTS),
        ..FOUR_LOADS(INPUTS),
        r_3 = Variable::input("r_3", 0.0, "m", "The road's height at x_3 (loads = 4)"),
        r_4 = Variable::input("r_4", 0.0, "m", "The road's height at x_4 (loads = 4)"),
    }
}

/// The Bridge FMU's model.
#[derive(Clone)]
pub struct BridgeFmu {
    bridge: Bridge,
    // The (step, positions) the bridge is prepared for, and the forces of
    // the last calculation, which commit uses.
    prepared: Option<(Option<f64>, Vec<f64>)>,
    forces: Vec<f64>,
    // Four loads (`loads = 4`) rather than two.
    four: bool,
}

fn params(v: &Values) -> BridgeParams {
    let spans: [f64; MAX_SPANS] = [
        v.f64(Var::span_1.vr()),
        v.f64(Var::span_2.vr()),
        v.f64(Var::span_3.vr()),
        v.f64(Var::span_4.vr()),
    ];
    BridgeParams {
        start: v.f64(Var::start.vr()),
        spans,
        ei: v.f64(Var::EI.vr()),
        mass: v.f64(Var::mass.vr()),
        damping: [v.f64(Var::zeta_1.vr()), v.f64(Var::zeta_2.vr())],
        elements_per_span: usize::try_from(v.i32(Var::elements_per_span.vr())).unwrap_or(0),
        damage_loss: v.f64(Var::damage_loss.vr()),
        damage_start: v.f64(Var::damage_start.vr()),
        damage_end: v.f64(Var::damage_end.vr()),
    }
}

impl Model for BridgeFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Bridge",
        identifier: "Bridge",
        token: "{5b8e2c71-9a4d-4f63-8e1b-2d7c6a9f0e14}",
        description: "Euler-Bernoulli bridge on point supports (one span or continuous), \
                      Rayleigh damping, a loss of EI, rigid ground before and after",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    // The step is linear in the loads at given positions; the scale is a
    // wheel load.
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[(Var::F_1.vr(), 1e5), (Var::F_2.vr(), 1e5)];

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "contact_1",
            CONTACT,
            "The deck under wheel 1: connect to a HalfCar contact_1",
            {
                position: Var::x_1,
                force: Var::F_1,
                surface: Var::w_1,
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
            "The deck under wheel 2: connect to a HalfCar contact_2",
            {
                position: Var::x_2,
                force: Var::F_2,
                surface: Var::w_2,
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
            "The wheels' speed along the line",
            {
                speed: Var::speed,
            }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        params(values).validate().map_err(|e| e.to_string())?;
        driveby_core::Newmark::new(values.f64(Var::gamma.vr())).map_err(|e| e.to_string())?;
        Var::FOUR_LOADS.four(values)?;
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        let bridge =
            Bridge::new(params(values), values.f64(Var::gamma.vr())).map_err(|e| e.to_string())?;
        Ok(Self {
            bridge,
            prepared: None,
            forces: vec![0.0; 2],
            four: Var::FOUR_LOADS.four(values)?,
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let dt = point.dt;
        let x = if self.four {
            Var::FOUR_LOADS.positions(v, &point)
        } else {
            SURFACE.positions(v, &point).to_vec()
        };
        let same = matches!(&self.prepared, Some((pdt, p)) if *pdt == dt && fmu_shared::same_points(p, &x));
        if !same {
            self.prepared = None;
            self.bridge.prepare(dt, &x).map_err(|e| e.to_string())?;
            self.prepared = Some((dt, x));
        }
        // The surface: the road's height plus the deck's deflection.
        if self.four {
            let r: Vec<f64> = ROAD.iter().map(|&vr| v.f64(vr)).collect();
            let (z0, h) = self
                .bridge
                .free_deflection_and_compliance()
                .ok_or("the bridge is not prepared for the step")?;
            let (free, jt) = fmu_shared::surface_map_four(z0, h);
            let f = Var::FOUR_LOADS.forces(v, free + DVector::from_column_slice(&r), &jt)?;
            self.forces = f.iter().copied().collect();
            let deflection = self
                .bridge
                .deflections(&self.forces)
                .map_err(|e| e.to_string())?;
            let w: Vec<f64> = deflection.iter().zip(&r).map(|(d, r)| d + r).collect();
            Var::FOUR_LOADS.write(v, &w, &jt, &f);
        } else {
            let r = Vector2::new(v.f64(Var::r_1.vr()), v.f64(Var::r_2.vr()));
            let (free, jt) = self.map()?;
            let f = SURFACE.forces(v, free + r, jt)?;
            self.forces = vec![f[0], f[1]];
            let deflection = self
                .bridge
                .deflections(&self.forces)
                .map_err(|e| e.to_string())?;
            let w = [r[0] + deflection[0], r[1] + deflection[1]];
            fmu_export::set_outputs!(v,
                Var::w_1 => w[0],
                Var::w_2 => w[1],
                Var::dw_dF_11 => jt[(0, 0)],
                Var::dw_dF_12 => jt[(0, 1)],
                Var::dw_dF_21 => jt[(1, 0)],
                Var::dw_dF_22 => jt[(1, 1)],
                Var::F_1_ref => f[0],
                Var::F_2_ref => f[1],
            );
        }
        let mut reactions = [0.0; MAX_SPANS + 1];
        for (out, r) in reactions.iter_mut().zip(
            self.bridge
                .pending_reactions(&self.forces)
                .map_err(|e| e.to_string())?,
        ) {
            *out = r;
        }
        let p = self.bridge.params();
        let middle = p.start + 0.5 * p.spans[0];
        let (w_mid, a_mid) = self
            .bridge
            .pending_at(middle, &self.forces)
            .map_err(|e| e.to_string())?;
        fmu_export::set_outputs!(v, Var::w_mid => w_mid, Var::a_mid => a_mid);
        fmu_export::set_outputs!(v,
            Var::R_1 => reactions[0],
            Var::R_2 => reactions[1],
            Var::R_3 => reactions[2],
            Var::R_4 => reactions[3],
            Var::R_5 => reactions[4],
        );
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        // calculate ran for this step just before (the layer guarantees it).
        self.bridge
            .commit(&self.forces)
            .map_err(|e| format!("the bridge refused the step: {e}"))?;
        self.prepared = None;
        Ok(())
    }

    // q, q̇, q̈ of every mode.
    fn save_state(&self) -> Vec<f64> {
        self.bridge.state()
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        self.bridge.set_state(state).map_err(|e| e.to_string())?;
        self.prepared = None;
        Ok(())
    }
}

impl BridgeFmu {
    // The prepared step's free deflections at the loads and dw/dF there.
    fn map(&self) -> Result<(Vector2<f64>, Matrix2<f64>), String> {
        let (z0, h) = self
            .bridge
            .free_deflection_and_compliance()
            .ok_or("the bridge is not prepared for the step")?;
        Ok(fmu_shared::surface_map(z0, h))
    }
}

export_fmu!(BridgeFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(BridgeFmu, ["Units and signs", "Bridge", "Newmark"]);
