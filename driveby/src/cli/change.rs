//! `driveby change`: two surveys of one line compared.

use std::path::PathBuf;

use clap::Args;
use driveby::change::change;
use driveby::condition::{ConditionOptions, Kind};
use driveby::Error;
use driveby_core::assess::change::ChangeOptions;
use driveby_core::assess::survey::AlignOptions;

use super::args::OutputArgs;

/// `driveby change EARLIER LATER`.
#[derive(Args, Debug, Clone)]
pub struct ChangeArgs {
    /// The earlier survey's profile.
    earlier: PathBuf,
    /// The later survey's profile.
    later: PathBuf,
    /// Road (IRI per section) or rail (D1 per section).
    #[arg(long, value_enum, default_value_t = Kind::Rail)]
    kind: Kind,
    /// Section length, m [road 100; rail 200; at most the stretch compared].
    #[arg(long)]
    section: Option<f64>,
    /// A change exceeds the surveys' scatter this many standard deviations.
    #[arg(long, default_value_t = 5.0)]
    threshold: f64,
    /// And is at least this large, m.
    #[arg(long, default_value_t = 5e-5)]
    min_change: f64,
    /// Largest offset between the surveys' odometers searched, m.
    #[arg(long, default_value_t = 10.0)]
    max_offset: f64,
    #[command(flatten)]
    output: OutputArgs,
}

impl ChangeArgs {
    pub fn run(&self) -> Result<(), Error> {
        let o = ChangeOptions {
            threshold: self.threshold,
            min_change: self.min_change,
            align: AlignOptions {
                max_offset: self.max_offset,
                ..AlignOptions::default()
            },
            ..ChangeOptions::default()
        };
        let condition = ConditionOptions {
            kind: self.kind,
            section: self.section,
            alert_sd_d1: None,
            alert_max_d1: None,
        };
        let r = change(&self.earlier, &self.later, &o, &condition, &self.output.out)?;
        let found: Vec<String> = r
            .changes
            .iter()
            .map(|c| {
                format!(
                    "{:.1}-{:.1} m ({:+.3} mm, {:.1} sigma)",
                    c.start,
                    c.end,
                    c.peak * 1e3,
                    c.z.abs()
                )
            })
            .collect();
        self.output.say(format!(
            "change: later onto earlier {:+.3} m x {:.5}; compared {:.1}-{:.1} m, sigma {:.2e} m; {} -> {}",
            r.offset_m,
            r.scale,
            r.compared_m.0,
            r.compared_m.1,
            r.mean_sigma_m,
            if found.is_empty() {
                "no change".to_string()
            } else {
                found.join(", ")
            },
            r.outputs[0].display()
        ));
        Ok(())
    }
}
