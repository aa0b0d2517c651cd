//! `driveby`: simulate a vehicle over a road or a railway track through the
//! FMUs, take its 'measured' bounce acceleration and pitch rate, calculate
//! the profile directly and find the damage. `driveby --help` lists options.

#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use driveby::batch::{batch, BatchOptions};
use driveby::calibrate::CalibrateInput;
use driveby::cases::{self, DamageReport, TrackReport};
use driveby::change::change;
use driveby::condition::{condition, ConditionOptions, Kind};
use driveby::cosim::{Coupling, Options, RoadOptions, TrackOptions};
use driveby::estimate::{
    EntryStart, EstimateOptions, Source, Surface, DEFAULT_BIAS, DEFAULT_DAMPED_GAMMA, DEFAULT_GRID,
};
use driveby::estimation::{Estimation, EstimationReport, Method};
use driveby::field::{field, FieldOptions};
use driveby::fmu::install_logger;
use driveby::recorded::{read_pass, read_speed_profile};
use driveby::stiffness::{stiffness, StiffnessInput};
use driveby::survey::{survey, SurveyOptions};
use driveby::vehicle::load_overrides;
use driveby::Error;
use driveby_core::assess::change::ChangeOptions;
use driveby_core::assess::damage::Zone;
use driveby_core::assess::survey::AlignOptions;
use driveby_core::estimate::kalman::{BiasPrior, Start};
use driveby_core::track::rail::TrackParams;

