//! Where a case's samples go, apart from running it (as fmpy's Recorder and libcosim's
//! observers): the execution ([`super::case::execute`]) tells a [`Recorder`] the case before
//! the first sample, every communication point, and the outcome at the end. The execution itself
//! checks the samples for NaN and reduces the metrics, so every recorder, none included, gives
//! the same metrics and the same summary row.
//!
//! Recorders: [`super::mcap_out::McapRecorder`] (one MCAP file per case, every n-th sample or
//! none: `log_samples: false` keeps the case and result records only), and [`NoRecorder`]
//! (metrics only: the optimiser's evaluations).
use crate::fmu::VarType;
use crate::scenario::{Case, Plan, VarRef};

/// Values of the recorded variables at one point, by type, in `Plan::recorded` order.
#[derive(Debug, Clone, Default)]
pub struct Sample {
    pub reals: Vec<f64>,
    pub ints: Vec<i32>,
    pub bools: Vec<bool>,
    pub strings: Vec<String>,
}

/// Where each recorded variable sits in a [`Sample`].
#[derive(Debug, Clone, Copy)]
pub enum Slot {
    Real(usize),
    Int(usize),
    Bool(usize),
    Str(usize),
}

/// Slots for `recorded`, and the counts per type.
pub fn slots(recorded: &[VarRef]) -> (Vec<Slot>, [usize; 4]) {
    let mut n = [0usize; 4];
    let s = recorded
        .iter()
        .map(|r| {
            let (k, f): (usize, fn(usize) -> Slot) = match r.var_type {
                VarType::Real => (0, Slot::Real),
                VarType::Integer | VarType::Enumeration => (1, Slot::Int),
                VarType::Boolean => (2, Slot::Bool),
                VarType::String => (3, Slot::Str),
            };
            n[k] += 1;
            f(n[k] - 1)
        })
        .collect();
    (s, n)
}

/// One communication point of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Simulated time, s.
    pub time: f64,
    /// Steps done (0: the initial point).
    pub step: u64,
    /// The first or the last point of the run: kept by a recorder that thins the samples out.
    pub edge: bool,
}

/// How a run ended, as a recorder is told once at its end.
#[derive(Debug, Clone, Copy)]
pub struct Outcome<'a> {
    /// `passed`, `passed (terminated by the FMU)` or `failed: <why>`.
    pub status: &'a str,
    /// Last simulated time reached, s.
    pub final_time_s: f64,
    pub steps: u64,
    /// (column, value) in `Plan::metrics` order, as reached (a failed run's too).
    pub metrics: &'a [(String, f64)],
}

/// A recorder could not keep what it was given.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{message}")]
pub struct RecordError {
    pub message: String,
    /// The storage is full or read-only ([`storage_full`]): no later case can be kept either.
    pub storage_full: bool,
}

impl RecordError {
    pub fn new(message: impl Into<String>) -> Self {
        Self { message: message.into(), storage_full: false }
    }
    /// `e`, told with `context` (a path) in front.
    pub fn io(context: impl std::fmt::Display, e: &std::io::Error) -> Self {
        Self { message: format!("{context}: {e}"), storage_full: storage_full(e) }
    }
    /// The same error, told as one of the file `path`.
    pub fn at(self, path: &std::path::Path) -> Self {
        Self { message: format!("{}: {}", path.display(), self.message), ..self }
    }
}

/// True for the errors of a storage that takes no more data: no space left (ENOSPC), a quota
/// reached (EDQUOT), a file system mounted read-only (EROFS).
pub fn storage_full(e: &std::io::Error) -> bool {
    matches!(e.raw_os_error(), Some(libc::ENOSPC | libc::EDQUOT | libc::EROFS))
}

impl From<mcap::McapError> for RecordError {
    fn from(e: mcap::McapError) -> Self {
        match &e {
            // The operating system's words ("No space left on device"), not the wrapper's.
            mcap::McapError::Io(io) => Self { message: io.to_string(), storage_full: storage_full(io) },
            _ => Self { message: e.to_string(), storage_full: false },
        }
    }
}
impl From<std::io::Error> for RecordError {
    fn from(e: std::io::Error) -> Self {
        Self { message: e.to_string(), storage_full: storage_full(&e) }
    }
}

/// Told about one run of a case, in this order: [`start`](Self::start) once (after the FMU is
/// instantiated), [`sample`](Self::sample) at every communication point (NaN-free), then
/// [`finish`](Self::finish) once if `start` succeeded and the run was not cancelled (a cancelled
/// recording is abandoned). The recording is complete only when `finish` returned `Ok` and no
/// `sample` failed. An error fails the run; one from `start` or `sample` also stops it.
pub trait Recorder {
    /// The case about to run: its plan (the recorded variables) and the FMU's model identifier.
    fn start(&mut self, _plan: &Plan, _case: &Case, _model_identifier: &str) -> Result<(), RecordError> {
        Ok(())
    }
    /// The values of `Plan::recorded` at `at`.
    fn sample(&mut self, at: Point, values: &Sample) -> Result<(), RecordError>;
    /// How the run ended (also after a failure of the FMU: what it reached).
    fn finish(&mut self, _outcome: &Outcome) -> Result<(), RecordError> {
        Ok(())
    }
}

/// Records nothing: a run gives its summary row and metrics only.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRecorder;

impl Recorder for NoRecorder {
    fn sample(&mut self, _at: Point, _values: &Sample) -> Result<(), RecordError> {
        Ok(())
    }
}
