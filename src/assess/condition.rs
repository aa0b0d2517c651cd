//! The indices that infrastructure owners act on, per section of a
//! profile: for a road the International Roughness Index (ASTM E1926) and
//! the ISO 8608 class; for a rail the longitudinal level in the EN 13848
//! wavelength bands D1 (3–25 m) and D2 (25–70 m).
//!
//! The IRI runs the Golden Car (a reference quarter car at 80 km/h) over
//! the profile smoothed as ASTM E1926 smooths it (a moving average of
//! k = max(1, round(0.25 m / Δx)) samples), discretised exactly
//! (the matrix exponential of its state equations, with the profile's slope
//! constant over each interval: linear interpolation of the elevation), and
//! averages its rectified suspension stroke rate over each section. The
//! ISO 8608 class comes from G_d(n0) fitted (waviness 2) to the section's
//! Hann-windowed periodogram.

use nalgebra::{Matrix4, Vector4};
use rustfft::{num_complex::Complex, FftPlanner};
use thiserror::Error;

use crate::signal::band::{band_pass, BandError};

/// Errors of the condition indices.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConditionError {
    /// The profile cannot be used.
    #[error("profile: {0}")]
    Profile(String),
    /// A band filter refused the profile.
    #[error(transparent)]
    Band(#[from] BandError),
}

/// The Golden Car of ASTM E1926, per unit sprung mass: suspension damping
/// c (1/s), suspension stiffness k2 (1/s²), tyre stiffness k1 (1/s²), the
/// unsprung/sprung mass ratio mu, and its speed (80 km/h).
pub const GOLDEN_CAR: GoldenCar = GoldenCar {
    c: 6.0,
    k1: 653.0,
    k2: 63.3,
    mu: 0.15,
    speed: 80.0 / 3.6,
};

/// Length of the moving average that stands for the tyre's footprint, m.
pub const IRI_SMOOTHING: f64 = 0.25;
/// The length over which the Golden Car is started on the profile's
/// mean slope, m.
pub const IRI_INITIALISATION: f64 = 11.0;

/// A quarter car per unit sprung mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoldenCar {
    /// Suspension damping over sprung mass, 1/s.
    pub c: f64,
    /// Tyre stiffness over sprung mass, 1/s².
    pub k1: f64,
    /// Suspension stiffness over sprung mass, 1/s².
    pub k2: f64,
    /// Unsprung over sprung mass.
    pub mu: f64,
    /// Speed, m/s.
    pub speed: f64,
}

impl GoldenCar {
    /// State q = {z_s − y, ż_s, z_u − y, ż_u} and input the profile's
    /// vertical speed ẏ = V · slope: q̇ = A q + B ẏ.
    fn system(&self) -> (Matrix4<f64>, Vector4<f64>) {
        let (c, k1, k2, mu) = (self.c, self.k1, self.k2, self.mu);
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 1.0, 0.0, 0.0,
            -k2, -c, k2, c,
            0.0, 0.0, 0.0, 1.0,
            k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu,
        );
        (a, Vector4::new(-1.0, 0.0, -1.0, 0.0))
    }

    /// |ż_s − ż_u| per unit amplitude of a profile sinusoid of wavelength
    /// `lambda` (m), in steady state: the exact frequency response.
    pub fn stroke_rate_gain(&self, lambda: f64) -> f64 {
        let w = 2.0 * std::f64::consts::PI * self.speed / lambda;
        let (c, k1, k2, mu) = (self.c, self.k1, self.k2, self.mu);
        // (−ω² + jωc + k2) Z_s − (jωc + k2) Z_u = 0
        // −(jωc + k2) Z_s + (−μω² + jωc + k2 + k1) Z_u = k1
        let s = Complex::new(k2, w * c);
        let a11 = Complex::new(-w * w, 0.0) + s;
        let a22 = Complex::new(-mu * w * w + k1, 0.0) + s;
        let det = a11 * a22 - s * s;
        let z_u = a11 * k1 / det;
        let z_s = s * z_u / a11;
        (Complex::new(0.0, w) * (z_s - z_u)).norm()
    }

    /// The exact discretisation of one interval of `dx` metres.
    fn step(&self, dx: f64) -> (Matrix4<f64>, Vector4<f64>) {
        let (a, b) = self.system();
        let h = dx / self.speed;
        let phi = (a * h).exp();
        // Γ = A⁻¹ (Φ − I) B; A is invertible (the tyre ties the car down).
        let gamma = a
            .lu()
            .solve(&((phi - Matrix4::identity()) * b))
            .unwrap_or_else(Vector4::zeros);
        (phi, gamma)
    }
}