#[derive(Parser)]
#[command(
    version,
    about = "Drive-by monitoring: co-simulate, measure, calculate the profile, find the damage"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Folder with HalfCar.fmu, Track.fmu, Road.fmu and ProfileEstimator.fmu.
    #[arg(long, global = true, default_value = "target/fmu")]
    fmu_dir: PathBuf,
    /// Output folder for CSV, JSON and figures.
    #[arg(long, global = true, default_value = "out")]
    out: PathBuf,
    /// Vehicle speed, m/s.
    #[arg(long, global = true, default_value_t = 20.0)]
    speed: f64,
    /// Communication step, s.
    #[arg(long, global = true, default_value_t = 1e-3)]
    dt: f64,
    /// Front-axle start position, m [the road, track, damage and field cases: road wheelbase + 1,
    /// track 20; estimate, batch, survey and calibrate, for a pass with a speed column: 0].
    #[arg(long, global = true)]
    x_start: Option<f64>,
    /// Front-axle end position, m [road: start + 100; track: 110].
    #[arg(long, global = true)]
    x_end: Option<f64>,
    /// Table 1 overrides: a TOML or JSON file of name = value (m_s, I_s, K_s1, ...).
    #[arg(long, global = true)]
    vehicle_params: Option<PathBuf>,
    /// Vehicle <-> track coupling at each communication point.
    #[arg(long, global = true, value_enum, default_value_t = Coupling::Iterate)]
    coupling: Coupling,
    /// Convergence tolerance of `iterate` on the rail displacement, m (1e-15
    /// stalls on km-long lines, where passes cycle at about 2e-15 m).
    #[arg(long, global = true, default_value_t = 1e-14)]
    tolerance: f64,
    /// Most coupling passes per point with `iterate`.
    #[arg(long, global = true, default_value_t = 50)]
    max_passes: usize,
    /// Rail length, m.
    #[arg(long, global = true, default_value_t = 140.0)]
    track_length: f64,
    /// Model the rail only this far either side of the wheels, m (0: all of it;
    /// use 30 for km-long lines; the rail then takes Newmark gamma 0.51).
    #[arg(long, global = true, default_value_t = 0.0)]
    window: f64,
    /// The rail's own vertical geometry in the track and damage cases: 0 flat,
    /// 1-6 an FRA class's spectrum (6 a main line), seed 1.
    #[arg(long, global = true, default_value_t = 0, value_parser = clap::value_parser!(u8).range(0..=6))]
    geometry_class: u8,
    /// A measured rail geometry instead (CSV with columns x, y in m, up positive,
    /// covering the wheels' positions); replaces --geometry-class.
    #[arg(long, global = true)]
    geometry_file: Option<PathBuf>,
    /// Damage zone start, m.
    #[arg(long, global = true, default_value_t = 60.0)]
    damage_start: f64,
    /// Damage zone end, m.
    #[arg(long, global = true, default_value_t = 65.0)]
    damage_end: f64,
    /// Fraction of sleeper-support stiffness lost in the zone.
    #[arg(long, global = true, default_value_t = 0.5)]
    damage_loss: f64,
    /// ISO 8608 G_d(n0) of the road, m^3 (class A: 8e-6).
    #[arg(long, global = true, default_value_t = 8e-6)]
    gd_n0: f64,
    /// Seed of the road's random phases and of the sensor noise.
    #[arg(long, global = true, default_value_t = 1)]
    seed: u64,
    /// How the profile is calculated from the measured signals [estimate: kalman; the others: direct].
    #[arg(long, global = true, value_enum)]
    method: Option<Method>,
    /// White noise added to the measured bounce acceleration, m/s^2 (standard deviation)
    /// [0; estimate: the noise the filter assumes, estimated from the data when not given].
    #[arg(long, global = true)]
    noise_acc: Option<f64>,
    /// White noise added to the measured pitch rate, rad/s (standard deviation) [as --noise-acc].
    #[arg(long, global = true)]
    noise_pitch_rate: Option<f64>,
    /// Prior standard deviation of the accelerometer's bias in the road smoother, m/s^2 (estimate; 0: none).
    #[arg(long, global = true, default_value_t = DEFAULT_BIAS.acc_std)]
    bias_acc_std: f64,
    /// Prior standard deviation of the gyroscope's bias in the road smoother, rad/s (estimate; 0: none).
    #[arg(long, global = true, default_value_t = DEFAULT_BIAS.pitch_rate_std)]
    bias_pitch_rate_std: f64,
    /// Random-walk density of the accelerometer's bias, m/s^2 per sqrt(s) (estimate).
    #[arg(long, global = true, default_value_t = DEFAULT_BIAS.acc_walk)]
    bias_acc_walk: f64,
    /// Random-walk density of the gyroscope's bias, rad/s per sqrt(s) (estimate).
    #[arg(long, global = true, default_value_t = DEFAULT_BIAS.pitch_rate_walk)]
    bias_pitch_rate_walk: f64,
    /// How a recorded pass enters its first sample, for the Kalman smoothers' prior (estimate,
    /// batch, survey) [default: detect: rest or the car's stationary response to the profile
    /// prior, whichever the first 2 s make the more likely; right for passes from a standstill
    /// and cut out of rides alike; --per-wheel takes it as rest].
    #[arg(long, global = true, value_enum)]
    start: Option<EntryStart>,
    /// The same as --start moving.
    #[arg(long, global = true, conflicts_with = "start")]
    moving_start: bool,
    /// Where the accelerometer sits on the body, m from the centre of gravity towards the front
    /// axle (estimate, batch, survey): the Kalman smoothers read it as bounce plus offset times
    /// pitch acceleration.
    #[arg(long, global = true, default_value_t = 0.0, allow_hyphen_values = true)]
    sensor_offset: f64,
    /// Leave y_std out (estimate, batch, survey): the joint road smoother is then 10-20x
    /// cheaper at constant speed (docs/benchmarks.md); the CSV's y_std column stays, empty.
    #[arg(long, global = true)]
    no_std: bool,
    /// On a track, each wheel's own loaded profile (estimate, batch, survey): the per-axle
    /// smoother (y and y_2) instead of one profile under both axles at their mean load. Better
    /// input to `stiffness` on rough lines (FRA classes 5-4) at constant speed; it does not hold
    /// through braking, stops or passes cut out of rides (README, stiffness).
    #[arg(long, global = true)]
    per_wheel: bool,
    /// Lag of the estimator FMU's fixed-lag smoother, s (kalman).
    #[arg(long, global = true, default_value_t = 2.0)]
    lag: f64,
    /// G_d(n0) of the filter's profile prior, m^3 (estimate, batch, survey) [road: 8e-6; track:
    /// 3e-7, with --per-wheel 8e-6; the simulated cases' flat rail: 3e-8].
    #[arg(long, global = true)]
    prior_gd: Option<f64>,
    /// Newmark gamma of the damped direct method.
    #[arg(long, global = true, default_value_t = DEFAULT_DAMPED_GAMMA)]
    damped_gamma: f64,
    /// Spacing of the estimated profile's grid along the line, m (estimate, field).
    #[arg(long, global = true, default_value_t = DEFAULT_GRID)]
    grid: f64,
    /// Internal steps of the field case's truth per sensor period.
    #[arg(long, global = true, default_value_t = 20)]
    truth_substeps: usize,
    /// A speed log for the road and field cases, CSV with columns time (s), speed (m/s),
    /// linear in between (set on HalfCar's and ProfileEstimator's speed inputs).
    #[arg(long, global = true)]
    speed_profile: Option<PathBuf>,
    /// Constant bias of the field case's accelerometer, m/s^2.
    #[arg(long, global = true, default_value_t = 0.0)]
    bias_acc: f64,
    /// Constant bias of the field case's gyroscope, rad/s.
    #[arg(long, global = true, default_value_t = 0.0)]
    bias_pitch_rate: f64,
    /// A measured road profile, CSV of x, y (m), instead of the ISO 8608 one; for
    /// calibrate, the surveyed section's.
    #[arg(long, global = true)]
    profile: Option<PathBuf>,
    /// No progress bar and no report on stdout (the files are still written).
    #[arg(long, global = true)]
    quiet: bool,
}

