// Shared body of the api2_* targets: fuzz/api.rs's call sequences through
// the FMI 2 entry points (included, with `e` = the FMU's fmi2 exports and
// `M` = its model; the target enables c_variadic for the logger).
// Invariants: no panic crosses the C boundary, no status outside
// fmi2OK/fmi2Error, no Real read with fmi2OK is NaN or infinite, and every
// logged message is a printf format without conversions (each % doubled).

use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr::{null, null_mut};

use fmu_export::ffi::fmi2::CallbackFunctions;
use fmu_export::Model;
use libfuzzer_sys::fuzz_target;

unsafe extern "C" fn log(
    _env: *mut c_void,
    name: *const c_char,
    status: u32,
    category: *const c_char,
    message: *const c_char,
    _args: ...
) {
    assert!(status <= 4);
    // SAFETY: the FMU passes NUL-terminated strings.
    unsafe {
        assert_eq!(CStr::from_ptr(name).to_bytes(), b"fuzz");
        assert!(!CStr::from_ptr(category).to_bytes().is_empty());
        let m = CStr::from_ptr(message).to_bytes();
        assert!(!m.is_empty());
        let mut i = 0;
        while i < m.len() {
            if m[i] == b'%' {
                assert!(m.get(i + 1) == Some(&b'%'), "a bare % in {:?}", String::from_utf8_lossy(m));
                i += 1;
            }
            i += 1;
        }
    }
}

include!("common.rs");

fuzz_target!(|data: &[u8]| {
    let mut input = Bytes(data);
    let n_vars = M::VARIABLES.len() as u32;
    let guid = std::ffi::CString::new(M::INFO.token).unwrap();
    let functions = CallbackFunctions {
        logger: Some(log),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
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
                    let kind = if input.u8().unwrap_or(0) % 8 == 0 { 0 } else { 1 };
                    let g = if input.u8().unwrap_or(0) % 8 == 0 { c"{not-this-fmu}".as_ptr() } else { guid.as_ptr() };
                    let location = match input.u8().unwrap_or(0) % 4 {
                        0 => null(),
                        1 => c"file://elsewhere/x".as_ptr(),
                        2 => c"file:///tmp/a%2".as_ptr(),
                        _ => c"file:///tmp/fuzz%20resources".as_ptr(),
                    };
                    inst = e::fmi2Instantiate(c"fuzz".as_ptr(), kind, g, location, &functions, 0, 1);
                    time = 0.0;
                }
                1 => {
                    if !state.is_null() {
                        ok(e::fmi2FreeFMUstate(inst, &mut state));
                        state = null_mut();
                    }
                    e::fmi2FreeInstance(inst);
                    inst = null_mut();
                }
                2 => {
                    let start = input.f64().unwrap_or(0.0);
                    let stop = input.f64().unwrap_or(1.0);
                    let defined = c_int::from(input.u8().unwrap_or(0) % 2 == 0);
                    if ok(e::fmi2SetupExperiment(inst, 0, 0.0, start, defined, stop)) {
                        time = start;
                    }
                    ok(e::fmi2EnterInitializationMode(inst));
                }
                3 => {
                    ok(e::fmi2ExitInitializationMode(inst));
                }
                4 | 5 | 6 => {
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    let x = input.f64().unwrap_or(0.0);
                    ok(e::fmi2SetReal(inst, &vr, 1, &x));
                }
                7 | 8 => {
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    let mut out = [0.0f64; 1];
                    check_finite(e::fmi2GetReal(inst, &vr, 1, out.as_mut_ptr()), vr, &out);
                }
                9 | 10 => {
                    let current = if input.u8().unwrap_or(0) % 8 == 0 { input.f64().unwrap_or(0.0) } else { time };
                    let h = match input.u8().unwrap_or(0) % 4 {
                        0 => input.f64().unwrap_or(1e-3),
                        1 => 1e-2,
                        _ => 1e-3,
                    };
                    if ok(e::fmi2DoStep(inst, current, h, 1)) {
                        let mut t = 0.0;
                        ok(e::fmi2GetRealStatus(inst, 2, &mut t));
                        assert!(t.is_finite());
                        time = t;
                    }
                }
                11 => {
                    ok(e::fmi2Terminate(inst));
                }
                12 => {
                    ok(e::fmi2Reset(inst));
                    time = 0.0;
                }
                13 => {
                    ok(e::fmi2GetFMUstate(inst, &mut state));
                }
                14 => {
                    ok(e::fmi2SetFMUstate(inst, state));
                }
                15 => {
                    let mut size = 0usize;
                    if ok(e::fmi2SerializedFMUstateSize(inst, state, &mut size)) {
                        blob = vec![0u8; size];
                        ok(e::fmi2SerializeFMUstate(inst, state, blob.as_mut_ptr().cast(), size));
                    }
                }
                16 => {
                    if let (Some(i), Some(x)) = (input.u8(), input.u8()) {
                        let mut b = blob.clone();
                        if !b.is_empty() && x % 2 == 0 {
                            let k = usize::from(i) % b.len();
                            b[k] ^= x | 1;
                        }
                        ok(e::fmi2DeSerializeFMUstate(inst, b.as_ptr().cast(), b.len(), &mut state));
                    }
                }
                _ => {
                    // Integers: Int32, UInt64 (seed) and Enumeration variables.
                    let vr = input.u32().unwrap_or(0) % (n_vars + 2);
                    let v = [c_int::from(input.u8().unwrap_or(1) % 4) - 1];
                    ok(e::fmi2SetInteger(inst, &vr, 1, v.as_ptr()));
                    let mut i = [0 as c_int; 1];
                    ok(e::fmi2GetInteger(inst, &vr, 1, i.as_mut_ptr()));
                    let mut s = [null::<c_char>(); 1];
                    ok(e::fmi2GetString(inst, &vr, 1, s.as_mut_ptr()));
                    ok(e::fmi2SetDebugLogging(inst, 1, 1, [c"logStatusWarning".as_ptr()].as_ptr()));
                    ok(e::fmi2EnterEventMode(inst));
                    ok(e::fmi2CancelStep(inst));
                    let (unknown, known) = (vr, input.u32().unwrap_or(0) % (n_vars + 2));
                    let seed = [input.f64().unwrap_or(1.0)];
                    let mut sens = [0.0f64; 1];
                    let status = e::fmi2GetDirectionalDerivative(
                        inst, &unknown, 1, &known, 1, seed.as_ptr(), sens.as_mut_ptr(),
                    );
                    check_finite(status, unknown, &sens);
                }
            }
        }
        if !inst.is_null() {
            if !state.is_null() {
                ok(e::fmi2FreeFMUstate(inst, &mut state));
            }
            e::fmi2FreeInstance(inst);
        }
    }
});
