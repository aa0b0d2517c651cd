//! The bridge case: the road vehicle of Table 1 crossing a bridge through
//! the FMUs (Road → Bridge ↔ HalfCar → ProfileEstimator), and what its
//! signals tell about the bridge:
//! - the loaded profile over the bridge from the estimate, against the
//!   truth (the road plus the deck's deflection under the wheels);
//! - the bridge's first frequency from the passing vehicle (the indirect
//!   method) at 5–20 m/s on a smooth and an ISO class A road;
//! - a loss of EI from two passes, healthy and damaged.

use std::path::Path;

use driveby_core::assess::damage::both_axles;
use driveby_core::signal::spectrum::{amplitude_spectrum, excess_peak_frequency};
use driveby_core::signal::stats::detrend_outside;
use driveby_core::track::bridge::{Bridge, BridgeParams};
use driveby_core::HalfCarParams;
use plotters::style::RGBColor;
use serde::Serialize;

use crate::cosim::{self, BridgeOptions, DeckReading, Options, RoadOptions, Run};
use crate::estimation::{self, Estimation, EstimationReport};
use crate::output::{write_csv, write_json, RunSummary};
use crate::plot::{self, Figure, Panel, Series};
use crate::Error;

const TRUE: RGBColor = RGBColor(30, 30, 30);
const CALC: RGBColor = RGBColor(220, 50, 40);
const BODY: RGBColor = RGBColor(40, 110, 200);

/// The speeds of the frequency study, m/s.
pub const FREQUENCY_SPEEDS: [f64; 4] = [5.0, 10.0, 15.0, 20.0];

/// The frequency band searched, Hz, for the vehicle `p`: above the body's
/// bounce and the crossing's own slow hump, and up to 1.2 times the
/// vehicle's highest axle-hop frequency. Beyond its axles' hop the tyres
/// pass little of the profile to the body, so the inverse amplifies the
/// sensors' noise as ω² and the estimate holds noise, not the deck.
pub fn frequency_band(p: &HalfCarParams) -> (f64, f64) {
    let hop = |k_s: f64, k_t: f64, m_u: f64| ((k_s + k_t) / m_u).sqrt() / std::f64::consts::TAU;
    let highest = hop(p.k_s1, p.k_t1, p.m_u1).max(hop(p.k_s2, p.k_t2, p.m_u2));
    (2.5, 1.2 * highest)
}

/// The damaged stretches of the damage study: (centre as a fraction of the
/// first span, length m, EI loss).
pub const DAMAGES: [(f64, f64, f64); 8] = [
    (0.5, 2.0, 0.5),
    (0.5, 2.0, 0.2),
    (0.5, 1.0, 0.5),
    (0.5, 1.0, 0.2),
    (0.25, 2.0, 0.5),
    (0.25, 2.0, 0.2),
    (0.25, 1.0, 0.5),
    (0.25, 1.0, 0.2),
];

/// One pass over the bridge and its errors.
#[derive(Debug, Clone, Serialize)]
pub struct PassReport {
    /// Run figures.
    #[serde(flatten)]
    pub run: RunSummary,
    /// Noise, method and the band errors over the whole run.
    pub estimation: EstimationReport,
    /// Max |w_cosim − w_core| under each axle against the core's coupled
    /// ride on the same road, m.
    pub monolithic_distance_m: [f64; 2],
    /// Over the bridge (the front axle on the deck): the largest
    /// |calculated − true| loaded profile under each axle, m.
    pub max_error_on_bridge_m: [f64; 2],
    /// The deck's largest deflection under the front wheel (the truth less
    /// the road), m.
    pub max_deflection_m: f64,
}

