//! The C types of the FMI 2.0 API, from the project's one crate of FMI definitions.
pub use fmi2::types::*;
