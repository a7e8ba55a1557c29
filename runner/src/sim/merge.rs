//! One study, one output folder: the study's identity (`<out>/plan.json`) and the merge of the
//! case files its shards wrote.
//!
//! **plan.json.** The first run into a folder (a whole run or any shard) writes `plan.json`: the
//! study hash (of the canonical expanded plan and the scenario's bytes), the scenario's hash, the
//! FMU's GUID, the runner version and the case ids in plan order. Every later run checks the plan
//! it was given against it before it writes anything: a changed YAML or a folder of another study
//! is a clear error, never a mix of two studies in one folder. Shards that start together all
//! write the same bytes, each under its own temporary name (host, pid), renamed into place, so the
//! file is never partial and whichever rename lands last leaves the same content.
//!
//! **merge.** [`merge`] checks the folder against the plan and reads each case's row
//! (`cases/<id>.json`, see [`super::summary::case_row`]). Only when every case has a row does it
//! write `summary.csv` (and `timing.csv`), with the same function a single-machine `run` uses on
//! the same rows, so the merged table is byte for byte the single-machine one. A missing case
//! means the study is not done (rerun its shard; the rerun fills exactly the gaps), so nothing is
//! written; a failed case is a row of the summary, as on one machine, and makes the merge report
//! it and exit non-zero.
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::case::{write_via, CaseResult, CaseStatus};
use super::summary::{case_row, case_rows, write_summary, write_timing, SUMMARY, TIMING};
use crate::scenario::expand::fnv1a64;
use crate::scenario::Plan;

/// `plan.json`.
pub const PLAN_FILE: &str = "plan.json";
/// The `format` of the plan.json this runner writes.
pub const PLAN_FORMAT: &str = "fmurunner-study/1";

/// What `plan.json` holds: the study's identity.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyId {
    pub format: String,
    /// FNV-1a 64 of the canonical expanded plan and the scenario's bytes.
    pub study: String,
    /// FNV-1a 64 of the scenario file's bytes.
    pub scenario_hash: String,
    pub fmu_guid: String,
    pub model_identifier: String,
    pub runner_version: String,
    /// The case ids, in plan order (case `k` is `cases[k]`).
    pub cases: Vec<String>,
}

/// The canonical, machine-independent part of a plan (no paths): what the study hash covers
/// besides the scenario's bytes.
#[derive(serde::Serialize)]
struct Canonical<'a> {
    fingerprint: &'a str,
    start_time_s: f64,
    stop_time_s: f64,
    step_s: f64,
    output_every: u64,
    format: crate::scenario::Format,
    compression: crate::scenario::Compression,
    recorded: &'a [crate::scenario::VarRef],
    metrics: &'a [crate::scenario::MetricSpec],
    parameter_columns: &'a [String],
    cases: &'a [crate::scenario::Case],
}

impl StudyId {
    pub fn of(plan: &Plan) -> StudyId {
        let canonical = Canonical {
            fingerprint: &plan.fingerprint,
            start_time_s: plan.start_time,
            stop_time_s: plan.stop_time,
            step_s: plan.step,
            output_every: plan.output_every,
            format: plan.format,
            compression: plan.compression,
            recorded: &plan.recorded,
            metrics: &plan.metrics,
            parameter_columns: &plan.parameter_columns,
            cases: &plan.cases,
        };
        let mut bytes = serde_json::to_vec(&canonical).expect("a plan is serialisable");
        bytes.push(b'\n');
        bytes.extend_from_slice(plan.scenario_text.as_bytes());
        StudyId {
            format: PLAN_FORMAT.into(),
            study: format!("{:016x}", fnv1a64(&bytes)),
            scenario_hash: format!("{:016x}", fnv1a64(plan.scenario_text.as_bytes())),
            fmu_guid: plan.description().guid.clone(),
            model_identifier: plan.description().co_simulation.model_identifier.clone(),
            runner_version: env!("CARGO_PKG_VERSION").into(),
            cases: plan.cases.iter().map(|c| c.id.clone()).collect(),
        }
    }

