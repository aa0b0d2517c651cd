//! `driveby train`: the paper's damage case with the Manchester Benchmark
//! bogie coach. The coach rides the FE rail through the FMUs (Coach.fmu ↔
//! Track.fmu with four loads, [`crate::coach_cosim`]), or in-process on the
//! core's monolithic solver ([`driveby_core::track::described`]; the two
//! agree to round-off), over the healthy track and over the track with a
//! support loss; each
//! pass's sensors (car body, bogie frames, axle boxes) are recorded with
//! field noise as a logger writes them; `estimate --vehicle coach` reads
//! each pass with three sensor sets (the body's alone, with the bogies',
//! with the axle boxes'), and the soft zone is found in the change of the
//! line between the passes ([`changed_zone`]). Writes
//! OUT/train_healthy.pass.csv, OUT/train_damaged.pass.csv (the sensors and
//! each wheelset's true loaded profile), OUT/train.json and OUT/train.png.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_app::described::{estimate_described_with, Observability};
use driveby_app::estimate::{EstimateOptions, Surface};
use driveby_core::assess::damage::{changed_zone, ChangedZone};
use driveby_core::assess::stiffness::ComplianceCurve;
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::signal::band::{band_pass, remove_polynomial, rms, BAND};
use driveby_core::signal::stats::residual_from_median;
use driveby_core::track::described::{static_wheel_loads, DescribedTrack};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::description::{Description, Sensor};
use serde::Serialize;

use crate::coach_cosim::{coach_track, CoachTrackOptions};
use crate::output::{write_json, write_together};
use crate::plot::{Figure, Panel, Series, CALCULATED, TRUTH};
use crate::Error;

/// What the train case runs.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainOptions {
    /// Where Coach.fmu and Track.fmu are: the passes run through them
    /// (None: in-process on the core's monolithic solver).
    pub fmu_dir: Option<PathBuf>,
    /// The coach's speed, m/s.
    pub speed: f64,
    /// Time step of the simulation and the sensors, s.
    pub dt: f64,
    /// The damage zone, m, and its loss of support stiffness.
    pub damage: (f64, f64, f64),
    /// The sensors' noise: accelerometers m/s², gyros rad/s.
    pub noise: (f64, f64),
    /// FRA class of the rail's geometry (None: a flat rail, the paper's).
    pub geometry_class: Option<u8>,
    /// Seed of the noise (each pass its own) and the geometry.
    pub seed: u64,
}

impl Default for TrainOptions {
    fn default() -> Self {
        Self {
            fmu_dir: None,
            speed: 20.0,
            dt: 1e-3,
            damage: (60.0, 65.0, 0.5),
            noise: (0.01, 1e-4),
            geometry_class: Some(6),
            seed: 1,
        }
    }
}

/// The track the coach rides: the paper's (140 m, UIC60 on sleepers 0.6 m
/// apart at 7e7 N/m, undamped) with the damage zone.
fn track(o: &TrainOptions, loss: f64) -> TrackParams {
    TrackParams {
        damage_start: o.damage.0,
        damage_end: o.damage.1,
        damage_loss: loss,
        ..TrackParams::default()
    }
}

/// Where the leading wheelset starts and ends, m: the trailing one 8 m on
/// the rail at the start, the leading one 25 m short of its end.
const LEAD_START: f64 = 30.0;
/// See [`LEAD_START`].
const LEAD_END: f64 = 115.0;

/// One sensor set's outcome.
#[derive(Debug, Clone, Serialize)]
pub struct SetReport {
    /// The set's name: `body`, `bogies` or `axle_boxes`.
    pub name: &'static str,
    /// Its sensors.
    pub sensors: Vec<String>,
    /// The zone found in the change of its line, if any.
    pub zone: Option<ChangedZone>,
    /// Its damaged pass's line against the true line (the wheelsets'
    /// mean loaded profile) where every wheelset ran: 1–30 m band RMS of
    /// the error, a cubic removed, in % of the true line's.
    pub band_error_pct: f64,
}

