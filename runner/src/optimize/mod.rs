//! `optimize`: for every case of a scenario's matrix, search continuous parameters (box bounds)
//! for the best value of one metric, with inequality constraints on other metrics. Generic over
//! FMUs: parameters, objective and constraints are variable names and metric columns.
//!
//! Method ([`nelder_mead`]): bounded Nelder–Mead in the unit cube of the bounds, with an exterior
//! quadratic penalty for the metric constraints. The penalised objective (minimised) is
//! `f(x) = s·J(x) + w·Σ_k (v_k(x)/c_k)²`, where `s = -1` to maximise and `+1` to minimise, `v_k` is
//! the violation of constraint `k` (`min - m` below a lower bound, `m - max` above an upper one,
//! zero when satisfied), `c_k = max(1, |bound|)` scales it, and `w` is `penalty.weight` (default
//! 1e3 times `|J(x0)|`, so a violation of 1 % of the bound costs about a tenth of the objective).
//! A failed evaluation (the FMU fails, a metric is NaN) scores +∞ and the search avoids it.
//! Every evaluation is one run of the case with the parameters overridden, recorded nowhere (its
//! summary row and metrics only: no file is written per evaluation); the batches the method
//! allows (initial simplex, the four candidates of an iteration, a shrink) run in parallel, and
//! the cases of the matrix run in parallel too. The optimum reported is the best point
//! evaluated (the simplex's best vertex or a better speculative candidate). The path of the
//! search and every number written are independent of the thread count.
//!
//! Output (in the folder given): `optimum.csv` (one row per matrix case: case parameters, the
//! optimum found, objective, constraint metrics, evaluations, iterations, converged, feasible),
//! `evaluations.csv` (every evaluation's summary row, in search order per case), and for each case
//! the run at its optimum as `<id>.mcap` with `summary.csv` (as `fmu-runner run` writes them).

// `!(a <= b)` on purpose: a NaN bound must fail. The errors carry the scenario's YAML spans and
// are returned once per optimisation, not on a hot path.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::result_large_err)]
pub mod nelder_mead;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Deserialize;
use serde_saphyr::Spanned;

use crate::fmu::VarType;
use crate::scenario::{Assignment, Case, Issue, Plan, PlanError, Typed};
use crate::sim::case::{execute, run_case, write_atomic, CaseResult, CaseStatus};
use crate::sim::record::NoRecorder;
use crate::sim::summary::write_summary;
use crate::system::Loaded;

