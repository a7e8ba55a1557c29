//! The FMI 2.0 CS entry points, generic over the slave. `fmi2_export!` emits `#[no_mangle]`
//! wrappers that call these. Every function validates the host's pointers and array lengths,
//! catches panics (fmi2Fatal) and never unwinds into the host.
#![allow(clippy::missing_safety_doc)]

use crate::instance::{allowed, Fail, Instance, MachineState, Snapshot, INSTANCE_MAGIC, SNAPSHOT_MAGIC};
use crate::logger::Logger;
use crate::serialize;
use crate::slave::Fmi2Slave;
use crate::types::*;
use std::ffi::{c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// Runs `f` on the instance behind `c`: null and foreign pointers, the fatal state and panics are
/// handled here, in one place, and the result's status is logged and applied to the state machine.
unsafe fn with_instance<S: Fmi2Slave>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<S>) -> Result<fmi2Status, Fail>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    let inst = c as *mut Instance<S>;
    // SAFETY: the host passes a component it got from fmi2Instantiate and has not freed; the magic
    // check catches most misuse (foreign or freed pointers) before anything else is touched.
    if unsafe { (*inst).magic } != INSTANCE_MAGIC {
        return fmi2Error;
    }
    if unsafe { (*inst).core.state } == MachineState::Fatal {
        // Logged like any refused call, but the state stays fatal (finish would make it error).
        unsafe { &*inst }.logger.log(
            fmi2Error,
            fmi2Error.category(),
            &format!("{function}: the instance is in state fatal; only fmi2FreeInstance is allowed"),
        );
        return fmi2Error;
    }
    let r = catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *inst })));
    let inst = unsafe { &mut *inst };
    match r {
        Ok(res) => inst.finish(function, res),
        Err(p) => {
            inst.core.state = MachineState::Fatal;
            inst.logger.log(
                fmi2Fatal,
                fmi2Fatal.category(),
                &format!("{function}: internal error (panic): {}", panic_text(&*p)),
            );
            fmi2Fatal
        }
    }
}

/// A host array of `n` elements; `None` = NULL with n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

fn null_arg(what: &str, n: usize) -> Fail {
    Fail::error(format!("argument `{what}` is NULL but {n} elements were announced"))
}

unsafe fn host_str(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// `file:///a/b%20c` → `/a/b c`. Only local `file:` URIs are accepted.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").filter(|r| !r.starts_with('/')).map(|r| format!("/{r}")))
        .ok_or_else(|| format!("fmuResourceLocation = \"{uri}\" is not a local file:// URI"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            // RFC 3986: `%` is always followed by two hex digits (a truncated escape included).
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => {
                    out.push(b);
                    i += 3;
                    continue;
                }
                None => return Err(format!("fmuResourceLocation = \"{uri}\" has a bad %-escape at byte {i}")),
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    let s = String::from_utf8(out).map_err(|_| format!("fmuResourceLocation = \"{uri}\" is not UTF-8"))?;
    let s = s.trim_end_matches('/');
    Ok(PathBuf::from(if s.is_empty() { "/" } else { s }))
}

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}
pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

pub unsafe fn instantiate<S: Fmi2Slave>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = unsafe { *functions };
        let name = unsafe { host_str(instance_name) };
        let cats: Vec<&'static str> = S::model().log_categories().iter().map(|c| c.0).collect();
        let logger =
            Logger::new(f.logger, f.componentEnvironment, name.as_deref().unwrap_or("?"), cats, logging_on != 0);
        let fail = |m: String| {
            logger.log(fmi2Error, fmi2Error.category(), &format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail("argument `instanceName` is NULL or empty; a non-empty name is required".into());
        };
        if fmu_type != fmi2CoSimulation {
            return fail(format!(
                "fmuType = {fmu_type} ({}); this FMU supports only fmi2CoSimulation (1)",
                if fmu_type == fmi2ModelExchange { "fmi2ModelExchange" } else { "unknown" }
            ));
        }
        let want = S::model().guid();
        match unsafe { host_str(guid) } {
            None => return fail(format!("argument `fmuGUID` is NULL; this FMU has GUID {want}")),
            Some(g) if g != want => {
                return fail(format!(
                    "fmuGUID = \"{g}\" does not match this FMU's GUID {want} (modelDescription.xml and binary differ)"
                ))
            }
            _ => {}
        }
        let Some(uri) = (unsafe { host_str(resource_location) }) else {
            return fail(
                "argument `fmuResourceLocation` is NULL; a file:// URI of the FMU's resources directory is required"
                    .into(),
            );
        };
        let dir = match resource_dir_from_uri(&uri) {
            Ok(d) => d,
            Err(e) => return fail(e),
        };
        if !dir.is_dir() {
            return fail(format!("fmuResourceLocation = \"{uri}\": directory {} does not exist", dir.display()));
        }
        let _ = name;
        match Instance::<S>::new(logger.clone(), Some(dir)) {
            Ok(inst) => {
                inst.log_call(|| format!("fmi2Instantiate: instance created, GUID {want}, resources {uri}"));
                S::model_cell().instance_created();
                Box::into_raw(Box::new(inst)) as fmi2Component
            }
            Err(e) => fail(e.message),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<S: Fmi2Slave>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if c.is_null() {
            return;
        }
        let inst = c as *mut Instance<S>;
        // SAFETY: see with_instance; the magic is cleared so a double free is caught.
        if unsafe { (*inst).magic } != INSTANCE_MAGIC {
            return;
        }
        unsafe { (*inst).magic = 0 };
        drop(unsafe { Box::from_raw(inst) });
        S::model_cell().instance_freed();
    }));
}

