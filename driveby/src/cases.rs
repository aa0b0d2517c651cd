//! The paper's three cases (road, track, damage) as complete jobs: run, write CSV, JSON
//! and figures into the output folder, return the summary.

use std::path::{Path, PathBuf};

use driveby_core::HalfCarParams;
use serde::Serialize;

use crate::cosim::{self, Coupling, Options, RawRun, RoadOptions, Run, TrackOptions};
use crate::estimation::{self, EstimationReport};
use crate::output::{write_csv, write_json, write_pass, RunSummary};
use crate::plot::{
    self, Figure, Panel, Series, CALCULATED as CALC, SECOND as HEALTHY, TRUTH as TRUE,
};
use crate::Error;
use driveby_app::estimate::Method;
use driveby_core::assess::damage::{self, Zone};
use driveby_core::signal::band::{band_pass, BAND};
use driveby_core::signal::stats::residual_from_median;

/// The road case's report.
#[derive(Debug, Clone, Serialize)]
pub struct RoadReport {
    /// Run figures.
    #[serde(flatten)]
    pub run: RunSummary,
    /// Noise, method and the band errors.
    pub estimation: EstimationReport,
}

/// Coupling statistics of a track run.
#[derive(Debug, Clone, Serialize)]
pub struct CouplingReport {
    /// Scheme.
    pub mode: Coupling,
    /// Convergence tolerance on w, m (iterate only).
    pub tolerance_m: f64,
    /// Mean passes per communication point (the static start excluded).
    pub mean_passes: f64,
    /// Most passes at any point.
    pub max_passes: usize,
}

/// The track case's report.
#[derive(Debug, Clone, Serialize)]
pub struct TrackReport {
    /// Run figures (the true profile is the rail displacement under the wheels).
    #[serde(flatten)]
    pub run: RunSummary,
    /// How the loop was closed.
    pub coupling: CouplingReport,
    /// Max |w − w_monolithic| under each axle against the core's monolithic solver, m.
    pub monolithic_distance_m: [f64; 2],
    /// Noise, method and the band errors.
    pub estimation: EstimationReport,
}

/// The damage case's report.
#[derive(Debug, Clone, Serialize)]
pub struct DamageReport {
    /// The true zone, m, and its stiffness loss.
    pub true_zone: (f64, f64, f64),
    /// The healthy pass.
    pub healthy: TrackReport,
    /// The damaged pass.
    pub damaged: TrackReport,
    /// Zone from damaged − healthy calculated profile, per axle.
    pub zone_from_difference: [Option<Zone>; 2],
    /// Zone from the damaged pass alone against its running median, per axle.
    pub zone_single_pass: [Option<Zone>; 2],
    /// Zone from the difference (less its running median), both axles
    /// averaged on the same positions, as the best-fitting box.
    pub zone_from_difference_both_axles: Option<Zone>,
    /// Zone from the damaged pass's running-median residual, both axles, as the best-fitting box.
    pub zone_single_pass_both_axles: Option<Zone>,
    /// Running-median window of the single-pass variant, m.
    pub median_window_m: f64,
}

/// (position of `axle`, value in mm) for every sample of `run`.
fn points_mm(run: &Run, axle: usize, values: Vec<f64>) -> Vec<(f64, f64)> {
    run.samples
        .iter()
        .zip(values)
        .map(|(s, v)| (s.x[axle], v * 1e3))
        .collect()
}

/// True and calculated profile under each axle. The Kalman estimate's level
/// and longest waves are not observable (they drift within the prior), so
/// for it both are drawn in the 1–30 m band its error is judged in.
fn profile_figure(run: &Run, true_label: &str, e: &EstimationReport) -> Figure {
    let method = serde_json::to_value(e.options.method)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default();
    let in_band = e.options.method == Method::Kalman;
    let n = run.samples.len();
    let dx = if n > 1 {
        (run.samples[n - 1].x[0] - run.samples[0].x[0]) / (n - 1) as f64
    } else {
        1.0
    };
    let shown = |a: usize, f: &dyn Fn(&cosim::Sample) -> f64| -> Vec<(f64, f64)> {
        let y: Vec<f64> = run.samples.iter().map(f).collect();
        let y = if in_band {
            band_pass(&y, dx, BAND.0, BAND.1).unwrap_or(y)
        } else {
            y
        };
        points_mm(run, a, y)
    };
    let max_error = run.max_error();
    // A loaded track profile on healthy rail has almost nothing in the
    // band (a sleeper ripple below it): a share of that says nothing.
    let band = |a: usize| {
        if e.band_rms_m[a] < 1e-6 {
            format!(
                "no 1-30 m content to speak of (band RMS {:.1e} m)",
                e.band_rms_m[a]
            )
        } else {
            format!(
                "1-30 m band error {:.2} % of the band RMS {:.3} mm",
                e.band_error_percent[a],
                e.band_rms_m[a] * 1e3
            )
        }
    };
    let panels = (0..2)
        .map(|a| Panel {
            caption: format!(
                "Axle {}: {method}, max |error| {:.1e} m; {}",
                a + 1,
                max_error[a],
                band(a)
            ),
            series: vec![
                Series::new(true_label, TRUE, 1, shown(a, &|s| s.y_true[a])),
                Series::new("calculated profile", CALC, 0, shown(a, &|s| s.y_est[a])),
            ],
        })
        .collect();
    Figure {
        x_label: "position of the axle x (m)".into(),
        y_label: if in_band {
            "profile in the 1-30 m band (mm)".into()
        } else {
            "profile (mm)".into()
        },
        panels,
        shade: None,
    }
}

