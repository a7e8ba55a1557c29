//! Runs the cases of a plan on a rayon pool, one FMU instance per case. Results come back in
//! plan order whatever the thread count; a failed case is a result, not an error of the batch.
//!
//! Before anything is written the output folder is checked against the plan (`plan.json`,
//! [`super::merge`]). A whole run then writes `summary.csv` and `timing.csv` of every case of the
//! plan that has a row in the folder; a shard (`RunOptions::shard`) writes only its own case files
//! and `timing-<i>of<N>.csv`, never `summary.csv` (that is `fmu-runner merge`'s job), so no two
//! shards ever write the same file (plan.json aside: same bytes, atomic).
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::case::{run_case, CaseResult, CaseStatus};
use super::claim::{clear_left, describe, try_claim, wait_bound, Claim, Try};
use super::isolate::{Isolation, WorkerError, Workers};
use super::merge::{claim_folder, StudyError};
use super::summary::{case_row, write_summary, write_timing, TIMING};
use super::temps::OwnerLock;
use crate::fmu::LoadError;
use crate::scenario::{Case, Plan};
use crate::shard::Shard;

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("output folder {path}: {source}")]
    Output { path: PathBuf, source: std::io::Error },
    #[error(transparent)]
    Study(#[from] StudyError),
    #[error("cannot start {threads} worker threads: {message}")]
    Pool { threads: usize, message: String },
    #[error(transparent)]
    Worker(#[from] WorkerError),
    #[error("output folder {path}: {error} (case {case}); the batch stopped: {kept} case(s) of this run are complete and kept, no summary.csv was written; make room and run again to go on from there")]
    OutputFull { path: PathBuf, case: String, error: String, kept: usize },
    #[error("{scenario}: memory_limit_mb needs the cases in processes of their own (--isolation process); a run in the runner's own process cannot limit a case's memory")]
    MemoryLimitInProcess { scenario: PathBuf },
}

impl RunError {
    /// 2 for a scenario this run cannot honour, 3 for an FMU that cannot be loaded, 4 for the
    /// output folder, 5 for case workers that cannot start.
    pub fn exit_code(&self) -> i32 {
        match self {
            RunError::MemoryLimitInProcess { .. } => 2,
            RunError::Load(_) => 3,
            RunError::Worker(_) => 5,
            _ => 4,
        }
    }
}

pub struct RunOptions<'a> {
    pub out_dir: PathBuf,
    /// Worker threads (0: rayon's default, one per core).
    pub threads: usize,
    /// Keep the results of cases already complete from an earlier run of the same plan.
    pub resume: bool,
    /// Set (e.g. by Ctrl-C) to stop: running cases are abandoned, no new one starts.
    pub cancel: Option<&'a AtomicBool>,
    /// Only these case indices; `None`: every case (of the shard).
    pub only: Option<Vec<usize>>,
    /// Run as this shard of the study: its cases only (intersected with `only`), its own files
    /// only (`timing-<i>of<N>.csv`, no `summary.csv`).
    pub shard: Option<Shard>,
    /// Where cases run: on this process's threads (the default of the library), or each in a
    /// case worker process ([`super::isolate`]).
    pub isolation: Isolation,
    /// Keep every passed case's row in the report (the default). False keeps only the cases
    /// that did not pass, and counts: the runner's memory then does not grow with the study's
    /// size beyond its plan (the command line's choice; the rows are in the output folder).
    pub keep_passed: bool,
}

impl<'a> RunOptions<'a> {
    pub fn new(out_dir: impl Into<PathBuf>) -> Self {
        Self {
            out_dir: out_dir.into(),
            threads: 0,
            resume: true,
            cancel: None,
            only: None,
            shard: None,
            isolation: Isolation::InProcess,
            keep_passed: true,
        }
    }
}

/// Told about the batch as it goes (progress bars, logs). Called from worker threads.
pub trait Observer: Sync {
    fn started(&self, _total: usize, _reused: usize) {}
    fn case_done(&self, _result: &CaseResult) {}
}

/// An observer that does nothing.
pub struct Quiet;
impl Observer for Quiet {}

#[derive(Debug)]
pub struct BatchReport {
    /// One per selected case, in plan order (cancelled cases included, marked so); with
    /// `RunOptions::keep_passed` false, only the cases that did not pass.
    pub results: Vec<CaseResult>,
    /// Every selected case, counted by how it ended.
    pub counts: Counts,
    pub interrupted: bool,
}

