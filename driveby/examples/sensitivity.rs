//! The estimators' sensitivity to a wrong vehicle: every Table 1 parameter
//! off by ±5, ±10, ±20 % (the others exact), for the direct, Kalman and
//! joint estimators, on finer-truth passes with and without sensor noise.
//!
//! `cargo run --release -p driveby --example sensitivity -- docs` writes
//! `docs/sensitivity.csv`, `docs/sensitivity.md` and `docs/sensitivity.png`
//! (about ten minutes on two cores: the joint smoother is most of it).

use std::fmt::Write as _;
use std::path::PathBuf;

use driveby::plot::{save, Figure, Panel, Series};
use driveby::sensitivity::{band_error_percent, pass, perturbed, Estimator, Pass};
use driveby_core::vehicle::halfcar::HalfCarParams;
use plotters::style::RGBColor;

const ERRORS: [f64; 7] = [-0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2];
const DURATION: f64 = 3.0;
const NOISE: (f64, f64) = (0.01, 1e-4);

struct Row {
    noisy: bool,
    estimator: Estimator,
    parameter: usize,
    error: f64,
    band: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "docs".into()));
    let passes = [pass(DURATION, (0.0, 0.0))?, pass(DURATION, NOISE)?];
    let names = HalfCarParams::ROAD.named().map(|(n, _)| n);
    // Every case, shared out over the cores.
    let mut cases = vec![];
    for noisy in [false, true] {
        for estimator in Estimator::ALL {
            for parameter in 0..names.len() {
                for error in ERRORS {
                    // One exact run per estimator and noise is enough.
                    if error != 0.0 || parameter == 0 {
                        cases.push((noisy, estimator, parameter, error));
                    }
                }
            }
        }
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let run = |p: &Pass, estimator, parameter, error| {
        band_error_percent(p, estimator, perturbed(parameter, error))
    };
    let mut rows: Vec<Row> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|w| {
                let (cases, passes) = (&cases, &passes);
                scope.spawn(move || {
                    cases
                        .iter()
                        .skip(w)
                        .step_by(threads)
                        .map(|&(noisy, estimator, parameter, error)| {
                            let band =
                                run(&passes[usize::from(noisy)], estimator, parameter, error)
                                    .unwrap_or(f64::NAN);
                            Row {
                                noisy,
                                estimator,
                                parameter,
                                error,
                                band,
                            }
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|h| h.join().expect("a worker panicked"))
            .collect()
    });
    rows.sort_by(|a, b| {
        (a.noisy, a.estimator as u8, a.parameter)
            .cmp(&(b.noisy, b.estimator as u8, b.parameter))
            .then(a.error.total_cmp(&b.error))
    });
    let exact = |noisy: bool, e: Estimator| {
        rows.iter()
            .find(|r| r.noisy == noisy && r.estimator == e && r.error == 0.0)
            .map_or(f64::NAN, |r| r.band)
    };
    let band = |noisy: bool, e: Estimator, p: usize, err: f64| {
        if err == 0.0 {
            return exact(noisy, e);
        }
        rows.iter()
            .find(|r| r.noisy == noisy && r.estimator == e && r.parameter == p && r.error == err)
            .map_or(f64::NAN, |r| r.band)
    };

    let mut csv = String::from("noise,estimator,parameter,error,band_error_percent\n");
    for r in &rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{}",
            if r.noisy { "0.01/1e-4" } else { "none" },
            r.estimator.name(),
            if r.error == 0.0 {
                "-"
            } else {
                names[r.parameter]
            },
            r.error,
            r.band
        );
    }
    std::fs::create_dir_all(&dir)?;
    std::fs::write(dir.join("sensitivity.csv"), csv)?;

    let mut md = String::from(
        "# Sensitivity to a wrong vehicle\n\n\
         How much each estimator's profile suffers when the vehicle it assumes is off, one \
         parameter at a time: what a calibration must get right.\n\n\
         Written by `cargo run --release -p driveby --example sensitivity -- docs` (do not edit).\n\n\
         Band error (1–30 m, % of the road's band RMS) of each estimator's front-axle profile \
         when it assumes one Table 1 parameter off by the fraction in the column head, the others \
         exact (the direct and per-axle Kalman estimates of the front profile use only the body's \
         and the front axle's parameters: the rear ones cost them nothing; the joint smoother, one \
         profile under both axles, depends on all). The data: \
         the road vehicle over an ISO 8608 class A road at 20 m/s for 3 s, the finer truth (20 \
         internal steps per 1 ms sample) through the sensor model. The direct method's output \
         is averaged over two samples (the finer truth excites a half-sampling-rate sawtooth in \
         it); with sensor noise it diverges whatever the parameters.\n",
    );
    for noisy in [false, true] {
        for e in Estimator::ALL {
            let _ = write!(
                md,
                "\n## {}, {}\n\nExact parameters: {:.3} %.\n\n| parameter |",
                e.name(),
                if noisy {
                    "sensors 0.01 m/s², 1e-4 rad/s"
                } else {
                    "noise-free sensors"
                },
                exact(noisy, e)
            );
            for err in ERRORS.iter().filter(|e| **e != 0.0) {
                let _ = write!(md, " {:+.0} % |", 100.0 * err);
            }
            md += "\n|---|";
            md += &"---|".repeat(ERRORS.len() - 1);
            md += "\n";
            for (p, name) in names.iter().enumerate() {
                let _ = write!(md, "| `{name}` |");
                for &err in ERRORS.iter().filter(|e| **e != 0.0) {
                    let _ = write!(md, " {} |", shown(band(noisy, e, p, err)));
                }
                md += "\n";
            }
        }
    }
    std::fs::write(dir.join("sensitivity.md"), md)?;

    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
        RGBColor(0, 0, 0),
        RGBColor(120, 200, 120),
    ];
    let panel = |noisy: bool, e: Estimator| Panel {
        caption: format!(
            "{}, {}",
            e.name(),
            if noisy {
                "sensors 0.01 m/s², 1e-4 rad/s"
            } else {
                "noise-free"
            }
        ),
        series: names
            .iter()
            .enumerate()
            .map(|(p, name)| Series {
                // One legend, on the first panel.
                label: if !noisy && e == Estimator::Direct {
                    name.to_string()
                } else {
                    String::new()
                },
                color: palette[p],
                width: 2,
                points: ERRORS
                    .iter()
                    .map(|&err| (100.0 * err, band(noisy, e, p, err)))
                    .collect(),
            })
            .collect(),
    };
    let figure = Figure {
        x_label: "parameter error (%)".into(),
        y_label: "band error (% of the band RMS)".into(),
        panels: vec![
            panel(false, Estimator::Direct),
            panel(false, Estimator::Kalman),
            panel(false, Estimator::Joint),
            panel(true, Estimator::Kalman),
            panel(true, Estimator::Joint),
        ],
        shade: None,
    };
    save(&figure, &dir.join("sensitivity"))?;
    eprintln!(
        "wrote {}/sensitivity.{{csv,md,png,svg}} ({} runs)",
        dir.display(),
        rows.len()
    );
    Ok(())
}

fn shown(p: f64) -> String {
    match p {
        p if p.is_nan() => "-".into(),
        p if p < 1.0 => format!("{p:.3} %"),
        p if p < 10.0 => format!("{p:.2} %"),
        p if p < 100.0 => format!("{p:.1} %"),
        p => format!("{p:.0} %"),
    }
}
