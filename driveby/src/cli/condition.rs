//! `driveby condition`: the condition report of one profile.

use std::path::PathBuf;

use clap::Args;
use driveby::condition::{condition, ConditionOptions, Kind};
use driveby::Error;

use super::args::OutputArgs;

/// `driveby condition PROFILE`.
#[derive(Args, Debug, Clone)]
pub struct ConditionArgs {
    /// The profile.
    profile: PathBuf,
    /// Road or rail.
    #[arg(long, value_enum)]
    kind: Kind,
    #[command(flatten)]
    report: ReportArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// A condition report's sections and alert limits.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Condition report")]
pub struct ReportArgs {
    /// Section length, m [road 100; rail 200].
    #[arg(long)]
    pub section: Option<f64>,
    /// Rail: alert limit on the D1 standard deviation per section, m.
    #[arg(long)]
    pub alert_sd_d1: Option<f64>,
    /// Rail: alert limit on the largest |D1| level in a section, m.
    #[arg(long)]
    pub alert_max_d1: Option<f64>,
}

impl ReportArgs {
    /// The report's options for `kind`.
    pub fn options(&self, kind: Kind) -> ConditionOptions {
        ConditionOptions {
            kind,
            section: self.section,
            alert_sd_d1: self.alert_sd_d1,
            alert_max_d1: self.alert_max_d1,
        }
    }
}

impl ConditionArgs {
    pub fn run(&self) -> Result<(), Error> {
        let r = condition(
            &self.profile,
            &self.report.options(self.kind),
            &self.output.out,
        )?;
        self.output.say(format!(
            "condition: {} sections of {} m -> {}",
            r.sections.len(),
            r.section_m,
            r.outputs[0].display()
        ));
        Ok(())
    }
}
