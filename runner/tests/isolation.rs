//! Process isolation: cases in case workers write exactly what in-process cases write; an FMU
//! that segfaults, aborts, hangs, allocates without bound or overflows its stack (the `faulty`
//! fixture, in its third step) fails its own case with the reason, and the batch goes on with
//! the other cases' outputs unchanged; SIGTERM and a killed runner leave no worker behind.
mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, BatchReport, CaseStatus, Isolation, Quiet, RunError, RunOptions, WorkerCommand};

fn worker() -> WorkerCommand {
    WorkerCommand { program: env!("CARGO_BIN_EXE_fmu-runner").into(), args: vec!["worker".into()] }
}

fn run(plan: &Plan, out: &Path, isolation: Isolation) -> BatchReport {
    let mut o = RunOptions::new(out);
    o.threads = 2;
    o.isolation = isolation;
    run_plan(plan, &o, &Quiet).unwrap()
}

/// The files of a run that must not depend on where its cases ran (timing.csv and the wall time
/// in the case records do).
fn comparable(out: &Path) -> Vec<(String, Vec<u8>)> {
    files(out)
        .into_iter()
        .filter(|f| f != "timing.csv")
        .map(|f| {
            let bytes = std::fs::read(out.join(&f)).unwrap();
            if f.starts_with("cases/") {
                let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
                v["wall_time_s"] = serde_json::Value::Null;
                (f, serde_json::to_vec(&v).unwrap())
            } else {
                (f, bytes)
            }
        })
        .collect()
}

#[test]
fn workers_write_what_an_in_process_run_writes() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "mixed",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nparameters:\n  label: abc\nevents:\n  - time: 0.5\n    set: {gain: 10.0}\n\
         inputs:\n  u: [[0.0, 1.0], [1.0, 2.0]]\nmatrix:\n  product:\n    k: [0.5, 1.0, 2.0]\n    x0: [0.0, 1.0]\n\
         metrics:\n  lag.x: [final, integral]\n",
    );
    let mut plan = Plan::from_yaml_file(&s).unwrap();
    // Changed after it was built (as the benches do): the workers get the plan as it is.
    plan.stop_time = 0.6;
    let (a, b) = (d.path().join("in-process"), d.path().join("isolated"));
    assert!(run(&plan, &a, Isolation::InProcess).all_passed());
    assert!(run(&plan, &b, Isolation::Process(worker())).all_passed());
    let (fa, fb) = (comparable(&a), comparable(&b));
    assert_eq!(fa.len(), 6 * 3 + 2, "{:?}", files(&a));
    assert_eq!(fa.iter().map(|f| &f.0).collect::<Vec<_>>(), fb.iter().map(|f| &f.0).collect::<Vec<_>>());
    for ((name, x), (_, y)) in fa.iter().zip(&fb) {
        assert!(x == y, "{name} differs between an in-process and an isolated run");
    }
    let summary = String::from_utf8_lossy(&fb.iter().find(|f| f.0 == "summary.csv").unwrap().1).into_owned();
    assert!(summary.lines().skip(1).all(|l| l.contains(",stop_time,0.6,6,")), "{summary}");
}

const FAULTS: [(i64, &str); 6] = [
    (0, ""),
    (1, "the case's process was killed by SIGSEGV (invalid memory reference, signal 11)"),
    (2, "the case's process was killed by SIGABRT (aborted, signal 6)"),
    (3, "timeout: the case took longer than 2 s of wall clock and had not returned from the FMU 1.2 s later"),
    (4, "memory limit: the case's process "),
    (5, "stack overflow: the case overflowed its thread's stack"),
];

fn faulty(dir: &Path, faults: &str) -> Plan {
    let s = scenario(
        dir,
        "faulty",
        &format!(
            "fmu: {{fmu}}\nstop_time: 1.0\nstep: 0.1\ntimeout_s: 2\nmemory_limit_mb: 256\n\
             matrix:\n  product:\n    fault: [{faults}]\n    k: [1.0, 2.0, 3.0]\nmetrics:\n  x: [final, integral]\n"
        ),
    );
    Plan::from_yaml_file(&s).unwrap()
}

/// The summary's rows by case id, header first.
fn rows(out: &Path) -> Vec<String> {
    std::fs::read_to_string(out.join("summary.csv")).unwrap().lines().map(str::to_string).collect()
}

