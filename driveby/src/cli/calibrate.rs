//! `driveby calibrate`: the vehicle's parameters from a recorded pass.

use std::path::PathBuf;

use clap::Args;
use driveby::calibrate::CalibrateInput;
use driveby::Error;
use driveby_app::recorded::read_pass;

use super::args::{NoiseArgs, OutputArgs, VehicleArgs};

/// `driveby calibrate PASS (--known-profile FILE | --self)`.
#[derive(Args, Debug, Clone)]
pub struct CalibrateArgs {
    /// The pass.
    pass: PathBuf,
    /// The surveyed section's profile, CSV of x, y (m), that the pass rode.
    #[arg(long, required_unless_present = "self_consistent")]
    known_profile: Option<PathBuf>,
    /// No survey: the vehicle whose front and rear profile estimates agree a wheelbase
    /// apart (a rigid road). Finds the body, not the wheels: see the JSON's caution.
    #[arg(
        long = "self",
        conflicts_with_all = ["model_substeps", "known_profile"]
    )]
    self_consistent: bool,
    /// Hold a parameter, at its start value or at VALUE (NAME or NAME=VALUE; repeat)
    /// [m_s: one mass, stiffness or damping must be held, they share a free scale].
    #[arg(long = "fix")]
    fix: Vec<String>,
    /// Internal model steps per sample.
    #[arg(long, default_value_t = 4)]
    model_substeps: usize,
    #[command(flatten)]
    vehicle: VehicleArgs,
    #[command(flatten)]
    noise: NoiseArgs,
    #[command(flatten)]
    output: OutputArgs,
}

impl CalibrateArgs {
    pub fn run(&self) -> Result<(), Error> {
        if self.vehicle.vehicle == driveby_app::estimate::Surface::Coach {
            return Err(Error::Input(
                "calibrate fits Table 1's half-car; the coach's parameters are not calibrated yet (its preset is the Manchester Benchmark's)".into(),
            ));
        }
        let noise = match (self.noise.noise_acc, self.noise.noise_pitch_rate) {
            (Some(a), Some(r)) => Some((a, r)),
            (None, None) => None,
            _ => return Err(Error::Input(
                "give both --noise-acc and --noise-pitch-rate, or neither (then they are estimated)"
                    .into(),
            )),
        };
        let input = CalibrateInput {
            pass: self.pass.clone(),
            profile: self.known_profile.clone(),
            start: self.vehicle.params()?,
            fixed: self.fix.clone(),
            noise,
            substeps: self.model_substeps,
        };
        let pass = read_pass(&self.pass, self.vehicle.x_start)?;
        let out = &self.output.out;
        if self.self_consistent {
            let r = driveby::calibrate::run_self(&input, &pass, out)?;
            let c = &r.consistency;
            self.output.say(format!(
                "calibrate --self: {} samples, {} iterations; front - rear mismatch {:.2e} -> {:.2e} m (band RMS); \
                 finds the body, not the wheels (see the caution in the JSON) -> {}",
                r.samples,
                c.iterations,
                c.mismatch_start,
                c.mismatch,
                r.outputs[0].display()
            ));
            return Ok(());
        }
        let r = driveby::calibrate::run(&input, &pass, out)?;
        let c = &r.calibration;
        let changed: Vec<String> = c
            .parameters
            .iter()
            .filter(|p| p.free && p.name != "D_2")
            .map(|p| {
                format!(
                    "{} {:+.1} % (+- {:.1})",
                    p.name,
                    100.0 * (p.value / p.start - 1.0),
                    100.0 * p.std_error / p.value
                )
            })
            .collect();
        self.output.say(format!(
            "calibrate: {} samples, {} iterations; residual RMS {:.2e} m/s^2, {:.2e} rad/s; \
             against the start: {}; least determined {:.1} % ({}) -> {}",
            r.samples,
            c.iterations,
            c.residual_rms.0,
            c.residual_rms.1,
            changed.join(", "),
            100.0 * c.combinations.first().map_or(0.0, |k| k.std),
            c.combinations.first().map(|k| k.text()).unwrap_or_default(),
            r.outputs[0].display()
        ));
        Ok(())
    }
}
