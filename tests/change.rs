//! Change between campaigns on passes the estimator never saw the inside
//! of: the monolithic vehicle–track solver over an FRA class 6 geometry
//! with a soft zone at 60–65 m, noisy sensors, the Kalman smoother, each
//! pass on its own odometer; eight passes a campaign fused by `survey`, two
//! campaigns compared by `change::compare`.

use driveby_core::assess::change::{compare, ChangeOptions, Comparison, SurveyProfile};
use driveby_core::assess::survey::{survey, AlignOptions, GridProfile};
use driveby_core::estimate::kalman::{smooth_profile_pass, KalmanParams};
use driveby_core::numerics::random::white_noise;
use driveby_core::profile::geometry::GeometrySpec;
use driveby_core::profile::road::Profile;
use driveby_core::signal::band::resample;
use driveby_core::track::coupled::{Coupled, CoupledParams};
use driveby_core::track::rail::TrackParams;
use driveby_core::vehicle::halfcar::HalfCarParams;
use measured::{record, sci};

const DX: f64 = 0.02;

/// One pass of the paper's track vehicle over a line whose support has
/// lost `loss` at 60–65 m, estimated from noisy sensors and put on an
/// odometer that reads (x_true − offset) / scale.
fn pass(geometry: &Profile, loss: f64, seed: u64, offset: f64, scale: f64) -> GridProfile {
    let vehicle = HalfCarParams::TRACK;
    let params = CoupledParams {
        vehicle,
        track: TrackParams {
            damage_loss: loss,
            ..TrackParams::default()
        },
        ..CoupledParams::default()
    };
    let mut sim = Coupled::with_geometry(params, Some(geometry.clone())).unwrap();
    let mut run = vec![*sim.sample()];
    for _ in 0..4500 {
        run.push(sim.step(1e-3).unwrap());
    }
    let kalman = KalmanParams::default();
    let na = white_noise(seed, kalman.noise_acc, run.len());
    let np = white_noise(seed + 5000, kalman.noise_pitch_rate, run.len());
    let t: Vec<f64> = run.iter().map(|s| s.t).collect();
    let x: Vec<f64> = run.iter().map(|s| s.x[0]).collect();
    let acc: Vec<f64> = run
        .iter()
        .zip(&na)
        .map(|(s, e)| s.vehicle.acc_s() + e)
        .collect();
    let rate: Vec<f64> = run
        .iter()
        .zip(&np)
        .map(|(s, e)| s.vehicle.pitch_rate() + e)
        .collect();
    let est =
        smooth_profile_pass(vehicle, 0.5, kalman, &t, &x, &acc, &rate, (0.0, 0.0), false).unwrap();
    let odometer: Vec<f64> = x.iter().map(|x| (x - offset) / scale).collect();
    let y: Vec<f64> = est.iter().map(|e| e.smoothed.0).collect();
    GridProfile {
        x0: odometer[0],
        dx: DX,
        y: resample(&odometer, &y, DX).unwrap(),
        y_std: None,
    }
}

/// Eight passes with their own noise and odometers (offsets ±4 m, scales
/// ±0.4 %), fused.
fn campaign(geometry: &Profile, loss: f64, seed: u64) -> SurveyProfile {
    let odometers = [
        (0.0, 1.0),
        (2.3, 1.003),
        (-1.7, 0.997),
        (3.1, 1.002),
        (-2.9, 1.004),
        (1.2, 0.996),
        (-0.6, 1.001),
        (4.0, 0.998),
    ];
    let passes: Vec<GridProfile> = odometers
        .iter()
        .enumerate()
        .map(|(i, &(offset, scale))| pass(geometry, loss, seed + i as u64, offset, scale))
        .collect();
    let o = AlignOptions {
        max_offset: 5.0,
        ..AlignOptions::default()
    };
    let s = survey(&passes, &o).unwrap();
    let f = s.fused;
    SurveyProfile {
        x0: f.x[0],
        dx: DX,
        y: f.y,
        spread: f.spread,
    }
}

