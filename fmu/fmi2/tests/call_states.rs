//! The misuse matrix: every FMI 2.0 function that takes an instance, called in every state of the
//! Co-Simulation state machine (FMI 2.0 §4.2.4) that an FMU can reach, through the exported C
//! functions of the toy slave. Where the call table allows the call it does what it should; where
//! it does not, it returns fmi2Error and logs a message naming the function and the state; the
//! host survives every call and every instance can be freed afterwards. (stepCanceled is never
//! reached: fmi2DoStep is synchronous, so fmi2CancelStep is allowed in no state.)

mod common;
use common::*;
use fmi2_export::fmi2::attributes::allowed;
use fmi2_export::types::*;
use fmi2_export::MachineState as M;

const VR_K: u32 = 1; // Real parameter; also the Boolean `boom` and the Integer `mode`
const VR_U: u32 = 3; // Real input
const VR_X: u32 = 4; // Real output

/// Brings a fresh instance to `state`; `None` for a state no call sequence reaches.
fn host_in(state: M) -> Option<Host> {
    let h = instantiate(None, None, fmi2CoSimulation);
    assert!(!h.c.is_null());
    let set_int = |v: i32| assert_eq!(unsafe { fmi2SetInteger(h.c, &VR_K, 1, &v) }, fmi2OK);
    unsafe {
        match state {
            M::Instantiated => {}
            M::InitializationMode => {
                assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            }
            M::StepComplete => init(&h),
            M::StepFailed => {
                set_int(2);
                init(&h);
                assert_eq!(fmi2DoStep(h.c, 0.0, 0.1, 1), fmi2Discard);
            }
            M::Terminated => {
                init(&h);
                assert_eq!(fmi2Terminate(h.c), fmi2OK);
            }
            M::Error => {
                set_int(1);
                init(&h);
                assert_eq!(fmi2DoStep(h.c, 0.0, 0.1, 1), fmi2Error);
            }
            M::Fatal => {
                assert_eq!(fmi2SetBoolean(h.c, &VR_K, 1, &fmi2True), fmi2OK);
                init(&h);
                assert_eq!(fmi2DoStep(h.c, 0.0, 0.1, 1), fmi2Fatal);
            }
            M::StepCanceled => return None,
        }
    }
    h.log.take();
    Some(h)
}

/// A valid FMU state of another instance, for the calls that take one.
fn some_state() -> (Host, fmi2FMUstate) {
    let h = host_in(M::StepComplete).unwrap();
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut st) }, fmi2OK);
    (h, st)
}

/// Calls `function` on `h` with valid arguments; returns the status.
fn call(function: &str, h: &mut Host) -> fmi2Status {
    let c = h.c;
    let mut r = 0.0;
    let mut i = 0;
    let mut b = 0;
    let mut s: fmi2String = std::ptr::null();
    let vr_none: *const fmi2ValueReference = std::ptr::null();
    unsafe {
        match function {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2True, 0, std::ptr::null()),
            "fmi2FreeInstance" => {
                fmi2FreeInstance(c);
                h.c = std::ptr::null_mut(); // freed: the host's drop must not free it again
                fmi2OK
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, &VR_X, 1, &mut r),
            "fmi2GetInteger" => fmi2GetInteger(c, &VR_K, 1, &mut i),
            "fmi2GetBoolean" => fmi2GetBoolean(c, &VR_K, 1, &mut b),
            "fmi2GetString" => fmi2GetString(c, vr_none, 0, &mut s),
            "fmi2SetReal" => fmi2SetReal(c, &VR_U, 1, &0.5),
            "fmi2SetInteger" => fmi2SetInteger(c, &VR_K, 1, &0),
            "fmi2SetBoolean" => fmi2SetBoolean(c, &VR_K, 1, &fmi2False),
            "fmi2SetString" => fmi2SetString(c, vr_none, 0, &s),
            "fmi2GetFMUstate" => {
                let mut st: fmi2FMUstate = std::ptr::null_mut();
                let r = fmi2GetFMUstate(c, &mut st);
                if !st.is_null() {
                    assert_eq!(fmi2FreeFMUstate(c, &mut st), fmi2OK);
                }
                r
            }
            "fmi2SetFMUstate" | "fmi2FreeFMUstate" | "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" => {
                let (other, mut st) = some_state();
                let r = match function {
                    "fmi2SetFMUstate" => fmi2SetFMUstate(c, st),
                    "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut st),
                    "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, st, &mut 0),
                    _ => {
                        let mut n = 0;
                        assert_eq!(fmi2SerializedFMUstateSize(other.c, st, &mut n), fmi2OK);
                        let mut buf = vec![0 as fmi2Byte; n];
                        fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), n)
                    }
                };
                if !st.is_null() {
                    assert_eq!(fmi2FreeFMUstate(other.c, &mut st), fmi2OK);
                }
                r
            }
            "fmi2DeSerializeFMUstate" => {
                let (other, mut st) = some_state();
                let mut n = 0;
                assert_eq!(fmi2SerializedFMUstateSize(other.c, st, &mut n), fmi2OK);
                let mut buf = vec![0 as fmi2Byte; n];
                assert_eq!(fmi2SerializeFMUstate(other.c, st, buf.as_mut_ptr(), n), fmi2OK);
                assert_eq!(fmi2FreeFMUstate(other.c, &mut st), fmi2OK);
                let mut out: fmi2FMUstate = std::ptr::null_mut();
                let r = fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut out);
                if !out.is_null() {
                    assert_eq!(fmi2FreeFMUstate(other.c, &mut out), fmi2OK);
                }
                r
            }
            "fmi2GetDirectionalDerivative" => fmi2GetDirectionalDerivative(c, &VR_X, 1, &VR_U, 1, &1.0, &mut r),
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &VR_U, 1, &1, &1.0),
            "fmi2GetRealOutputDerivatives" => fmi2GetRealOutputDerivatives(c, &VR_X, 1, &1, &mut r),
            "fmi2DoStep" => fmi2DoStep(c, 0.0, 0.1, 1),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut st = fmi2OK;
                fmi2GetStatus(c, fmi2DoStepStatus, &mut st)
            }
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, &mut b),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, &mut s),
            other => panic!("no call written for {other}"),
        }
    }
}

