//! `driveby survey PASS... --out DIR`: many passes over one line, aligned
//! and fused (the core's `survey`), then the condition report of the fused
//! profile. A pass is a recorded pass (the `estimate` format: it is
//! estimated first, with the same options) or an estimated profile (`x`,
//! `y` and optionally `y_std`, on a uniform grid). The first pass is the
//! datum: every other pass's offset and scale map its positions onto it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_core::assess::survey::{survey as fuse_passes, AlignOptions, GridProfile, SurveyError};
use driveby_core::signal::band::{band_pass, rms, BAND};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::condition::{condition, read_profile, ConditionOptions, ConditionReport};
use crate::output::write_together;
use crate::plot::{Figure, Panel, Series};
use crate::Error;
use driveby_app::estimate::EstimateOptions;
use driveby_app::ride::estimate_in_memory;
use driveby_app::table::{columns_of, Table};
use driveby_core::vehicle::description::Description;

/// The survey's options.
#[derive(Debug, Clone)]
pub struct SurveyOptions {
    /// How recorded passes are estimated (its grid is the survey's).
    pub estimate: EstimateOptions,
    /// Where recorded passes' positions start when they come from a speed column, m.
    pub x_start: f64,
    /// The alignment's search range and band.
    pub align: AlignOptions,
    /// The report on the fused profile.
    pub condition: ConditionOptions,
    /// A described vehicle's name and description (`--vehicle coach`
    /// with a vehicle file; the coach's preset if None).
    pub vehicle: Option<(String, Description)>,
}

/// One pass of the survey.
#[derive(Debug, Clone, Serialize)]
pub struct PassReport {
    /// The file.
    pub input: PathBuf,
    /// Whether it was a recorded pass (estimated here) or a profile.
    pub estimated_here: bool,
    /// x_first_pass = offset + scale · x_this_pass: offset, m.
    pub offset_m: f64,
    /// The scale.
    pub scale: f64,
    /// Share of the pass's band content the fused profile explains.
    pub correlation: f64,
    /// Overlap with the fused profile used for the fit, m.
    pub overlap_m: f64,
    /// Level subtracted before fusing (not observable), m: at the middle
    /// of the pass's overlap with the reference.
    pub level_m: f64,
    /// The curve subtracted, c₀ + c₁ s + c₂ s² over the overlap scaled to
    /// s in [−1, 1] (grade and vertical curve over long overlaps), m.
    pub curve_m: [f64; 3],
    /// Band RMS of the pass less the fused profile (its own error, mostly), m.
    pub band_misfit_m: f64,
}

/// The survey's JSON summary.
#[derive(Debug, Clone, Serialize)]
pub struct SurveyReport {
    /// Every pass, in the order given.
    pub passes: Vec<PassReport>,
    /// The fused profile's first and last x (the first pass's frame), m, and its points.
    pub fused_m: (f64, f64, usize),
    /// Band RMS of the fused profile, m.
    pub fused_band_rms_m: f64,
    /// How the passes were aligned and fused.
    pub method: &'static str,
    /// The files written, the condition report's last.
    pub outputs: Vec<PathBuf>,
    /// The condition report of the fused profile.
    pub condition: ConditionReport,
}

const METHOD: &str =
    "each pass's positions mapped onto the first pass's by x = offset + scale x_pass: \
    a coarse offset by cross-correlation of the band-passed profiles, then offset and scale by \
    Gauss-Newton on the band-passed difference; fused as the mean weighted by 1/y_std^2 after \
    each pass's level (over an overlap of 100 m or more also its grade, of 200 m or more its \
    vertical curve) is matched over the overlap; then aligned again to the fused profile and \
    fused again";

/// A profile file's x, y and, if it has the column with values, y_std (an
/// empty column, as the direct methods and `--no-std` write it, is none:
/// the passes are then fused unweighted).
fn read_profile_with_std(path: &Path) -> Result<GridProfile, Error> {
    let (x, y) = read_profile(path)?;
    let table = Table::read(path)?;
    let y_std = match table.find("y_std") {
        Some(c)
            if table
                .blank_or_numbers(c, "y_std")?
                .iter()
                .all(|v| v.is_nan()) =>
        {
            None
        }
        Some(c) => Some(table.numbers(&[(c, "y_std")])?.remove(0)),
        None => None,
    };
    grid_profile(path, &x, y, y_std)
}

