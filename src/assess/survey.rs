//! Many passes over one line, aligned and fused.
//!
//! Each pass's odometer disagrees with the others by metres (where it was
//! zeroed) and by a fraction of a per cent (wheel wear, slip). So a pass's
//! positions are mapped onto a reference frame by `x_ref = offset + scale ·
//! x_pass`, fitted on the profiles themselves: a coarse offset by
//! cross-correlation of the band-passed profiles, then offset and scale by
//! Gauss–Newton on the same band-passed profiles. Only the band is used:
//! outside it an estimate's level and longest waves are not observable
//! and differ from pass to pass.
//!
//! The fused profile is the mean of the aligned passes weighted by their
//! posterior variance, after each pass's level is matched to the
//! reference's over their overlap (the level is not observable either).
//! The first pass is the datum; the passes are then aligned again to the
//! fused profile, which is less noisy than any one pass.

use thiserror::Error;

use crate::signal::band::{band_pass, remove_polynomial, BandError, BAND};

/// Errors of [`survey`] and [`align`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SurveyError {
    /// A profile that cannot be used.
    #[error("pass {pass}: {message}")]
    Profile {
        /// Its index (0-based).
        pass: usize,
        /// What is wrong.
        message: String,
    },
    /// Options out of range.
    #[error("{0}")]
    Options(String),
    /// A pass that does not line up with the reference.
    #[error("pass {pass}: {message}")]
    Alignment {
        /// Its index (0-based).
        pass: usize,
        /// Why.
        message: String,
    },
    /// From the band filter.
    #[error(transparent)]
    Band(#[from] BandError),
}

/// A profile on a uniform grid `x0 + i·dx` in its own pass's positions.
#[derive(Debug, Clone, PartialEq)]
pub struct GridProfile {
    /// First position, m.
    pub x0: f64,
    /// Grid step, m.
    pub dx: f64,
    /// Profile, m.
    pub y: Vec<f64>,
    /// Its posterior standard deviation, m (None: all passes weigh alike).
    pub y_std: Option<Vec<f64>>,
}

impl GridProfile {
    fn x(&self, i: usize) -> f64 {
        self.x0 + i as f64 * self.dx
    }

    fn end(&self) -> f64 {
        self.x(self.y.len().saturating_sub(1))
    }

    fn check(&self, pass: usize) -> Result<(), SurveyError> {
        let fail = |message: String| Err(SurveyError::Profile { pass, message });
        if !(self.x0.is_finite() && self.dx.is_finite() && self.dx > 0.0) {
            return fail(format!("bad grid x0 {} dx {}", self.x0, self.dx));
        }
        if self.y.len() < 4 || !self.y.iter().all(|v| v.is_finite()) {
            return fail("needs at least 4 finite profile values".into());
        }
        if let Some(s) = &self.y_std {
            if s.len() != self.y.len() || !s.iter().all(|v| v.is_finite() && *v > 0.0) {
                return fail("y_std must be as long as y, finite and > 0".into());
            }
        }
        Ok(())
    }
}

/// How a pass's positions map onto the reference frame:
/// `x_ref = offset + scale · x_pass`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alignment {
    /// m.
    pub offset: f64,
    /// Dimensionless (1: the odometers agree).
    pub scale: f64,
    /// Normalised correlation of the two band-passed profiles at the fit.
    pub correlation: f64,
    /// Length of the overlap used, m.
    pub overlap: f64,
}

/// What the alignment may assume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlignOptions {
    /// Largest |offset| searched beyond what the positions say, m.
    pub max_offset: f64,
    /// Largest |scale − 1| accepted.
    pub max_scale_error: f64,
    /// Band used for alignment, m.
    pub band: (f64, f64),
    /// Overlap required, m.
    pub min_overlap: f64,
    /// Ends of each band-passed profile left out (the filter rings there), m.
    pub trim: f64,
}

impl Default for AlignOptions {
    fn default() -> Self {
        Self {
            max_offset: 10.0,
            max_scale_error: 0.02,
            band: BAND,
            min_overlap: 30.0,
            trim: 5.0,
        }
    }
}

