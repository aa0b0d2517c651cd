//! The coach on the track through the FMUs: Coach.fmu (each wheelset's
//! force on each of two rails) ↔ Track.fmu with `loads = 4`, closed at
//! every communication point by one exchange of both units' maps (each
//! solves the same 4-contact problem from what the other published, which
//! is exact for these linear units).

use std::path::Path;

use crate::fmu::Unit;
use crate::Error;

/// What the coach ↔ track run takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoachTrackOptions {
    /// The coach's speed, m/s (constant).
    pub speed: f64,
    /// Communication step, s.
    pub dt: f64,
    /// The leading wheelset's start, m.
    pub x_start: f64,
    /// Communication steps after the start.
    pub steps: usize,
    /// The damage zone, m, and its loss of support stiffness.
    pub damage: (f64, f64, f64),
    /// FRA class and seed of the rail's geometry (None: a flat rail).
    pub geometry: Option<(u8, u64)>,
}

/// One communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct CoachTrackSample {
    /// Time, s.
    pub t: f64,
    /// Each wheelset's position, m, leading first.
    pub x: [f64; 4],
    /// The coach's sensors, in Coach.fmu's order of [`SENSORS`].
    pub readings: [f64; 10],
    /// The rail top under each wheelset (deflection plus geometry), m.
    pub w: [f64; 4],
}

/// Coach.fmu's sensors, as the coach's description names and orders them.
pub const SENSORS: [&str; 10] = [
    "acc_s",
    "pitch_rate",
    "acc_bogie_1",
    "pitch_rate_bogie_1",
    "acc_bogie_2",
    "pitch_rate_bogie_2",
    "acc_axle_1",
    "acc_axle_2",
    "acc_axle_3",
    "acc_axle_4",
];

/// The value references of `names` in `unit`, as an array of `N`.
fn vrs<const N: usize>(unit: &Unit, names: &[String]) -> Result<[u32; N], Error> {
    let mut out = [0; N];
    for (o, n) in out.iter_mut().zip(names) {
        *o = unit.vrs([n.as_str()])?[0];
    }
    Ok(out)
}

/// Names `{prefix}{i}{suffix}` for the wheelsets, and `{prefix}{i}{j}` for
/// a 4×4 map row by row.
fn per_wheel(prefix: &str, suffix: &str) -> Vec<String> {
    (1..=4).map(|i| format!("{prefix}{i}{suffix}")).collect()
}

fn per_pair(prefix: &str) -> Vec<String> {
    (1..=4)
        .flat_map(|i| (1..=4).map(move |j| format!("{prefix}{i}{j}")))
        .collect()
}

/// Each unit's published values and map (24 numbers), and where the other
/// takes them.
struct Link {
    coach_x: [u32; 4],
    track_x: [u32; 4],
    coach_out: [u32; 24],
    track_in: [u32; 24],
    track_out: [u32; 24],
    coach_in: [u32; 24],
    sensors: [u32; 10],
    track_w: [u32; 4],
}

impl Link {
    fn new(coach: &Unit, track: &Unit) -> Result<Self, Error> {
        let vehicle_map: Vec<String> = [
            per_wheel("F_", ""),
            per_pair("dF_dy_"),
            per_wheel("y_", "_ref"),
        ]
        .concat();
        let surface_map: Vec<String> = [
            per_wheel("w_", ""),
            per_pair("dw_dF_"),
            per_wheel("F_", "_ref"),
        ]
        .concat();
        let coach_in: Vec<String> = [
            per_wheel("y_", ""),
            per_pair("dw_dF_"),
            per_wheel("F_", "_ref"),
        ]
        .concat();
        let sensors: Vec<String> = SENSORS.iter().map(|s| s.to_string()).collect();
        Ok(Self {
            coach_x: vrs(coach, &per_wheel("x_", ""))?,
            track_x: vrs(track, &per_wheel("x_", ""))?,
            coach_out: vrs(coach, &vehicle_map)?,
            track_in: vrs(track, &vehicle_map)?,
            track_out: vrs(track, &surface_map)?,
            coach_in: vrs(coach, &coach_in)?,
            sensors: vrs(coach, &sensors)?,
            track_w: vrs(track, &per_wheel("w_", ""))?,
        })
    }

    /// The point's exchange: the positions to the track, then each unit's
    /// values and map to the other (both read before either is set).
    fn couple(
        &self,
        t: f64,
        coach: &mut Unit,
        track: &mut Unit,
    ) -> Result<CoachTrackSample, Error> {
        let x = coach.get_vr(&self.coach_x)?;
        track.set_vr(&self.track_x, &x)?;
        let from_track = track.get_vr(&self.track_out)?;
        let from_coach = coach.get_vr(&self.coach_out)?;
        coach.set_vr(&self.coach_in, &from_track)?;
        track.set_vr(&self.track_in, &from_coach)?;
        Ok(CoachTrackSample {
            t,
            x,
            readings: coach.get_vr(&self.sensors)?,
            w: track.get_vr(&self.track_w)?,
        })
    }
}

/// The coach over the track from `fmu_dir`'s Coach.fmu and Track.fmu:
/// every communication point from the start, the start in full static
/// equilibrium (the exchange is exact there too).
pub fn coach_track(fmu_dir: &Path, o: &CoachTrackOptions) -> Result<Vec<CoachTrackSample>, Error> {
    let mut coach = Unit::load(fmu_dir, "Coach")?;
    let mut track = Unit::load(fmu_dir, "Track")?;
    coach.set(&[("speed", o.speed), ("x_start", o.x_start)])?;
    track.set_i32("loads", 4)?;
    track.set(&[
        ("damage_start", o.damage.0),
        ("damage_end", o.damage.1),
        ("damage_loss", o.damage.2),
        // Held after a step, the track predicts where the loads have moved.
        ("speed", o.speed),
    ])?;
    if let Some((class, seed)) = o.geometry {
        track.set_i32("geometry_class", i32::from(class))?;
        let seed = i32::try_from(seed)
            .map_err(|_| Error::Input(format!("geometry seed {seed} must fit an Int32")))?;
        track.set_i32("geometry_seed", seed)?;
    }
    let link = Link::new(&coach, &track)?;
    coach.enter_init(0.0)?;
    track.enter_init(0.0)?;
    let mut samples = Vec::with_capacity(o.steps + 1);
    samples.push(link.couple(0.0, &mut coach, &mut track)?);
    coach.exit_init()?;
    track.exit_init()?;
    for k in 1..=o.steps {
        let t0 = (k - 1) as f64 * o.dt;
        coach.step(t0, o.dt)?;
        track.step(t0, o.dt)?;
        samples.push(link.couple(k as f64 * o.dt, &mut coach, &mut track)?);
    }
    Ok(samples)
}
