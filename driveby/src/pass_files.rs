//! An estimated pass's files: `<stem>.profile.csv`, `<stem>.json` and the
//! figure (`<stem>.png`, `.svg`), written together.

use std::path::Path;

use driveby_app::estimate::{observable_part, profile_csv, Estimated};
use driveby_core::signal::band::{band_pass, observable, BAND, OBSERVABLE_CUT};
use plotters::style::RGBColor;

use crate::output::{write_texts_together, write_together};
use crate::plot::{Figure, Panel, Series};
use crate::Error;

/// Writes `<stem>.profile.csv`, `<stem>.json`, `<stem>.png` and `.svg` into
/// `dir`, all or nothing (see [`write_together`]).
pub fn write(dir: &Path, stem: &str, e: &mut Estimated) -> Result<(), Error> {
    write_files(dir, stem, e, true)
}

/// [`write`], with or without the figure (a batch of passes skips it: a
/// figure costs more than the estimate).
pub fn write_files(
    dir: &Path,
    stem: &str,
    e: &mut Estimated,
    with_figure: bool,
) -> Result<(), Error> {
    let (csv_name, json_name) = (format!("{stem}.profile.csv"), format!("{stem}.json"));
    let mut names = vec![csv_name.clone(), json_name.clone()];
    if with_figure {
        names.extend([format!("{stem}.png"), format!("{stem}.svg")]);
    }
    e.summary.outputs = names.iter().map(|f| dir.join(f)).collect();
    let json = serde_json::to_string_pretty(&e.summary).map_err(|err| Error::Output {
        path: dir.join(&json_name),
        message: err.to_string(),
    })?;
    let texts = [(csv_name, profile_csv(e)), (json_name, json + "\n")];
    if with_figure {
        write_together(dir, stem, &texts, &figure(e))?;
    } else {
        write_texts_together(dir, &texts)?;
    }
    Ok(())
}

const FRONT: RGBColor = RGBColor(220, 50, 40);
const REAR: RGBColor = RGBColor(40, 110, 200);

fn figure(e: &Estimated) -> Figure {
    let mm = |ys: &[f64]| -> Vec<(f64, f64)> {
        e.x.iter().zip(ys).map(|(x, y)| (*x, y * 1e3)).collect()
    };
    let banded = |ys: &[f64]| {
        band_pass(ys, e.summary.options.grid, BAND.0, BAND.1).unwrap_or_else(|_| ys.to_vec())
    };
    let rear: Option<(Vec<f64>, Vec<f64>)> = e.y_2.as_ref().map(|y2| {
        e.x.iter()
            .zip(y2)
            .filter_map(|(x, y)| y.map(|y| (*x, y)))
            .unzip()
    });
    // The ideal band filter rings within half its longest wave of the
    // ends: those stretches are left out of the band panel.
    let (x_lo, x_hi) = (
        e.x.first().copied().unwrap_or(0.0) + 0.5 * BAND.1,
        e.x.last().copied().unwrap_or(0.0) - 0.5 * BAND.1,
    );
    let inner = |points: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
        let kept: Vec<(f64, f64)> = points
            .iter()
            .copied()
            .filter(|(x, _)| (x_lo..=x_hi).contains(x))
            .collect();
        if kept.len() >= 2 {
            kept
        } else {
            points
        }
    };
    let mut raw = vec![Series {
        label: "front axle".into(),
        color: FRONT,
        width: 2,
        points: mm(&observable_part(e)),
    }];
    let mut band = vec![Series {
        label: "front axle".into(),
        color: FRONT,
        width: 2,
        points: inner(mm(&banded(&e.y))),
    }];
    if let Some((xs, ys)) = &rear {
        if ys.len() >= 8 {
            let hp = observable(ys, e.summary.options.grid, OBSERVABLE_CUT)
                .unwrap_or_else(|_| ys.clone());
            raw.push(Series {
                label: "rear axle".into(),
                color: REAR,
                width: 1,
                points: xs.iter().zip(&hp).map(|(x, y)| (*x, y * 1e3)).collect(),
            });
            let b = band_pass(ys, e.summary.options.grid, BAND.0, BAND.1)
                .unwrap_or_else(|_| ys.clone());
            band.push(Series {
                label: "rear axle".into(),
                color: REAR,
                width: 1,
                points: inner(xs.iter().zip(&b).map(|(x, y)| (*x, y * 1e3)).collect()),
            });
        }
    }
    let method = serde_json::to_value(e.summary.options.method)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default();
    let name = e
        .summary
        .input
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    Figure {
        x_label: "position along the line, m".into(),
        y_label: "profile, mm".into(),
        panels: vec![
            Panel {
                caption: format!(
                    "{name}: profile as estimated ({method}), without its waves over {OBSERVABLE_CUT:.0} m and its vertical curve (not observable)"
                ),
                series: raw,
            },
            Panel {
                caption: format!(
                    "in the 1-30 m band: RMS {:.2} mm (front axle); {:.0} m at each end left out (the filter rings there)",
                    e.summary.band_rms_m[0] * 1e3,
                    0.5 * BAND.1
                ),
                series: band,
            },
        ],
        shade: None,
    }
}