/// Checks that `x` is a uniform grid and `y` finite, and returns the step.
pub fn grid_step(x: &[f64], y: &[f64]) -> Result<f64, ConditionError> {
    let n = x.len();
    if n != y.len() {
        return Err(ConditionError::Profile(format!(
            "{} positions and {} values",
            n,
            y.len()
        )));
    }
    if n < 8 {
        return Err(ConditionError::Profile(format!(
            "{n} points: at least 8 are needed"
        )));
    }
    let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
    if !(dx.is_finite() && dx > 0.0) {
        return Err(ConditionError::Profile(
            "x must increase along the profile".into(),
        ));
    }
    for i in 0..n {
        if !(x[i].is_finite() && y[i].is_finite()) {
            return Err(ConditionError::Profile(format!(
                "point {i}: x = {}, y = {} is not finite",
                x[i], y[i]
            )));
        }
        if i > 0 && ((x[i] - x[i - 1]) / dx - 1.0).abs() > 1e-3 {
            return Err(ConditionError::Profile(format!(
                "point {i}: step {} m where the mean step is {dx} m: x must be a uniform grid",
                x[i] - x[i - 1]
            )));
        }
    }
    Ok(dx)
}

/// The samples ASTM E1926's moving average spans at spacing `dx`:
/// k = max(1, round(0.25 m / dx)), so 10 at 25 mm, 5 at 50 mm, 3 at
/// 0.1 m and none (k = 1) at 0.25 m or 1 ft. The standard averages k
/// samples, not a centred window of 0.25 m: at 0.25 m a centred window of
/// three points smoothed 0.75 m and read 8 % low on a real record.
pub fn iri_smoothing_samples(dx: f64) -> usize {
    ((IRI_SMOOTHING / dx).round() as usize).max(1)
}

/// The Golden Car's rectified stroke rate over V (m/m) along a profile:
/// `rates[m]` belongs to the profile's interval `first + m` (between
/// points `first + m` and `first + m + 1`).
#[derive(Debug, Clone, PartialEq)]
pub struct IriRates {
    /// The interval of the first rate.
    pub first: usize,
    /// One rate per smoothed slope: n − k of them.
    pub rates: Vec<f64>,
}

/// The Golden Car run over a profile on a uniform grid `dx` as ASTM
/// E1926 runs it: the slope of the k-sample moving average
/// (Y[i + k] − Y[i]) / (k dx) as its input, held over each interval,
/// started in steady motion on the mean slope of the first 11 m. The rate
/// of smoothed slope i is placed on the interval at the middle of its
/// base, i + (k − 1) / 2 (a half interval early for an even k).
pub fn iri_rates(y: &[f64], dx: f64) -> Result<IriRates, ConditionError> {
    let car = GOLDEN_CAR;
    let n = y.len();
    let k = iri_smoothing_samples(dx);
    if n <= k {
        return Err(ConditionError::Profile(format!(
            "{n} points: the 0.25 m moving average at {dx} m spans {k}"
        )));
    }
    let k0 = ((IRI_INITIALISATION / dx).round() as usize).clamp(1, n - 1);
    let slope0 = (y[k0] - y[0]) / (k0 as f64 * dx);
    let mut q = Vector4::new(0.0, car.speed * slope0, 0.0, car.speed * slope0);
    let (phi, gamma) = car.step(dx);
    let rates: Vec<f64> = (0..n - k)
        .map(|i| {
            let vertical_speed = car.speed * (y[i + k] - y[i]) / (k as f64 * dx);
            q = phi * q + gamma * vertical_speed;
            (q[1] - q[3]).abs() / car.speed
        })
        .collect();
    if !rates.iter().all(|r| r.is_finite()) {
        return Err(ConditionError::Profile(
            "the profile drives the Golden Car out of range".into(),
        ));
    }
    Ok(IriRates {
        first: (k - 1) / 2,
        rates,
    })
}

