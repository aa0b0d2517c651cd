//! The paper's road case solved twice: by the direct method and by the
//! cross-entropy optimisation it replaces. Prints one JSON object with the
//! wall time, RMS and max error of each, the forward simulations CE needed
//! and the speed ratio. `scripts/bench.sh` runs it for docs/benchmarks.md.
//!
//! `cargo run --release --features baseline --example baseline -- [METRES]`

use std::time::Instant;

use driveby_core::baseline::{self, CrossEntropy};
use driveby_core::halfcar::{simulate_rigid, HalfCarParams};
use driveby_core::inverse::estimate_profile;
use driveby_core::road::RoadSpec;

fn errors(est: &[(f64, f64)], y1: &[f64], y2: &[f64]) -> (f64, f64) {
    let mut sq = 0.0;
    let mut max: f64 = 0.0;
    for ((a, b), (t1, t2)) in est.iter().zip(y1.iter().zip(y2)) {
        sq += (a - t1).powi(2) + (b - t2).powi(2);
        max = max.max((a - t1).abs()).max((b - t2).abs());
    }
    ((sq / (2 * est.len()) as f64).sqrt(), max)
}

fn main() {
    let metres: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100.0);
    let p = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().expect("default road");
    let x0 = p.wheelbase() + 1.0;
    let n = (metres / 0.02).round() as usize;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * 1e-3).collect();
    let at = |x: f64| road.elevation(x).expect("on the road");
    let y1: Vec<f64> = t.iter().map(|t| at(x0 + 20.0 * t)).collect();
    let y2: Vec<f64> = t
        .iter()
        .map(|t| at(x0 + 20.0 * t - p.wheelbase()))
        .collect();
    let states = simulate_rigid(p, 0.5, &t, &y1, &y2).expect("forward run");
    let acc: Vec<f64> = states.iter().map(|s| s.acc_s()).collect();
    let rate: Vec<f64> = states.iter().map(|s| s.pitch_rate()).collect();
    let profile_rms = (y1.iter().map(|y| y * y).sum::<f64>() / y1.len() as f64).sqrt();

    let start = Instant::now();
    let direct = estimate_profile(p, 0.5, &t, &acc, &rate, (y1[0], y2[0])).expect("direct");
    let direct_s = start.elapsed().as_secs_f64();
    let (direct_rms, direct_max) = errors(&direct, &y1, &y2);

    // Optional overrides: METRES TRIALS ELITE SEGMENT KEEP SMOOTHING SPREAD STRIDE.
    let arg = |i: usize| std::env::args().nth(i).and_then(|s| s.parse::<f64>().ok());
    let d = CrossEntropy::default();
    let ce = CrossEntropy {
        trials: arg(2).map_or(d.trials, |x| x as usize),
        elite: arg(3).map_or(d.elite, |x| x as usize),
        segment: arg(4).map_or(d.segment, |x| x as usize),
        keep: arg(5).map_or(d.keep, |x| x as usize),
        smoothing: arg(6).unwrap_or(d.smoothing),
        initial_spread: arg(7).unwrap_or(d.initial_spread),
        stride: arg(8).map_or(d.stride, |x| x as usize),
        ..d
    };
    let start = Instant::now();
    let opt = baseline::estimate(p, 0.5, &t, &acc, &rate, (y1[0], y2[0]), &ce).expect("CE");
    let ce_s = start.elapsed().as_secs_f64();
    let (ce_rms, ce_max) = errors(&opt.profile, &y1, &y2);
    if let Some(path) = std::env::var_os("BASELINE_CSV") {
        let rows: String = opt
            .profile
            .iter()
            .zip(y1.iter().zip(&y2))
            .map(|((a, b), (c, d))| format!("{a},{b},{c},{d}\n"))
            .collect();
        std::fs::write(path, rows).expect("BASELINE_CSV is writable");
    }

    println!(
        "{{\"metres\": {metres}, \"samples\": {n}, \"profile_rms_m\": {profile_rms:e}, \
         \"direct\": {{\"wall_s\": {direct_s:e}, \"rms_error_m\": {direct_rms:e}, \"max_error_m\": {direct_max:e}}}, \
         \"cross_entropy\": {{\"wall_s\": {ce_s:e}, \"rms_error_m\": {ce_rms:e}, \"max_error_m\": {ce_max:e}, \
         \"forward_simulations\": {}, \"forward_steps\": {}, \"segment\": {}, \"stride\": {}, \"keep\": {}, \"trials\": {}, \"elite\": {}}}, \
         \"speed_ratio\": {:e}}}",
        opt.forward_simulations, opt.forward_steps, ce.segment, ce.stride, ce.keep, ce.trials, ce.elite, ce_s / direct_s
    );
}
