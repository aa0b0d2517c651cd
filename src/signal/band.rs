//! Wavelength-band errors: the 1–30 m band that ride-quality and track
//! geometry standards look at, and the part of a profile that vehicle
//! accelerations can observe (the absolute level and the longest waves
//! cannot be seen in accelerations).
//!
//! The filter is ideal in the wavenumber domain, applied after removing the
//! least-squares line and mirroring the series, so neither a trend nor the
//! ends of a finite pass leak into the band.

use rustfft::{num_complex::Complex, FftPlanner};
use thiserror::Error;

/// Errors of the band filter.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BandError {
    /// The band or the spacing is not a finite, positive, ordered pair.
    #[error("wavelength band {lambda_min}..{lambda_max} m on spacing {dx} m is invalid: need 0 < 2 dx <= lambda_min < lambda_max")]
    Band {
        /// Shortest wavelength, m.
        lambda_min: f64,
        /// Longest wavelength, m.
        lambda_max: f64,
        /// Sample spacing, m.
        dx: f64,
    },
    /// Too few samples or a non-finite one.
    #[error("band filter needs at least 4 finite samples on an increasing grid")]
    Samples,
}

/// The default band of the error figures, m.
pub const BAND: (f64, f64) = (1.0, 30.0);

/// The part of `y` (uniformly spaced by `dx`) with wavelengths in
/// [`lambda_min`, `lambda_max`].
pub fn band_pass(
    y: &[f64],
    dx: f64,
    lambda_min: f64,
    lambda_max: f64,
) -> Result<Vec<f64>, BandError> {
    if !(dx.is_finite()
        && dx > 0.0
        && lambda_min.is_finite()
        && lambda_max.is_finite()
        && 2.0 * dx <= lambda_min
        && lambda_min < lambda_max)
    {
        return Err(BandError::Band {
            lambda_min,
            lambda_max,
            dx,
        });
    }
    let n = y.len();
    if n < 4 || !y.iter().all(|v| v.is_finite()) {
        return Err(BandError::Samples);
    }
    let detrended = detrend(y);
    // Even extension: the mirrored series is periodic without a jump.
    let len = 2 * n;
    let mut buf: Vec<Complex<f64>> = detrended
        .iter()
        .chain(detrended.iter().rev())
        .map(|&v| Complex::new(v, 0.0))
        .collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(len).process(&mut buf);
    let (n_lo, n_hi) = (1.0 / lambda_max, 1.0 / lambda_min);
    for (k, c) in buf.iter_mut().enumerate() {
        let bin = k.min(len - k) as f64 / (len as f64 * dx);
        if !(n_lo..=n_hi).contains(&bin) {
            *c = Complex::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(len).process(&mut buf);
    Ok(buf[..n].iter().map(|c| c.re / len as f64).collect())
}

/// The longest wave an estimated profile keeps in its observable part
/// ([`observable`]), m: accelerations carry nothing of a profile's level,
/// grade or vertical curve (a constant sensor bias is exactly a parabola),
/// and little of waves much longer than the vehicle's travel in its
/// slowest mode's period.
pub const OBSERVABLE_CUT: f64 = 100.0;

/// The part of `y` (uniformly spaced by `dx`) with waves shorter than
/// `lambda_max`: its least-squares parabola removed (a bias's vertical
/// curve, which would leak into the band through the mirror's kink), then
/// the ideal filter of [`band_pass`] from 2 dx up.
pub fn observable(y: &[f64], dx: f64, lambda_max: f64) -> Result<Vec<f64>, BandError> {
    if y.len() < 4 || !y.iter().all(|v| v.is_finite()) {
        return Err(BandError::Samples);
    }
    let rest = remove_polynomial(y, 2);
    band_pass(&rest, dx, 2.0 * dx, lambda_max)
}

/// `y` minus its least-squares polynomial of `degree` (at most 3) in the
/// sample index (centred and scaled to [−1, 1], so well conditioned). For
/// errors of long passes before a band-pass: a constant sensor bias is a
/// parabola of profile, unobservable, and through the mirror's kink it
/// would leak into the band.
pub fn remove_polynomial(y: &[f64], degree: usize) -> Vec<f64> {
    let (n, terms) = (y.len(), degree.min(3) + 1);
    if n <= terms {
        return vec![0.0; n];
    }
    let s = |i: usize| 2.0 * i as f64 / (n - 1) as f64 - 1.0;
    let powers = |i: usize| nalgebra::Vector4::new(1.0, s(i), s(i).powi(2), s(i).powi(3));
    let mut m = nalgebra::Matrix4::<f64>::zeros();
    let mut r = nalgebra::Vector4::<f64>::zeros();
    for (i, v) in y.iter().enumerate() {
        let p = powers(i);
        m += p * p.transpose();
        r += p * *v;
    }
    // The unused powers: an identity block, so their coefficients are 0.
    for a in 0..4 {
        for b in 0..4 {
            if a >= terms || b >= terms {
                m[(a, b)] = if a == b { 1.0 } else { 0.0 };
            }
        }
        if a >= terms {
            r[a] = 0.0;
        }
    }
    let c = m.lu().solve(&r).unwrap_or_else(nalgebra::Vector4::zeros);
    y.iter()
        .enumerate()
        .map(|(i, v)| v - c.dot(&powers(i)))
        .collect()
}

/// `y` minus its least-squares line over the sample index.
fn detrend(y: &[f64]) -> Vec<f64> {
    let n = y.len() as f64;
    let mean_i = (n - 1.0) / 2.0;
    let mean_y = y.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        let di = i as f64 - mean_i;
        sxy += di * (v - mean_y);
        sxx += di * di;
    }
    let slope = sxy / sxx;
    y.iter()
        .enumerate()
        .map(|(i, v)| v - mean_y - slope * (i as f64 - mean_i))
        .collect()
}

/// Linear interpolation of (x, y) onto a uniform grid of spacing `dx`
/// from `x[0]`; x must increase.
pub fn resample(x: &[f64], y: &[f64], dx: f64) -> Result<Vec<f64>, BandError> {
    if x.len() != y.len()
        || x.len() < 4
        || !(dx.is_finite() && dx > 0.0)
        || !x.windows(2).all(|w| w[1] > w[0])
        || !y.iter().all(|v| v.is_finite())
    {
        return Err(BandError::Samples);
    }
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let n = ((x1 - x0) / dx + 1e-9).floor() as usize + 1;
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let xi = x0 + i as f64 * dx;
        while j + 2 < x.len() && x[j + 1] < xi {
            j += 1;
        }
        let s = ((xi - x[j]) / (x[j + 1] - x[j])).clamp(0.0, 1.0);
        out.push(y[j] + s * (y[j + 1] - y[j]));
    }
    Ok(out)
}

