//! The runner's FMU archive opener with any bytes as the .fmu file: unpacked within the limits
//! (no path outside the folder, no symlink, bounded size and entry count) or refused with an
//! error, never a panic.
#![no_main]

use fmu_runner::fmu::{extract, ArchiveLimits};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("in.fmu");
    std::fs::write(&fmu, data).unwrap();
    let dest = dir.path().join("out");
    std::fs::create_dir(&dest).unwrap();
    let limits = ArchiveLimits { max_total_bytes: 1 << 24, max_entries: 256, ..ArchiveLimits::default() };
    if extract(&fmu, &dest, limits).is_ok() {
        // Nothing may have been written outside `dest` (the only other entry is the input).
        let mut names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        names.sort();
        assert_eq!(names, ["in.fmu", "out"]);
    }
});
