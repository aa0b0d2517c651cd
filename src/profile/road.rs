//! Surface profiles (section 2.2): ISO 8608 random roads and measured
//! profiles, behind one [`Profile`] type evaluated at any x by linear
//! interpolation.
//!
//! The random road is the standard random-phase sum of cosines,
//! y(x) = Σ √(2 G_d(n_k) Δn) cos(2π n_k x + φ_k), G_d(n) = G_d(n0)(n/n0)^−w,
//! with Δn = 1/length so the components are periodic over the profile, then
//! the moving-average tyre-patch filter. The phases come from SplitMix64, a
//! fixed and documented generator, so a seed gives the same road on every
//! platform and in every future version of this crate.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::numerics::random::{white_noise, SplitMix64};

/// Errors of profile generation, parsing and evaluation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProfileError {
    /// A road parameter broke its rule.
    #[error("road parameter {0}")]
    Parameter(Invalid),
    /// A CSV line whose fields are not two numbers.
    #[error("profile line {line}: expected two numbers `x, y`, got {text:?}")]
    NotNumeric {
        /// 1-based line number.
        line: usize,
        /// The line's text.
        text: String,
    },
    /// x does not increase strictly.
    #[error("profile line {line}: x = {x} does not increase (previous x = {previous})")]
    NotIncreasing {
        /// 1-based line number.
        line: usize,
        /// This line's x.
        x: f64,
        /// The previous x.
        previous: f64,
    },
    /// Fewer than two points.
    #[error("a profile needs at least 2 points, got {0}")]
    TooShort(usize),
    /// The file could not be read.
    #[error("cannot read profile file {path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// The reason.
        message: String,
    },
    /// Evaluation outside [x_first, x_last].
    #[error("position {x} m is outside the profile [{start}, {end}] m")]
    OutOfRange {
        /// The position asked for.
        x: f64,
        /// First x of the profile.
        start: f64,
        /// Last x of the profile.
        end: f64,
    },
}

/// A profile y(x), strictly increasing x, linear between points.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    x: Vec<f64>,
    y: Vec<f64>,
    // Uniform grids (generated roads) are looked up in O(1).
    uniform_dx: Option<f64>,
}

impl Profile {
    /// A profile from points; x must increase strictly, y be finite.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, ProfileError> {
        if x.len() != y.len() || x.len() < 2 {
            return Err(ProfileError::TooShort(x.len().min(y.len())));
        }
        for k in 0..x.len() {
            if !(x[k].is_finite() && y[k].is_finite()) {
                return Err(ProfileError::NotNumeric {
                    line: k + 1,
                    text: format!("{}, {}", x[k], y[k]),
                });
            }
            if k > 0 && x[k] <= x[k - 1] {
                return Err(ProfileError::NotIncreasing {
                    line: k + 1,
                    x: x[k],
                    previous: x[k - 1],
                });
            }
        }
        let n = x.len();
        let dx = (x[n - 1] - x[0]) / (n - 1) as f64;
        let uniform = x
            .iter()
            .enumerate()
            .all(|(k, xk)| (xk - (x[0] + k as f64 * dx)).abs() <= 1e-9 * dx.max(1.0));
        Ok(Self {
            x,
            y,
            uniform_dx: uniform.then_some(dx),
        })
    }

    /// Parses `x, y` lines (comma, semicolon, tab or space separated).
    /// Blank lines and lines starting with `#` are skipped; the first other
    /// line may be a header if none of its fields is a number.
    pub fn from_csv_str(text: &str) -> Result<Self, ProfileError> {
        let (mut x, mut y) = (Vec::new(), Vec::new());
        let mut first = true;
        for (i, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line
                .split([',', ';', '\t', ' '])
                .map(str::trim)
                .filter(|f| !f.is_empty())
                .collect();
            let nums: Vec<Option<f64>> = fields
                .iter()
                .map(|f| f.parse::<f64>().ok().filter(|v| v.is_finite()))
                .collect();
            if first && nums.iter().all(Option::is_none) {
                first = false;
                continue;
            }
            first = false;
            match nums.as_slice() {
                [Some(a), Some(b)] => {
                    if let Some(&prev) = x.last() {
                        if *a <= prev {
                            return Err(ProfileError::NotIncreasing {
                                line: i + 1,
                                x: *a,
                                previous: prev,
                            });
                        }
                    }
                    x.push(*a);
                    y.push(*b);
                }
                _ => {
                    return Err(ProfileError::NotNumeric {
                        line: i + 1,
                        text: line.to_string(),
                    })
                }
            }
        }
        if x.len() < 2 {
            return Err(ProfileError::TooShort(x.len()));
        }
        Self::new(x, y)
    }

    /// Reads a CSV file of `x, y` lines (see [`Self::from_csv_str`]).
    pub fn from_csv_file(path: &std::path::Path) -> Result<Self, ProfileError> {
        let text = std::fs::read_to_string(path).map_err(|e| ProfileError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_csv_str(&text)
    }

    /// First and last x.
    pub fn span(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// The points' x.
    pub fn xs(&self) -> &[f64] {
        &self.x
    }

    /// The points' y.
    pub fn ys(&self) -> &[f64] {
        &self.y
    }

    /// y at `x`, linear between points; an error outside the span.
    pub fn elevation(&self, x: f64) -> Result<f64, ProfileError> {
        let (start, end) = self.span();
        if !(x >= start && x <= end) {
            return Err(ProfileError::OutOfRange { x, start, end });
        }
        let n = self.x.len();
        let k = match self.uniform_dx {
            Some(dx) => (((x - start) / dx) as usize).min(n - 2),
            None => self.x.partition_point(|&xk| xk <= x).clamp(1, n - 1) - 1,
        };
        let (x0, x1) = (self.x[k], self.x[k + 1]);
        let s = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
        Ok(self.y[k] + s * (self.y[k + 1] - self.y[k]))
    }
}

/// ISO 8608 road description. Serde names follow the FMU variable names.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoadSpec {
    /// G_d(n0), m³ (class A geometric mean: 8e-6... the paper's 'spatial mean').
    #[serde(rename = "Gd_n0")]
    pub gd_n0: f64,
    /// Reference spatial frequency n0, cycle/m.
    pub n_0: f64,
    /// Waviness w.
    pub waviness: f64,
    /// Lowest spatial frequency, cycle/m.
    pub n_min: f64,
    /// Highest spatial frequency, cycle/m.
    pub n_max: f64,
    /// Seed of the random phases.
    pub seed: u64,
    /// Length of the tyre-patch moving average, m (0: none).
    pub smoothing_length: f64,
    /// Profile length, m: the profile spans [0, length].
    pub length: f64,
    /// Grid spacing of the generated profile, m.
    pub dx: f64,
}

