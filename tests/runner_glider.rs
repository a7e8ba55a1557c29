//! The packed glider FMU through the generic runner (library API): the smoke scenario passes,
//! 1 and 2 threads give byte-identical MCAP files and the same summary rows, and a rerun
//! reuses every case. Needs target/fmu/Glider.fmu packed from the current source
//! (scripts/test.d/10-pack-fmu.sh, which the test command runs first; a stale one is refused,
//! tests/packed) or GLIDER_FMU pointing at a packed FMU.
mod packed;
use packed::glider_fmu;
use std::path::Path;

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, CaseStatus, Quiet, RunOptions};

/// scenarios/smoke.yaml with its FMU path pointing at the packed FMU.
fn smoke_plan(dir: &Path) -> Plan {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("scenarios/smoke.yaml")).unwrap();
    let text = text.replace("../target/fmu/Glider.fmu", &glider_fmu().display().to_string());
    let s = dir.join("smoke.yaml");
    std::fs::write(&s, text).unwrap();
    Plan::from_yaml_file(&s).unwrap_or_else(|e| panic!("{e}"))
}

fn run(plan: &Plan, out: &Path, threads: usize) -> fmu_runner::sim::BatchReport {
    let mut o = RunOptions::new(out);
    o.threads = threads;
    run_plan(plan, &o, &Quiet).unwrap()
}

#[test]
fn smoke_scenario_on_the_glider_is_deterministic() {
    let d = tempfile::tempdir().unwrap();
    let plan = smoke_plan(d.path());
    assert_eq!(plan.description().co_simulation.model_identifier, "Glider");
    assert_eq!(plan.cases.len(), 4);
    assert_eq!(plan.recorded.len(), plan.description().output_variables().count());
    let (a, b) = (d.path().join("j1"), d.path().join("j2"));
    let ra = run(&plan, &a, 1);
    let rb = run(&plan, &b, 2);
    for r in ra.results.iter().chain(&rb.results) {
        assert_eq!(r.status, CaseStatus::Passed, "{}: {:?}", r.id, r.error);
        let depth = r.metric("depth.max").unwrap();
        assert!(depth.is_finite() && depth > 1.0, "{}: the glider should dive, depth.max = {depth}", r.id);
    }
    for c in &plan.cases {
        let f = format!("{}.mcap", c.id);
        assert_eq!(
            std::fs::read(a.join(&f)).unwrap(),
            std::fs::read(b.join(&f)).unwrap(),
            "{f} differs between 1 and 2 threads"
        );
    }
    for (x, y) in ra.results.iter().zip(&rb.results) {
        assert_eq!((&x.id, &x.metrics, x.steps), (&y.id, &y.metrics, y.steps));
    }
    // A steeper dive setpoint reaches deeper in the same time: the parameters reach the FMU.
    let depth = |i: usize| ra.results[i].metric("depth.max").unwrap();
    assert!(depth(2) > depth(0), "pitch -0.45 vs -0.35: {} vs {}", depth(2), depth(0));
    let again = run(&plan, &a, 2);
    assert!(again.results.iter().all(|r| r.reused));
}