#[test]
fn each_fault_fails_its_own_case_and_the_others_are_untouched() {
    let d = tempfile::tempdir().unwrap();
    let bad_dir = d.path().join("bad");
    let good_dir = d.path().join("good");
    std::fs::create_dir_all(&bad_dir).unwrap();
    std::fs::create_dir_all(&good_dir).unwrap();
    let bad = faulty(&bad_dir, "0, 1, 2, 3, 4, 5");
    let good = faulty(&good_dir, "0");
    let (bo, go) = (d.path().join("bad-out"), d.path().join("good-out"));
    let t = Instant::now();
    let rep = run(&bad, &bo, Isolation::Process(worker()));
    let wall = t.elapsed();
    assert!(run(&good, &go, Isolation::Process(worker())).all_passed());
    assert_eq!(rep.results.len(), 18);
    for r in &rep.results {
        let fault: i64 = r.parameters[0].1.parse().unwrap();
        let expected = FAULTS[fault as usize].1;
        if fault == 0 {
            assert_eq!(r.status, CaseStatus::Passed, "{r:?}");
            assert_eq!((r.steps, r.final_time_s), (10, 1.0));
            assert_eq!(r.metric("x.final").unwrap(), r.parameters[1].1.parse::<f64>().unwrap());
        } else {
            assert_eq!(r.status, CaseStatus::Failed, "fault {fault}: {r:?}");
            let err = r.error.as_deref().unwrap();
            assert!(err.starts_with(expected), "fault {fault}: {err}");
            assert!(!bo.join(format!("{}.mcap", r.id)).exists(), "a dead case left an MCAP");
            let log = std::fs::read_to_string(bo.join(format!("{}.log", r.id))).unwrap();
            assert!(log.contains(err), "fault {fault}: the log does not say why: {log}");
        }
    }
    // The hangs took their time limit plus the grace, two at a time; nothing else waited.
    assert!(wall < Duration::from_secs(12), "{wall:?}");
    // The well-behaved cases: the same rows and the same samples as in a batch without faults.
    let (br, gr) = (rows(&bo), rows(&go));
    assert_eq!(br[0], gr[0]);
    for g in &gr[1..] {
        assert!(br.contains(g), "row {g} differs with the faulty cases in the batch");
    }
    for r in rep.results.iter().filter(|r| r.status == CaseStatus::Passed) {
        let name = format!("{}.mcap", r.id);
        let (x, y) = (std::fs::read(bo.join(&name)).unwrap(), std::fs::read(go.join(&name)).unwrap());
        let msgs = |data: &[u8]| -> Vec<(u64, Vec<u8>)> {
            mcap::MessageStream::new(data).unwrap().map(|m| m.unwrap()).map(|m| (m.log_time, m.data.to_vec())).collect()
        };
        assert_eq!(msgs(&x).len(), 11);
        assert_eq!(msgs(&x), msgs(&y), "{name}: samples differ");
    }
    // Nothing under a temporary name, no lock file of a dead worker.
    let left: Vec<String> = files(&bo).into_iter().filter(|f| f.contains(".tmp-") || f.contains(".owner-")).collect();
    assert!(left.is_empty(), "{left:?}");
    // A rerun keeps the passed cases and runs the failed ones again, to the same summary.
    let before = std::fs::read(bo.join("summary.csv")).unwrap();
    let again = run(&bad, &bo, Isolation::Process(worker()));
    assert_eq!(again.results.iter().filter(|r| r.reused).count(), 3);
    assert_eq!(std::fs::read(bo.join("summary.csv")).unwrap(), before);
}

#[test]
fn a_memory_limit_needs_isolation() {
    let d = tempfile::tempdir().unwrap();
    let plan = faulty(d.path(), "0");
    let mut o = RunOptions::new(d.path().join("out"));
    o.isolation = Isolation::InProcess;
    let e = run_plan(&plan, &o, &Quiet).unwrap_err();
    assert!(matches!(e, RunError::MemoryLimitInProcess { .. }), "{e}");
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("memory_limit_mb needs the cases in processes of their own"), "{e}");
}

#[test]
fn a_worker_that_cannot_start_is_one_error_before_any_case() {
    let d = tempfile::tempdir().unwrap();
    let plan = faulty(d.path(), "0");
    let mut o = RunOptions::new(d.path().join("out"));
    // A program that is not a case worker: it exits at once.
    o.isolation = Isolation::Process(WorkerCommand { program: "/bin/true".into(), args: vec![] });
    let e = run_plan(&plan, &o, &Quiet).unwrap_err();
    assert_eq!(e.exit_code(), 5, "{e}");
    assert!(e.to_string().starts_with("cannot start a case worker (/bin/true):"), "{e}");
    let written: Vec<String> = files(&d.path().join("out")).into_iter().filter(|f| f.ends_with(".json")).collect();
    assert_eq!(written, ["plan.json"], "a case was written");
}

