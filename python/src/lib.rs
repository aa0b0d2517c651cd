//! The `driveby` Python module's compiled part (`driveby._driveby`): the
//! code behind `driveby estimate`, `driveby condition` and the `field`
//! case's pass, called on NumPy arrays. Every function copies its arrays,
//! releases the GIL for the computation (two threads on two passes run in
//! parallel) and raises `driveby.DrivebyError` with the CLI's message.

#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

use driveby_app::described::description_of;
use driveby_app::estimate::{
    estimate as estimate_pass, observable_part, EntryStart, EstimateOptions, EstimateSettings,
    Estimated, Method, Surface,
};
use driveby_app::recorded::{Pass, Placement};
use driveby_app::ride::estimate_in_memory;
use driveby_app::simulate::{simulate_pass as simulate, Simulated};
use driveby_app::vehicle::{apply_overrides, load_overrides};
use driveby_core::assess::condition::{rail_condition, road_condition};
use driveby_core::profile::road::RoadSpec;
use driveby_core::vehicle::sensors::{Sensor, Sensors, SpeedProfile};
use driveby_core::HalfCarParams;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

create_exception!(
    _driveby,
    DrivebyError,
    PyValueError,
    "A pass, profile, option or vehicle the core refuses; the message is the CLI's."
);

fn error(message: impl ToString) -> PyErr {
    DrivebyError::new_err(message.to_string())
}

fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// The vehicle: the surface's Table 1 preset, with a dict of Table 1 names
/// or a vehicle.toml / .json file (what `--vehicle-params` reads) applied.
fn vehicle(base: HalfCarParams, params: Option<&Bound<'_, PyAny>>) -> PyResult<HalfCarParams> {
    let Some(params) = params else {
        return Ok(base);
    };
    if let Ok(table) = params.downcast::<PyDict>() {
        let mut named = Vec::new();
        for (k, v) in table.iter() {
            let name: String = k
                .extract()
                .map_err(|_| error("vehicle_params: every key is a Table 1 name (a str)"))?;
            let value: f64 = v
                .extract()
                .map_err(|_| error(format!("vehicle_params: {name} is not a number")))?;
            named.push((name, value));
        }
        return apply_overrides(base, named).map_err(|e| error(format!("vehicle_params: {e}")));
    }
    let path: std::path::PathBuf = params
        .extract()
        .map_err(|_| error("vehicle_params is a dict of Table 1 names or a vehicle file's path"))?;
    load_overrides(base, &path).map_err(error)
}

/// `driveby estimate`'s options from the keyword arguments: the same
/// [`EstimateSettings`] the CLI's flags fill, resolved the same way.
#[allow(clippy::too_many_arguments)]
fn estimate_options(
    vehicle: &str,
    method: &str,
    noise_acc: Option<f64>,
    noise_pitch_rate: Option<f64>,
    vehicle_params: Option<&Bound<'_, PyAny>>,
    grid: Option<f64>,
    moving_start: bool,
    start: Option<&str>,
    sensor_offset: f64,
    with_std: bool,
    per_wheel: bool,
) -> PyResult<EstimateOptions> {
    let defaults = EstimateSettings::default();
    let settings = EstimateSettings {
        vehicle: vehicle.parse::<Surface>().map_err(error)?,
        method: method.parse::<Method>().map_err(error)?,
        noise_acc,
        noise_pitch_rate,
        grid: grid.unwrap_or(defaults.grid),
        start: start
            .map(str::parse::<EntryStart>)
            .transpose()
            .map_err(error)?,
        moving_start,
        sensor_offset,
        with_std,
        per_wheel,
        ..defaults
    };
    // A coach's vehicle_params is a vehicle file, read by `described`.
    let vehicle_params = vehicle_params.filter(|_| settings.vehicle != Surface::Coach);
    let params = self::vehicle(settings.vehicle.preset(), vehicle_params)?;
    Ok(settings.options(params, false))
}

