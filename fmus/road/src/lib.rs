//! Road FMU: an ISO 8608 random profile (or a measured CSV profile) read
//! under each axle. A rigid road has no dynamics: the outputs follow the
//! inputs at once. After a step, until the master sets the positions, the
//! axles are predicted to have moved on at the `speed` input, so a master
//! that exchanges after stepping still reads the profile of the current time.

use std::path::Path;

use driveby_core::profile::road::{Profile, RoadSpec};
use fmu_export::{export_fmu, Kind, Model, ModelInfo, Point, Start, Terminal, Values, Variable};

fmu_export::variables! {
    /// The variables, in value-reference order.
    pub enum Var {
        time = Variable::TIME,
        Gd_n0 = Variable::parameter(
            "Gd_n0",
            8e-6,
            Some("m3"),
            "Displacement PSD at n_0 (class A: 8e-6)",
        ),
        n_0 = Variable::parameter("n_0", 0.1, Some("1/m"), "Reference spatial frequency"),
        waviness = Variable::parameter("waviness", 2.0, None, "PSD exponent w"),
        n_min = Variable::parameter("n_min", 0.01, Some("1/m"), "Lowest spatial frequency"),
        n_max = Variable::parameter("n_max", 10.0, Some("1/m"), "Highest spatial frequency"),
        seed = Variable::parameter("seed", 0.0, None, "Seed of the random phases")
            .with_start(Kind::UInt64, Start::U64(1)),
        smoothing_length = Variable::parameter(
            "smoothing_length",
            0.24,
            Some("m"),
            "Tyre-patch moving average length",
        ),
        length = Variable::parameter(
            "length",
            110.0,
            Some("m"),
            "Profile length: it spans [0, length]",
        ),
        profile_file = Variable::parameter(
            "profile_file",
            0.0,
            None,
            "CSV file (x, y) replacing the generated profile",
        )
        .with_start(Kind::String, Start::Str("")),
        x_1 = Variable::input("x_1", 0.0, "m", "Position of axle 1"),
        x_2 = Variable::input("x_2", 0.0, "m", "Position of axle 2"),
        y_1 = Variable::output("y_1", "m", "Profile under axle 1, up positive", &[Var::x_1.vr(), Var::speed.vr()]),
        y_2 = Variable::output("y_2", "m", "Profile under axle 2, up positive", &[Var::x_2.vr(), Var::speed.vr()]),
        speed = Variable::input(
            "speed",
            0.0,
            "m/s",
            "Speed of the axles along the road: while the inputs are held after a step, the \
             positions are predicted to have moved on at it (0: held where they were)",
        ),
    }
}

/// The Road FMU's model.
#[derive(Clone)]
pub struct RoadFmu {
    profile: Profile,
}

fn spec(v: &Values) -> RoadSpec {
    RoadSpec {
        gd_n0: v.f64(Var::Gd_n0.vr()),
        n_0: v.f64(Var::n_0.vr()),
        waviness: v.f64(Var::waviness.vr()),
        n_min: v.f64(Var::n_min.vr()),
        n_max: v.f64(Var::n_max.vr()),
        seed: v.u64(Var::seed.vr()),
        smoothing_length: v.f64(Var::smoothing_length.vr()),
        length: v.f64(Var::length.vr()),
        ..RoadSpec::default()
    }
}

impl Model for RoadFmu {
    const INFO: ModelInfo = ModelInfo {
        name: "Road",
        identifier: "Road",
        token: "{c41a7e2d-6f93-4b1c-8e07-3d5b9a2f6c03}",
        description: "ISO 8608 random road profile (random-phase cosines, tyre-patch \
                      moving average) or a measured CSV profile",
        units: fmu_shared::UNITS,
        default_step: fmu_shared::DEFAULT_STEP,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;

    const TERMINALS: &'static [Terminal] = &[
        fmu_shared::terminal!(
            "contact_1",
            CONTACT,
            "The road under wheel 1: connect to a HalfCar contact_1",
            {
                position: Var::x_1,
                surface: Var::y_1,
            }
        ),
        fmu_shared::terminal!(
            "contact_2",
            CONTACT,
            "The road under wheel 2: connect to a HalfCar contact_2",
            {
                position: Var::x_2,
                surface: Var::y_2,
            }
        ),
        fmu_shared::terminal!(
            "travel",
            TRAVEL,
            "The wheels' speed along the road",
            {
                speed: Var::speed,
            }
        ),
    ];

    fn validate(values: &Values) -> Result<(), String> {
        if values.string(Var::profile_file.vr()).is_empty() {
            spec(values).validate().map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn build(values: &Values, resources: Option<&Path>) -> Result<Self, String> {
        let file = values.string(Var::profile_file.vr());
        let profile = if file.is_empty() {
            spec(values).generate()
        } else {
            Profile::from_csv_file(&fmu_shared::locate(&file, resources))
        }
        .map_err(|e| e.to_string())?;
        Ok(Self { profile })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        // Held after a step, the axles have moved on at the given speed.
        let advance = v.f64(Var::speed.vr()) * point.input_age;
        let axles = [(Var::x_1, Var::y_1), (Var::x_2, Var::y_2)];
        for (i, (x, y_out)) in axles.into_iter().enumerate() {
            let y = self
                .profile
                .elevation(v.f64(x.vr()) + advance)
                .map_err(|e| format!("x_{}: {e}", i + 1))?;
            v.set_f64(y_out.vr(), y);
        }
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        Ok(())
    }

    // A rigid road has no dynamic state.
    fn save_state(&self) -> Vec<f64> {
        Vec::new()
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        if state.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "a road has no dynamic state, got {} numbers",
                state.len()
            ))
        }
    }
}

export_fmu!(RoadFmu);

#[cfg(test)]
fmu_checks::fmu_tests!(RoadFmu, ["Units and signs", "Road"]);