impl IriRates {
    /// The IRI (m/km) over the intervals a..b: the mean of the rates that
    /// fall there (none within k / 2 samples of a profile's ends). None if
    /// none does.
    pub fn iri(&self, a: usize, b: usize) -> Option<f64> {
        let lo = a.saturating_sub(self.first).min(self.rates.len());
        let hi = b.saturating_sub(self.first).min(self.rates.len());
        let r = &self.rates[lo..hi.max(lo)];
        (!r.is_empty()).then(|| 1000.0 * r.iter().sum::<f64>() / r.len() as f64)
    }
}

/// The ISO 8608 classes A–H: class k spans G_d(n0) in
/// [4^k, 4^(k+1)) × 8e-6 m³ around its geometric mean 16e-6 · 4^k
/// (A: below 32e-6).
pub fn iso_class(gd_n0: f64) -> char {
    // Below 32e-6 (and below 8e-6, where the log is negative) it is A.
    let k = (gd_n0 / 8e-6).log(4.0).floor().clamp(0.0, 7.0) as u8;
    (b'A' + k) as char
}

/// G_d(n0 = 0.1 cycle/m), m³, of a section (uniform grid `dx`), fitted for
/// waviness 2 to its Hann-windowed periodogram between 2 cycles over the
/// section and the smaller of 2.83 cycle/m (ISO 8608's upper band) and a
/// quarter of the sampling rate: the mean of G(n) (n/n0)² over the bins.
pub fn fit_gd_n0(y: &[f64], dx: f64) -> Result<f64, ConditionError> {
    let n = y.len();
    if n < 16 {
        return Err(ConditionError::Profile(format!(
            "a section of {n} points is too short for a spectrum"
        )));
    }
    // Remove the least-squares line, then the Hann window.
    let mean_i = (n - 1) as f64 / 2.0;
    let ybar = y.iter().sum::<f64>() / n as f64;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        sxy += (i as f64 - mean_i) * (v - ybar);
        sxx += (i as f64 - mean_i).powi(2);
    }
    let slope = sxy / sxx;
    let w: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).cos())
        .collect();
    let power: f64 = w.iter().map(|v| v * v).sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = (0..n)
        .map(|i| Complex::new((y[i] - ybar - slope * (i as f64 - mean_i)) * w[i], 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let length = n as f64 * dx;
    let n0 = 0.1;
    let (lo, hi) = (2.0 / length, 2.83f64.min(0.25 / dx));
    let (mut sum, mut count) = (0.0, 0usize);
    for (k, c) in buf.iter().enumerate().take(n / 2).skip(1) {
        let f = k as f64 / length;
        if f < lo || f > hi {
            continue;
        }
        // One-sided PSD, corrected for the window's power.
        let g = 2.0 * c.norm_sqr() * dx / (n as f64 * power);
        sum += g * (f / n0).powi(2);
        count += 1;
    }
    if count == 0 {
        return Err(ConditionError::Profile(
            "the section has no spectral bins in the ISO band".into(),
        ));
    }
    Ok(sum / count as f64)
}

/// The condition of one road section.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RoadSection {
    /// Section start and end, m.
    pub start: f64,
    /// See `start`.
    pub end: f64,
    /// International Roughness Index, m/km.
    pub iri: f64,
    /// ISO 8608 G_d(0.1 /m), m³.
    pub gd_n0: f64,
    /// ISO 8608 class, A (best) to H.
    pub iso_class: char,
}

/// Splits [x₀, x_last] into sections of `length` (the last one may be
/// shorter: kept if at least half a section), as index ranges of points.
fn sections(x: &[f64], length: f64) -> Result<Vec<(usize, usize)>, ConditionError> {
    let n = x.len();
    let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
    if !(length.is_finite() && length > 0.0) {
        return Err(ConditionError::Profile(format!(
            "section length {length} m must be > 0"
        )));
    }
    let per = (length / dx).round() as usize;
    if per < 16 || per >= n + per / 2 {
        return Err(ConditionError::Profile(format!(
            "a profile of {:.2} m holds no section of {length} m (at least half of one, and 16 points, are needed)",
            x[n - 1] - x[0]
        )));
    }
    let mut out = Vec::new();
    let mut a = 0;
    while a + per / 2 < n {
        let b = (a + per).min(n - 1);
        out.push((a, b));
        a = b;
    }
    Ok(out)
}

