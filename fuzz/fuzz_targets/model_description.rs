//! The runner's modelDescription.xml parser with any text (see `glider_fuzz::targets::model_description`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| glider_fuzz::targets::model_description(data));
