//! The bridge case: the road vehicle of Table 1 crossing a bridge through
//! the FMUs (Road → Bridge ↔ HalfCar → ProfileEstimator), and what its
//! signals tell about the bridge:
//! - the loaded profile over the bridge from the estimate, against the
//!   truth (the road plus the deck's deflection under the wheels);
//! - the bridge's first frequency from the passing vehicle (the indirect
//!   method) at 5–20 m/s on a smooth and an ISO class A road;
//! - a loss of EI from two passes, healthy and damaged;
//! - what the deck's own sensors read.
//!
//! This module runs the passes and writes the files; `frequency`, `damage`
//! and `deck` read the passes.

use std::path::Path;

use driveby_core::track::bridge::{Bridge, BridgeParams};
use driveby_core::HalfCarParams;
use serde::Serialize;

use crate::cosim::{self, BridgeOptions, DeckReading, Options, RoadOptions, Run};
use crate::estimation::{Estimation, EstimationReport};
use crate::output::{write_csv, write_json, RunSummary};
use crate::plot::{self, Figure, Panel, Series, CALCULATED as CALC, SECOND as BODY, TRUTH as TRUE};
use crate::Error;

mod damage;
mod deck;
mod frequency;

use damage::{change_points, damage_figure, damage_row, repeatability};
pub use damage::{DamageRow, DAMAGES, DETECTION_RATIO, DETECTION_REACH};
pub use deck::DeckReport;
use deck::{deck_figure, deck_report, write_deck_csv};
pub use frequency::{frequency_band, FrequencyRow, FREQUENCY_SPEEDS};
use frequency::{frequency_row, records, spectrum_figure};

/// One pass over the bridge and its errors.
#[derive(Debug, Clone, Serialize)]
pub struct PassReport {
    /// Run figures.
    #[serde(flatten)]
    pub run: RunSummary,
    /// Noise, method and the band errors over the whole run.
    pub estimation: EstimationReport,
    /// Max |w_cosim − w_core| under each axle against the core's coupled
    /// ride on the same road, m.
    pub monolithic_distance_m: [f64; 2],
    /// Over the bridge (the front axle on the deck): the largest
    /// |calculated − true| loaded profile under each axle, m.
    pub max_error_on_bridge_m: [f64; 2],
    /// The deck's largest deflection under the front wheel (the truth less
    /// the road), m.
    pub max_deflection_m: f64,
}

/// The bridge case's report.
#[derive(Debug, Clone, Serialize)]
pub struct BridgeReport {
    /// The bridge.
    pub bridge: BridgeParams,
    /// Its first natural frequency (the FE model's), Hz.
    pub first_frequency_hz: f64,
    /// The pass at the run's speed on the run's road.
    pub pass: PassReport,
    /// What the deck's sensors read during that pass.
    pub deck: DeckReport,
    /// The frequency study.
    pub frequency: Vec<FrequencyRow>,
    /// The largest calculated change two healthy passes (each with its own
    /// sensor noise) show on the deck, m: what a damage must exceed.
    pub repeatability_m: f64,
    /// The damage study, at the run's speed and road.
    pub damage: Vec<DamageRow>,
    /// Passes averaged for each record of the two studies.
    pub passes: usize,
}

/// One pass: the co-simulation, the profile the estimation gives and
/// what the deck's sensors read.
fn pass(
    o: &Options,
    b: &BridgeOptions,
) -> Result<(Run, EstimationReport, Vec<DeckReading>), Error> {
    let (raw, deck) = cosim::bridge(o, b)?;
    // Not rigid: the deck moves between the axles' passings, so the two
    // wheels do not ride one profile.
    let (run, report) = crate::cases::estimated(
        o,
        raw,
        HalfCarParams::ROAD,
        driveby_app::estimate::ROAD_PRIOR,
        false,
    )?;
    Ok((run, report, deck))
}

/// The options of pass `index` of a campaign: each pass its own sensor
/// noise; `group` (None: the healthy deck's first group) tells the sets
/// of passes apart. The first pass of the healthy group is the run's own.
fn campaign_pass(o: &Options, group: Option<u64>, index: usize) -> Options {
    let base = match group {
        None => o.estimation.seed,
        Some(k) => o.estimation.seed ^ (0x00B2_1D6E + k),
    };
    Options {
        estimation: Estimation {
            seed: base ^ ((index as u64) << 40),
            ..o.estimation
        },
        progress: false,
        ..o.clone()
    }
}

