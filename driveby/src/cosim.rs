//! The co-simulations: Road → HalfCar → ProfileEstimator, and
//! HalfCar ↔ Track → ProfileEstimator, all through the FMUs.
//!
//! At every communication point t_k each FMU is first stepped to t_k, then
//! inputs are set and outputs read in the order of the data flow, which
//! the FMUs answer with the solution at t_k (direct feedthrough). The
//! vehicle ↔ track loop is closed at each point by the chosen coupling.

use std::path::PathBuf;
use std::time::Instant;

use driveby_core::track::bridge::BridgeParams;
use driveby_core::vehicle::sensors::SpeedProfile;
use driveby_core::HalfCarParams;
use serde::Serialize;

use crate::estimation::{self, Estimation};
use crate::fmu::Unit;
pub use crate::run::{Run, Sample};
use crate::Error;
use driveby_app::progress::Progress;
use driveby_app::simulate::time_to;

/// How the vehicle ↔ track loop is closed at a communication point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Coupling {
    /// Gauss–Seidel passes until the rail displacement stops changing.
    Iterate,
    /// One Gauss–Seidel pass: track with the previous forces, then the car.
    GaussSeidel,
    /// One Jacobi pass: both with the other's outputs of the previous point.
    Jacobi,
    /// One exchange of the units' interface Jacobians (dF_dy, y_ref from
    /// the car; dw_dF, F_ref from the track): each solves the same 2×2
    /// contact problem, exact for these linear units.
    Jacobian,
}

/// Options shared by every case.
#[derive(Debug, Clone)]
pub struct Options {
    /// Folder with the four .fmu files.
    pub fmu_dir: PathBuf,
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Communication step, s.
    pub dt: f64,
    /// Front-axle start position, m (None: the case's default).
    pub x_start: Option<f64>,
    /// Front-axle end position, m (None: the case's default).
    pub x_end: Option<f64>,
    /// Table 1 overrides from a file, applied over the case's preset.
    pub vehicle_file: Option<PathBuf>,
    /// Show a progress bar on runs longer than a second.
    pub progress: bool,
    /// Sensor noise and estimation method.
    pub estimation: Estimation,
    /// A speed that varies over time (the road and field cases), set at
    /// every point on HalfCar's and ProfileEstimator's `speed` inputs;
    /// None: the constant `speed`.
    pub speed_profile: Option<SpeedProfile>,
}

impl Options {
    /// The speed at time `t`, m/s.
    pub fn speed_at(&self, t: f64) -> f64 {
        self.speed_profile
            .as_ref()
            .map_or(self.speed, |p| p.speed(t))
    }
}

/// Road options.
#[derive(Debug, Clone)]
pub struct RoadOptions {
    /// ISO 8608 G_d(n0), m³.
    pub gd_n0: f64,
    /// Seed of the random phases.
    pub seed: u64,
    /// A measured profile (x, y) instead of the generated one.
    pub profile: Option<PathBuf>,
}

/// Track options.
#[derive(Debug, Clone)]
pub struct TrackOptions {
    /// Rail length, m.
    pub length: f64,
    /// Damage zone start, m.
    pub damage_start: f64,
    /// Damage zone end, m.
    pub damage_end: f64,
    /// Fraction of support stiffness lost, [0, 1).
    pub damage_loss: f64,
    /// Coupling scheme.
    pub coupling: Coupling,
    /// Convergence tolerance on the rail displacement, m.
    pub tolerance: f64,
    /// Most passes per point with `iterate`.
    pub max_passes: usize,
    /// Track FMU window half-length, m (0: the whole rail).
    pub window: f64,
    /// The rail's geometry: 0 flat, 1–6 an FRA class (seed 1, as the Track FMU makes it).
    pub geometry_class: u8,
    /// A measured geometry (CSV x, y) instead; it replaces `geometry_class`.
    pub geometry_file: Option<std::path::PathBuf>,
}

impl TrackOptions {
    /// Newmark γ of the rail: 0.51 with a moving window (which γ = 0.5
    /// does not keep stable), else the paper's 0.5.
    pub fn rail_gamma(&self) -> f64 {
        if self.window > 0.0 {
            0.51
        } else {
            0.5
        }
    }
}

