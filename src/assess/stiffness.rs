//! Support stiffness separated from rail geometry, from passes of
//! different axle loads over one line.
//!
//! A wheel's loaded profile is the rail's geometry plus its deflection, and
//! on a linear track the deflection under a wheel is its load times the
//! local compliance: y_j(x) = g(x) − L_j c(x) for every pass and axle j.
//! Two loads or more give both g and c at every point (least squares). The
//! compliance is then read as a support stiffness through the track model
//! ([`ComplianceCurve`]): the static deflection of the rail over a long
//! zone of lost support, per unit load.
//!
//! What a pass does not know is its level and its slowest drift (the
//! profile's level is not observable from a vehicle's motion), so the
//! compliance is kept relative: its excess over its own running mean
//! (window [`SeparateOptions::detrend_window`], zone candidates left out:
//! [`masked_detrend`]), added to the model's nominal compliance. A soft
//! zone shorter than half that window stands out; a whole line softer
//! than the model does not. Waves shorter than
//! [`SeparateOptions::min_wavelength`] are cut, and one window is dropped
//! at each end of the common stretch.

use serde::Serialize;
use thiserror::Error;

use crate::numerics::invalid::Invalid;
use crate::signal::band::{band_pass, BandError};
use crate::signal::stats::{masked_detrend, median};
use crate::signal::zones::edges;
use crate::track::rail::{Track, TrackError, TrackParams};

/// Errors of the separation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StiffnessError {
    /// A profile is unusable.
    #[error("profile {index}: {message}")]
    Profile {
        /// 0-based index of the profile.
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// Fewer than two profiles, or loads too close to tell stiffness from geometry.
    #[error("{0}")]
    Loads(String),
    /// The profiles overlap over less than two detrending windows.
    #[error("the profiles overlap over {overlap:.1} m only; at least {needed:.1} m (two detrend windows) is needed")]
    Overlap {
        /// Common length, m.
        overlap: f64,
        /// Length needed, m.
        needed: f64,
    },
    /// An option broke its rule.
    #[error("option {0}")]
    Option(Invalid),
    /// The track model behind the compliance curve failed.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// The low-pass filter refused the grid.
    #[error(transparent)]
    Band(#[from] BandError),
}

/// One axle's loaded profile and the load it rode with.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedProfile {
    /// Positions along the line, m, strictly increasing.
    pub x: Vec<f64>,
    /// Loaded profile (geometry plus deflection, up positive), m.
    pub y: Vec<f64>,
    /// The axle's load on the rail, N (its static wheel load).
    pub load: f64,
}

/// How the track's compliance maps to support stiffness: the static
/// deflection per unit load, averaged over a sleeper bay, at the middle of
/// a zone where the support has lost a fraction of its stiffness.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComplianceCurve {
    /// Sleeper spacing of the track, m.
    pub sleeper_spacing: f64,
    /// The healthy track's compliance, m/N.
    pub nominal: f64,
    /// Losses tabulated (negative: stiffer than nominal), increasing.
    pub losses: Vec<f64>,
    /// Compliance over the nominal at each loss, increasing.
    pub ratios: Vec<f64>,
}

/// Length of the soft zone the curve is computed on, in sleeper bays: long
/// against the rail's characteristic length (0.7 m on the paper's track),
/// so the curve is the long zone's; a single soft sleeper deflects less and
/// reads as a smaller loss.
const CURVE_ZONE_BAYS: f64 = 16.0;

impl ComplianceCurve {
    /// The curve of a track: its rail, sleeper spacing and nominal support
    /// stiffness (its damage zone is ignored).
    pub fn for_track(track: &TrackParams) -> Result<Self, StiffnessError> {
        let s = track.sleeper_spacing;
        let middle = 50.0 * s;
        let params = |loss: f64| TrackParams {
            length: 100.0 * s,
            damage_start: middle - 0.5 * CURVE_ZONE_BAYS * s,
            damage_end: middle + 0.5 * CURVE_ZONE_BAYS * s,
            damage_loss: loss.max(0.0),
            k_support: track.k_support * if loss < 0.0 { 1.0 - loss } else { 1.0 },
            ..*track
        };
        // The track model's zone can only lose stiffness, so a negative
        // loss (a stiffer support) stiffens the whole rail: at the middle
        // of a long zone the two deflect alike.
        let bay_mean = |p: TrackParams| -> Result<f64, StiffnessError> {
            let mut rail = Track::new(p, 0.5)?;
            let mut sum = 0.0;
            const POINTS: usize = 8;
            for i in 0..POINTS {
                let x = middle + (i as f64 + 0.5) / POINTS as f64 * s;
                rail.rest_under(&[x], &[1.0])?;
                sum -= rail.displacement_at(x)?;
            }
            Ok(sum / POINTS as f64)
        };
        let nominal = bay_mean(params(0.0))?;
        let losses: Vec<f64> = (-10..=18).map(|i| f64::from(i) * 0.05).collect();
        let ratios = losses
            .iter()
            .map(|&l| Ok(bay_mean(params(l))? / nominal))
            .collect::<Result<Vec<_>, StiffnessError>>()?;
        Ok(Self {
            sleeper_spacing: s,
            nominal,
            losses,
            ratios,
        })
    }

