//! `fmu-runner`: the command line of the generic FMI 2.0 Co-Simulation batch runner.
//! Parses arguments, calls the `fmu_runner` library, formats, sets the exit code.
//!
//! Exit codes: 0 every case passed; 1 some case failed; 2 bad scenario (YAML or validation
//! against the model description, or `memory_limit_mb` with `--isolation none`); 3 FMU cannot be
//! opened or loaded (missing, corrupt zip, unsafe entry, bad model description, missing binary or
//! fmi2 symbol); 4 output folder error (also: the folder holds another study, is a file, is on a
//! read-only file system, `merge` finds nothing to merge, or the storage filled up during the
//! run: the batch stops, complete cases kept); 5 the case worker processes cannot start
//! (`--isolation process`); 130 interrupted (Ctrl-C or SIGTERM). `merge`: 0 every case present
//! and passed; 1 some case missing (then no summary.csv is written) or failed. `export`: 0 the
//! tables written; 4 the study folder has no case files, a case file cannot be read, or a table
//! cannot be written (no partial table is left).
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use clap::{Parser, Subcommand};
use fmu_runner::scenario::Plan;
use fmu_runner::shard::{process_env, threads_from_env, ShardSpec};
use fmu_runner::sim::{run_plan, CaseResult, CaseStatus, Isolation, Observer, RunOptions, WorkerCommand};

