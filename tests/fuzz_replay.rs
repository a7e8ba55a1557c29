//! Every committed fuzz input replayed as a plain test: the seed corpus (`fuzz/corpus/<target>/`)
//! and the earlier findings (`fuzz/regressions/<target>/`) of each fuzz target, through the same
//! target functions the libFuzzer binaries call (`fuzz/src/targets.rs`), without a sanitizer. An
//! input that makes a target panic fails the test with its file named. The coverage-guided
//! fuzzing itself, with AddressSanitizer and LeakSanitizer, is the fuzzing campaign
//! (docs/testing.md). Needs target/fmu/Glider.fmu packed from the current source (the scenario
//! target's FMU; a stale one is refused, tests/packed) or GLIDER_FMU.
#[path = "../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod glider_fuzz;
mod packed;

use glider_fuzz::targets;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The committed inputs of `target`: its seeds, then its regressions, each sorted by name.
fn inputs(target: &str) -> Vec<PathBuf> {
    let mut all = Vec::new();
    for kind in ["corpus", "regressions"] {
        let dir = root().join("fuzz").join(kind).join(target);
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        let mut files: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()).collect();
        files.sort();
        all.extend(files);
    }
    all
}

/// Runs `f` on every committed input of `target`; panics naming each input that panicked.
fn replay(target: &str, f: impl Fn(&[u8]) + std::panic::RefUnwindSafe) {
    let files = inputs(target);
    assert!(!files.is_empty(), "fuzz target {target} has no committed input in fuzz/corpus/{target}");
    let mut failed = Vec::new();
    for p in &files {
        let data = std::fs::read(p).unwrap();
        if let Err(e) = std::panic::catch_unwind(|| f(&data)) {
            let msg = e.downcast_ref::<String>().cloned().or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()));
            failed.push(format!("{}: {}", p.strip_prefix(root()).unwrap_or(p).display(), msg.unwrap_or_default()));
        }
    }
    assert!(
        failed.is_empty(),
        "fuzz target {target}: {} of {} committed inputs fail:\n{}",
        failed.len(),
        files.len(),
        failed.join("\n")
    );
    eprintln!("fuzz target {target}: {} committed inputs replayed", files.len());
}

#[test]
fn every_fuzz_target_has_a_replay_here() {
    let mut on_disk: Vec<String> = std::fs::read_dir(root().join("fuzz/fuzz_targets"))
        .unwrap()
        .map(|e| e.unwrap().path().file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = targets::ALL.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(on_disk, listed, "fuzz/fuzz_targets and targets::ALL (replayed below) differ");
}

#[test]
fn fmi_calls_inputs_replay() {
    replay("fmi_calls", targets::fmi_calls);
}

#[test]
fn fmu_state_inputs_replay() {
    replay("fmu_state", targets::fmu_state);
}

#[test]
fn model_description_inputs_replay() {
    replay("model_description", targets::model_description);
}

#[test]
fn fmu_archive_inputs_replay() {
    replay("fmu_archive", targets::fmu_archive);
}

#[test]
fn scenario_inputs_replay() {
    let fmu = packed::glider_fmu();
    let folder = targets::scenario_folder(&fmu);
    replay("scenario", |d| targets::scenario(d, &folder));
    let _ = std::fs::remove_dir_all(&folder);
}

#[test]
fn ssp_inputs_replay() {
    replay("ssp", targets::ssp);
}
