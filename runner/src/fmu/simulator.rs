//! The calls a case makes on what it simulates: one FMU instance ([`Instance`]) or a system of
//! instances (`crate::system::master::Master`), through the same value references and the same
//! FMI 2.0 Co-Simulation calling sequence.
use super::instance::{FmiError, Instance, ValueRef};

/// An FMI 2.0 Co-Simulation slave as a case drives it.
pub trait Simulator {
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError>;
    fn enter_initialization_mode(&mut self) -> Result<(), FmiError>;
    fn exit_initialization_mode(&mut self) -> Result<(), FmiError>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError>;
    /// Whether the slave asked to end the simulation (after a `Discard` from [`Self::do_step`]).
    fn terminated(&mut self) -> Result<bool, FmiError>;
    fn last_successful_time(&mut self) -> Result<f64, FmiError>;
    fn terminate(&mut self) -> Result<(), FmiError>;
    /// The log lines written since the last call.
    fn take_log(&mut self) -> Vec<String>;
    fn get_real(&mut self, vr: &[ValueRef], out: &mut [f64]) -> Result<(), FmiError>;
    fn get_integer(&mut self, vr: &[ValueRef], out: &mut [i32]) -> Result<(), FmiError>;
    fn get_boolean(&mut self, vr: &[ValueRef], out: &mut [bool]) -> Result<(), FmiError>;
    fn get_string(&mut self, vr: &[ValueRef], out: &mut [String]) -> Result<(), FmiError>;
    fn set_real(&mut self, vr: &[ValueRef], v: &[f64]) -> Result<(), FmiError>;
    fn set_integer(&mut self, vr: &[ValueRef], v: &[i32]) -> Result<(), FmiError>;
    fn set_boolean(&mut self, vr: &[ValueRef], v: &[bool]) -> Result<(), FmiError>;
    fn set_string(&mut self, vr: &[ValueRef], v: &[String]) -> Result<(), FmiError>;
}

impl Simulator for Instance {
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        Instance::setup_experiment(self, tolerance, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        Instance::exit_initialization_mode(self)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        Instance::do_step(self, t, h)
    }
    fn terminated(&mut self) -> Result<bool, FmiError> {
        Instance::terminated(self)
    }
    fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        Instance::last_successful_time(self)
    }
    fn terminate(&mut self) -> Result<(), FmiError> {
        Instance::terminate(self)
    }
    fn take_log(&mut self) -> Vec<String> {
        Instance::take_log(self)
    }
    fn get_real(&mut self, vr: &[ValueRef], out: &mut [f64]) -> Result<(), FmiError> {
        Instance::get_real(self, vr, out)
    }
    fn get_integer(&mut self, vr: &[ValueRef], out: &mut [i32]) -> Result<(), FmiError> {
        Instance::get_integer(self, vr, out)
    }
    fn get_boolean(&mut self, vr: &[ValueRef], out: &mut [bool]) -> Result<(), FmiError> {
        Instance::get_boolean(self, vr, out)
    }
    fn get_string(&mut self, vr: &[ValueRef], out: &mut [String]) -> Result<(), FmiError> {
        Instance::get_string(self, vr, out)
    }
    fn set_real(&mut self, vr: &[ValueRef], v: &[f64]) -> Result<(), FmiError> {
        Instance::set_real(self, vr, v)
    }
    fn set_integer(&mut self, vr: &[ValueRef], v: &[i32]) -> Result<(), FmiError> {
        Instance::set_integer(self, vr, v)
    }
    fn set_boolean(&mut self, vr: &[ValueRef], v: &[bool]) -> Result<(), FmiError> {
        Instance::set_boolean(self, vr, v)
    }
    fn set_string(&mut self, vr: &[ValueRef], v: &[String]) -> Result<(), FmiError> {
        Instance::set_string(self, vr, v)
    }
}
