//! Where a HalfCar communication step's time goes, measured in-process
//! (the C API called directly, no dlopen, so a profiler sees the symbols):
//! the whole step (doStep, set inputs, get outputs), each call alone, the
//! model's own calculate + commit without the C API, and the core's step
//! with the same outputs. Prints one JSON object of medians over 5 rounds,
//! ns; `scripts/bench.sh` puts it in docs/benchmarks.md.
//! `cargo run --profile dist -p fmu-halfcar --example prof_api`
use driveby_core::{HalfCar, HalfCarParams};
use fmu_export::{Model, Values};
use halfcar_fmu::fmi3_exports as e;
use halfcar_fmu::{HalfCarFmu, Var};
use std::hint::black_box;
use std::ptr::{null, null_mut};
use std::time::Instant;

const N: usize = 2_000_000;
const Y_VRS: [u32; 2] = [Var::y_1.vr(), Var::y_2.vr()];
const OUT_VRS: [u32; 2] = [Var::acc_s.vr(), Var::pitch_rate.vr()];

/// ns per iteration of `f` over N iterations.
fn per_call(mut f: impl FnMut(usize)) -> f64 {
    let t0 = Instant::now();
    for k in 0..N {
        f(k);
    }
    t0.elapsed().as_nanos() as f64 / N as f64
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}

fn main() {
    // Inputs computed before timing, as in the criterion bench.
    let y: Vec<[f64; 2]> = (0..4096)
        .map(|k| {
            [
                1e-3 * (0.013 * k as f64).sin(),
                5e-4 * (0.007 * k as f64).cos(),
            ]
        })
        .collect();
    let token = c"{5b0c3c52-8f0e-4d7a-9a51-1d2f6a0c4b01}";
    let mut out = [0.0; 2];
    let mut rounds: [Vec<f64>; 6] = Default::default();
    // SAFETY: valid strings, NULL callbacks; arrays of the lengths given;
    // the instance is freed once, at the end.
    unsafe {
        let i = e::fmi3InstantiateCoSimulation(
            c"p".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        e::fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0);
        e::fmi3ExitInitializationMode(i);
        let mut time = 0.0;
        let mut step = |i| {
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            e::fmi3DoStep(i, time, 1e-3, true, &mut a, &mut b, &mut c, &mut d);
            time = d;
        };
        let mut values = Values::from_table(HalfCarFmu::VARIABLES);
        let mut model = HalfCarFmu::build(&values, None).expect("default parameters");
        let mut car = HalfCar::new(HalfCarParams::TRACK, 0.5).expect("preset");
        let loads = HalfCarParams::TRACK.static_wheel_loads(9.81);
        for _ in 0..5 {
            rounds[0].push(per_call(|k| {
                step(i);
                e::fmi3SetFloat64(i, Y_VRS.as_ptr(), 2, y[k % 4096].as_ptr(), 2);
                e::fmi3GetFloat64(i, OUT_VRS.as_ptr(), 2, out.as_mut_ptr(), 2);
            }));
            rounds[1].push(per_call(|_| {
                e::fmi3GetFloat64(i, OUT_VRS.as_ptr(), 2, out.as_mut_ptr(), 2);
            }));
            rounds[2].push(per_call(|k| {
                e::fmi3SetFloat64(i, Y_VRS.as_ptr(), 2, y[k % 4096].as_ptr(), 2);
            }));
            // doStep alone recalculates (its inputs are unchanged, its step
            // is new), so the model's part is taken off below.
            rounds[3].push(per_call(|_| step(i)));
            rounds[4].push(per_call(|k| {
                values.set_f64s(Y_VRS[0], &y[k % 4096]);
                model
                    .calculate(
                        &mut values,
                        fmu_export::Point {
                            dt: Some(1e-3),
                            elapsed: k as f64 * 1e-3,
                            input_age: 0.0,
                        },
                    )
                    .expect("finite");
                model.commit().expect("a committed step");
                black_box(values.f64(OUT_VRS[0]));
            }));
            rounds[5].push(per_call(|k| {
                let [y1, y2] = y[k % 4096];
                let s = car.step(1e-3, y1, y2).expect("finite");
                black_box((car.wheel_forces(&s, y1, y2, &loads), s));
            }));
        }
        e::fmi3FreeInstance(i);
    }
    let [step, get, set, do_step, model, core] = rounds.map(median);
    println!(
        "{{\"step_ns\": {step:.1}, \"get_ns\": {get:.1}, \"set_ns\": {set:.1}, \
         \"do_step_without_model_ns\": {:.1}, \"model_ns\": {model:.1}, \"core_ns\": {core:.1}, \
         \"outputs\": {out:?}}}",
        do_step - model
    );
}
