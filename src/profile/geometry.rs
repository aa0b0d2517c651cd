//! The rail's own vertical geometry: the unloaded irregularity the wheel
//! rides on besides the rail's deflection.
//!
//! Generated from the FRA track classes' vertical-profile spectrum
//! (Hamid & Yang's fit to the US Federal Railroad Administration's
//! measurements, as it is cited in the vehicle–track literature):
//! S(Ω) = k A_v Ω_c² / (Ω² (Ω² + Ω_c²)) cm²/(rad/m), Ω in rad/m, with
//! k = 0.25, Ω_c = 0.8245 rad/m and A_v from 1.2107 (class 1, the worst)
//! to 0.0339 cm²·rad/m (class 6, a main line). The constants are taken as
//! cited, not checked against the FRA report here. Converted to the
//! one-sided G(n) in m³ per cycle/m of [`crate::profile::road`]: G(n) = 2π S(2πn) · 1e-4.
//! Any measured geometry can be given as a [`Profile`] instead.

use serde::{Deserialize, Serialize};

use crate::numerics::invalid::Invalid;
use crate::profile::road::{sum_of_cosines, Profile, ProfileError};

/// A_v of FRA classes 1–6, cm²·rad/m.
pub const FRA_AV: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
/// Ω_c of the FRA vertical-profile spectrum, rad/m.
pub const FRA_OMEGA_C: f64 = 0.8245;
/// k of the FRA spectrum.
pub const FRA_K: f64 = 0.25;

/// G_d(n0), m³, of the random walk (an ISO 8608 profile of waviness 2)
/// that has FRA class `class`'s long-wave asymptote, S(Ω) → k A_v / Ω²:
/// G_d(n0) = 2π k A_v·1e-4 / (2π n0)². Shorter than 2π/Ω_c (7.6 m) the
/// class's spectrum falls as Ω⁻⁴, below this walk's: a smoother's prior
/// from it is broad on the short waves, as a prior should be.
pub fn fra_random_walk_gd(class: u8, n_0: f64) -> f64 {
    let av = FRA_AV[usize::from(class.clamp(1, 6)) - 1];
    let two_pi = 2.0 * std::f64::consts::PI;
    two_pi * FRA_K * av * 1e-4 / (two_pi * n_0).powi(2)
}

/// A generated rail geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GeometrySpec {
    /// FRA class, 1 (worst) to 6 (best).
    pub class: u8,
    /// Length of the line, m (the profile covers 0..length).
    pub length: f64,
    /// Grid step, m.
    pub dx: f64,
    /// Shortest and longest wavelength generated, m.
    pub wavelengths: (f64, f64),
    /// Seed of the phases.
    pub seed: u64,
}

impl Default for GeometrySpec {
    fn default() -> Self {
        Self {
            class: 6,
            length: 140.0,
            dx: 0.02,
            // The EN 13848 bands D1 and D2 (3-70 m) and the short waves a
            // wheel still feels; longer waves are the alignment's, not ours.
            wavelengths: (1.0, 70.0),
            seed: 1,
        }
    }
}

impl GeometrySpec {
    /// The one-sided PSD at n cycle/m, m³.
    pub fn psd(&self, n: f64) -> f64 {
        let av = FRA_AV[usize::from(self.class.clamp(1, 6)) - 1];
        let omega = 2.0 * std::f64::consts::PI * n;
        let s = FRA_K * av * FRA_OMEGA_C.powi(2)
            / (omega.powi(2) * (omega.powi(2) + FRA_OMEGA_C.powi(2)));
        2.0 * std::f64::consts::PI * s * 1e-4
    }

    /// The geometry on 0, dx, …, length.
    pub fn generate(&self) -> Result<Profile, ProfileError> {
        let bad = |name, value, rule| Err(ProfileError::Parameter(Invalid { name, value, rule }));
        if !(1..=6).contains(&self.class) {
            return bad("class", f64::from(self.class), "an FRA class, 1 to 6");
        }
        if !(self.dx.is_finite() && self.dx > 0.0) {
            return bad("dx", self.dx, "> 0");
        }
        if !(self.length.is_finite() && self.length >= 2.0 * self.dx && self.length <= 1e6) {
            return bad("length", self.length, "at least two steps, at most 1000 km");
        }
        let (short, long) = self.wavelengths;
        if !(short.is_finite() && long.is_finite() && 2.0 * self.dx <= short && short < long) {
            return bad("wavelengths", short, "2 dx <= shortest < longest");
        }
        sum_of_cosines(
            |n| self.psd(n),
            self.length,
            self.dx,
            (1.0 / long, 1.0 / short),
            self.seed,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assess::condition::D1;
    use crate::signal::band::band_pass;

    #[test]
    fn classes_are_ordered_and_a_main_line_has_a_millimetre_in_d1() {
        let mut last = f64::INFINITY;
        for class in 1..=6 {
            let g = GeometrySpec {
                class,
                length: 1000.0,
                ..GeometrySpec::default()
            }
            .generate()
            .unwrap();
            let d1 = band_pass(g.ys(), 0.02, D1.0, D1.1).unwrap();
            let sd = (d1.iter().map(|v| v * v).sum::<f64>() / d1.len() as f64).sqrt();
            eprintln!(
                "FRA class {class}: D1 standard deviation {:.2} mm",
                sd * 1e3
            );
            assert!(sd < last, "class {class}");
            last = sd;
            if class == 6 {
                // Measured 1.42 mm (EN 13848's quality levels for main
                // lines sit at about 1-2 mm); the bar is half and twice it.
                measured::record("fra6_sd_d1", format!("{:.2} mm", sd * 1e3));
                assert!((0.7e-3..2.8e-3).contains(&sd), "{sd}");
            }
        }
        assert!(GeometrySpec {
            class: 7,
            ..GeometrySpec::default()
        }
        .generate()
        .is_err());
    }
}