impl BatchReport {
    pub fn all_passed(&self) -> bool {
        !self.interrupted && self.counts.passed == self.counts.total()
    }
    pub fn count(&self, s: CaseStatus) -> usize {
        match s {
            CaseStatus::Passed => self.counts.passed,
            CaseStatus::Failed => self.counts.failed,
            CaseStatus::Cancelled => self.counts.cancelled,
        }
    }
}

/// An earlier passed result of this case under the same plan, if its files are complete.
pub fn previous_result(plan: &Plan, case: &Case, out: &Path) -> Option<CaseResult> {
    let mut r = case_row(plan, case, out).filter(|r| r.status == CaseStatus::Passed)?;
    r.reused = true;
    Some(r)
}

/// The cases a run takes, in plan order: those of `shard` (every case if `None`) whose index is
/// in `only` (every one if `None`).
pub fn selected_cases<'p>(plan: &'p Plan, shard: Option<Shard>, only: Option<&[usize]>) -> Vec<&'p Case> {
    plan.cases
        .iter()
        .filter(|c| shard.is_none_or(|s| s.contains(c.index)))
        .filter(|c| only.is_none_or(|ix| ix.contains(&c.index)))
        .collect()
}

/// Removes what a killed run left of these cases under temporary names (`<id>.mcap.tmp-*`,
/// `<id>.log.tmp-*`, `cases/<id>.json.tmp-*`), before they run again. Only the run that owns the
/// cases (their shard) does this, and only the temporaries of owners that are gone
/// ([`super::temps::remove_stale`]): a live run of the same shard keeps its files. One pass.
pub fn remove_stale_temporaries(out: &Path, ids: &HashSet<&str>) {
    super::temps::remove_stale(out, ids)
}

/// The name of shard `i/N`'s timing table: `timing-<i>of<N>.csv`.
pub fn shard_timing_name(shard: Shard) -> String {
    format!("timing-{}of{}.csv", shard.index(), shard.count())
}