#[derive(Subcommand, Clone, PartialEq)]
enum Command {
    /// Figure 2(a): Road -> HalfCar (road preset) -> ProfileEstimator.
    Road,
    /// Figure 2(b): HalfCar (track preset) <-> Track -> ProfileEstimator, healthy track.
    Track,
    /// Figure 3: healthy and damaged track, and the damage report.
    Damage,
    /// All four: road, track, damage and field (the default).
    All,
    /// The profile of a recorded pass: a CSV with columns time (s), acc_s (m/s^2),
    /// pitch_rate (rad/s) and speed (m/s) or position (m, front axle); writes
    /// OUT/<stem>.profile.csv (x, y, y_std[, y_2]), OUT/<stem>.json and OUT/<stem>.png.
    Estimate {
        /// The pass.
        pass: PathBuf,
        /// The surface ridden, and so the Table 1 preset (--vehicle-params overrides it).
        #[arg(long, value_enum, default_value_t = Surface::Road)]
        vehicle: Surface,
    },
    /// Every pass file (*.csv) in a folder, estimated as `estimate` does, several at once:
    /// OUT/<stem>.profile.csv and OUT/<stem>.json for each, OUT/batch.json with every pass's
    /// outcome. A failed pass does not stop the others; any failure ends with exit code 1.
    Batch {
        /// The folder of passes.
        dir: PathBuf,
        /// Passes estimated at once [the machine's cores].
        #[arg(long)]
        jobs: Option<usize>,
        /// The surface ridden (as for `estimate`).
        #[arg(long, value_enum, default_value_t = Surface::Road)]
        vehicle: Surface,
        /// Write each pass's figure too (costs more than its estimate).
        #[arg(long)]
        figures: bool,
    },
    /// A condition report of a profile (CSV with columns x, y in m; `estimate`'s output
    /// as it is): road IRI and ISO 8608 class per section, or rail longitudinal level in the
    /// EN 13848 bands with alert flags. Writes OUT/<stem>.condition.csv, .json and .png.
    Condition {
        /// The profile.
        profile: PathBuf,
        /// Road or rail.
        #[arg(long, value_enum)]
        kind: Kind,
        /// Section length, m [road 100; rail 200].
        #[arg(long)]
        section: Option<f64>,
        /// Rail: alert limit on the D1 standard deviation per section, m.
        #[arg(long)]
        alert_sd_d1: Option<f64>,
        /// Rail: alert limit on the largest |D1| level in a section, m.
        #[arg(long)]
        alert_max_d1: Option<f64>,
    },
    /// Many passes over one line: recorded passes (estimated first, as by `estimate`) or
    /// their estimated profiles (x, y[, y_std]), aligned onto the first pass's positions
    /// (an offset and a scale each), fused weighted by y_std, and the condition report of
    /// the fused profile. Writes OUT/survey.profile.csv (x, y, y_std, passes, spread), OUT/survey.json
    /// (each pass's offset and scale), OUT/survey.png and the survey.profile.condition.* files.
    Survey {
        /// The passes (at least 2); the first is the datum.
        #[arg(required = true, num_args = 2..)]
        passes: Vec<PathBuf>,
        /// The surface ridden, for recorded passes (as for `estimate`).
        #[arg(long, value_enum, default_value_t = Surface::Road)]
        vehicle: Surface,
        /// The condition report: road or rail.
        #[arg(long, value_enum, default_value_t = Kind::Road)]
        kind: Kind,
        /// Section length of the report, m [road 100; rail 200].
        #[arg(long)]
        section: Option<f64>,
        /// Largest odometer offset between passes searched, m.
        #[arg(long, default_value_t = 10.0)]
        max_offset: f64,
        /// Largest odometer scale error accepted (0.02: 2 %).
        #[arg(long, default_value_t = 0.02)]
        max_scale_error: f64,
        /// Rail: alert limit on the fused profile's D1 standard deviation per section, m.
        #[arg(long)]
        alert_sd_d1: Option<f64>,
        /// Rail: alert limit on the fused profile's largest |D1| in a section, m.
        #[arg(long)]
        alert_max_d1: Option<f64>,
    },
    /// Change between campaigns: two surveys of one line (each `survey`'s
    /// survey.profile.csv), the later aligned onto the earlier; the stretches that changed by
    /// more than the surveys' scatter explains, and each section's condition in both. Writes
    /// OUT/change.csv (x, earlier, later, difference, sigma, z), OUT/change.json, OUT/change.png.
    Change {
        /// The earlier survey's profile.
        earlier: PathBuf,
        /// The later survey's profile.
        later: PathBuf,
        /// Road (IRI per section) or rail (D1 per section).
        #[arg(long, value_enum, default_value_t = Kind::Rail)]
        kind: Kind,
        /// Section length, m [road 100; rail 200; at most the stretch compared].
        #[arg(long)]
        section: Option<f64>,
        /// A change exceeds the surveys' scatter this many standard deviations.
        #[arg(long, default_value_t = 5.0)]
        threshold: f64,
        /// And is at least this large, m.
        #[arg(long, default_value_t = 5e-5)]
        min_change: f64,
        /// Largest offset between the surveys' odometers searched, m.
        #[arg(long, default_value_t = 10.0)]
        max_offset: f64,
    },
    /// Stiffness separated from geometry: loaded rail profiles of different axle loads (an
    /// empty and a loaded wagon, `estimate`'s output as it is), one --load per profile in the
    /// same order. Writes OUT/stiffness.csv (x, geometry, compliance), OUT/stiffness.bays.csv
    /// (x, compliance, stiffness_ratio, stiffness_ratio_std), OUT/stiffness.json (the soft
    /// zones) and OUT/stiffness.png.
    Stiffness {
        /// The profiles (at least 2 loads between them).
        #[arg(required = true, num_args = 1..)]
        profiles: Vec<PathBuf>,
        /// Each profile's front-axle load, N, in the profiles' order.
        #[arg(long = "load", required = true)]
        loads: Vec<f64>,
        /// Each profile's rear-axle load, N: its `y_2` column is used too.
        #[arg(long = "rear-load")]
        rear_loads: Vec<f64>,
        /// The track's nominal support stiffness per sleeper, N/m (the paper's 7e7).
        #[arg(long, default_value_t = 7.0e7)]
        k_support: f64,
        /// Sleeper spacing, m.
        #[arg(long, default_value_t = 0.6)]
        sleeper_spacing: f64,
    },
    /// The vehicle's parameters from a recorded pass (as for `estimate`) over a section whose
    /// profile is known (--profile, CSV of x, y): maximum likelihood by Levenberg-Marquardt
    /// on the forward model. Writes OUT/vehicle.toml (for --vehicle-params and the FMUs'
    /// parameters), OUT/calibration.json (standard errors, what the pass determines),
    /// OUT/calibration.csv and OUT/calibration.png.
    Calibrate {
        /// The pass.
        pass: PathBuf,
        /// The Table 1 column to start from (--vehicle-params overrides it).
        #[arg(long, value_enum, default_value_t = Surface::Road)]
        vehicle: Surface,
        /// Hold a parameter, at its start value or at VALUE (NAME or NAME=VALUE; repeat)
        /// [m_s: one mass, stiffness or damping must be held, they share a free scale].
        #[arg(long = "fix")]
        fix: Vec<String>,
        /// Internal model steps per sample.
        #[arg(long, default_value_t = 4)]
        model_substeps: usize,
        /// No survey: the vehicle whose front and rear profile estimates agree a wheelbase
        /// apart (a rigid road). Finds the body, not the wheels: see the JSON's caution.
        #[arg(long = "self", conflicts_with = "model_substeps")]
        self_consistent: bool,
    },
    /// Field data: the road case with a truth finer than the sensor
    /// (--truth-substeps), sensor noise and bias, constant speed or --speed-profile;
    /// every method on it, in-process.
    Field,
}

