//! The generic layer against a toy first-order plant `x' = k (u - x)` (exact exponential step),
//! through the exported C functions.

use fmi2_export::types::fmi2Status;
use fmi2_export::types::*;
use fmi2_export::*;
use std::ffi::{c_void, CString};

mod common;
use common::*;

fn get(h: &Host, vr: u32) -> (fmi2Status, f64) {
    let mut v = f64::NAN;
    let s = unsafe { fmi2GetReal(h.c, &vr, 1, &mut v) };
    (s, v)
}

#[test]
fn steps_follow_the_exact_solution_and_variable_steps_are_allowed() {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert!(!h.c.is_null());
    init(&h);
    let mut t = 0.0;
    for dt in [0.1, 0.25, 0.05] {
        assert_eq!(unsafe { fmi2DoStep(h.c, t, dt, 1) }, fmi2OK);
        t += dt;
    }
    let (s, x) = get(&h, 4);
    assert_eq!(s, fmi2OK);
    assert!((x - 2.0 * (-0.4f64).exp()).abs() < 1e-14, "{x}");
}

#[test]
fn wrong_order_bad_steps_nan_and_range_are_errors_with_named_log_lines() {
    let h = instantiate(None, None, fmi2CoSimulation);
    // DoStep before initialization.
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2Error);
    h.log.assert_has(&["fmi2DoStep", "instantiated"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    // Out-of-range parameter: nothing is written.
    let vr = 1u32;
    assert_eq!(unsafe { fmi2SetReal(h.c, &vr, 1, &1000.0) }, fmi2Error);
    h.log.assert_has(&["fmi2SetReal", "`k`", "1000.0", "[0.01, 100.0]"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    let vr_mode = 1u32;
    assert_eq!(unsafe { fmi2SetInteger(h.c, &vr_mode, 1, &7) }, fmi2Error);
    h.log.assert_has(&["fmi2SetInteger", "`mode`", "= 7"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    init(&h);
    // NaN input.
    let vr_u = 3u32;
    assert_eq!(unsafe { fmi2SetReal(h.c, &vr_u, 1, &f64::NAN) }, fmi2Error);
    h.log.assert_has(&["fmi2SetReal", "`u`", "NaN"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    init(&h);
    // Parameter after initialization.
    assert_eq!(unsafe { fmi2SetReal(h.c, &vr, 1, &1.0) }, fmi2Error);
    h.log.assert_has(&["fmi2SetReal", "`k`", "cannot be set in state stepComplete"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.0, 1) }, fmi2Error);
    h.log.assert_has(&["fmi2DoStep", "communicationStepSize = 0.0"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    // Negative and non-finite steps are refused too, and the state does not move.
    for bad in [-0.1, -f64::MIN_POSITIVE, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        init(&h);
        assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, bad, 1) }, fmi2Error, "h = {bad}");
        h.log.assert_has(&["fmi2DoStep", "communicationStepSize", "must be a finite number > 0"]);
        assert_eq!(get(&h, 4), (fmi2OK, 2.0), "h = {bad} moved the state");
        assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    }
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.5, 0.1, 1) }, fmi2Error);
    h.log.assert_has(&["fmi2DoStep", "currentCommunicationPoint = 0.5", "does not continue", "0.0"]);
    // In the error state only reset/free/get help.
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2Error);
    // Unknown value reference.
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    init(&h);
    assert_eq!(get(&h, 99).0, fmi2Error);
    h.log.assert_has(&["fmi2GetReal", "value reference 99"]);
}

#[test]
fn steps_beyond_a_defined_stop_time_are_errors() {
    let h = instantiate(None, None, fmi2CoSimulation);
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 1, 0.3), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2DoStep(h.c, 0.0, 0.1, 1), fmi2OK);
        assert_eq!(fmi2DoStep(h.c, 0.1, 0.2, 1), fmi2OK, "ending exactly at stopTime is fine");
        assert_eq!(fmi2DoStep(h.c, 0.30000000000000004, 0.1, 1), fmi2Error);
    }
    h.log.assert_has(&["fmi2DoStep", "beyond stopTime = 0.3"]);
}

