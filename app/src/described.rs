//! A recorded pass of a described vehicle (`--vehicle coach`): the pass's
//! columns of the vehicle's sensors, read as a half-car's pass is (the same
//! checks, resampling, GPS fixes), the described smoother
//! ([`driveby_core::estimate::kalman::described`]) and its one line as an
//! [`Estimated`] on the output grid, so that the profile CSV, the JSON and
//! every tool that reads them take a coach's pass as a half-car's.
//!
//! The sensors used are those of the description whose columns the file
//! has; a set that cannot tell each wheel's surface apart is refused in one
//! line naming it.

use std::path::Path;

use driveby_core::estimate::kalman::described::{smooth_described_pass, DescribedPass};
use driveby_core::estimate::kalman::{KalmanParams, RIGID_NOISE_FLOOR};
use driveby_core::signal::band::{band_pass, rms, BAND, OBSERVABLE_CUT};
use driveby_core::vehicle::description::{Description, Sensor};
use serde::Serialize;

use crate::estimate::{
    check_grid, grid, interpolate, noise_level, EstimateOptions, EstimateSummary, Estimated,
    Method, Source, Y_STD_NOTE,
};
use crate::recorded::{recorded_of, stops_of, Recorded};
use crate::table::Table;
use crate::Error;

/// The vehicle of a described estimate, in its JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DescribedVehicle {
    /// Its name (`coach`, or the vehicle file's path).
    pub name: String,
    /// The sensors the pass had and the estimate used, each with its noise
    /// and where that came from.
    pub sensors: Vec<SensorUsed>,
    /// The description's sensors whose columns the pass lacks.
    pub absent: Vec<String>,
    /// Each wheel's distance behind the leading one, m (the leading
    /// wheel's position is the pass's `position`).
    pub wheels_behind_m: Vec<f64>,
    /// Why the sensors cannot tell each wheel apart, where the set was
    /// estimated all the same ([`Observability::Reported`]); absent when
    /// they can.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unobservable: Option<String>,
}

/// A sensor an estimate used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensorUsed {
    /// Its column.
    pub name: String,
    /// Its noise standard deviation (m/s² or rad/s).
    pub noise: f64,
    /// Where the noise came from.
    pub source: Source,
    /// Its bias at the first sample, as the smoother found it (m/s² or
    /// rad/s; None without bias states, `--bias-*-std 0`). At constant
    /// speed a constant bias is a vertical curve of the line, which only
    /// the prior bounds; a stop or a change of speed separates them.
    pub bias: Option<f64>,
}

/// The vehicle `--vehicle` names with `--vehicle-params` (a vehicle file,
/// TOML or JSON, of [`Description`]'s fields) or its preset.
pub fn description_of(file: Option<&Path>) -> Result<(String, Description), Error> {
    let Some(file) = file else {
        return Ok(("coach".into(), Description::coach()));
    };
    let text = std::fs::read_to_string(file)
        .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?;
    let bad = |m: String| Error::Input(format!("{}: {m}", file.display()));
    let json = file
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let d: Description = if json {
        serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?
    } else {
        toml::from_str(&text).map_err(|e| bad(e.message().to_string()))?
    };
    d.validate().map_err(|e| bad(e.to_string()))?;
    Ok((file.display().to_string(), d))
}

/// Whether a sensor set that cannot tell each wheel's surface apart is
/// refused or estimated all the same (its line is then the prior's
/// guess between the sensors' looks: a study of what a set reaches).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Observability {
    /// Refused, in one line naming the sensors: what a user's pass gets.
    Required,
    /// Estimated, the reason in the JSON's `vehicle.unobservable`.
    Reported,
}

/// Estimates the line of the pass in `input` ridden by `description`
/// (`name` in the JSON), the leading wheel at `x_start` at the first
/// sample for a pass with a speed column; a sensor set that cannot tell
/// each wheel apart is refused.
pub fn estimate_described(
    input: &Path,
    name: &str,
    description: &Description,
    x_start: f64,
    o: &EstimateOptions,
) -> Result<Estimated, Error> {
    estimate_described_with(
        input,
        name,
        description,
        x_start,
        o,
        Observability::Required,
    )
}

/// The samples of `r`'s grid that its gaps' resampling filled (None if
/// there were no gaps): the smoother leaves their readings out.
fn missing_samples(r: &Recorded) -> Option<Vec<bool>> {
    if r.timing.gaps.is_empty() {
        return None;
    }
    let mut missing = vec![false; r.t.len()];
    for g in &r.timing.gaps {
        // The sample before the gap, on the grid, then the filled ones.
        let before = ((g.t_s - r.t[0]) / r.dt).round().max(0.0) as usize;
        for m in missing.iter_mut().skip(before + 1).take(g.missing) {
            *m = true;
        }
    }
    Some(missing)
}

