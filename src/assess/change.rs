//! Change between campaigns: two surveys of one line, some weeks apart.
//! The later fused profile is aligned onto the earlier one (as a pass is
//! onto a survey), their band-passed difference is set against what the
//! surveys' own scatter explains, and the stretches where it exceeds that
//! by a margin are the changes.
//!
//! The scatter is each survey's [`Fused::spread`](crate::assess::survey::Fused):
//! the standard error of its fused profile from its passes' residuals.
//! With a few passes that estimate is itself noisy, so its variance is
//! averaged over [`ChangeOptions::variance_window`] before it is used.

use serde::Serialize;
use thiserror::Error;

use crate::assess::survey::{align, sample, AlignOptions, Alignment, GridProfile, SurveyError};
use crate::numerics::invalid::Invalid;
use crate::signal::band::{band_pass, BandError};
use crate::signal::stats::masked_detrend;

/// Errors of the comparison.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ChangeError {
    /// A survey profile is unusable.
    #[error("{which} survey: {message}")]
    Profile {
        /// "earlier" or "later".
        which: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The alignment of the two surveys failed.
    #[error(transparent)]
    Survey(#[from] SurveyError),
    /// The band filter refused the difference.
    #[error(transparent)]
    Band(#[from] BandError),
    /// An option broke its rule.
    #[error("option {0}")]
    Option(Invalid),
}

/// A survey's fused profile and its standard error, on a uniform grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyProfile {
    /// First position, m.
    pub x0: f64,
    /// Grid step, m.
    pub dx: f64,
    /// Fused profile, m.
    pub y: Vec<f64>,
    /// Its standard error, m (NaN where unknown: fewer than two passes).
    pub spread: Vec<f64>,
}

/// How the comparison runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChangeOptions {
    /// The alignment of the later survey onto the earlier (its band is the comparison's).
    pub align: AlignOptions,
    /// A change exceeds the scatter this many standard deviations.
    pub threshold: f64,
    /// And is at least this large, m.
    pub min_change: f64,
    /// Window the variance of the difference is averaged over, m.
    pub variance_window: f64,
    /// Changes closer than this are one, m.
    pub merge: f64,
}

impl Default for ChangeOptions {
    fn default() -> Self {
        Self {
            align: AlignOptions::default(),
            threshold: 5.0,
            min_change: 5e-5,
            variance_window: 10.0,
            merge: 1.0,
        }
    }
}

/// A stretch whose profile changed beyond what the scatter explains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Change {
    /// Start, m (the earlier survey's positions): the stretch around the
    /// points beyond the threshold where the change exceeds half its peak.
    pub start: f64,
    /// End, m.
    pub end: f64,
    /// The largest change there, later minus earlier, m (negative: the
    /// loaded profile sank, as over a support that softened).
    pub peak: f64,
    /// Where it is, m.
    pub x_peak: f64,
    /// The peak over its standard deviation.
    pub z: f64,
}

/// The comparison: the alignment, the difference and its changes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Later survey onto the earlier: x_earlier = offset + scale · x_later.
    #[serde(skip)]
    pub alignment: Alignment,
    /// Positions compared, m (the earlier survey's).
    pub x: Vec<f64>,
    /// The earlier survey's profile there, m.
    pub earlier: Vec<f64>,
    /// The later survey's, aligned, m.
    pub later: Vec<f64>,
    /// Difference, later minus earlier, in the alignment band, m (its long
    /// end by a running mean that leaves the changed stretches out).
    pub difference: Vec<f64>,
    /// Its standard deviation from the surveys' scatter, m (NaN: unknown).
    pub sigma: Vec<f64>,
    /// The changes found.
    pub changes: Vec<Change>,
}

