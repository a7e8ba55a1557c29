//! Runner benchmark (bench binary): `cargo bench -p fmu-runner --bench runner [-- OPTIONS]`
//!
//! Options: `--scenario PATH` (default scenarios/smoke-bench.yaml: 64 glider cases),
//! `--repeat N` (default 3; the best of N is reported), `--fmpy-cases N` (default: all),
//! `--no-fmpy`. Measured side by side in one run:
//! 1. per-step overhead of the runner over stepping the FMU directly in a tight loop (the first
//!    case: same parameters and grid, every output read every step; the runner also logs them
//!    all to MCAP and reduces metrics): target <= 10 %; the same under other logging settings,
//!    and with no recorder at all (an optimiser evaluation);
//! 2. the whole batch on 1 thread and on 2 threads: target >= 1.8x;
//! 3. the same cases through fmpy simulate_fmu one by one (Python, $GLIDER_PYTHON): the ratio;
//! 4. process isolation (each case in a case worker) against in-process: the long case (cost a
//!    step), the batch on 2 threads, and short cases (cost a run and cost a case);
//! 5. two models side by side (the glider's first case and the VanDerPol fixture, 100,000 steps
//!    each): a bare loop, the runner logged and metrics-only, and fmpy simulate_fmu.
use std::path::{Path, PathBuf};
use std::time::Instant;

mod common;
use common::cpu_s;

use fmu_runner::fmu::{Instance, VarType};
use fmu_runner::scenario::Plan;
use fmu_runner::sim::{execute, run_plan, Isolation, NoRecorder, Quiet, RunOptions, WorkerCommand};

/// The runner's own executable as the case worker.
fn isolated() -> Isolation {
    Isolation::Process(WorkerCommand { program: env!("CARGO_BIN_EXE_fmu-runner").into(), args: vec!["worker".into()] })
}

/// Instantiate, set the case's values, initialise, step with every output read, terminate,
/// free: the FMU's own work for one case, with no recording.
fn direct_loop(plan: &Plan) -> (f64, u64, f64, f64) {
    let lib = plan.model.load().unwrap();
    let case = &plan.cases[0];
    let t_all = Instant::now();
    let c_all = cpu_s();
    let mut inst = Instance::new(lib.libraries[0].clone(), "direct", false).unwrap();
    inst.setup_experiment(None, plan.start_time, Some(plan.stop_time)).unwrap();
    fmu_runner::sim::case::set_values(&mut inst, plan, &case.assignments).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let by = |t: VarType| -> Vec<u32> {
        plan.recorded.iter().filter(|r| r.var_type == t).map(|r| r.value_reference).collect()
    };
    let (rv, iv, bv) = (by(VarType::Real), by(VarType::Integer), by(VarType::Boolean));
    let (mut r, mut i, mut b) = (vec![0.0; rv.len()], vec![0; iv.len()], vec![false; bv.len()]);
    let n = ((plan.stop_time - plan.start_time) / plan.step).round() as u64;
    let t0 = Instant::now();
    let mut sink = 0.0;
    for k in 0..n {
        let t = plan.start_time + k as f64 * plan.step;
        let next = plan.start_time + (k + 1) as f64 * plan.step;
        inst.do_step(t, next - t).unwrap();
        inst.get_real(&rv, &mut r).unwrap();
        inst.get_integer(&iv, &mut i).unwrap();
        inst.get_boolean(&bv, &mut b).unwrap();
        sink += r.first().copied().unwrap_or(0.0);
    }
    let loop_s = t0.elapsed().as_secs_f64();
    std::hint::black_box(sink);
    inst.terminate().unwrap();
    drop(inst);
    (t_all.elapsed().as_secs_f64(), n, loop_s, cpu_s() - c_all)
}

fn runner_single(plan: &Plan, dir: &Path, isolation: Isolation) -> (f64, f64) {
    let mut o = RunOptions::new(dir);
    o.isolation = isolation;
    o.threads = 1;
    o.resume = false;
    o.only = Some(vec![0]);
    let t0 = Instant::now();
    let c0 = cpu_s();
    let rep = run_plan(plan, &o, &Quiet).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    let dc = cpu_s() - c0;
    assert!(rep.all_passed(), "{:?}", rep.results[0].error);
    (dt, dc)
}

