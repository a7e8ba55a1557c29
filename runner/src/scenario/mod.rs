//! Scenarios: the YAML file ([`model`]), its expansion into cases ([`expand`]) and the checks
//! against the model description ([`validate`]), giving a [`Plan`].
// The checks below are written `!(x > y)` on purpose: a NaN must fail them. The errors carry the
// YAML spans of every issue found and are returned once per scenario load, not on a hot path.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::result_large_err)]

pub mod expand;
pub mod grid;
pub mod model;
pub mod pose;
pub mod validate;

use std::path::{Path, PathBuf};
use std::time::Duration;

pub use model::{Compression, Format, MetricKind, ScenarioFile, Value};
pub use validate::{Issue, Typed};

use crate::fmu::{Fmu, ModelDescription, OpenError, VarType};
use crate::system::{Member, Model};
use validate::{issue_at, lookup};

#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error("cannot read scenario {path}: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    #[error("scenario {path} is not a valid scenario file:\n{message}")]
    Yaml { path: PathBuf, message: String },
    #[error("scenario {path} does not match the FMU:\n{}", .issues.iter().map(|i| format!("  {i}")).collect::<Vec<_>>().join("\n"))]
    Invalid { path: PathBuf, issues: Vec<Issue> },
    #[error("scenario {scenario}: FMU {fmu} (line {line}): {source}")]
    Fmu { scenario: PathBuf, fmu: PathBuf, line: u64, source: OpenError },
    #[error("scenario {scenario} (line {line}): {source}")]
    Ssp { scenario: PathBuf, line: u64, source: crate::system::ssp::SspError },
}

impl PlanError {
    /// Process exit code for this error: 2 for the scenario, 3 for the FMU.
    pub fn exit_code(&self) -> i32 {
        match self {
            PlanError::Fmu { .. } => 3,
            _ => 2,
        }
    }
}

/// A variable the plan touches, resolved against the model description.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct VarRef {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub unit: Option<String>,
}

/// A value for a variable.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Assignment {
    pub var: usize,
    pub name: String,
    pub value: Typed,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct PlannedEvent {
    pub time: f64,
    pub set: Vec<Assignment>,
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct InputTable {
    pub var: usize,
    pub name: String,
    pub value_reference: u32,
    /// (time_s, value), non-decreasing in time.
    pub points: Vec<(f64, f64)>,
}

impl InputTable {
    /// Piecewise-linear value at `t`, held constant before the first and after the last point.
    pub fn at(&self, t: f64) -> f64 {
        let p = &self.points;
        if t <= p[0].0 {
            return p[0].1;
        }
        for w in p.windows(2) {
            let ((t0, v0), (t1, v1)) = (w[0], w[1]);
            if t <= t1 {
                return if t1 > t0 { v0 + (v1 - v0) * (t - t0) / (t1 - t0) } else { v1 };
            }
        }
        p[p.len() - 1].1
    }
}

#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct MetricSpec {
    /// Index into `Plan::recorded`.
    pub recorded: usize,
    pub kind: MetricKind,
    /// Column name: `<variable>.<kind>`.
    pub column: String,
}

/// One case: its stable id and every value it gives before initialisation.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Case {
    pub index: usize,
    pub id: String,
    pub name: Option<String>,
    pub assignments: Vec<Assignment>,
}

/// A checked, expanded scenario, ready to run.
pub struct Plan {
    pub scenario_path: PathBuf,
    pub scenario_text: String,
    /// The FMU, or the system of FMUs, every case runs.
    pub model: Model,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    /// Record every `output_every` communication steps (and the last point).
    pub output_every: u64,
    pub timeout: Option<Duration>,
    /// Per-case memory limit, bytes (`memory_limit_mb`); needs process isolation.
    pub memory_limit_bytes: Option<u64>,
    pub format: Format,
    pub compression: Compression,
    /// Per-step messages are written (false: metrics only).
    pub log_samples: bool,
    pub recorded: Vec<VarRef>,
    pub events: Vec<PlannedEvent>,
    pub inputs: Vec<InputTable>,
    pub metrics: Vec<MetricSpec>,
    /// Names of every variable some case assigns, in order of first appearance (summary columns).
    pub parameter_columns: Vec<String>,
    pub cases: Vec<Case>,
    /// Hash of the scenario text, FMU GUID and runner version: a rerun skips a case only if its
    /// record carries the same fingerprint.
    pub fingerprint: String,
    /// The vehicle's pose (`pose:`), its variables among `recorded`: the case files get the
    /// Foxglove channels `/tf` and `/track`.
    pub pose: Option<pose::PoseSpec>,
}

