//! The library API on fixture FMUs of several shapes: values, events, inputs, metrics,
//! failures recorded per case, determinism across thread counts, resume and cancellation.
mod common;
use common::*;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, BatchReport, CaseResult, CaseStatus, Observer, Quiet, RunOptions};

fn run(plan: &Plan, out: &Path, threads: usize) -> BatchReport {
    let mut o = RunOptions::new(out);
    o.threads = threads;
    run_plan(plan, &o, &Quiet).unwrap()
}

/// The JSON messages of a case file (scenario with `format: json`), via the mcap crate.
fn json_messages(path: &Path) -> Vec<serde_json::Value> {
    let data = std::fs::read(path).unwrap();
    mcap::MessageStream::new(&data).unwrap().map(|m| serde_json::from_slice(&m.unwrap().data).unwrap()).collect()
}

#[test]
fn values_events_inputs_and_metrics() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "mixed",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nformat: json\nparameters:\n  k: 1.0\n  x0: 0.0\n  label: abc\n  offset: 5\n\
         events:\n  - time: 0.5\n    set: {gain: 10.0}\ninputs:\n  u: [[0.0, 1.0], [1.0, 2.0]]\n\
         metrics:\n  lag.x: [final, min, max, mean, integral]\n  count: [final]\n  above: [max]\n",
    );
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let rep = run(&plan, &out, 1);
    assert!(rep.all_passed(), "{:?}", rep.results);
    let r = &rep.results[0];
    let msgs = json_messages(&out.join(format!("{}.mcap", r.id)));
    assert_eq!(msgs.len(), 11);
    // Exact model: x(t+h) = u/k + (x - u/k) exp(-k h), u held at its value at the step start.
    let (mut x, h) = (0.0f64, 0.1f64);
    let mut xs = vec![x];
    for k in 0..10 {
        let t = k as f64 * h;
        let u = 1.0 + t;
        x = u + (x - u) * (-h).exp();
        xs.push(x);
    }
    for (i, m) in msgs.iter().enumerate() {
        let t = m["time"].as_f64().unwrap();
        assert!((t - i as f64 * 0.1).abs() < 1e-12);
        assert!((m["lag.x"].as_f64().unwrap() - xs[i]).abs() < 1e-14, "x at {t}");
        assert_eq!(m["count"].as_i64().unwrap(), 5 + i as i64);
        assert_eq!(m["echo"].as_str().unwrap(), "abc");
        assert_eq!(m["above"].as_bool().unwrap(), xs[i] > 0.5);
        // Event at 0.5 sets gain 10 before the step from 0.5, so y from t = 0.6 on uses it;
        // u is set before each step, so y(t) = gain * x(t) + u(t - h) after a step.
        let gain = if i >= 6 { 10.0 } else { 2.0 };
        let u = if i == 0 { 1.0 } else { 1.0 + (i - 1) as f64 * 0.1 };
        assert!((m["y"].as_f64().unwrap() - (gain * xs[i] + u)).abs() < 1e-12, "y at {t}: {}", m["y"]);
    }
    // (the FMU steps by t_{k+1} - t_k, which differs from 0.1 in the last bits)
    assert!((r.metric("lag.x.final").unwrap() - xs[10]).abs() < 1e-14);
    assert_eq!(r.metric("lag.x.min"), Some(0.0));
    assert_eq!(r.metric("lag.x.max"), r.metric("lag.x.final"));
    let mean = xs.iter().sum::<f64>() / 11.0;
    assert!((r.metric("lag.x.mean").unwrap() - mean).abs() < 1e-14);
    let integral: f64 = xs.windows(2).map(|w| 0.5 * (w[0] + w[1]) * h).sum();
    assert!((r.metric("lag.x.integral").unwrap() - integral).abs() < 1e-14);
    assert_eq!(r.metric("count.final"), Some(15.0));
    assert_eq!(r.metric("above.max"), Some(1.0));
    // The FMU's log goes to the case's log with the instance name.
    let log = std::fs::read_to_string(out.join(format!("{}.log", r.id))).unwrap();
    assert!(log.contains(&format!("[{}] [OK] [logAll] initialized {}: k=1 x0=0 label=abc", r.id, r.id)), "{log}");
}

#[test]
fn output_interval_thins_the_record() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1.05\nstep: 0.1\noutput_interval: 0.3\nformat: json\n");
    let plan = Plan::from_yaml_file(&s).unwrap();
    let rep = run(&plan, &d.path().join("out"), 1);
    let msgs = json_messages(&d.path().join("out").join(format!("{}.mcap", rep.results[0].id)));
    let times: Vec<f64> = msgs.iter().map(|m| m["time"].as_f64().unwrap()).collect();
    // 0, 0.3, 0.6, 0.9 and the last (short) step to 1.05.
    assert_eq!(times.len(), 5, "{times:?}");
    assert!((times[4] - 1.05).abs() < 1e-12 && (times[3] - 0.9).abs() < 1e-12);
    assert_eq!(rep.results[0].steps, 11);
}

