//! A recorded ride of any length in memory that does not grow with it: a
//! file of more than [`SECTION_ROWS`] samples is read a section at a time
//! (overlapping by [`MARGIN_SECONDS`] on each side), each section estimated
//! as a pass of its own ([`estimate`]), and the profile handed on in blocks
//! as the sections finish. A shorter file is one pass, as [`estimate`]
//! gives it.
//!
//! What joins the sections: one noise level for the whole ride (the
//! median of its second differences, from a first reading of the file), the
//! positions carried from section to section, each section's profile
//! moved by the level and grade (the two things no accelerometer sees)
//! that fit the one before it over the middle of their overlap, and a
//! linear cross-fade there; no boundary's overlap where the vehicle stood
//! (fitted there, the grade would be lost). The high-passed profile
//! (`y_hp`) and the band are computed in blocks of the joined profile, with
//! [`FILTER_CONTEXT`] of it on each side. Each section's smoother finds its
//! own sensor biases; the ride's are their inverse-variance mean (with
//! y_std; without, their mean weighted by each section's stretch).
//!
//! The direct methods are not cut (a restart from rest is a transient
//! they never lose): a ride through them is one pass, whatever its length.

use std::io::BufRead;
use std::path::Path;

use driveby_core::estimate::kalman::{BiasFound, BiasUncertainty, Start};
use driveby_core::signal::band::{band_pass, observable, remove_polynomial, BAND, OBSERVABLE_CUT};
use serde::Serialize;

use driveby_core::vehicle::description::Description;

use crate::estimate::{
    estimate, EstimateOptions, EstimateSummary, Estimated, Method, Source, Surface,
};
use crate::progress::Progress;
use crate::recorded::{pass_of, read_pass, Pass, Stop};
use crate::table::Table;
use crate::Error;

/// The most samples estimated at once: a ride longer than this is cut into
/// sections of at most this many (margins included). 28 672 samples (29 s
/// at 1 kHz) keep the peak of a ride of any length within 1.2x of a 0.6 km
/// pass's at 20 m/s (`scripts/bench.sh`: 21 / 23 / 25 MB at 0.6 / 5 / 50 km).
pub const SECTION_ROWS: usize = 7 << 12;

/// The overlap of neighbouring sections on each side of their boundary, s:
/// the entry of the later one (its first 2 s decide it) and the end of the
/// earlier one's smoother (where it has the least data) both lie outside
/// the middle half of the overlap, where the two are fitted and faded.
pub const MARGIN_SECONDS: f64 = 3.0;

/// The joined profile on each side of a block when its `y_hp` and band
/// are computed, m: the high-pass's edge effect reaches over half its
/// longest wave ([`OBSERVABLE_CUT`]); the band filter's over less.
pub const FILTER_CONTEXT: f64 = 1.5 * OBSERVABLE_CUT;

/// The least travel of a section with a profile of its own, in grid
/// steps: less is a section the vehicle stood through.
const MIN_TRAVEL_GRIDS: f64 = 16.0;

/// A stretch of the estimated profile, in order along the line: what a
/// writer of the profile takes as the sections finish.
#[derive(Debug, Clone, Default)]
pub struct Block {
    /// Grid, m.
    pub x: Vec<f64>,
    /// Profile, m.
    pub y: Vec<f64>,
    /// Its standard deviation, m (with y_std).
    pub y_std: Option<Vec<f64>>,
    /// The rear axle's profile where it passed (per-axle estimators).
    pub y_2: Option<Vec<Option<f64>>>,
    /// The profile's observable part ([`observable`] below
    /// [`OBSERVABLE_CUT`]): the CSV's `y_hp`.
    pub y_hp: Vec<f64>,
    /// The profile in the 1–30 m band.
    pub band: Vec<f64>,
    /// The rear axle's observable part and band, where it passed.
    pub rear: Option<(Partial, Partial)>,
}

/// A series with a value only where the axle passed.
pub type Partial = Vec<Option<f64>>;

/// A section's rows: the stretch it stands for, [a, b), and its rows with
/// the margins, [s, e).
pub type SectionRows = ((usize, usize), (usize, usize));

/// One section of a ride cut into sections, in the summary.
#[derive(Debug, Clone, Serialize)]
pub struct Section {
    /// Its samples (file rows from 0, margins included).
    pub rows: (usize, usize),
    /// The stretch of the line whose profile it gave (between the
    /// cross-fades' middles), m.
    pub x_m: (f64, f64),
    /// Its smoother's entry prior as used.
    pub entry: Option<Start>,
    /// Its joint smoother's filter.
    pub joint_filter: Option<String>,
    /// The biases it found.
    pub bias_estimate: Option<(f64, f64)>,
    /// With their uncertainty (with y_std).
    pub bias_uncertainty: Option<BiasUncertainty>,
}

/// How a ride file is estimated: its rows, and whether it is cut.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Data rows.
    pub rows: usize,
    /// Samples of each section's own stretch (its margins besides), or
    /// None: the file is one pass.
    pub kept: Option<usize>,
    /// Rows of overlap on each side of a boundary.
    pub margin: usize,
    /// Where the vehicle stood (rows [from, to) that do not move on, a
    /// second or more): no overlap is put there.
    pub standing: Vec<(usize, usize)>,
    /// The rows whose position (or speed) has a value, when some have none
    /// (a GPS's fixes between the inertial samples).
    pub fixes: Option<usize>,
}

