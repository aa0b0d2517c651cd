//! `driveby survey`: many passes over one line, aligned and fused.

use std::path::PathBuf;

use clap::Args;
use driveby::condition::Kind;
use driveby::survey::{survey, SurveyOptions};
use driveby::Error;
use driveby_core::assess::survey::AlignOptions;

use super::args::{EstimatorArgs, OutputArgs};
use super::condition::ReportArgs;

/// `driveby survey PASS PASS...`.
#[derive(Args, Debug, Clone)]
pub struct SurveyArgs {
    /// The passes (at least 2); the first is the datum.
    #[arg(required = true, num_args = 2..)]
    passes: Vec<PathBuf>,
    /// Largest odometer offset between passes searched, m.
    #[arg(long, default_value_t = 10.0)]
    max_offset: f64,
    /// Largest odometer scale error accepted (0.02: 2 %).
    #[arg(long, default_value_t = 0.02)]
    max_scale_error: f64,
    /// The condition report of the fused profile: road or rail.
    #[arg(long, value_enum, default_value_t = Kind::Road)]
    kind: Kind,
    #[command(flatten)]
    report: ReportArgs,
    #[command(flatten)]
    estimator: EstimatorArgs,
    #[command(flatten)]
    output: OutputArgs,
}

impl SurveyArgs {
    pub fn run(&self) -> Result<(), Error> {
        let o = SurveyOptions {
            estimate: self.estimator.options(!self.output.quiet)?,
            x_start: self.estimator.vehicle.x_start,
            align: AlignOptions {
                max_offset: self.max_offset,
                max_scale_error: self.max_scale_error,
                ..AlignOptions::default()
            },
            condition: self.report.options(self.kind),
            vehicle: self.estimator.vehicle.described()?,
        };
        let r = survey(&self.passes, &o, &self.output.out)?;
        let offsets: Vec<String> = r
            .passes
            .iter()
            .map(|p| format!("{:+.3} m x {:.5}", p.offset_m, p.scale))
            .collect();
        self.output.say(format!(
            "survey: {} passes, offsets and scales {}; fused {:.1}-{:.1} m, band RMS {:.3} mm; {} sections -> {}",
            r.passes.len(),
            offsets.join(", "),
            r.fused_m.0,
            r.fused_m.1,
            r.fused_band_rms_m * 1e3,
            r.condition.sections.len(),
            r.outputs[0].display()
        ));
        Ok(())
    }
}