/// The pids of the processes whose parent is `pid`.
fn children(pid: u32) -> Vec<u32> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(p) = e.file_name().to_string_lossy().parse::<u32>() else { continue };
        let Ok(stat) = std::fs::read_to_string(format!("/proc/{p}/stat")) else { continue };
        // pid (comm) state ppid …; comm may hold spaces, so read after the last ')'.
        let ppid = stat.rsplit_once(')').and_then(|(_, rest)| rest.split_whitespace().nth(1)?.parse::<u32>().ok());
        if ppid == Some(pid) {
            out.push(p);
        }
    }
    out
}

fn alive(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .is_ok_and(|s| s.rsplit_once(')').is_some_and(|(_, r)| !r.trim_start().starts_with('Z')))
}

/// Starts `fmu-runner run` on hanging cases (no time limit) and waits until both its workers
/// are stuck in the FMU; returns the runner and the workers' pids.
fn hanging_run(dir: &Path) -> (std::process::Child, Vec<u32>) {
    let s = scenario(
        dir,
        "faulty",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  product:\n    fault: [3]\n    k: [1.0, 2.0, 3.0, 4.0]\n",
    );
    let child = Command::new(env!("CARGO_BIN_EXE_fmu-runner"))
        .args(["run", s.to_str().unwrap(), "-j", "2", "-o"])
        .arg(dir.join("out"))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t = Instant::now();
    let workers = loop {
        let w = children(child.id());
        if w.len() == 2 || t.elapsed() > Duration::from_secs(20) {
            break w;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    std::thread::sleep(Duration::from_millis(300)); // into the third step
    (child, workers)
}

#[test]
fn sigterm_ends_a_run_stuck_in_the_fmu() {
    let d = tempfile::tempdir().unwrap();
    let (mut child, workers) = hanging_run(d.path());
    assert_eq!(workers.len(), 2, "the workers did not start");
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(t.elapsed() < Duration::from_secs(10), "SIGTERM did not end the runner");
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    for w in workers {
        assert!(!alive(w), "worker {w} outlived the runner");
    }
    let out = d.path().join("out");
    let left: Vec<String> = files(&out).into_iter().filter(|f| f.contains(".tmp-") || f.contains(".owner-")).collect();
    assert!(left.is_empty(), "{left:?}");
    assert!(files(&out).iter().all(|f| !f.ends_with(".mcap")), "a cancelled case was kept");
}

#[test]
fn workers_die_with_a_killed_runner() {
    let d = tempfile::tempdir().unwrap();
    let (mut child, workers) = hanging_run(d.path());
    assert_eq!(workers.len(), 2, "the workers did not start");
    child.kill().unwrap(); // SIGKILL: no handler runs
    child.wait().unwrap();
    let t = Instant::now();
    while workers.iter().any(|&w| alive(w)) {
        assert!(t.elapsed() < Duration::from_secs(10), "workers outlived a killed runner");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A plan of the faulty fixture with these faults (one case each, `k` 1), without a time limit.
fn faulty_untimed(dir: &Path, faults: &str) -> Plan {
    let s = scenario(
        dir,
        "faulty",
        &format!("fmu: {{fmu}}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  product:\n    fault: [{faults}]\nmetrics:\n  x: [final]\n"),
    );
    Plan::from_yaml_file(&s).unwrap()
}

fn run_threads(plan: &Plan, out: &Path, threads: usize) -> BatchReport {
    let mut o = RunOptions::new(out);
    o.threads = threads;
    o.isolation = Isolation::Process(worker());
    run_plan(plan, &o, &Quiet).unwrap()
}

#[test]
fn a_case_that_breaks_its_worker_never_fails_the_next() {
    // One thread: each good case runs in the worker the bad case before it used. The FMU
    // closes its standard input and output (6), or the pipe its worker reads requests from (7),
    // and its own case goes on to pass.
    let d = tempfile::tempdir().unwrap();
    let plan = faulty_untimed(d.path(), "6, 0, 7, 0, 6, 7, 0");
    let rep = run_threads(&plan, &d.path().join("out"), 1);
    for r in &rep.results {
        assert_eq!(r.status, CaseStatus::Passed, "fault {}: {:?}", r.parameters[0].1, r.error);
        assert_eq!((r.steps, r.final_time_s, r.metric("x.final")), (10, 1.0, Some(1.0)));
    }
    assert!(rep.all_passed());
}

/// The pids of live processes named `name`.
fn named(name: &str) -> Vec<u32> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(p) = e.file_name().to_string_lossy().parse::<u32>() else { continue };
        if std::fs::read_to_string(format!("/proc/{p}/comm")).is_ok_and(|c| c.trim_end() == name) && alive(p) {
            out.push(p);
        }
    }
    out
}

#[test]
fn no_process_an_fmu_starts_outlives_its_case() {
    // Fault 8 leaves a daemon (its own session, every descriptor of the worker held, 60 s
    // asleep) and passes; fault 9 leaves one and aborts. No time limit: nothing but the
    // daemon's end would end a wait on its pipes.
    let d = tempfile::tempdir().unwrap();
    let plan = faulty_untimed(d.path(), "8, 0, 9, 0, 8, 9");
    let orphan = format!("fo-{}", std::process::id());
    let t = Instant::now();
    let rep = run_threads(&plan, &d.path().join("out"), 2);
    let wall = t.elapsed();
    let left = named(&orphan);
    assert!(left.is_empty(), "processes an FMU started outlived the batch: {left:?}");
    assert!(wall < Duration::from_secs(15), "the batch waited for the FMU's process: {wall:?}");
    for r in &rep.results {
        match r.parameters[0].1.as_str() {
            "9" => {
                let err = r.error.as_deref().unwrap_or_default();
                assert!(err.starts_with("the case's process was killed by SIGABRT (aborted, signal 6)"), "{err}");
                assert!(err.contains("a process the FMU started kept the worker's pipes open"), "{err}");
            }
            f => assert_eq!(r.status, CaseStatus::Passed, "fault {f}: {:?}", r.error),
        }
    }
}

/// `fmu-runner run` of `scenario` into `out` with one thread, started now.
fn start_run(scenario: &Path, out: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner"))
        .args(["run", scenario.to_str().unwrap(), "-j", "1", "-o"])
        .arg(out)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn finish(child: std::process::Child) -> (Option<i32>, String) {
    let o = child.wait_with_output().unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned())
}

#[test]
fn two_runners_on_one_folder_never_run_a_case_twice() {
    // Eight cases of 0.2 s each (fault 10: 20 ms a step), two runners at once on one folder.
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "faulty",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  product:\n    fault: [10]\n    k: [1, 2, 3, 4, 5, 6, 7, 8]\nmetrics:\n  x: [final]\n",
    );
    let (out, alone) = (d.path().join("out"), d.path().join("alone"));
    let (a, b) = (start_run(&s, &out), start_run(&s, &out));
    let ((ca, ea), (cb, eb)) = (finish(a), finish(b));
    assert_eq!((ca, cb), (Some(0), Some(0)), "{ea}\n{eb}");
    let ran = |e: &str| e.lines().filter(|l| l.contains(" passed in ") && !l.contains("another run")).count();
    let (ra, rb) = (ran(&ea), ran(&eb));
    assert_eq!(ra + rb, 8, "cases computed twice (first run {ra}, second {rb}):\n{ea}\n{eb}");
    // The same tables as one run alone writes; no claim left behind.
    assert_eq!(finish(start_run(&s, &alone)).0, Some(0));
    assert_eq!(rows(&out), rows(&alone));
    let left: Vec<String> =
        files(&out).into_iter().filter(|f| f.contains(".claim-") || f.contains(".owner-")).collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn a_stopped_runner_holding_a_case_does_not_block_another_for_ever() {
    // The first run is stopped (SIGSTOP) inside its first case; the second runs the others,
    // waits its bound for that one, then runs it too; the first, resumed, finds the rest done.
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "faulty",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  product:\n    fault: [10]\n    k: [1, 2, 3]\nmetrics:\n  x: [final]\n",
    );
    let out = d.path().join("out");
    let a = start_run(&s, &out);
    let t = Instant::now();
    while !std::fs::read_dir(&out)
        .is_ok_and(|rd| rd.flatten().any(|e| e.file_name().to_string_lossy().starts_with(".claim-")))
    {
        assert!(t.elapsed() < Duration::from_secs(20), "the first run claimed no case");
        std::thread::sleep(Duration::from_millis(5));
    }
    // The runner and its worker.
    let group: Vec<u32> = std::iter::once(a.id()).chain(children(a.id())).collect();
    for &p in &group {
        unsafe { libc::kill(p as i32, libc::SIGSTOP) };
    }
    let t = Instant::now();
    let (cb, eb) = finish(start_run(&s, &out));
    let waited = t.elapsed();
    for &p in &group {
        unsafe { libc::kill(p as i32, libc::SIGCONT) };
    }
    let (ca, ea) = finish(a);
    assert_eq!((ca, cb), (Some(0), Some(0)), "{ea}\n{eb}");
    assert!(eb.contains("is still claimed by pid "), "{eb}");
    assert!(waited < Duration::from_secs(20), "{waited:?}");
    let summary = rows(&out);
    assert_eq!(summary.len(), 4, "{summary:?}");
    assert!(summary[1..].iter().all(|r| r.contains(",passed,")), "{summary:?}");
}