/// (wall s, CPU s) of the first case run through the execution with no recorder (as the
/// optimiser evaluates), the FMU loaded beforehand as `run_plan` does.
fn unrecorded(plan: &Plan) -> (f64, f64) {
    let lib = plan.model.load().unwrap();
    let never = std::sync::atomic::AtomicBool::new(false);
    let t0 = Instant::now();
    let c0 = cpu_s();
    let run = execute(plan, &lib, &plan.cases[0], &mut NoRecorder, &never);
    let dt = t0.elapsed().as_secs_f64();
    let dc = cpu_s() - c0;
    assert_eq!(run.result.status, fmu_runner::sim::CaseStatus::Passed, "{:?}", run.result.error);
    (dt, dc)
}

/// (wall s, CPU s) of the whole batch on `threads` threads (CPU: the runner's own; with
/// isolation the workers' CPU time is not in it).
fn batch(plan: &Plan, dir: &Path, threads: usize, isolation: Isolation) -> (f64, f64) {
    let mut o = RunOptions::new(dir);
    o.isolation = isolation;
    o.threads = threads;
    o.resume = false;
    let t0 = Instant::now();
    let c0 = cpu_s();
    let rep = run_plan(plan, &o, &Quiet).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    assert!(rep.all_passed());
    (dt, cpu_s() - c0)
}