/// A run, its profile as the estimator FMU gave it, and all the FMU's
/// outputs at each point ([`estimation::OUTPUTS`]) for [`estimation::finish`].
#[derive(Debug, Clone)]
pub struct RawRun {
    /// The run; `y_est` is the estimator FMU's y_1, y_2.
    pub run: Run,
    /// The estimator's outputs at every point.
    pub estimator: Vec<[f64; 5]>,
}

fn steps(o: &Options, x_start: f64, x_end: f64) -> Result<usize, Error> {
    o.estimation.validate()?;
    for (name, v) in [("speed", o.speed), ("dt", o.dt)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::Input(format!(
                "--{name} must be finite and > 0, got {v}"
            )));
        }
    }
    if !(x_start.is_finite() && x_end.is_finite() && x_end > x_start) {
        return Err(Error::Input(format!(
            "--x-end ({x_end}) must be beyond --x-start ({x_start})"
        )));
    }
    Ok(match &o.speed_profile {
        None => ((x_end - x_start) / (o.speed * o.dt)).round() as usize,
        Some(p) => (time_to(p, x_end - x_start)? / o.dt).round() as usize,
    })
}

/// Refuses a speed profile in the cases that take a constant speed.
fn constant_speed(o: &Options, case: &str) -> Result<(), Error> {
    if o.speed_profile.is_some() {
        return Err(Error::Input(format!(
            "--speed-profile is taken by the road and field cases, not by {case} (its monolithic reference runs at one speed)"
        )));
    }
    Ok(())
}

/// The vehicle of a case: its Table 1 preset with the run's overrides.
pub fn vehicle(o: &Options, preset: HalfCarParams) -> Result<HalfCarParams, Error> {
    match &o.vehicle_file {
        Some(f) => Ok(driveby_app::vehicle::load_overrides(preset, f)?),
        None => Ok(preset),
    }
}

/// Loads HalfCar or ProfileEstimator with the vehicle, speed and start.
fn vehicle_unit(o: &Options, name: &str, p: &HalfCarParams, x_start: f64) -> Result<Unit, Error> {
    let mut u = Unit::load(&o.fmu_dir, name)?;
    let mut pairs: Vec<(&str, f64)> = p.named().to_vec();
    pairs.push(("speed", o.speed_at(0.0)));
    pairs.push(("x_start", x_start));
    u.set(&pairs)?;
    Ok(u)
}

/// The ProfileEstimator of a run: fed the 'measured' signals with the run's
/// sensor noise added, it keeps all its outputs at every point.
struct Estimator {
    unit: Unit,
    inputs: [u32; 3],
    outputs: [u32; 5],
    noise: (Vec<f64>, Vec<f64>),
    raw: Vec<[f64; 5]>,
}

impl Estimator {
    /// Loaded, configured for the run's method and in Initialization Mode.
    fn new(
        o: &Options,
        p: &HalfCarParams,
        x_start: f64,
        y_start: [f64; 2],
        prior: f64,
        steps: usize,
    ) -> Result<Self, Error> {
        let mut unit = vehicle_unit(o, "ProfileEstimator", p, x_start)?;
        o.estimation.configure(&mut unit, y_start, o.speed, prior)?;
        let inputs = unit.vrs(["acc_s", "pitch_rate", "speed"])?;
        let outputs = unit.vrs(estimation::OUTPUTS)?;
        unit.enter_init(0.0)?;
        Ok(Self {
            unit,
            inputs,
            outputs,
            noise: o.estimation.noise(steps + 1),
            raw: Vec::with_capacity(steps + 1),
        })
    }

    /// Loaded as [`Self::new`] for a run whose first point is `first`; the
    /// case's `units`, then it, leave Initialization Mode.
    fn after_first_point(
        o: &Options,
        p: &HalfCarParams,
        x_start: f64,
        first: &Sample,
        prior: f64,
        steps: usize,
        units: &mut [&mut Unit],
    ) -> Result<Self, Error> {
        let mut est = Self::new(o, p, x_start, first.y_true, prior, steps)?;
        for u in units.iter_mut() {
            u.exit_init()?;
        }
        est.unit.exit_init()?;
        Ok(est)
    }

