//! `driveby bridge` through the built FMUs (./build_fmu.sh first; FMU_DIR
//! overrides the folder): the loaded profile over the deck, the first
//! frequency from the passing vehicle and damage from two passes, on the
//! case's 20 m span (EI 2.55e10 N m², 12.5 t/m, 2 %, first support at 40 m).

mod common;

use std::path::PathBuf;

use common::{driveby, fresh_dir};
use driveby::bridge::{bridge, BridgeReport};
use driveby::cosim::{BridgeOptions, Coupling, Options, RoadOptions};
use driveby::estimation::Estimation;
use driveby_app::estimate::Method;
use driveby_core::track::bridge::BridgeParams;
use measured::{record, sci};

fn fmu_dir() -> PathBuf {
    std::env::var_os("FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")))
}

fn options(speed: f64, estimation: Estimation) -> Options {
    driveby::fmu::install_logger();
    Options {
        fmu_dir: fmu_dir(),
        speed,
        dt: 1e-3,
        x_start: None,
        x_end: None,
        vehicle_file: None,
        progress: false,
        speed_profile: None,
        estimation,
    }
}

fn class_a() -> RoadOptions {
    RoadOptions {
        gd_n0: 8e-6,
        seed: 1,
        profile: None,
    }
}

/// The CLI's bridge: `--bridge-start 40`, the rest the Bridge FMU's defaults.
fn the_bridge(road: Option<RoadOptions>) -> BridgeOptions {
    BridgeOptions {
        bridge: BridgeParams {
            start: 40.0,
            ..BridgeParams::default()
        },
        road,
        coupling: Coupling::Jacobian,
        tolerance: 1e-14,
        max_passes: 50,
    }
}

fn run(name: &str, speed: f64, estimation: Estimation, passes: usize) -> BridgeReport {
    let out = fresh_dir("bridge", name);
    let report = bridge(
        &options(speed, estimation),
        &the_bridge(Some(class_a())),
        &class_a(),
        passes,
        &out,
    )
    .unwrap();
    for f in [
        "bridge.csv",
        "bridge.json",
        "bridge.png",
        "bridge_frequency.png",
        "bridge_damage.png",
        "bridge_deck.csv",
        "bridge_deck.png",
    ] {
        assert!(out.join(f).is_file(), "{f} not written");
    }
    report
}

/// The field case's noise (0.01 m/s², 1e-4 rad/s at 1 kHz), the Kalman
/// smoother.
fn field_noise() -> Estimation {
    Estimation {
        method: Method::Kalman,
        noise_acc: 0.01,
        noise_pitch_rate: 1e-4,
        ..Estimation::default()
    }
}

/// Records each frequency row's errors as `driveby_bridge_{set}f_{road}_{speed}_{profile|body}`.
fn record_frequency(set: &str, r: &BridgeReport) {
    for f in &r.frequency {
        let road = if f.road == "smooth" { "smooth" } else { "a" };
        let key = format!("driveby_bridge_{set}f_{road}_{}", f.speed);
        record(
            &format!("{key}_profile"),
            percent(f.from_profile_error_percent),
        );
        record(&format!("{key}_body"), percent(f.from_body_error_percent));
    }
}

fn percent(v: Option<f64>) -> String {
    v.map_or("no peak".into(), |v| format!("{v:+.1} %"))
}