#[derive(Parser)]
#[command(
    name = "fmu-runner",
    version,
    about = "Batch runner for FMI 2.0 Co-Simulation FMUs: YAML scenario matrices, parallel cases, MCAP output"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check a scenario against its FMU and print the expanded cases, without running them.
    Plan {
        scenario: PathBuf,
        /// Print the plan as JSON lines instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Run every case of a scenario.
    Run {
        scenario: PathBuf,
        /// Output folder (created if missing).
        #[arg(short, long, default_value = "out")]
        out: PathBuf,
        /// Worker threads (default: one per core).
        #[arg(short = 'j', long, default_value_t = 0)]
        threads: usize,
        /// Rerun cases even if an earlier run of the same plan completed them.
        #[arg(long)]
        no_resume: bool,
        /// Run only the cases with these indices (comma separated).
        #[arg(long, value_delimiter = ',')]
        cases: Option<Vec<usize>>,
        /// Run only shard i/N of the plan (cases k with k mod N = i), or `auto` to take it from
        /// the scheduler's environment (Slurm array, Kubernetes Indexed Job, AWS Batch array).
        #[arg(long)]
        shard: Option<String>,
        /// The number of shards, for `--shard auto` outside Slurm (or as a check).
        #[arg(long)]
        shard_count: Option<usize>,
        /// Where the cases run: `process`, each in a child process of its own (an FMU that
        /// crashes, hangs or runs out of memory fails its case only; `memory_limit_mb` and a
        /// `timeout_s` that stops a stuck FMU need it), or `none`, on the runner's own threads.
        #[arg(long, value_enum, default_value_t = IsolationArg::Process)]
        isolation: IsolationArg,
    },
    /// Write a system scenario as an SSP 1.0 archive, checked in libcosim 0.11, ecos 0.7.2 and
    /// FMPy 0.3.32.
    ///
    /// The archive holds SystemStructure.ssd (typed connectors with units, parameters of kind
    /// `parameter`), the FMUs, one case's values bound to each instance and every case's values
    /// in resources/cases/<case id>.ssv. Run and checked against fmu-runner in libcosim 0.11
    /// (libcosimpy 0.0.6), in ecos 0.7.2 (`ecos simulate --parameterSet <case id>`) and in FMPy
    /// 0.3.32 (`simulate_ssp` with `parameter_set=read_ssv(ssp,
    /// resource="resources/cases/<case id>.ssv")`: FMPy applies no binding of the SSD); see
    /// docs/systems.md, "SSP". OMSimulator was not checked.
    Ssp {
        scenario: PathBuf,
        /// The archive to write.
        #[arg(short, long)]
        out: PathBuf,
        /// The case whose values the instances' parameter bindings carry (its index; default
        /// the first); its id names the parameter sets.
        #[arg(long, default_value_t = 0)]
        case: usize,
    },
    /// A case worker of `run --isolation process` (started by the runner itself, not by hand):
    /// reads its setup and then case requests on stdin, answers on stdout.
    #[command(hide = true)]
    Worker,
    /// Check an output folder that shards of a scenario ran into against the plan, list missing
    /// and failed cases by id, and (when every case is there) write the combined summary.csv,
    /// byte for byte what one `run` of the whole scenario writes, and timing.csv.
    Merge {
        scenario: PathBuf,
        /// The study's output folder (the shards' --out).
        #[arg(short, long)]
        out: PathBuf,
    },
    /// For each case of a scenario, search continuous parameters (box bounds) for the best value
    /// of a metric under constraints on metrics (bounded Nelder-Mead with an exterior penalty;
    /// see the optimisation file format in the `fmu_runner::optimize` docs).
    Optimize {
        /// Optimisation file (YAML: scenario, parameters, objective, constraints, method).
        spec: PathBuf,
        /// Output folder (created if missing): optimum.csv, evaluations.csv, the optimum runs.
        #[arg(short, long, default_value = "out")]
        out: PathBuf,
        /// Worker threads (default: one per core).
        #[arg(short = 'j', long, default_value_t = 0)]
        threads: usize,
        /// Optimise only the cases with these indices (comma separated).
        #[arg(long, value_delimiter = ',')]
        cases: Option<Vec<usize>>,
    },
    /// Write a study's outputs as CSV tables that pandas, R or a spreadsheet read directly: one
    /// table per case (<export>/cases/<id>.csv) or, with --long, one for the study
    /// (<export>/outputs.csv, the case id first); `time [s]` first, then each recorded variable
    /// by its FMI name with its unit in brackets (`depth [m]`); and summary.csv with the units of
    /// its parameter and metric columns in the same form.
    Export {
        /// The study's output folder (the --out of `run` or `merge`).
        study: PathBuf,
        /// Where the tables go (created if missing).
        #[arg(short, long)]
        out: PathBuf,
        /// One table for the whole study instead of one per case.
        #[arg(long)]
        long: bool,
        /// The table format; CSV is the one written (see docs/scale-out.md, "Reading the results").
        #[arg(long, value_enum, default_value_t = ExportFormat::Csv)]
        format: ExportFormat,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ExportFormat {
    Csv,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum IsolationArg {
    Process,
    None,
}

/// Progress of `optimize`: one bar tick per finished case optimisation.
struct OptProgress {
    bar: Option<indicatif::ProgressBar>,
}

impl fmu_runner::optimize::OptimizeObserver for OptProgress {
    fn started(&self, cases: usize) {
        match &self.bar {
            Some(b) => b.set_length(cases as u64),
            None => eprintln!("optimising {cases} case(s)"),
        }
    }
    fn case_done(&self, o: &fmu_runner::optimize::CaseOptimum) {
        let line = format!(
            "{} objective {:?} after {} evaluations ({}{})",
            o.case.id,
            o.objective,
            o.evaluations,
            if o.converged { "converged" } else { "budget used" },
            if o.feasible { "" } else { ", INFEASIBLE" }
        );
        match &self.bar {
            Some(b) => {
                b.println(line);
                b.inc(1);
            }
            None => eprintln!("{line}"),
        }
    }
}

fn optimize_command(spec: PathBuf, out: PathBuf, threads: usize, cases: Option<Vec<usize>>) -> ExitCode {
    let opt = match fmu_runner::optimize::Optimization::from_yaml_file(&spec) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(e.exit_code() as u8);
        }
    };
    if let Some(ix) = &cases {
        if let Some(bad) = ix.iter().find(|&&i| i >= opt.plan.cases.len()) {
            eprintln!("error: --cases {bad}: the plan has cases 0..{}", opt.plan.cases.len());
            return ExitCode::from(2);
        }
    }
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(0);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} optimisations  {elapsed_precise} elapsed")
                .expect("valid template"),
        );
        b
    });
    let progress = OptProgress { bar };
    let t = std::time::Instant::now();
    match opt.run(&out, threads, cases.as_deref(), &progress) {
        Ok(optima) => {
            if let Some(b) = &progress.bar {
                b.finish_and_clear();
            }
            let evals: usize = optima.iter().map(|o| o.evaluations).sum();
            let wall = t.elapsed().as_secs_f64();
            eprintln!(
                "{} case(s) optimised, {evals} evaluations in {wall:.2} s ({:.1} evaluations/s); optimum in {}",
                optima.len(),
                evals as f64 / wall.max(1e-9),
                out.join("optimum.csv").display()
            );
            if optima.iter().all(|o| o.feasible) {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

static CANCEL: AtomicBool = AtomicBool::new(false);

extern "C" fn on_sigint(_: libc::c_int) {
    CANCEL.store(true, Ordering::SeqCst);
    // A second Ctrl-C or SIGTERM kills the process the usual way (in-process cases stuck inside
    // an FMU call cannot be stopped otherwise).
    unsafe {
        libc::signal(libc::SIGINT, libc::SIG_DFL);
        libc::signal(libc::SIGTERM, libc::SIG_DFL);
    }
}

fn install_sigint() {
    let handler: extern "C" fn(libc::c_int) = on_sigint;
    // SAFETY: the handler only stores to an atomic and calls signal(), both async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, handler as libc::sighandler_t);
        libc::signal(libc::SIGTERM, handler as libc::sighandler_t);
    }
}

fn load_plan(path: &std::path::Path) -> Result<Plan, ExitCode> {
    let plan = Plan::from_yaml_file(path).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(e.exit_code() as u8)
    })?;
    for w in plan.model.wiring.iter().flat_map(|w| &w.warnings) {
        eprintln!("warning: {w}");
    }
    Ok(plan)
}

