//! `fmu_runner`: a generic FMI 2.0 Co-Simulation batch runner.
//!
//! A YAML scenario ([`scenario`]) names an FMU, a time grid, parameters, a matrix of cases,
//! timed events, input tables and metrics. It is checked against the FMU's model description
//! and expanded into a [`scenario::Plan`] with stable case ids; [`sim::run_plan`] runs the cases
//! in parallel (one FMU instance each) and writes one MCAP file per case plus a summary table.
//! [`optimize`] searches continuous parameters of each case for the best value of a metric.
//! Nothing here knows which model the FMU carries.
pub mod export;
pub mod fmu;
pub mod optimize;
pub mod scenario;
pub mod shard;
pub mod sim;
pub mod system;
