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

/// A path's file name, for a figure's caption.
fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The points with x in [lo, hi], or all of them if that leaves fewer
/// than two (a pass shorter than the band's ends).
fn within(points: Vec<(f64, f64)>, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let kept: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, _)| (lo..=hi).contains(x))
        .collect();
    if kept.len() >= 2 {
        kept
    } else {
        points
    }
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
    let inner = |points: Vec<(f64, f64)>| within(points, x_lo, x_hi);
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
    let name = file_name(&e.summary.input);
    profile_figure(
        format!(
            "{name}: profile as estimated ({method}), without its waves over {OBSERVABLE_CUT:.0} m and its vertical curve (not observable)"
        ),
        raw,
        e.summary.band_rms_m[0],
        band,
    )
}

/// An estimate's figure: the observable profile above, the band below with
/// its RMS (m) in the caption.
fn profile_figure(caption: String, raw: Vec<Series>, band_rms: f64, band: Vec<Series>) -> Figure {
    Figure {
        x_label: "position along the line, m".into(),
        y_label: "profile, mm".into(),
        panels: vec![
            Panel {
                caption,
                series: raw,
            },
            Panel {
                caption: format!(
                    "in the 1-30 m band: RMS {:.2} mm (front axle); {:.0} m at each end left out (the filter rings there)",
                    band_rms * 1e3,
                    0.5 * BAND.1
                ),
                series: band,
            },
        ],
        shade: None,
    }
}

