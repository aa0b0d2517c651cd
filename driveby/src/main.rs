//! `driveby`: simulate a vehicle over a road or a railway track through the
//! FMUs, take its 'measured' bounce acceleration and pitch rate, calculate
//! the profile directly and find the damage. `driveby --help` lists options.

#![forbid(unsafe_code)]

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use driveby::cases::{self, DamageReport, TrackReport};
use driveby::cosim::{Coupling, Options, RoadOptions, TrackOptions};
use driveby::damage::Zone;
use driveby::estimation::{Estimation, EstimationReport, Method};
use driveby::fmu::install_logger;
use driveby::Error;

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
    /// Front-axle start position, m [road: wheelbase + 1; track: 20].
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
    /// How the profile is calculated from the measured signals.
    #[arg(long, global = true, value_enum, default_value_t = Method::Direct)]
    method: Method,
    /// White noise added to the measured bounce acceleration, m/s^2 (standard deviation).
    #[arg(long, global = true, default_value_t = 0.0)]
    noise_acc: f64,
    /// White noise added to the measured pitch rate, rad/s (standard deviation).
    #[arg(long, global = true, default_value_t = 0.0)]
    noise_pitch_rate: f64,
    /// Lag of the estimator FMU's fixed-lag smoother, s (kalman).
    #[arg(long, global = true, default_value_t = 2.0)]
    lag: f64,
    /// G_d(n0) of the filter's profile prior, m^3 (kalman) [road: 8e-6; track: 3e-8].
    #[arg(long, global = true)]
    prior_gd: Option<f64>,
    /// Newmark gamma of the damped direct method.
    #[arg(long, global = true, default_value_t = 0.6)]
    damped_gamma: f64,
    /// A measured road profile, CSV of x, y (m), instead of the ISO 8608 one.
    #[arg(long, global = true)]
    profile: Option<PathBuf>,
    /// No progress bar and no report on stdout (the files are still written).
    #[arg(long, global = true)]
    quiet: bool,
}

#[derive(Subcommand, Clone, Copy, PartialEq, Eq)]
enum Command {
    /// Figure 2(a): Road -> HalfCar (road preset) -> ProfileEstimator.
    Road,
    /// Figure 2(b): HalfCar (track preset) <-> Track -> ProfileEstimator, healthy track.
    Track,
    /// Figure 3: healthy and damaged track, and the damage report.
    Damage,
    /// All three (the default).
    All,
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

fn run(cli: &Cli) -> Result<(), Error> {
    let command = cli.command.unwrap_or(Command::All);
    let o = Options {
        fmu_dir: cli.fmu_dir.clone(),
        speed: cli.speed,
        dt: cli.dt,
        x_start: cli.x_start,
        x_end: cli.x_end,
        vehicle_file: cli.vehicle_params.clone(),
        progress: !cli.quiet,
        estimation: Estimation {
            method: cli.method,
            noise_acc: cli.noise_acc,
            noise_pitch_rate: cli.noise_pitch_rate,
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
    };
    let healthy = TrackOptions {
        damage_loss: 0.0,
        ..track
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
