//! The joint smoother for a rigid road: one profile under both axles.
//!
//! The state carries the vehicle, the profile at front-axle positions
//! between the rear and the front axle, at least [`LINE_SPACING`] apart (a
//! delay line: 62 points on the road case, 239 with every sample's), and
//! the two sensors' biases. Both axles' inputs are interpolated in the
//! line, so the speed may vary from sample to sample and fall to 0 (a step
//! then shifts the line by one point or not at all). The covariance filter
//! costs O(n²) per sample through the structure of the transition (a shift
//! and eight sparse vehicle rows), its backward pass in blocks of bounded
//! memory. On a line of every sample's point at constant speed the model is
//! time-invariant and the Chandrasekhar recursions give the same gains in
//! O(n α), α the rank of the covariance's change (4–12): see `invariant`. Smoothing is the Bryson–Frazier
//! (adjoint) form of the RTS smoother, x_s(k) = x_p(k) + P_p(k) λ_k with
//! λ_k = Hᵀ S_k⁻¹ ν_k + (I − K_k H)ᵀ Aᵀ λ_(k+1): it needs no inverse of a
//! covariance and, since each profile point is read once, only one row of
//! P_p(k) per sample. Its covariance P_s = P_p − P_p Λ P_p follows the
//! same recursion for Λ, at about the filter's cost, when asked for.

use nalgebra::{Matrix4, SMatrix, Vector2, Vector4};

use crate::estimate::kalman::{
    stationary_deviation, BiasPrior, KalmanError, KalmanParams, Model, Start, DETECT_SECONDS,
    MOVING_ENTRY_STD,
};
use crate::numerics::invalid::Invalid;
use crate::numerics::newmark::{Constants, NewmarkError};
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams};

mod invariant;

/// The smallest noise standard deviations [`smooth_rigid_road`] works with:
/// bounce acceleration m/s², pitch rate rad/s.
pub const RIGID_NOISE_FLOOR: (f64, f64) = (1e-4, 1e-6);

/// A recorded pass on a rigid road: samples at uniform steps `dt`, with
/// the front axle's position at each (non-decreasing: the speed may vary
/// and fall to 0; the car must move at some time).
#[derive(Debug, Clone, Copy)]
pub struct RigidPass<'a> {
    /// Sample period, s.
    pub dt: f64,
    /// Front-axle position at each sample, m.
    pub x_front: &'a [f64],
    /// Bounce acceleration, m/s².
    pub acc_s: &'a [f64],
    /// Pitch rate, rad/s.
    pub pitch_rate: &'a [f64],
}

/// The smoothed profile of a pass.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidProfile {
    /// Positions of the profile points, m, increasing: every front-axle
    /// sample, preceded by the points under the car at the start.
    pub x: Vec<f64>,
    /// The smoothed profile at `x`, m.
    pub y: Vec<f64>,
    /// Its posterior standard deviation, m (empty unless asked for): the
    /// level of a profile is not observable, so this grows with the
    /// distance from where the prior pinned it.
    pub y_std: Vec<f64>,
    /// (y_1, y_2) under the two axles at every sample.
    pub axles: Vec<(f64, f64)>,
    /// The smoothed biases at the start (accelerometer m/s², gyroscope rad/s).
    pub bias: (f64, f64),
    /// Their posterior standard deviations (with `y_std` only: the same
    /// backward information matrix gives both). At constant speed a
    /// constant bias is a vertical curve of the profile, so only the prior
    /// bounds it; a stop or a change of speed separates the two.
    pub bias_std: Option<(f64, f64)>,
    /// The filter that ran.
    pub filter: RigidFilter,
    /// The entry prior used ([`Start::Detect`] says which it chose).
    pub start: Start,
}

/// One profile under both axles of a vehicle on a rigid road at constant
/// speed (`kalman.speed`), smoothed over the whole pass from samples at
/// uniform steps `dt`. The vehicle starts at rest on a profile of mean
/// `y_start`. Returns (y_1, y_2) at every sample, the rear interpolated in
/// the one smoothed profile.
///
/// Noise standard deviations below [`RIGID_NOISE_FLOOR`] are taken as the
/// floor: with less, the covariance loses definiteness to round-off. On
/// the default line (a point every 8 cm) noise-free data of the model's
/// own come out within 1.2e-6 m in the band, 3e-7 m with every sample's
/// point ([`smooth_rigid_pass`] with `line_spacing` 0).
pub fn smooth_rigid_road(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    dt: f64,
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: f64,
) -> Result<Vec<(f64, f64)>, KalmanError> {
    kalman.validate()?;
    let x: Vec<f64> = (0..acc_s.len())
        .map(|k| k as f64 * kalman.speed * dt)
        .collect();
    let pass = RigidPass {
        dt,
        x_front: &x,
        acc_s,
        pitch_rate,
    };
    let options = RigidOptions::default();
    Ok(smooth_rigid_pass(params, gamma, kalman, &pass, y_start, options)?.axles)
}

/// The least spacing of the joint smoother's profile points by default,
/// m: 12 points on the band's shortest wave (1 m). Every sample's point
/// (2 cm at 20 m/s and 1 kHz) gave the same band errors to 0.01 % on the
/// real record's seven passes (at 5, 8, 10 and 25 cm alike) and on the
/// generated roads of `tests/field.rs` with noise; noise-free, 0.052 %
/// every sample's, 0.051 % at 5 cm, 0.055 % at 8 cm, 0.064 % at 10 cm.
/// At 20 m/s and 1 kHz a point every 4 samples: the road car's line
/// (4.75 m) is 62 points where every sample's is 239, the filter about a
/// twelfth of the cost (O(n²), n = 10 + the line).
pub const LINE_SPACING: f64 = 0.08;

/// What [`smooth_rigid_pass`] returns beyond the profile (the biases it
/// models are `kalman.bias`), and how.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidOptions {
    /// Whether to compute the profile's posterior standard deviation
    /// (its Λ costs O(n²) a sample in the backward pass, whichever filter
    /// runs).
    pub with_std: bool,
    /// Use the covariance filter even where the invariant one applies
    /// (to compare the two, or to time the covariance filter).
    pub covariance: bool,
    /// The least spacing of the profile points, m ([`LINE_SPACING`]; 0
    /// keeps every sample's while the car moves, which the invariant
    /// filter needs: it runs only where every sample is a point).
    pub line_spacing: f64,
}

impl Default for RigidOptions {
    fn default() -> Self {
        Self {
            with_std: false,
            covariance: false,
            line_spacing: LINE_SPACING,
        }
    }
}

/// Which filter [`smooth_rigid_pass`] ran.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RigidFilter {
    /// The covariance filter, O(n²) a sample (n = 10 + the delay line's
    /// points): any pass.
    #[default]
    Covariance,
    /// The Chandrasekhar recursions on a pass at constant speed, O(n ·
    /// rank) a sample: the rank of the covariance's change at the start
    /// (4–12).
    Invariant {
        /// The rank.
        rank: usize,
    },
}