impl Plan {
    /// The model description of the plan's FMU, or the composite one of its system.
    pub fn description(&self) -> &ModelDescription {
        self.model.description()
    }

    /// Reads, parses, opens the FMU it names, checks and expands a scenario file.
    pub fn from_yaml_file(path: &Path) -> Result<Plan, PlanError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| PlanError::Read { path: path.to_path_buf(), source })?;
        Self::from_yaml_str(&text, path)
    }

    /// As [`Self::from_yaml_file`], with the text given; `path` locates the FMU and names errors.
    pub fn from_yaml_str(text: &str, path: &Path) -> Result<Plan, PlanError> {
        let file: ScenarioFile = serde_saphyr::from_str(text)
            .map_err(|e| PlanError::Yaml { path: path.to_path_buf(), message: e.to_string() })?;
        let base = path.parent().unwrap_or(Path::new("."));
        let open = |f: &serde_saphyr::Spanned<String>| {
            let fmu_path = base.join(&f.value);
            Fmu::open(&fmu_path).map_err(|source| PlanError::Fmu {
                scenario: path.to_path_buf(),
                fmu: fmu_path.clone(),
                line: f.referenced.line(),
                source,
            })
        };
        let invalid = |issues| PlanError::Invalid { path: path.to_path_buf(), issues };
        let twice = set_twice(&file);
        if !twice.is_empty() {
            return Err(invalid(twice));
        }
        let mut file = file;
        let model = match (&file.fmu, &file.system) {
            (Some(f), None) => Model::single(open(f)?),
            (None, Some(sys)) => match &sys.ssp {
                None => {
                    let mut members = Vec::new();
                    for (name, inst) in &sys.instances.0 {
                        members.push(Member { name: name.value.clone(), fmu: open(&inst.fmu)? });
                    }
                    let written: Vec<(String, String)> =
                        sys.connections.iter().map(|c| (c.from.value.clone(), c.to.value.clone())).collect();
                    let place = |at: Option<(usize, u8)>| match at {
                        Some((k, end)) => {
                            let c = &sys.connections[k];
                            let s = if end == 0 { &c.from } else { &c.to };
                            (s.referenced.line(), s.referenced.column(), "in system.connections".to_string())
                        }
                        None => (0, 0, "in system.instances".to_string()),
                    };
                    system_model(sys, members, &written, &place).map_err(invalid)?
                }
                Some(ssp_name) => {
                    let (model, ssp) = ssp_model(sys, ssp_name, base, path)?;
                    // The archive's bindings and experiment are the defaults of the scenario's.
                    let mut params: Vec<(serde_saphyr::Spanned<String>, Value)> = ssp
                        .parameters
                        .into_iter()
                        .map(|(n, v)| (serde_saphyr::Spanned { value: n, ..ssp_name.clone() }, v))
                        .collect();
                    params.append(&mut file.parameters.0);
                    file.parameters.0 = params;
                    file.start_time = file.start_time.or(ssp.start_time);
                    file.stop_time = file.stop_time.or(ssp.stop_time);
                    model
                }
            },
            (Some(f), Some(_)) => {
                return Err(invalid(vec![issue_at(
                    f,
                    "a scenario runs either one `fmu` or a `system` of instances, not both".into(),
                )]))
            }
            (None, None) => {
                return Err(invalid(vec![Issue {
                    line: 0,
                    column: 0,
                    message: "the scenario names no `fmu` (or `system` of instances) to run".into(),
                }]))
            }
        };
        build(file, text, path, model)
    }
}

