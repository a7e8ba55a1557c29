//! `glider-studies`: runs the trade studies of `scenarios/` through the generic runner, derives
//! the seed comparisons, draws the plots and writes the findings report.
//!
//!   glider-studies gen [--check]            write (or check) scenarios/wing-cases.yaml
//!   glider-studies run [--smoke] [--docs | --check-docs] [-o DIR] [-j N] [--only-combined | --only-waypoints]
//!   glider-studies check [-o DIR] [-j N]
//!
//! `--smoke` runs a reduced version of every study and checks its key numbers (exit 1 if one
//! fails); `--docs` writes docs/studies.md, docs/plots/ and the README's trade-study section from
//! the run; `--check-docs` checks the key numbers of a full run and compares docs/studies.md and
//! the README's section with it (exit 1 on a difference). `--docs` also writes the committed
//! result rows, `scenarios/studies/results/`, which `check` tests the current model against in
//! seconds: docs/studies.md and the README from the committed report, and the cases re-run (every
//! case of the batch studies, one case of each optimisation) row for row, byte for byte.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, Context, Result};
use glider_studies::optimize::{Optimization, OptimizeObserver};
use glider_studies::studies::{self, PowerRow};
use glider_studies::waypoints;
use glider_studies::{repo_root, report, run_scenario};

struct Args {
    cmd: String,
    smoke: bool,
    docs: bool,
    check_docs: bool,
    check: bool,
    only_combined: bool,
    only_waypoints: bool,
    out: PathBuf,
    threads: usize,
}

fn parse() -> Result<Args> {
    let mut it = std::env::args().skip(1);
    let cmd = it.next().ok_or_else(|| {
        anyhow!(
            "usage: glider-studies gen [--check] | run [--smoke] [--docs | --check-docs] [--only-combined | --only-waypoints] [-o DIR] [-j N] | check [-o DIR] [-j N]"
        )
    })?;
    let mut a = Args {
        smoke: false,
        docs: false,
        check_docs: false,
        check: false,
        only_combined: false,
        only_waypoints: false,
        // the check's re-runs go beside a full run's folder, not into it
        out: repo_root().join(if cmd == "check" { "target/studies-check" } else { "target/studies" }),
        threads: 0,
        cmd,
    };
    while let Some(x) = it.next() {
        match x.as_str() {
            "--smoke" => a.smoke = true,
            "--docs" => a.docs = true,
            "--check-docs" => a.check_docs = true,
            "--check" => a.check = true,
            "--only-combined" => a.only_combined = true,
            "--only-waypoints" => a.only_waypoints = true,
            "-o" | "--out" => a.out = PathBuf::from(it.next().ok_or_else(|| anyhow!("-o needs a folder"))?),
            "-j" | "--threads" => {
                let v = it.next().ok_or_else(|| anyhow!("-j needs a number"))?;
                a.threads = v.parse().map_err(|_| anyhow!("-j {v}: expected a whole number of threads"))?;
            }
            other => return Err(anyhow!("unknown argument '{other}'")),
        }
    }
    if a.docs && a.smoke {
        return Err(anyhow!("--docs writes the committed result rows of a full run: it goes without --smoke"));
    }
    if a.docs && (a.only_combined || a.only_waypoints) {
        return Err(anyhow!(
            "--docs writes every study's rows and documents: it goes without --only-combined and --only-waypoints"
        ));
    }
    if a.check_docs && (a.smoke || a.docs || a.only_combined || a.only_waypoints) {
        return Err(anyhow!("--check-docs compares a full run: it goes without --smoke, --docs and --only-combined"));
    }
    Ok(a)
}

struct OptProgress {
    bar: Option<indicatif::ProgressBar>,
}
impl OptimizeObserver for OptProgress {
    fn started(&self, cases: usize) {
        if let Some(b) = &self.bar {
            b.set_length(cases as u64);
        }
    }
    fn case_done(&self, _o: &glider_studies::optimize::CaseOptimum) {
        if let Some(b) = &self.bar {
            b.inc(1);
        }
    }
}

