//! One case, start to end. The execution ([`execute`]): instantiate, set the case's values,
//! initialise, step on the communication grid (events and inputs applied before each step,
//! outputs read after it), reduce to metrics, terminate, telling a [`Recorder`] every sample; it
//! writes no file. The batch path ([`run_case`]) records into the case's MCAP file and writes its
//! log and record: files are written under temporary names and renamed only when complete.
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::mcap_out::McapRecorder;
use super::record::{slots, storage_full, Outcome, Point, RecordError, Recorder, Sample, Slot};
use crate::fmu::{FmiError, Instance, Simulator, VarType};
use crate::scenario::grid::{Grid, GridError};
use crate::scenario::{Assignment, Case, MetricKind, Plan, Typed};
use crate::system::master::Master;
use crate::system::Loaded;

/// How a case ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CaseStatus {
    Passed,
    Failed,
    /// Stopped by Ctrl-C; nothing of it was kept.
    Cancelled,
}

impl CaseStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Passed => "passed",
            Self::Failed => "failed",
            Self::Cancelled => "cancelled",
        }
    }
}

/// What a case produced: the summary row (also stored as `<out>/cases/<id>.json`).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct CaseResult {
    pub index: usize,
    pub id: String,
    pub name: Option<String>,
    /// (variable, value as text), in the case's assignment order.
    pub parameters: Vec<(String, String)>,
    pub status: CaseStatus,
    pub error: Option<String>,
    /// Why the run ended: "stop_time", "terminated by the FMU", or the failure.
    pub end: String,
    /// Last simulated time reached, s.
    pub final_time_s: f64,
    pub steps: u64,
    pub wall_time_s: f64,
    /// (column, value), in `Plan::metrics` order; stored exactly, non-finite values included.
    #[serde(with = "super::summary::exact_metrics")]
    pub metrics: Vec<(String, f64)>,
    pub fingerprint: String,
    /// True if this result was read back from an earlier run.
    #[serde(skip)]
    pub reused: bool,
    /// The case's files could not be kept because the output's storage is full or read-only
    /// (the batch then stops). Written only when true (a record that could still be written).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub output_full: bool,
}

impl CaseResult {
    /// The row of a case that has not run (yet): `status`, no metrics, at the plan's start time.
    pub fn unrun(plan: &Plan, case: &Case, parameters: Vec<(String, String)>, status: CaseStatus) -> Self {
        CaseResult {
            index: case.index,
            id: case.id.clone(),
            name: case.name.clone(),
            parameters,
            status,
            error: None,
            end: String::new(),
            final_time_s: plan.start_time,
            steps: 0,
            wall_time_s: 0.0,
            metrics: Vec::new(),
            fingerprint: plan.fingerprint.clone(),
            reused: false,
            output_full: false,
        }
    }

    /// The row of a case stopped by Ctrl-C (or SIGTERM) before it ended; `why` says when.
    pub fn cancelled(plan: &Plan, case: &Case, why: &str) -> Self {
        CaseResult {
            error: Some(why.into()),
            end: "cancelled".into(),
            ..CaseResult::unrun(plan, case, parameters(case), CaseStatus::Cancelled)
        }
    }

    pub fn metric(&self, column: &str) -> Option<f64> {
        self.metrics.iter().find(|m| m.0 == column).map(|m| m.1)
    }
}

/// The case's assignments as (variable, value as text), the summary's parameter columns.
pub fn parameters(case: &Case) -> Vec<(String, String)> {
    case.assignments.iter().map(|a| (a.name.clone(), value_text(&a.value))).collect()
}

pub fn value_text(v: &Typed) -> String {
    match v {
        Typed::Real(r) => format!("{r:?}"),
        Typed::Integer(i) => i.to_string(),
        Typed::Boolean(b) => b.to_string(),
        Typed::String(s) => s.clone(),
    }
}

/// `<path>.tmp-<host>-<pid>`: the temporary name a file is written under before its rename
/// ([`super::temps`]).
pub fn temp_name(path: &Path) -> PathBuf {
    super::temps::temp_name(path)
}