/// Root mean square.
pub fn rms(y: &[f64]) -> f64 {
    (y.iter().map(|v| v * v).sum::<f64>() / y.len().max(1) as f64).sqrt()
}

/// The band RMS of `estimate − truth` and of `truth`, both on the axle
/// positions `x` (increasing), resampled to spacing `dx`.
pub fn band_error(
    x: &[f64],
    estimate: &[f64],
    truth: &[f64],
    dx: f64,
    band: (f64, f64),
) -> Result<(f64, f64), BandError> {
    let err: Vec<f64> = estimate.iter().zip(truth).map(|(e, t)| e - t).collect();
    let e = band_pass(&resample(x, &err, dx)?, dx, band.0, band.1)?;
    let t = band_pass(&resample(x, truth, dx)?, dx, band.0, band.1)?;
    Ok((rms(&e), rms(&t)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Worst passed fraction of the RMS of a unit wave over 8 phases, on a
    /// 100 m record at 0.02 m, with a trend added.
    fn passed(lambda: f64) -> f64 {
        let (dx, n) = (0.02, 5000);
        (0..8)
            .map(|ph| {
                let y: Vec<f64> = (0..n)
                    .map(|i| {
                        let x = i as f64 * dx;
                        (2.0 * std::f64::consts::PI * x / lambda + ph as f64 * 0.785).sin()
                            + 0.3 * x
                    })
                    .collect();
                let b = band_pass(&y, dx, 1.0, 30.0).unwrap();
                rms(&b) / std::f64::consts::FRAC_1_SQRT_2
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn passes_waves_in_the_band_and_stops_the_others() {
        for lambda in [1.1, 2.0, 10.0, 25.0] {
            let p = passed(lambda);
            assert!((p - 1.0).abs() < 0.01, "{lambda} m: {p}");
        }
        // Out of the band, what passes is the spectral tail of a wave cut by
        // the finite record: it falls off with the distance from the edges.
        for (lambda, leak) in [(0.5, 0.05), (100.0, 0.10), (300.0, 0.02), (1000.0, 0.002)] {
            let p = passed(lambda);
            assert!(p < leak, "{lambda} m: {p}");
        }
    }

    #[test]
    fn the_observable_part_drops_a_vertical_curve_and_keeps_the_short_waves() {
        let (dx, n) = (0.02, 25_000);
        let wave = |x: f64| 0.003 * (2.0 * std::f64::consts::PI * x / 7.0).sin();
        let y: Vec<f64> = (0..n)
            .map(|i| {
                let x = i as f64 * dx;
                wave(x) + 0.02 + 1e-3 * x + 2e-5 * x * x
            })
            .collect();
        let o = observable(&y, dx, OBSERVABLE_CUT).unwrap();
        let worst = |r: std::ops::Range<usize>| {
            r.map(|i| (o[i] - wave(i as f64 * dx)).abs())
                .fold(0.0, f64::max)
        };
        let edge = (OBSERVABLE_CUT / dx) as usize;
        let (inside, ends) = (worst(edge..n - edge), worst(0..n));
        eprintln!("observable part of a 7 m wave on a vertical curve: {inside:.1e} m inside, {ends:.1e} m with the ends");
        // The 7 m wave over 500 m, the parabola gone: more than a cut's
        // length from the ends within 1.6e-5 m (0.5 % of the wave: its own
        // projection on the fitted parabola); the ideal filter rings at
        // the ends (1.3e-4 m).
        assert!(inside < 3.2e-5, "{inside}");
        assert!(ends < 3e-4, "{ends}");
    }

    #[test]
    fn a_polynomial_of_the_degree_is_removed_to_round_off() {
        let n = 1000;
        let s = |i: usize| 2.0 * i as f64 / (n - 1) as f64 - 1.0;
        let cubic: Vec<f64> = (0..n)
            .map(|i| 1.0 + 2.0 * s(i) + 3.0 * s(i).powi(2) + 4.0 * s(i).powi(3))
            .collect();
        let worst = |v: Vec<f64>| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // Round-off of sums over n points of values up to 10.
        let bound = 64.0 * f64::EPSILON * 10.0 * n as f64;
        assert!(worst(remove_polynomial(&cubic, 3)) < bound);
        let line: Vec<f64> = (0..n).map(|i| 0.5 - 3.0 * s(i)).collect();
        assert!(worst(remove_polynomial(&line, 1)) < bound);
        // A lower degree leaves the cubic's higher terms.
        assert!(worst(remove_polynomial(&cubic, 2)) > 0.5);
    }

    #[test]
    fn bad_bands_are_refused() {
        let y = [0.0; 10];
        assert!(band_pass(&y, 0.1, 0.1, 30.0).is_err());
        assert!(band_pass(&y, 0.1, 2.0, 1.0).is_err());
        assert!(band_pass(&y[..3], 0.1, 1.0, 30.0).is_err());
        assert!(band_pass(&[f64::NAN; 10], 0.1, 1.0, 30.0).is_err());
    }
}