fn zone_text(z: &Option<Zone>) -> String {
    match z {
        Some(z) => format!("{:.2}-{:.2} m, peak {:.3} mm", z.start, z.end, z.peak * 1e3),
        None => "none found".into(),
    }
}

fn band_text(e: &EstimationReport) -> String {
    let mut s = format!(
        "1-30 m band error {:.2e} / {:.2e} m ({:.3} / {:.3} % of the band RMS {:.2e} / {:.2e} m)",
        e.band_error_m[0],
        e.band_error_m[1],
        e.band_error_percent[0],
        e.band_error_percent[1],
        e.band_rms_m[0],
        e.band_rms_m[1]
    );
    if let Some(l) = e.fixed_lag_vs_offline_percent {
        s += &format!("; FMU fixed lag vs offline {:.2} / {:.2} %", l[0], l[1]);
    }
    if let Some(u) = e.per_axle_band_error_percent {
        s += &format!(
            "; one profile under both axles (per axle: {:.2} / {:.2} %)",
            u[0], u[1]
        );
    }
    s
}

fn track_text(r: &TrackReport) -> String {
    format!(
        "{}; max error {:.2e} / {:.2e} m; {} coupling: {:.2} passes per point (max {}); \
         vs monolithic {:.2e} / {:.2e} m; {:.0} steps/s",
        band_text(&r.estimation),
        r.run.max_profile_error_m[0],
        r.run.max_profile_error_m[1],
        serde_json::to_value(r.coupling.mode)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default(),
        r.coupling.mean_passes,
        r.coupling.max_passes,
        r.monolithic_distance_m[0],
        r.monolithic_distance_m[1],
        r.run.steps_per_second
    )
}