impl SurveyProfile {
    fn check(&self, which: &'static str) -> Result<(), ChangeError> {
        let fail = |message: &str| {
            Err(ChangeError::Profile {
                which,
                message: message.into(),
            })
        };
        if !(self.x0.is_finite() && self.dx.is_finite() && self.dx > 0.0) {
            return fail("bad grid");
        }
        if self.y.len() < 4 || self.spread.len() != self.y.len() {
            return fail("needs at least 4 points and a spread for each");
        }
        if !self.y.iter().all(|v| v.is_finite()) {
            return fail("the profile must be finite");
        }
        if self.spread.iter().any(|s| *s < 0.0 || s.is_infinite()) {
            return fail("the spread must be >= 0 (or NaN where unknown)");
        }
        Ok(())
    }

    fn grid(&self) -> GridProfile {
        GridProfile {
            x0: self.x0,
            dx: self.dx,
            y: self.y.clone(),
            y_std: None,
        }
    }

    /// Linear interpolation of `v` (y or spread) at x, inside the grid.
    fn at(&self, v: &[f64], x: f64) -> Option<f64> {
        sample(v, self.x0, self.dx, x).map(|(value, _)| value)
    }
}

fn check_options(o: &ChangeOptions) -> Result<(), ChangeError> {
    for (name, value) in [
        ("threshold", o.threshold),
        ("min_change", o.min_change),
        ("variance_window", o.variance_window),
        ("merge", o.merge),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(ChangeError::Option(Invalid {
                name,
                value,
                rule: "finite and >= 0",
            }));
        }
    }
    Ok(())
}

/// Compares the `later` survey with the `earlier` one.
pub fn compare(
    earlier: &SurveyProfile,
    later: &SurveyProfile,
    o: &ChangeOptions,
) -> Result<Comparison, ChangeError> {
    check_options(o)?;
    earlier.check("earlier")?;
    later.check("later")?;
    let a = align(&earlier.grid(), &later.grid(), &o.align)?;
    // The earlier survey's points the later one covers, and the trim the
    // band filter rings over at either end.
    let (mut x, mut ye, mut yl, mut variance) = (vec![], vec![], vec![], vec![]);
    for k in 0..earlier.y.len() {
        let g = earlier.x0 + k as f64 * earlier.dx;
        let xl = (g - a.offset) / a.scale;
        if let Some(y) = later.at(&later.y, xl) {
            let sl = later.at(&later.spread, xl).unwrap_or(f64::NAN);
            x.push(g);
            ye.push(earlier.y[k]);
            yl.push(y);
            variance.push(earlier.spread[k].powi(2) + sl * sl);
        }
    }
    let dx = earlier.dx;
    // Dropped at each end: where the filter rings, and a variance window
    // more, where fewer passes cover and each pass's smoother ends (its
    // estimate is least constrained there, and the averaged variance
    // would borrow the better-covered middle's).
    let trim = ((o.align.trim + o.variance_window) / dx).ceil() as usize;
    if x.len() < 2 * trim + 4 {
        return Err(ChangeError::Profile {
            which: "later",
            message: format!(
                "overlaps the earlier survey over {:.1} m only",
                x.len() as f64 * dx
            ),
        });
    }
    // The band's long end by a masked running mean, not a linear filter:
    // that would sink a changed stretch's level and raise lobes beside it.
    let (shortest, longest) = o.align.band;
    let raw: Vec<f64> = yl.iter().zip(&ye).map(|(l, e)| l - e).collect();
    let detrended = masked_detrend(&raw, (longest / dx).round() as usize);
    let short = band_pass(&detrended, dx, 2.0 * dx, shortest)?;
    let band: Vec<f64> = detrended.iter().zip(&short).map(|(d, s)| d - s).collect();
    let keep = trim..x.len() - trim;
    let (x, ye, yl, difference, variance) = (
        x[keep.clone()].to_vec(),
        ye[keep.clone()].to_vec(),
        yl[keep.clone()].to_vec(),
        band[keep.clone()].to_vec(),
        variance[keep].to_vec(),
    );
    let sigma = averaged_sigma(&variance, (o.variance_window / dx).round() as usize);
    let changes = changes(&x, &difference, &sigma, o);
    Ok(Comparison {
        alignment: a,
        x,
        earlier: ye,
        later: yl,
        difference,
        sigma,
        changes,
    })
}