/// The first frequency as the passing vehicle tells it, one speed and road.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyRow {
    /// Speed, m/s.
    pub speed: f64,
    /// "smooth" or "ISO class A".
    pub road: String,
    /// From the calculated loaded profiles (front − rear at the same
    /// places, which cancels the road), Hz.
    pub from_profile_hz: Option<f64>,
    /// Its error against the bridge's first frequency, %.
    pub from_profile_error_percent: Option<f64>,
    /// From the measured body acceleration alone (the classical indirect
    /// method), Hz.
    pub from_body_hz: Option<f64>,
    /// Its error, %.
    pub from_body_error_percent: Option<f64>,
    /// Time the front axle spends on the bridge, s: the record's length.
    pub record_s: f64,
}

/// One damaged bridge against the healthy one, from two passes.
#[derive(Debug, Clone, Serialize)]
pub struct DamageRow {
    /// The damaged stretch, m on the line, and its EI loss.
    pub zone: (f64, f64, f64),
    /// The true change of the loaded profile's peak (damaged − healthy,
    /// both axles averaged), m.
    pub true_peak_m: f64,
    /// Where the true change peaks, m.
    pub true_at_m: f64,
    /// Where the calculated change peaks on the deck, m.
    pub found_at_m: f64,
    /// The calculated change's peak, m.
    pub found_peak_m: f64,
    /// Found: the peak is at least [`DETECTION_RATIO`] times the largest
    /// change two healthy passes show on the deck, and within
    /// [`DETECTION_REACH`] of the stretch.
    pub found: bool,
}

/// How far above two healthy passes' largest change on the deck a change
/// must peak to count.
pub const DETECTION_RATIO: f64 = 1.5;

/// How far from the damaged stretch the change may peak and count as found
/// there, m: the other axle's load bends the deck too, which moves the
/// peak of the loaded profile's change toward midspan (up to 1.7 m from a
/// stretch at quarter span, measured).
pub const DETECTION_REACH: f64 = 2.0;

/// The bridge case's report.
#[derive(Debug, Clone, Serialize)]
pub struct BridgeReport {
    /// The bridge.
    pub bridge: BridgeParams,
    /// Its first natural frequency (the FE model's), Hz.
    pub first_frequency_hz: f64,
    /// The pass at the run's speed on the run's road.
    pub pass: PassReport,
    /// What the deck's sensors read during that pass.
    pub deck: DeckReport,
    /// The frequency study.
    pub frequency: Vec<FrequencyRow>,
    /// The largest calculated change two healthy passes (each with its own
    /// sensor noise) show on the deck, m: what a damage must exceed.
    pub repeatability_m: f64,
    /// The damage study, at the run's speed and road.
    pub damage: Vec<DamageRow>,
    /// Passes averaged for each record of the two studies.
    pub passes: usize,
}

/// What the bridge's own sensors read during the pass, against the same
/// loads standing still where the wheels were (the static influence
/// lines): the dynamic amplification a bridge engineer asks for.
#[derive(Debug, Clone, Serialize)]
pub struct DeckReport {
    /// The largest downward midspan deflection, m, and the static one's.
    pub midspan_deflection_m: (f64, f64),
    /// The largest |midspan acceleration|, m/s².
    pub midspan_acceleration: f64,
    /// Each support's largest reaction, N, and the static one's.
    pub reactions_n: Vec<(f64, f64)>,
    /// The car's weight, N, and the mean sum of the reactions while both
    /// axles are on the deck (the difference is the car's and the deck's
    /// inertia, which averages out).
    pub weight_and_mean_reaction_sum_n: (f64, f64),
}

/// One pass: the co-simulation, the profile the estimation gives and
/// what the deck's sensors read.
fn pass(
    o: &Options,
    b: &BridgeOptions,
) -> Result<(Run, EstimationReport, Vec<DeckReading>), Error> {
    let (raw, deck) = cosim::bridge(o, b)?;
    let cosim::RawRun { mut run, estimator } = raw;
    let params = cosim::vehicle(o, HalfCarParams::ROAD)?;
    // Not rigid: the deck moves between the axles' passings, so the two
    // wheels do not ride one profile.
    let report = estimation::finish(
        &mut run,
        &estimator,
        &o.estimation,
        params,
        o.speed,
        driveby_app::estimate::ROAD_PRIOR,
        false,
    )?;
    Ok((run, report, deck))
}

