//! The profile of a recorded pass (`driveby estimate`, the wheel's
//! `estimate`), on a uniform grid along the line, with its standard
//! deviation and a summary. Runs the core's estimators in-process (no FMU):
//! the joint smoother (one profile under both axles: a road's, or a
//! track's loaded profile at the axles' mean load) or, on a track asked
//! for, the per-axle smoother (each wheel's own loaded profile), all with
//! sensor-bias states; or the paper's direct method.

use std::path::{Path, PathBuf};

use driveby_core::estimate::inverse::estimate_profile;
use driveby_core::estimate::kalman::{
    bias_uncertainty, smooth_profile_pass, smooth_rigid_pass_reporting, BiasPrior, BiasUncertainty,
    KalmanParams, RigidFilter, RigidOptions, Start, RIGID_NOISE_FLOOR,
};
use driveby_core::profile::geometry::fra_random_walk_gd;
use driveby_core::signal::band::{band_pass, observable, rms, BAND, OBSERVABLE_CUT};
use driveby_core::HalfCarParams;
use serde::{Deserialize, Serialize};

use crate::progress::Progress;
use crate::recorded::{Pass, Stop, Timing};
use crate::Error;

/// Which estimator calculates the profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The paper's direct inverse (γ = ½): exact without noise, unbounded with it.
    Direct,
    /// Kalman filter and RTS smoother.
    Kalman,
    /// The direct inverse with numerical damping (γ = --damped-gamma).
    Damped,
}

/// Newmark γ and initial profile of the Kalman estimation, in the FMU and in
/// the offline smoothers alike: the paper's γ, and a filter that does not
/// know where the profile starts (its prior has mean 0).
pub const KALMAN_GAMMA: f64 = 0.5;
/// See [`KALMAN_GAMMA`].
pub const KALMAN_Y_START: [f64; 2] = [0.0; 2];

/// A road's profile prior (ISO 8608 class A), m³.
pub const ROAD_PRIOR: f64 = 8e-6;
/// A recorded track pass's profile prior, m³: its loaded profile is the
/// rail's geometry plus its deflection, and every real line has geometry.
/// The FRA class 6 spectrum (the best main line) falls as n⁻⁴ beyond 0.13
/// cycle/m; its n⁻²-equivalent G_d(n0) is 2.3e-7 m³ at 1 cycle/m, where
/// the 1–30 m band is hardest. Measured on class 6 rides (one profile
/// under both axles; the rides of `driveby/tests/recorded.rs`): band error
/// 1.0 % at 3e-7 against 1.6 % at 3e-8 and 1.1 % at 8e-6, and the soft zone located on
/// 8/8 draws with no false zone (`tests/stiffness.rs`; 6/8 and 2 false
/// zones at 8e-6).
pub const TRACK_PRIOR: f64 = 3e-7;
/// Each wheel's own profile's prior on a track (`--per-wheel`), m³: the
/// per-wheel smoother has no second axle's look at the same rail to pin it,
/// and follows geometry better with a rougher prior (class 6 zones located
/// on 5/8 draws either way, but one false zone and a geometry D1 error of
/// 3.3 % at 3e-7 against none and 2.0 % at 8e-6).
pub const PER_WHEEL_PRIOR: f64 = 8e-6;
/// The coach's profile prior, m³: FRA class 6's long-wave asymptote as a
/// random walk ([`fra_random_walk_gd`], 1.35e-5). Each wheel's surface is
/// its own walk in the coach's smoother, and, as the per-wheel half-car's,
/// wants a broad prior: on the class 6 ride cut out with a stop
/// (`tests/coach.rs`) the bogies' set gave 0.32 % at it, 0.36 % at 1e-6
/// and 0.63 % at the half-car's 3e-7.
pub fn coach_prior() -> f64 {
    fra_random_walk_gd(6, 0.1)
}
/// The simulated cases' track prior, m³: the paper's flat rail, whose
/// loaded profile is only the static deflection, the sleeper ripple and
/// any soft zone.
pub const FLAT_RAIL_PRIOR: f64 = 3e-8;

/// Which surface the vehicle rode: the Table 1 preset and the profile model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Surface {
    /// A rigid road: both axles ride one profile.
    Road,
    /// A railway track: the loaded profile (geometry plus the rail's
    /// deflection), one under both axles unless each wheel's own is asked
    /// for (--per-wheel).
    Track,
    /// A railway track under the Manchester Benchmark bogie coach (or the
    /// vehicle file given): the loaded profile from whichever of its
    /// sensors the pass has ([`crate::described`]).
    Coach,
}