/// Linear interpolation of the uniform series `y` (x0, dx) at `x`, and its slope.
pub(crate) fn sample(y: &[f64], x0: f64, dx: f64, x: f64) -> Option<(f64, f64)> {
    let u = (x - x0) / dx;
    if !(u >= 0.0 && u <= (y.len() - 1) as f64) {
        return None;
    }
    let i = (u.floor() as usize).min(y.len() - 2);
    let s = u - i as f64;
    let value = y[i] + s * (y[i + 1] - y[i]);
    // The slope from central differences of the neighbours, interpolated:
    // continuous across grid points, which Gauss–Newton needs.
    let d = |j: usize| {
        let (a, b) = (j.saturating_sub(1), (j + 1).min(y.len() - 1));
        (y[b] - y[a]) / ((b - a) as f64 * dx)
    };
    Some((value, d(i) + s * (d(i + 1) - d(i))))
}

/// A uniform series as the alignment uses it: raw and band-passed.
struct Series<'a> {
    x0: f64,
    dx: f64,
    raw: &'a [f64],
    band: &'a [f64],
}

impl Series<'_> {
    fn end(&self) -> f64 {
        self.x0 + (self.raw.len() - 1) as f64 * self.dx
    }
}

/// Indices of a pass's samples, every `n`-th of a range.
type Samples = std::iter::StepBy<std::ops::Range<usize>>;
/// Best (correlation, offset) of some samples within a reach of an offset
/// with an overlap of at least so much: (samples, around, reach, need).
type Search<'a> = dyn Fn(Samples, f64, f64, f64) -> Option<(f64, f64)> + 'a;

/// Length of the windows the coarse stage correlates one by one on a
/// pass longer than [`COARSE_WINDOWS_FROM`], m: over a 5 km pass a scale
/// error of 0.5 % drifts 25 m end to end, and no one offset fits it.
const COARSE_WINDOW: f64 = 200.0;
/// Passes longer than this take the coarse stage in windows, m.
const COARSE_WINDOWS_FROM: f64 = 600.0;

/// The coarse alignment (offset, scale) of the pass's samples `inner`
/// (at x0 + k dx), `search` giving the best (correlation, offset) of a
/// range of samples near an offset. A short pass: one offset at scale 1
/// within ±max_offset. A long one: windows from its start on, each
/// searched near the offset of the last one placed with confidence, then a
/// line through the windows' offsets (the better correlated half of them):
/// its slope is the scale.
fn coarse(
    inner: &std::ops::Range<usize>,
    x0: f64,
    dx: f64,
    o: &AlignOptions,
    search: &Search,
) -> Option<(f64, f64)> {
    let length = inner.len() as f64 * dx;
    if length <= COARSE_WINDOWS_FROM {
        return search(inner.clone().step_by(1), 0.0, o.max_offset, o.min_overlap)
            .map(|(_, x)| (x, 1.0));
    }
    let per = (COARSE_WINDOW / dx).round() as usize;
    let count = inner.len() / per;
    // Every 10 cm is enough to place a window (the band's shortest wave
    // is 1 m); the fine stage uses every sample.
    let stride = ((0.1 / dx).round() as usize).max(1);
    let window = |j: usize| (inner.start + j * per..inner.start + (j + 1) * per).step_by(stride);
    let centre_of = |j: usize| x0 + (inner.start as f64 + (j as f64 + 0.5) * per as f64) * dx;
    // From the pass's first window, where its positions are nearest to
    // wherever its odometer was zeroed (within ±max_offset of them, plus
    // the scale's drift from x = 0), then on window by window, each near
    // what the last well-placed one found: the drift between neighbours is
    // at most a window times max_scale_error.
    let reach = COARSE_WINDOW * o.max_scale_error + 1.0;
    // (window centre, its offset, its correlation)
    let mut found: Vec<(f64, f64, f64)> = Vec::new();
    // The last window placed with confidence: a poorly correlated one (a
    // flat stretch) guides no neighbour.
    let mut last = None;
    for j in 0..count {
        let near = match last {
            None => {
                let start_reach = o.max_offset + o.max_scale_error * centre_of(j).abs();
                search(window(j), 0.0, start_reach, 0.5 * COARSE_WINDOW)
            }
            Some(x) => search(window(j), x, reach, 0.5 * COARSE_WINDOW),
        };
        if let Some((c, x)) = near {
            found.push((centre_of(j), x, c));
            if c >= 0.5 {
                last = Some(x);
            }
        }
    }
    let x = found.first()?.1;
    // The better correlated half (flat stretches correlate poorly and
    // place a window anywhere), at least two.
    let mut by_c: Vec<f64> = found.iter().map(|f| f.2).collect();
    by_c.sort_by(|a, b| b.total_cmp(a));
    let cut = by_c[(by_c.len() / 2).min(by_c.len() - 1)];
    let kept: Vec<&(f64, f64, f64)> = found.iter().filter(|f| f.2 >= cut).collect();
    if kept.len() < 2 {
        return Some((x, 1.0));
    }
    // offset(x) = ō + b (x − x̄) and x_ref = x + offset(x): the scale is
    // 1 + b, the offset at x = 0 is ō − b x̄.
    let n = kept.len() as f64;
    let xm = kept.iter().map(|f| f.0).sum::<f64>() / n;
    let om = kept.iter().map(|f| f.1).sum::<f64>() / n;
    let sxx: f64 = kept.iter().map(|f| (f.0 - xm).powi(2)).sum();
    let sxo: f64 = kept.iter().map(|f| (f.0 - xm) * (f.1 - om)).sum();
    let b = sxo / sxx;
    Some((om - b * xm, 1.0 + b))
}

