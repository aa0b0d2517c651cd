//! A recorded pass from an instrumented vehicle, read from CSV: a header
//! row naming the columns `time` (s), `acc_s` (m/s²), `pitch_rate` (rad/s)
//! and `speed` (m/s) or `position` (m, the front axle's); other columns
//! are ignored. Every fault is one error naming its line and column.

use std::path::Path;

use driveby_core::estimate::kalman::RigidPass;
use driveby_core::vehicle::sensors::{SensorError, SpeedProfile};

use crate::table::Table;
use crate::Error;

/// The samples of a recorded pass, checked: uniform time steps, the front
/// axle moving forwards.
#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// The sample period: the mean step, s.
    pub dt: f64,
    /// Front-axle position, m.
    pub x_front: Vec<f64>,
    /// Speed, m/s (from the file, or from the positions by differences).
    pub speed: Vec<f64>,
    /// Bounce acceleration, m/s².
    pub acc_s: Vec<f64>,
    /// Pitch rate, rad/s.
    pub pitch_rate: Vec<f64>,
    /// Whether the positions were integrated from the speed column.
    pub position_from_speed: bool,
    /// What was done to put a logger's samples on a uniform grid.
    pub timing: Timing,
}

/// What the reader did to a logger's samples: resampled them onto a
/// uniform grid (jitter, missing samples), filled a position or speed
/// column between its fixes (a GPS at 1–10 Hz beside the inertial
/// samples). Written into the estimate's JSON.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct Timing {
    /// Whether the samples were resampled onto t₀ + k·dt (linear
    /// interpolation in time): done when a step strays more than
    /// [`STEP_TOLERANCE`] from the period.
    pub resampled: bool,
    /// The largest step's deviation from the period, as a fraction of it.
    pub max_jitter: f64,
    /// Runs of missing samples, filled by the resampling.
    pub gaps: Vec<Gap>,
    /// When the position (or speed) column had blank cells: the rows that
    /// had a value (the fixes), interpolated between.
    pub fixes: Option<usize>,
}

/// A run of missing samples: a step of about m periods, m − 1 missing.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Gap {
    /// The input row (from 0) after the gap.
    pub row: usize,
    /// Samples missing.
    pub missing: usize,
    /// Time at the gap's start, s.
    pub t_s: f64,
    /// The front axle's travel over the gap, m.
    pub travel_m: f64,
}

impl Pass {
    /// The samples as the core's estimators and calibration take them.
    pub fn rigid(&self) -> RigidPass<'_> {
        RigidPass {
            dt: self.dt,
            x_front: &self.x_front,
            acc_s: &self.acc_s,
            pitch_rate: &self.pitch_rate,
        }
    }
}

/// How far a time step may stray from the sample period, relative, and the
/// samples be taken as they are (no resampling).
pub const STEP_TOLERANCE: f64 = 1e-3;

/// How far a time step may stray from the sample period (the median step),
/// relative, and still be a logger's jitter; a step of 2 − this periods or
/// more is a gap of m − 1 missing samples (m the step in periods, to the
/// nearest). Anything between is refused: a change of rate, or a clock
/// that cannot be trusted.
pub const JITTER_TOLERANCE: f64 = 0.25;

/// The fastest a vehicle may seem to move between two position fixes, m/s:
/// above it a fix has jumped.
pub const MAX_SPEED: f64 = 100.0;

/// Reads and checks a pass. Positions integrated from a speed column start
/// at `x_start` (trapezoidal rule: exact for a speed linear over each step).
pub fn read_pass(path: &Path, x_start: f64) -> Result<Pass, Error> {
    pass_of(Table::read(path)?, x_start)
}

/// [`read_pass`] on the text of a file called `name` in the messages.
pub fn parse_pass(text: &str, name: &str, x_start: f64) -> Result<Pass, Error> {
    pass_of(Table::parse(text, name)?, x_start)
}

/// The pass in `table` (dropped, with its text, once read).
pub(crate) fn pass_of(table: Table, x_start: f64) -> Result<Pass, Error> {
    Ok(Pass::of(recorded_of(
        &table,
        x_start,
        &["acc_s", "pitch_rate"],
    )?))
}