/// The joint rigid-road smoother over a pass at any speed, stops
/// included: the profile increments' variance is per metre travelled
/// between samples (`kalman.speed` is not used). The line's points are at
/// least `options.line_spacing` and half the cruising step apart; where
/// the car stands the line keeps its points and the samples still inform
/// the car's state and the biases. See [`smooth_rigid_road`].
pub fn smooth_rigid_pass(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    pass: &RigidPass,
    y_start: f64,
    options: RigidOptions,
) -> Result<RigidProfile, KalmanError> {
    smooth_rigid_pass_reporting(params, gamma, kalman, pass, y_start, options, &mut |_| {})
}

/// [`smooth_rigid_pass`], telling `progress` the fraction of the work done
/// (0 to 1, a few hundred times over a long pass: a terminal's bar).
pub fn smooth_rigid_pass_reporting(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    pass: &RigidPass,
    y_start: f64,
    options: RigidOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<RigidProfile, KalmanError> {
    let (acc_s, pitch_rate) = (pass.acc_s, pass.pitch_rate);
    let nt = acc_s.len();
    HalfCarError::check_counts(
        nt,
        &[
            ("pitch_rate", pitch_rate.len()),
            ("x_front", pass.x_front.len()),
        ],
    )?;
    kalman.validate()?;
    let kalman = KalmanParams {
        noise_acc: kalman.noise_acc.max(RIGID_NOISE_FLOOR.0),
        noise_pitch_rate: kalman.noise_pitch_rate.max(RIGID_NOISE_FLOOR.1),
        ..kalman
    };
    let spacing = options.line_spacing;
    if !(spacing.is_finite() && spacing >= 0.0) {
        return Err(KalmanError::Parameter(Invalid {
            name: "line_spacing",
            value: spacing,
            rule: "finite and >= 0",
        }));
    }
    let kalman = if kalman.start == Start::Detect {
        KalmanParams {
            start: detect_start(params, gamma, kalman, pass, y_start, spacing)?,
            ..kalman
        }
    } else {
        kalman
    };
    if nt == 0 {
        return Ok(RigidProfile {
            x: Vec::new(),
            y: Vec::new(),
            y_std: Vec::new(),
            axles: Vec::new(),
            bias: (0.0, 0.0),
            bias_std: None,
            filter: RigidFilter::Covariance,
            start: kalman.start,
        });
    }
    for k in 1..nt {
        for (name, value) in [("acc_s", acc_s[k]), ("pitch_rate", pitch_rate[k])] {
            if !value.is_finite() {
                return Err(KalmanError::Sample { name, value });
            }
        }
    }
    let line = DelayLine::new(params, gamma, kalman, pass, spacing)?;
    let (x0, p0) = line.prior(y_start)?;
    // A time-invariant pass from rest goes the fast way (the same numbers
    // to round-off); should its recursions fail, the covariance filter
    // decides. A moving start keeps the covariance filter: its δ (rank 12)
    // is truncated where the prior's velocities dominate P, and on a pass
    // with a wrong vehicle (large innovations) that moved the profile by
    // 16 % of the band RMS.
    let fits = 3 * line.n * nt * std::mem::size_of::<f64>() <= INVARIANT_RECORDS;
    let fast = (!options.covariance && kalman.start == Start::Rest && fits && line.invariant())
        .then(|| line.forward_invariant(acc_s, pitch_rate, &x0, &p0))
        .flatten()
        .map(|forward| {
            let smoothed = line.smooth_invariant(&forward, &x0, &p0, options.with_std);
            (forward.rank, smoothed)
        });
    let (smoothed, filter) = match fast {
        Some((rank, smoothed)) => (smoothed, RigidFilter::Invariant { rank }),
        None => (
            line.filter_and_smooth(acc_s, pitch_rate, &x0, &p0, options.with_std, progress)?,
            RigidFilter::Covariance,
        ),
    };
    if !(smoothed.y.iter().all(|v| v.is_finite()) && smoothed.var.iter().all(|v| v.is_finite())) {
        return Err(KalmanError::Overflow {
            acc_s: f64::NAN,
            pitch_rate: f64::NAN,
        });
    }
    Ok(RigidProfile {
        axles: line.axles(&smoothed.y),
        x: (0..smoothed.y.len())
            .map(|i| line.position(i as isize - (line.np as isize - 1)))
            .collect(),
        y: smoothed.y,
        y_std: smoothed.var.iter().map(|v| v.max(0.0).sqrt()).collect(),
        bias: smoothed.bias,
        bias_std: smoothed.bias_std,
        filter,
        start: kalman.start,
    })
}

/// [`Start::Detect`]'s choice: the covariance filter over the first
/// [`DETECT_SECONDS`] from rest and from the stationary prior; the one
/// whose innovations are the more likely, −½ Σ (ln s + ν²/s) over the
/// scalar updates. Rest on a tie (and on a pass too short to tell).
fn detect_start(
    params: HalfCarParams,
    gamma: f64,
    kalman: KalmanParams,
    pass: &RigidPass,
    y_start: f64,
    line_spacing: f64,
) -> Result<Start, KalmanError> {
    let nt = ((DETECT_SECONDS / pass.dt).round() as usize).min(pass.acc_s.len());
    // A vehicle that stands through the whole window is at rest (and has
    // no profile there to be likely or not).
    if nt < 2 || pass.x_front[nt - 1] <= pass.x_front[0] {
        return Ok(Start::Rest);
    }
    let head = RigidPass {
        dt: pass.dt,
        x_front: &pass.x_front[..nt],
        acc_s: &pass.acc_s[..nt],
        pitch_rate: &pass.pitch_rate[..nt],
    };
    let likelihood = |start: Start| -> Result<f64, KalmanError> {
        let kalman = KalmanParams { start, ..kalman };
        let line = DelayLine::new(params, gamma, kalman, &head, line_spacing)?;
        let (x0, p0) = line.prior(y_start)?;
        let record = line.forward(head.acc_s, head.pitch_rate, &x0, &p0)?;
        Ok(-0.5
            * record
                .variance
                .iter()
                .zip(&record.scaled_innovation)
                .map(|(s, q)| s.ln() + q * q * s)
                .sum::<f64>())
    };
    let (rest, stationary) = (likelihood(Start::Rest)?, likelihood(Start::Stationary)?);
    Ok(if stationary > rest {
        Start::Stationary
    } else {
        Start::Rest
    })
}

/// Where the rear axle is at a sample: between global profile points
/// `left` and `left + 1`, the fraction `frac` of the way.
#[derive(Debug, Clone, Copy)]
struct Bracket {
    left: isize,
    frac: f64,
}

/// The linear model over the delay line: at sample k, line point i = 0
/// (oldest) … np − 1 (the newest, at or just ahead of the front axle) is
/// global profile point head(k) − (np − 1) + i. Global points g ≥ 0 are
/// front-axle positions at least the line's spacing apart (fewer where
/// the car crawls, none while it stands: [`profile_points`]), points g < 0 lie behind the
/// start at the first points' spacing. Both axles read the line by
/// interpolation; a step shifts it by one point (a new point ahead) or
/// not at all. The state is {u (4), u̇ (4), line (np), bias_acc,
/// bias_pitch_rate}.
struct DelayLine<'a> {
    model: Model,
    params: HalfCarParams,
    gamma: f64,
    bias: BiasPrior,
    dt: f64,
    x_front: &'a [f64],
    // Where the global points g ≥ 0 are (see [`profile_points`]).
    points: Vec<f64>,
    // Spacing of the points behind the start.
    spacing0: f64,
    // The front point (global) at every sample: the line's newest.
    head: Vec<usize>,
    // The front and the rear axle at every sample.
    front_at: Vec<Bracket>,
    rear: Vec<Bracket>,
    np: usize,
    n: usize,
    front: usize,
    bias_acc: usize,
    bias_rate: usize,
    // The vehicle part of one step is linear in {u, u̇, y_now (2), y_next (2)}:
    // its 8 × 12 matrix.
    response: SMatrix<f64, 8, 12>,
    // The increment variance per metre.
    q_per_metre: f64,
}

