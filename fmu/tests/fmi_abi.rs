//! The glider FMU through its exported C functions: the documented status and a log line naming
//! the function, the variable and the value for every kind of bad call; the host survives.

mod fmi_common;
use fmi2_export::types::*;
use fmi_common::*;
use glider::fmi::*;

#[test]
fn a_default_run_steps_and_reports_sensible_outputs() {
    let mut h = Host::new("default");
    h.init();
    assert!(h.real("trim.speed") > 0.1, "trim speed {}", h.real("trim.speed"));
    for _ in 0..600 {
        let s = h.step(1.0);
        h.ok(s, "fmi2DoStep");
    }
    assert_eq!(h.real("time"), 600.0);
    assert!(h.real("depth") > 10.0, "the glider dives: depth {}", h.real("depth"));
    assert!(h.real("energy.total") > 0.0);
    // Variable communication steps: 0.25 + 2.75 + 7 = 10 s.
    for dt in [0.25, 2.75, 7.0] {
        let s = h.step(dt);
        h.ok(s, "fmi2DoStep");
    }
    assert_eq!(h.real("time"), 610.0);
}

// Every output against the model quantity its name means, on missions that move each one:
// fmu/tests/fmi_outputs.rs.

#[test]
fn wrong_call_order_is_an_error_naming_the_function_and_state() {
    let mut h = Host::new("order");
    assert_eq!(h.step(1.0), fmi2Error);
    h.log.assert_has(&["fmi2DoStep", "not allowed in state instantiated"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error);
    h.log.assert_has(&["fmi2ExitInitializationMode", "instantiated"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.init();
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2Error);
    h.log.assert_has(&["fmi2EnterInitializationMode", "stepComplete"]);
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.init();
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
    assert_eq!(h.step(1.0), fmi2Error);
    h.log.assert_has(&["fmi2DoStep", "terminated"]);
}

#[test]
fn bad_step_sizes_and_communication_points() {
    for (t, dt, needle) in [
        (0.0, 0.0, "communicationStepSize = 0.0"),
        (0.0, -1.0, "communicationStepSize = -1.0"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (3.0, 1.0, "currentCommunicationPoint = 3.0 does not continue the last communication point 0.0"),
    ] {
        let mut h = Host::new("steps");
        h.init();
        assert_eq!(unsafe { fmi2DoStep(h.c, t, dt, 1) }, fmi2Error, "t={t} dt={dt}");
        h.log.assert_has(&["fmi2DoStep", needle]);
        assert_eq!(h.log.last().unwrap().category, "logStatusError");
    }
}

#[test]
fn non_finite_inputs_and_out_of_range_parameters_are_rejected_and_nothing_is_written() {
    let input = first_real_input();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut h = Host::new("nan");
        h.init();
        assert_eq!(h.set_real(&input, bad), fmi2Error);
        h.log.assert_has(&["fmi2SetReal", &format!("`{input}`"), &format!("{bad:?}"), "not a finite number"]);
    }
    let (p, _min, max) = bounded_real_parameter();
    let h = Host::new("range");
    assert_eq!(h.set_real(&p, 0.5 * (_min + max)), fmi2OK);
    let before = {
        let mut h2 = Host::new("range-ref");
        h2.init();
        h2.real(&p)
    };
    // A two-value call whose second value is bad writes neither.
    let vrs = [vr(&p), vr(&p)];
    let vals = [before + 0.25 * (max - _min), max * 2.0 + 1.0];
    let before = 0.5 * (_min + max);
    assert_eq!(unsafe { fmi2SetReal(h.c, vrs.as_ptr(), 2, vals.as_ptr()) }, fmi2Error);
    h.log.assert_has(&[
        "fmi2SetReal",
        &format!("`{p}`"),
        &format!("{:?}", max * 2.0 + 1.0),
        "outside its declared range",
    ]);
    // Values stay readable in the error state: the rejected call wrote nothing.
    assert_eq!(h.real(&p).to_bits(), before.to_bits());
    // Integer codes outside their documented range.
    let h = Host::new("int-range");
    assert_eq!(h.set_int("vehicle.preset", 9), fmi2Error);
    h.log.assert_has(&["fmi2SetInteger", "`vehicle.preset`", "= 9", "[0, 4]"]);
    // A parameter after initialisation; an output at any time.
    let mut h = Host::new("late");
    h.init();
    assert_eq!(h.set_real("energy.sensor_power", 1.0), fmi2Error);
    h.log.assert_has(&["fmi2SetReal", "`energy.sensor_power`", "cannot be set in state stepComplete"]);
    let h = Host::new("output");
    assert_eq!(h.set_real("depth", 1.0), fmi2Error);
    h.log.assert_has(&["fmi2SetReal", "`depth`", "causality output"]);
}

#[test]
fn parameters_set_before_initialisation_change_the_run() {
    let mut a = Host::new("a");
    assert_eq!(a.set_real("energy.sensor_power", 3.0), fmi2OK);
    a.init();
    a.run(100, 1.0);
    let mut b = Host::new("b");
    b.init();
    b.run(100, 1.0);
    assert!(
        a.real("energy.hotel") > b.real("energy.hotel") * 3.5,
        "{} vs {}",
        a.real("energy.hotel"),
        b.real("energy.hotel")
    );
}

#[test]
fn an_invalid_configuration_fails_at_initialisation_with_the_reason() {
    let h = Host::new("cfg");
    // A table with one row is not a table.
    assert_eq!(h.set_int("env.water_model", 2), fmi2OK);
    assert_eq!(h.set_int("env.table.count", 1), fmi2OK);
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "setup");
        h.ok(fmi2EnterInitializationMode(h.c), "enter");
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Error);
    }
    let l = h.log.last().expect("a log line");
    assert!(l.message.starts_with("fmi2ExitInitializationMode: the parameters do not give a valid model"), "{l:?}");
    // A plant-side range check names the FMI parameter too.
    let h = Host::new("cfg2");
    assert_eq!(h.set_real("autopilot.dive_depth", 100.0), fmi2OK);
    assert_eq!(h.set_real("autopilot.pump_start_above", 150.0), fmi2OK);
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "setup");
        h.ok(fmi2EnterInitializationMode(h.c), "enter");
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Error);
    }
    h.log.assert_has(&[
        "fmi2ExitInitializationMode",
        "pump_start_above",
        "150",
        "parameter `autopilot.pump_start_above`",
    ]);
}

