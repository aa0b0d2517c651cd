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

/// `y` minus its least-squares polynomial of `degree` (at most 3) in `x`,
/// fitted only where `x` lies outside `inside`: a change known to be zero
/// off a stretch (a bridge's deflection on the approach and the exit)
/// keeps its shape on it, while the unobservable drift of two estimates'
/// difference (a bias is a parabola of profile) is taken out. Unchanged if
/// too few points lie outside.
pub fn detrend_outside(x: &[f64], y: &[f64], inside: (f64, f64), degree: usize) -> Vec<f64> {
    let terms = degree.min(3) + 1;
    let outside = |v: f64| !(inside.0..=inside.1).contains(&v);
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let scale = |v: f64| {
        if hi > lo {
            2.0 * (v - lo) / (hi - lo) - 1.0
        } else {
            0.0
        }
    };
    let powers = |v: f64| {
        let s = scale(v);
        let p = nalgebra::Vector4::new(1.0, s, s * s, s * s * s);
        nalgebra::Vector4::from_fn(|i, _| if i < terms { p[i] } else { 0.0 })
    };
    let mut m = nalgebra::Matrix4::<f64>::zeros();
    let mut r = nalgebra::Vector4::<f64>::zeros();
    let mut count = 0;
    for (&v, &w) in x.iter().zip(y).filter(|(v, _)| outside(**v)) {
        let p = powers(v);
        m += p * p.transpose();
        r += p * w;
        count += 1;
    }
    if count <= terms {
        return y.to_vec();
    }
    for a in terms..4 {
        m[(a, a)] = 1.0;
    }
    let c = m.lu().solve(&r).unwrap_or_else(nalgebra::Vector4::zeros);
    x.iter()
        .zip(y)
        .map(|(&v, w)| w - c.dot(&powers(v)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trend_fitted_outside_a_stretch_leaves_the_stretch_its_shape() {
        let x: Vec<f64> = (0..600).map(|i| i as f64 * 0.1).collect();
        let hump = |v: f64| {
            if (20.0..=40.0).contains(&v) {
                -1e-4 * (std::f64::consts::PI * (v - 20.0) / 20.0).sin()
            } else {
                0.0
            }
        };
        let y: Vec<f64> = x
            .iter()
            .map(|&v| hump(v) + 3e-3 + 2e-5 * v - 4e-7 * v * v)
            .collect();
        let rest = detrend_outside(&x, &y, (20.0, 40.0), 2);
        let worst = x
            .iter()
            .zip(&rest)
            .map(|(&v, r)| (r - hump(v)).abs())
            .fold(0.0, f64::max);
        // Exact but for round-off of a 3 x 3 fit of millimetres.
        assert!(worst < 1e-15, "{worst:e}");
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
