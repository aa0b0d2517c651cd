//! A bus's ride (`tests/rides`: a stop every kilometre, the recorder
//! started in motion, noisy biased sensors) through `driveby estimate`'s
//! pipeline twice: whole, and cut into sections ([`SECTION_ROWS`], the
//! memory of one section whatever the ride's length). The sections must
//! give the profile the whole ride gives: against the truth in every 500 m
//! window, at the joins, in `y_hp`, and the biases.

#[path = "../../tests/rides/mod.rs"]
mod rides;

use std::fmt::Write as _;
use std::path::Path;

use driveby_app::estimate::{EstimateOptions, EstimateSummary, Surface};
use driveby_app::ride::{estimate_ride, filtered_in_blocks, plan, Block, SECTION_ROWS};
use driveby_core::signal::band::{
    band_pass, observable, remove_polynomial, rms, BAND, OBSERVABLE_CUT,
};
use measured::record;

/// The ride as `driveby estimate` reads it: time, sensors, position.
fn write_ride(path: &Path, m: &driveby_core::vehicle::sensors::Measured) {
    let mut text = String::from("time,acc_s,pitch_rate,position\n");
    for k in 0..m.t.len() {
        let _ = writeln!(
            text,
            "{:.3},{},{},{}",
            m.t[k], m.acc_s[k], m.pitch_rate[k], m.x_front[k]
        );
    }
    std::fs::write(path, text).unwrap();
}

/// The ride estimated with sections of `rows` samples: its blocks joined.
fn estimated(path: &Path, o: &EstimateOptions, rows: usize) -> (EstimateSummary, Block) {
    let plan = plan(path, o, rows).unwrap();
    let mut all = Block::default();
    let mut blocks = 0;
    let summary = estimate_ride(path, 0.0, o, &plan, &mut |b| {
        blocks += 1;
        all.x.extend(&b.x);
        all.y.extend(&b.y);
        all.y_hp.extend(&b.y_hp);
        all.band.extend(&b.band);
        Ok(())
    })
    .unwrap();
    eprintln!("{} sections, {blocks} blocks", plan.sections().len());
    (summary, all)
}

/// The truth on the grid x: the front axle's profile where it was.
fn truth_at(m: &driveby_core::vehicle::sensors::Measured, x: &[f64]) -> Vec<f64> {
    let keep: Vec<usize> = (0..m.t.len())
        .filter(|&k| k == 0 || m.x_front[k] > m.x_front[k - 1])
        .collect();
    let (xs, ys): (Vec<f64>, Vec<f64>) =
        keep.iter().map(|&k| (m.x_front[k], m.y_true[k].0)).unzip();
    x.iter()
        .map(|&x| {
            let i = xs.partition_point(|&v| v <= x).clamp(1, xs.len() - 1);
            let s = ((x - xs[i - 1]) / (xs[i] - xs[i - 1])).clamp(0.0, 1.0);
            ys[i - 1] + s * (ys[i] - ys[i - 1])
        })
        .collect()
}

/// The band error in each 500 m window, %, a cubic removed from each
/// window's error first (a constant bias is a vertical curve).
fn windows(x: &[f64], y: &[f64], truth: &[f64], grid: f64) -> Vec<f64> {
    let per = (500.0 / grid).round() as usize;
    let err: Vec<f64> = y.iter().zip(truth).map(|(a, b)| a - b).collect();
    (0..x.len() / per)
        .map(|w| {
            let r = w * per..(w + 1) * per;
            let e =
                band_pass(&remove_polynomial(&err[r.clone()], 3), grid, BAND.0, BAND.1).unwrap();
            let t = band_pass(&truth[r], grid, BAND.0, BAND.1).unwrap();
            100.0 * rms(&e) / rms(&t)
        })
        .collect()
}