#[test]
fn instantiate_checks_guid_resources_and_type() {
    let uri = format!("file://{}", resource_dir().display());
    let h = Host::try_new("guid", "{00000000-0000-0000-0000-000000000000}", Some(&uri));
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "fmuGUID = \"{00000000-0000-0000-0000-000000000000}\"", model().guid()]);
    let h = Host::try_new("nores", model().guid(), None);
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "fmuResourceLocation", "NULL"]);
    let h = Host::try_new("badres", model().guid(), Some("file:///definitely/not/here"));
    assert!(h.c.is_null());
    h.log.assert_has(&["fmi2Instantiate", "/definitely/not/here", "does not exist"]);
    // Percent-escaped file URIs are decoded.
    let spaced = std::env::temp_dir().join("glider fmi res");
    std::fs::create_dir_all(&spaced).unwrap();
    let h = Host::try_new(
        "spaced",
        model().guid(),
        Some(&format!("file://{}", spaced.display().to_string().replace(' ', "%20"))),
    );
    assert!(!h.c.is_null(), "{:?}", h.log.take());
    // Model Exchange is refused.
    let log = fmi2_export::fmi2::host::HostLog::default();
    let cb = log.callbacks();
    let n = std::ffi::CString::new("me").unwrap();
    let g = std::ffi::CString::new(model().guid()).unwrap();
    let u = std::ffi::CString::new(uri).unwrap();
    let c = unsafe { fmi2Instantiate(n.as_ptr(), fmi2ModelExchange, g.as_ptr(), u.as_ptr(), &cb, 0, 0) };
    assert!(c.is_null());
    log.assert_has(&["fmi2Instantiate", "fmi2ModelExchange", "only fmi2CoSimulation"]);
}

