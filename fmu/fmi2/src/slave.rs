//! What a model implements to be exported.

use crate::model::Model;
use std::path::PathBuf;

/// What `fmi2Instantiate` passes on to the model.
#[derive(Debug, Clone)]
pub struct InstantiateContext {
    pub instance_name: String,
    /// The FMU's `resources/` directory, from `fmuResourceLocation` (a `file://` URI).
    pub resource_dir: Option<PathBuf>,
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    Continue,
    /// The model has finished (e.g. its mission) at the end of this step: fmi2Discard, state
    /// stepFailed, fmi2GetBooleanStatus(fmi2Terminated) is true and fmi2LastSuccessfulTime is t + h.
    Finished(String),
    /// The step completed but something is worth a warning (fmi2Warning with this message).
    Warning(String),
}

/// Why a step failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The slave is still at the last communication point (it changed nothing): fmi2Discard,
    /// state stepFailed, fmi2LastSuccessfulTime = that point.
    Discard(String),
    /// The slave's state is no longer usable: fmi2Error, state error (the host may
    /// fmi2SetFMUstate to an earlier state or fmi2Reset).
    Error(String),
}

/// A co-simulation slave. `Clone` is the FMU state (fmi2GetFMUstate); `save_state`/`restore_state`
/// carry the part of it the variable table does not (the plant's internal state).
pub trait Fmi2Slave: Clone + Send + Sized + 'static {
    /// Where the variable table lives: a `static` [`ModelCell`](crate::ModelCell) of the slave's
    /// own (released when the binary is unloaded).
    fn model_cell() -> &'static crate::ModelCell<Self>;
    /// Builds the variable table (once per load of the binary).
    fn build_model() -> Model<Self>;
    /// The variable table; immutable once built.
    fn model() -> &'static Model<Self> {
        Self::model_cell().get_or_init(Self::build_model)
    }
    /// A new slave holding the start values.
    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String>;
    /// In initialization mode, after the host set values and before it reads any: recompute what
    /// the getters report (initial outputs, calculated parameters).
    fn refresh(&mut self, start_time_s: f64) -> Result<(), String>;
    /// fmi2ExitInitializationMode: build the plant from the parameters.
    fn exit_initialization(&mut self, start_time_s: f64) -> Result<(), String>;
    /// Integrate exactly `h_s` from `t_s`. The layer takes no copy before the step (that would
    /// cost a clone per step): a slave returns `StepError::Discard` only if it changed nothing.
    fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<StepOutcome, StepError>;
    /// The longest communication step `h` fmi2DoStep accepts now, s: the layer refuses a longer
    /// one (fmi2Error, the step and this limit logged) before the slave sees it. A slave whose
    /// step costs work in proportion to `h` bounds it here; the default is no bound.
    fn max_step_s(&self) -> f64 {
        f64::INFINITY
    }
    /// The plant's internal state as bytes (pointer-free, versioned by the implementor).
    fn save_state(&self) -> Vec<u8>;
    /// Restores `save_state` bytes; host-set variables have already been restored.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String>;
    /// The host set the variable `vr` of type `t` (fmi2SetXXX, after its setter ran): a slave
    /// that derives values from others (a preset) can keep what the host chose explicitly.
    fn host_set(&mut self, _t: crate::model::BaseType, _vr: u32) {}
}
