//! Compiles the C shim that formats the C-variadic FMI logger callback (src/host_logger.c).
fn main() {
    println!("cargo:rerun-if-changed=src/host_logger.c");
    cc::Build::new().file("src/host_logger.c").warnings(true).compile("fmi2_host_logger");
}