impl Plan {
    /// The sections' rows: the stretch each stands for, [a, b), and its
    /// rows with the margins, [s, e).
    pub fn sections(&self) -> Vec<SectionRows> {
        let Some(kept) = self.kept else {
            return vec![((0, self.rows), (0, self.rows))];
        };
        let n = self.rows;
        // As many sections as `kept` needs, their stretches about equal
        // (no short last one that smooths its margins for a few samples of
        // its own); a boundary whose overlap would meet a stop is moved back
        // to before it: joined where the vehicle stood, the sections could
        // only be fitted in level, not in grade, and the kink would show in
        // the band.
        let count = n.div_ceil(kept).max(1);
        let step = n.div_ceil(count);
        let mut bounds = vec![0];
        loop {
            let a = bounds[bounds.len() - 1];
            if a + step >= n || n - (a + step) < step / 4 {
                break;
            }
            let mut b = a + step;
            let hit = |b: usize| {
                self.standing
                    .iter()
                    .find(|&&(s, e)| s < b + self.margin && e + self.margin > b)
                    .copied()
            };
            if let Some((s, _)) = hit(b) {
                let before = s.saturating_sub(self.margin + 1);
                if before > a + step / 4 && hit(before).is_none() {
                    b = before;
                }
            }
            bounds.push(b);
        }
        bounds.push(n);
        bounds
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let s = a.saturating_sub(self.margin);
                let e = (b + self.margin).min(n);
                ((a, b), (s, e))
            })
            .collect()
    }
}

/// The plan for `path` estimated with `o`, sections of at most
/// `section_rows` samples.
pub fn plan(path: &Path, o: &EstimateOptions, section_rows: usize) -> Result<Plan, Error> {
    let mut lines = open(path)?;
    let mut rows = 0usize;
    let mut first_times = Vec::new();
    let mut time_col = None;
    // The place column (position wins over speed, as the reader has it),
    // and the run of rows that have not moved on.
    let mut place: Option<(usize, bool)> = None;
    let (mut last_x, mut still_from) = (f64::NAN, None::<usize>);
    let mut standing = Vec::new();
    let (mut known, mut blank) = (0usize, false);
    for line in lines.by_ref() {
        let (_, text) = line?;
        match time_col {
            None => {
                time_col = Some(header_index(&text, "time"));
                place = header_index(&text, "position")
                    .map(|c| (c, true))
                    .or_else(|| header_index(&text, "speed").map(|c| (c, false)));
            }
            Some(c) => {
                if first_times.len() < 1000 {
                    if let Some(t) = c.and_then(|c| field(&text, c)?.parse::<f64>().ok()) {
                        first_times.push(t);
                    }
                }
                // A blank (between GPS fixes) or a fault counts as moving:
                // the reader judges faults, this only places boundaries.
                let cell = place.and_then(|(c, _)| field(&text, c));
                blank |= cell.is_some_and(str::is_empty);
                known += usize::from(cell.is_some_and(|f| !f.is_empty()));
                let value = cell.and_then(|f| f.parse::<f64>().ok());
                let still = match (place, value) {
                    (Some((_, true)), Some(x)) => {
                        let s = x <= last_x;
                        last_x = x;
                        s
                    }
                    (Some((_, false)), Some(v)) => v < crate::recorded::STOP_SPEED,
                    _ => false,
                };
                match (still, still_from) {
                    (true, None) => still_from = Some(rows),
                    (false, Some(s)) => {
                        standing.push((s, rows));
                        still_from = None;
                    }
                    _ => {}
                }
                rows += 1;
            }
        }
    }
    if let Some(s) = still_from {
        standing.push((s, rows));
    }
    let direct = matches!(o.method, Method::Direct | Method::Damped);
    let dt = match first_times.as_slice() {
        [a, .., b] if b > a => (b - a) / (first_times.len() - 1) as f64,
        _ => 0.0,
    };
    // Rows within the overlap: the margin in time, at least 64 samples,
    // at most an eighth of a section.
    let margin = if dt > 0.0 {
        ((MARGIN_SECONDS / dt).ceil() as usize).clamp(64, section_rows / 8)
    } else {
        section_rows / 8
    };
    let kept = section_rows.saturating_sub(2 * margin).max(1);
    // Runs of a second or more (a car between two samples of a position
    // that did not change is not standing).
    let second = if dt > 0.0 { (1.0 / dt) as usize } else { 1000 };
    standing.retain(|&(s, e)| e - s >= second);
    Ok(Plan {
        rows,
        kept: (rows > section_rows && !direct).then_some(kept),
        margin,
        standing,
        fixes: blank.then_some(known),
    })
}

/// The lines of `path` that are not blank, with their line numbers.
fn open(path: &Path) -> Result<impl Iterator<Item = Result<(usize, String), Error>>, Error> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| Error::Input(format!("{name}: {e}")))?;
    Ok(std::io::BufReader::new(file)
        .lines()
        .enumerate()
        .map(move |(i, l)| {
            l.map(|l| (i + 1, l))
                .map_err(|e| Error::Input(format!("{name}: line {}: {e}", i + 1)))
        })
        .filter(|l| !matches!(l, Ok((_, t)) if t.trim().is_empty())))
}

/// The index of column `c` (lower case) in a header row.
fn header_index(header: &str, c: &str) -> Option<usize> {
    crate::table::columns_of(header).iter().position(|h| h == c)
}

