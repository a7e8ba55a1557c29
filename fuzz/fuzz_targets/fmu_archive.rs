//! The runner's FMU archive opener with any bytes (see `glider_fuzz::targets::fmu_archive`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| glider_fuzz::targets::fmu_archive(data));