impl Surface {
    /// The Table 1 column.
    pub fn preset(self) -> HalfCarParams {
        match self {
            Surface::Road => HalfCarParams::ROAD,
            // The coach is its description, not Table 1: the half-car's
            // track column stands in where a half-car is asked for.
            Surface::Track | Surface::Coach => HalfCarParams::TRACK,
        }
    }

    /// The profile prior's G_d(n0) when none is asked for, m³.
    pub fn prior(self, per_wheel: bool) -> f64 {
        match (self, per_wheel) {
            (Surface::Road, _) => ROAD_PRIOR,
            (Surface::Track, false) => TRACK_PRIOR,
            (Surface::Track, true) => PER_WHEEL_PRIOR,
            (Surface::Coach, _) => coach_prior(),
        }
    }

    /// The Kalman smoothers' entry prior when none is asked for, on either
    /// surface: rest or the car's stationary response to the profile
    /// prior, whichever the first 2 s make the more likely; right whether
    /// the recorder started at a standstill or while driving (a pass cut
    /// out of a ride over a real road: 17.7 % band error at rest, 0.55 %
    /// with it; from rest 0.37 → 0.40 %, `tests/real_road.rs`). The
    /// per-wheel smoother takes it as rest: with its bias states a free
    /// entry trades the gyroscope's bias against the start at varying
    /// speed (measured 3.1 → 9.8 % on the road case).
    pub fn default_start(self) -> Start {
        Start::Detect
    }
}

/// How a recorded pass enters its first sample (`--start`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum EntryStart {
    /// At rest in static equilibrium: the recorder started at a standstill.
    Rest,
    /// Moving, with a broad prior on the entry state.
    Moving,
    /// The car's stationary response to the profile prior: either.
    Stationary,
    /// Rest or stationary, whichever makes the first 2 s the more likely.
    Detect,
}

impl From<EntryStart> for Start {
    fn from(e: EntryStart) -> Self {
        match e {
            EntryStart::Rest => Start::Rest,
            EntryStart::Moving => Start::Moving,
            EntryStart::Stationary => Start::Stationary,
            EntryStart::Detect => Start::Detect,
        }
    }
}

/// The estimation of a recorded pass.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct EstimateOptions {
    /// Road or track.
    pub surface: Surface,
    /// The vehicle (the preset with any overrides).
    #[serde(skip)]
    pub params: HalfCarParams,
    /// Estimator.
    pub method: Method,
    /// Noise standard deviations, m/s² and rad/s (None: estimated from the data).
    pub noise_acc: Option<f64>,
    /// See `noise_acc`.
    pub noise_pitch_rate: Option<f64>,
    /// G_d(n0) of the profile prior, m³ (None: the surface's).
    pub prior_gd_n0: Option<f64>,
    /// The sensor biases the Kalman smoothers model.
    pub bias: BiasPrior,
    /// Spacing of the output grid, m.
    pub grid: f64,
    /// γ of the damped direct method.
    pub damped_gamma: f64,
    /// How the vehicle enters the pass, for the Kalman smoothers' prior
    /// ([`Surface::default_start`] unless asked).
    pub start: Start,
    /// The direct methods' profile at the start (a recorded pass does not
    /// know it: 0; a simulated one may give the truth).
    pub direct_y_start: (f64, f64),
    /// Whether the Kalman smoothers compute y_std (`--no-std` turns it
    /// off): the joint road smoother's variance costs 10–20× its profile
    /// at constant speed.
    pub with_std: bool,
    /// Where the accelerometer sits, m from the centre of gravity towards
    /// the front axle (`--sensor-offset`): the Kalman smoothers' model
    /// reads ü_s + e θ̈_s.
    pub sensor_offset: f64,
    /// On a track, each wheel's own loaded profile (the per-axle
    /// smoother, `--per-wheel`) instead of one under both axles at their
    /// mean load (the joint smoother, as on a road: the default). The
    /// joint one holds through braking, stops and passes cut out of rides
    /// (class 6 rides 0.7–1.0 % band error, where each wheel's own takes
    /// 3.4–9.2 %), and is the quieter input to `stiffness` on a smooth line
    /// (the axles' loaded profiles then differ by 1e-5 m rms); on a rough
    /// one the dynamic loads part them (3–6e-5 m on FRA classes 5–4) and
    /// each wheel's own does better there, at constant speed.
    pub per_wheel: bool,
    /// A progress bar on a terminal's stderr for a pass that takes more
    /// than a second (not with `--quiet`, nor when stderr is piped).
    #[serde(skip)]
    pub progress: bool,
}

