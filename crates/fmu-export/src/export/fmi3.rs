//! `export_fmu!`: the 75 `fmi3*` C symbols (and, through `__export_fmi2!`,
//! the 44 `fmi2*` ones), each a one-line forward to the generic bodies of
//! [`crate::instance`]; the typed getters and setters through the helper
//! macros before it.

#[doc(hidden)]
#[macro_export]
macro_rules! __unsupported {
    ($m:ty, $name:ident ( $($arg:ident : $ty:ty),* ) $why:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: Instance, $($arg: $ty),*) -> Status {
            $(let _ = $arg;)*
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe { $crate::instance::unsupported::<$m>(instance, stringify!($name), $why) }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __scalar_get_set {
    ($m:ty, $get:ident, $set:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: Instance,
            vrs: *const ValueReference,
            nvr: usize,
            values: *mut $t,
            nv: usize,
        ) -> Status {
            // SAFETY: array lengths by the FMI contract.
            unsafe {
                $crate::instance::get_scalars::<$m, $t>(
                    instance,
                    stringify!($get),
                    vrs,
                    nvr,
                    values,
                    nv,
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: Instance,
            vrs: *const ValueReference,
            nvr: usize,
            values: *const $t,
            nv: usize,
        ) -> Status {
            // SAFETY: array lengths by the FMI contract.
            unsafe {
                $crate::instance::set_scalars::<$m, $t>(
                    instance,
                    stringify!($set),
                    vrs,
                    nvr,
                    values,
                    nv,
                )
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __untyped_get {
    ($m:ty, $name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Instance,
            _vrs: *const ValueReference,
            nvr: usize,
            _values: *mut $t,
            _nv: usize,
        ) -> Status {
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe {
                $crate::instance::no_variables_of_type::<$m>(instance, stringify!($name), nvr, true)
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __untyped_set {
    ($m:ty, $name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Instance,
            _vrs: *const ValueReference,
            nvr: usize,
            _values: *const $t,
            _nv: usize,
        ) -> Status {
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe {
                $crate::instance::no_variables_of_type::<$m>(
                    instance,
                    stringify!($name),
                    nvr,
                    false,
                )
            }
        }
    };
}

/// Emits the 75 `fmi3*` C symbols of FMI 3.0 and the 44 `fmi2*` of FMI 2.0 for the model type `$m`,
/// each forwarding to the generic bodies in [`crate::instance`].
#[macro_export]
macro_rules! export_fmu {
    ($m:ident) => {
        /// The 75 exported `fmi3*` functions.
        pub mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use std::ffi::{c_char, c_void};
            use $crate::ffi::*;
            use $crate::instance as api;
            type M = super::$m;
            /// The model these functions export (for tests and fuzz targets).
            pub type Model = super::$m;

            const NO_EVENTS: &str = "event mode is not supported by this FMU";
            const NO_ME: &str = "this FMU is Co-Simulation only";
            const NO_CLOCKS: &str = "this FMU has no clocks";

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                c"3.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: Instance, on: bool, n: usize, categories: *const FmiString,
            ) -> Status {
                // SAFETY: the importer passes n category strings (FMI contract).
                unsafe { api::set_debug_logging::<M>(instance, "fmi3SetDebugLogging", on, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: FmiString, token: FmiString, resource_path: FmiString, _visible: bool,
                logging_on: bool, _event_mode_used: bool, _early_return_allowed: bool,
                _required: *const ValueReference, _n_required: usize,
                env: InstanceEnvironment, logger: LogMessageCallback,
                _intermediate: IntermediateUpdateCallback,
            ) -> Instance {
                // SAFETY: strings are NULL or NUL-terminated (FMI contract).
                unsafe { api::instantiate::<M>(name, token, resource_path, logging_on, env, logger) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: FmiString, _token: FmiString, _resource_path: FmiString, _visible: bool,
                _logging_on: bool, env: InstanceEnvironment, logger: LogMessageCallback,
            ) -> Instance {
                if let Some(cb) = logger {
                    // SAFETY: the importer's callback with static C strings.
                    unsafe { cb(env, ERROR, c"logStatusError".as_ptr(), c"fmi3InstantiateModelExchange: this FMU is Co-Simulation only".as_ptr()) };
                }
                std::ptr::null_mut()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: FmiString, _token: FmiString, _resource_path: FmiString, _visible: bool,
                _logging_on: bool, env: InstanceEnvironment, logger: LogMessageCallback,
                _clock_update: ClockUpdateCallback, _lock: PreemptionCallback,
                _unlock: PreemptionCallback,
            ) -> Instance {
                if let Some(cb) = logger {
                    // SAFETY: the importer's callback with static C strings.
                    unsafe { cb(env, ERROR, c"logStatusError".as_ptr(), c"fmi3InstantiateScheduledExecution: this FMU is Co-Simulation only".as_ptr()) };
                }
                std::ptr::null_mut()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: Instance) {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::free_instance::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: Instance, tolerance_defined: bool, tolerance: f64, start_time: f64,
                stop_time_defined: bool, stop_time: f64,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::enter_initialization_mode::<M>(instance, "fmi3EnterInitializationMode", tolerance_defined, tolerance, start_time, stop_time_defined, stop_time,) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::exit_initialization_mode::<M>(instance, "fmi3ExitInitializationMode") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::terminate::<M>(instance, "fmi3Terminate") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::reset::<M>(instance, "fmi3Reset") }
            }

            $crate::__scalar_get_set!(M, fmi3GetFloat64, fmi3SetFloat64, f64);
            $crate::__scalar_get_set!(M, fmi3GetInt32, fmi3SetInt32, i32);
            $crate::__scalar_get_set!(M, fmi3GetInt64, fmi3SetInt64, i64);
            $crate::__scalar_get_set!(M, fmi3GetUInt64, fmi3SetUInt64, u64);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: Instance, vrs: *const ValueReference, nvr: usize, values: *mut FmiString, nv: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe { api::get_strings::<M>(instance, "fmi3GetString", vrs, nvr, values, nv) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: Instance, vrs: *const ValueReference, nvr: usize, values: *const FmiString, nv: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe { api::set_strings::<M>(instance, "fmi3SetString", vrs, nvr, values, nv) }
            }

            $crate::__untyped_get!(M, fmi3GetFloat32, f32);
            $crate::__untyped_get!(M, fmi3GetInt8, i8);
            $crate::__untyped_get!(M, fmi3GetUInt8, u8);
            $crate::__untyped_get!(M, fmi3GetInt16, i16);
            $crate::__untyped_get!(M, fmi3GetUInt16, u16);
            $crate::__untyped_get!(M, fmi3GetUInt32, u32);
            $crate::__untyped_get!(M, fmi3GetBoolean, bool);
            $crate::__untyped_set!(M, fmi3SetFloat32, f32);
            $crate::__untyped_set!(M, fmi3SetInt8, i8);
            $crate::__untyped_set!(M, fmi3SetUInt8, u8);
            $crate::__untyped_set!(M, fmi3SetInt16, i16);
            $crate::__untyped_set!(M, fmi3SetUInt16, u16);
            $crate::__untyped_set!(M, fmi3SetUInt32, u32);
            $crate::__untyped_set!(M, fmi3SetBoolean, bool);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: Instance, _vrs: *const ValueReference, nvr: usize, _sizes: *mut usize,
                _values: *mut Binary, _nv: usize,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(instance, "fmi3GetBinary", nvr, true) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: Instance, _vrs: *const ValueReference, nvr: usize, _sizes: *const usize,
                _values: *const Binary, _nv: usize,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(instance, "fmi3SetBinary", nvr, false) }
            }

            $crate::__unsupported!(M, fmi3GetClock(vrs: *const ValueReference, nvr: usize, values: *mut bool) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetClock(vrs: *const ValueReference, nvr: usize, values: *const bool) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetNumberOfVariableDependencies(vr: ValueReference, n: *mut usize)
                "variable dependencies are given in the model description's ModelStructure");
            $crate::__unsupported!(M, fmi3GetVariableDependencies(dependent: ValueReference, ed: *mut usize,
                independents: *mut ValueReference, ei: *mut usize, kinds: *mut DependencyKind, n: usize)
                "variable dependencies are given in the model description's ModelStructure");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(instance: Instance, state: *mut FmuState) -> Status {
                // SAFETY: the importer's pointers (FMI contract), checked inside.
                unsafe { api::get_fmu_state::<M>(instance, "fmi3GetFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(instance: Instance, state: FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::set_fmu_state::<M>(instance, "fmi3SetFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(instance: Instance, state: *mut FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::free_fmu_state::<M>(instance, "fmi3FreeFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: Instance, state: FmuState, size: *mut usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialized_size::<M>(instance, "fmi3SerializedFMUStateSize", state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: Instance, state: FmuState, bytes: *mut u8, size: usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialize::<M>(instance, "fmi3SerializeFMUState", state, bytes, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: Instance, bytes: *const u8, size: usize, state: *mut FmuState,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::deserialize::<M>(instance, "fmi3DeserializeFMUState", bytes, size, state) }
            }

            #[no_mangle]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: Instance, unknowns: *const ValueReference, nu: usize,
                knowns: *const ValueReference, nk: usize, seed: *const f64, ns: usize,
                sensitivity: *mut f64, nsens: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe {
                    api::directional_derivative::<M>(
                        instance, "fmi3GetDirectionalDerivative", unknowns, nu, knowns, nk, seed, ns, sensitivity, nsens,
                    )
                }
            }
            $crate::__unsupported!(M, fmi3GetAdjointDerivative(u: *const ValueReference, nu: usize,
                k: *const ValueReference, nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize)
                "adjoint derivatives are not provided");
            $crate::__unsupported!(M, fmi3EnterConfigurationMode() "this FMU has no structural parameters");
            $crate::__unsupported!(M, fmi3ExitConfigurationMode() "this FMU has no structural parameters");
            $crate::__unsupported!(M, fmi3GetIntervalDecimal(vrs: *const ValueReference, nvr: usize, i: *mut f64, q: *mut IntervalQualifier) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetIntervalFraction(vrs: *const ValueReference, nvr: usize, c: *mut u64, r: *mut u64, q: *mut IntervalQualifier) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetShiftDecimal(vrs: *const ValueReference, nvr: usize, s: *mut f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetShiftFraction(vrs: *const ValueReference, nvr: usize, c: *mut u64, r: *mut u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetIntervalDecimal(vrs: *const ValueReference, nvr: usize, i: *const f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetIntervalFraction(vrs: *const ValueReference, nvr: usize, c: *const u64, r: *const u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetShiftDecimal(vrs: *const ValueReference, nvr: usize, s: *const f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetShiftFraction(vrs: *const ValueReference, nvr: usize, c: *const u64, r: *const u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3EnterEventMode() NO_EVENTS);
            $crate::__unsupported!(M, fmi3EvaluateDiscreteStates() NO_EVENTS);
            $crate::__unsupported!(M, fmi3UpdateDiscreteStates(a: *mut bool, b: *mut bool, c: *mut bool, d: *mut bool,
                e: *mut bool, t: *mut f64) NO_EVENTS);
            $crate::__unsupported!(M, fmi3EnterStepMode() "Step Mode is entered by fmi3ExitInitializationMode (no event mode)");
            $crate::__unsupported!(M, fmi3GetOutputDerivatives(vrs: *const ValueReference, nvr: usize, orders: *const i32,
                values: *mut f64, nv: usize) "output derivatives are not provided (maxOutputDerivativeOrder = 0)");
            $crate::__unsupported!(M, fmi3ActivateModelPartition(clock: ValueReference, t: f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3EnterContinuousTimeMode() NO_ME);
            $crate::__unsupported!(M, fmi3CompletedIntegratorStep(no_set: bool, enter: *mut bool, term: *mut bool) NO_ME);
            $crate::__unsupported!(M, fmi3SetTime(t: f64) NO_ME);
            $crate::__unsupported!(M, fmi3SetContinuousStates(x: *const f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetContinuousStateDerivatives(dx: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetEventIndicators(z: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNominalsOfContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNumberOfEventIndicators(n: *mut usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNumberOfContinuousStates(n: *mut usize) NO_ME);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: Instance, current: f64, h: f64, _no_set_prior: bool,
                event_handling_needed: *mut bool, terminate_simulation: *mut bool,
                early_return: *mut bool, last_successful_time: *mut f64,
            ) -> Status {
                // SAFETY: the output pointers come from the importer (FMI contract).
                unsafe {
                    api::do_step::<M>(instance, "fmi3DoStep", current, h, event_handling_needed,
                        terminate_simulation, early_return, last_successful_time)
                }
            }

            // Keeps the unused-import lint quiet where a model has no such type.
            #[allow(dead_code)]
            fn _types(_: *mut c_void) {}
        }

        $crate::__export_fmi2!($m);
    };
}
