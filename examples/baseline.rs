//! The paper's road case solved twice: by the direct method and by the
//! cross-entropy optimisation it replaces. Prints one JSON object with the
//! wall time, RMS and max error of each, their errors in the 1–30 m band,
//! the forward simulations CE needed and the speed ratio.
//! `scripts/bench.sh` runs it for docs/benchmarks.md.
//!
//! `cargo run --release --features baseline --example baseline -- [METRES] [plain|prior] [SEED]`
//!
//! By default CE carries the smoothness prior of the Kalman estimator's
//! ISO 8608 road (the one that converges); `plain` runs it without.
//! BASELINE_CSV=path also writes the CE profile and the truth per sample.

use std::time::Instant;

use driveby_core::estimate::baseline::{self, CrossEntropy};
use driveby_core::estimate::inverse::estimate_profile;
use driveby_core::estimate::kalman::KalmanParams;
use driveby_core::profile::road::RoadSpec;
use driveby_core::signal::band::{band_error, BAND};
use driveby_core::vehicle::halfcar::{simulate_rigid, HalfCarParams};

const DT: f64 = 1e-3;
const SPEED: f64 = 20.0;

fn errors(est: &[(f64, f64)], y1: &[f64], y2: &[f64]) -> (f64, f64) {
    let mut sq = 0.0;
    let mut max: f64 = 0.0;
    for ((a, b), (t1, t2)) in est.iter().zip(y1.iter().zip(y2)) {
        sq += (a - t1).powi(2) + (b - t2).powi(2);
        max = max.max((a - t1).abs()).max((b - t2).abs());
    }
    ((sq / (2 * est.len()) as f64).sqrt(), max)
}

/// Band error of each axle, % of the true profile's band RMS.
fn band_percent(x: &[f64], est: &[(f64, f64)], y1: &[f64], y2: &[f64]) -> [f64; 2] {
    let axle = |pick: fn(&(f64, f64)) -> f64, truth: &[f64]| {
        let e: Vec<f64> = est.iter().map(pick).collect();
        let (err, rms) = band_error(x, &e, truth, SPEED * DT, BAND).expect("band filter");
        100.0 * err / rms
    };
    [axle(|p| p.0, y1), axle(|p| p.1, y2)]
}

fn main() {
    let arg = |i: usize| std::env::args().nth(i);
    let metres: f64 = arg(1).and_then(|s| s.parse().ok()).unwrap_or(100.0);
    let plain = arg(2).as_deref() == Some("plain");
    let p = HalfCarParams::ROAD;
    let road = RoadSpec::default().generate().expect("default road");
    let x0 = p.wheelbase() + 1.0;
    let n = (metres / (SPEED * DT)).round() as usize;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * DT).collect();
    let x: Vec<f64> = t.iter().map(|t| x0 + SPEED * t).collect();
    let at = |x: f64| road.elevation(x).expect("on the road");
    let y1: Vec<f64> = x.iter().map(|x| at(*x)).collect();
    let y2: Vec<f64> = x.iter().map(|x| at(x - p.wheelbase())).collect();
    let states = simulate_rigid(p, 0.5, &t, &y1, &y2).expect("forward run");
    let acc: Vec<f64> = states.iter().map(|s| s.acc_s()).collect();
    let rate: Vec<f64> = states.iter().map(|s| s.pitch_rate()).collect();
    let profile_rms = (y1.iter().map(|y| y * y).sum::<f64>() / y1.len() as f64).sqrt();

    let start = Instant::now();
    let direct = estimate_profile(p, 0.5, &t, &acc, &rate, (y1[0], y2[0])).expect("direct");
    let direct_s = start.elapsed().as_secs_f64();
    let (direct_rms, direct_max) = errors(&direct, &y1, &y2);

    // The increment of the ISO 8608 road prior per time point (the prior
    // the Kalman estimator uses), the measurements trusted to 1e-4 of
    // their RMS: the best of 1e-5, 1e-4, 3e-4, 1e-3 and 1e-2 over 10 m.
    let increment = (KalmanParams::default().increment_variance_per_metre() * SPEED * DT).sqrt();
    let ce = CrossEntropy {
        prior: (!plain).then_some((1e-4, increment)),
        seed: arg(3)
            .and_then(|s| s.parse().ok())
            .unwrap_or(CrossEntropy::default().seed),
        ..CrossEntropy::default()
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
    // The 1–30 m band needs a pass of at least its longest wave.
    let bands = (metres >= 2.0 * BAND.1).then(|| {
        (
            band_percent(&x, &direct, &y1, &y2),
            band_percent(&x, &opt.profile, &y1, &y2),
        )
    });
    let json_pair = |b: Option<[f64; 2]>| match b {
        Some([a, b]) => format!("[{a:e}, {b:e}]"),
        None => "null".into(),
    };
    let prior = match ce.prior {
        Some((noise, inc)) => format!("[{noise:e}, {inc:e}]"),
        None => "null".into(),
    };
    println!(
        "{{\"metres\": {metres}, \"samples\": {n}, \"profile_rms_m\": {profile_rms:e}, \
         \"direct\": {{\"wall_s\": {direct_s:e}, \"rms_error_m\": {direct_rms:e}, \"max_error_m\": {direct_max:e}, \
         \"band_error_percent\": {}}}, \
         \"cross_entropy\": {{\"wall_s\": {ce_s:e}, \"rms_error_m\": {ce_rms:e}, \"max_error_m\": {ce_max:e}, \
         \"band_error_percent\": {}, \"prior\": {prior}, \
         \"forward_simulations\": {}, \"forward_steps\": {}, \"segment\": {}, \"stride\": {}, \"keep\": {}, \"trials\": {}, \"elite\": {}}}, \
         \"speed_ratio\": {:e}}}",
        json_pair(bands.map(|b| b.0)),
        json_pair(bands.map(|b| b.1)),
        opt.forward_simulations,
        opt.forward_steps,
        ce.segment,
        ce.stride,
        ce.keep,
        ce.trials,
        ce.elite,
        ce_s / direct_s
    );
}
