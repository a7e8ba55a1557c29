//! FMI 2.0 definitions, written once for every part of this project that speaks the standard:
//! the export layer that makes the glider an FMU, the runner that imports any FMU, the tests,
//! the benches and the C test fixtures (whose header is generated from here, see [`c_header`]).
//!
//! - [`types`]: the C types, the status and the function types of `fmi2FunctionTypes.h`;
//! - [`Status`]: the checked Rust view of a status;
//! - [`Causality`], [`Variability`], [`Initial`], [`MachineState`] and [`SetAttributes::settable_in`],
//!   the rule of FMI 2.0 §4.2.4 saying when a variable may be set;
//! - [`host`]: a host-side logger callback that records what an instance logs;
//! - [`fnv1a64`]: the stable hash behind GUIDs, checksums and case ids.

pub mod attributes;
pub mod host;
pub mod status;
pub mod types;

pub use attributes::{default_initial, Causality, Initial, MachineState, SetAttributes, UnknownAttribute, Variability};
pub use status::Status;

/// The FNV-1a offset basis, the usual seed.
pub const FNV_OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// 64-bit FNV-1a from `seed`: stable across platforms, builds and Rust versions.
pub fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// The C header the test fixtures compile against: the subset of `fmi2TypesPlatform.h` and
/// `fmi2FunctionTypes.h` they use, generated from [`types`] so that the definitions exist once.
/// The committed copy (tests/fixtures/fmi2_min.h) is checked against it by a test.
pub fn c_header() -> String {
    use types::*;
    let statuses = Status::ALL.map(|s| format!("fmi2{}", s.name())).join(", ");
    format!(
        r#"/* Generated from the fmi2 crate (fmi2::c_header): minimal FMI 2.0 declarations for the test
 * fixtures. Do not edit; regenerate with `cargo run -p fmi2 --bin fmi2-c-header`. */
#ifndef FMI2_MIN_H
#define FMI2_MIN_H
#include <stddef.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
#define fmi2True {fmi2True}
#define fmi2False {fmi2False}

typedef enum {{ {statuses} }} fmi2Status;
typedef enum {{ fmi2ModelExchange = {fmi2ModelExchange}, fmi2CoSimulation = {fmi2CoSimulation} }} fmi2Type;
typedef enum {{ fmi2DoStepStatus = {fmi2DoStepStatus}, fmi2PendingStatus = {fmi2PendingStatus}, fmi2LastSuccessfulTime = {fmi2LastSuccessfulTime}, fmi2Terminated = {fmi2Terminated} }} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {{
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
}} fmi2CallbackFunctions;

#define FMI2_EXPORT __attribute__((visibility("default")))
#endif
"#
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_matches_the_published_test_vectors() {
        // Test vectors of the FNV reference (Fowler, Noll, Vo): "" and "a", "foobar".
        assert_eq!(fnv1a64(FNV_OFFSET_BASIS, b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(FNV_OFFSET_BASIS, b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64(FNV_OFFSET_BASIS, b"foobar"), 0x85944171f73967e8);
    }

    #[test]
    fn the_committed_fixture_header_is_the_generated_one() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/fmi2_min.h");
        let committed = std::fs::read_to_string(path).expect("tests/fixtures/fmi2_min.h");
        assert!(
            committed == c_header(),
            "tests/fixtures/fmi2_min.h differs from fmi2::c_header(); regenerate it with \
             `cargo run -p fmi2 --bin fmi2-c-header > tests/fixtures/fmi2_min.h`"
        );
    }
}
