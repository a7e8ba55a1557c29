//! The bridge to the host's `fmi2CallbackLogger`, filtered by the log categories that
//! `fmi2SetDebugLogging` enables.

use crate::types::*;
use std::ffi::{c_char, c_void, CString};

/// Per-instance logger: the host's callback, its environment pointer, the instance name and the
/// set of enabled categories. Holds no global state.
#[derive(Clone)]
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    env: SendPtr,
    instance_name: CString,
    categories: Vec<&'static str>,
    enabled: Vec<bool>,
}

/// The host's environment pointer, handed back verbatim; the host owns what it points to.
#[derive(Clone, Copy)]
struct SendPtr(*mut c_void);
// SAFETY: the pointer is never dereferenced by the FMU, only passed back to the host's callback.
unsafe impl Send for SendPtr {}

impl Logger {
    /// `categories`: every category the model declares. Status categories start enabled so that
    /// errors always reach the host; `logCalls` and the model's own start enabled only when
    /// `logging_on`.
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        env: *mut c_void,
        instance_name: &str,
        categories: Vec<&'static str>,
        logging_on: bool,
    ) -> Logger {
        let enabled = categories.iter().map(|c| logging_on || c.starts_with("logStatus")).collect();
        let instance_name = CString::new(instance_name.replace('\0', "?")).unwrap_or_default();
        Logger { callback, env: SendPtr(env), instance_name, categories, enabled }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// `fmi2SetDebugLogging`: `names` empty means every category.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        for n in names {
            match self.categories.iter().position(|c| c == n) {
                Some(i) => self.enabled[i] = on,
                None => {
                    return Err(format!(
                        "unknown log category `{n}`; the categories are: {}",
                        self.categories.join(", ")
                    ))
                }
            }
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: &str) -> bool {
        self.categories.iter().zip(&self.enabled).any(|(c, e)| *e && *c == category)
    }

    /// Sends `message` under `category` if that category is enabled and the host gave a logger.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', "?")).unwrap_or_default();
        let fmt: *const c_char = c"%s".as_ptr();
        // SAFETY: the host promised a valid fmi2CallbackLogger; all strings live for the call;
        // the format "%s" consumes exactly the one vararg we pass.
        unsafe { cb(self.env.0, self.instance_name.as_ptr(), status, cat.as_ptr(), fmt, msg.as_ptr()) };
    }
}