/// Aligns `pass` (index `index`, for errors) to `reference`.
fn align_series(
    index: usize,
    reference: &Series,
    pass: &Series,
    o: &AlignOptions,
) -> Result<Alignment, SurveyError> {
    let fail = |message: String| SurveyError::Alignment {
        pass: index,
        message,
    };
    let (r_lo, r_hi) = (reference.x0 + o.trim, reference.end() - o.trim);
    // Coarse: offsets on the reference grid at scale 1, by the normalised
    // correlation of the band-passed profiles (ends trimmed: they ring).
    let trim = (o.trim / pass.dx).round() as usize;
    if pass.raw.len() <= 2 * trim + 4 {
        return Err(fail(format!("shorter than twice the {} m trim", o.trim)));
    }
    // The normalised correlation of the pass's samples `ks` with the
    // reference at `x_ref = offset + x`, and the length it covered.
    let correlate = |ks: Samples, offset: f64| -> (f64, f64) {
        let (mut pr, mut pp, mut rr) = (0.0, 0.0, 0.0);
        // The first and last samples that met the reference.
        let mut met: Option<(usize, usize)> = None;
        for k in ks {
            let xr = offset + pass.x0 + k as f64 * pass.dx;
            if xr < r_lo || xr > r_hi {
                continue;
            }
            if let Some((w, _)) = sample(reference.band, reference.x0, reference.dx, xr) {
                let v = pass.band[k];
                pr += v * w;
                pp += v * v;
                rr += w * w;
                met = Some(met.map_or((k, k), |(first, _)| (first, k)));
            }
        }
        let c = if pp > 0.0 && rr > 0.0 {
            pr / (pp * rr).sqrt()
        } else {
            0.0
        };
        let covered = met.map_or(0, |(first, last)| last - first + 1);
        (c, covered as f64 * pass.dx)
    };
    // The best offset for samples `ks` within ±`reach` of `around`, on
    // the reference grid: (correlation, offset), None without the overlap.
    let search = |ks: Samples, around: f64, reach: f64, need: f64| {
        let steps = (reach / reference.dx).ceil() as i64;
        let base = (around / reference.dx).round() as i64;
        let mut best: Option<(f64, f64)> = None;
        for k in base - steps..=base + steps {
            let offset = k as f64 * reference.dx;
            let (c, overlap) = correlate(ks.clone(), offset);
            if overlap >= need && best.is_none_or(|b| c > b.0) {
                best = Some((c, offset));
            }
        }
        best
    };
    let inner = trim..pass.raw.len() - trim;
    let pivot = 0.5 * (pass.x0 + pass.end());
    let Some((offset0, scale0)) = coarse(&inner, pass.x0, pass.dx, o, &search) else {
        return Err(fail(format!(
            "overlaps the reference by less than {} m within ±{} m",
            o.min_overlap, o.max_offset
        )));
    };
    // Fine: Gauss–Newton on (centre, scale) for the band-passed difference
    // of the pass and the mapped raw reference. Filtering the difference,
    // not each profile on its own record, leaves the two records' different
    // end effects out of the misfit. The pass's centre is the pivot, so the
    // two parameters are nearly uncorrelated.
    let coarse_centre = offset0 + scale0 * pivot;
    let (mut centre, mut scale) = (coarse_centre, scale0);
    let mut fit = None;
    for _ in 0..50 {
        let (mut xs, mut d, mut g, mut h) = (vec![], vec![], vec![], vec![]);
        for (k, v) in pass.raw.iter().enumerate() {
            let x = pass.x0 + k as f64 * pass.dx;
            let xr = centre + scale * (x - pivot);
            if let Some((w, slope)) = sample(reference.raw, reference.x0, reference.dx, xr) {
                xs.push(x);
                d.push(v - w);
                g.push(slope);
                h.push(slope * (x - pivot));
            }
        }
        if (d.len() as f64) * pass.dx < o.min_overlap + 2.0 * o.trim {
            return Err(fail(format!(
                "overlaps the reference by {:.1} m, less than {} m",
                d.len() as f64 * pass.dx,
                o.min_overlap
            )));
        }
        // A cubic off the difference (and, the same linear map, off the
        // Jacobian's columns) before the band: each pass carries its own
        // vertical curve (a constant sensor bias is one), and the mirror's
        // kink at the ends leaks the difference of two into the band, where
        // the offset and scale absorbed it: four rides of a real road were
        // off by 3e-5 to 8e-5 in scale and up to 2.8 cm in offset, fused
        // 0.43 % against 0.40 % for one alone; with it 7.5e-6, 2 mm, 0.20 %.
        let e = band_pass(&remove_polynomial(&d, 3), pass.dx, o.band.0, o.band.1)?;
        let j1 = band_pass(&remove_polynomial(&g, 3), pass.dx, o.band.0, o.band.1)?;
        let j2 = band_pass(&remove_polynomial(&h, 3), pass.dx, o.band.0, o.band.1)?;
        let inner = trim..d.len() - trim;
        let dot = |a: &[f64], b: &[f64]| -> f64 { inner.clone().map(|k| a[k] * b[k]).sum() };
        let (a11, a12, a22) = (dot(&j1, &j1), dot(&j1, &j2), dot(&j2, &j2));
        let (b1, b2) = (dot(&j1, &e), dot(&j2, &e));
        let det = a11 * a22 - a12 * a12;
        // NaN too: a flat pass.
        if det.is_nan() || det <= 0.0 {
            return Err(fail("the profiles carry no slope to align on".into()));
        }
        let dc = (a22 * b1 - a12 * b2) / det;
        let ds = (a11 * b2 - a12 * b1) / det;
        // A step of more than half a metre is a jump towards another peak: damp it.
        let damp = (0.5 / dc.abs().max(50.0 * ds.abs())).min(1.0);
        centre += damp * dc;
        scale += damp * ds;
        let overlap = (inner.len() as f64) * pass.dx;
        fit = Some((e, inner, overlap));
        if dc.abs() < 1e-7 && ds.abs() < 1e-10 {
            break;
        }
    }
    let offset = centre - scale * pivot;
    // Compared at the pivot: far along a line the offset at x = 0 moves
    // with the scale, the centre does not.
    let moved = centre - coarse_centre;
    if !((scale - 1.0).abs() <= o.max_scale_error && moved.abs() <= 1.0) {
        return Err(fail(format!(
            "no consistent fit (scale {scale:.5}; the fit moved {moved:.3} m from the correlation's offset {:.3} m)",
            coarse_centre - pivot
        )));
    }
    let (e, inner, overlap) = fit.expect("at least one iteration");
    // How much of the pass's band content the reference explains.
    let band_pass_rms: f64 = inner.clone().map(|k| pass.band[k].powi(2)).sum::<f64>();
    let misfit: f64 = inner.map(|k| e[k].powi(2)).sum::<f64>();
    let correlation = if band_pass_rms > 0.0 {
        (1.0 - misfit / band_pass_rms).max(-1.0)
    } else {
        0.0
    };
    Ok(Alignment {
        offset,
        scale,
        correlation,
        overlap,
    })
}