#[test]
fn a_step_ending_within_the_time_tolerance_of_the_stop_time_is_allowed() {
    // The tolerance bound itself is inside: a step to exactly stop + tolerance is accepted, the
    // next representable end time after it is refused.
    let stop = 0.3f64;
    let end = stop + fmi2_export::instance::TIME_TOLERANCE * stop.abs().max(1.0);
    for (h_end, want) in [(end, fmi2OK), (f64::from_bits(end.to_bits() + 1), fmi2Error)] {
        let h = instantiate(None, None, fmi2CoSimulation);
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 1, stop), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2DoStep(h.c, 0.0, h_end, 1), want, "a step to {h_end:e} with stopTime {stop}");
        }
    }
}

#[test]
fn a_defined_stop_time_must_not_be_before_the_start_time() {
    // stopTime >= startTime: an experiment of no length is allowed (and then every step goes
    // beyond it), one that ends before it starts, or at a non-finite time, is refused.
    let start = 2.0f64;
    let before = f64::from_bits(start.to_bits() - 1);
    for (stop, want) in
        [(start, fmi2OK), (2.5, fmi2OK), (before, fmi2Error), (1.0, fmi2Error), (f64::INFINITY, fmi2Error)]
    {
        let h = instantiate(None, None, fmi2CoSimulation);
        assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, 0.0, start, 1, stop) }, want, "stopTime {stop:?}");
        if want == fmi2Error {
            h.log.assert_has(&["fmi2SetupExperiment", "stopTime", "must be finite and >= startTime = 2.0"]);
        }
    }
    // the experiment of no length: its first step is beyond its stop time
    let h = instantiate(None, None, fmi2CoSimulation);
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, start, 1, start), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2DoStep(h.c, start, 0.1, 1), fmi2Error);
    }
    h.log.assert_has(&["fmi2DoStep", "beyond stopTime = 2.0"]);
}

#[test]
fn a_defined_tolerance_must_be_finite_and_positive() {
    for (tol, want) in
        [(1e-6, fmi2OK), (0.0, fmi2Error), (-1e-6, fmi2Error), (f64::INFINITY, fmi2Error), (f64::NAN, fmi2Error)]
    {
        let h = instantiate(None, None, fmi2CoSimulation);
        assert_eq!(unsafe { fmi2SetupExperiment(h.c, 1, tol, 0.0, 0, 0.0) }, want, "tolerance {tol}");
        if want == fmi2Error {
            h.log.assert_has(&["fmi2SetupExperiment", "tolerance", "must be a finite number > 0"]);
        }
        // An undefined tolerance is not checked, whatever its value.
        assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
        assert_eq!(unsafe { fmi2SetupExperiment(h.c, 0, tol, 0.0, 0, 0.0) }, fmi2OK, "undefined tolerance {tol}");
    }
}

#[test]
fn a_step_with_a_warning_still_advances_time() {
    // The slave's warning is the step's status and a log line; the step is done, so the next
    // communication point is t + h.
    let h = instantiate(None, None, fmi2CoSimulation);
    let vr_mode = 1u32;
    unsafe {
        assert_eq!(fmi2SetInteger(h.c, &vr_mode, 1, &3), fmi2OK);
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2DoStep(h.c, 0.0, 0.25, 1), fmi2Warning);
        h.log.assert_has(&["fmi2DoStep at t = 0.0", "mode 3 warns at every step"]);
        assert_eq!(fmi2DoStep(h.c, 0.25, 0.25, 1), fmi2Warning, "the second step starts where the first ended");
        assert_eq!(fmi2DoStep(h.c, 0.0, 0.25, 1), fmi2Error, "time did not stay at 0");
    }
    let (s, x) = get(&h, 4);
    assert_eq!(s, fmi2OK);
    assert!((x - 2.0 * (-0.5f64).exp()).abs() < 1e-14, "{x}");
}