fn line() -> Profile {
    GeometrySpec::default().generate().unwrap()
}

fn describe(label: &str, c: &Comparison) {
    let finite: Vec<f64> = c.sigma.iter().copied().filter(|s| s.is_finite()).collect();
    let mean_sigma = finite.iter().sum::<f64>() / finite.len() as f64;
    eprintln!(
        "{label}: later onto earlier offset {:.3} m scale {:.5}; sigma {:.2e} m; changes {:?}",
        c.alignment.offset, c.alignment.scale, mean_sigma, c.changes
    );
}

const DRAWS: u64 = 4;

#[test]
fn a_soft_zone_going_from_20_to_50_percent_is_found() {
    let g = line();
    let (mut found, mut ends, mut weakest, mut smallest) = (0, 0.0f64, f64::MAX, f64::MAX);
    for draw in 0..DRAWS {
        let before = campaign(&g, 0.2, 100 + 10 * draw);
        let after = campaign(&g, 0.5, 200 + 10 * draw);
        let c = compare(&before, &after, &ChangeOptions::default()).unwrap();
        describe("20 % -> 50 %", &c);
        if let [ch] = c.changes[..] {
            if ch.end > 60.0 && ch.start < 65.0 {
                found += 1;
                ends = ends.max((ch.start - 60.0).abs()).max((ch.end - 65.0).abs());
                weakest = weakest.min(ch.z.abs());
                smallest = smallest.min(-ch.peak);
            }
        }
    }
    eprintln!("found {found}/{DRAWS}, ends within {ends:.2} m, weakest z {weakest:.1}, smallest sink {smallest:.2e} m");
    record("change_found", format!("{found}/{DRAWS}"));
    record("change_ends", format!("{ends:.2} m"));
    record("change_z", format!("{weakest:.1}"));
    record("change_sink", sci(smallest, 2));
    // Measured: 4/4, ends within 0.48 m, the weakest peak 9.4 sigma (the
    // threshold is 5), the loaded profile 2.6e-4 m lower at least (the
    // truth: 2.7e-4 m at 62 m).
    assert_eq!(found, DRAWS);
    assert!(ends < 1.0, "{ends}");
    assert!(smallest > 1.3e-4, "{smallest}");
    assert!(weakest > 7.0, "{weakest}");
}

#[test]
fn an_unchanged_line_reports_nothing() {
    let g = line();
    let mut worst: f64 = 0.0;
    let mut reported = 0;
    for draw in 0..DRAWS {
        let before = campaign(&g, 0.2, 300 + 10 * draw);
        let after = campaign(&g, 0.2, 400 + 10 * draw);
        let c = compare(&before, &after, &ChangeOptions::default()).unwrap();
        describe("20 % -> 20 %", &c);
        reported += c.changes.len();
        let (xw, zw) =
            c.x.iter()
                .zip(c.difference.iter().zip(&c.sigma))
                .filter(|(_, (_, s))| s.is_finite())
                .map(|(x, (d, s))| (*x, (d / s).abs()))
                .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        eprintln!(
            "  largest excursion {zw:.2} sigma at {xw:.1} m of {:.1}-{:.1} m",
            c.x[0],
            c.x[c.x.len() - 1]
        );
        worst = c
            .difference
            .iter()
            .zip(&c.sigma)
            .filter(|(_, s)| s.is_finite())
            .map(|(d, s)| (d / s).abs())
            .fold(worst, f64::max);
    }
    eprintln!(
        "unchanged line: {reported} changes reported, largest |difference| / sigma {worst:.2}"
    );
    record("change_unchanged_z", format!("{worst:.1}"));
    // Measured: none; the largest excursion 2.9 sigma against the threshold's 5.
    assert_eq!(reported, 0);
    assert!(worst < 4.0, "{worst}");
}