/// Aligns `pass` to `reference`: `x_ref = offset + scale · x_pass`, where
/// both are given in their own recorded positions.
pub fn align(
    reference: &GridProfile,
    pass: &GridProfile,
    o: &AlignOptions,
) -> Result<Alignment, SurveyError> {
    check_options(o)?;
    reference.check(0)?;
    pass.check(1)?;
    let r = band_pass(&reference.y, reference.dx, o.band.0, o.band.1)?;
    let p = band_pass(&pass.y, pass.dx, o.band.0, o.band.1)?;
    align_series(1, &series(reference, &r), &series(pass, &p), o)
}

fn series<'a>(p: &'a GridProfile, band: &'a [f64]) -> Series<'a> {
    Series {
        x0: p.x0,
        dx: p.dx,
        raw: &p.y,
        band,
    }
}

fn check_options(o: &AlignOptions) -> Result<(), SurveyError> {
    let ok = |v: f64| v.is_finite() && v >= 0.0;
    if !(ok(o.max_offset)
        && ok(o.max_scale_error)
        && o.max_scale_error < 0.5
        && ok(o.min_overlap)
        && ok(o.trim))
    {
        return Err(SurveyError::Options(format!("bad alignment options {o:?}")));
    }
    Ok(())
}

/// The fused profile on the reference frame's grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Fused {
    /// Positions, m (the first pass's frame).
    pub x: Vec<f64>,
    /// Profile, m.
    pub y: Vec<f64>,
    /// Its standard deviation, m: 1/√Σ(1/σᵢ²) over the passes there.
    pub y_std: Vec<f64>,
    /// How many passes cover each point.
    pub passes: Vec<usize>,
    /// Standard error of the fused profile in the alignment band, m, from
    /// the passes' own scatter about it: √(Σ r²/(n(n − 1))) of the passes'
    /// band-passed residuals r (NaN where fewer than 2 passes cover).
    pub spread: Vec<f64>,
}