#[test]
fn a_get_in_initialization_mode_sees_the_values_set_there() {
    // x is calculated from the parameter x0: set x0 in initialization mode, and the get of x
    // that follows already reads the new value (the plant catches up before the get).
    let h = instantiate(None, None, fmi2CoSimulation);
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(get(&h, 4), (fmi2OK, 2.0));
        let vr = 2u32;
        assert_eq!(fmi2SetReal(h.c, &vr, 1, &5.0), fmi2OK);
        assert_eq!(get(&h, 4), (fmi2OK, 5.0), "x after x0 = 5 in initialization mode");
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
    }
    assert_eq!(get(&h, 4), (fmi2OK, 5.0));
}

#[test]
fn a_state_saved_in_initialization_mode_restores_with_the_values_set_there() {
    // x0 set in initialization mode and the state saved before any get: restored into a fresh
    // instance, the get of x reads the new value there too, as in the instance it was saved from.
    let h = instantiate(None, None, fmi2CoSimulation);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut n = 0usize;
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        let vr = 2u32;
        assert_eq!(fmi2SetReal(h.c, &vr, 1, &5.0), fmi2OK);
        assert_eq!(fmi2GetFMUstate(h.c, &mut st), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(h.c, st, &mut n), fmi2OK);
    }
    let mut buf = vec![0 as fmi2Byte; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, fmi2OK);
    let h2 = instantiate(None, None, fmi2CoSimulation);
    let mut st2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h2.c, buf.as_ptr(), n, &mut st2) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(h2.c, st2) }, fmi2OK);
    assert_eq!(get(&h2, 4), (fmi2OK, 5.0), "x after x0 = 5, restored in initialization mode");
    assert_eq!(get(&h, 4), (fmi2OK, 5.0));
    assert_eq!(unsafe { fmi2ExitInitializationMode(h2.c) }, fmi2OK);
    assert_eq!(get(&h2, 4), (fmi2OK, 5.0));
    unsafe {
        fmi2FreeFMUstate(h.c, &mut st);
        fmi2FreeFMUstate(h2.c, &mut st2);
    }
}

#[test]
fn instantiate_checks_type_guid_and_resources() {
    let h = instantiate(Some("{wrong}"), None, fmi2CoSimulation);
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "{wrong}", Toy::model().guid()]);
    let h = instantiate(None, None, fmi2ModelExchange);
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "fmi2ModelExchange"]);
    let h = instantiate(None, Some("NULL"), fmi2CoSimulation);
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "fmuResourceLocation", "NULL"]);
    let h = instantiate(None, Some("file:///no/such/dir"), fmi2CoSimulation);
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "/no/such/dir", "does not exist"]);
    let h = instantiate(None, Some("http://x/y"), fmi2CoSimulation);
    assert!(h.c.is_null());
    // Null callbacks: no crash, NULL.
    let c = unsafe { fmi2Instantiate(std::ptr::null(), 1, std::ptr::null(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
    // Null component everywhere: fmi2Error, no crash.
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1.0, 0) }, fmi2Error);
    assert_eq!(unsafe { fmi2GetReal(std::ptr::null_mut(), std::ptr::null(), 0, std::ptr::null_mut()) }, fmi2Error);
}

#[test]
fn panics_become_fatal_and_the_host_survives() {
    let h = instantiate(None, None, fmi2CoSimulation);
    let vr = 1u32;
    assert_eq!(unsafe { fmi2SetBoolean(h.c, &vr, 1, &fmi2True) }, fmi2OK);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2Fatal);
    let l = h.log.assert_has(&["fmi2DoStep", "panic", "boom requested"]);
    assert_eq!(l.status, fmi2Fatal);
    assert_eq!(l.category, "logStatusFatal");
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2Error, "nothing but free after fatal");
    h.log.assert_has(&["fmi2Reset", "state fatal"]);
    // A refused call leaves the instance fatal (not error, where fmi2Reset would be allowed).
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2Error);
    assert_eq!(get(&h, 4).0, fmi2Error);
    h.log.assert_has(&["fmi2GetReal", "state fatal"]);
}

