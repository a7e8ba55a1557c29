//! The runner's SSP readers with any text: `SystemStructure.ssd` (its `.ssv` bindings answered
//! by the same text) and an `.ssv` parameter set give a system or a clear error, never a panic.
#![no_main]

use fmu_runner::system::ssp::{parse_ssd, parse_ssv};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_ssd(text, &mut |_| Ok(Some(text.to_string())));
        let _ = parse_ssv(text);
    }
});
