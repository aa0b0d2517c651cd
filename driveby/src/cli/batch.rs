//! `driveby batch`: every pass of a folder, several at once.

use std::path::PathBuf;

use clap::Args;
use driveby::batch::{batch, BatchOptions};
use driveby::Error;

use super::args::{EstimatorArgs, OutputArgs};

/// `driveby batch DIR`.
#[derive(Args, Debug, Clone)]
pub struct BatchArgs {
    /// The folder of passes.
    dir: PathBuf,
    /// Passes estimated at once [the machine's cores].
    #[arg(long)]
    jobs: Option<usize>,
    /// Write each pass's figure too (costs more than its estimate).
    #[arg(long)]
    figures: bool,
    #[command(flatten)]
    estimator: EstimatorArgs,
    #[command(flatten)]
    output: OutputArgs,
}

impl BatchArgs {
    pub fn run(&self) -> Result<(), Error> {
        let out = &self.output.out;
        let o = BatchOptions {
            // The batch's own bar; a pass's would draw over it.
            estimate: self.estimator.options(false)?,
            x_start: self.estimator.vehicle.x_start,
            jobs: self.jobs.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
            }),
            figures: self.figures,
            progress: !self.output.quiet,
            vehicle: self.estimator.vehicle.described()?,
        };
        let r = batch(&self.dir, out, &o)?;
        if r.failed > 0 {
            let first = r.passes.iter().find(|p| p.error.is_some());
            return Err(Error::Input(format!(
                "batch: {} of {} passes failed (all in {}); the first: {}",
                r.failed,
                r.passes.len(),
                out.join("batch.json").display(),
                first.and_then(|p| p.error.clone()).unwrap_or_default()
            )));
        }
        self.output.say(format!(
            "batch: {} passes with {} jobs in {:.2} s ({:.0} samples/s) -> {}",
            r.passes.len(),
            r.jobs,
            r.seconds,
            r.samples_per_second,
            out.join("batch.json").display()
        ));
        Ok(())
    }
}
