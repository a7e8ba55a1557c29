//! The glider FMU's state deserialiser with any bytes (see `glider_fuzz::targets::fmu_state`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| glider_fuzz::targets::fmu_state(data));
