//! `driveby calibrate PASS.csv --profile KNOWN.csv`: the vehicle's
//! parameters from a recorded pass (the `estimate` format) over a section
//! whose profile is surveyed (the core's `calibrate`). Writes
//! `vehicle.toml` (every Table 1 name, for `--vehicle-params` and the
//! FMUs' parameters), `calibration.json` (estimates, standard errors, the
//! combinations the pass determines, the residuals' statistics),
//! `calibration.csv` (measured and modelled signals) and a figure.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use driveby_core::estimate::kalman::{KalmanParams, Start};
use driveby_core::identify::calibrate::{
    calibrate, CalibrateOptions, Calibration, ParameterEstimate,
};
use driveby_core::identify::consistency::{
    calibrate_without_survey, Consistency, ConsistencyOptions,
};
use driveby_core::profile::road::Profile;
use driveby_core::HalfCarParams;
use plotters::style::RGBColor;
use serde::Serialize;

use crate::output::{write_texts_together, write_together};
use crate::plot::{Figure, Panel, Series};
use crate::Error;
use driveby_app::estimate::noise_from_data;
use driveby_app::recorded::Pass;

/// What `calibrate` is asked.
#[derive(Debug, Clone)]
pub struct CalibrateInput {
    /// The pass file.
    pub pass: PathBuf,
    /// The surveyed profile file (x, y); None: `--self`, no survey.
    pub profile: Option<PathBuf>,
    /// The start vehicle (Table 1's column, with any `--vehicle-params`).
    pub start: HalfCarParams,
    /// `--fix NAME[=VALUE]`: held parameters, at VALUE if given.
    pub fixed: Vec<String>,
    /// The sensors' noise, if known (m/s², rad/s).
    pub noise: Option<(f64, f64)>,
    /// Internal model steps per sample.
    pub substeps: usize,
}

