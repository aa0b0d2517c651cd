//! The `field` case: a pass whose data the estimators' own model did not
//! make. The half-car rides the road with `--truth-substeps` internal
//! steps per sensor period (the core's `Truth`), at a constant speed or
//! along `--speed-profile`, and a sensor model with noise and bias samples
//! it. The pass is written as a recorded pass (`field.pass.csv`, the
//! format of `driveby estimate`) and the road as a profile
//! (`field.road.csv`, x and y), and every method estimates it through
//! the same code as `driveby estimate`. Runs in-process: no FMU.

use std::fmt::Write as _;
use std::path::Path;

use driveby_core::estimate::kalman::{BiasPrior, Start, RIGID_NOISE_FLOOR};
use driveby_core::profile::road::{Profile, RoadSpec};
use driveby_core::signal::band::{band_error, band_pass, BAND};
use driveby_core::vehicle::sensors::{Sensor, Sensors, SpeedProfile};
use driveby_core::HalfCarParams;
use plotters::style::RGBColor;
use serde::Serialize;

use crate::cosim::{self, Options, RoadOptions};
use crate::output::write_json;
use crate::plot::{self, Figure, Panel, Series};
use crate::Error;
use driveby_app::estimate::{self, EstimateOptions, Method, Surface, ROAD_PRIOR};
use driveby_app::simulate::{simulate_pass, Simulated};

/// What makes the field data.
#[derive(Debug, Clone, Serialize)]
pub struct FieldOptions {
    /// Internal steps of the truth per sensor period.
    pub truth_substeps: usize,
    /// Constant sensor biases (accelerometer m/s², gyroscope rad/s).
    pub bias: (f64, f64),
    /// The bias prior of the road smoother.
    pub bias_prior: BiasPrior,
    /// Spacing of the estimate's grid, m.
    pub grid: f64,
}

/// One method's result on the field pass.
#[derive(Debug, Clone, Serialize)]
pub struct MethodResult {
    /// The method, as the figure names it.
    pub method: String,
    /// Band RMS of estimate − truth under the front axle, % of the truth's.
    pub band_error_percent: f64,
    /// Largest |estimate − truth|, m (the Kalman estimate's level is not
    /// observable, so this is large for it by design).
    pub max_error_m: f64,
}