/// A case whose glider leaves the flight envelope fails honestly: the FMU's fmi2Error with the
/// breach as its message makes a `failed` row whose error carries that message, with no metric
/// values (none is computed from a run that ended in a breach), and the case log has it too. The
/// flyable case beside it passes with its metrics.
#[test]
fn a_glider_that_leaves_the_flight_envelope_is_a_failed_case() {
    let d = tempfile::tempdir().unwrap();
    // KMOU with seed 001's wing case 04 (K_M > 0), a much larger positive moment slope and no
    // pitch damping (0 is a value like any other), flown although the
    // FMU would refuse it (autopilot.refuse_unstable false): it pitches over within seconds of
    // its release. (Negative PID gains would make it worse, but the FMI
    // declares them >= 0.)
    let yaml = format!(
        "fmu: {}\nstop_time: 1500.0\nstep: 1.0\noutput_interval: 1.0\ntimeout_s: 120\n\
         parameters:\n  vehicle.preset: 1\n  autopilot.max_cycles: 1\n\
         matrix:\n  cases:\n    - name: flyable\n      set: {{vehicle.wing_case: 1}}\n\
         \x20   - name: unflyable\n      set: {{vehicle.wing_case: 4, vehicle.k_m: 200.0, vehicle.k_q1: 0.0, vehicle.k_qv: 0.0, vehicle.k_q2: 0.0, autopilot.refuse_unstable: false}}\n\
         metrics:\n  depth: [max]\n  attitude.pitch: [min, max]\n",
        glider_fmu().display()
    );
    let s = d.path().join("envelope.yaml");
    std::fs::write(&s, yaml).unwrap();
    let plan = Plan::from_yaml_file(&s).unwrap_or_else(|e| panic!("{e}"));
    let out = d.path().join("out");
    let report = run(&plan, &out, 2);
    let (ok, bad) = (&report.results[0], &report.results[1]);
    assert_eq!(ok.status, CaseStatus::Passed, "{:?}", ok.error);
    assert!(ok.metric("depth.max").unwrap() > 150.0 && ok.metric("attitude.pitch.max").unwrap() < 1.0);

    assert_eq!(bad.status, CaseStatus::Failed);
    let error = bad.error.clone().unwrap();
    eprintln!("{error}");
    assert!(error.contains("fmi2DoStep returned fmi2Error"), "{error}");
    assert!(
        error.contains("flight envelope left at t = ") && error.contains("exceeds envelope.max_pitch = 75°"),
        "{error}"
    );
    assert!(bad.metrics.is_empty(), "a failed case has no metrics: {:?}", bad.metrics);
    // released after 300 s of communication and the vent, it pitches out in its first dive
    assert!(bad.final_time_s > 300.0 && bad.final_time_s < 400.0, "{}", bad.final_time_s);

    // summary.csv: the failed row, its error, and empty metric cells
    let mut rows = csv::Reader::from_path(out.join("summary.csv")).unwrap();
    let header = rows.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let rows: Vec<csv::StringRecord> = rows.records().map(|r| r.unwrap()).collect();
    let row = rows.iter().find(|r| &r[col("name")] == "unflyable").unwrap();
    assert_eq!(&row[col("status")], "failed");
    assert!(row[col("error")].contains("flight envelope left at t = "), "{}", &row[col("error")]);
    for m in ["depth.max", "attitude.pitch.min", "attitude.pitch.max"] {
        assert_eq!(&row[col(m)], "", "{m} of the failed case");
    }
    let flyable = rows.iter().find(|r| &r[col("name")] == "flyable").unwrap();
    assert!(!flyable[col("depth.max")].is_empty());

    // the case log has the FMU's message and the runner's verdict
    let log = std::fs::read_to_string(out.join(format!("{}.log", bad.id))).unwrap();
    assert!(log.contains("[Error] [logStatusError]") && log.contains("flight envelope left at t = "), "{log}");
    assert!(log.contains(&format!("[fmurunner] case {} failed", bad.id)), "{log}");
}

/// The metrics-only mode (`log_samples: false`): the same rows and metrics as a logged run, an MCAP
/// per case that holds the case's metadata and no per-step message.
#[test]
fn metrics_only_mode_writes_no_messages_and_the_same_metrics() {
    let d = tempfile::tempdir().unwrap();
    let logged = smoke_plan(d.path());
    let text = std::fs::read_to_string(d.path().join("smoke.yaml")).unwrap();
    let quiet_path = d.path().join("quiet.yaml");
    std::fs::write(&quiet_path, format!("log_samples: false\n{text}")).unwrap();
    let quiet = Plan::from_yaml_file(&quiet_path).unwrap_or_else(|e| panic!("{e}"));
    assert!(logged.log_samples && !quiet.log_samples);
    let (a, b) = (run(&logged, &d.path().join("a"), 2), run(&quiet, &d.path().join("b"), 2));
    let messages = |p: &Path| {
        let bytes = std::fs::read(p).unwrap();
        mcap::MessageStream::new(&bytes).unwrap().count()
    };
    for (x, y) in a.results.iter().zip(&b.results) {
        assert_eq!(y.status, CaseStatus::Passed, "{:?}", y.error);
        assert_eq!((&x.metrics, x.steps), (&y.metrics, y.steps), "{}", x.id);
        let (fa, fb) =
            (d.path().join("a").join(format!("{}.mcap", x.id)), d.path().join("b").join(format!("{}.mcap", y.id)));
        assert!(messages(&fa) > 100, "the logged run has its messages");
        assert_eq!(messages(&fb), 0, "metrics only: no message");
        let summary = mcap::read::Summary::read(&std::fs::read(&fb).unwrap()).unwrap().expect("a summary");
        assert!(summary.metadata_indexes.iter().any(|m| m.name == "result"), "the result metadata is kept");
    }
}