/// The JSON summary.
#[derive(Debug, Clone, Serialize)]
pub struct CalibrateReport {
    /// The pass file.
    pub pass: PathBuf,
    /// The survey file.
    pub profile: PathBuf,
    /// Samples used.
    pub samples: usize,
    /// The front axle's first and last position, m.
    pub x_front_m: (f64, f64),
    /// The options the core ran with.
    pub options: CalibrateOptions,
    /// Whether the noise was given or estimated (by maximum likelihood).
    pub noise_given: bool,
    /// What the held parameters mean.
    pub held_note: String,
    /// The result.
    pub calibration: Calibration,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

/// Parses `--fix` values: the names to hold, and the start vehicle with
/// any given values put in.
fn held(start: HalfCarParams, fixed: &[String]) -> Result<(Vec<String>, HalfCarParams), Error> {
    let mut values = start.named().map(|(_, v)| v);
    let all = start.named().map(|(n, _)| n);
    let mut names = Vec::new();
    for f in fixed {
        let (name, value) = match f.split_once('=') {
            Some((n, v)) => {
                let x: f64 = v
                    .trim()
                    .parse()
                    .map_err(|_| Error::Input(format!("--fix {f}: {v:?} is not a number")))?;
                (n.trim(), Some(x))
            }
            None => (f.trim(), None),
        };
        let i = all.iter().position(|n| *n == name).ok_or_else(|| {
            Error::Input(format!(
                "--fix {f}: unknown vehicle parameter {name} (expected one of {})",
                all.join(", ")
            ))
        })?;
        if let Some(x) = value {
            values[i] = x;
            // The wheelbase is held: moving one distance moves the other.
            match i {
                10 => values[11] = start.wheelbase() - x,
                11 => values[10] = start.wheelbase() - x,
                _ => {}
            }
        }
        names.push(name.to_string());
    }
    if names.is_empty() {
        names.push("m_s".into());
    }
    let p = HalfCarParams::from_array(values);
    p.validate()
        .map_err(|e| Error::Input(format!("--fix: {e}")))?;
    Ok((names, p))
}

/// The noise: given (checked), or the data's as starting weights.
fn noise(input: &CalibrateInput, pass: &Pass) -> Result<(f64, f64), Error> {
    Ok(match input.noise {
        Some((a, r)) if a.is_finite() && a > 0.0 && r.is_finite() && r > 0.0 => (a, r),
        Some((a, r)) => {
            return Err(Error::Input(format!(
                "--noise-acc {a} and --noise-pitch-rate {r} must be finite and > 0"
            )))
        }
        // Starting weights only: the fit's maximum likelihood replaces them.
        None => (
            noise_from_data(&pass.acc_s).max(1e-6),
            noise_from_data(&pass.pitch_rate).max(1e-9),
        ),
    })
}

/// Runs the calibration over a survey into `dir`.
pub fn run(input: &CalibrateInput, pass: &Pass, dir: &Path) -> Result<CalibrateReport, Error> {
    let Some(profile_file) = &input.profile else {
        return Err(Error::Input(
            "calibrate needs --profile KNOWN.csv (the surveyed section's x, y), or --self".into(),
        ));
    };
    let profile = Profile::from_csv_file(profile_file)
        .map_err(|e| Error::Input(format!("{}: {e}", profile_file.display())))?;
    let (fixed, start) = held(input.start, &input.fixed)?;
    let noise = noise(input, pass)?;
    let options = CalibrateOptions {
        fixed,
        substeps: input.substeps,
        noise,
        estimate_noise: input.noise.is_none(),
        ..CalibrateOptions::default()
    };
    let rigid = pass.rigid();
    let c = calibrate(start, &rigid, &profile, &options)
        .map_err(|e| Error::Input(format!("calibrate: {e}")))?;
    let held_note = held_note(&c);
    let texts = vec![
        ("vehicle.toml".to_string(), toml(input, &c, &held_note)),
        ("calibration.csv".to_string(), csv(pass, &c)),
    ];
    let mut outputs = write_together(dir, "calibration", &texts, &figure(pass, &c))?;
    let json = dir.join("calibration.json");
    outputs.insert(2, json.clone());
    let n = pass.x_front.len();
    let report = CalibrateReport {
        pass: input.pass.clone(),
        profile: profile_file.clone(),
        samples: n,
        x_front_m: (pass.x_front[0], pass.x_front[n - 1]),
        options,
        noise_given: input.noise.is_some(),
        held_note,
        calibration: c,
        outputs,
    };
    crate::output::write_json(&json, &report)?;
    Ok(report)
}

fn held_note(c: &Calibration) -> String {
    held_text(&c.parameters, c.params.wheelbase())
}

fn held_text(parameters: &[ParameterEstimate], wheelbase: f64) -> String {
    let held: Vec<String> = parameters
        .iter()
        .filter(|p| !p.free && p.name != "D_2" && p.name != "D_1")
        .map(|p| format!("{} = {}", p.name, p.value))
        .collect();
    format!(
        "held: {}, and the wheelbase D_1 + D_2 = {} m. Scaling every mass, stiffness and \
         damping by one factor does not change the response: these values are right up to \
         that factor (fix a parameter whose true value you know, e.g. --fix m_s=VALUE from a \
         weighbridge). The profile estimators are invariant under the same factor.",
        held.join(", "),
        wheelbase
    )
}

fn toml(input: &CalibrateInput, c: &Calibration, note: &str) -> String {
    let mut s = header(input, note);
    let _ = writeln!(
        s,
        "# residual RMS {:.3e} m/s^2, {:.3e} rad/s; sensor biases {:.3e} +- {:.1e} m/s^2, {:.3e} +- {:.1e} rad/s",
        c.residual_rms.0, c.residual_rms.1, c.bias.0, c.bias_std.0, c.bias.1, c.bias_std.1
    );
    s + &values(&c.parameters)
}

fn header(input: &CalibrateInput, note: &str) -> String {
    let mut s = match &input.profile {
        Some(p) => format!(
            "# driveby calibrate {} --profile {}\n",
            input.pass.display(),
            p.display()
        ),
        None => format!("# driveby calibrate {} --self\n", input.pass.display()),
    };
    for line in textwrap(note, 90) {
        let _ = writeln!(s, "# {line}");
    }
    s
}

fn values(parameters: &[ParameterEstimate]) -> String {
    let mut s = String::new();
    for p in parameters {
        let comment = if p.free {
            format!("+- {:.3e} (start {})", p.std_error, p.start)
        } else {
            "held".into()
        };
        let _ = writeln!(s, "{} = {:?}  # {comment}", p.name, p.value);
    }
    s
}

fn textwrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let last = lines.last_mut().expect("one line at least");
        if !last.is_empty() && last.len() + 1 + word.len() > width {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

fn csv(pass: &Pass, c: &Calibration) -> String {
    let mut s = String::from("time,x_front,acc_s,acc_s_model,pitch_rate,pitch_rate_model\n");
    for (k, r) in c.residuals.iter().enumerate() {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{}",
            pass.t[k],
            pass.x_front[k],
            pass.acc_s[k],
            pass.acc_s[k] - r.0,
            pass.pitch_rate[k],
            pass.pitch_rate[k] - r.1
        );
    }
    s
}

const MEASURED: RGBColor = RGBColor(150, 150, 150);
const MODEL: RGBColor = RGBColor(30, 90, 200);
const RESIDUAL: RGBColor = RGBColor(210, 30, 30);

fn figure(pass: &Pass, c: &Calibration) -> Figure {
    let x = &pass.x_front;
    let series = |label: &str, color, values: Vec<f64>| Series {
        label: label.into(),
        color,
        width: 1,
        points: x.iter().copied().zip(values).collect(),
    };
    let acc_model = (0..x.len())
        .map(|k| pass.acc_s[k] - c.residuals[k].0)
        .collect();
    let rate_model = (0..x.len())
        .map(|k| 1e3 * (pass.pitch_rate[k] - c.residuals[k].1))
        .collect();
    Figure {
        x_label: "front axle x (m)".into(),
        y_label: "m/s^2 | mrad/s".into(),
        panels: vec![
            Panel {
                caption: "bounce acceleration (m/s^2): measured and the calibrated model".into(),
                series: vec![
                    series("measured", MEASURED, pass.acc_s.clone()),
                    series("calibrated model", MODEL, acc_model),
                ],
            },
            Panel {
                caption: "pitch rate (mrad/s): measured and the calibrated model".into(),
                series: vec![
                    series(
                        "measured",
                        MEASURED,
                        pass.pitch_rate.iter().map(|v| 1e3 * v).collect(),
                    ),
                    series("calibrated model", MODEL, rate_model),
                ],
            },
            Panel {
                caption: format!(
                    "residuals: RMS {:.2e} m/s^2 and {:.2e} rad/s (x 100), lag-1 correlation {:.2} and {:.2}",
                    c.residual_rms.0, c.residual_rms.1, c.residual_lag1.0, c.residual_lag1.1
                ),
                series: vec![
                    series(
                        "acceleration",
                        RESIDUAL,
                        c.residuals.iter().map(|r| r.0).collect(),
                    ),
                    series(
                        "pitch rate x 100",
                        MODEL,
                        c.residuals.iter().map(|r| 100.0 * r.1).collect(),
                    ),
                ],
            },
        ],
        shade: None,
    }
}

/// The JSON summary of `--self`.
#[derive(Debug, Clone, Serialize)]
pub struct SelfReport {
    /// The pass file.
    pub pass: PathBuf,
    /// Samples used.
    pub samples: usize,
    /// The front axle's first and last position, m.
    pub x_front_m: (f64, f64),
    /// The smoothers' noise (m/s², rad/s), and whether it was given.
    pub noise: (f64, f64),
    /// See `noise`.
    pub noise_given: bool,
    /// What the held parameters mean.
    pub held_note: String,
    /// What this finds and what it does not.
    pub caution: &'static str,
    /// The result.
    pub consistency: Consistency,
    /// The files written.
    pub outputs: Vec<PathBuf>,
}

const SELF_CAUTION: &str = "without a survey only the axles' agreement a wheelbase apart \
    informs the fit, and that criterion is biased: a wrong vehicle can make the two estimates \
    agree better than the true one. Measured on one 110 m pass (tests/calibrate.rs): the body \
    (I_s, K_s2, D_1) within 0.5 %, the unsprung masses and tyres 15-25 % off, the front damper \
    not moved; the next road's band error 12.9 % against 48 % with Table 1 and 5.5 % with the \
    true vehicle. The standard errors ignore that bias. Calibrate over a survey where you can.";

/// `--self`: the vehicle whose front and rear estimates agree, into `dir`.
pub fn run_self(input: &CalibrateInput, pass: &Pass, dir: &Path) -> Result<SelfReport, Error> {
    let (fixed, start) = held(input.start, &input.fixed)?;
    let noise = noise(input, pass)?;
    let n = pass.x_front.len();
    let mean_speed = (pass.x_front[n - 1] - pass.x_front[0]) / (pass.t[n - 1] - pass.t[0]);
    let options = ConsistencyOptions {
        fixed,
        kalman: KalmanParams {
            noise_acc: noise.0,
            noise_pitch_rate: noise.1,
            speed: mean_speed,
            // A recorded pass is cut out of a ride.
            start: Start::Moving,
            ..KalmanParams::default()
        },
        ..ConsistencyOptions::default()
    };
    let rigid = pass.rigid();
    let c = calibrate_without_survey(start, &pass.t, &rigid, &options)
        .map_err(|e| Error::Input(format!("calibrate --self: {e}")))?;
    let held_note = held_text(&c.parameters, c.params.wheelbase());
    let mut toml = header(input, &held_note);
    for line in textwrap(SELF_CAUTION, 90) {
        let _ = writeln!(toml, "# {line}");
    }
    let _ = writeln!(
        toml,
        "# front - rear mismatch, 1-30 m band RMS: {:.3e} m with the start vehicle, {:.3e} m with this one",
        c.mismatch_start, c.mismatch
    );
    toml += &values(&c.parameters);
    let json = dir.join("calibration.json");
    let mut report = SelfReport {
        pass: input.pass.clone(),
        samples: n,
        x_front_m: (pass.x_front[0], pass.x_front[n - 1]),
        noise,
        noise_given: input.noise.is_some(),
        held_note,
        caution: SELF_CAUTION,
        consistency: c,
        outputs: vec![dir.join("vehicle.toml"), json.clone()],
    };
    let text = serde_json::to_string_pretty(&report).map_err(|e| Error::Output {
        path: json.clone(),
        message: e.to_string(),
    })? + "\n";
    report.outputs = write_texts_together(
        dir,
        &[
            ("vehicle.toml".to_string(), toml),
            ("calibration.json".to_string(), text),
        ],
    )?;
    Ok(report)
}