/// IRI and ISO class per section of `length` m of a road profile on a
/// uniform grid.
pub fn road_condition(
    x: &[f64],
    y: &[f64],
    length: f64,
) -> Result<Vec<RoadSection>, ConditionError> {
    let dx = grid_step(x, y)?;
    let rates = iri_rates(y, dx)?;
    sections(x, length)?
        .into_iter()
        .map(|(a, b)| {
            let gd = fit_gd_n0(&y[a..=b], dx)?;
            let iri = rates.iri(a, b).ok_or_else(|| {
                ConditionError::Profile(format!(
                    "section {}-{} m is shorter than the IRI's 0.25 m moving average",
                    x[a], x[b]
                ))
            })?;
            Ok(RoadSection {
                start: x[a],
                end: x[b],
                iri,
                gd_n0: gd,
                iso_class: iso_class(gd),
            })
        })
        .collect()
}

/// EN 13848 wavelength bands of the longitudinal level, m.
pub const D1: (f64, f64) = (3.0, 25.0);
/// See [`D1`].
pub const D2: (f64, f64) = (25.0, 70.0);

/// The condition of one rail section.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RailSection {
    /// Section start and end, m.
    pub start: f64,
    /// See `start`.
    pub end: f64,
    /// Standard deviation of the longitudinal level in D1, m.
    pub sd_d1: f64,
    /// Standard deviation in D2, m.
    pub sd_d2: f64,
    /// Largest |D1| level in the section (an isolated defect), m.
    pub max_d1: f64,
    /// Where it is, m.
    pub x_max_d1: f64,
}