/// Field `c` of a row, trimmed.
fn field(row: &str, c: usize) -> Option<&str> {
    row.split(',').nth(c).map(str::trim)
}

/// Reads the sections of a plan in order: each as its own pass.
struct Sections<'a, I> {
    lines: I,
    name: String,
    header: (usize, String),
    time_col: Option<usize>,
    x_start: f64,
    // The rows read for the section to come (the overlap with the one
    // before, then what is read for it), one after the other in `text`:
    // (global row, file line, byte range).
    text: String,
    rows: Vec<(usize, usize, std::ops::Range<usize>)>,
    next_row: usize,
    plan: &'a [SectionRows],
    index: usize,
    // The front axle's position at the start of the next section, carried
    // from the section before (a speed column integrates from it).
    carry: Option<(f64, f64)>,
}

/// A section read: its pass and the file's times at its boundaries.
struct Read {
    pass: Pass,
    rows: (usize, usize),
    // The times of rows a and b, where its own stretch begins and ends
    // (None at the ride's ends), s.
    stretch: (Option<f64>, Option<f64>),
    // The fade from the section before: the times of rows a ∓ margin/2.
    fade_in: Option<(f64, f64)>,
    // Where the fade into the next begins: the time of row b − margin/2.
    fade_out: Option<f64>,
}

impl<'a, I: Iterator<Item = Result<(usize, String), Error>>> Sections<'a, I> {
    fn new(
        path: &Path,
        mut lines: I,
        x_start: f64,
        plan: &'a [SectionRows],
    ) -> Result<Self, Error> {
        let name = path.display().to_string();
        let header = lines
            .next()
            .transpose()?
            .ok_or_else(|| Error::Input(format!("{name}: the file is empty")))?;
        Ok(Self {
            lines,
            name,
            time_col: header_index(&header.1, "time"),
            header,
            x_start,
            text: String::new(),
            rows: Vec::new(),
            next_row: 0,
            plan,
            index: 0,
            carry: None,
        })
    }

    /// The file's time at global row `r` (a row read and not dropped).
    fn time_at(&self, r: usize) -> Option<f64> {
        let c = self.time_col?;
        let first = self.rows.first()?.0;
        let (_, _, range) = self.rows.get(r.checked_sub(first)?)?;
        field(&self.text[range.clone()], c)?.parse().ok()
    }

    fn next(&mut self, margin: usize) -> Result<Option<Read>, Error> {
        let Some(&((a, b), (s, e))) = self.plan.get(self.index) else {
            return Ok(None);
        };
        while self.next_row < e {
            let Some((line, row)) = self.lines.next().transpose()? else {
                break;
            };
            let row = row.trim();
            let start = self.text.len();
            self.text.push_str(row);
            self.rows
                .push((self.next_row, line, start..self.text.len()));
            self.next_row += 1;
        }
        // A speed column integrates from where the section before put the
        // section's first sample.
        let x_start = match self.carry {
            Some((t, x)) if self.time_at(s) == Some(t) => x,
            _ => self.x_start,
        };
        let half = margin / 2;
        let first = self.index == 0;
        let last = self.index + 1 == self.plan.len();
        let fade_in = if first {
            None
        } else {
            self.time_at(a - half.min(a)).zip(self.time_at(a + half))
        };
        let fade_out = if last { None } else { self.time_at(b - half) };
        let stretch = (
            (!first).then(|| self.time_at(a)).flatten(),
            (!last).then(|| self.time_at(b)).flatten(),
        );
        // The overlap with the next section stays; the rest goes to the
        // table, and is dropped with it once read.
        let next_start = self
            .plan
            .get(self.index + 1)
            .map(|&(_, (s_next, _))| s_next);
        let carry_t = next_start.and_then(|r| self.time_at(r));
        let keep = next_start.map_or(self.rows.len(), |r| {
            self.rows.partition_point(|row| row.0 < r)
        });
        let offset = self.rows.get(keep).map_or(self.text.len(), |r| r.2.start);
        let next_text = self.text[offset..].to_string();
        let next_rows: Vec<(usize, usize, std::ops::Range<usize>)> = self.rows[keep..]
            .iter()
            .map(|(g, l, r)| (*g, *l, r.start - offset..r.end - offset))
            .collect();
        let rows: Vec<(usize, std::ops::Range<usize>)> =
            self.rows.drain(..).map(|(_, l, r)| (l, r)).collect();
        let table = Table::from_parts(
            &self.name,
            (self.header.0, &self.header.1),
            std::mem::replace(&mut self.text, next_text),
            rows,
        );
        self.rows = next_rows;
        let mut pass = pass_of(table, x_start)?;
        for g in &mut pass.timing.gaps {
            g.row += s;
        }
        if let Some(t) = carry_t {
            self.carry = Some((t, interpolate(&pass.t, &pass.x_front, t)));
        }
        self.index += 1;
        Ok(Some(Read {
            pass,
            rows: (s, e),
            stretch,
            fade_in,
            fade_out,
        }))
    }
}

/// Linear interpolation of (xs, ys) at x, held at the ends.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if n == 1 || x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let i = xs.partition_point(|&v| v <= x).clamp(1, n - 1);
    let s = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
    ys[i - 1] + s * (ys[i] - ys[i - 1])
}

/// The median of |values| from a histogram of their logarithms, to
/// half of [`Median::RESOLUTION`] relative: a second difference per sample
/// of a day's ride in 24 000 counts.
struct Median {
    counts: Vec<u32>,
    zeros: u64,
}