/// What an allowed call returns, and a piece of the message it logs when it is not fmi2OK.
fn expected_when_allowed(function: &str, state: M) -> (fmi2Status, &'static str) {
    match function {
        "fmi2GetDirectionalDerivative" | "fmi2SetRealInputDerivatives" | "fmi2GetRealOutputDerivatives" => {
            (fmi2Error, "is not provided by this FMU")
        }
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => (fmi2Discard, "is not available"),
        // Fixed parameters: the call is allowed in stepComplete, the variable is not settable there.
        "fmi2SetInteger" | "fmi2SetBoolean" if state == M::StepComplete => {
            (fmi2Error, "cannot be set in state stepComplete")
        }
        _ => (fmi2OK, ""),
    }
}

#[test]
fn every_function_in_every_state() {
    // The fatal state is reached by a panic inside fmi2DoStep (caught by the export layer): keep
    // the 31 expected panics out of the test output.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if info.payload().downcast_ref::<&str>().is_none_or(|m| *m != "boom requested") {
            default_hook(info)
        }
    }));
    let mut rows = 0;
    for &(function, states) in allowed::FUNCTIONS {
        for &state in M::ALL {
            let Some(mut h) = host_in(state) else { continue };
            let got = call(function, &mut h);
            let last = h.log.last().map(|l| l.message).unwrap_or_default();
            if states.contains(&state) {
                let (want, says) = expected_when_allowed(function, state);
                assert_eq!(
                    got, want,
                    "{function} in state {state} is allowed: expected {want:?}, got {got:?} ({last})"
                );
                if want != fmi2OK {
                    assert!(last.contains(function) && last.contains(says), "{function} in {state}: {last}");
                }
            } else {
                assert_eq!(
                    got, fmi2Error,
                    "{function} in state {state} is not allowed: expected fmi2Error, got {got:?}"
                );
                assert!(
                    last.contains(function) && last.contains(&format!("state {state}")),
                    "{function} in state {state}: the message must name the function and the state: {last:?}"
                );
            }
            rows += 1;
        }
    }
    // 31 functions x 7 reachable states.
    assert_eq!(rows, 31 * 7);
}

/// The table in docs/fmu/call-states.md is the one the FMU enforces.
#[test]
fn the_documented_table_is_the_enforced_one() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/fmu/call-states.md");
    let doc = std::fs::read_to_string(path).expect("docs/fmu/call-states.md");
    let table = allowed::markdown();
    assert!(
        doc.contains(&table),
        "docs/fmu/call-states.md does not hold the current call table; paste this in:\n{table}"
    );
}
