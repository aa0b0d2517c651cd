//! The optimisation approach the paper's direct method replaces, as the
//! earlier drive-by work describes it: the profile is found segment by
//! segment by cross-entropy (CE) optimisation. Each trial profile of a
//! segment runs through the forward half-car model, and is scored by the
//! misfit between its simulated and the measured bounce acceleration and
//! pitch rate; the best trials (the elite) set the next sampling
//! distribution. Of each segment only the first part is kept, and the next
//! segment starts there from the state the kept part leads to.
//!
//! Only behind the `baseline` feature: it exists to be measured against.
//!
//! Plain CE does not converge, measured on the road case. With one unknown
//! per time point the true profile is the misfit's exact minimiser, but the
//! misfit is a quadratic with a Hessian condition number of about 2e11 (10
//! samples, both axles); a full-covariance Gaussian stalls at a misfit of
//! about 1e-8 (knot errors ~1e-5 m). Each segment then starts from a
//! slightly wrong state, and fitting the next segment exactly carries that
//! error through the same undamped roots as the direct method: 0.08 mm
//! RMS after 1 m, 0.37 mm after 5 m, millimetres after 20 m, on a 1.4 mm
//! profile. Coarser knots (one per 10 time points) drift the same way.
//!
//! [`CrossEntropy::prior`] adds a smoothness prior to the misfit (the
//! random-walk prior of the Kalman estimator, so the misfit becomes a
//! segment-wise MAP objective). It lifts the flat directions of the misfit,
//! so CE converges, and it damps the state error a segment hands on: over
//! the 100 m road case CE then recovers the 1–30 m band of the profile to
//! 0.7 % / 0.25 % (axle 1 / 2) after 4.8e7 forward simulations, while the
//! waves shorter than 1 m, which the prior smooths, are off by 17–42 %.

use nalgebra::{DMatrix, DVector};

use crate::numerics::random::SplitMix64;
use crate::vehicle::halfcar::{HalfCar, HalfCarError, HalfCarParams};

/// Settings of the CE search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossEntropy {
    /// Unknown elevations per axle in a segment.
    pub segment: usize,
    /// Time points between unknown elevations; the profile is linear
    /// between them (1: one unknown per time point, which represents the
    /// profile exactly: with more, the true profile is not the misfit's
    /// minimiser and the search converges to a wrong one).
    pub stride: usize,
    /// Of them, how many are kept before the segment slides on.
    pub keep: usize,
    /// Trial profiles per CE iteration.
    pub trials: usize,
    /// Elite trials that set the next distribution (at least 2 × segment + 1
    /// for a full-rank covariance).
    pub elite: usize,
    /// Most CE iterations per segment.
    pub max_iterations: usize,
    /// Stop once the largest standard deviation is below this (m).
    pub tolerance: f64,
    /// Standard deviation of the first iteration (m).
    pub initial_spread: f64,
    /// Weight of the new elite statistics against the old ones.
    pub smoothing: f64,
    /// Seed of the trials.
    pub seed: u64,
    /// A smoothness prior on the profile: `(noise, increment_std)` adds
    /// Σ (Δy / increment_std)² · noise² to the misfit, i.e. the
    /// measurements are trusted to `noise` × their RMS and the profile
    /// changes by about `increment_std` (m) from one time point to the next.
    /// None: the plain misfit.
    pub prior: Option<(f64, f64)>,
}

impl Default for CrossEntropy {
    fn default() -> Self {
        Self {
            // The best of the settings tried (see docs/benchmarks.md).
            segment: 10,
            stride: 1,
            keep: 5,
            trials: 400,
            elite: 100,
            max_iterations: 400,
            tolerance: 1e-9,
            initial_spread: 1e-3,
            smoothing: 0.7,
            seed: 7,
            prior: None,
        }
    }
}
/// What a CE run found and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct CeResult {
    /// Estimated (y_1, y_2) at every time point.
    pub profile: Vec<(f64, f64)>,
    /// Forward simulations of a segment run in all.
    pub forward_simulations: usize,
    /// Forward model steps run in all.
    pub forward_steps: usize,
}