/// The time and placement columns of `table` and its sensor columns
/// `sensors` (each of them there: see [`Table::need`]).
pub fn recorded_of(table: &Table, x_start: f64, sensors: &[&str]) -> Result<Recorded, Error> {
    let time = table.need("time")?;
    let mut wanted = vec![(time, "time")];
    for &name in sensors {
        wanted.push((table.need(name)?, name));
    }
    let (speed, position) = (table.find("speed"), table.find("position"));
    if speed.is_none() && position.is_none() {
        return Err(table.header_error(
            "neither a `speed` nor a `position` column: one is needed to place the profile".into(),
        ));
    }
    // A position column is the measurement of where the car was; a speed
    // column only its derivative: position wins when both are there.
    let mut columns = table.numbers(&wanted)?.into_iter();
    let t = columns.next().unwrap_or_default();
    let named = sensors.iter().map(|s| s.to_string()).zip(columns).collect();
    let lines = table.lines();
    // Blank cells in the position or speed column are samples between a
    // GPS's fixes.
    let third = match position {
        Some(p) => table.blank_or_numbers(p, "position")?,
        None => table.blank_or_numbers(speed.unwrap_or_default(), "speed")?,
    };
    let placement = if position.is_some() {
        Placement::Position(third)
    } else {
        Placement::Speed(third, x_start)
    };
    Recorded::from_columns(t, named, placement).map_err(|e| match e.sample {
        Some(i) => table.error(lines[i], e.message),
        None => table.file_error(e.message),
    })
}

/// Where the vehicle was at each sample.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// The front axle's measured positions, m.
    Position(Vec<f64>),
    /// The speed, m/s, and the front axle's position at the first sample, m:
    /// the positions are its integral (trapezoidal rule: exact for a speed
    /// linear over each step).
    Speed(Vec<f64>, f64),
}

/// What is wrong with a pass's samples: the message, and the index of the
/// sample it is about (None: the whole pass).
#[derive(Debug, Clone, PartialEq)]
pub struct SampleError {
    /// The sample (row) index, from 0.
    pub sample: Option<usize>,
    /// The message (the CLI puts the file and line before it).
    pub message: String,
}

impl Pass {
    /// Checks the columns of a pass and makes it: at least 8 samples of
    /// finite numbers, all columns as long, uniform time steps, the front
    /// axle moving forwards. The CSV reader and the Python module both
    /// come here, so they accept and refuse the same passes.
    pub fn from_columns(
        t: Vec<f64>,
        acc_s: Vec<f64>,
        pitch_rate: Vec<f64>,
        placement: Placement,
    ) -> Result<Pass, SampleError> {
        Ok(Pass::of(Recorded::from_columns(
            t,
            vec![("acc_s".into(), acc_s), ("pitch_rate".into(), pitch_rate)],
            placement,
        )?))
    }

    /// The half-car's pass of a recorded pass with `acc_s` and
    /// `pitch_rate`, in that order.
    fn of(r: Recorded) -> Pass {
        let mut sensors = r.sensors.into_iter().map(|(_, v)| v);
        let mut next = || sensors.next().unwrap_or_default();
        let (acc_s, pitch_rate) = (next(), next());
        Pass {
            t: r.t,
            dt: r.dt,
            x_front: r.x_front,
            speed: r.speed,
            acc_s,
            pitch_rate,
            position_from_speed: r.position_from_speed,
            timing: r.timing,
        }
    }
}

/// A recorded pass of any vehicle: its time, placement and the sensors'
/// columns by name, checked and put on a uniform grid as [`Pass`]'s are
/// (the half-car's pass is one of these with `acc_s` and `pitch_rate`).
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// The sample period, s.
    pub dt: f64,
    /// The leading wheel's position, m.
    pub x_front: Vec<f64>,
    /// Speed, m/s.
    pub speed: Vec<f64>,
    /// Each sensor's column: its name and readings.
    pub sensors: Vec<(String, Vec<f64>)>,
    /// Whether the positions were integrated from the speed column.
    pub position_from_speed: bool,
    /// What was done to put a logger's samples on a uniform grid.
    pub timing: Timing,
}

