//! Finding a soft zone in calculated loaded track profiles: from the
//! difference of a damaged and a healthy pass, or from one damaged pass
//! against its own running-median baseline.

use serde::Serialize;

use crate::assess::stiffness::ComplianceCurve;
use crate::signal::band::remove_polynomial;
use crate::signal::stats::{detrend_outside, residual_from_median};
use crate::signal::zones::edges;

/// A detected zone: where the extra deflection exceeds half its peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Zone {
    /// Start, m (linearly interpolated half-peak crossing).
    pub start: f64,
    /// End, m.
    pub end: f64,
    /// Peak extra deflection, m (negative: more deflection).
    pub peak: f64,
}

/// Extra deflections smaller than this are not a zone (m).
pub const MIN_PEAK: f64 = 2e-5;

/// The zone around the deepest point of `signal` (a profile difference
/// or residual, negative where the track is softer) sampled at increasing
/// positions `x`: the contiguous run below half the peak.
pub fn zone(x: &[f64], signal: &[f64]) -> Option<Zone> {
    let (imin, &peak) = signal
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    if peak > -MIN_PEAK {
        return None;
    }
    let half = 0.5 * peak;
    let (start, end) = edges(x, signal, imin, imin, half, |v| v < half);
    Some(Zone { start, end, peak })
}

/// The zone as the box that best fits `signal` near its deepest point:
/// the run [s, e] within `search` samples of the minimum that removes the
/// most squared misfit when `signal` there is replaced by its mean
/// (sum² / length, largest). Robust to noise where half-peak crossings are
/// not: one noisy sample cannot cut the run in two.
pub fn box_zone(x: &[f64], signal: &[f64], search: usize) -> Option<Zone> {
    let n = signal.len().min(x.len());
    if n < 2 {
        return None;
    }
    let (imin, _) = signal[..n]
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let mut prefix = vec![0.0; n + 1];
    for i in 0..n {
        prefix[i + 1] = prefix[i] + signal[i];
    }
    let (lo, hi) = (imin.saturating_sub(search), (imin + search).min(n - 1));
    let mut best = (0.0, imin, imin);
    for s in lo..=imin {
        for e in imin..=hi {
            let sum = prefix[e + 1] - prefix[s];
            let gain = sum * sum / (e + 1 - s) as f64;
            if sum < 0.0 && gain > best.0 {
                best = (gain, s, e);
            }
        }
    }
    let (_, s, e) = best;
    let depth = (prefix[e + 1] - prefix[s]) / (e + 1 - s) as f64;
    if depth > -MIN_PEAK {
        return None;
    }
    // The box covers its samples' half spacings on either side.
    let half = |a: usize, b: usize| 0.5 * (x[b] - x[a]).abs();
    let start = x[s] - if s > 0 { half(s - 1, s) } else { 0.0 };
    let end = x[e] + if e + 1 < n { half(e, e + 1) } else { 0.0 };
    Some(Zone {
        start,
        end,
        peak: depth,
    })
}

/// Both axles' signals on the front axle's positions, averaged: the rear
/// axle crosses a zone a wheelbase after the front one, and its noise is
/// its own. Returns (x, mean) where both axles have been.
pub fn both_axles(x_1: &[f64], s_1: &[f64], x_2: &[f64], s_2: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let last = x_2.last().copied().unwrap_or(f64::NEG_INFINITY);
    let n = x_1.iter().take_while(|&&x| x <= last).count();
    let mean = (0..n)
        .map(|i| {
            let j = x_2
                .partition_point(|&v| v <= x_1[i])
                .clamp(1, x_2.len() - 1);
            let t = ((x_1[i] - x_2[j - 1]) / (x_2[j] - x_2[j - 1])).clamp(0.0, 1.0);
            0.5 * (s_1[i] + s_2[j - 1] + t * (s_2[j] - s_2[j - 1]))
        })
        .collect();
    (x_1[..n].to_vec(), mean)
}

/// A soft zone found in the change of a line between two passes, and the
/// support loss it reads as.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ChangedZone {
    /// Start, m.
    pub start: f64,
    /// End, m.
    pub end: f64,
    /// Extra deflection over the zone, m (negative: more deflection).
    pub depth: f64,
    /// The loss of support stiffness that deflection reads as at the load.
    pub loss: f64,
}

/// How far [`changed_zone`] looks, m: its running median's window (a
/// zone well shorter stands out of it), and how far either side of a zone
/// the depth's baseline is fitted.
pub const CHANGE_WINDOW: f64 = 20.0;
/// See [`CHANGE_WINDOW`].
pub const DEPTH_BASELINE: f64 = 10.0;

