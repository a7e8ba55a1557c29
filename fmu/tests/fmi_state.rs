//! FMU state: get/set rolls a step back exactly; a state serialised in this process and
//! restored in a fresh process (this test binary, re-executed) continues bit-identically. Both
//! with each integrator (`solver.kind` 0 RK4, 1 the error-controlled one, whose step proposal
//! and Jacobian are part of the state).

mod fmi_common;
use fmi2_export::types::*;
use fmi_common::*;
use glider::fmi::*;

const WARMUP: usize = 700;
const AFTER: usize = 300;
const CHILD_ENV: &str = "GLIDER_FMI_STATE_CHILD";

fn configured(solver_kind: i32) -> Host {
    let mut h = Host::new("state");
    assert_eq!(h.set_int("solver.kind", solver_kind), fmi2OK);
    assert_eq!(h.set_real("energy.sensor_power", 1.5), fmi2OK);
    assert_eq!(h.set_real("current.added_x", 0.05), fmi2OK);
    h.init();
    h
}

fn serialise(h: &Host, st: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, fmi2OK);
    let mut buf = vec![0 as fmi2Byte; n];
    assert_eq!(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, fmi2OK);
    buf.into_iter().map(|b| b as u8).collect()
}

fn restore(h: &mut Host, bytes: &[u8]) {
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    h.ok(
        unsafe { fmi2DeSerializeFMUstate(h.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut st) },
        "fmi2DeSerializeFMUstate",
    );
    h.ok(unsafe { fmi2SetFMUstate(h.c, st) }, "fmi2SetFMUstate");
    h.ok(unsafe { fmi2FreeFMUstate(h.c, &mut st) }, "fmi2FreeFMUstate");
    let mut t = 0.0;
    h.ok(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }, "fmi2GetRealStatus");
    h.t = t;
}

fn flat(rows: &[Vec<u64>]) -> Vec<u8> {
    rows.iter().flatten().flat_map(|x| x.to_le_bytes()).collect()
}

#[test]
fn get_set_state_rolls_a_step_back_exactly() {
    for kind in [0, 1] {
        get_set_rolls_back(kind);
    }
}

fn get_set_rolls_back(solver_kind: i32) {
    let mut h = configured(solver_kind);
    h.run(WARMUP, 1.0);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { fmi2GetFMUstate(h.c, &mut st) }, "fmi2GetFMUstate");
    let t0 = h.t;
    let first = h.run(AFTER, 1.0);
    h.ok(unsafe { fmi2SetFMUstate(h.c, st) }, "fmi2SetFMUstate");
    h.t = t0;
    let before_again = h.snapshot();
    let second = h.run(AFTER, 1.0);
    assert!(first == second, "the run after set-state differs");
    // A single-step roll back, and a reused state handle (fmi2GetFMUstate into the same handle).
    h.ok(unsafe { fmi2GetFMUstate(h.c, &mut st) }, "fmi2GetFMUstate (reuse)");
    let t1 = h.t;
    let s1 = h.snapshot();
    h.run(1, 1.0);
    assert!(h.snapshot() != s1);
    h.ok(unsafe { fmi2SetFMUstate(h.c, st) }, "fmi2SetFMUstate");
    h.t = t1;
    assert!(h.snapshot() == s1);
    assert!(before_again != s1);
    h.ok(unsafe { fmi2FreeFMUstate(h.c, &mut st) }, "fmi2FreeFMUstate");
    assert!(st.is_null());
}

#[test]
fn serialised_state_continues_bit_identically_in_a_fresh_process() {
    if std::env::var_os(CHILD_ENV).is_some() {
        return; // the child runs child_continue_from_state only
    }
    for kind in [0, 1] {
        continues_in_a_fresh_process(kind);
    }
}

fn continues_in_a_fresh_process(solver_kind: i32) {
    let dir = std::env::temp_dir().join(format!("glider-fmi-state-{}-{solver_kind}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut h = configured(solver_kind);
    h.run(WARMUP, 1.0);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { fmi2GetFMUstate(h.c, &mut st) }, "fmi2GetFMUstate");
    let bytes = serialise(&h, st);
    assert_eq!(&bytes[..8], b"FMI2SNAP");
    println!("serialised FMU state: {} bytes", bytes.len());
    std::fs::write(dir.join("state.bin"), &bytes).unwrap();
    let expected = h.run(AFTER, 1.0);
    unsafe { fmi2FreeFMUstate(h.c, &mut st) };

    run_child_test("child_continue_from_state", CHILD_ENV, &dir);
    let child = std::fs::read(dir.join("child.bin")).expect("the child wrote its run");
    assert_eq!(child.len(), flat(&expected).len());
    assert!(child == flat(&expected), "solver.kind {solver_kind}: the fresh process continued differently");
    // A corrupted or foreign state is refused with a reason, not restored.
    let mut bad = bytes.clone();
    bad[30] ^= 0x55;
    let h2 = Host::new("bad");
    let mut st2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(h2.c, bad.as_ptr() as *const fmi2Byte, bad.len(), &mut st2) },
        fmi2Error
    );
    h2.log.assert_has(&["fmi2DeSerializeFMUstate", "checksum"]);
    let h3 = Host::new("short");
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(h3.c, bytes.as_ptr() as *const fmi2Byte, 5, &mut st2) }, fmi2Error);
    h3.log.assert_has(&["fmi2DeSerializeFMUstate", "too short"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Runs only in the child process started by the test above.
#[test]
fn child_continue_from_state() {
    let Some(dir) = std::env::var_os(CHILD_ENV) else { return };
    let dir = std::path::PathBuf::from(dir);
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    // A brand-new instance, never initialised: the state carries parameters, inputs and plant.
    let mut h = Host::new("child");
    restore(&mut h, &bytes);
    assert_eq!(h.t, WARMUP as f64);
    let rows = h.run(AFTER, 1.0);
    std::fs::write(dir.join("child.bin"), flat(&rows)).unwrap();
}