/// Writes `data` to `path` atomically (temporary name, then rename).
pub fn write_atomic(path: &Path, data: &[u8]) -> std::io::Result<()> {
    write_via(path, &temp_name(path), data)
}

/// Writes `data` to `tmp` and renames it to `path`; `tmp` is removed if either step fails.
pub fn write_via(path: &Path, tmp: &Path, data: &[u8]) -> std::io::Result<()> {
    let r = fs::write(tmp, data).and_then(|_| fs::rename(tmp, path));
    if r.is_err() {
        // A file that could not be written whole is not left behind, also on a full disk.
        let _ = fs::remove_file(tmp);
    }
    r
}

pub fn mcap_path(out: &Path, id: &str) -> PathBuf {
    out.join(format!("{id}.mcap"))
}
pub fn log_path(out: &Path, id: &str) -> PathBuf {
    out.join(format!("{id}.log"))
}
pub fn record_path(out: &Path, id: &str) -> PathBuf {
    out.join("cases").join(format!("{id}.json"))
}

/// Sets each assignment of `set` (a case's values or an event's) on `inst`, by its type.
pub fn set_values(inst: &mut impl Simulator, plan: &Plan, set: &[Assignment]) -> Result<(), FmiError> {
    let md = plan.description();
    for a in set {
        let vr = [md.variables[a.var].value_reference];
        match &a.value {
            Typed::Real(v) => inst.set_real(&vr, &[*v])?,
            Typed::Integer(v) => inst.set_integer(&vr, &[*v])?,
            Typed::Boolean(v) => inst.set_boolean(&vr, &[*v])?,
            Typed::String(v) => inst.set_string(&vr, std::slice::from_ref(v))?,
        }
    }
    Ok(())
}

fn apply_inputs(inst: &mut impl Simulator, plan: &Plan, t: f64, vrs: &[u32], vals: &mut [f64]) -> Result<(), FmiError> {
    for (v, table) in vals.iter_mut().zip(&plan.inputs) {
        *v = table.at(t);
    }
    inst.set_real(vrs, vals)
}

/// Value references of the recorded variables, by type.
struct Readers {
    real: Vec<u32>,
    int: Vec<u32>,
    bool_: Vec<u32>,
    string: Vec<u32>,
    slots: Vec<Slot>,
    /// The recorded outputs that fail the case when true (`<FailsCase/>`), as indices into
    /// `Plan::recorded`.
    fails: Vec<usize>,
}

impl Readers {
    fn new(plan: &Plan) -> Self {
        let (slots, _) = slots(&plan.recorded);
        let md = plan.description();
        let fails = (0..plan.recorded.len())
            .filter(|&i| matches!(slots[i], Slot::Bool(_)))
            .filter(|&i| md.variable(&plan.recorded[i].name).is_some_and(|v| v.fails_case))
            .collect();
        let mut r = Readers { real: vec![], int: vec![], bool_: vec![], string: vec![], slots, fails };
        for v in &plan.recorded {
            match v.var_type {
                VarType::Real => r.real.push(v.value_reference),
                VarType::Integer | VarType::Enumeration => r.int.push(v.value_reference),
                VarType::Boolean => r.bool_.push(v.value_reference),
                VarType::String => r.string.push(v.value_reference),
            }
        }
        r
    }
    fn sample(&self) -> Sample {
        Sample {
            reals: vec![0.0; self.real.len()],
            ints: vec![0; self.int.len()],
            bools: vec![false; self.bool_.len()],
            strings: vec![String::new(); self.string.len()],
        }
    }
    fn read(&self, inst: &mut impl Simulator, s: &mut Sample) -> Result<(), FmiError> {
        inst.get_real(&self.real, &mut s.reals)?;
        inst.get_integer(&self.int, &mut s.ints)?;
        inst.get_boolean(&self.bool_, &mut s.bools)?;
        inst.get_string(&self.string, &mut s.strings)
    }
    fn numeric(&self, s: &Sample, recorded: usize) -> f64 {
        match self.slots[recorded] {
            Slot::Real(i) => s.reals[i],
            Slot::Int(i) => s.ints[i] as f64,
            Slot::Bool(i) => s.bools[i] as u8 as f64,
            Slot::Str(_) => f64::NAN,
        }
    }
}

