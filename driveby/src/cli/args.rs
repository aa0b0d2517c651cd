//! The option groups several commands share, each flattened into the
//! commands it applies to (so a command's `--help` lists only what it
//! reads, and clap refuses the rest).

use std::path::PathBuf;

use clap::Args;
use driveby::cosim::{BridgeOptions, Coupling, Options, RoadOptions, TrackOptions};
use driveby::estimation::Estimation;
use driveby::Error;
use driveby_app::estimate::Method;
use driveby_app::estimate::{
    EntryStart, EstimateOptions, EstimateSettings, Surface, DEFAULT_BIAS, DEFAULT_DAMPED_GAMMA,
    DEFAULT_GRID,
};
use driveby_app::recorded::read_speed_profile;
use driveby_app::vehicle::load_overrides;
use driveby_core::estimate::kalman::BiasPrior;
use driveby_core::track::bridge::{BridgeParams, MAX_SPANS};
use driveby_core::HalfCarParams;

/// Where the files go and what is said.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Output")]
pub struct OutputArgs {
    /// Output folder for CSV, JSON and figures.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// No progress bar and no report on stdout (the files are still written).
    #[arg(long)]
    pub quiet: bool,
}

impl OutputArgs {
    /// Prints `s` unless quiet.
    pub fn say(&self, s: impl AsRef<str>) {
        if !self.quiet {
            println!("{}", s.as_ref());
        }
    }
}

/// A simulated run through the FMUs: the vehicle, its speed and the
/// estimator the master configures.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Co-simulation")]
pub struct CosimArgs {
    /// Folder with the FMUs (HalfCar, Track, Road, Bridge, ProfileEstimator), as build_fmu.sh writes it.
    #[arg(long, env = "DRIVEBY_FMU_DIR", default_value = "target/fmu")]
    pub fmu_dir: PathBuf,
    /// Vehicle speed, m/s.
    #[arg(long, default_value_t = 20.0)]
    pub speed: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// Front-axle start position, m [road and field: the wheelbase + 1; track and damage: 20].
    #[arg(long)]
    pub x_start: Option<f64>,
    /// Front-axle end position, m [road and field: start + 100; track and damage: 110].
    #[arg(long)]
    pub x_end: Option<f64>,
    /// Table 1 overrides: a TOML or JSON file of name = value (m_s, I_s, K_s1, ...).
    #[arg(long)]
    pub vehicle_params: Option<PathBuf>,
    /// How the profile is calculated from the measured signals.
    #[arg(long, value_enum, default_value_t = Method::Direct)]
    pub method: Method,
    /// White noise added to the simulated bounce acceleration, m/s^2 (standard deviation);
    /// the Kalman estimator assumes it.
    #[arg(long, default_value_t = 0.0)]
    pub add_noise_acc: f64,
    /// White noise added to the simulated pitch rate, rad/s (standard deviation); as
    /// --add-noise-acc.
    #[arg(long, default_value_t = 0.0)]
    pub add_noise_pitch_rate: f64,
    /// Seed of the road's random phases and of the sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Lag of the estimator FMU's fixed-lag smoother, s (kalman).
    #[arg(long, default_value_t = 2.0)]
    pub lag: f64,
    /// G_d(n0) of the Kalman estimator's profile prior, m^3 [road: 8e-6; the flat rail: 3e-8].
    #[arg(long)]
    pub prior_gd: Option<f64>,
    /// Newmark gamma of the damped direct method.
    #[arg(long, default_value_t = DEFAULT_DAMPED_GAMMA)]
    pub damped_gamma: f64,
}

/// The road a simulated vehicle rides and how fast.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Road")]
pub struct RoadArgs {
    /// ISO 8608 G_d(n0) of the road, m^3 (class A: 8e-6).
    #[arg(long, default_value_t = 8e-6)]
    pub gd_n0: f64,
    /// A measured road profile, CSV of x, y (m), instead of the ISO 8608 one.
    #[arg(long)]
    pub profile: Option<PathBuf>,
    /// A speed log, CSV with columns time (s), speed (m/s), linear in between (set on
    /// HalfCar's and ProfileEstimator's speed inputs).
    #[arg(long)]
    pub speed_profile: Option<PathBuf>,
}

