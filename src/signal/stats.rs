//! Robust statistics along a signal: the median, a running median and a
//! detrend that leaves local features alone.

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

/// The median of `v` (sorted in place; NaN-free input).
pub fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// `c` minus its slow trend: a running mean over `window` samples of the
/// points that are not candidates for a zone, so a local feature keeps its
/// level and gains no lobes beside it (a linear high-pass gives both). The
/// candidates are where `c` stands out of its running median by three
/// times its robust scatter: a median alone is biased toward a zone once
/// noise blurs it, a mean over the zone more so.
pub fn masked_detrend(c: &[f64], window: usize) -> Vec<f64> {
    let first = residual_from_median(c, window);
    let mut dev: Vec<f64> = first.iter().map(|v| v.abs()).collect();
    let scatter = 1.4826 * median(&mut dev);
    let keep: Vec<bool> = first.iter().map(|v| v.abs() <= 3.0 * scatter).collect();
    let (mut sum, mut count) = (vec![0.0; c.len() + 1], vec![0usize; c.len() + 1]);
    for i in 0..c.len() {
        sum[i + 1] = sum[i] + if keep[i] { c[i] } else { 0.0 };
        count[i + 1] = count[i] + usize::from(keep[i]);
    }
    let half = window / 2;
    (0..c.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(c.len()));
            let k = count[b] - count[a];
            if k == 0 {
                first[i]
            } else {
                c[i] - (sum[b] - sum[a]) / k as f64
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
