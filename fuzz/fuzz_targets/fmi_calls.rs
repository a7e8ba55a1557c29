//! The glider FMU's C ABI driven by a byte string read as a sequence of fmi2 calls with their
//! arguments: calls in any state, unknown value references, NaN/inf values, counts that do not
//! match, any step size and time, FMU states taken, set, serialised and freed. The FMU must never
//! crash, hang or return a status outside the standard's six; a refused call logs why.
#![no_main]

use fmi2_export::fmi2::Status;
use fmi2_export::types::*;
use glider::fmi::*;
use glider_fuzz::{value_reference, value_references, Bytes, Host};
use libfuzzer_sys::fuzz_target;

/// The longest step the harness asks for, s: the FMU integrates every step it accepts, so a host
/// asking for 10⁹ s would only measure patience. Non-finite, zero and negative steps pass as they are.
const MAX_STEP_S: f64 = 600.0;
const MAX_CALLS: usize = 64;

fn check(s: fmi2Status) {
    assert!(Status::from_c(s).is_ok(), "a status outside the standard's six: {s:?}");
}

fuzz_target!(|data: &[u8]| {
    let table = value_references();
    let mut b = Bytes(data);
    let h = Host::new(b.u8() & 1 == 1);
    let c = h.c;
    let mut states: Vec<fmi2FMUstate> = Vec::new();
    let mut t = 0.0;
    for _ in 0..MAX_CALLS {
        if b.is_empty() {
            break;
        }
        let s = unsafe {
            match b.u8() % 20 {
                0 => fmi2SetupExperiment(c, b.i32(), b.f64(), b.f64(), b.i32(), b.f64()),
                1 => fmi2EnterInitializationMode(c),
                2 => fmi2ExitInitializationMode(c),
                3 => fmi2Terminate(c),
                4 => {
                    t = 0.0;
                    fmi2Reset(c)
                }
                5 => {
                    let n = (b.u8() % 8) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| value_reference(&mut b, &table)).collect();
                    let mut out = vec![0.0; n];
                    fmi2GetReal(c, vrs.as_ptr(), n, out.as_mut_ptr())
                }
                6 => {
                    let vr = value_reference(&mut b, &table);
                    fmi2SetReal(c, &vr, 1, &b.f64())
                }
                7 => {
                    let vr = value_reference(&mut b, &table);
                    fmi2SetInteger(c, &vr, 1, &b.i32())
                }
                8 => {
                    let vr = value_reference(&mut b, &table);
                    fmi2SetBoolean(c, &vr, 1, &b.i32())
                }
                9 => {
                    let vr = value_reference(&mut b, &table);
                    let (mut i, mut x) = (0, 0);
                    check(fmi2GetInteger(c, &vr, 1, &mut i));
                    fmi2GetBoolean(c, &vr, 1, &mut x)
                }
                10 | 11 | 12 => {
                    // Mostly continuing steps; sometimes any time.
                    let h = b.f64();
                    let h = if h.is_finite() && h.abs() > MAX_STEP_S { h.signum() * MAX_STEP_S } else { h };
                    let at = if b.u8() < 230 { t } else { b.f64() };
                    let s = fmi2DoStep(c, at, h, fmi2True);
                    if s == fmi2OK || s == fmi2Warning {
                        t = at + h;
                    }
                    s
                }
                13 => {
                    let mut st: fmi2FMUstate = std::ptr::null_mut();
                    let s = fmi2GetFMUstate(c, &mut st);
                    if !st.is_null() {
                        states.push(st);
                    }
                    s
                }
                14 => match states.last() {
                    Some(&st) => fmi2SetFMUstate(c, st),
                    None => fmi2SetFMUstate(c, std::ptr::null_mut()),
                },
                15 => match states.pop() {
                    Some(mut st) => fmi2FreeFMUstate(c, &mut st),
                    None => fmi2FreeFMUstate(c, std::ptr::null_mut()),
                },
                16 => match states.last() {
                    Some(&st) => {
                        let mut n = 0;
                        check(fmi2SerializedFMUstateSize(c, st, &mut n));
                        let cut = if b.u8() < 200 { n } else { n.saturating_sub(b.u8() as usize) };
                        let mut buf = vec![0 as fmi2Byte; cut];
                        check(fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), cut));
                        let mut back: fmi2FMUstate = std::ptr::null_mut();
                        let s = fmi2DeSerializeFMUstate(c, buf.as_ptr(), cut, &mut back);
                        if !back.is_null() {
                            states.push(back);
                        }
                        s
                    }
                    None => fmi2SerializedFMUstateSize(c, std::ptr::null_mut(), std::ptr::null_mut()),
                },
                17 => {
                    let mut r = 0.0;
                    let mut x = 0;
                    check(fmi2GetRealStatus(c, b.i32(), &mut r));
                    fmi2GetBooleanStatus(c, b.i32(), &mut x)
                }
                18 => fmi2SetDebugLogging(c, b.i32(), 0, std::ptr::null()),
                _ => {
                    // A count that does not match the arrays: NULL arrays with a non-zero count.
                    let n = b.u8() as usize;
                    fmi2GetReal(c, std::ptr::null(), n, std::ptr::null_mut())
                }
            }
        };
        check(s);
    }
    for mut st in states {
        check(unsafe { fmi2FreeFMUstate(c, &mut st) });
    }
});
