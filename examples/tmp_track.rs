use driveby_core::coupled::{Coupled, CoupledParams};
use driveby_core::halfcar::HalfCarParams;
use driveby_core::kalman::{smooth_profile, KalmanParams};
use driveby_core::road::white_noise;
use driveby_core::track::TrackParams;

fn run(track: TrackParams) -> Vec<driveby_core::coupled::CoupledSample> {
    let mut sim = Coupled::new(CoupledParams {
        track,
        ..CoupledParams::default()
    })
    .unwrap();
    let mut out = vec![*sim.sample()];
    for _ in 0..4500 {
        out.push(sim.step(1e-3).unwrap());
    }
    out
}
fn est(r: &[driveby_core::coupled::CoupledSample], seed: u64, k: KalmanParams) -> Vec<(f64, f64)> {
    let t: Vec<f64> = r.iter().map(|s| s.t).collect();
    let na = white_noise(seed, 0.02, t.len());
    let nr = white_noise(seed + 1, 1e-3, t.len());
    let acc: Vec<f64> = r
        .iter()
        .zip(&na)
        .map(|(s, n)| s.vehicle.acc_s() + n)
        .collect();
    let rate: Vec<f64> = r
        .iter()
        .zip(&nr)
        .map(|(s, n)| s.vehicle.pitch_rate() + n)
        .collect();
    smooth_profile(
        HalfCarParams::TRACK,
        0.5,
        k,
        &t,
        &acc,
        &rate,
        (r[0].w[0], r[0].w[1]),
    )
    .unwrap()
    .iter()
    .map(|s| s.smoothed)
    .collect()
}
fn median_res(y: &[f64], w: usize) -> Vec<f64> {
    (0..y.len())
        .map(|i| {
            let lo = i.saturating_sub(w / 2);
            let hi = (i + w / 2 + 1).min(y.len());
            let mut v = y[lo..hi].to_vec();
            v.sort_by(f64::total_cmp);
            y[i] - v[v.len() / 2]
        })
        .collect()
}
fn mavg(y: &[f64], w: usize) -> Vec<f64> {
    (0..y.len())
        .map(|i| {
            let lo = i.saturating_sub(w / 2);
            let hi = (i + w / 2 + 1).min(y.len());
            y[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        })
        .collect()
}
fn zone(x: &[f64], s: &[f64]) -> (f64, f64, f64) {
    let (im, &pk) = s
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    let mut lo = im;
    while lo > 0 && s[lo - 1] < 0.5 * pk {
        lo -= 1;
    }
    let mut hi = im;
    while hi + 1 < s.len() && s[hi + 1] < 0.5 * pk {
        hi += 1;
    }
    (x[lo], x[hi], pk)
}
fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    let j = x.partition_point(|&v| v <= at).clamp(1, x.len() - 1);
    let t = ((at - x[j - 1]) / (x[j] - x[j - 1])).clamp(0.0, 1.0);
    y[j - 1] + t * (y[j] - y[j - 1])
}
fn boxfit(x: &[f64], r: &[f64]) -> (f64, f64, f64) {
    let n = r.len();
    let mut pre = vec![0.0; n + 1];
    for i in 0..n {
        pre[i + 1] = pre[i] + r[i];
    }
    let (im, _) = r
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    let span = 750usize; // 15 m
    let (lo0, hi0) = (im.saturating_sub(span), (im + span).min(n - 1));
    let mut best = (0.0, 0usize, 0usize);
    for s in lo0..=im {
        for e in im..=hi0 {
            let sum = pre[e + 1] - pre[s];
            let len = (e + 1 - s) as f64;
            let gain = sum * sum / len; // reduction of the squared misfit by a box of mean depth
            if sum < 0.0 && gain > best.0 {
                best = (gain, s, e);
            }
        }
    }
    (
        x[best.1],
        x[best.2],
        (pre[best.2 + 1] - pre[best.1]) / ((best.2 + 1 - best.1) as f64),
    )
}
fn main() {
    let h = run(TrackParams::default());
    let d = run(TrackParams::paper_damaged());
    for gd in [1e-7, 3e-8] {
        for seed in [1u64, 11, 21, 31, 41] {
            let k = KalmanParams {
                noise_acc: 0.02,
                noise_pitch_rate: 1e-3,
                prior_gd_n0: gd,
                ..KalmanParams::default()
            };
            let eh = est(&h, seed, k);
            let ed = est(&d, seed + 2, k);
            let x1: Vec<f64> = d.iter().map(|s| s.x[0]).collect();
            let x2: Vec<f64> = d.iter().map(|s| s.x[1]).collect();
            let mut res2 = vec![];
            let mut res1 = vec![];
            for a in 0..2 {
                let pick = |v: &Vec<(f64, f64)>| -> Vec<f64> {
                    v.iter().map(|p| if a == 0 { p.0 } else { p.1 }).collect()
                };
                let (yh, yd) = (pick(&eh), pick(&ed));
                let diff: Vec<f64> = yd.iter().zip(&yh).map(|(a, b)| a - b).collect();
                res2.push(median_res(&diff, 1000));
                res1.push(median_res(&yd, 1000));
            }
            // Both axles at the front axle's positions (where the rear has been).
            let n = x1.iter().take_while(|&&x| x <= *x2.last().unwrap()).count();
            let comb = |r: &Vec<Vec<f64>>| -> Vec<f64> {
                (0..n)
                    .map(|i| 0.5 * (r[0][i] + interp(&x2, &r[1], x1[i])))
                    .collect()
            };
            let z2 = zone(&x1[..n], &mavg(&comb(&res2), 100));
            let z1 = zone(&x1[..n], &mavg(&comb(&res1), 100));
            let b2 = boxfit(&x1[..n], &comb(&res2));
            let b1 = boxfit(&x1[..n], &comb(&res1));
            println!(
                "   boxfit: two {:.2}..{:.2} {:.3} | single {:.2}..{:.2} {:.3}",
                b2.0,
                b2.1,
                b2.2 * 1e3,
                b1.0,
                b1.1,
                b1.2 * 1e3
            );
            println!("Gd {gd:e} seed {seed}: two passes {:.2}..{:.2} peak {:.3} mm | single {:.2}..{:.2} peak {:.3} mm", z2.0, z2.1, z2.2*1e3, z1.0, z1.1, z1.2*1e3);
        }
    }
}
