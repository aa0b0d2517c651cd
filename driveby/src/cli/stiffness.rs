//! `driveby stiffness`: support stiffness separated from geometry.

use std::path::PathBuf;

use clap::Args;
use driveby::stiffness::{stiffness, StiffnessInput};
use driveby::Error;
use driveby_core::track::rail::TrackParams;

use super::args::OutputArgs;

/// `driveby stiffness PROFILE... --load N...`.
#[derive(Args, Debug, Clone)]
pub struct StiffnessArgs {
    /// The profiles (at least 2 loads between them).
    #[arg(required = true, num_args = 1..)]
    profiles: Vec<PathBuf>,
    /// Each profile's front-axle load, N, in the profiles' order.
    #[arg(long = "load", required = true)]
    loads: Vec<f64>,
    /// Each profile's rear-axle load, N: its `y_2` column is used too.
    #[arg(long = "rear-load")]
    rear_loads: Vec<f64>,
    /// The track's nominal support stiffness per sleeper, N/m (the paper's 7e7).
    #[arg(long, default_value_t = 7.0e7)]
    k_support: f64,
    /// Sleeper spacing, m.
    #[arg(long, default_value_t = 0.6)]
    sleeper_spacing: f64,
    #[command(flatten)]
    output: OutputArgs,
}

impl StiffnessArgs {
    pub fn run(&self) -> Result<(), Error> {
        let (profiles, loads, rear) = (&self.profiles, &self.loads, &self.rear_loads);
        if loads.len() != profiles.len() || !(rear.is_empty() || rear.len() == profiles.len()) {
            return Err(Error::Input(format!(
                "{} profiles need {0} --load values (and as many --rear-load, or none); got {} and {}",
                profiles.len(),
                loads.len(),
                rear.len()
            )));
        }
        let inputs: Vec<StiffnessInput> = profiles
            .iter()
            .enumerate()
            .map(|(i, p)| StiffnessInput {
                profile: p.clone(),
                load: loads[i],
                rear_load: rear.get(i).copied(),
            })
            .collect();
        let track = TrackParams {
            k_support: self.k_support,
            sleeper_spacing: self.sleeper_spacing,
            ..TrackParams::default()
        };
        let r = stiffness(&inputs, &track, &self.output.out)?;
        let zones: Vec<String> = r
            .zones
            .iter()
            .map(|z| {
                format!(
                    "{:.1}-{:.1} m, {:.0} +- {:.0} % lost",
                    z.start,
                    z.end,
                    100.0 * z.loss,
                    100.0 * z.loss_std
                )
            })
            .collect();
        self.output.say(format!(
            "stiffness: mapped {:.1}-{:.1} m, a bay's scatter {:.1} % of the nominal compliance; {} -> {}",
            r.mapped_m.0,
            r.mapped_m.1,
            100.0 * r.relative_scatter,
            if zones.is_empty() {
                "no soft zone".to_string()
            } else {
                zones.join(", ")
            },
            r.outputs[0].display()
        ));
        Ok(())
    }
}