#[test]
fn failed_step_is_discard_rolled_back_with_last_successful_time() {
    let h = instantiate(None, None, fmi2CoSimulation);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2OK);
    let x1 = get(&h, 4).1;
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    // Mode can't be set now (fixed parameter); go through the state: set mode in a fresh instance.
    let h2 = instantiate(None, None, fmi2CoSimulation);
    let vr = 1u32;
    assert_eq!(unsafe { fmi2SetInteger(h2.c, &vr, 1, &2) }, fmi2OK);
    init(&h2);
    assert_eq!(unsafe { fmi2DoStep(h2.c, 0.0, 0.1, 1) }, fmi2Discard);
    h2.log.assert_has(&["fmi2DoStep", "mode 2 always fails", "discarded"]);
    let mut t = -1.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h2.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert_eq!(t, 0.0);
    assert_eq!(get(&h2, 4).1, 2.0);
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut st) }, fmi2OK);
    assert!(st.is_null());
    assert!(x1 < 2.0);
    // A step that corrupts the slave is fmi2Error: error state until reset.
    let h3 = instantiate(None, None, fmi2CoSimulation);
    assert_eq!(unsafe { fmi2SetInteger(h3.c, &vr, 1, &1) }, fmi2OK);
    init(&h3);
    assert_eq!(unsafe { fmi2DoStep(h3.c, 0.0, 0.1, 1) }, fmi2Error);
    h3.log.assert_has(&["fmi2DoStep", "mode 1 corrupts the state", "fmi2SetFMUstate or fmi2Reset"]);
    assert_eq!(unsafe { fmi2DoStep(h3.c, 0.0, 0.1, 1) }, fmi2Error);
    assert_eq!(get(&h3, 4).0, fmi2OK, "values stay readable in the error state");
}

#[test]
fn fmu_state_rolls_back_and_serialisation_round_trips() {
    let h = instantiate(None, None, fmi2CoSimulation);
    init(&h);
    let vr_u = 3u32;
    unsafe { fmi2SetReal(h.c, &vr_u, 1, &1.5) };
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.1, 1) }, fmi2OK);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.1, 0.1, 1) }, fmi2OK);
    let x2 = get(&h, 4).1;
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, st) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.1, 0.1, 1) }, fmi2OK);
    assert_eq!(get(&h, 4).1.to_bits(), x2.to_bits());
    // Serialise, deserialise into another instance.
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, fmi2OK);
    let mut buf = vec![0 as fmi2Byte; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, fmi2OK);
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n - 1) }, fmi2Error);
    let h2 = instantiate(None, None, fmi2CoSimulation);
    let mut st2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h2.c, buf.as_ptr(), n, &mut st2) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(h2.c, st2) }, fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(h2.c, 0.1, 0.1, 1) }, fmi2OK);
    assert_eq!(get(&h2, 4).1.to_bits(), x2.to_bits());
    // Corrupt bytes are refused.
    buf[20] ^= 1;
    let h3 = instantiate(None, None, fmi2CoSimulation);
    let mut st3: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h3.c, buf.as_ptr(), n, &mut st3) }, fmi2Error);
    h3.log.assert_has(&["fmi2DeSerializeFMUstate", "checksum"]);
    unsafe {
        fmi2FreeFMUstate(h.c, &mut st);
        fmi2FreeFMUstate(h2.c, &mut st2);
    }
}

#[test]
fn a_slave_without_a_step_limit_takes_steps_of_any_length() {
    // Fmi2Slave::max_step_s defaults to no bound: the toy (x' = u − x, u = 0) steps 1.5 s and
    // then 1e6 s, each exactly.
    let h = instantiate(None, None, fmi2CoSimulation);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 1.5, 1) }, fmi2OK);
    let (s, x) = get(&h, 4);
    assert!(s == fmi2OK && (x - 2.0 * (-1.5f64).exp()).abs() < 1e-14, "{x}");
    assert_eq!(unsafe { fmi2DoStep(h.c, 1.5, 1e6, 1) }, fmi2OK);
    assert_eq!(get(&h, 4), (fmi2OK, 0.0));
    assert_eq!(unsafe { fmi2DoStep(h.c, 1.5 + 1e6, 0.1, 1) }, fmi2OK);
}

