//! The bridge's first frequency from the passing vehicle (the indirect
//! method): the calculated profile's front − rear difference at the same
//! place, and the body's acceleration, each against the approach.

use driveby_core::signal::spectrum::{amplitude_spectrum, excess_peak_frequency};
use driveby_core::track::bridge::BridgeParams;
use driveby_core::HalfCarParams;
use serde::Serialize;

use super::{on_deck, BODY, CALC, TRUE};
use crate::cosim::Run;
use crate::plot::{Figure, Panel, Series};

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

/// The calculated profile's and the body acceleration's records of a
/// pass: on the deck, and over as long a stretch of the approach.
#[derive(Debug, Clone, Default)]
pub(super) struct Records {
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
pub(super) fn records(b: &BridgeParams, run: &Run) -> Records {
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
pub(super) fn frequency_row(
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

/// The spectra the frequency is read from at 10 m/s: each record's power
/// on the deck and on the approach, normalised to the deck's peak in the
/// band, with the bridge's first frequency marked.
pub(super) fn spectrum_figure(
    spectra: &[(&str, Records)],
    f1: f64,
    band: (f64, f64),
    dt: f64,
) -> Figure {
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
                    Series::new("on the deck", CALC, 2, scaled(on, by)),
                    Series::new("on the approach", BODY, 1, scaled(off, by)),
                    Series::new("", TRUE, 1, vec![(f1, 0.0), (f1, 1.0)]),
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