/// Running reduction of one metric over the samples where its output is defined (all of them
/// unless the output is annotated `<DefinedWhen>`, docs/fmu/README.md).
#[derive(Clone, Copy)]
struct Acc {
    /// The last sample's value, `None` when the output is undefined there.
    last: Option<f64>,
    min: f64,
    max: f64,
    sum: f64,
    /// Defined samples so far.
    n: u64,
    /// The trapezoidal integral over the intervals with both ends defined.
    integral: f64,
    prev: Option<(f64, f64)>,
}

impl Acc {
    fn new() -> Self {
        Acc { last: None, min: f64::INFINITY, max: f64::NEG_INFINITY, sum: 0.0, n: 0, integral: 0.0, prev: None }
    }
    fn push(&mut self, t: f64, v: f64, defined: bool) {
        if !defined {
            self.last = None;
            self.prev = None;
            return;
        }
        self.last = Some(v);
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        self.sum += v;
        self.n += 1;
        if let Some((t0, v0)) = self.prev {
            self.integral += 0.5 * (v0 + v) * (t - t0);
        }
        self.prev = Some((t, v));
    }
    /// The metric, `None` when it has no value: a final value where the output is undefined at
    /// the end, any other kind where it was never defined.
    fn get(&self, k: MetricKind) -> Option<f64> {
        if k == MetricKind::Final {
            return self.last;
        }
        (self.n > 0).then(|| match k {
            MetricKind::Final | MetricKind::Min => self.min,
            MetricKind::Max => self.max,
            MetricKind::Mean => self.sum / self.n as f64,
            MetricKind::Integral => self.integral,
        })
    }
}

/// The plan's metrics, reduced over the samples so far (one [`Acc`] per `Plan::metrics` entry).
struct Metrics {
    acc: Vec<Acc>,
    /// Per metric, the recorded output (index into `Plan::recorded`) that says where its output
    /// is defined (`<DefinedWhen>`), if any.
    defined_by: Vec<Option<usize>>,
}

impl Metrics {
    fn new(plan: &Plan) -> Self {
        let md = plan.description();
        let defined_by = plan
            .metrics
            .iter()
            .map(|m| {
                let by = md.variable(&plan.recorded[m.recorded].name)?.defined_when.as_ref()?;
                plan.recorded.iter().position(|r| &r.name == by)
            })
            .collect();
        Metrics { acc: vec![Acc::new(); plan.metrics.len()], defined_by }
    }
    fn push(&mut self, plan: &Plan, readers: &Readers, t: f64, sample: &Sample) {
        for ((acc, m), by) in self.acc.iter_mut().zip(&plan.metrics).zip(&self.defined_by) {
            let defined = !matches!(by, Some(b) if readers.numeric(sample, *b) == 0.0);
            acc.push(t, readers.numeric(sample, m.recorded), defined);
        }
    }
    /// (column, value) in `Plan::metrics` order, of the metrics that have a value.
    fn values(&self, plan: &Plan) -> Vec<(String, f64)> {
        self.acc.iter().zip(&plan.metrics).filter_map(|(a, m)| Some((m.column.clone(), a.get(m.kind)?))).collect()
    }
    /// The failure of a run whose metrics are not all defined: which have no value and why.
    fn undefined(&self, plan: &Plan, end_s: f64) -> Option<Failure> {
        let mut columns = Vec::new();
        let mut why = Vec::new();
        for ((a, m), by) in self.acc.iter().zip(&plan.metrics).zip(&self.defined_by) {
            if a.get(m.kind).is_some() {
                continue;
            }
            columns.push(m.column.clone());
            let output = &plan.recorded[m.recorded].name;
            let reason = match by {
                Some(b) if a.n == 0 => format!(
                    "'{output}' is defined only where '{}' is non-zero, and it was 0 at every communication point",
                    plan.recorded[*b].name
                ),
                Some(b) => format!(
                    "'{output}' is defined only where '{}' is non-zero, and it is 0 at the end (t = {end_s} s)",
                    plan.recorded[*b].name
                ),
                None => format!("'{output}' has no sample"),
            };
            if !why.contains(&reason) {
                why.push(reason);
            }
        }
        (!columns.is_empty()).then(|| Failure::Undefined { columns, why: why.join("; ") })
    }
}

