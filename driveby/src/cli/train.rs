//! `driveby train`: the paper's damage case with the bogie coach.

use std::path::PathBuf;

use clap::Args;
use driveby::train::{train, TrainOptions, TrainReport};
use driveby::Error;

use super::args::{DamageArgs, OutputArgs};

/// `driveby train`.
#[derive(Args, Debug, Clone)]
pub struct TrainArgs {
    /// The coach's speed, m/s.
    #[arg(long, default_value_t = 20.0)]
    speed: f64,
    #[command(flatten)]
    damage: DamageArgs,
    /// Noise of every accelerometer, m/s^2 (standard deviation).
    #[arg(long, default_value_t = 0.01)]
    noise_acc: f64,
    /// Noise of every rate gyro, rad/s (standard deviation).
    #[arg(long, default_value_t = 1e-4)]
    noise_pitch_rate: f64,
    /// A flat rail (the paper's) instead of FRA class 6 geometry.
    #[arg(long)]
    flat_rail: bool,
    /// Seed of the sensors' noise and the geometry.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Folder with Coach.fmu and Track.fmu, as build_fmu.sh writes it.
    #[arg(long, env = "DRIVEBY_FMU_DIR", default_value = "target/fmu")]
    fmu_dir: PathBuf,
    /// Ride in-process on the core's monolithic vehicle-track solver
    /// instead of through Coach.fmu and Track.fmu (the two agree to
    /// round-off; no FMUs needed).
    #[arg(long)]
    in_process: bool,
    #[command(flatten)]
    output: OutputArgs,
}

impl TrainArgs {
    pub fn run(&self) -> Result<(), Error> {
        for (name, v) in [
            ("--noise-acc", self.noise_acc),
            ("--noise-pitch-rate", self.noise_pitch_rate),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Input(format!(
                    "train: {name} {v} must be finite and >= 0"
                )));
            }
        }
        let o = TrainOptions {
            speed: self.speed,
            damage: (
                self.damage.damage_start,
                self.damage.damage_end,
                self.damage.damage_loss,
            ),
            noise: (self.noise_acc, self.noise_pitch_rate),
            geometry_class: (!self.flat_rail).then_some(6),
            seed: self.seed,
            fmu_dir: (!self.in_process).then(|| self.fmu_dir.clone()),
            ..TrainOptions::default()
        };
        let r = train(&o, &self.output.out)?;
        self.output.say(summary(&r, &self.output.out));
        Ok(())
    }
}

/// The report's line: each sensor set's zone against the truth's.
pub fn summary(r: &TrainReport, out: &std::path::Path) -> String {
    let zone = |z: &Option<driveby_core::assess::damage::ChangedZone>| match z {
        Some(z) => format!(
            "{:.2}-{:.2} m, loss {:.0} %",
            z.start,
            z.end,
            100.0 * z.loss
        ),
        None => "no zone".into(),
    };
    let sets: Vec<String> = r
        .sets
        .iter()
        .map(|s| {
            format!(
                "{} {} (band error {:.2} %)",
                s.name,
                zone(&s.zone),
                s.band_error_pct
            )
        })
        .collect();
    format!(
        "train:  coach at {:.0} m/s, {:.0} % loss at {:.0}-{:.0} m: true {}; {} -> {}",
        r.speed,
        100.0 * r.damage.2,
        r.damage.0,
        r.damage.1,
        zone(&r.true_zone),
        sets.join("; "),
        out.join("train.png").display()
    )
}