#[test]
fn a_ride_in_sections_gives_the_profile_of_the_whole_ride() {
    let m = rides::bus_ride(3.0, 4);
    let dir = std::env::temp_dir().join(format!("driveby-long-ride-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ride.csv");
    write_ride(&path, &m);
    let o = EstimateOptions {
        with_std: false,
        ..EstimateOptions::defaults(Surface::Road)
    };
    let (whole_summary, whole) = estimated(&path, &o, usize::MAX);
    let (cut_summary, cut) = estimated(&path, &o, SECTION_ROWS);
    let sections = cut_summary.sections.as_ref().expect("the ride is cut");
    assert!(whole_summary.sections.is_none());
    // Every section within the bound, margins included.
    let p = plan(&path, &o, SECTION_ROWS).unwrap();
    assert!(p.sections().iter().all(|(_, (s, e))| e - s <= SECTION_ROWS));
    assert_eq!(sections.len(), p.sections().len() - skipped(&p, &m));
    // The same grid, point for point, and the same ride.
    assert_eq!(cut.x, whole.x);
    assert_eq!(cut_summary.samples, whole_summary.samples);
    assert_eq!(cut_summary.stops.len(), whole_summary.stops.len());
    for (a, b) in cut_summary.stops.iter().zip(&whole_summary.stops) {
        assert!((a.t_s - b.t_s).abs() < 1e-9 && (a.duration_s - b.duration_s).abs() < 1e-9);
    }
    let noise = cut_summary.noise_acc.0 / whole_summary.noise_acc.0 - 1.0;
    let grid = o.grid;
    let truth = truth_at(&m, &whole.x);
    let w_whole = windows(&whole.x, &whole.y, &truth, grid);
    let w_cut = windows(&cut.x, &cut.y, &truth, grid);
    // y_hp and the band against the truth's through the same filters
    // (the whole ride's ideal filters, the sections' in blocks: a long
    // record's band is not local), away from the ride's ends.
    let inner = (200.0 / grid) as usize..whole.x.len() - (200.0 / grid) as usize;
    let (true_hp, true_band) = (
        observable(&truth, grid, OBSERVABLE_CUT).unwrap(),
        band_pass(&truth, grid, BAND.0, BAND.1).unwrap(),
    );
    let (block_hp, block_band) = filtered_in_blocks(&truth, grid);
    let rel = |a: &[f64], b: &[f64]| {
        let d: Vec<f64> = a[inner.clone()]
            .iter()
            .zip(&b[inner.clone()])
            .map(|(u, v)| u - v)
            .collect();
        100.0 * rms(&d) / rms(&b[inner.clone()])
    };
    let hp = (rel(&cut.y_hp, &block_hp), rel(&whole.y_hp, &true_hp));
    let band = (rel(&cut.band, &block_band), rel(&whole.band, &true_band));
    let bias = (
        cut_summary.bias_estimate.unwrap(),
        whole_summary.bias_estimate.unwrap(),
    );
    eprintln!(
        "{} samples, {} sections: 500 m windows whole {w_whole:.2?} %, in sections {w_cut:.2?} %; y_hp off the truth's by {:.2} % in sections, {:.2} % whole; the band by {:.2} %, {:.2} %; noise {:+.2e}; biases {:?} against {:?} (true 0.05, 5e-4)",
        m.t.len(),
        sections.len(),
        hp.0,
        hp.1,
        band.0,
        band.1,
        noise,
        bias.0,
        bias.1
    );
    let worst = |w: &[f64]| w.iter().copied().fold(0.0, f64::max);
    record(
        "ride_sections",
        format!(
            "{:.2} % (whole {:.2} %); the band {:.1} % (whole {:.1} %), y_hp {:.1} % (whole {:.1} %)",
            worst(&w_cut),
            worst(&w_whole),
            band.0,
            band.1,
            hp.0,
            hp.1
        ),
    );
    assert_eq!(w_cut.len(), w_whole.len());
    // Measured: the worst window 1.43 % whole, 1.44 % in sections; the
    // band 1.22 % off the truth's either way, y_hp 3.46 % against 3.47 %;
    // the noise 6.3e-4 apart; the biases 5e-6 and 3.9e-7 off the truth
    // (the whole ride's 3e-6 and 9.5e-8: a section without a stop cannot
    // tell its biases from a vertical curve, and weighs as much).
    assert!(
        worst(&w_cut) < 1.2 * worst(&w_whole) && worst(&w_cut) < 2.9,
        "{w_cut:?}"
    );
    assert!(
        band.0 < 1.1 * band.1 && hp.0 < 1.1 * hp.1,
        "{band:?} {hp:?}"
    );
    assert!(noise.abs() < 2e-3, "{noise}");
    assert!(
        (bias.0 .0 - 0.05).abs() < 1e-5 && (bias.0 .1 - 5e-4).abs() < 8e-7,
        "{bias:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The sections the bus stood through (they give no profile of their own).
fn skipped(p: &driveby_app::ride::Plan, m: &driveby_core::vehicle::sensors::Measured) -> usize {
    p.sections()
        .iter()
        .filter(|(_, (s, e))| m.x_front[e - 1] - m.x_front[*s] < 16.0 * 0.02)
        .count()
}