#[test]
fn null_pointers_and_lengths_from_the_host_are_errors() {
    let mut h = Host::new("nulls");
    h.init();
    assert_eq!(unsafe { fmi2GetReal(h.c, std::ptr::null(), 3, std::ptr::null_mut()) }, fmi2Error);
    h.log.assert_has(&["fmi2GetReal", "`vr` is NULL but 3 elements"]);
    let mut h = Host::new("nulls2");
    h.init();
    let r = vr("depth");
    assert_eq!(unsafe { fmi2GetReal(h.c, &r, 1, std::ptr::null_mut()) }, fmi2Error);
    h.log.assert_has(&["fmi2GetReal", "`value` is NULL"]);
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1.0, 0) }, fmi2Error);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, st) }, fmi2Error);
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut st) }, fmi2OK, "freeing a NULL state is a no-op");
    unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
}

#[test]
fn unsupported_functions_and_status_queries() {
    let mut h = Host::new("unsupported");
    h.init();
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(h.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null(),) },
        fmi2Error
    );
    h.log.assert_has(&["fmi2SetRealInputDerivatives", "not provided", "canInterpolateInputs"]);
    let mut h = Host::new("status");
    h.init();
    h.run(3, 1.0);
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert_eq!(t, 3.0);
    let mut b = 1;
    assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) }, fmi2OK);
    assert_eq!(b, 0);
    let mut st = fmi2OK;
    assert_eq!(unsafe { fmi2GetStatus(h.c, fmi2DoStepStatus, &mut st) }, fmi2Discard);
    h.log.assert_has(&["fmi2GetStatus", "never returns fmi2Pending"]);
    assert_eq!(unsafe { fmi2CancelStep(h.c) }, fmi2Error);
    h.log.assert_has(&["fmi2CancelStep", "not provided"]);
}

#[test]
fn mission_end_sets_the_terminated_status() {
    let mut h = Host::new("mission");
    assert_eq!(h.set_int("autopilot.max_cycles", 1), fmi2OK);
    h.init();
    let mut b = 0;
    let mut steps = 0;
    loop {
        assert!(steps < 40, "one CGSM cycle completes within 20000 s");
        let s = h.step(500.0);
        steps += 1;
        if s == fmi2Discard {
            break;
        }
        h.ok(s, "fmi2DoStep");
        assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) }, fmi2OK);
        assert_eq!(b, 0, "fmi2Terminated only after the step that returned fmi2Discard");
    }
    h.log.assert_has(&["fmi2DoStep", "wants to terminate", "mission complete"]);
    assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) }, fmi2OK);
    assert_eq!(b, 1);
    let mut t_last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t_last) }, fmi2OK);
    assert_eq!(t_last, 500.0 * steps as f64);
    assert_eq!(h.step(500.0), fmi2Error, "no step after the slave asked to terminate");
    h.log.assert_has(&["fmi2DoStep", "stepFailed"]);
    assert_eq!(unsafe { glider::fmi::fmi2GetReal(h.c, &vr("range_per_energy"), 1, &mut 0.0) }, fmi2OK);
    assert!(h.real("range_per_energy") > 0.0);
    assert!(h.real("cycle.range") > 100.0);
}

#[test]
fn debug_logging_categories() {
    let mut h = Host::new("logging");
    let all = std::ffi::CString::new("logCalls").unwrap();
    let p = all.as_ptr();
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 1, 1, &p) }, fmi2OK);
    h.init();
    let s = h.step(1.0);
    h.ok(s, "step");
    h.log.assert_has(&["fmi2DoStep(currentCommunicationPoint=0, communicationStepSize=1)"]);
    assert_eq!(unsafe { fmi2SetDebugLogging(h.c, 0, 0, std::ptr::null()) }, fmi2OK);
    h.log.take();
    let s = h.step(1.0);
    h.ok(s, "step");
    assert!(h.log.take().is_empty(), "logging off: nothing logged");
}

