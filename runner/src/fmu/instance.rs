//! The FMU's shared library (libloading) with every FMI 2.0 function resolved, and RAII
//! instances on top of it. All `fmi2Status` values become `Result` in one place: [`check`].
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use super::description::ModelDescription;

pub type Component = *mut c_void;
pub type Fmi2Status = c_int;
pub type ValueRef = u32;

pub const FMI2_OK: Fmi2Status = 0;
pub const FMI2_WARNING: Fmi2Status = 1;
pub const FMI2_DISCARD: Fmi2Status = 2;
pub const FMI2_ERROR: Fmi2Status = 3;
pub const FMI2_FATAL: Fmi2Status = 4;
pub const FMI2_PENDING: Fmi2Status = 5;
const FMI2_COSIMULATION: c_int = 1;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2; // fmi2StatusKind::fmi2LastSuccessfulTime
const FMI2_TERMINATED: c_int = 3; // fmi2StatusKind::fmi2Terminated

/// fmi2CallbackFunctions (FMI 2.0 spec 2.1.5).
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...),
    pub allocate_memory: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    pub free_memory: unsafe extern "C" fn(*mut c_void),
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

extern "C" {
    fn fmurunner_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// Where an instance's log messages go: kept in order, read by the case after each call.
#[derive(Debug, Default)]
pub struct LogSink {
    pub lines: Mutex<Vec<String>>,
}

fn status_name(s: c_int) -> &'static str {
    match s {
        FMI2_OK => "OK",
        FMI2_WARNING => "Warning",
        FMI2_DISCARD => "Discard",
        FMI2_ERROR => "Error",
        FMI2_FATAL => "Fatal",
        FMI2_PENDING => "Pending",
        _ => "?",
    }
}