pub unsafe fn set_debug_logging<S: Fmi2Slave>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetDebugLogging", |i| {
            let list = slice(cats, n).ok_or_else(|| null_arg("categories", n))?;
            let mut names = Vec::with_capacity(n);
            for (k, p) in list.iter().enumerate() {
                names.push(host_str(*p).ok_or_else(|| Fail::error(format!("categories[{k}] is NULL")))?);
            }
            i.set_debug_logging(on != 0, &names)
        })
    }
}

pub unsafe fn setup_experiment<S: Fmi2Slave>(
    c: fmi2Component,
    tol_defined: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetupExperiment", |i| {
            i.log_call(|| format!("fmi2SetupExperiment(toleranceDefined={tol_defined}, tolerance={tol}, startTime={start}, stopTimeDefined={stop_defined}, stopTime={stop})"));
            i.setup_experiment((tol_defined != 0).then_some(tol), start, (stop_defined != 0).then_some(stop))
        })
    }
}

pub unsafe fn enter_initialization_mode<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<S>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization()) }
}
pub unsafe fn exit_initialization_mode<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<S>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization()) }
}
pub unsafe fn terminate<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<S>(c, "fmi2Terminate", |i| i.terminate()) }
}
pub unsafe fn reset<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<S>(c, "fmi2Reset", |i| i.reset()) }
}

/// fmi2GetReal / fmi2GetInteger: the values are written straight into the host's array (the
/// FMI and Rust types are the same), no allocation.
macro_rules! getter {
    ($fname:ident, $cname:literal, $t:ty, $method:ident) => {
        pub unsafe fn $fname<S: Fmi2Slave>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                with_instance::<S>(c, $cname, |i| {
                    let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
                    let out = slice_mut(value, n).ok_or_else(|| null_arg("value", n))?;
                    i.$method(vrs, out)
                })
            }
        }
    };
}
getter!(get_real, "fmi2GetReal", fmi2Real, get_real);
getter!(get_integer, "fmi2GetInteger", fmi2Integer, get_integer);

