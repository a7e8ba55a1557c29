//! The extreme-value property of an exported FMU, through its C ABI: every parameter of the
//! variable table, one at a time, at ±1e300, ±1e200, ±1e100, ±1e30, ±1e-30, ±1e-300 and its declared min and max
//! (Integers: their declared bounds and the extremes of `i32`) is either refused by its setter,
//! or initialises (fmi2ExitInitializationMode) and takes one fmi2DoStep, each call returning
//! within [`CALL_LIMIT_S`] with fmi2OK/fmi2Warning or with an error the FMU logged. The cases
//! come from the table, so a new parameter is covered without a change here; they run on a few
//! threads, and a watchdog fails the test naming any case still running past the limit (a
//! hung instance cannot be stopped, so the test ends instead of waiting for it).
//!
//! Shared by the Glider, Autopilot and Ocean FMUs' tests (`#[path]`); each passes its own
//! `fmi2*` functions and table.
#![allow(dead_code)]

use fmi2_export::fmi2::host::{HostLog, LogLine};
use fmi2_export::types::*;
use fmi2_export::{Causality, Fmi2Slave, Kind};
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Arc, Mutex};
use std::time::{Duration, Instant};

/// The longest any one call of a case may take, s: a case takes milliseconds (the pitch-loop
/// design about 5 ms); the margin is for a shared, loaded machine.
pub const CALL_LIMIT_S: f64 = 3.0;

/// The magnitudes every Real parameter is tried at (with both signs), beside its declared bounds:
/// huge, and tiny (a time constant or speed near 0 makes a rate or a duration huge).
pub const MAGNITUDES: [f64; 6] = [1e300, 1e200, 1e100, 1e30, 1e-30, 1e-300];

/// The functions of one FMU's C ABI the property calls.
#[derive(Clone, Copy)]
pub struct Abi {
    pub instantiate: fmi2InstantiateTYPE,
    pub free_instance: fmi2FreeInstanceTYPE,
    pub setup_experiment: fmi2SetupExperimentTYPE,
    pub enter_initialization_mode: fmi2EnterInitializationModeTYPE,
    pub exit_initialization_mode: fmi2ExitInitializationModeTYPE,
    pub set_real: fmi2SetRealTYPE,
    pub set_integer: fmi2SetIntegerTYPE,
    pub do_step: fmi2DoStepTYPE,
}

/// The [`Abi`] of the FMU whose exported `fmi2*` functions are in scope where it is invoked
/// (`#[macro_use]` on the `mod` that includes this file).
macro_rules! abi_in_scope {
    () => {
        extreme::Abi {
            instantiate: fmi2Instantiate,
            free_instance: fmi2FreeInstance,
            setup_experiment: fmi2SetupExperiment,
            enter_initialization_mode: fmi2EnterInitializationMode,
            exit_initialization_mode: fmi2ExitInitializationMode,
            set_real: fmi2SetReal,
            set_integer: fmi2SetInteger,
            do_step: fmi2DoStep,
        }
    };
}

/// A `file://` resource location for `fmu`'s instances: a folder of its own in the temp dir.
pub fn temp_resource_uri(fmu: &str) -> String {
    let d = std::env::temp_dir().join(format!("{fmu}-extreme-values-resources"));
    std::fs::create_dir_all(&d).unwrap();
    format!("file://{}", d.display())
}

/// One value of one parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
}

#[derive(Clone, Debug)]
pub struct Case {
    pub name: String,
    pub vr: u32,
    pub value: Value,
}

impl std::fmt::Display for Case {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.value {
            Value::Real(v) => write!(f, "{} = {v:e}", self.name),
            Value::Integer(v) => write!(f, "{} = {v}", self.name),
        }
    }
}

/// How a case ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The setter refused the value (outside the declared range, or not finite).
    RefusedBySetter,
    /// fmi2ExitInitializationMode refused the configuration.
    RefusedAtInitialisation,
    /// Initialised; the step returned fmi2OK or fmi2Warning.
    Stepped,
    /// Initialised; the step failed (fmi2Error or fmi2Discard) with a logged reason.
    StepRefused,
}

#[derive(Clone, Debug)]
pub struct Report {
    pub case: Case,
    pub outcome: Outcome,
    /// The slowest call of the case (initialisation or step), s, and which.
    pub slowest_s: f64,
    pub slowest_call: &'static str,
    /// A failure of the property: a status that is neither OK nor an error with a logged reason.
    pub violation: Option<String>,
    /// The logged error (for the summary).
    pub message: Option<String>,
}

/// Every case of the table: each settable Real parameter at the magnitudes and its declared
/// bounds, each settable Integer parameter at its bounds and the extremes of `i32`.
pub fn cases<S: Fmi2Slave>() -> Vec<Case> {
    let mut out = Vec::new();
    for v in &S::model().variables {
        if v.causality != Causality::Parameter {
            continue;
        }
        let values: Vec<Value> = match v.kind {
            Kind::Real { set: Some(_), min, max, .. } => {
                let mut xs: Vec<f64> = MAGNITUDES.iter().flat_map(|m| [*m, -*m]).collect();
                xs.extend(min.into_iter().chain(max));
                dedup(xs.into_iter().map(Value::Real))
            }
            Kind::Integer { set: Some(_), min, max, .. } => {
                let xs = min.into_iter().chain(max).chain([i32::MIN, i32::MAX]);
                dedup(xs.map(Value::Integer))
            }
            _ => continue,
        };
        out.extend(values.into_iter().map(|value| Case { name: v.name.clone(), vr: v.value_reference, value }));
    }
    out
}

