//! What the deck's own sensors read during a crossing (midspan
//! deflection and acceleration, the support reactions), against the same
//! wheel loads standing still where the wheels were.

use std::path::Path;

use driveby_core::track::bridge::{Bridge, BridgeParams};
use driveby_core::HalfCarParams;
use serde::Serialize;

use super::{on_deck, CALC, TRUE};
use crate::cosim::{self, BridgeOptions, DeckReading, Options, Run};
use crate::plot::{Figure, Panel, Series};
use crate::Error;

/// What the bridge's own sensors read during the pass, against the same
/// loads standing still where the wheels were (the static influence
/// lines): the dynamic amplification a bridge engineer asks for.
#[derive(Debug, Clone, Serialize)]
pub struct DeckReport {
    /// The largest downward midspan deflection, m, and the static one's.
    pub midspan_deflection_m: (f64, f64),
    /// The largest |midspan acceleration|, m/s².
    pub midspan_acceleration: f64,
    /// Each support's largest reaction, N, and the static one's.
    pub reactions_n: Vec<(f64, f64)>,
    /// The car's weight, N, and the mean sum of the reactions while both
    /// axles are on the deck (the difference is the car's and the deck's
    /// inertia, which averages out).
    pub weight_and_mean_reaction_sum_n: (f64, f64),
}

/// The deck's report of a pass, and the static readings at each point
/// (w_mid, R_1 … R_5) for the figure and the CSV.
pub(super) fn deck_report(
    o: &Options,
    b: &BridgeOptions,
    run: &Run,
    deck: &[DeckReading],
) -> Result<(DeckReport, Vec<[f64; 6]>), Error> {
    let car = cosim::vehicle(o, HalfCarParams::ROAD)?;
    // The HalfCar FMU's g, which the case leaves at its start value.
    let w = car.static_wheel_loads(9.81);
    let loads = [w[0], w[1]];
    let mut still =
        Bridge::new(b.bridge, 0.5).map_err(|e| Error::Input(format!("the bridge: {e}")))?;
    let middle = b.bridge.start + 0.5 * b.bridge.spans[0];
    let supports = b.bridge.span_lengths().len() + 1;
    let fail = |e: driveby_core::track::bridge::BridgeError| Error::Input(e.to_string());
    let mut statics = Vec::with_capacity(run.samples.len());
    for s in &run.samples {
        still.prepare(None, &s.x).map_err(fail)?;
        let (w, _) = still.pending_at(middle, &loads).map_err(fail)?;
        let r = still.pending_reactions(&loads).map_err(fail)?;
        let mut row = [w, 0.0, 0.0, 0.0, 0.0, 0.0];
        row[1..1 + r.len()].copy_from_slice(&r);
        statics.push(row);
    }
    let lowest = |v: &mut dyn Iterator<Item = f64>| -v.fold(0.0, f64::min);
    let highest = |v: &mut dyn Iterator<Item = f64>| v.fold(f64::NEG_INFINITY, f64::max);
    let both_on: Vec<f64> = run
        .samples
        .iter()
        .zip(deck)
        .filter(|(s, _)| on_deck(&b.bridge, s.x[0]) && on_deck(&b.bridge, s.x[1]))
        .map(|(_, d)| d.reactions.iter().sum())
        .collect();
    let report = DeckReport {
        midspan_deflection_m: (
            lowest(&mut deck.iter().map(|d| d.w_mid)),
            lowest(&mut statics.iter().map(|r| r[0])),
        ),
        midspan_acceleration: deck.iter().map(|d| d.a_mid.abs()).fold(0.0, f64::max),
        reactions_n: (0..supports)
            .map(|i| {
                (
                    highest(&mut deck.iter().map(|d| d.reactions[i])),
                    highest(&mut statics.iter().map(|r| r[1 + i])),
                )
            })
            .collect(),
        weight_and_mean_reaction_sum_n: (
            loads.iter().sum(),
            both_on.iter().sum::<f64>() / both_on.len().max(1) as f64,
        ),
    };
    Ok((report, statics))
}

/// `bridge_deck.csv`: time, the front axle's position, and each sensor's
/// reading during the pass and under the same loads standing still.
pub(super) fn write_deck_csv(
    path: &Path,
    run: &Run,
    deck: &[DeckReading],
    statics: &[[f64; 6]],
    supports: usize,
) -> Result<(), Error> {
    use std::fmt::Write as _;
    let mut text = String::from("t,x_1,w_mid,a_mid,w_mid_static");
    for i in 1..=supports {
        let _ = write!(text, ",R_{i},R_{i}_static");
    }
    text.push('\n');
    for ((s, d), st) in run.samples.iter().zip(deck).zip(statics) {
        let _ = write!(text, "{},{},{},{},{}", s.t, s.x[0], d.w_mid, d.a_mid, st[0]);
        for i in 0..supports {
            let _ = write!(text, ",{},{}", d.reactions[i], st[1 + i]);
        }
        text.push('\n');
    }
    std::fs::write(path, text).map_err(|e| Error::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// The midspan deflection and the first two reactions during the pass,
/// against the same loads standing still, along the front axle's way.
pub(super) fn deck_figure(
    b: &BridgeParams,
    run: &Run,
    deck: &[DeckReading],
    statics: &[[f64; 6]],
) -> Figure {
    let along = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        run.samples
            .iter()
            .enumerate()
            .map(|(k, s)| (s.x[0], f(k)))
            .collect()
    };
    let mut panels = vec![Panel {
        caption:
            "Midspan deflection of the first span: the crossing against the car standing still"
                .into(),
        series: vec![
            Series::new("static", TRUE, 1, along(&|k| statics[k][0] * 1e3)),
            Series::new(
                "during the crossing",
                CALC,
                2,
                along(&|k| deck[k].w_mid * 1e3),
            ),
        ],
    }];
    for i in 0..2 {
        panels.push(Panel {
            caption: format!("Reaction of support {} (kN, upward on the deck)", i + 1),
            series: vec![
                Series::new("static", TRUE, 1, along(&|k| statics[k][1 + i] * 1e-3)),
                Series::new(
                    "during the crossing",
                    CALC,
                    2,
                    along(&|k| deck[k].reactions[i] * 1e-3),
                ),
            ],
        });
    }
    Figure {
        x_label: "position of the front axle x (m)".into(),
        y_label: "deflection (mm) / reaction (kN)".into(),
        panels,
        shade: Some((b.start, b.end(), "bridge".into())),
    }
}