/// An estimate as the dict `estimate` returns.
fn estimate_dict<'py>(
    py: Python<'py>,
    e: Estimated,
    y_hp: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let n = e.x.len();
    out.set_item("y_hp", array(py, y_hp))?;
    let y_std = e.y_std.unwrap_or_else(|| vec![f64::NAN; n]);
    let y_2: Vec<f64> = match &e.y_2 {
        Some(y2) => y2.iter().map(|v| v.unwrap_or(f64::NAN)).collect(),
        None => e.y.clone(),
    };
    let summary = serde_json::to_string(&e.summary).map_err(error)?;
    out.set_item("x", array(py, e.x))?;
    out.set_item("y_1", array(py, e.y.clone()))?;
    out.set_item("y", array(py, e.y))?;
    out.set_item("y_std", array(py, y_std))?;
    out.set_item("y_2", array(py, y_2))?;
    let json = py.import("json")?;
    out.set_item("summary", json.call_method1("loads", (summary,))?)?;
    Ok(out)
}

/// The profile of a recorded pass, as `driveby estimate` gives it.
///
/// time, acc_s, pitch_rate: the samples (s, m/s², rad/s); speed (m/s) or
/// position (m, the front axle's; wins when both are given). Returns a dict
/// of NumPy arrays on the output grid: x, y, y_std (NaN for the direct
/// methods and with `with_std=False`, which makes the joint road smoother
/// 10-20x cheaper at constant speed), y_1 (= y) and y_2 (the rear axle's
/// profile at the same x: NaN where it did not pass; on a road, one
/// profile under both axles, so y; on a track likewise, at the axles' mean
/// load, unless `per_wheel=True` asks for each wheel's own), and "summary" (the CLI's JSON
/// summary as a dict).
#[pyfunction]
#[pyo3(signature = (
    time, acc_s, pitch_rate, speed=None, vehicle="road", method="kalman",
    noise_acc=None, noise_pitch_rate=None, vehicle_params=None, *, position=None,
    x_start=0.0, grid=None, moving_start=false, start=None, sensor_offset=0.0, with_std=true,
    per_wheel=false, name="pass"
))]
#[allow(clippy::too_many_arguments)]
fn estimate<'py>(
    py: Python<'py>,
    time: PyReadonlyArray1<'py, f64>,
    acc_s: PyReadonlyArray1<'py, f64>,
    pitch_rate: PyReadonlyArray1<'py, f64>,
    speed: Option<PyReadonlyArray1<'py, f64>>,
    vehicle: &str,
    method: &str,
    noise_acc: Option<f64>,
    noise_pitch_rate: Option<f64>,
    vehicle_params: Option<&Bound<'py, PyAny>>,
    position: Option<PyReadonlyArray1<'py, f64>>,
    x_start: f64,
    grid: Option<f64>,
    moving_start: bool,
    start: Option<&str>,
    sensor_offset: f64,
    with_std: bool,
    per_wheel: bool,
    name: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let options = estimate_options(
        vehicle,
        method,
        noise_acc,
        noise_pitch_rate,
        vehicle_params,
        grid,
        moving_start,
        start,
        sensor_offset,
        with_std,
        per_wheel,
    )?;
    let placement = match (position, speed) {
        (Some(x), _) => Placement::Position(x.as_slice()?.to_vec()),
        (None, Some(v)) => Placement::Speed(v.as_slice()?.to_vec(), x_start),
        (None, None) => {
            return Err(error(format!(
                "{name}: neither speed nor position: one is needed to place the profile"
            )))
        }
    };
    let (t, a, r) = (
        time.as_slice()?.to_vec(),
        acc_s.as_slice()?.to_vec(),
        pitch_rate.as_slice()?.to_vec(),
    );
    let name = name.to_string();
    let e = py
        .allow_threads(|| {
            let pass = Pass::from_columns(t, a, r, placement).map_err(|e| match e.sample {
                Some(i) => format!("{name}: sample {i}: {}", e.message),
                None => format!("{name}: {}", e.message),
            })?;
            estimate_pass(&pass, Path::new(&name), &options).map_err(|e| e.to_string())
        })
        .map_err(error)?;
    let y_hp = observable_part(&e);
    estimate_dict(py, e, y_hp)
}

