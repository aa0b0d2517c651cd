//! Per-run outputs: the CSV of every communication point and the JSON summary.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use crate::run::Run;
use crate::Error;

fn write(path: &Path, text: &str) -> Result<(), Error> {
    std::fs::write(path, text).map_err(|e| Error::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// A fixed-lag value, or an empty field where there is none.
fn lagged(y: Option<[f64; 2]>, axle: usize) -> String {
    y.map(|v| v[axle].to_string()).unwrap_or_default()
}

/// Writes every sample of `run` as CSV: the estimator FMU's own outputs
/// (`y_fmu`; kalman: the filter's, and the fixed-lag smoother's) after the
/// profile the run reports (`y_calc`).
pub fn write_csv(path: &Path, run: &Run) -> Result<(), Error> {
    let mut s = String::from(
        "t,x_1,x_2,y_1_true,y_2_true,y_1_calc,y_2_calc,acc_s,pitch_rate,F_1,F_2,u_s,theta_s,u_u1,u_u2,passes,\
         y_1_fmu,y_2_fmu,y_1_fixed_lag,y_2_fixed_lag\n",
    );
    for r in &run.samples {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.t,
            r.x[0],
            r.x[1],
            r.y_true[0],
            r.y_true[1],
            r.y_est[0],
            r.y_est[1],
            r.acc_s,
            r.pitch_rate,
            r.force[0],
            r.force[1],
            r.vehicle[0],
            r.vehicle[1],
            r.vehicle[2],
            r.vehicle[3],
            r.passes,
            r.y_filter[0],
            r.y_filter[1],
            lagged(r.y_lagged, 0),
            lagged(r.y_lagged, 1),
        );
    }
    write(path, &s)
}

/// Writes the sensors of `run` as a recorded pass (time, acc_s, pitch_rate,
/// position: the format `driveby estimate` reads), so that a case's pass can
/// be estimated, surveyed or graded as a logger's would be.
pub fn write_pass(path: &Path, run: &Run) -> Result<(), Error> {
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for r in &run.samples {
        let _ = writeln!(s, "{},{},{},{}", r.t, r.acc_s, r.pitch_rate, r.x[0]);
    }
    write(path, &s)
}

/// Writes any summary as pretty JSON.
pub fn write_json<T: Serialize>(path: &Path, summary: &T) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(summary).map_err(|e| Error::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    write(path, &(text + "\n"))
}

/// Figures shared by every summary.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    /// Communication steps.
    pub steps: usize,
    /// Step size, s.
    pub dt: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Largest |calculated − true| profile under each axle, m.
    pub max_profile_error_m: [f64; 2],
    /// RMS of calculated − true under each axle, m.
    pub rms_profile_error_m: [f64; 2],
    /// Wall time of the co-simulation loop, s.
    pub wall_time_s: f64,
    /// Communication steps per wall second.
    pub steps_per_second: f64,
    /// Simulated seconds per wall second.
    pub real_time_factor: f64,
}

impl RunSummary {
    /// The summary of a run.
    pub fn of(run: &Run, dt: f64, speed: f64) -> Self {
        let steps = run.samples.len().saturating_sub(1);
        let wall = run.wall.as_secs_f64().max(1e-12);
        Self {
            steps,
            dt,
            speed,
            max_profile_error_m: run.max_error(),
            rms_profile_error_m: run.rms_error(),
            wall_time_s: wall,
            steps_per_second: steps as f64 / wall,
            real_time_factor: steps as f64 * dt / wall,
        }
    }
}

/// Writes the files of one report together: each text (CSV, JSON) and the
/// figure (`<stem>.png` and `.svg` in `dir`) first to a hidden temporary
/// file beside it, all renamed into place only when every one is written,
/// so a failure leaves nothing half-written. Returns the files.
pub fn write_together(
    dir: &Path,
    stem: &str,
    texts: &[(String, String)],
    figure: &crate::plot::Figure,
) -> Result<Vec<std::path::PathBuf>, Error> {
    write_all(dir, texts, Some((stem, figure)))
}

/// [`write_together`] for texts alone.
pub fn write_texts_together(
    dir: &Path,
    texts: &[(String, String)],
) -> Result<Vec<std::path::PathBuf>, Error> {
    write_all(dir, texts, None)
}

fn write_all(
    dir: &Path,
    texts: &[(String, String)],
    figure: Option<(&str, &crate::plot::Figure)>,
) -> Result<Vec<std::path::PathBuf>, Error> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |err: std::io::Error| Error::Output {
            path,
            message: err.to_string(),
        }
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mut pairs: Vec<(std::path::PathBuf, std::path::PathBuf)> = texts
        .iter()
        .map(|(name, _)| (dir.join(format!(".{name}.tmp")), dir.join(name)))
        .collect();
    let figure_stem = figure.map(|(stem, _)| dir.join(format!(".{stem}.figure-tmp")));
    if let (Some((stem, _)), Some(tmp)) = (figure, &figure_stem) {
        for ext in ["png", "svg"] {
            pairs.push((tmp.with_extension(ext), dir.join(format!("{stem}.{ext}"))));
        }
    }
    let result = (|| {
        for ((tmp, fin), (_, text)) in pairs.iter().zip(texts) {
            std::fs::write(tmp, text).map_err(io(fin))?;
        }
        if let (Some((_, f)), Some(tmp)) = (figure, &figure_stem) {
            crate::plot::save(f, tmp)?;
        }
        for (tmp, fin) in &pairs {
            std::fs::rename(tmp, fin).map_err(io(fin))?;
        }
        Ok(())
    })();
    if result.is_err() {
        for (tmp, _) in &pairs {
            let _ = std::fs::remove_file(tmp);
        }
    }
    result.map(|()| pairs.into_iter().map(|(_, f)| f).collect())
}