/// The field case's report.
#[derive(Debug, Clone, Serialize)]
pub struct FieldReport {
    /// How the data were made.
    pub options: FieldOptions,
    /// Sensor white noise (m/s², rad/s).
    pub noise: (f64, f64),
    /// Speed range, m/s.
    pub speed_min_max: (f64, f64),
    /// Front-axle start and end, m.
    pub x_front_m: (f64, f64),
    /// Band RMS of the true profile, m.
    pub band_rms_m: f64,
    /// Every method.
    pub methods: Vec<MethodResult>,
    /// The biases the joint smoother found.
    pub bias_found: Option<(f64, f64)>,
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |e| Error::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Runs the field case into `out`.
pub fn field(
    o: &Options,
    r: &RoadOptions,
    f: &FieldOptions,
    out: &Path,
) -> Result<FieldReport, Error> {
    let params = cosim::vehicle(o, HalfCarParams::ROAD)?;
    let x_start = o.x_start.unwrap_or(params.wheelbase() + 1.0);
    let x_end = o.x_end.unwrap_or(x_start + 100.0);
    if !(x_start - params.wheelbase() >= 0.0 && x_end > x_start + 10.0) {
        return Err(Error::Input(format!(
            "field: need x_start >= the wheelbase ({} m) and x_end > x_start + 10 m, got {x_start}, {x_end}",
            params.wheelbase()
        )));
    }
    let speed = match &o.speed_profile {
        Some(p) => p.clone(),
        None => {
            SpeedProfile::constant(o.speed).map_err(|e| Error::Input(format!("--speed: {e}")))?
        }
    };
    let profile = match &r.profile {
        Some(file) => Profile::from_csv_file(file)
            .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?,
        None => RoadSpec {
            gd_n0: r.gd_n0,
            seed: r.seed,
            length: x_end + 10.0,
            ..RoadSpec::default()
        }
        .generate()
        .map_err(|e| Error::Input(format!("road: {e}")))?,
    };
    let noise = (o.estimation.noise_acc, o.estimation.noise_pitch_rate);
    let sensors = Sensors {
        acc: Sensor {
            noise: noise.0,
            bias: f.bias.0,
            ..Sensor::default()
        },
        pitch_rate: Sensor {
            noise: noise.1,
            bias: f.bias.1,
            ..Sensor::default()
        },
        seed: o.estimation.seed,
    };
    let Simulated { pass, y_true } = simulate_pass(
        params,
        &profile,
        &speed,
        (x_start, x_end),
        o.dt,
        f.truth_substeps,
        &sensors,
    )?;
    std::fs::create_dir_all(out).map_err(io(out))?;
    let pass_file = out.join("field.pass.csv");
    let mut csv = String::from("time,acc_s,pitch_rate,speed,position,y_1_true,y_2_true\n");
    for (k, speed) in pass.speed.iter().enumerate() {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{}",
            pass.t[k],
            pass.acc_s[k],
            pass.pitch_rate[k],
            speed,
            pass.x_front[k],
            y_true[k].0,
            y_true[k].1
        );
    }
    std::fs::write(&pass_file, csv).map_err(io(&pass_file))?;
    // The road ridden, as a survey of the section would give it: the known
    // profile `calibrate` takes, and a line that more rides can share
    // (`field --profile`).
    let road_file = out.join("field.road.csv");
    let mut csv = String::from("x,y\n");
    for (x, y) in profile.xs().iter().zip(profile.ys()) {
        let _ = writeln!(csv, "{x},{y}");
    }
    std::fs::write(&road_file, csv).map_err(io(&road_file))?;
    let base = EstimateOptions {
        surface: Surface::Road,
        params,
        method: Method::Kalman,
        noise_acc: Some(noise.0.max(RIGID_NOISE_FLOOR.0)),
        noise_pitch_rate: Some(noise.1.max(RIGID_NOISE_FLOOR.1)),
        prior_gd_n0: Some(o.estimation.prior_gd_n0.unwrap_or(ROAD_PRIOR)),
        bias: f.bias_prior,
        grid: f.grid,
        damped_gamma: o.estimation.damped_gamma,
        direct_y_start: y_true[0],
        // The simulation starts at rest, and knows it (as it knows y_start).
        start: Start::Rest,
        sensor_offset: 0.0,
        with_std: true,
        per_wheel: false,
        progress: false,
    };
    let runs = [
        ("joint kalman (bias states)", base),
        (
            "joint kalman, no bias states",
            EstimateOptions {
                bias: BiasPrior::default(),
                ..base
            },
        ),
        (
            "per-axle kalman (bias states)",
            EstimateOptions {
                surface: Surface::Track,
                per_wheel: true,
                ..base
            },
        ),
        (
            "direct",
            EstimateOptions {
                method: Method::Direct,
                ..base
            },
        ),
        (
            "damped direct",
            EstimateOptions {
                method: Method::Damped,
                ..base
            },
        ),
    ];
    let mut methods = Vec::new();
    let mut panels = Vec::new();
    let mut bias_found = None;
    let mut band_rms = 0.0;
    for (name, opts) in runs {
        let e = estimate::estimate(&pass, &pass_file, &opts)?;
        let truth: Vec<f64> =
            e.x.iter()
                .map(|x| profile.elevation(*x))
                .collect::<Result<_, _>>()
                .map_err(|err| Error::Input(format!("field: {err}")))?;
        let (err, rms) = band_error(&e.x, &e.y, &truth, f.grid, BAND)
            .map_err(|err| Error::Input(format!("band error: {err}")))?;
        band_rms = rms;
        let max =
            e.y.iter()
                .zip(&truth)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
        if name.starts_with("joint kalman (") {
            bias_found = e.summary.bias_estimate;
        }
        let banded =
            |ys: &[f64]| band_pass(ys, f.grid, BAND.0, BAND.1).unwrap_or_else(|_| ys.to_vec());
        let pts = |ys: Vec<f64>| -> Vec<(f64, f64)> {
            e.x.iter().zip(ys).map(|(x, y)| (*x, y * 1e3)).collect()
        };
        if name != "joint kalman, no bias states" || f.bias != (0.0, 0.0) {
            panels.push(Panel {
                caption: format!(
                    "{name}: 1-30 m band error {:.3} % of the band RMS {:.2} mm",
                    100.0 * err / rms,
                    rms * 1e3
                ),
                series: vec![
                    Series {
                        label: "true profile".into(),
                        color: RGBColor(30, 30, 30),
                        width: 1,
                        points: pts(banded(&truth)),
                    },
                    Series {
                        label: name.into(),
                        color: RGBColor(220, 50, 40),
                        width: 0,
                        points: pts(banded(&e.y)),
                    },
                ],
            });
        }
        methods.push(MethodResult {
            method: name.into(),
            band_error_percent: 100.0 * err / rms,
            max_error_m: max,
        });
    }
    plot::save(
        &Figure {
            x_label: "position of the front axle x (m)".into(),
            y_label: "profile in the 1-30 m band (mm)".into(),
            panels,
            shade: None,
        },
        &out.join("field"),
    )?;
    let report = FieldReport {
        options: f.clone(),
        noise,
        speed_min_max: (
            pass.speed.iter().copied().fold(f64::MAX, f64::min),
            pass.speed.iter().copied().fold(f64::MIN, f64::max),
        ),
        x_front_m: (pass.x_front[0], pass.x_front[pass.x_front.len() - 1]),
        band_rms_m: band_rms,
        methods,
        bias_found,
    };
    write_json(&out.join("field.json"), &report)?;
    Ok(report)
}