impl Median {
    const RESOLUTION: f64 = 2e-3;
    const SMALLEST: f64 = 1e-15;
    const DECADES: f64 = 21.0;

    fn new() -> Self {
        let bins = (Self::DECADES * std::f64::consts::LN_10 / Self::RESOLUTION).ceil() as usize;
        Self {
            counts: vec![0; bins],
            zeros: 0,
        }
    }

    fn add(&mut self, v: f64) {
        let v = v.abs();
        if v < Self::SMALLEST {
            self.zeros += 1;
            return;
        }
        let i = ((v / Self::SMALLEST).ln() / Self::RESOLUTION) as usize;
        let last = self.counts.len() - 1;
        self.counts[i.min(last)] += 1;
    }

    fn median(&self) -> f64 {
        let total = self.zeros + self.counts.iter().map(|&c| u64::from(c)).sum::<u64>();
        let mid = total / 2;
        let mut seen = self.zeros;
        if seen > mid {
            return 0.0;
        }
        for (i, &c) in self.counts.iter().enumerate() {
            seen += u64::from(c);
            if seen > mid {
                return Self::SMALLEST * ((i as f64 + 0.5) * Self::RESOLUTION).exp();
            }
        }
        0.0
    }
}

/// What the first reading of a cut ride finds: the whole ride's figures.
struct Ride {
    samples: usize,
    t: (f64, f64),
    x: (f64, f64),
    speed: (f64, f64),
    dt: f64,
    position_from_speed: bool,
    timing: crate::recorded::Timing,
    stops: Vec<Stop>,
    acc: Median,
    rate: Median,
}

/// The samples of `pass` within the times [from, to).
fn kept(pass: &Pass, from: Option<f64>, to: Option<f64>) -> std::ops::Range<usize> {
    let a = from.map_or(0, |t| pass.t.partition_point(|&v| v < t));
    let b = to.map_or(pass.t.len(), |t| pass.t.partition_point(|&v| v < t));
    a..b.max(a)
}

/// Estimates the ride in `path` by `plan` ([`plan`]), handing each block of
/// the profile to `sink` as it is done, in order along the line; returns
/// the summary (its `outputs` empty, for the writer to fill).
pub fn estimate_ride(
    path: &Path,
    x_start: f64,
    o: &EstimateOptions,
    plan: &Plan,
    sink: &mut dyn FnMut(Block) -> Result<(), Error>,
) -> Result<EstimateSummary, Error> {
    if plan.kept.is_none() {
        let pass = read_pass(path, x_start)?;
        let e = estimate(&pass, path, o)?;
        let block = whole_block(&e);
        let summary = e.summary;
        sink(block)?;
        return Ok(summary);
    }
    let sections = plan.sections();
    let ride = first_reading(path, x_start, plan, &sections)?;
    let noise = |given: Option<f64>, m: &Median, floor: f64| match given {
        Some(v) => (v, Source::Given),
        None => (
            (m.median() / 0.6745 / 6f64.sqrt()).max(floor),
            Source::EstimatedFromTheData,
        ),
    };
    let floor = driveby_core::estimate::kalman::RIGID_NOISE_FLOOR;
    let noise_acc = noise(o.noise_acc, &ride.acc, floor.0);
    let noise_rate = noise(o.noise_pitch_rate, &ride.rate, floor.1);
    let mut reader = Sections::new(path, open(path)?, x_start, &sections)?;
    let mut joiner = Joiner::new(o.grid, o.with_std);
    let mut filter = BlockFilter::new(o.grid);
    let mut bar = Progress::with_template(
        sections.len(),
        o.progress,
        "estimate",
        "{msg} [{bar:40}] {percent} % ({eta})",
    );
    let mut out = Vec::new();
    let mut index = 0;
    while let Some(read) = reader.next(plan.margin)? {
        let section_options = EstimateOptions {
            noise_acc: Some(noise_acc.0),
            noise_pitch_rate: Some(noise_rate.0),
            start: if index == 0 { o.start } else { Start::Detect },
            progress: false,
            ..*o
        };
        // A section the vehicle stood through has no profile of its own:
        // the next one joins on to the one before.
        let travel = read.pass.x_front[read.pass.x_front.len() - 1] - read.pass.x_front[0];
        if travel < MIN_TRAVEL_GRIDS * o.grid {
            index += 1;
            bar.set(index);
            continue;
        }
        let e = estimate(&read.pass, path, &section_options)?;
        let at = |t: f64| interpolate(&read.pass.t, &read.pass.x_front, t);
        let fade_in = read.fade_in.map(|(lo, hi)| (at(lo), at(hi)));
        let fade_out = read.fade_out.map(at);
        out.push(Section {
            rows: (read.rows.0, read.rows.1 - 1),
            x_m: (
                fade_in.map_or(e.x[0], |f| 0.5 * (f.0 + f.1)),
                read.stretch.1.map_or(e.x[e.x.len() - 1], at),
            ),
            entry: e.summary.entry,
            joint_filter: e.summary.joint_filter.clone(),
            bias_estimate: e.summary.bias_estimate,
            bias_uncertainty: e.summary.bias_uncertainty,
        });
        filter.push(joiner.add(e, fade_in, fade_out), sink)?;
        index += 1;
        bar.set(index);
    }
    bar.finish();
    if out.is_empty() {
        return Err(Error::Input(format!(
            "{}: the vehicle covers {:.3} m over the ride's {} samples: too little for a profile",
            path.display(),
            ride.x.1 - ride.x.0,
            ride.samples
        )));
    }
    filter.finish(sink)?;
    let (band_rms, grid_m) = filter.totals();
    let prior = (o.bias.acc_std, o.bias.pitch_rate_std);
    let summary = EstimateSummary {
        input: path.to_path_buf(),
        samples: ride.samples,
        dt_s: ride.dt,
        duration_s: ride.t.1 - ride.t.0,
        x_front_m: ride.x,
        position_from_speed: ride.position_from_speed,
        timing: ride.timing,
        stops: ride.stops,
        speed_min_max_mean: (
            ride.speed.0,
            ride.speed.1,
            (ride.x.1 - ride.x.0) / (ride.t.1 - ride.t.0),
        ),
        options: *o,
        noise_acc,
        noise_pitch_rate: noise_rate,
        bias_estimate: mean_bias(&out),
        bias_uncertainty: combined_uncertainty(&out, prior),
        joint_filter: one_or_each(out.iter().map(|s| s.joint_filter.clone())),
        entry: out.first().and_then(|s| s.entry),
        grid_m,
        band_rms_m: band_rms,
        y_std_note: crate::estimate::Y_STD_NOTE,
        high_pass_m: OBSERVABLE_CUT,
        sections: Some(out),
        vehicle: None,
        outputs: Vec::new(),
    };
    Ok(summary)
}