fn file(out: &Path, name: &str) -> PathBuf {
    out.join(name)
}

fn prepare(out: &Path) -> Result<(), Error> {
    std::fs::create_dir_all(out).map_err(|e| Error::Output {
        path: out.to_path_buf(),
        message: e.to_string(),
    })
}

/// Figure 2(a): Road → HalfCar → ProfileEstimator.
pub fn road(o: &Options, r: &RoadOptions, out: &Path) -> Result<RoadReport, Error> {
    prepare(out)?;
    let (run, estimation) = finished(o, cosim::road(o, r)?, true)?;
    write_csv(&file(out, "road.csv"), &run)?;
    write_pass(&file(out, "road.pass.csv"), &run)?;
    plot::save(
        &profile_figure(&run, "true profile", &estimation),
        &file(out, "road"),
    )?;
    let report = RoadReport {
        run: RunSummary::of(&run, o.dt, o.speed),
        estimation,
    };
    write_json(&file(out, "road.json"), &report)?;
    Ok(report)
}

/// The run with its profile filled in by the estimation, and its report.
fn finished(o: &Options, raw: RawRun, rigid: bool) -> Result<(Run, EstimationReport), Error> {
    if rigid {
        estimated(
            o,
            raw,
            HalfCarParams::ROAD,
            driveby_app::estimate::ROAD_PRIOR,
            true,
        )
    } else {
        estimated(
            o,
            raw,
            HalfCarParams::TRACK,
            driveby_app::estimate::FLAT_RAIL_PRIOR,
            false,
        )
    }
}

/// The run with its profile filled in by the estimation for the vehicle
/// `preset` (with the run's overrides) and the profile `prior`; `rigid`:
/// the two axles ride one profile.
pub(crate) fn estimated(
    o: &Options,
    raw: RawRun,
    preset: HalfCarParams,
    prior: f64,
    rigid: bool,
) -> Result<(Run, EstimationReport), Error> {
    let RawRun { mut run, estimator } = raw;
    let params = cosim::vehicle(o, preset)?;
    let report = estimation::finish(
        &mut run,
        &estimator,
        &o.estimation,
        params,
        o.speed,
        prior,
        rigid,
    )?;
    Ok((run, report))
}

fn track_report(
    o: &Options,
    tr: &TrackOptions,
    run: &Run,
    estimation: EstimationReport,
) -> Result<TrackReport, Error> {
    let points = &run.samples[1..];
    let mean = points.iter().map(|s| s.passes as f64).sum::<f64>() / points.len().max(1) as f64;
    Ok(TrackReport {
        run: RunSummary::of(run, o.dt, o.speed),
        coupling: CouplingReport {
            mode: tr.coupling,
            tolerance_m: tr.tolerance,
            mean_passes: mean,
            max_passes: points.iter().map(|s| s.passes).max().unwrap_or(0),
        },
        monolithic_distance_m: cosim::monolithic_distance(o, tr, run)?,
        estimation,
    })
}

/// Figure 2(b): HalfCar ↔ Track → ProfileEstimator on the healthy track
/// (or the damaged one, if `tr` says so).
pub fn track(o: &Options, tr: &TrackOptions, out: &Path) -> Result<(TrackReport, Run), Error> {
    prepare(out)?;
    let (run, estimation) = finished(o, cosim::track(o, tr)?, false)?;
    write_csv(&file(out, "track.csv"), &run)?;
    write_pass(&file(out, "track.pass.csv"), &run)?;
    plot::save(
        &profile_figure(
            &run,
            "true loaded profile (rail under the wheel)",
            &estimation,
        ),
        &file(out, "track"),
    )?;
    let report = track_report(o, tr, &run, estimation)?;
    write_json(&file(out, "track.json"), &report)?;
    Ok((report, run))
}

