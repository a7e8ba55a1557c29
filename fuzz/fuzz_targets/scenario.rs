//! The runner's scenario loader (YAML and its validation against a real FMU's model
//! description) with any text: a plan or an error naming the line, never a panic.
#![no_main]

use fmu_runner::scenario::Plan;
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The folder of the fuzzed scenario: it holds `glider.fmu`, a copy of the packed FMU
/// (GLIDER_FMU, or target/fmu/Glider.fmu), so scenarios can name it.
fn folder() -> &'static PathBuf {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
        let fmu = std::env::var_os("GLIDER_FMU").map(PathBuf::from).unwrap_or(root.join("target/fmu/Glider.fmu"));
        let d = std::env::temp_dir().join(format!("glider-fuzz-scenario-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::copy(&fmu, d.join("glider.fmu")).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
        d
    })
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = Plan::from_yaml_str(text, &folder().join("scenario.yaml"));
    }
});
