//! `driveby condition PROFILE.csv --kind road|rail`: the indices owners
//! act on, per section of a profile (any CSV with columns `x`, `y` in
//! metres; `driveby estimate`'s output as it is). Road: IRI and the ISO
//! 8608 class; rail: the longitudinal level in EN 13848's D1 and D2 bands
//! against alert limits. The numerics are the core's (`condition`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_core::assess::condition::{
    rail_condition, road_condition, RailSection, RoadSection, D1, D2,
};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::output::write_together;
use crate::plot::{Figure, Panel, Series};
use crate::Error;
use driveby_app::table::Table;

/// What the profile is of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// A road: IRI and ISO 8608 class per section.
    Road,
    /// A rail: EN 13848 longitudinal level per section.
    Rail,
}

/// The report's options.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ConditionOptions {
    /// Road or rail.
    pub kind: Kind,
    /// Section length, m (None: 100 m for a road, 200 m for a rail).
    pub section: Option<f64>,
    /// Rail: alert limit on the D1 standard deviation per section, m.
    pub alert_sd_d1: Option<f64>,
    /// Rail: alert limit on the largest |D1| (an isolated defect), m.
    pub alert_max_d1: Option<f64>,
}

/// One section of the report, as the CSV and the JSON give it.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum Section {
    /// A road section.
    Road(RoadSection),
    /// A rail section and its flags.
    Rail {
        /// The indices.
        #[serde(flatten)]
        section: RailSection,
        /// sd_d1 above its alert limit.
        alert_sd_d1: bool,
        /// max_d1 above its alert limit.
        alert_max_d1: bool,
    },
}

/// The JSON summary.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionReport {
    /// The profile file.
    pub input: PathBuf,
    /// The options.
    pub options: ConditionOptions,
    /// Section length used, m.
    pub section_m: f64,
    /// The sections.
    pub sections: Vec<Section>,
    /// How the numbers are made.
    pub method: &'static str,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

/// Reads columns `x` and `y_hp` (or `y`) of a CSV with a header; every
/// fault names its line.
pub fn read_profile(path: &Path) -> Result<(Vec<f64>, Vec<f64>), Error> {
    profile_columns(&Table::read(path)?)
}

/// Columns `x` (a uniform increasing grid) and the profile of a table
/// already read: `y_hp` where the file has it (`driveby estimate` writes
/// it: the profile without its unobservable long waves), else `y`.
pub fn profile_columns(table: &Table) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let profile = match table.find("y_hp") {
        Some(c) => (c, "y_hp"),
        None => (table.need("y")?, "y"),
    };
    let mut xy = table.numbers(&[(table.need("x")?, "x"), profile])?;
    let (y, x) = (xy.pop().unwrap_or_default(), xy.pop().unwrap_or_default());
    let lines = table.lines();
    if x.len() >= 2 {
        let dx = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
        for i in 1..x.len() {
            if !(dx > 0.0 && ((x[i] - x[i - 1]) / dx - 1.0).abs() <= 1e-3) {
                return Err(table.error(
                    lines[i],
                    format!(
                        "column `x`: {} after {}: x must be a uniform increasing grid (mean step {dx} m)",
                        x[i],
                        x[i - 1]
                    ),
                ).into());
            }
        }
    }
    Ok((x, y))
}

/// The colour of a road section's class (A green … H red) or of a rail
/// section (red if flagged).
fn class_colour(class: char) -> RGBColor {
    let k = (class as u8).saturating_sub(b'A').min(7) as f64 / 7.0;
    RGBColor((40.0 + 200.0 * k) as u8, (170.0 - 130.0 * k) as u8, 60)
}

/// The section length: the option's, or 100 m for a road and 200 m for a rail.
pub fn section_length(o: &ConditionOptions) -> f64 {
    o.section.unwrap_or(match o.kind {
        Kind::Road => 100.0,
        Kind::Rail => 200.0,
    })
}

/// Whether the report on (x, y) can be made, without writing anything: for
/// callers that must not write their own files and then fail here.
pub fn check(x: &[f64], y: &[f64], o: &ConditionOptions, name: &str) -> Result<(), Error> {
    check_alerts(o)?;
    let fail =
        |e: driveby_core::assess::condition::ConditionError| Error::Input(format!("{name}: {e}"));
    match o.kind {
        Kind::Road => road_condition(x, y, section_length(o)).map(|_| ()),
        Kind::Rail => rail_condition(x, y, section_length(o)).map(|_| ()),
    }
    .map_err(fail)
}

fn check_alerts(o: &ConditionOptions) -> Result<(), Error> {
    for (name, v) in [
        ("alert-sd-d1", o.alert_sd_d1),
        ("alert-max-d1", o.alert_max_d1),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Input(format!("--{name} must be > 0, got {v}")));
            }
        }
    }
    Ok(())
}