/// `driveby estimate PATH` without the files: the pass CSV read by the
/// CLI's reader (the same checks and messages, by file and line), then
/// [`estimate`]'s dict. With vehicle="coach" the file's coach sensor
/// columns are used (summary["vehicle"] says which), and vehicle_params
/// is a vehicle file's path in place of the coach's preset.
#[pyfunction]
#[pyo3(signature = (
    path, vehicle="road", method="kalman", noise_acc=None, noise_pitch_rate=None,
    vehicle_params=None, *, x_start=0.0, grid=None, moving_start=false, start=None,
    sensor_offset=0.0, with_std=true, per_wheel=false
))]
#[allow(clippy::too_many_arguments)]
fn estimate_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    vehicle: &str,
    method: &str,
    noise_acc: Option<f64>,
    noise_pitch_rate: Option<f64>,
    vehicle_params: Option<&Bound<'py, PyAny>>,
    x_start: f64,
    grid: Option<f64>,
    moving_start: bool,
    start: Option<&str>,
    sensor_offset: f64,
    with_std: bool,
    per_wheel: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let options = estimate_options(
        vehicle,
        method,
        noise_acc,
        noise_pitch_rate,
        vehicle_params,
        grid,
        moving_start,
        start,
        sensor_offset,
        with_std,
        per_wheel,
    )?;
    // A coach's vehicle file, as `--vehicle coach --vehicle-params FILE`.
    let described = match vehicle_params {
        Some(file) if options.surface == Surface::Coach => {
            let file: PathBuf = file.extract().map_err(|_| {
                error("with vehicle='coach', vehicle_params is a vehicle file's path (TOML or JSON of the description)")
            })?;
            Some(description_of(Some(&file)).map_err(error)?)
        }
        _ => None,
    };
    // A long file in sections, as the CLI reads it (the same numbers).
    let (e, y_hp) = py
        .allow_threads(|| estimate_in_memory(&path, x_start, &options, described.as_ref()))
        .map_err(error)?;
    estimate_dict(py, e, y_hp)
}

/// The condition report of a profile, as `driveby condition` gives it.
///
/// x (a uniform increasing grid, m) and y (m); kind "road" (IRI, m/km, and
/// the ISO 8608 class per section, default 100 m) or "rail" (EN 13848 D1
/// and D2 standard deviations and the largest |D1| per section, default
/// 200 m, flagged against the alert limits when given). Returns a dict:
/// start, end and each index as NumPy arrays; iso_class a list of str.
#[pyfunction]
#[pyo3(signature = (x, y, kind="road", section=None, *, alert_sd_d1=None, alert_max_d1=None))]
fn condition<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    kind: &str,
    section: Option<f64>,
    alert_sd_d1: Option<f64>,
    alert_max_d1: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    for (flag, v) in [("alert_sd_d1", alert_sd_d1), ("alert_max_d1", alert_max_d1)] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0) {
                return Err(error(format!("{flag} must be > 0, got {v}")));
            }
        }
    }
    let (x, y) = (x.as_slice()?.to_vec(), y.as_slice()?.to_vec());
    let out = PyDict::new(py);
    match kind {
        "road" => {
            let length = section.unwrap_or(100.0);
            let s = py
                .allow_threads(|| road_condition(&x, &y, length))
                .map_err(|e| error(format!("profile: {e}")))?;
            let column = |f: fn(&driveby_core::assess::condition::RoadSection) -> f64| {
                s.iter().map(f).collect::<Vec<f64>>()
            };
            out.set_item("start", array(py, column(|r| r.start)))?;
            out.set_item("end", array(py, column(|r| r.end)))?;
            out.set_item("iri", array(py, column(|r| r.iri)))?;
            out.set_item("gd_n0", array(py, column(|r| r.gd_n0)))?;
            let classes: Vec<String> = s.iter().map(|r| r.iso_class.to_string()).collect();
            out.set_item("iso_class", PyList::new(py, classes)?)?;
        }
        "rail" => {
            let length = section.unwrap_or(200.0);
            let (s, _, _) = py
                .allow_threads(|| rail_condition(&x, &y, length))
                .map_err(|e| error(format!("profile: {e}")))?;
            let column = |f: fn(&driveby_core::assess::condition::RailSection) -> f64| {
                s.iter().map(f).collect::<Vec<f64>>()
            };
            out.set_item("start", array(py, column(|r| r.start)))?;
            out.set_item("end", array(py, column(|r| r.end)))?;
            out.set_item("sd_d1", array(py, column(|r| r.sd_d1)))?;
            out.set_item("sd_d2", array(py, column(|r| r.sd_d2)))?;
            out.set_item("max_d1", array(py, column(|r| r.max_d1)))?;
            out.set_item("x_max_d1", array(py, column(|r| r.x_max_d1)))?;
            let flags =
                |limit: Option<f64>,
                 f: fn(&driveby_core::assess::condition::RailSection) -> f64| {
                    s.iter()
                        .map(|r| limit.is_some_and(|l| f(r) > l))
                        .collect::<Vec<bool>>()
                };
            out.set_item("alert_sd_d1", flags(alert_sd_d1, |r| r.sd_d1))?;
            out.set_item("alert_max_d1", flags(alert_max_d1, |r| r.max_d1))?;
        }
        _ => {
            return Err(error(format!(
                "kind must be \"road\" or \"rail\", got {kind:?}"
            )))
        }
    }
    Ok(out)
}