/// A survey: each pass's alignment and the fused profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    /// Per pass, onto the fused profile's frame (the first pass's).
    pub alignments: Vec<Alignment>,
    /// Per pass, the level (and, over a long overlap, grade and vertical
    /// curve) subtracted before fusing.
    pub levels: Vec<Curve>,
    /// The fused profile.
    pub fused: Fused,
}

/// Aligns every pass to the first, fuses them, aligns them again to the
/// fused profile and fuses again. All passes must share one grid step.
pub fn survey(passes: &[GridProfile], o: &AlignOptions) -> Result<Survey, SurveyError> {
    check_options(o)?;
    if passes.len() < 2 {
        return Err(SurveyError::Options(format!(
            "a survey needs at least 2 passes, got {}",
            passes.len()
        )));
    }
    for (i, p) in passes.iter().enumerate() {
        p.check(i)?;
        if ((p.dx - passes[0].dx) / passes[0].dx).abs() > 1e-9 {
            return Err(SurveyError::Profile {
                pass: i,
                message: format!(
                    "grid step {} m differs from the first pass's {} m",
                    p.dx, passes[0].dx
                ),
            });
        }
    }
    let dx = passes[0].dx;
    let band: Vec<Vec<f64>> = passes
        .iter()
        .map(|p| band_pass(&p.y, dx, o.band.0, o.band.1))
        .collect::<Result<_, _>>()?;
    let identity = Alignment {
        offset: 0.0,
        scale: 1.0,
        correlation: 1.0,
        overlap: passes[0].end() - passes[0].x0,
    };
    let mut alignments = vec![identity];
    for (i, p) in passes.iter().enumerate().skip(1) {
        alignments.push(align_series(
            i,
            &series(&passes[0], &band[0]),
            &series(p, &band[i]),
            o,
        )?);
    }
    let (first, _) = fuse(passes, &alignments, &passes[0])?;
    let level_reference = GridProfile {
        x0: first.x[0],
        dx,
        y: first.y,
        y_std: None,
    };
    let reference_band = band_pass(&level_reference.y, dx, o.band.0, o.band.1)?;
    let reference = series(&level_reference, &reference_band);
    let alignments = passes
        .iter()
        .enumerate()
        .map(|(i, p)| align_series(i, &reference, &series(p, &band[i]), o))
        .collect::<Result<Vec<_>, _>>()?;
    let (mut fused, levels) = fuse(passes, &alignments, &level_reference)?;
    fused.spread = spread(passes, &alignments, &levels, &fused, o.band)?;
    Ok(Survey {
        alignments,
        levels,
        fused,
    })
}