fn optimize(
    spec: &Path,
    out: &Path,
    threads: usize,
    smoke: bool,
) -> Result<(Optimization, Vec<glider_studies::optimize::CaseOptimum>, f64)> {
    let mut opt = Optimization::from_yaml_file(spec).map_err(|e| anyhow!("{e}"))?;
    let n = opt.plan.cases.len();
    let only: Option<Vec<usize>> = smoke.then(|| vec![0, n - 1]);
    if smoke {
        // A smoke-sized search: one start, one restart, 60 evaluations.
        opt.settings.max_evaluations = opt.settings.max_evaluations.min(60);
        opt.starts = 1;
        opt.restarts = 1;
    }
    use std::io::IsTerminal;
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(0);
        b.set_style(
            indicatif::ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} optimisations {elapsed_precise}")
                .expect("template"),
        );
        b.set_message(spec.file_name().unwrap_or_default().to_string_lossy().to_string());
        b
    });
    let t = std::time::Instant::now();
    let obs = OptProgress { bar };
    let optima = opt.run(out, threads, only.as_deref(), &obs).map_err(|e| anyhow!("{e}"))?;
    if let Some(b) = &obs.bar {
        b.finish_and_clear();
    }
    Ok((opt, optima, t.elapsed().as_secs_f64()))
}