/// [`estimate_described`], with the observability rule given.
pub fn estimate_described_with(
    input: &Path,
    name: &str,
    description: &Description,
    x_start: f64,
    o: &EstimateOptions,
    observability: Observability,
) -> Result<Estimated, Error> {
    check_grid(o)?;
    if o.method != Method::Kalman {
        return Err(Error::Setting {
            name: "method",
            message: "must be kalman for a described vehicle (its direct inverse is the core's DescribedInverse, not yet a method here)".into(),
        });
    }
    if o.per_wheel {
        return Err(Error::Setting {
            name: "per_wheel",
            message: "is for a track under the half-car: a described vehicle's wheels are each its own already".into(),
        });
    }
    let fail = |m: String| Error::Input(format!("{}: {m}", input.display()));
    let table = Table::read(input)?;
    let mut used = description.clone();
    used.sensors
        .retain(|s| table.find(&s.name().to_ascii_lowercase()).is_some());
    let absent: Vec<String> = description
        .sensors
        .iter()
        .filter(|s| !used.sensors.contains(s))
        .map(|s| s.name().to_string())
        .collect();
    if used.sensors.is_empty() {
        return Err(fail(format!(
            "none of the {name}'s sensor columns ({}) is in the header",
            absent.join(", ")
        )));
    }
    let names: Vec<String> = used
        .sensors
        .iter()
        .map(|s| s.name().to_ascii_lowercase())
        .collect();
    let named: Vec<&str> = names.iter().map(String::as_str).collect();
    let r = recorded_of(&table, x_start, &named)?;
    drop(table);
    let n = r.t.len();
    let travel = r.x_front[n - 1] - r.x_front[0];
    let mean_speed = travel / (r.t[n - 1] - r.t[0]);
    let unobservable = match used.check_observes_each_wheel(mean_speed.max(1.0)) {
        Ok(()) => None,
        Err(e) if observability == Observability::Reported => Some(e.to_string()),
        Err(e) => return Err(fail(e.to_string())),
    };
    let mut sensors = Vec::with_capacity(used.sensors.len());
    for (sensor, (_, column)) in used.sensors.iter().zip(&r.sensors) {
        let (noise, source) = match sensor {
            Sensor::RateGyro { .. } => noise_level(
                o.noise_pitch_rate,
                "noise_pitch_rate",
                column,
                RIGID_NOISE_FLOOR.1,
            )?,
            Sensor::Accelerometer { .. } => {
                noise_level(o.noise_acc, "noise_acc", column, RIGID_NOISE_FLOOR.0)?
            }
        };
        sensors.push(SensorUsed {
            name: sensor.name().to_string(),
            noise,
            source,
            bias: None,
        });
    }
    let noise: Vec<f64> = sensors.iter().map(|s| s.noise).collect();
    let readings: Vec<&[f64]> = r.sensors.iter().map(|(_, c)| c.as_slice()).collect();
    o.bias
        .validate()
        .map_err(|e| Error::Input(format!("bias prior: {e}")))?;
    let kalman = KalmanParams {
        prior_gd_n0: o.prior_gd_n0.unwrap_or_else(|| o.surface.prior(false)),
        speed: mean_speed.max(1.0),
        start: o.start,
        bias: o.bias,
        ..KalmanParams::default()
    };
    let missing = missing_samples(&r);
    let pass = DescribedPass {
        dt: r.dt,
        x_lead: &r.x_front,
        readings: &readings,
        noise: Some(&noise),
        missing: missing.as_deref(),
    };
    let found = smooth_described_pass(&used, 0.5, kalman, &pass, 0.0)
        .map_err(|e| fail(format!("described smoother: {e}")))?;
    for (s, b) in sensors.iter_mut().zip(&found.biases) {
        s.bias = Some(*b);
    }
    let x = grid(found.x[0], found.x[found.x.len() - 1], o.grid);
    if x.len() < 8 {
        return Err(fail(format!(
            "the pass covers {travel:.3} m: too short for a profile on a {} m grid",
            o.grid
        )));
    }
    let y: Vec<f64> = x
        .iter()
        .map(|&xi| interpolate(&found.x, &found.y, xi).unwrap_or(f64::NAN))
        .collect();
    if !y.iter().all(|v| v.is_finite()) {
        return Err(fail(
            "the estimate is not finite: the samples are out of any physical range".into(),
        ));
    }
    let band = band_pass(&y, o.grid, BAND.0, BAND.1)
        .map(|b| rms(&b))
        .unwrap_or(f64::NAN);
    // The half-car's two noise fields: the first accelerometer's and gyro's.
    let first = |gyro: bool| {
        used.sensors
            .iter()
            .zip(&sensors)
            .find(|(s, _)| matches!(s, Sensor::RateGyro { .. }) == gyro)
            .map_or((f64::NAN, Source::Given), |(_, u)| (u.noise, u.source))
    };
    let summary = EstimateSummary {
        input: input.to_path_buf(),
        samples: n,
        dt_s: r.dt,
        duration_s: r.t[n - 1] - r.t[0],
        x_front_m: (r.x_front[0], r.x_front[n - 1]),
        position_from_speed: r.position_from_speed,
        timing: r.timing.clone(),
        stops: stops_of(&r.t, &r.speed, &r.x_front),
        speed_min_max_mean: (
            r.speed.iter().copied().fold(f64::MAX, f64::min),
            r.speed.iter().copied().fold(f64::MIN, f64::max),
            mean_speed,
        ),
        options: *o,
        noise_acc: first(false),
        noise_pitch_rate: first(true),
        bias_estimate: None,
        bias_uncertainty: None,
        joint_filter: Some("described (covariance, each wheel's surface its own)".into()),
        entry: Some(found.start),
        grid_m: (x[0], x[x.len() - 1], x.len()),
        band_rms_m: vec![band],
        y_std_note: Y_STD_NOTE,
        high_pass_m: OBSERVABLE_CUT,
        sections: None,
        vehicle: Some(DescribedVehicle {
            name: name.to_string(),
            sensors,
            absent,
            wheels_behind_m: found.behind,
            unobservable,
        }),
        outputs: Vec::new(),
    };
    Ok(Estimated {
        x,
        y,
        y_std: None,
        y_2: None,
        summary,
    })
}
