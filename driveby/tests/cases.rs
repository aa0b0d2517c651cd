//! The master's bars, through the built FMUs (./build_fmu.sh first; FMU_DIR
//! overrides the folder).

use std::path::PathBuf;
use std::process::Command;

use driveby::cases;
use driveby::cosim::{Coupling, Options, RoadOptions, TrackOptions};
use driveby::estimation::Estimation;
use driveby::Error;
use driveby_app::estimate::Method;
use driveby_core::HalfCarParams;
use measured::{record, sci};

fn fmu_dir() -> PathBuf {
    std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")))
}

fn out(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("driveby-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn options() -> Options {
    driveby::fmu::install_logger();
    Options {
        fmu_dir: fmu_dir(),
        speed: 20.0,
        dt: 1e-3,
        x_start: None,
        x_end: None,
        vehicle_file: None,
        progress: false,
        speed_profile: None,
        estimation: Estimation::default(),
    }
}

fn noisy(method: Method, noise_acc: f64, noise_pitch_rate: f64, seed: u64) -> Options {
    Options {
        estimation: Estimation {
            method,
            noise_acc,
            noise_pitch_rate,
            seed,
            ..Estimation::default()
        },
        ..options()
    }
}

fn road_options() -> RoadOptions {
    RoadOptions {
        gd_n0: 8e-6,
        seed: 1,
        profile: None,
    }
}

/// The bar of an exact coupling against the monolithic solution: the two
/// differ only in the order of their sums, which moves the last bits of
/// each step, so 32 ulps a step over the run on the rail's displacement
/// (not twice the last run: a reordered sum must not break it).
fn round_off(run: &driveby::run::Run) -> f64 {
    let wmax = run
        .samples
        .iter()
        .flat_map(|s| s.y_true)
        .fold(0.0, |m: f64, w| m.max(w.abs()));
    32.0 * run.samples.len() as f64 * f64::EPSILON * wmax
}

fn track_options(coupling: Coupling, loss: f64) -> TrackOptions {
    TrackOptions {
        length: 140.0,
        damage_start: 60.0,
        damage_end: 65.0,
        damage_loss: loss,
        coupling,
        tolerance: 1e-15,
        max_passes: 50,
        window: 0.0,
        geometry_class: 0,
        geometry_file: None,
    }
}

#[test]
fn road_case_recovers_the_profile_and_writes_its_files() {
    let dir = out("road");
    let r = cases::road(&options(), &road_options(), &dir).unwrap();
    eprintln!(
        "road: max error {:?} m over {} steps",
        r.run.max_profile_error_m, r.run.steps
    );
    assert_eq!(r.run.steps, 5000);
    let worst = r.run.max_profile_error_m[0].max(r.run.max_profile_error_m[1]);
    record("driveby_road", sci(worst, 2));
    assert!(worst <= 4e-9, "{worst:e}");
    for (f, min) in [
        ("road.csv", 100_000),
        ("road.json", 200),
        ("road.png", 10_000),
        ("road.svg", 10_000),
    ] {
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() > min, "{f}");
    }
    let csv = std::fs::read_to_string(dir.join("road.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5002);
}

#[test]
fn track_case_matches_the_rail_and_the_monolithic_solver() {
    let dir = out("track");
    let (r, _) = cases::track(&options(), &track_options(Coupling::Iterate, 0.0), &dir).unwrap();
    eprintln!(
        "track iterate: estimate vs rail {:?} m, vs monolithic {:?} m, passes {:.2} (max {})",
        r.run.max_profile_error_m,
        r.monolithic_distance_m,
        r.coupling.mean_passes,
        r.coupling.max_passes
    );
    let vs_rail = r.run.max_profile_error_m[0].max(r.run.max_profile_error_m[1]);
    let vs_monolithic = r.monolithic_distance_m[0].max(r.monolithic_distance_m[1]);
    record("driveby_track_rail", sci(vs_rail, 2));
    record("driveby_track_monolithic", sci(vs_monolithic, 2));
    record(
        "driveby_track_passes",
        format!("{:.1} passes per point", r.coupling.mean_passes),
    );
    assert!(vs_rail <= 2e-12, "{vs_rail:e}");
    assert!(vs_monolithic <= 1e-15, "{vs_monolithic:e}");
    assert!(r.coupling.max_passes < 50);

    // One pass per point is an approximation: clearly off the monolithic
    // solution, yet stable. Gauss-Seidel lags nothing but the forces'
    // last correction (~2 um); Jacobi lags both sides a step (~60 um,
    // about a tenth of the 0.54 mm static deflection).
    for (mode, bound) in [(Coupling::GaussSeidel, 1e-5), (Coupling::Jacobi, 1e-4)] {
        let (s, _) = cases::track(
            &options(),
            &track_options(mode, 0.0),
            &out("track-one-pass"),
        )
        .unwrap();
        let d = s.monolithic_distance_m[0].max(s.monolithic_distance_m[1]);
        eprintln!(
            "track {mode:?}: vs monolithic {:?} m",
            s.monolithic_distance_m
        );
        record(&format!("driveby_track_{mode:?}"), sci(d, 2));
        assert!(d > 1e-9 && d < bound, "{mode:?}: {d:e}");
        assert_eq!(s.coupling.max_passes, 1);
    }
}

#[test]
fn track_case_on_a_class_6_geometry_matches_the_monolithic_solver() {
    // The Track FMU makes the geometry from its parameters, the monolithic
    // reference from the core's spec: both must ride the same rail top.
    let mut t = track_options(Coupling::Iterate, 0.0);
    t.geometry_class = 6;
    let (r, run) = cases::track(&options(), &t, &out("track-geometry")).unwrap();
    let vs_monolithic = r.monolithic_distance_m[0].max(r.monolithic_distance_m[1]);
    let vs_rail = r.run.max_profile_error_m[0].max(r.run.max_profile_error_m[1]);
    eprintln!(
        "track class 6: vs monolithic {vs_monolithic:e} m, estimate vs rail top {vs_rail:e} m"
    );
    record("driveby_track_geometry_monolithic", sci(vs_monolithic, 2));
    record("driveby_track_geometry_rail", sci(vs_rail, 2));
    // Measured 1.4e-14 m and 6.7e-10 m: with millimetres of geometry the
    // inverse's round-off is that of the road case, not the flat rail's 5e-13 m.
    // The iteration stops within its tolerance, the rest is round-off.
    assert!(
        vs_monolithic <= t.tolerance + round_off(&run),
        "{vs_monolithic:e}"
    );
    assert!(vs_rail <= 1.5e-9, "{vs_rail:e}");

    // The same geometry as a measured file (`--geometry-file`): written
    // at full precision, it is the same rail to the bit, in the FMU and in
    // the monolithic reference alike.
    let g = driveby_core::profile::geometry::GeometrySpec {
        class: 6,
        length: t.length,
        ..Default::default()
    }
    .generate()
    .unwrap();
    let dir = out("track-geometry-file");
    let file = dir.join("geometry.csv");
    let mut csv = String::from("x,y\n");
    for (x, y) in g.xs().iter().zip(g.ys()) {
        csv += &format!("{x},{y}\n");
    }
    std::fs::write(&file, csv).unwrap();
    let f = TrackOptions {
        geometry_class: 0,
        geometry_file: Some(file),
        ..t
    };
    let (rf, _) = cases::track(&options(), &f, &dir).unwrap();
    assert_eq!(rf.run.max_profile_error_m, r.run.max_profile_error_m);
    assert_eq!(rf.monolithic_distance_m, r.monolithic_distance_m);
}
#[test]
fn jacobian_coupling_is_monolithic_in_one_pass() {
    // The units exchange their interface Jacobians once per point and each
    // solves the same 2x2 contact problem: exact for these linear units.
    let (s, run) = cases::track(
        &options(),
        &track_options(Coupling::Jacobian, 0.0),
        &out("track-jacobian"),
    )
    .unwrap();
    let d = s.monolithic_distance_m[0].max(s.monolithic_distance_m[1]);
    eprintln!(
        "track Jacobian: vs monolithic {:?} m",
        s.monolithic_distance_m
    );
    record("driveby_track_Jacobian", sci(d, 2));
    // Measured 3.4e-16 m (iterating to 1e-15 m gives 2.7e-15 m).
    assert!(d <= round_off(&run), "{d:e}");
    assert_eq!(s.coupling.max_passes, 1);
}

#[test]
fn damage_case_finds_the_zone_both_ways() {
    let d = cases::damage(
        &options(),
        &track_options(Coupling::Iterate, 0.5),
        &out("damage"),
        None,
    )
    .unwrap();
    for (how, zones) in [
        ("difference", d.zone_from_difference),
        ("single pass", d.zone_single_pass),
    ] {
        let (mut start, mut end) = (f64::INFINITY, f64::NEG_INFINITY);
        for (a, z) in zones.iter().enumerate() {
            let z = z.unwrap_or_else(|| panic!("{how}, axle {}: no zone", a + 1));
            eprintln!(
                "damage {how}, axle {}: {:.3}-{:.3} m, peak {:.4} mm",
                a + 1,
                z.start,
                z.end,
                z.peak * 1e3
            );
            assert!(
                (z.start - 60.0).abs() <= 0.6 && (z.end - 65.0).abs() <= 0.6,
                "{how}, axle {}",
                a + 1
            );
            assert!((-0.45e-3..=-0.3e-3).contains(&z.peak));
            (start, end) = (start.min(z.start), end.max(z.end));
        }
        record(
            &format!("driveby_damage_{}", how.replace(' ', "_")),
            format!("{start:.2}–{end:.2} m"),
        );
    }
}

#[test]
fn healthy_track_shows_no_single_pass_zone() {
    // The single-pass detector on the healthy pass must stay silent.
    let (_, run) = cases::track(
        &options(),
        &track_options(Coupling::Iterate, 0.0),
        &out("silent"),
    )
    .unwrap();
    for a in 0..2 {
        let x: Vec<f64> = run.samples.iter().map(|s| s.x[a]).collect();
        let y: Vec<f64> = run.samples.iter().map(|s| s.y_est[a]).collect();
        let r = driveby_core::signal::stats::residual_from_median(&y, 1000);
        let deepest = r.iter().copied().fold(0.0, f64::min);
        eprintln!(
            "healthy single pass, axle {}: deepest residual {:.4} mm",
            a + 1,
            deepest * 1e3
        );
        assert!(
            driveby_core::assess::damage::zone(&x, &r).is_none(),
            "axle {}",
            a + 1
        );
    }
}

#[test]
fn vehicle_overrides_reach_both_fmus() {
    let dir = out("params");
    let file = dir.join("heavier.json");
    std::fs::write(&file, r#"{"m_s": 18000, "K_s2": 1.2e6}"#).unwrap();
    let o = Options {
        vehicle_file: Some(file),
        ..options()
    };
    let r = cases::road(&o, &road_options(), &dir).unwrap();
    // Both the car and the estimator use the new vehicle, or this would be off by mm.
    assert!(r.run.max_profile_error_m.iter().all(|e| *e <= 1e-8));
    let plain = out("params-default");
    cases::road(&options(), &road_options(), &plain).unwrap();
    let column = |d: &PathBuf| -> Vec<String> {
        let csv = std::fs::read_to_string(d.join("road.csv")).unwrap();
        csv.lines()
            .skip(2)
            .take(50)
            .map(|l| l.split(',').nth(7).unwrap().to_string())
            .collect()
    };
    assert_ne!(
        column(&dir),
        column(&plain),
        "acc_s must change with the vehicle"
    );
}

#[test]
fn bad_inputs_are_one_clear_error() {
    let missing = Options {
        fmu_dir: PathBuf::from("/nonexistent"),
        ..options()
    };
    assert!(matches!(
        cases::road(&missing, &road_options(), &out("bad")),
        Err(Error::MissingFmu(_))
    ));

    let dir = out("bad-params");
    let file = dir.join("bad.toml");
    std::fs::write(&file, "m_z = 1.0\n").unwrap();
    let o = Options {
        vehicle_file: Some(file.clone()),
        ..options()
    };
    match cases::road(&o, &road_options(), &dir) {
        Err(Error::Input(m)) => assert!(m.contains("unknown vehicle parameter m_z"), "{m}"),
        other => panic!("{other:?}"),
    }
    std::fs::write(&file, "m_s = -5.0\n").unwrap();
    match cases::road(&o, &road_options(), &dir) {
        Err(Error::Input(m)) => assert!(m.contains("m_s"), "{m}"),
        other => panic!("{other:?}"),
    }
    // A step that fails inside an FMU: the front axle runs off the 140 m rail.
    let far = Options {
        x_end: Some(150.0),
        ..options()
    };
    match cases::track(
        &far,
        &track_options(Coupling::Iterate, 0.0),
        &out("off-rail"),
    ) {
        Err(Error::Call { fmu, message, .. }) => {
            assert_eq!(fmu, "Track");
            assert!(message.contains("outside the rail"), "{message}");
        }
        other => panic!("{:?}", other.map(|r| r.0)),
    }
}

#[test]
fn the_binary_fails_with_one_line_and_a_non_zero_exit() {
    let o = Command::new(env!("CARGO_BIN_EXE_driveby"))
        .args(["road", "--quiet", "--fmu-dir", "/nonexistent", "--out"])
        .arg(out("cli"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("driveby: /nonexistent/Road.fmu: FMU not found"),
        "{err}"
    );
}

#[test]
fn noise_free_band_errors_of_kalman_and_direct() {
    let direct = cases::road(&options(), &road_options(), &out("band-direct")).unwrap();
    let kalman = cases::road(
        &noisy(Method::Kalman, 0.0, 0.0, 1),
        &road_options(),
        &out("band-kalman"),
    )
    .unwrap();
    eprintln!(
        "noise-free 1-30 m band error: direct {:?} m, kalman {:?} m (band RMS {:?} m)",
        direct.estimation.band_error_m,
        kalman.estimation.band_error_m,
        kalman.estimation.band_rms_m
    );
    let pair = |e: [f64; 2]| format!("{} / {} m", sci(e[0], 2), sci(e[1], 2));
    record(
        "driveby_noise_free_direct",
        pair(direct.estimation.band_error_m),
    );
    record(
        "driveby_noise_free_kalman",
        pair(kalman.estimation.band_error_m),
    );
    for a in 0..2 {
        assert!(direct.estimation.band_error_m[a] <= 1e-8);
        assert!(kalman.estimation.band_error_m[a] <= 1e-5);
        assert!(kalman.estimation.band_rms_m[a] > 1e-3);
    }
}

#[test]
fn kalman_meets_the_band_bars_on_a_noisy_road_where_direct_fails() {
    for (na, nr, bar) in [(0.01, 1e-4, 10.0), (0.001, 1e-5, 2.0)] {
        let run = |m| {
            cases::road(&noisy(m, na, nr, 3), &road_options(), &out("noisy-road"))
                .unwrap()
                .estimation
        };
        let (k, d, g) = (
            run(Method::Kalman),
            run(Method::Direct),
            run(Method::Damped),
        );
        eprintln!(
            "noise {na} m/s2, {nr} rad/s, band error %: kalman {:?} (per axle {:?}, fixed lag vs offline {:?}), direct {:?}, damped {:?}",
            k.band_error_percent,
            k.per_axle_band_error_percent.unwrap(),
            k.fixed_lag_vs_offline_percent.unwrap(),
            d.band_error_percent,
            g.band_error_percent
        );
        let percent =
            |e: [f64; 2], digits: usize| format!("{:.digits$} / {:.digits$} %", e[0], e[1]);
        let magnitude = |e: [f64; 2]| format!("{:.0e} / {:.0e} %", e[0], e[1]);
        let key = format!("driveby_noise_{na}");
        record(&format!("{key}_joint"), percent(k.band_error_percent, 2));
        record(&format!("{key}_direct"), magnitude(d.band_error_percent));
        record(&format!("{key}_damped"), percent(g.band_error_percent, 1));
        record(
            &format!("{key}_lag_vs_offline"),
            percent(k.fixed_lag_vs_offline_percent.unwrap(), 2),
        );
        for a in 0..2 {
            assert!(k.band_error_percent[a] <= bar, "kalman axle {}", a + 1);
            assert!(d.band_error_percent[a] > 1e4, "direct axle {}", a + 1);
            assert!(g.band_error_percent[a] > k.band_error_percent[a]);
            assert!(k.fixed_lag_vs_offline_percent.unwrap()[a] <= 5.0);
        }
        // One profile under both axles beats a profile per axle.
        let per_axle = k.per_axle_band_error_percent.unwrap();
        for (a, (joint, alone)) in k.band_error_percent.iter().zip(per_axle).enumerate() {
            assert!(*joint < alone, "axle {}", a + 1);
        }
    }
}

#[test]
fn noisy_passes_locate_the_damage_zone() {
    // Sensors 0.02 m/s2 and 1e-3 rad/s; the damaged pass has noise of its own.
    // The zone each way that lies furthest from the true 60-65 m.
    let mut worst = [(0.0, String::new()), (0.0, String::new())];
    for seed in 1..=4 {
        let d = cases::damage(
            &noisy(Method::Kalman, 0.02, 1e-3, seed),
            &track_options(Coupling::Iterate, 0.5),
            &out("noisy-damage"),
            None,
        )
        .unwrap();
        for (how, z) in [
            ("two passes", d.zone_from_difference_both_axles),
            ("single pass", d.zone_single_pass_both_axles),
        ] {
            let z = z.unwrap_or_else(|| panic!("seed {seed}, {how}: no zone"));
            eprintln!(
                "seed {seed}, {how}: {:.2}-{:.2} m, depth {:.3} mm",
                z.start,
                z.end,
                z.peak * 1e3
            );
            assert!(
                (z.start - 60.0).abs() <= 0.6 && (z.end - 65.0).abs() <= 0.6,
                "seed {seed}, {how}: {z:?}"
            );
            let off = (z.start - 60.0).abs().max((z.end - 65.0).abs());
            let w = &mut worst[usize::from(how == "single pass")];
            if off >= w.0 {
                *w = (off, format!("{:.2}–{:.2} m", z.start, z.end));
            }
        }
    }
    record("damage_noisy_two_passes", &worst[0].1);
    record("damage_noisy_single_pass", &worst[1].1);
}

#[test]
fn road_case_at_variable_speed_through_the_fmus() {
    // 10 -> 25 -> 12 m/s, set on HalfCar's and ProfileEstimator's speed
    // inputs at every point; Road follows HalfCar's positions.
    let speed = driveby_core::vehicle::sensors::SpeedProfile::new(
        vec![0.0, 3.0, 6.0],
        vec![10.0, 25.0, 12.0],
    )
    .unwrap();
    let o = Options {
        speed_profile: Some(speed.clone()),
        ..options()
    };
    let dir = out("road-speed");
    let r = cases::road(&o, &road_options(), &dir).unwrap();
    let text = std::fs::read_to_string(dir.join("road.csv")).unwrap();
    let x0 = HalfCarParams::ROAD.wheelbase() + 1.0;
    let mut worst: f64 = 0.0;
    for line in text.lines().skip(1) {
        let f: Vec<f64> = line
            .split(',')
            .take(2)
            .map(|v| v.parse().unwrap())
            .collect();
        worst = worst.max((f[1] - (x0 + speed.distance(f[0]))).abs());
    }
    eprintln!(
        "variable speed through the FMUs: max profile error {:.2e} / {:.2e} m, position vs the exact integral {worst:.2e} m",
        r.run.max_profile_error_m[0], r.run.max_profile_error_m[1]
    );
    let profile = r.run.max_profile_error_m[0].max(r.run.max_profile_error_m[1]);
    record("driveby_speed_profile", sci(profile, 2));
    record("driveby_speed_position", sci(worst, 2));
    // Measured 2.3e-9 m (the FMUs' own discretisation: exact) and 4.3e-14 m.
    assert!(profile <= 5e-9, "{profile:e}");
    assert!(worst < 1e-13, "{worst}");
    assert!(r.run.steps == 5399, "{}", r.run.steps);
}
