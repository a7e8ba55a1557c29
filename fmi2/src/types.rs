//! The C types of the FMI 2.0 API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), written once
//! for the exporting FMU, the importing runner, the tests and the C fixtures' header
//! ([`crate::c_header`]).
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status` as it crosses the C ABI: a C enum, i.e. an `int`. A transparent integer rather
/// than a Rust enum, so that a value outside the six the standard defines, returned by a foreign
/// FMU or passed by a host, is a value to report and never undefined behaviour. The enumerators
/// are the constants below (module scope, as in C); [`crate::Status`] is the checked Rust view.
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct fmi2Status(pub c_int);

pub const fmi2OK: fmi2Status = fmi2Status(0);
pub const fmi2Warning: fmi2Status = fmi2Status(1);
pub const fmi2Discard: fmi2Status = fmi2Status(2);
pub const fmi2Error: fmi2Status = fmi2Status(3);
pub const fmi2Fatal: fmi2Status = fmi2Status(4);
pub const fmi2Pending: fmi2Status = fmi2Status(5);

/// `fmi2Type` values (passed as an int).
pub const fmi2ModelExchange: c_int = 0;
pub const fmi2CoSimulation: c_int = 1;

/// `fmi2StatusKind` values (passed as an int).
pub const fmi2DoStepStatus: c_int = 0;
pub const fmi2PendingStatus: c_int = 1;
pub const fmi2LastSuccessfulTime: c_int = 2;
pub const fmi2Terminated: c_int = 3;

/// `fmi2CallbackLogger`: `void (*)(env, instanceName, status, category, message, ...)`.
pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`. Function pointers may be NULL, hence `Option`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform` string.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` string.
pub const VERSION: &std::ffi::CStr = c"2.0";

// The function types of `fmi2FunctionTypes.h` (the common and Co-Simulation functions; the
// Model Exchange ones are not used by this project). An exporter checks its functions against
// them at compile time; an importer resolves symbols with them.
pub type fmi2GetTypesPlatformTYPE = unsafe extern "C" fn() -> fmi2String;
pub type fmi2GetVersionTYPE = unsafe extern "C" fn() -> fmi2String;
pub type fmi2SetDebugLoggingTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
pub type fmi2InstantiateTYPE = unsafe extern "C" fn(
    fmi2String,
    c_int,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
pub type fmi2FreeInstanceTYPE = unsafe extern "C" fn(fmi2Component);
pub type fmi2SetupExperimentTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
pub type fmi2EnterInitializationModeTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2ExitInitializationModeTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2TerminateTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2ResetTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2GetRealTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
pub type fmi2GetIntegerTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
pub type fmi2GetBooleanTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2GetStringTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
pub type fmi2SetRealTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
pub type fmi2SetIntegerTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
pub type fmi2SetBooleanTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
pub type fmi2SetStringTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
pub type fmi2GetFMUstateTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SetFMUstateTYPE = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
pub type fmi2FreeFMUstateTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2SerializedFMUstateSizeTYPE = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
pub type fmi2SerializeFMUstateTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
pub type fmi2DeSerializeFMUstateTYPE =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
pub type fmi2GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
pub type fmi2SetRealInputDerivativesTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *const fmi2Real,
) -> fmi2Status;
pub type fmi2GetRealOutputDerivativesTYPE = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *mut fmi2Real,
) -> fmi2Status;
pub type fmi2DoStepTYPE = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
pub type fmi2CancelStepTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2GetStatusTYPE = unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Status) -> fmi2Status;
pub type fmi2GetRealStatusTYPE = unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Real) -> fmi2Status;
pub type fmi2GetIntegerStatusTYPE = unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Integer) -> fmi2Status;
pub type fmi2GetBooleanStatusTYPE = unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2GetStringStatusTYPE = unsafe extern "C" fn(fmi2Component, c_int, *mut fmi2String) -> fmi2Status;