/// The ride in `path` in memory, whole or cut as [`plan`] decides with
/// [`SECTION_ROWS`], and its `y_hp`: what the wheel returns and a survey
/// fuses. A file of one pass gives [`estimate`]'s numbers exactly; a cut
/// one holds its profile (the grid's few numbers a point), not its samples
/// and the smoother's records. A coach's pass (`o.surface` coach) is the
/// described smoother's, whole, on `vehicle` (the coach's preset if None).
pub fn estimate_in_memory(
    path: &Path,
    x_start: f64,
    o: &EstimateOptions,
    vehicle: Option<&(String, Description)>,
) -> Result<(Estimated, Vec<f64>), Error> {
    if o.surface == Surface::Coach {
        let coach = ("coach".to_string(), Description::coach());
        let (name, d) = vehicle.unwrap_or(&coach);
        let e = crate::described::estimate_described(path, name, d, x_start, o)?;
        let y_hp = crate::estimate::observable_part(&e);
        return Ok((e, y_hp));
    }
    let plan = plan(path, o, SECTION_ROWS)?;
    if plan.kept.is_none() {
        let pass = read_pass(path, x_start)?;
        let e = estimate(&pass, path, o)?;
        let y_hp = crate::estimate::observable_part(&e);
        return Ok((e, y_hp));
    }
    let mut all = Block::default();
    let summary = estimate_ride(path, x_start, o, &plan, &mut |b| {
        all.x.extend(&b.x);
        all.y.extend(&b.y);
        all.y_hp.extend(&b.y_hp);
        if let Some(sd) = b.y_std {
            all.y_std.get_or_insert_with(Vec::new).extend(sd);
        }
        if let Some(y2) = b.y_2 {
            all.y_2.get_or_insert_with(Vec::new).extend(y2);
        }
        Ok(())
    })?;
    let e = Estimated {
        x: all.x,
        y: all.y,
        y_std: all.y_std,
        y_2: all.y_2,
        summary,
    };
    Ok((e, all.y_hp))
}

/// The whole ride read once, section by section: its extent, timing,
/// stops and the histograms of its second differences.
fn first_reading(
    path: &Path,
    x_start: f64,
    plan: &Plan,
    sections: &[SectionRows],
) -> Result<Ride, Error> {
    let mut reader = Sections::new(path, open(path)?, x_start, sections)?;
    let mut ride = Ride {
        samples: 0,
        t: (f64::NAN, f64::NAN),
        x: (f64::NAN, f64::NAN),
        speed: (f64::MAX, f64::MIN),
        dt: 0.0,
        position_from_speed: false,
        timing: Default::default(),
        stops: Vec::new(),
        acc: Median::new(),
        rate: Median::new(),
    };
    let mut steps = 0.0;
    while let Some(read) = reader.next(plan.margin)? {
        let p = &read.pass;
        let r = kept(p, read.stretch.0, read.stretch.1);
        if r.is_empty() {
            continue;
        }
        if ride.samples == 0 {
            ride.t.0 = p.t[r.start];
            ride.x.0 = p.x_front[r.start];
        }
        ride.t.1 = p.t[r.end - 1];
        ride.x.1 = p.x_front[r.end - 1];
        ride.samples += r.len();
        steps += p.dt * r.len() as f64;
        for &v in &p.speed[r.clone()] {
            ride.speed = (ride.speed.0.min(v), ride.speed.1.max(v));
        }
        // Second differences centred on the section's own samples.
        for k in r.start.max(1)..r.end.min(p.t.len() - 1) {
            ride.acc
                .add(p.acc_s[k + 1] - 2.0 * p.acc_s[k] + p.acc_s[k - 1]);
            ride.rate
                .add(p.pitch_rate[k + 1] - 2.0 * p.pitch_rate[k] + p.pitch_rate[k - 1]);
        }
        ride.position_from_speed = p.position_from_speed;
        let timing = &mut ride.timing;
        timing.resampled |= p.timing.resampled;
        timing.max_jitter = timing.max_jitter.max(p.timing.max_jitter);
        timing.gaps.extend(
            p.timing
                .gaps
                .iter()
                .filter(|g| read.stretch.0.is_none_or(|t| g.t_s >= t))
                .filter(|g| read.stretch.1.is_none_or(|t| g.t_s < t))
                .cloned(),
        );
        for s in p.stops() {
            merge_stop(&mut ride.stops, s);
        }
    }
    ride.dt = steps / ride.samples.max(1) as f64;
    ride.timing.fixes = plan.fixes;
    Ok(ride)
}