fn print_plan(plan: &Plan, json: bool) {
    let md = plan.description();
    if json {
        for c in &plan.cases {
            println!("{}", serde_json::to_string(c).expect("plan is serialisable"));
        }
        return;
    }
    println!(
        "# {} ({}; model {} guid {}), t = {} .. {} s, step {} s, {} case(s), {} recorded variable(s)",
        plan.scenario_path.display(),
        match plan.model.single_fmu() {
            Some(f) => f.path.display().to_string(),
            None => format!("system of {} instances", plan.model.members.len()),
        },
        md.co_simulation.model_identifier,
        md.guid,
        plan.start_time,
        plan.stop_time,
        plan.step,
        plan.cases.len(),
        plan.recorded.len()
    );
    if let Some(w) = &plan.model.wiring {
        println!("# system: {}{}", w.algorithm.as_str(), if w.parallel { ", parallel" } else { "" });
        for (m, spec) in plan.model.members.iter().zip(&w.instances) {
            println!(
                "#   instance {}: {} (model {}, step multiple {})",
                m.name,
                m.fmu.path.display(),
                m.fmu.description.co_simulation.model_identifier,
                spec.step_multiple
            );
        }
        for c in &w.connections {
            println!("#   connection {}", c.label());
        }
    }
    let texts: Vec<Vec<String>> = plan
        .cases
        .iter()
        .map(|c| {
            c.assignments
                .iter()
                .map(|a| format!("{}={}", a.name, fmu_runner::sim::case::value_text(&a.value)))
                .collect()
        })
        .collect();
    let constant = common_items(&texts);
    if !constant.is_empty() && plan.cases.len() > 1 {
        println!("# in every case: {}", constant.join(" "));
    }
    for (c, all) in plan.cases.iter().zip(&texts) {
        let params: Vec<&String> = all.iter().filter(|t| plan.cases.len() == 1 || !constant.contains(t)).collect();
        let params: Vec<&str> = params.iter().map(|s| s.as_str()).collect();
        match &c.name {
            Some(n) => println!("{}  [{n}]  {}", c.id, params.join(" ")),
            None => println!("{}  {}", c.id, params.join(" ")),
        }
    }
}