/// Called by the C shim with the formatted message.
#[no_mangle]
pub extern "C" fn fmurunner_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings (FMI 2.0 logger contract).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: env is the `LogSink` the instance owns; it outlives the FMU component.
    let sink = unsafe { &*(env as *const LogSink) };
    let line = format!("[{}] [{}] [{}] {}", text(instance), status_name(status), text(category), text(message));
    if let Ok(mut l) = sink.lines.lock() {
        l.push(line);
    }
}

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
    #[error("{function} returned fmi2{status}{}", log_suffix(.log))]
    Status { function: &'static str, status: &'static str, log: Vec<String> },
    #[error("fmi2Instantiate returned NULL for instance {instance:?}{}", log_suffix(.log))]
    Instantiate { instance: String, log: Vec<String> },
    #[error("{function}: {message}")]
    Usage { function: &'static str, message: String },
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

fn log_suffix(log: &[String]) -> String {
    match log.last() {
        Some(l) => format!(" (last FMU message: {l})"),
        None => String::new(),
    }
}

macro_rules! fmi2_functions {
    ($($field:ident : $sym:literal => fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// Every FMI 2.0 (Co-Simulation) function, resolved once when the binary is loaded.
        #[allow(non_snake_case)]
        pub struct Functions { $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)* }
        impl Functions {
            fn resolve(lib: &libloading::Library, fmu: &Path, identifier: &str) -> Result<Self, LoadError> {
                Ok(Self { $($field: {
                    // SAFETY: the symbol's type is the one the FMI 2.0 standard headers declare.
                    let s: libloading::Symbol<unsafe extern "C" fn($($arg),*) $(-> $ret)?> =
                        unsafe { lib.get(concat!($sym, "\0").as_bytes()) }
                        .map_err(|_| LoadError::MissingSymbol { fmu: fmu.to_path_buf(), identifier: identifier.to_string(), symbol: $sym })?;
                    *s
                },)* })
            }
        }
    };
}

type CStrP = *const c_char;
fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform" => fn() -> CStrP;
    get_version: "fmi2GetVersion" => fn() -> CStrP;
    set_debug_logging: "fmi2SetDebugLogging" => fn(Component, c_int, usize, *const CStrP) -> Fmi2Status;
    instantiate: "fmi2Instantiate" => fn(CStrP, c_int, CStrP, CStrP, *const CallbackFunctions, c_int, c_int) -> Component;
    free_instance: "fmi2FreeInstance" => fn(Component);
    setup_experiment: "fmi2SetupExperiment" => fn(Component, c_int, f64, f64, c_int, f64) -> Fmi2Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fn(Component) -> Fmi2Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fn(Component) -> Fmi2Status;
    terminate: "fmi2Terminate" => fn(Component) -> Fmi2Status;
    reset: "fmi2Reset" => fn(Component) -> Fmi2Status;
    get_real: "fmi2GetReal" => fn(Component, *const ValueRef, usize, *mut f64) -> Fmi2Status;
    get_integer: "fmi2GetInteger" => fn(Component, *const ValueRef, usize, *mut c_int) -> Fmi2Status;
    get_boolean: "fmi2GetBoolean" => fn(Component, *const ValueRef, usize, *mut c_int) -> Fmi2Status;
    get_string: "fmi2GetString" => fn(Component, *const ValueRef, usize, *mut CStrP) -> Fmi2Status;
    set_real: "fmi2SetReal" => fn(Component, *const ValueRef, usize, *const f64) -> Fmi2Status;
    set_integer: "fmi2SetInteger" => fn(Component, *const ValueRef, usize, *const c_int) -> Fmi2Status;
    set_boolean: "fmi2SetBoolean" => fn(Component, *const ValueRef, usize, *const c_int) -> Fmi2Status;
    set_string: "fmi2SetString" => fn(Component, *const ValueRef, usize, *const CStrP) -> Fmi2Status;
    get_fmu_state: "fmi2GetFMUstate" => fn(Component, *mut *mut c_void) -> Fmi2Status;
    set_fmu_state: "fmi2SetFMUstate" => fn(Component, *mut c_void) -> Fmi2Status;
    free_fmu_state: "fmi2FreeFMUstate" => fn(Component, *mut *mut c_void) -> Fmi2Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(Component, *mut c_void, *mut usize) -> Fmi2Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fn(Component, *mut c_void, *mut u8, usize) -> Fmi2Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(Component, *const u8, usize, *mut *mut c_void) -> Fmi2Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(Component, *const ValueRef, usize, *const ValueRef, usize, *const f64, *mut f64) -> Fmi2Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fn(Component, *const ValueRef, usize, *const c_int, *const f64) -> Fmi2Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fn(Component, *const ValueRef, usize, *const c_int, *mut f64) -> Fmi2Status;
    do_step: "fmi2DoStep" => fn(Component, f64, f64, c_int) -> Fmi2Status;
    cancel_step: "fmi2CancelStep" => fn(Component) -> Fmi2Status;
    get_status: "fmi2GetStatus" => fn(Component, c_int, *mut c_int) -> Fmi2Status;
    get_real_status: "fmi2GetRealStatus" => fn(Component, c_int, *mut f64) -> Fmi2Status;
    get_integer_status: "fmi2GetIntegerStatus" => fn(Component, c_int, *mut c_int) -> Fmi2Status;
    get_boolean_status: "fmi2GetBooleanStatus" => fn(Component, c_int, *mut c_int) -> Fmi2Status;
    get_string_status: "fmi2GetStringStatus" => fn(Component, c_int, *mut CStrP) -> Fmi2Status;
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
pub fn check(status: Fmi2Status, function: &'static str, sink: &LogSink) -> Result<(), FmiError> {
    match status {
        FMI2_OK | FMI2_WARNING => Ok(()),
        s => Err(FmiError::Status {
            function,
            status: status_name(s),
            log: sink.lines.lock().map(|l| l.iter().rev().take(3).rev().cloned().collect()).unwrap_or_default(),
        }),
    }
}

/// One FMU instance (fmi2Component); freed on drop.
pub struct Instance {
    lib: Arc<FmuLibrary>,
    component: Component,
    // Boxed so their addresses stay fixed while the FMU holds them.
    _callbacks: Box<CallbackFunctions>,
    sink: Box<LogSink>,
    fatal: bool,
    pub name: String,
    str_buf: Vec<CString>,
    int_buf: Vec<c_int>,
}

// SAFETY: an FMI 2.0 component may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(lib: Arc<FmuLibrary>, name: &str, logging_on: bool) -> Result<Self, FmiError> {
        let sink = Box::new(LogSink::default());
        let callbacks = Box::new(CallbackFunctions {
            logger: fmurunner_logger,
            allocate_memory: libc::calloc,
            free_memory: libc::free,
            step_finished: None,
            component_environment: &*sink as *const LogSink as *mut c_void,
        });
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
                FMI2_COSIMULATION,
                guid.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        if component.is_null() {
            let log = sink.lines.lock().map(|l| l.clone()).unwrap_or_default();
            return Err(FmiError::Instantiate { instance: name.to_string(), log });
        }
        Ok(Self {
            lib,
            component,
            _callbacks: callbacks,
            sink,
            fatal: false,
            name: name.to_string(),
            str_buf: Vec::new(),
            int_buf: Vec::new(),
        })
    }

    fn chk(&mut self, status: Fmi2Status, f: &'static str) -> Result<(), FmiError> {
        if status == FMI2_FATAL {
            self.fatal = true;
        }
        check(status, f, &self.sink)
    }

    /// Log lines the FMU has written since the last call.
    pub fn take_log(&self) -> Vec<String> {
        self.sink.lines.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default()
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
        let s = unsafe { (self.lib.functions.get_boolean_status)(self.component, FMI2_TERMINATED, &mut v) };
        self.chk(s, "fmi2GetBooleanStatus")?;
        Ok(v != 0)
    }
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let mut v = 0.0;
        let s = unsafe { (self.lib.functions.get_real_status)(self.component, FMI2_LAST_SUCCESSFUL_TIME, &mut v) };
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
        let mut tmp: Vec<CStrP> = vec![std::ptr::null(); vr.len()];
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
        let ptrs: Vec<CStrP> = self.str_buf.iter().map(|c| c.as_ptr()).collect();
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
