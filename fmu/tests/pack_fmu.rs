//! `pack-fmu` writes under a temporary name and removes it when a later step fails: a failed
//! pack leaves neither a half-written FMU nor its `.fmu.partial`.
use std::path::{Path, PathBuf};
use std::process::Command;

/// The cdylib cargo built beside this test (in `deps/`, or uplifted next to the binaries).
fn cdylib() -> PathBuf {
    let bins = Path::new(env!("CARGO_BIN_EXE_pack-fmu")).parent().unwrap().to_path_buf();
    [bins.join("deps/libglider.so"), bins.join("libglider.so")]
        .into_iter()
        .find(|p| p.is_file())
        .expect("cargo builds libglider.so with the tests")
}

#[test]
fn a_failed_rename_leaves_no_partial_file() {
    let dir = std::env::temp_dir().join(format!("pack-fmu-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // The output name is taken by a non-empty folder: the zip is written, the rename fails.
    let out = dir.join("Glider.fmu");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("keep"), "x").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_pack-fmu")).arg(&out).env("GLIDER_CDYLIB", cdylib()).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(err.contains("renaming"), "{err}");
    assert!(!dir.join("Glider.fmu.partial").exists(), "the temporary file was left behind");
    assert!(out.join("keep").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}