fn grid_profile(
    path: &Path,
    x: &[f64],
    y: Vec<f64>,
    y_std: Option<Vec<f64>>,
) -> Result<GridProfile, Error> {
    if x.len() < 4 {
        return Err(Error::Input(format!(
            "{}: {} points; a survey pass needs at least 4",
            path.display(),
            x.len()
        )));
    }
    Ok(GridProfile {
        x0: x[0],
        dx: (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64,
        y,
        y_std,
    })
}

/// A pass's profile, and whether it was estimated here from a recorded pass.
type Loaded = (GridProfile, bool);

/// Reads (and for a recorded pass, estimates) one input.
fn load(path: &Path, o: &SurveyOptions) -> Result<Loaded, Error> {
    if is_recorded_pass(path)? {
        // A long pass in sections, as `driveby estimate` reads it: the
        // survey holds its profile, not its samples.
        let (e, _) = estimate_in_memory(path, o.x_start, &o.estimate, o.vehicle.as_ref())?;
        Ok((grid_profile(path, &e.x, e.y, e.y_std)?, true))
    } else {
        Ok((read_profile_with_std(path)?, false))
    }
}

/// Whether the file's header names a `time` column (a recorded pass of
/// any vehicle's sensors, not a profile): the header alone is read.
fn is_recorded_pass(path: &Path) -> Result<bool, Error> {
    use std::io::BufRead as _;
    let file =
        std::fs::File::open(path).map_err(|e| Error::Input(format!("{}: {e}", path.display())))?;
    let header = std::io::BufReader::new(file)
        .lines()
        .map_while(Result::ok)
        .find(|l| !l.trim().is_empty())
        .unwrap_or_default();
    Ok(columns_of(&header).iter().any(|c| c == "time"))
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "pass".into())
}

