//! fmi2DeSerializeFMUstate with any bytes (seeded with real serialised states): it must refuse
//! what is not a state of this FMU with fmi2Error, and a state it accepts must be usable (set,
//! read and stepped) without a crash.
#![no_main]

use fmi2_export::fmi2::Status;
use fmi2_export::types::*;
use glider::fmi::*;
use glider_fuzz::{value_references, Host};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let h = Host::new(false);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(h.c, data.as_ptr().cast(), data.len(), &mut st) };
    assert!(Status::from_c(s).is_ok());
    if st.is_null() {
        assert_ne!(s, fmi2OK, "fmi2OK without a state");
        return;
    }
    unsafe {
        let s = fmi2SetFMUstate(h.c, st);
        assert!(Status::from_c(s).is_ok());
        let vrs = value_references();
        let mut out = vec![0.0; vrs.len()];
        // Not every reference is a Real: the FMU refuses those, it must not crash.
        let _ = fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
        let mut t = 0.0;
        let _ = fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t);
        let _ = fmi2DoStep(h.c, t, 1.0, fmi2True);
        assert_eq!(fmi2FreeFMUstate(h.c, &mut st), fmi2OK);
    }
});