/// The longitudinal level of a rail profile in D1 and D2 (zero-phase ideal
/// band-pass of the whole profile, see [`band_pass`]), per section of
/// `length` m. Also returns the D1 and D2 series.
#[allow(clippy::type_complexity)]
pub fn rail_condition(
    x: &[f64],
    y: &[f64],
    length: f64,
) -> Result<(Vec<RailSection>, Vec<f64>, Vec<f64>), ConditionError> {
    let dx = grid_step(x, y)?;
    let d1 = band_pass(y, dx, D1.0, D1.1)?;
    let d2 = band_pass(y, dx, D2.0, D2.1)?;
    let sd = |v: &[f64]| (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt();
    let out = sections(x, length)?
        .into_iter()
        .map(|(a, b)| {
            let (i, m) = d1[a..=b]
                .iter()
                .enumerate()
                .fold((0, 0.0f64), |(bi, bm), (i, v)| {
                    if v.abs() > bm {
                        (i, v.abs())
                    } else {
                        (bi, bm)
                    }
                });
            RailSection {
                start: x[a],
                end: x[b],
                sd_d1: sd(&d1[a..=b]),
                sd_d2: sd(&d2[a..=b]),
                max_d1: m,
                x_max_d1: x[a + i],
            }
        })
        .collect();
    Ok((out, d1, d2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::road::RoadSpec;

    fn sine(lambda: f64, amp: f64, length: f64, dx: f64) -> (Vec<f64>, Vec<f64>) {
        let n = (length / dx).round() as usize + 1;
        let x: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
        let y = x
            .iter()
            .map(|x| amp * (2.0 * std::f64::consts::PI * x / lambda).sin())
            .collect();
        (x, y)
    }

    /// The gain of a k-sample moving average on a sinusoid of `lambda`.
    fn average_gain(k: usize, dx: f64, lambda: f64) -> f64 {
        let pi = std::f64::consts::PI;
        ((pi * k as f64 * dx / lambda).sin() / (k as f64 * (pi * dx / lambda).sin())).abs()
    }

    #[test]
    fn the_moving_average_spans_what_astm_e1926_says() {
        // 25 mm, 50 mm, 0.1 m, 0.25 m, 1 ft.
        let ks: Vec<usize> = [0.025, 0.05, 0.1, 0.25, 0.3048]
            .iter()
            .map(|&dx| iri_smoothing_samples(dx))
            .collect();
        assert_eq!(ks, [10, 5, 3, 1, 1]);
    }

    #[test]
    fn iri_of_sinusoids_is_the_golden_cars_frequency_response() {
        // Steady state: |stroke rate| = A_s |H| |sin|, its mean 2/π A_s |H|;
        // A_s the amplitude after the k-sample average and the linear
        // interpolation between samples (sinc², the car's input held over
        // each interval), at every spacing profilers record, for waves of
        // 16 samples or more (shorter ones alias).
        let mut worst: f64 = 0.0;
        for dx in [0.025, 0.05, 0.1, 0.25, 0.3048] {
            let k = iri_smoothing_samples(dx);
            for lambda in [1.0, 2.0, 5.0, 10.0, 20.0, 50.0] {
                if lambda < 16.0 * dx {
                    continue;
                }
                let (x, y) = sine(lambda, 0.005, 2000.0, dx);
                let s = road_condition(&x, &y, 2000.0).unwrap();
                let arg = std::f64::consts::PI * dx / lambda;
                let exact = 1000.0 * 2.0 / std::f64::consts::PI
                    * 0.005
                    * average_gain(k, dx, lambda)
                    * (arg.sin() / arg).powi(2)
                    * GOLDEN_CAR.stroke_rate_gain(lambda)
                    / GOLDEN_CAR.speed;
                let rel = s[0].iri / exact - 1.0;
                eprintln!(
                    "IRI of a 5 mm sinusoid of {lambda} m at {dx} m: {:.4} m/km, exact {exact:.4} ({rel:+.2e})",
                    s[0].iri
                );
                worst = worst.max(rel.abs());
            }
        }
        measured::record("iri_sinusoids", measured::sci(worst, 2));
        // Measured within 6e-3 (the 50 m wave, whose IRI is tiny: the
        // start on the first 11 m's slope leaves a transient).
        assert!(worst < 0.012, "{worst}");
    }

    /// The 0.25 m real record of tests/data (544 m).
    fn real_record() -> (Vec<f64>, Vec<f64>) {
        let text = include_str!("../../tests/data/profile_1.y");
        let y: Vec<f64> = text.lines().map(|l| l.trim().parse().unwrap()).collect();
        let x = (0..y.len()).map(|i| 478.0 + 0.25 * i as f64).collect();
        (x, y)
    }

    /// Sayers' state transition ST and particular response PR of the
    /// Golden Car for 0.25 m, as ASTM E1926 and Sayers (1995) print them
    /// (7 digits). Their state is the slope form of the car's
    /// {z_s, ż_s, z_u, ż_u}, their input the profile's slope.
    const SAYERS_ST: [[f64; 4]; 4] = [
        [0.9966071, 0.01091514, -0.002083274, 0.0003190145],
        [-0.5563044, 0.9438768, -0.8324718, 0.05064701],
        [0.02153176, 0.002126763, 0.7508714, 0.008221888],
        [3.335013, 0.3376467, -39.12762, 0.4347564],
    ];
    const SAYERS_PR: [f64; 4] = [0.005476107, 1.388776, 0.2275968, 35.79262];

    #[test]
    fn the_golden_cars_step_is_the_standards_at_a_quarter_metre() {
        let (phi, _) = GOLDEN_CAR.step(0.25);
        let (a, _) = GOLDEN_CAR.system();
        // Sayers' input enters the unsprung row as k1/μ times the slope.
        let b = Vector4::new(0.0, 0.0, 0.0, GOLDEN_CAR.k1 / GOLDEN_CAR.mu);
        let pr = a.lu().solve(&((phi - Matrix4::identity()) * b)).unwrap();
        // Each entry against its row's scale: the printed values carry 7
        // digits of single precision, and PR[0] = 1 − ST00 − ST02 lost two
        // of them to cancellation (printed 0.005476107, the printed ST's
        // own 0.005476174, ours 0.005476206).
        let mut worst: f64 = 0.0;
        for i in 0..4 {
            let scale = SAYERS_ST[i]
                .iter()
                .fold(SAYERS_PR[i].abs(), |m, v| m.max(v.abs()));
            for j in 0..4 {
                worst = worst.max((phi[(i, j)] - SAYERS_ST[i][j]).abs() / scale);
            }
            worst = worst.max((pr[i] - SAYERS_PR[i]).abs() / scale);
        }
        eprintln!(
            "Golden Car at 0.25 m against the published ST, PR: {worst:.1e} of each row's largest"
        );
        // Measured 4.3e-7: within a unit of the 7th digit.
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn iri_of_a_real_record_is_sayers_recursion_with_the_published_coefficients() {
        // The standard's own recursion, in its own state (slopes), with its
        // printed coefficients: at 0.25 m no moving average (k = 1), the
        // car started on the first 11 m's slope.
        let (x, y) = real_record();
        let dx = 0.25;
        let s0 = (y[44] - y[0]) / 11.0;
        let mut z = [s0, 0.0, s0, 0.0];
        let rates: Vec<f64> = (1..y.len())
            .map(|i| {
                let slope = (y[i] - y[i - 1]) / dx;
                let old = z;
                for (r, zr) in z.iter_mut().enumerate() {
                    *zr = (0..4).map(|c| SAYERS_ST[r][c] * old[c]).sum::<f64>()
                        + SAYERS_PR[r] * slope;
                }
                (z[0] - z[2]).abs()
            })
            .collect();
        let ours = road_condition(&x, &y, 20.0).unwrap();
        let mut worst: f64 = 0.0;
        for (i, sec) in ours.iter().enumerate() {
            let r = &rates[i * 80..(i * 80 + 80).min(rates.len())];
            let sayers = 1000.0 * r.iter().sum::<f64>() / r.len() as f64;
            worst = worst.max((sec.iri / sayers - 1.0).abs());
            if i < 3 {
                eprintln!(
                    "real record {}-{} m: IRI {:.4} m/km, Sayers {sayers:.4}",
                    sec.start, sec.end, sec.iri
                );
            }
        }
        let whole = road_condition(&x, &y, 544.0).unwrap()[0].iri;
        eprintln!(
            "real record: {} sections of 20 m within {worst:.1e} of Sayers; whole record {whole:.3} m/km",
            ours.len()
        );
        measured::record("iri_real_sayers", measured::sci(worst, 1));
        measured::record("iri_real_whole", format!("{whole:.3} m/km"));
        // The printed coefficients' 7 digits; measured 4.4e-7.
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn iso_classes_are_recovered_on_generated_roads() {
        let (mut fit_lo, mut fit_hi, mut iri_worst, mut iri_a) = (f64::MAX, 0.0f64, 0.0f64, 0.0);
        for (k, class) in ('A'..='H').enumerate() {
            let gd = 16e-6 * 4f64.powi(k as i32);
            let road = RoadSpec {
                gd_n0: gd,
                length: 1000.0,
                dx: 0.05,
                n_max: 5.0,
                smoothing_length: 0.0,
                seed: 3 + k as u64,
                ..RoadSpec::default()
            }
            .generate()
            .unwrap();
            let s = road_condition(road.xs(), road.ys(), 100.0).unwrap();
            let fits: Vec<f64> = s.iter().map(|s| s.gd_n0 / gd).collect();
            let classes: String = s.iter().map(|s| s.iso_class).collect();
            let iri: f64 = s.iter().map(|s| s.iri).sum::<f64>() / s.len() as f64;
            eprintln!("class {class}: G_d fit / true from {:.2} to {:.2}, classes {classes}, mean IRI {iri:.2} m/km",
                fits.iter().copied().fold(f64::MAX, f64::min), fits.iter().copied().fold(0.0, f64::max));
            assert!(classes.chars().all(|c| c == class), "{class}: {classes}");
            fit_lo = fits.iter().copied().fold(fit_lo, f64::min);
            fit_hi = fits.iter().copied().fold(fit_hi, f64::max);
            // The IRI the spectrum predicts: the road is a sum of cosines,
            // so the stroke rate's variance is Σ G(n_k) Δn |H(n_k) A(n_k)|²,
            // and its mean absolute value √(2/π) of its RMS (near-Gaussian).
            let spec = RoadSpec {
                gd_n0: gd,
                length: 1000.0,
                n_max: 5.0,
                ..RoadSpec::default()
            };
            let dn = spec.frequency_step();
            let k = iri_smoothing_samples(0.05);
            let var: f64 = (1..=(5.0 / dn).round() as usize)
                .map(|k| k as f64 * dn)
                .filter(|n| *n >= spec.n_min)
                .map(|n| {
                    let lambda = 1.0 / n;
                    let avg = average_gain(k, 0.05, lambda);
                    spec.psd(n) * dn * (GOLDEN_CAR.stroke_rate_gain(lambda) * avg).powi(2)
                })
                .sum();
            let expected =
                1000.0 * (2.0 / std::f64::consts::PI).sqrt() * var.sqrt() / GOLDEN_CAR.speed;
            eprintln!("class {class}: mean IRI {iri:.3}, from the spectrum {expected:.3} m/km");
            // Measured within 1.1 %.
            assert!((iri / expected - 1.0).abs() < 0.03, "{iri} {expected}");
            iri_worst = iri_worst.max((iri / expected - 1.0).abs());
            if class == 'A' {
                iri_a = iri;
            }
        }
        measured::record("iso_fit", format!("{fit_lo:.2}–{fit_hi:.2}"));
        measured::record("iso_iri", format!("{:.1} %", 100.0 * iri_worst));
        measured::record("iso_iri_a", format!("{iri_a:.2} m/km"));
    }

    #[test]
    fn class_boundaries() {
        assert_eq!(iso_class(1e-6), 'A');
        assert_eq!(iso_class(31e-6), 'A');
        assert_eq!(iso_class(33e-6), 'B');
        assert_eq!(iso_class(127e-6), 'B');
        assert_eq!(iso_class(129e-6), 'C');
        assert_eq!(iso_class(1.0), 'H');
    }

    #[test]
    fn rail_bands_split_the_waves() {
        let dx = 0.05;
        let (x, y1) = sine(10.0, 0.002, 1000.0, dx);
        let (_, y2) = sine(40.0, 0.003, 1000.0, dx);
        let y: Vec<f64> = y1.iter().zip(&y2).map(|(a, b)| a + b).collect();
        let (s, _, _) = rail_condition(&x, &y, 200.0).unwrap();
        let n = s.len();
        for (i, sec) in s.iter().enumerate() {
            let errs = (
                sec.sd_d1 / (0.002 / 2f64.sqrt()) - 1.0,
                sec.sd_d2 / (0.003 / 2f64.sqrt()) - 1.0,
                sec.max_d1 / 0.002 - 1.0,
            );
            eprintln!(
                "rail section {}-{}: sd D1, sd D2, max D1 off by {:+.1e}, {:+.1e}, {:+.1e}",
                sec.start, sec.end, errs.0, errs.1, errs.2
            );
            // The ideal filter rings where the mirrored record has a kink:
            // the end sections are looser.
            let end = i == 0 || i == n - 1;
            let (sd_bar, max_bar) = if end { (0.05, 0.25) } else { (0.005, 0.03) };
            if !end {
                eprintln!("  (interior)");
            }
            assert!(
                errs.0.abs() < sd_bar && errs.1.abs() < sd_bar && errs.2.abs() < max_bar,
                "{errs:?}"
            );
        }
    }

    #[test]
    fn bad_profiles_are_refused() {
        let x: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
        let mut y = vec![0.0; 100];
        assert!(road_condition(&x, &y, 5.0).is_ok());
        assert!(road_condition(&x, &y, 100.0).is_err());
        assert!(road_condition(&x[..5], &y[..5], 1.0).is_err());
        y[3] = f64::NAN;
        assert!(road_condition(&x, &y, 5.0).is_err());
        let mut xb = x.clone();
        xb[50] += 0.05;
        assert!(road_condition(&xb, &vec![0.0; 100], 5.0).is_err());
    }
}