/// The options of pass `index` of a campaign: each pass its own sensor
/// noise; `group` (None: the healthy deck's first group) tells the sets
/// of passes apart. The first pass of the healthy group is the run's own.
fn campaign_pass(o: &Options, group: Option<u64>, index: usize) -> Options {
    let base = match group {
        None => o.estimation.seed,
        Some(k) => o.estimation.seed ^ (0x00B2_1D6E + k),
    };
    Options {
        estimation: Estimation {
            seed: base ^ ((index as u64) << 40),
            ..o.estimation
        },
        progress: false,
        ..o.clone()
    }
}

/// The mean of `n` passes of `b` (see [`campaign_pass`]): their calculated
/// profiles and measured body accelerations averaged, point by point. The
/// crossing is the same each time, so what the deck does adds up and the
/// sensors' noise averages down as 1/√n.
fn mean_pass(o: &Options, b: &BridgeOptions, group: Option<u64>, n: usize) -> Result<Run, Error> {
    let (mut mean, _, _) = pass(&campaign_pass(o, group, 0), b)?;
    for index in 1..n {
        let (run, _, _) = pass(&campaign_pass(o, group, index), b)?;
        for (m, s) in mean.samples.iter_mut().zip(&run.samples) {
            for a in 0..2 {
                m.y_est[a] += s.y_est[a];
            }
            m.acc_s += s.acc_s;
        }
    }
    let scale = 1.0 / n.max(1) as f64;
    for m in &mut mean.samples {
        m.y_est = m.y_est.map(|y| y * scale);
        m.acc_s *= scale;
    }
    Ok(mean)
}

fn on_deck(b: &BridgeParams, x: f64) -> bool {
    (b.start..=b.end()).contains(&x)
}

fn pass_report(
    o: &Options,
    b: &BridgeOptions,
    run: &Run,
    estimation: EstimationReport,
    road: &dyn Fn(f64) -> f64,
) -> Result<PassReport, Error> {
    let mut on_bridge = [0.0f64; 2];
    let mut deflection: f64 = 0.0;
    for s in run.samples.iter().filter(|s| on_deck(&b.bridge, s.x[0])) {
        for (a, e) in on_bridge.iter_mut().enumerate() {
            *e = e.max((s.y_est[a] - s.y_true[a]).abs());
        }
        deflection = deflection.max((s.y_true[0] - road(s.x[0])).abs());
    }
    Ok(PassReport {
        run: RunSummary::of(run, o.dt, o.speed),
        estimation,
        monolithic_distance_m: cosim::bridge_monolithic_distance(o, b, run)?,
        max_error_on_bridge_m: on_bridge,
        max_deflection_m: deflection,
    })
}

