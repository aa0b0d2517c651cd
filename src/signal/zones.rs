//! The edges of a zone in a sampled signal.

/// Grows the run `[first, last]` of samples of `s` (at increasing
/// positions `x`) while the next sample is `inside`, and gives the
/// positions where `s` crosses `level` on either side, linearly
/// interpolated; an end of the record is its own edge.
pub fn edges(
    x: &[f64],
    s: &[f64],
    first: usize,
    last: usize,
    level: f64,
    inside: impl Fn(f64) -> bool,
) -> (f64, f64) {
    let (mut lo, mut hi) = (first, last);
    while lo > 0 && inside(s[lo - 1]) {
        lo -= 1;
    }
    while hi + 1 < s.len() && inside(s[hi + 1]) {
        hi += 1;
    }
    let cross = |a: usize, b: usize| x[a] + (level - s[a]) / (s[b] - s[a]) * (x[b] - x[a]);
    let start = if lo > 0 { cross(lo - 1, lo) } else { x[lo] };
    let end = if hi + 1 < s.len() {
        cross(hi, hi + 1)
    } else {
        x[hi]
    };
    (start, end)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_is_cut_at_its_half_level() {
        let x: Vec<f64> = (0..11).map(f64::from).collect();
        let s: Vec<f64> = x.iter().map(|&v| 5.0 - (v - 5.0).abs()).collect();
        let (a, b) = edges(&x, &s, 5, 5, 2.5, |v| v > 2.5);
        assert!((a - 2.5).abs() < 4.0 * f64::EPSILON * 10.0);
        assert!((b - 7.5).abs() < 4.0 * f64::EPSILON * 10.0);
        // A run reaching the end of the record ends there.
        let (_, b) = edges(&x, &s, 5, 5, -1.0, |v| v > -1.0);
        assert_eq!(b, 10.0);
    }
}