enum End {
    Stop,
    Terminated,
}

impl End {
    /// The summary's `end`.
    fn as_str(&self) -> &'static str {
        match self {
            End::Stop => "stop_time",
            End::Terminated => "terminated by the FMU",
        }
    }
}

#[derive(Debug)]
enum Failure {
    Fmi(FmiError),
    /// An output annotated `<FailsCase/>` is true: the FMU says its mission cannot be completed;
    /// `logged` is the FMU's last message that was not fmi2OK.
    Flagged {
        variable: String,
        description: String,
        time: f64,
        logged: Option<String>,
    },
    /// The run ended, but some metrics have no value (their outputs were never defined).
    Undefined {
        columns: Vec<String>,
        why: String,
    },
    NonFinite {
        variable: String,
        time: f64,
        value: f64,
    },
    Grid(GridError),
    /// The step from point `step` at `time` would not advance time (to `next`).
    Stalled {
        step: u64,
        time: f64,
        next: f64,
    },
    /// The loop ended before the grid's end.
    Short {
        steps: u64,
        planned: u64,
        time: f64,
        stop: f64,
    },
    Timeout {
        limit_s: f64,
        time: f64,
    },
    Io(RecordError),
    Cancelled,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Fmi(e) => write!(f, "{e}"),
            Failure::Flagged { variable, description, time, logged } => {
                write!(f, "output '{variable}' is true at t = {time} s: {description}")?;
                match logged {
                    Some(l) => write!(f, "; the FMU logged: {l}"),
                    None => Ok(()),
                }
            }
            Failure::Undefined { columns, why } => {
                write!(f, "the run reached its end without a value for {}: {why}", columns.join(", "))
            }
            Failure::NonFinite { variable, time, value } => {
                write!(f, "output '{variable}' is {value} at t = {time} s (outputs must be finite numbers)")
            }
            Failure::Grid(e) => write!(f, "{e}"),
            Failure::Stalled { step, time, next } => write!(
                f,
                "step {step} from t = {time} s to {next} s does not advance time in doubles; the case cannot reach \
                 its stop time"
            ),
            Failure::Short { steps, planned, time, stop } => write!(
                f,
                "the run ended after {steps} of its {planned} steps at t = {time} s, not at stop_time {stop} s"
            ),
            Failure::Timeout { limit_s, time } => {
                write!(f, "timeout: the case took longer than {limit_s} s of wall clock (reached t = {time} s)")
            }
            Failure::Io(e) => write!(f, "cannot write output: {e}"),
            Failure::Cancelled => write!(f, "cancelled"),
        }
    }
}

impl From<FmiError> for Failure {
    fn from(e: FmiError) -> Self {
        Failure::Fmi(e)
    }
}
impl From<RecordError> for Failure {
    fn from(e: RecordError) -> Self {
        Failure::Io(e)
    }
}

/// How far a run got.
struct Progress {
    time: f64,
    steps: u64,
    metrics: Metrics,
}