    /// The estimate at the current point, into `s` (and kept).
    fn read(&mut self, s: &mut Sample) -> Result<(), Error> {
        let r = self.unit.get_vr(&self.outputs)?;
        (s.y_est, s.y_filter) = ([r[0], r[1]], [r[0], r[1]]);
        self.raw.push(r);
        Ok(())
    }

    /// Point k: the noise joins the signals of `s`, which the estimator
    /// takes; its estimate goes into `s`.
    fn measure(&mut self, k: usize, s: &mut Sample, speed: f64) -> Result<(), Error> {
        s.acc_s += self.noise.0[k];
        s.pitch_rate += self.noise.1[k];
        self.unit
            .set_vr(&self.inputs, &[s.acc_s, s.pitch_rate, speed])?;
        self.read(s)
    }
}

/// The Road FMU of `r`: its measured profile, or the generated one a
/// metre longer than the run.
fn road_unit(o: &Options, r: &RoadOptions, x_end: f64) -> Result<Unit, Error> {
    let mut road = Unit::load(&o.fmu_dir, "Road")?;
    match &r.profile {
        Some(file) => {
            let abs = std::fs::canonicalize(file)
                .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?;
            road.set_string("profile_file", &abs.to_string_lossy())?;
        }
        None => {
            road.set(&[("Gd_n0", r.gd_n0), ("length", x_end + 1.0)])?;
            road.set_u64("seed", r.seed)?;
        }
    }
    Ok(road)
}

/// Road → HalfCar → ProfileEstimator (Figure 2(a)).
pub fn road(o: &Options, r: &RoadOptions) -> Result<RawRun, Error> {
    let p = vehicle(o, HalfCarParams::ROAD)?;
    let x_start = o.x_start.unwrap_or(p.wheelbase() + 1.0);
    let x_end = o.x_end.unwrap_or(x_start + 100.0);
    let n = steps(o, x_start, x_end)?;
    if x_start - p.wheelbase() < 0.0 {
        return Err(Error::Input(format!(
            "--x-start {x_start} puts the rear axle before the road start (wheelbase {} m)",
            p.wheelbase()
        )));
    }
    let mut road = road_unit(o, r, x_end)?;
    let mut car = vehicle_unit(o, "HalfCar", &p, x_start)?;
    let car_speed = car.vrs(["speed"])?;
    let car_x = car.vrs(["x_1", "x_2"])?;
    let car_y = car.vrs(["y_1", "y_2"])?;
    let car_out = car.vrs([
        "acc_s",
        "pitch_rate",
        "F_1",
        "F_2",
        "u_s",
        "theta_s",
        "u_u1",
        "u_u2",
    ])?;
    let road_x = road.vrs(["x_1", "x_2"])?;
    let road_y = road.vrs(["y_1", "y_2"])?;

    road.enter_init(0.0)?;
    car.enter_init(0.0)?;
    // Profile under the axles at a point, and the car's response to it.
    let flow = |road: &mut Unit, car: &mut Unit| -> Result<Sample, Error> {
        let x = car.get_vr(&car_x)?;
        road.set_vr(&road_x, &x)?;
        let y = road.get_vr(&road_y)?;
        car.set_vr(&car_y, &y)?;
        let out = car.get_vr(&car_out)?;
        Ok(Sample {
            x,
            y_true: y,
            acc_s: out[0],
            pitch_rate: out[1],
            force: [out[2], out[3]],
            vehicle: [out[4], out[5], out[6], out[7]],
            passes: 1,
            ..Sample::default()
        })
    };
    let first = flow(&mut road, &mut car)?;
    let est = Estimator::after_first_point(
        o,
        &p,
        x_start,
        &first,
        driveby_app::estimate::ROAD_PRIOR,
        n,
        &mut [&mut road, &mut car],
    )?;
    drive(o, n, "road", first, est, |t0, _| {
        road.step(t0, o.dt)?;
        car.step(t0, o.dt)?;
        // The speed at the new point, before the car says where it is.
        if o.speed_profile.is_some() {
            car.set_vr(&car_speed, &[o.speed_at(t0 + o.dt)])?;
        }
        flow(&mut road, &mut car)
    })
}