fn main() -> ExitCode {
    match real_main() {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<bool> {
    let a = parse()?;
    let root = repo_root();
    let sc = root.join("scenarios");
    match a.cmd.as_str() {
        "gen" => {
            let mut ok = true;
            for (file, text, source) in [
                ("wing-cases.yaml", studies::wing_yaml()?, "the plant's trims"),
                (waypoints::SCENARIO, waypoints::waypoint_yaml(), "scenarios/studies/src/waypoints.rs"),
            ] {
                let path = sc.join(file);
                if a.check {
                    let old = std::fs::read_to_string(&path).unwrap_or_default();
                    if old != text {
                        eprintln!(
                            "{} is out of date with {source}: run `cargo run -p glider-studies -- gen`",
                            path.display()
                        );
                        ok = false;
                    } else {
                        println!("{} is up to date", path.display());
                    }
                } else {
                    std::fs::write(&path, text).with_context(|| format!("{}", path.display()))?;
                    println!("wrote {}", path.display());
                }
            }
            Ok(ok)
        }
        "run" => run(&a, &sc),
        "check" => check(&a, &sc),
        other => Err(anyhow!("unknown command '{other}' (gen, run, check)")),
    }
}

fn run(a: &Args, sc: &Path) -> Result<bool> {
    let out = &a.out;
    std::fs::create_dir_all(out)?;
    let plots = out.join("plots");
    std::fs::create_dir_all(&plots)?;
    let mut r = report::Report { smoke: a.smoke, ..Default::default() };
    if a.only_waypoints {
        // The waypoint study alone: its plots and its section of the report, to look at.
        let wp = run_waypoints(a, sc, out, &plots)?;
        let path = out.join("waypoints.md");
        std::fs::write(&path, waypoints::section(&wp))?;
        for f in waypoints::checks(&wp) {
            eprintln!("CHECK FAILED: {f}");
        }
        eprintln!("{} written, plots in {}", path.display(), plots.display());
        return Ok(true);
    }

    // Combined matrix (the README's main job): full in a normal run, a slice in the smoke run.
    let comb_plan_len = 180;
    let only = a.smoke.then(|| (0..comb_plan_len).filter(|k| k / 36 < 2 && k % 6 == 2).collect::<Vec<_>>());
    let comb = run_scenario(&sc.join("combined.yaml"), &out.join("combined"), a.threads, only, "combined matrix")?;
    studies::combined_plots(&comb, &plots)?;
    r.combined = Some(report::combined_summary(&comb));
    if a.only_combined {
        eprintln!("{}", r.combined.as_ref().map(|c| c.line.clone()).unwrap_or_default());
        eprintln!("MCAP files and summary.csv in {}; plots in {}", out.join("combined").display(), plots.display());
        return Ok(true);
    }

    // Wing cases.
    let wing = run_scenario(&sc.join("wing-cases.yaml"), &out.join("wing-cases"), a.threads, None, "wing cases")?;
    let rows = studies::wing_rows(&wing)?;
    studies::wing_plots(&rows, &wing, &plots)?;
    r.wing = rows;

    // Seed 000 Table 3 and the sensor-power sweep at fixed settings.
    let t3 = run_scenario(&sc.join("table3.yaml"), &out.join("table3"), a.threads, None, "table 3")?;
    r.table3 = t3
        .results
        .iter()
        .map(|x| report::Table3Model {
            group: x.name.clone().unwrap_or_default(),
            cycle_time_s: t3.metric(x, "cycle.time.final"),
            range_m: t3.metric(x, "cycle.range.final"),
            f_m_per_j: t3.metric(x, "range_per_energy.final"),
            energy_j: t3.metric(x, "cycle.energy.final"),
        })
        .collect();
    let only = a.smoke.then(|| vec![0, 2, 8, 9, 11, 17]);
    let sp = run_scenario(&sc.join("sensor-power.yaml"), &out.join("sensor-power"), a.threads, only, "sensor power")?;
    let prow: Vec<PowerRow> = studies::power_rows(&sp);
    r.power = prow.clone();

    // Optimiser per sensor power, both strategies.
    let mut optima_pts = Vec::new();
    for (m, name) in [(1, "cgsm"), (2, "hgsm")] {
        let (opt, optima, wall) = optimize(
            &sc.join(format!("optimize-{name}.yaml")),
            &out.join(format!("optimize-{name}")),
            a.threads,
            a.smoke,
        )?;
        let evals: usize = optima.iter().map(|o| o.evaluations).sum();
        r.optimizer_speed.push(report::OptimizerSpeed {
            strategy: name.to_uppercase(),
            optimisations: optima.len(),
            evaluations: evals,
            wall_s: wall,
        });
        let budget = opt.settings.max_evaluations;
        for o in &optima {
            let p = glider_studies::Run::param(&o.result, "energy.sensor_power");
            let at_bounds = opt
                .parameters
                .iter()
                .zip(&o.x)
                .filter_map(|(p, v)| {
                    let tol = 1e-3 * (p.max - p.min);
                    if (v - p.min).abs() <= tol {
                        Some(format!("{} (min)", p.name))
                    } else if (p.max - v).abs() <= tol {
                        Some(format!("{} (max)", p.name))
                    } else {
                        None
                    }
                })
                .collect();
            optima_pts.push((m, p, o.objective));
            r.optima.push(report::OptRow {
                mode: m,
                power_w: p,
                x: o.x.clone(),
                f: o.objective,
                evaluations: o.evaluations,
                converged: o.converged,
                feasible: o.feasible,
                cycle_time_s: o.result.metric("cycle.time.final").unwrap_or(f64::NAN),
                range_m: o.result.metric("cycle.range.final").unwrap_or(f64::NAN),
                speed_m_s: o.result.metric("cycle.range.final").unwrap_or(f64::NAN)
                    / o.result.metric("cycle.time.final").unwrap_or(f64::NAN),
                stopped: if o.converged { "tolerance".into() } else { format!("budget ({budget} evaluations)") },
                at_bounds,
            });
        }
    }
    let env = vec![(1, r.envelope_curve(1)), (2, r.envelope_curve(2))];
    studies::power_plots(&prow, &optima_pts, &env, &sp, &plots)?;

    // Seed 000's choices one at a time, at each strategy's best known settings at the lowest power.
    if let Some((p, xc, xh)) = seed_difference_settings(&r) {
        let dir = out.join("seed-differences");
        let yaml = write_seed_difference_scenario(&dir, p, xc, xh, &mut r)?;
        let sd = run_scenario(&yaml, &dir.join("out"), a.threads, None, "seed 000 differences")?;
        r.seed_diff = studies::seed_difference_rows(&sd);
        r.seed_diff_power_w = p;
    }

    // Currents.
    let only = a.smoke.then(|| (0..60).filter(|k| [0, 5, 8, 11].contains(&(k % 12))).collect::<Vec<_>>());
    let cur = run_scenario(&sc.join("currents.yaml"), &out.join("currents"), a.threads, only, "currents")?;
    let crow = studies::current_rows(&cur);
    studies::current_plots(&crow, &plots)?;
    r.currents = crow;

    let (wrows, wp) = run_waypoints_rows(a, sc, out, &plots)?;
    r.waypoints = wrows;
    r.wall = [
        ("combined matrix", &comb),
        ("wing cases", &wing),
        ("sensor power", &sp),
        ("currents", &cur),
        (waypoints::LABEL, &wp),
    ]
    .into_iter()
    .map(|(study, run)| report::StudyWall { study: study.into(), cases: run.results.len(), wall_s: run.wall_s })
    .collect();

    let text = r.markdown();
    std::fs::write(out.join("studies.md"), &text)?;
    let readme_section = r.readme_section();
    std::fs::write(out.join("readme-section.md"), &readme_section)?;
    let mut failures = r.checks();
    if a.check_docs {
        failures.extend(committed_docs_differences(&text, &readme_section)?);
    }
    for f in &failures {
        eprintln!("CHECK FAILED: {f}");
    }
    if a.docs {
        let docs = repo_root().join("docs");
        std::fs::create_dir_all(docs.join("plots"))?;
        std::fs::write(docs.join("studies.md"), &text)?;
        for e in std::fs::read_dir(&plots)? {
            let e = e?;
            std::fs::copy(e.path(), docs.join("plots").join(e.file_name()))?;
        }
        let readme = repo_root().join("README.md");
        let updated = glider_studies::docs::readme_with_section(&std::fs::read_to_string(&readme)?, &readme_section)
            .map_err(|e| anyhow!(e))?;
        std::fs::write(&readme, updated)?;
        commit_results(&r, out)?;
        eprintln!(
            "wrote docs/studies.md, docs/plots/, the README's trade-study section and the result rows in {}",
            glider_studies::results::RESULTS_DIR
        );
    }
    eprintln!("{}", r.combined.as_ref().map(|c| c.line.clone()).unwrap_or_default());
    eprintln!("studies written to {} (report studies.md, plots in {})", out.display(), plots.display());
    if a.smoke || a.check_docs {
        eprintln!("{} check(s) failed", failures.len());
        return Ok(failures.is_empty());
    }
    Ok(true)
}

/// Where docs/studies.md (but its speed section) and the README's trade-study section differ
/// from what this run generates.
fn committed_docs_differences(report: &str, readme_section: &str) -> Result<Vec<String>> {
    use glider_studies::docs::{differences, readme_with_section, without_speed};
    let root = repo_root();
    let read = |p: &str| std::fs::read_to_string(root.join(p)).with_context(|| format!("reading {p}"));
    let (studies_md, readme) = (read("docs/studies.md")?, read("README.md")?);
    let mut out = differences("docs/studies.md", without_speed(&studies_md), without_speed(report));
    let regenerated = readme_with_section(&readme, readme_section).map_err(|e| anyhow!(e))?;
    out.extend(differences("README.md", &readme, &regenerated));
    if !out.is_empty() {
        out.push("the committed documents are not what the model gives now: `cargo run --release -p glider-studies -- run --docs`".into());
    }
    Ok(out)
}

/// The waypoint study (the smoke run flies the check's cases only), its rows and plots.
fn run_waypoints_rows(
    a: &Args,
    sc: &Path,
    out: &Path,
    plots: &Path,
) -> Result<(Vec<waypoints::WaypointRow>, glider_studies::Run)> {
    let wp_yaml = sc.join(waypoints::SCENARIO);
    let only = if a.smoke { Some(waypoint_check_cases(&wp_yaml)?) } else { None };
    let wp = run_scenario(&wp_yaml, &out.join(waypoints::STEM), a.threads, only, waypoints::LABEL)?;
    let rows = waypoints::waypoint_rows(&wp);
    waypoints::waypoint_plots(&wp, &rows, plots)?;
    Ok((rows, wp))
}

fn run_waypoints(a: &Args, sc: &Path, out: &Path, plots: &Path) -> Result<Vec<waypoints::WaypointRow>> {
    Ok(run_waypoints_rows(a, sc, out, plots)?.0)
}

/// The indices of the waypoint study's cases that `check` (and the smoke run) fly again: every
/// case named in [`waypoints::CHECK_CASES`]; an error if one of those names is not in the plan.
fn waypoint_check_cases(scenario: &Path) -> Result<Vec<usize>> {
    let plan = fmu_runner::scenario::Plan::from_yaml_file(scenario).map_err(|e| anyhow!("{e}"))?;
    let mut only = Vec::new();
    for name in waypoints::CHECK_CASES {
        let found: Vec<usize> =
            plan.cases.iter().filter(|c| c.name.as_deref() == Some(name)).map(|c| c.index).collect();
        if found.is_empty() {
            return Err(anyhow!("{}: no case named {name} (waypoints::CHECK_CASES)", scenario.display()));
        }
        only.extend(found);
    }
    Ok(only)
}

/// Each strategy's best known settings at the lowest power (the envelope's first point and the
/// optimum it was priced from): the settings seed 000's choices are flown at, one at a time.
fn seed_difference_settings(r: &report::Report) -> Option<(f64, [f64; 4], [f64; 4])> {
    let best_x = |m: i32| -> Option<(f64, [f64; 4])> {
        let e = *r.envelope(m).first()?;
        let o = r.optima.iter().find(|o| o.mode == m && o.power_w == e.2)?;
        Some((e.0, [o.x[0], o.x[1], o.x[2], o.x[3]]))
    };
    let ((p, xc), (_, xh)) = (best_x(1)?, best_x(2)?);
    Some((p, xc, xh))
}

/// Writes the seed-difference scenario into `dir` (at the best settings and at group 1) and
/// keeps the mirrored-sign compressibility in `r`; returns the scenario's path.
fn write_seed_difference_scenario(
    dir: &Path,
    power_w: f64,
    xc: [f64; 4],
    xh: [f64; 4],
    r: &mut report::Report,
) -> Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let yaml = dir.join("scenario.yaml");
    let fmu = repo_root().join("target/fmu/Glider.fmu");
    let settings = [("best", xc, xh), ("group-1", studies::GROUP1_X, studies::GROUP1_X)];
    let (eps, db) = studies::seed_sign_eps_p()?;
    std::fs::write(&yaml, studies::seed_difference_yaml(&fmu, &settings, power_w, eps))?;
    r.seed_sign = (eps, db);
    Ok(yaml)
}

/// Writes the committed result rows of a full run in `out`: every study's summary.csv, each
/// optimisation's optimum.csv and summary.csv, and the report (see `glider_studies::results`).
fn commit_results(r: &report::Report, out: &Path) -> Result<()> {
    use glider_studies::results::*;
    if r.smoke {
        return Err(anyhow!("the committed result rows come from a full run: --docs goes without --smoke"));
    }
    let dir = results_dir();
    std::fs::create_dir_all(&dir).with_context(|| format!("{}", dir.display()))?;
    for (stem, _, _) in BATCH_STUDIES {
        commit_table(&out.join(stem).join("summary.csv"), &dir.join(format!("{stem}.csv")))?;
    }
    commit_table(&out.join("seed-differences/out/summary.csv"), &dir.join(format!("{SEED_DIFFERENCES}.csv")))?;
    let stem = waypoints::STEM;
    commit_table(&out.join(stem).join("summary.csv"), &dir.join(format!("{stem}.csv")))?;
    for (name, _) in OPTIMISATIONS {
        for table in ["optimum", "summary"] {
            commit_table(
                &out.join(format!("optimize-{name}")).join(format!("{table}.csv")),
                &dir.join(format!("optimize-{name}.{table}.csv")),
            )?;
        }
    }
    write_atomic(&dir.join(REPORT_FILE), report_to_yaml(r)?.as_bytes())
}

/// `glider-studies check`: the studies checked from the committed result rows. (a) The committed
/// report's key numbers (`Report::checks`) and docs/studies.md (its speed section aside) and the
/// README's section regenerated from it; (b) every case of the batch studies and of the
/// seed-difference runs re-run with the current FMU, and one case of each optimisation optimised
/// again in full, each fresh row compared byte for byte with its committed row.
fn check(a: &Args, sc: &Path) -> Result<bool> {
    use glider_studies::results::*;
    let t0 = std::time::Instant::now();
    let dir = results_dir();
    let mut committed = load_report(&dir.join(REPORT_FILE))?;
    let mut failures = committed.checks();
    failures.extend(committed_docs_differences(&committed.markdown(), &committed.readme_section())?);
    let out = &a.out;
    std::fs::create_dir_all(out)?;
    let mut cases = 0;
    // The optimisations are sequential searches, one per case: each gets a thread of its own
    // while the batch studies run beside them.
    let optimised = std::thread::scope(|s| -> Result<Vec<(String, usize)>> {
        let jobs: Vec<_> = OPTIMISATIONS
            .iter()
            .map(|&(name, spec)| {
                let (spec, out) = (sc.join(spec), out.join(format!("optimize-{name}")));
                s.spawn(move || -> Result<(String, usize)> {
                    let opt = Optimization::from_yaml_file(&spec).map_err(|e| anyhow!("{e}"))?;
                    let optima = opt
                        .run(&out, 1, Some(&OPTIMISATION_SAMPLE[..]), &OptProgress { bar: None })
                        .map_err(|e| anyhow!("{}: {e}", spec.display()))?;
                    Ok((name.to_string(), optima.iter().map(|o| o.evaluations).sum()))
                })
            })
            .collect();
        for (stem, yaml, label) in BATCH_STUDIES {
            let run = run_scenario(&sc.join(yaml), &out.join(stem), a.threads, None, label)?;
            cases += run.results.len();
            failures.extend(file_differences(
                &format!("{RESULTS_DIR}/{stem}.csv"),
                &dir.join(format!("{stem}.csv")),
                &run.out.join("summary.csv"),
            )?);
        }
        // The waypoint study: every strategy and correction of the check's currents.
        let wp_yaml = sc.join(waypoints::SCENARIO);
        let wp = run_scenario(
            &wp_yaml,
            &out.join(waypoints::STEM),
            a.threads,
            Some(waypoint_check_cases(&wp_yaml)?),
            waypoints::LABEL,
        )?;
        cases += wp.results.len();
        failures.extend(file_differences(
            &format!("{RESULTS_DIR}/{}.csv", waypoints::STEM),
            &dir.join(format!("{}.csv", waypoints::STEM)),
            &wp.out.join("summary.csv"),
        )?);
        if let Some((p, xc, xh)) = seed_difference_settings(&committed) {
            let sd_dir = out.join("seed-differences");
            let yaml = write_seed_difference_scenario(&sd_dir, p, xc, xh, &mut committed)?;
            let run = run_scenario(&yaml, &sd_dir.join("out"), a.threads, None, "seed 000 differences")?;
            cases += run.results.len();
            failures.extend(file_differences(
                &format!("{RESULTS_DIR}/{SEED_DIFFERENCES}.csv"),
                &dir.join(format!("{SEED_DIFFERENCES}.csv")),
                &run.out.join("summary.csv"),
            )?);
        } else {
            failures.push(format!("{RESULTS_DIR}/{REPORT_FILE}: no optima to fly the seed-difference runs at"));
        }
        jobs.into_iter().map(|j| j.join().map_err(|_| anyhow!("an optimisation thread panicked"))?).collect()
    })?;
    let mut evaluations = 0;
    for (name, n) in &optimised {
        evaluations += n;
        for table in ["optimum", "summary"] {
            failures.extend(file_differences(
                &format!("{RESULTS_DIR}/optimize-{name}.{table}.csv"),
                &dir.join(format!("optimize-{name}.{table}.csv")),
                &out.join(format!("optimize-{name}")).join(format!("{table}.csv")),
            )?);
        }
    }
    for f in &failures {
        eprintln!("CHECK FAILED: {f}");
    }
    eprintln!(
        "studies checked from {RESULTS_DIR}: {cases} case(s) re-run, {} optimisation(s) with {evaluations} evaluations, in {:.1} s; {} check(s) failed",
        optimised.len(),
        t0.elapsed().as_secs_f64(),
        failures.len()
    );
    if !failures.is_empty() {
        eprintln!(
            "if the model was changed on purpose, regenerate the rows and documents: `cargo run --release -p glider-studies -- run --docs`"
        );
    }
    Ok(failures.is_empty())
}
