//! Generic FMI 2.0 Co-Simulation export layer.
//!
//! A model implements [`Fmi2Slave`] (a variable table of typed getters/setters plus
//! initialise / step / state bytes) and calls [`fmi2_export!`], which emits every
//! `fmi2*` function of the FMI 2.0 CS C API as `#[no_mangle] extern "C"`. This crate supplies
//! the rest: the call-state machine of FMI 2.0 §4.2.4, the set rules by causality/variability/
//! initial, finite-value and min/max checks, GUID and resource-location checks, logging through
//! the host's `fmi2CallbackLogger` filtered by log category, `catch_unwind` at every entry point
//! (panics become fmi2Fatal), FMU state as a clone and a versioned serialised byte layout, and the
//! generated `modelDescription.xml`. There is no global mutable state: every instance is its own
//! heap object; the model table is immutable after it is built.

pub mod api;
pub mod cell;
pub mod instance;
pub mod logger;
pub mod model;
pub mod serialize;
pub mod slave;
pub mod types;

/// The project's one crate of FMI 2.0 definitions (types, status, attributes, host logger).
pub use fmi2;

pub use cell::ModelCell;
pub use instance::{Fail, MachineState};
pub use model::{
    BaseType, Causality, DefaultExperiment, Deps, Initial, Kind, Model, ModelInfo, Unit, Variability, Variable,
};
pub use slave::{Fmi2Slave, InstantiateContext, StepError, StepOutcome};

/// Emits the `#[no_mangle] extern "C"` FMI 2.0 CS functions for `$slave` (a type implementing
/// [`Fmi2Slave`]). Use once per cdylib.
#[macro_export]
macro_rules! fmi2_export {
    ($slave:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use std::ffi::c_int;
            use $crate::types::*;
            type S = $slave;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                $crate::api::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                $crate::api::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                unsafe { $crate::api::set_debug_logging::<S>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    $crate::api::instantiate::<S>(name, fmu_type, guid, resources, functions, visible, logging_on)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { $crate::api::free_instance::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_def: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_def: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::setup_experiment::<S>(c, tol_def, tol, start, stop_def, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { $crate::api::enter_initialization_mode::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { $crate::api::exit_initialization_mode::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { $crate::api::terminate::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { $crate::api::reset::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::get_real::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { $crate::api::get_integer::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { $crate::api::get_boolean::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { $crate::api::get_string::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::set_real::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { $crate::api::set_integer::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { $crate::api::set_boolean::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { $crate::api::set_string::<S>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { $crate::api::get_fmu_state::<S>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                unsafe { $crate::api::set_fmu_state::<S>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { $crate::api::free_fmu_state::<S>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { $crate::api::serialized_fmu_state_size::<S>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { $crate::api::serialize_fmu_state::<S>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { $crate::api::deserialize_fmu_state::<S>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::get_directional_derivative::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::set_real_input_derivatives::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { $crate::api::get_real_output_derivatives::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { $crate::api::do_step::<S>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { $crate::api::cancel_step::<S>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Status) -> fmi2Status {
                unsafe { $crate::api::get_status::<S>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Real) -> fmi2Status {
                unsafe { $crate::api::get_real_status::<S>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { $crate::api::get_integer_status::<S>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { $crate::api::get_boolean_status::<S>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { $crate::api::get_string_status::<S>(c, kind, v) }
            }
            // Frees the variable table when the host unloads the binary (see `ModelCell`).
            #[cfg(target_os = "linux")]
            #[used]
            #[link_section = ".fini_array"]
            static RELEASE_MODEL_AT_UNLOAD: unsafe extern "C" fn() = release_model_at_unload;
            unsafe extern "C" fn release_model_at_unload() {
                // SAFETY: runs when the binary is unloaded (or the process exits); the cell keeps
                // the table if an instance is still alive.
                unsafe { <S as $crate::Fmi2Slave>::model_cell().release() }
            }

            // Every export has the signature of fmi2FunctionTypes.h, checked at compile time.
            const _: () = {
                let _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
                let _: fmi2GetVersionTYPE = fmi2GetVersion;
                let _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
                let _: fmi2InstantiateTYPE = fmi2Instantiate;
                let _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
                let _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
                let _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
                let _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
                let _: fmi2TerminateTYPE = fmi2Terminate;
                let _: fmi2ResetTYPE = fmi2Reset;
                let _: fmi2GetRealTYPE = fmi2GetReal;
                let _: fmi2GetIntegerTYPE = fmi2GetInteger;
                let _: fmi2GetBooleanTYPE = fmi2GetBoolean;
                let _: fmi2GetStringTYPE = fmi2GetString;
                let _: fmi2SetRealTYPE = fmi2SetReal;
                let _: fmi2SetIntegerTYPE = fmi2SetInteger;
                let _: fmi2SetBooleanTYPE = fmi2SetBoolean;
                let _: fmi2SetStringTYPE = fmi2SetString;
                let _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
                let _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
                let _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
                let _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
                let _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
                let _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
                let _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
                let _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
                let _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
                let _: fmi2DoStepTYPE = fmi2DoStep;
                let _: fmi2CancelStepTYPE = fmi2CancelStep;
                let _: fmi2GetStatusTYPE = fmi2GetStatus;
                let _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
                let _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
                let _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
                let _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
            };
        }
        pub use __fmi2_exports::*;
    };
}