/// One communication point: every Real output read must be finite (NaN and ±inf fail the case,
/// with the variable, the time and the value), then metrics, then the recorder.
fn record(
    plan: &Plan,
    readers: &Readers,
    at: Point,
    sample: &Sample,
    recorder: &mut dyn Recorder,
    metrics: &mut Metrics,
) -> Result<(), Failure> {
    for (i, r) in plan.recorded.iter().enumerate() {
        if let Slot::Real(j) = readers.slots[i] {
            let value = sample.reals[j];
            if !value.is_finite() {
                return Err(Failure::NonFinite { variable: r.name.clone(), time: at.time, value });
            }
        }
    }
    metrics.push(plan, readers, at.time, sample);
    recorder.sample(at, sample)?;
    for &i in &readers.fails {
        if let Slot::Bool(j) = readers.slots[i] {
            if sample.bools[j] {
                let v = plan.description().variable(&plan.recorded[i].name);
                let description = v.and_then(|v| v.description.clone()).unwrap_or_default();
                return Err(Failure::Flagged {
                    variable: plan.recorded[i].name.clone(),
                    description,
                    time: at.time,
                    logged: None,
                });
            }
        }
    }
    Ok(())
}

/// The step loop. Mirrors fmpy's Co-Simulation master: communication points
/// `t_k = start + k*step` (computed, not accumulated) of the plan's [`Grid`], step sizes
/// `t_{k+1} - t_k`, the last one ending at the stop time (a short one if the FMU accepts
/// variable steps). It ends after the grid's step count, at the stop time; a step that would
/// not advance time fails the case. An FMU that ends the simulation itself (fmi2Discard with
/// fmi2Terminated) is sampled once more at fmi2LastSuccessfulTime if that is past the step's
/// start.
fn simulate(
    inst: &mut impl Simulator,
    plan: &Plan,
    case: &Case,
    recorder: &mut dyn Recorder,
    cancel: &AtomicBool,
    p: &mut Progress,
) -> Result<End, Failure> {
    let grid = Grid::new(plan.start_time, plan.stop_time, plan.step).map_err(Failure::Grid)?;
    let (t0, stop) = (grid.start_s, grid.stop_s);
    let wall = Instant::now();
    let readers = Readers::new(plan);
    let mut sample = readers.sample();
    let input_vrs: Vec<u32> = plan.inputs.iter().map(|i| i.value_reference).collect();
    let mut input_vals = vec![0.0; input_vrs.len()];

    inst.setup_experiment(None, t0, Some(stop))?;
    set_values(inst, plan, &case.assignments)?;
    apply_inputs(inst, plan, t0, &input_vrs, &mut input_vals)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;

    let mut next_event = 0;
    readers.read(inst, &mut sample)?;
    record(plan, &readers, Point { time: t0, step: 0, edge: true }, &sample, recorder, &mut p.metrics)?;
    p.time = t0;
    for k in 0..grid.steps {
        let t = grid.time(k);
        if cancel.load(Ordering::Relaxed) {
            return Err(Failure::Cancelled);
        }
        if let Some(limit) = plan.timeout {
            if wall.elapsed() > limit {
                return Err(Failure::Timeout { limit_s: limit.as_secs_f64(), time: t });
            }
        }
        while next_event < plan.events.len() && grid.at_or_before(plan.events[next_event].time, t) {
            set_values(inst, plan, &plan.events[next_event].set)?;
            next_event += 1;
        }
        if !plan.inputs.is_empty() {
            apply_inputs(inst, plan, t, &input_vrs, &mut input_vals)?;
        }
        let next = grid.time(k + 1);
        if next.partial_cmp(&t) != Some(std::cmp::Ordering::Greater) {
            return Err(Failure::Stalled { step: k, time: t, next });
        }
        match inst.do_step(t, next - t) {
            Ok(()) => {}
            Err(e) if e.status() == Some(fmi2::Status::Discard) && inst.terminated().unwrap_or(false) => {
                // The FMU ended the simulation (terminateSimulation): keep what it reached. As
                // fmpy does, the outputs at fmi2LastSuccessfulTime are the last sample, when the
                // FMU got past t (one that refused the step is still at t, sampled already).
                let reached = inst.last_successful_time()?;
                if reached > t && grid.at_or_before(reached, next) {
                    p.time = reached;
                    p.steps = k + 1;
                    readers.read(inst, &mut sample)?;
                    let at = Point { time: reached, step: k + 1, edge: true };
                    record(plan, &readers, at, &sample, recorder, &mut p.metrics)?;
                }
                return Ok(End::Terminated);
            }
            Err(e) => return Err(e.into()),
        }
        p.time = next;
        p.steps = k + 1;
        readers.read(inst, &mut sample)?;
        let at = Point { time: next, step: k + 1, edge: k + 1 == grid.steps };
        record(plan, &readers, at, &sample, recorder, &mut p.metrics)?;
    }
    // The loop's own count and the last point of the grid: a run that did not get there is
    // not at its stop time, whatever its time says.
    if p.steps != grid.steps || p.time != stop {
        return Err(Failure::Short { steps: p.steps, planned: grid.steps, time: p.time, stop });
    }
    Ok(End::Stop)
}

