//! The `fmi2-c-header` binary prints exactly `fmi2::c_header()`.
#[test]
fn the_binary_prints_the_header() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fmi2-c-header")).output().unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8(out.stdout).unwrap(), fmi2::c_header());
}