/// The deck's report of a pass, and the static readings at each point
/// (w_mid, R_1 … R_5) for the figure and the CSV.
fn deck_report(
    o: &Options,
    b: &BridgeOptions,
    run: &Run,
    deck: &[DeckReading],
) -> Result<(DeckReport, Vec<[f64; 6]>), Error> {
    let car = cosim::vehicle(o, HalfCarParams::ROAD)?;
    // The HalfCar FMU's g, which the case leaves at its start value.
    let w = car.static_wheel_loads(9.81);
    let loads = [w[0], w[1]];
    let mut still =
        Bridge::new(b.bridge, 0.5).map_err(|e| Error::Input(format!("the bridge: {e}")))?;
    let middle = b.bridge.start + 0.5 * b.bridge.spans[0];
    let supports = b.bridge.span_lengths().len() + 1;
    let fail = |e: driveby_core::track::bridge::BridgeError| Error::Input(e.to_string());
    let mut statics = Vec::with_capacity(run.samples.len());
    for s in &run.samples {
        still.prepare(None, &s.x).map_err(fail)?;
        let (w, _) = still.pending_at(middle, &loads).map_err(fail)?;
        let r = still.pending_reactions(&loads).map_err(fail)?;
        let mut row = [w, 0.0, 0.0, 0.0, 0.0, 0.0];
        row[1..1 + r.len()].copy_from_slice(&r);
        statics.push(row);
    }
    let lowest = |v: &mut dyn Iterator<Item = f64>| -v.fold(0.0, f64::min);
    let highest = |v: &mut dyn Iterator<Item = f64>| v.fold(f64::NEG_INFINITY, f64::max);
    let both_on: Vec<f64> = run
        .samples
        .iter()
        .zip(deck)
        .filter(|(s, _)| on_deck(&b.bridge, s.x[0]) && on_deck(&b.bridge, s.x[1]))
        .map(|(_, d)| d.reactions.iter().sum())
        .collect();
    let report = DeckReport {
        midspan_deflection_m: (
            lowest(&mut deck.iter().map(|d| d.w_mid)),
            lowest(&mut statics.iter().map(|r| r[0])),
        ),
        midspan_acceleration: deck.iter().map(|d| d.a_mid.abs()).fold(0.0, f64::max),
        reactions_n: (0..supports)
            .map(|i| {
                (
                    highest(&mut deck.iter().map(|d| d.reactions[i])),
                    highest(&mut statics.iter().map(|r| r[1 + i])),
                )
            })
            .collect(),
        weight_and_mean_reaction_sum_n: (
            loads.iter().sum(),
            both_on.iter().sum::<f64>() / both_on.len().max(1) as f64,
        ),
    };
    Ok((report, statics))
}