/// HalfCar ↔ Track, coupled at each point, → ProfileEstimator (Figure 2(b)).
pub fn track(o: &Options, tr: &TrackOptions) -> Result<RawRun, Error> {
    let p = vehicle(o, HalfCarParams::TRACK)?;
    let x_start = o.x_start.unwrap_or(20.0);
    let x_end = o.x_end.unwrap_or(110.0);
    constant_speed(o, "the track case")?;
    let n = steps(o, x_start, x_end)?;
    let mut car = vehicle_unit(o, "HalfCar", &p, x_start)?;
    let mut rail = Unit::load(&o.fmu_dir, "Track")?;
    rail.set(&[
        ("length", tr.length),
        ("damage_start", tr.damage_start),
        ("damage_end", tr.damage_end),
        ("damage_loss", tr.damage_loss),
        // gamma first: a window is refused with the paper's 0.5.
        ("gamma", tr.rail_gamma()),
        ("window_half_length", tr.window),
    ])?;
    rail.set_i32("geometry_class", i32::from(tr.geometry_class))?;
    if let Some(file) = &tr.geometry_file {
        let abs = std::fs::canonicalize(file)
            .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?;
        rail.set_string("geometry_file", &abs.to_string_lossy())?;
    }
    let link = Link::new(&car, &rail, tr.tolerance, tr.max_passes)?;
    if tr.coupling == Coupling::Jacobian {
        // Held after a step, the track predicts where the loads have moved.
        rail.set(&[("speed", o.speed)])?;
    }

    car.enter_init(0.0)?;
    rail.enter_init(0.0)?;
    let mut flat = |_: &mut Unit, _: [f64; 2]| Ok(());
    // The static equilibrium is always iterated: the schemes differ in time.
    let f0 = car.get_vr(&link.car_f)?;
    let first = link.couple(
        &mut car,
        &mut rail,
        ([f64::MAX; 2], f0),
        Coupling::Iterate,
        &mut flat,
    )?;
    let est = Estimator::after_first_point(
        o,
        &p,
        x_start,
        &first,
        driveby_app::estimate::FLAT_RAIL_PRIOR,
        n,
        &mut [&mut car, &mut rail],
    )?;
    drive(o, n, "track", first, est, |t0, prev| {
        car.step(t0, o.dt)?;
        rail.step(t0, o.dt)?;
        link.couple(
            &mut car,
            &mut rail,
            (prev.y_true, prev.force),
            tr.coupling,
            &mut flat,
        )
    })
}

/// Bridge options.
#[derive(Debug, Clone)]
pub struct BridgeOptions {
    /// The bridge.
    pub bridge: BridgeParams,
    /// The road on the approach, the deck and the exit alike; None: smooth.
    pub road: Option<RoadOptions>,
    /// Coupling scheme.
    pub coupling: Coupling,
    /// Convergence tolerance on the surface under the wheels, m.
    pub tolerance: f64,
    /// Most passes per point with `iterate`.
    pub max_passes: usize,
}

/// The Bridge FMU's parameters for `b`.
fn bridge_unit(o: &Options, b: &BridgeParams) -> Result<Unit, Error> {
    let mut deck = Unit::load(&o.fmu_dir, "Bridge")?;
    deck.set(&[
        ("start", b.start),
        ("span_1", b.spans[0]),
        ("span_2", b.spans[1]),
        ("span_3", b.spans[2]),
        ("span_4", b.spans[3]),
        ("EI", b.ei),
        ("mass", b.mass),
        ("zeta_1", b.damping[0]),
        ("zeta_2", b.damping[1]),
        // The end first: each value is checked as it is set, and the
        // stretch's end may not lie before its start.
        ("damage_end", b.damage_end),
        ("damage_start", b.damage_start),
        ("damage_loss", b.damage_loss),
    ])?;
    let elements = i32::try_from(b.elements_per_span)
        .map_err(|_| Error::Input(format!("{} elements a span", b.elements_per_span)))?;
    deck.set_i32("elements_per_span", elements)?;
    Ok(deck)
}