impl Default for RoadSpec {
    fn default() -> Self {
        Self {
            gd_n0: 8.0e-6,
            n_0: 0.1,
            waviness: 2.0,
            n_min: 0.01,
            n_max: 10.0,
            seed: 1,
            smoothing_length: 0.24,
            length: 110.0,
            dx: 0.01,
        }
    }
}

impl RoadSpec {
    /// Checks every parameter against its rule.
    pub fn validate(&self) -> Result<(), ProfileError> {
        let bad = |name, value, rule| Err(ProfileError::Parameter(Invalid { name, value, rule }));
        for (name, value) in [
            ("Gd_n0", self.gd_n0),
            ("n_0", self.n_0),
            ("n_min", self.n_min),
            ("length", self.length),
            ("dx", self.dx),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "finite and > 0");
            }
        }
        if !(self.waviness.is_finite() && (0.0..=5.0).contains(&self.waviness)) {
            return bad("waviness", self.waviness, "in [0, 5]");
        }
        if !(self.n_max.is_finite() && self.n_max > self.n_min) {
            return bad("n_max", self.n_max, "finite and > n_min");
        }
        if self.n_max * self.dx > 0.5 {
            return bad(
                "n_max",
                self.n_max,
                "below the grid's Nyquist frequency 1/(2 dx)",
            );
        }
        if !(self.smoothing_length.is_finite()
            && self.smoothing_length >= 0.0
            && self.smoothing_length < self.length)
        {
            return bad(
                "smoothing_length",
                self.smoothing_length,
                "finite, >= 0 and shorter than the profile",
            );
        }
        if self.length / self.dx > 1.0e7 {
            return bad("length", self.length, "at most 1e7 grid points long");
        }
        Ok(())
    }

    /// G_d(n), m³.
    pub fn psd(&self, n: f64) -> f64 {
        self.gd_n0 * (n / self.n_0).powf(-self.waviness)
    }

    /// The frequency step Δn = 1/length (never above n_min, so the band's
    /// low end is sampled).
    pub fn frequency_step(&self) -> f64 {
        1.0 / self.length.max(1.0 / self.n_min)
    }

    /// The unsmoothed profile on the grid 0, dx, …, length.
    pub fn generate_raw(&self) -> Result<Profile, ProfileError> {
        self.validate()?;
        sum_of_cosines(
            |n| self.psd(n),
            self.length,
            self.dx,
            (self.n_min, self.n_max),
            self.seed,
        )
    }

    /// The profile after the tyre-patch moving average.
    pub fn generate(&self) -> Result<Profile, ProfileError> {
        let raw = self.generate_raw()?;
        Ok(moving_average(&raw, self.smoothing_length))
    }
}

