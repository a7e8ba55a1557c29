//! Running a plan: one case ([`case`]), the MCAP output ([`mcap_out`]), the summary table
//! ([`summary`]), the parallel batch ([`executor`]) and the study folder and its merge ([`merge`]).
pub mod case;
pub mod executor;
pub mod mcap_out;
pub mod merge;
pub mod summary;
pub mod temps;

pub use case::{CaseResult, CaseStatus};
pub use executor::{run_plan, BatchReport, Observer, Quiet, RunError, RunOptions};
pub use merge::{merge, MergeReport, StudyError, StudyId};