/// Maximise or minimise the objective.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Goal {
    Maximize,
    Minimize,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// A Real variable settable before initialisation.
    pub name: Spanned<String>,
    pub min: f64,
    pub max: f64,
    /// Starting point (default: the middle of the bounds).
    pub start: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    /// A metric column of the scenario, `<variable>.<kind>` (e.g. `range_per_energy.final`).
    pub metric: Spanned<String>,
    pub goal: Goal,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintSpec {
    pub metric: Spanned<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MethodSpec {
    /// Only `nelder-mead`.
    pub name: Spanned<String>,
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    /// Simplex size at convergence, as a fraction of each parameter's range.
    #[serde(default = "default_x_tolerance")]
    pub x_tolerance: f64,
    /// Spread of the penalised objective at convergence (absolute).
    #[serde(default = "default_f_tolerance")]
    pub f_tolerance: f64,
    /// Edge of the initial simplex, as a fraction of each parameter's range.
    #[serde(default = "default_initial_step")]
    pub initial_step: f64,
    /// Fresh simplices started at the best point so far, sharing `max_evaluations` (default 0).
    #[serde(default)]
    pub restarts: usize,
    /// Starting points: the given start, then `starts - 1` points of the Halton sequence in the
    /// box (deterministic), each searched with its restarts; the budget is shared (default 1).
    #[serde(default = "default_starts")]
    pub starts: usize,
}

fn default_starts() -> usize {
    1
}

/// The `j`-th point (j ≥ 1) of the Halton sequence (bases 2, 3, 5, 7, 11, 13, ...) in `bounds`.
pub fn halton_point(j: usize, bounds: &nelder_mead::Bounds) -> Vec<f64> {
    const PRIMES: [usize; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    (0..bounds.lo.len())
        .map(|d| {
            let b = PRIMES[d % PRIMES.len()];
            let (mut f, mut r, mut i) = (1.0, 0.0, j);
            while i > 0 {
                f /= b as f64;
                r += f * (i % b) as f64;
                i /= b;
            }
            bounds.lo[d] + r * (bounds.hi[d] - bounds.lo[d])
        })
        .collect()
}

fn default_max_evaluations() -> usize {
    200
}
fn default_x_tolerance() -> f64 {
    1e-3
}
fn default_f_tolerance() -> f64 {
    1e-9
}
fn default_initial_step() -> f64 {
    0.15
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PenaltySpec {
    /// Weight `w` of the squared scaled violations (default: 1e3 × |objective at the start|).
    pub weight: Option<f64>,
}

/// The optimisation file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizeFile {
    /// The scenario whose matrix cases are optimised, relative to this file.
    pub scenario: Spanned<String>,
    pub parameters: Vec<ParameterSpec>,
    pub objective: ObjectiveSpec,
    #[serde(default)]
    pub constraints: Vec<ConstraintSpec>,
    pub method: MethodSpec,
    #[serde(default)]
    pub penalty: PenaltySpec,
}

#[derive(Debug, thiserror::Error)]
pub enum OptimizeError {
    #[error("cannot read {path}: {source}")]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{path}: {message}")]
    Yaml { path: PathBuf, message: String },
    #[error("{}", invalid_text(path, issues))]
    Invalid { path: PathBuf, issues: Vec<Issue> },
    #[error(transparent)]
    Plan(#[from] PlanError),
    #[error(transparent)]
    Run(#[from] crate::sim::RunError),
    #[error("output folder {path}: {source}")]
    Output { path: PathBuf, source: std::io::Error },
}

impl OptimizeError {
    /// Exit codes as for `run`: 2 bad input, 3 FMU, 4 output.
    pub fn exit_code(&self) -> i32 {
        match self {
            OptimizeError::Plan(e) => e.exit_code(),
            OptimizeError::Run(e) => e.exit_code(),
            OptimizeError::Output { .. } => 4,
            _ => 2,
        }
    }
}

fn invalid_text(path: &Path, issues: &[Issue]) -> String {
    let mut s = format!("{}: {} problem(s)", path.display(), issues.len());
    for i in issues {
        s.push_str(&format!("\n  {i}"));
    }
    s
}

use crate::scenario::validate::issue_at;

/// A constraint on a metric column.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    pub column: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Constraint {
    /// Violation scaled by `max(1, |bound|)`; 0 when satisfied, +∞ for NaN.
    pub fn scaled_violation(&self, m: f64) -> f64 {
        if !m.is_finite() {
            return f64::INFINITY;
        }
        let lo = self.min.map_or(0.0, |b| (b - m).max(0.0) / b.abs().max(1.0));
        let hi = self.max.map_or(0.0, |b| (m - b).max(0.0) / b.abs().max(1.0));
        lo + hi
    }
}

/// An optimised parameter, checked: a Real variable settable before initialisation, its box
/// and its starting value.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Index of the variable in the model description.
    pub var: usize,
    pub name: String,
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// Starting point, in `[min, max]`.
    pub start: f64,
}

/// A checked optimisation: the plan, the parameters, the objective and constraints.
pub struct Optimization {
    pub spec_path: PathBuf,
    pub plan: Plan,
    pub parameters: Vec<Parameter>,
    pub objective: String,
    pub goal: Goal,
    pub constraints: Vec<Constraint>,
    pub settings: nelder_mead::Settings,
    /// Restarts of the simplex at the best point (see [`MethodSpec::restarts`]).
    pub restarts: usize,
    /// Starting points (see [`MethodSpec::starts`]).
    pub starts: usize,
    pub penalty_weight: Option<f64>,
}

impl Optimization {
    pub fn from_yaml_file(path: &Path) -> Result<Optimization, OptimizeError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| OptimizeError::Read { path: path.to_path_buf(), source })?;
        Self::from_yaml_str(&text, path)
    }

    pub fn from_yaml_str(text: &str, path: &Path) -> Result<Optimization, OptimizeError> {
        let file: OptimizeFile = serde_saphyr::from_str(text)
            .map_err(|e| OptimizeError::Yaml { path: path.to_path_buf(), message: e.to_string() })?;
        let base = path.parent().unwrap_or(Path::new("."));
        let plan = Plan::from_yaml_file(&base.join(&file.scenario.value))?;
        let mut issues = Vec::new();
        let md = plan.description();
        let mut parameters = Vec::new();
        if file.parameters.is_empty() {
            issues.push(Issue { line: 0, column: 0, message: "parameters: at least one parameter is needed".into() });
        }
        for p in &file.parameters {
            let n = &p.name.value;
            let Some(i) = md.variables.iter().position(|v| &v.name == n) else {
                let near = crate::scenario::validate::nearest(n, md.variables.iter().map(|v| v.name.as_str()));
                let hint =
                    if near.is_empty() { String::new() } else { format!(" (did you mean {}?)", near.join(", ")) };
                issues.push(issue_at(&p.name, format!("parameter '{n}' is not a variable of the model{hint}")));
                continue;
            };
            let v = &md.variables[i];
            if v.var_type != VarType::Real {
                issues.push(issue_at(
                    &p.name,
                    format!("parameter '{n}' is of type {}; only Real variables can be optimised", v.var_type.as_str()),
                ));
                continue;
            }
            if let Err(m) = crate::scenario::validate::check_settable_at_start(v) {
                issues.push(issue_at(&p.name, format!("parameter '{n}': {m}")));
                continue;
            }
            if !(p.min.is_finite() && p.max.is_finite() && p.min < p.max) {
                issues.push(issue_at(
                    &p.name,
                    format!("parameter '{n}': min ({}) must be finite and below max ({})", p.min, p.max),
                ));
                continue;
            }
            let start = p.start.unwrap_or(0.5 * (p.min + p.max));
            if !(start >= p.min && start <= p.max) {
                issues.push(issue_at(
                    &p.name,
                    format!("parameter '{n}': start {start} is outside [{}, {}]", p.min, p.max),
                ));
                continue;
            }
            if parameters.iter().any(|q: &Parameter| q.var == i) {
                issues.push(issue_at(&p.name, format!("parameter '{n}' is listed twice")));
                continue;
            }
            parameters.push(Parameter { var: i, name: n.clone(), min: p.min, max: p.max, start });
        }
        let columns: Vec<&str> = plan.metrics.iter().map(|m| m.column.as_str()).collect();
        let known = |sp: &Spanned<String>, role: &str, issues: &mut Vec<Issue>| {
            if !columns.contains(&sp.value.as_str()) {
                issues.push(issue_at(
                    sp,
                    format!(
                        "{role} '{}' is not a metric of the scenario; its metrics are: {}",
                        sp.value,
                        columns.join(", ")
                    ),
                ));
            }
        };
        known(&file.objective.metric, "objective metric", &mut issues);
        let mut constraints = Vec::new();
        for c in &file.constraints {
            known(&c.metric, "constraint metric", &mut issues);
            if c.min.is_none() && c.max.is_none() {
                issues.push(issue_at(&c.metric, format!("constraint on '{}' needs min, max or both", c.metric.value)));
            }
            if let (Some(a), Some(b)) = (c.min, c.max) {
                if !(a <= b) {
                    issues.push(issue_at(
                        &c.metric,
                        format!("constraint on '{}': min ({a}) is above max ({b})", c.metric.value),
                    ));
                }
            }
            constraints.push(Constraint { column: c.metric.value.clone(), min: c.min, max: c.max });
        }
        let m = &file.method;
        if m.name.value != "nelder-mead" {
            issues
                .push(issue_at(&m.name, format!("method '{}' is not known; the method is nelder-mead", m.name.value)));
        }
        if !(1..=64).contains(&m.starts) {
            issues.push(issue_at(&m.name, format!("starts ({}) must be 1..=64", m.starts)));
        }
        if m.restarts > 10 {
            issues.push(issue_at(&m.name, format!("restarts ({}) must be at most 10", m.restarts)));
        }
        if m.max_evaluations < parameters.len() + 1 {
            issues.push(issue_at(
                &m.name,
                format!(
                    "max_evaluations ({}) must be at least the simplex size ({})",
                    m.max_evaluations,
                    parameters.len() + 1
                ),
            ));
        }
        if !(m.x_tolerance > 0.0 && m.x_tolerance < 1.0) {
            issues.push(issue_at(
                &m.name,
                format!("x_tolerance ({}) must be in (0, 1) (a fraction of each range)", m.x_tolerance),
            ));
        }
        if !(m.initial_step > 0.0 && m.initial_step <= 0.5) {
            issues.push(issue_at(&m.name, format!("initial_step ({}) must be in (0, 0.5]", m.initial_step)));
        }
        if let Some(w) = file.penalty.weight {
            if !(w > 0.0 && w.is_finite()) {
                issues.push(Issue { line: 0, column: 0, message: format!("penalty.weight must be positive, got {w}") });
            }
        }
        if !issues.is_empty() {
            return Err(OptimizeError::Invalid { path: path.to_path_buf(), issues });
        }
        Ok(Optimization {
            spec_path: path.to_path_buf(),
            plan,
            parameters,
            objective: file.objective.metric.value.clone(),
            goal: file.objective.goal,
            constraints,
            settings: nelder_mead::Settings {
                max_evaluations: m.max_evaluations,
                x_tolerance: m.x_tolerance,
                f_tolerance: m.f_tolerance,
                initial_step: m.initial_step,
            },
            restarts: m.restarts,
            starts: m.starts,
            penalty_weight: file.penalty.weight,
        })
    }
}