/// The default spacing of the output grid, m (`--grid`).
pub const DEFAULT_GRID: f64 = 0.02;
/// The default γ of the damped direct method (`--damped-gamma`).
pub const DEFAULT_DAMPED_GAMMA: f64 = 0.6;
/// The default sensor-bias prior: constant biases of 0.1 m/s² and 1e-3
/// rad/s standard deviation, no random walk (`--bias-*`).
pub const DEFAULT_BIAS: BiasPrior = BiasPrior {
    acc_std: 0.1,
    pitch_rate_std: 1e-3,
    acc_walk: 0.0,
    pitch_rate_walk: 0.0,
};

impl EstimateOptions {
    /// `driveby estimate`'s defaults on `surface`: its preset vehicle, the
    /// Kalman smoother, noise from the data, the surface's prior, the
    /// default bias prior and grid, the surface's entry prior.
    pub fn defaults(surface: Surface) -> Self {
        Self {
            surface,
            params: surface.preset(),
            method: Method::Kalman,
            noise_acc: None,
            noise_pitch_rate: None,
            prior_gd_n0: None,
            bias: DEFAULT_BIAS,
            grid: DEFAULT_GRID,
            damped_gamma: DEFAULT_DAMPED_GAMMA,
            start: surface.default_start(),
            sensor_offset: 0.0,
            direct_y_start: (0.0, 0.0),
            with_std: true,
            per_wheel: false,
            progress: false,
        }
    }
}

/// What a user chooses for an estimate, by name: the one options type the
/// CLI's flags (`driveby estimate`, `batch`, `survey`) and the wheel's
/// keyword arguments both fill; [`EstimateSettings::options`] resolves
/// the defaults that depend on other choices (the entry prior) once for
/// both. Its serde form (a table of these names) is the same.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EstimateSettings {
    /// The surface ridden, and so the Table 1 preset.
    pub vehicle: Surface,
    /// The estimator.
    pub method: Method,
    /// The bounce acceleration's noise, m/s² (None: from the data).
    pub noise_acc: Option<f64>,
    /// The pitch rate's noise, rad/s (None: from the data).
    pub noise_pitch_rate: Option<f64>,
    /// G_d(n0) of the profile prior, m³ (None: the surface's).
    pub prior_gd: Option<f64>,
    /// The sensor biases the Kalman smoothers model.
    pub bias: BiasPrior,
    /// Spacing of the output grid, m.
    pub grid: f64,
    /// γ of the damped direct method.
    pub damped_gamma: f64,
    /// How the pass enters its first sample (None: the surface's default).
    pub start: Option<EntryStart>,
    /// The same as `start = moving` (`start` wins when both are given).
    pub moving_start: bool,
    /// Where the accelerometer sits, m from the centre of gravity towards
    /// the front axle.
    pub sensor_offset: f64,
    /// Whether the Kalman smoothers compute y_std.
    pub with_std: bool,
    /// On a track, each wheel's own loaded profile.
    pub per_wheel: bool,
}

impl Default for EstimateSettings {
    fn default() -> Self {
        let o = EstimateOptions::defaults(Surface::Road);
        Self {
            vehicle: Surface::Road,
            method: o.method,
            noise_acc: None,
            noise_pitch_rate: None,
            prior_gd: None,
            bias: o.bias,
            grid: o.grid,
            damped_gamma: o.damped_gamma,
            start: None,
            moving_start: false,
            sensor_offset: 0.0,
            with_std: true,
            per_wheel: false,
        }
    }
}

impl EstimateSettings {
    /// The estimate's options for the vehicle `params` (the preset with
    /// any overrides); `progress` draws a pass's bar.
    pub fn options(&self, params: HalfCarParams, progress: bool) -> EstimateOptions {
        EstimateOptions {
            surface: self.vehicle,
            params,
            method: self.method,
            noise_acc: self.noise_acc,
            noise_pitch_rate: self.noise_pitch_rate,
            prior_gd_n0: self.prior_gd,
            bias: self.bias,
            grid: self.grid,
            damped_gamma: self.damped_gamma,
            direct_y_start: (0.0, 0.0),
            start: match (self.start, self.moving_start) {
                (Some(s), _) => s.into(),
                (None, true) => Start::Moving,
                (None, false) => self.vehicle.default_start(),
            },
            with_std: self.with_std,
            per_wheel: self.per_wheel,
            sensor_offset: self.sensor_offset,
            progress,
        }
    }
}