/// What a pass's estimate differs from the reference by outside the band:
/// its level and, over a long overlap, its grade and vertical curve (a
/// constant sensor bias is exactly a parabola of profile): c₀ + c₁ s + c₂ s²
/// in s = (x − mid) / half, fitted by least squares over the overlap. A
/// grade is fitted over an overlap of [`CURVE_FROM`] / 2 or more, a curve
/// over [`CURVE_FROM`] or more: over less it would take the band's longest
/// waves with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve {
    /// Middle of the overlap, m.
    pub mid: f64,
    /// Half its length, m.
    pub half: f64,
    /// c₀, c₁, c₂, m.
    pub c: [f64; 3],
}

/// The overlap over which [`Curve`] fits a vertical curve, m.
pub const CURVE_FROM: f64 = 200.0;

impl Curve {
    fn fit(d: &[(f64, f64)]) -> Curve {
        let none = Curve {
            mid: 0.0,
            half: 1.0,
            c: [0.0; 3],
        };
        if d.is_empty() {
            return none;
        }
        let (lo, hi) = (d[0].0, d[d.len() - 1].0);
        let (mid, half) = (0.5 * (lo + hi), (0.5 * (hi - lo)).max(1e-9));
        let terms = match hi - lo {
            l if l >= CURVE_FROM && d.len() >= 3 => 3,
            l if l >= 0.5 * CURVE_FROM && d.len() >= 2 => 2,
            _ => 1,
        };
        let mut m = nalgebra::Matrix3::<f64>::zeros();
        let mut r = nalgebra::Vector3::<f64>::zeros();
        for &(g, v) in d {
            let s = (g - mid) / half;
            let p = nalgebra::Vector3::new(1.0, s, s * s);
            for i in 0..terms {
                for j in 0..terms {
                    m[(i, j)] += p[i] * p[j];
                }
                r[i] += p[i] * v;
            }
        }
        for i in terms..3 {
            m[(i, i)] = 1.0;
        }
        let c = m.lu().solve(&r).unwrap_or_else(nalgebra::Vector3::zeros);
        Curve {
            mid,
            half,
            c: [c[0], c[1], c[2]],
        }
    }

    /// The curve at `x`, m.
    pub fn at(&self, x: f64) -> f64 {
        let s = (x - self.mid) / self.half;
        self.c[0] + s * (self.c[1] + s * self.c[2])
    }
}

/// The weighted mean of the aligned passes on a grid of their common step
/// covering all of them; each pass's [`Curve`] off `level` first removed.
/// Returns the fused profile and the curves subtracted.
fn fuse(
    passes: &[GridProfile],
    alignments: &[Alignment],
    level: &GridProfile,
) -> Result<(Fused, Vec<Curve>), SurveyError> {
    let dx = passes[0].dx;
    let mapped = |p: &GridProfile, a: &Alignment| {
        let ends = [a.offset + a.scale * p.x0, a.offset + a.scale * p.end()];
        (ends[0].min(ends[1]), ends[0].max(ends[1]))
    };
    let (lo, hi) = passes
        .iter()
        .zip(alignments)
        .map(|(p, a)| mapped(p, a))
        .fold((f64::MAX, f64::MIN), |(l, h), (a, b)| (l.min(a), h.max(b)));
    let first = (lo / dx - 1e-9).ceil() as i64;
    let last = (hi / dx + 1e-9).floor() as i64;
    let x: Vec<f64> = (first..=last).map(|i| i as f64 * dx).collect();
    let at = |p: &GridProfile, a: &Alignment, g: f64| -> Option<(f64, f64)> {
        let xp = (g - a.offset) / a.scale;
        let (y, _) = sample(&p.y, p.x0, p.dx, xp)?;
        let s = match &p.y_std {
            Some(s) => sample(s, p.x0, p.dx, xp)?.0,
            None => 1.0,
        };
        Some((y, s))
    };
    let levels: Vec<Curve> = passes
        .iter()
        .zip(alignments)
        .map(|(p, a)| {
            let d: Vec<(f64, f64)> = x
                .iter()
                .filter_map(
                    |&g| match (at(p, a, g), sample(&level.y, level.x0, level.dx, g)) {
                        (Some((y, _)), Some((r, _))) => Some((g, y - r)),
                        _ => None,
                    },
                )
                .collect();
            Curve::fit(&d)
        })
        .collect();
    let mut fused = Fused {
        x: Vec::with_capacity(x.len()),
        y: Vec::with_capacity(x.len()),
        y_std: Vec::with_capacity(x.len()),
        passes: Vec::with_capacity(x.len()),
        spread: Vec::new(),
    };
    for &g in &x {
        let (mut wy, mut w, mut n) = (0.0, 0.0, 0);
        for ((p, a), l) in passes.iter().zip(alignments).zip(&levels) {
            if let Some((y, s)) = at(p, a, g) {
                wy += (y - l.at(g)) / (s * s);
                w += 1.0 / (s * s);
                n += 1;
            }
        }
        if n > 0 {
            fused.x.push(g);
            fused.y.push(wy / w);
            fused
                .y_std
                .push(if passes.iter().all(|p| p.y_std.is_some()) {
                    1.0 / w.sqrt()
                } else {
                    f64::NAN
                });
            fused.passes.push(n);
        }
    }
    if fused.x.len() < 4 {
        return Err(SurveyError::Options(
            "the passes cover no common grid".into(),
        ));
    }
    Ok((fused, levels))
}

