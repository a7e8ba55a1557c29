//! One FMU instance: the FMI 2.0 CS call-state machine (standard §4.2.4) around a slave.

use crate::logger::Logger;
use crate::model::{check_string_value, BaseType, Kind, Model, Variable};
use crate::slave::{Fmi2Slave, InstantiateContext, StepError, StepOutcome};
use crate::types::*;
use std::ffi::CString;
use std::path::PathBuf;

pub use fmi2::attributes::allowed;
pub use fmi2::MachineState;

/// A failed call: the status to return and the reason to log.
#[derive(Debug, Clone)]
pub struct Fail {
    pub status: fmi2Status,
    pub message: String,
}

impl Fail {
    pub fn error(message: impl Into<String>) -> Fail {
        Fail { status: fmi2Error, message: message.into() }
    }
    pub fn discard(message: impl Into<String>) -> Fail {
        Fail { status: fmi2Discard, message: message.into() }
    }
}

/// Everything an FMU state snapshot holds: the slave and the layer's own simulation state.
#[derive(Clone)]
pub struct Core<S> {
    pub state: MachineState,
    pub slave: S,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// Set by a step whose plant finished its mission (fmi2Terminated status).
    pub terminated: bool,
    /// Host-set values changed since the plant last saw them (initialization mode).
    pub dirty: bool,
}

impl<S> Core<S> {
    /// The state after fmi2Instantiate, and again after fmi2Reset: `slave` holds the start
    /// values, no experiment is set up.
    fn fresh(slave: S) -> Core<S> {
        Core {
            state: MachineState::Instantiated,
            slave,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            terminated: false,
            dirty: true,
        }
    }
}

pub const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"
pub const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

/// The object behind an `fmi2Component`.
pub struct Instance<S: Fmi2Slave> {
    pub magic: u64,
    pub logger: Logger,
    pub context: InstantiateContext,
    pub core: Core<S>,
    /// The values the last fmi2GetString returned: the host's `fmi2String` pointers point into
    /// these, so they stay valid until the next fmi2GetString on this instance (FMI 2.0 §2.1.7)
    /// and are freed with it.
    strings: Vec<CString>,
}

/// The object behind an `fmi2FMUstate`.
pub struct Snapshot<S> {
    pub magic: u64,
    pub core: Core<S>,
}

/// Applies fmi2SetXXX's value rule to a value for a variable and gives the variable's setter.
type CheckValue<S, T> = fn(&Variable<S>, T) -> Result<fn(&mut S, T), Fail>;

/// Relative tolerance for "the communication point continues the last one".
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The spacing of doubles at `t`: the smallest step that advances time from `t`, about.
pub fn resolution_at(t: f64) -> f64 {
    let next = f64::from_bits(t.abs().to_bits() + 1);
    next - t.abs()
}

fn fmt_real(v: f64) -> String {
    format!("{v:?}")
}

/// The rule fmi2SetReal applies to a value of `v` (declared range `min`..`max`): finite and in
/// range. Deserialisation applies the same rule to the values a serialised state carries.
pub fn check_real<S>(v: &Variable<S>, min: Option<f64>, max: Option<f64>, val: f64) -> Result<(), Fail> {
    let vr = v.value_reference;
    if !val.is_finite() {
        return Err(Fail::error(format!("variable `{}` (vr {vr}) = {}: not a finite number", v.name, fmt_real(val))));
    }
    if min.is_some_and(|m| val < m) || max.is_some_and(|m| val > m) {
        return Err(Fail::error(format!(
            "variable `{}` (vr {vr}) = {} is outside its declared range [{}, {}]",
            v.name,
            fmt_real(val),
            min.map(fmt_real).unwrap_or("-inf".into()),
            max.map(fmt_real).unwrap_or("inf".into())
        )));
    }
    Ok(())
}

/// The rule fmi2SetString applies to a value of `v`, as the bytes the host passed (up to its NUL):
/// UTF-8 (the text of an FMI 2.0 description and its strings), no NUL, at most
/// [`crate::model::STRING_MAX_BYTES`]. Deserialisation applies the same rule.
pub fn check_string<'a, S>(v: &Variable<S>, bytes: &'a [u8]) -> Result<&'a str, Fail> {
    let refuse = |why: String| {
        Fail::error(format!("variable `{}` (vr {}): the value is refused: {why}", v.name, v.value_reference))
    };
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        refuse(format!("it is not UTF-8 (the byte 0x{:02x} at byte {at} starts no UTF-8 character)", bytes[at]))
    })?;
    match check_string_value(text) {
        Some(why) => Err(refuse(why)),
        None => Ok(text),
    }
}

