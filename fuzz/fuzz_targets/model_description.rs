//! The runner's modelDescription.xml parser with any text: a description or a clear error,
//! never a panic.
#![no_main]

use fmu_runner::fmu::ModelDescription;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = ModelDescription::parse(text, Path::new("fuzz/modelDescription.xml"));
    }
});