/// Adds a stop to `stops`, joined with one it overlaps (a stop seen by two
/// sections, or cut by their boundary).
fn merge_stop(stops: &mut Vec<Stop>, s: Stop) {
    let end = |s: &Stop| s.t_s + s.duration_s;
    if let Some(last) = stops.last_mut() {
        if s.t_s <= end(last) + 1e-9 {
            let e = end(last).max(end(&s));
            last.duration_s = e - last.t_s;
            return;
        }
    }
    stops.push(s);
}

/// The sections' biases, weighted by their stretch of line.
fn mean_bias(sections: &[Section]) -> Option<(f64, f64)> {
    let mut sum = (0.0, 0.0, 0.0);
    for s in sections {
        let w = s.x_m.1 - s.x_m.0;
        let b = s.bias_estimate?;
        sum = (sum.0 + w * b.0, sum.1 + w * b.1, sum.2 + w);
    }
    (sum.2 > 0.0).then(|| (sum.0 / sum.2, sum.1 / sum.2))
}

/// The sections' biases combined by inverse variance (each section's
/// error independent: its own noise and its own vertical curves).
fn combined_uncertainty(sections: &[Section], prior: (f64, f64)) -> Option<BiasUncertainty> {
    let found: Vec<BiasUncertainty> = sections
        .iter()
        .map(|s| s.bias_uncertainty)
        .collect::<Option<_>>()?;
    let combine = |pick: fn(&BiasUncertainty) -> BiasFound, prior: f64| {
        let all: Vec<BiasFound> = found.iter().map(pick).collect();
        let w: Vec<f64> = all.iter().map(|b| 1.0 / (b.std * b.std)).collect();
        let total: f64 = w.iter().sum();
        let mean = |f: fn(&BiasFound) -> f64| {
            all.iter().zip(&w).map(|(b, w)| w * f(b)).sum::<f64>() / total
        };
        let spread = |f: fn(&BiasFound) -> f64| {
            all.iter()
                .zip(&w)
                .map(|(b, w)| (w * f(b)).powi(2))
                .sum::<f64>()
                .sqrt()
                / total
        };
        let std = 1.0 / total.sqrt();
        BiasFound {
            value: mean(|b| b.value),
            smoother_std: spread(|b| b.smoother_std),
            curve_gain: spread(|b| b.curve_gain),
            std,
            separable: std <= prior / 10.0,
        }
    };
    Some(BiasUncertainty {
        acc: combine(|u| u.acc, prior.0),
        pitch_rate: combine(|u| u.pitch_rate, prior.1),
    })
}

/// The one value all give, or each section's joined by "; ".
fn one_or_each(values: impl Iterator<Item = Option<String>>) -> Option<String> {
    let mut all: Vec<String> = values.flatten().collect();
    all.dedup();
    match all.len() {
        0 => None,
        1 => all.pop(),
        _ => Some(all.join("; ")),
    }
}

/// A one-pass estimate as one block, its y_hp and band as the CSV and the
/// figure give them.
fn whole_block(e: &Estimated) -> Block {
    let dx = e.summary.options.grid;
    let band = band_pass(&e.y, dx, BAND.0, BAND.1).unwrap_or_else(|_| e.y.clone());
    let rear = e.y_2.as_ref().map(|y2| rear_filtered(y2, dx));
    Block {
        x: e.x.clone(),
        y: e.y.clone(),
        y_std: e.y_std.clone(),
        y_2: e.y_2.clone(),
        y_hp: crate::estimate::observable_part(e),
        band,
        rear,
    }
}

/// The rear axle's observable part and band over the stretch it covered.
fn rear_filtered(y2: &[Option<f64>], dx: f64) -> (Partial, Partial) {
    let covered: Vec<usize> = (0..y2.len()).filter(|&i| y2[i].is_some()).collect();
    let values: Vec<f64> = covered.iter().map(|&i| y2[i].unwrap_or_default()).collect();
    let mut hp = vec![None; y2.len()];
    let mut band = vec![None; y2.len()];
    if values.len() >= 8 {
        let h = observable(&values, dx, OBSERVABLE_CUT).unwrap_or_else(|_| values.clone());
        let b = band_pass(&values, dx, BAND.0, BAND.1).unwrap_or_else(|_| values.clone());
        for (k, &i) in covered.iter().enumerate() {
            hp[i] = Some(h[k]);
            band[i] = Some(b[k]);
        }
    }
    (hp, band)
}

/// A point of the joined profile.
#[derive(Debug, Clone, Copy)]
struct Point {
    x: f64,
    y: f64,
    y_std: f64,
    y_2: Option<f64>,
}

/// Joins the sections' profiles: each moved by the level and grade that
/// fit the one before over their fade, and faded in across it.
struct Joiner {
    dx: f64,
    with_std: bool,
    // The earlier section's points from its fade-out's start on.
    held: Vec<Point>,
    // The last point handed on.
    last: Option<Point>,
}