    /// The file's bytes: pretty JSON and a newline, the same on every machine.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = serde_json::to_vec_pretty(self).expect("serialisable");
        b.push(b'\n');
        b
    }

    /// What differs between the folder's study (`self`) and the one given (`other`), in words.
    pub fn differences(&self, other: &StudyId) -> Vec<String> {
        let mut d = Vec::new();
        if self.format != other.format {
            d.push(format!("plan.json format {:?} vs {:?}", self.format, other.format));
        }
        if self.scenario_hash != other.scenario_hash {
            d.push(format!(
                "the scenario file differs (hash {} in the folder, {} given)",
                self.scenario_hash, other.scenario_hash
            ));
        }
        if self.fmu_guid != other.fmu_guid {
            d.push(format!("the FMU differs (GUID {} in the folder, {} given)", self.fmu_guid, other.fmu_guid));
        }
        if self.runner_version != other.runner_version {
            d.push(format!(
                "the runner version differs ({} in the folder, {} here)",
                self.runner_version, other.runner_version
            ));
        }
        if self.cases != other.cases {
            match self.cases.iter().zip(&other.cases).position(|(a, b)| a != b) {
                Some(k) => d.push(format!("case {k} is {} in the folder, {} given", self.cases[k], other.cases[k])),
                None => d.push(format!("{} case(s) in the folder, {} given", self.cases.len(), other.cases.len())),
            }
        }
        if d.is_empty() {
            d.push("the expanded plan differs".into());
        }
        d
    }
}

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("output folder {dir} holds another study: its plan.json is study {found}, the scenario given is study {expected}: {}; use another --out folder (or, for a whole run, --no-resume to start this study afresh there)", .differences.join("; "))]
    OtherStudy { dir: PathBuf, found: String, expected: String, differences: Vec<String> },
    #[error("output folder {dir} holds files of another study and no plan.json: {}; use another --out folder", list(.files))]
    Foreign { dir: PathBuf, files: Vec<String> },
    #[error("{path} is not a plan.json of fmu-runner ({message}); allowed: the file a run of this runner writes (format {PLAN_FORMAT}); use another --out folder")]
    BadPlanFile { path: PathBuf, message: String },
    #[error("nothing to merge in {dir}: {reason}")]
    NothingToMerge { dir: PathBuf, reason: String },
    #[error("output folder {path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("output folder {path} is a file, not a folder; give --out a folder (it is created if missing)")]
    NotAFolder { path: PathBuf },
    #[error("output folder {path} is under {file}, which is a file, not a folder; give --out a folder (it is created if missing)")]
    UnderAFile { path: PathBuf, file: PathBuf },
}

/// The nearest existing ancestor of `out` when it is not a folder (a path under a file), if any.
fn file_above(out: &Path) -> Option<PathBuf> {
    let existing = out.ancestors().skip(1).find(|a| !a.as_os_str().is_empty() && a.exists())?;
    (!existing.is_dir()).then(|| existing.to_path_buf())
}

fn list(files: &[String]) -> String {
    const SHOW: usize = 5;
    let mut s = files.iter().take(SHOW).cloned().collect::<Vec<_>>().join(", ");
    if files.len() > SHOW {
        s.push_str(&format!(" and {} more", files.len() - SHOW));
    }
    s
}