/// One of `names` by its name, or the error "`what` must be …".
fn named<T: Copy>(what: &str, text: &str, names: &[(&str, T)]) -> Result<T, Error> {
    names
        .iter()
        .find(|(n, _)| *n == text)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let quoted: Vec<String> = names.iter().map(|(n, _)| format!("{n:?}")).collect();
            let (last, rest) = quoted.split_last().expect("names are given");
            Error::Input(format!(
                "{what} must be {} or {last}, got {text:?}",
                rest.join(", ")
            ))
        })
}

impl std::str::FromStr for Surface {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        named(
            "vehicle",
            s,
            &[
                ("road", Surface::Road),
                ("track", Surface::Track),
                ("coach", Surface::Coach),
            ],
        )
    }
}

impl std::str::FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        named(
            "method",
            s,
            &[
                ("kalman", Method::Kalman),
                ("direct", Method::Direct),
                ("damped", Method::Damped),
            ],
        )
    }
}

impl std::str::FromStr for EntryStart {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        named(
            "start",
            s,
            &[
                ("rest", EntryStart::Rest),
                ("moving", EntryStart::Moving),
                ("stationary", EntryStart::Stationary),
                ("detect", EntryStart::Detect),
            ],
        )
    }
}

/// Where a noise level came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// `--noise-acc` / `--noise-pitch-rate`.
    Given,
    /// From the data: the median absolute second difference (white noise
    /// of std σ has second differences of std √6 σ; the signal's own at the
    /// sample rate are far smaller).
    EstimatedFromTheData,
}