#[test]
fn failures_are_rows_and_the_batch_goes_on() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "failer",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  cases:\n    - name: error\n      set: {fail_time: 0.3}\n    - name: nan\n      set: {nan_time: 0.5}\n    - name: fine\n",
    );
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let rep = run(&plan, &out, 2);
    let by = |n: &str| rep.results.iter().find(|r| r.name.as_deref() == Some(n)).unwrap().clone();
    let e = by("error");
    assert_eq!(e.status, CaseStatus::Failed);
    let msg = e.error.unwrap();
    assert!(msg.contains("fmi2DoStep returned fmi2Error") && msg.contains("failing on purpose at t=0.3"), "{msg}");
    assert!((e.final_time_s - 0.3).abs() < 1e-12);
    let n = by("nan");
    assert_eq!(n.status, CaseStatus::Failed);
    assert!(n.error.as_deref().unwrap().contains("output 'z' is NaN at t = 0.5"), "{:?}", n.error);
    assert_eq!(by("fine").status, CaseStatus::Passed);
    assert!(!rep.all_passed());
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(csv.contains("failing on purpose"), "{csv}");
    // Failed cases keep a whole, readable MCAP of what they reached; no temporaries anywhere.
    assert!(files(&out).iter().all(|f| !f.contains(".tmp-")), "{:?}", files(&out));
    let data = std::fs::read(out.join(format!("{}.mcap", e.id))).unwrap();
    assert_eq!(mcap::MessageStream::new(&data).unwrap().count(), 4);
}

#[test]
fn terminate_simulation_ends_a_case_cleanly() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "stopper", "fmu: {fmu}\nstop_time: 2.0\nstep: 0.1\nmetrics:\n  clock: [final]\n");
    let plan = Plan::from_yaml_file(&s).unwrap();
    let rep = run(&plan, &d.path().join("out"), 1);
    let r = &rep.results[0];
    assert_eq!(r.status, CaseStatus::Passed, "{:?}", r.error);
    assert_eq!(r.end, "terminated by the FMU");
    assert!((r.metric("clock.final").unwrap() - 0.5).abs() < 1e-12);
    assert_eq!(r.steps, 5);
    let data = std::fs::read(d.path().join("out").join(format!("{}.mcap", r.id))).unwrap();
    assert_eq!(mcap::MessageStream::new(&data).unwrap().count(), 6, "t = 0, ..., 0.5, no repeat of 0.5");
    let log = std::fs::read_to_string(d.path().join("out").join(format!("{}.log", r.id))).unwrap();
    assert!(log.contains("terminateSimulation"), "{log}");
}

/// An FMU that computes its last step and then ends the simulation (fmi2Discard, fmi2Terminated,
/// fmi2LastSuccessfulTime = t + h, as the glider's mission end) is sampled at that time: the
/// final metrics are the FMU's last outputs, as in fmpy. One that refused the step (above) is not
/// sampled twice.
#[test]
fn terminate_simulation_after_a_computed_step_keeps_its_outputs() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "stopper",
        "fmu: {fmu}\nstop_time: 2.0\nstep: 0.1\nparameters:\n  advance: 1.0\nmetrics:\n  clock: [final, max]\n",
    );
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let rep = run(&plan, &out, 1);
    let r = &rep.results[0];
    assert_eq!(r.status, CaseStatus::Passed, "{:?}", r.error);
    assert_eq!(r.end, "terminated by the FMU");
    assert!((r.metric("clock.final").unwrap() - 0.6).abs() < 1e-12, "{:?}", r.metrics);
    assert!((r.final_time_s - 0.6).abs() < 1e-12, "{}", r.final_time_s);
    assert_eq!(r.steps, 6);
    let data = std::fs::read(out.join(format!("{}.mcap", r.id))).unwrap();
    assert_eq!(mcap::MessageStream::new(&data).unwrap().count(), 7, "t = 0, 0.1, ..., 0.6");
}

