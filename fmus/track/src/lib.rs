//! Track FMU: the paper's beam-on-elastic-foundation railway track with
//! two moving wheel loads, or four (`loads = 4`: a coach's wheelsets,
//! `x_3`, `x_4`, `F_3`, `F_4` and the maps' rows and columns 3 and 4).
//! Setting the loads again at the same communication point re-solves only
//! the contact part, so a master's fixed-point iteration costs O(1) per
//! pass after the first.
//!
//! After a step, until the master sets inputs, the loads are predicted to
//! have moved on at the `speed` input, and `w_1`, `w_2` are the pending
//! step's displacements there under the held loads `F_ref`; `dw_dF` is how
//! they change with the loads: w(F) = w + dw_dF (F − F_ref). A vehicle that
//! publishes its own map (`dF_dy`, `y_ref`) closes the contact in one
//! exchange; left unconnected, those inputs are zero and `F_1`, `F_2` are
//! taken as they are.

use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::Profile;
use driveby_core::track::rail::{RailState, TrackParams};
use driveby_core::track::window::WindowedTrack;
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

// Every input: the outputs that depend on them depend on all.
const INPUTS: &[u32] = &fmu_shared::concat::<11, 18, 29>(SURFACE.all(), Var::FOUR_LOAD_INPUTS);

// The geometry's outputs at the four loads.
const R: [u32; 4] = [Var::r_1.vr(), Var::r_2.vr(), Var::r_3.vr(), Var::r_4.vr()];

// What the geometry under the loads depends on.
const POSITIONS: &[u32] = &[Var::x_1.vr(), Var::x_2.vr(), Var::speed.vr()];

fmu_shared::surface_variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        length = Variable::parameter(
            "length",
            140.0,
            Some("m"),
            "Rail span [0, length] where loads may stand",
        ),
        sleeper_spacing = Variable::parameter("sleeper_spacing", 0.6, Some("m"), "Sleeper spacing"),
        EI = Variable::parameter(
            "EI",
            6.4155e6,
            Some("N.m2"),
            "Rail bending stiffness (UIC60)",
        ),
        rail_mass = Variable::parameter(
            "rail_mass",
            60.21,
            Some("kg/m"),
            "Rail mass per length (UIC60)",
        ),
        k_support = Variable::parameter(
            "k_support",
            7e7,
            Some("N/m"),
            "Support stiffness per sleeper",
        ),
        c_support = Variable::parameter(
            "c_support",
            0.0,
            Some("N.s/m"),
            "Support damping per sleeper",
        ),
        damage_start = Variable::parameter("damage_start", 60.0, Some("m"), "Start of the damage zone"),
        damage_end = Variable::parameter("damage_end", 65.0, Some("m"), "End of the damage zone"),
        damage_loss = Variable::parameter(
            "damage_loss",
            0.0,
            None,
            "Fraction of support stiffness lost in the zone, [0, 1)",
        ),
        gamma = Variable::parameter(
            "gamma",
            0.5,
            None,
            "Newmark gamma (beta = (0.5 + gamma)^2 / 4)",
        ),
        elements_per_spacing = Variable::parameter(
            "elements_per_spacing",
            0.0,
            None,
            "Beam elements per sleeper spacing",
        )
        .with_start(Kind::Int32, Start::I32(1)),
        window_half_length = Variable::parameter(
            "window_half_length",
            0.0,
            Some("m"),
            "Model only this far either side of the loads (0: the whole rail; 30 is exact to 1e-9 m \
             with support damping; needs gamma > 0.5)",
        ),
        ..SURFACE(
            INPUTS,
            "Rail top at x_1, up positive: its displacement plus its geometry r_1 (the loaded \
             profile the wheel rides)",
            "Rail top at x_2: displacement plus r_2",
        ),
        geometry_class = Variable::parameter(
            "geometry_class",
            0.0,
            None,
            "The rail's unloaded vertical geometry: 0 flat, 1-6 an FRA class's spectrum \
             (6 the best), wavelengths 1-70 m",
        )
        .with_start(Kind::Int32, Start::I32(0)),
        geometry_seed = Variable::parameter(
            "geometry_seed",
            0.0,
            None,
            "Seed of the geometry's phases",
        )
        .with_start(Kind::Int32, Start::I32(1)),
        r_1 = Variable::output("r_1", "m", "The rail's geometry at x_1 (0 when flat)", POSITIONS),
        r_2 = Variable::output("r_2", "m", "The rail's geometry at x_2", POSITIONS),
        geometry_file = Variable::parameter(
            "geometry_file",
            0.0,
            None,
            "CSV file (x, y) of a measured rail geometry, up positive; replaces geometry_class",
        )
        .with_start(Kind::String, Start::Str("")),
        ..FOUR_LOADS(INPUTS),
        r_3 = Variable::output("r_3", "m", "The rail's geometry at x_3 (loads = 4)", POSITIONS),
        r_4 = Variable::output("r_4", "m", "The rail's geometry at x_4 (loads = 4)", POSITIONS),
    }
}

