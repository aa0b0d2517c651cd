//! `driveby stiffness`: the command around the core's separation (whose
//! numbers on noisy estimates are `tests/stiffness.rs`'s), on the loaded
//! profiles of a light and a heavy wagon over a 30 % soft zone at 60–65 m
//! under class 6 geometry: the true ones written as `estimate` writes
//! profiles, and recorded passes through `estimate --vehicle track` (one
//! profile under both axles, its default).

mod common;
use common::driveby_quiet;

use std::path::{Path, PathBuf};

use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::track::coupled::{Coupled, CoupledParams, CoupledSample};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::halfcar::HalfCarParams;
use measured::record;

fn out(name: &str) -> PathBuf {
    common::fresh_dir("stiffness", name)
}

/// The paper's track vehicle with its body mass set for a mean axle load
/// of `load` N (its inertia scaled alike): an empty or a loaded wagon.
fn wagon(load: f64) -> HalfCarParams {
    let base = HalfCarParams::TRACK;
    let m_s = 2.0 * (load / 9.81 - 0.5 * (base.m_u1 + base.m_u2));
    HalfCarParams {
        m_s,
        i_s: base.i_s * m_s / base.m_s,
        ..base
    }
}

/// The monolithic solver's run of a wagon of mean axle load `load` N,
/// and its two static wheel loads.
fn ride(load: f64) -> (Vec<CoupledSample>, [f64; 2]) {
    let vehicle = wagon(load);
    let params = CoupledParams {
        vehicle,
        track: TrackParams {
            damage_loss: 0.3,
            ..TrackParams::default()
        },
        ..CoupledParams::default()
    };
    let geometry = GeometrySpec::default().generate().unwrap();
    let mut sim = Coupled::with_geometry(params, Some(geometry)).unwrap();
    let mut run = vec![*sim.sample()];
    for _ in 0..4500 {
        run.push(sim.step(1e-3).unwrap());
    }
    let w = vehicle.static_wheel_loads(9.81);
    (run, [w[0], w[1]])
}

/// The loaded profiles of a wagon of mean axle load `load` N: front as
/// `y`, rear as `y_2` on the same x where it has been. Returns the file
/// and the two static wheel loads.
fn write_pass(dir: &Path, name: &str, load: f64) -> (PathBuf, [f64; 2]) {
    let (run, w) = ride(load);
    // The rear axle, a wheelbase behind, on the front axle's grid.
    let rear = |x: f64| {
        let i = run.partition_point(|s| s.x[1] < x);
        (i > 0 && i < run.len()).then(|| {
            let (a, b) = (&run[i - 1], &run[i]);
            let t = (x - a.x[1]) / (b.x[1] - a.x[1]);
            a.profile()[1] + t * (b.profile()[1] - a.profile()[1])
        })
    };
    let mut s = String::from("x,y,y_2\n");
    for r in &run {
        let y2 = rear(r.x[0]).map(|v| v.to_string()).unwrap_or_default();
        s += &format!("{},{},{y2}\n", r.x[0], r.profile()[0]);
    }
    let path = dir.join(name);
    std::fs::write(&path, s).unwrap();
    (path, w)
}

/// A recorded pass of the wagon (sensors 0.01 m/s² and 1e-4 rad/s, noise
/// from `seed`) as `estimate` reads it. Returns the file and the wagon's
/// mean axle load.
fn write_recorded(dir: &Path, name: &str, load: f64, seed: u64) -> (PathBuf, f64) {
    let (run, w) = ride(load);
    let na = white_noise(seed, 0.01, run.len());
    let np = white_noise(seed + 1000, 1e-4, run.len());
    let mut s = String::from("time,acc_s,pitch_rate,position\n");
    for (k, r) in run.iter().enumerate() {
        s += &format!(
            "{},{},{},{}\n",
            r.t,
            r.vehicle.acc_s() + na[k],
            r.vehicle.pitch_rate() + np[k],
            r.x[0]
        );
    }
    let path = dir.join(name);
    std::fs::write(&path, s).unwrap();
    (path, 0.5 * (w[0] + w[1]))
}

/// Runs `stiffness` with `args` into `report`; its one soft zone's
/// (start, end, loss).
fn only_zone(args: &[String], report: &Path) -> (f64, f64, f64) {
    let o = driveby_quiet(args, report);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("stiffness.json")).unwrap())
            .unwrap();
    let zones = json["zones"].as_array().unwrap();
    eprintln!("zones {zones:?}, scatter {}", json["relative_scatter"]);
    assert_eq!(zones.len(), 1, "{zones:?}");
    let number = |k: &str| zones[0][k].as_f64().unwrap();
    (number("start"), number("end"), number("loss"))
}