/// The fused profile's standard error from the passes' scatter: each
/// pass's residual about the fused profile over the stretch it covers,
/// band-passed (its level and slowest drift are its own, not noise the
/// fused mean carries), squared and summed per point.
fn spread(
    passes: &[GridProfile],
    alignments: &[Alignment],
    levels: &[Curve],
    fused: &Fused,
    band: (f64, f64),
) -> Result<Vec<f64>, SurveyError> {
    let n = fused.x.len();
    let dx = passes[0].dx;
    let (mut squares, mut count) = (vec![0.0; n], vec![0usize; n]);
    for ((p, a), l) in passes.iter().zip(alignments).zip(levels) {
        let on: Vec<(usize, f64)> = (0..n)
            .filter_map(|k| {
                let xp = (fused.x[k] - a.offset) / a.scale;
                sample(&p.y, p.x0, p.dx, xp).map(|(y, _)| (k, y - l.at(fused.x[k]) - fused.y[k]))
            })
            .collect();
        if on.len() < 4 {
            continue;
        }
        let r: Vec<f64> = on.iter().map(|v| v.1).collect();
        for ((k, _), rb) in on.iter().zip(band_pass(&r, dx, band.0, band.1)?) {
            squares[*k] += rb * rb;
            count[*k] += 1;
        }
    }
    Ok(squares
        .iter()
        .zip(&count)
        .map(|(ss, &c)| {
            if c >= 2 {
                (ss / (c * (c - 1)) as f64).sqrt()
            } else {
                f64::NAN
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::road::RoadSpec;

    fn road() -> crate::profile::road::Profile {
        RoadSpec {
            length: 200.0,
            seed: 5,
            ..RoadSpec::default()
        }
        .generate()
        .unwrap()
    }

    /// The road seen by a pass whose odometer says x where the truth is
    /// `offset + scale · x`, from true position `from` over `length` m.
    fn seen(offset: f64, scale: f64, from: f64, length: f64) -> GridProfile {
        seen_on(&road(), offset, scale, from, length)
    }

    /// [`seen`] on `road`.
    fn seen_on(
        road: &crate::profile::road::Profile,
        offset: f64,
        scale: f64,
        from: f64,
        length: f64,
    ) -> GridProfile {
        let dx = 0.02;
        let x0 = ((from - offset) / scale / dx).round() * dx;
        let n = (length / scale / dx) as usize;
        GridProfile {
            x0,
            dx,
            y: (0..n)
                .map(|i| {
                    road.elevation(offset + scale * (x0 + i as f64 * dx))
                        .unwrap()
                })
                .collect(),
            y_std: None,
        }
    }

    #[test]
    fn passes_of_kilometres_with_drifting_odometers_are_aligned() {
        // 5 km passes whose odometers drift up to 25 m end to end: one
        // offset at scale 1 fits none of them.
        let road = crate::profile::road::wiener_road(9, 8e-6, 0.02, 5600.0).unwrap();
        let seen = |offset, scale, from, length| seen_on(&road, offset, scale, from, length);
        let reference = seen(0.0, 1.0, 10.0, 5500.0);
        let mut worst: (f64, f64) = (0.0, 0.0);
        for (offset, scale) in [(4.0, 1.005), (-7.0, 0.995), (2.5, 1.0)] {
            let pass = seen(offset, scale, 300.0, 5000.0);
            let a = align(&reference, &pass, &AlignOptions::default()).unwrap();
            worst.0 = worst.0.max((a.offset - offset).abs());
            worst.1 = worst.1.max((a.scale - scale).abs());
        }
        eprintln!(
            "5 km passes: offsets within {:.1e} m, scales within {:.1e}",
            worst.0, worst.1
        );
        // Measured 4.5e-12 m and 1.3e-15 (the profile is linear between
        // its points, as the alignment interpolates it): within the fine
        // stage's stopping steps, 1e-7 m and 1e-10.
        assert!(worst.0 < 1e-7 && worst.1 < 1e-10, "{worst:?}");
    }

    #[test]
    fn offsets_and_scales_are_recovered_on_exact_profiles() {
        let reference = seen(0.0, 1.0, 20.0, 150.0);
        let mut worst: (f64, f64) = (0.0, 0.0);
        for (offset, scale) in [(3.7, 1.004), (-6.2, 0.995), (0.4, 1.0), (8.9, 1.0049)] {
            let pass = seen(offset, scale, 30.0, 120.0);
            let a = align(&reference, &pass, &AlignOptions::default()).unwrap();
            worst = (
                worst.0.max((a.offset - offset).abs()),
                worst.1.max((a.scale - scale).abs()),
            );
            assert!(a.correlation > 0.99, "{a:?}");
        }
        eprintln!(
            "exact profiles: offset within {:.1e} m, scale within {:.1e}",
            worst.0, worst.1
        );
        measured::record("survey_exact_offset", measured::sci(worst.0, 2));
        measured::record("survey_exact_scale", measured::sci(worst.1, 2));
        // Measured 6.9e-6 m and 1.1e-7.
        assert!(worst.0 < 1.5e-5 && worst.1 < 2.5e-7, "{worst:?}");
    }

    #[test]
    fn passes_far_along_a_line_align_too() {
        // Recorded positions near 2 km: the reference reads true + 2000 m,
        // the pass's odometer runs 0.4 % fast from there.
        let reference = seen(-2000.0, 1.0, 20.0, 150.0);
        let (offset, scale) = (-2000.0 * 1.004 + 3.7, 1.004);
        let pass = seen(offset, scale, 30.0, 120.0);
        let a = align(&reference, &pass, &AlignOptions::default()).unwrap();
        let expected = offset + 2000.0;
        assert!(
            (a.offset - expected).abs() < 1e-3 && (a.scale - scale).abs() < 2.5e-7,
            "{a:?} against {expected}"
        );
    }

    #[test]
    fn a_pass_off_the_reference_is_refused() {
        let reference = seen(0.0, 1.0, 20.0, 60.0);
        let far = seen(0.0, 1.0, 130.0, 60.0);
        let e = align(&reference, &far, &AlignOptions::default()).unwrap_err();
        assert!(matches!(e, SurveyError::Alignment { .. }), "{e}");
        let bad = GridProfile {
            y: vec![f64::NAN; 10],
            ..reference.clone()
        };
        assert!(matches!(
            survey(&[reference, bad], &AlignOptions::default()),
            Err(SurveyError::Profile { pass: 1, .. })
        ));
    }

    #[test]
    fn fusing_copies_of_one_profile_gives_it_back() {
        let passes = [
            seen(0.0, 1.0, 20.0, 150.0),
            seen(2.5, 1.003, 20.0, 150.0),
            seen(-4.0, 0.997, 25.0, 140.0),
        ];
        let s = survey(&passes, &AlignOptions::default()).unwrap();
        let road = road();
        let worst = s
            .fused
            .x
            .iter()
            .zip(&s.fused.y)
            .filter(|(x, _)| **x > 30.0 && **x < 160.0)
            .map(|(x, y)| (y - road.elevation(*x).unwrap()).abs())
            .fold(0.0, f64::max);
        eprintln!("fused copies: worst {worst:.2e} m");
        // Measured 3.8e-6 m: linear interpolation between the grids.
        assert!(worst < 8e-6, "{worst:e}");
        assert_eq!(s.fused.passes.iter().max(), Some(&3));
    }
}