impl Joiner {
    fn new(dx: f64, with_std: bool) -> Self {
        Self {
            dx,
            with_std,
            held: Vec::new(),
            last: None,
        }
    }

    fn index(&self, x: f64) -> i64 {
        (x / self.dx).round() as i64
    }

    /// Takes a section's estimate, faded in over x in `fade_in` and held
    /// from `fade_out` on for the next; returns the joined points that are
    /// final, in order.
    fn add(
        &mut self,
        e: Estimated,
        fade_in: Option<(f64, f64)>,
        fade_out: Option<f64>,
    ) -> Vec<Point> {
        let mut points: Vec<Point> = (0..e.x.len())
            .map(|i| Point {
                x: e.x[i],
                y: e.y[i],
                y_std: match (&e.y_std, self.with_std) {
                    (Some(s), true) => s[i],
                    _ => f64::NAN,
                },
                y_2: e.y_2.as_ref().and_then(|y| y[i]),
            })
            .collect();
        let mut out = Vec::new();
        let held = std::mem::take(&mut self.held);
        if let (Some((lo, hi)), false) = (fade_in, held.is_empty() && self.last.is_none()) {
            let (i_lo, i_hi) = (self.index(lo), self.index(hi));
            let earlier: std::collections::HashMap<i64, Point> =
                held.iter().map(|p| (self.index(p.x), *p)).collect();
            let centre = 0.5 * (lo + hi);
            let pairs: Vec<(Point, Point)> = points
                .iter()
                .filter_map(|p| earlier.get(&self.index(p.x)).map(|h| (*h, *p)))
                .collect();
            let fit = |get: fn(&Point) -> Option<f64>| {
                let inside: Vec<(f64, f64)> = pairs
                    .iter()
                    .filter(|(h, _)| (lo..=hi).contains(&h.x))
                    .filter_map(|(h, p)| Some((h.x - centre, get(h)? - get(p)?)))
                    .collect();
                affine(&inside).or_else(|| {
                    // Too few common points in the fade (the vehicle
                    // stood there): the level at the nearest.
                    pairs
                        .iter()
                        .filter_map(|(h, p)| Some((h.x, get(h)? - get(p)?)))
                        .min_by(|a, b| (a.0 - centre).abs().total_cmp(&(b.0 - centre).abs()))
                        .map(|(_, d)| (d, 0.0))
                })
            };
            // No common point at all (the sections met over a stop): the
            // level of the last point before.
            let before = held.last().or(self.last.as_ref()).copied();
            let level = |get: fn(&Point) -> Option<f64>| {
                let first = points.first().and_then(get)?;
                Some((get(&before?)? - first, 0.0))
            };
            let (a, b) = fit(|p| Some(p.y))
                .or_else(|| level(|p| Some(p.y)))
                .unwrap_or_default();
            let (a2, b2) = fit(|p| p.y_2)
                .or_else(|| level(|p| p.y_2))
                .unwrap_or_default();
            for p in &mut points {
                p.y += a + b * (p.x - centre);
                p.y_2 = p.y_2.map(|v| v + a2 + b2 * (p.x - centre));
            }
            out.extend(held.iter().filter(|h| self.index(h.x) < i_lo).copied());
            points.retain(|p| self.index(p.x) >= i_lo);
            for p in &mut points {
                let i = self.index(p.x);
                let Some(h) = earlier.get(&i).filter(|_| i <= i_hi) else {
                    continue;
                };
                let w = if hi > lo {
                    ((p.x - lo) / (hi - lo)).clamp(0.0, 1.0)
                } else {
                    1.0
                };
                let mix = |u: f64, v: f64| (1.0 - w) * u + w * v;
                *p = Point {
                    x: p.x,
                    y: mix(h.y, p.y),
                    y_std: mix(h.y_std, p.y_std),
                    y_2: match (h.y_2, p.y_2) {
                        (Some(u), Some(v)) => Some(mix(u, v)),
                        (u, v) => v.or(u),
                    },
                };
            }
        } else {
            out.extend(held);
        }
        if let Some(t) = fade_out {
            let i_hold = self.index(t);
            let split = points.partition_point(|p| self.index(p.x) < i_hold);
            self.held = points.split_off(split);
        }
        out.extend(points);
        // Each grid point once, in order, whatever the sections' positions
        // made of their fades' ends.
        if let Some(last) = self.last {
            let last = self.index(last.x);
            out.retain(|p| self.index(p.x) > last);
        }
        if let Some(p) = out.last() {
            self.last = Some(*p);
        }
        out
    }
}

/// The level and grade (a, b) of the least-squares line through (x, d).
fn affine(d: &[(f64, f64)]) -> Option<(f64, f64)> {
    if d.len() < 2 {
        return None;
    }
    let n = d.len() as f64;
    let (sx, sy) = d
        .iter()
        .fold((0.0, 0.0), |(sx, sy), (x, y)| (sx + x, sy + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxx, sxy) = d.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx).powi(2), b + (x - mx) * (y - my))
    });
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    Some((my - b * mx, b))
}