/// Estimates the ride in `path` by `plan` and writes its files like
/// [`write_files`]: the profile CSV as its blocks finish (so the memory is
/// that of a section, whatever the ride's length), the JSON and a figure of
/// the profile's envelope ([`Envelope`]) at the end; the CSV is renamed
/// into place with the others, or removed if anything fails.
pub fn write_ride(
    dir: &Path,
    stem: &str,
    path: &Path,
    x_start: f64,
    options: &driveby_app::estimate::EstimateOptions,
    plan: &driveby_app::ride::Plan,
    with_figure: bool,
) -> Result<driveby_app::estimate::EstimateSummary, Error> {
    use std::io::Write as _;
    let csv_name = format!("{stem}.profile.csv");
    let (tmp, fin) = (dir.join(format!(".{csv_name}.tmp")), dir.join(&csv_name));
    let io = |err: std::io::Error| Error::Output {
        path: fin.clone(),
        message: err.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(io)?;
    let result = (|| {
        let mut csv = std::io::BufWriter::new(std::fs::File::create(&tmp).map_err(io)?);
        let mut wrote_header = false;
        let mut figure = RideFigure::default();
        let sink_io = |err: std::io::Error| driveby_app::Error::Output {
            path: fin.clone(),
            message: err.to_string(),
        };
        let mut sink = |b: driveby_app::ride::Block| -> Result<(), driveby_app::Error> {
            if !wrote_header {
                let rear = if b.y_2.is_some() { ",y_2" } else { "" };
                writeln!(csv, "x,y,y_std{rear},y_hp").map_err(sink_io)?;
                wrote_header = true;
            }
            let mut line = String::new();
            for i in 0..b.x.len() {
                use std::fmt::Write as _;
                line.clear();
                let _ = write!(line, "{},{},", b.x[i], b.y[i]);
                if let Some(sd) = &b.y_std {
                    let _ = write!(line, "{}", sd[i]);
                }
                if let Some(y2) = &b.y_2 {
                    let _ = match y2[i] {
                        Some(v) => write!(line, ",{v}"),
                        None => write!(line, ","),
                    };
                }
                let _ = writeln!(line, ",{}", b.y_hp[i]);
                csv.write_all(line.as_bytes()).map_err(sink_io)?;
            }
            figure.add(&b);
            Ok(())
        };
        let mut summary =
            driveby_app::ride::estimate_ride(path, x_start, options, plan, &mut sink)?;
        csv.flush().map_err(io)?;
        drop(csv);
        let json_name = format!("{stem}.json");
        let mut names = vec![csv_name.clone(), json_name.clone()];
        if with_figure {
            names.extend([format!("{stem}.png"), format!("{stem}.svg")]);
        }
        summary.outputs = names.iter().map(|f| dir.join(f)).collect();
        let json = serde_json::to_string_pretty(&summary).map_err(|err| Error::Output {
            path: dir.join(&json_name),
            message: err.to_string(),
        })?;
        let texts = [(json_name, json + "\n")];
        if with_figure {
            write_together(dir, stem, &texts, &figure.figure(&summary))?;
        } else {
            write_texts_together(dir, &texts)?;
        }
        std::fs::rename(&tmp, &fin).map_err(io)?;
        Ok(summary)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// A bucket of an [`Envelope`]: its index, its lowest and highest point.
type Bucket = (i64, (f64, f64), (f64, f64));

/// The most buckets an [`Envelope`] keeps (two points each).
const ENVELOPE_BUCKETS: usize = 4000;

/// A series' envelope along x: the lowest and highest point of each of at
/// most [`ENVELOPE_BUCKETS`] buckets of equal length, the buckets doubled
/// in length whenever the series outgrows them: a figure of a ride of any
/// length that shows every peak.
#[derive(Debug, Clone, Default)]
struct Envelope {
    origin: Option<f64>,
    width: f64,
    // (bucket, lowest, highest), in order.
    buckets: Vec<Bucket>,
}

impl Envelope {
    fn add(&mut self, x: f64, y: f64) {
        let origin = *self.origin.get_or_insert(x);
        if self.width == 0.0 {
            self.width = 0.05;
        }
        let b = ((x - origin) / self.width).floor() as i64;
        match self.buckets.last_mut() {
            Some(last) if last.0 == b => {
                if y < last.1 .1 {
                    last.1 = (x, y);
                }
                if y > last.2 .1 {
                    last.2 = (x, y);
                }
            }
            _ => self.buckets.push((b, (x, y), (x, y))),
        }
        if self.buckets.len() > ENVELOPE_BUCKETS {
            self.width *= 2.0;
            let mut merged: Vec<Bucket> = Vec::new();
            for (b, lo, hi) in self.buckets.drain(..) {
                let b = b.div_euclid(2);
                match merged.last_mut() {
                    Some(m) if m.0 == b => {
                        if lo.1 < m.1 .1 {
                            m.1 = lo;
                        }
                        if hi.1 > m.2 .1 {
                            m.2 = hi;
                        }
                    }
                    _ => merged.push((b, lo, hi)),
                }
            }
            self.buckets = merged;
        }
    }

    /// The points in order along x, in mm, within [lo, hi] if that leaves two.
    fn points(&self, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        let all: Vec<(f64, f64)> = self
            .buckets
            .iter()
            .flat_map(|(_, a, b)| if a.0 <= b.0 { [*a, *b] } else { [*b, *a] })
            .map(|(x, y)| (x, y * 1e3))
            .collect();
        within(all, lo, hi)
    }
}

/// The figure of a ride estimated in blocks: the envelopes of its panels'
/// series.
#[derive(Debug, Clone, Default)]
struct RideFigure {
    raw: Envelope,
    band: Envelope,
    rear_raw: Envelope,
    rear_band: Envelope,
    rear: bool,
}

impl RideFigure {
    fn add(&mut self, b: &driveby_app::ride::Block) {
        for i in 0..b.x.len() {
            self.raw.add(b.x[i], b.y_hp[i]);
            self.band.add(b.x[i], b.band[i]);
        }
        if let Some((hp, band)) = &b.rear {
            for i in 0..b.x.len() {
                if let (Some(h), Some(v)) = (hp[i], band[i]) {
                    self.rear = true;
                    self.rear_raw.add(b.x[i], h);
                    self.rear_band.add(b.x[i], v);
                }
            }
        }
    }

    fn figure(&self, s: &driveby_app::estimate::EstimateSummary) -> Figure {
        let (x0, x1) = (s.grid_m.0, s.grid_m.1);
        let (lo, hi) = (x0 + 0.5 * BAND.1, x1 - 0.5 * BAND.1);
        let series = |label: &str, color, width, points| Series {
            label: label.into(),
            color,
            width,
            points,
        };
        let mut raw = vec![series(
            "front axle",
            FRONT,
            2,
            self.raw.points(f64::MIN, f64::MAX),
        )];
        let mut band = vec![series("front axle", FRONT, 2, self.band.points(lo, hi))];
        if self.rear {
            raw.push(series(
                "rear axle",
                REAR,
                1,
                self.rear_raw.points(f64::MIN, f64::MAX),
            ));
            band.push(series("rear axle", REAR, 1, self.rear_band.points(lo, hi)));
        }
        let name = file_name(&s.input);
        let sections = s.sections.as_ref().map_or(0, Vec::len);
        profile_figure(
            format!(
                "{name}: profile as estimated in {sections} sections, without its waves over {OBSERVABLE_CUT:.0} m (envelope)"
            ),
            raw,
            s.band_rms_m[0],
            band,
        )
    }
}