/// √ of the running mean of the finite variances over `window` samples
/// (NaN where a point's own variance is unknown).
fn averaged_sigma(variance: &[f64], window: usize) -> Vec<f64> {
    let n = variance.len();
    let (mut sum, mut count) = (vec![0.0; n + 1], vec![0usize; n + 1]);
    for (i, v) in variance.iter().enumerate() {
        let known = v.is_finite();
        sum[i + 1] = sum[i] + if known { *v } else { 0.0 };
        count[i + 1] = count[i] + usize::from(known);
    }
    let half = window / 2;
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(n));
            let c = count[b] - count[a];
            if variance[i].is_finite() && c > 0 {
                ((sum[b] - sum[a]) / c as f64).sqrt()
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Runs of one sign where |d| exceeds both the threshold times σ and the
/// smallest change; runs closer than `merge` are joined.
fn changes(x: &[f64], d: &[f64], sigma: &[f64], o: &ChangeOptions) -> Vec<Change> {
    let sign = |i: usize| -> i8 {
        let s = sigma[i];
        if !(s.is_finite() && s > 0.0) || d[i].abs() < o.min_change || d[i].abs() < o.threshold * s
        {
            0
        } else if d[i] > 0.0 {
            1
        } else {
            -1
        }
    };
    let mut out: Vec<(i8, Change)> = Vec::new();
    let mut i = 0;
    while i < d.len() {
        let s = sign(i);
        if s == 0 {
            i += 1;
            continue;
        }
        let mut start = i;
        while i < d.len() && sign(i) == s {
            i += 1;
        }
        let k = (start..i)
            .max_by(|&a, &b| d[a].abs().total_cmp(&d[b].abs()))
            .unwrap_or(start);
        // The stretch is where the change stays above half its peak: the
        // threshold crossings alone would shrink it with the noise.
        let half = 0.5 * d[k];
        let beyond = |j: usize| (d[j] - half) * f64::from(s) > 0.0;
        while start > 0 && beyond(start - 1) {
            start -= 1;
        }
        while i < d.len() && beyond(i) {
            i += 1;
        }
        let c = Change {
            start: x[start],
            end: x[i - 1],
            peak: d[k],
            x_peak: x[k],
            z: d[k] / sigma[k],
        };
        match out.last_mut() {
            // Either sign: a soft zone's sink comes with the rail's rise
            // beside it, and the band filter's lobes; one stretch changed.
            Some((_, last)) if c.start - last.end < o.merge => {
                last.end = c.end;
                if c.peak.abs() > last.peak.abs() {
                    (last.peak, last.x_peak, last.z) = (c.peak, c.x_peak, c.z);
                }
            }
            _ => out.push((s, c)),
        }
    }
    out.into_iter().map(|(_, c)| c).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(n: usize) -> SurveyProfile {
        SurveyProfile {
            x0: 0.0,
            dx: 0.1,
            y: (0..n).map(|i| 1e-3 * (0.37 * i as f64).sin()).collect(),
            spread: vec![1e-5; n],
        }
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        let o = ChangeOptions::default();
        let mut nan = flat(1000);
        nan.y[5] = f64::NAN;
        assert!(matches!(
            compare(&flat(1000), &nan, &o),
            Err(ChangeError::Profile { which: "later", .. })
        ));
        let mut short = flat(1000);
        short.spread.pop();
        assert!(matches!(
            compare(&short, &flat(1000), &o),
            Err(ChangeError::Profile {
                which: "earlier",
                ..
            })
        ));
        let bad = ChangeOptions {
            threshold: f64::NAN,
            ..o
        };
        assert!(matches!(
            compare(&flat(1000), &flat(1000), &bad),
            Err(ChangeError::Option(Invalid {
                name: "threshold",
                ..
            }))
        ));
    }
}