    /// The loss of support stiffness that gives `ratio` = compliance over
    /// nominal (linear in the table, clamped at its ends), and its slope
    /// d loss / d ratio there.
    pub fn loss(&self, ratio: f64) -> (f64, f64) {
        let n = self.ratios.len();
        let i = self.ratios.partition_point(|r| *r < ratio).clamp(1, n - 1);
        let (r0, r1) = (self.ratios[i - 1], self.ratios[i]);
        let (l0, l1) = (self.losses[i - 1], self.losses[i]);
        let slope = (l1 - l0) / (r1 - r0);
        let loss = (l0 + (ratio - r0) * slope).clamp(self.losses[0], self.losses[n - 1]);
        (loss, slope)
    }
}

/// How the separation runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparateOptions {
    /// Grid step of the geometry and compliance, m.
    pub dx: f64,
    /// Window of the running mean the compliance is detrended by, m.
    pub detrend_window: f64,
    /// Shortest wavelength kept in the compliance, m: the map's resolution.
    pub min_wavelength: f64,
    /// Position of one sleeper, m: the stiffness map's bays are centred on
    /// sleepers (`bay_origin + k · sleeper spacing`).
    pub bay_origin: f64,
    /// Smallest loss of support stiffness reported as a soft zone.
    pub min_loss: f64,
    /// A zone's level must also exceed the line's scatter this many times
    /// (the scatter of its mean over the zone's independent looks, one per
    /// shortest wavelength).
    pub significance: f64,
}

impl Default for SeparateOptions {
    fn default() -> Self {
        Self {
            dx: 0.05,
            detrend_window: 20.0,
            min_wavelength: 1.25,
            bay_origin: 0.0,
            min_loss: 0.15,
            significance: 3.0,
        }
    }
}

/// Support stiffness over one sleeper bay.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bay {
    /// The sleeper's position, m.
    pub x: f64,
    /// Compliance over the bay, m/N.
    pub compliance: f64,
    /// Support stiffness over the nominal (1 healthy, 0.7 a 30 % loss).
    pub stiffness_ratio: f64,
    /// Its standard deviation, from the line's scatter.
    pub stiffness_ratio_std: f64,
}

/// A run of sleepers whose support has lost stiffness.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SoftZone {
    /// Start, m (where the compliance excess crosses half its level).
    pub start: f64,
    /// End, m.
    pub end: f64,
    /// Loss of support stiffness over the zone (its median bay).
    pub loss: f64,
    /// Its standard deviation.
    pub loss_std: f64,
}

/// The result: the geometry, the compliance, the stiffness map and its soft zones.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StiffnessMap {
    /// Grid positions of `geometry` and `compliance`, m.
    pub x: Vec<f64>,
    /// The rail's unloaded geometry (its level is the passes' own), m.
    pub geometry: Vec<f64>,
    /// Compliance: nominal plus the detrended excess, m/N.
    pub compliance: Vec<f64>,
    /// The model's nominal compliance, m/N.
    pub nominal_compliance: f64,
    /// Robust standard deviation of a bay's compliance over the line, m/N.
    pub compliance_std: f64,
    /// One entry per sleeper bay inside the grid.
    pub bays: Vec<Bay>,
    /// The soft zones found.
    pub zones: Vec<SoftZone>,
}