/// The bridge the road vehicle crosses, and its coupling to it.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Bridge")]
pub struct BridgeArgs {
    /// Position of the bridge's first support, m (the frequency study compares the deck
    /// with as long a stretch of the approach).
    #[arg(long, default_value_t = 40.0)]
    pub bridge_start: f64,
    /// Span lengths, m: one simply supported span, or up to four continuous over their
    /// supports (`--span 20,25`); damage sits in the first.
    #[arg(long, value_delimiter = ',', default_value = "20")]
    pub span: Vec<f64>,
    /// Bending stiffness of the deck, N m^2.
    #[arg(long, default_value_t = 2.55e10)]
    pub ei: f64,
    /// Mass of the deck per metre, kg/m.
    #[arg(long, default_value_t = 12_500.0)]
    pub deck_mass: f64,
    /// Damping ratio of the first two modes (Rayleigh).
    #[arg(long, default_value_t = 0.02)]
    pub zeta: f64,
    /// Ride the bridge on a smooth road: the pass and the damage study (the frequency
    /// study always rides both).
    #[arg(long)]
    pub smooth: bool,
    /// Vehicle <-> bridge coupling at each communication point.
    #[arg(long, value_enum, default_value_t = Coupling::Jacobian)]
    pub bridge_coupling: Coupling,
    /// Passes averaged for each record of the frequency and damage studies, each with its
    /// own sensor noise (a campaign of N crossings at one speed).
    #[arg(long, default_value_t = 1)]
    pub passes: usize,
}

impl BridgeArgs {
    /// The bridge of the run on `road` (None with --smooth).
    pub fn options(&self, road: RoadOptions) -> Result<BridgeOptions, Error> {
        let mut spans = [0.0; MAX_SPANS];
        if self.span.is_empty() || self.span.len() > MAX_SPANS {
            return Err(Error::Input(format!(
                "--span takes 1 to {MAX_SPANS} lengths, got {}",
                self.span.len()
            )));
        }
        spans[..self.span.len()].copy_from_slice(&self.span);
        Ok(BridgeOptions {
            bridge: BridgeParams {
                start: self.bridge_start,
                spans,
                ei: self.ei,
                mass: self.deck_mass,
                damping: [self.zeta; 2],
                ..BridgeParams::default()
            },
            road: (!self.smooth).then_some(road),
            coupling: self.bridge_coupling,
            tolerance: 1e-14,
            max_passes: 50,
        })
    }
}

/// The rail under a simulated vehicle and its coupling to it.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Track")]
pub struct TrackArgs {
    /// Vehicle <-> track coupling at each communication point.
    #[arg(long, value_enum, default_value_t = Coupling::Iterate)]
    pub coupling: Coupling,
    /// Convergence tolerance of `iterate` on the rail displacement, m (1e-15
    /// stalls on km-long lines, where passes cycle at about 2e-15 m).
    #[arg(long, default_value_t = 1e-14)]
    pub tolerance: f64,
    /// Most coupling passes per point with `iterate`.
    #[arg(long, default_value_t = 50)]
    pub max_passes: usize,
    /// Rail length, m.
    #[arg(long, default_value_t = 140.0)]
    pub track_length: f64,
    /// Model the rail only this far either side of the wheels, m (0: all of it;
    /// use 30 for km-long lines; the rail then takes Newmark gamma 0.51).
    #[arg(long, default_value_t = 0.0)]
    pub window: f64,
    /// The rail's own vertical geometry: 0 flat, 1-6 an FRA class's spectrum (6 a main
    /// line), seed 1.
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u8).range(0..=6))]
    pub geometry_class: u8,
    /// A measured rail geometry instead (CSV with columns x, y in m, up positive,
    /// covering the wheels' positions); replaces --geometry-class.
    #[arg(long)]
    pub geometry_file: Option<PathBuf>,
}

/// The soft zone of the damage case.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Damage")]
pub struct DamageArgs {
    /// Damage zone start, m.
    #[arg(long, default_value_t = 60.0)]
    pub damage_start: f64,
    /// Damage zone end, m.
    #[arg(long, default_value_t = 65.0)]
    pub damage_end: f64,
    /// Fraction of sleeper-support stiffness lost in the zone.
    #[arg(long, default_value_t = 0.5)]
    pub damage_loss: f64,
}