/// The Track FMU's model.
#[derive(Clone)]
pub struct TrackFmu {
    track: WindowedTrack,
    geometry: Option<Profile>,
    // The (step, positions) the track is prepared for, and the forces of
    // the last calculation, which commit uses.
    prepared: Option<(Option<f64>, Vec<f64>)>,
    forces: Vec<f64>,
    // Four loads (`loads = 4`) rather than two.
    four: bool,
}

fn params(v: &Values) -> TrackParams {
    TrackParams {
        length: v.f64(Var::length.vr()),
        sleeper_spacing: v.f64(Var::sleeper_spacing.vr()),
        ei: v.f64(Var::EI.vr()),
        rail_mass: v.f64(Var::rail_mass.vr()),
        k_support: v.f64(Var::k_support.vr()),
        c_support: v.f64(Var::c_support.vr()),
        damage_start: v.f64(Var::damage_start.vr()),
        damage_end: v.f64(Var::damage_end.vr()),
        damage_loss: v.f64(Var::damage_loss.vr()),
        elements_per_spacing: usize::try_from(v.i32(Var::elements_per_spacing.vr())).unwrap_or(0),
    }
}

impl Model for TrackFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Track",
        identifier: "Track",
        token: "{9d3e1f47-2c6b-4e8a-b0d5-7a4c2e9f1b02}",
        description: "Beam-on-elastic-foundation railway track: UIC60 rail (Euler-Bernoulli, \
                      consistent mass), a spring and damper at every sleeper, damage zone",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    // The step is linear in the loads at given positions (with or without
    // the vehicle's map); the scale is a wheel load.
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[(Var::F_1.vr(), 1e5), (Var::F_2.vr(), 1e5)];

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "contact_1",
            CONTACT,
            "The rail under wheel 1: connect to a HalfCar contact_1",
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
            "The rail under wheel 2: connect to a HalfCar contact_2",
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
            "The wheels' speed along the rail",
            {
                speed: Var::speed,
            }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        params(values).validate().map_err(|e| e.to_string())?;
        Var::FOUR_LOADS.four(values)?;
        let w = values.f64(Var::window_half_length.vr());
        if !(w.is_finite() && w >= 0.0) {
            return Err(format!("window_half_length = {w} must be finite and >= 0"));
        }
        if w > 0.0 && values.f64(Var::gamma.vr()) <= 0.5 {
            return Err(format!(
                "gamma = {} must be > 0.5 with window_half_length > 0 (0.51 suffices): a moving \
                 window pumps the undamped high-frequency rail modes of gamma = 0.5",
                values.f64(Var::gamma.vr())
            ));
        }
        driveby_core::Newmark::new(values.f64(Var::gamma.vr())).map_err(|e| e.to_string())?;
        let class = values.i32(Var::geometry_class.vr());
        if !(0..=6).contains(&class) {
            return Err(format!(
                "geometry_class = {class} must be 0 (flat) or an FRA class 1 to 6"
            ));
        }
        Ok(())
    }

    fn build(values: &Values, resources: Option<&std::path::Path>) -> Result<Self, String> {
        let w = values.f64(Var::window_half_length.vr());
        let track = WindowedTrack::new(
            params(values),
            values.f64(Var::gamma.vr()),
            (w > 0.0).then_some(w),
        )
        .map_err(|e| e.to_string())?;
        let class = values.i32(Var::geometry_class.vr());
        let file = values.string(Var::geometry_file.vr());
        let geometry = if !file.is_empty() {
            let path = fmu_shared::locate(&file, resources);
            Some(
                Profile::from_csv_file(&path)
                    .map_err(|e| format!("geometry_file {}: {e}", path.display()))?,
            )
        } else if class == 0 {
            None
        } else {
            let spec = GeometrySpec {
                class: u8::try_from(class).map_err(|e| e.to_string())?,
                length: values.f64(Var::length.vr()),
                // The seed's bits as they are: any Int32 is a seed.
                seed: u64::from(values.i32(Var::geometry_seed.vr()) as u32),
                ..GeometrySpec::default()
            };
            Some(spec.generate().map_err(|e| format!("rail geometry: {e}"))?)
        };
        Ok(Self {
            track,
            geometry,
            prepared: None,
            forces: vec![0.0; 2],
            four: Var::FOUR_LOADS.four(values)?,
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        if self.four {
            return self.calculate_four(v, point);
        }
        let dt = point.dt;
        let x = SURFACE.positions(v, &point);
        self.prepare(dt, &x)?;
        let r = match &self.geometry {
            None => Vector2::zeros(),
            Some(g) => Vector2::new(
                g.elevation(x[0]).map_err(|e| e.to_string())?,
                g.elevation(x[1]).map_err(|e| e.to_string())?,
            ),
        };
        // The rail top: the free deflection plus the geometry.
        let (free, jt) = self.map()?;
        let free = free + r;
        // The loads: as given, or the contact state with the vehicle's map.
        let f = SURFACE.forces(v, free, jt)?;
        let w = self
            .track
            .deflections(&[f[0], f[1]])
            .map_err(|e| e.to_string())?;
        let w = Vector2::new(w[0], w[1]) + r;
        self.forces = vec![f[0], f[1]];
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
        fmu_export::set_outputs!(v, Var::r_1 => r[0], Var::r_2 => r[1]);
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        // calculate ran for this step just before (the layer guarantees it),
        // so the prepared step and the forces are those of the outputs.
        self.track
            .commit(&self.forces)
            .map_err(|e| format!("the rail refused the step: {e}"))?;
        self.prepared = None;
        Ok(())
    }

    // The window's first sleeper and length, the last committed loads
    // (count, positions, forces), then u, u̇, ü of the window's DOFs.
    fn save_state(&self) -> Vec<f64> {
        let (first, spacings, s) = self.track.state();
        let (x, f) = self.track.committed_loads();
        let mut out = vec![first as f64, spacings as f64, x.len() as f64];
        out.extend_from_slice(x);
        out.extend_from_slice(f);
        out.extend_from_slice(&s.u);
        out.extend_from_slice(&s.v);
        out.extend_from_slice(&s.a);
        out
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        let bad = || "rail state does not fit this track".to_string();
        if state.len() < 3 || !state.iter().all(|x| x.is_finite()) {
            return Err(bad());
        }
        let count = |x: f64| (x >= 0.0 && x.fract() == 0.0 && x < 1e9).then_some(x as usize);
        let first = count(state[0]).ok_or_else(bad)?;
        let spacings = count(state[1]).ok_or_else(bad)?;
        let m = count(state[2]).ok_or_else(bad)?;
        let loads = state.get(3..3 + 2 * m).ok_or_else(bad)?;
        let rest = &state[3 + 2 * m..];
        let n = 2 * (spacings * self.track.params().elements_per_spacing + 1);
        if rest.len() != 3 * n {
            return Err(bad());
        }
        let rail = RailState {
            u: rest[..n].to_vec(),
            v: rest[n..2 * n].to_vec(),
            a: rest[2 * n..].to_vec(),
        };
        self.track
            .set_state(first, spacings, rail)
            .map_err(|e| e.to_string())?;
        self.track
            .set_committed_loads(loads[..m].to_vec(), loads[m..].to_vec());
        self.prepared = None;
        Ok(())
    }
}

impl TrackFmu {
    // Prepares the step `dt` with the loads at `x`, unless it is prepared
    // for them (positions within a picometre: a master's and a held
    // prediction's differ in rounding).
    fn prepare(&mut self, dt: Option<f64>, x: &[f64]) -> Result<(), String> {
        let same =
            matches!(&self.prepared, Some((pdt, p)) if *pdt == dt && fmu_shared::same_points(p, x));
        if !same {
            self.prepared = None;
            self.track.prepare(dt, x).map_err(|e| e.to_string())?;
            self.prepared = Some((dt, x.to_vec()));
        }
        Ok(())
    }

    // calculate with four loads (a coach's wheelsets): the two loads' rules
    // at four, the contact with the vehicle's 4×4 map where it gives one.
    fn calculate_four(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let four = Var::FOUR_LOADS;
        let x = four.positions(v, &point);
        self.prepare(point.dt, &x)?;
        let r = x
            .iter()
            .map(|&xi| match &self.geometry {
                None => Ok(0.0),
                Some(g) => g.elevation(xi).map_err(|e| e.to_string()),
            })
            .collect::<Result<Vec<f64>, String>>()?;
        let (z0, h) = self
            .track
            .free_deflection_and_compliance()
            .ok_or("the track is not prepared for the step")?;
        // The rail top: the free deflection plus the geometry.
        let (free, jt) = fmu_shared::surface_map_four(z0, h);
        let f = four.forces(v, free + DVector::from_column_slice(&r), &jt)?;
        let deflection = self
            .track
            .deflections(f.as_slice())
            .map_err(|e| e.to_string())?;
        let w: Vec<f64> = deflection.iter().zip(&r).map(|(d, r)| d + r).collect();
        four.write(v, &w, &jt, &f);
        for (&vr, ri) in R.iter().zip(&r) {
            v.set_f64(vr, *ri);
        }
        self.forces = f.iter().copied().collect();
        Ok(())
    }

    // The prepared step's free displacements at the loads and dw/dF there.
    fn map(&self) -> Result<(Vector2<f64>, Matrix2<f64>), String> {
        let (z0, h) = self
            .track
            .free_deflection_and_compliance()
            .ok_or("the track is not prepared for the step")?;
        Ok(fmu_shared::surface_map(z0, h))
    }
}

export_fmu!(TrackFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(
    TrackFmu,
    [
        "Units and signs",
        "Track",
        "Window for long lines",
        "Newmark"
    ]
);