/// The system of an SSP archive: its components (FMUs extracted from it and opened), checked and
/// wired like a system of the scenario file, and what the archive says besides.
fn ssp_model(
    sys: &model::SystemFile,
    ssp_name: &serde_saphyr::Spanned<String>,
    base: &Path,
    path: &Path,
) -> Result<(Model, crate::system::ssp::SspSystem), PlanError> {
    use crate::system::ssp;
    let line = ssp_name.referenced.line();
    let invalid = |issues| PlanError::Invalid { path: path.to_path_buf(), issues };
    if !sys.instances.0.is_empty() || !sys.connections.is_empty() {
        return Err(invalid(vec![issue_at(
            ssp_name,
            "system.ssp gives the instances and connections; system.instances and system.connections must be left out"
                .into(),
        )]));
    }
    let ssp_path = base.join(&ssp_name.value);
    let ssp_err = |source| PlanError::Ssp { scenario: path.to_path_buf(), line, source };
    let archive = ssp::read(&ssp_path).map_err(ssp_err)?;
    let dir = tempfile::Builder::new().prefix("fmurunner-ssp-").tempdir().map_err(|e| {
        ssp_err(ssp::SspError { path: ssp_path.clone(), message: format!("cannot create a temporary folder: {e}") })
    })?;
    let mut members = Vec::new();
    for (i, c) in archive.components.iter().enumerate() {
        // A folder by index: a component's name comes from the archive and is checked later.
        let sub = dir.path().join(i.to_string());
        let _ = std::fs::create_dir_all(&sub);
        let file = ssp::extract_fmu(&ssp_path, &c.source, &sub).map_err(ssp_err)?;
        let named = ssp_path.join(&c.source);
        let mut fmu = Fmu::open(&file).map_err(|source| PlanError::Fmu {
            scenario: path.to_path_buf(),
            fmu: named.clone(),
            line,
            source,
        })?;
        fmu.path = named;
        members.push(Member { name: c.name.clone(), fmu });
    }
    let here = (ssp_name.referenced.line(), ssp_name.referenced.column());
    let place = |at: Option<(usize, u8)>| match at {
        Some((k, _)) => {
            let (from, to) = &archive.connections[k];
            (here.0, here.1, format!("in {} (SystemStructure.ssd, connection {from} -> {to})", ssp_path.display()))
        }
        None => (here.0, here.1, format!("in {} (SystemStructure.ssd, its components)", ssp_path.display())),
    };
    let model = system_model(sys, members, &archive.connections, &place).map_err(invalid)?;
    Ok((model, archive))
}

/// Checks a system's instances and connections and wires them ([`crate::system::assemble`]);
/// `place` gives the line, column and context for a message: of a connection's end (its index
/// and end), or with `None` of the system's source when an instance is not in the YAML.
fn system_model(
    sys: &model::SystemFile,
    members: Vec<Member>,
    written: &[(String, String)],
    place: &dyn Fn(Option<(usize, u8)>) -> (u64, u64, String),
) -> Result<Model, Vec<Issue>> {
    let mut issues = Vec::new();
    if members.is_empty() {
        issues.push(Issue { line: 0, column: 0, message: "the system has no instance".into() });
    }
    let mut multiples = Vec::new();
    for m in &members {
        let spanned = sys.instances.0.iter().find(|(n, _)| n.value == m.name);
        let ok = !m.name.is_empty() && m.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok {
            let message =
                format!("instance name '{}' must be letters, digits and '_' (it prefixes the variables)", m.name);
            issues.push(match spanned {
                Some((n, _)) => issue_at(n, message),
                None => {
                    // An instance of an SSP archive: the archive's place in the scenario.
                    let (line, column, context) = place(None);
                    Issue { line, column, message: format!("{context}: {message}") }
                }
            });
        }
        multiples.push(match spanned.and_then(|(_, i)| i.step_multiple.as_ref()) {
            None => 1,
            Some(d) if d.value >= 1 && d.value <= 1_000_000 => d.value as u64,
            Some(d) => {
                issues.push(issue_at(
                    d,
                    format!("step_multiple of '{}' must be a whole number from 1 to 1000000, got {}", m.name, d.value),
                ));
                1
            }
        });
    }
    if !issues.is_empty() {
        return Err(issues);
    }
    let texts: Vec<crate::system::ConnectionText> =
        written.iter().map(|(from, to)| crate::system::ConnectionText { from, to }).collect();
    match crate::system::assemble(&members, &multiples, &texts, sys.algorithm, sys.parallel, sys.loops) {
        Ok(wiring) => Ok(Model::system(members, wiring)),
        Err(found) => Err(found
            .into_iter()
            .map(|w| match w.connection {
                Some(k) => {
                    let (line, column, context) = place(Some((k, w.end)));
                    Issue { line, column, message: format!("{context}: {}", w.message) }
                }
                None => Issue { line: 0, column: 0, message: w.message },
            })
            .collect()),
    }
}

/// The longest per-case wall-time limit a scenario may set, s (about 31 years).
pub const MAX_TIMEOUT_S: f64 = 1e9;
/// The smallest and largest per-case memory limits a scenario may set, MiB: below 16 MiB the
/// runner's own process cannot start; above 2^40 MiB (1 EiB) is no limit at all.
pub const MEMORY_LIMIT_MB: (f64, f64) = (16.0, 1_099_511_627_776.0);