/// What the sensors on a bridge read at one point: the first span's
/// midspan deflection (m) and acceleration (m/s²), and the supports'
/// reactions (N, upward on the deck; 0 for supports the bridge lacks).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct DeckReading {
    /// Midspan deflection, m, up positive.
    pub w_mid: f64,
    /// Midspan acceleration, m/s².
    pub a_mid: f64,
    /// R_1 … R_5, N.
    pub reactions: [f64; 5],
}

/// Road → Bridge ↔ HalfCar, coupled at each point, → ProfileEstimator:
/// the road vehicle of Table 1 crossing a bridge, the road's profile (if
/// any) on the approach, the deck and the exit alike; with what the
/// bridge's sensors read at each point.
pub fn bridge(o: &Options, b: &BridgeOptions) -> Result<(RawRun, Vec<DeckReading>), Error> {
    let p = vehicle(o, HalfCarParams::ROAD)?;
    constant_speed(o, "the bridge case")?;
    let (x_start, x_end) = bridge_ends(o, b, &p);
    let n = steps(o, x_start, x_end)?;
    if x_start - p.wheelbase() < 0.0 {
        return Err(Error::Input(format!(
            "--x-start {x_start} puts the rear axle before the road start (wheelbase {} m)",
            p.wheelbase()
        )));
    }
    let mut road = match &b.road {
        Some(r) => {
            let unit = road_unit(o, r, x_end)?;
            let vrs = (unit.vrs(["x_1", "x_2"])?, unit.vrs(["y_1", "y_2"])?);
            Some((unit, vrs))
        }
        None => None,
    };
    let mut car = vehicle_unit(o, "HalfCar", &p, x_start)?;
    let mut deck = bridge_unit(o, &b.bridge)?;
    let deck_r = deck.vrs(["r_1", "r_2"])?;
    let deck_x = deck.vrs(["x_1", "x_2"])?;
    let deck_sensors = deck.vrs(["w_mid", "a_mid", "R_1", "R_2", "R_3", "R_4", "R_5"])?;
    let read = |deck: &mut Unit| -> Result<DeckReading, Error> {
        let r = deck.get_vr(&deck_sensors)?;
        Ok(DeckReading {
            w_mid: r[0],
            a_mid: r[1],
            reactions: [r[2], r[3], r[4], r[5], r[6]],
        })
    };
    let link = Link::new(&car, &deck, b.tolerance, b.max_passes)?;
    if b.coupling == Coupling::Jacobian {
        deck.set(&[("speed", o.speed)])?;
    }
    if let Some((unit, _)) = road.as_mut() {
        unit.enter_init(0.0)?;
    }
    car.enter_init(0.0)?;
    deck.enter_init(0.0)?;
    // The road's height where the wheels are, onto the deck's r inputs,
    // with the positions it is for: an input set since the step ends the
    // deck's prediction of where the held loads have moved, so its map
    // would be for the old ones.
    let on_road =
        |road: &mut Option<RoadUnit>, deck: &mut Unit, x: [f64; 2]| -> Result<(), Error> {
            if let Some((unit, (road_x, road_y))) = road.as_mut() {
                unit.set_vr(road_x, &x)?;
                let y = unit.get_vr(road_y)?;
                deck.set_vr(&deck_x, &x)?;
                deck.set_vr(&deck_r, &y)?;
            }
            Ok(())
        };
    let f0 = car.get_vr(&link.car_f)?;
    let first = link.couple(
        &mut car,
        &mut deck,
        ([f64::MAX; 2], f0),
        Coupling::Iterate,
        &mut |d, x| on_road(&mut road, d, x),
    )?;
    let mut readings = Vec::with_capacity(n + 1);
    readings.push(read(&mut deck)?);
    let mut units: Vec<&mut Unit> = road.as_mut().map(|(u, _)| u).into_iter().collect();
    units.extend([&mut car, &mut deck]);
    let est = Estimator::after_first_point(
        o,
        &p,
        x_start,
        &first,
        driveby_app::estimate::ROAD_PRIOR,
        n,
        &mut units,
    )?;
    let raw = drive(o, n, "bridge", first, est, |t0, prev| {
        if let Some((unit, _)) = road.as_mut() {
            unit.step(t0, o.dt)?;
        }
        car.step(t0, o.dt)?;
        deck.step(t0, o.dt)?;
        let s = link.couple(
            &mut car,
            &mut deck,
            (prev.y_true, prev.force),
            b.coupling,
            &mut |d, x| on_road(&mut road, d, x),
        )?;
        readings.push(read(&mut deck)?);
        Ok(s)
    })?;
    Ok((raw, readings))
}

