//! The host side of the FMI logger: callback functions whose logger records every message of
//! one instance, formatted by a small C shim (the callback is C-variadic). Used by the runner,
//! the export layer's tests and the benches alike.

use crate::types::*;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::fmt;
use std::sync::Mutex;

/// One logged message.
#[derive(Debug, Clone, PartialEq)]
pub struct LogLine {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

impl fmt::Display for LogLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] [{}] [{}] {}", self.instance, self.status.name(), self.category, self.message)
    }
}

type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// What the componentEnvironment points to first: the sink the C shim calls with it.
#[repr(C)]
struct Env {
    sink: Sink,
}

extern "C" {
    fn fmi2_host_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// The messages of one instance, in order. Must outlive the instance it is given to and stay
/// where it is (box it, or keep it in a local that does not move).
#[repr(C)]
pub struct HostLog {
    // First, so that the componentEnvironment (a pointer to `env`) is a pointer to the log.
    env: Env,
    lines: Mutex<Vec<LogLine>>,
}

impl Default for HostLog {
    fn default() -> Self {
        HostLog { env: Env { sink: record }, lines: Mutex::new(Vec::new()) }
    }
}

impl fmt::Debug for HostLog {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("HostLog").field("lines", &self.lines).finish()
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings (the FMI 2.0 logger contract).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn record(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if ctx.is_null() {
        return;
    }
    // SAFETY: ctx is the componentEnvironment, i.e. the `HostLog` that built the callbacks
    // (`env` is its first field); it outlives the instance.
    let log = unsafe { &*(ctx as *const HostLog) };
    let line = LogLine {
        instance: text(instance),
        status: fmi2Status(status),
        category: text(category),
        message: text(message),
    };
    if let Ok(mut l) = log.lines.lock() {
        l.push(line);
    }
}

impl HostLog {
    /// Callback functions that record into `self`, with the C library's calloc and free (FMI 2.0
    /// requires both). `self` must not move while an instance holds them.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(fmi2_host_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: self as *const HostLog as *mut c_void,
        }
    }
    /// Every line so far, removed from the log.
    pub fn take(&self) -> Vec<LogLine> {
        self.lines.lock().map(|mut l| std::mem::take(&mut *l)).unwrap_or_default()
    }
    /// The last `n` lines, kept.
    pub fn last_n(&self, n: usize) -> Vec<LogLine> {
        self.lines.lock().map(|l| l[l.len().saturating_sub(n)..].to_vec()).unwrap_or_default()
    }
    /// The last line, kept.
    pub fn last(&self) -> Option<LogLine> {
        self.last_n(1).pop()
    }
    /// Panics with every recorded line unless one message contains all `needles`.
    pub fn assert_has(&self, needles: &[&str]) -> LogLine {
        let lines = self.lines.lock().unwrap();
        match lines.iter().find(|l| needles.iter().all(|n| l.message.contains(n))) {
            Some(l) => l.clone(),
            None => panic!("no log line contains all of {needles:?}; lines: {:#?}", *lines),
        }
    }
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

#[cfg(test)]
mod tests {
    use super::*;

    // What an FMU does with the callbacks: a printf-style call through the C-variadic pointer.
    #[test]
    fn the_logger_formats_like_printf_and_records_in_order() {
        let log = Box::new(HostLog::default());
        let cb = log.callbacks();
        let logger = cb.logger.unwrap();
        unsafe {
            logger(
                cb.componentEnvironment,
                c"glider".as_ptr(),
                fmi2Warning,
                c"logStatusWarning".as_ptr(),
                c"depth %d m, %s".as_ptr(),
                120 as c_int,
                c"deep".as_ptr(),
            );
            logger(
                cb.componentEnvironment,
                c"glider".as_ptr(),
                fmi2Status(9),
                std::ptr::null(),
                c"%s".as_ptr(),
                c"50%".as_ptr(),
            );
        }
        let long = "x".repeat(5000);
        let clong = std::ffi::CString::new(long.clone()).unwrap();
        unsafe {
            logger(
                cb.componentEnvironment,
                std::ptr::null(),
                fmi2OK,
                c"logCalls".as_ptr(),
                c"%s".as_ptr(),
                clong.as_ptr(),
            )
        };
        assert_eq!(log.last_n(2).len(), 2);
        assert_eq!(log.last().map(|l| l.message.len()), Some(long.len()));
        assert!(format!("{:?}", *log).contains("depth 120 m"), "Debug shows the lines");
        let lines = log.take();
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0].to_string(), "[glider] [Warning] [logStatusWarning] depth 120 m, deep");
        assert_eq!(
            lines[1].to_string(),
            "[glider] [status 9] [] 50%",
            "a % inside a message is printed, never interpreted"
        );
        assert_eq!(lines[2].message, long, "messages longer than the shim's stack buffer arrive whole");
        assert!(log.take().is_empty());
        // The memory callbacks are the C library's.
        let p = unsafe { cb.allocateMemory.unwrap()(4, 8) } as *mut u64;
        assert!(!p.is_null());
        assert_eq!(unsafe { *p.add(3) }, 0, "calloc zeroes");
        unsafe { cb.freeMemory.unwrap()(p.cast()) };
    }
}
