//! The `driveby` command line: one `Args` per command, in its own file,
//! built from the shared groups of [`args`]; an option a command does not
//! read is refused by clap.

mod args;
mod batch;
mod calibrate;
mod cases;
mod change;
mod condition;
mod estimate;
mod stiffness;
mod survey;
mod train;

use clap::{Parser, Subcommand};
use driveby::Error;

/// `driveby [COMMAND]`.
#[derive(Parser, Debug)]
#[command(
    version,
    about = "Drive-by monitoring: co-simulate, measure, calculate the profile, find the damage"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Figure 2(a): Road -> HalfCar (road preset) -> ProfileEstimator.
    Road(cases::RoadCase),
    /// Figure 2(b): HalfCar (track preset) <-> Track -> ProfileEstimator, healthy track.
    Track(cases::TrackCase),
    /// Figure 3: healthy and damaged track, and the damage report.
    Damage(cases::DamageCase),
    /// Field data: the road case with a finer truth, sensor noise and bias.
    ///
    /// A truth finer than the sensor (--truth-substeps),
    /// sensor noise and bias, constant speed or --speed-profile; every method on it,
    /// in-process.
    Field(cases::FieldCase),
    /// A road vehicle crossing a bridge: the loaded profile, the first frequency, damage.
    ///
    /// Road -> Bridge <-> HalfCar (road preset) -> ProfileEstimator: the loaded profile
    /// over the bridge against the truth; the bridge's first frequency from the passing
    /// vehicle at 5-20 m/s on a smooth and the class A road; an EI loss of 20-50 % over
    /// 1-2 m at midspan and at quarter span from a healthy and a damaged pass. Writes
    /// OUT/bridge.csv, .json, .png, OUT/bridge_deck.csv and .png (midspan and reactions
    /// against the static loads), OUT/bridge_frequency.png and OUT/bridge_damage.png.
    Bridge(cases::BridgeCase),
    /// The damage case with the Manchester Benchmark bogie coach, through Coach.fmu and Track.fmu.
    ///
    /// The coach on the FE rail (Coach.fmu and Track.fmu with four loads, one exchange of their
    /// maps a step; --in-process: the core's monolithic solver) over the healthy track and with
    /// a support loss, FRA class 6 geometry, its ten sensors with field
    /// noise; `estimate --vehicle coach` of each pass with the car body's sensors, with the
    /// bogie frames', and with the axle boxes'; the soft zone in the change of each line.
    /// Writes OUT/train_healthy.pass.csv, OUT/train_damaged.pass.csv, OUT/train.json and
    /// OUT/train.png.
    Train(train::TrainArgs),
    /// All six: road, track, damage, field, bridge and train (the default).
    All(cases::AllCases),
    /// The profile of a recorded pass.
    ///
    /// The pass is a CSV with columns time (s), acc_s (m/s^2),
    /// pitch_rate (rad/s) and speed (m/s) or position (m, front axle); writes
    /// OUT/<stem>.profile.csv (x, y, y_std[, y_2]), OUT/<stem>.json and OUT/<stem>.png.
    Estimate(estimate::EstimateArgs),
    /// Every pass of a folder, estimated as `estimate` does, several at once.
    ///
    /// Every pass file (*.csv) in the folder:
    /// OUT/<stem>.profile.csv and OUT/<stem>.json for each, OUT/batch.json with every pass's
    /// outcome. A failed pass does not stop the others; any failure ends with exit code 1.
    Batch(batch::BatchArgs),
    /// A condition report of a profile: road IRI and ISO 8608 class, or rail EN 13848 bands.
    ///
    /// The profile is a CSV with columns x, y in m; `estimate`'s output
    /// as it is): road IRI and ISO 8608 class per section, or rail longitudinal level in the
    /// EN 13848 bands with alert flags. Writes OUT/<stem>.condition.csv, .json and .png.
    Condition(condition::ConditionArgs),
    /// Many passes over one line, aligned and fused, and the fused profile's condition.
    ///
    /// Recorded passes (estimated first, as by `estimate`) or
    /// their estimated profiles (x, y[, y_std]), aligned onto the first pass's positions
    /// (an offset and a scale each), fused weighted by y_std, and the condition report of
    /// the fused profile. Writes OUT/survey.profile.csv (x, y, y_std, passes, spread),
    /// OUT/survey.json (each pass's offset and scale), OUT/survey.png and the
    /// survey.profile.condition.* files.
    Survey(survey::SurveyArgs),
    /// Change between campaigns: what changed between two surveys of one line.
    ///
    /// Two surveys of one line (each `survey`'s
    /// survey.profile.csv), the later aligned onto the earlier; the stretches that changed by
    /// more than the surveys' scatter explains, and each section's condition in both. Writes
    /// OUT/change.csv (x, earlier, later, difference, sigma, z), OUT/change.json, OUT/change.png.
    Change(change::ChangeArgs),
    /// Support stiffness separated from rail geometry.
    ///
    /// Loaded rail profiles of different axle loads (an
    /// empty and a loaded wagon, `estimate`'s output as it is), one --load per profile in the
    /// same order. Writes OUT/stiffness.csv (x, geometry, compliance), OUT/stiffness.bays.csv
    /// (x, compliance, stiffness_ratio, stiffness_ratio_std), OUT/stiffness.json (the soft
    /// zones) and OUT/stiffness.png.
    Stiffness(stiffness::StiffnessArgs),
    /// The vehicle's parameters from a recorded pass.
    ///
    /// A pass (as for `estimate`) over a section whose
    /// profile is known (--known-profile, CSV of x, y): maximum likelihood by
    /// Levenberg-Marquardt on the forward model; or, with --self, from the agreement of its
    /// two axles. Writes OUT/vehicle.toml (for --vehicle-params and the FMUs' parameters),
    /// OUT/calibration.json (standard errors, what the pass determines), OUT/calibration.csv
    /// and OUT/calibration.png.
    Calibrate(calibrate::CalibrateArgs),
}

impl Cli {
    /// Runs the command (`all` when none is given).
    pub fn run(self) -> Result<(), Error> {
        match self.command {
            Some(Command::Road(c)) => c.run(),
            Some(Command::Track(c)) => c.run(),
            Some(Command::Damage(c)) => c.run(),
            Some(Command::Field(c)) => c.run(),
            Some(Command::Bridge(c)) => c.run(),
            Some(Command::Train(c)) => c.run(),
            Some(Command::All(c)) => c.run(),
            None => match Cli::parse_from(["driveby", "all"]).command {
                Some(Command::All(c)) => c.run(),
                _ => unreachable!("parsed as all"),
            },
            Some(Command::Estimate(c)) => c.run(),
            Some(Command::Batch(c)) => c.run(),
            Some(Command::Condition(c)) => c.run(),
            Some(Command::Survey(c)) => c.run(),
            Some(Command::Change(c)) => c.run(),
            Some(Command::Stiffness(c)) => c.run(),
            Some(Command::Calibrate(c)) => c.run(),
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    use super::Cli;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