/// A case whose MCAP cannot be renamed into place (the name is taken by a folder) fails, says
/// why, and leaves no temporary file.
#[test]
fn a_failed_mcap_rename_leaves_no_temporary() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "stopper", "fmu: {fmu}\nstop_time: 0.3\nstep: 0.1\n");
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let taken = out.join(format!("{}.mcap", plan.cases[0].id));
    std::fs::create_dir_all(&taken).unwrap();
    std::fs::write(taken.join("keep"), "x").unwrap();
    let rep = run(&plan, &out, 1);
    let r = &rep.results[0];
    assert_eq!(r.status, CaseStatus::Failed);
    assert!(r.error.as_deref().unwrap_or("").contains("cannot rename"), "{:?}", r.error);
    assert!(files(&out).iter().all(|f| !f.contains(".tmp-")), "{:?}", files(&out));
    assert!(taken.join("keep").is_file());
}

#[test]
fn fixed_step_fmu_gets_equal_steps() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "fixedstep", "fmu: {fmu}\nstop_time: 1.0\nstep: 0.25\nmetrics:\n  elapsed: [final]\n");
    let plan = Plan::from_yaml_file(&s).unwrap();
    let rep = run(&plan, &d.path().join("out"), 1);
    assert!(rep.all_passed(), "{:?}", rep.results);
    assert_eq!(rep.results[0].metric("elapsed.final"), Some(1.0));
}

#[test]
fn timeout_fails_the_case() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "mixed",
        "fmu: {fmu}\nstop_time: 1.0e6\nstep: 1.0e-3\ntimeout_s: 0.2\noutput_interval: 1000.0\n",
    );
    let plan = Plan::from_yaml_file(&s).unwrap();
    let rep = run(&plan, &d.path().join("out"), 1);
    let r = &rep.results[0];
    assert_eq!(r.status, CaseStatus::Failed);
    assert!(r.error.as_deref().unwrap().starts_with("timeout"), "{:?}", r.error);
}

const MATRIX: &str = "fmu: {fmu}\nstop_time: 2.0\nstep: 0.01\nparameters:\n  label: m\n\
    matrix:\n  product:\n    k: [0.5, 1.0, 2.0, 4.0]\n    x0: [0.0, 1.0]\n  zip:\n    gain: [1.0, 2.0]\n    offset: [0, 7]\n\
    metrics:\n  y: [mean, integral]\n";

#[test]
fn one_and_two_threads_give_identical_files() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", MATRIX);
    let plan = Plan::from_yaml_file(&s).unwrap();
    assert_eq!(plan.cases.len(), 16);
    let (a, b) = (d.path().join("t1"), d.path().join("t2"));
    let ra = run(&plan, &a, 1);
    let rb = run(&plan, &b, 2);
    assert!(ra.all_passed() && rb.all_passed());
    assert_eq!(files(&a), files(&b));
    for c in &plan.cases {
        let f = format!("{}.mcap", c.id);
        assert_eq!(std::fs::read(a.join(&f)).unwrap(), std::fs::read(b.join(&f)).unwrap(), "{f} differs");
    }
    // Summaries: byte for byte (wall time lives in timing.csv, the one file that differs).
    let sa = std::fs::read(a.join("summary.csv")).unwrap();
    assert_eq!(sa, std::fs::read(b.join("summary.csv")).unwrap(), "summary.csv differs between 1 and 2 threads");
    assert_eq!(String::from_utf8(sa).unwrap().lines().count(), 17);
    let timing = std::fs::read_to_string(a.join("timing.csv")).unwrap();
    assert_eq!(timing.lines().next(), Some("id,status,wall_time_s"));
    assert_eq!(timing.lines().count(), 17);
}

#[test]
fn rerun_skips_complete_cases() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", MATRIX);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let first = run(&plan, &out, 2);
    assert!(first.results.iter().all(|r| !r.reused));
    // Lose one case's record, as if it had been interrupted before finishing.
    std::fs::remove_file(out.join("cases").join(format!("{}.json", plan.cases[3].id))).unwrap();
    let second = run(&plan, &out, 2);
    let rerun: Vec<usize> = second.results.iter().filter(|r| !r.reused).map(|r| r.index).collect();
    assert_eq!(rerun, vec![3]);
    assert!(second.all_passed());
}

struct CancelAfterFirst<'a>(&'a AtomicBool);
impl Observer for CancelAfterFirst<'_> {
    fn case_done(&self, _r: &CaseResult) {
        self.0.store(true, Ordering::SeqCst);
    }
}

#[test]
fn cancel_leaves_only_whole_files_and_a_rerun_finishes() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", MATRIX);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let flag = AtomicBool::new(false);
    let mut o = RunOptions::new(&out);
    o.threads = 1;
    o.cancel = Some(&flag);
    let rep = run_plan(&plan, &o, &CancelAfterFirst(&flag)).unwrap();
    assert!(rep.interrupted && !rep.all_passed());
    let done = rep.count(CaseStatus::Passed);
    assert!((1..16).contains(&done), "{done}");
    let f = files(&out);
    assert!(f.iter().all(|x| !x.contains(".tmp-")), "{f:?}");
    assert_eq!(f.iter().filter(|x| x.ends_with(".mcap")).count(), done);
    let rep2 = run(&plan, &out, 2);
    assert!(rep2.all_passed());
    assert_eq!(rep2.results.iter().filter(|r| r.reused).count(), done);
}