/// Runs the report on `input` into `dir`.
pub fn condition(input: &Path, o: &ConditionOptions, dir: &Path) -> Result<ConditionReport, Error> {
    let (x, y) = read_profile(input)?;
    let section = section_length(o);
    check_alerts(o)?;
    let fail = |e: driveby_core::assess::condition::ConditionError| {
        Error::Input(format!("{}: {e}", input.display()))
    };
    let stem = input
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "profile".into());
    let mm = |a: usize, b: usize, ys: &[f64]| -> Vec<(f64, f64)> {
        (a..=b).map(|i| (x[i], ys[i] * 1e3)).collect()
    };
    let index = |v: f64| x.partition_point(|&p| p < v - 1e-9).min(x.len() - 1);
    let mut csv = String::new();
    let (sections, panels, method) = match o.kind {
        Kind::Road => {
            let s = road_condition(&x, &y, section).map_err(fail)?;
            csv += "start,end,iri,gd_n0,iso_class\n";
            let mut series = Vec::new();
            for r in &s {
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{}",
                    r.start, r.end, r.iri, r.gd_n0, r.iso_class
                );
                series.push(Series {
                    label: String::new(),
                    color: class_colour(r.iso_class),
                    width: 2,
                    points: mm(index(r.start), index(r.end), &y),
                });
            }
            let worst = s.iter().map(|r| r.iso_class).max().unwrap_or('A');
            let caption = format!(
                "road profile by ISO 8608 class per {section} m (green A ... red H); IRI {:.2}-{:.2} m/km, worst class {worst}",
                s.iter().map(|r| r.iri).fold(f64::MAX, f64::min),
                s.iter().map(|r| r.iri).fold(0.0, f64::max)
            );
            (
                s.into_iter().map(Section::Road).collect::<Vec<_>>(),
                vec![Panel { caption, series }],
                "IRI: ASTM E1926 Golden Car at 80 km/h, 250 mm moving average, 11 m initialisation, exact discretisation, run over the whole profile and averaged per section; ISO 8608: G_d(0.1 /m) fitted for waviness 2 to the section's detrended Hann-windowed periodogram between 2 cycles per section and 2.83 cycle/m",
            )
        }
        Kind::Rail => {
            let (s, d1, d2) = rail_condition(&x, &y, section).map_err(fail)?;
            csv += "start,end,sd_d1,sd_d2,max_d1,x_max_d1,alert_sd_d1,alert_max_d1\n";
            let (mut s1, mut s2) = (Vec::new(), Vec::new());
            let mut out = Vec::new();
            for r in s {
                let a_sd = o.alert_sd_d1.is_some_and(|l| r.sd_d1 > l);
                let a_max = o.alert_max_d1.is_some_and(|l| r.max_d1 > l);
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{},{},{},{}",
                    r.start, r.end, r.sd_d1, r.sd_d2, r.max_d1, r.x_max_d1, a_sd, a_max
                );
                let colour = if a_sd || a_max {
                    RGBColor(220, 40, 40)
                } else {
                    RGBColor(40, 150, 60)
                };
                let (a, b) = (index(r.start), index(r.end));
                s1.push(Series {
                    label: String::new(),
                    color: colour,
                    width: 2,
                    points: mm(a, b, &d1),
                });
                s2.push(Series {
                    label: String::new(),
                    color: RGBColor(40, 110, 200),
                    width: 1,
                    points: mm(a, b, &d2),
                });
                out.push(Section::Rail {
                    section: r,
                    alert_sd_d1: a_sd,
                    alert_max_d1: a_max,
                });
            }
            let flagged = out
                .iter()
                .filter(|s| {
                    matches!(
                        s,
                        Section::Rail {
                            alert_sd_d1: true,
                            ..
                        } | Section::Rail {
                            alert_max_d1: true,
                            ..
                        }
                    )
                })
                .count();
            (
                out,
                vec![
                    Panel {
                        caption: format!("longitudinal level D1 ({}-{} m) per {section} m section: {flagged} flagged (red)", D1.0, D1.1),
                        series: s1,
                    },
                    Panel { caption: format!("longitudinal level D2 ({}-{} m)", D2.0, D2.1), series: s2 },
                ],
                "EN 13848 wavelength bands D1 3-25 m and D2 25-70 m: an ideal (brick-wall) band-pass in the wavenumber domain of the whole profile, its line removed and mirrored: zero-phase, so an isolated defect stays where it is and keeps its sign, and the band edges are exact (the standard's recursive filters roll off over an octave at each edge)",
            )
        }
    };
    let figure = Figure {
        x_label: "position along the line, m".into(),
        y_label: "level, mm".into(),
        panels,
        shade: None,
    };
    let mut report = ConditionReport {
        input: input.to_path_buf(),
        options: *o,
        section_m: section,
        sections,
        method,
        outputs: [
            format!("{stem}.condition.csv"),
            format!("{stem}.json"),
            format!("{stem}.png"),
            format!("{stem}.svg"),
        ]
        .iter()
        .map(|f| dir.join(f))
        .collect(),
    };
    let json = serde_json::to_string_pretty(&report).map_err(|e| Error::Output {
        path: dir.join(format!("{stem}.json")),
        message: e.to_string(),
    })?;
    report.outputs = write_together(
        dir,
        &stem,
        &[
            (format!("{stem}.condition.csv"), csv),
            (format!("{stem}.json"), json + "\n"),
        ],
        &figure,
    )?;
    Ok(report)
}