/// The summary's rows by case name, with a column getter.
fn summary_rows(out: &Path) -> (csv::StringRecord, Vec<csv::StringRecord>) {
    let mut rows = csv::Reader::from_path(out.join("summary.csv")).unwrap();
    let header = rows.headers().unwrap().clone();
    (header, rows.records().map(|r| r.unwrap()).collect())
}

/// A sweep whose dive ballast is too small for the default vehicle to get down (0.4 l of oil):
/// the glider hangs at its neutral depth, the autopilot detects the stall and the FMU's `stalled`
/// output (annotated `<FailsCase/>`) fails the case there, with the reason in the summary's error
/// column and no metric; before, this was a `passed` row with `range_per_energy.final` 0.0. The
/// case with the preset's ballast beside it completes its cycle and passes with every metric.
#[test]
fn a_stalled_glider_is_a_failed_case_with_the_reason_and_no_metrics() {
    let d = tempfile::tempdir().unwrap();
    let yaml = format!(
        "fmu: {}\nstop_time: 40000.0\nstep: 10.0\noutput_interval: 10.0\ntimeout_s: 120\n\
         parameters:\n  autopilot.max_cycles: 1\n\
         matrix:\n  cases:\n    - name: preset\n      set: {{}}\n\
         \x20   - name: stalls\n      set: {{engine.dive_ballast: 0.0004}}\n\
         metrics:\n  cycle.range: [final]\n  range_per_energy: [final, max]\n  energy.total: [final]\n  depth: [max]\n",
        glider_fmu().display()
    );
    let s = d.path().join("stall.yaml");
    std::fs::write(&s, yaml).unwrap();
    let plan = Plan::from_yaml_file(&s).unwrap_or_else(|e| panic!("{e}"));
    assert!(plan.recorded.iter().any(|r| r.name == "stalled"), "the failure flag is read although no metric names it");
    assert!(plan.recorded.iter().any(|r| r.name == "cycle.count"), "the cycle metrics' definition is read");
    let out = d.path().join("out");
    let report = run(&plan, &out, 2);
    let (ok, bad) = (&report.results[0], &report.results[1]);
    assert_eq!(ok.status, CaseStatus::Passed, "{:?}", ok.error);
    assert_eq!(ok.end, "terminated by the FMU");
    for m in ["cycle.range.final", "range_per_energy.final", "range_per_energy.max", "energy.total.final"] {
        assert!(ok.metric(m).is_some_and(|v| v > 0.0), "{m} of the cycle flown: {:?}", ok.metric(m));
    }

    assert_eq!(bad.status, CaseStatus::Failed, "{:?}", bad);
    let error = bad.error.clone().unwrap();
    eprintln!("{error}");
    assert!(error.contains("output 'stalled' is true at t = "), "{error}");
    assert!(error.contains("the glider stalled (no vertical progress) at depth"), "the FMU's own message: {error}");
    assert!(bad.metrics.is_empty(), "{:?}", bad.metrics);
    // stopped at the stall (stall_time 600 s after it hangs), not flown on to the stop time
    assert!(bad.final_time_s > 600.0 && bad.final_time_s < 20000.0, "{}", bad.final_time_s);

    let (header, rows) = summary_rows(&out);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let row = rows.iter().find(|r| &r[col("name")] == "stalls").unwrap();
    assert_eq!(&row[col("status")], "failed");
    assert!(row[col("error")].contains("stalled (no vertical progress)"), "{}", &row[col("error")]);
    for m in ["cycle.range.final", "range_per_energy.final", "range_per_energy.max", "energy.total.final", "depth.max"]
    {
        assert_eq!(&row[col(m)], "", "{m} of the stalled case");
    }
    let row = rows.iter().find(|r| &r[col("name")] == "preset").unwrap();
    assert_eq!(&row[col("status")], "passed");
    assert!(row[col("range_per_energy.final")].parse::<f64>().unwrap() > 0.0);
    // the recording keeps what the case reached, marked failed
    let bytes = std::fs::read(out.join(format!("{}.mcap", bad.id))).unwrap();
    let summary = mcap::read::Summary::read(&bytes).unwrap().expect("a summary");
    assert!(summary.metadata_indexes.iter().any(|m| m.name == "result"));
}