#[test]
fn a_report_of_failures_only_counts_every_case_and_writes_the_same_tables() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "failer",
        "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  cases:\n    - name: error\n      set: {fail_time: 0.3}\n    - name: fine\n    - name: also-fine\n      set: {nan_time: 5.0}\n",
    );
    let plan = Plan::from_yaml_file(&s).unwrap();
    let (all, slim) = (d.path().join("all"), d.path().join("slim"));
    let full = run(&plan, &all, 2);
    let mut o = RunOptions::new(&slim);
    o.keep_passed = false;
    let rep = run_plan(&plan, &o, &Quiet).unwrap();
    assert_eq!(rep.results.len(), 1, "passed cases were kept");
    assert_eq!(rep.results[0].name.as_deref(), Some("error"));
    let expected = fmu_runner::sim::Counts { passed: 2, failed: 1, cancelled: 0, reused: 0, ran: 3, output_full: 0 };
    assert_eq!((rep.counts, full.counts), (expected, expected));
    assert_eq!(rep.count(CaseStatus::Passed), 2);
    assert!(!rep.all_passed());
    let read = |p: &Path| std::fs::read(p.join("summary.csv")).unwrap();
    assert_eq!(read(&all), read(&slim));
    // A rerun reuses the two passed cases and runs the failed one again.
    let again = run_plan(&plan, &o, &Quiet).unwrap();
    assert_eq!((again.counts.reused, again.counts.ran, again.counts.passed), (2, 1, 2));
    assert_eq!(read(&slim), read(&all));
}

/// A case's record is its row only for the plan that wrote it, under its own name, and for a
/// passed case only beside its MCAP file: a record of another plan (here another stop time), a
/// record copied to another case's name or a passed case whose MCAP was lost is no row (the case
/// runs again); a failed case keeps its row without an MCAP.
#[test]
fn a_record_is_a_row_only_of_its_own_plan_and_case() {
    use fmu_runner::sim::summary::case_row;
    let d = tempfile::tempdir().unwrap();
    let text = "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  cases:\n    - name: error\n      set: {fail_time: 0.3}\n    - name: fine\n";
    let plan = Plan::from_yaml_file(&scenario(d.path(), "failer", text)).unwrap();
    let out = d.path().join("out");
    let rep = run(&plan, &out, 1);
    let statuses: Vec<CaseStatus> = rep.results.iter().map(|r| r.status).collect();
    assert_eq!(statuses, [CaseStatus::Failed, CaseStatus::Passed]);
    let (failed, passed) = (&plan.cases[0], &plan.cases[1]);
    for c in [failed, passed] {
        let row = case_row(&plan, c, &out).unwrap_or_else(|| panic!("{}: no row", c.id));
        assert_eq!((row.id.as_str(), row.index), (c.id.as_str(), c.index));
    }
    // Another plan in the same folder: the same case names and indices, another fingerprint.
    let other_dir = d.path().join("other");
    std::fs::create_dir(&other_dir).unwrap();
    let other =
        Plan::from_yaml_file(&scenario(&other_dir, "failer", &text.replace("stop_time: 1.0", "stop_time: 2.0")))
            .unwrap();
    assert_ne!(other.fingerprint, plan.fingerprint);
    for c in &other.cases {
        assert!(case_row(&other, c, &out).is_none(), "{}: a record of another plan was taken as a row", c.id);
    }
    // The failed case's record under the passed case's name.
    let records = out.join("cases");
    let passed_record = records.join(format!("{}.json", passed.id));
    let kept = std::fs::read(&passed_record).unwrap();
    std::fs::copy(records.join(format!("{}.json", failed.id)), &passed_record).unwrap();
    assert!(case_row(&plan, passed, &out).is_none(), "a record under another case's name was taken as its row");
    std::fs::write(&passed_record, kept).unwrap();
    // Both MCAP files lost: the passed case has no row; a failed case's row needs no MCAP.
    std::fs::remove_file(out.join(format!("{}.mcap", passed.id))).unwrap();
    let _ = std::fs::remove_file(out.join(format!("{}.mcap", failed.id)));
    assert!(case_row(&plan, passed, &out).is_none(), "a passed record without its MCAP was taken as a row");
    assert!(case_row(&plan, failed, &out).is_some(), "a failed case's row needs no MCAP");
}
