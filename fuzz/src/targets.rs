//! The bodies of the fuzz targets, one function each, shared by the libFuzzer binaries
//! (`fuzz_targets/`, built by `cargo fuzz` with AddressSanitizer in the fuzzing campaign) and by the
//! plain `cargo test` replay of every committed seed and regression input (`tests/fuzz_replay.rs`
//! at the repository root, in the test command). A function returns normally for any input; a
//! panic is a finding.

use super::{value_reference, value_references, Bytes, Host};
use fmi2_export::fmi2::Status;
use fmi2_export::types::*;
use glider::fmi::*;
use std::path::Path;

/// The longest step `fmi_calls` asks for, s: the FMU integrates every step it accepts, so a host
/// asking for 10⁹ s would only measure patience. Non-finite, zero and negative steps pass as they are.
const MAX_STEP_S: f64 = 600.0;
/// The most calls `fmi_calls` makes of one input.
const MAX_CALLS: usize = 64;

/// The names of the targets, as `fuzz_targets/<name>.rs`, `fuzz/corpus/<name>/` and
/// `fuzz/regressions/<name>/` spell them.
pub const ALL: [&str; 6] = ["fmi_calls", "fmu_state", "model_description", "fmu_archive", "scenario", "ssp"];

fn check(s: fmi2Status) {
    assert!(Status::from_c(s).is_ok(), "a status outside the standard's six: {s:?}");
}

/// The glider FMU's C ABI driven by a byte string read as a sequence of fmi2 calls with their
/// arguments: calls in any state, unknown value references, NaN/inf values, counts that do not
/// match, any step size and time, FMU states taken, set, serialised and freed. The FMU must never
/// crash, hang or return a status outside the standard's six; a refused call logs why.
pub fn fmi_calls(data: &[u8]) {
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
                10..=12 => {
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
}

/// fmi2DeSerializeFMUstate with any bytes (seeded with real serialised states): it must refuse
/// what is not a state of this FMU with fmi2Error, and a state it accepts must be usable (set,
/// read and stepped) without a crash.
pub fn fmu_state(data: &[u8]) {
    let h = Host::new(false);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(h.c, data.as_ptr().cast(), data.len(), &mut st) };
    assert!(Status::from_c(s).is_ok());
    if st.is_null() {
        assert_ne!(s, fmi2OK, "fmi2OK without a state");
        return;
    }
    unsafe {
        let s = fmi2SetFMUstate(h.c, st);
        assert!(Status::from_c(s).is_ok());
        let vrs = value_references();
        let mut out = vec![0.0; vrs.len()];
        // Not every reference is a Real: the FMU refuses those, it must not crash.
        let _ = fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
        let mut t = 0.0;
        let _ = fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t);
        let _ = fmi2DoStep(h.c, t, 1.0, fmi2True);
        assert_eq!(fmi2FreeFMUstate(h.c, &mut st), fmi2OK);
    }
}

/// The runner's modelDescription.xml parser with any text: a description or a clear error,
/// never a panic.
pub fn model_description(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = fmu_runner::fmu::ModelDescription::parse(text, Path::new("fuzz/modelDescription.xml"));
    }
}

/// The runner's FMU archive opener with any bytes as the .fmu file: unpacked within the limits
/// (no path outside the folder, no symlink, bounded size and entry count) or refused with an
/// error, never a panic.
pub fn fmu_archive(data: &[u8]) {
    use fmu_runner::fmu::{extract, ArchiveLimits};
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("in.fmu");
    std::fs::write(&fmu, data).unwrap();
    let dest = dir.path().join("out");
    std::fs::create_dir(&dest).unwrap();
    let limits = ArchiveLimits { max_total_bytes: 1 << 24, max_entries: 256, ..ArchiveLimits::default() };
    if extract(&fmu, &dest, limits).is_ok() {
        // Nothing may have been written outside `dest` (the only other entry is the input).
        let mut names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        names.sort();
        assert_eq!(names, ["in.fmu", "out"]);
    }
}

/// The runner's scenario loader (YAML and its validation against a real FMU's model
/// description) with any text: a plan or an error naming the line, never a panic. `folder` holds
/// `glider.fmu`, a copy of the packed FMU, so that scenarios can name it.
pub fn scenario(data: &[u8], folder: &Path) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = fmu_runner::scenario::Plan::from_yaml_str(text, &folder.join("scenario.yaml"));
    }
}

/// A folder holding `glider.fmu`, a copy of `fmu` (the packed Glider.fmu), for [`scenario`].
pub fn scenario_folder(fmu: &Path) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("glider-fuzz-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    std::fs::copy(fmu, d.join("glider.fmu")).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    d
}

/// The runner's SSP readers with any text: `SystemStructure.ssd` (its `.ssv` bindings answered
/// by the same text) and an `.ssv` parameter set give a system or a clear error, never a panic.
pub fn ssp(data: &[u8]) {
    use fmu_runner::system::ssp::{parse_ssd, parse_ssv};
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_ssd(text, &mut |_| Ok(Some(text.to_string())));
        let _ = parse_ssv(text);
    }
}