/// What `driveby train` found.
#[derive(Debug, Clone, Serialize)]
pub struct TrainReport {
    /// The vehicle.
    pub vehicle: &'static str,
    /// Speed, m/s.
    pub speed: f64,
    /// The damage zone, m, and its loss.
    pub damage: (f64, f64, f64),
    /// The rail's share of a wheelset's mean static load, N (each lumped
    /// wheelset stands on two rails).
    pub rail_load_n: f64,
    /// Where every wheelset ran, m (the zone is searched there).
    pub every_wheelset_m: (f64, f64),
    /// The zone in the change of the true line: the method's own error.
    pub true_zone: Option<ChangedZone>,
    /// Each sensor set's.
    pub sets: Vec<SetReport>,
    /// The files written.
    pub outputs: Vec<std::path::PathBuf>,
}

/// A pass: the leading wheelset's positions, every sensor's noisy
/// readings and each wheelset's true loaded profile.
struct Pass {
    t: Vec<f64>,
    x_lead: Vec<f64>,
    readings: Vec<Vec<f64>>,
    profiles: Vec<Vec<f64>>,
}

fn ride(o: &TrainOptions, coach: &Description, loss: f64, seed: u64) -> Result<Pass, Error> {
    let fail = |e: String| Error::Input(format!("train: {e}"));
    let geometry = o
        .geometry_class
        .map(|class| {
            GeometrySpec {
                class,
                seed: o.seed,
                ..GeometrySpec::default()
            }
            .generate()
            .map_err(|e| fail(e.to_string()))
        })
        .transpose()?;
    let steps = ((LEAD_END - LEAD_START) / (o.speed * o.dt)).round() as usize;
    let mut p = match &o.fmu_dir {
        Some(dir) => through_fmus(o, dir, coach, loss, steps)?,
        None => in_process(o, coach, loss, geometry, steps)?,
    };
    for (i, (series, sensor)) in p.readings.iter_mut().zip(&coach.sensors).enumerate() {
        let std = match sensor {
            Sensor::RateGyro { .. } => o.noise.1,
            Sensor::Accelerometer { .. } => o.noise.0,
        };
        if std > 0.0 {
            for (r, e) in series
                .iter_mut()
                .zip(white_noise(seed + 31 * i as u64, std, p.t.len()))
            {
                *r += e;
            }
        }
    }
    Ok(p)
}

/// The passes' samples through Coach.fmu and Track.fmu.
fn through_fmus(
    o: &TrainOptions,
    dir: &Path,
    coach: &Description,
    loss: f64,
    steps: usize,
) -> Result<Pass, Error> {
    let run = coach_track(
        dir,
        &CoachTrackOptions {
            speed: o.speed,
            dt: o.dt,
            x_start: LEAD_START,
            steps,
            damage: (o.damage.0, o.damage.1, loss),
            geometry: o.geometry_class.map(|class| (class, o.seed)),
        },
    )?;
    // The FMU's sensors by name, in the description's order.
    let index: Vec<usize> = coach
        .sensors
        .iter()
        .map(|s| {
            crate::coach_cosim::SENSORS
                .iter()
                .position(|n| *n == s.name())
                .ok_or_else(|| Error::Input(format!("train: Coach.fmu has no sensor {}", s.name())))
        })
        .collect::<Result<_, _>>()?;
    Ok(Pass {
        t: run.iter().map(|s| s.t).collect(),
        x_lead: run.iter().map(|s| s.x[0]).collect(),
        readings: index
            .iter()
            .map(|&i| run.iter().map(|s| s.readings[i]).collect())
            .collect(),
        profiles: (0..4)
            .map(|j| run.iter().map(|s| s.w[j]).collect())
            .collect(),
    })
}

/// The passes' samples from the core's monolithic vehicle–track solver.
fn in_process(
    o: &TrainOptions,
    coach: &Description,
    loss: f64,
    geometry: Option<driveby_core::profile::road::Profile>,
    steps: usize,
) -> Result<Pass, Error> {
    let fail = |e: String| Error::Input(format!("train: {e}"));
    let mut sim = DescribedTrack::new(
        coach.clone(),
        track(o, loss),
        geometry,
        LEAD_START,
        9.81,
        2.0,
        0.5,
        None,
    )
    .map_err(|e| fail(e.to_string()))?;
    let mut p = Pass {
        t: Vec::with_capacity(steps + 1),
        x_lead: Vec::with_capacity(steps + 1),
        readings: vec![Vec::with_capacity(steps + 1); coach.sensors.len()],
        profiles: vec![Vec::with_capacity(steps + 1); coach.wheels.len()],
    };
    for k in 0..=steps {
        let s = if k == 0 {
            sim.sample().clone()
        } else {
            let x = LEAD_START + o.speed * o.dt * k as f64;
            sim.step(o.dt, x).map_err(|e| fail(e.to_string()))?.clone()
        };
        p.t.push(s.t);
        p.x_lead.push(s.x[0]);
        for (series, r) in p.readings.iter_mut().zip(&s.readings) {
            series.push(*r);
        }
        for (series, y) in p.profiles.iter_mut().zip(s.profile()) {
            series.push(y);
        }
    }
    Ok(p)
}