/// The mean of `n` passes of `b` (see [`campaign_pass`]): their calculated
/// profiles and measured body accelerations averaged, point by point. The
/// crossing is the same each time, so what the deck does adds up and the
/// sensors' noise averages down as 1/√n.
fn mean_pass(o: &Options, b: &BridgeOptions, group: Option<u64>, n: usize) -> Result<Run, Error> {
    let (mut mean, _, _) = pass(&campaign_pass(o, group, 0), b)?;
    for index in 1..n {
        let (run, _, _) = pass(&campaign_pass(o, group, index), b)?;
        for (m, s) in mean.samples.iter_mut().zip(&run.samples) {
            for a in 0..2 {
                m.y_est[a] += s.y_est[a];
            }
            m.acc_s += s.acc_s;
        }
    }
    let scale = 1.0 / n.max(1) as f64;
    for m in &mut mean.samples {
        m.y_est = m.y_est.map(|y| y * scale);
        m.acc_s *= scale;
    }
    Ok(mean)
}

fn on_deck(b: &BridgeParams, x: f64) -> bool {
    (b.start..=b.end()).contains(&x)
}

fn pass_report(
    o: &Options,
    b: &BridgeOptions,
    run: &Run,
    estimation: EstimationReport,
    road: &dyn Fn(f64) -> f64,
) -> Result<PassReport, Error> {
    let mut on_bridge = [0.0f64; 2];
    let mut deflection: f64 = 0.0;
    for s in run.samples.iter().filter(|s| on_deck(&b.bridge, s.x[0])) {
        for (a, e) in on_bridge.iter_mut().enumerate() {
            *e = e.max((s.y_est[a] - s.y_true[a]).abs());
        }
        deflection = deflection.max((s.y_true[0] - road(s.x[0])).abs());
    }
    Ok(PassReport {
        run: RunSummary::of(run, o.dt, o.speed),
        estimation,
        monolithic_distance_m: cosim::bridge_monolithic_distance(o, b, run)?,
        max_error_on_bridge_m: on_bridge,
        max_deflection_m: deflection,
    })
}

