//! All six FMUs through their C API, with no figures or files: the road
//! case, the track case healthy and damaged, the bridge case on the road
//! with a damaged deck, and the coach on the track's four loads (each
//! shortened by default so it runs quickly under valgrind), the track
//! through the Kalman estimator.
//! `scripts/valgrind.sh` runs it.
//!
//! `cargo run --release -p driveby --example cosim_all -- [FMU_DIR] [METRES]`

use std::path::PathBuf;

use driveby::coach_cosim::{coach_track, CoachTrackOptions};
use driveby::cosim::{self, BridgeOptions, Coupling, Options, RoadOptions, TrackOptions};
use driveby::estimation::Estimation;
use driveby_app::estimate::Method;
use driveby_core::track::bridge::BridgeParams;

fn main() {
    driveby::fmu::install_logger();
    let mut args = std::env::args().skip(1);
    let fmu_dir = PathBuf::from(args.next().unwrap_or_else(|| "target/fmu".into()));
    let coach_dir = fmu_dir.clone();
    let metres: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(10.0);
    let o = Options {
        fmu_dir,
        speed: 20.0,
        dt: 1e-3,
        x_start: None,
        x_end: None,
        vehicle_file: None,
        progress: false,
        speed_profile: None,
        estimation: Estimation::default(),
    };
    let road = Options {
        x_start: Some(5.75),
        x_end: Some(5.75 + metres),
        ..o.clone()
    };
    // The track through the Kalman estimator, with noise: its Int64 and
    // state paths run under memcheck too.
    let track = Options {
        x_start: Some(58.0),
        x_end: Some(58.0 + metres),
        estimation: Estimation {
            method: Method::Kalman,
            noise_acc: 0.02,
            noise_pitch_rate: 1e-3,
            lag: 0.1,
            ..Estimation::default()
        },
        ..o.clone()
    };
    // Over the deck from a few metres before it.
    let bridge = Options {
        x_start: Some(16.0),
        x_end: Some(16.0 + metres),
        ..o
    };
    let result = (|| -> Result<(), driveby::Error> {
        let r = cosim::road(
            &road,
            &RoadOptions {
                gd_n0: 8e-6,
                seed: 1,
                profile: None,
            },
        )?;
        println!(
            "road: {} steps, max error {:?} m",
            r.run.samples.len() - 1,
            r.run.max_error()
        );
        for (loss, coupling) in [
            (0.0, Coupling::Iterate),
            (0.5, Coupling::Iterate),
            (0.5, Coupling::Jacobian),
        ] {
            let t = TrackOptions {
                length: 140.0,
                damage_start: 60.0,
                damage_end: 65.0,
                damage_loss: loss,
                coupling,
                tolerance: 1e-15,
                max_passes: 50,
                window: 0.0,
                geometry_class: 0,
                geometry_file: None,
            };
            let r = cosim::track(&track, &t)?;
            println!(
                "track (loss {loss}, {coupling:?}, kalman with noise): {} steps, max error {:?} m",
                r.run.samples.len() - 1,
                r.run.max_error()
            );
        }
        for coupling in [Coupling::Jacobian, Coupling::Iterate] {
            let b = BridgeOptions {
                bridge: BridgeParams {
                    damage_start: 24.0,
                    damage_end: 26.0,
                    damage_loss: 0.5,
                    ..BridgeParams::default()
                },
                road: Some(RoadOptions {
                    gd_n0: 8e-6,
                    seed: 1,
                    profile: None,
                }),
                coupling,
                tolerance: 1e-14,
                max_passes: 50,
            };
            let (r, _) = cosim::bridge(&bridge, &b)?;
            println!(
                "bridge (damaged, {coupling:?}, on the road): {} steps, max error {:?} m",
                r.run.samples.len() - 1,
                r.run.max_error()
            );
        }
        let coach = coach_track(
            &coach_dir,
            &CoachTrackOptions {
                speed: 20.0,
                dt: 1e-3,
                x_start: 30.0,
                steps: (metres / 20.0 / 1e-3).round() as usize,
                damage: (60.0, 65.0, 0.5),
                geometry: Some((6, 1)),
            },
        )?;
        println!(
            "coach (on the track's four loads, class 6): {} steps, last acc_bogie_1 {:e} m/s2",
            coach.len() - 1,
            coach[coach.len() - 1].readings[2]
        );
        Ok(())
    })();
    if let Err(e) = result {
        eprintln!("cosim_all: {e}");
        std::process::exit(1);
    }
}