impl Recorded {
    /// Checks the columns of a pass and makes it (see
    /// [`Pass::from_columns`], the same rules for every sensor's column).
    pub fn from_columns(
        t: Vec<f64>,
        sensors: Vec<(String, Vec<f64>)>,
        placement: Placement,
    ) -> Result<Recorded, SampleError> {
        let whole = |message: String| SampleError {
            sample: None,
            message,
        };
        let at = |i: usize, message: String| SampleError {
            sample: Some(i),
            message,
        };
        let (third, third_name) = match &placement {
            Placement::Position(x) => (x, "position"),
            Placement::Speed(v, _) => (v, "speed"),
        };
        let n = t.len();
        let named = sensors
            .iter()
            .map(|(name, c)| (name.as_str(), c))
            .chain([(third_name, third)]);
        for (name, column) in named {
            if column.len() != n {
                return Err(whole(format!(
                    "column `{name}` has {} samples, column `time` {n}",
                    column.len()
                )));
            }
        }
        let finite = [("time", &t)]
            .into_iter()
            .chain(sensors.iter().map(|(name, c)| (name.as_str(), c)));
        for (name, column) in finite {
            if let Some(i) = column.iter().position(|v| !v.is_finite()) {
                return Err(at(
                    i,
                    format!("column `{name}`: {} is not finite", column[i]),
                ));
            }
        }
        // NaN in the position or speed column is a blank: no fix there.
        if let Some(i) = third.iter().position(|v| v.is_infinite()) {
            return Err(at(
                i,
                format!("column `{third_name}`: {} is not finite", third[i]),
            ));
        }
        if n < 8 {
            return Err(whole(format!(
                "{n} data rows after the header; a pass needs at least 8"
            )));
        }
        for (i, w) in t.windows(2).enumerate() {
            if w[1] <= w[0] {
                return Err(at(
                    i + 1,
                    format!(
                        "column `time`: {} s does not increase (previous {} s)",
                        w[1], w[0]
                    ),
                ));
            }
        }
        let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let mean_dt = (t[n - 1] - t[0]) / (n - 1) as f64;
        let uniform = steps
            .iter()
            .all(|h| (h / mean_dt - 1.0).abs() <= STEP_TOLERANCE);
        let dt = if uniform {
            mean_dt
        } else {
            // The median step, refined: the whole span over the periods it
            // holds (a gap of m periods counts m), so that a long gap's
            // count does not take the median's error m times.
            let mid = steps.len() / 2;
            let median = *steps.select_nth_unstable_by(mid, f64::total_cmp).1;
            let periods: f64 = t
                .windows(2)
                .map(|w| ((w[1] - w[0]) / median).round().max(1.0))
                .sum();
            (t[n - 1] - t[0]) / periods
        };
        let mut timing = Timing::default();
        for (i, w) in t.windows(2).enumerate() {
            let r = (w[1] - w[0]) / dt;
            let m = r.round().max(1.0);
            // A step of two periods or more (less the jitter) is a gap, its
            // count to the nearest sample (the grid is the period's anyway).
            let off = if m >= 2.0 && r >= 2.0 - JITTER_TOLERANCE {
                0.0
            } else {
                (r - 1.0).abs()
            };
            if uniform {
                continue;
            }
            if off > JITTER_TOLERANCE {
                return Err(at(
                    i + 1,
                    format!(
                        "column `time`: a step of {:.6e} s where the sample period is {dt:.6e} s: neither a logger's jitter (within {} %) nor whole samples missing",
                        w[1] - w[0],
                        JITTER_TOLERANCE * 100.0
                    ),
                ));
            }
            timing.max_jitter = timing.max_jitter.max(off);
            if m >= 2.0 {
                timing.gaps.push(Gap {
                    row: i + 1,
                    missing: m as usize - 1,
                    t_s: w[0],
                    travel_m: 0.0,
                });
            }
        }
        let position_from_speed = matches!(placement, Placement::Speed(..));
        let (x_front, speed) = match placement {
            Placement::Position(mut x) => {
                if x.iter().any(|v| v.is_nan()) {
                    timing.fixes = Some(fill_positions(&t, &mut x).map_err(|(i, m)| at(i, m))?);
                }
                for (i, w) in x.windows(2).enumerate() {
                    if w[1] < w[0] {
                        return Err(at(
                            i + 1,
                            format!("column `position`: {} m is behind the previous {} m: the vehicle may stop but not reverse", w[1], w[0]),
                        ));
                    }
                }
                let mut v: Vec<f64> = x
                    .windows(2)
                    .zip(t.windows(2))
                    .map(|(x, t)| (x[1] - x[0]) / (t[1] - t[0]))
                    .collect();
                v.insert(0, v[0]);
                (x, v)
            }
            Placement::Speed(mut v, x_start) => {
                if !x_start.is_finite() {
                    return Err(whole(format!(
                        "the start position {x_start} m is not finite"
                    )));
                }
                if v.iter().any(|v| v.is_nan()) {
                    timing.fixes = Some(fill_speeds(&t, &mut v).map_err(|(i, m)| at(i, m))?);
                }
                for (i, &v) in v.iter().enumerate() {
                    if v < 0.0 {
                        return Err(at(
                            i,
                            format!("column `speed`: {v} m/s; the speed must be ≥ 0 (the vehicle may stop but not reverse)"),
                        ));
                    }
                }
                let mut x = Vec::with_capacity(n);
                x.push(x_start);
                for k in 1..n {
                    x.push(x[k - 1] + 0.5 * (v[k] + v[k - 1]) * (t[k] - t[k - 1]));
                }
                (x, v)
            }
        };
        for g in &mut timing.gaps {
            g.travel_m = x_front[g.row] - x_front[g.row - 1];
        }
        // A logger's samples onto t₀ + k·dt; uniform ones as they are.
        let (t, x_front, speed, sensors) = if uniform {
            (t, x_front, speed, sensors)
        } else {
            timing.resampled = true;
            let columns: Vec<&[f64]> = [&x_front[..], &speed[..]]
                .into_iter()
                .chain(sensors.iter().map(|(_, c)| &c[..]))
                .collect();
            let (grid, mut out) = resampled(&t, dt, &columns);
            let named: Vec<(String, Vec<f64>)> = sensors
                .into_iter()
                .zip(out.drain(2..))
                .map(|((name, _), c)| (name, c))
                .collect();
            let speed = out.pop().unwrap_or_default();
            let x_front = out.pop().unwrap_or_default();
            (grid, x_front, speed, named)
        };
        Ok(Recorded {
            dt,
            x_front,
            speed,
            sensors,
            position_from_speed,
            timing,
            t,
        })
    }
}