/// The sensor biases a Kalman smoother models.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Sensor biases (Kalman)")]
pub struct BiasPriorArgs {
    /// Prior standard deviation of the accelerometer's bias, m/s^2 (0: none).
    #[arg(long, default_value_t = DEFAULT_BIAS.acc_std)]
    pub bias_acc_std: f64,
    /// Prior standard deviation of the gyroscope's bias, rad/s (0: none).
    #[arg(long, default_value_t = DEFAULT_BIAS.pitch_rate_std)]
    pub bias_pitch_rate_std: f64,
    /// Random-walk density of the accelerometer's bias, m/s^2 per sqrt(s).
    #[arg(long, default_value_t = DEFAULT_BIAS.acc_walk)]
    pub bias_acc_walk: f64,
    /// Random-walk density of the gyroscope's bias, rad/s per sqrt(s).
    #[arg(long, default_value_t = DEFAULT_BIAS.pitch_rate_walk)]
    pub bias_pitch_rate_walk: f64,
}

impl BiasPriorArgs {
    /// As the core takes it.
    pub fn prior(&self) -> BiasPrior {
        BiasPrior {
            acc_std: self.bias_acc_std,
            pitch_rate_std: self.bias_pitch_rate_std,
            acc_walk: self.bias_acc_walk,
            pitch_rate_walk: self.bias_pitch_rate_walk,
        }
    }
}

/// The field case's sensors and truth.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Field")]
pub struct FieldArgs {
    /// Internal steps of the truth per sensor period.
    #[arg(long, default_value_t = 20)]
    pub truth_substeps: usize,
    /// Constant bias of the accelerometer, m/s^2.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub bias_acc: f64,
    /// Constant bias of the gyroscope, rad/s.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub bias_pitch_rate: f64,
    /// Spacing of the estimated profile's grid along the line, m.
    #[arg(long, default_value_t = DEFAULT_GRID)]
    pub grid: f64,
    #[command(flatten)]
    pub bias_prior: BiasPriorArgs,
}

/// The vehicle of a recorded pass.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Vehicle")]
pub struct VehicleArgs {
    /// The surface ridden, and so the Table 1 preset (--vehicle-params overrides it); coach:
    /// the Manchester Benchmark bogie coach on a track, from whichever of its sensors' columns
    /// the pass has (docs/trains.md).
    #[arg(long, value_enum, default_value_t = Surface::Road)]
    pub vehicle: Surface,
    /// Table 1 overrides: a TOML or JSON file of name = value (m_s, I_s, K_s1, ...); with
    /// --vehicle coach, a vehicle file (bodies, suspensions, wheels, sensors) in its place.
    #[arg(long)]
    pub vehicle_params: Option<PathBuf>,
    /// Front-axle position at the first sample, m, for a pass with a speed column (a
    /// position column gives its own).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub x_start: f64,
}

impl VehicleArgs {
    /// The preset with the overrides.
    pub fn params(&self) -> Result<HalfCarParams, Error> {
        match &self.vehicle_params {
            // A coach's file is a vehicle description, read by `described`.
            Some(f) if self.vehicle != Surface::Coach => {
                Ok(load_overrides(self.vehicle.preset(), f)?)
            }
            _ => Ok(self.vehicle.preset()),
        }
    }

    /// A described vehicle's name and description (`--vehicle coach`).
    pub fn described(
        &self,
    ) -> Result<Option<(String, driveby_core::vehicle::description::Description)>, Error> {
        if self.vehicle != Surface::Coach {
            return Ok(None);
        }
        Ok(Some(driveby_app::described::description_of(
            self.vehicle_params.as_deref(),
        )?))
    }
}

/// The sensor noise an estimator assumes.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Sensor noise")]
pub struct NoiseArgs {
    /// Noise of the bounce acceleration, m/s^2 (standard deviation) [estimated from the data].
    #[arg(long)]
    pub noise_acc: Option<f64>,
    /// Noise of the pitch rate, rad/s (standard deviation) [estimated from the data].
    #[arg(long)]
    pub noise_pitch_rate: Option<f64>,
}

