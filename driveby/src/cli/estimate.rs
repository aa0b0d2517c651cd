//! `driveby estimate`: the profile of one recorded pass.

use std::path::PathBuf;

use clap::Args;
use driveby::Error;
use driveby_app::described::estimate_described;
use driveby_app::estimate::Source;
use driveby_app::recorded::read_pass;
use driveby_app::ride::SECTION_ROWS;

use super::args::{EstimatorArgs, OutputArgs};

/// `driveby estimate PASS`.
#[derive(Args, Debug, Clone)]
pub struct EstimateArgs {
    /// The pass.
    pass: PathBuf,
    #[command(flatten)]
    estimator: EstimatorArgs,
    #[command(flatten)]
    output: OutputArgs,
}

impl EstimateArgs {
    pub fn run(&self) -> Result<(), Error> {
        let options = self.estimator.options(!self.output.quiet)?;
        let x_start = self.estimator.vehicle.x_start;
        let stem = self
            .pass
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "pass".into());
        let out = &self.output.out;
        // A long ride in sections, its files written as they finish.
        let described = self.estimator.vehicle.described()?;
        let plan = match described {
            Some(_) => None,
            None => Some(driveby_app::ride::plan(&self.pass, &options, SECTION_ROWS)?),
        };
        let summary = if let Some((name, d)) = &described {
            let mut e = estimate_described(&self.pass, name, d, x_start, &options)?;
            driveby::pass_files::write(out, &stem, &mut e)?;
            e.summary
        } else if let Some(plan) = plan.as_ref().filter(|p| p.kept.is_some()) {
            driveby::pass_files::write_ride(out, &stem, &self.pass, x_start, &options, plan, true)?
        } else {
            let pass = read_pass(&self.pass, x_start)?;
            let mut e = driveby_app::estimate::estimate(&pass, &self.pass, &options)?;
            driveby::pass_files::write(out, &stem, &mut e)?;
            e.summary
        };
        let s = &summary;
        let said = |v: (f64, Source)| match v.1 {
            Source::Given => format!("{:.2e}", v.0),
            Source::EstimatedFromTheData => format!("{:.2e} (estimated from the data)", v.0),
        };
        if let Some(v) = &s.vehicle {
            let used: Vec<String> = v
                .sensors
                .iter()
                .map(|u| match u.source {
                    Source::Given => format!("{} {:.2e}", u.name, u.noise),
                    Source::EstimatedFromTheData => format!("{} {:.2e}*", u.name, u.noise),
                })
                .collect();
            self.output.say(format!(
                "estimate: {}, {} samples, {:.1} m at {:.1}-{:.1} m/s; sensors (noise, * from the data) {}; entry {}; profile band RMS {:.3} mm -> {}",
                v.name,
                s.samples,
                s.x_front_m.1 - s.x_front_m.0,
                s.speed_min_max_mean.0,
                s.speed_min_max_mean.1,
                used.join(", "),
                s.entry.map_or("-".into(), |e| format!("{e:?}").to_lowercase()),
                s.band_rms_m[0] * 1e3,
                out.join(format!("{stem}.profile.csv")).display()
            ));
            return Ok(());
        }
        self.output.say(format!(
            "estimate: {} samples, {:.1} m at {:.1}-{:.1} m/s; noise {} m/s^2, {} rad/s{}; profile band RMS {:.3} mm -> {}",
            s.samples,
            s.x_front_m.1 - s.x_front_m.0,
            s.speed_min_max_mean.0,
            s.speed_min_max_mean.1,
            said(s.noise_acc),
            said(s.noise_pitch_rate),
            biases(s),
            s.band_rms_m[0] * 1e3,
            out.join(format!("{stem}.profile.csv")).display()
        ));
        if let Some(u) = &s.bias_uncertainty {
            let unseparable: Vec<&str> = [(u.acc, "accelerometer"), (u.pitch_rate, "gyroscope")]
                .into_iter()
                .filter(|(b, _)| !b.separable)
                .map(|(_, name)| name)
                .collect();
            if !unseparable.is_empty() {
                self.output.say(format!(
                    "estimate: the {} bias is not separable from a vertical curve of the line on this pass (at constant speed a constant bias is one; a stop or a change of speed separates them): do not recalibrate by it",
                    unseparable.join(" and ")
                ));
            }
        }
        Ok(())
    }
}

/// The biases found, with their standard deviations where the estimate has
/// them (`bias_uncertainty`: with y_std).
fn biases(s: &driveby_app::estimate::EstimateSummary) -> String {
    match (&s.bias_uncertainty, s.bias_estimate) {
        (Some(u), _) => format!(
            "; biases {:.3e} +- {:.1e} m/s^2, {:.3e} +- {:.1e} rad/s",
            u.acc.value, u.acc.std, u.pitch_rate.value, u.pitch_rate.std
        ),
        (None, Some(b)) => format!(
            "; biases {:.3e} m/s^2, {:.3e} rad/s (no standard deviation without y_std)",
            b.0, b.1
        ),
        (None, None) => String::new(),
    }
}
