//! Glider trade studies on top of the generic runner: each study is a scenario under
//! `scenarios/` run with `fmu_runner`; this crate derives the glider-specific figures (shifter
//! travel per wing case, per-cycle energy by subsystem, HGSM vs CGSM, current effects), draws the
//! plots and writes the findings report with the seed numbers beside the model's.
pub mod docs;
pub mod plots;
pub mod report;
pub mod results;
pub mod seeds;
pub mod studies;
pub mod waypoints;

/// The runner's generic optimiser.
pub use fmu_runner::optimize;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{anyhow, Context, Result};
use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, CaseResult, CaseStatus, Observer, RunOptions};

/// Progress bar (on a terminal) or plain lines.
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    label: String,
    failed: Mutex<usize>,
}

impl Progress {
    pub fn new(label: &str) -> Self {
        use std::io::IsTerminal;
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = indicatif::ProgressBar::new(0);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{msg} {bar:40} {pos}/{len} cases  {elapsed_precise}, ETA {eta}",
                )
                .expect("valid template"),
            );
            b.set_message(label.to_string());
            b
        });
        Progress { bar, label: label.to_string(), failed: Mutex::new(0) }
    }
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Observer for Progress {
    fn started(&self, total: usize, reused: usize) {
        match &self.bar {
            Some(b) => {
                b.set_length(total as u64);
                b.set_position(reused as u64);
            }
            None => eprintln!("{}: {total} case(s)", self.label),
        }
    }
    fn case_done(&self, r: &CaseResult) {
        if r.status != CaseStatus::Passed {
            *self.failed.lock().unwrap() += 1;
        }
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }
}

/// A finished run of one scenario.
pub struct Run {
    pub plan: Plan,
    pub results: Vec<CaseResult>,
    pub out: PathBuf,
    pub wall_s: f64,
}

impl Run {
    /// The value of `column` for a case, NaN if missing or failed.
    pub fn metric(&self, r: &CaseResult, column: &str) -> f64 {
        if r.status != CaseStatus::Passed {
            return f64::NAN;
        }
        r.metric(column).unwrap_or(f64::NAN)
    }
    /// The case parameter `name` as a number (NaN when not set).
    pub fn param(r: &CaseResult, name: &str) -> f64 {
        r.parameters.iter().find(|p| p.0 == name).and_then(|p| p.1.parse().ok()).unwrap_or(f64::NAN)
    }
    pub fn passed(&self) -> usize {
        self.results.iter().filter(|r| r.status == CaseStatus::Passed).count()
    }
}

/// Runs `scenario` into `out` on `threads` threads (0 = all cores); `only` selects case indices.
pub fn run_scenario(scenario: &Path, out: &Path, threads: usize, only: Option<Vec<usize>>, label: &str) -> Result<Run> {
    let plan = Plan::from_yaml_file(scenario).map_err(|e| anyhow!("{e}"))?;
    let mut opts = RunOptions::new(out);
    opts.threads = threads;
    opts.resume = false;
    opts.only = only;
    let progress = Progress::new(label);
    let t = std::time::Instant::now();
    let report = run_plan(&plan, &opts, &progress).map_err(|e| anyhow!("{e}"))?;
    progress.finish();
    let wall_s = t.elapsed().as_secs_f64();
    Ok(Run { plan, results: report.results, out: out.to_path_buf(), wall_s })
}

/// A trace read back from a case's MCAP file (JSON messages): variable -> samples, and times.
#[derive(Debug, Default, Clone)]
pub struct Trace {
    pub time: Vec<f64>,
    pub values: BTreeMap<String, Vec<f64>>,
}

impl Trace {
    pub fn get(&self, name: &str) -> &[f64] {
        self.values.get(name).map(|v| v.as_slice()).unwrap_or(&[])
    }
}

/// Reads `<out>/<id>.mcap` written with `format: json`.
pub fn read_trace(out: &Path, id: &str) -> Result<Trace> {
    let path = fmu_runner::sim::case::mcap_path(out, id);
    let bytes = std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
    let mut t = Trace::default();
    for m in mcap::MessageStream::new(&bytes).with_context(|| format!("{}", path.display()))? {
        let m = m.with_context(|| format!("{}", path.display()))?;
        let v: serde_json::Value = match serde_json::from_slice(&m.data) {
            Ok(v) => v,
            Err(_) => continue, // not a JSON sample
        };
        let Some(obj) = v.as_object() else { continue };
        let Some(time) = obj.get("time").and_then(|x| x.as_f64()) else { continue };
        t.time.push(time);
        for (k, x) in obj {
            if k == "time" {
                continue;
            }
            let val = x.as_f64().or_else(|| x.as_bool().map(|b| b as u8 as f64)).unwrap_or(f64::NAN);
            t.values.entry(k.clone()).or_default().push(val);
        }
    }
    if t.time.is_empty() {
        return Err(anyhow!("{}: no JSON samples (the scenario must use format: json)", path.display()));
    }
    Ok(t)
}

/// Indices of the first samples at which `cycle.count` reaches `k` and `k + 1`: the bounds of the
/// `(k+1)`-th cycle.
pub fn cycle_bounds(t: &Trace, k: f64) -> Option<(usize, usize)> {
    let c = t.get("cycle.count");
    let a = if k == 0.0 { 0 } else { c.iter().position(|&v| v >= k)? };
    let b = c.iter().position(|&v| v >= k + 1.0)?;
    Some((a, b))
}

/// Root of the repository (two levels above this crate).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap_or_else(|_| PathBuf::from("."))
}
