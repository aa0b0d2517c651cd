//! A recorded pass from an instrumented vehicle, read from CSV: a header
//! row naming the columns `time` (s), `acc_s` (m/s²), `pitch_rate` (rad/s)
//! and `speed` (m/s) or `position` (m, the front axle's); other columns
//! are ignored. Every fault is one error naming its line and column.

use std::path::Path;

use driveby_core::kalman::RigidPass;
use driveby_core::sensors::{SensorError, SpeedProfile};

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

/// How far a time step may stray from the mean step, relative: a logger's
/// jitter, not a gap or a change of rate.
pub const STEP_TOLERANCE: f64 = 1e-3;

/// Reads and checks a pass. Positions integrated from a speed column start
/// at `x_start` (trapezoidal rule: exact for a speed linear over each step).
pub fn read_pass(path: &Path, x_start: f64) -> Result<Pass, Error> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::Input(format!("{name}: {e}")))?;
    parse_pass(&text, &name, x_start)
}

/// [`read_pass`] on the text of a file called `name` in the messages.
pub fn parse_pass(text: &str, name: &str, x_start: f64) -> Result<Pass, Error> {
    let table = Table::parse(text, name)?;
    let (time, acc, rate) = (
        table.need("time")?,
        table.need("acc_s")?,
        table.need("pitch_rate")?,
    );
    let (speed, position) = (table.find("speed"), table.find("position"));
    if speed.is_none() && position.is_none() {
        return Err(table.header_error(
            "neither a `speed` nor a `position` column: one is needed to place the profile".into(),
        ));
    }
    // A position column is the measurement of where the car was; a speed
    // column only its derivative: position wins when both are there.
    let wanted: Vec<(usize, &str)> = [
        Some((time, "time")),
        Some((acc, "acc_s")),
        Some((rate, "pitch_rate")),
        position.map(|p| (p, "position")),
        speed.filter(|_| position.is_none()).map(|s| (s, "speed")),
    ]
    .into_iter()
    .flatten()
    .collect();
    let columns = table.numbers(&wanted)?;
    let lines = table.lines();
    let mut columns = columns.into_iter();
    let mut next = || columns.next().unwrap_or_default();
    let (t, acc_s, pitch_rate, third) = (next(), next(), next(), next());
    let placement = if position.is_some() {
        Placement::Position(third)
    } else {
        Placement::Speed(third, x_start)
    };
    Pass::from_columns(t, acc_s, pitch_rate, placement).map_err(|e| match e.sample {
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
        for (name, column) in [
            ("acc_s", &acc_s),
            ("pitch_rate", &pitch_rate),
            (third_name, third),
        ] {
            if column.len() != n {
                return Err(whole(format!(
                    "column `{name}` has {} samples, column `time` {n}",
                    column.len()
                )));
            }
        }
        for (name, column) in [
            ("time", &t),
            ("acc_s", &acc_s),
            ("pitch_rate", &pitch_rate),
            (third_name, third),
        ] {
            if let Some(i) = column.iter().position(|v| !v.is_finite()) {
                return Err(at(
                    i,
                    format!("column `{name}`: {} is not finite", column[i]),
                ));
            }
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
        let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
        for (i, w) in t.windows(2).enumerate() {
            if ((w[1] - w[0]) / dt - 1.0).abs() > STEP_TOLERANCE {
                return Err(at(
                    i + 1,
                    format!(
                        "column `time`: a step of {:.6e} s where the mean step is {dt:.6e} s: the sample rate must be uniform (within {} %)",
                        w[1] - w[0],
                        STEP_TOLERANCE * 100.0
                    ),
                ));
            }
        }
        let position_from_speed = matches!(placement, Placement::Speed(..));
        let (x_front, speed) = match placement {
            Placement::Position(x) => {
                for (i, w) in x.windows(2).enumerate() {
                    if w[1] <= w[0] {
                        return Err(at(
                            i + 1,
                            format!("column `position`: {} m does not increase (previous {} m): the vehicle must move forwards", w[1], w[0]),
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
            Placement::Speed(v, x_start) => {
                if !x_start.is_finite() {
                    return Err(whole(format!(
                        "the start position {x_start} m is not finite"
                    )));
                }
                for (i, &v) in v.iter().enumerate() {
                    if v <= 0.0 {
                        return Err(at(
                            i,
                            format!("column `speed`: {v} m/s; the speed must be > 0"),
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
        Ok(Pass {
            dt,
            x_front,
            speed,
            acc_s,
            pitch_rate,
            position_from_speed,
            t,
        })
    }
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
        let e = error(&with(4, "0.0405,0.1,0.01,20"));
        assert!(e.contains("line 6") && e.contains("uniform"), "{e}");
        let e = error(&with(5, "0.05,0.1,0.01,0"));
        assert!(
            e.contains("line 7") && e.contains("`speed`") && e.contains("> 0"),
            "{e}"
        );
        let e = error(&with(5, "0.05,0.1"));
        assert!(e.contains("line 7") && e.contains("missing"), "{e}");
        let e = parse_speed_profile("time,speed\n0,10\n1,0", "v.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("speed > 0"), "{e}");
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
            "0.01,0,0,1",
            "0.02,0,0,2",
            "0.03,0,0,3",
            "0.04,0,0,4",
            "0.05,0,0,5",
            "0.06,0,0,6",
            "0.07,0,0,7",
        ]));
        assert!(e.contains("line 3") && e.contains("`position`"), "{e}");
    }
}