/// The observable part and the band of `y` (spaced by `dx`) as a ride in
/// sections gives them ([`FILTER_CONTEXT`] on each side of each block): to
/// put a truth through the same filters as the estimate. A long record's
/// ideal band filter is not local (its impulse response falls as 1/d, and
/// a road's waves just longer than the band's are strong): over a bus's
/// ride these blocks' band differs from the whole record's by about 10 %
/// of its RMS, the same for estimate and truth.
pub fn filtered_in_blocks(y: &[f64], dx: f64) -> (Vec<f64>, Vec<f64>) {
    let mut filter = BlockFilter::new(dx);
    let (mut hp, mut band) = (Vec::with_capacity(y.len()), Vec::with_capacity(y.len()));
    let mut sink = |b: Block| {
        hp.extend(b.y_hp);
        band.extend(b.band);
        Ok(())
    };
    let points = y.iter().enumerate().map(|(i, &y)| Point {
        x: i as f64 * dx,
        y,
        y_std: f64::NAN,
        y_2: None,
    });
    let done = filter
        .push(points.collect(), &mut sink)
        .and_then(|()| filter.finish(&mut sink));
    debug_assert!(done.is_ok(), "the sink does not fail");
    (hp, band)
}

/// Computes `y_hp` and the band of the joined profile in blocks, each with
/// [`FILTER_CONTEXT`] of the profile on each side, and hands them on.
struct BlockFilter {
    dx: f64,
    context: usize,
    block: usize,
    buffer: Vec<Point>,
    // Where in the buffer the next points to hand on start.
    emit_from: usize,
    sums: (f64, usize, f64, usize),
    first_x: Option<f64>,
    last_x: f64,
    count: usize,
}

impl BlockFilter {
    fn new(dx: f64) -> Self {
        let context = ((FILTER_CONTEXT / dx).ceil() as usize).max(8);
        Self {
            dx,
            context,
            block: 2 * context,
            buffer: Vec::new(),
            emit_from: 0,
            sums: (0.0, 0, 0.0, 0),
            first_x: None,
            last_x: f64::NAN,
            count: 0,
        }
    }

    fn push(
        &mut self,
        points: Vec<Point>,
        sink: &mut dyn FnMut(Block) -> Result<(), Error>,
    ) -> Result<(), Error> {
        for p in points {
            self.buffer.push(p);
            if self.buffer.len() >= self.block + 2 * self.context {
                let end = self.buffer.len() - self.context;
                self.emit(end, sink)?;
                let drop = self.buffer.len() - 2 * self.context;
                self.buffer.drain(..drop);
                self.emit_from = self.context;
            }
        }
        Ok(())
    }

    fn finish(&mut self, sink: &mut dyn FnMut(Block) -> Result<(), Error>) -> Result<(), Error> {
        let end = self.buffer.len();
        self.emit(end, sink)
    }

    /// Hands on buffer[emit_from..end], filtered with the whole buffer.
    fn emit(
        &mut self,
        end: usize,
        sink: &mut dyn FnMut(Block) -> Result<(), Error>,
    ) -> Result<(), Error> {
        if end <= self.emit_from {
            return Ok(());
        }
        let y: Vec<f64> = self.buffer.iter().map(|p| p.y).collect();
        // The block's cubic first: the grade and curves a block of a long
        // ride carries (its biases' vertical curves, its level's wander)
        // would leak through the mirrored ends' kinks into the waves within
        // FILTER_CONTEXT of them (11 % of the band's RMS on a bus's ride).
        let flat = remove_polynomial(&y, 3);
        let hp = observable(&flat, self.dx, OBSERVABLE_CUT).unwrap_or_else(|_| flat.clone());
        let band = band_pass(&flat, self.dx, BAND.0, BAND.1).unwrap_or_else(|_| flat.clone());
        let y2: Vec<Option<f64>> = self.buffer.iter().map(|p| p.y_2).collect();
        let has_rear = y2.iter().any(Option::is_some);
        let rear = has_rear.then(|| rear_filtered(&y2, self.dx));
        let r = self.emit_from..end;
        let points = &self.buffer[r.clone()];
        let with_std = points.iter().all(|p| !p.y_std.is_nan());
        let block = Block {
            x: points.iter().map(|p| p.x).collect(),
            y: y[r.clone()].to_vec(),
            y_std: with_std.then(|| points.iter().map(|p| p.y_std).collect()),
            y_2: has_rear.then(|| y2[r.clone()].to_vec()),
            y_hp: hp[r.clone()].to_vec(),
            band: band[r.clone()].to_vec(),
            rear: rear.map(|(h, b)| (h[r.clone()].to_vec(), b[r.clone()].to_vec())),
        };
        for v in &block.band {
            self.sums.0 += v * v;
            self.sums.1 += 1;
        }
        if let Some((_, b)) = &block.rear {
            for v in b.iter().flatten() {
                self.sums.2 += v * v;
                self.sums.3 += 1;
            }
        }
        self.first_x.get_or_insert(block.x[0]);
        self.last_x = block.x[block.x.len() - 1];
        self.count += block.x.len();
        self.emit_from = end;
        sink(block)
    }

    /// The band RMS of each axle, and the grid's first and last x and points.
    fn totals(&self) -> (Vec<f64>, (f64, f64, usize)) {
        let mut rms = vec![(self.sums.0 / self.sums.1.max(1) as f64).sqrt()];
        if self.sums.3 >= 8 {
            rms.push((self.sums.2 / self.sums.3 as f64).sqrt());
        }
        (
            rms,
            (self.first_x.unwrap_or(f64::NAN), self.last_x, self.count),
        )
    }
}
