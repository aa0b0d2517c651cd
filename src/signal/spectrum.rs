//! The strongest frequency of a short record: what the indirect method
//! reads a bridge's first frequency from in a passing vehicle's signals.
//!
//! A car is on a 20 m span for one or two seconds, so the record is short
//! and the FFT's bins are wide (1/T). The record is detrended (the
//! quasi-static part of a crossing is a slow hump), Hann-windowed,
//! zero-padded (which interpolates the spectrum, it adds no resolution)
//! and the peak refined by a parabola through the three highest bins.
//! Against noise and roughness, the power in excess of a reference record
//! (the same vehicle off the bridge) is what is searched.

use rustfft::{num_complex::Complex, FftPlanner};

use super::band::remove_polynomial;

/// The amplitude spectrum of `y` (sampled every `dt`) after removing its
/// least-squares cubic and applying a Hann window, zero-padded to at least
/// `pad` times its length: (frequency in Hz, |Y|) from 0 to Nyquist.
/// Empty for fewer than 8 samples or a bad `dt`.
pub fn amplitude_spectrum(y: &[f64], dt: f64, pad: usize) -> Vec<(f64, f64)> {
    let n = y.len();
    if n < 8 || !(dt.is_finite() && dt > 0.0) {
        return Vec::new();
    }
    let rest = remove_polynomial(y, 3);
    let size = (n * pad.max(1)).next_power_of_two();
    let mut buffer: Vec<Complex<f64>> = rest
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let hann = 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / (n - 1) as f64).cos();
            Complex::new(v * hann, 0.0)
        })
        .chain(std::iter::repeat(Complex::new(0.0, 0.0)))
        .take(size)
        .collect();
    FftPlanner::new()
        .plan_fft_forward(size)
        .process(&mut buffer);
    let df = 1.0 / (size as f64 * dt);
    buffer[..=size / 2]
        .iter()
        .enumerate()
        .map(|(k, c)| (k as f64 * df, c.norm()))
        .collect()
}

/// The frequency (Hz) of the highest peak of [`amplitude_spectrum`] within
/// `band` (Hz), refined by a parabola through the peak's bin and its two
/// neighbours. None if the band holds no interior peak.
pub fn peak_frequency(y: &[f64], dt: f64, band: (f64, f64), pad: usize) -> Option<f64> {
    peak_in(&amplitude_spectrum(y, dt, pad), band)
}

/// The frequency of the highest peak of `reference`-less `y`'s power: the
/// peak of |Y|² − |R|², where `reference` is a record of the same length
/// taken where the source sought is absent (the same road and sensors off
/// the bridge), so what both share cancels and what is only in `y` stands
/// out. None if the excess has no interior peak in `band` or the records
/// differ in length.
pub fn excess_peak_frequency(
    y: &[f64],
    reference: &[f64],
    dt: f64,
    band: (f64, f64),
    pad: usize,
) -> Option<f64> {
    if y.len() != reference.len() {
        return None;
    }
    let on = amplitude_spectrum(y, dt, pad);
    let off = amplitude_spectrum(reference, dt, pad);
    let excess: Vec<(f64, f64)> = on
        .iter()
        .zip(&off)
        .map(|(a, b)| (a.0, a.1 * a.1 - b.1 * b.1))
        .collect();
    peak_in(&excess, band)
}

/// The highest interior peak of the spectrum `s` within `band`, refined by
/// a parabola through its bin and the two neighbours.
fn peak_in(s: &[(f64, f64)], band: (f64, f64)) -> Option<f64> {
    let inside = |k: usize| (band.0..=band.1).contains(&s[k].0);
    let k = (1..s.len().saturating_sub(1))
        .filter(|&k| inside(k))
        .max_by(|&a, &b| s[a].1.total_cmp(&s[b].1))?;
    let (a, b, c) = (s[k - 1].1, s[k].1, s[k + 1].1);
    // A band edge is not a peak: the spectrum still rises beyond it.
    if a > b || c > b {
        return None;
    }
    let curvature = a - 2.0 * b + c;
    let offset = if curvature < 0.0 {
        0.5 * (a - c) / curvature
    } else {
        0.0
    };
    Some(s[k].0 + offset * (s[1].0 - s[0].0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decaying_sine_on_a_hump_is_found_at_its_frequency() {
        // 1.5 s at 1 kHz: 5.61 Hz, 2 % damping, on a slow hump 20 times
        // larger (a crossing's quasi-static deflection).
        let dt = 1e-3;
        let (f, zeta) = (5.61, 0.02);
        let w = std::f64::consts::TAU * f;
        let y: Vec<f64> = (0..1500)
            .map(|i| {
                let t = i as f64 * dt;
                let hump = 20.0 * (std::f64::consts::PI * t / 1.5).sin();
                hump + (-zeta * w * t).exp() * (w * t).sin()
            })
            .collect();
        let found = peak_frequency(&y, dt, (2.0, 20.0), 64).unwrap();
        // The Hann window and a 1.5 s record: the peak sits within a few
        // hundredths of a bin (0.67 Hz) of the true frequency.
        assert!((found / f - 1.0).abs() < 0.01, "{found}");
    }

    #[test]
    fn the_excess_over_a_reference_finds_what_only_the_record_holds() {
        // Both records share a strong 12 Hz tone (the road and the sensors);
        // only the first holds a weak 5.61 Hz one (the deck).
        let dt = 1e-3;
        let tone = |f: f64, i: usize| (std::f64::consts::TAU * f * i as f64 * dt).sin();
        let reference: Vec<f64> = (0..2000).map(|i| 5.0 * tone(12.0, i)).collect();
        let y: Vec<f64> = (0..2000)
            .map(|i| 5.0 * tone(12.0, i) + 0.5 * tone(5.61, i))
            .collect();
        assert!((peak_frequency(&y, dt, (2.0, 20.0), 64).unwrap() - 12.0).abs() < 0.05);
        let found = excess_peak_frequency(&y, &reference, dt, (2.0, 20.0), 64).unwrap();
        assert!((found / 5.61 - 1.0).abs() < 0.01, "{found}");
        assert_eq!(
            excess_peak_frequency(&y, &reference[1..], dt, (2.0, 20.0), 64),
            None
        );
    }

    #[test]
    fn a_band_without_an_interior_peak_gives_none() {
        let y: Vec<f64> = (0..1000).map(|i| (0.05 * i as f64).sin()).collect();
        // A band beyond Nyquist (500 Hz) holds no bin.
        assert_eq!(peak_frequency(&y, 1e-3, (600.0, 700.0), 8), None);
        // A band that ends on the 8 Hz sine's rising flank: its edge is
        // no peak.
        assert_eq!(peak_frequency(&y, 1e-3, (7.0, 7.5), 8), None);
        assert!(amplitude_spectrum(&y[..4], 1e-3, 8).is_empty());
    }
}