#[test]
fn with_logging_off_only_the_status_categories_reach_the_host() {
    // fmi2Instantiate(loggingOn = false): the calls are not logged, an error still is; once
    // fmi2SetDebugLogging enables logCalls, they are, under that category.
    let h = instantiate(None, None, fmi2CoSimulation);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.5, 1) }, fmi2OK);
    let quiet = h.log.take();
    assert!(quiet.iter().all(|l| l.category.starts_with("logStatus")), "{quiet:?}");
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.5, 1) }, fmi2Error);
    let line = h.log.assert_has(&["fmi2DoStep", "does not continue"]);
    assert_eq!(line.category, "logStatusError");
    let cat = CString::new("logCalls").unwrap();
    let p = cat.as_ptr();
    unsafe { fmi2Reset(h.c) };
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, &p) }, fmi2OK);
    init(&h);
    h.log.take();
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.5, 1) }, fmi2OK);
    assert!(h.log.take().iter().any(|l| l.category == "logCalls" && l.message.contains("fmi2DoStep")));
}

#[test]
fn debug_logging_categories_and_unsupported_functions() {
    let h = instantiate(None, None, fmi2CoSimulation);
    let cat = CString::new("logCalls").unwrap();
    let p = cat.as_ptr();
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, &p) }, fmi2OK);
    init(&h);
    assert_eq!(unsafe { fmi2DoStep(h.c, 0.0, 0.5, 1) }, fmi2OK);
    h.log.assert_has(&["fmi2DoStep(currentCommunicationPoint=0"]);
    let bad = CString::new("logNope").unwrap();
    let pb = bad.as_ptr();
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, &pb) }, fmi2Error);
    h.log.assert_has(&["fmi2SetDebugLogging", "logNope"]);
    unsafe { fmi2Reset(h.c) };
    init(&h);
    assert_eq!(unsafe { fmi2CancelStep(h.c) }, fmi2Error);
    h.log.assert_has(&["fmi2CancelStep", "not provided"]);
    unsafe { fmi2Reset(h.c) };
    init(&h);
    assert_eq!(
        unsafe {
            fmi2GetDirectionalDerivative(
                h.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            )
        },
        fmi2Error
    );
    h.log.assert_has(&["fmi2GetDirectionalDerivative", "providesDirectionalDerivative"]);
    // Messages with '%' reach the host verbatim.
    let pct = CString::new("log%s%n").unwrap();
    let pp = pct.as_ptr();
    unsafe { fmi2Reset(h.c) };
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, &pp) }, fmi2Error);
    h.log.assert_has(&["log%s%n"]);
    let _ = std::ptr::null::<c_void>();
}