fn damage_text(d: &DamageReport) -> String {
    format!(
        "true zone {:.2}-{:.2} m ({:.0} % loss)\n  from the difference: axle 1 {}; axle 2 {}; both axles (box fit) {}\n  single pass:         axle 1 {}; axle 2 {}; both axles (box fit) {}",
        d.true_zone.0,
        d.true_zone.1,
        d.true_zone.2 * 100.0,
        zone_text(&d.zone_from_difference[0]),
        zone_text(&d.zone_from_difference[1]),
        zone_text(&d.zone_from_difference_both_axles),
        zone_text(&d.zone_single_pass[0]),
        zone_text(&d.zone_single_pass[1]),
        zone_text(&d.zone_single_pass_both_axles),
    )
}

fn bias_prior(cli: &Cli) -> BiasPrior {
    BiasPrior {
        acc_std: cli.bias_acc_std,
        pitch_rate_std: cli.bias_pitch_rate_std,
        acc_walk: cli.bias_acc_walk,
        pitch_rate_walk: cli.bias_pitch_rate_walk,
    }
}

fn estimate_options(cli: &Cli, surface: Surface) -> Result<EstimateOptions, Error> {
    let params = match &cli.vehicle_params {
        Some(f) => load_overrides(surface.preset(), f)?,
        None => surface.preset(),
    };
    Ok(EstimateOptions {
        surface,
        params,
        method: cli.method.unwrap_or(Method::Kalman),
        noise_acc: cli.noise_acc,
        noise_pitch_rate: cli.noise_pitch_rate,
        prior_gd_n0: cli.prior_gd,
        bias: bias_prior(cli),
        grid: cli.grid,
        damped_gamma: cli.damped_gamma,
        direct_y_start: (0.0, 0.0),
        start: match (cli.start, cli.moving_start) {
            (Some(s), _) => s.into(),
            (None, true) => Start::Moving,
            (None, false) => surface.default_start(),
        },
        with_std: !cli.no_std,
        per_wheel: cli.per_wheel,
        sensor_offset: cli.sensor_offset,
        progress: !cli.quiet,
    })
}

fn estimate(cli: &Cli, pass_file: &Path, surface: Surface) -> Result<(), Error> {
    let options = estimate_options(cli, surface)?;
    let pass = read_pass(pass_file, cli.x_start.unwrap_or(0.0))?;
    let mut e = driveby::estimate::estimate(&pass, pass_file, &options)?;
    let stem = pass_file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "pass".into());
    driveby::estimate::write(&cli.out, &stem, &mut e)?;
    if !cli.quiet {
        let s = &e.summary;
        let said = |v: (f64, Source)| match v.1 {
            Source::Given => format!("{:.2e}", v.0),
            Source::EstimatedFromTheData => format!("{:.2e} (estimated from the data)", v.0),
        };
        println!(
            "estimate: {} samples, {:.1} m at {:.1}-{:.1} m/s; noise {} m/s^2, {} rad/s{}; profile band RMS {:.3} mm -> {}",
            s.samples,
            s.x_front_m.1 - s.x_front_m.0,
            s.speed_min_max_mean.0,
            s.speed_min_max_mean.1,
            said(s.noise_acc),
            said(s.noise_pitch_rate),
            s.bias_estimate
                .map(|b| format!("; biases found {:.3e} m/s^2, {:.3e} rad/s", b.0, b.1))
                .unwrap_or_default(),
            s.band_rms_m[0] * 1e3,
            cli.out.join(format!("{stem}.profile.csv")).display()
        );
    }
    Ok(())
}

