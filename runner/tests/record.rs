//! Execution apart from observation: a case run through `execute` with any recorder gives the
//! same row and metrics as the batch; the MCAP recorder keeps its grid of those samples; the
//! optimiser writes no file per evaluation.
mod common;
use common::*;
use std::sync::atomic::AtomicBool;

use fmu_runner::optimize::{Optimization, QuietOptimize};
use fmu_runner::scenario::Plan;
use fmu_runner::sim::{
    execute, run_plan, NoRecorder, Outcome, Point, Quiet, RecordError, Recorder, RunOptions, Sample,
};

/// An [`Outcome`], owned.
#[derive(Debug, PartialEq)]
struct Finished {
    status: String,
    final_time_s: f64,
    steps: u64,
    metrics: Vec<(String, f64)>,
}

/// Keeps everything it is told.
#[derive(Default)]
struct Keep {
    started: Vec<String>,
    points: Vec<(Point, Sample)>,
    finished: Vec<Finished>,
}

impl Recorder for Keep {
    fn start(&mut self, _plan: &Plan, case: &fmu_runner::scenario::Case, _model: &str) -> Result<(), RecordError> {
        self.started.push(case.id.clone());
        Ok(())
    }
    fn sample(&mut self, at: Point, values: &Sample) -> Result<(), RecordError> {
        self.points.push((at, values.clone()));
        Ok(())
    }
    fn finish(&mut self, o: &Outcome) -> Result<(), RecordError> {
        self.finished.push(Finished {
            status: o.status.to_string(),
            final_time_s: o.final_time_s,
            steps: o.steps,
            metrics: o.metrics.to_vec(),
        });
        Ok(())
    }
}

const THINNED: &str = "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\noutput_interval: 0.2\nformat: json\n\
    parameters:\n  k: 2.0\n  x0: 1.5\n  label: r\nmetrics:\n  lag.x: [final, min, integral]\n  count: [max]\n";

#[test]
fn a_recorder_sees_every_point_and_the_mcap_keeps_its_grid() {
    let d = tempfile::tempdir().unwrap();
    let plan = Plan::from_yaml_file(&scenario(d.path(), "mixed", THINNED)).unwrap();
    let lib = plan.model.load().unwrap();
    let never = AtomicBool::new(false);
    let case = &plan.cases[0];
    let mut keep = Keep::default();
    let run = execute(&plan, &lib, case, &mut keep, &never);
    assert!(run.recorded);
    assert_eq!(keep.started, vec![case.id.clone()]);
    let steps: Vec<u64> = keep.points.iter().map(|p| p.0.step).collect();
    assert_eq!(steps, (0..=10).collect::<Vec<u64>>());
    let edges: Vec<u64> = keep.points.iter().filter(|p| p.0.edge).map(|p| p.0.step).collect();
    assert_eq!(edges, vec![0, 10]);
    let want = Finished { status: "passed".into(), final_time_s: 1.0, steps: 10, metrics: run.result.metrics.clone() };
    assert_eq!(keep.finished, vec![want]);

    // No recorder: the same row (wall time aside).
    let bare = execute(&plan, &lib, case, &mut NoRecorder, &never).result;
    assert_eq!(bare.metrics, run.result.metrics);
    assert_eq!((bare.status, &bare.end, bare.final_time_s, bare.steps), (run.result.status, &run.result.end, 1.0, 10));

    // The batch: the MCAP holds every second step of those points, the same values.
    let out = d.path().join("out");
    let mut o = RunOptions::new(&out);
    o.threads = 1;
    let rep = run_plan(&plan, &o, &Quiet).unwrap();
    assert!(rep.all_passed());
    assert_eq!(rep.results[0].metrics, run.result.metrics);
    let data = std::fs::read(out.join(format!("{}.mcap", case.id))).unwrap();
    let msgs: Vec<serde_json::Value> =
        mcap::MessageStream::new(&data).unwrap().map(|m| serde_json::from_slice(&m.unwrap().data).unwrap()).collect();
    let kept: Vec<&(Point, Sample)> = keep.points.iter().filter(|p| p.0.step % 2 == 0).collect();
    assert_eq!(msgs.len(), kept.len());
    for (m, (at, s)) in msgs.iter().zip(kept) {
        assert_eq!(m["time"].as_f64().unwrap(), at.time);
        assert_eq!(m["lag.x"].as_f64().unwrap(), s.reals[0]);
        assert_eq!(m["count"].as_i64().unwrap(), s.ints[0] as i64);
    }
}