/// A Road FMU with its x and y value references.
type RoadUnit = (Unit, ([u32; 2], [u32; 2]));

/// What a surface is given where the wheels are, before the coupling.
type AtPositions<'a> = dyn FnMut(&mut Unit, [f64; 2]) -> Result<(), Error> + 'a;

/// How far past the bridge the front axle runs by default, m: the rear
/// axle leaves the deck and the car settles on the exit.
pub const BRIDGE_EXIT: f64 = 10.0;

/// The front axle's first and last positions of a bridge run: as given, or
/// from a metre into the road to [`BRIDGE_EXIT`] past the rear axle's exit.
fn bridge_ends(o: &Options, b: &BridgeOptions, p: &HalfCarParams) -> (f64, f64) {
    (
        o.x_start.unwrap_or(p.wheelbase() + 1.0),
        o.x_end
            .unwrap_or(b.bridge.end() + p.wheelbase() + BRIDGE_EXIT),
    )
}

/// The value references that couple HalfCar to a surface FMU (Track,
/// Bridge: the same contact interface), and the loop's settings.
struct Link {
    car_x: [u32; 2],
    car_y: [u32; 2],
    car_f: [u32; 2],
    car_out: [u32; 6],
    surface_in: [u32; 4],
    surface_w: [u32; 2],
    // The interface Jacobians: what each unit publishes, where the other takes it.
    car_map: [u32; 8],
    surface_map_in: [u32; 8],
    surface_map: [u32; 8],
    car_map_in: [u32; 8],
    tolerance: f64,
    max_passes: usize,
}

impl Link {
    fn new(car: &Unit, surface: &Unit, tolerance: f64, max_passes: usize) -> Result<Self, Error> {
        if !(tolerance.is_finite() && tolerance > 0.0) || max_passes == 0 {
            return Err(Error::Input(
                "--tolerance must be > 0 and --max-passes >= 1".into(),
            ));
        }
        let vehicle_map = [
            "F_1", "F_2", "dF_dy_11", "dF_dy_12", "dF_dy_21", "dF_dy_22", "y_1_ref", "y_2_ref",
        ];
        let surface_map = [
            "w_1", "w_2", "dw_dF_11", "dw_dF_12", "dw_dF_21", "dw_dF_22", "F_1_ref", "F_2_ref",
        ];
        Ok(Self {
            car_x: car.vrs(["x_1", "x_2"])?,
            car_y: car.vrs(["y_1", "y_2"])?,
            car_f: car.vrs(["F_1", "F_2"])?,
            car_out: car.vrs(["acc_s", "pitch_rate", "u_s", "theta_s", "u_u1", "u_u2"])?,
            surface_in: surface.vrs(["x_1", "x_2", "F_1", "F_2"])?,
            surface_w: surface.vrs(["w_1", "w_2"])?,
            car_map: car.vrs(vehicle_map)?,
            surface_map_in: surface.vrs(vehicle_map)?,
            surface_map: surface.vrs(surface_map)?,
            car_map_in: car.vrs([
                "y_1", "y_2", "dw_dF_11", "dw_dF_12", "dw_dF_21", "dw_dF_22", "F_1_ref", "F_2_ref",
            ])?,
            tolerance,
            max_passes,
        })
    }