fn calibrate(
    cli: &Cli,
    pass_file: &Path,
    surface: Surface,
    fix: &[String],
    substeps: usize,
    self_consistent: bool,
) -> Result<(), Error> {
    if self_consistent && cli.profile.is_some() {
        return Err(Error::Input(
            "calibrate: --self calibrates without a survey; drop --profile, or --self".into(),
        ));
    }
    if !self_consistent && cli.profile.is_none() {
        return Err(Error::Input(
            "calibrate needs --profile KNOWN.csv (the surveyed section's x, y), or --self".into(),
        ));
    }
    let noise = match (cli.noise_acc, cli.noise_pitch_rate) {
        (Some(a), Some(r)) => Some((a, r)),
        (None, None) => None,
        _ => return Err(Error::Input(
            "give both --noise-acc and --noise-pitch-rate, or neither (then they are estimated)"
                .into(),
        )),
    };
    let input = CalibrateInput {
        pass: pass_file.to_path_buf(),
        profile: cli.profile.clone(),
        start: estimate_options(cli, surface)?.params,
        fixed: fix.to_vec(),
        noise,
        substeps,
    };
    let pass = read_pass(pass_file, cli.x_start.unwrap_or(0.0))?;
    if self_consistent {
        let r = driveby::calibrate::run_self(&input, &pass, &cli.out)?;
        if !cli.quiet {
            let c = &r.consistency;
            println!(
                "calibrate --self: {} samples, {} iterations; front - rear mismatch {:.2e} -> {:.2e} m (band RMS); \
                 finds the body, not the wheels (see the caution in the JSON) -> {}",
                r.samples,
                c.iterations,
                c.mismatch_start,
                c.mismatch,
                r.outputs[0].display()
            );
        }
        return Ok(());
    }
    let r = driveby::calibrate::run(&input, &pass, &cli.out)?;
    if !cli.quiet {
        let c = &r.calibration;
        let changed: Vec<String> = c
            .parameters
            .iter()
            .filter(|p| p.free && p.name != "D_2")
            .map(|p| {
                format!(
                    "{} {:+.1} % (+- {:.1})",
                    p.name,
                    100.0 * (p.value / p.start - 1.0),
                    100.0 * p.std_error / p.value
                )
            })
            .collect();
        println!(
            "calibrate: {} samples, {} iterations; residual RMS {:.2e} m/s^2, {:.2e} rad/s; \
             against the start: {}; least determined {:.1} % ({}) -> {}",
            r.samples,
            c.iterations,
            c.residual_rms.0,
            c.residual_rms.1,
            changed.join(", "),
            100.0 * c.combinations.first().map_or(0.0, |k| k.std),
            c.combinations.first().map(|k| k.text()).unwrap_or_default(),
            r.outputs[0].display()
        );
    }
    Ok(())
}