/// The most cases a plan may have unless the scenario's `max_cases` says otherwise: a plan of
/// 100,000 cases takes about 0.12 GB and 5 s to make, one of a million 1.4 GB and 47 s, in the
/// runner and again in each case worker (docs/reliability.md, "Plans and time grids").
pub const DEFAULT_MAX_CASES: u64 = 100_000;
/// The highest `max_cases` a scenario may set.
pub const MAX_CASES_CEILING: u64 = 1 << 32;
/// The most communication steps per case unless the scenario's `max_steps` says otherwise.
pub const DEFAULT_MAX_STEPS: u64 = 1_000_000_000;
/// The highest `max_steps` a scenario may set (2^53: `k step` stays exact in `k`).
pub const MAX_STEPS_CEILING: u64 = 1 << 53;

/// A limit the scenario may set (`max_cases`, `max_steps`): its value, or `default`; a value
/// outside 1 ..= the ceiling is an issue (and the default is used).
fn limit(given: &Option<serde_saphyr::Spanned<i64>>, key: &str, default: u64, issues: &mut Vec<Issue>) -> u64 {
    let ceiling = if key == "max_cases" { MAX_CASES_CEILING } else { MAX_STEPS_CEILING };
    match given {
        None => default,
        Some(v) if v.value >= 1 && v.value as u64 <= ceiling => v.value as u64,
        Some(v) => {
            issues.push(issue_at(v, format!("{key} must be a whole number from 1 to {ceiling}, got {}", v.value)));
            default
        }
    }
}

/// A variable given a value both in `parameters` and in the matrix (an axis or a named case):
/// one issue per such name, at the matrix's entry, naming both places. (Without it the matrix
/// would override the constant without a word.) An SSP archive's bindings are defaults, merged
/// into `parameters` later, so the matrix may override those.
fn set_twice(file: &ScenarioFile) -> Vec<Issue> {
    let mut out = Vec::new();
    let mut check = |n: &serde_saphyr::Spanned<String>, role: &str| {
        if let Some((p, _)) = file.parameters.0.iter().find(|(p, _)| p.value == n.value) {
            out.push(Issue {
                line: n.referenced.line(),
                column: n.referenced.column(),
                message: format!(
                    "'{}' is set twice: in parameters (line {}, column {}) and in {role}; give it in one place (a value in parameters is the same for every case, the matrix varies it)",
                    n.value,
                    p.referenced.line(),
                    p.referenced.column()
                ),
            });
        }
    };
    for (n, _) in &file.matrix.product.0 {
        check(n, "matrix.product");
    }
    for (n, _) in &file.matrix.zip.0 {
        check(n, "matrix.zip");
    }
    for c in &file.matrix.cases {
        for (n, _) in &c.set.0 {
            check(n, &format!("matrix.cases '{}'", c.name.value));
        }
    }
    out
}

/// The number of cases of a matrix: named cases x the product axes' lengths x zipped rows, or
/// `None` if it does not fit in 64 bits.
fn case_count<V>(named: usize, product: &[(String, Vec<V>)], zipped: usize) -> Option<u64> {
    let mut n = (named as u64).checked_mul(zipped as u64)?;
    for (_, values) in product {
        n = n.checked_mul(values.len() as u64)?;
    }
    Some(n)
}

/// Where a value of the scenario came from: line and column, and the part (`parameters`,
/// `matrix.product`, ...).
struct Place {
    line: u64,
    column: u64,
    role: String,
}

/// A value outside its variable's declared range, at `place` (in `places`): the first case that
/// has it, how many cases do, and what is wrong.
struct OutOfRange {
    place: usize,
    case: String,
    cases: usize,
    message: String,
}