/// fmi2GetBoolean: Rust `bool` to `fmi2Boolean` through a stack buffer, no allocation.
pub unsafe fn get_boolean<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetBoolean", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let out = slice_mut(value, n).ok_or_else(|| null_arg("value", n))?;
            let mut buf = [false; 64];
            let mut status = fmi2OK;
            for (vrs, out) in vrs.chunks(64).zip(out.chunks_mut(64)) {
                let tmp = &mut buf[..vrs.len()];
                status = i.get_boolean(vrs, tmp)?;
                for (o, v) in out.iter_mut().zip(tmp.iter()) {
                    *o = *v as fmi2Boolean;
                }
            }
            Ok(status)
        })
    }
}

pub unsafe fn set_real<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetReal", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let vals = slice(value, n).ok_or_else(|| null_arg("value", n))?;
            i.set_real(vrs, vals)
        })
    }
}
pub unsafe fn set_integer<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetInteger", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let vals = slice(value, n).ok_or_else(|| null_arg("value", n))?;
            i.set_integer(vrs, vals)
        })
    }
}
pub unsafe fn set_boolean<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetBoolean", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let vals = slice(value, n).ok_or_else(|| null_arg("value", n))?;
            let b: Vec<bool> = vals.iter().map(|v| *v != 0).collect();
            i.set_boolean(vrs, &b)
        })
    }
}

/// The bytes of the host's C string at `p` up to its NUL, reading at most `max + 1` of them: a
/// string longer than `max` comes back `max + 1` bytes long (and is refused as too long) without
/// its end being looked for.
unsafe fn host_bytes<'a>(p: fmi2String, max: usize) -> &'a [u8] {
    let mut n = 0;
    // SAFETY: `p` is a NUL-terminated string (FMI 2.0 §2.1.2); no byte beyond its NUL is read.
    while n <= max && unsafe { *p.add(n) } != 0 {
        n += 1;
    }
    unsafe { std::slice::from_raw_parts(p as *const u8, n) }
}

pub unsafe fn get_string<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetString", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let out = slice_mut(value, n).ok_or_else(|| null_arg("value", n))?;
            i.get_string(vrs, out)
        })
    }
}
pub unsafe fn set_string<S: Fmi2Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetString", |i| {
            let vrs = slice(vr, n).ok_or_else(|| null_arg("vr", n))?;
            let ptrs = slice(value, n).ok_or_else(|| null_arg("value", n))?;
            let mut values = Vec::with_capacity(n);
            for (k, (p, vr)) in ptrs.iter().zip(vrs).enumerate() {
                if p.is_null() {
                    return Err(Fail::error(format!("value[{k}] (for value reference {vr}) is NULL")));
                }
                values.push(host_bytes(*p, crate::model::STRING_MAX_BYTES));
            }
            i.set_string(vrs, &values)
        })
    }
}

unsafe fn snapshot_ref<'a, S: Fmi2Slave>(p: fmi2FMUstate) -> Result<&'a mut Snapshot<S>, Fail> {
    if p.is_null() {
        return Err(Fail::error("argument `FMUstate` is NULL"));
    }
    let s = p as *mut Snapshot<S>;
    // SAFETY: a pointer this FMU handed out by fmi2GetFMUstate/fmi2DeSerializeFMUstate; magic-checked.
    if unsafe { (*s).magic } != SNAPSHOT_MAGIC {
        return Err(Fail::error("argument `FMUstate` is not an FMU state of this FMU (or was freed)"));
    }
    Ok(unsafe { &mut *s })
}

/// Stores `core` into `*out`: reuses the snapshot already there, or allocates one.
unsafe fn store_snapshot<S: Fmi2Slave>(
    out: *mut fmi2FMUstate,
    core: crate::instance::Core<S>,
) -> Result<fmi2Status, Fail> {
    if out.is_null() {
        return Err(Fail::error("argument `FMUstate` (the pointer to store the state in) is NULL"));
    }
    let cur = unsafe { *out };
    if cur.is_null() {
        let b = Box::new(Snapshot { magic: SNAPSHOT_MAGIC, core });
        unsafe { *out = Box::into_raw(b) as fmi2FMUstate };
    } else {
        let s = unsafe { snapshot_ref::<S>(cur)? };
        s.core = core;
    }
    Ok(fmi2OK)
}