    /// Closes the loop at one point from the previous point's surface and
    /// forces. `at_positions` gives the surface what else it needs where
    /// the wheels are (the road's height under them) before any pass.
    fn couple(
        &self,
        car: &mut Unit,
        surface: &mut Unit,
        (prev_w, prev_f): ([f64; 2], [f64; 2]),
        mode: Coupling,
        at_positions: &mut AtPositions,
    ) -> Result<Sample, Error> {
        let x = car.get_vr(&self.car_x)?;
        at_positions(surface, x)?;
        let (mut w, mut f, mut passes) = (prev_w, prev_f, 0);
        match mode {
            Coupling::Jacobi => {
                surface.set_vr(&self.surface_in, &[x[0], x[1], prev_f[0], prev_f[1]])?;
                car.set_vr(&self.car_y, &prev_w)?;
                w = surface.get_vr(&self.surface_w)?;
                f = car.get_vr(&self.car_f)?;
                passes = 1;
            }
            Coupling::Jacobian => {
                // Both read before either is set: each publishes the
                // pending step's map with its held inputs.
                let from_car = car.get_vr(&self.car_map)?;
                let from_surface = surface.get_vr(&self.surface_map)?;
                surface.set_vr(&self.surface_in[..2], &x)?;
                surface.set_vr(&self.surface_map_in, &from_car)?;
                car.set_vr(&self.car_map_in, &from_surface)?;
                w = surface.get_vr(&self.surface_w)?;
                f = car.get_vr(&self.car_f)?;
                passes = 1;
            }
            Coupling::GaussSeidel | Coupling::Iterate => loop {
                surface.set_vr(&self.surface_in, &[x[0], x[1], f[0], f[1]])?;
                let w_new = surface.get_vr(&self.surface_w)?;
                car.set_vr(&self.car_y, &w_new)?;
                f = car.get_vr(&self.car_f)?;
                passes += 1;
                let change = (w_new[0] - w[0]).abs().max((w_new[1] - w[1]).abs());
                w = w_new;
                if mode == Coupling::GaussSeidel || change <= self.tolerance {
                    break;
                }
                if passes >= self.max_passes {
                    return Err(Error::Input(format!(
                        "coupling did not converge to {} m in {passes} passes at x_1 = {:.3} m \
                         (last change {change:e} m; try a larger --tolerance)",
                        self.tolerance, x[0]
                    )));
                }
            },
        }
        let out = car.get_vr(&self.car_out)?;
        Ok(Sample {
            x,
            y_true: w,
            acc_s: out[0],
            pitch_rate: out[1],
            force: f,
            vehicle: [out[2], out[3], out[4], out[5]],
            passes,
            ..Sample::default()
        })
    }
}

/// The loop both cases share. From the first point (the units out of
/// Initialization Mode), at each point k: the estimator and, in `point`,
/// the case's units step to it, `point` solves the vehicle on its surface
/// there from the sample before, and the estimator takes the signals.
fn drive(
    o: &Options,
    n: usize,
    label: &str,
    mut first: Sample,
    mut est: Estimator,
    mut point: impl FnMut(f64, &Sample) -> Result<Sample, Error>,
) -> Result<RawRun, Error> {
    est.read(&mut first)?;
    let mut samples = Vec::with_capacity(n + 1);
    samples.push(first);
    let mut progress = Progress::new(n, o.progress, label);
    let start = Instant::now();
    for k in 1..=n {
        let t0 = (k - 1) as f64 * o.dt;
        est.unit.step(t0, o.dt)?;
        let mut s = point(t0, &samples[k - 1])?;
        s.t = k as f64 * o.dt;
        let speed = o.speed_at(s.t);
        est.measure(k, &mut s, speed)?;
        samples.push(s);
        progress.tick(k);
    }
    progress.finish();
    Ok(RawRun {
        run: Run {
            samples,
            wall: start.elapsed(),
        },
        estimator: est.raw,
    })
}

