//! `driveby batch DIR --jobs N`: every pass file in a folder estimated as
//! `driveby estimate` estimates one, N at a time (a rayon pool). Each
//! worker reads, estimates and writes one pass and drops it, so memory is
//! bounded by the passes in flight, not by their count. A failed pass is
//! recorded and the others go on; `batch.json` lists every pass with its
//! outcome.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use crate::pass_files::{write_files, write_ride};
use crate::Error;
use driveby_app::described::estimate_described;
use driveby_app::estimate::{estimate, EstimateOptions, Surface};
use driveby_app::recorded::read_pass;
use driveby_core::vehicle::description::Description;

/// How the batch runs.
#[derive(Debug, Clone)]
pub struct BatchOptions {
    /// The estimation of each pass.
    pub estimate: EstimateOptions,
    /// Front-axle start of passes with a speed column, m.
    pub x_start: f64,
    /// Passes estimated at once.
    pub jobs: usize,
    /// Write each pass's figure too.
    pub figures: bool,
    /// Show a progress bar.
    pub progress: bool,
    /// A described vehicle's name and description (`--vehicle coach`;
    /// the coach's preset if None).
    pub vehicle: Option<(String, Description)>,
}

/// One pass's outcome.
#[derive(Debug, Clone, Serialize)]
pub struct PassOutcome {
    /// The pass file.
    pub pass: PathBuf,
    /// Samples estimated (0 if it failed).
    pub samples: usize,
    /// The error, one line, if it failed.
    pub error: Option<String>,
}

/// The batch's summary (`batch.json`).
#[derive(Debug, Clone, Serialize)]
pub struct BatchReport {
    /// The folder read.
    pub input: PathBuf,
    /// Passes estimated at once.
    pub jobs: usize,
    /// Every pass, in file-name order.
    pub passes: Vec<PassOutcome>,
    /// How many failed.
    pub failed: usize,
    /// Wall time, s.
    pub seconds: f64,
    /// Samples estimated per wall second.
    pub samples_per_second: f64,
}

/// The pass files of `dir`: its `*.csv`, sorted by name.
fn pass_files(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let entries = std::fs::read_dir(dir)
        .map_err(|e| Error::Input(format!("batch: {}: {e}", dir.display())))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x.eq_ignore_ascii_case("csv")))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(Error::Input(format!(
            "batch: {} holds no .csv pass file",
            dir.display()
        )));
    }
    Ok(files)
}

/// Estimates one pass into `out`; its sample count.
fn one(file: &Path, out: &Path, o: &BatchOptions) -> Result<usize, Error> {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "pass".into());
    if o.estimate.surface == Surface::Coach {
        let coach = ("coach".to_string(), Description::coach());
        let (name, d) = o.vehicle.as_ref().unwrap_or(&coach);
        let mut e = estimate_described(file, name, d, o.x_start, &o.estimate)?;
        write_files(out, &stem, &mut e, o.figures)?;
        return Ok(e.summary.samples);
    }
    // A long pass in sections, written as they finish (see `estimate`).
    let plan = driveby_app::ride::plan(file, &o.estimate, driveby_app::ride::SECTION_ROWS)?;
    if plan.kept.is_some() {
        let s = write_ride(out, &stem, file, o.x_start, &o.estimate, &plan, o.figures)?;
        return Ok(s.samples);
    }
    let pass = read_pass(file, o.x_start)?;
    let mut e = estimate(&pass, file, &o.estimate)?;
    write_files(out, &stem, &mut e, o.figures)?;
    Ok(pass.t.len())
}

/// Runs the batch over `dir` into `out`.
pub fn batch(dir: &Path, out: &Path, o: &BatchOptions) -> Result<BatchReport, Error> {
    if o.jobs == 0 {
        return Err(Error::Input("--jobs must be at least 1".into()));
    }
    let files = pass_files(dir)?;
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if same(dir, out) {
        return Err(Error::Input(
            "batch: --out must not be the pass folder (the profiles would be read as passes next time)"
                .into(),
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::Output {
        path: out.to_path_buf(),
        message: e.to_string(),
    })?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(o.jobs)
        .build()
        .map_err(|e| Error::Input(format!("batch: cannot start {} workers: {e}", o.jobs)))?;
    let bar = ProgressBar::with_draw_target(
        Some(files.len() as u64),
        if o.progress {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        ProgressStyle::with_template("batch {bar:40} {pos}/{len} passes, {msg} [{elapsed}]")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let failures = Mutex::new(0usize);
    let start = Instant::now();
    let passes: Vec<PassOutcome> = pool.install(|| {
        files
            .par_iter()
            .map(|file| {
                let r = one(file, out, o);
                bar.inc(1);
                let outcome = match r {
                    Ok(samples) => PassOutcome {
                        pass: file.clone(),
                        samples,
                        error: None,
                    },
                    Err(e) => {
                        let mut f = failures.lock().unwrap_or_else(|p| p.into_inner());
                        *f += 1;
                        bar.set_message(format!("{} failed", *f));
                        PassOutcome {
                            pass: file.clone(),
                            samples: 0,
                            error: Some(e.to_string()),
                        }
                    }
                };
                outcome
            })
            .collect()
    });
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let samples: usize = passes.iter().map(|p| p.samples).sum();
    let failed = passes.iter().filter(|p| p.error.is_some()).count();
    let report = BatchReport {
        input: dir.to_path_buf(),
        jobs: o.jobs,
        passes,
        failed,
        seconds,
        samples_per_second: samples as f64 / seconds.max(1e-9),
    };
    crate::output::write_json(&out.join("batch.json"), &report)?;
    Ok(report)
}