pub unsafe fn get_fmu_state<S: Fmi2Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetFMUstate", |i| {
            i.require("fmi2GetFMUstate", allowed::FMU_STATE)?;
            store_snapshot(state, i.core.clone())
        })
    }
}
pub unsafe fn set_fmu_state<S: Fmi2Slave>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetFMUstate", |i| {
            i.require("fmi2SetFMUstate", allowed::FMU_STATE)?;
            let s = snapshot_ref::<S>(state)?;
            i.core = s.core.clone();
            Ok(fmi2OK)
        })
    }
}
pub unsafe fn free_fmu_state<S: Fmi2Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2FreeFMUstate", |_| {
            if state.is_null() {
                return Err(Fail::error("argument `FMUstate` (pointer to the state) is NULL"));
            }
            if (*state).is_null() {
                return Ok(fmi2OK);
            }
            let s = snapshot_ref::<S>(*state)? as *mut Snapshot<S>;
            (*s).magic = 0;
            drop(Box::from_raw(s));
            *state = std::ptr::null_mut();
            Ok(fmi2OK)
        })
    }
}
pub unsafe fn serialized_fmu_state_size<S: Fmi2Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SerializedFMUstateSize", |i| {
            i.require("fmi2SerializedFMUstateSize", allowed::FMU_STATE)?;
            let s = snapshot_ref::<S>(state)?;
            if size.is_null() {
                return Err(Fail::error("argument `size` is NULL"));
            }
            *size = serialize::serialize(&s.core).len();
            Ok(fmi2OK)
        })
    }
}
pub unsafe fn serialize_fmu_state<S: Fmi2Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SerializeFMUstate", |i| {
            i.require("fmi2SerializeFMUstate", allowed::FMU_STATE)?;
            let s = snapshot_ref::<S>(state)?;
            let data = serialize::serialize(&s.core);
            if size < data.len() {
                return Err(Fail::error(format!(
                    "size = {size} is smaller than the serialised state ({} bytes, see fmi2SerializedFMUstateSize)",
                    data.len()
                )));
            }
            let out = slice_mut(bytes as *mut u8, size).ok_or_else(|| null_arg("serializedState", size))?;
            out[..data.len()].copy_from_slice(&data);
            Ok(fmi2OK)
        })
    }
}
pub unsafe fn deserialize_fmu_state<S: Fmi2Slave>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2DeSerializeFMUstate", |i| {
            i.require("fmi2DeSerializeFMUstate", allowed::FMU_STATE)?;
            let data = slice(bytes as *const u8, size).ok_or_else(|| null_arg("serializedState", size))?;
            let core = serialize::deserialize(data, &i.core).map_err(Fail::error)?;
            store_snapshot(state, core)
        })
    }
}

fn not_provided(function: &str, why: &str) -> Fail {
    Fail::error(format!("{function} is not provided by this FMU ({why})"))
}

pub unsafe fn get_directional_derivative<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetDirectionalDerivative", |i| {
            i.require("fmi2GetDirectionalDerivative", allowed::DIRECTIONAL)?;
            Err(not_provided("fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\""))
        })
    }
}
pub unsafe fn set_real_input_derivatives<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2SetRealInputDerivatives", |i| {
            i.require("fmi2SetRealInputDerivatives", allowed::SET_INPUT_DERIVATIVES)?;
            Err(not_provided("fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\""))
        })
    }
}
pub unsafe fn get_real_output_derivatives<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetRealOutputDerivatives", |i| {
            i.require("fmi2GetRealOutputDerivatives", allowed::GET_OUTPUT_DERIVATIVES)?;
            Err(not_provided("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\""))
        })
    }
}

