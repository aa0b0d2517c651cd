//! The streaming estimator behind the FMU: a committed point, a trial step
//! per sample, a commit, and the fixed-lag smoothed estimate.

use super::*;
use crate::numerics::invalid::Invalid;

/// One estimate of the Kalman estimator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalmanEstimate {
    /// Filtered profile under axle 1 at the newest point, m.
    pub y_1: f64,
    /// Filtered profile under axle 2 at the newest point, m.
    pub y_2: f64,
    /// Standard deviations of the filtered y_1, y_2, m.
    pub std: (f64, f64),
    /// The filtered vehicle state.
    pub state: VehicleState,
    /// Time of the fixed-lag smoothed point, s since the start.
    pub t_smooth: f64,
    /// Fixed-lag smoothed profile under axle 1 at `t_smooth`, m: the
    /// previous point's, plus the rise from it to this point in the
    /// newest smoother (see [`KalmanEstimator`]).
    pub y_1_smooth: f64,
    /// Fixed-lag smoothed profile under axle 2 at `t_smooth`, m, likewise.
    pub y_2_smooth: f64,
}

/// Numbers of the last output point in the saved state: a flag, its time
/// and its profile.
const STITCH_LEN: usize = 4;

/// The last output point of the fixed-lag smoother: its time and profile.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stitch {
    t: f64,
    y: (f64, f64),
}

/// A step that [`KalmanEstimator::trial`] solved and
/// [`KalmanEstimator::commit`] may accept.
#[derive(Debug, Clone)]
pub struct KalmanTrial {
    estimate: KalmanEstimate,
    stitch: Option<Stitch>,
    filtered: Filtered,
    // None when the lag does not reach back to the committed point.
    map: Option<Affine>,
    elapsed: f64,
    log_likelihood: f64,
    // The stationary entry's step while the entry is being decided.
    stationary: Option<Box<KalmanTrial>>,
}

impl KalmanTrial {
    /// The estimate of this step.
    pub fn estimate(&self) -> &KalmanEstimate {
        &self.estimate
    }
}

/// The streaming Kalman filter with a fixed-lag RTS smoother: a committed
/// point, a trial step per measured sample, and a commit.
///
/// The smoothed output is stitched: each point's profile is the previous
/// point's plus the rise between the two in the newest smoother, not that
/// smoother's own value. The newest sample moves the whole smoothed past by
/// nearly the same amount along the modes the accelerations hardly see
/// (the level and slope of car and profile together); taking each point
/// from a different smoother puts that jitter into the profile, where it
/// grows as the filter forgets its start at rest (a 2 s lag on a noisy 1 km
/// pass: 7.5 % band error in the first 50 m, 20–107 % after 150 m), while
/// the rise between neighbouring points is as good as the offline
/// smoother's (2.9–8.4 % in every window, `tests/streaming_drift.rs`). The
/// stitched profile's level wanders instead, as the level is unobservable.
///
/// With [`Start::Detect`] it runs from rest and from the stationary entry
/// side by side for the first [`DETECT_SECONDS`], gives the outputs of the
/// one whose innovations are so far the more likely, and then keeps that
/// one: right whether the recording began at a standstill or while driving.
#[derive(Debug, Clone)]
pub struct KalmanEstimator {
    model: Model,
    lag: f64,
    current: Filtered,
    elapsed: f64,
    window: Window,
    stitch: Option<Stitch>,
    /// Σ ln p(innovation) since the start.
    log_likelihood: f64,
    /// The stationary entry's estimator while [`Start::Detect`] decides.
    contender: Option<Box<KalmanEstimator>>,
    /// The entry prior this one started from (Rest for Detect's own).
    entry: Start,
}

/// [`Start`] as a number of the saved state.
fn entry_code(s: Start) -> f64 {
    match s {
        Start::Rest => 0.0,
        Start::Stationary => 1.0,
        Start::Moving => 2.0,
        Start::Detect => 3.0,
    }
}