/// What [`run`] reached: how the run ended, how far it got (`None`: it never started stepping)
/// and whether the recorder finished the recording.
struct Ran {
    end: Result<End, Failure>,
    progress: Option<Progress>,
    recorded: bool,
}

/// Instantiates (one FMU, or every instance of the system), then [`run_on`].
fn run(
    plan: &Plan,
    lib: &Loaded,
    case: &Case,
    recorder: &mut dyn Recorder,
    cancel: &AtomicBool,
    log: &mut Vec<String>,
) -> Ran {
    let unstarted = |e: FmiError| Ran { end: Err(e.into()), progress: None, recorded: false };
    match (plan.model.composite(), &plan.model.wiring) {
        (Some(composite), Some(wiring)) => {
            let grid = match Grid::new(plan.start_time, plan.stop_time, plan.step) {
                Ok(g) => g,
                Err(e) => return Ran { end: Err(Failure::Grid(e)), progress: None, recorded: false },
            };
            match Master::new(composite, wiring, lib, grid, &recorded_types(plan)) {
                Ok(m) => {
                    log.extend(wiring.warnings.iter().map(|w| format!("[fmurunner] warning: {w}")));
                    run_on(m, plan, "system", case, recorder, cancel, log)
                }
                Err(e) => unstarted(e),
            }
        }
        _ => match Instance::new(lib.libraries[0].clone(), &case.id, false) {
            Ok(i) => run_on(i, plan, &lib.libraries[0].model_identifier, case, recorder, cancel, log),
            Err(e) => unstarted(e),
        },
    }
}

/// The plan's recorded variables: (value reference, type).
fn recorded_types(plan: &Plan) -> Vec<(u32, VarType)> {
    plan.recorded.iter().map(|r| (r.value_reference, r.var_type)).collect()
}

/// Starts the recorder, simulates, terminates, finishes the recorder (not for a cancelled run);
/// the FMU's log lines go to `log`.
fn run_on(
    mut inst: impl Simulator,
    plan: &Plan,
    model_identifier: &str,
    case: &Case,
    recorder: &mut dyn Recorder,
    cancel: &AtomicBool,
    log: &mut Vec<String>,
) -> Ran {
    let unstarted = |f: Failure| Ran { end: Err(f), progress: None, recorded: false };
    if let Err(e) = recorder.start(plan, case, model_identifier) {
        return unstarted(e.into());
    }
    let mut p = Progress { time: plan.start_time, steps: 0, metrics: Metrics::new(plan) };
    let r = simulate(&mut inst, plan, case, recorder, cancel, &mut p);
    let fmu_log = inst.take_log();
    let r = r.map_err(|f| match f {
        Failure::Flagged { variable, description, time, .. } => {
            let logged = fmu_log.iter().rev().find(|l| !l.contains("[fmi2OK]")).cloned();
            Failure::Flagged { variable, description, time, logged }
        }
        f => f,
    });
    log.extend(fmu_log);
    let end = r.and_then(|end| inst.terminate().map(|()| end).map_err(Failure::Fmi));
    log.extend(inst.take_log());
    // A run that ended without a value for every metric did not do what the case asked of it.
    let end = end.and_then(|e| p.metrics.undefined(plan, p.time).map_or(Ok(e), Err));
    drop(inst);
    if matches!(end, Err(Failure::Cancelled)) {
        return Ran { end, progress: Some(p), recorded: false };
    }
    // The recording is finished either way: a failed case keeps what it reached, marked failed.
    let status = match &end {
        Ok(End::Stop) => "passed".to_string(),
        Ok(End::Terminated) => "passed (terminated by the FMU)".to_string(),
        Err(f) => format!("failed: {f}"),
    };
    let metrics = p.metrics.values(plan);
    let outcome = Outcome { status: &status, final_time_s: p.time, steps: p.steps, metrics: &metrics };
    let finished = recorder.finish(&outcome);
    // A recorder that failed on a sample may still finish, but what it holds is incomplete.
    let recorded = finished.is_ok() && !matches!(end, Err(Failure::Io(_)));
    let end = match (end, finished) {
        (Err(f), _) => Err(f),
        (Ok(_), Err(e)) => Err(e.into()),
        (Ok(e), Ok(())) => Ok(e),
    };
    Ran { end, progress: Some(p), recorded }
}