pub unsafe fn do_step<S: Fmi2Slave>(c: fmi2Component, t: f64, h: f64, _no_prior: fmi2Boolean) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2DoStep", |i| {
            i.log_call(|| format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})"));
            i.do_step(t, h)
        })
    }
}
pub unsafe fn cancel_step<S: Fmi2Slave>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2CancelStep", |i| {
            i.require("fmi2CancelStep", allowed::CANCEL_STEP).map_err(|_| {
                Fail::error(format!(
                    "fmi2CancelStep is not allowed in state {} nor in any other, and is not provided by this FMU: \
                     fmi2DoStep is synchronous (canRunAsynchronuously=\"false\"), so there is never a step in \
                     progress to cancel",
                    i.core.state
                ))
            })?;
            Ok(fmi2OK)
        })
    }
}

fn status_unavailable(function: &str, kind: c_int) -> Fail {
    Fail::discard(format!(
        "status kind {kind} is not available from {function} of this FMU (it never returns fmi2Pending)"
    ))
}

pub unsafe fn get_status<S: Fmi2Slave>(c: fmi2Component, kind: c_int, value: *mut fmi2Status) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetStatus", |i| {
            i.require("fmi2GetStatus", allowed::STATUS)?;
            if value.is_null() {
                return Err(Fail::error("argument `value` is NULL"));
            }
            Err(status_unavailable("fmi2GetStatus", kind))
        })
    }
}
pub unsafe fn get_real_status<S: Fmi2Slave>(c: fmi2Component, kind: c_int, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetRealStatus", |i| {
            i.require("fmi2GetRealStatus", allowed::STATUS)?;
            if value.is_null() {
                return Err(Fail::error("argument `value` is NULL"));
            }
            if kind == fmi2LastSuccessfulTime {
                *value = i.core.time;
                Ok(fmi2OK)
            } else {
                Err(status_unavailable("fmi2GetRealStatus", kind))
            }
        })
    }
}
pub unsafe fn get_integer_status<S: Fmi2Slave>(c: fmi2Component, kind: c_int, value: *mut fmi2Integer) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetIntegerStatus", |i| {
            i.require("fmi2GetIntegerStatus", allowed::STATUS)?;
            if value.is_null() {
                return Err(Fail::error("argument `value` is NULL"));
            }
            Err(status_unavailable("fmi2GetIntegerStatus", kind))
        })
    }
}
pub unsafe fn get_boolean_status<S: Fmi2Slave>(c: fmi2Component, kind: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetBooleanStatus", |i| {
            i.require("fmi2GetBooleanStatus", allowed::STATUS)?;
            if value.is_null() {
                return Err(Fail::error("argument `value` is NULL"));
            }
            if kind == fmi2Terminated {
                *value = i.core.terminated as fmi2Boolean;
                Ok(fmi2OK)
            } else {
                Err(status_unavailable("fmi2GetBooleanStatus", kind))
            }
        })
    }
}
pub unsafe fn get_string_status<S: Fmi2Slave>(c: fmi2Component, kind: c_int, value: *mut fmi2String) -> fmi2Status {
    unsafe {
        with_instance::<S>(c, "fmi2GetStringStatus", |i| {
            i.require("fmi2GetStringStatus", allowed::STATUS)?;
            if value.is_null() {
                return Err(Fail::error("argument `value` is NULL"));
            }
            Err(status_unavailable("fmi2GetStringStatus", kind))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::resource_dir_from_uri as dir;
    use std::path::PathBuf;

    #[test]
    fn resource_uris() {
        assert_eq!(dir("file:///a/b%20c/"), Ok(PathBuf::from("/a/b c")));
        assert_eq!(dir("file://localhost/a/b"), Ok(PathBuf::from("/a/b")));
        assert_eq!(dir("file:/a/b"), Ok(PathBuf::from("/a/b")));
        assert_eq!(dir("file:///"), Ok(PathBuf::from("/")));
        assert_eq!(dir("file:///a/%41"), Ok(PathBuf::from("/a/A")));
        for bad in ["http://x/a", "file://host/a", "/a/b", "file:///a/%zz", "file:///a/%4", "file:///a/%"] {
            let e = dir(bad).unwrap_err();
            assert!(e.contains(bad), "{bad}: {e}");
        }
        assert!(dir("file:///a/%4").unwrap_err().contains("bad %-escape at byte"));
    }
}
