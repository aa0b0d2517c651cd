//! A rail model whose cost does not grow with the line: only a window of
//! the rail around the loads is modelled, and the window follows the
//! vehicle. Outside it the rail is taken at rest, which is exact to far
//! below round-off once the window reaches where the response has decayed
//! (a beam on springs decays as e^(−βx), β = (k_f/4EI)^¼ ≈ 1.46 /m for the
//! defaults: 30 m is e^(−44)).
//!
//! Moving the window changes the discrete model, which Newmark's average
//! acceleration rule (γ = ½) does not tolerate over long runs: its
//! high-frequency modes are undamped and grow. The window therefore needs
//! γ > ½ for the rail (0.51 suffices); the vehicle keeps its own γ.
//!
//! The window spans whole sleeper spacings of the full line, so its
//! sleepers (and their damage) are those of the line. When the loads have
//! moved a spacing on, the window is rebuilt one spacing further and the
//! state of the overlap is carried over; the rail entering it is at rest.

use crate::numerics::invalid::Invalid;
use crate::track::rail::{RailState, Track, TrackError, TrackParams};

/// The default half-length of the window, m: the static response has
/// decayed below round-off there (e^(−β·30) < 1e-18). On the paper's 140 m
/// case (rail γ = 0.51) the window is within 3e-14 m of the whole line with
/// support damping, and within about 1e-8 m undamped (where the ringing of
/// the rail depends on where it ends, for the whole line too).
pub const DEFAULT_HALF_LENGTH: f64 = 30.0;

/// A rail model over a window that follows the loads (or, with no
/// half-length, over the whole line).
#[derive(Debug, Clone)]
pub struct WindowedTrack {
    line: TrackParams,
    gamma: f64,
    half: Option<f64>,
    // The loads of the last committed step (global positions), which a
    // moved window's accelerations must balance.
    loads: (Vec<f64>, Vec<f64>),
    pending: Vec<f64>,
    // The window starts at sleeper `first` of the line and spans `spacings`.
    first: usize,
    spacings: usize,
    track: Track,
}

impl WindowedTrack {
    /// The line `line`, modelled over a window of `half` m either side of
    /// the loads (None: the whole line).
    pub fn new(line: TrackParams, gamma: f64, half: Option<f64>) -> Result<Self, TrackError> {
        line.validate()?;
        if half.is_some() && gamma <= 0.5 {
            // Moving the window switches the discrete rail model every
            // sleeper spacing; with gamma = 0.5 its undamped high-frequency
            // modes are only neutrally stable and that switching pumps them
            // (measured: unbounded growth after ~200 m). Any gamma > 0.5
            // damps them (0.51: bounded over 1 km, see the tests).
            return Err(TrackError::Parameter(Invalid {
                name: "gamma",
                value: gamma,
                rule: "> 0.5 when the rail is modelled in a moving window (0.51 suffices)",
            }));
        }
        if let Some(h) = half {
            if !(h.is_finite() && h > 0.0) {
                return Err(TrackError::Parameter(Invalid {
                    name: "window_half_length",
                    value: h,
                    rule: "finite and > 0 (or 0 for the whole line)",
                }));
            }
        }
        let spacings = line.spacings();
        let track = Track::new(line, gamma)?;
        Ok(Self {
            line,
            gamma,
            half,
            loads: (Vec::new(), Vec::new()),
            pending: Vec::new(),
            first: 0,
            spacings,
            track,
        })
    }

    /// The whole line's parameters.
    pub fn params(&self) -> &TrackParams {
        &self.line
    }

    /// Where the window starts, m.
    pub fn origin(&self) -> f64 {
        self.first as f64 * self.line.sleeper_spacing
    }

    /// DOFs of the window.
    pub fn dofs(&self) -> usize {
        self.track.dofs()
    }

    /// The model of the window (positions local to [`Self::origin`]).
    pub fn window(&self) -> &Track {
        &self.track
    }

    fn local(&self, positions: &[f64]) -> Result<Vec<f64>, TrackError> {
        let length = self.line.length;
        positions
            .iter()
            .map(|&x| {
                if !x.is_finite() {
                    Err(TrackError::Input {
                        name: "position",
                        value: x,
                    })
                } else if !(0.0..=length).contains(&x) {
                    Err(TrackError::OffRail { x, length })
                } else {
                    Ok(x - self.origin())
                }
            })
            .collect()
    }