#[test]
fn two_wagons_give_the_soft_zone_and_write_their_files() {
    let dir = out("zone");
    let (light, wl) = write_pass(&dir, "light.profile.csv", 60e3);
    let (heavy, wh) = write_pass(&dir, "heavy.profile.csv", 120e3);
    let report = dir.join("report");
    let args: Vec<String> = vec![
        "stiffness".into(),
        light.display().to_string(),
        heavy.display().to_string(),
        "--load".into(),
        wl[0].to_string(),
        "--load".into(),
        wh[0].to_string(),
        "--rear-load".into(),
        wl[1].to_string(),
        "--rear-load".into(),
        wh[1].to_string(),
    ];
    let (start, end, loss) = only_zone(&args, &report);
    // The core's test on the same profiles: ends within 0.30 m, 30.1 %.
    assert!(
        (start - 60.0).abs() < 0.6 && (end - 65.0).abs() < 0.6,
        "{start} {end}"
    );
    assert!((loss - 0.3).abs() < 0.02, "{loss}");
    for f in [
        "stiffness.csv",
        "stiffness.bays.csv",
        "stiffness.json",
        "stiffness.png",
    ] {
        assert!(report.join(f).is_file(), "{f}");
    }
}

#[test]
fn one_load_or_a_missing_load_is_one_line_and_exit_1() {
    let dir = out("bad");
    let (light, wl) = write_pass(&dir, "light.profile.csv", 60e3);
    let p = light.display().to_string();
    let cases: [(Vec<String>, &str); 2] = [
        (
            vec![
                "stiffness".into(),
                p.clone(),
                p.clone(),
                "--load".into(),
                wl[0].to_string(),
                "--load".into(),
                wl[0].to_string(),
            ],
            "20 %",
        ),
        (
            vec![
                "stiffness".into(),
                p.clone(),
                p,
                "--load".into(),
                wl[0].to_string(),
            ],
            "--load",
        ),
    ];
    for (args, says) in cases {
        let report = dir.join("report");
        let o = driveby_quiet(&args, &report);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(says), "{err}");
        assert!(!report.join("stiffness.json").exists());
    }
}

#[test]
fn recorded_passes_through_estimate_give_the_zone() {
    // The user's path: two recorded passes, `estimate --vehicle track`
    // (its defaults: one profile under both axles, bias states, the track
    // prior), then
    // `stiffness` at the wagons' mean axle loads.
    let dir = out("recorded");
    let mut args: Vec<String> = vec!["stiffness".into()];
    let mut loads = Vec::new();
    for (name, load, seed) in [("light", 60e3, 31), ("heavy", 120e3, 32)] {
        let (pass, mean) = write_recorded(&dir, &format!("{name}.csv"), load, seed);
        // The wagon's own body mass and inertia, as its operator knows them.
        let params = dir.join(format!("{name}.toml"));
        let v = wagon(load);
        std::fs::write(&params, format!("m_s = {}\nI_s = {}\n", v.m_s, v.i_s)).unwrap();
        let est = dir.join(name);
        let o = driveby_quiet(
            &[
                "estimate".into(),
                pass.display().to_string(),
                "--vehicle".into(),
                "track".into(),
                "--vehicle-params".into(),
                params.display().to_string(),
                "--no-std".into(),
                "--noise-acc".into(),
                "0.01".into(),
                "--noise-pitch-rate".into(),
                "1e-4".into(),
            ],
            &est,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        args.push(
            est.join(format!("{name}.profile.csv"))
                .display()
                .to_string(),
        );
        loads.extend(["--load".to_string(), mean.to_string()]);
    }
    args.extend(loads);
    let report = dir.join("report");
    let (start, end, loss) = only_zone(&args, &report);
    let ends = (start - 60.0).abs().max((end - 65.0).abs());
    record("stiffness_cli_ends", format!("{ends:.2} m"));
    record("stiffness_cli_loss", format!("{:.1} %", 100.0 * loss));
    // Measured on this draw: ends within 0.20 m, loss 23.5 % (with the
    // flat rail's prior, 3e-8, 0.28 m and 29.0 %; on four more draws,
    // seeds 41 to 72, ends within 0.42 m and losses 24-29 %).
    assert!(ends < 0.6, "{start} {end}");
    assert!((loss - 0.3).abs() < 0.12, "{loss}");
}