fn run(cli: &Cli) -> Result<(), Error> {
    let command = cli.command.clone().unwrap_or(Command::All);
    if let Command::Estimate { pass, vehicle } = &command {
        return estimate(cli, pass, *vehicle);
    }
    if let Command::Batch {
        dir,
        jobs,
        vehicle,
        figures,
    } = &command
    {
        let o = BatchOptions {
            // The batch's own bar; a pass's would draw over it.
            estimate: EstimateOptions {
                progress: false,
                ..estimate_options(cli, *vehicle)?
            },
            x_start: cli.x_start.unwrap_or(0.0),
            jobs: jobs.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
            }),
            figures: *figures,
            progress: !cli.quiet,
        };
        let r = batch(dir, &cli.out, &o)?;
        if r.failed > 0 {
            let first = r.passes.iter().find(|p| p.error.is_some());
            return Err(Error::Input(format!(
                "batch: {} of {} passes failed (all in {}); the first: {}",
                r.failed,
                r.passes.len(),
                cli.out.join("batch.json").display(),
                first.and_then(|p| p.error.clone()).unwrap_or_default()
            )));
        }
        if !cli.quiet {
            println!(
                "batch: {} passes with {} jobs in {:.2} s ({:.0} samples/s) -> {}",
                r.passes.len(),
                r.jobs,
                r.seconds,
                r.samples_per_second,
                cli.out.join("batch.json").display()
            );
        }
        return Ok(());
    }
    if let Command::Calibrate {
        pass,
        vehicle,
        fix,
        model_substeps,
        self_consistent,
    } = &command
    {
        return calibrate(cli, pass, *vehicle, fix, *model_substeps, *self_consistent);
    }
    if let Command::Stiffness {
        profiles,
        loads,
        rear_loads,
        k_support,
        sleeper_spacing,
    } = &command
    {
        if loads.len() != profiles.len()
            || !(rear_loads.is_empty() || rear_loads.len() == profiles.len())
        {
            return Err(Error::Input(format!(
                "{} profiles need {0} --load values (and as many --rear-load, or none); got {} and {}",
                profiles.len(),
                loads.len(),
                rear_loads.len()
            )));
        }
        let inputs: Vec<StiffnessInput> = profiles
            .iter()
            .enumerate()
            .map(|(i, p)| StiffnessInput {
                profile: p.clone(),
                load: loads[i],
                rear_load: rear_loads.get(i).copied(),
            })
            .collect();
        let track = TrackParams {
            k_support: *k_support,
            sleeper_spacing: *sleeper_spacing,
            ..TrackParams::default()
        };
        let r = stiffness(&inputs, &track, &cli.out)?;
        if !cli.quiet {
            let zones: Vec<String> = r
                .zones
                .iter()
                .map(|z| {
                    format!(
                        "{:.1}-{:.1} m, {:.0} +- {:.0} % lost",
                        z.start,
                        z.end,
                        100.0 * z.loss,
                        100.0 * z.loss_std
                    )
                })
                .collect();
            println!(
                "stiffness: mapped {:.1}-{:.1} m, a bay's scatter {:.1} % of the nominal compliance; {} -> {}",
                r.mapped_m.0,
                r.mapped_m.1,
                100.0 * r.relative_scatter,
                if zones.is_empty() {
                    "no soft zone".to_string()
                } else {
                    zones.join(", ")
                },
                r.outputs[0].display()
            );
        }
        return Ok(());
    }
    if let Command::Change {
        earlier,
        later,
        kind,
        section,
        threshold,
        min_change,
        max_offset,
    } = &command
    {
        let o = ChangeOptions {
            threshold: *threshold,
            min_change: *min_change,
            align: AlignOptions {
                max_offset: *max_offset,
                ..AlignOptions::default()
            },
            ..ChangeOptions::default()
        };
        let condition = ConditionOptions {
            kind: *kind,
            section: *section,
            alert_sd_d1: None,
            alert_max_d1: None,
        };
        let r = change(earlier, later, &o, &condition, &cli.out)?;
        if !cli.quiet {
            let found: Vec<String> = r
                .changes
                .iter()
                .map(|c| {
                    format!(
                        "{:.1}-{:.1} m ({:+.3} mm, {:.1} sigma)",
                        c.start,
                        c.end,
                        c.peak * 1e3,
                        c.z.abs()
                    )
                })
                .collect();
            println!(
                "change: later onto earlier {:+.3} m x {:.5}; compared {:.1}-{:.1} m, sigma {:.2e} m; {} -> {}",
                r.offset_m,
                r.scale,
                r.compared_m.0,
                r.compared_m.1,
                r.mean_sigma_m,
                if found.is_empty() {
                    "no change".to_string()
                } else {
                    found.join(", ")
                },
                r.outputs[0].display()
            );
        }
        return Ok(());
    }
    if let Command::Survey {
        passes,
        vehicle,
        kind,
        section,
        max_offset,
        max_scale_error,
        alert_sd_d1,
        alert_max_d1,
    } = &command
    {
        let o = SurveyOptions {
            estimate: estimate_options(cli, *vehicle)?,
            x_start: cli.x_start.unwrap_or(0.0),
            align: AlignOptions {
                max_offset: *max_offset,
                max_scale_error: *max_scale_error,
                ..AlignOptions::default()
            },
            condition: ConditionOptions {
                kind: *kind,
                section: *section,
                alert_sd_d1: *alert_sd_d1,
                alert_max_d1: *alert_max_d1,
            },
        };
        let r = survey(passes, &o, &cli.out)?;
        if !cli.quiet {
            let offsets: Vec<String> = r
                .passes
                .iter()
                .map(|p| format!("{:+.3} m x {:.5}", p.offset_m, p.scale))
                .collect();
            println!(
                "survey: {} passes, offsets and scales {}; fused {:.1}-{:.1} m, band RMS {:.3} mm; {} sections -> {}",
                r.passes.len(),
                offsets.join(", "),
                r.fused_m.0,
                r.fused_m.1,
                r.fused_band_rms_m * 1e3,
                r.condition.sections.len(),
                r.outputs[0].display()
            );
        }
        return Ok(());
    }
    if let Command::Condition {
        profile,
        kind,
        section,
        alert_sd_d1,
        alert_max_d1,
    } = &command
    {
        let o = ConditionOptions {
            kind: *kind,
            section: *section,
            alert_sd_d1: *alert_sd_d1,
            alert_max_d1: *alert_max_d1,
        };
        let r = condition(profile, &o, &cli.out)?;
        if !cli.quiet {
            println!(
                "condition: {} sections of {} m -> {}",
                r.sections.len(),
                r.section_m,
                r.outputs[0].display()
            );
        }
        return Ok(());
    }
    let o = Options {
        fmu_dir: cli.fmu_dir.clone(),
        speed: cli.speed,
        dt: cli.dt,
        x_start: cli.x_start,
        x_end: cli.x_end,
        vehicle_file: cli.vehicle_params.clone(),
        progress: !cli.quiet,
        speed_profile: cli
            .speed_profile
            .as_ref()
            .map(|p| read_speed_profile(p))
            .transpose()?,
        estimation: Estimation {
            method: cli.method.unwrap_or(Method::Direct),
            noise_acc: cli.noise_acc.unwrap_or(0.0),
            noise_pitch_rate: cli.noise_pitch_rate.unwrap_or(0.0),
            seed: cli.seed,
            lag: cli.lag,
            prior_gd_n0: cli.prior_gd,
            damped_gamma: cli.damped_gamma,
        },
    };
    let road = RoadOptions {
        gd_n0: cli.gd_n0,
        seed: cli.seed,
        profile: cli.profile.clone(),
    };
    let track = TrackOptions {
        length: cli.track_length,
        damage_start: cli.damage_start,
        damage_end: cli.damage_end,
        damage_loss: cli.damage_loss,
        coupling: cli.coupling,
        tolerance: cli.tolerance,
        max_passes: cli.max_passes,
        window: cli.window,
        geometry_class: cli.geometry_class,
        geometry_file: cli.geometry_file.clone(),
    };
    let healthy = TrackOptions {
        damage_loss: 0.0,
        ..track.clone()
    };
    let say = |s: String| {
        if !cli.quiet {
            println!("{s}");
        }
    };
    let out = &cli.out;
    let start = std::time::Instant::now();
    if matches!(command, Command::Road | Command::All) {
        let r = cases::road(&o, &road, out)?;
        say(format!(
            "road:   {}; max error {:.2e} / {:.2e} m over {} steps ({:.0} steps/s) -> {}",
            band_text(&r.estimation),
            r.run.max_profile_error_m[0],
            r.run.max_profile_error_m[1],
            r.run.steps,
            r.run.steps_per_second,
            out.join("road.png").display()
        ));
    }
    let mut healthy_run = None;
    if matches!(command, Command::Track | Command::All) {
        let (r, run) = cases::track(&o, &healthy, out)?;
        say(format!(
            "track:  {} -> {}",
            track_text(&r),
            out.join("track.png").display()
        ));
        healthy_run = Some((r, run));
    }
    if matches!(command, Command::Damage | Command::All) {
        let d = cases::damage(&o, &track, out, healthy_run)?;
        say(format!(
            "damage: {} -> {}",
            damage_text(&d),
            out.join("damage.png").display()
        ));
    }
    if matches!(command, Command::Field | Command::All) {
        let f = FieldOptions {
            truth_substeps: cli.truth_substeps,
            bias: (cli.bias_acc, cli.bias_pitch_rate),
            bias_prior: bias_prior(cli),
            grid: cli.grid,
        };
        let r = field(&o, &road, &f, out)?;
        let methods: Vec<String> = r
            .methods
            .iter()
            .map(|m| format!("{} {:.3} %", m.method, m.band_error_percent))
            .collect();
        say(format!(
            "field:  truth at {} substeps, {:.1}-{:.1} m/s, 1-30 m band error: {} -> {}",
            cli.truth_substeps,
            r.speed_min_max.0,
            r.speed_min_max.1,
            methods.join("; "),
            out.join("field.png").display()
        ));
    }
    say(format!(
        "done in {:.2} s; files in {}",
        start.elapsed().as_secs_f64(),
        out.display()
    ));
    Ok(())
}

fn main() -> ExitCode {
    install_logger();
    let cli = Cli::parse();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("driveby: {e}");
            ExitCode::FAILURE
        }
    }
}
