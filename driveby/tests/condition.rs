//! `driveby condition`: the report on an estimated profile against the
//! report on the truth, the rail flags, and bad files.

mod common;
use common::driveby;

use std::path::{Path, PathBuf};

fn out(name: &str) -> PathBuf {
    common::fresh_dir("condition", name)
}

fn ok(o: std::process::Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

#[test]
fn iri_of_an_estimated_field_pass_is_the_truths() {
    let dir = out("field");
    let s = |v: &str| v.to_string();
    let field: Vec<String> = [
        "field",
        "--quiet",
        "--add-noise-acc",
        "0.01",
        "--add-noise-pitch-rate",
        "1e-4",
        "--bias-acc",
        "0.05",
        "--bias-pitch-rate",
        "5e-4",
        "--x-end",
        "206",
    ]
    .map(s)
    .to_vec();
    ok(driveby(
        &field.iter().map(String::as_str).collect::<Vec<_>>(),
        &dir,
    ));
    let pass = dir.join("field.pass.csv");
    ok(driveby(
        &["estimate", "--quiet", pass.to_str().unwrap()],
        &dir,
    ));
    // The truth on the estimate's grid.
    let est = rows(&dir.join("field.pass.profile.csv"));
    let p = rows(&pass);
    let px: Vec<f64> = p.iter().map(|r| r[4].parse().unwrap()).collect();
    let py: Vec<f64> = p.iter().map(|r| r[5].parse().unwrap()).collect();
    let mut truth = String::from("x,y\n");
    for r in &est {
        let x: f64 = r[0].parse().unwrap();
        let i = px.partition_point(|&v| v <= x).clamp(1, px.len() - 1);
        let f = (x - px[i - 1]) / (px[i] - px[i - 1]);
        truth += &format!("{x},{}\n", py[i - 1] + f * (py[i] - py[i - 1]));
    }
    std::fs::write(dir.join("truth.csv"), truth).unwrap();
    let profile = dir.join("field.pass.profile.csv");
    ok(driveby(
        &[
            "condition",
            "--quiet",
            profile.to_str().unwrap(),
            "--kind",
            "road",
        ],
        &dir,
    ));
    ok(driveby(
        &[
            "condition",
            "--quiet",
            dir.join("truth.csv").to_str().unwrap(),
            "--kind",
            "road",
        ],
        &dir,
    ));
    let a = rows(&dir.join("field.pass.profile.condition.csv"));
    let b = rows(&dir.join("truth.condition.csv"));
    assert_eq!(a.len(), 2);
    let (mut worst, mut pairs, mut classes) = (0.0f64, vec![], vec![]);
    for (e, t) in a.iter().zip(&b) {
        let (ie, it): (f64, f64) = (e[2].parse().unwrap(), t[2].parse().unwrap());
        eprintln!(
            "section {}-{}: IRI {ie:.4} m/km from the estimate, {it:.4} from the truth; class {} / {}",
            e[0], e[1], e[4], t[4]
        );
        // Measured within 0.2 % (5 sections of a 500 m pass: 0.03-0.2 %).
        assert!((ie / it - 1.0).abs() < 0.01);
        assert_eq!(e[4], t[4]);
        worst = worst.max((ie / it - 1.0).abs());
        pairs.push(format!("{ie:.3} / {it:.3}"));
        classes.push(format!("{} / {}", e[4], t[4]));
    }
    measured::record(
        "condition_field",
        format!(
            "IRI within {:.1} % ({} m/km), class {}",
            100.0 * worst,
            pairs.join(", "),
            classes.join(", ")
        ),
    );
    for f in [
        "field.pass.profile.json",
        "field.pass.profile.png",
        "field.pass.profile.svg",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
}

#[test]
fn rail_sections_with_a_defect_are_flagged() {
    let dir = out("rail");
    // 600 m of a 1 mm, 12 m wave with a 4 mm dip (a cosine bell 6 m long)
    // at 450 m.
    let mut s = String::from("x,y,other\n");
    for i in 0..=12_000 {
        let x = i as f64 * 0.05;
        let mut y = 0.001 * (2.0 * std::f64::consts::PI * x / 12.0).sin();
        if (x - 450.0).abs() < 3.0 {
            y -= 0.002 * (1.0 + (std::f64::consts::PI * (x - 450.0) / 3.0).cos());
        }
        s += &format!("{x},{y},7\n");
    }
    let file = dir.join("rail.csv");
    std::fs::write(&file, s).unwrap();
    ok(driveby(
        &[
            "condition",
            "--quiet",
            file.to_str().unwrap(),
            "--kind",
            "rail",
            "--alert-max-d1",
            "0.002",
        ],
        &dir,
    ));
    let r = rows(&dir.join("rail.condition.csv"));
    assert_eq!(r.len(), 3);
    for row in &r {
        eprintln!(
            "rail {}-{}: sd D1 {}, max D1 {} at {}, flags {} {}",
            row[0], row[1], row[2], row[4], row[5], row[6], row[7]
        );
    }
    let flagged: Vec<bool> = r.iter().map(|row| row[7] == "true").collect();
    assert_eq!(flagged, [false, false, true]);
    let x_max: f64 = r[2][5].parse().unwrap();
    assert!((x_max - 450.0).abs() < 0.5, "{x_max}");
    measured::record(
        "condition_rail",
        format!(
            "only the {}–{} m section flagged, its largest |D1| at {x_max:.1} m",
            r[2][0], r[2][1]
        ),
    );
}

#[test]
fn bad_profiles_are_one_line_and_write_nothing() {
    let dir = out("bad");
    let write = |name: &str, text: &str| -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let grid = |f: &dyn Fn(usize) -> String| -> String {
        std::iter::once("x,y".to_string())
            .chain((0..2000).map(f))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let cases = [
        (write("nox.csv", "a,y\n0,0\n"), "no column `x`"),
        (
            write("short.csv", &grid(&|i| format!("{},0", i as f64 * 0.001))),
            "holds no section",
        ),
        (
            write(
                "uneven.csv",
                &grid(&|i| format!("{},0", if i == 7 { 0.36 } else { i as f64 * 0.05 })),
            ),
            "uniform",
        ),
        (
            write(
                "nan.csv",
                &grid(&|i| format!("{},{}", i as f64 * 0.05, if i == 9 { "NaN" } else { "0" })),
            ),
            "line 11",
        ),
    ];
    let report = dir.join("out");
    for (file, expect) in &cases {
        let o = driveby(
            &["condition", file.to_str().unwrap(), "--kind", "road"],
            &report,
        );
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expect), "{err} (expected {expect})");
        assert!(!report.exists() || std::fs::read_dir(&report).unwrap().next().is_none());
    }
    measured::record("condition_bad_kinds", cases.len());
}
