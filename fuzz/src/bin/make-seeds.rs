//! Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/ (committed):
//! call sequences that fly the glider, real serialised FMU states, the project's model
//! descriptions, FMU archives and scenarios. Run from the repository root after packing the FMU:
//!   cargo +nightly run --manifest-path fuzz/Cargo.toml --bin make-seeds
use fmi2_export::types::*;
use glider::fmi::*;
use glider_fuzz::Host;
use std::fs;
use std::path::{Path, PathBuf};

fn put(target: &str, name: &str, bytes: &[u8]) {
    let d = Path::new("fuzz/corpus").join(target);
    fs::create_dir_all(&d).unwrap();
    fs::write(d.join(name), bytes).unwrap();
}

fn op(out: &mut Vec<u8>, code: u8, args: &[&[u8]]) {
    out.push(code);
    for a in args {
        out.extend_from_slice(a);
    }
}

/// setup, enter, exit, then `steps` continuing steps of `h` s, each as (op, h, continue flag).
fn flight(h: f64, steps: usize, extra: &[u8]) -> Vec<u8> {
    let mut s = vec![0u8]; // logging off
    op(
        &mut s,
        0,
        &[&0i32.to_le_bytes(), &0f64.to_le_bytes(), &0f64.to_le_bytes(), &0i32.to_le_bytes(), &0f64.to_le_bytes()],
    );
    op(&mut s, 1, &[]);
    op(&mut s, 2, &[]);
    for _ in 0..steps {
        op(&mut s, 10, &[&h.to_le_bytes(), &[0u8]]);
    }
    s.extend_from_slice(extra);
    s
}

fn serialized_states() -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    for steps in [0usize, 30] {
        let h = Host::new(false);
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
            for k in 0..steps {
                assert_eq!(fmi2DoStep(h.c, k as f64 * 10.0, 10.0, fmi2True), fmi2OK);
            }
            let mut st: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(h.c, &mut st), fmi2OK);
            let mut n = 0;
            assert_eq!(fmi2SerializedFMUstateSize(h.c, st, &mut n), fmi2OK);
            let mut buf = vec![0 as fmi2Byte; n];
            assert_eq!(fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(h.c, &mut st), fmi2OK);
            out.push(buf.iter().map(|&b| b as u8).collect());
        }
    }
    out
}

fn main() {
    // fmi_calls: a flight; a flight with states taken, serialised and restored; misuse.
    put("fmi_calls", "flight", &flight(5.0, 40, &[]));
    put("fmi_calls", "states", &flight(2.0, 5, &[13, 16, 200, 14, 15, 3, 4]));
    put("fmi_calls", "misuse", &[1, 10, 0, 0, 0, 0, 0, 0, 0xf8, 0x7f, 0, 2, 5, 3, 0, 0, 0, 0, 19, 9]);
    for (k, s) in serialized_states().iter().enumerate() {
        put("fmu_state", &format!("state-{k}"), s);
    }
    let root = PathBuf::from(".");
    put("model_description", "glider.xml", &fs::read(root.join("modelDescription.xml")).unwrap());
    for f in fs::read_dir("target/runner-check/fixtures").into_iter().flatten().flatten() {
        let p = f.path();
        if p.extension().is_some_and(|e| e == "fmu") {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let bytes = fs::read(&p).unwrap();
            if bytes.len() < 64 * 1024 {
                // .zip: *.fmu files are build outputs the repository ignores.
                put("fmu_archive", &name.replace(".fmu", ".zip"), &bytes);
            }
        }
    }
    for f in fs::read_dir("scenarios").unwrap().flatten() {
        let p = f.path();
        if p.extension().is_some_and(|e| e == "yaml") {
            let text = fs::read_to_string(&p).unwrap().replace("../target/fmu/Glider.fmu", "glider.fmu");
            put("scenario", &p.file_name().unwrap().to_string_lossy(), text.as_bytes());
        }
    }
}
