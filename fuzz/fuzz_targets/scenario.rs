//! The runner's scenario loader with any text (see `glider_fuzz::targets::scenario`), in a folder
//! holding a copy of the packed FMU (GLIDER_FMU, or target/fmu/Glider.fmu).
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

fn folder() -> &'static PathBuf {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
        let fmu = std::env::var_os("GLIDER_FMU").map(PathBuf::from).unwrap_or(root.join("target/fmu/Glider.fmu"));
        glider_fuzz::targets::scenario_folder(&fmu)
    })
}

fuzz_target!(|data: &[u8]| glider_fuzz::targets::scenario(data, folder()));