/// Runs `plan` as `opts` says; writes `<out>/plan.json` (first run), `<out>/<id>.mcap`,
/// `<out>/<id>.log`, `<out>/cases/<id>.json`, and `<out>/summary.csv` + `<out>/timing.csv`
/// (whole run) or `<out>/timing-<i>of<N>.csv` (shard). A folder of another study is an error
/// before anything is written; `resume: false` on a whole run takes such a folder over instead.
pub fn run_plan(plan: &Plan, opts: &RunOptions, observer: &dyn Observer) -> Result<BatchReport, RunError> {
    let lib = plan.model.load()?;
    if matches!(opts.isolation, Isolation::InProcess) && plan.memory_limit_bytes.is_some() {
        return Err(RunError::MemoryLimitInProcess { scenario: plan.scenario_path.clone() });
    }
    let out = &opts.out_dir;
    let out_err = |source| RunError::Output { path: out.clone(), source };
    claim_folder(plan, out, !opts.resume && opts.shard.is_none())?;
    // Held until the run ends: a run of the same cases that starts meanwhile leaves our
    // temporaries alone (remove_stale_temporaries).
    let _owner = OwnerLock::take(out).map_err(out_err)?;
    let never = AtomicBool::new(false);
    let cancel = opts.cancel.unwrap_or(&never);

    let selected = selected_cases(plan, opts.shard, opts.only.as_deref());
    // Which cases an earlier run completed (their rows are read again when they are reported).
    let complete: Vec<bool> = selected.iter().map(|c| opts.resume && previous_result(plan, c, out).is_some()).collect();
    let reused = complete.iter().filter(|&&c| c).count();
    let to_run: HashSet<&str> =
        selected.iter().zip(&complete).filter(|(_, &done)| !done).map(|(c, _)| c.id.as_str()).collect();
    remove_stale_temporaries(out, &to_run);
    for c in selected.iter().zip(&complete).filter(|(_, &done)| done).map(|(c, _)| c) {
        clear_left(out, &c.id);
    }
    let workers = match &opts.isolation {
        Isolation::Process(cmd) if !to_run.is_empty() => Some(Workers::start(plan, cmd, out)?),
        _ => None,
    };
    observer.started(selected.len(), reused);

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads)
        .build()
        .map_err(|e| RunError::Pool { threads: opts.threads, message: e.to_string() })?;
    // Set by the first case whose files the storage refused (full, read-only): no case starts
    // after it, and the run is an error.
    let full = AtomicBool::new(false);
    let first_full: Mutex<Option<(String, String)>> = Mutex::new(None);
    let tally = Tally::default();
    // The longest case of this study seen so far, s (bounds the wait for another run's case).
    let longest = Mutex::new(0.0_f64);
    let seen = |r: &CaseResult| {
        let mut l = longest.lock().unwrap_or_else(|p| p.into_inner());
        *l = l.max(r.wall_time_s);
    };
    // One case of this run: kept from an earlier run, run (claimed first), or `None` while
    // another run holds it (with `wait`, until it lets go or the wait is over).
    let one = |case: &Case, done: bool, wait: Option<Duration>| -> Option<Option<CaseResult>> {
        if done {
            tally.add(CaseStatus::Passed, true);
            let r = previous_result(plan, case, out);
            if let Some(r) = &r {
                seen(r);
            }
            return Some(if opts.keep_passed { r } else { None });
        }
        let r = if cancel.load(Ordering::Relaxed) {
            CaseResult::cancelled(plan, case, "not started: cancelled")
        } else if full.load(Ordering::Relaxed) {
            CaseResult::cancelled(plan, case, "not started: the output's storage is full")
        } else {
            let claim = match claim_case(out, case, wait, cancel) {
                Claimed::Held => return None,
                Claimed::Yes(c) => Some(c),
                Claimed::Unclaimed => None,
            };
            if cancel.load(Ordering::Relaxed) {
                tally.add(CaseStatus::Cancelled, false);
                return Some(Some(CaseResult::cancelled(plan, case, "not started: cancelled")));
            }
            // Another run may have completed it since this run looked.
            if claim.is_some() && opts.resume {
                if let Some(r) = previous_result(plan, case, out) {
                    tally.add(CaseStatus::Passed, true);
                    seen(&r);
                    observer.case_done(&r);
                    return Some(opts.keep_passed.then_some(r));
                }
            }
            let r =
                if let Some(w) = &workers { w.run_case(case, cancel) } else { run_case(plan, &lib, case, out, cancel) };
            drop(claim); // the case's files are in place
            r
        };
        seen(&r);
        if r.output_full && !full.swap(true, Ordering::Relaxed) {
            let why = r.error.clone().unwrap_or_default();
            *first_full.lock().unwrap_or_else(|p| p.into_inner()) = Some((r.id.clone(), why));
        }
        if r.output_full {
            tally.output_full.fetch_add(1, Ordering::Relaxed);
        }
        tally.add(r.status, false);
        if r.status != CaseStatus::Cancelled {
            observer.case_done(&r);
        }
        Some((opts.keep_passed || r.status != CaseStatus::Passed).then_some(r))
    };
    let deferred: Mutex<Vec<&Case>> = Mutex::new(Vec::new());
    let mut kept: Vec<CaseResult> = pool.install(|| {
        selected
            .par_iter()
            .zip(complete.par_iter())
            .filter_map(|(case, &done)| match one(case, done, None) {
                Some(r) => r,
                None => {
                    deferred.lock().unwrap_or_else(|p| p.into_inner()).push(case);
                    None
                }
            })
            .collect()
    });
    // The cases other runs held: waited for, then kept or run here.
    let mut deferred = deferred.into_inner().unwrap_or_else(|p| p.into_inner());
    if !deferred.is_empty() {
        deferred.sort_by_key(|c| c.index);
        let wait = wait_bound(*longest.lock().unwrap_or_else(|p| p.into_inner()));
        let first = deferred[0];
        let holder = match try_claim(out, &first.id) {
            Ok(Try::Held { holder, .. }) => describe(&holder),
            _ => "another run".into(),
        };
        eprintln!(
            "fmu-runner: {} case(s) of this run were being run by another run on {} (the first, {}, by {holder}); waiting up to {:.0} s for each before running it here",
            deferred.len(),
            out.display(),
            first.id,
            wait.as_secs_f64()
        );
        let more: Vec<CaseResult> =
            pool.install(|| deferred.par_iter().filter_map(|case| one(case, false, Some(wait)).flatten()).collect());
        kept.extend(more);
        kept.sort_by_key(|r| r.index);
    }
    drop(workers); // every worker ends before the tables are written
                   // Once more at the end: a worker of a killed run may have outlived it by a moment (it dies
                   // with its runner, but not at once), still holding its lock when this run began.
    remove_stale_temporaries(out, &to_run);
    let counts = tally.counts();
    if let Some((case, error)) = first_full.into_inner().unwrap_or_else(|p| p.into_inner()) {
        let kept = counts.ran - counts.output_full;
        return Err(RunError::OutputFull { path: out.clone(), case, error, kept });
    }
    let interrupted = cancel.load(Ordering::Relaxed);
    // The tables are made from the rows on disk (as `merge` makes them), other runs' and shards'
    // cases included, read one at a time; a case of this run whose record could not be written
    // (it failed, and so is kept) has its row from memory (it says why it failed).
    let unwritten: HashMap<usize, &CaseResult> =
        kept.iter().filter(|r| r.status == CaseStatus::Failed).map(|r| (r.index, r)).collect();
    let rows = |shard: Option<Shard>| {
        plan.cases
            .iter()
            .filter(move |c| shard.is_none_or(|s| s.contains(c.index)))
            .filter_map(|c| case_row(plan, c, out).or_else(|| unwritten.get(&c.index).map(|r| (*r).clone())))
    };
    match opts.shard {
        None => {
            write_summary(plan, rows(None), out).map_err(out_err)?;
            write_timing(rows(None), out, TIMING).map_err(out_err)?;
        }
        Some(shard) => write_timing(rows(Some(shard)), out, &shard_timing_name(shard)).map_err(out_err)?,
    }
    Ok(BatchReport { results: kept, counts, interrupted })
}