#[test]
fn the_optimiser_writes_no_file_per_evaluation() {
    let d = tempfile::tempdir().unwrap();
    scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmetrics:\n  lag.x: [final]\n");
    let spec = d.path().join("opt.yaml");
    std::fs::write(
        &spec,
        "scenario: scenario.yaml\nparameters:\n  - {name: x0, min: -1.0, max: 2.0, start: 0.5}\n\
         objective: {metric: lag.x.final, goal: minimize}\nmethod: {name: nelder-mead, max_evaluations: 30}\n",
    )
    .unwrap();
    let opt = Optimization::from_yaml_file(&spec).unwrap();
    assert_eq!(opt.parameters[0].name, "x0");
    assert_eq!((opt.parameters[0].min, opt.parameters[0].max, opt.parameters[0].start), (-1.0, 2.0, 0.5));
    let out = d.path().join("out");
    let optima = opt.run(&out, 2, None, &QuietOptimize).unwrap();
    assert_eq!(optima.len(), 1);
    let o = &optima[0];
    assert!(o.evaluations > 2 && o.history.iter().all(|e| e.result.status == fmu_runner::sim::CaseStatus::Passed));
    assert!((o.x[0] + 1.0).abs() < 1e-2, "x0 = {} (the optimum is the lower bound)", o.x[0]);
    let id = &o.case.id;
    let mut want = vec![
        format!("cases/{id}.json"),
        "evaluations.csv".to_string(),
        format!("{id}.log"),
        format!("{id}.mcap"),
        "optimum.csv".to_string(),
        "summary.csv".to_string(),
    ];
    want.sort();
    assert_eq!(files(&out), want);
    let rows = std::fs::read_to_string(out.join("evaluations.csv")).unwrap().lines().count();
    assert_eq!(rows, o.evaluations + 1);
}

/// The MCAP recorder on a full storage and on a folder that does not exist: both fail the case
/// with the file's path and the operating system's words; only the full one says so in
/// `output_full` (the batch then stops: no later case could be kept either).
#[test]
fn a_full_storage_is_told_apart_from_other_write_errors() {
    let d = tempfile::tempdir().unwrap();
    let plan = Plan::from_yaml_file(&scenario(d.path(), "mixed", THINNED)).unwrap();
    let lib = plan.model.load().unwrap();
    let never = AtomicBool::new(false);
    let case = &plan.cases[0];
    // /dev/full takes the file but refuses every write with ENOSPC.
    let mut full = fmu_runner::sim::McapRecorder::new("/dev/full", Some(1));
    let run = execute(&plan, &lib, case, &mut full, &never);
    assert!(!run.recorded);
    let r = run.result;
    assert_eq!(r.status, fmu_runner::sim::CaseStatus::Failed);
    let e = r.error.clone().unwrap();
    assert!(e.starts_with("cannot write output: /dev/full: No space left on device"), "{e}");
    assert!(r.output_full, "ENOSPC is a full storage: {e}");
    assert!(r.metrics.is_empty(), "a failed case reports no metric: {:?}", r.metrics);

    let missing = d.path().join("no-such-folder").join("case.mcap");
    let mut lost = fmu_runner::sim::McapRecorder::new(&missing, Some(1));
    let r = execute(&plan, &lib, case, &mut lost, &never).result;
    let e = r.error.clone().unwrap();
    assert!(e.starts_with(&format!("cannot write output: {}: No such file or directory", missing.display())), "{e}");
    assert!(!r.output_full, "a missing folder is not a full storage: {e}");
}