/// Runs the survey of `inputs` into `dir`. Writes `survey.profile.csv`,
/// `survey.json`, `survey.png`/`.svg`, each recorded pass's estimate as
/// `<stem>.profile.csv`, and the condition report of the fused profile.
pub fn survey(inputs: &[PathBuf], o: &SurveyOptions, dir: &Path) -> Result<SurveyReport, Error> {
    if inputs.len() < 2 {
        return Err(Error::Input(format!(
            "survey: needs at least 2 passes, got {}",
            inputs.len()
        )));
    }
    for (i, a) in inputs.iter().enumerate() {
        if let Some(b) = inputs[..i].iter().find(|b| stem(b) == stem(a)) {
            return Err(Error::Input(format!(
                "survey: {} and {} share the name {}: their estimates would overwrite each other",
                b.display(),
                a.display(),
                stem(a)
            )));
        }
        if stem(a) == "survey" {
            return Err(Error::Input(format!(
                "survey: {}: the name `survey` is the fused profile's",
                a.display()
            )));
        }
    }
    // The passes are independent: estimated on as many threads as there
    // are cores, worker w taking passes w, w + threads, ...
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut results: Vec<(usize, Result<Loaded, Error>)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads.min(inputs.len()))
            .map(|w| {
                scope.spawn(move || {
                    (w..inputs.len())
                        .step_by(threads)
                        .map(|i| (i, load(&inputs[i], o)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|h| h.join().expect("an estimating thread panicked"))
            .collect()
    });
    results.sort_by_key(|r| r.0);
    let loaded: Vec<(GridProfile, bool)> =
        results.into_iter().map(|r| r.1).collect::<Result<_, _>>()?;
    let profiles: Vec<GridProfile> = loaded.iter().map(|l| l.0.clone()).collect();
    let s = fuse_passes(&profiles, &o.align).map_err(|e| match e {
        SurveyError::Profile { pass, message } | SurveyError::Alignment { pass, message } => {
            Error::Input(format!("{}: {message}", inputs[pass].display()))
        }
        other => Error::Input(format!("survey: {other}")),
    })?;
    let f = &s.fused;
    let dx = profiles[0].dx;
    let band = |y: &[f64]| band_pass(y, dx, BAND.0, BAND.1);
    let fused_band = band(&f.y).map_err(|e| Error::Input(format!("survey: {e}")))?;
    let fail = |e| Error::Input(format!("survey: {e}"));
    let mut passes = vec![];
    for (i, (p, estimated_here)) in loaded.iter().enumerate() {
        let a = s.alignments[i];
        // The pass on the fused grid, where it covers it.
        let on_fused: Vec<(usize, f64)> =
            f.x.iter()
                .enumerate()
                .filter_map(|(k, g)| {
                    let u = ((g - a.offset) / a.scale - p.x0) / p.dx;
                    let j = u.floor() as usize;
                    (u >= 0.0 && j + 1 < p.y.len())
                        .then(|| (k, p.y[j] + (u - j as f64) * (p.y[j + 1] - p.y[j])))
                })
                .collect();
        let diff: Vec<f64> = on_fused.iter().map(|(k, y)| y - f.y[*k]).collect();
        let band_misfit_m = if diff.len() >= 4 {
            rms(&band(&diff).map_err(fail)?)
        } else {
            f64::NAN
        };
        passes.push(PassReport {
            input: inputs[i].clone(),
            estimated_here: *estimated_here,
            offset_m: a.offset,
            scale: a.scale,
            correlation: a.correlation,
            overlap_m: a.overlap,
            level_m: s.levels[i].at(s.levels[i].mid),
            curve_m: s.levels[i].c,
            band_misfit_m,
        });
    }
    let profile_name = "survey.profile.csv".to_string();
    let mut csv = String::from("x,y,y_std,passes,spread\n");
    let blank = |v: f64| {
        if v.is_finite() {
            v.to_string()
        } else {
            String::new()
        }
    };
    for k in 0..f.x.len() {
        let _ = writeln!(
            csv,
            "{},{},{},{},{}",
            f.x[k],
            f.y[k],
            blank(f.y_std[k]),
            f.passes[k],
            blank(f.spread[k])
        );
    }
    // The report on the fused profile must not fail after the survey's files are written.
    crate::condition::check(&f.x, &f.y, &o.condition, "the fused profile")?;
    let mut texts = vec![(profile_name.clone(), csv)];
    // Each recorded pass's own estimate, in its own positions.
    for (i, (p, estimated_here)) in loaded.iter().enumerate() {
        if !estimated_here {
            continue;
        }
        let mut csv = String::from("x,y,y_std\n");
        for k in 0..p.y.len() {
            let sd = p
                .y_std
                .as_ref()
                .map(|s| s[k].to_string())
                .unwrap_or_default();
            let _ = writeln!(csv, "{},{},{sd}", p.x0 + k as f64 * p.dx, p.y[k]);
        }
        texts.push((format!("{}.profile.csv", stem(&inputs[i])), csv));
    }
    let figure = figure(&profiles, &s.alignments, &f.x, &fused_band, dx);
    let mut outputs = write_together(dir, "survey", &texts, &figure)?;
    let report = condition(&dir.join(&profile_name), &o.condition, dir)?;
    let json_path = dir.join("survey.json");
    outputs.insert(1, json_path.clone());
    outputs.extend(report.outputs.iter().cloned());
    let summary = SurveyReport {
        passes,
        fused_m: (f.x[0], f.x[f.x.len() - 1], f.x.len()),
        fused_band_rms_m: rms(&fused_band),
        method: METHOD,
        outputs,
        condition: report,
    };
    crate::output::write_json(&json_path, &summary)?;
    Ok(summary)
}

const PASS: RGBColor = RGBColor(150, 150, 150);
const FUSED: RGBColor = RGBColor(200, 30, 30);

fn figure(
    passes: &[GridProfile],
    alignments: &[driveby_core::assess::survey::Alignment],
    fused_x: &[f64],
    fused_band: &[f64],
    dx: f64,
) -> Figure {
    let mut series: Vec<Series> = passes
        .iter()
        .zip(alignments)
        .enumerate()
        .filter_map(|(i, (p, a))| {
            let b = band_pass(&p.y, dx, BAND.0, BAND.1).ok()?;
            Some(Series {
                label: if i == 0 {
                    "each pass, aligned".into()
                } else {
                    String::new()
                },
                color: PASS,
                width: 1,
                points: b
                    .iter()
                    .enumerate()
                    .map(|(k, y)| (a.offset + a.scale * (p.x0 + k as f64 * dx), y * 1e3))
                    .collect(),
            })
        })
        .collect();
    series.push(Series {
        label: format!("fused ({} passes)", passes.len()),
        color: FUSED,
        width: 2,
        points: fused_x
            .iter()
            .zip(fused_band)
            .map(|(x, y)| (*x, y * 1e3))
            .collect(),
    });
    Figure {
        x_label: "position along the line, first pass's frame (m)".into(),
        y_label: "profile in the 1-30 m band (mm)".into(),
        panels: vec![Panel {
            caption: format!(
                "{} passes aligned and fused: the grey passes scatter about the fused profile",
                passes.len()
            ),
            series,
        }],
        shade: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An empty y_std column is no y_std; a partly empty one is an error.
    #[test]
    fn an_empty_y_std_column_is_none() {
        let dir = std::env::temp_dir().join(format!("driveby-survey-std-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let rows = |std: &dyn Fn(usize) -> String| {
            let mut s = String::from("x,y,y_std\n");
            for i in 0..100 {
                s += &format!("{},{},{}\n", i as f64 * 0.02, 1e-3 * i as f64, std(i));
            }
            s
        };
        let empty = dir.join("empty.csv");
        std::fs::write(&empty, rows(&|_| String::new())).unwrap();
        assert!(read_profile_with_std(&empty).unwrap().y_std.is_none());
        let partial = dir.join("partial.csv");
        std::fs::write(
            &partial,
            rows(&|i| if i == 5 { String::new() } else { "0.01".into() }),
        )
        .unwrap();
        let e = read_profile_with_std(&partial).unwrap_err().to_string();
        assert!(e.contains("line 7") && e.contains("y_std"), "{e}");
        let full = dir.join("full.csv");
        std::fs::write(&full, rows(&|_| "0.01".into())).unwrap();
        assert_eq!(
            read_profile_with_std(&full).unwrap().y_std.unwrap().len(),
            100
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