/// The grid t₀ + k·dt over `t`, and the columns at times `t` on it by
/// linear interpolation in time.
fn resampled(t: &[f64], dt: f64, columns: &[&[f64]]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = t.len();
    let count = ((t[n - 1] - t[0]) / dt + 1e-9).floor() as usize + 1;
    let grid: Vec<f64> = (0..count).map(|k| t[0] + k as f64 * dt).collect();
    let mut j = 0;
    let mut out: Vec<Vec<f64>> = vec![Vec::with_capacity(count); columns.len()];
    for &tk in &grid {
        while j + 2 < n && t[j + 1] < tk {
            j += 1;
        }
        let s = ((tk - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
        for (o, c) in out.iter_mut().zip(columns.iter()) {
            o.push(c[j] + s * (c[j + 1] - c[j]));
        }
    }
    (grid, out)
}

/// The rows of `column` that have a value (the fixes), at least 2, and
/// the median interval between them; the samples before the first and
/// after the last may lie at most one interval (and the jitter) away.
/// An error names the sample.
fn fixes_of(t: &[f64], values: &[f64], column: &str) -> Result<(Vec<usize>, f64), (usize, String)> {
    let known: Vec<usize> = (0..values.len()).filter(|&i| !values[i].is_nan()).collect();
    if known.len() < 2 {
        return Err((
            0,
            format!(
                "column `{column}` has {} values: at least 2 fixes are needed to interpolate between",
                known.len()
            ),
        ));
    }
    let mut spans: Vec<f64> = known.windows(2).map(|w| t[w[1]] - t[w[0]]).collect();
    let mid = spans.len() / 2;
    let interval = *spans.select_nth_unstable_by(mid, f64::total_cmp).1;
    let (first, last) = (known[0], known[known.len() - 1]);
    for (edge, end, which) in [(0, first, "first"), (t.len() - 1, last, "last")] {
        if (t[edge] - t[end]).abs() > interval * (1.0 + JITTER_TOLERANCE) {
            return Err((
                edge,
                format!(
                    "column `{column}`: {:.3} s of samples beyond the {which} fix, more than a fix interval ({interval:.3} s)",
                    (t[edge] - t[end]).abs()
                ),
            ));
        }
    }
    Ok((known, interval))
}

/// Fills the blank (NaN) positions between fixes with the monotone cubic
/// through them (Fritsch–Carlson: C¹, so the speed is continuous, and
/// increasing where the fixes increase), and linearly with the end
/// slopes for at most one fix interval before the first fix and after the
/// last. Checks the fixes: increasing, no faster than [`MAX_SPEED`].
/// Returns how many fixes there were; an error names the sample.
fn fill_positions(t: &[f64], x: &mut [f64]) -> Result<usize, (usize, String)> {
    let (fixes, _) = fixes_of(t, x, "position")?;
    let slopes: Vec<f64> = fixes
        .windows(2)
        .map(|w| (x[w[1]] - x[w[0]]) / (t[w[1]] - t[w[0]]))
        .collect();
    for (w, &v) in fixes.windows(2).zip(&slopes) {
        if v < 0.0 {
            return Err((
                w[1],
                format!("column `position`: the fix {} m is behind the one before ({} m): the vehicle may stop but not reverse", x[w[1]], x[w[0]]),
            ));
        }
        if v > MAX_SPEED {
            return Err((
                w[1],
                format!("column `position`: the fix {} m is {v:.1} m/s from the one before: faster than {MAX_SPEED} m/s, a fix has jumped", x[w[1]]),
            ));
        }
    }
    // Fritsch–Carlson derivatives at the fixes.
    let m = fixes.len();
    let h: Vec<f64> = fixes.windows(2).map(|w| t[w[1]] - t[w[0]]).collect();
    let mut d = vec![0.0; m];
    d[0] = slopes[0];
    d[m - 1] = slopes[m - 2];
    for i in 1..m - 1 {
        // Beside a stop (a slope of 0) the speed is 0 at the fix: the
        // cubic then stays monotone, standing still over the stop.
        if slopes[i - 1] == 0.0 || slopes[i] == 0.0 {
            continue;
        }
        let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
        d[i] = (w1 + w2) / (w1 / slopes[i - 1] + w2 / slopes[i]);
    }
    let (first, last) = (fixes[0], fixes[m - 1]);
    let (x_first, x_last) = (x[first], x[last]);
    for i in 0..first {
        x[i] = x_first + d[0] * (t[i] - t[first]);
    }
    for i in last + 1..t.len() {
        x[i] = x_last + d[m - 1] * (t[i] - t[last]);
    }
    for (k, w) in fixes.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (xa, xb) = (x[a], x[b]);
        for i in a + 1..b {
            let s = (t[i] - t[a]) / h[k];
            let (s2, s3) = (s * s, s * s * s);
            let cubic = (2.0 * s3 - 3.0 * s2 + 1.0) * xa
                + (s3 - 2.0 * s2 + s) * h[k] * d[k]
                + (-2.0 * s3 + 3.0 * s2) * xb
                + (s3 - s2) * h[k] * d[k + 1];
            // Monotone in exact arithmetic; round-off must not step back
            // (over a stop, xa = xb, it would by an ulp).
            x[i] = cubic.clamp(x[i - 1], xb);
        }
    }
    Ok(m)
}

/// Below this speed (m/s) for at least [`STOP_SECONDS`], the vehicle is
/// standing: a stop in the estimate's JSON.
pub const STOP_SPEED: f64 = 0.1;

/// See [`STOP_SPEED`], s.
pub const STOP_SECONDS: f64 = 1.0;

/// Where the vehicle stood during a pass.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Stop {
    /// Time it stopped, s.
    pub t_s: f64,
    /// How long it stood, s.
    pub duration_s: f64,
    /// The front axle's position, m.
    pub x_m: f64,
}

