//! Underwater glider plant model (three-dimensional, the vertical plane its exact special case),
//! the reference simulation. The `glider` crate
//! exports it as the FMI 2.0 Co-Simulation FMU `Glider`; this crate has no exported symbols, so
//! that other FMUs (the `Autopilot`) link the same model.
//!
//! - [`model`]: the instance API ([`model::Glider`], inputs/outputs, errors);
//! - [`config`]: the configuration ([`config::Config`]) by subsystem, each validated and built in
//!   its own file, the checks across subsystems in one place ([`config::cross::check`]);
//! - [`physics`]: one module per physical concept (sea water, hull, hydrodynamics, engines,
//!   currents, dynamics, trim, energy, shifter);
//! - [`vehicles`]: presets; [`autopilot`]: CGSM/HGSM/external; [`pitch_control`]: the pitch
//!   PID designed per vehicle from the linearised plant; [`solver`]: RK4;
//! - [`envelope`]: the flight envelope every solver step is checked against.

pub mod autopilot;
pub mod config;
pub mod envelope;
pub mod fmi;
pub mod heading_control;
pub mod model;
pub mod navigation;
pub mod physics;
pub mod pitch_control;
pub mod route_text;
pub mod solver;
pub mod variables;
pub mod vehicles;