/// How a case's claim was had.
enum Claimed {
    Yes(Claim),
    /// Another run holds it (only without a wait).
    Held,
    /// No claim: the file system has no locks, or the wait for another run is over.
    Unclaimed,
}

/// Claims `case` in `out`. Without `wait`, a case another run holds is [`Claimed::Held`]; with
/// it, the claim is tried again every 50 ms until it is had, the wait is over (the case then runs
/// here unclaimed, told on stderr) or the run is cancelled.
fn claim_case(out: &Path, case: &Case, wait: Option<Duration>, cancel: &AtomicBool) -> Claimed {
    let start = Instant::now();
    loop {
        match try_claim(out, &case.id) {
            Ok(Try::Claimed(c)) => return Claimed::Yes(c),
            Ok(Try::NoLocks) => return Claimed::Unclaimed,
            // A claim file that cannot be made (a read-only folder): the case's own files fail
            // with the reason.
            Err(_) => return Claimed::Unclaimed,
            Ok(Try::Held { holder, path }) => {
                let Some(limit) = wait else { return Claimed::Held };
                if cancel.load(Ordering::Relaxed) {
                    return Claimed::Unclaimed;
                }
                if start.elapsed() >= limit {
                    eprintln!(
                        "fmu-runner: case {} is still claimed by {} ({}) after {:.0} s; running it here too (both runs write the same files)",
                        case.id,
                        describe(&holder),
                        path.display(),
                        limit.as_secs_f64()
                    );
                    return Claimed::Unclaimed;
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        }
    }
}

/// How many cases ended how, counted from the worker threads.
#[derive(Default)]
struct Tally {
    passed: AtomicUsize,
    failed: AtomicUsize,
    cancelled: AtomicUsize,
    reused: AtomicUsize,
    ran: AtomicUsize,
    output_full: AtomicUsize,
}

impl Tally {
    fn add(&self, status: CaseStatus, reused: bool) {
        let n = match status {
            CaseStatus::Passed => &self.passed,
            CaseStatus::Failed => &self.failed,
            CaseStatus::Cancelled => &self.cancelled,
        };
        n.fetch_add(1, Ordering::Relaxed);
        if reused {
            self.reused.fetch_add(1, Ordering::Relaxed);
        } else if status != CaseStatus::Cancelled {
            self.ran.fetch_add(1, Ordering::Relaxed);
        }
    }
    fn counts(&self) -> Counts {
        let get = |a: &AtomicUsize| a.load(Ordering::Relaxed);
        Counts {
            passed: get(&self.passed),
            failed: get(&self.failed),
            cancelled: get(&self.cancelled),
            reused: get(&self.reused),
            ran: get(&self.ran),
            output_full: get(&self.output_full),
        }
    }
}

/// The cases of a run by how they ended.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Passed, those reused from an earlier run included.
    pub passed: usize,
    pub failed: usize,
    /// Not run to their end (Ctrl-C, or a full storage).
    pub cancelled: usize,
    /// Complete from an earlier run, kept.
    pub reused: usize,
    /// Run by this run (passed or failed).
    pub ran: usize,
    /// Of those, the ones whose files the storage refused.
    pub output_full: usize,
}

impl Counts {
    pub fn total(&self) -> usize {
        self.passed + self.failed + self.cancelled
    }
}