/// Figure 3 and the damage report. `healthy` reuses a healthy run of the
/// same options if the caller has one.
pub fn damage(
    o: &Options,
    tr: &TrackOptions,
    out: &Path,
    healthy: Option<(TrackReport, Run)>,
) -> Result<DamageReport, Error> {
    prepare(out)?;
    if tr.damage_loss.is_nan() || tr.damage_loss <= 0.0 {
        return Err(Error::Input(
            "the damage case needs --damage-loss > 0".into(),
        ));
    }
    let healthy_options = TrackOptions {
        damage_loss: 0.0,
        ..tr.clone()
    };
    let (healthy_report, healthy) = match healthy {
        Some(h) => h,
        None => {
            let (run, e) = finished(o, cosim::track(o, &healthy_options)?, false)?;
            (track_report(o, &healthy_options, &run, e)?, run)
        }
    };
    // A second pass has its own sensor noise.
    let second = Options {
        estimation: crate::estimation::Estimation {
            seed: o.estimation.seed ^ 0x005E_C04D_9A55,
            ..o.estimation
        },
        ..o.clone()
    };
    let (damaged, damaged_estimation) = finished(&second, cosim::track(&second, tr)?, false)?;
    write_csv(&file(out, "damage_healthy.csv"), &healthy)?;
    write_csv(&file(out, "damage_damaged.csv"), &damaged)?;
    write_pass(&file(out, "damage_healthy.pass.csv"), &healthy)?;
    write_pass(&file(out, "damage_damaged.pass.csv"), &damaged)?;

    let window_m = 20.0;
    let window = ((window_m / (o.speed * o.dt)).round() as usize).max(3);
    let mut from_diff = [None; 2];
    let mut single = [None; 2];
    let mut diff_residual: [Vec<f64>; 2] = Default::default();
    let mut single_residual: [Vec<f64>; 2] = Default::default();
    for a in 0..2 {
        let x: Vec<f64> = damaged.samples.iter().map(|s| s.x[a]).collect();
        let diff: Vec<f64> = damaged
            .samples
            .iter()
            .zip(&healthy.samples)
            .map(|(d, h)| d.y_est[a] - h.y_est[a])
            .collect();
        from_diff[a] = damage::zone(&x, &diff);
        diff_residual[a] = residual_from_median(&diff, window);
        let y: Vec<f64> = damaged.samples.iter().map(|s| s.y_est[a]).collect();
        single_residual[a] = residual_from_median(&y, window);
        single[a] = damage::zone(&x, &single_residual[a]);
    }
    let xs: [Vec<f64>; 2] =
        std::array::from_fn(|a| damaged.samples.iter().map(|s| s.x[a]).collect());
    let both = |r: &[Vec<f64>; 2]| {
        let (x, mean) = damage::both_axles(&xs[0], &r[0], &xs[1], &r[1]);
        damage::box_zone(&x, &mean, window * 3 / 4)
    };
    let diff_both = both(&diff_residual);
    let single_both = both(&single_residual);

    // With noisy sensors the estimate's level drifts (it is not observable):
    // the figure then shows what the detector sees, each pass less its
    // running median.
    let residuals = o.estimation.method == Method::Kalman;
    let drawn = |run: &Run, a: usize| -> Vec<(f64, f64)> {
        let y: Vec<f64> = run.samples.iter().map(|s| s.y_est[a]).collect();
        let y = if residuals {
            residual_from_median(&y, window)
        } else {
            y
        };
        points_mm(run, a, y)
    };
    let panels = (0..2)
        .map(|a| Panel {
            caption: format!("Axle {}", a + 1),
            // The healthy line on top: away from the zone it hides the
            // damaged one, so what shows is the difference.
            series: vec![
                Series::new(
                    &format!("calculated, {:.0} % stiffness loss", tr.damage_loss * 100.0),
                    CALC,
                    1,
                    drawn(&damaged, a),
                ),
                Series::new("calculated, healthy track", HEALTHY, 1, drawn(&healthy, a)),
            ],
        })
        .collect();
    plot::save(
        &Figure {
            x_label: "position of the axle x (m)".into(),
            y_label: if residuals {
                format!("calculated profile - {window_m:.0} m median (mm)")
            } else {
                "calculated loaded profile (mm)".into()
            },
            panels,
            shade: Some((tr.damage_start, tr.damage_end, "damage zone".into())),
        },
        &file(out, "damage"),
    )?;
    let report = DamageReport {
        true_zone: (tr.damage_start, tr.damage_end, tr.damage_loss),
        healthy: healthy_report,
        damaged: track_report(o, tr, &damaged, damaged_estimation)?,
        zone_from_difference: from_diff,
        zone_single_pass: single,
        zone_from_difference_both_axles: diff_both,
        zone_single_pass_both_axles: single_both,
        median_window_m: window_m,
    };
    write_json(&file(out, "damage.json"), &report)?;
    Ok(report)
}
