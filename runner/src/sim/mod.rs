//! Running a plan: one case ([`case`]: its execution, and the batch path writing its files), where
//! its samples go ([`record`]), the MCAP output ([`mcap_out`]), the summary table ([`summary`]),
//! the parallel batch ([`executor`]), cases in child processes ([`isolate`]) and the study
//! folder and its merge ([`merge`]).
pub mod case;
pub mod claim;
pub mod executor;
pub mod foxglove;
pub mod isolate;
pub mod mcap_out;
pub mod merge;
pub mod record;
pub mod summary;
pub mod temps;

pub use case::{execute, CaseResult, CaseStatus, Execution};
pub use executor::{run_plan, BatchReport, Counts, Observer, Quiet, RunError, RunOptions};
pub use isolate::{Isolation, WorkerCommand};
pub use mcap_out::McapRecorder;
pub use merge::{merge, MergeReport, StudyError, StudyId};
pub use record::{NoRecorder, Outcome, Point, RecordError, Recorder, Sample};
