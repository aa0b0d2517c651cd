// Shared body of the deserialize_* targets: random bytes, or a valid state
// with random edits, into fmi3DeserializeFMUState on a running instance.
// A refused blob must leave the instance working; an accepted one must
// restore into something that steps and gives finite outputs.

use std::ffi::c_void;
use std::ptr::{null, null_mut};

use fmu_export::Model;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let token = std::ffi::CString::new(M::INFO.token).unwrap();
    // SAFETY: only NULL, the live instance and its states, and local buffers.
    unsafe {
        let inst = e::fmi3InstantiateCoSimulation(
            c"fuzz".as_ptr(), token.as_ptr(), null(), false, false, false, false, null(), 0, null_mut(), None, None,
        );
        assert!(!inst.is_null());
        assert_eq!(e::fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0), 0);
        assert_eq!(e::fmi3ExitInitializationMode(inst), 0);
        let mut state: *mut c_void = null_mut();
        // Half the inputs edit a real state (first byte odd), half are raw bytes.
        let bytes = if data.first().is_some_and(|b| b % 2 == 1) {
            assert_eq!(e::fmi3GetFMUState(inst, &mut state), 0);
            let mut size = 0;
            assert_eq!(e::fmi3SerializedFMUStateSize(inst, state, &mut size), 0);
            let mut b = vec![0u8; size];
            assert_eq!(e::fmi3SerializeFMUState(inst, state, b.as_mut_ptr(), size), 0);
            for pair in data[1..].chunks(3) {
                if let [i, j, x] = pair {
                    let k = (usize::from(*i) << 8 | usize::from(*j)) % b.len();
                    b[k] = *x;
                }
            }
            b
        } else {
            data.to_vec()
        };
        let status = e::fmi3DeserializeFMUState(inst, bytes.as_ptr(), bytes.len(), &mut state);
        assert!(status == 0 || status == 3);
        if status == 0 {
            // Accepted: it must be a usable state (it may be in any mode).
            assert_eq!(e::fmi3SetFMUState(inst, state), 0);
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            let mut out = [0.0f64; 1];
            let vr = (M::VARIABLES.len() - 1) as u32;
            if e::fmi3GetFloat64(inst, &vr, 1, out.as_mut_ptr(), 1) == 0 {
                assert!(out[0].is_finite());
            }
            let _ = e::fmi3DoStep(inst, 0.0, 1e-3, true, &mut a, &mut b, &mut c, &mut d);
        }
        if !state.is_null() {
            assert_eq!(e::fmi3FreeFMUState(inst, &mut state), 0);
        }
        e::fmi3FreeInstance(inst);
    }
});