fn check_options(o: &SeparateOptions) -> Result<(), StiffnessError> {
    let rule = |name, value: f64, ok: bool, rule| {
        if ok && value.is_finite() {
            Ok(())
        } else {
            Err(StiffnessError::Option(Invalid { name, value, rule }))
        }
    };
    rule("dx", o.dx, o.dx > 0.0, "finite and > 0")?;
    rule(
        "detrend_window",
        o.detrend_window,
        o.detrend_window > 4.0 * o.dx,
        "longer than 4 dx",
    )?;
    rule(
        "min_wavelength",
        o.min_wavelength,
        o.min_wavelength >= 4.0 * o.dx && o.min_wavelength < o.detrend_window,
        "at least 4 dx and shorter than the detrend window",
    )?;
    rule("bay_origin", o.bay_origin, true, "finite")?;
    rule(
        "min_loss",
        o.min_loss,
        o.min_loss > 0.0 && o.min_loss < 1.0,
        "in (0, 1)",
    )?;
    rule(
        "significance",
        o.significance,
        o.significance >= 0.0,
        "finite and >= 0",
    )
}

fn check_profile(index: usize, p: &LoadedProfile) -> Result<(), StiffnessError> {
    let fail = |message: &str| {
        Err(StiffnessError::Profile {
            index,
            message: message.into(),
        })
    };
    if p.x.len() != p.y.len() || p.x.len() < 2 {
        return fail("x and y must have the same length, at least 2");
    }
    if !p.x.iter().chain(&p.y).all(|v| v.is_finite()) {
        return fail("x and y must be finite");
    }
    if !p.x.windows(2).all(|w| w[1] > w[0]) {
        return fail("x must increase strictly");
    }
    if !(p.load.is_finite() && p.load > 0.0) {
        return fail("the load must be finite and > 0");
    }
    Ok(())
}

/// Linear interpolation of (x, y) at increasing `at`, all inside x's span.
fn interpolate(x: &[f64], y: &[f64], at: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut i = 0;
    at.map(|a| {
        while i + 2 < x.len() && x[i + 1] < a {
            i += 1;
        }
        let t = ((a - x[i]) / (x[i + 1] - x[i])).clamp(0.0, 1.0);
        y[i] + t * (y[i + 1] - y[i])
    })
    .collect()
}

