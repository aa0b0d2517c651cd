//! `__export_fmi2!`: the 44 `fmi2*` C symbols, forwarded to the same
//! generic bodies as the FMI 3 ones.

/// The 44 `fmi2*` symbols of FMI 2.0 (Co-Simulation; the Model Exchange
/// ones refuse), from the same bodies as the FMI 3 ones: one library
/// serves both the FMI 2 and the FMI 3 FMU.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2 {
    ($m:ident) => {
        /// The 44 exported `fmi2*` functions.
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use std::ffi::c_char;
            use $crate::ffi::fmi2::*;
            use $crate::ffi::{FmiString, FmuState, Instance, Status, ValueReference};
            use $crate::instance as api;
            type M = super::$m;
            /// The model these functions export (for tests and fuzz targets).
            pub type Model = super::$m;

            const NO_ME: &str = "this FMU is Co-Simulation only";
            const NO_ASYNC: &str = "fmi2DoStep always completes: there is no pending step";

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                c"default".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                c"2.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Component, on: Boolean, n: usize, categories: *const FmiString,
            ) -> Status {
                // SAFETY: the importer passes n category strings (FMI contract).
                unsafe { api::set_debug_logging::<M>(c, "fmi2SetDebugLogging", on != 0, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: FmiString, fmu_type: FmuType, guid: FmiString, resource_location: FmiString,
                functions: *const CallbackFunctions, _visible: Boolean, logging_on: Boolean,
            ) -> Component {
                // SAFETY: strings NULL or NUL-terminated, functions valid (FMI contract).
                unsafe { api::fmi2::instantiate::<M>(name, fmu_type, guid, resource_location, functions, logging_on) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::free_instance::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Component, _tolerance_defined: Boolean, _tolerance: f64, start_time: f64,
                stop_time_defined: Boolean, stop_time: f64,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::setup_experiment::<M>(c, start_time, stop_time_defined, stop_time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::enter_initialization_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::exit_initialization_mode::<M>(c, "fmi2ExitInitializationMode") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::terminate::<M>(c, "fmi2Terminate") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::reset::<M>(c, "fmi2Reset") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut f64,
            ) -> Status {
                // SAFETY: nvr elements in each array (FMI contract).
                unsafe { api::get_scalars::<M, f64>(c, "fmi2GetReal", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const f64,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::set_scalars::<M, f64>(c, "fmi2SetReal", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut Integer,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::get_integers::<M>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const Integer,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::set_integers::<M>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Component, _vr: *const ValueReference, nvr: usize, _value: *mut Boolean,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(c, "fmi2GetBoolean", nvr, true) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Component, _vr: *const ValueReference, nvr: usize, _value: *const Boolean,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::no_variables_of_type::<M>(c, "fmi2SetBoolean", nvr, false) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut FmiString,
            ) -> Status {
                // SAFETY: nvr elements in each array (FMI contract).
                unsafe { api::get_strings::<M>(c, "fmi2GetString", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const FmiString,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::set_strings::<M>(c, "fmi2SetString", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Status {
                // SAFETY: the importer's pointers (FMI contract), checked inside.
                unsafe { api::get_fmu_state::<M>(c, "fmi2GetFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::set_fmu_state::<M>(c, "fmi2SetFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::free_fmu_state::<M>(c, "fmi2FreeFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Component, state: FmuState, size: *mut usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialized_size::<M>(c, "fmi2SerializedFMUstateSize", state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Component, state: FmuState, bytes: *mut Byte, size: usize,
            ) -> Status {
                // SAFETY: as above; fmi2Byte is a C char, read as a byte.
                unsafe { api::serialize::<M>(c, "fmi2SerializeFMUstate", state, bytes.cast(), size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Component, bytes: *const Byte, size: usize, state: *mut FmuState,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::deserialize::<M>(c, "fmi2DeSerializeFMUstate", bytes.cast(), size, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Component, unknowns: *const ValueReference, nu: usize,
                knowns: *const ValueReference, nk: usize, dv_known: *const f64, dv_unknown: *mut f64,
            ) -> Status {
                // SAFETY: nk seeds and nu sensitivities (FMI contract).
                unsafe {
                    api::directional_derivative::<M>(
                        c, "fmi2GetDirectionalDerivative", unknowns, nu, knowns, nk, dv_known, nk,
                        dv_unknown, nu,
                    )
                }
            }

            $crate::__unsupported!(M, fmi2EnterEventMode() NO_ME);
            $crate::__unsupported!(M, fmi2NewDiscreteStates(info: *mut EventInfo) NO_ME);
            $crate::__unsupported!(M, fmi2EnterContinuousTimeMode() NO_ME);
            $crate::__unsupported!(M, fmi2CompletedIntegratorStep(no_set: Boolean, enter: *mut Boolean,
                term: *mut Boolean) NO_ME);
            $crate::__unsupported!(M, fmi2SetTime(t: f64) NO_ME);
            $crate::__unsupported!(M, fmi2SetContinuousStates(x: *const f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetDerivatives(dx: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetEventIndicators(z: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetNominalsOfContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2SetRealInputDerivatives(vr: *const ValueReference, nvr: usize,
                order: *const Integer, value: *const f64)
                "input derivatives are not used (canInterpolateInputs = false)");
            $crate::__unsupported!(M, fmi2GetRealOutputDerivatives(vr: *const ValueReference, nvr: usize,
                order: *const Integer, value: *mut f64)
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)");
            $crate::__unsupported!(M, fmi2CancelStep() NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetStatus(s: StatusKind, value: *mut Status) NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetIntegerStatus(s: StatusKind, value: *mut Integer) NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetStringStatus(s: StatusKind, value: *mut FmiString) NO_ASYNC);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, s: StatusKind, value: *mut f64) -> Status {
                // SAFETY: the importer's pointer (FMI contract), checked inside.
                unsafe { api::fmi2::get_real_status::<M>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, s: StatusKind, value: *mut Boolean) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::get_boolean_status::<M>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Component, current: f64, h: f64, _no_set_prior: Boolean,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::do_step::<M>(c, current, h) }
            }

            // Keeps the unused-import lint quiet.
            #[allow(dead_code)]
            fn _types(_: Instance) {}
        }
    };
}