impl KalmanEstimator {
    /// An estimator whose vehicle enters as `kalman.start` says, on an
    /// initial profile of mean `y_start` (standard deviation
    /// `kalman.initial_std`), smoothing with a fixed lag of `lag` seconds.
    pub fn new(
        params: HalfCarParams,
        gamma: f64,
        kalman: KalmanParams,
        y_start: (f64, f64),
        lag: f64,
    ) -> Result<Self, KalmanError> {
        if !(lag.is_finite() && lag >= 0.0) {
            return Err(KalmanError::Parameter(Invalid {
                name: "lag",
                value: lag,
                rule: "finite and >= 0",
            }));
        }
        let model = Model::new(params, gamma, kalman)?;
        // Detect: this one from rest (the model's prior for it), beside it
        // one from the stationary entry.
        let contender = if kalman.start == Start::Detect {
            let stationary = KalmanParams {
                start: Start::Stationary,
                ..kalman
            };
            Some(Box::new(Self::new(
                params, gamma, stationary, y_start, lag,
            )?))
        } else {
            None
        };
        let (x, p) = model.prior(y_start, kalman.speed)?;
        Ok(Self {
            model,
            lag,
            current: Filtered { x, p },
            elapsed: 0.0,
            window: Window::default(),
            stitch: None,
            log_likelihood: 0.0,
            contender,
            entry: match kalman.start {
                Start::Detect => Start::Rest,
                s => s,
            },
        })
    }

    /// The entry prior in use: [`Start::Detect`] while it is being
    /// decided, then [`Start::Rest`] or [`Start::Stationary`].
    pub fn entry(&self) -> Start {
        match self.contender {
            Some(_) => Start::Detect,
            None => self.entry,
        }
    }

    /// The estimate at the start: the prior.
    pub fn initial(&self) -> KalmanEstimate {
        self.estimate_of(&self.current, self.current.x, 0.0)
    }

    /// Time since the start of the committed point, s.
    pub fn elapsed(&self) -> f64 {
        self.elapsed
    }

    /// Number of smoother maps held for the lag.
    pub fn window_len(&self) -> usize {
        self.window.len()
    }

    pub(super) fn estimate_of(&self, f: &Filtered, smooth: State, t_smooth: f64) -> KalmanEstimate {
        KalmanEstimate {
            y_1: f.x[8],
            y_2: f.x[9],
            std: (f.p[(8, 8)].max(0.0).sqrt(), f.p[(9, 9)].max(0.0).sqrt()),
            state: self.model.vehicle(&f.x),
            t_smooth,
            y_1_smooth: smooth[8],
            y_2_smooth: smooth[9],
        }
    }

    pub(super) fn keep_from(&self, elapsed: f64) -> f64 {
        // Times are sums of steps: a tolerance keeps t − lag landing on a
        // point from dropping it by round-off.
        elapsed - self.lag - 1e-9 * (1.0 + elapsed.abs())
    }

    /// The step of size `dt` with the samples at its end, from the
    /// committed point, which does not change; at the constant speed of
    /// the parameters.
    pub fn trial(
        &mut self,
        dt: f64,
        acc_s: f64,
        pitch_rate: f64,
    ) -> Result<KalmanTrial, KalmanError> {
        let distance = self.model.kalman.speed * dt;
        self.trial_over(dt, distance, acc_s, pitch_rate)
    }