/// The JSON summary of an estimated pass.
#[derive(Debug, Clone, Serialize)]
pub struct EstimateSummary {
    /// The pass file.
    pub input: PathBuf,
    /// Samples.
    pub samples: usize,
    /// Sample period, s.
    pub dt_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Front-axle start and end, m.
    pub x_front_m: (f64, f64),
    /// Whether positions were integrated from the speed column.
    pub position_from_speed: bool,
    /// What the reader did to the logger's samples (resampling onto a
    /// uniform grid, missing samples, fixes interpolated between).
    pub timing: Timing,
    /// Where the vehicle stood (the profile under it is not updated while
    /// it stands; the ride goes on).
    pub stops: Vec<Stop>,
    /// Speed range and mean, m/s.
    pub speed_min_max_mean: (f64, f64, f64),
    /// The options.
    pub options: EstimateOptions,
    /// Noise used, m/s², and its source.
    pub noise_acc: (f64, Source),
    /// Noise used, rad/s, and its source.
    pub noise_pitch_rate: (f64, Source),
    /// The biases the joint road smoother found (accelerometer m/s², gyroscope rad/s).
    pub bias_estimate: Option<(f64, f64)>,
    /// How well the pass tells them (with y_std and bias states): each
    /// bias with its standard deviation, the smoother's own part, what a
    /// vertical curve of the line would move it by, and whether this pass
    /// separates it from one (at constant speed it cannot; a stop or a
    /// change of speed can).
    pub bias_uncertainty: Option<BiasUncertainty>,
    /// The joint road smoother's filter: "invariant (rank α)" at constant
    /// speed (O(n α) a sample), "covariance" otherwise (O(n²)).
    pub joint_filter: Option<String>,
    /// The Kalman smoothers' entry prior as used ("rest", "stationary",
    /// "moving"; with `--start detect`, its choice). None for the direct
    /// methods.
    pub entry: Option<Start>,
    /// The output grid's first and last x, m, and its points.
    pub grid_m: (f64, f64, usize),
    /// RMS of the estimated profile in the 1–30 m band (front axle, and
    /// rear where there is one), m.
    pub band_rms_m: Vec<f64>,
    /// What y_std means.
    pub y_std_note: &'static str,
    /// The CSV's `y_hp`: the profile without its waves longer than this,
    /// m ([`OBSERVABLE_CUT`]), nor its parabola.
    pub high_pass_m: f64,
    /// A ride longer than [`crate::ride::SECTION_ROWS`] samples: its
    /// sections (each estimated as a pass of its own and joined); absent
    /// for a pass estimated whole.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sections: Option<Vec<crate::ride::Section>>,
    /// A described vehicle's pass (`--vehicle coach`): the vehicle, the
    /// sensors it used and their noise; absent for the half-car.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<crate::described::DescribedVehicle>,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

/// What y_std means, in the summary.
pub const Y_STD_NOTE: &str = "posterior standard deviation of the profile itself: it includes the unobservable level (the prior's 1 cm), so it is far above the error within the 1-30 m band";

/// The estimate on the output grid.
#[derive(Debug, Clone)]
pub struct Estimated {
    /// Grid, m.
    pub x: Vec<f64>,
    /// Profile, m.
    pub y: Vec<f64>,
    /// Its standard deviation, m (None for the direct methods).
    pub y_std: Option<Vec<f64>>,
    /// The rear axle's profile at the same x, where the rear axle passed (per-axle estimators).
    pub y_2: Option<Vec<Option<f64>>>,
    /// The summary.
    pub summary: EstimateSummary,
}

/// The std σ of white noise on `signal`, from its second differences
/// (robust: the median absolute value, 0.6745 σ for a normal variable).
pub fn noise_from_data(signal: &[f64]) -> f64 {
    let mut d: Vec<f64> = signal
        .windows(3)
        .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
        .collect();
    if d.is_empty() {
        return 0.0;
    }
    let mid = d.len() / 2;
    let (_, median, _) = d.select_nth_unstable_by(mid, |a, b| a.total_cmp(b));
    *median / 0.6745 / 6f64.sqrt()
}

/// Linear interpolation of (xs, ys) at x; None outside [xs₀, xs_last]
/// beyond the grid's own tolerance ([`grid`] may place its end points up
/// to 1e-9 of a step outside: positions integrated from a speed column
/// land a round-off short of the grid point).
pub(crate) fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> Option<f64> {
    let n = xs.len();
    if n == 0 {
        return None;
    }
    let tol = 1e-9 * (xs[n - 1] - xs[0]).abs().max(1.0);
    if x < xs[0] - tol || x > xs[n - 1] + tol {
        return None;
    }
    let x = x.clamp(xs[0], xs[n - 1]);
    let i = xs.partition_point(|&v| v <= x).clamp(1, n - 1);
    let (x0, x1) = (xs[i - 1], xs[i]);
    let s = if x1 > x0 { (x - x0) / (x1 - x0) } else { 0.0 };
    Some(ys[i - 1] + s * (ys[i] - ys[i - 1]))
}

/// The grid of spacing `dx` inside [a, b].
pub(crate) fn grid(a: f64, b: f64, dx: f64) -> Vec<f64> {
    let first = (a / dx - 1e-9).ceil() as i64;
    let last = (b / dx + 1e-9).floor() as i64;
    (first..=last).map(|i| i as f64 * dx).collect()
}

/// The output grid's rule: > 0 and at most half the band's shortest wave.
pub(crate) fn check_grid(o: &EstimateOptions) -> Result<(), Error> {
    if !(o.grid.is_finite() && o.grid > 0.0 && 2.0 * o.grid <= BAND.0) {
        return Err(Error::Setting {
            name: "grid",
            message: format!(
                "must be > 0 and at most {} m (half the band's shortest wave), got {}",
                BAND.0 / 2.0,
                o.grid
            ),
        });
    }
    Ok(())
}

/// A sensor's noise: the one given (`name` in the settings: finite and
/// > 0), or [`noise_from_data`] on `signal`, at least `floor`.
pub(crate) fn noise_level(
    given: Option<f64>,
    name: &'static str,
    signal: &[f64],
    floor: f64,
) -> Result<(f64, Source), Error> {
    match given {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(Error::Setting {
            name,
            message: format!("must be finite and > 0, got {x}"),
        }),
        Some(x) => Ok((x, Source::Given)),
        None => Ok((
            noise_from_data(signal).max(floor),
            Source::EstimatedFromTheData,
        )),
    }
}

/// Estimates the profile of `pass` (read from `input`).
pub fn estimate(pass: &Pass, input: &Path, o: &EstimateOptions) -> Result<Estimated, Error> {
    check_grid(o)?;
    if o.surface == Surface::Coach {
        return Err(Error::Setting {
            name: "vehicle",
            message: "coach: a coach's pass is estimated from its file, which names its sensors' columns (crate::described), not from a half-car's two".into(),
        });
    }
    if o.per_wheel && o.surface != Surface::Track {
        return Err(Error::Setting {
            name: "per_wheel",
            message: "is for a track under the half-car: a road's axles ride one profile, and a coach's wheels are each its own already".into(),
        });
    }
    let noise = noise_level;
    let noise_acc = noise(o.noise_acc, "noise_acc", &pass.acc_s, RIGID_NOISE_FLOOR.0)?;
    let noise_rate = noise(
        o.noise_pitch_rate,
        "noise_pitch_rate",
        &pass.pitch_rate,
        RIGID_NOISE_FLOOR.1,
    )?;
    o.bias
        .validate()
        .map_err(|e| Error::Input(format!("bias prior: {e}")))?;
    let n = pass.t.len();
    let mean_speed = (pass.x_front[n - 1] - pass.x_front[0]) / (pass.t[n - 1] - pass.t[0]);
    let kalman = KalmanParams {
        noise_acc: noise_acc.0,
        noise_pitch_rate: noise_rate.0,
        prior_gd_n0: o.prior_gd_n0.unwrap_or(o.surface.prior(o.per_wheel)),
        speed: mean_speed,
        bias: o.bias,
        start: o.start,
        sensor_offset: o.sensor_offset,
        ..KalmanParams::default()
    };
    let wheelbase = o.params.wheelbase();
    // Missing samples are filled by interpolation: honest while the gap is
    // shorter than the wheelbase's travel (the rear axle then still reads
    // the profile the front one recorded around it).
    if let Some(g) = pass.timing.gaps.iter().find(|g| g.travel_m >= wheelbase) {
        return Err(Error::Input(format!(
            "{}: sample {} (from 0): {} samples missing at {:.3} s, {:.2} m of travel: more than the wheelbase ({wheelbase:.2} m) cannot be filled honestly; split the pass there",
            input.display(),
            g.row,
            g.missing,
            g.t_s,
            g.travel_m
        )));
    }
    let fail = |what: &str| {
        let what = what.to_string();
        move |e: String| Error::Input(format!("{}: {what}: {e}", input.display()))
    };
    let x = grid(pass.x_front[0], pass.x_front[n - 1], o.grid);
    if x.len() < 8 {
        return Err(Error::Input(format!(
            "{}: the pass covers {:.3} m: too short for a profile on a {} m grid",
            input.display(),
            pass.x_front[n - 1] - pass.x_front[0],
            o.grid
        )));
    }
    let on_grid = |xs: &[f64], ys: &[f64]| -> Vec<f64> {
        x.iter()
            .map(|&x| interpolate(xs, ys, x).unwrap_or(f64::NAN))
            .collect()
    };
    let rear_x: Vec<f64> = pass.x_front.iter().map(|x| x - wheelbase).collect();
    let rear_on_grid = |ys: &[f64]| -> Vec<Option<f64>> {
        x.iter().map(|&x| interpolate(&rear_x, ys, x)).collect()
    };
    let mut joint_filter = None;
    let mut bias_found = None;
    // The Kalman smoothers' entry prior as used (Detect says its choice).
    let mut entry = (o.method == Method::Kalman).then_some(match o.start {
        Start::Detect => Start::Rest,
        s => s,
    });
    let one_profile = o.surface == Surface::Road || !o.per_wheel;
    let (y, y_std, y_2, bias) = match (o.method, one_profile) {
        (Method::Kalman, true) => {
            let rp = pass.rigid();
            let options = RigidOptions {
                with_std: o.with_std,
                ..RigidOptions::default()
            };
            let mut bar = Progress::with_template(
                1000,
                o.progress,
                "estimate",
                "{msg} [{bar:40}] {percent} % ({eta})",
            );
            let p = smooth_rigid_pass_reporting(
                o.params,
                KALMAN_GAMMA,
                kalman,
                &rp,
                KALMAN_Y_START[0],
                options,
                &mut |f| bar.set((f * 1000.0) as usize),
            )
            .map_err(|e| fail("kalman rigid-road smoother")(e.to_string()))?;
            bar.finish();
            bias_found = bias_uncertainty(o.params, KALMAN_GAMMA, kalman, &rp, &p)
                .map_err(|e| fail("bias uncertainty")(e.to_string()))?;
            entry = Some(p.start);
            joint_filter = Some(match p.filter {
                RigidFilter::Invariant { rank } => format!("invariant (rank {rank})"),
                RigidFilter::Covariance => "covariance".to_string(),
            });
            (
                on_grid(&p.x, &p.y),
                o.with_std.then(|| on_grid(&p.x, &p.y_std)),
                None,
                Some(p.bias),
            )
        }
        (Method::Kalman, false) => {
            let y0 = (KALMAN_Y_START[0], KALMAN_Y_START[1]);
            let s = smooth_profile_pass(
                o.params,
                KALMAN_GAMMA,
                kalman,
                &pass.t,
                &pass.x_front,
                &pass.acc_s,
                &pass.pitch_rate,
                y0,
                o.with_std,
            )
            .map_err(|e| fail("kalman smoother")(e.to_string()))?;
            let y1: Vec<f64> = s.iter().map(|s| s.smoothed.0).collect();
            let y2: Vec<f64> = s.iter().map(|s| s.smoothed.1).collect();
            let sd: Option<Vec<f64>> = s.iter().map(|s| s.smoothed_std.map(|sd| sd.0)).collect();
            (
                on_grid(&pass.x_front, &y1),
                sd.map(|sd| on_grid(&pass.x_front, &sd)),
                Some(rear_on_grid(&y2)),
                None,
            )
        }
        (Method::Direct | Method::Damped, _) => {
            let gamma = if o.method == Method::Damped {
                o.damped_gamma
            } else {
                0.5
            };
            let e = estimate_profile(
                o.params,
                gamma,
                &pass.t,
                &pass.acc_s,
                &pass.pitch_rate,
                o.direct_y_start,
            )
            .map_err(|e| fail("direct method")(e.to_string()))?;
            let y1: Vec<f64> = e.iter().map(|p| p.0).collect();
            let y2: Vec<f64> = e.iter().map(|p| p.1).collect();
            (
                on_grid(&pass.x_front, &y1),
                None,
                Some(rear_on_grid(&y2)),
                None,
            )
        }
    };
    if !y.iter().all(|v| v.is_finite()) {
        return Err(Error::Input(format!(
            "{}: the estimate is not finite: the samples are out of any physical range",
            input.display()
        )));
    }
    let band = |ys: &[f64]| {
        band_pass(ys, o.grid, BAND.0, BAND.1)
            .map(|b| rms(&b))
            .unwrap_or(f64::NAN)
    };
    let mut band_rms = vec![band(&y)];
    if let Some(y2) = &y_2 {
        let covered: Vec<f64> = y2.iter().flatten().copied().collect();
        if covered.len() >= 8 && BAND.1 < covered.len() as f64 * o.grid {
            band_rms.push(band(&covered));
        }
    }
    let speeds = &pass.speed;
    let summary = EstimateSummary {
        input: input.to_path_buf(),
        samples: n,
        dt_s: pass.dt,
        duration_s: pass.t[n - 1] - pass.t[0],
        x_front_m: (pass.x_front[0], pass.x_front[n - 1]),
        position_from_speed: pass.position_from_speed,
        timing: pass.timing.clone(),
        stops: pass.stops(),
        speed_min_max_mean: (
            speeds.iter().copied().fold(f64::MAX, f64::min),
            speeds.iter().copied().fold(f64::MIN, f64::max),
            mean_speed,
        ),
        options: *o,
        noise_acc,
        noise_pitch_rate: noise_rate,
        bias_estimate: bias,
        bias_uncertainty: bias_found,
        joint_filter,
        entry,
        grid_m: (x[0], x[x.len() - 1], x.len()),
        band_rms_m: band_rms,
        high_pass_m: OBSERVABLE_CUT,
        y_std_note: Y_STD_NOTE,
        sections: None,
        vehicle: None,
        outputs: Vec::new(),
    };
    Ok(Estimated {
        x,
        y,
        y_std,
        y_2,
        summary,
    })
}

/// The profile's observable part ([`observable`] below
/// [`OBSERVABLE_CUT`]): the CSV's `y_hp`, the wheel's, the figure's top
/// panel.
pub fn observable_part(e: &Estimated) -> Vec<f64> {
    observable(&e.y, e.summary.options.grid, OBSERVABLE_CUT).unwrap_or_else(|_| e.y.clone())
}

/// The profile CSV's text: x, y, y_std[, y_2], y_hp (`<stem>.profile.csv`).
pub fn profile_csv(e: &Estimated) -> String {
    use std::fmt::Write as _;
    let y_hp = observable_part(e);
    let mut s = String::from("x,y,y_std");
    if e.y_2.is_some() {
        s += ",y_2";
    }
    s += ",y_hp\n";
    for i in 0..e.x.len() {
        let _ = write!(s, "{},{}", e.x[i], e.y[i]);
        let _ = match &e.y_std {
            Some(sd) => write!(s, ",{}", sd[i]),
            None => write!(s, ","),
        };
        if let Some(y2) = &e.y_2 {
            let _ = match y2[i] {
                Some(v) => write!(s, ",{v}"),
                None => write!(s, ","),
            };
        }
        let _ = write!(s, ",{}", y_hp[i]);
        s += "\n";
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_resolve_the_entry_and_parse_by_name() {
        let s = EstimateSettings::default();
        assert_eq!(s.options(HalfCarParams::ROAD, false).start, Start::Detect);
        let moving = EstimateSettings {
            moving_start: true,
            ..s.clone()
        };
        assert_eq!(
            moving.options(HalfCarParams::ROAD, false).start,
            Start::Moving
        );
        let both = EstimateSettings {
            start: Some(EntryStart::Rest),
            ..moving
        };
        assert_eq!(both.options(HalfCarParams::ROAD, false).start, Start::Rest);
        assert_eq!("track".parse::<Surface>().unwrap(), Surface::Track);
        let e = "bus".parse::<Surface>().unwrap_err().to_string();
        assert_eq!(
            e,
            r#"vehicle must be "road", "track" or "coach", got "bus""#
        );
        let e = "x".parse::<EntryStart>().unwrap_err().to_string();
        assert!(e.contains(r#""stationary" or "detect""#), "{e}");
        // The serde form: a table of the same names, unknown ones refused.
        let t: EstimateSettings =
            serde_json::from_str(r#"{"vehicle": "track", "per_wheel": true}"#).unwrap();
        assert!(t.per_wheel && t.vehicle == Surface::Track && t.method == Method::Kalman);
        assert!(serde_json::from_str::<EstimateSettings>(r#"{"speed": 3}"#).is_err());
    }

    #[test]
    fn a_refused_setting_is_named_by_its_field() {
        use crate::recorded::Placement;
        let n = 400;
        let t: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
        let pass = Pass::from_columns(
            t,
            vec![0.0; n],
            vec![0.0; n],
            Placement::Speed(vec![20.0; n], 0.0),
        )
        .unwrap();
        let fields = serde_json::to_value(EstimateSettings::default()).unwrap();
        for (settings, field) in [
            (
                EstimateSettings {
                    grid: 0.0,
                    ..Default::default()
                },
                "grid",
            ),
            (
                EstimateSettings {
                    per_wheel: true,
                    ..Default::default()
                },
                "per_wheel",
            ),
            (
                EstimateSettings {
                    noise_acc: Some(-1.0),
                    ..Default::default()
                },
                "noise_acc",
            ),
            (
                EstimateSettings {
                    noise_pitch_rate: Some(f64::NAN),
                    ..Default::default()
                },
                "noise_pitch_rate",
            ),
        ] {
            let o = settings.options(HalfCarParams::ROAD, false);
            match estimate(&pass, Path::new("pass.csv"), &o) {
                Err(Error::Setting { name, message }) => {
                    assert_eq!(name, field, "{message}");
                    // The name is a field the front ends fill, and the
                    // message does not speak any front end's words.
                    assert!(fields.get(name).is_some(), "{name}");
                    assert!(!message.contains("--"), "{message}");
                }
                other => panic!("{field}: {other:?}"),
            }
        }
    }

    #[test]
    fn noise_from_the_data_finds_white_noise() {
        let n = driveby_core::numerics::random::white_noise(3, 0.01, 20_000);
        let smooth: Vec<f64> = (0..20_000).map(|k| (k as f64 * 1e-3).sin()).collect();
        let s: Vec<f64> = smooth.iter().zip(&n).map(|(a, b)| a + b).collect();
        let est = noise_from_data(&s);
        assert!((est / 0.01 - 1.0).abs() < 0.03, "{est}");
    }

    #[test]
    fn grid_and_interpolation() {
        assert_eq!(grid(0.01, 0.1, 0.02).len(), 5);
        assert_eq!(interpolate(&[0.0, 1.0], &[0.0, 2.0], 0.25), Some(0.5));
        assert_eq!(interpolate(&[0.0, 1.0], &[0.0, 2.0], 1.5), None);
    }
}
