//! `driveby change EARLIER LATER --out DIR`: two surveys of one line (each
//! `survey`'s `survey.profile.csv`, with its `spread` column), the later
//! aligned onto the earlier, and the stretches whose profile changed by
//! more than the surveys' own scatter explains (the core's `change`); with
//! each section's condition in both surveys.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_core::assess::change::{compare, Change, ChangeError, ChangeOptions, SurveyProfile};
use driveby_core::assess::condition::{rail_condition, road_condition};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::condition::{profile_columns, section_length, ConditionOptions, Kind};
use crate::output::write_together;
use crate::plot::{Figure, Panel, Series};
use crate::Error;
use driveby_app::table::Table;

/// A section's condition in both surveys, and how many changes fall in it.
#[derive(Debug, Clone, Serialize)]
pub struct SectionChange {
    /// Section start and end, m (the earlier survey's positions).
    pub start: f64,
    /// See `start`.
    pub end: f64,
    /// The section's index in each survey: road `iri` (m/km), rail `sd_d1` (m).
    pub index: &'static str,
    /// Its value in the earlier survey.
    pub before: f64,
    /// In the later survey.
    pub after: f64,
    /// Rail: the largest |D1| in each survey (an isolated defect), m.
    pub max_d1: Option<(f64, f64)>,
    /// Changes found in the section.
    pub changes: usize,
}