#[test]
fn description_lists_what_the_table_says() {
    let x = Toy::model().xml();
    assert!(x.contains(r#"<ScalarVariable name="k" valueReference="1" description="toy k" causality="parameter" variability="fixed" initial="exact">"#), "{x}");
    assert!(x.contains(r#"<Real min="0.01" max="100" start="1"/>"#), "{x}");
    assert!(x.contains(r#"<Unknown index="4" dependencies=""/>"#), "{x}");
    assert!(x.contains(&format!(r#"guid="{}""#, Toy::model().guid())));
    assert_eq!(unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) }.to_str().unwrap(), "2.0");
}

/// A foreign buffer with a valid checksum may still carry values that fmi2SetXXX would refuse,
/// a machine state no FMU state is taken in, or a non-finite time: all are refused.
#[test]
fn deserialisation_checks_values_like_the_setters() {
    let h = instantiate(None, None, fmi2CoSimulation);
    init(&h);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, fmi2OK);
    let mut good = vec![0u8; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, good.as_mut_ptr() as *mut fmi2Byte, n) }, fmi2OK);
    unsafe { fmi2FreeFMUstate(h.c, &mut st) };
    // Offsets of the layout (see serialize.rs): magic, version, GUID, state, terminated flag,
    // time, start time, stop and tolerance (flag + f64 each), count, then the first host-set
    // variable, `k` (Real, range [0.01, 100]): tag, vr, value.
    let glen = Toy::model().guid().len();
    let state_at = 8 + 4 + 4 + glen;
    let time_at = state_at + 2;
    let k_at = time_at + 8 + 8 + 9 + 9 + 4 + 1 + 4;
    assert_eq!(&good[k_at - 5..k_at - 4], &[0u8], "the first variable is a Real");
    assert_eq!(&good[k_at - 4..k_at], &1u32.to_le_bytes(), "the first variable is vr 1 (k)");
    let patched = |at: usize, bytes: &[u8]| {
        let mut b = good.clone();
        b[at..at + bytes.len()].copy_from_slice(bytes);
        let body = b.len() - 8;
        let sum = fmi2_export::model::fnv1a64(0xcbf2_9ce4_8422_2325, &b[..body]);
        b[body..].copy_from_slice(&sum.to_le_bytes());
        b
    };
    let refused = |b: &[u8], words: &[&str]| {
        let h2 = instantiate(None, None, fmi2CoSimulation);
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { fmi2DeSerializeFMUstate(h2.c, b.as_ptr() as *const fmi2Byte, b.len(), &mut s2) };
        assert_eq!(s, fmi2Error, "{words:?}");
        assert!(s2.is_null());
        h2.log.assert_has(words);
    };
    // The unpatched buffer (checksum recomputed the same way) is accepted.
    let same = patched(k_at, &1.0f64.to_le_bytes());
    assert_eq!(same, good);
    let h2 = instantiate(None, None, fmi2CoSimulation);
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h2.c, same.as_ptr() as *const fmi2Byte, n, &mut s2) }, fmi2OK);
    unsafe { fmi2FreeFMUstate(h2.c, &mut s2) };
    refused(
        &patched(k_at, &1000.0f64.to_le_bytes()),
        &["fmi2DeSerializeFMUstate", "`k`", "outside its declared range"],
    );
    refused(&patched(k_at, &f64::NAN.to_le_bytes()), &["fmi2DeSerializeFMUstate", "`k`", "not a finite number"]);
    refused(&patched(state_at, &[MachineState::Fatal.code()]), &["fmi2DeSerializeFMUstate", "fatal"]);
    refused(&patched(time_at, &f64::INFINITY.to_le_bytes()), &["fmi2DeSerializeFMUstate", "time", "not a finite"]);
    // Cut short inside the value of `k`, its checksum made to match: the reader's bounds refuse
    // it (a checksum only proves the bytes are the ones written, not that they are whole).
    let mut cut = good[..k_at + 3].to_vec();
    let sum = fmi2_export::model::fnv1a64(0xcbf2_9ce4_8422_2325, &cut);
    cut.extend_from_slice(&sum.to_le_bytes());
    refused(&cut, &["fmi2DeSerializeFMUstate", &format!("ends at byte {}", k_at + 3), "inside"]);
}

#[test]
fn the_time_tolerance_of_a_communication_point_grows_with_the_time() {
    // 1e-9 relative above 1 s: at t = 1e6 s a point 1e-4 s off continues the last one, a point
    // 1e-2 s off does not; at t = 0 the bound is 1e-9 s absolute.
    for (start, off, want) in
        [(1e6, 1e-4, fmi2OK), (1e6, 1e-2, fmi2Error), (0.0, 5e-10, fmi2OK), (0.0, 5e-9, fmi2Error)]
    {
        let h = instantiate(None, None, fmi2CoSimulation);
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, start, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2DoStep(h.c, start + off, 0.5, 1), want, "start {start}, point {off} s off");
        }
    }
}