fn dedup(xs: impl Iterator<Item = Value>) -> Vec<Value> {
    let mut out: Vec<Value> = Vec::new();
    for x in xs {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

fn errors(lines: &[LogLine]) -> Vec<&LogLine> {
    lines.iter().filter(|l| l.status == fmi2Error || l.status == fmi2Discard || l.status == fmi2Fatal).collect()
}

/// One case: instantiate, set, initialise, one step of `step_s`.
pub fn run_case(abi: &Abi, guid: &str, resource_uri: &str, case: &Case, step_s: f64) -> Report {
    let log = Box::new(HostLog::default());
    let cb = Box::new(log.callbacks());
    let name = CString::new(format!("extreme {case}")).unwrap();
    let g = CString::new(guid).unwrap();
    let uri = CString::new(resource_uri).unwrap();
    let c = unsafe { (abi.instantiate)(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), &*cb, 0, 0) };
    assert!(!c.is_null(), "fmi2Instantiate failed for {case}: {:?}", log.take());
    let mut report = Report {
        case: case.clone(),
        outcome: Outcome::Stepped,
        slowest_s: 0.0,
        slowest_call: "fmi2ExitInitializationMode",
        violation: None,
        message: None,
    };
    let set = match case.value {
        Value::Real(v) => unsafe { (abi.set_real)(c, &case.vr, 1, &v) },
        Value::Integer(v) => unsafe { (abi.set_integer)(c, &case.vr, 1, &v) },
    };
    // `failed` judges a non-OK status: an error with a logged reason is a pass.
    let failed = |call: &str, s: fmi2Status, report: &mut Report, outcome: Outcome| {
        let lines = log.take();
        let errs = errors(&lines);
        if s == fmi2Error || s == fmi2Discard {
            match errs.last() {
                Some(l) => report.message = Some(l.message.clone()),
                None => report.violation = Some(format!("{call} returned {s:?} without a logged error")),
            }
        } else {
            report.violation = Some(format!("{call} returned {s:?}; log {lines:?}"));
        }
        report.outcome = outcome;
    };
    if set != fmi2OK {
        failed("fmi2SetXXX", set, &mut report, Outcome::RefusedBySetter);
        unsafe { (abi.free_instance)(c) };
        return report;
    }
    unsafe {
        let s = (abi.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0);
        assert_eq!(s, fmi2OK, "fmi2SetupExperiment for {case}: {:?}", log.take());
        let s = (abi.enter_initialization_mode)(c);
        assert_eq!(s, fmi2OK, "fmi2EnterInitializationMode for {case}: {:?}", log.take());
    }
    let t0 = Instant::now();
    let s = unsafe { (abi.exit_initialization_mode)(c) };
    report.slowest_s = t0.elapsed().as_secs_f64();
    if s == fmi2OK || s == fmi2Warning {
        log.take();
        let t0 = Instant::now();
        let st = unsafe { (abi.do_step)(c, 0.0, step_s, 1) };
        let dt = t0.elapsed().as_secs_f64();
        if dt > report.slowest_s {
            (report.slowest_s, report.slowest_call) = (dt, "fmi2DoStep");
        }
        if st != fmi2OK && st != fmi2Warning {
            failed("fmi2DoStep", st, &mut report, Outcome::StepRefused);
        }
    } else {
        failed("fmi2ExitInitializationMode", s, &mut report, Outcome::RefusedAtInitialisation);
    }
    unsafe { (abi.free_instance)(c) };
    report
}

/// What a worker runs now (the case's index) and since when.
type Running = Option<(usize, Instant)>;

/// Runs every case of `S`'s table on `threads` threads; fails naming the case when any call
/// takes longer than [`CALL_LIMIT_S`] (the watchdog ends the test then), when a status is
/// neither OK nor a logged error, or when a case is slower than the limit. Returns the reports.
pub fn check_every_parameter<S: Fmi2Slave>(abi: Abi, resource_uri: &str, step_s: f64) -> Vec<Report> {
    let cases = Arc::new(cases::<S>());
    assert!(!cases.is_empty());
    let guid = S::model().guid().to_string();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get()).clamp(2, 8);
    let next = Arc::new(AtomicUsize::new(0));
    // what each worker runs now, and since when: the watchdog's view
    let running: Arc<Mutex<Vec<Running>>> = Arc::new(Mutex::new(vec![None; threads]));
    let (tx, rx) = mpsc::channel();
    for w in 0..threads {
        let (cases, next, running, tx) = (cases.clone(), next.clone(), running.clone(), tx.clone());
        let (guid, uri) = (guid.clone(), resource_uri.to_string());
        // detached: a hung case keeps its thread, and the test fails without joining it
        std::thread::spawn(move || loop {
            let i = next.fetch_add(1, Ordering::SeqCst);
            if i >= cases.len() {
                break;
            }
            running.lock().unwrap()[w] = Some((i, Instant::now()));
            let r = run_case(&abi, &guid, &uri, &cases[i], step_s);
            running.lock().unwrap()[w] = None;
            if tx.send(r).is_err() {
                break;
            }
        });
    }
    drop(tx);
    let t_all = Instant::now();
    let mut reports = Vec::with_capacity(cases.len());
    while reports.len() < cases.len() {
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(r) => reports.push(r),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => panic!("a worker ended early (a case panicked)"),
        }
        let hung: Vec<String> = running
            .lock()
            .unwrap()
            .iter()
            .flatten()
            .filter(|(_, since)| since.elapsed().as_secs_f64() > 2.0 * CALL_LIMIT_S)
            .map(|(i, since)| format!("{} (running for {:.1} s)", cases[*i], since.elapsed().as_secs_f64()))
            .collect();
        assert!(hung.is_empty(), "cases that do not return: {hung:?}");
    }
    let total_s = t_all.elapsed().as_secs_f64();
    let count = |o: Outcome| reports.iter().filter(|r| r.outcome == o).count();
    let worst = reports.iter().max_by(|a, b| a.slowest_s.total_cmp(&b.slowest_s)).unwrap();
    eprintln!(
        "{} cases of {} in {total_s:.2} s on {threads} threads: {} refused by the setter, {} at initialisation, \
         {} stepped, {} steps refused; slowest call {:.4} s ({} of {})",
        reports.len(),
        S::model().info.model_identifier,
        count(Outcome::RefusedBySetter),
        count(Outcome::RefusedAtInitialisation),
        count(Outcome::Stepped),
        count(Outcome::StepRefused),
        worst.slowest_s,
        worst.slowest_call,
        worst.case
    );
    if std::env::var_os("EXTREME_VALUES_VERBOSE").is_some() {
        for r in &reports {
            eprintln!("{} | {:?} | {:.4} s | {}", r.case, r.outcome, r.slowest_s, r.message.as_deref().unwrap_or(""));
        }
    }
    let violations: Vec<String> =
        reports.iter().filter_map(|r| r.violation.as_ref().map(|v| format!("{}: {v}", r.case))).collect();
    assert!(violations.is_empty(), "{} cases broke the property: {violations:#?}", violations.len());
    let slow: Vec<String> = reports
        .iter()
        .filter(|r| r.slowest_s > CALL_LIMIT_S)
        .map(|r| format!("{}: {} took {:.2} s", r.case, r.slowest_call, r.slowest_s))
        .collect();
    assert!(slow.is_empty(), "calls slower than {CALL_LIMIT_S} s: {slow:#?}");
    reports
}