/// `bridge_deck.csv`: time, the front axle's position, and each sensor's
/// reading during the pass and under the same loads standing still.
fn write_deck_csv(
    path: &Path,
    run: &Run,
    deck: &[DeckReading],
    statics: &[[f64; 6]],
    supports: usize,
) -> Result<(), Error> {
    use std::fmt::Write as _;
    let mut text = String::from("t,x_1,w_mid,a_mid,w_mid_static");
    for i in 1..=supports {
        let _ = write!(text, ",R_{i},R_{i}_static");
    }
    text.push('\n');
    for ((s, d), st) in run.samples.iter().zip(deck).zip(statics) {
        let _ = write!(text, "{},{},{},{},{}", s.t, s.x[0], d.w_mid, d.a_mid, st[0]);
        for i in 0..supports {
            let _ = write!(text, ",{},{}", d.reactions[i], st[1 + i]);
        }
        text.push('\n');
    }
    std::fs::write(path, text).map_err(|e| Error::Output {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// The midspan deflection and the first two reactions during the pass,
/// against the same loads standing still, along the front axle's way.
fn deck_figure(b: &BridgeParams, run: &Run, deck: &[DeckReading], statics: &[[f64; 6]]) -> Figure {
    let along = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        run.samples
            .iter()
            .enumerate()
            .map(|(k, s)| (s.x[0], f(k)))
            .collect()
    };
    let mut panels = vec![Panel {
        caption:
            "Midspan deflection of the first span: the crossing against the car standing still"
                .into(),
        series: vec![
            series("static", TRUE, 1, along(&|k| statics[k][0] * 1e3)),
            series(
                "during the crossing",
                CALC,
                2,
                along(&|k| deck[k].w_mid * 1e3),
            ),
        ],
    }];
    for i in 0..2 {
        panels.push(Panel {
            caption: format!("Reaction of support {} (kN, upward on the deck)", i + 1),
            series: vec![
                series("static", TRUE, 1, along(&|k| statics[k][1 + i] * 1e-3)),
                series(
                    "during the crossing",
                    CALC,
                    2,
                    along(&|k| deck[k].reactions[i] * 1e-3),
                ),
            ],
        });
    }
    Figure {
        x_label: "position of the front axle x (m)".into(),
        y_label: "deflection (mm) / reaction (kN)".into(),
        panels,
        shade: Some((b.start, b.end(), "bridge".into())),
    }
}

/// The calculated profile's and the body acceleration's records of a
/// pass: on the deck, and over as long a stretch of the approach.
#[derive(Debug, Clone, Default)]
struct Records {
    profile: Vec<f64>,
    body: Vec<f64>,
    profile_approach: Vec<f64>,
    body_approach: Vec<f64>,
}

/// The records the indirect method reads, at the front axle's samples: the
/// front wheel's loaded profile less the rear wheel's at the same place
/// (the road cancels; the deck's motion, seen a wheelbase's time apart,
/// does not), and the body's acceleration; while the front axle is on the
/// deck, and as long before it, where the deck is not under the car.
fn records(b: &BridgeParams, run: &Run) -> Records {
    let rear_x: Vec<f64> = run.samples.iter().map(|s| s.x[1]).collect();
    let length = b.end() - b.start;
    let mut r = Records::default();
    for s in &run.samples {
        let j = rear_x.partition_point(|&x| x <= s.x[0]);
        if j == 0 || j >= rear_x.len() {
            continue;
        }
        let (p, q) = (&run.samples[j - 1], &run.samples[j]);
        let f = (s.x[0] - p.x[1]) / (q.x[1] - p.x[1]);
        let difference = s.y_est[0] - (p.y_est[1] + f * (q.y_est[1] - p.y_est[1]));
        if on_deck(b, s.x[0]) {
            r.profile.push(difference);
            r.body.push(s.acc_s);
        } else if (b.start - length..b.start).contains(&s.x[0]) {
            r.profile_approach.push(difference);
            r.body_approach.push(s.acc_s);
        }
    }
    // The same length: the approach may be a sample short or long, or,
    // for a deck longer than the road before it, shorter (the deck's
    // record is then cut to it).
    let n = r.profile.len().min(r.profile_approach.len());
    let keep = |v: &mut Vec<f64>| v.truncate(n);
    keep(&mut r.profile);
    keep(&mut r.body);
    let tail = |v: &mut Vec<f64>| {
        let extra = v.len() - n;
        v.drain(..extra);
    };
    tail(&mut r.profile_approach);
    tail(&mut r.body_approach);
    r
}

/// The frequency study's row for one pass: each record's peak in its
/// power's excess over the approach's.
fn frequency_row(
    (speed, road): (f64, &str),
    band: (f64, f64),
    b: &BridgeParams,
    f1: f64,
    run: &Run,
    dt: f64,
) -> FrequencyRow {
    let r = records(b, run);
    let error = |f: Option<f64>| f.map(|f| 100.0 * (f / f1 - 1.0));
    let from_profile = excess_peak_frequency(&r.profile, &r.profile_approach, dt, band, 64);
    let from_body = excess_peak_frequency(&r.body, &r.body_approach, dt, band, 64);
    FrequencyRow {
        speed,
        road: road.into(),
        from_profile_hz: from_profile,
        from_profile_error_percent: error(from_profile),
        from_body_hz: from_body,
        from_body_error_percent: error(from_body),
        record_s: r.profile.len() as f64 * dt,
    }
}

/// The change of the loaded profile from `healthy` to `other`, both
/// axles averaged at the same places, calculated (its drift taken out by
/// [`near_deck`]) and true: (x, calculated, true).
fn change(b: &BridgeParams, healthy: &Run, other: &Run) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mean = |pick: &dyn Fn(&cosim::Sample, usize) -> f64| {
        let per_axle: [Vec<f64>; 2] = std::array::from_fn(|a| {
            other
                .samples
                .iter()
                .zip(&healthy.samples)
                .map(|(d, h)| pick(d, a) - pick(h, a))
                .collect()
        });
        let xs: [Vec<f64>; 2] =
            std::array::from_fn(|a| other.samples.iter().map(|s| s.x[a]).collect());
        both_axles(&xs[0], &per_axle[0], &xs[1], &per_axle[1])
    };
    let (x, found) = mean(&|s, a| s.y_est[a]);
    let (_, truth) = mean(&|s, a| s.y_true[a]);
    let found = near_deck(b, &x, &found);
    (x, found, truth)
}

/// The largest |change| on the deck between two healthy passes, m.
fn repeatability(b: &BridgeParams, healthy: &Run, repeat: &Run) -> f64 {
    let (x, found, _) = change(b, healthy, repeat);
    x.iter()
        .zip(&found)
        .filter(|(x, _)| on_deck(b, **x))
        .map(|(_, v)| v.abs())
        .fold(0.0, f64::max)
}

/// The damage study's row: `damaged` against `healthy`, with the two
/// healthy passes' `repeatability` as the bar.
fn damage_row(b: &BridgeParams, healthy: &Run, damaged: &Run, repeatability: f64) -> DamageRow {
    let (x, found, truth) = change(b, healthy, damaged);
    // The damaged deck deflects more: the change peaks downward.
    let lowest = |v: &[f64]| {
        x.iter()
            .zip(v)
            .filter(|(x, _)| on_deck(b, **x))
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map_or((f64::NAN, 0.0), |(x, v)| (*x, *v))
    };
    let (true_at, true_peak) = lowest(&truth);
    let (found_at, found_peak) = lowest(&found);
    let near =
        found_at >= b.damage_start - DETECTION_REACH && found_at <= b.damage_end + DETECTION_REACH;
    DamageRow {
        zone: (b.damage_start, b.damage_end, b.damage_loss),
        true_peak_m: true_peak,
        true_at_m: true_at,
        found_at_m: found_at,
        found_peak_m: found_peak,
        found: -found_peak >= DETECTION_RATIO * repeatability && near,
    }
}

/// The calculated change of two passes with the drift of their estimates
/// taken out: a parabola fitted where the deck is not (a span either side
/// of it), where a change of the deck changes nothing. Far from the deck
/// the change is left as it is.
fn near_deck(b: &BridgeParams, x: &[f64], change: &[f64]) -> Vec<f64> {
    let length = b.end() - b.start;
    let near = |v: f64| (b.start - length..=b.end() + length).contains(&v);
    let (xs, ys): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(change)
        .filter(|(v, _)| near(**v))
        .map(|(v, c)| (*v, *c))
        .unzip();
    let rest = detrend_outside(&xs, &ys, (b.start, b.end()), 2);
    let mut rest = rest.into_iter();
    x.iter()
        .zip(change)
        .map(|(v, c)| {
            if near(*v) {
                rest.next().unwrap_or(*c)
            } else {
                *c
            }
        })
        .collect()
}

/// The case: the pass at `o`'s speed on `road` (None: smooth) with its
/// figure, the frequency study and the damage study; CSV, JSON and figures
/// into `out`.
pub fn bridge(
    o: &Options,
    b: &BridgeOptions,
    class_a: &RoadOptions,
    passes: usize,
    out: &Path,
) -> Result<BridgeReport, Error> {
    if passes == 0 {
        return Err(Error::Input("--passes must be at least 1".into()));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::Output {
        path: out.to_path_buf(),
        message: e.to_string(),
    })?;
    let f1 = Bridge::new(b.bridge, 0.5)
        .map_err(|e| Error::Input(format!("the bridge: {e}")))?
        .omegas()[0]
        / std::f64::consts::TAU;
    let road_height = road_heights(o, b)?;
    let band = frequency_band(&cosim::vehicle(o, HalfCarParams::ROAD)?);
    let (run, estimation, readings) = pass(o, b)?;
    write_csv(&out.join("bridge.csv"), &run)?;
    plot::save(&profile_figure(b, &run, &road_height), &out.join("bridge"))?;
    let main = pass_report(o, b, &run, estimation, &road_height)?;
    let (deck, statics) = deck_report(o, b, &run, &readings)?;
    let supports = deck.reactions_n.len();
    write_deck_csv(
        &out.join("bridge_deck.csv"),
        &run,
        &readings,
        &statics,
        supports,
    )?;
    plot::save(
        &deck_figure(&b.bridge, &run, &readings, &statics),
        &out.join("bridge_deck"),
    )?;

    let mut frequency = Vec::new();
    let mut spectra = Vec::new();
    for (label, road) in [("smooth", None), ("ISO class A", Some(class_a.clone()))] {
        for speed in FREQUENCY_SPEEDS {
            let at = Options {
                speed,
                progress: false,
                ..o.clone()
            };
            let options = BridgeOptions {
                road: road.clone(),
                ..b.clone()
            };
            let run = mean_pass(&at, &options, None, passes)?;
            frequency.push(frequency_row(
                (speed, label),
                band,
                &b.bridge,
                f1,
                &run,
                o.dt,
            ));
            if speed == 10.0 {
                spectra.push((label, records(&b.bridge, &run)));
            }
        }
    }
    plot::save(
        &spectrum_figure(&spectra, f1, band, o.dt),
        &out.join("bridge_frequency"),
    )?;

    let healthy = if passes == 1 {
        run
    } else {
        mean_pass(o, b, None, passes)?
    };
    let repeat = mean_pass(o, b, Some(0), passes)?;
    let repeatability = repeatability(&b.bridge, &healthy, &repeat);
    let mut damage = Vec::new();
    let mut drawn = Vec::new();
    for (k, &(centre, length, loss)) in DAMAGES.iter().enumerate() {
        let middle = b.bridge.start + centre * b.bridge.spans[0];
        let damaged = BridgeOptions {
            bridge: BridgeParams {
                damage_start: middle - 0.5 * length,
                damage_end: middle + 0.5 * length,
                damage_loss: loss,
                ..b.bridge
            },
            ..b.clone()
        };
        let run = mean_pass(o, &damaged, Some(k as u64 + 1), passes)?;
        let row = damage_row(&damaged.bridge, &healthy, &run, repeatability);
        if length == 2.0 && loss == 0.5 {
            drawn.push((row.zone, change_points(&damaged.bridge, &healthy, &run)));
        }
        damage.push(row);
    }
    plot::save(
        &damage_figure(&b.bridge, &drawn),
        &out.join("bridge_damage"),
    )?;

    let report = BridgeReport {
        bridge: b.bridge,
        first_frequency_hz: f1,
        pass: main,
        deck,
        frequency,
        repeatability_m: repeatability,
        damage,
        passes,
    };
    write_json(&out.join("bridge.json"), &report)?;
    Ok(report)
}

/// The road's height along the line, as the run's Road FMU makes it
/// (flat without a road).
fn road_heights(o: &Options, b: &BridgeOptions) -> Result<Box<dyn Fn(f64) -> f64>, Error> {
    let Some(profile) = cosim::bridge_road(o, b)? else {
        return Ok(Box::new(|_| 0.0));
    };
    Ok(Box::new(move |x| profile.elevation(x).unwrap_or(f64::NAN)))
}

/// The calculated and true loaded profile under each axle, and under the
/// front one the deck's part of it (the profile less the road), the bridge
/// shaded.
fn profile_figure(b: &BridgeOptions, run: &Run, road: &dyn Fn(f64) -> f64) -> Figure {
    let points = |a: usize, f: &dyn Fn(&cosim::Sample) -> f64| -> Vec<(f64, f64)> {
        run.samples.iter().map(|s| (s.x[a], f(s) * 1e3)).collect()
    };
    let mut panels: Vec<Panel> = (0..2)
        .map(|a| Panel {
            caption: format!(
                "Axle {}: the loaded profile (road + the deck's deflection under the wheel)",
                a + 1
            ),
            series: vec![
                series("true loaded profile", TRUE, 1, points(a, &|s| s.y_true[a])),
                series("calculated profile", CALC, 0, points(a, &|s| s.y_est[a])),
            ],
        })
        .collect();
    panels.push(Panel {
        caption: "Axle 1: the deck's part, the loaded profile less the road".into(),
        series: vec![
            series(
                "true: the deck's deflection under the wheel",
                TRUE,
                1,
                points(0, &|s| s.y_true[0] - road(s.x[0])),
            ),
            series(
                "calculated profile less the road",
                CALC,
                0,
                points(0, &|s| s.y_est[0] - road(s.x[0])),
            ),
        ],
    });
    Figure {
        x_label: "position of the axle x (m)".into(),
        y_label: "profile (mm)".into(),
        panels,
        shade: Some((b.bridge.start, b.bridge.end(), "bridge".into())),
    }
}

/// The spectra the frequency is read from at 10 m/s: each record's power
/// on the deck and on the approach, normalised to the deck's peak in the
/// band, with the bridge's first frequency marked.
fn spectrum_figure(spectra: &[(&str, Records)], f1: f64, band: (f64, f64), dt: f64) -> Figure {
    let power = |y: &[f64]| -> Vec<(f64, f64)> {
        amplitude_spectrum(y, dt, 64)
            .into_iter()
            .filter(|(f, _)| *f <= 25.0)
            .map(|(f, a)| (f, a * a))
            .collect()
    };
    let top = |s: &[(f64, f64)]| {
        s.iter()
            .filter(|(f, _)| (band.0..=band.1).contains(f))
            .map(|p| p.1)
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE)
    };
    let scaled = |s: Vec<(f64, f64)>, by: f64| s.into_iter().map(|(f, p)| (f, p / by)).collect();
    let mut panels = Vec::new();
    for (road, r) in spectra {
        for (what, on, off) in [
            (
                "calculated profile, front - rear at the same place",
                &r.profile,
                &r.profile_approach,
            ),
            ("measured body acceleration", &r.body, &r.body_approach),
        ] {
            let (on, off) = (power(on), power(off));
            let by = top(&on);
            panels.push(Panel {
                caption: format!(
                    "10 m/s, {road} road, {what}: first frequency {f1:.2} Hz (the line)"
                ),
                series: vec![
                    series("on the deck", CALC, 2, scaled(on, by)),
                    series("on the approach", BODY, 1, scaled(off, by)),
                    series("", TRUE, 1, vec![(f1, 0.0), (f1, 1.0)]),
                ],
            });
        }
    }
    Figure {
        x_label: "frequency (Hz)".into(),
        y_label: "power / the deck's peak in the band".into(),
        panels,
        shade: Some((band.0, band.1, "band searched".into())),
    }
}