/// The rows of the transition of one step that are not a shift: the eight
/// vehicle rows (sparse), and the response b to the front point's
/// increment (of variance q; none when the line does not shift).
struct StepRows {
    shift: bool,
    vehicle: [Sparse; 8],
    b: Sparse,
    q: f64,
}

/// A sparse row of a step's transition or of H, in place (the filter
/// builds several a sample: on the heap they cost 12 % of it): at most the
/// eight vehicle columns and two profile points for each axle now and
/// next.
#[derive(Clone, Copy)]
struct Sparse {
    len: usize,
    entries: [(usize, f64); 16],
}

impl Default for Sparse {
    fn default() -> Self {
        Self {
            len: 0,
            entries: [(0, 0.0); 16],
        }
    }
}

impl Sparse {
    fn push(&mut self, entry: (usize, f64)) {
        self.entries[self.len] = entry;
        self.len += 1;
    }
}

impl std::ops::Deref for Sparse {
    type Target = [(usize, f64)];
    fn deref(&self) -> &Self::Target {
        &self.entries[..self.len]
    }
}

impl std::ops::DerefMut for Sparse {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.entries[..self.len]
    }
}

impl<'a> IntoIterator for &'a Sparse {
    type Item = &'a (usize, f64);
    type IntoIter = std::slice::Iter<'a, (usize, f64)>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// The most the records of the covariance filter's backward pass (3n
/// numbers a sample) may take at once, bytes. Its pass goes in blocks that
/// fit: the forward pass keeps the filter's state at each block's start
/// (n² numbers) and nothing per sample, and the backward pass filters each
/// block but the last again from its state for its records. So the memory
/// is bounded whatever the pass's length (a block is 4854 samples at
/// n = 72, the road car's default line), for a second forward pass over
/// all but the last block; the numbers are the same, bit for bit. 8 MB:
/// a long ride's section (`driveby_app::ride`) then peaks at about a
/// 0.5 km pass's 20 MB.
const RECORDS: usize = 1 << 23;

/// The most the invariant filter's records may take, bytes: it keeps them
/// for the whole pass (77 000 samples at n = 72); longer passes take the
/// covariance filter.
const INVARIANT_RECORDS: usize = 1 << 27;

/// What the backward pass needs of each sample from `first` on.
struct Record {
    first: usize,
    // The gain of each of the two scalar updates, n each.
    gains: Vec<f64>,
    // Their innovations over their variances, and the variances.
    scaled_innovation: Vec<f64>,
    variance: Vec<f64>,
    // Row `front` of P_p(k) and x_p(k)[front].
    front_rows: Vec<f64>,
    front_pred: Vec<f64>,
}

impl Record {
    /// Room for samples first..end.
    fn new(first: usize, end: usize, n: usize) -> Self {
        let nt = end.saturating_sub(first);
        Self {
            first,
            gains: vec![0.0; nt * 2 * n],
            scaled_innovation: vec![0.0; nt * 2],
            variance: vec![0.0; nt * 2],
            front_rows: vec![0.0; nt * n],
            front_pred: vec![0.0; nt],
        }
    }
}

/// The backward pass's result: the profile at every global point, its
/// variance (empty unless asked for), the biases at the start and their
/// standard deviations (with the variance only).
struct Backward {
    y: Vec<f64>,
    var: Vec<f64>,
    bias: (f64, f64),
    bias_std: Option<(f64, f64)>,
}

impl<'a> DelayLine<'a> {
    fn new(
        params: HalfCarParams,
        gamma: f64,
        kalman: KalmanParams,
        pass: &RigidPass<'a>,
        line_spacing: f64,
    ) -> Result<Self, KalmanError> {
        let bias = kalman.bias;
        let model = Model::new(params, gamma, kalman)?;
        let consts = model.newmark.constants(pass.dt)?;
        let x_front = pass.x_front;
        for (i, w) in x_front.windows(2).enumerate() {
            if !(w[0].is_finite() && w[1].is_finite() && w[1] >= w[0]) {
                return Err(KalmanError::Position {
                    index: i + 1,
                    value: w[1],
                    previous: w[0],
                });
            }
        }
        let points = profile_points(x_front, line_spacing);
        if x_front.len() > 1 && points.len() < 2 {
            return Err(KalmanError::Parameter(Invalid {
                name: "travel",
                value: x_front[x_front.len() - 1] - x_front[0],
                rule: "> 0: the vehicle must move during the pass",
            }));
        }
        let spacing0 = if points.len() > 1 {
            points[1] - points[0]
        } else {
            kalman.speed * pass.dt
        };
        let wheelbase = params.wheelbase();
        let position = |g: isize| point_position(&points, spacing0, g);
        let mut head = Vec::with_capacity(x_front.len());
        let mut front_at = Vec::with_capacity(x_front.len());
        let mut rear = Vec::with_capacity(x_front.len());
        let mut np = 2;
        let mut h = 0;
        let mut left = -((wheelbase / spacing0).ceil() as isize) - 1;
        for (k, &xf) in x_front.iter().enumerate() {
            // The front point: the first at or ahead of the axle (points
            // are copies of positions, so "at" is exact).
            while points[h] < xf {
                h += 1;
            }
            head.push(h);
            let g = h as isize;
            front_at.push(Bracket {
                left: g - 1,
                frac: (xf - position(g - 1)) / (position(g) - position(g - 1)),
            });
            let r = xf - wheelbase;
            // The rear axle only moves on: walk the bracket forwards.
            while position(left + 1) <= r {
                left += 1;
            }
            while position(left) > r {
                left -= 1;
            }
            let (x0, x1) = (position(left), position(left + 1));
            let mut frac = (r - x0) / (x1 - x0);
            // A rear axle on a point (the wheelbase a whole number of
            // spacings) lands by round-off just before it on some samples
            // and on it on others: one bracket for both keeps a pass at
            // constant speed time-invariant.
            if 1.0 - frac <= 1e-9 {
                left += 1;
                frac = 0.0;
            } else if frac <= 1e-9 {
                frac = 0.0;
            }
            rear.push(Bracket { left, frac });
            let span = g - left + 1;
            if span > 100_000 {
                return Err(KalmanError::Parameter(Invalid {
                    name: "speed",
                    value: (x_front[k] - x_front[k.saturating_sub(1)]) / pass.dt,
                    rule: "such that the wheelbase spans at most 1e5 samples",
                }));
            }
            np = np.max(span as usize);
        }
        let k_eff = model.k + consts.a0 * model.m + consts.a1 * model.c;
        let k_eff_inv = k_eff
            .cholesky()
            .map(|ch| ch.inverse())
            .ok_or(NewmarkError::Step(pass.dt))?;
        let mut response = SMatrix::<f64, 8, 12>::zeros();
        for c in 0..12 {
            let mut input = [0.0; 12];
            input[c] = 1.0;
            let out = vehicle_step(&model, &consts, &k_eff_inv, &input);
            response.set_column(c, &nalgebra::SVector::<f64, 8>::from_column_slice(&out));
        }
        let n = 8 + np + 2;
        Ok(Self {
            q_per_metre: kalman.increment_variance_per_metre(),
            model,
            params,
            gamma,
            bias,
            dt: pass.dt,
            x_front,
            points,
            spacing0,
            head,
            front_at,
            rear,
            np,
            n,
            front: 8 + np - 1,
            bias_acc: 8 + np,
            bias_rate: 8 + np + 1,
            response,
        })
    }

    /// The covariance filter over the pass from the prior (x0, P0), then
    /// the backward pass: O(n²) a sample, for any pass, in blocks whose
    /// records fit [`RECORDS`].
    fn filter_and_smooth(
        &self,
        acc_s: &[f64],
        pitch_rate: &[f64],
        x0: &[f64],
        p0: &[f64],
        with_std: bool,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Backward, KalmanError> {
        let block = RECORDS / (3 * self.n * std::mem::size_of::<f64>());
        self.filter_and_smooth_in(acc_s, pitch_rate, x0, p0, with_std, block.max(1), progress)
    }

    /// [`DelayLine::filter_and_smooth`] in blocks of `block` samples.
    #[allow(clippy::too_many_arguments)]
    fn filter_and_smooth_in(
        &self,
        acc_s: &[f64],
        pitch_rate: &[f64],
        x0: &[f64],
        p0: &[f64],
        with_std: bool,
        block: usize,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Backward, KalmanError> {
        let nt = acc_s.len();
        let starts: Vec<usize> = (1..nt.max(1)).step_by(block).collect();
        let end = |a: usize| (a + block).min(nt);
        // Work in samples: the forward pass, the blocks filtered again, the
        // backward pass.
        let again = starts.last().map_or(0, |&a| a.saturating_sub(1));
        let work = (2 * nt + again).max(1) as f64;
        let done = std::cell::Cell::new(0usize);
        let progress = std::cell::RefCell::new(progress);
        let tell = |samples: usize| {
            done.set(done.get() + samples);
            (progress.borrow_mut())(done.get() as f64 / work);
        };
        // Block a's records, filtering on from (x, P) at its start.
        let recorded = |a: usize, x: &mut [f64], p: &mut [f64]| -> Result<Record, KalmanError> {
            let mut record = Record::new(a, end(a), self.n);
            self.filter_range(acc_s, pitch_rate, a, end(a), x, p, Some(&mut record))?;
            Ok(record)
        };
        let (mut x, mut p) = (x0.to_vec(), p0.to_vec());
        let mut states = Vec::with_capacity(starts.len());
        let mut last = None;
        for (j, &a) in starts.iter().enumerate() {
            if j + 1 == starts.len() {
                last = Some(recorded(a, &mut x, &mut p)?);
            } else {
                states.push((a, x.clone(), p.clone()));
                self.filter_range(acc_s, pitch_rate, a, end(a), &mut x, &mut p, None)?;
            }
            tell(end(a) - a);
        }
        // The blocks newest first: the last one as filtered, the others
        // filtered again from their states.
        let next = || -> Result<Record, KalmanError> {
            if let Some(record) = last.take() {
                return Ok(record);
            }
            let (a, mut x, mut p) = states.pop().expect("a block per sample");
            tell(end(a) - a);
            recorded(a, &mut x, &mut p)
        };
        let smoothed = self.smooth(nt, next, x0, p0, with_std, &tell);
        (progress.borrow_mut())(1.0);
        smoothed
    }

    /// The covariance filter's forward pass with every sample's record.
    fn forward(
        &self,
        acc_s: &[f64],
        pitch_rate: &[f64],
        x0: &[f64],
        p0: &[f64],
    ) -> Result<Record, KalmanError> {
        let nt = acc_s.len();
        let (mut x, mut p) = (x0.to_vec(), p0.to_vec());
        let mut record = Record::new(1, nt, self.n);
        self.filter_range(acc_s, pitch_rate, 1, nt, &mut x, &mut p, Some(&mut record))?;
        Ok(record)
    }

    /// The covariance filter over samples first..end from (x, P), the
    /// state after sample first − 1, in place; their records if asked.
    #[allow(clippy::too_many_arguments)]
    fn filter_range(
        &self,
        acc_s: &[f64],
        pitch_rate: &[f64],
        first: usize,
        end: usize,
        x: &mut [f64],
        p: &mut [f64],
        mut record: Option<&mut Record>,
    ) -> Result<(), KalmanError> {
        let n = self.n;
        for k in first..end {
            let overflow = KalmanError::Overflow {
                acc_s: acc_s[k],
                pitch_rate: pitch_rate[k],
            };
            self.predict(k - 1, x, p);
            if let Some(r) = record.as_deref_mut() {
                let i = k - r.first;
                r.front_pred[i] = x[self.front];
                r.front_rows[i * n..(i + 1) * n]
                    .copy_from_slice(&p[self.front * n..(self.front + 1) * n]);
            }
            self.update(k, [acc_s[k], pitch_rate[k]], x, p, record.as_deref_mut())
                .ok_or(overflow.clone())?;
            if !(x.iter().all(|v| v.is_finite()) && p[self.front * n + self.front].is_finite()) {
                return Err(overflow);
            }
        }
        Ok(())
    }

    /// The position of global profile point `g`, m.
    fn position(&self, g: isize) -> f64 {
        point_position(&self.points, self.spacing0, g)
    }

    /// Whether the line shifts from sample k to k + 1.
    fn shifts(&self, k: usize) -> bool {
        self.head[k + 1] > self.head[k]
    }

    /// An axle's profile at sample k as state entries (index, weight).
    fn weights(&self, k: usize, b: Bracket) -> [(usize, f64); 2] {
        // Line index of global point g at sample k.
        let i = (b.left - (self.head[k] as isize - (self.np as isize - 1))) as usize;
        [(8 + i, 1.0 - b.frac), (8 + i + 1, b.frac)]
    }

    /// The rear axle's profile at sample k as state entries (index, weight).
    fn rear_weights(&self, k: usize) -> [(usize, f64); 2] {
        self.weights(k, self.rear[k])
    }

    /// The front axle's profile at sample k as state entries.
    fn front_weights(&self, k: usize) -> [(usize, f64); 2] {
        self.weights(k, self.front_at[k])
    }

    /// The state entry that row r of A reads: with a shift the line moves
    /// by one (the front point stays, to be incremented); the biases stay.
    fn src(&self, r: usize, shift: bool) -> usize {
        if shift && r >= 8 && r < self.front {
            r + 1
        } else {
            r
        }
    }

    /// The transition from sample k to k + 1 where it is not a shift.
    fn step_rows(&self, k: usize) -> StepRows {
        let d = &self.response;
        let shift = self.shifts(k);
        // The axles at k + 1, in line indices at k + 1: with a shift, line
        // point i at k + 1 is line point i + 1 at k, except the new front
        // point, which is the old front plus the increment.
        let front = [
            (8, self.front_weights(k), false),
            (10, self.front_weights(k + 1), true),
        ];
        let rear = [
            (9, self.rear_weights(k), false),
            (11, self.rear_weights(k + 1), true),
        ];
        let mut vehicle = [Sparse::default(); 8];
        let mut b = Sparse::default();
        for (r, row) in vehicle.iter_mut().enumerate() {
            for c in 0..8 {
                if d[(r, c)] != 0.0 {
                    row.push((c, d[(r, c)]));
                }
            }
            let mut b_r = 0.0;
            // The front axle's entries merged by state index (it reads
            // the front point now and next: one entry, as the rows of a
            // pass at constant speed have always had), the rear's as they
            // come. The invariant filter's truncated δ is sensitive to the
            // order of these sums at its round-off floor.
            for (merge, inputs) in [(true, front), (false, rear)] {
                for (column, weights, next) in inputs {
                    for (i, w) in weights {
                        if merge && w == 0.0 {
                            continue;
                        }
                        let a = w * d[(r, column)];
                        let j = if next { self.src(i, shift) } else { i };
                        match row.iter_mut().find(|(c, _)| merge && *c == j) {
                            Some((_, v)) => *v += a,
                            None => row.push((j, a)),
                        }
                        if next && shift && i == self.front {
                            b_r += a;
                        }
                    }
                }
            }
            if shift {
                b.push((r, b_r));
            }
        }
        let q = if shift {
            b.push((self.front, 1.0));
            let g = self.head[k] as isize;
            self.q_per_metre * (self.position(g + 1) - self.position(g))
        } else {
            0.0
        };
        StepRows {
            shift,
            vehicle,
            b,
            q,
        }
    }

    /// The car at rest on the profile, which is a random walk backwards
    /// from the front point (standard deviation initial_std there); the
    /// biases independent of it.
    fn prior(&self, y_start: f64) -> Result<(Vec<f64>, Vec<f64>), KalmanError> {
        let (n, np, front) = (self.n, self.np, self.front);
        let car = HalfCar::new(self.params, self.gamma)?;
        let s_inf = car.static_influence();
        // Point i is y_front plus the np − 1 − i increments ahead of it:
        // cov(y_i, y_j) = initial + q0 (np − 1 − max(i, j)). The vehicle
        // follows statically, u = S (y_front, y_rear): its rows are those
        // combinations of the profile's. O(n²).
        let initial = self.model.kalman.initial_std.powi(2);
        let q0 = self.q_per_metre * self.spacing0;
        let mut p = vec![0.0; n * n];
        for i in 0..np {
            for j in 0..np {
                p[(8 + i) * n + 8 + j] = initial + q0 * (np - 1 - i.max(j)) as f64;
            }
        }
        let rear = self.rear_weights(0);
        let weights: Vec<[(usize, f64); 3]> = (0..4)
            .map(|r| {
                [
                    (front, s_inf[(r, 0)]),
                    (rear[0].0, s_inf[(r, 1)] * rear[0].1),
                    (rear[1].0, s_inf[(r, 1)] * rear[1].1),
                ]
            })
            .collect();
        for (r, w) in weights.iter().enumerate() {
            for j in 8..8 + np {
                let v: f64 = w.iter().map(|&(i, a)| a * p[i * n + j]).sum();
                p[r * n + j] = v;
                p[j * n + r] = v;
            }
        }
        for (r1, w) in weights.iter().enumerate() {
            for r2 in 0..4 {
                p[r1 * n + r2] = w.iter().map(|&(i, a)| a * p[i * n + r2]).sum();
            }
        }
        match self.model.kalman.start {
            Start::Rest | Start::Detect => {}
            Start::Moving => {
                for (i, sd) in MOVING_ENTRY_STD.iter().enumerate() {
                    p[i * n + i] += sd * sd;
                }
            }
            Start::Stationary => {
                // At the first step's speed (none for a car that stands).
                let speed = match self.x_front {
                    [x0, x1, ..] => (x1 - x0) / self.dt,
                    _ => self.spacing0 / self.dt,
                };
                let sigma = stationary_deviation(&self.params, self.q_per_metre, speed)?;
                for i in 0..8 {
                    for j in 0..8 {
                        p[i * n + j] += sigma[(i, j)];
                    }
                }
            }
        }
        p[self.bias_acc * n + self.bias_acc] = self.bias.acc_std.powi(2);
        p[self.bias_rate * n + self.bias_rate] = self.bias.pitch_rate_std.powi(2);
        // The vehicle block's two halves are summed in different orders;
        // the prediction keeps the symmetry it is given.
        symmetrise(&mut p, n);
        let mut x = vec![0.0; n];
        let s0 = car.static_state(y_start, y_start)?;
        x[..4].copy_from_slice(s0.u.as_slice());
        for xi in &mut x[8..8 + np] {
            *xi = y_start;
        }
        Ok((x, p))
    }

    /// x ← A x for the step of `rows`: the vehicle rows from the old x,
    /// then the line's shift (see [`DelayLine::src`]).
    fn apply(&self, rows: &StepRows, x: &mut [f64]) {
        let mut vehicle = [0.0; 8];
        for (o, row) in vehicle.iter_mut().zip(&rows.vehicle) {
            *o = row.iter().map(|&(c, a)| a * x[c]).sum();
        }
        if rows.shift {
            x.copy_within(9..=self.front, 8);
        }
        x[..8].copy_from_slice(&vehicle);
    }

    /// x = A x; P = A P Aᵀ + q b bᵀ (+ the biases' walks), through the
    /// structure, from sample k to k + 1.
    fn predict(&self, k: usize, x: &mut [f64], p: &mut [f64]) {
        let (n, front) = (self.n, self.front);
        let rows = self.step_rows(k);
        self.apply(&rows, x);
        // A P Aᵀ by A's structure: the line's rows shift (a copy of P's
        // line block, one column and row on), the eight vehicle rows mix
        // O(13) rows each. Built symmetric entry by entry, so no pass
        // symmetrises it.
        // W = V P, the vehicle rows of A P (8 × n), from the old P.
        let mut w = vec![0.0; 8 * n];
        for (r, wr) in w.chunks_exact_mut(n).enumerate() {
            for &(c, a) in &rows.vehicle[r] {
                for (wj, pj) in wr.iter_mut().zip(&p[c * n..(c + 1) * n]) {
                    *wj += a * pj;
                }
            }
        }
        // The vehicle block V P Vᵀ: its two halves, summed in different
        // orders, averaged.
        let mut vv = [[0.0; 8]; 8];
        for (r, wr) in w.chunks_exact(n).enumerate() {
            for (s, row) in rows.vehicle.iter().enumerate() {
                vv[r][s] = row.iter().map(|&(c, a)| a * wr[c]).sum();
            }
        }
        for (r, s) in (0..8).flat_map(|r| (r + 1..8).map(move |s| (r, s))) {
            let m = 0.5 * (vv[r][s] + vv[s][r]);
            (vv[r][s], vv[s][r]) = (m, m);
        }
        // The line block: P[i][j] ← P[src i][src j], in place (without a
        // shift it stays). Sources lie at or after their targets
        // (src i ≥ i), so a forward sweep reads each before it is
        // overwritten.
        let shift = rows.shift;
        if shift {
            for i in 8..n {
                let s = self.src(i, shift);
                p.copy_within(s * n + 9..s * n + front + 1, i * n + 8);
                p.copy_within(s * n + front..(s + 1) * n, i * n + front);
            }
        }
        for r in 0..8 {
            for j in 8..n {
                let v = w[r * n + self.src(j, shift)];
                p[r * n + j] = v;
                p[j * n + r] = v;
            }
            p[r * n..r * n + 8].copy_from_slice(&vv[r]);
        }
        for &(i, bi) in &rows.b {
            for &(j, bj) in &rows.b {
                p[i * n + j] += rows.q * (bi * bj);
            }
        }
        p[self.bias_acc * n + self.bias_acc] += self.bias.acc_walk.powi(2) * self.dt;
        p[self.bias_rate * n + self.bias_rate] += self.bias.pitch_rate_walk.powi(2) * self.dt;
    }

    /// Measurement m's row of H, sparse: the vehicle's part and the bias.
    fn h_row(&self, m: usize) -> Sparse {
        let mut h = Sparse::default();
        for c in 0..8 {
            if self.model.h[(m, c)] != 0.0 {
                h.push((c, self.model.h[(m, c)]));
            }
        }
        h.push((
            if m == 0 {
                self.bias_acc
            } else {
                self.bias_rate
            },
            1.0,
        ));
        h
    }

    /// The two measurements of sample k one after the other (R is
    /// diagonal, so this is the joint update), each a rank-1 downdate:
    /// scalar innovation variances stay positive where a 2×2 one loses
    /// definiteness to round-off. None if one does not.
    fn update(
        &self,
        k: usize,
        z: [f64; 2],
        x: &mut [f64],
        p: &mut [f64],
        mut record: Option<&mut Record>,
    ) -> Option<()> {
        let n = self.n;
        for (m, z) in z.into_iter().enumerate() {
            let hm = self.h_row(m);
            // P hᵀ from P's rows c (P is symmetric bitwise): contiguous.
            let mut ph = vec![0.0; n];
            for &(c, h) in &hm {
                for (o, pc) in ph.iter_mut().zip(&p[c * n..(c + 1) * n]) {
                    *o += pc * h;
                }
            }
            let r_m = self.model.r[(m, m)];
            let s_m = hm.iter().map(|&(c, h)| h * ph[c]).sum::<f64>() + r_m;
            if !(s_m.is_finite() && s_m > 0.0) {
                return None;
            }
            let gain: Vec<f64> = ph.iter().map(|v| v / s_m).collect();
            let nu = z - hm.iter().map(|&(c, h)| h * x[c]).sum::<f64>();
            for (xi, g) in x.iter_mut().zip(&gain) {
                *xi += g * nu;
            }
            // (I − k h) P (I − k h)ᵀ + r k kᵀ with the optimal gain
            // k = ph / s (ph = P hᵀ) is P − ph phᵀ / s: written so, each
            // entry is symmetric bitwise ((phᵢ phⱼ) / s), at 3 flops where
            // the expanded Joseph form took 5 (and mirroring half of it
            // cost more than the flops it saved: strided stores).
            let inv_s = 1.0 / s_m;
            for (row, &phi) in p.chunks_exact_mut(n).zip(&ph) {
                for (pij, &phj) in row.iter_mut().zip(&ph) {
                    *pij -= (phi * phj) * inv_s;
                }
            }
            if let Some(r) = record.as_deref_mut() {
                let i = (k - r.first) * 2 + m;
                r.gains[i * n..(i + 1) * n].copy_from_slice(&gain);
                r.scaled_innovation[i] = nu / s_m;
                r.variance[i] = s_m;
            }
        }
        Some(())
    }

    /// u = Aᵀ v for the step from sample k to k + 1.
    fn transpose_apply(&self, rows: &StepRows, v: &[f64], u: &mut [f64]) {
        u.fill(0.0);
        for (r, row) in rows.vehicle.iter().enumerate() {
            for &(c, a) in row {
                u[c] += a * v[r];
            }
        }
        for r in 8..self.n {
            u[self.src(r, rows.shift)] += v[r];
        }
    }

    /// The backward pass over `nt` samples, the records coming from
    /// `next` block by block, newest first: the adjoint λ and the smoothed
    /// front point of every sample; the points behind the front at the
    /// start come from x_s(0) = x_0 + P_0 λ_0. With `with_std`, Λ too, for
    /// the variance P_p − P_p Λ P_p of each point.
    fn smooth(
        &self,
        nt: usize,
        mut next: impl FnMut() -> Result<Record, KalmanError>,
        x0: &[f64],
        p0: &[f64],
        with_std: bool,
        tell: &dyn Fn(usize),
    ) -> Result<Backward, KalmanError> {
        let (n, np) = (self.n, self.np);
        let mut record: Option<Record> = None;
        let points = self.global_points();
        let mut y = vec![0.0; points];
        let mut var = if with_std {
            vec![0.0; points]
        } else {
            Vec::new()
        };
        let mut lambda = vec![0.0; n];
        let mut u = vec![0.0; n];
        // Λ and scratch, n × n each, only with_std.
        let (mut big, mut t) = if with_std {
            (vec![0.0; n * n], vec![0.0; n * n])
        } else {
            (Vec::new(), Vec::new())
        };
        for k in (0..nt).rev() {
            // u = Aᵀ λ_(k+1) and Λ ← Aᵀ Λ_(k+1) A (zero past the end).
            if k + 1 < nt {
                let rows = self.step_rows(k);
                self.transpose_apply(&rows, &lambda, &mut u);
                if with_std {
                    self.congruence(&rows, &mut big, &mut t);
                }
            } else {
                u.fill(0.0);
            }
            if k == 0 {
                let (bias, bias_std) = self.at_start(&u, x0, p0, &big, &mut y, &mut var);
                return Ok(Backward {
                    y,
                    var,
                    bias,
                    bias_std,
                });
            }
            if k.is_multiple_of(8192) {
                tell(8192);
            }
            if record.as_ref().is_none_or(|r| k < r.first) {
                // One block's records at a time.
                drop(record.take());
                record = Some(next()?);
            }
            let r = record.as_ref().expect("just fetched");
            let i = k - r.first;
            // Through the two scalar updates, the last one first.
            for m in [1, 0] {
                let j = i * 2 + m;
                let g = &r.gains[j * n..(j + 1) * n];
                let hm = self.h_row(m);
                let kt: f64 = g.iter().zip(&u).map(|(a, b)| a * b).sum();
                let d = r.scaled_innovation[j] - kt;
                for &(c, h) in &hm {
                    u[c] += h * d;
                }
                if with_std {
                    through_update(&mut big, &mut t[..n], n, g, &hm, r.variance[j]);
                }
            }
            std::mem::swap(&mut lambda, &mut u);
            // A point is smoothed at the sample it entered the line (it
            // does not change while the car stands).
            if self.shifts(k - 1) {
                let row = &r.front_rows[i * n..(i + 1) * n];
                let g = self.head[k] + np - 1;
                y[g] = r.front_pred[i] + row.iter().zip(&lambda).map(|(a, b)| a * b).sum::<f64>();
                if with_std {
                    var[g] = row[self.front] - quadratic_form(&big, row);
                }
            }
        }
        unreachable!("the loop returns at k = 0")
    }

    /// The points behind the front at the start and the biases, from
    /// x_s(0) = x_0 + P_0 u with u = Aᵀ λ_1 (there is no measurement at
    /// sample 0): fills y[..np] and, where `var` is not empty, their
    /// variance P_0 − P_0 Λ P_0 from Λ = `big`; returns the biases and,
    /// with the variance, their standard deviations.
    fn at_start(
        &self,
        u: &[f64],
        x0: &[f64],
        p0: &[f64],
        big: &[f64],
        y: &mut [f64],
        var: &mut [f64],
    ) -> ((f64, f64), Option<(f64, f64)>) {
        let n = self.n;
        let posterior = |i: usize| {
            let row = &p0[i * n..(i + 1) * n];
            p0[i * n + i] - quadratic_form(big, row)
        };
        let mut bias_std = None;
        if !var.is_empty() {
            for (i, v) in var[..self.np].iter_mut().enumerate() {
                *v = posterior(8 + i);
            }
            let sd = |i: usize| posterior(i).max(0.0).sqrt();
            bias_std = Some((sd(self.bias_acc), sd(self.bias_rate)));
        }
        let smoothed = |i: usize| {
            x0[i]
                + p0[i * n..(i + 1) * n]
                    .iter()
                    .zip(u)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
        };
        for (i, yi) in y[..self.np].iter_mut().enumerate() {
            *yi = smoothed(8 + i);
        }
        (
            (smoothed(self.bias_acc), smoothed(self.bias_rate)),
            bias_std,
        )
    }

    /// Λ ← Aᵀ Λ A through the structure (`t` is n × n scratch). With A =
    /// S + V, S the line's shift (rows 8…) and V the eight vehicle rows,
    /// Aᵀ Λ A = Sᵀ Λ S + Sᵀ X + Xᵀ S + Vᵀ X[..8], X = Λ V: a shifted copy
    /// and O(n) per column V reads. Bitwise symmetric if Λ is.
    fn congruence(&self, rows: &StepRows, big: &mut Vec<f64>, t: &mut Vec<f64>) {
        let (n, f) = (self.n, self.front);
        // V densely on the columns it reads.
        let mut cols: Vec<usize> = rows.vehicle.iter().flatten().map(|&(c, _)| c).collect();
        cols.sort_unstable();
        cols.dedup();
        let nd = cols.len();
        let mut v = vec![0.0; 8 * nd];
        for (r, row) in rows.vehicle.iter().enumerate() {
            for &(c, a) in row {
                let d = cols.binary_search(&c).expect("listed");
                v[r * nd + d] += a;
            }
        }
        // X = Λ V (n × nd).
        let mut x = vec![0.0; n * nd];
        for (xi, li) in x.chunks_exact_mut(nd).zip(big.chunks_exact(n)) {
            for (r, vr) in v.chunks_exact(nd).enumerate() {
                let l = li[r];
                for (xd, a) in xi.iter_mut().zip(vr) {
                    *xd += l * a;
                }
            }
        }
        // Sᵀ Λ S: target row or column u reads u − 1 on the line, the
        // front also itself, the biases themselves; the vehicle and the
        // oldest point nothing.
        // Without a shift S is the identity on the line: Sᵀ Λ S is Λ with
        // the vehicle's rows and columns zero.
        let shifted = rows.shift;
        let shift = |src: &[f64], dst: &mut [f64]| {
            if !shifted {
                dst[..8].fill(0.0);
                dst[8..].copy_from_slice(&src[8..]);
                return;
            }
            dst[..=8].fill(0.0);
            dst[9..f].copy_from_slice(&src[8..f - 1]);
            dst[f] = src[f - 1] + src[f];
            dst[f + 1..].copy_from_slice(&src[f + 1..]);
        };
        let mut folded = vec![0.0; n];
        for u in 0..n {
            let (lo, hi) = (u * n, (u + 1) * n);
            if !shifted {
                if u < 8 {
                    t[lo..hi].fill(0.0);
                } else {
                    shift(&big[lo..hi], &mut t[lo..hi]);
                }
            } else if u <= 8 {
                t[lo..hi].fill(0.0);
            } else if u < f {
                shift(&big[(u - 1) * n..u * n], &mut t[lo..hi]);
            } else if u == f {
                for ((o, a), b) in folded
                    .iter_mut()
                    .zip(&big[(f - 1) * n..f * n])
                    .zip(&big[f * n..(f + 1) * n])
                {
                    *o = a + b;
                }
                shift(&folded, &mut t[lo..hi]);
            } else {
                shift(&big[lo..hi], &mut t[lo..hi]);
            }
        }
        // Sᵀ X (n × nd), the rows of X moved as S moves them.
        let mut sx = vec![0.0; n * nd];
        for u in (if shifted { 9 } else { 8 })..n {
            let dst = &mut sx[u * nd..(u + 1) * nd];
            if !shifted {
                dst.copy_from_slice(&x[u * nd..(u + 1) * nd]);
            } else if u < f {
                dst.copy_from_slice(&x[(u - 1) * nd..u * nd]);
            } else if u == f {
                for (d, o) in dst.iter_mut().enumerate() {
                    *o = x[(f - 1) * nd + d] + x[f * nd + d];
                }
            } else {
                dst.copy_from_slice(&x[u * nd..(u + 1) * nd]);
            }
        }
        // Vᵀ X[..8] (nd × nd), made symmetric.
        let mut vx = vec![0.0; nd * nd];
        for (r, vr) in v.chunks_exact(nd).enumerate() {
            for (c, a) in vr.iter().enumerate() {
                for d in 0..nd {
                    vx[c * nd + d] += a * x[r * nd + d];
                }
            }
        }
        for c in 0..nd {
            for d in 0..c {
                let m = 0.5 * (vx[c * nd + d] + vx[d * nd + c]);
                vx[c * nd + d] = m;
                vx[d * nd + c] = m;
            }
        }
        for (d, &cd) in cols.iter().enumerate() {
            for u in 0..n {
                let a = sx[u * nd + d];
                t[u * n + cd] += a;
                t[cd * n + u] += a;
            }
            for (e, &ce) in cols.iter().enumerate() {
                t[cd * n + ce] += vx[d * nd + e];
            }
        }
        std::mem::swap(big, t);
    }

    /// The number of global points the pass reads: −(np − 1) … the last
    /// sample's front point.
    fn global_points(&self) -> usize {
        self.head.last().map_or(self.np, |h| h + self.np)
    }

    /// (y_1, y_2) at every sample, each axle interpolated at its bracket.
    fn axles(&self, profile: &[f64]) -> Vec<(f64, f64)> {
        let offset = self.np as isize - 1;
        let at = |b: &Bracket| {
            let i = (b.left + offset) as usize;
            if b.frac == 0.0 {
                profile[i]
            } else {
                (1.0 - b.frac) * profile[i] + b.frac * profile[i + 1]
            }
        };
        self.front_at
            .iter()
            .zip(&self.rear)
            .map(|(f, r)| (at(f), at(r)))
            .collect()
    }
}

/// The front-axle positions that are profile points, at least `floor`
/// apart, and at least half the cruising step (the 90th percentile of the
/// steps): with `floor` 0 every sample's on a pass at constant speed or
/// within a factor 2 of its cruise; slower, one every half cruising step,
/// so the line holds at most twice the points it holds at cruise (every
/// sample's would make it grow without bound towards a stop). The last
/// position is a point.
fn profile_points(x_front: &[f64], floor: f64) -> Vec<f64> {
    let Some(&first) = x_front.first() else {
        return Vec::new();
    };
    let mut steps: Vec<f64> = x_front
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| *d > 0.0)
        .collect();
    let min_spacing = if steps.is_empty() {
        0.0
    } else {
        let at = steps.len() * 9 / 10;
        0.5 * *steps.select_nth_unstable_by(at, f64::total_cmp).1
    };
    let min_spacing = min_spacing.max(floor);
    let mut points = vec![first];
    let last = x_front.len() - 1;
    for (k, &x) in x_front.iter().enumerate().skip(1) {
        let previous = points[points.len() - 1];
        if x > previous && (x - previous >= min_spacing || k == last) {
            points.push(x);
        }
    }
    points
}

/// Where global profile point `g` is: `points[g]` for g ≥ 0, and behind
/// the start at the first points' spacing.
fn point_position(points: &[f64], spacing0: f64, g: isize) -> f64 {
    if g < 0 {
        points[0] + g as f64 * spacing0
    } else {
        points[g as usize]
    }
}

/// One step of the vehicle from the 12 inputs {u (4), u̇ (4), y_now (2),
/// y_next (2)}: the Newmark increment form, linear in them.
fn vehicle_step(
    model: &Model,
    c: &Constants,
    k_eff_inv: &Matrix4<f64>,
    input: &[f64; 12],
) -> [f64; 8] {
    let u = Vector4::from_column_slice(&input[0..4]);
    let v = Vector4::from_column_slice(&input[4..8]);
    let a = model.acceleration(&u, &v, &Vector2::new(input[8], input[9]));
    let f = model.params.interaction_force(input[10], input[11]);
    let inertia = v.zip_map(&a, |v, a| c.inertia_increment_history(v, a));
    let damping = v.zip_map(&a, |v, a| c.damping_increment_history(v, a));
    let du = k_eff_inv * (f - model.k * u + model.m * inertia + model.c * damping);
    let mut out = [0.0; 8];
    for i in 0..4 {
        out[i] = u[i] + du[i];
        out[4 + i] = c.velocity_from_displacement(du[i], 0.0, v[i], a[i]);
    }
    out
}

/// Λ ← Lᵀ Λ L + h hᵀ / s for one scalar update, L = I − g hᵀ, h sparse:
/// Lᵀ Λ L = Λ − h (Λ g)ᵀ − (Λ g) hᵀ + (gᵀ Λ g) h hᵀ (`wg` is n scratch).
fn through_update(
    big: &mut [f64],
    wg: &mut [f64],
    n: usize,
    g: &[f64],
    h: &[(usize, f64)],
    s: f64,
) {
    for i in 0..n {
        wg[i] = big[i * n..(i + 1) * n]
            .iter()
            .zip(g)
            .map(|(a, b)| a * b)
            .sum();
    }
    let gwg: f64 = wg.iter().zip(g).map(|(a, b)| a * b).sum();
    for &(c, hc) in h {
        for j in 0..n {
            big[c * n + j] -= hc * wg[j];
            big[j * n + c] -= wg[j] * hc;
        }
    }
    for &(c1, h1) in h {
        for &(c2, h2) in h {
            big[c1 * n + c2] += h1 * h2 * (gwg + 1.0 / s);
        }
    }
}

/// vᵀ M v, M n × n row-major.
fn quadratic_form(m: &[f64], v: &[f64]) -> f64 {
    m.chunks_exact(v.len())
        .zip(v)
        .map(|(row, vi)| vi * dot(row, v))
        .sum()
}

/// a · b in four independent sums: one running sum waits on each add's
/// latency, which made the variance's n² products 3× slower.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut sums = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        for l in 0..4 {
            sums[l] += x[l] * y[l];
        }
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + tail
}

fn symmetrise(p: &mut [f64], n: usize) {
    for i in 0..n {
        for j in (i + 1)..n {
            let m = 0.5 * (p[i * n + j] + p[j * n + i]);
            p[i * n + j] = m;
            p[j * n + i] = m;
        }
    }
}