fn build(file: ScenarioFile, text: &str, path: &Path, model: Model) -> Result<Plan, PlanError> {
    let md = model.description();
    let mut issues: Vec<Issue> = Vec::new();
    // A connected input takes its value from its source only.
    let driven = |i: usize, role: &str| {
        model.driven_by(i).map(|c| {
            format!("in {role}: '{}' is driven by the connection {}; an input takes one source", c.to.name, c.label())
        })
    };
    let no_loc = |m: String| Issue { line: 0, column: 0, message: m };
    let de = &md.default_experiment;

    // Time grid.
    let start_time = file.start_time.or(de.start_time).unwrap_or(0.0);
    let stop_time = match file.stop_time.or(de.stop_time) {
        Some(s) => s,
        None => {
            issues.push(no_loc("no stop_time given and the FMU has no DefaultExperiment stopTime".into()));
            start_time
        }
    };
    let step = match file.step.as_ref().map(|s| s.value).or(de.step_size) {
        Some(s) if s > 0.0 && s.is_finite() => s,
        Some(s) => {
            let m = format!("step must be a positive number of seconds, got {s}");
            issues.push(match &file.step {
                Some(sp) => issue_at(sp, m),
                None => no_loc(m),
            });
            1.0
        }
        None => {
            issues.push(no_loc("no step given and the FMU has no DefaultExperiment stepSize".into()));
            1.0
        }
    };
    let step_issue = |m: String| match &file.step {
        Some(sp) => issue_at(sp, m),
        None => no_loc(m),
    };
    let max_steps = limit(&file.max_steps, "max_steps", DEFAULT_MAX_STEPS, &mut issues);
    // The grid every case walks (and its step count), planned once; `None` if it cannot be.
    let time_grid = match grid::Grid::new(start_time, stop_time, step) {
        Ok(g) if g.steps > max_steps => {
            issues.push(step_issue(format!(
                "(stop_time - start_time) / step = ({stop_time} - {start_time}) / {step} is {} communication steps, \
                 more than max_steps ({max_steps}); set max_steps (up to {MAX_STEPS_CEILING}) to plan more",
                g.steps
            )));
            None
        }
        Ok(g) => Some(g),
        Err(grid::GridError::Bounds { .. }) => {
            issues.push(no_loc(format!("stop_time ({stop_time}) must be after start_time ({start_time})")));
            None
        }
        Err(e) => {
            issues.push(step_issue(e.to_string()));
            None
        }
    };
    let n_steps = time_grid.map_or(0, |g| g.steps);
    if !md.co_simulation.can_handle_variable_communication_step_size && time_grid.is_some_and(|g| !g.whole) {
        issues.push(step_issue(format!(
            "the FMU cannot handle variable communication step sizes (canHandleVariableCommunicationStepSize is false), so stop_time - start_time ({}) must be a whole multiple of step ({step})",
            stop_time - start_time
        )));
    }
    let output_every = match &file.output_interval {
        None => 1,
        Some(oi) => {
            let r = oi.value / step;
            if !(r >= 1.0) || (r - r.round()).abs() > 1e-9 * r {
                issues.push(issue_at(
                    oi,
                    format!("output_interval ({}) must be a positive whole multiple of step ({step})", oi.value),
                ));
                1
            } else {
                r.round() as u64
            }
        }
    };
    if let Some(t) = file.timeout_s {
        if !(t > 0.0 && t <= MAX_TIMEOUT_S) {
            issues.push(no_loc(format!(
                "timeout_s must be a positive number of seconds up to {MAX_TIMEOUT_S:e}, got {t}"
            )));
        }
    }

    let memory_limit_bytes = match &file.memory_limit_mb {
        None => None,
        Some(m) if m.value >= MEMORY_LIMIT_MB.0 && m.value <= MEMORY_LIMIT_MB.1 => {
            Some((m.value * 1024.0 * 1024.0) as u64)
        }
        Some(m) => {
            issues.push(issue_at(
                m,
                format!(
                    "memory_limit_mb must be a number of MiB from {} to {:e}, got {}",
                    MEMORY_LIMIT_MB.0, MEMORY_LIMIT_MB.1, m.value
                ),
            ));
            None
        }
    };

    // Recorded variables.
    let mut recorded: Vec<VarRef> = Vec::new();
    let push_rec = |v: &crate::fmu::ScalarVariable, recorded: &mut Vec<VarRef>| -> usize {
        if let Some(i) = recorded.iter().position(|r| r.name == v.name) {
            return i;
        }
        recorded.push(VarRef {
            name: v.name.clone(),
            value_reference: v.value_reference,
            var_type: v.var_type,
            unit: v.unit.clone(),
        });
        recorded.len() - 1
    };
    match &file.outputs {
        None => {
            for v in md.output_variables() {
                push_rec(v, &mut recorded);
            }
        }
        Some(list) => {
            for n in list {
                match lookup(md, n, "outputs") {
                    Ok((_, v)) => {
                        push_rec(v, &mut recorded);
                    }
                    Err(i) => issues.push(i),
                }
            }
        }
    }

    // A system's connections are recorded too, as their destinations receive them.
    if let Some(w) = &model.wiring {
        for c in &w.connections {
            if let Some(v) = md.variable(&c.to.name) {
                push_rec(v, &mut recorded);
            }
        }
    }

    // Metrics (their variables are recorded too).
    let mut metrics = Vec::new();
    for (n, kinds) in &file.metrics.0 {
        match lookup(md, n, "metrics") {
            Ok((_, v)) if v.var_type == VarType::String => {
                issues.push(issue_at(n, format!("metrics need a numeric variable; '{}' is a String", v.name)))
            }
            Ok((_, v)) => {
                let r = push_rec(v, &mut recorded);
                for k in kinds {
                    metrics.push(MetricSpec { recorded: r, kind: *k, column: format!("{}.{}", v.name, k.as_str()) });
                }
                // The output that says where this one is defined (docs/fmu/README.md).
                if let Some(by) = v.defined_when.as_ref().and_then(|d| md.variable(d)) {
                    push_rec(by, &mut recorded);
                }
            }
            Err(i) => issues.push(i),
        }
    }
    // The outputs that fail a case when true are read at every communication point.
    for v in md.output_variables().filter(|v| v.fails_case) {
        push_rec(v, &mut recorded);
    }
    // The pose's variables are recorded too (after every other, so the channels of a scenario
    // that records them already keep their fields and order).
    let pose = match &file.pose {
        None => None,
        Some(p) => match pose::check(p, md) {
            Ok((frame, vars, track_every)) => {
                let at: Vec<usize> = vars.iter().map(|v| push_rec(v, &mut recorded)).collect();
                Some(pose::PoseSpec {
                    frame,
                    recorded: [at[0], at[1], at[2], at[3], at[4], at[5]],
                    variables: std::array::from_fn(|k| vars[k].name.clone()),
                    track_every,
                })
            }
            Err(mut found) => {
                issues.append(&mut found);
                None
            }
        },
    };

    // Values before initialisation, each with the place it came from (an index into `places`).
    let mut places: Vec<Place> = Vec::new();
    let mut place = |line: u64, column: u64, role: &str| -> usize {
        places.push(Place { line, column, role: role.to_string() });
        places.len() - 1
    };
    let resolve_set = |map: &model::SpannedMap<Value>,
                       role: &str,
                       issues: &mut Vec<Issue>,
                       place: &mut dyn FnMut(u64, u64, &str) -> usize|
     -> Vec<(String, (Value, usize))> {
        let mut out = Vec::new();
        for (n, v) in &map.0 {
            match lookup(md, n, role) {
                Ok((i, var)) => {
                    if let Some(m) = driven(i, role) {
                        issues.push(issue_at(n, m));
                    } else if let Err(m) = validate::check_settable_at_start(var) {
                        issues.push(issue_at(n, format!("in {role}: {m}")));
                    } else if let Err(m) = validate::typed(var, v) {
                        issues.push(issue_at(n, format!("in {role}: {m}")));
                    } else {
                        // A scalar value is on its key's line.
                        let at = place(n.referenced.line(), n.referenced.column(), role);
                        out.push((n.value.clone(), (v.clone(), at)));
                    }
                }
                Err(i) => issues.push(i),
            }
        }
        out
    };
    let base = resolve_set(&file.parameters, "parameters", &mut issues, &mut place);
    let axes = |map: &model::SpannedMap<Vec<serde_saphyr::Spanned<Value>>>,
                role: &str,
                issues: &mut Vec<Issue>,
                place: &mut dyn FnMut(u64, u64, &str) -> usize|
     -> Vec<(String, Vec<(Value, usize)>)> {
        let mut out = Vec::new();
        for (n, values) in &map.0 {
            match lookup(md, n, role) {
                Ok((i, var)) => {
                    if let Some(m) = driven(i, role) {
                        issues.push(issue_at(n, m));
                        continue;
                    }
                    if let Err(m) = validate::check_settable_at_start(var) {
                        issues.push(issue_at(n, format!("in {role}: {m}")));
                        continue;
                    }
                    if values.is_empty() {
                        issues.push(issue_at(n, format!("in {role}: axis '{}' has no values", n.value)));
                        continue;
                    }
                    let mut ok = true;
                    for v in values {
                        if let Err(m) = validate::typed(var, &v.value) {
                            issues.push(issue_at(v, format!("in {role}: {m}")));
                            ok = false;
                            break;
                        }
                    }
                    if ok {
                        let values = values
                            .iter()
                            .map(|v| (v.value.clone(), place(v.referenced.line(), v.referenced.column(), role)))
                            .collect();
                        out.push((n.value.clone(), values));
                    }
                }
                Err(i) => issues.push(i),
            }
        }
        out
    };
    let product_axes = axes(&file.matrix.product, "matrix.product", &mut issues, &mut place);
    let zip_axes = axes(&file.matrix.zip, "matrix.zip", &mut issues, &mut place);
    for (n, _) in &file.matrix.zip.0 {
        if file.matrix.product.0.iter().any(|(p, _)| p.value == n.value) {
            issues.push(issue_at(n, format!("'{}' is both a product axis and a zip axis", n.value)));
        }
    }
    let zipped = match expand::zip(&zip_axes) {
        Some(z) => z,
        None => {
            let lens: Vec<String> = zip_axes.iter().map(|(n, v)| format!("{n}: {}", v.len())).collect();
            issues.push(no_loc(format!("matrix.zip axes must all have the same length; got {}", lens.join(", "))));
            vec![Vec::new()]
        }
    };
    // (case name, its assignments)
    type Named = (Option<String>, Vec<(String, (Value, usize))>);
    let mut named: Vec<Named> = Vec::new();
    for c in &file.matrix.cases {
        if named.iter().any(|(n, _)| n.as_deref() == Some(c.name.value.as_str())) {
            issues.push(issue_at(&c.name, format!("duplicate case name '{}'", c.name.value)));
        }
        let set = resolve_set(&c.set, &format!("matrix.cases '{}'", c.name.value), &mut issues, &mut place);
        named.push((Some(c.name.value.clone()), set));
    }
    if named.is_empty() {
        named.push((None, Vec::new()));
    }
    // The case count, before a case is made (a matrix of a few lines can describe more cases
    // than memory holds).
    let max_cases = limit(&file.max_cases, "max_cases", DEFAULT_MAX_CASES, &mut issues);
    let count = case_count(named.len(), &product_axes, zipped.len());
    if count.is_none_or(|n| n > max_cases) {
        let mut factors: Vec<String> =
            product_axes.iter().map(|(n, v)| format!("matrix.product '{n}' ({} values)", v.len())).collect();
        if !zip_axes.is_empty() {
            factors.push(format!("matrix.zip ({} rows)", zipped.len()));
        }
        if !file.matrix.cases.is_empty() {
            factors.push(format!("matrix.cases ({} named cases)", named.len()));
        }
        let product = count.map_or_else(|| format!("more than {}", u64::MAX), |n| n.to_string());
        issues.push(no_loc(format!(
            "the matrix has {product} cases ({}), more than max_cases ({max_cases}); set max_cases (up to \
             {MAX_CASES_CEILING}) to plan more, or shard the study into several scenarios",
            factors.join(" x ")
        )));
    }

    // Events and inputs.
    let mut events = Vec::new();
    for ev in &file.events {
        let t = ev.time.value;
        if !(t >= start_time && t <= stop_time) {
            issues.push(issue_at(&ev.time, format!("event time {t} is outside [{start_time}, {stop_time}]")));
        }
        let mut set = Vec::new();
        for (n, v) in &ev.set.0 {
            match lookup(md, n, "events") {
                Ok((i, _)) if driven(i, "events").is_some() => {
                    issues.push(issue_at(n, driven(i, "events").unwrap_or_default()))
                }
                Ok((i, var)) => match validate::check_settable_in_run(var).and_then(|_| validate::typed(var, v)) {
                    Ok(value) => match validate::check_range(var, &value) {
                        Ok(()) => set.push(Assignment { var: i, name: var.name.clone(), value }),
                        Err(m) => issues.push(issue_at(n, format!("in events (t = {t} s): every case: {m}"))),
                    },
                    Err(m) => issues.push(issue_at(n, format!("in events: {m}"))),
                },
                Err(i) => issues.push(i),
            }
        }
        events.push(PlannedEvent { time: t, set });
    }
    events.sort_by(|a, b| a.time.total_cmp(&b.time)); // stable: equal times keep file order
    let mut inputs = Vec::new();
    for (n, points) in &file.inputs.0 {
        match lookup(md, n, "inputs") {
            Ok((i, _)) if driven(i, "inputs").is_some() => {
                issues.push(issue_at(n, driven(i, "inputs").unwrap_or_default()))
            }
            Ok((i, var)) => {
                if var.causality != crate::fmu::Causality::Input || var.var_type != VarType::Real {
                    issues.push(issue_at(n, format!(
                        "in inputs: '{}' is a {} with causality {}; input signals drive Real variables with causality input",
                        var.name, var.var_type.as_str(), var.causality.as_str())));
                } else if points.is_empty() {
                    issues.push(issue_at(n, format!("in inputs: the table for '{}' has no points", var.name)));
                } else if points.windows(2).any(|w| !(w[1][0] >= w[0][0]))
                    || points.iter().any(|p| !p[0].is_finite() || !p[1].is_finite())
                {
                    issues.push(issue_at(
                        n,
                        format!(
                            "in inputs: the table for '{}' must have finite values and non-decreasing times",
                            var.name
                        ),
                    ));
                } else if let Some((m, p)) =
                    points.iter().find_map(|p| validate::check_range(var, &Typed::Real(p[1])).err().map(|m| (m, p)))
                {
                    issues.push(issue_at(n, format!("in inputs (the point at t = {} s): every case: {m}", p[0])));
                } else {
                    inputs.push(InputTable {
                        var: i,
                        name: var.name.clone(),
                        value_reference: var.value_reference,
                        points: points.iter().map(|p| (p[0], p[1])).collect(),
                    });
                }
            }
            Err(i) => issues.push(i),
        }
    }

    if let Some(w) = &model.wiring {
        // An instance that steps every d-th point ends its last macro step at the stop time.
        for (spec, m) in w.instances.iter().zip(&model.members) {
            let fixed = !m.fmu.description.co_simulation.can_handle_variable_communication_step_size;
            if fixed && spec.step_multiple > 1 && n_steps > 0 && !n_steps.is_multiple_of(spec.step_multiple) {
                issues.push(no_loc(format!(
                    "instance '{}' cannot handle variable communication step sizes, so the {n_steps} communication \
                     steps must be a whole multiple of its step_multiple {}",
                    spec.name, spec.step_multiple
                )));
            }
        }
    }

    if !issues.is_empty() {
        return Err(PlanError::Invalid { path: path.to_path_buf(), issues });
    }

    // Expansion: named cases x product x zip; base < axes < named overrides. Each value is
    // checked against the variable's declared range once it is a case's: one message per place
    // in the file, naming the first case that has it.
    let rows = expand::product(&product_axes);
    let mut cases = Vec::new();
    let mut parameter_columns: Vec<String> = Vec::new();
    let mut out_of_range: Vec<OutOfRange> = Vec::new();
    for (name, overrides) in &named {
        for prow in &rows {
            for zrow in &zipped {
                let mut a: Vec<(String, Value)> = Vec::new();
                let mut from: Vec<usize> = Vec::new();
                for (k, (v, at)) in base.iter().chain(prow).chain(zrow).chain(overrides) {
                    if let Some(j) = a.iter().position(|(n, _)| n == k) {
                        a[j].1 = v.clone();
                        from[j] = *at;
                    } else {
                        a.push((k.clone(), v.clone()));
                        from.push(*at);
                    }
                }
                for (k, _) in &a {
                    if !parameter_columns.contains(k) {
                        parameter_columns.push(k.clone());
                    }
                }
                let index = cases.len();
                let id = expand::case_id(index, name.as_deref(), &a);
                let mut assignments = Vec::with_capacity(a.len());
                for ((k, v), at) in a.iter().zip(from) {
                    let var = md.variables.iter().position(|x| &x.name == k).expect("validated");
                    let value = validate::typed(&md.variables[var], v).expect("validated");
                    if let Err(message) = validate::check_range(&md.variables[var], &value) {
                        match out_of_range.iter_mut().find(|o| o.place == at) {
                            Some(o) => o.cases += 1,
                            None => out_of_range.push(OutOfRange { place: at, case: id.clone(), cases: 1, message }),
                        }
                    }
                    assignments.push(Assignment { var, name: k.clone(), value });
                }
                cases.push(Case { index, id, name: name.clone(), assignments });
            }
        }
    }
    if !out_of_range.is_empty() {
        let total = cases.len();
        let issues = out_of_range
            .into_iter()
            .map(|o| {
                let p = &places[o.place];
                let more = match o.cases {
                    1 => String::new(),
                    n => format!(" and {} more of the {total} cases", n - 1),
                };
                Issue {
                    line: p.line,
                    column: p.column,
                    message: format!("in {}: case {}{more}: {}", p.role, o.case, o.message),
                }
            })
            .collect();
        return Err(PlanError::Invalid { path: path.to_path_buf(), issues });
    }
    let fingerprint =
        format!("{:016x}", expand::fnv1a64(format!("{}\n{}\n{}", text, md.guid, env!("CARGO_PKG_VERSION")).as_bytes()));
    let format = file.format;
    let compression = file.compression;
    // Checked above; a value that still cannot be a Duration means no timeout, never a panic.
    let timeout = file.timeout_s.and_then(|t| Duration::try_from_secs_f64(t).ok());
    Ok(Plan {
        scenario_path: path.to_path_buf(),
        scenario_text: text.to_string(),
        model,
        start_time,
        stop_time,
        step,
        output_every,
        timeout,
        memory_limit_bytes,
        format,
        compression,
        log_samples: file.log_samples,
        recorded,
        events,
        inputs,
        metrics,
        parameter_columns,
        cases,
        fingerprint,
        pose,
    })
}
