//! Track FMU: the paper's beam-on-elastic-foundation railway track with
//! two moving wheel loads. Setting the loads again at the same
//! communication point re-solves only the 2×2 contact part, so a master's
//! fixed-point iteration costs O(1) per pass after the first.

use driveby_core::track::{RailState, Track, TrackParams};
use fmu_export::{export_fmu, Kind, Model, ModelInfo, Start, Values, Variable};

const GAMMA: u32 = 10;
const ELEMENTS: u32 = 11;
const X_1: u32 = 12;
const F_1: u32 = 14;
const W_1: u32 = 16;
const INPUTS: &[u32] = &[12, 13, 14, 15];

/// The Track FMU's model.
#[derive(Clone)]
pub struct TrackFmu {
    track: Track,
    // The (step, positions) the track is prepared for, and the forces of
    // the last calculation, which commit uses.
    prepared: Option<(Option<f64>, [f64; 2])>,
    forces: [f64; 2],
}

fn params(v: &Values) -> TrackParams {
    TrackParams {
        length: v.f64(1),
        sleeper_spacing: v.f64(2),
        ei: v.f64(3),
        rail_mass: v.f64(4),
        k_support: v.f64(5),
        c_support: v.f64(6),
        damage_start: v.f64(7),
        damage_end: v.f64(8),
        damage_loss: v.f64(9),
        elements_per_spacing: usize::try_from(v.i32(ELEMENTS)).unwrap_or(0),
    }
}

impl Model for TrackFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Track",
        identifier: "Track",
        token: "{9d3e1f47-2c6b-4e8a-b0d5-7a4c2e9f1b02}",
        description: "Beam-on-elastic-foundation railway track: UIC60 rail (Euler-Bernoulli, \
                      consistent mass), a spring and damper at every sleeper, damage zone",
    };
    const VARIABLES: &'static [Variable] = &[
        Variable::TIME,
        Variable::parameter(
            "length",
            140.0,
            Some("m"),
            "Rail span [0, length] where loads may stand",
        ),
        Variable::parameter("sleeper_spacing", 0.6, Some("m"), "Sleeper spacing"),
        Variable::parameter(
            "EI",
            6.4155e6,
            Some("N.m2"),
            "Rail bending stiffness (UIC60)",
        ),
        Variable::parameter(
            "rail_mass",
            60.21,
            Some("kg/m"),
            "Rail mass per length (UIC60)",
        ),
        Variable::parameter(
            "k_support",
            7e7,
            Some("N/m"),
            "Support stiffness per sleeper",
        ),
        Variable::parameter(
            "c_support",
            0.0,
            Some("N.s/m"),
            "Support damping per sleeper",
        ),
        Variable::parameter("damage_start", 60.0, Some("m"), "Start of the damage zone"),
        Variable::parameter("damage_end", 65.0, Some("m"), "End of the damage zone"),
        Variable::parameter(
            "damage_loss",
            0.0,
            None,
            "Fraction of support stiffness lost in the zone, [0, 1)",
        ),
        Variable::parameter(
            "gamma",
            0.5,
            None,
            "Newmark gamma (beta = (0.5 + gamma)^2 / 4)",
        ),
        Variable::parameter(
            "elements_per_spacing",
            0.0,
            None,
            "Beam elements per sleeper spacing",
        )
        .with_start(Kind::Int32, Start::I32(1)),
        Variable::input("x_1", 0.0, "m", "Position of load 1 (axle 1)"),
        Variable::input("x_2", 0.0, "m", "Position of load 2 (axle 2)"),
        Variable::input("F_1", 0.0, "N", "Load 1 on the rail, down positive"),
        Variable::input("F_2", 0.0, "N", "Load 2 on the rail, down positive"),
        Variable::output("w_1", "m", "Rail displacement at x_1, up positive", INPUTS),
        Variable::output("w_2", "m", "Rail displacement at x_2, up positive", INPUTS),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        params(values).validate().map_err(|e| e.to_string())?;
        driveby_core::Newmark::new(values.f64(GAMMA)).map_err(|e| e.to_string())?;
        Ok(())
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        let track = Track::new(params(values), values.f64(GAMMA)).map_err(|e| e.to_string())?;
        Ok(Self {
            track,
            prepared: None,
            forces: [0.0; 2],
        })
    }

    fn calculate(&mut self, v: &mut Values, dt: Option<f64>, _elapsed: f64) -> Result<(), String> {
        let x = [v.f64(X_1), v.f64(X_1 + 1)];
        let f = [v.f64(F_1), v.f64(F_1 + 1)];
        if self.prepared != Some((dt, x)) {
            self.prepared = None;
            self.track.prepare(dt, &x).map_err(|e| e.to_string())?;
            self.prepared = Some((dt, x));
        }
        let w = self.track.deflections(&f).map_err(|e| e.to_string())?;
        v.set_f64(W_1, w[0]);
        v.set_f64(W_1 + 1, w[1]);
        self.forces = f;
        Ok(())
    }

    fn commit(&mut self) {
        // calculate ran for this step just before (the layer guarantees it),
        // so the prepared step and the forces are those of the outputs.
        if self.track.commit(&self.forces).is_ok() {
            self.prepared = None;
        }
    }

    fn save_state(&self) -> Vec<f64> {
        let s = self.track.state();
        [s.u.as_slice(), &s.v, &s.a].concat()
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        let n = self.track.dofs();
        if state.len() != 3 * n || !state.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "rail state must be {} finite numbers, got {}",
                3 * n,
                state.len()
            ));
        }
        let rail = RailState {
            u: state[..n].to_vec(),
            v: state[n..2 * n].to_vec(),
            a: state[2 * n..].to_vec(),
        };
        self.track.set_state(rail).map_err(|e| e.to_string())?;
        self.prepared = None;
        Ok(())
    }
}

export_fmu!(TrackFmu);