/// One evaluation: the point and the run's result.
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub x: Vec<f64>,
    pub result: CaseResult,
    /// The penalised objective (minimised).
    pub score: f64,
}

/// The optimisation of one matrix case.
#[derive(Debug, Clone)]
pub struct CaseOptimum {
    pub case: Case,
    pub x: Vec<f64>,
    pub objective: f64,
    /// Constraint metric values at the optimum, in constraint order.
    pub constraint_values: Vec<f64>,
    pub feasible: bool,
    pub evaluations: usize,
    pub iterations: usize,
    pub converged: bool,
    /// The run at the optimum (its MCAP file is kept).
    pub result: CaseResult,
    pub history: Vec<Evaluation>,
}

/// What the search on one matrix case did.
struct Search {
    /// Every evaluation, in search order.
    history: Vec<Evaluation>,
    iterations: usize,
    converged: bool,
}

/// The best point evaluated (first wins among equals): the simplex's best vertex or a
/// speculative candidate the decision rule did not keep.
fn best_point(history: &[Evaluation]) -> Vec<f64> {
    let mut best = &history[0];
    for e in history {
        if e.score < best.score {
            best = e;
        }
    }
    best.x.clone()
}

/// Told as the optimisation goes (called from worker threads).
pub trait OptimizeObserver: Sync {
    fn started(&self, _cases: usize) {}
    fn evaluation_done(&self, _case: &Case, _evaluations_so_far: usize) {}
    fn case_done(&self, _optimum: &CaseOptimum) {}
}

