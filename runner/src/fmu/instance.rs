//! The FMU's shared library (libloading) with every FMI 2.0 function resolved, and RAII
//! instances on top of it. All `fmi2Status` values become `Result` in one place: [`check`].
use std::ffi::{c_int, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmi2::host::HostLog;
use fmi2::types::*;
use fmi2::Status;

use super::description::ModelDescription;

pub type Component = fmi2Component;
pub type ValueRef = fmi2ValueReference;

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("FMU {fmu}: no binary for this platform: binaries/linux64/{identifier}.so is missing")]
    MissingBinary { fmu: PathBuf, identifier: String },
    #[error("FMU {fmu}: cannot load binaries/linux64/{identifier}.so: {message}")]
    Dlopen { fmu: PathBuf, identifier: String, message: String },
    #[error("FMU {fmu}: binaries/linux64/{identifier}.so does not export the FMI 2.0 function {symbol}")]
    MissingSymbol { fmu: PathBuf, identifier: String, symbol: &'static str },
}

/// A failed FMI call: the function, the status it returned and what the FMU logged.
#[derive(Debug, Clone, thiserror::Error)]
pub enum FmiError {
    #[error("{function} returned {}{}", status_text(*.status), log_suffix(.log))]
    Status { function: &'static str, status: fmi2Status, log: Vec<String> },
    #[error("fmi2Instantiate returned NULL for instance {instance:?}{}", log_suffix(.log))]
    Instantiate { instance: String, log: Vec<String> },
    #[error("{function}: {message}")]
    Usage { function: &'static str, message: String },
    /// A call on one instance of a system failed.
    #[error("instance '{instance}': {source}")]
    Member { instance: String, source: Box<FmiError> },
}

/// The FMU reads (or writes) as many values as there are value references: a shorter buffer
/// would be read or written past its end, so lengths that differ are refused before the call.
fn same_len(function: &'static str, refs: usize, values: usize) -> Result<(), FmiError> {
    if refs == values {
        Ok(())
    } else {
        Err(FmiError::Usage { function, message: format!("{refs} value references but {values} values") })
    }
}

impl FmiError {
    /// The status a failed call returned, if it returned one of the standard's six.
    pub fn status(&self) -> Option<Status> {
        match self {
            FmiError::Status { status, .. } => Status::from_c(*status).ok(),
            FmiError::Member { source, .. } => source.status(),
            _ => None,
        }
    }
}

fn status_text(s: fmi2Status) -> String {
    match Status::from_c(s) {
        Ok(k) => k.to_string(),
        Err(raw) => format!("{raw}, which is not an fmi2Status"),
    }
}

fn log_suffix(log: &[String]) -> String {
    match log.last() {
        Some(l) => format!(" (last FMU message: {l})"),
        None => String::new(),
    }
}

macro_rules! fmi2_functions {
    ($($field:ident : $sym:literal => $ty:ty;)*) => {
        /// Every FMI 2.0 (Co-Simulation) function, resolved once when the binary is loaded, with
        /// the types of `fmi2FunctionTypes.h` (from the fmi2 crate).
        #[allow(non_snake_case)]
        pub struct Functions { $(pub $field: $ty,)* }
        impl Functions {
            fn resolve(lib: &libloading::Library, fmu: &Path, identifier: &str) -> Result<Self, LoadError> {
                Ok(Self { $($field: {
                    // SAFETY: the symbol's type is the one the FMI 2.0 standard headers declare.
                    let s: libloading::Symbol<$ty> = unsafe { lib.get(concat!($sym, "\0").as_bytes()) }
                        .map_err(|_| LoadError::MissingSymbol { fmu: fmu.to_path_buf(), identifier: identifier.to_string(), symbol: $sym })?;
                    *s
                },)* })
            }
        }
    };
}

fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform" => fmi2GetTypesPlatformTYPE;
    get_version: "fmi2GetVersion" => fmi2GetVersionTYPE;
    set_debug_logging: "fmi2SetDebugLogging" => fmi2SetDebugLoggingTYPE;
    instantiate: "fmi2Instantiate" => fmi2InstantiateTYPE;
    free_instance: "fmi2FreeInstance" => fmi2FreeInstanceTYPE;
    setup_experiment: "fmi2SetupExperiment" => fmi2SetupExperimentTYPE;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fmi2EnterInitializationModeTYPE;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fmi2ExitInitializationModeTYPE;
    terminate: "fmi2Terminate" => fmi2TerminateTYPE;
    reset: "fmi2Reset" => fmi2ResetTYPE;
    get_real: "fmi2GetReal" => fmi2GetRealTYPE;
    get_integer: "fmi2GetInteger" => fmi2GetIntegerTYPE;
    get_boolean: "fmi2GetBoolean" => fmi2GetBooleanTYPE;
    get_string: "fmi2GetString" => fmi2GetStringTYPE;
    set_real: "fmi2SetReal" => fmi2SetRealTYPE;
    set_integer: "fmi2SetInteger" => fmi2SetIntegerTYPE;
    set_boolean: "fmi2SetBoolean" => fmi2SetBooleanTYPE;
    set_string: "fmi2SetString" => fmi2SetStringTYPE;
    get_fmu_state: "fmi2GetFMUstate" => fmi2GetFMUstateTYPE;
    set_fmu_state: "fmi2SetFMUstate" => fmi2SetFMUstateTYPE;
    free_fmu_state: "fmi2FreeFMUstate" => fmi2FreeFMUstateTYPE;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSizeTYPE;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fmi2SerializeFMUstateTYPE;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstateTYPE;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fmi2GetDirectionalDerivativeTYPE;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivativesTYPE;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fmi2GetRealOutputDerivativesTYPE;
    do_step: "fmi2DoStep" => fmi2DoStepTYPE;
    cancel_step: "fmi2CancelStep" => fmi2CancelStepTYPE;
    get_status: "fmi2GetStatus" => fmi2GetStatusTYPE;
    get_real_status: "fmi2GetRealStatus" => fmi2GetRealStatusTYPE;
    get_integer_status: "fmi2GetIntegerStatus" => fmi2GetIntegerStatusTYPE;
    get_boolean_status: "fmi2GetBooleanStatus" => fmi2GetBooleanStatusTYPE;
    get_string_status: "fmi2GetStringStatus" => fmi2GetStringStatusTYPE;
}

/// A loaded FMU binary. Shared by all instances (one dlopen per batch).
pub struct FmuLibrary {
    pub functions: Functions,
    pub guid: String,
    pub model_identifier: String,
    /// `file:` URI of the extracted FMU's resources folder.
    pub resource_uri: String,
    pub binary_path: PathBuf,
    _lib: libloading::Library,
}

impl FmuLibrary {
    /// Loads `binaries/linux64/<modelIdentifier>.so` from an extracted FMU folder; `fmu` (the
    /// .fmu file) names errors.
    pub fn load(extracted: &Path, md: &ModelDescription, fmu: &Path) -> Result<Arc<Self>, LoadError> {
        let id = &md.co_simulation.model_identifier;
        let path = extracted.join("binaries").join("linux64").join(format!("{id}.so"));
        if !path.is_file() {
            return Err(LoadError::MissingBinary { fmu: fmu.to_path_buf(), identifier: id.clone() });
        }
        // SAFETY: loading a shared library runs its initialisers; an FMU binary is trusted code
        // by the nature of co-simulation.
        let lib = unsafe { libloading::Library::new(&path) }.map_err(|e| LoadError::Dlopen {
            fmu: fmu.to_path_buf(),
            identifier: id.clone(),
            message: e.to_string(),
        })?;
        let functions = Functions::resolve(&lib, fmu, id)?;
        let abs = std::fs::canonicalize(extracted).unwrap_or_else(|_| extracted.to_path_buf()).join("resources");
        Ok(Arc::new(Self {
            functions,
            guid: md.guid.clone(),
            model_identifier: id.clone(),
            resource_uri: format!("file://{}", abs.display()),
            binary_path: path,
            _lib: lib,
        }))
    }
}

/// The single place an `fmi2Status` becomes a `Result`. Warnings pass.
pub fn check(status: fmi2Status, function: &'static str, log: &HostLog) -> Result<(), FmiError> {
    if Status::from_c(status).is_ok_and(Status::is_success) {
        Ok(())
    } else {
        Err(FmiError::Status { function, status, log: log.last_n(3).iter().map(|l| l.to_string()).collect() })
    }
}

/// One FMU instance (fmi2Component); freed on drop.
pub struct Instance {
    lib: Arc<FmuLibrary>,
    component: Component,
    // Boxed so their addresses stay fixed while the FMU holds them.
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Box<HostLog>,
    fatal: bool,
    pub name: String,
    str_buf: Vec<CString>,
    int_buf: Vec<c_int>,
}

// SAFETY: an FMI 2.0 component may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(lib: Arc<FmuLibrary>, name: &str, logging_on: bool) -> Result<Self, FmiError> {
        let log = Box::new(HostLog::default());
        let callbacks = Box::new(log.callbacks());
        let cname = CString::new(name).map_err(|_| FmiError::Usage {
            function: "fmi2Instantiate",
            message: format!("instance name {name:?} contains NUL"),
        })?;
        let guid = CString::new(lib.guid.clone()).unwrap_or_default();
        let res = CString::new(lib.resource_uri.clone()).unwrap_or_default();
        // SAFETY: all pointers are valid NUL-terminated strings / a live callbacks struct.
        let component = unsafe {
            (lib.functions.instantiate)(
                cname.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        if component.is_null() {
            let log = log.take().iter().map(|l| l.to_string()).collect();
            return Err(FmiError::Instantiate { instance: name.to_string(), log });
        }
        Ok(Self {
            lib,
            component,
            _callbacks: callbacks,
            log,
            fatal: false,
            name: name.to_string(),
            str_buf: Vec::new(),
            int_buf: Vec::new(),
        })
    }

    fn chk(&mut self, status: fmi2Status, f: &'static str) -> Result<(), FmiError> {
        if status == fmi2Fatal {
            self.fatal = true;
        }
        check(status, f, &self.log)
    }

    /// Log lines the FMU has written since the last call.
    pub fn take_log(&self) -> Vec<String> {
        self.log.take().iter().map(|l| l.to_string()).collect()
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        // SAFETY: live component.
        let s = unsafe {
            (self.lib.functions.setup_experiment)(
                self.component,
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.chk(s, "fmi2SetupExperiment")
    }
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        let s = unsafe { (self.lib.functions.enter_initialization_mode)(self.component) };
        self.chk(s, "fmi2EnterInitializationMode")
    }
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        let s = unsafe { (self.lib.functions.exit_initialization_mode)(self.component) };
        self.chk(s, "fmi2ExitInitializationMode")
    }
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        let s = unsafe { (self.lib.functions.terminate)(self.component) };
        self.chk(s, "fmi2Terminate")
    }
    /// fmi2DoStep. `Discard` is returned as an error like the others; see [`Self::terminated`].
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        let s = unsafe { (self.lib.functions.do_step)(self.component, t, h, 1) };
        self.chk(s, "fmi2DoStep")
    }
    /// fmi2GetBooleanStatus(fmi2Terminated): the FMU asked to end the simulation.
    pub fn terminated(&mut self) -> Result<bool, FmiError> {
        let mut v: c_int = 0;
        let s = unsafe { (self.lib.functions.get_boolean_status)(self.component, fmi2Terminated, &mut v) };
        self.chk(s, "fmi2GetBooleanStatus")?;
        Ok(v != 0)
    }
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let mut v = 0.0;
        let s = unsafe { (self.lib.functions.get_real_status)(self.component, fmi2LastSuccessfulTime, &mut v) };
        self.chk(s, "fmi2GetRealStatus")?;
        Ok(v)
    }

    pub fn get_real(&mut self, vr: &[ValueRef], out: &mut [f64]) -> Result<(), FmiError> {
        same_len("fmi2GetReal", vr.len(), out.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let s = unsafe { (self.lib.functions.get_real)(self.component, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.chk(s, "fmi2GetReal")
    }
    pub fn get_integer(&mut self, vr: &[ValueRef], out: &mut [i32]) -> Result<(), FmiError> {
        same_len("fmi2GetInteger", vr.len(), out.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let s = unsafe { (self.lib.functions.get_integer)(self.component, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.chk(s, "fmi2GetInteger")
    }
    pub fn get_boolean(&mut self, vr: &[ValueRef], out: &mut [bool]) -> Result<(), FmiError> {
        same_len("fmi2GetBoolean", vr.len(), out.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        self.int_buf.clear();
        self.int_buf.resize(vr.len(), 0);
        let s = unsafe {
            (self.lib.functions.get_boolean)(self.component, vr.as_ptr(), vr.len(), self.int_buf.as_mut_ptr())
        };
        self.chk(s, "fmi2GetBoolean")?;
        for (o, &t) in out.iter_mut().zip(&self.int_buf) {
            *o = t != 0;
        }
        Ok(())
    }
    pub fn get_string(&mut self, vr: &[ValueRef], out: &mut [String]) -> Result<(), FmiError> {
        same_len("fmi2GetString", vr.len(), out.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let mut tmp: Vec<fmi2String> = vec![std::ptr::null(); vr.len()];
        let s = unsafe { (self.lib.functions.get_string)(self.component, vr.as_ptr(), vr.len(), tmp.as_mut_ptr()) };
        self.chk(s, "fmi2GetString")?;
        for (o, p) in out.iter_mut().zip(tmp) {
            *o = if p.is_null() { String::new() } else { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() };
        }
        Ok(())
    }
    pub fn set_real(&mut self, vr: &[ValueRef], v: &[f64]) -> Result<(), FmiError> {
        same_len("fmi2SetReal", vr.len(), v.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let s = unsafe { (self.lib.functions.set_real)(self.component, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.chk(s, "fmi2SetReal")
    }
    pub fn set_integer(&mut self, vr: &[ValueRef], v: &[i32]) -> Result<(), FmiError> {
        same_len("fmi2SetInteger", vr.len(), v.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let s = unsafe { (self.lib.functions.set_integer)(self.component, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.chk(s, "fmi2SetInteger")
    }
    pub fn set_boolean(&mut self, vr: &[ValueRef], v: &[bool]) -> Result<(), FmiError> {
        same_len("fmi2SetBoolean", vr.len(), v.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        let tmp: Vec<c_int> = v.iter().map(|&b| b as c_int).collect();
        let s = unsafe { (self.lib.functions.set_boolean)(self.component, vr.as_ptr(), vr.len(), tmp.as_ptr()) };
        self.chk(s, "fmi2SetBoolean")
    }
    pub fn set_string(&mut self, vr: &[ValueRef], v: &[String]) -> Result<(), FmiError> {
        same_len("fmi2SetString", vr.len(), v.len())?;
        if vr.is_empty() {
            return Ok(());
        }
        self.str_buf.clear();
        for x in v {
            self.str_buf.push(CString::new(x.as_str()).map_err(|_| FmiError::Usage {
                function: "fmi2SetString",
                message: format!("value {x:?} contains NUL"),
            })?);
        }
        let ptrs: Vec<fmi2String> = self.str_buf.iter().map(|c| c.as_ptr()).collect();
        let s = unsafe { (self.lib.functions.set_string)(self.component, vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        self.chk(s, "fmi2SetString")
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.fatal {
            // SAFETY: the component was returned by fmi2Instantiate and is freed exactly once.
            unsafe { (self.lib.functions.free_instance)(self.component) };
        }
    }
}