    /// [`Self::trial`] for a step over which the vehicle moved on
    /// `distance` metres (≥ 0: while it stands the profile under it takes
    /// no increment): the profile's increment variance is per metre.
    pub fn trial_over(
        &mut self,
        dt: f64,
        distance: f64,
        acc_s: f64,
        pitch_rate: f64,
    ) -> Result<KalmanTrial, KalmanError> {
        // (A bad dt is the Newmark step's error, below.)
        if dt > 0.0 && !(distance.is_finite() && distance >= 0.0) {
            return Err(KalmanError::Parameter(Invalid {
                name: "speed",
                value: distance / dt,
                rule: "finite and >= 0 over every step (the vehicle may stop, not reverse)",
            }));
        }
        let elapsed = self.elapsed + dt;
        let keep_from = self.keep_from(elapsed);
        // The map back to the committed point is needed, now and in the
        // window, only if that point is within the lag.
        let smooths = self.elapsed >= keep_from;
        let stationary = match &mut self.contender {
            Some(c) => Some(Box::new(c.trial_over(dt, distance, acc_s, pitch_rate)?)),
            None => None,
        };
        let Step {
            filtered,
            map,
            log_likelihood,
            ..
        } = filter_step(
            &mut self.model,
            &self.current,
            dt,
            distance,
            acc_s,
            pitch_rate,
            smooths,
        )?;
        let log_likelihood = self.log_likelihood + log_likelihood;
        let (mut z, mut t_smooth) = (filtered.x, elapsed);
        if let Some(map) = &map {
            z = map.apply(&z);
            t_smooth = self.elapsed;
            let (back, t) = self.window.smooth_back(keep_from, z);
            z = back;
            t_smooth = t.unwrap_or(t_smooth);
        }
        let stitch = self.stitched(keep_from, t_smooth, &z);
        let mut estimate = self.estimate_of(&filtered, z, t_smooth);
        (estimate.y_1_smooth, estimate.y_2_smooth) = stitch.y;
        let s = &estimate.state;
        if !(z.iter().all(|v| v.is_finite())
            && s.to_array().iter().all(|v| v.is_finite())
            && estimate.std.0.is_finite()
            && estimate.std.1.is_finite())
        {
            return Err(KalmanError::Overflow { acc_s, pitch_rate });
        }
        // While the entry is decided, the outputs of the more likely.
        let estimate = match &stationary {
            Some(st) if st.log_likelihood > log_likelihood => st.estimate,
            _ => estimate,
        };
        Ok(KalmanTrial {
            estimate,
            stitch: Some(stitch),
            filtered,
            map,
            elapsed,
            log_likelihood,
            stationary,
        })
    }

    /// The output point at `t_smooth` whose smoothed state is `z`: the
    /// last output point's profile plus the rise from it to `z` in the same
    /// smoother; `z`'s own profile where there is no last point to rise
    /// from (the start, and while the lag has not yet been reached and the
    /// smoothed point stays at the start).
    fn stitched(&self, keep_from: f64, t_smooth: f64, z: &State) -> Stitch {
        let own = Stitch {
            t: t_smooth,
            y: (z[8], z[9]),
        };
        let Some(last) = self.stitch.filter(|s| s.t < t_smooth) else {
            return own;
        };
        match self.window.back_to(keep_from, last.t, *z) {
            Some(from) => Stitch {
                t: t_smooth,
                y: (last.y.0 + z[8] - from[8], last.y.1 + z[9] - from[9]),
            },
            None => own,
        }
    }

    /// Accepts a trial as the committed point.
    pub fn commit(&mut self, trial: KalmanTrial) {
        if let (Some(c), Some(st)) = (&mut self.contender, trial.stationary) {
            c.commit(*st);
        }
        self.log_likelihood = trial.log_likelihood;
        self.stitch = trial.stitch;
        if let Some(map) = trial.map {
            self.window.push(Entry {
                t: self.elapsed,
                map,
            });
        }
        self.current = trial.filtered;
        self.elapsed = trial.elapsed;
        let keep_from = self.keep_from(self.elapsed);
        self.window.pop_before(keep_from);
        // Times are sums of steps: the tolerance as in `keep_from`.
        if self.contender.is_some() && self.elapsed >= DETECT_SECONDS - 1e-9 * (1.0 + self.elapsed)
        {
            let stationary = self.contender.take().expect("checked");
            if stationary.log_likelihood > self.log_likelihood {
                *self = *stationary;
            }
        }
    }

    /// Trial and commit in one.
    pub fn step(
        &mut self,
        dt: f64,
        acc_s: f64,
        pitch_rate: f64,
    ) -> Result<KalmanEstimate, KalmanError> {
        let t = self.trial(dt, acc_s, pitch_rate)?;
        let e = t.estimate;
        self.commit(t);
        Ok(e)
    }

