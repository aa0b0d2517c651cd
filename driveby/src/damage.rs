//! Finding a soft zone in calculated loaded track profiles: from the
//! difference of a damaged and a healthy pass, or from one damaged pass
//! against its own running-median baseline.

use serde::Serialize;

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
    let mut lo = imin;
    while lo > 0 && signal[lo - 1] < half {
        lo -= 1;
    }
    let mut hi = imin;
    while hi + 1 < signal.len() && signal[hi + 1] < half {
        hi += 1;
    }
    let cross = |a: usize, b: usize| {
        let (sa, sb) = (signal[a], signal[b]);
        x[a] + (half - sa) / (sb - sa) * (x[b] - x[a])
    };
    let start = if lo > 0 { cross(lo - 1, lo) } else { x[lo] };
    let end = if hi + 1 < signal.len() {
        cross(hi, hi + 1)
    } else {
        x[hi]
    };
    Some(Zone { start, end, peak })
}

/// The profile minus its running median over `window` samples (centred,
/// cut at the ends): a local soft zone shorter than half the window
/// stands out, slow trends and the static deflection do not.
pub fn residual_from_median(y: &[f64], window: usize) -> Vec<f64> {
    let half = window / 2;
    let mut sorted: Vec<f64> = Vec::with_capacity(window + 1);
    let (mut lo, mut hi) = (0usize, 0usize); // window is y[lo..hi]
    let mut out = Vec::with_capacity(y.len());
    for (i, yi) in y.iter().enumerate() {
        let (want_lo, want_hi) = (i.saturating_sub(half), (i + half + 1).min(y.len()));
        while hi < want_hi {
            let v = y[hi];
            let at = sorted.partition_point(|s| *s < v);
            sorted.insert(at, v);
            hi += 1;
        }
        while lo < want_lo {
            let v = y[lo];
            let at = sorted.partition_point(|s| *s < v);
            sorted.remove(at);
            lo += 1;
        }
        let m = sorted.len();
        let median = if m % 2 == 1 {
            sorted[m / 2]
        } else {
            0.5 * (sorted[m / 2 - 1] + sorted[m / 2])
        };
        out.push(yi - median);
    }
    out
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
    fn running_median_removes_the_level_not_the_dip() {
        let y: Vec<f64> = (0..500)
            .map(|k| -5e-4 + if (200..225).contains(&k) { -3e-4 } else { 0.0 })
            .collect();
        let r = residual_from_median(&y, 101);
        assert!(r[100].abs() < 1e-15 && r[400].abs() < 1e-15);
        assert!((r[212] + 3e-4).abs() < 1e-15);
    }
}