/// The case: the pass at `o`'s speed on `road` (None: smooth) with its
/// figure, the frequency study and the damage study; CSV, JSON and figures
/// into `out`.
pub fn bridge(
    o: &Options,
    b: &BridgeOptions,
    class_a: &RoadOptions,
    passes: usize,
    out: &Path,
) -> Result<BridgeReport, Error> {
    if passes == 0 {
        return Err(Error::Input("--passes must be at least 1".into()));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::Output {
        path: out.to_path_buf(),
        message: e.to_string(),
    })?;
    let f1 = Bridge::new(b.bridge, 0.5)
        .map_err(|e| Error::Input(format!("the bridge: {e}")))?
        .omegas()[0]
        / std::f64::consts::TAU;
    let road_height = road_heights(o, b)?;
    let band = frequency_band(&cosim::vehicle(o, HalfCarParams::ROAD)?);
    let (run, estimation, readings) = pass(o, b)?;
    write_csv(&out.join("bridge.csv"), &run)?;
    plot::save(&profile_figure(b, &run, &road_height), &out.join("bridge"))?;
    let main = pass_report(o, b, &run, estimation, &road_height)?;
    let (deck, statics) = deck_report(o, b, &run, &readings)?;
    let supports = deck.reactions_n.len();
    write_deck_csv(
        &out.join("bridge_deck.csv"),
        &run,
        &readings,
        &statics,
        supports,
    )?;
    plot::save(
        &deck_figure(&b.bridge, &run, &readings, &statics),
        &out.join("bridge_deck"),
    )?;

    let mut frequency = Vec::new();
    let mut spectra = Vec::new();
    for (label, road) in [("smooth", None), ("ISO class A", Some(class_a.clone()))] {
        for speed in FREQUENCY_SPEEDS {
            let at = Options {
                speed,
                progress: false,
                ..o.clone()
            };
            let options = BridgeOptions {
                road: road.clone(),
                ..b.clone()
            };
            let run = mean_pass(&at, &options, None, passes)?;
            frequency.push(frequency_row(
                (speed, label),
                band,
                &b.bridge,
                f1,
                &run,
                o.dt,
            ));
            if speed == 10.0 {
                spectra.push((label, records(&b.bridge, &run)));
            }
        }
    }
    plot::save(
        &spectrum_figure(&spectra, f1, band, o.dt),
        &out.join("bridge_frequency"),
    )?;

    let healthy = if passes == 1 {
        run
    } else {
        mean_pass(o, b, None, passes)?
    };
    let repeat = mean_pass(o, b, Some(0), passes)?;
    let repeatability = repeatability(&b.bridge, &healthy, &repeat);
    let mut damage = Vec::new();
    let mut drawn = Vec::new();
    for (k, &(centre, length, loss)) in DAMAGES.iter().enumerate() {
        let middle = b.bridge.start + centre * b.bridge.spans[0];
        let damaged = BridgeOptions {
            bridge: BridgeParams {
                damage_start: middle - 0.5 * length,
                damage_end: middle + 0.5 * length,
                damage_loss: loss,
                ..b.bridge
            },
            ..b.clone()
        };
        let run = mean_pass(o, &damaged, Some(k as u64 + 1), passes)?;
        let row = damage_row(&damaged.bridge, &healthy, &run, repeatability);
        if length == 2.0 && loss == 0.5 {
            drawn.push((row.zone, change_points(&damaged.bridge, &healthy, &run)));
        }
        damage.push(row);
    }
    plot::save(
        &damage_figure(&b.bridge, &drawn),
        &out.join("bridge_damage"),
    )?;

    let report = BridgeReport {
        bridge: b.bridge,
        first_frequency_hz: f1,
        pass: main,
        deck,
        frequency,
        repeatability_m: repeatability,
        damage,
        passes,
    };
    write_json(&out.join("bridge.json"), &report)?;
    Ok(report)
}

/// The road's height along the line, as the run's Road FMU makes it
/// (flat without a road).
fn road_heights(o: &Options, b: &BridgeOptions) -> Result<Box<dyn Fn(f64) -> f64>, Error> {
    let Some(profile) = cosim::bridge_road(o, b)? else {
        return Ok(Box::new(|_| 0.0));
    };
    Ok(Box::new(move |x| profile.elevation(x).unwrap_or(f64::NAN)))
}

/// The calculated and true loaded profile under each axle, and under the
/// front one the deck's part of it (the profile less the road), the bridge
/// shaded.
fn profile_figure(b: &BridgeOptions, run: &Run, road: &dyn Fn(f64) -> f64) -> Figure {
    let points = |a: usize, f: &dyn Fn(&cosim::Sample) -> f64| -> Vec<(f64, f64)> {
        run.samples.iter().map(|s| (s.x[a], f(s) * 1e3)).collect()
    };
    let mut panels: Vec<Panel> = (0..2)
        .map(|a| Panel {
            caption: format!(
                "Axle {}: the loaded profile (road + the deck's deflection under the wheel)",
                a + 1
            ),
            series: vec![
                Series::new("true loaded profile", TRUE, 1, points(a, &|s| s.y_true[a])),
                Series::new("calculated profile", CALC, 0, points(a, &|s| s.y_est[a])),
            ],
        })
        .collect();
    panels.push(Panel {
        caption: "Axle 1: the deck's part, the loaded profile less the road".into(),
        series: vec![
            Series::new(
                "true: the deck's deflection under the wheel",
                TRUE,
                1,
                points(0, &|s| s.y_true[0] - road(s.x[0])),
            ),
            Series::new(
                "calculated profile less the road",
                CALC,
                0,
                points(0, &|s| s.y_est[0] - road(s.x[0])),
            ),
        ],
    });
    Figure {
        x_label: "position of the axle x (m)".into(),
        y_label: "profile (mm)".into(),
        panels,
        shade: Some((b.bridge.start, b.bridge.end(), "bridge".into())),
    }
}