/// The items every list has, in the first list's order (the assignments of a plan that are the
/// same in every case, so `plan` prints them once).
fn common_items(lists: &[Vec<String>]) -> Vec<String> {
    match lists.split_first() {
        Some((first, rest)) => first.iter().filter(|t| rest.iter().all(|l| l.contains(t))).cloned().collect(),
        None => Vec::new(),
    }
}

/// Progress: an indicatif bar on a terminal, plain lines otherwise.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    done: Mutex<usize>,
    total: Mutex<usize>,
}

impl Observer for Progress {
    fn started(&self, total: usize, reused: usize) {
        *self.total.lock().unwrap() = total;
        *self.done.lock().unwrap() = reused;
        if let Some(b) = &self.bar {
            b.set_length(total as u64);
            b.set_position(reused as u64);
        }
        if reused > 0 {
            eprintln!("{reused} of {total} case(s) already complete from an earlier run; skipped");
        }
    }
    fn case_done(&self, r: &CaseResult) {
        let mut d = self.done.lock().unwrap();
        *d += 1;
        let total = *self.total.lock().unwrap();
        let line = match &r.error {
            None if r.reused => format!("[{}/{}] {} run by another run (passed; its row kept)", *d, total, r.id),
            None => format!("[{}/{}] {} {} in {:.3} s", *d, total, r.id, r.status.as_str(), r.wall_time_s),
            Some(e) => format!("[{}/{}] {} {}: {e}", *d, total, r.id, r.status.as_str()),
        };
        match &self.bar {
            Some(b) => {
                if r.status != CaseStatus::Passed {
                    b.println(&line);
                }
                b.inc(1);
            }
            None => eprintln!("{line}"),
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Optimize { spec, out, threads, cases } => optimize_command(spec, out, threads, cases),
        Command::Plan { scenario, json } => match load_plan(&scenario) {
            Ok(plan) => {
                print_plan(&plan, json);
                ExitCode::SUCCESS
            }
            Err(c) => c,
        },
        Command::Ssp { scenario, out, case } => match load_plan(&scenario) {
            Ok(plan) => match fmu_runner::system::ssp::export_plan(&plan, case, &out) {
                Ok(left_out) => {
                    for l in left_out {
                        eprintln!("warning: not in the archive: {l}");
                    }
                    eprintln!("wrote {}", out.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(4)
                }
            },
            Err(c) => c,
        },
        Command::Worker => match fmu_runner::sim::isolate::serve() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: case worker: {e}");
                ExitCode::from(5)
            }
        },
        Command::Run { scenario, out, threads, no_resume, cases, shard, shard_count, isolation } => {
            if let (None, Some(n)) = (&shard, shard_count) {
                eprintln!("error: --shard-count {n} without --shard: the count only goes with --shard auto (or checks --shard i/N); allowed: --shard auto --shard-count N, --shard i/N, or neither");
                return ExitCode::from(2);
            }
            let shard = match shard
                .map(|s| s.parse::<ShardSpec>().and_then(|spec| spec.resolve(process_env, shard_count)))
                .transpose()
            {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("error: {e}");
                    return ExitCode::from(2);
                }
            };
            let threads = match (threads, threads_from_env(process_env)) {
                (0, Ok(Some(t))) => t,
                (t, Ok(_)) => t,
                (_, Err(e)) => {
                    eprintln!("error: {e}");
                    return ExitCode::from(2);
                }
            };
            let plan = match load_plan(&scenario) {
                Ok(p) => p,
                Err(c) => return c,
            };
            if let Some(ix) = &cases {
                if let Some(bad) = ix.iter().find(|&&i| i >= plan.cases.len()) {
                    eprintln!("error: --cases {bad}: the plan has cases 0..{}", plan.cases.len());
                    return ExitCode::from(2);
                }
            }
            install_sigint();
            let bar = std::io::stderr().is_terminal().then(|| {
                let b = indicatif::ProgressBar::new(0);
                b.set_style(
                    indicatif::ProgressStyle::with_template(
                        "{bar:40} {pos}/{len} cases  {elapsed_precise} elapsed, ETA {eta}",
                    )
                    .expect("valid template"),
                );
                b
            });
            let progress = Progress { bar, done: Mutex::new(0), total: Mutex::new(0) };
            let mut opts = RunOptions::new(&out);
            opts.threads = threads;
            opts.resume = !no_resume;
            opts.cancel = Some(&CANCEL);
            opts.only = cases;
            opts.shard = shard;
            // The rows are in the output folder; the report keeps counts and the failures only.
            opts.keep_passed = false;
            opts.isolation = match isolation {
                IsolationArg::None => Isolation::InProcess,
                IsolationArg::Process => match WorkerCommand::current_exe() {
                    Ok(cmd) => Isolation::Process(cmd),
                    Err(e) => {
                        eprintln!("error: --isolation process: cannot find the runner's own executable: {e}");
                        return ExitCode::from(5);
                    }
                },
            };
            let report = match run_plan(&plan, &opts, &progress) {
                Ok(r) => r,
                Err(e) => {
                    eprintln!("error: {e}");
                    return ExitCode::from(e.exit_code() as u8);
                }
            };
            if let Some(b) = &progress.bar {
                b.finish_and_clear();
            }
            let passed = report.count(CaseStatus::Passed);
            let failed = report.count(CaseStatus::Failed);
            let cancelled = report.count(CaseStatus::Cancelled);
            let written = match shard {
                None => format!("summary in {}", out.join("summary.csv").display()),
                Some(sh) => format!(
                    "shard {sh}: case files in {}; `fmu-runner merge` writes summary.csv once every shard is done",
                    out.display()
                ),
            };
            eprintln!(
                "{passed} passed, {failed} failed{} of {} case(s); {written}",
                if cancelled > 0 { format!(", {cancelled} cancelled") } else { String::new() },
                report.counts.total(),
            );
            if report.interrupted {
                eprintln!("interrupted: finished cases are kept; run again to do the rest");
                ExitCode::from(130)
            } else if report.all_passed() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            }
        }
        Command::Merge { scenario, out } => merge_command(&scenario, &out),
        Command::Export { study, out, long, format: ExportFormat::Csv } => {
            let layout = if long { fmu_runner::export::Layout::Long } else { fmu_runner::export::Layout::PerCase };
            match fmu_runner::export::export_study(&study, &out, layout) {
                Ok(r) => {
                    eprintln!(
                        "{} case(s), {} samples: {} table(s) in {}",
                        r.cases,
                        r.rows,
                        r.tables.len(),
                        out.display()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(4)
                }
            }
        }
    }
}

fn merge_command(scenario: &std::path::Path, out: &std::path::Path) -> ExitCode {
    let plan = match load_plan(scenario) {
        Ok(p) => p,
        Err(c) => return c,
    };
    let report = match fmu_runner::sim::merge(&plan, out) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(4);
        }
    };
    let missing = report.missing();
    let failed = report.failed();
    for id in &missing {
        eprintln!("missing: {id}");
    }
    for r in &failed {
        eprintln!("failed: {}: {}", r.id, r.error.as_deref().unwrap_or(&r.end));
    }
    let total = report.rows.len();
    let present = total - missing.len();
    if report.wrote_summary {
        eprintln!(
            "{present} of {total} case(s) present, {} failed; summary in {}",
            failed.len(),
            out.join("summary.csv").display()
        );
    } else {
        eprintln!(
            "error: {} of {total} case(s) missing ({present} present, {} failed): no summary.csv written; rerun the shards of the missing cases (they skip what is complete) and merge again",
            missing.len(),
            failed.len()
        );
    }
    if report.all_passed() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
