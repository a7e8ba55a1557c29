//! The runner's SSP readers with any text (see `glider_fuzz::targets::ssp`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| glider_fuzz::targets::ssp(data));