/// A case that ends before its first cycle, asked for that cycle's range: the cycle outputs are
/// defined only from the first completed cycle (`<DefinedWhen variable="cycle.count"/>`), so the
/// case fails, naming the metrics without a value and why, rather than passing with 0.0; a
/// metric of an output that is always defined keeps its value in the passed case beside it.
#[test]
fn a_metric_of_a_cycle_that_never_happened_has_no_value_and_fails_the_case() {
    let d = tempfile::tempdir().unwrap();
    let yaml = format!(
        "fmu: {}\nstop_time: 600.0\nstep: 1.0\ntimeout_s: 120\n\
         matrix:\n  cases:\n    - name: asks-cycle\n      set: {{}}\n\
         metrics:\n  cycle.range: [final, mean]\n  yoyo.range_per_energy: [max]\n  deployment.range_per_energy: [final]\n  depth: [max]\n",
        glider_fmu().display()
    );
    let s = d.path().join("short.yaml");
    std::fs::write(&s, yaml).unwrap();
    let plan = Plan::from_yaml_file(&s).unwrap_or_else(|e| panic!("{e}"));
    let report = run(&plan, &d.path().join("out"), 1);
    let r = &report.results[0];
    assert_eq!(r.status, CaseStatus::Failed);
    let error = r.error.clone().unwrap();
    eprintln!("{error}");
    for needle in [
        "without a value for cycle.range.final, cycle.range.mean, yoyo.range_per_energy.max, deployment.range_per_energy.final",
        "'cycle.range' is defined only where 'cycle.count' is non-zero, and it was 0 at every communication point",
        "'yoyo.range_per_energy' is defined only where 'yoyo.count' is non-zero",
        "'deployment.range_per_energy' is defined only where 'deployment.complete' is non-zero",
    ] {
        assert!(error.contains(needle), "{needle:?} in {error}");
    }
    let (header, rows) = summary_rows(&d.path().join("out"));
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert_eq!(&rows[0][col("status")], "failed");
    assert_eq!(&rows[0][col("cycle.range.final")], "");

    // The same case asked only for what it has: passed, as before.
    let s2 = d.path().join("short-ok.yaml");
    let text = std::fs::read_to_string(&s).unwrap();
    let cut = text.find("metrics:").unwrap();
    std::fs::write(&s2, format!("{}metrics:\n  depth: [max]\n  cycle.count: [final]\n", &text[..cut])).unwrap();
    let plan = Plan::from_yaml_file(&s2).unwrap_or_else(|e| panic!("{e}"));
    let report = run(&plan, &d.path().join("out-ok"), 1);
    let r = &report.results[0];
    assert_eq!(r.status, CaseStatus::Passed, "{:?}", r.error);
    assert_eq!(r.metric("cycle.count.final"), Some(0.0), "a count is a number even before the first cycle");
    assert!(r.metric("depth.max").unwrap() > 10.0);
}