/// Loaded profiles of two loads or more (passes of different axle loads,
/// or the axles of one vehicle whose loads differ) → the geometry, the
/// compliance and the support stiffness per sleeper bay, with its soft zones.
pub fn separate(
    profiles: &[LoadedProfile],
    curve: &ComplianceCurve,
    o: &SeparateOptions,
) -> Result<StiffnessMap, StiffnessError> {
    check_options(o)?;
    for (i, p) in profiles.iter().enumerate() {
        check_profile(i, p)?;
    }
    if profiles.len() < 2 {
        return Err(StiffnessError::Loads(format!(
            "{} profile(s) given; stiffness and geometry need two loads or more",
            profiles.len()
        )));
    }
    let loads: Vec<f64> = profiles.iter().map(|p| p.load).collect();
    let mean_load = loads.iter().sum::<f64>() / loads.len() as f64;
    let var_load = loads.iter().map(|l| (l - mean_load).powi(2)).sum::<f64>();
    let (lo, hi) = loads
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &l| (a.min(l), b.max(l)));
    // Below a fifth apart the compliance is the profiles' noise over a
    // small difference of loads.
    if hi < 1.2 * lo {
        return Err(StiffnessError::Loads(format!(
            "the loads {lo:.0} N to {hi:.0} N differ by less than 20 %: too close to tell stiffness from geometry"
        )));
    }
    let start = profiles.iter().map(|p| p.x[0]).fold(f64::MIN, f64::max);
    let end = profiles
        .iter()
        .map(|p| p.x[p.x.len() - 1])
        .fold(f64::MAX, f64::min);
    if end - start < 2.0 * o.detrend_window {
        return Err(StiffnessError::Overlap {
            overlap: (end - start).max(0.0),
            needed: 2.0 * o.detrend_window,
        });
    }
    let n = ((end - start) / o.dx).floor() as usize + 1;
    let x: Vec<f64> = (0..n).map(|i| start + i as f64 * o.dx).collect();
    let ys: Vec<Vec<f64>> = profiles
        .iter()
        .map(|p| interpolate(&p.x, &p.y, x.iter().copied()))
        .collect();

    // Least squares of y_j = g − L_j c at every point (loads down, profiles up).
    let raw_c: Vec<f64> = (0..n)
        .map(|i| {
            let cov: f64 = ys
                .iter()
                .zip(&loads)
                .map(|(y, l)| (l - mean_load) * y[i])
                .sum();
            -cov / var_load
        })
        .collect();
    // The estimates' noise lives at the short waves, where the vehicle
    // barely feels the rail; the zero-phase cut keeps a zone's edges
    // where they are. 1.25 m (about two bays) located a 5 m zone more
    // often than 2 m did (tests/stiffness.rs' case, 48 noise draws, one
    // profile under both axles: 48/48 against 40/48); 1 m as often, with
    // larger loss errors.
    let short = band_pass(&raw_c, o.dx, 2.0 * o.dx, o.min_wavelength)?;
    let smooth_c: Vec<f64> = raw_c.iter().zip(&short).map(|(c, s)| c - s).collect();
    let excess = masked_detrend(&smooth_c, (o.detrend_window / o.dx).round() as usize);
    let compliance: Vec<f64> = excess.iter().map(|e| curve.nominal + e).collect();
    let geometry: Vec<f64> = (0..n)
        .map(|i| {
            ys.iter()
                .zip(&loads)
                .map(|(y, l)| y[i] + l * compliance[i])
                .sum::<f64>()
                / loads.len() as f64
        })
        .collect();

    // Bays centred on sleepers, wholly inside the grid.
    // A pass's ends are where its estimate is least constrained (the
    // smoother's start and end) and where the detrending window is cut:
    // half a window is dropped at each end.
    let cut = (o.detrend_window / o.dx).ceil() as usize;
    let keep = cut..n - cut;
    let (x, excess, compliance, geometry) = (
        x[keep.clone()].to_vec(),
        excess[keep.clone()].to_vec(),
        compliance[keep.clone()].to_vec(),
        geometry[keep].to_vec(),
    );
    let (n, start, end) = (x.len(), x[0], x[x.len() - 1]);
    let s = curve.sleeper_spacing;
    let first = ((start - o.bay_origin) / s + 0.5).ceil() as i64;
    let last = ((end - o.bay_origin) / s - 0.5).floor() as i64;
    let bay_excess: Vec<(f64, f64)> = (first..=last)
        .filter_map(|k| {
            let centre = o.bay_origin + k as f64 * s;
            let (a, b) = (centre - 0.5 * s, centre + 0.5 * s);
            let (ia, ib) = (
                ((a - start) / o.dx).ceil() as usize,
                (((b - start) / o.dx).floor() as usize).min(n - 1),
            );
            (ib > ia).then(|| {
                // Half-open bay [a, b): a grid point on b belongs to the next.
                let ib = if x[ib] >= b - 1e-9 * s { ib - 1 } else { ib };
                let e = excess[ia..=ib].iter().sum::<f64>() / (ib + 1 - ia) as f64;
                (centre, e)
            })
        })
        .collect();
    let mut abs_dev: Vec<f64> = {
        let mut e: Vec<f64> = bay_excess.iter().map(|b| b.1).collect();
        let m = median(&mut e);
        bay_excess.iter().map(|b| (b.1 - m).abs()).collect()
    };
    let compliance_std = 1.4826 * median(&mut abs_dev);
    let bays: Vec<Bay> = bay_excess
        .iter()
        .map(|&(centre, e)| {
            let c = curve.nominal + e;
            let (loss, slope) = curve.loss(c / curve.nominal);
            Bay {
                x: centre,
                compliance: c,
                stiffness_ratio: 1.0 - loss,
                stiffness_ratio_std: slope.abs() * compliance_std / curve.nominal,
            }
        })
        .collect();
    let zones = soft_zones(&x, &excess, &bays, curve, compliance_std, o);
    Ok(StiffnessMap {
        x,
        geometry,
        compliance,
        nominal_compliance: curve.nominal,
        compliance_std,
        bays,
        zones,
    })
}