impl Pass {
    /// The stops: runs of samples slower than [`STOP_SPEED`] lasting at
    /// least [`STOP_SECONDS`].
    pub fn stops(&self) -> Vec<Stop> {
        stops_of(&self.t, &self.speed, &self.x_front)
    }
}

/// The stops of samples at times `t` with speeds `speed` and positions
/// `x`: runs slower than [`STOP_SPEED`] lasting at least [`STOP_SECONDS`].
pub fn stops_of(t: &[f64], speed: &[f64], x: &[f64]) -> Vec<Stop> {
    let mut stops = Vec::new();
    let n = t.len();
    let mut k = 0;
    while k < n {
        if speed[k] >= STOP_SPEED {
            k += 1;
            continue;
        }
        let start = k;
        while k < n && speed[k] < STOP_SPEED {
            k += 1;
        }
        let duration = t[k - 1] - t[start];
        if duration >= STOP_SECONDS {
            stops.push(Stop {
                t_s: t[start],
                duration_s: duration,
                x_m: x[start],
            });
        }
    }
    stops
}

/// Fills the blank (NaN) speeds linearly between the known ones, and with
/// the nearest for at most one interval before the first and after the
/// last. Returns how many speeds were known.
fn fill_speeds(t: &[f64], v: &mut [f64]) -> Result<usize, (usize, String)> {
    let (known, _) = fixes_of(t, v, "speed")?;
    let (first, last) = (known[0], known[known.len() - 1]);
    let (vf, vl) = (v[first], v[last]);
    v[..first].fill(vf);
    v[last + 1..].fill(vl);
    for w in known.windows(2) {
        let (a, b) = (w[0], w[1]);
        for i in a + 1..b {
            let s = (t[i] - t[a]) / (t[b] - t[a]);
            v[i] = v[a] + s * (v[b] - v[a]);
        }
    }
    Ok(known.len())
}