/// The pass CSV a logger on the coach writes: time, position (the
/// leading wheelset's), every sensor, and each wheelset's true loaded
/// profile (`y_true_1` … , which `estimate` does not read).
fn pass_csv(coach: &Description, p: &Pass) -> String {
    let mut s = String::from("time,position");
    for sensor in &coach.sensors {
        s += ",";
        s += sensor.name();
    }
    for j in 1..=coach.wheels.len() {
        let _ = write!(s, ",y_true_{j}");
    }
    s += "\n";
    for k in 0..p.t.len() {
        let _ = write!(s, "{},{}", p.t[k], p.x_lead[k]);
        for series in p.readings.iter().chain(&p.profiles) {
            let _ = write!(s, ",{}", series[k]);
        }
        s += "\n";
    }
    s
}

/// The wheelsets' mean true loaded profile at `x` (those that ran there).
fn true_line(coach: &Description, p: &Pass, x: &[f64]) -> Vec<f64> {
    let lead = coach.wheels.iter().map(|w| w.x).fold(f64::MIN, f64::max);
    x.iter()
        .map(|&xi| {
            let mut values = Vec::new();
            for (wheel, profile) in coach.wheels.iter().zip(&p.profiles) {
                let behind = lead - wheel.x;
                let pos = |k: usize| p.x_lead[k] - behind;
                let k = p.x_lead.partition_point(|v| v - behind < xi);
                if k > 0 && k < p.x_lead.len() {
                    let t = (xi - pos(k - 1)) / (pos(k) - pos(k - 1));
                    values.push(profile[k - 1] + t * (profile[k] - profile[k - 1]));
                }
            }
            values.iter().sum::<f64>() / values.len().max(1) as f64
        })
        .collect()
}