/// The rule fmi2SetInteger applies to a value of `v`: inside the declared range.
pub fn check_integer<S>(v: &Variable<S>, min: Option<i32>, max: Option<i32>, val: i32) -> Result<(), Fail> {
    if min.is_some_and(|m| val < m) || max.is_some_and(|m| val > m) {
        return Err(Fail::error(format!(
            "variable `{}` (vr {}) = {val} is outside its declared range [{}, {}]; {}",
            v.name,
            v.value_reference,
            min.map(|m| m.to_string()).unwrap_or("-inf".into()),
            max.map(|m| m.to_string()).unwrap_or("inf".into()),
            v.description
        )));
    }
    Ok(())
}

impl<S: Fmi2Slave> Instance<S> {
    pub fn new(logger: Logger, resource_dir: Option<PathBuf>) -> Result<Instance<S>, Fail> {
        let context = InstantiateContext { instance_name: logger.instance_name().to_string(), resource_dir };
        let slave =
            S::instantiate(&context).map_err(|e| Fail::error(format!("the model could not be created: {e}")))?;
        Ok(Instance { magic: INSTANCE_MAGIC, logger, context, core: Core::fresh(slave), strings: Vec::new() })
    }

    pub fn model() -> &'static Model<S> {
        S::model()
    }

    /// Checks the call state; Err names the function and the state.
    pub fn require(&self, function: &str, states: &[MachineState]) -> Result<(), Fail> {
        if states.contains(&self.core.state) {
            Ok(())
        } else {
            let names: Vec<&str> = states.iter().map(|s| s.as_str()).collect();
            Err(Fail::error(format!(
                "{function} is not allowed in state {}; allowed in: {}",
                self.core.state.as_str(),
                if names.is_empty() { "no state of this FMU".to_string() } else { names.join(", ") }
            )))
        }
    }

    /// Logs the outcome of a call and applies the state transition that a status implies.
    pub fn finish(&mut self, function: &str, result: Result<fmi2Status, Fail>) -> fmi2Status {
        match result {
            Ok(s) => s,
            Err(f) => {
                self.logger.log(f.status, f.status.category(), &format!("{function}: {}", f.message));
                if f.status == fmi2Error {
                    self.core.state = MachineState::Error;
                } else if f.status == fmi2Fatal {
                    self.core.state = MachineState::Fatal;
                }
                f.status
            }
        }
    }

    pub fn log_call(&self, message: impl FnOnce() -> String) {
        if self.logger.is_enabled("logCalls") {
            self.logger.log(fmi2OK, "logCalls", &message());
        }
    }

    pub fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Result<fmi2Status, Fail> {
        self.require("fmi2SetupExperiment", allowed::SETUP_EXPERIMENT)?;
        if !start.is_finite() {
            return Err(Fail::error(format!("startTime = {} is not a finite number", fmt_real(start))));
        }
        if let Some(t) = tol {
            if !(t.is_finite() && t > 0.0) {
                return Err(Fail::error(format!("tolerance = {} must be a finite number > 0", fmt_real(t))));
            }
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return Err(Fail::error(format!(
                    "stopTime = {} must be finite and >= startTime = {}",
                    fmt_real(s),
                    fmt_real(start)
                )));
            }
        }
        self.core.tolerance = tol;
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.time = start;
        Ok(fmi2OK)
    }

    pub fn enter_initialization(&mut self) -> Result<fmi2Status, Fail> {
        self.require("fmi2EnterInitializationMode", allowed::ENTER_INIT)?;
        self.core.state = MachineState::InitializationMode;
        self.core.dirty = true;
        Ok(fmi2OK)
    }

    /// Lets the plant catch up with values set in initialization mode before a get.
    fn refresh(&mut self) -> Result<(), Fail> {
        if self.core.dirty && matches!(self.core.state, MachineState::InitializationMode) {
            self.core
                .slave
                .refresh(self.core.start_time)
                .map_err(|e| Fail::error(format!("the parameters do not give a valid model: {e}")))?;
            self.core.dirty = false;
        }
        Ok(())
    }

    pub fn exit_initialization(&mut self) -> Result<fmi2Status, Fail> {
        self.require("fmi2ExitInitializationMode", allowed::EXIT_INIT)?;
        self.core
            .slave
            .exit_initialization(self.core.start_time)
            .map_err(|e| Fail::error(format!("the parameters do not give a valid model: {e}")))?;
        self.core.dirty = false;
        self.core.time = self.core.start_time;
        self.core.state = MachineState::StepComplete;
        Ok(fmi2OK)
    }

    pub fn terminate(&mut self) -> Result<fmi2Status, Fail> {
        self.require("fmi2Terminate", allowed::TERMINATE)?;
        self.core.state = MachineState::Terminated;
        Ok(fmi2OK)
    }

    pub fn reset(&mut self) -> Result<fmi2Status, Fail> {
        self.require("fmi2Reset", allowed::RESET)?;
        let slave =
            S::instantiate(&self.context).map_err(|e| Fail::error(format!("the model could not be recreated: {e}")))?;
        self.core = Core::fresh(slave);
        Ok(fmi2OK)
    }

    fn lookup(&self, t: BaseType, vr: u32) -> Result<&'static Variable<S>, Fail> {
        S::model()
            .lookup(t, vr)
            .ok_or_else(|| Fail::error(format!("there is no {} variable with value reference {vr}", t.as_str())))
    }

    fn check_settable(&self, v: &Variable<S>) -> Result<(), Fail> {
        if v.settable_in(self.core.state) {
            Ok(())
        } else {
            Err(Fail::error(format!(
                "variable `{}` (vr {}, causality {}, variability {}) cannot be set in state {}",
                v.name,
                v.value_reference,
                v.causality.as_str(),
                v.variability.as_str(),
                self.core.state.as_str()
            )))
        }
    }

    /// fmi2GetXXX: reads the variables `vrs` of type `t` into `out` with `read` (which picks the
    /// getter of that type; `lookup` by type guarantees the kind).
    fn get<T>(
        &mut self,
        function: &str,
        t: BaseType,
        vrs: &[u32],
        out: &mut [T],
        read: fn(&Kind<S>, &S) -> T,
    ) -> Result<fmi2Status, Fail> {
        self.require(function, allowed::GET)?;
        self.refresh()?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(t, *vr)?;
            *o = read(&v.kind, &self.core.slave);
        }
        Ok(fmi2OK)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<fmi2Status, Fail> {
        self.get("fmi2GetReal", BaseType::Real, vrs, out, |k, s| match k {
            Kind::Real { get, .. } => get(s),
            _ => unreachable!("looked up as Real"),
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<fmi2Status, Fail> {
        self.get("fmi2GetInteger", BaseType::Integer, vrs, out, |k, s| match k {
            Kind::Integer { get, .. } => get(s),
            _ => unreachable!("looked up as Integer"),
        })
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<fmi2Status, Fail> {
        self.get("fmi2GetBoolean", BaseType::Boolean, vrs, out, |k, s| match k {
            Kind::Boolean { get, .. } => get(s),
            _ => unreachable!("looked up as Boolean"),
        })
    }

    /// fmi2GetString: copies the values of `vrs` into storage the instance owns and writes
    /// pointers to them into `out`; the previous call's storage is freed. Nothing is written to
    /// `out` unless every reference is a String variable.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> Result<fmi2Status, Fail> {
        self.require("fmi2GetString", allowed::GET)?;
        self.refresh()?;
        let mut values = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.lookup(BaseType::String, *vr)?;
            let Kind::String { get, .. } = v.kind else { unreachable!("looked up as String") };
            let value = CString::new(get(&self.core.slave)).map_err(|e| {
                Fail::error(format!(
                    "variable `{}` (vr {vr}) holds a NUL character at byte {}, which a C string cannot carry",
                    v.name,
                    e.nul_position()
                ))
            })?;
            values.push(value);
        }
        self.strings = values;
        for (o, s) in out.iter_mut().zip(&self.strings) {
            *o = s.as_ptr();
        }
        Ok(fmi2OK)
    }

    /// fmi2SetString: `values` are the host's strings as bytes (up to their NUL). Every value is
    /// checked first ([`check_string`]), then all are written: a rejected call changes nothing.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&[u8]]) -> Result<fmi2Status, Fail> {
        self.require("fmi2SetString", allowed::SET)?;
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, val) in vrs.iter().zip(values) {
            let v = self.lookup(BaseType::String, *vr)?;
            self.check_settable(v)?;
            let Kind::String { set: Some(set), .. } = v.kind else { unreachable!("checked settable") };
            checked.push((set, check_string(v, val)?));
        }
        for ((set, text), vr) in checked.into_iter().zip(vrs) {
            set(&mut self.core.slave, text);
            self.core.slave.host_set(BaseType::String, *vr);
        }
        self.core.dirty = true;
        Ok(fmi2OK)
    }

    /// fmi2SetXXX: validates every value first (`check` applies the value rule and gives the
    /// setter), then writes them all: a rejected call changes nothing.
    fn set<T: Copy>(
        &mut self,
        function: &str,
        t: BaseType,
        vrs: &[u32],
        values: &[T],
        check: CheckValue<S, T>,
    ) -> Result<fmi2Status, Fail> {
        self.require(function, allowed::SET)?;
        // All or nothing, without allocating: every value is checked first, then all are written.
        for (vr, val) in vrs.iter().zip(values) {
            let v = self.lookup(t, *vr)?;
            self.check_settable(v)?;
            check(v, *val)?;
        }
        for (vr, val) in vrs.iter().zip(values) {
            let v = self.lookup(t, *vr)?;
            let set = check(v, *val)?;
            set(&mut self.core.slave, *val);
            self.core.slave.host_set(t, *vr);
        }
        self.core.dirty = true;
        Ok(fmi2OK)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<fmi2Status, Fail> {
        self.set("fmi2SetReal", BaseType::Real, vrs, values, |v, val| match v.kind {
            Kind::Real { set: Some(set), min, max, .. } => check_real(v, min, max, val).map(|()| set),
            _ => unreachable!("checked settable"),
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<fmi2Status, Fail> {
        self.set("fmi2SetInteger", BaseType::Integer, vrs, values, |v, val| match v.kind {
            Kind::Integer { set: Some(set), min, max, .. } => check_integer(v, min, max, val).map(|()| set),
            _ => unreachable!("checked settable"),
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<fmi2Status, Fail> {
        self.set("fmi2SetBoolean", BaseType::Boolean, vrs, values, |v, _| match v.kind {
            Kind::Boolean { set: Some(set), .. } => Ok(set),
            _ => unreachable!("checked settable"),
        })
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<fmi2Status, Fail> {
        self.require("fmi2DoStep", allowed::DO_STEP)?;
        if !t.is_finite() {
            return Err(Fail::error(format!("currentCommunicationPoint = {} is not a finite number", fmt_real(t))));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::error(format!("communicationStepSize = {} must be a finite number > 0", fmt_real(h))));
        }
        // t + h must be a later double than t: a step below the resolution of time there would
        // not advance the slave's clock (and a host counting steps would believe it had)
        if !(t + h).is_finite() {
            return Err(Fail::error(format!(
                "currentCommunicationPoint + communicationStepSize = {} + {} is not a finite time",
                fmt_real(t),
                fmt_real(h)
            )));
        }
        if t + h <= t {
            return Err(Fail::error(format!(
                "communicationStepSize = {} does not advance time from currentCommunicationPoint = {} in double \
                 precision (t + h == t; the resolution there is {})",
                fmt_real(h),
                fmt_real(t),
                fmt_real(resolution_at(t))
            )));
        }
        let max_h = self.core.slave.max_step_s();
        if h > max_h {
            return Err(Fail::error(format!(
                "communicationStepSize = {} is longer than this FMU's longest step {} s (docs/fmu/README.md, \
                 \"Step limits\"); split it into shorter steps",
                fmt_real(h),
                fmt_real(max_h)
            )));
        }
        let tol = TIME_TOLERANCE * self.core.time.abs().max(1.0);
        if (t - self.core.time).abs() > tol {
            return Err(Fail::error(format!(
                "currentCommunicationPoint = {} does not continue the last communication point {} (tolerance {})",
                fmt_real(t),
                fmt_real(self.core.time),
                fmt_real(tol)
            )));
        }
        if let Some(stop) = self.core.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(Fail::error(format!(
                    "currentCommunicationPoint + communicationStepSize = {} + {} goes beyond stopTime = {} set by fmi2SetupExperiment",
                    fmt_real(t),
                    fmt_real(h),
                    fmt_real(stop)
                )));
            }
        }
        match self.core.slave.do_step(t, h) {
            Ok(StepOutcome::Continue) => {
                self.core.time = t + h;
                Ok(fmi2OK)
            }
            Ok(StepOutcome::Finished(msg)) => {
                // FMI 2.0.4 §4.2.3: a slave that wants to terminate returns fmi2Discard from
                // fmi2DoStep; fmi2GetBooleanStatus(fmi2Terminated) is then true and
                // fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the time it reached.
                self.core.time = t + h;
                self.core.terminated = true;
                self.core.state = MachineState::StepFailed;
                Err(Fail::discard(format!(
                    "the slave wants to terminate at t = {} (fmi2Terminated is true): {msg}",
                    fmt_real(t + h)
                )))
            }
            Ok(StepOutcome::Warning(msg)) => {
                self.core.time = t + h;
                self.logger.log(fmi2Warning, "logStatusWarning", &format!("fmi2DoStep at t = {}: {msg}", fmt_real(t)));
                Ok(fmi2Warning)
            }
            Err(StepError::Discard(msg)) => {
                self.core.state = MachineState::StepFailed;
                Err(Fail::discard(format!(
                    "the step from t = {} with h = {} was discarded; the model stays at t = {}: {msg}",
                    fmt_real(t),
                    fmt_real(h),
                    fmt_real(t)
                )))
            }
            Err(StepError::Error(msg)) => Err(Fail::error(format!(
                "the step from t = {} with h = {} failed: {msg}; use fmi2SetFMUstate or fmi2Reset to continue",
                fmt_real(t),
                fmt_real(h)
            ))),
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<fmi2Status, Fail> {
        self.require("fmi2SetDebugLogging", allowed::SET_DEBUG_LOGGING)?;
        self.logger.set_debug_logging(on, names).map_err(Fail::error)?;
        Ok(fmi2OK)
    }
}