/// Instantiates, sets the Real parameters `params` (by value reference), initialises at
/// `start_s` and calls fmi2DoStep(start_s, h_s): its status, how long it took (s) and the
/// messages the FMU logged with it.
pub fn step_once<S: Fmi2Slave>(
    abi: Abi,
    uri: &str,
    params: &[(u32, f64)],
    start_s: f64,
    h_s: f64,
) -> (fmi2Status, f64, String) {
    let log = Box::new(HostLog::default());
    let cb = Box::new(log.callbacks());
    let name = CString::new("step once").unwrap();
    let g = CString::new(S::model().guid()).unwrap();
    let uri = CString::new(uri).unwrap();
    let c = unsafe { (abi.instantiate)(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), &*cb, 0, 0) };
    assert!(!c.is_null(), "fmi2Instantiate: {:?}", log.take());
    unsafe {
        for (vr, v) in params {
            assert_eq!((abi.set_real)(c, vr, 1, v), fmi2OK, "fmi2SetReal {vr} = {v}: {:?}", log.take());
        }
        assert_eq!((abi.setup_experiment)(c, 0, 0.0, start_s, 0, 0.0), fmi2OK, "{:?}", log.take());
        assert_eq!((abi.enter_initialization_mode)(c), fmi2OK, "{:?}", log.take());
        assert_eq!((abi.exit_initialization_mode)(c), fmi2OK, "{:?}", log.take());
    }
    log.take();
    let t0 = Instant::now();
    let s = unsafe { (abi.do_step)(c, start_s, h_s, 1) };
    let dt = t0.elapsed().as_secs_f64();
    let msg = log.take().iter().map(|l| l.message.clone()).collect::<Vec<_>>().join("\n");
    unsafe { (abi.free_instance)(c) };
    (s, dt, msg)
}

/// A step of 1e-5 s at t = 1e12 s, where doubles are 2^-13 s apart: refused with fmi2Error (the
/// message is returned).
pub fn step_below_resolution<S: Fmi2Slave>(abi: Abi, uri: &str) -> String {
    let (s, dt, msg) = step_once::<S>(abi, uri, &[], 1e12, 1e-5);
    assert_eq!(s, fmi2Error, "{msg}");
    assert!(dt < CALL_LIMIT_S);
    msg
}
