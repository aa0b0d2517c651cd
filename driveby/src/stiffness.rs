//! `driveby stiffness PROFILE... --load N...`: loaded rail profiles of
//! different axle loads (`estimate`'s output of an empty and a loaded
//! wagon, say), split into the rail's geometry and its support stiffness
//! per sleeper bay, with the soft zones (the core's `stiffness`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_core::assess::stiffness::{
    separate, ComplianceCurve, LoadedProfile, SeparateOptions, SoftZone,
};
use driveby_core::track::rail::TrackParams;
use plotters::style::RGBColor;
use serde::Serialize;

use crate::output::write_together;
use crate::plot::{Figure, Panel, Series};
use crate::Error;
use driveby_app::table::Table;

/// One input: a profile file and the loads its axles rode with.
#[derive(Debug, Clone, Serialize)]
pub struct StiffnessInput {
    /// The profile (`x`, `y`, and `y_2` for the rear axle if `rear_load` is given).
    pub profile: PathBuf,
    /// The front axle's load, N.
    pub load: f64,
    /// The rear axle's load, N (None: the rear axle's profile is not used).
    pub rear_load: Option<f64>,
}

/// The JSON summary.
#[derive(Debug, Clone, Serialize)]
pub struct StiffnessReport {
    /// The inputs.
    pub inputs: Vec<StiffnessInput>,
    /// The track's nominal support stiffness and sleeper spacing.
    pub k_support_n_per_m: f64,
    /// See `k_support_n_per_m`.
    pub sleeper_spacing_m: f64,
    /// The model's nominal compliance, m/N.
    pub nominal_compliance_m_per_n: f64,
    /// A bay's compliance scatter over the line, relative to the nominal.
    pub relative_scatter: f64,
    /// The stretch mapped, m.
    pub mapped_m: (f64, f64),
    /// The soft zones.
    pub zones: Vec<SoftZone>,
    /// How the numbers are made.
    pub method: &'static str,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

const METHOD: &str = "per point, least squares of y_j = g - L_j c over every profile j of \
    load L_j; the compliance c detrended by a 20 m running mean that leaves zone candidates \
    out, waves under 1.25 m cut, one window dropped at each end; a bay's stiffness ratio from \
    the track model's static compliance over a long zone of lost support; a soft zone is a \
    run of bays lost by 15 % or more, 3 times the scatter of its mean";

/// Reads the front profile, and the rear one where `rear` (blank cells: not covered).
fn read(input: &StiffnessInput) -> Result<Vec<LoadedProfile>, Error> {
    let t = Table::read(&input.profile)?;
    let xy = t.numbers(&[(t.need("x")?, "x"), (t.need("y")?, "y")])?;
    let mut out = vec![LoadedProfile {
        x: xy[0].clone(),
        y: xy[1].clone(),
        load: input.load,
    }];
    if let Some(load) = input.rear_load {
        let y2 = t.blank_or_numbers(t.need("y_2")?, "y_2")?;
        let (x, y): (Vec<f64>, Vec<f64>) = xy[0]
            .iter()
            .zip(&y2)
            .filter(|(_, y)| y.is_finite())
            .map(|(x, y)| (*x, *y))
            .unzip();
        out.push(LoadedProfile { x, y, load });
    }
    Ok(out)
}

/// Runs the separation into `dir`.
pub fn stiffness(
    inputs: &[StiffnessInput],
    track: &TrackParams,
    dir: &Path,
) -> Result<StiffnessReport, Error> {
    let mut profiles = vec![];
    for i in inputs {
        profiles.extend(read(i)?);
    }
    let curve = ComplianceCurve::for_track(track)
        .map_err(|e| Error::Input(format!("stiffness: the track: {e}")))?;
    let m = separate(&profiles, &curve, &SeparateOptions::default())
        .map_err(|e| Error::Input(format!("stiffness: {e}")))?;
    let mut csv = String::from("x,geometry,compliance\n");
    for k in 0..m.x.len() {
        let _ = writeln!(csv, "{},{},{}", m.x[k], m.geometry[k], m.compliance[k]);
    }
    let mut bays = String::from("x,compliance,stiffness_ratio,stiffness_ratio_std\n");
    for b in &m.bays {
        let _ = writeln!(
            bays,
            "{},{},{},{}",
            b.x, b.compliance, b.stiffness_ratio, b.stiffness_ratio_std
        );
    }
    let figure = figure(&m);
    let mut outputs = write_together(
        dir,
        "stiffness",
        &[
            ("stiffness.csv".into(), csv),
            ("stiffness.bays.csv".into(), bays),
        ],
        &figure,
    )?;
    let json = dir.join("stiffness.json");
    outputs.insert(2, json.clone());
    let report = StiffnessReport {
        inputs: inputs.to_vec(),
        k_support_n_per_m: track.k_support,
        sleeper_spacing_m: track.sleeper_spacing,
        nominal_compliance_m_per_n: m.nominal_compliance,
        relative_scatter: m.compliance_std / m.nominal_compliance,
        mapped_m: (m.x[0], m.x[m.x.len() - 1]),
        zones: m.zones.clone(),
        method: METHOD,
        outputs,
    };
    crate::output::write_json(&json, &report)?;
    Ok(report)
}

const GEOMETRY: RGBColor = RGBColor(30, 30, 30);
const RATIO: RGBColor = RGBColor(30, 90, 200);
const SOFT: RGBColor = RGBColor(210, 30, 30);

fn figure(m: &driveby_core::assess::stiffness::StiffnessMap) -> Figure {
    let mut ratio = vec![Series {
        label: "support stiffness / nominal, per sleeper bay".into(),
        color: RATIO,
        width: 2,
        points: m.bays.iter().map(|b| (b.x, b.stiffness_ratio)).collect(),
    }];
    for (i, z) in m.zones.iter().enumerate() {
        ratio.push(Series {
            label: if i == 0 {
                "soft zone".into()
            } else {
                String::new()
            },
            color: SOFT,
            width: 3,
            points: vec![(z.start, 1.0 - z.loss), (z.end, 1.0 - z.loss)],
        });
    }
    Figure {
        x_label: "x (m)".into(),
        y_label: "geometry (mm) / stiffness ratio".into(),
        panels: vec![
            Panel {
                caption: "the rail's geometry, the loads' deflection taken out (mm)".into(),
                series: vec![Series {
                    label: "geometry".into(),
                    color: GEOMETRY,
                    width: 1,
                    points: m
                        .x
                        .iter()
                        .zip(&m.geometry)
                        .map(|(x, g)| (*x, g * 1e3))
                        .collect(),
                }],
            },
            Panel {
                caption: format!(
                    "support stiffness ({} soft zone{}; a bay's scatter {:.1} % of the nominal compliance)",
                    m.zones.len(),
                    if m.zones.len() == 1 { "" } else { "s" },
                    100.0 * m.compliance_std / m.nominal_compliance
                ),
                series: ratio,
            },
        ],
        shade: None,
    }
}