/// A random profile of one-sided PSD `psd(n)` (m³, n in cycle/m) on the
/// grid 0, dx, …, length: cosines at the multiples of Δn = 1/length in
/// [n_min, n_max] (Δn = n_min if the profile is shorter than one longest
/// wave), amplitude √(2 G(n) Δn), phases uniform from `seed`. The
/// periodogram of one period is G in every bin.
pub(crate) fn sum_of_cosines(
    psd: impl Fn(f64) -> f64,
    length: f64,
    dx: f64,
    (n_min, n_max): (f64, f64),
    seed: u64,
) -> Result<Profile, ProfileError> {
    let dn = 1.0 / length.max(1.0 / n_min);
    let k_min = (n_min / dn - 1e-9).ceil() as usize;
    let k_max = (n_max / dn + 1e-9).floor() as usize;
    let n_pts = (length / dx + 1e-9).floor() as usize + 1;
    let x: Vec<f64> = (0..n_pts).map(|j| j as f64 * dx).collect();
    let mut y = vec![0.0; n_pts];
    let mut rng = SplitMix64(seed);
    for k in k_min.max(1)..=k_max {
        let n = k as f64 * dn;
        let amp = (2.0 * psd(n) * dn).sqrt();
        let phase = 2.0 * std::f64::consts::PI * rng.next_f64();
        // Rotate a phasor along the grid, resynchronised every 512
        // points so round-off stays at machine precision.
        let step = 2.0 * std::f64::consts::PI * n * dx;
        let (ds, dc) = step.sin_cos();
        let mut j = 0;
        while j < n_pts {
            let (mut s, mut c) = (2.0 * std::f64::consts::PI * n * x[j] + phase).sin_cos();
            for yj in &mut y[j..(j + 512).min(n_pts)] {
                *yj += amp * c;
                (c, s) = (c * dc - s * ds, s * dc + c * ds);
            }
            j += 512;
        }
    }
    Profile::new(x, y)
}

/// Centred moving average over `window` m of a uniformly gridded profile;
/// near the ends the window is cut to the points that exist.
pub fn moving_average(profile: &Profile, window: f64) -> Profile {
    let dx = match profile.uniform_dx {
        Some(dx) if window > 0.0 => dx,
        _ => return profile.clone(),
    };
    let half = ((window / dx / 2.0) + 1e-9).round() as usize;
    let y = &profile.y;
    let n = y.len();
    let mut prefix = vec![0.0; n + 1];
    for k in 0..n {
        prefix[k + 1] = prefix[k] + y[k];
    }
    let smooth = (0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(half), (k + half + 1).min(n));
            (prefix[hi] - prefix[lo]) / (hi - lo) as f64
        })
        .collect();
    Profile {
        x: profile.x.clone(),
        y: smooth,
        uniform_dx: profile.uniform_dx,
    }
}

/// A road whose profile is a Wiener process in space, from 0 at x = 0 to
/// `length` m at spacing `dx`: the ISO 8608 road of waviness 2 at every
/// wavelength, G_d(n) = G_d(n0) (n / n0)⁻² with n0 = 0.1 cycle/m, so its
/// increments have variance 2π² n0² G_d(n0) per metre (the Kalman
/// smoothers' own prior). Cheap at any length, where a sum of cosines
/// costs its length squared (a minute for 5 km).
pub fn wiener_road(seed: u64, gd_n0: f64, dx: f64, length: f64) -> Result<Profile, ProfileError> {
    let bad = |name, value, rule| Err(ProfileError::Parameter(Invalid { name, value, rule }));
    if !(gd_n0.is_finite() && gd_n0 >= 0.0) {
        return bad("gd_n0", gd_n0, "finite and >= 0");
    }
    if !(dx.is_finite() && dx > 0.0 && length.is_finite() && length >= dx && length / dx <= 1e9) {
        return bad(
            "length",
            length,
            "at least one step dx > 0, at most 1e9 of them",
        );
    }
    let n = (length / dx).floor() as usize + 1;
    let variance = 2.0 * std::f64::consts::PI.powi(2) * 0.01 * gd_n0 * dx;
    let mut level = 0.0;
    let y = std::iter::once(0.0)
        .chain(
            white_noise(seed, variance.sqrt(), n - 1)
                .into_iter()
                .map(|w| {
                    level += w;
                    level
                }),
        )
        .collect();
    Profile::new((0..n).map(|i| i as f64 * dx).collect(), y)
}