#[test]
fn noise_free_the_profile_frequency_and_damage_are_what_the_mechanics_allow() {
    let r = run("ideal", 20.0, Estimation::default(), 1);
    let p = &r.pass;
    eprintln!(
        "f1 {:.4} Hz; on the deck max error {:.2e} / {:.2e} m of {:.2e} m; vs core {:.2e} / {:.2e} m",
        r.first_frequency_hz,
        p.max_error_on_bridge_m[0],
        p.max_error_on_bridge_m[1],
        p.max_deflection_m,
        p.monolithic_distance_m[0],
        p.monolithic_distance_m[1]
    );
    // Through the FMUs the core's coupled ride on the same road, to
    // round-off: 32 ulps a step of the surface's size (road + deck, ~5 mm).
    let steps = p.run.steps as f64;
    let bar = 32.0 * f64::EPSILON * 5e-3 * steps;
    let mono = p.monolithic_distance_m[0].max(p.monolithic_distance_m[1]);
    record("driveby_bridge_monolithic", format!("{} m", sci(mono, 1)));
    assert!(mono < bar, "{mono:e} against {bar:e}");
    // The direct inverse on noise-free signals: 2.2e-10 m on the deck,
    // where the deck deflects 1.0 mm under the car.
    let on_deck = p.max_error_on_bridge_m[0].max(p.max_error_on_bridge_m[1]);
    record("driveby_bridge_profile", format!("{} m", sci(on_deck, 1)));
    record(
        "driveby_bridge_deflection",
        format!("{:.2} mm", p.max_deflection_m * 1e3),
    );
    assert!(on_deck < 5e-10, "{on_deck:e}");
    assert!((0.9e-3..1.3e-3).contains(&p.max_deflection_m));

    // The deck's own sensors: the crossing against the same loads standing
    // still. At 20 m/s on class A the midspan deflection is amplified 5.4 %
    // (measured); the reactions' mean sum while both axles are on the deck
    // is the car's weight within 1.4 % (its and the deck's inertia, which a
    // 0.76 s stretch does not average out).
    let d = &r.deck;
    let amplification = d.midspan_deflection_m.0 / d.midspan_deflection_m.1;
    let (weight, sum) = d.weight_and_mean_reaction_sum_n;
    let reactions: Vec<f64> = d.reactions_n.iter().map(|(dy, st)| dy / st).collect();
    eprintln!(
        "midspan {:.3} mm (static {:.3}): {amplification:.3}; reactions {reactions:.3?}; \
         sum {sum:.0} N against the weight {weight:.0} N",
        d.midspan_deflection_m.0 * 1e3,
        d.midspan_deflection_m.1 * 1e3
    );
    record("driveby_bridge_deck_daf", format!("{amplification:.3}"));
    record(
        "driveby_bridge_deck_reactions",
        format!("{:.3} / {:.3}", reactions[0], reactions[1]),
    );
    record(
        "driveby_bridge_deck_sum",
        format!("{:+.1} %", 100.0 * (sum / weight - 1.0)),
    );
    assert!((1.0..1.11).contains(&amplification), "{amplification}");
    assert!(
        reactions.iter().all(|a| (0.95..1.05).contains(a)),
        "{reactions:?}"
    );
    assert!((sum / weight - 1.0).abs() < 0.03);
    assert_eq!(d.reactions_n.len(), 2);

    // The first frequency, 5.609 Hz. From the calculated profile: the
    // 18 t car on the 250 t deck lowers what the deck does under it, and
    // more the faster it goes (-1.4 % at 5 m/s to -4.6 % at 20 m/s, smooth).
    assert!((r.first_frequency_hz - 5.609).abs() < 1e-3);
    record_frequency("", &r);
    for f in &r.frequency {
        eprintln!(
            "{:>4} m/s {:<11} profile {} body {} ({:.2} s)",
            f.speed,
            f.road,
            percent(f.from_profile_error_percent),
            percent(f.from_body_error_percent),
            f.record_s
        );
        let e = f
            .from_profile_error_percent
            .expect("a peak from the profile");
        assert!(e.abs() < 10.0, "{} m/s {}: {e} %", f.speed, f.road);
    }
    // The body's acceleration alone finds it on the smooth road at 5 and
    // 10 m/s (-0.7 %, -0.1 %); on class A roughness shifts or hides it.
    for f in r
        .frequency
        .iter()
        .filter(|f| f.road == "smooth" && f.speed <= 10.0)
    {
        let e = f.from_body_error_percent.expect("a peak from the body");
        assert!(e.abs() < 1.5, "{} m/s: {e} %", f.speed);
    }

    // Damage from two passes: every stretch found where the truth's change
    // peaks (the car's two axles move that peak up to 1.6 m from the
    // stretch, toward midspan), to within a sample, its size within 1 %.
    for (k, d) in r.damage.iter().enumerate() {
        record(
            &format!("driveby_bridge_damage_{k}"),
            format!(
                "{:.1} µm at {:.2} m; found {:.1} µm at {:.2} m",
                d.true_peak_m * 1e6,
                d.true_at_m,
                d.found_peak_m * 1e6,
                d.found_at_m
            ),
        );
        eprintln!(
            "EI -{:.0} % over {:.1}-{:.1} m: true {:.1} um at {:.2} m, found {:.1} um at {:.2} m",
            d.zone.2 * 100.0,
            d.zone.0,
            d.zone.1,
            d.true_peak_m * 1e6,
            d.true_at_m,
            d.found_peak_m * 1e6,
            d.found_at_m,
        );
        assert!(d.found);
        assert!((d.found_at_m - d.true_at_m).abs() <= 0.05);
        assert!((d.found_peak_m / d.true_peak_m - 1.0).abs() < 0.01);
    }
    let smallest = r
        .damage
        .iter()
        .map(|d| d.true_peak_m.abs())
        .fold(f64::INFINITY, f64::min);
    record(
        "driveby_bridge_damage_smallest",
        format!("{:.1} µm", smallest * 1e6),
    );
}

