//! A loss of EI from two passes: the change of the loaded profile,
//! damaged less healthy, against what two healthy passes differ by.

use driveby_core::assess::damage::both_axles;
use driveby_core::signal::stats::detrend_outside;
use driveby_core::track::bridge::BridgeParams;
use serde::Serialize;

use super::{on_deck, CALC, TRUE};
use crate::cosim::{self, Run};
use crate::plot::{Figure, Panel, Series};

/// The damaged stretches of the damage study: (centre as a fraction of the
/// first span, length m, EI loss).
pub const DAMAGES: [(f64, f64, f64); 8] = [
    (0.5, 2.0, 0.5),
    (0.5, 2.0, 0.2),
    (0.5, 1.0, 0.5),
    (0.5, 1.0, 0.2),
    (0.25, 2.0, 0.5),
    (0.25, 2.0, 0.2),
    (0.25, 1.0, 0.5),
    (0.25, 1.0, 0.2),
];

/// One damaged bridge against the healthy one, from two passes.
#[derive(Debug, Clone, Serialize)]
pub struct DamageRow {
    /// The damaged stretch, m on the line, and its EI loss.
    pub zone: (f64, f64, f64),
    /// The true change of the loaded profile's peak (damaged − healthy,
    /// both axles averaged), m.
    pub true_peak_m: f64,
    /// Where the true change peaks, m.
    pub true_at_m: f64,
    /// Where the calculated change peaks on the deck, m.
    pub found_at_m: f64,
    /// The calculated change's peak, m.
    pub found_peak_m: f64,
    /// Found: the peak is at least [`DETECTION_RATIO`] times the largest
    /// change two healthy passes show on the deck, and within
    /// [`DETECTION_REACH`] of the stretch.
    pub found: bool,
}

/// How far above two healthy passes' largest change on the deck a change
/// must peak to count.
pub const DETECTION_RATIO: f64 = 1.5;

/// How far from the damaged stretch the change may peak and count as found
/// there, m: the other axle's load bends the deck too, which moves the
/// peak of the loaded profile's change toward midspan (up to 1.7 m from a
/// stretch at quarter span, measured).
pub const DETECTION_REACH: f64 = 2.0;

/// The change of the loaded profile from `healthy` to `other`, both
/// axles averaged at the same places, calculated (its drift taken out by
/// [`near_deck`]) and true: (x, calculated, true).
pub(super) fn change(
    b: &BridgeParams,
    healthy: &Run,
    other: &Run,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mean = |pick: &dyn Fn(&cosim::Sample, usize) -> f64| {
        let per_axle: [Vec<f64>; 2] = std::array::from_fn(|a| {
            other
                .samples
                .iter()
                .zip(&healthy.samples)
                .map(|(d, h)| pick(d, a) - pick(h, a))
                .collect()
        });
        let xs: [Vec<f64>; 2] =
            std::array::from_fn(|a| other.samples.iter().map(|s| s.x[a]).collect());
        both_axles(&xs[0], &per_axle[0], &xs[1], &per_axle[1])
    };
    let (x, found) = mean(&|s, a| s.y_est[a]);
    let (_, truth) = mean(&|s, a| s.y_true[a]);
    let found = near_deck(b, &x, &found);
    (x, found, truth)
}

/// The largest |change| on the deck between two healthy passes, m.
pub(super) fn repeatability(b: &BridgeParams, healthy: &Run, repeat: &Run) -> f64 {
    let (x, found, _) = change(b, healthy, repeat);
    x.iter()
        .zip(&found)
        .filter(|(x, _)| on_deck(b, **x))
        .map(|(_, v)| v.abs())
        .fold(0.0, f64::max)
}

/// The damage study's row: `damaged` against `healthy`, with the two
/// healthy passes' `repeatability` as the bar.
pub(super) fn damage_row(
    b: &BridgeParams,
    healthy: &Run,
    damaged: &Run,
    repeatability: f64,
) -> DamageRow {
    let (x, found, truth) = change(b, healthy, damaged);
    // The damaged deck deflects more: the change peaks downward.
    let lowest = |v: &[f64]| {
        x.iter()
            .zip(v)
            .filter(|(x, _)| on_deck(b, **x))
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map_or((f64::NAN, 0.0), |(x, v)| (*x, *v))
    };
    let (true_at, true_peak) = lowest(&truth);
    let (found_at, found_peak) = lowest(&found);
    let near =
        found_at >= b.damage_start - DETECTION_REACH && found_at <= b.damage_end + DETECTION_REACH;
    DamageRow {
        zone: (b.damage_start, b.damage_end, b.damage_loss),
        true_peak_m: true_peak,
        true_at_m: true_at,
        found_at_m: found_at,
        found_peak_m: found_peak,
        found: -found_peak >= DETECTION_RATIO * repeatability && near,
    }
}

/// The calculated change of two passes with the drift of their estimates
/// taken out: a parabola fitted where the deck is not (a span either side
/// of it), where a change of the deck changes nothing. Far from the deck
/// the change is left as it is.
pub(super) fn near_deck(b: &BridgeParams, x: &[f64], change: &[f64]) -> Vec<f64> {
    let length = b.end() - b.start;
    let near = |v: f64| (b.start - length..=b.end() + length).contains(&v);
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(change)
        .filter(|(v, _)| near(**v))
        .map(|(v, c)| (*v, *c))
        .unzip();
    let rest = detrend_outside(&xs, &ys, (b.start, b.end()), 2);
    let mut rest = rest.into_iter();
    x.iter()
        .zip(change)
        .map(|(v, c)| {
            if near(*v) {
                rest.next().unwrap_or(*c)
            } else {
                *c
            }
        })
        .collect()
}

/// (position of the front axle, calculated and true change in mm).
pub(super) type Change = (Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The change under the front axle, the calculated one less its drift.
pub(super) fn change_points(b: &BridgeParams, healthy: &Run, damaged: &Run) -> Change {
    let x: Vec<f64> = damaged.samples.iter().map(|s| s.x[0]).collect();
    let diff = |f: &dyn Fn(&cosim::Sample) -> f64| -> Vec<f64> {
        damaged
            .samples
            .iter()
            .zip(&healthy.samples)
            .map(|(d, h)| f(d) - f(h))
            .collect()
    };
    let mm = |v: Vec<f64>| x.iter().zip(v).map(|(x, v)| (*x, v * 1e3)).collect();
    let found = near_deck(b, &x, &diff(&|s| s.y_est[0]));
    (mm(found), mm(diff(&|s| s.y_true[0])))
}

pub(super) fn damage_figure(b: &BridgeParams, drawn: &[((f64, f64, f64), Change)]) -> Figure {
    let panels = drawn
        .iter()
        .map(|(zone, (found, truth))| Panel {
            caption: format!(
                "EI {:.0} % lower over {:.1}-{:.1} m (bridge {:.0}-{:.0} m): damaged - healthy pass, front axle",
                zone.2 * 100.0,
                zone.0,
                zone.1,
                b.start,
                b.end()
            ),
            series: vec![
                Series::new("true change", TRUE, 1, truth.clone()),
                Series::new("calculated change", CALC, 0, found.clone()),
            ],
        })
        .collect();
    Figure {
        x_label: "position of the front axle x (m)".into(),
        y_label: "loaded profile, damaged - healthy (mm)".into(),
        panels,
        shade: None,
    }
}