/// Estimates the profile from measured `acc_s` and `pitch_rate` at time
/// points `t` (uniform step) by CE optimisation, the vehicle starting at
/// rest in static equilibrium on `y_start`.
pub fn estimate(
    params: HalfCarParams,
    gamma: f64,
    t: &[f64],
    acc_s: &[f64],
    pitch_rate: &[f64],
    y_start: (f64, f64),
    ce: &CrossEntropy,
) -> Result<CeResult, HalfCarError> {
    let n = t.len();
    let mut car = HalfCar::new(params, gamma)?;
    car.rest_on(y_start.0, y_start.1)?;
    // Misfits in units of each signal's RMS, so both count alike.
    let rms = |x: &[f64]| {
        (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64)
            .sqrt()
            .max(1e-30)
    };
    let (sa, sp) = (rms(acc_s), rms(pitch_rate));
    let mut rng = SplitMix64(ce.seed);
    let mut profile = vec![y_start; n];
    let (mut sims, mut steps) = (0, 0);
    // Each segment: `segment` knots per axle, `stride` time points apart,
    // starting from the last kept point (known); linear in between.
    let mut k0 = 1;
    let mut mean = vec![(y_start.0, y_start.1); ce.segment];
    while k0 < n {
        let knots = ce.segment.min((n - k0).div_ceil(ce.stride));
        let len = (knots * ce.stride).min(n - k0);
        let base = profile[k0 - 1];
        let at = |knot: &[f64], j: usize| -> (f64, f64) {
            // Time point k0 + j lies between knots (j + 1) / stride.
            let pos = (j + 1) as f64 / ce.stride as f64;
            let i = (pos.ceil() as usize).clamp(1, knots);
            let (a, b) = if i == 1 {
                base
            } else {
                (knot[2 * (i - 2)], knot[2 * (i - 2) + 1])
            };
            let (c, d) = (knot[2 * (i - 1)], knot[2 * (i - 1) + 1]);
            let w = (pos - (i - 1) as f64).clamp(0.0, 1.0);
            (a + w * (c - a), b + w * (d - b))
        };
        let dim = 2 * knots;
        // A Gaussian with a full covariance: the misfit is an ill-conditioned
        // quadratic in the knots (condition number ~5e5 for 10 knots a
        // sample apart), whose valleys a diagonal Gaussian cannot follow:
        // it collapses millimetres from the minimum.
        let mut mu = DVector::from_iterator(dim, mean[..knots].iter().flat_map(|(a, b)| [*a, *b]));
        let mut cov = DMatrix::<f64>::identity(dim, dim) * ce.initial_spread.powi(2);
        let mut scored: Vec<(f64, DVector<f64>)> = Vec::with_capacity(ce.trials);
        for _ in 0..ce.max_iterations {
            // A tiny ridge keeps the factor defined when the elite spans less.
            let ridge = 1e-12 * cov.diagonal().max().max(1e-300);
            let l = (cov.clone() + DMatrix::identity(dim, dim) * ridge)
                .cholesky()
                .map(|c| c.l())
                .unwrap_or_else(|| {
                    DMatrix::from_diagonal(&cov.diagonal().map(|v| v.max(0.0).sqrt()))
                });
            scored.clear();
            for _ in 0..ce.trials {
                let e = DVector::from_iterator(dim, (0..dim).map(|_| rng.normal()));
                let trial = &mu + &l * e;
                let mut sim = car.clone();
                let mut misfit = 0.0;
                let mut prev = base;
                for j in 0..len {
                    let k = k0 + j;
                    let (y1, y2) = at(trial.as_slice(), j);
                    let s = sim.step(t[k] - t[k - 1], y1, y2)?;
                    misfit += ((s.acc_s() - acc_s[k]) / sa).powi(2)
                        + ((s.pitch_rate() - pitch_rate[k]) / sp).powi(2);
                    if let Some((noise, inc)) = ce.prior {
                        misfit += noise.powi(2)
                            * (((y1 - prev.0) / inc).powi(2) + ((y2 - prev.1) / inc).powi(2));
                    }
                    prev = (y1, y2);
                }
                sims += 1;
                steps += len;
                scored.push((misfit, trial));
            }
            scored.sort_by(|a, b| a.0.total_cmp(&b.0));
            let elite = &scored[..ce.elite.clamp(1, scored.len())];
            let m =
                elite.iter().fold(DVector::zeros(dim), |acc, e| acc + &e.1) / elite.len() as f64;
            let c = elite.iter().fold(DMatrix::zeros(dim, dim), |acc, e| {
                let d = &e.1 - &m;
                acc + &d * d.transpose()
            }) / elite.len() as f64;
            mu = &m * ce.smoothing + &mu * (1.0 - ce.smoothing);
            cov = c * ce.smoothing + &cov * (1.0 - ce.smoothing);
            if cov.diagonal().max().sqrt() < ce.tolerance {
                break;
            }
        }
        let mu: Vec<f64> = mu.iter().copied().collect();
        // Keep the first knots, advance the car through them, and start
        // the next segment's search from the rest of this one's mean.
        let kept = (ce.keep.min(knots) * ce.stride).min(len);
        for j in 0..kept {
            let k = k0 + j;
            profile[k] = at(&mu, j);
            car.step(t[k] - t[k - 1], profile[k].0, profile[k].1)?;
        }
        let kept_knots = kept.div_ceil(ce.stride);
        let last = (mu[dim - 2], mu[dim - 1]);
        for (j, m) in mean.iter_mut().enumerate() {
            let i = kept_knots + j;
            *m = if i < knots {
                (mu[2 * i], mu[2 * i + 1])
            } else {
                last
            };
        }
        k0 += kept;
    }
    Ok(CeResult {
        profile,
        forward_simulations: sims,
        forward_steps: steps,
    })
}
