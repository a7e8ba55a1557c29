//! The glider FMU's C ABI driven by a sequence of fmi2 calls (see `glider_fuzz::targets::fmi_calls`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| glider_fuzz::targets::fmi_calls(data));