/// A simulated recorded pass (the `field` case's truth and sensor model):
/// the road half-car (Table 1, or `vehicle_params`) over an ISO 8608 road
/// of G_d(n0) `gd_n0` (m³, `seed`), `truth_substeps` internal steps per
/// sensor period `dt`, at a constant `speed`, from `x_start` (default the
/// wheelbase + 1 m) for `length` m; sensors with white noise and constant
/// biases. Returns a dict of NumPy arrays: time, acc_s, pitch_rate, speed,
/// position (the columns `estimate` takes) and y_1_true, y_2_true (the
/// true profile under each axle).
#[pyfunction]
#[pyo3(signature = (
    length=100.0, speed=20.0, dt=1e-3, *, noise_acc=0.01, noise_pitch_rate=1e-4,
    bias_acc=0.0, bias_pitch_rate=0.0, gd_n0=8e-6, seed=1, truth_substeps=20,
    vehicle_params=None, x_start=None
))]
#[allow(clippy::too_many_arguments)]
fn simulate_pass<'py>(
    py: Python<'py>,
    length: f64,
    speed: f64,
    dt: f64,
    noise_acc: f64,
    noise_pitch_rate: f64,
    bias_acc: f64,
    bias_pitch_rate: f64,
    gd_n0: f64,
    seed: u64,
    truth_substeps: usize,
    vehicle_params: Option<&Bound<'py, PyAny>>,
    x_start: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let params = vehicle(HalfCarParams::ROAD, vehicle_params)?;
    let x_start = x_start.unwrap_or(params.wheelbase() + 1.0);
    if !(length.is_finite() && length > 10.0 && x_start >= params.wheelbase()) {
        return Err(error(format!(
            "simulate_pass: need length > 10 m and x_start >= the wheelbase ({} m), got {length}, {x_start}",
            params.wheelbase()
        )));
    }
    let x_end = x_start + length;
    let Simulated { pass, y_true } = py
        .allow_threads(|| {
            let speed = SpeedProfile::constant(speed).map_err(|e| format!("speed: {e}"))?;
            let profile = RoadSpec {
                gd_n0,
                seed,
                length: x_end + 10.0,
                ..RoadSpec::default()
            }
            .generate()
            .map_err(|e| format!("road: {e}"))?;
            let sensors = Sensors {
                acc: Sensor {
                    noise: noise_acc,
                    bias: bias_acc,
                    ..Sensor::default()
                },
                pitch_rate: Sensor {
                    noise: noise_pitch_rate,
                    bias: bias_pitch_rate,
                    ..Sensor::default()
                },
                seed,
            };
            simulate(
                params,
                &profile,
                &speed,
                (x_start, x_end),
                dt,
                truth_substeps,
                &sensors,
            )
            .map_err(|e| e.to_string())
        })
        .map_err(error)?;
    let out = PyDict::new(py);
    out.set_item("time", array(py, pass.t))?;
    out.set_item("acc_s", array(py, pass.acc_s))?;
    out.set_item("pitch_rate", array(py, pass.pitch_rate))?;
    out.set_item("speed", array(py, pass.speed))?;
    out.set_item("position", array(py, pass.x_front))?;
    out.set_item("y_1_true", array(py, y_true.iter().map(|y| y.0).collect()))?;
    out.set_item("y_2_true", array(py, y_true.iter().map(|y| y.1).collect()))?;
    Ok(out)
}

/// The compiled module; `driveby/__init__.py` re-exports it.
#[pymodule]
fn _driveby(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("DrivebyError", m.py().get_type::<DrivebyError>())?;
    m.add_function(wrap_pyfunction!(estimate, m)?)?;
    m.add_function(wrap_pyfunction!(estimate_file, m)?)?;
    m.add_function(wrap_pyfunction!(condition, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_pass, m)?)?;
    Ok(())
}
