//! Test support: a host-side logger that records every message of one instance.
//!
//! Stable Rust cannot define a C-variadic function, so the recorder is a non-variadic
//! `extern "C"` function taking the format and exactly one `const char*` vararg, cast to the
//! variadic `fmi2CallbackLogger` type. That matches the calling convention of the SysV x86-64
//! and AAPCS64 (Linux) ABIs for this call shape — this FMU only ever logs with `"%s"` plus one
//! string — and is meant for tests on those platforms only.

use crate::types::*;
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

/// One logged line.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Messages of one instance. Pass `&CapturedLog` as componentEnvironment via [`CapturedLog::callbacks`].
#[derive(Debug, Default)]
pub struct CapturedLog {
    pub lines: Mutex<Vec<LogLine>>,
}

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let log = unsafe { &*(env as *const CapturedLog) };
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let fmt = s(format);
    let message = if fmt == "%s" { s(arg) } else { fmt };
    log.lines.lock().unwrap().push(LogLine { status, category: s(category), message });
}

impl CapturedLog {
    /// Callback functions whose logger records into `self` (which must outlive the instance).
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        type Plain = unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            *const c_char,
        );
        // SAFETY: see the module docs (ABI-compatible for the one call shape the FMU uses).
        let logger: fmi2CallbackLogger = unsafe { std::mem::transmute::<Plain, fmi2CallbackLogger>(record as Plain) };
        fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: self as *const CapturedLog as *mut c_void,
        }
    }
    pub fn take(&self) -> Vec<LogLine> {
        std::mem::take(&mut *self.lines.lock().unwrap())
    }
    /// The last line, if any.
    pub fn last(&self) -> Option<LogLine> {
        self.lines.lock().unwrap().last().cloned()
    }
    /// Panics with every recorded line unless one contains all `needles`.
    pub fn assert_has(&self, needles: &[&str]) -> LogLine {
        let lines = self.lines.lock().unwrap();
        match lines.iter().find(|l| needles.iter().all(|n| l.message.contains(n))) {
            Some(l) => l.clone(),
            None => panic!("no log line contains all of {needles:?}; lines: {:#?}", *lines),
        }
    }
}