    /// The committed dynamic state as numbers: elapsed time, filter mean
    /// and covariance, the last output point (1 and its time and profile,
    /// or four 0s), the log-likelihood so far, the entry it started from
    /// (0 rest, 1 stationary, 2 moving), the window (count in `out`,
    /// count in `inn`, and every entry's time and map, oldest first), then
    /// 0, or 1 and the stationary entry's state while the entry is decided. The compositions are
    /// rebuilt on load in the order they were built, so a restore is
    /// bit-identical.
    pub fn save_state(&self) -> Vec<f64> {
        let mut s = vec![self.elapsed];
        s.extend_from_slice(self.current.x.as_slice());
        s.extend_from_slice(self.current.p.as_slice());
        s.extend(match self.stitch {
            Some(p) => [1.0, p.t, p.y.0, p.y.1],
            None => [0.0; 4],
        });
        s.push(self.log_likelihood);
        s.push(entry_code(self.entry));
        s.push(self.window.out.len() as f64);
        s.push(self.window.inn.len() as f64);
        for e in self
            .window
            .out
            .iter()
            .rev()
            .map(|(e, _)| e)
            .chain(self.window.inn.iter())
        {
            s.push(e.t);
            e.map.to_vec(&mut s);
        }
        match &self.contender {
            Some(c) => {
                s.push(1.0);
                s.extend(c.save_state());
            }
            None => s.push(0.0),
        }
        s
    }

    /// Restores what [`Self::save_state`] gave into an estimator built with
    /// the same parameters; nothing changes when it fails.
    pub fn load_state(&mut self, s: &[f64]) -> Result<(), String> {
        let (loaded, rest) = Self::parse_state(&self.model, self.lag, s)?;
        if !rest.is_empty() {
            return Err("Kalman state: longer than its window".into());
        }
        *self = loaded;
        Ok(())
    }

    /// The estimator [`Self::save_state`] described at the start of `s`,
    /// and what follows it.
    fn parse_state<'a>(model: &Model, lag: f64, s: &'a [f64]) -> Result<(Self, &'a [f64]), String> {
        let covariance_end = 1 + STATE_SIZE + STATE_SIZE * STATE_SIZE;
        let head = covariance_end + STITCH_LEN + 4;
        if s.len() < head || !s.iter().all(|v| v.is_finite()) {
            return Err("Kalman state: too short or not finite".into());
        }
        let (n_out, n_inn) = (s[head - 2], s[head - 1]);
        let count_ok = |n: f64| n >= 0.0 && n.fract() == 0.0 && n < 1e9;
        if !(count_ok(n_out) && count_ok(n_inn)) {
            return Err("Kalman state: bad window counts".into());
        }
        let (n_out, n_inn) = (n_out as usize, n_inn as usize);
        let entry_len = 1 + AFFINE_LEN;
        let end = head + (n_out + n_inn) * entry_len;
        // The window, then the contender's flag.
        if s.len() < end + 1 {
            return Err("Kalman state: length does not match its window".into());
        }
        let x = State::from_column_slice(&s[1..1 + STATE_SIZE]);
        let p = Cov::from_column_slice(&s[1 + STATE_SIZE..covariance_end]);
        let stitch = match s[covariance_end] {
            0.0 => None,
            1.0 => Some(Stitch {
                t: s[covariance_end + 1],
                y: (s[covariance_end + 2], s[covariance_end + 3]),
            }),
            _ => return Err("Kalman state: bad output point flag".into()),
        };
        let entries: Vec<Entry> = s[head..end]
            .chunks_exact(entry_len)
            .map(|c| Entry {
                t: c[0],
                map: Affine::from_slice(&c[1..]),
            })
            .collect();
        let mut window = Window::default();
        for e in entries[..n_out].iter().cloned() {
            window.inn.push(e);
        }
        window.transfer();
        for e in entries[n_out..].iter().cloned() {
            window.push(e);
        }
        let (contender, rest) = match s[end] {
            0.0 => (None, &s[end + 1..]),
            1.0 if model.kalman.start == Start::Detect => {
                let mut stationary = model.clone();
                stationary.kalman.start = Start::Stationary;
                let (c, rest) = Self::parse_state(&stationary, lag, &s[end + 1..])?;
                (Some(Box::new(c)), rest)
            }
            _ => return Err("Kalman state: bad entry detection flag".into()),
        };
        let entry = [Start::Rest, Start::Stationary, Start::Moving]
            .into_iter()
            .find(|e| entry_code(*e) == s[covariance_end + STITCH_LEN + 1])
            .ok_or("Kalman state: bad entry code")?;
        let loaded = Self {
            entry,
            model: model.clone(),
            lag,
            current: Filtered { x, p },
            elapsed: s[0],
            window,
            stitch,
            log_likelihood: s[covariance_end + STITCH_LEN],
            contender,
        };
        Ok((loaded, rest))
    }
}