/// The folder's study, if it has a plan.json.
pub fn read_study(out: &Path) -> Result<Option<StudyId>, StudyError> {
    let path = out.join(PLAN_FILE);
    match std::fs::read(&path) {
        Ok(bytes) => serde_json::from_slice(&bytes)
            .map(Some)
            .map_err(|e| StudyError::BadPlanFile { path, message: e.to_string() }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(source) => Err(StudyError::Io { path, source }),
    }
}

/// Files in `out` that belong to another study (only looked for when there is no plan.json):
/// case records that do not parse or carry another plan's fingerprint or case id, MCAP files not
/// named after a case of this plan, and a summary.csv when no record is this plan's.
pub fn foreign_files(plan: &Plan, out: &Path) -> Vec<String> {
    let ids: HashMap<&str, &crate::scenario::Case> = plan.cases.iter().map(|c| (c.id.as_str(), c)).collect();
    let mut foreign = Vec::new();
    let mut own = 0;
    let names = |dir: &Path| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .map(|rd| {
                rd.flatten()
                    .filter(|e| e.path().is_file())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        v.sort();
        v
    };
    for name in names(&out.join("cases")) {
        let Some(id) = name.strip_suffix(".json") else { continue };
        let mine = ids.get(id).and_then(|c| case_row(plan, c, out)).is_some();
        if mine {
            own += 1;
        } else {
            foreign.push(format!("cases/{name}"));
        }
    }
    for name in names(out) {
        if name.strip_suffix(".mcap").is_some_and(|id| !ids.contains_key(id)) {
            foreign.push(name);
        }
    }
    if own == 0 && out.join(SUMMARY).is_file() {
        foreign.push(SUMMARY.into());
    }
    foreign
}

/// Checks `out` against `plan` without writing: `Ok(true)` if its plan.json is this study's,
/// `Ok(false)` if the folder is missing, empty or holds only this study's files without a
/// plan.json. With `replace`, another study's folder is no error (the caller takes it over).
pub fn check_folder(plan: &Plan, out: &Path, replace: bool) -> Result<bool, StudyError> {
    if let Some(file) = file_above(out) {
        return Err(StudyError::UnderAFile { path: out.to_path_buf(), file });
    }
    let want = StudyId::of(plan);
    match read_study(out) {
        Ok(Some(found)) if found == want => Ok(true),
        _ if replace => Ok(false),
        Err(e) => Err(e),
        Ok(Some(found)) => Err(StudyError::OtherStudy {
            dir: out.to_path_buf(),
            found: found.study.clone(),
            expected: want.study.clone(),
            differences: found.differences(&want),
        }),
        Ok(None) => {
            let foreign = foreign_files(plan, out);
            if foreign.is_empty() {
                Ok(false)
            } else {
                Err(StudyError::Foreign { dir: out.to_path_buf(), files: foreign })
            }
        }
    }
}

/// Checks `out` as [`check_folder`] does, then creates it (with `cases/`) and writes plan.json if
/// it is not this study's yet. Nothing is written when the check fails.
pub fn claim_folder(plan: &Plan, out: &Path, replace: bool) -> Result<(), StudyError> {
    if let Some(file) = file_above(out) {
        return Err(StudyError::UnderAFile { path: out.to_path_buf(), file });
    }
    if out.exists() && !out.is_dir() {
        return Err(StudyError::NotAFolder { path: out.to_path_buf() });
    }
    if check_folder(plan, out, replace)? {
        return Ok(());
    }
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| StudyError::Io { path, source }
    };
    std::fs::create_dir_all(out.join("cases")).map_err(io(out))?;
    let path = out.join(PLAN_FILE);
    write_via(&path, &unique_temp(&path), &StudyId::of(plan).to_bytes()).map_err(io(&path))?;
    // Another study's run racing into the same empty folder: whichever rename landed last wins,
    // and the loser stops here.
    if replace {
        Ok(())
    } else {
        check_folder(plan, out, false).map(drop)
    }
}

/// `<path>.tmp-<host>-<pid>`: a temporary name no other process writes, also on a file system
/// that several machines share (pids repeat across machines).
fn unique_temp(path: &Path) -> PathBuf {
    super::temps::temp_name(path)
}

/// What a merge found.
#[derive(Debug)]
pub struct MergeReport {
    /// Each case's row in plan order (`None`: missing).
    pub rows: Vec<Option<CaseResult>>,
    /// The case ids in plan order.
    pub ids: Vec<String>,
    /// True if summary.csv and timing.csv were written (every case has a row).
    pub wrote_summary: bool,
}

impl MergeReport {
    /// Ids of the cases with no row (not run, killed, or lost their MCAP file), in plan order.
    pub fn missing(&self) -> Vec<&str> {
        self.rows.iter().zip(&self.ids).filter(|(r, _)| r.is_none()).map(|(_, id)| id.as_str()).collect()
    }
    /// The failed cases' rows, in plan order.
    pub fn failed(&self) -> Vec<&CaseResult> {
        self.rows.iter().flatten().filter(|r| r.status != CaseStatus::Passed).collect()
    }
    /// Every case present and passed.
    pub fn all_passed(&self) -> bool {
        self.rows.iter().all(|r| r.as_ref().is_some_and(|r| r.status == CaseStatus::Passed))
    }
}

/// Merges the case files in `out` (written by any number of shards, or one run) into
/// `summary.csv` and `timing.csv`; see the module docs. Writes nothing unless every case has a
/// row, and nothing at all if the folder is not this plan's study.
pub fn merge(plan: &Plan, out: &Path) -> Result<MergeReport, StudyError> {
    let nothing = |reason: String| StudyError::NothingToMerge { dir: out.to_path_buf(), reason };
    if let Some(file) = file_above(out) {
        return Err(StudyError::UnderAFile { path: out.to_path_buf(), file });
    }
    if !out.is_dir() {
        return Err(nothing(
            "the folder does not exist; run the study (or its shards) with --out pointing there first".into(),
        ));
    }
    if !check_folder(plan, out, false)? {
        return Err(nothing(format!("it has no {PLAN_FILE}, so no run of this study has started there")));
    }
    let rows = case_rows(plan, out);
    let complete = rows.iter().all(|r| r.is_some());
    if complete {
        let present: Vec<CaseResult> = rows.iter().flatten().cloned().collect();
        let io = |source| StudyError::Io { path: out.to_path_buf(), source };
        write_summary(plan, &present, out).map_err(io)?;
        write_timing(&present, out, TIMING).map_err(io)?;
    }
    Ok(MergeReport { rows, ids: plan.cases.iter().map(|c| c.id.clone()).collect(), wrote_summary: complete })
}