/// (position of the front axle, calculated and true change in mm).
type Change = (Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The change under the front axle, the calculated one less its drift.
fn change_points(b: &BridgeParams, healthy: &Run, damaged: &Run) -> Change {
    let x: Vec<f64> = damaged.samples.iter().map(|s| s.x[0]).collect();
    let diff = |f: &dyn Fn(&cosim::Sample) -> f64| -> Vec<f64> {
        damaged
            .samples
            .iter()
            .zip(&healthy.samples)
            .map(|(d, h)| f(d) - f(h))
            .collect()
    };
    let mm = |v: Vec<f64>| x.iter().zip(v).map(|(x, v)| (*x, v * 1e3)).collect();
    let found = near_deck(b, &x, &diff(&|s| s.y_est[0]));
    (mm(found), mm(diff(&|s| s.y_true[0])))
}

fn damage_figure(b: &BridgeParams, drawn: &[((f64, f64, f64), Change)]) -> Figure {
    let panels = drawn
        .iter()
        .map(|(zone, (found, truth))| Panel {
            caption: format!(
                "EI {:.0} % lower over {:.1}-{:.1} m (bridge {:.0}-{:.0} m): damaged - healthy pass, front axle",
                zone.2 * 100.0,
                zone.0,
                zone.1,
                b.start,
                b.end()
            ),
            series: vec![
                series("true change", TRUE, 1, truth.clone()),
                series("calculated change", CALC, 0, found.clone()),
            ],
        })
        .collect();
    Figure {
        x_label: "position of the front axle x (m)".into(),
        y_label: "loaded profile, damaged - healthy (mm)".into(),
        panels,
        shade: None,
    }
}

fn series(label: &str, color: RGBColor, width: u32, points: Vec<(f64, f64)>) -> Series {
    Series {
        label: label.to_string(),
        color,
        width,
        points,
    }
}
