//! FMU state through the `fmi` importer: its safe API has no FMU-state
//! calls (fmi 0.8 compiles them out), so this test loads the FMU with the
//! importer and calls the state functions through the raw bindings it gives.

use std::ffi::CString;
use std::ptr::null_mut;

use fmi::fmi3::binding::{self as b, Fmi3Binding};
use fmi::fmi3::import::Fmi3Import;
use fmi::import;
use fmi::traits::FmiImport;

const OK: b::fmi3Status = 0;
const ERROR: b::fmi3Status = 3;

/// One HalfCar instance over the raw C API.
struct Raw {
    lib: Fmi3Binding,
    inst: b::fmi3Instance,
}

impl Raw {
    fn new(import: &Fmi3Import, name: &str) -> Self {
        let lib = import.binding("HalfCar").unwrap();
        let token = CString::new(import.model_description().instantiation_token.clone()).unwrap();
        let name = CString::new(name).unwrap();
        // SAFETY: valid C strings; NULL resource path, environment and callbacks are allowed.
        let inst = unsafe {
            lib.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                null_mut(),
                None,
                None,
            )
        };
        assert!(!inst.is_null());
        Self { lib, inst }
    }

    fn start(&mut self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                self.lib
                    .fmi3EnterInitializationMode(self.inst, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(self.lib.fmi3ExitInitializationMode(self.inst), OK);
        }
    }

    /// Steps from point k0 for n points with a fixed input; returns acc_s, F_1.
    fn run(&mut self, k0: usize, n: usize) -> Vec<[f64; 2]> {
        let (dt, y_vr, out_vr) = (1e-3, [17u32, 18], [19u32, 27]);
        let mut rows = Vec::new();
        for k in k0 + 1..=k0 + n {
            let (mut a, mut t, mut e, mut l) = (false, false, false, 0.0);
            let y = [
                1e-3 * (0.013 * k as f64).sin(),
                5e-4 * (0.007 * k as f64).cos(),
            ];
            let mut out = [0.0; 2];
            // SAFETY: a live instance; arrays of the lengths given.
            unsafe {
                let s = self.lib.fmi3DoStep(
                    self.inst,
                    (k - 1) as f64 * dt,
                    dt,
                    true,
                    &mut a,
                    &mut t,
                    &mut e,
                    &mut l,
                );
                assert_eq!(s, OK);
                assert_eq!(
                    self.lib
                        .fmi3SetFloat64(self.inst, y_vr.as_ptr(), 2, y.as_ptr(), 2),
                    OK
                );
                assert_eq!(
                    self.lib
                        .fmi3GetFloat64(self.inst, out_vr.as_ptr(), 2, out.as_mut_ptr(), 2),
                    OK
                );
            }
            rows.push(out);
        }
        rows
    }

    fn get_state(&mut self) -> b::fmi3FMUState {
        let mut s: b::fmi3FMUState = null_mut();
        // SAFETY: a live instance, a writable handle slot.
        assert_eq!(unsafe { self.lib.fmi3GetFMUState(self.inst, &mut s) }, OK);
        s
    }

    fn serialize(&mut self, s: b::fmi3FMUState) -> Vec<u8> {
        let mut size = 0usize;
        // SAFETY: a live instance and state handle; a buffer of the size it reports.
        unsafe {
            assert_eq!(
                self.lib.fmi3SerializedFMUStateSize(self.inst, s, &mut size),
                OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                self.lib
                    .fmi3SerializeFMUState(self.inst, s, bytes.as_mut_ptr(), size),
                OK
            );
            bytes
        }
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<b::fmi3FMUState, b::fmi3Status> {
        let mut s: b::fmi3FMUState = null_mut();
        // SAFETY: a live instance; bytes.len() readable bytes.
        let status = unsafe {
            self.lib
                .fmi3DeserializeFMUState(self.inst, bytes.as_ptr(), bytes.len(), &mut s)
        };
        if status == OK {
            Ok(s)
        } else {
            Err(status)
        }
    }

    fn set_state(&mut self, s: b::fmi3FMUState) -> b::fmi3Status {
        // SAFETY: a live instance; the handle is checked by the FMU.
        unsafe { self.lib.fmi3SetFMUState(self.inst, s) }
    }

    fn free_state(&mut self, mut s: b::fmi3FMUState) {
        // SAFETY: a live instance and a handle of it.
        assert_eq!(unsafe { self.lib.fmi3FreeFMUState(self.inst, &mut s) }, OK);
        assert!(s.is_null());
    }
}

impl Drop for Raw {
    fn drop(&mut self) {
        // SAFETY: the instance was made by this binding and is freed once.
        unsafe { self.lib.fmi3FreeInstance(self.inst) };
    }
}

fn load() -> Fmi3Import {
    let dir = std::env::var("FMU_DIR")
        .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu").to_string());
    import::from_path(format!("{dir}/HalfCar.fmu")).expect("HalfCar.fmu: run ./build_fmu.sh first")
}

#[test]
fn rollback_and_serialized_restore_are_bit_identical() {
    let import = load();
    let mut car = Raw::new(&import, "car");
    car.start();
    car.run(0, 100);
    let saved = car.get_state();
    let ahead = car.run(100, 100);
    assert_eq!(car.set_state(saved), OK);
    assert_eq!(car.run(100, 100), ahead);

    let bytes = car.serialize(saved);
    let mut other = Raw::new(&import, "other");
    let restored = other.deserialize(&bytes).unwrap();
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(other.run(100, 100), ahead);
    other.free_state(restored);
    car.free_state(saved);
}

#[test]
fn bad_blobs_and_handles_are_refused() {
    let import = load();
    let mut car = Raw::new(&import, "car");
    car.start();
    car.run(0, 10);
    let s = car.get_state();
    let good = car.serialize(s);
    let mut flipped = good.clone();
    flipped[40] ^= 1;
    let mut version = good.clone();
    version[8] = 7;
    for bad in [
        &good[..good.len() - 1],
        &good[..20],
        &flipped[..],
        &version[..],
        &[][..],
    ] {
        assert_eq!(car.deserialize(bad).unwrap_err(), ERROR);
    }
    assert_eq!(car.set_state(null_mut()), ERROR);
    car.free_state(s);
    // Still a working instance.
    assert_eq!(car.run(10, 5).len(), 5);
}