#[test]
fn with_field_noise_the_long_waves_limit_what_two_passes_tell() {
    // 10 m/s, one pass a record.
    let r = run("noisy", 10.0, field_noise(), 1);
    let mut found = 0;
    let floor = r.repeatability_m;
    for (k, d) in r.damage.iter().enumerate() {
        record(
            &format!("driveby_bridge_noisy_damage_{k}"),
            format!(
                "{}: {:.0} µm at {:.2} m",
                if d.found { "found" } else { "not found" },
                d.found_peak_m * 1e6,
                d.found_at_m
            ),
        );
        eprintln!(
            "EI -{:.0} % over {:.1}-{:.1} m: true {:.1} um, found {:.1} um at {:.2} m: {}",
            d.zone.2 * 100.0,
            d.zone.0,
            d.zone.1,
            d.true_peak_m * 1e6,
            d.found_peak_m * 1e6,
            d.found_at_m,
            d.found
        );
        found += usize::from(d.found);
    }
    eprintln!(
        "two healthy passes differ by {:.1} um on the deck",
        floor * 1e6
    );
    record_frequency("noisy_", &r);
    record(
        "driveby_bridge_noisy_repeat",
        format!("{:.0} µm", floor * 1e6),
    );
    record(
        "driveby_bridge_noisy_found",
        format!("{found} of {}", r.damage.len()),
    );
    // Two healthy passes' estimates differ by 540 µm on the deck (measured),
    // at the span's wavelengths, where inertial sensors see least; the
    // largest change (50 % over 2 m at midspan) is 250 µm: none is told.
    assert!((270e-6..1100e-6).contains(&floor), "{floor:e}");
    let largest = r
        .damage
        .iter()
        .map(|d| d.true_peak_m.abs())
        .fold(0.0, f64::max);
    assert!(largest < floor);
    assert_eq!(found, 0);
}

#[test]
fn sixteen_passes_average_the_noise_down_to_the_largest_losses() {
    let r = run("campaign", 10.0, field_noise(), 16);
    assert_eq!(r.passes, 16);
    record_frequency("16_", &r);
    for f in &r.frequency {
        eprintln!(
            "{:>4} m/s {:<11} profile {} body {}",
            f.speed,
            f.road,
            percent(f.from_profile_error_percent),
            percent(f.from_body_error_percent)
        );
        // The deck's vibration adds up over the passes, the noise does
        // not: the profile's peak is back within 5.5 % (measured) at every
        // speed on both roads.
        let e = f
            .from_profile_error_percent
            .expect("a peak from the profile");
        assert!(e.abs() < 11.0, "{} m/s {}: {e} %", f.speed, f.road);
    }
    for (k, d) in r.damage.iter().enumerate() {
        record(
            &format!("driveby_bridge_16_damage_{k}"),
            format!(
                "{}: {:.0} µm at {:.2} m (true {:.0} µm)",
                if d.found { "found" } else { "not found" },
                d.found_peak_m * 1e6,
                d.found_at_m,
                d.true_peak_m * 1e6
            ),
        );
    }
    let floor = r.repeatability_m;
    record("driveby_bridge_16_repeat", format!("{:.0} µm", floor * 1e6));
    eprintln!("two healthy 16-pass means differ by {:.1} um", floor * 1e6);
    // 540 µm over √16: measured 100 µm.
    assert!((50e-6..200e-6).contains(&floor), "{floor:e}");
    // 50 % over 2 m at midspan (a true 250 µm) stands out where it is;
    // no quarter-span loss does (their changes are 18-140 µm, which the
    // floor's 1.5 times hides).
    let midspan = &r.damage[0];
    assert!(midspan.found && (midspan.found_at_m - midspan.true_at_m).abs() < 1.0);
    assert!(r.damage[4..].iter().all(|d| !d.found));
}

#[test]
fn the_cli_writes_the_case_and_refuses_a_bad_bridge_in_one_line() {
    let out = fresh_dir("bridge", "cli");
    let ok = driveby(
        &[
            "bridge",
            "--fmu-dir",
            fmu_dir().to_str().unwrap(),
            "--quiet",
        ],
        &out,
    );
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(out.join("bridge.json").is_file());
    let bad_dir = fresh_dir("bridge", "bad");
    let bad = driveby(
        &[
            "bridge",
            "--fmu-dir",
            fmu_dir().to_str().unwrap(),
            "--span=-5",
        ],
        &bad_dir,
    );
    assert_eq!(bad.status.code(), Some(1));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("span_1"), "{err}");
    assert!(!bad_dir.join("bridge.json").exists());
}