/// The JSON summary.
#[derive(Debug, Clone, Serialize)]
pub struct ChangeReport {
    /// The earlier survey's profile.
    pub earlier: PathBuf,
    /// The later one's.
    pub later: PathBuf,
    /// x_earlier = offset + scale · x_later: offset, m.
    pub offset_m: f64,
    /// The scale.
    pub scale: f64,
    /// The stretch compared, m.
    pub compared_m: (f64, f64),
    /// Mean standard deviation of the difference, m.
    pub mean_sigma_m: f64,
    /// The changes found.
    pub changes: Vec<Change>,
    /// Each section's condition before and after.
    pub sections: Vec<SectionChange>,
    /// How the numbers are made.
    pub method: &'static str,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

const METHOD: &str = "the later survey's fused profile aligned onto the earlier's (offset and \
    scale, as a pass onto a survey); their difference detrended by a running mean over the \
    alignment band's longest wavelength that leaves changed stretches out, its waves shorter \
    than the band cut; its standard deviation from both surveys' spread (the standard error \
    of each fused profile from its passes' scatter), variance averaged over 10 m; a change \
    is a stretch beyond the threshold times that and the smallest change, extended to where \
    it falls below half its peak";

/// Reads a survey profile: `x`, `y` and `spread` (blank where unknown).
fn read_survey(path: &Path) -> Result<SurveyProfile, Error> {
    let table = Table::read(path)?;
    let (x, y) = profile_columns(&table)?;
    let spread = table.blank_or_numbers(
        table.need("spread").map_err(|e| {
            Error::Input(format!(
                "{e}: a survey profile is `driveby survey`'s survey.profile.csv"
            ))
        })?,
        "spread",
    )?;
    if x.len() < 4 {
        return Err(Error::Input(format!(
            "{}: needs at least 4 points",
            path.display()
        )));
    }
    Ok(SurveyProfile {
        x0: x[0],
        dx: (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64,
        y,
        spread,
    })
}

/// Compares the two surveys into `dir`.
pub fn change(
    earlier: &Path,
    later: &Path,
    o: &ChangeOptions,
    condition: &ConditionOptions,
    dir: &Path,
) -> Result<ChangeReport, Error> {
    let (e, l) = (read_survey(earlier)?, read_survey(later)?);
    if ((e.dx - l.dx) / e.dx).abs() > 1e-3 {
        return Err(Error::Input(format!(
            "{}: grid step {} m differs from {}'s {} m",
            later.display(),
            l.dx,
            earlier.display(),
            e.dx
        )));
    }
    let c = compare(&e, &l, o).map_err(|err| match err {
        ChangeError::Profile { which, message } => Error::Input(format!(
            "{}: {message}",
            if which == "earlier" { earlier } else { later }.display()
        )),
        other => Error::Input(format!("change: {other}")),
    })?;
    let a = c.alignment;
    let (ye, yl) = (&c.earlier, &c.later);
    let length = section_length(condition).min(c.x[c.x.len() - 1] - c.x[0]);
    let fail = |err: driveby_core::assess::condition::ConditionError| {
        Error::Input(format!("change: the compared stretch: {err}"))
    };
    let count = |s: f64, t: f64| {
        c.changes
            .iter()
            .filter(|ch| ch.end >= s && ch.start <= t)
            .count()
    };
    let sections: Vec<SectionChange> = match condition.kind {
        Kind::Road => {
            let b = road_condition(&c.x, ye, length).map_err(fail)?;
            let f = road_condition(&c.x, yl, length).map_err(fail)?;
            b.iter()
                .zip(&f)
                .map(|(b, f)| SectionChange {
                    start: b.start,
                    end: b.end,
                    index: "iri",
                    before: b.iri,
                    after: f.iri,
                    max_d1: None,
                    changes: count(b.start, b.end),
                })
                .collect()
        }
        Kind::Rail => {
            let (b, _, _) = rail_condition(&c.x, ye, length).map_err(fail)?;
            let (f, _, _) = rail_condition(&c.x, yl, length).map_err(fail)?;
            b.iter()
                .zip(&f)
                .map(|(b, f)| SectionChange {
                    start: b.start,
                    end: b.end,
                    index: "sd_d1",
                    before: b.sd_d1,
                    after: f.sd_d1,
                    max_d1: Some((b.max_d1, f.max_d1)),
                    changes: count(b.start, b.end),
                })
                .collect()
        }
    };
    let mut csv = String::from("x,earlier,later,difference,sigma,z\n");
    for k in 0..c.x.len() {
        let (s, z) = if c.sigma[k].is_finite() {
            (
                c.sigma[k].to_string(),
                (c.difference[k] / c.sigma[k]).to_string(),
            )
        } else {
            (String::new(), String::new())
        };
        let _ = writeln!(
            csv,
            "{},{},{},{},{s},{z}",
            c.x[k], ye[k], yl[k], c.difference[k]
        );
    }
    let figure = figure(&c.x, &c.difference, &c.sigma, &c.changes, o.threshold);
    let mut outputs = write_together(dir, "change", &[("change.csv".into(), csv)], &figure)?;
    let json = dir.join("change.json");
    outputs.insert(1, json.clone());
    let finite: Vec<f64> = c.sigma.iter().copied().filter(|s| s.is_finite()).collect();
    let report = ChangeReport {
        earlier: earlier.to_path_buf(),
        later: later.to_path_buf(),
        offset_m: a.offset,
        scale: a.scale,
        compared_m: (c.x[0], c.x[c.x.len() - 1]),
        mean_sigma_m: finite.iter().sum::<f64>() / finite.len().max(1) as f64,
        changes: c.changes.clone(),
        sections,
        method: METHOD,
        outputs,
    };
    crate::output::write_json(&json, &report)?;
    Ok(report)
}

const DIFFERENCE: RGBColor = RGBColor(30, 30, 30);
const LIMIT: RGBColor = RGBColor(120, 120, 220);
const CHANGED: RGBColor = RGBColor(210, 30, 30);

fn figure(x: &[f64], d: &[f64], sigma: &[f64], changes: &[Change], threshold: f64) -> Figure {
    let band = |sign: f64| -> Vec<(f64, f64)> {
        x.iter()
            .zip(sigma)
            .filter(|(_, s)| s.is_finite())
            .map(|(x, s)| (*x, sign * threshold * s * 1e3))
            .collect()
    };
    let mut series = vec![
        Series {
            label: "later minus earlier".into(),
            color: DIFFERENCE,
            width: 1,
            points: x.iter().zip(d).map(|(x, d)| (*x, d * 1e3)).collect(),
        },
        Series {
            label: format!("±{threshold} σ (the surveys' scatter)"),
            color: LIMIT,
            width: 1,
            points: band(1.0),
        },
        Series {
            label: String::new(),
            color: LIMIT,
            width: 1,
            points: band(-1.0),
        },
    ];
    for (i, ch) in changes.iter().enumerate() {
        series.push(Series {
            label: if i == 0 {
                "changed".into()
            } else {
                String::new()
            },
            color: CHANGED,
            width: 3,
            points: x
                .iter()
                .zip(d)
                .filter(|(x, _)| **x >= ch.start && **x <= ch.end)
                .map(|(x, d)| (*x, d * 1e3))
                .collect(),
        });
    }
    Figure {
        x_label: "x (m, the earlier survey's positions)".into(),
        y_label: "profile change (mm)".into(),
        panels: vec![Panel {
            caption: match changes.len() {
                1 => format!("1 change beyond {threshold} σ"),
                n => format!("{n} changes beyond {threshold} σ"),
            },
            series,
        }],
        shade: None,
    }
}