/// A run of a case: its summary row, the FMU's log lines (and the runner's, for a failure), and
/// whether the recording is complete (the recorder's `finish` succeeded on a run that was not
/// cancelled).
pub struct Execution {
    pub result: CaseResult,
    pub log: Vec<String>,
    pub recorded: bool,
}

/// Runs one case of `plan`, telling `recorder` its samples; writes no file of its own and never
/// panics on FMU misbehaviour. The metrics are reduced here, whatever the recorder.
pub fn execute(plan: &Plan, lib: &Loaded, case: &Case, recorder: &mut dyn Recorder, cancel: &AtomicBool) -> Execution {
    let wall = Instant::now();
    let mut result = CaseResult::unrun(plan, case, parameters(case), CaseStatus::Failed);
    let mut log = Vec::new();
    let ran = run(plan, lib, case, recorder, cancel, &mut log);
    if let Some(p) = &ran.progress {
        result.final_time_s = p.time;
        result.steps = p.steps;
    }
    match &ran.end {
        Ok(end) => {
            result.status = CaseStatus::Passed;
            result.end = end.as_str().into();
            result.metrics = ran.progress.as_ref().map(|p| p.metrics.values(plan)).unwrap_or_default();
        }
        Err(Failure::Cancelled) => {
            result.status = CaseStatus::Cancelled;
            result.error = Some("cancelled".into());
            result.end = "cancelled".into();
        }
        Err(f) => {
            result.error = Some(f.to_string());
            result.end = "failed".into();
            result.output_full = matches!(f, Failure::Io(e) if e.storage_full);
            log.push(failure_line(case, &f.to_string()));
        }
    }
    result.wall_time_s = wall.elapsed().as_secs_f64();
    Execution { result, log, recorded: ran.recorded }
}

/// Runs one case of `plan` into `out` (the batch path): records it into `<id>.mcap` (every
/// `output_every`-th sample, or none under `log_samples: false`), then writes `<id>.log` and
/// `cases/<id>.json`. Never panics on FMU misbehaviour, and leaves either the whole files of the
/// case or none of them.
pub fn run_case(plan: &Plan, lib: &Loaded, case: &Case, out: &Path, cancel: &AtomicBool) -> CaseResult {
    let mcap_final = mcap_path(out, &case.id);
    let mcap_tmp = temp_name(&mcap_final);
    let mut recorder = McapRecorder::new(&mcap_tmp, plan.log_samples.then_some(plan.output_every));
    let Execution { mut result, log, recorded } = execute(plan, lib, case, &mut recorder, cancel);
    drop(recorder); // closes an unfinished file before it is removed
    if result.status == CaseStatus::Cancelled {
        let _ = fs::remove_file(&mcap_tmp);
        return result;
    }
    // Rename what is complete: the MCAP (if finished), the log, then the record last.
    keep_if_complete(&mut result, recorded, &mcap_tmp, &mcap_final);
    write_log(&mut result, &log, &log_path(out, &case.id));
    write_record(&mut result, &record_path(out, &case.id));
    result
}