#[test]
fn a_solver_step_beyond_rk4_stability_is_shortened_and_reported() {
    // The plant never takes an RK4 substep beyond 1.5 over its fastest mode (so a step cannot
    // diverge numerically): solver.step is the largest substep allowed, solver.step_used the one
    // taken.
    let mut h = Host::new("diverge");
    assert_eq!(h.set_real("solver.step", 60.0), fmi2OK);
    h.init();
    let used = h.real("solver.step_used");
    assert!(used > 0.1 && used < 1.5, "Petrel-L's fastest mode is ≈2.6 1/s: {used}");
    for _ in 0..600 {
        let s = h.step(10.0);
        h.ok(s, "step");
    }
    assert!(h.real("depth") > 100.0, "dives: {}", h.real("depth"));
}

#[test]
fn a_vehicle_the_autopilot_cannot_fly_is_refused_at_initialisation_with_the_reason() {
    // KMOU wing case 03: the wing's lift centre on the centre of buoyancy leaves the hull's
    // destabilising moment undamped; no gains within the shifter's travel and speed stabilise it.
    let mut h = Host::new("unflyable");
    assert_eq!(h.set_int("vehicle.preset", 1), fmi2OK);
    assert_eq!(h.set_int("vehicle.wing_case", 3), fmi2OK);
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "setup");
        h.ok(fmi2EnterInitializationMode(h.c), "enter");
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Error);
    }
    h.log.assert_has(&[
        "fmi2ExitInitializationMode",
        "KMOU wing case 03 cannot be flown",
        "open-loop eigenvalue +",
        "best PID designs within the shifter's gain box is stable",
        "autopilot.refuse_unstable = false",
        "parameter `vehicle.wing_case`",
    ]);
    assert_eq!(h.step(1.0), fmi2Error, "error state");
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK, "reset recovers");
    assert_eq!(h.set_int("vehicle.preset", 1), fmi2OK);
    assert_eq!(h.set_int("vehicle.wing_case", 3), fmi2OK);
    assert_eq!(h.set_bool("autopilot.refuse_unstable", false), fmi2OK);
    h.init();
    assert!(h.real("pitch.loop_max_real_eigenvalue") > 0.0);
}

#[test]
fn every_preset_initialises_with_its_natural_environment_and_keeps_explicit_parameters() {
    for preset in 0..5 {
        let mut h = Host::new(&format!("preset{preset}"));
        assert_eq!(h.set_real("energy.sensor_power", 2.5), fmi2OK);
        assert_eq!(h.set_int("vehicle.preset", preset), fmi2OK);
        h.init();
        assert_eq!(h.real("energy.sensor_power"), 2.5, "preset {preset}: an explicitly set parameter is kept");
        let rows = h.run(900, 1.0);
        assert_eq!(rows.len(), 900);
        assert!(h.real("depth") > 0.1, "preset {preset} leaves the surface: depth {}", h.real("depth"));
        // The serialised state of this preset restores into a fresh (Petrel-L) instance.
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        h.ok(unsafe { fmi2GetFMUstate(h.c, &mut st) }, "fmi2GetFMUstate");
        let mut n = 0usize;
        h.ok(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, "size");
        let mut buf = vec![0 as fmi2Byte; n];
        h.ok(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, "serialize");
        let expected = h.run(50, 1.0);
        let mut other = Host::new("other");
        let mut st2: fmi2FMUstate = std::ptr::null_mut();
        other.ok(unsafe { fmi2DeSerializeFMUstate(other.c, buf.as_ptr(), n, &mut st2) }, "deserialize");
        other.ok(unsafe { fmi2SetFMUstate(other.c, st2) }, "set state");
        other.t = 900.0;
        assert!(other.run(50, 1.0) == expected, "preset {preset}: restored state continues identically");
        unsafe {
            fmi2FreeFMUstate(h.c, &mut st);
            fmi2FreeFMUstate(other.c, &mut st2);
        }
    }
}