/// How a recorded pass becomes a profile.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Estimator")]
pub struct EstimatorArgs {
    /// How the profile is calculated from the measured signals.
    #[arg(long, value_enum, default_value_t = Method::Kalman)]
    pub method: Method,
    /// How the pass enters its first sample, for the Kalman smoothers' prior [default: detect: rest
    /// or the car's stationary response to the profile prior, whichever the first 2 s make
    /// the more likely; right for passes from a standstill and cut out of rides alike;
    /// --per-wheel takes it as rest].
    #[arg(long, value_enum)]
    pub start: Option<EntryStart>,
    /// The same as --start moving.
    #[arg(long, conflicts_with = "start")]
    pub moving_start: bool,
    /// Where the accelerometer sits on the body, m from the centre of gravity towards the
    /// front axle: the Kalman smoothers read it as bounce plus offset times pitch
    /// acceleration.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub sensor_offset: f64,
    /// Leave y_std out: the joint road smoother is then 10-20x cheaper at constant speed
    /// (docs/benchmarks.md); the CSV's y_std column stays, empty.
    #[arg(long)]
    pub no_std: bool,
    /// On a track, each wheel's own loaded profile: the per-axle smoother (y and y_2)
    /// instead of one profile under both axles at their mean load. Better input to
    /// `stiffness` on rough lines (FRA classes 5-4) at constant speed; it does not hold
    /// through braking, stops or passes cut out of rides (docs/stiffness.md).
    #[arg(long)]
    pub per_wheel: bool,
    /// G_d(n0) of the filter's profile prior, m^3 [road: 8e-6; track: 3e-7, with
    /// --per-wheel 8e-6].
    #[arg(long)]
    pub prior_gd: Option<f64>,
    /// Newmark gamma of the damped direct method.
    #[arg(long, default_value_t = DEFAULT_DAMPED_GAMMA)]
    pub damped_gamma: f64,
    /// Spacing of the estimated profile's grid along the line, m.
    #[arg(long, default_value_t = DEFAULT_GRID)]
    pub grid: f64,
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    #[command(flatten)]
    pub noise: NoiseArgs,
    #[command(flatten)]
    pub bias: BiasPriorArgs,
}

impl EstimatorArgs {
    /// The choices, as the wheel's keyword arguments give them too.
    pub fn settings(&self) -> EstimateSettings {
        EstimateSettings {
            vehicle: self.vehicle.vehicle,
            method: self.method,
            noise_acc: self.noise.noise_acc,
            noise_pitch_rate: self.noise.noise_pitch_rate,
            prior_gd: self.prior_gd,
            bias: self.bias.prior(),
            grid: self.grid,
            damped_gamma: self.damped_gamma,
            start: self.start,
            moving_start: self.moving_start,
            sensor_offset: self.sensor_offset,
            with_std: !self.no_std,
            per_wheel: self.per_wheel,
        }
    }

    /// The core's options; `progress` draws a pass's bar.
    pub fn options(&self, progress: bool) -> Result<EstimateOptions, Error> {
        Ok(self.settings().options(self.vehicle.params()?, progress))
    }
}

impl CosimArgs {
    /// The master's run options.
    pub fn options(&self, road: Option<&RoadArgs>, progress: bool) -> Result<Options, Error> {
        Ok(Options {
            fmu_dir: self.fmu_dir.clone(),
            speed: self.speed,
            dt: self.dt,
            x_start: self.x_start,
            x_end: self.x_end,
            vehicle_file: self.vehicle_params.clone(),
            progress,
            speed_profile: road
                .and_then(|r| r.speed_profile.as_ref())
                .map(|p| read_speed_profile(p))
                .transpose()?,
            estimation: Estimation {
                method: self.method,
                noise_acc: self.add_noise_acc,
                noise_pitch_rate: self.add_noise_pitch_rate,
                seed: self.seed,
                lag: self.lag,
                prior_gd_n0: self.prior_gd,
                damped_gamma: self.damped_gamma,
            },
        })
    }

    /// The road of the run.
    pub fn road(&self, road: &RoadArgs) -> RoadOptions {
        RoadOptions {
            gd_n0: road.gd_n0,
            seed: self.seed,
            profile: road.profile.clone(),
        }
    }
}

impl TrackArgs {
    /// The track of the run, with the damage zone if any.
    pub fn options(&self, damage: Option<&DamageArgs>) -> TrackOptions {
        let d = damage.cloned().unwrap_or(DamageArgs {
            damage_start: 60.0,
            damage_end: 65.0,
            damage_loss: 0.0,
        });
        TrackOptions {
            length: self.track_length,
            damage_start: d.damage_start,
            damage_end: d.damage_end,
            damage_loss: d.damage_loss,
            coupling: self.coupling,
            tolerance: self.tolerance,
            max_passes: self.max_passes,
            window: self.window,
            geometry_class: self.geometry_class,
            geometry_file: self.geometry_file.clone(),
        }
    }
}