/// The runner's line in a failed case's log.
fn failure_line(case: &Case, error: &str) -> String {
    format!("[fmurunner] case {} failed: {error}", case.id)
}

/// Writes the files of a case that failed where [`run_case`] could not say so itself (its process
/// died, or was killed at its time limit): no MCAP (an earlier one is removed, as for a failed
/// recording), `log` and the runner's line as `<id>.log`, and the failed record. `wall_time_s`
/// is the time the case took.
pub fn record_failure(
    plan: &Plan,
    case: &Case,
    out: &Path,
    error: String,
    mut log: Vec<String>,
    wall_time_s: f64,
) -> CaseResult {
    let mut result = CaseResult::unrun(plan, case, parameters(case), CaseStatus::Failed);
    log.push(failure_line(case, &error));
    result.error = Some(error);
    result.end = "failed".into();
    result.wall_time_s = wall_time_s;
    let _ = fs::remove_file(mcap_path(out, &case.id));
    write_log(&mut result, &log, &log_path(out, &case.id));
    write_record(&mut result, &record_path(out, &case.id));
    result
}

/// Renames the finished file `tmp` to `path`; removes both when the recording is incomplete.
fn keep_if_complete(result: &mut CaseResult, complete: bool, tmp: &Path, path: &Path) {
    if !complete {
        let _ = fs::remove_file(tmp);
        let _ = fs::remove_file(path);
    } else if let Err(e) = fs::rename(tmp, path) {
        let _ = fs::remove_file(tmp);
        result.status = CaseStatus::Failed;
        result.error = Some(format!("cannot rename {}: {e}", tmp.display()));
        result.output_full |= storage_full(&e);
    }
}

fn write_log(result: &mut CaseResult, log: &[String], path: &Path) {
    let mut text = log.join("\n");
    text.push('\n');
    if let Err(e) = write_atomic(path, text.as_bytes()) {
        result.status = CaseStatus::Failed;
        result.error = Some(format!("cannot write the case log: {e}"));
        result.output_full |= storage_full(&e);
    }
}

fn write_record(result: &mut CaseResult, path: &Path) {
    if let Err(e) =
        serde_json::to_vec_pretty(&*result).map_err(std::io::Error::other).and_then(|j| write_atomic(path, &j))
    {
        result.status = CaseStatus::Failed;
        result.error = Some(format!("cannot write the case record: {e}"));
        result.output_full |= storage_full(&e);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A metric reduces only the samples where its output is defined: `final` is the last
    /// sample's value or none, the others need one defined sample, the integral spans only
    /// intervals with both ends defined.
    #[test]
    fn a_metric_reduces_only_its_defined_samples() {
        let kinds = [MetricKind::Final, MetricKind::Min, MetricKind::Max, MetricKind::Mean, MetricKind::Integral];
        let mut never = Acc::new();
        for t in 0..5 {
            never.push(t as f64, 0.0, false);
        }
        assert!(kinds.iter().all(|&k| never.get(k).is_none()), "a never defined output has no metric at all");

        let mut a = Acc::new();
        for (t, v, defined) in
            [(0.0, 0.0, false), (1.0, 2.0, true), (2.0, 4.0, true), (3.0, 0.0, false), (4.0, 6.0, true)]
        {
            a.push(t, v, defined);
        }
        assert_eq!(a.get(MetricKind::Final), Some(6.0));
        assert_eq!(
            (a.get(MetricKind::Min), a.get(MetricKind::Max), a.get(MetricKind::Mean)),
            (Some(2.0), Some(6.0), Some(4.0))
        );
        assert_eq!(a.get(MetricKind::Integral), Some(3.0), "only [1, 2] has both ends defined");
        a.push(5.0, 0.0, false);
        assert_eq!(a.get(MetricKind::Final), None, "undefined at the end: no final value");
        assert_eq!(a.get(MetricKind::Max), Some(6.0));
    }
}