    // The model of `spacings` sleeper spacings from sleeper `first`; its
    // damage zone is the line's, clipped to the window.
    fn window_track(&self, first: usize, spacings: usize) -> Result<Track, TrackError> {
        let origin = first as f64 * self.line.sleeper_spacing;
        let length = spacings as f64 * self.line.sleeper_spacing;
        let (a, b) = (
            self.line.damage_start - origin,
            self.line.damage_end - origin,
        );
        let inside = self.line.damage_loss > 0.0 && b >= 0.0 && a <= length;
        let params = TrackParams {
            length,
            damage_start: if inside { a.clamp(0.0, length) } else { 0.0 },
            damage_end: if inside { b.clamp(0.0, length) } else { 0.0 },
            damage_loss: if inside { self.line.damage_loss } else { 0.0 },
            ..self.line
        };
        let mut track = Track::new(params, self.gamma)?;
        if let Some(half) = self.half {
            let (left, right) = (first > 0, first + spacings < self.line.spacings());
            if left || right {
                // Without an absorbing layer the window's moving free ends
                // pump energy into the truncated rail (each step forward
                // links the displaced end to rail at rest); nothing physical
                // reaches the layer, which lies `half` from the wheels.
                let sponge = (0.2 * half).max(2.0 * self.line.sleeper_spacing);
                let c = 2.0
                    * (self.line.k_support * self.line.rail_mass * self.line.sleeper_spacing)
                        .sqrt();
                track.damp_ends(sponge, c, left, right);
            }
        }
        Ok(track)
    }

    // Moves the window so it reaches `half` beyond the loads, carrying the
    // committed state of the overlap over (the rail entering is at rest).
    fn follow(&mut self, positions: &[f64]) -> Result<(), TrackError> {
        let Some(half) = self.half else { return Ok(()) };
        let s = self.line.sleeper_spacing;
        let total = self.line.spacings();
        let lo = positions.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let spacings = (((hi - lo + 2.0 * half) / s).ceil() as usize + 1).min(total);
        let first = (((lo - half) / s).floor().max(0.0) as usize).min(total - spacings);
        if first == self.first && spacings == self.spacings {
            return Ok(());
        }
        let mut track = self.window_track(first, spacings)?;
        let shift =
            2 * self.line.elements_per_spacing as isize * (first as isize - self.first as isize);
        let old = self.track.state();
        let n = track.dofs() as isize;
        let carry = |v: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    usize::try_from(i + shift)
                        .ok()
                        .and_then(|j| v.get(j))
                        .copied()
                        .unwrap_or(0.0)
                })
                .collect()
        };
        track.set_state(RailState {
            u: carry(&old.u),
            v: carry(&old.v),
            a: carry(&old.a),
        })?;
        let origin = first as f64 * s;
        let local: Vec<f64> = self.loads.0.iter().map(|x| x - origin).collect();
        track.make_acceleration_consistent(&local, &self.loads.1)?;
        self.track = track;
        self.first = first;
        self.spacings = spacings;
        Ok(())
    }

    /// As [`Track::prepare`], positions on the whole line.
    pub fn prepare(&mut self, dt: Option<f64>, positions: &[f64]) -> Result<(), TrackError> {
        self.local(positions)?;
        self.follow(positions)?;
        let local = self.local(positions)?;
        self.track.prepare(dt, &local)?;
        self.pending = positions.to_vec();
        Ok(())
    }

    /// As [`Track::deflections`].
    pub fn deflections(&self, forces: &[f64]) -> Result<Vec<f64>, TrackError> {
        self.track.deflections(forces)
    }

    /// As [`Track::free_deflection_and_compliance`].
    pub fn free_deflection_and_compliance(&self) -> Option<(&[f64], &[f64])> {
        self.track.free_deflection_and_compliance()
    }

    /// As [`Track::commit`].
    pub fn commit(&mut self, forces: &[f64]) -> Result<(), TrackError> {
        self.track.commit(forces)?;
        self.loads = (self.pending.clone(), forces.to_vec());
        Ok(())
    }

    /// Committed rail displacement at `x` on the line (0 outside the window).
    pub fn displacement_at(&self, x: f64) -> Result<f64, TrackError> {
        let local = self.local(&[x])?[0];
        if local > self.spacings as f64 * self.line.sleeper_spacing {
            return Ok(0.0);
        }
        self.track
            .displacement_at(local.min(self.track.params().length))
    }

    /// The loads of the last committed step: positions on the line, forces.
    pub fn committed_loads(&self) -> (&[f64], &[f64]) {
        (&self.loads.0, &self.loads.1)
    }

    /// Restores the loads saved with [`Self::committed_loads`].
    pub fn set_committed_loads(&mut self, positions: Vec<f64>, forces: Vec<f64>) {
        self.loads = (positions, forces);
    }

    /// The committed state with the window's first sleeper, for saving.
    pub fn state(&self) -> (usize, usize, &RailState) {
        (self.first, self.spacings, self.track.state())
    }

    /// Restores a state saved by [`Self::state`].
    pub fn set_state(
        &mut self,
        first: usize,
        spacings: usize,
        state: RailState,
    ) -> Result<(), TrackError> {
        let total = self.line.spacings();
        if spacings == 0 || first + spacings > total {
            return Err(TrackError::Parameter(Invalid {
                name: "window",
                value: (first + spacings) as f64,
                rule: "within the line's sleeper spacings",
            }));
        }
        let mut track = if first != self.first || spacings != self.spacings {
            self.window_track(first, spacings)?
        } else {
            self.track.clone()
        };
        track.set_state(state)?;
        self.track = track;
        self.first = first;
        self.spacings = spacings;
        Ok(())
    }
}