pub struct QuietOptimize;
impl OptimizeObserver for QuietOptimize {}

/// The case with the parameters at `x` (overriding the case's own values of them).
fn case_at(opt: &Optimization, base: &Case, x: &[f64], id: String) -> Case {
    let mut assignments: Vec<Assignment> =
        base.assignments.iter().filter(|a| !opt.parameters.iter().any(|p| p.var == a.var)).cloned().collect();
    for (p, v) in opt.parameters.iter().zip(x) {
        assignments.push(Assignment { var: p.var, name: p.name.clone(), value: Typed::Real(*v) });
    }
    Case { index: base.index, id, name: base.name.clone(), assignments }
}

impl Optimization {
    /// Penalised objective of a run (minimised); `weight` as resolved for the case.
    pub fn score(&self, r: &CaseResult, weight: f64) -> f64 {
        if r.status != CaseStatus::Passed {
            return f64::INFINITY;
        }
        let j = r.metric(&self.objective).unwrap_or(f64::NAN);
        if !j.is_finite() {
            return f64::INFINITY;
        }
        let s = match self.goal {
            Goal::Maximize => -j,
            Goal::Minimize => j,
        };
        let pen: f64 =
            self.constraints.iter().map(|c| c.scaled_violation(r.metric(&c.column).unwrap_or(f64::NAN)).powi(2)).sum();
        s + weight * pen
    }