/// The coach's sensor sets of the report.
fn sets(coach: &Description) -> [(&'static str, Description); 3] {
    let with = |keep: &dyn Fn(&str) -> bool| {
        let mut d = coach.clone();
        d.sensors.retain(|s| keep(s.name()));
        d
    };
    [
        ("body", with(&|n| n == "acc_s" || n == "pitch_rate")),
        ("bogies", with(&|n| !n.starts_with("acc_axle"))),
        ("axle_boxes", coach.clone()),
    ]
}

/// Runs the train case into `out`.
pub fn train(o: &TrainOptions, out: &Path) -> Result<TrainReport, Error> {
    for (name, v, ok) in [
        (
            "--speed",
            o.speed,
            o.speed.is_finite() && o.speed > 0.0 && o.speed <= 100.0,
        ),
        (
            "--damage-loss",
            o.damage.2,
            o.damage.2 > 0.0 && o.damage.2 < 1.0,
        ),
        (
            "--damage-start",
            o.damage.0,
            o.damage.0 < o.damage.1 && o.damage.0 >= 25.0 && o.damage.1 <= 90.0,
        ),
    ] {
        if !ok {
            return Err(Error::Input(format!(
                "train: {name} {v} is out of range (speed in (0, 100] m/s; a loss in (0, 1); the zone within 25-90 m of the 140 m track, start before end)"
            )));
        }
    }
    let coach = Description::coach();
    let healthy = ride(o, &coach, 0.0, o.seed * 1000)?;
    let damaged = ride(o, &coach, o.damage.2, o.seed * 1000 + 500)?;
    std::fs::create_dir_all(out).map_err(|e| Error::Output {
        path: out.to_path_buf(),
        message: e.to_string(),
    })?;
    let files = [
        ("train_healthy.pass.csv", pass_csv(&coach, &healthy)),
        ("train_damaged.pass.csv", pass_csv(&coach, &damaged)),
    ];
    for (name, text) in &files {
        std::fs::write(out.join(name), text).map_err(|e| Error::Output {
            path: out.join(name),
            message: e.to_string(),
        })?;
    }
    let w = static_wheel_loads(&coach, 9.81).map_err(|e| Error::Input(e.to_string()))?;
    let rail_load = 0.5 * w.iter().sum::<f64>() / w.len() as f64;
    let curve =
        ComplianceCurve::for_track(&track(o, 0.0)).map_err(|e| Error::Input(e.to_string()))?;
    let behind = coach.wheels.iter().map(|w| w.x).fold(f64::MIN, f64::max)
        - coach.wheels.iter().map(|w| w.x).fold(f64::MAX, f64::min);
    let every = (LEAD_START, LEAD_END - behind);
    let options = EstimateOptions {
        start: driveby_core::estimate::kalman::Start::Rest,
        ..EstimateOptions::defaults(Surface::Coach)
    };
    let estimated = |d: &Description, file: &str| {
        estimate_described_with(
            &out.join(file),
            "coach",
            d,
            0.0,
            &options,
            Observability::Reported,
        )
        .map_err(Error::from)
    };
    let within = |x: &[f64]| {
        (
            x.partition_point(|v| *v < every.0),
            x.partition_point(|v| *v <= every.1),
        )
    };
    let mut reports = Vec::new();
    let mut panels = Vec::new();
    let mut true_zone = None;
    for (name, d) in sets(&coach) {
        let h = estimated(&d, "train_healthy.pass.csv")?;
        let g = estimated(&d, "train_damaged.pass.csv")?;
        let (a, b) = within(&h.x);
        let x = &h.x[a..b];
        let zone = changed_zone(x, &h.y[a..b], &g.y[a..b], rail_load, &curve);
        let (th, tg) = (
            true_line(&coach, &healthy, x),
            true_line(&coach, &damaged, x),
        );
        if true_zone.is_none() {
            true_zone = changed_zone(x, &th, &tg, rail_load, &curve);
        }
        let err: Vec<f64> = g.y[a..b].iter().zip(&tg).map(|(e, t)| e - t).collect();
        let dx = x[1] - x[0];
        let band = |v: &[f64]| {
            band_pass(v, dx, BAND.0, BAND.1)
                .map(|b| rms(&b))
                .unwrap_or(f64::NAN)
        };
        let band_error_pct = 100.0 * band(&remove_polynomial(&err, 3)) / band(&tg);
        // The figure: the change each set sees, less its running median,
        // against the true change.
        let window = (20.0 / dx).round() as usize;
        let change = |d: &[f64], h: &[f64]| {
            let diff: Vec<f64> = d.iter().zip(h).map(|(a, b)| a - b).collect();
            residual_from_median(&diff, window)
        };
        let mm = |v: Vec<f64>| x.iter().zip(v).map(|(&x, y)| (x, y * 1e3)).collect();
        panels.push(Panel {
            caption: match name {
                "body" => "The car body's accelerometer and gyro".to_string(),
                "bogies" => "With the bogie frames' (six sensors)".to_string(),
                _ => "With the four axle boxes' too (ten sensors)".to_string(),
            },
            series: vec![
                Series::new(
                    "true loaded profile's change",
                    TRUTH,
                    2,
                    mm(change(&tg, &th)),
                ),
                Series::new(
                    "calculated change",
                    CALCULATED,
                    1,
                    mm(change(&g.y[a..b], &h.y[a..b])),
                ),
            ],
        });
        reports.push(SetReport {
            name,
            sensors: d.sensors.iter().map(|s| s.name().to_string()).collect(),
            zone,
            band_error_pct,
        });
    }
    let mut report = TrainReport {
        vehicle: "coach",
        speed: o.speed,
        damage: o.damage,
        rail_load_n: rail_load,
        every_wheelset_m: every,
        true_zone,
        sets: reports,
        outputs: Vec::new(),
    };
    let figure = Figure {
        x_label: "position along the track (m)".into(),
        y_label: "change, less its 20 m median (mm)".into(),
        panels,
        shade: Some((
            o.damage.0,
            o.damage.1,
            format!("{:.0} % support loss", 100.0 * o.damage.2),
        )),
    };
    let written = write_together(out, "train", &[], &figure)?;
    report.outputs = files
        .iter()
        .map(|(n, _)| out.join(n))
        .chain(written)
        .collect();
    report.outputs.push(out.join("train.json"));
    write_json(&out.join("train.json"), &report)?;
    Ok(report)
}