/// Runs of bays lost by at least `min_loss` and `significance` times the
/// scatter; each zone's ends where the bay-averaged excess crosses half
/// the zone's level.
fn soft_zones(
    x: &[f64],
    excess: &[f64],
    bays: &[Bay],
    curve: &ComplianceCurve,
    scatter: f64,
    o: &SeparateOptions,
) -> Vec<SoftZone> {
    let soft = |b: &Bay| 1.0 - b.stiffness_ratio >= o.min_loss;
    // The excess averaged over one bay, so the sleepers' own ripple does
    // not cut a zone's edge.
    let half = ((0.5 * curve.sleeper_spacing / o.dx).round() as usize).max(1);
    let smooth: Vec<f64> = (0..excess.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(excess.len()));
            excess[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect();
    let index = |at: f64| (((at - x[0]) / o.dx).round().max(0.0) as usize).min(x.len() - 1);
    let mut zones: Vec<SoftZone> = Vec::new();
    let mut k = 0;
    while k < bays.len() {
        if !soft(&bays[k]) {
            k += 1;
            continue;
        }
        let run_start = k;
        while k < bays.len() && soft(&bays[k]) {
            k += 1;
        }
        let run = &bays[run_start..k];
        let mut levels: Vec<f64> = run.iter().map(|b| b.compliance - curve.nominal).collect();
        let level = median(&mut levels);
        // A run's bays share their errors over about one shortest
        // wavelength: that many metres make one independent look.
        let looks = (run.len() as f64 * curve.sleeper_spacing / o.min_wavelength).max(1.0);
        if level < o.significance * scatter / looks.sqrt() {
            continue;
        }
        let cut = 0.5 * level;
        let (first, last) = (index(run[0].x), index(run[run.len() - 1].x));
        let (start, end) = edges(x, &smooth, first, last, cut, |v| v > cut);
        let (loss, slope) = curve.loss(1.0 + level / curve.nominal);
        // The level is a median of the run's bays: its scatter shrinks
        // with their number (roughly; the bays' errors are correlated).
        let loss_std = slope.abs() * scatter / curve.nominal / (run.len() as f64).sqrt();
        match zones.last_mut() {
            Some(z) if start <= z.end => {
                z.end = z.end.max(end);
                z.loss = z.loss.max(loss);
            }
            _ => zones.push(SoftZone {
                start,
                end,
                loss,
                loss_std,
            }),
        }
    }
    zones
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_curve_rises_with_the_loss_and_inverts() {
        let c = ComplianceCurve::for_track(&TrackParams::default()).unwrap();
        assert!(c.ratios.windows(2).all(|w| w[1] > w[0]));
        let i0 = c.losses.iter().position(|l| l.abs() < 1e-12).unwrap();
        assert!((c.ratios[i0] - 1.0).abs() < 1e-12);
        // A long soft zone on a Winkler beam: c ∝ k^(-3/4).
        let i30 = c
            .losses
            .iter()
            .position(|l| (l - 0.3).abs() < 1e-9)
            .unwrap();
        let winkler = 0.7f64.powf(-0.75);
        assert!(
            (c.ratios[i30] / winkler - 1.0).abs() < 0.02,
            "{}",
            c.ratios[i30]
        );
        let (loss, _) = c.loss(c.ratios[i30]);
        assert!((loss - 0.3).abs() < 1e-12);
        // Static deflection of the paper's track, 0.54 mm under 86 kN.
        assert!((c.nominal * 86e3 - 5.4e-4).abs() < 0.3e-4, "{}", c.nominal);
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        let c = ComplianceCurve::for_track(&TrackParams::default()).unwrap();
        let x: Vec<f64> = (0..1000).map(|i| i as f64 * 0.1).collect();
        let p = |load: f64| LoadedProfile {
            x: x.clone(),
            y: vec![0.0; x.len()],
            load,
        };
        let o = SeparateOptions::default();
        assert!(matches!(
            separate(&[p(6e4)], &c, &o),
            Err(StiffnessError::Loads(_))
        ));
        assert!(matches!(
            separate(&[p(6e4), p(6.5e4)], &c, &o),
            Err(StiffnessError::Loads(_))
        ));
        let mut nan = p(1.2e5);
        nan.y[3] = f64::NAN;
        assert!(matches!(
            separate(&[p(6e4), nan], &c, &o),
            Err(StiffnessError::Profile { index: 1, .. })
        ));
        let short = LoadedProfile {
            x: x[..100].to_vec(),
            y: vec![0.0; 100],
            load: 1.2e5,
        };
        assert!(matches!(
            separate(&[p(6e4), short], &c, &o),
            Err(StiffnessError::Overlap { .. })
        ));
        let bad = SeparateOptions { dx: 0.0, ..o };
        assert!(matches!(
            separate(&[p(6e4), p(1.2e5)], &c, &bad),
            Err(StiffnessError::Option(Invalid { name: "dx", .. }))
        ));
    }
}