/// The soft zone in the change from `healthy` to `damaged`, two lines on
/// the uniform grid `x` (the paper's damage case, for any vehicle's line):
/// their difference, less its parabola over the grid and then its running
/// median over [`CHANGE_WINDOW`], the best box in it ([`box_zone`], half a
/// window in from each end, where the median is one-sided and a pass's own
/// drift passes through), its depth
/// against the difference's parabola over [`DEPTH_BASELINE`] either side
/// (the box left out: a running median lags a curved drift, and a pass's
/// unobservable vertical curve is one), and the loss that depth reads as
/// through `curve` at the rail's `load` (N). None if no zone is deep
/// enough ([`MIN_PEAK`]) or the grid is too short.
pub fn changed_zone(
    x: &[f64],
    healthy: &[f64],
    damaged: &[f64],
    load: f64,
    curve: &ComplianceCurve,
) -> Option<ChangedZone> {
    let n = x.len().min(healthy.len()).min(damaged.len());
    if n < 4 {
        return None;
    }
    let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
    let window = ((CHANGE_WINDOW / dx).round() as usize).max(3);
    if n <= window {
        return None;
    }
    let diff: Vec<f64> = damaged[..n]
        .iter()
        .zip(healthy)
        .map(|(d, h)| d - h)
        .collect();
    // Each pass's sensor biases are an unobservable parabola of its line,
    // different pass to pass: a running median lags a parabola's curve
    // enough to move the box, so the change's own parabola goes first.
    let diff = remove_polynomial(&diff, 2);
    let residual = residual_from_median(&diff, window);
    let (a, b) = (window / 2, n - window / 2);
    let z = box_zone(&x[a..b], &residual[a..b], window * 3 / 4)?;
    let (lo, hi) = (z.start - DEPTH_BASELINE, z.end + DEPTH_BASELINE);
    let (i, j) = (
        x[..n].partition_point(|v| *v < lo),
        x[..n].partition_point(|v| *v <= hi),
    );
    let local = detrend_outside(&x[i..j], &diff[i..j], (z.start, z.end), 2);
    let inside: Vec<f64> = x[i..j]
        .iter()
        .zip(&local)
        .filter(|(v, _)| (z.start..=z.end).contains(*v))
        .map(|(_, d)| *d)
        .collect();
    let depth = inside.iter().sum::<f64>() / inside.len().max(1) as f64;
    let (loss, _) = curve.loss(1.0 - depth / (load * curve.nominal));
    Some(ChangedZone {
        start: z.start,
        end: z.end,
        depth,
        loss,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_dip_is_found_at_its_edges() {
        let x: Vec<f64> = (0..1000).map(|k| k as f64 * 0.1).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|&x| {
                if (40.0..=45.0).contains(&x) {
                    -3e-4
                } else {
                    0.0
                }
            })
            .collect();
        let z = zone(&x, &y).unwrap();
        assert!((z.start - 39.95).abs() < 1e-9 && (z.end - 45.05).abs() < 1e-9);
        assert_eq!(z.peak, -3e-4);
        assert!(zone(&x, &vec![-1e-6; 1000]).is_none());
    }

    #[test]
    fn a_noisy_box_dip_is_fitted_at_its_edges() {
        let x: Vec<f64> = (0..2000).map(|k| k as f64 * 0.05).collect();
        let noise = crate::numerics::random::white_noise(3, 1.5e-4, x.len());
        let y: Vec<f64> = x
            .iter()
            .zip(&noise)
            .map(|(&x, n)| {
                n + if (40.0..=45.0).contains(&x) {
                    -3e-4
                } else {
                    0.0
                }
            })
            .collect();
        // The noise is half the dip at every sample: half-peak crossings are
        // lost, the box still lands within the ±0.6 m the damage tests allow.
        let z = box_zone(&x, &y, 400).unwrap();
        assert!(
            (z.start - 40.0).abs() < 0.6 && (z.end - 45.0).abs() < 0.6,
            "{z:?}"
        );
        assert!(zone(&x, &y).is_some_and(|h| (h.end - h.start) < 4.0));
        assert!((z.peak + 3e-4).abs() < 0.3e-4);
        assert!(box_zone(&x, &noise.iter().map(|n| n * 0.01).collect::<Vec<_>>(), 400).is_none());
    }

    #[test]
    fn both_axles_meet_on_the_front_positions() {
        let x1: Vec<f64> = (0..100).map(|k| 10.0 + k as f64 * 0.1).collect();
        let x2: Vec<f64> = x1.iter().map(|x| x - 2.0).collect();
        let f = |x: f64| (x * 0.7).sin();
        let s1: Vec<f64> = x1.iter().map(|&x| f(x)).collect();
        let s2: Vec<f64> = x2.iter().map(|&x| f(x) + 1e-3).collect();
        let (x, m) = both_axles(&x1, &s1, &x2, &s2);
        // The rear axle gets to 17.9 m: where it has not been, nothing.
        assert!((79..=80).contains(&x.len()) && x[x.len() - 1] <= x2[99]);
        for (xi, mi) in x.iter().zip(&m) {
            assert!((mi - f(*xi) - 5e-4).abs() < 2e-3, "{xi}: {mi}");
        }
    }
}