/// One case of `plan` stepped `plan`'s whole time: a bare loop (instantiate to free, every
/// output read every step), the runner with the scenario's logging, the runner with `log_samples: false`, and fmpy `simulate_fmu` (with `py`, all outputs
/// recorded every step): µs a step and the ratios, best of `repeat`.
fn side_by_side(label: &str, make: &dyn Fn() -> Plan, dir: &Path, repeat: usize, py: Option<&PathBuf>, root: &Path) {
    let (plan, quiet) = (&make(), Plan { log_samples: false, ..make() });
    let inf = f64::INFINITY;
    let (mut bare, mut logged, mut metrics) = (inf, inf, inf);
    let mut steps = 0;
    for i in 0..repeat {
        let (whole_s, n, _, _) = direct_loop(plan);
        steps = n;
        bare = bare.min(whole_s);
        logged = logged.min(runner_single(plan, &dir.join(format!("logged{i}")), Isolation::InProcess).0);
        metrics = metrics.min(runner_single(&quiet, &dir.join(format!("metrics{i}")), Isolation::InProcess).0);
    }
    let us = |t: f64| t / steps as f64 * 1e6;
    print!(
        "{label}, {steps} steps, {} outputs, instantiation to free: bare loop {:.3} us/step; runner logged ({:?}, {:?}) {:.3} us/step ({:+.0} %), metrics only {:.3} us/step ({:+.0} %)",
        plan.recorded.len(),
        us(bare),
        plan.format,
        plan.compression,
        us(logged),
        (logged / bare - 1.0) * 100.0,
        us(metrics),
        (metrics / bare - 1.0) * 100.0
    );
    let Some(py) = py else {
        println!();
        return;
    };
    let mut fmpy_s = inf;
    for _ in 0..repeat.min(3) {
        let out = std::process::Command::new(py)
            .arg(root.join("tests/fixtures/bench_fmpy.py"))
            .arg(&plan.model.members[0].fmu.path)
            .arg(dir.join("logged0"))
            .arg("1")
            .output()
            .expect("runs the fmpy side ($GLIDER_PYTHON)");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        fmpy_s = fmpy_s.min(v["seconds"].as_f64().unwrap());
    }
    println!("; fmpy simulate_fmu {:.3} us/step: {:.1}x the runner logged", us(fmpy_s), fmpy_s / logged);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if !args.iter().any(|a| a == "--bench") {
        println!("runner benchmark: run it with `cargo bench -p fmu-runner --bench runner`");
        return;
    }
    let opt = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let scenario = opt("--scenario").map(PathBuf::from).unwrap_or_else(|| root.join("scenarios/smoke-bench.yaml"));
    let repeat: usize = opt("--repeat").map(|s| s.parse().unwrap()).unwrap_or(5);
    let mut load = [0f64; 3];
    // SAFETY: getloadavg fills up to 3 doubles.
    unsafe { libc::getloadavg(load.as_mut_ptr(), 3) };
    println!(
        "machine: {} CPUs online, load average {:.2} (other work on the machine slows wall-clock figures)",
        std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
        load[0]
    );
    let plan = Plan::from_yaml_file(&scenario).unwrap_or_else(|e| panic!("{e}"));
    let tmp = tempfile::tempdir().unwrap();
    println!(
        "scenario {}: {} cases, {} recorded variables, {} steps per case",
        scenario.display(),
        plan.cases.len(),
        plan.recorded.len(),
        ((plan.stop_time - plan.start_time) / plan.step).round()
    );

    // 1. Overhead per step (best of `repeat`, interleaved), on the first case made long enough
    //    (--overhead-steps, default 20000) that per-case set-up does not hide the per-step cost.
    let overhead_steps: f64 = opt("--overhead-steps").map(|s| s.parse().unwrap()).unwrap_or(20000.0);
    let mut long = Plan::from_yaml_file(&scenario).unwrap();
    long.stop_time = long.start_time + overhead_steps * long.step;
    long.timeout = None;
    let batch_plan = plan;
    let plan = long;
    let inf = f64::INFINITY;
    let (mut direct, mut runner, mut steps, mut loop_only, mut direct_cpu, mut runner_cpu) =
        (inf, inf, 0, inf, inf, inf);
    for i in 0..repeat {
        let (d, n, l, dc) = direct_loop(&plan);
        direct = direct.min(d);
        loop_only = loop_only.min(l);
        direct_cpu = direct_cpu.min(dc);
        steps = n;
        let (r, rc) = runner_single(&plan, &tmp.path().join(format!("single{i}")), Isolation::InProcess);
        runner = runner.min(r);
        runner_cpu = runner_cpu.min(rc);
    }
    let per = |t: f64| t / steps as f64 * 1e6;
    println!(
        "overhead: direct (instantiate..free, outputs read every step) {:.3} us/step (of which the step loop {:.3}), runner (same + MCAP of every output + metrics + files) {:.3} us/step: overhead {:+.1} % (target <= 10 %)",
        per(direct),
        per(loop_only),
        per(runner),
        (runner / direct - 1.0) * 100.0
    );
    println!(
        "overhead in CPU time (user + system): direct {:.3} us/step, runner {:.3} us/step: overhead {:+.1} %",
        per(direct_cpu),
        per(runner_cpu),
        (runner_cpu / direct_cpu - 1.0) * 100.0
    );
    // The same long case under other logging settings: best of `repeat`, against the direct loop.
    let variant = |label: &str, tag: &str, change: &dyn Fn(&mut Plan)| {
        let mut v = Plan::from_yaml_file(&scenario).unwrap();
        v.stop_time = plan.stop_time;
        v.timeout = None;
        change(&mut v);
        let (mut w, mut c) = (inf, inf);
        for i in 0..repeat {
            let (wi, ci) = runner_single(&v, &tmp.path().join(format!("{tag}{i}")), Isolation::InProcess);
            w = w.min(wi);
            c = c.min(ci);
        }
        println!(
            "  same with {label}: runner {:.3} us/step wall, {:.3} us/step CPU: overhead {:+.1} % wall, {:+.1} % CPU",
            per(w),
            per(c),
            (w / direct - 1.0) * 100.0,
            (c / direct_cpu - 1.0) * 100.0
        );
    };
    variant("`compression: none`", "plain", &|p| p.compression = fmu_runner::scenario::Compression::None);
    variant("`log_samples: false` (metrics only; target <= 10 % with logging off)", "quiet", &|p| {
        p.log_samples = false
    });
    // The optimiser's evaluations: the execution alone, recorded nowhere (no file at all).
    let (mut w, mut c) = (inf, inf);
    for _ in 0..repeat {
        let (wi, ci) = unrecorded(&plan);
        w = w.min(wi);
        c = c.min(ci);
    }
    println!(
        "  same with no recorder (an optimiser evaluation: no file): runner {:.3} us/step wall, {:.3} us/step CPU: overhead {:+.1} % wall, {:+.1} % CPU",
        per(w),
        per(c),
        (w / direct - 1.0) * 100.0,
        (c / direct_cpu - 1.0) * 100.0
    );

    // 2. Batch on 1 and 2 threads.
    let plan = batch_plan;
    let (mut t1, mut t2, mut c1, mut c2) = (inf, inf, inf, inf);
    for i in 0..repeat {
        let (w, c) = batch(&plan, &tmp.path().join(format!("j1-{i}")), 1, Isolation::InProcess);
        (t1, c1) = if w < t1 { (w, c) } else { (t1, c1) };
        let (w, c) = batch(&plan, &tmp.path().join(format!("j2-{i}")), 2, Isolation::InProcess);
        (t2, c2) = if w < t2 { (w, c) } else { (t2, c2) };
    }
    println!(
        "batch of {}: 1 thread {:.3} s wall ({:.3} s CPU), 2 threads {:.3} s wall ({:.3} s CPU, {:.2} cores busy): speed-up {:.2}x (target >= 1.8x)",
        plan.cases.len(),
        t1,
        c1,
        t2,
        c2,
        c2 / t2,
        t1 / t2
    );

    // 4. Process isolation against in-process, interleaved, best of `repeat` each: the long case
    //    (cost per step), the batch on 2 threads, and the batch cut to 10 steps a case (cost per
    //    case: starting workers, the request and the answer, the parent's bookkeeping).
    // A case of 100,000 steps and its first 10 steps, each in-process and isolated: the
    // difference of the differences is the cost a step, the rest the cost a run (one worker
    // started and stopped). Shorter cases leave the cost a step in the noise.
    let iso_steps = 100_000u64;
    let fresh = || Plan { timeout: None, ..Plan::from_yaml_file(&scenario).unwrap() };
    let long_plan = Plan { stop_time: plan.start_time + iso_steps as f64 * plan.step, ..fresh() };
    let first10 = Plan { stop_time: plan.start_time + 10.0 * plan.step, ..fresh() };
    let steps = iso_steps;
    let (mut li, mut lp, mut si, mut sp) = (inf, inf, inf, inf);
    for i in 0..repeat {
        li = li.min(runner_single(&long_plan, &tmp.path().join(format!("li{i}")), isolated()).0);
        lp = lp.min(runner_single(&long_plan, &tmp.path().join(format!("lp{i}")), Isolation::InProcess).0);
        si = si.min(runner_single(&first10, &tmp.path().join(format!("fi{i}")), isolated()).0);
        sp = sp.min(runner_single(&first10, &tmp.path().join(format!("fp{i}")), Isolation::InProcess).0);
    }
    let per_step_us = ((li - si) - (lp - sp)) / (steps - 10) as f64 * 1e6;
    println!(
        "isolation, one case on 1 thread: {} steps in-process {:.1} ms, isolated {:.1} ms; its first 10 steps {:.1} ms and {:.1} ms: {:.1} ms a run, {:+.3} us a step ({:+.1} % of the in-process step)",
        steps,
        lp * 1e3,
        li * 1e3,
        sp * 1e3,
        si * 1e3,
        (si - sp) * 1e3,
        per_step_us,
        per_step_us / ((lp - sp) / (steps - 10) as f64 * 1e6) * 100.0
    );
    let (mut bi, mut bp) = (inf, inf);
    for i in 0..repeat {
        bi = bi.min(batch(&plan, &tmp.path().join(format!("bi{i}")), 2, isolated()).0);
        bp = bp.min(batch(&plan, &tmp.path().join(format!("bp{i}")), 2, Isolation::InProcess).0);
    }
    println!(
        "isolation, the batch ({} cases, 2 threads): in-process {:.3} s, isolated {:.3} s: {:+.1} %",
        plan.cases.len(),
        bp,
        bi,
        (bi / bp - 1.0) * 100.0
    );
    // The cost a run and the cost a case: the batch cut to 10 steps a case, and the same with
    // every case four times (new ids), the difference of the differences.
    let short = |copies: usize| {
        let mut p = Plan::from_yaml_file(&scenario).unwrap();
        p.stop_time = p.start_time + 10.0 * p.step;
        let one = std::mem::take(&mut p.cases);
        for k in 0..copies {
            for c in &one {
                let index = p.cases.len();
                p.cases.push(fmu_runner::scenario::Case { index, id: format!("{}-{k}", c.id), ..c.clone() });
            }
        }
        p
    };
    let (s1, s4) = (short(1), short(4));
    let (mut d1, mut d4) = (inf, inf);
    let (mut p1, mut p4) = (inf, inf);
    for i in 0..repeat {
        let i1 = batch(&s1, &tmp.path().join(format!("si1-{i}")), 2, isolated()).0;
        let n1 = batch(&s1, &tmp.path().join(format!("sn1-{i}")), 2, Isolation::InProcess).0;
        let i4 = batch(&s4, &tmp.path().join(format!("si4-{i}")), 2, isolated()).0;
        let n4 = batch(&s4, &tmp.path().join(format!("sn4-{i}")), 2, Isolation::InProcess).0;
        (d1, p1) = if i1 - n1 < d1 { (i1 - n1, n1) } else { (d1, p1) };
        (d4, p4) = if i4 - n4 < d4 { (i4 - n4, n4) } else { (d4, p4) };
    }
    let extra_cases = (s4.cases.len() - s1.cases.len()) as f64;
    let per_case = (d4 - d1) / extra_cases;
    println!(
        "isolation, short cases (10 steps, 2 threads): {} cases in-process {:.3} s, isolated {:+.3} s; {} cases {:.3} s, {:+.3} s: {:.1} ms a run (starting and ending the workers), {:+.1} us a case of thread time ({:.1} us a case in-process)",
        s1.cases.len(),
        p1,
        d1,
        s4.cases.len(),
        p4,
        d4,
        (d1 - per_case * s1.cases.len() as f64) * 1e3,
        per_case * 2.0 * 1e6,
        p4 / s4.cases.len() as f64 * 2.0 * 1e6
    );

    let no_fmpy = args.iter().any(|a| a == "--no-fmpy");
    let py = std::env::var("GLIDER_PYTHON").map(PathBuf::from).unwrap_or_else(|_| root.join("target/venv/bin/python"));

    // 5. Two models side by side, 100,000 steps each: the glider's first case and the VanDerPol
    //    fixture (a cheap step, so what a master costs per step shows).
    let fixtures = tmp.path().join("fixtures");
    let built = std::process::Command::new("python3")
        .arg(root.join("tests/fixtures/build.py"))
        .arg(&fixtures)
        .output()
        .expect("python3 builds the C fixtures (tests/fixtures/build.py)");
    assert!(built.status.success(), "{}", String::from_utf8_lossy(&built.stderr));
    let vdp_yaml = fixtures.join("vanderpol-bench.yaml");
    std::fs::write(&vdp_yaml, "fmu: vanderpol.fmu\nstop_time: 1000.0\nstep: 0.01\nparameters: {mu: 1.0}\n").unwrap();
    let vdp = || Plan { timeout: None, ..Plan::from_yaml_file(&vdp_yaml).unwrap_or_else(|e| panic!("{e}")) };
    let glider = || Plan { stop_time: plan.start_time + iso_steps as f64 * plan.step, ..fresh() };
    let models: [(&str, &dyn Fn() -> Plan); 2] = [("glider (first case)", &glider), ("VanDerPol (mu = 1)", &vdp)];
    for (k, (label, make)) in models.iter().enumerate() {
        side_by_side(label, make, &tmp.path().join(format!("models-{k}")), repeat, (!no_fmpy).then_some(&py), &root);
    }

    // 3. fmpy, case by case, on the same cases.
    if no_fmpy {
        return;
    }
    let max = opt("--fmpy-cases").unwrap_or_else(|| plan.cases.len().to_string());
    let out = std::process::Command::new(&py)
        .arg(root.join("tests/fixtures/bench_fmpy.py"))
        .arg(&plan.model.members[0].fmu.path)
        .arg(tmp.path().join("j1-0"))
        .arg(&max)
        .output()
        .expect("runs the fmpy side ($GLIDER_PYTHON)");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (n, secs) = (v["cases"].as_u64().unwrap() as f64, v["seconds"].as_f64().unwrap());
    let fmpy_per_case = secs / n;
    let runner_per_case_1 = t1 / plan.cases.len() as f64;
    let runner_per_case_2 = t2 / plan.cases.len() as f64;
    println!(
        "fmpy simulate_fmu: {n} cases in {secs:.3} s ({:.1} ms/case); runner {:.2} ms/case on 1 thread, {:.2} ms/case on 2: runner {:.0}x faster on 1 thread, {:.0}x on 2 (target >= 50x)",
        fmpy_per_case * 1e3,
        runner_per_case_1 * 1e3,
        runner_per_case_2 * 1e3,
        fmpy_per_case / runner_per_case_1,
        fmpy_per_case / runner_per_case_2
    );
}