    fn feasible(&self, r: &CaseResult) -> bool {
        r.status == CaseStatus::Passed
            && self.constraints.iter().all(|c| c.scaled_violation(r.metric(&c.column).unwrap_or(f64::NAN)) == 0.0)
    }

    /// Runs one evaluation: the case at `x`, recorded nowhere (its summary row and metrics only;
    /// no file is written).
    fn evaluate(&self, lib: &Loaded, base: &Case, x: &[f64], k: usize, cancel: &AtomicBool) -> CaseResult {
        let case = case_at(self, base, x, format!("{}-e{k:04}", base.id));
        execute(&self.plan, lib, &case, &mut NoRecorder, cancel).result
    }

    /// The starting point and the box of the parameters.
    fn start_and_bounds(&self) -> (Vec<f64>, nelder_mead::Bounds) {
        let x0 = self.parameters.iter().map(|p| p.start).collect();
        let bounds = nelder_mead::Bounds {
            lo: self.parameters.iter().map(|p| p.min).collect(),
            hi: self.parameters.iter().map(|p| p.max).collect(),
        };
        (x0, bounds)
    }

    /// Optimises every case of the plan (or those in `only`), writing into `out`.
    pub fn run(
        &self,
        out: &Path,
        threads: usize,
        only: Option<&[usize]>,
        observer: &dyn OptimizeObserver,
    ) -> Result<Vec<CaseOptimum>, OptimizeError> {
        let out_err = |source| OptimizeError::Output { path: out.to_path_buf(), source };
        std::fs::create_dir_all(out.join("cases")).map_err(out_err)?;
        let lib = self.plan.model.load().map_err(|e| OptimizeError::Run(e.into()))?;
        let cases: Vec<&Case> = self.plan.cases.iter().filter(|c| only.is_none_or(|o| o.contains(&c.index))).collect();
        observer.started(cases.len());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| OptimizeError::Run(crate::sim::RunError::Pool { threads, message: e.to_string() }))?;
        let never = AtomicBool::new(false);
        let optima: Vec<CaseOptimum> = pool.install(|| {
            cases
                .par_iter()
                .map(|base| {
                    let o = self.optimize_case(&lib, base, out, observer, &never);
                    observer.case_done(&o);
                    o
                })
                .collect()
        });
        self.write_outputs(&optima, out).map_err(out_err)?;
        Ok(optima)
    }

    /// Optimises one matrix case: the search, then the run at the best point evaluated, kept in
    /// `out` (its MCAP file under the case's own id, as `fmu-runner run` writes it).
    fn optimize_case(
        &self,
        lib: &Loaded,
        base: &Case,
        out: &Path,
        observer: &dyn OptimizeObserver,
        cancel: &AtomicBool,
    ) -> CaseOptimum {
        let Search { history, iterations, converged } = self.search(lib, base, observer, cancel);
        let best_x = best_point(&history);
        let best_case = case_at(self, base, &best_x, base.id.clone());
        let result = run_case(&self.plan, lib, &best_case, out, cancel);
        let objective = result.metric(&self.objective).unwrap_or(f64::NAN);
        let constraint_values = self.constraints.iter().map(|c| result.metric(&c.column).unwrap_or(f64::NAN)).collect();
        CaseOptimum {
            case: best_case,
            x: best_x,
            objective,
            constraint_values,
            feasible: self.feasible(&result),
            evaluations: history.len(),
            iterations,
            converged,
            result,
            history,
        }
    }

    /// The search on one matrix case: every evaluation in search order.
    fn search(&self, lib: &Loaded, base: &Case, observer: &dyn OptimizeObserver, cancel: &AtomicBool) -> Search {
        let (x0, bounds) = self.start_and_bounds();
        // Penalty weight: given, or 1e3 |J(x0)| from a first run at the start.
        let first = self.evaluate(lib, base, &x0, 0, cancel);
        let j0 = first.metric(&self.objective).filter(|v| v.is_finite() && *v != 0.0).map_or(1.0, f64::abs);
        let weight = self.penalty_weight.unwrap_or(1e3 * j0);
        let counter = AtomicUsize::new(1);
        let history =
            std::sync::Mutex::new(vec![Evaluation { x: x0.clone(), score: self.score(&first, weight), result: first }]);
        let mut evaluate = |xs: &[Vec<f64>]| -> Vec<f64> {
            let start = counter.fetch_add(xs.len(), Ordering::SeqCst);
            let evals: Vec<Evaluation> = xs
                .par_iter()
                .enumerate()
                .map(|(i, x)| {
                    let r = self.evaluate(lib, base, x, start + i, cancel);
                    Evaluation { x: x.clone(), score: self.score(&r, weight), result: r }
                })
                .collect();
            observer.evaluation_done(base, start + xs.len());
            let scores = evals.iter().map(|e| e.score).collect();
            history.lock().expect("history lock").extend(evals);
            scores
        };
        // `starts` starting points (the given one, then Halton points of the box), each searched
        // 1 + `restarts` times: a restart begins a fresh simplex at the best point of its own
        // start (the usual remedy for a collapsed simplex). All the searches share the evaluation
        // budget equally.
        let starts: Vec<Vec<f64>> =
            (0..self.starts).map(|j| if j == 0 { x0.clone() } else { halton_point(j, &bounds) }).collect();
        let runs = self.starts * (self.restarts + 1);
        let mut done = 0;
        let mut iterations = 0;
        let mut converged = false;
        for sx in &starts {
            let segment = history.lock().expect("history lock").len();
            let mut start_x = sx.clone();
            for _ in 0..=self.restarts {
                let left = self.settings.max_evaluations.saturating_sub(counter.load(Ordering::SeqCst));
                let budget = left / (runs - done).max(1);
                done += 1;
                if budget < 2 * (x0.len() + 1) {
                    continue;
                }
                let s = nelder_mead::Settings { max_evaluations: budget, ..self.settings.clone() };
                let outcome = nelder_mead::minimize(&mut evaluate, &start_x, &bounds, &s);
                iterations += outcome.iterations;
                converged |= outcome.converged;
                start_x = best_point(&history.lock().expect("history lock")[segment..]);
            }
        }
        Search { history: history.into_inner().expect("history lock"), iterations, converged }
    }

    /// `optimum.csv`, `evaluations.csv` and `summary.csv` (the runs at the optima).
    pub fn write_outputs(&self, optima: &[CaseOptimum], out: &Path) -> std::io::Result<()> {
        let io = std::io::Error::other;
        let mut w = csv::Writer::from_writer(Vec::new());
        let others: Vec<&String> =
            self.plan.parameter_columns.iter().filter(|c| !self.parameters.iter().any(|p| &p.name == *c)).collect();
        let mut header: Vec<String> = vec!["id".into(), "name".into()];
        header.extend(others.iter().map(|c| c.to_string()));
        header.extend(self.parameters.iter().map(|p| p.name.clone()));
        header.push(format!("objective:{}", self.objective));
        header.extend(self.constraints.iter().map(|c| format!("constraint:{}", c.column)));
        header.extend(["feasible", "evaluations", "iterations", "converged", "status"].map(String::from));
        w.write_record(&header).map_err(io)?;
        for o in optima {
            let mut row = vec![o.case.id.clone(), o.case.name.clone().unwrap_or_default()];
            for c in &others {
                row.push(o.result.parameters.iter().find(|p| &p.0 == *c).map(|p| p.1.clone()).unwrap_or_default());
            }
            row.extend(o.x.iter().map(|v| format!("{v:?}")));
            row.push(format!("{:?}", o.objective));
            row.extend(o.constraint_values.iter().map(|v| format!("{v:?}")));
            row.extend([
                o.feasible.to_string(),
                o.evaluations.to_string(),
                o.iterations.to_string(),
                o.converged.to_string(),
                o.result.status.as_str().to_string(),
            ]);
            w.write_record(&row).map_err(io)?;
        }
        write_atomic(&out.join("optimum.csv"), &w.into_inner().map_err(|e| e.into_error())?)?;

        let mut w = csv::Writer::from_writer(Vec::new());
        let mut header: Vec<String> = vec!["case".into(), "evaluation".into()];
        header.extend(self.parameters.iter().map(|p| p.name.clone()));
        header.extend(["score", "status", "error"].map(String::from));
        header.extend(self.plan.metrics.iter().map(|m| m.column.clone()));
        w.write_record(&header).map_err(io)?;
        for o in optima {
            for (k, e) in o.history.iter().enumerate() {
                let mut row = vec![o.case.id.clone(), k.to_string()];
                row.extend(e.x.iter().map(|v| format!("{v:?}")));
                row.push(format!("{:?}", e.score));
                row.push(e.result.status.as_str().into());
                row.push(e.result.error.clone().unwrap_or_default());
                row.extend(
                    self.plan
                        .metrics
                        .iter()
                        .map(|m| e.result.metric(&m.column).map(|v| format!("{v:?}")).unwrap_or_default()),
                );
                w.write_record(&row).map_err(io)?;
            }
        }
        write_atomic(&out.join("evaluations.csv"), &w.into_inner().map_err(|e| e.into_error())?)?;
        let rows: Vec<CaseResult> = optima.iter().map(|o| o.result.clone()).collect();
        write_summary(&self.plan, &rows, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halton_points_are_inside_the_box_and_distinct() {
        let b = nelder_mead::Bounds { lo: vec![-1.0, 10.0], hi: vec![1.0, 20.0] };
        let p1 = halton_point(1, &b);
        assert!(p1[0].abs() < 1e-12 && (p1[1] - (10.0 + 10.0 / 3.0)).abs() < 1e-12, "{p1:?}");
        let pts: Vec<Vec<f64>> = (1..20).map(|j| halton_point(j, &b)).collect();
        for p in &pts {
            assert!(p[0] >= -1.0 && p[0] <= 1.0 && p[1] >= 10.0 && p[1] <= 20.0, "{p:?}");
        }
        for i in 0..pts.len() {
            for k in i + 1..pts.len() {
                assert_ne!(pts[i], pts[k]);
            }
        }
    }

    #[test]
    fn constraint_violation_is_scaled_and_one_sided() {
        let c = Constraint { column: "m".into(), min: Some(10.0), max: None };
        assert_eq!(c.scaled_violation(12.0), 0.0);
        assert!((c.scaled_violation(9.0) - 0.1).abs() < 1e-12);
        assert_eq!(c.scaled_violation(f64::NAN), f64::INFINITY);
        let c = Constraint { column: "m".into(), min: None, max: Some(0.5) };
        assert!((c.scaled_violation(0.75) - 0.25).abs() < 1e-12, "bounds below 1 scale by 1");
        assert_eq!(c.scaled_violation(-3.0), 0.0);
    }

    #[test]
    fn penalised_search_finds_a_constrained_optimum() {
        // max J = x + y subject to m = x² + y² ≤ 1 on [0, 2]²: optimum (√½, √½), J = √2.
        let b = nelder_mead::Bounds { lo: vec![0.0, 0.0], hi: vec![2.0, 2.0] };
        let c = Constraint { column: "m".into(), min: None, max: Some(1.0) };
        let w = 1e4;
        let s =
            nelder_mead::Settings { max_evaluations: 3000, x_tolerance: 1e-6, f_tolerance: 1e-12, initial_step: 0.2 };
        let out = nelder_mead::minimize(
            |xs| {
                xs.iter().map(|x| -(x[0] + x[1]) + w * c.scaled_violation(x[0] * x[0] + x[1] * x[1]).powi(2)).collect()
            },
            &[0.2, 0.1],
            &b,
            &s,
        );
        let j = out.x[0] + out.x[1];
        assert!((j - 2f64.sqrt()).abs() < 2e-3, "{out:?}");
        assert!((out.x[0] - out.x[1]).abs() < 2e-2, "{out:?}");
    }
}