/// The core's monolithic solution for the same track case (with the same
/// window, if any), to report how far the co-simulation is from it:
/// max |w_cosim − w_mono| under each axle.
pub fn monolithic_distance(o: &Options, tr: &TrackOptions, run: &Run) -> Result<[f64; 2], Error> {
    use driveby_core::track::coupled::{Coupled, CoupledParams};
    use driveby_core::track::rail::TrackParams;
    let params = CoupledParams {
        vehicle: vehicle(o, HalfCarParams::TRACK)?,
        track: TrackParams {
            length: tr.length,
            damage_start: tr.damage_start,
            damage_end: tr.damage_end,
            damage_loss: tr.damage_loss,
            ..TrackParams::default()
        },
        speed: o.speed,
        x_start: o.x_start.unwrap_or(20.0),
        rail_gamma: tr.rail_gamma(),
        // With a window the reference has the same window: the whole of a
        // km-long line would cost a millisecond a step.
        window_half_length: (tr.window > 0.0).then_some(tr.window),
        ..CoupledParams::default()
    };
    let geometry = if let Some(file) = &tr.geometry_file {
        Some(
            driveby_core::profile::road::Profile::from_csv_file(file)
                .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?,
        )
    } else {
        (tr.geometry_class > 0)
            .then(|| {
                driveby_core::profile::geometry::GeometrySpec {
                    class: tr.geometry_class,
                    length: tr.length,
                    ..Default::default()
                }
                .generate()
            })
            .transpose()
            .map_err(|e| Error::Input(format!("--geometry-class: {e}")))?
    };
    let mut sim =
        Coupled::with_geometry(params, geometry).map_err(|e| Error::Input(e.to_string()))?;
    let mut d = [0.0f64; 2];
    for (k, s) in run.samples.iter().enumerate() {
        let m = if k == 0 {
            *sim.sample()
        } else {
            sim.step(o.dt).map_err(|e| Error::Input(e.to_string()))?
        };
        for (i, di) in d.iter_mut().enumerate() {
            *di = di.max((m.profile()[i] - s.y_true[i]).abs());
        }
    }
    Ok(d)
}

/// The road of a bridge run as its Road FMU makes it (None: smooth).
pub fn bridge_road(
    o: &Options,
    b: &BridgeOptions,
) -> Result<Option<driveby_core::profile::road::Profile>, Error> {
    use driveby_core::profile::road::{Profile, RoadSpec};
    let p = vehicle(o, HalfCarParams::ROAD)?;
    let (_, x_end) = bridge_ends(o, b, &p);
    let Some(r) = &b.road else {
        return Ok(None);
    };
    Ok(Some(match &r.profile {
        Some(file) => Profile::from_csv_file(file)
            .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?,
        None => RoadSpec {
            gd_n0: r.gd_n0,
            seed: r.seed,
            // As road_unit makes it.
            length: x_end + 1.0,
            ..RoadSpec::default()
        }
        .generate()
        .map_err(|e| Error::Input(format!("the road: {e}")))?,
    }))
}

/// The core's coupled ride ([`driveby_core::track::bridge::ride`]) of the
/// same bridge case, on the same road: max |w_cosim − w_mono| under each
/// axle, m.
pub fn bridge_monolithic_distance(
    o: &Options,
    b: &BridgeOptions,
    run: &Run,
) -> Result<[f64; 2], Error> {
    let p = vehicle(o, HalfCarParams::ROAD)?;
    let (x_start, _) = bridge_ends(o, b, &p);
    let road = bridge_road(o, b)?;
    let mono = driveby_core::track::bridge::ride(
        p,
        b.bridge,
        road.as_ref(),
        o.speed,
        x_start,
        (o.dt, run.samples.len().saturating_sub(1)),
        // The HalfCar FMU's g, which the case leaves at its start value.
        9.81,
    )
    .map_err(|e| Error::Input(e.to_string()))?;
    let mut d = [0.0f64; 2];
    for (m, s) in mono.iter().zip(&run.samples) {
        for (i, di) in d.iter_mut().enumerate() {
            *di = di.max((m.w[i] - s.y_true[i]).abs());
        }
    }
    Ok(d)
}
