// Shared body of the api_* targets (included, with `e` = the FMU's exports
// and `M` = its model). The input is read as a sequence of calls; only
// valid or NULL pointers are passed (anything else is undefined behaviour
// by the FMI contract, for any FMU). Invariants: no panic crosses the C
// boundary (it would abort), no status outside fmi3OK/fmi3Error, and no
// Float64 read with fmi3OK is NaN or infinite.

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};

use fmu_export::Model;
use libfuzzer_sys::fuzz_target;

unsafe extern "C" fn log(_env: *mut c_void, status: u32, category: *const c_char, message: *const c_char) {
    assert!(status <= 4);
    // SAFETY: the FMU passes NUL-terminated strings.
    unsafe {
        assert!(!CStr::from_ptr(category).to_bytes().is_empty());
        assert!(!CStr::from_ptr(message).to_bytes().is_empty());
    }
}

include!("common.rs");

fuzz_target!(|data: &[u8]| {
    let mut input = Bytes(data);
    let n_vars = M::VARIABLES.len() as u32;
    let token = std::ffi::CString::new(M::INFO.token).unwrap();
    let wrong = c"{not-this-fmu}";
    let mut inst: *mut c_void = null_mut();
    let mut state: *mut c_void = null_mut();
    let mut blob: Vec<u8> = Vec::new();
    let mut time = 0.0f64;
    // SAFETY: every pointer passed below is NULL, a live instance/state of
    // this FMU, or a local buffer of the length given.
    unsafe {
        while let Some(op) = input.u8() {
            match op % 18 {
                0 if inst.is_null() => {
                    let t = if input.u8().unwrap_or(0) % 8 == 0 { wrong.as_ptr() } else { token.as_ptr() };
                    inst = e::fmi3InstantiateCoSimulation(
                        c"fuzz".as_ptr(), t, null(), false, true, false, false, null(), 0, null_mut(), Some(log), None,
                    );
                    time = 0.0;
                }
                1 => {
                    if !state.is_null() {
                        ok(e::fmi3FreeFMUState(inst, &mut state));
                        state = null_mut();
                    }
                    e::fmi3FreeInstance(inst);
                    inst = null_mut();
                }
                2 => {
                    let start = input.f64().unwrap_or(0.0);
                    let stop = input.f64().unwrap_or(1.0);
                    if ok(e::fmi3EnterInitializationMode(inst, false, 0.0, start, input.u8().unwrap_or(0) % 2 == 0, stop)) {
                        time = start;
                    }
                }
                3 => {
                    ok(e::fmi3ExitInitializationMode(inst));
                }
                4 | 5 | 6 => {
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    let x = input.f64().unwrap_or(0.0);
                    let n = if input.u8().unwrap_or(1) % 16 == 0 { 2 } else { 1 };
                    ok(e::fmi3SetFloat64(inst, [vr, vr].as_ptr(), 1, [x, x].as_ptr(), n));
                }
                7 | 8 => {
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    let mut out = [0.0f64; 1];
                    check_finite(e::fmi3GetFloat64(inst, &vr, 1, out.as_mut_ptr(), 1), vr, &out);
                }
                9 | 10 => {
                    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
                    let current = if input.u8().unwrap_or(0) % 8 == 0 { input.f64().unwrap_or(0.0) } else { time };
                    let h = match input.u8().unwrap_or(0) % 4 {
                        0 => input.f64().unwrap_or(1e-3),
                        1 => 1e-2,
                        _ => 1e-3,
                    };
                    if ok(e::fmi3DoStep(inst, current, h, true, &mut a, &mut b, &mut c, &mut d)) {
                        time = d;
                        assert!(d.is_finite());
                    }
                }
                11 => {
                    ok(e::fmi3Terminate(inst));
                }
                12 => {
                    ok(e::fmi3Reset(inst));
                    time = 0.0;
                }
                13 => {
                    ok(e::fmi3GetFMUState(inst, &mut state));
                }
                14 => {
                    ok(e::fmi3SetFMUState(inst, state));
                }
                15 => {
                    let mut size = 0usize;
                    if ok(e::fmi3SerializedFMUStateSize(inst, state, &mut size)) {
                        blob = vec![0u8; size];
                        ok(e::fmi3SerializeFMUState(inst, state, blob.as_mut_ptr(), size));
                    }
                }
                16 => {
                    // Deserialize what was serialized, sometimes with one byte flipped.
                    if let (Some(i), Some(x)) = (input.u8(), input.u8()) {
                        let mut b = blob.clone();
                        if !b.is_empty() && x % 2 == 0 {
                            let k = usize::from(i) % b.len();
                            b[k] ^= x | 1;
                        }
                        ok(e::fmi3DeserializeFMUState(inst, b.as_ptr(), b.len(), &mut state));
                    }
                }
                _ => {
                    let mut out = [0u64; 1];
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    ok(e::fmi3GetUInt64(inst, &vr, 1, out.as_mut_ptr(), 1));
                    // Int64 and Enumerations (the estimator's method: 1, 2; others refused).
                    let v = [i64::from(input.u8().unwrap_or(1) % 4)];
                    ok(e::fmi3SetInt64(inst, &vr, 1, v.as_ptr(), 1));
                    let mut i = [0i64; 1];
                    ok(e::fmi3GetInt64(inst, &vr, 1, i.as_mut_ptr(), 1));
                    ok(e::fmi3SetDebugLogging(inst, true, 1, [c"logStatusError".as_ptr()].as_ptr()));
                    ok(e::fmi3EnterEventMode(inst));
                    // Directional derivatives: a finite sensitivity on fmi3OK.
                    let (unknown, known) = (vr, input.u32().unwrap_or(0) % (n_vars + 2));
                    let seed = [input.f64().unwrap_or(1.0)];
                    let mut sens = [0.0f64; 1];
                    let status = e::fmi3GetDirectionalDerivative(
                        inst, &unknown, 1, &known, 1, seed.as_ptr(), 1, sens.as_mut_ptr(), 1,
                    );
                    check_finite(status, unknown, &sens);
                }
            }
        }
        if !inst.is_null() {
            if !state.is_null() {
                ok(e::fmi3FreeFMUState(inst, &mut state));
            }
            e::fmi3FreeInstance(inst);
        }
    }
});
