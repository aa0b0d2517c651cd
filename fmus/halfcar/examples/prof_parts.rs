//! Costs of the C API calls of one communication step, each alone.
use halfcar_fmu::fmi3_exports as e;
use std::ptr::{null, null_mut};
fn main() {
    let token = c"{5b0c3c52-8f0e-4d7a-9a51-1d2f6a0c4b01}";
    // SAFETY: valid strings, NULL callbacks; arrays of the lengths given.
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
        let (yv, ov) = ([17u32, 18], [19u32, 20]);
        let mut out = [0.0; 2];
        let n = 5_000_000u64;
        let y = [1e-3, 0.0];
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            e::fmi3GetFloat64(i, ov.as_ptr(), 2, out.as_mut_ptr(), 2);
        }
        println!(
            "get (no recalculation): {:.1} ns",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            e::fmi3SetFloat64(i, yv.as_ptr(), 2, y.as_ptr(), 2);
        }
        println!("set: {:.1} ns", t0.elapsed().as_nanos() as f64 / n as f64);
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            e::fmi3SetFloat64(i, yv.as_ptr(), 2, y.as_ptr(), 2);
            e::fmi3GetFloat64(i, ov.as_ptr(), 2, out.as_mut_ptr(), 2);
        }
        println!(
            "set + get (recalculates the step): {:.1} ns",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        let t0 = std::time::Instant::now();
        for k in 0..n {
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            e::fmi3DoStep(
                i,
                k as f64 * 1e-3,
                1e-3,
                true,
                &mut a,
                &mut b,
                &mut c,
                &mut d,
            );
        }
        println!(
            "doStep alone (recalculates, then commits): {:.1} ns",
            t0.elapsed().as_nanos() as f64 / n as f64
        );
        e::fmi3FreeInstance(i);
    }
}