/// Reads a speed log: a CSV with a header naming `time` (s) and `speed`
/// (m/s); the speed is linear in time between its rows.
pub fn read_speed_profile(path: &Path) -> Result<SpeedProfile, Error> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::Input(format!("{name}: {e}")))?;
    parse_speed_profile(&text, &name)
}

/// [`read_speed_profile`] on a file's text.
pub fn parse_speed_profile(text: &str, name: &str) -> Result<SpeedProfile, Error> {
    let table = Table::parse(text, name)?;
    let wanted = [
        (table.need("time")?, "time"),
        (table.need("speed")?, "speed"),
    ];
    let mut columns = table.numbers(&wanted)?;
    let lines = table.lines();
    if lines.is_empty() {
        return Err(table.file_error("no data rows after the header".into()));
    }
    let (v, t) = (
        columns.pop().unwrap_or_default(),
        columns.pop().unwrap_or_default(),
    );
    SpeedProfile::new(t, v).map_err(|e| match e {
        SensorError::Speed { index, message } => table.error(lines[index], message),
        other => table.file_error(other.to_string()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn csv(rows: &[&str]) -> String {
        rows.join("\n")
    }

    fn eight(header: &str, row: impl Fn(usize) -> String) -> String {
        let mut s = vec![header.to_string()];
        s.extend((0..8).map(row));
        s.join("\n")
    }

    #[test]
    fn reads_speed_or_position_and_ignores_other_columns() {
        let text = eight("Time,acc_s,extra,pitch_rate,speed", |k| {
            format!("{},0.1,x,0.01,{}", k as f64 * 0.01, 10.0 + k as f64)
        });
        let p = parse_pass(&text, "p.csv", 5.0).unwrap();
        assert_eq!(p.t.len(), 8);
        assert!(p.position_from_speed);
        assert_eq!(p.x_front[0], 5.0);
        assert!((p.x_front[1] - (5.0 + 0.5 * 21.0 * 0.01)).abs() < 1e-12);
        let text = eight("time,acc_s,pitch_rate,position", |k| {
            format!("{},0.1,0.01,{}", k as f64 * 0.01, 2.0 + k as f64 * 0.2)
        });
        let p = parse_pass(&text, "p.csv", 0.0).unwrap();
        assert!(!p.position_from_speed);
        assert!((p.speed[3] - 20.0).abs() < 1e-9);
    }

    fn error(text: &str) -> String {
        parse_pass(text, "p.csv", 0.0).unwrap_err().to_string()
    }

    #[test]
    fn every_fault_names_its_line_and_column() {
        let good = |k: usize| format!("{},0.1,0.01,20", k as f64 * 0.01);
        let h = "time,acc_s,pitch_rate,speed";
        assert!(error("").contains("empty"));
        assert!(error(h).contains("0 data rows"));
        assert!(error(&eight("time,acc_s,speed", good)).contains("no column `pitch_rate`"));
        assert!(error(&eight("time,acc_s,pitch_rate", good))
            .contains("neither a `speed` nor a `position`"));
        let with = |bad_row: usize, text: &str| {
            eight(h, |k| {
                if k == bad_row {
                    text.to_string()
                } else {
                    good(k)
                }
            })
        };
        let e = error(&with(3, "0.03,abc,0.01,20"));
        assert!(
            e.contains("line 5") && e.contains("`acc_s`") && e.contains("not a number"),
            "{e}"
        );
        let e = error(&with(2, "0.02,NaN,0.01,20"));
        assert!(e.contains("line 4") && e.contains("not finite"), "{e}");
        let e = error(&with(4, "0.03,0.1,0.01,20"));
        assert!(
            e.contains("line 6") && e.contains("does not increase"),
            "{e}"
        );
        let e = error(&with(4, "0.035,0.1,0.01,20"));
        assert!(e.contains("line 6") && e.contains("jitter"), "{e}");
        let e = error(&with(5, "0.05,0.1,0.01,-0.5"));
        assert!(
            e.contains("line 7") && e.contains("`speed`") && e.contains("≥ 0"),
            "{e}"
        );
        // A speed of 0 is a stop, not a fault.
        let stop = parse_pass(&with(5, "0.05,0.1,0.01,0"), "p.csv", 0.0).unwrap();
        assert_eq!(stop.speed[5], 0.0);
        let e = error(&with(5, "0.05,0.1"));
        assert!(e.contains("line 7") && e.contains("missing"), "{e}");
        let e = parse_speed_profile("time,speed\n0,10\n1,-1", "v.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("speed ≥ 0"), "{e}");
        let e = parse_speed_profile("time,speed\n0,10\n0,12", "v.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("line 3") && e.contains("does not increase"),
            "{e}"
        );
        let e = error(&csv(&[
            "time,acc_s,pitch_rate,position",
            "0,0,0,1",
            "0.01,0,0,0.5",
            "0.02,0,0,2",
            "0.03,0,0,3",
            "0.04,0,0,4",
            "0.05,0,0,5",
            "0.06,0,0,6",
            "0.07,0,0,7",
        ]));
        assert!(e.contains("line 3") && e.contains("`position`"), "{e}");
    }

    /// A pass at 1 kHz of 400 samples: x = 5 + 20 t + t² (where `fix`
    /// gives it, offset by what it gives), acc = t, rate = 2 t.
    fn logger_rows(
        time: impl Fn(usize) -> f64,
        keep: impl Fn(usize) -> bool,
        fix: impl Fn(usize) -> Option<f64>,
    ) -> String {
        let mut s = vec!["time,acc_s,pitch_rate,position".to_string()];
        for k in (0..400).filter(|&k| keep(k)) {
            let t = time(k);
            let x = fix(k)
                .map(|dx| format!("{}", 5.0 + 20.0 * t + t * t + dx))
                .unwrap_or_default();
            s.push(format!("{t},{t},{},{x}", 2.0 * t));
        }
        s.join("\n")
    }

    fn refused(text: &str) -> String {
        match parse_pass(text, "p.csv", 0.0) {
            Ok(_) => panic!("accepted"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn a_loggers_jitter_and_missing_samples_are_resampled() {
        // Time stamps ±10 % of the period off the grid, deterministic.
        let jitter = |k: usize| 1e-3 * (k as f64 + 0.1 * (((k * 7919) % 11) as f64 / 5.0 - 1.0));
        let text = logger_rows(jitter, |k| !(100..150).contains(&k), |_| Some(0.0));
        let p = parse_pass(&text, "p.csv", 0.0).unwrap();
        assert!(p.timing.resampled);
        assert!(
            p.timing.max_jitter > 0.05 && p.timing.max_jitter < 0.21,
            "{}",
            p.timing.max_jitter
        );
        assert_eq!(p.timing.gaps.len(), 1);
        assert_eq!(p.timing.gaps[0].missing, 50);
        assert!((p.timing.gaps[0].travel_m - 20.2 * 0.051).abs() < 0.05);
        // A uniform grid again, every sample back; the linear columns exact.
        assert!((p.dt - 1e-3).abs() < 1e-4);
        assert!(p
            .t
            .windows(2)
            .all(|w| ((w[1] - w[0]) / p.dt - 1.0).abs() < 1e-9));
        assert!(p.t.len() >= 398);
        for (k, &t) in p.t.iter().enumerate() {
            assert!((p.acc_s[k] - t).abs() < 1e-12 && (p.pitch_rate[k] - 2.0 * t).abs() < 1e-12);
        }
        // A step neither jitter nor whole samples is refused with its line.
        let half = |k: usize| {
            if k < 200 {
                k as f64 * 1e-3
            } else {
                (k as f64 + 0.5) * 1e-3
            }
        };
        let e = refused(&logger_rows(half, |_| true, |_| Some(0.0)));
        assert!(e.contains("line 202") && e.contains("jitter"), "{e}");
    }

    #[test]
    fn a_gps_at_10_hz_beside_1_khz_samples_is_interpolated_smoothly() {
        let uniform = |k: usize| k as f64 * 1e-3;
        let at_10_hz = |k: usize| k.is_multiple_of(100).then_some(0.0);
        let p = parse_pass(&logger_rows(uniform, |_| true, at_10_hz), "p.csv", 0.0).unwrap();
        assert_eq!(p.timing.fixes, Some(4));
        assert!(!p.timing.resampled);
        // The monotone cubic through fixes of x = 5 + 20 t + t²: within
        // 3e-3 m inside (measured 1.5e-3: the harmonic-mean slopes are
        // not a quadratic's), the last 0.1 s extrapolated on the end slope.
        let worst =
            p.t.iter()
                .zip(&p.x_front)
                .take(301)
                .map(|(t, x)| (x - (5.0 + 20.0 * t + t * t)).abs())
                .fold(0.0, f64::max);
        assert!(worst < 3e-3, "{worst}");
        assert!(p.speed.iter().all(|v| (v - 20.4).abs() < 0.5));
        // A fix that jumps, one that goes back, too few fixes, samples far
        // before the first fix: refused, with the line.
        let off = |dx: f64| move |k: usize| at_10_hz(k).map(|_| if k == 200 { dx } else { 0.0 });
        let e = refused(&logger_rows(uniform, |_| true, off(30.0)));
        assert!(e.contains("line 202") && e.contains("jumped"), "{e}");
        let e = refused(&logger_rows(uniform, |_| true, off(-3.0)));
        assert!(e.contains("line 202") && e.contains("not reverse"), "{e}");
        // Fixes that stand still (a stop) keep the cubic standing between
        // them: positions never decrease.
        let mut rows = vec!["time,acc_s,pitch_rate,position".to_string()];
        for k in 0..400 {
            let fix = match k {
                0 => "5",
                100 | 200 => "7",
                300 => "9",
                _ => "",
            };
            rows.push(format!("{},0.1,0.01,{fix}", k as f64 * 1e-3));
        }
        let p = parse_pass(&rows.join("\n"), "p.csv", 0.0).unwrap();
        assert!(p.x_front.windows(2).all(|w| w[1] >= w[0]));
        assert!(p.x_front[100..=200].iter().all(|x| *x == 7.0));
        let e = refused(&logger_rows(uniform, |_| true, |k| (k == 0).then_some(0.0)));
        assert!(e.contains("2 fixes"), "{e}");
        let late = |k: usize| (k == 250 || k == 300).then_some(0.0);
        let e = refused(&logger_rows(uniform, |_| true, late));
        assert!(e.contains("line 2") && e.contains("first fix"), "{e}");
    }
}
