//! Systems of connected FMU instances, against closed forms derived by hand (not from the
//! master's code) on the `integrator` and `gain` fixtures: a ramp source `a` (x' = 1), a gain
//! `b` (y = 2u, direct feedthrough) and an integrator `c` (x' = u), chained a.x -> b.u -> b.y ->
//! c.u. With step h and t_n = n h, the exact answer is c.x = t^2; the two fixed-step masters
//! bracket it:
//! - Gauss-Seidel (a, b, c stepped in that order, each one's outputs passed on at once): c
//!   steps over [t_k, t_k+1] with u = 2 t_{k+1}, so c.x(t_n) = h^2 n (n + 1).
//! - Jacobi (every output exchanged after all have stepped): b.y read after step k still
//!   carries the b.u of the exchange before, so c's input lags two steps: u = 2 t_{k-1} for
//!   k >= 1 and 0 before, so c.x(t_n) = h^2 (n - 1)(n - 2) for n >= 2.
//!
//! Also: initialisation propagates connected values before the first step, step multiples,
//! parallel Jacobi is bit-identical to sequential, every wiring mistake is refused with its
//! YAML place, and a failing instance fails its case only (through the command line, in case
//! workers), and a system study resumes, shards and merges like any other.
mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::AtomicBool;

use fmu_runner::scenario::{Plan, PlanError};
use fmu_runner::sim::case::execute;
use fmu_runner::sim::record::{Outcome, Point, RecordError, Recorder, Sample};

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

/// Writes `body` as a scenario, `{name}` replaced by the fixture FMU `name.fmu`'s path.
fn system_scenario(dir: &Path, body: &str) -> PathBuf {
    let mut text = body.to_string();
    for f in ["integrator", "gain", "mixed", "failer", "stopper"] {
        text = text.replace(&format!("{{{f}}}"), &fmu(f).display().to_string());
    }
    let p = dir.join("system.yaml");
    std::fs::write(&p, text).unwrap();
    p
}

/// The chain a -> b -> c of the module's documentation, with `extra` lines in `system:`.
fn chain(stop: f64, step: f64, extra: &str, c_multiple: u64) -> String {
    format!(
        "system:\n  instances:\n    a: {{ fmu: '{{integrator}}' }}\n    b: {{ fmu: '{{gain}}' }}\n    \
         c: {{ fmu: '{{integrator}}', step_multiple: {c_multiple} }}\n  connections:\n    - {{ from: a.x, to: b.u }}\n    \
         - {{ from: b.y, to: c.u }}\n{extra}stop_time: {stop}\nstep: {step}\nparameters:\n  a.u: 1.0\n\
         outputs: [a.x, b.u, b.y, c.u, c.x]\nmetrics:\n  c.x: [final]\n"
    )
}

#[derive(Default)]
struct Keep {
    points: Vec<(Point, Sample)>,
    status: String,
}

impl Recorder for Keep {
    fn sample(&mut self, at: Point, values: &Sample) -> Result<(), RecordError> {
        self.points.push((at, values.clone()));
        Ok(())
    }
    fn finish(&mut self, o: &Outcome) -> Result<(), RecordError> {
        self.status = o.status.to_string();
        Ok(())
    }
}

/// Runs case `case` of the scenario in process; every sample (recorded order: a.x, b.u, b.y,
/// c.u, c.x).
fn run_in_process(path: &Path, case: usize) -> (Keep, fmu_runner::sim::CaseResult) {
    let plan = Plan::from_yaml_file(path).unwrap_or_else(|e| panic!("{e}"));
    let lib = plan.model.load().unwrap();
    let mut keep = Keep::default();
    let run = execute(&plan, &lib, &plan.cases[case], &mut keep, &AtomicBool::new(false));
    (keep, run.result)
}

fn column(k: &Keep, i: usize) -> Vec<f64> {
    k.points.iter().map(|(_, s)| s.reals[i]).collect()
}

#[test]
fn gauss_seidel_and_jacobi_give_their_closed_forms_and_bracket_the_exact_answer() {
    let d = tempfile::tempdir().unwrap();
    let h = 0.5;
    let n_stop = 12;
    for (algorithm, closed) in [
        ("gauss-seidel", Box::new(|n: f64| h * h * n * (n + 1.0)) as Box<dyn Fn(f64) -> f64>),
        ("jacobi", Box::new(|n: f64| if n < 2.0 { 0.0 } else { h * h * (n - 1.0) * (n - 2.0) })),
    ] {
        let p = system_scenario(d.path(), &chain(n_stop as f64 * h, h, &format!("  algorithm: {algorithm}\n"), 1));
        let (keep, result) = run_in_process(&p, 0);
        assert_eq!(result.status, fmu_runner::sim::CaseStatus::Passed, "{:?}", result.error);
        assert_eq!(keep.points.len(), n_stop + 1);
        let cx = column(&keep, 4);
        for (n, &x) in cx.iter().enumerate() {
            let t = n as f64 * h;
            assert_eq!(keep.points[n].0.time, t);
            assert!(
                (x - closed(n as f64)).abs() < 1e-12,
                "{algorithm}: c.x({t}) = {x}, closed form {}",
                closed(n as f64)
            );
            // The exact t^2 lies between the two masters' answers from n = 1 on.
            let (lo, hi) = (h * h * (n as f64 - 1.0) * (n as f64 - 2.0), h * h * n as f64 * (n as f64 + 1.0));
            if n >= 2 {
                assert!(lo <= t * t && t * t <= hi);
            }
        }
        assert_eq!(result.metric("c.x.final"), Some(closed(n_stop as f64)));
        // The ramp itself is exact under both, and b.y is 2 b.u whenever read.
        for (n, (_, s)) in keep.points.iter().enumerate() {
            assert_eq!(s.reals[0], n as f64 * h);
            assert_eq!(s.reals[2], 2.0 * s.reals[1]);
        }
    }
}

#[test]
fn initialisation_propagates_connected_values_before_the_first_step() {
    let d = tempfile::tempdir().unwrap();
    let body = chain(2.0, 1.0, "", 1).replace("  a.u: 1.0\n", "  a.u: 1.0\n  a.x0: 5.0\n");
    let p = system_scenario(d.path(), &body);
    let (keep, _) = run_in_process(&p, 0);
    let first = &keep.points[0].1.reals;
    // a.x = x0, b.u = a.x, b.y = 2 b.u, c.u = b.y: through two connections and a feedthrough.
    assert_eq!(first[..4], [5.0, 5.0, 10.0, 10.0]);
    assert_eq!(first[4], 0.0);
}

#[test]
fn an_instance_with_a_step_multiple_steps_every_kth_point_over_k_steps() {
    // Jacobi, c stepping every 2nd point over 2 h: at even k it integrates the u delivered after
    // step k - 1, 2 a.x(t_{k-1}) = 2 (k - 1) h (0 at k = 0), over 2h, so with m = n/2,
    // c.x(t_n) = sum_{j=1}^{m-1} 2h * 2 (2j - 1) h = 4 h^2 (m - 1)^2; at the odd point inside a
    // macro step it is recorded at its value of the step's start (m = floor(n/2)).
    let d = tempfile::tempdir().unwrap();
    let h = 1.0;
    let p = system_scenario(d.path(), &chain(10.0, h, "", 2));
    let (keep, result) = run_in_process(&p, 0);
    assert_eq!(result.status, fmu_runner::sim::CaseStatus::Passed, "{:?}", result.error);
    let cx = column(&keep, 4);
    for (n, &x) in cx.iter().enumerate() {
        let m = (n / 2) as f64;
        let want = if m < 1.0 { 0.0 } else { 4.0 * h * h * (m - 1.0) * (m - 1.0) };
        assert_eq!(x, want, "c.x at t = {n}: {cx:?}");
    }
}

#[test]
fn a_decimated_source_passes_its_outputs_on_when_its_macro_step_ends() {
    // a steps every 2nd point over 2h: a.x(t) = t at its own step ends, and b.u receives it at
    // the exchange where a's macro step ends, never the value of a time still ahead: b.u(t_n) =
    // 2h floor(n/2), and a.x is recorded the same (held inside its macro step).
    let d = tempfile::tempdir().unwrap();
    let h = 0.5;
    let body =
        chain(5.0, h, "", 1).replace("a: { fmu: '{integrator}' }", "a: { fmu: '{integrator}', step_multiple: 2 }");
    for algorithm in ["jacobi", "gauss-seidel"] {
        let p = system_scenario(d.path(), &body.replace("stop_time", &format!("  algorithm: {algorithm}\nstop_time")));
        let (keep, _) = run_in_process(&p, 0);
        for (n, (_, s)) in keep.points.iter().enumerate() {
            assert_eq!(s.reals[0], 2.0 * h * (n / 2) as f64, "{algorithm}: a.x at point {n}");
            assert_eq!(s.reals[1], 2.0 * h * (n / 2) as f64, "{algorithm}: b.u at point {n}");
        }
    }
}

#[test]
fn parallel_jacobi_is_bit_identical_to_sequential() {
    let d = tempfile::tempdir().unwrap();
    let run = |parallel: bool| {
        let p = system_scenario(d.path(), &chain(20.0, 0.25, &format!("  parallel: {parallel}\n"), 3));
        run_in_process(&p, 0).0
    };
    let (seq, par) = (run(false), run(true));
    assert_eq!(seq.points.len(), par.points.len());
    for ((ta, a), (tb, b)) in seq.points.iter().zip(&par.points) {
        assert_eq!(ta.time.to_bits(), tb.time.to_bits());
        let bits = |s: &Sample| s.reals.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(a), bits(b), "at t = {}", ta.time);
    }
}

#[test]
fn integer_and_boolean_connections_carry_their_values() {
    // Two gains in a row: g1.n_plus_one -> g2.n and g1.not_b -> g2.b.
    let d = tempfile::tempdir().unwrap();
    let p = system_scenario(
        d.path(),
        "system:\n  instances:\n    g1: { fmu: '{gain}' }\n    g2: { fmu: '{gain}' }\n  connections:\n    \
         - { from: g1.n_plus_one, to: g2.n }\n    - { from: g1.not_b, to: g2.b }\nstop_time: 2\nstep: 1\n\
         parameters:\n  g1.n: 40\n  g1.b: true\noutputs: [g2.n_plus_one, g2.not_b]\n",
    );
    let (keep, _) = run_in_process(&p, 0);
    // Recorded: g2.n_plus_one, g2.not_b, then the connections' destinations g2.n and g2.b.
    for (_, s) in &keep.points {
        assert_eq!(s.ints, vec![42, 41]);
        assert_eq!(s.bools, vec![true, false]);
    }
}

/// The plan's error text, which must be a scenario error (exit code 2).
fn refused(dir: &Path, body: &str) -> String {
    let p = system_scenario(dir, body);
    match Plan::from_yaml_file(&p) {
        Err(e @ PlanError::Invalid { .. }) => {
            assert_eq!(e.exit_code(), 2);
            e.to_string()
        }
        Err(e) => panic!("expected a scenario error, got {e}"),
        Ok(_) => panic!("accepted:\n{body}"),
    }
}

const TWO_GAINS: &str = "system:\n  instances:\n    g1: { fmu: '{gain}' }\n    g2: { fmu: '{gain}' }\n  connections:\n";

#[test]
fn an_algebraic_loop_is_refused_naming_its_variables_or_broken_with_a_warning() {
    let d = tempfile::tempdir().unwrap();
    let body = format!(
        "{TWO_GAINS}    - {{ from: g1.y, to: g2.u }}\n    - {{ from: g2.y, to: g1.u }}\nstop_time: 2\nstep: 1\n"
    );
    let err = refused(d.path(), &body);
    assert!(
        err.contains("algebraic loop")
            && err.contains("g1.y -> g2.u")
            && err.contains("g2.y -> g1.u")
            && err.contains("line 7, column 15"),
        "{err}"
    );
    // Broken on request: the plan runs and says where it broke the loop.
    let p = system_scenario(d.path(), &body.replace("stop_time", "  loops: break\nstop_time"));
    let plan = Plan::from_yaml_file(&p).unwrap();
    let w = plan.model.wiring.as_ref().unwrap();
    assert_eq!(w.warnings.len(), 1);
    assert!(w.warnings[0].contains("broken at"), "{:?}", w.warnings);
    // A loop through an output without direct feedthrough is no algebraic loop.
    let ok = "system:\n  instances:\n    i: { fmu: '{integrator}' }\n    g: { fmu: '{gain}' }\n  connections:\n    \
              - { from: i.x, to: g.u }\n    - { from: g.y, to: i.u }\nstop_time: 2\nstep: 1\n";
    let plan = Plan::from_yaml_file(&system_scenario(d.path(), ok)).unwrap();
    assert!(plan.model.wiring.as_ref().unwrap().warnings.is_empty());
}

#[test]
fn every_wiring_mistake_is_refused_with_its_place() {
    let d = tempfile::tempdir().unwrap();
    let two = "system:\n  instances:\n    i: { fmu: '{integrator}' }\n    g: { fmu: '{gain}' }\n  connections:\n";
    let cases: &[(&str, &[&str])] = &[
        // Types.
        ("    - { from: g.n_plus_one, to: i.u }\n", &["types differ", "g.n_plus_one", "Integer", "line 6, column 15"]),
        // Units: i.time is in s, g.u has none.
        ("    - { from: i.time, to: g.u }\n", &["units differ", "unit 's'", "no unit", "line 6"]),
        // Two sources for one input.
        (
            "    - { from: i.x, to: g.u }\n    - { from: g.y, to: g.u }\n",
            &["'g.u' has two sources", "'i.x' (connection 1)", "'g.y' (connection 2)", "line 7"],
        ),
        // A variable that does not exist: its place and the nearest names.
        ("    - { from: i.xx, to: g.u }\n", &["has no variable 'xx'", "did you mean 'x'", "line 6, column 15"]),
        ("    - { from: i.x, to: g.uu }\n", &["has no variable 'uu'", "'u'", "line 6, column 24"]),
        ("    - { from: h.x, to: g.u }\n", &["unknown instance 'h'", "'i', 'g'"]),
        ("    - { from: x, to: g.u }\n", &["'x' is not <instance>.<variable>"]),
        // Ends of the wrong causality.
        ("    - { from: i.u, to: g.u }\n", &["source 'i.u' has causality input"]),
        ("    - { from: i.x, to: g.y }\n", &["destination 'g.y' has causality output"]),
    ];
    for (conns, wants) in cases {
        let err = refused(d.path(), &format!("{two}{conns}stop_time: 2\nstep: 1\n"));
        for w in *wants {
            assert!(err.contains(w), "{conns}: want {w:?} in\n{err}");
        }
    }
    // A connected input is set by its connection only.
    let body = format!("{two}    - {{ from: i.x, to: g.u }}\nstop_time: 2\nstep: 1\ninputs:\n  g.u: [[0, 1]]\n");
    let err = refused(d.path(), &body);
    assert!(err.contains("'g.u' is driven by the connection i.x -> g.u") && err.contains("line 10, column 3"), "{err}");
    // Names of instances, their multiples, and one model per scenario.
    let err = refused(d.path(), "system:\n  instances:\n    'a.b': { fmu: '{gain}' }\nstop_time: 2\nstep: 1\n");
    assert!(err.contains("instance name 'a.b'") && err.contains("line 3"), "{err}");
    let err =
        refused(d.path(), "system:\n  instances:\n    a: { fmu: '{gain}', step_multiple: 0 }\nstop_time: 2\nstep: 1\n");
    assert!(err.contains("step_multiple of 'a' must be a whole number from 1"), "{err}");
    let err = refused(d.path(), "fmu: '{gain}'\nsystem:\n  instances:\n    a: { fmu: '{gain}' }\nstop_time: 2\n");
    assert!(err.contains("either one `fmu` or a `system`"), "{err}");
    // Unknown variables elsewhere get the composite's names.
    let err = refused(d.path(), &format!("{two}stop_time: 2\nstep: 1\nparameters:\n  g.kk: 1\n"));
    assert!(err.contains("unknown variable 'g.kk'") && err.contains("did you mean 'g.k'"), "{err}");
}

#[test]
fn a_failing_instance_fails_its_case_with_its_name_and_the_batch_goes_on() {
    let d = tempfile::tempdir().unwrap();
    let body = chain(5.0, 1.0, "", 1) + "matrix:\n  product:\n    c.fail_at: [2.0, 1.0e300]\n";
    let p = system_scenario(d.path(), &body);
    let out = d.path().join("out");
    let o = runner(&["run", p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "one case failed: {err}");
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut rows = csv::Reader::from_reader(summary.as_bytes());
    let headers = rows.headers().unwrap().clone();
    let col = |n: &str| headers.iter().position(|h| h == n).unwrap();
    let rows: Vec<csv::StringRecord> = rows.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 2);
    assert_eq!(&rows[0][col("status")], "failed");
    let e = &rows[0][col("error")];
    assert!(
        e.contains("instance 'c'") && e.contains("fmi2DoStep") && e.contains("integrator failed on purpose at t = 2"),
        "{e}"
    );
    assert_eq!(&rows[1][col("status")], "passed");
    // The passed case's file records the system: its instances, connections and descriptions.
    let mcap = files(&out).into_iter().find(|f| f.ends_with(".mcap")).unwrap();
    let bytes = std::fs::read(out.join(&mcap)).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    for want in ["a/modelDescription.xml", "c/modelDescription.xml", "b.y -> c.u", "{6b2f0c1e-gain-fixture-0007}"] {
        assert!(text.contains(want), "{mcap} lacks {want}");
    }
}

#[test]
fn a_system_study_resumes_and_its_shards_merge_into_the_whole_run() {
    let d = tempfile::tempdir().unwrap();
    // The axis replaces the chain's constant a.u (a name is given in one place only).
    let body = chain(4.0, 0.5, "  algorithm: gauss-seidel\n", 1).replace("parameters:\n  a.u: 1.0\n", "")
        + "matrix:\n  product:\n    a.u: [1.0, 2.0, 3.0]\n";
    let p = system_scenario(d.path(), &body);
    let s = p.to_str().unwrap();
    let whole = d.path().join("whole");
    let o = runner(&["run", s, "-o", whole.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(whole.join("summary.csv")).unwrap();
    // c.x = 2 a.u h^2 n (n + 1) / 2 under Gauss-Seidel (a.u scales the chain), n = 8, h = 0.5.
    for u in [1.0, 2.0, 3.0] {
        let want = format!("{:?}", u * 0.25 * 8.0 * 9.0);
        assert!(summary.contains(&want), "c.x.final {want} missing from\n{summary}");
    }
    // A rerun reuses every case.
    let o = runner(&["run", s, "-o", whole.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && err.contains("3 of 3 case(s) already complete"), "{err}");
    // Two shards into one folder, then merge: byte for byte the whole run's summary.
    let sharded = d.path().join("sharded");
    for i in 0..2 {
        let o = runner(&["run", s, "-o", sharded.to_str().unwrap(), "--shard", &format!("{i}/2")]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(!sharded.join("summary.csv").exists());
    }
    let o = runner(&["merge", s, "--out", sharded.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(sharded.join("summary.csv")).unwrap(), summary);
}

#[test]
fn a_system_case_file_has_a_topic_per_instance_and_the_connections() {
    let d = tempfile::tempdir().unwrap();
    let body = chain(2.0, 1.0, "", 1).replace("outputs: [a.x, b.u, b.y, c.u, c.x]\n", "format: json\n");
    let p = system_scenario(d.path(), &body);
    let out = d.path().join("out");
    let o = runner(&["run", p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mcap = files(&out).into_iter().find(|f| f.ends_with(".mcap")).unwrap();
    let data = std::fs::read(out.join(mcap)).unwrap();
    let mut by_topic: std::collections::BTreeMap<String, Vec<serde_json::Value>> = Default::default();
    for m in mcap::MessageStream::new(&data).unwrap() {
        let m = m.unwrap();
        by_topic.entry(m.channel.topic.clone()).or_default().push(serde_json::from_slice(&m.data).unwrap());
    }
    let topics: Vec<&str> = by_topic.keys().map(|k| k.as_str()).collect();
    assert_eq!(topics, ["/a/outputs", "/b/outputs", "/c/outputs", "/connections"]);
    // Every output of each instance by its own name, and the inputs its connections drive.
    let keys = |t: &str| -> Vec<String> { by_topic[t][0].as_object().unwrap().keys().cloned().collect() };
    // The integrator's own output `time` is renamed time_2: `time` is the message's.
    assert_eq!(keys("/a/outputs"), ["time", "time_2", "x"]);
    assert_eq!(keys("/b/outputs"), ["n_plus_one", "not_b", "time", "u", "y"]);
    assert_eq!(keys("/c/outputs"), ["time", "time_2", "u", "x"]);
    for (n, m) in by_topic["/a/outputs"].iter().enumerate() {
        assert_eq!((m["time"].as_f64(), m["time_2"].as_f64()), (Some(n as f64), Some(n as f64)));
    }
    assert_eq!(keys("/connections"), ["a.x -> b.u", "b.y -> c.u", "time"]);
    // A connection carries its source's output as read at the exchange: for a.x (no
    // feedthrough) the recorded output itself; for b.y, read before the exchange set b.u, twice
    // the a.x of the point before (Jacobi).
    let a = &by_topic["/a/outputs"];
    for (n, m) in by_topic["/connections"].iter().enumerate() {
        assert_eq!(m["time"], serde_json::json!(n as f64));
        assert_eq!(m["a.x -> b.u"], a[n]["x"]);
        let before = a[n.saturating_sub(1)]["x"].as_f64().unwrap();
        assert_eq!(m["b.y -> c.u"].as_f64().unwrap(), 2.0 * before, "at t = {n}");
    }
    // The system metadata lists the instances with their FMUs' GUIDs and the connections.
    let summary = mcap::Summary::read(&data).unwrap().unwrap();
    let index = summary.metadata_indexes.iter().find(|i| i.name == "system").unwrap();
    let meta = mcap::read::metadata(&data, index).unwrap().metadata;
    assert_eq!(meta["instances"], r#"["a","b","c"]"#);
    assert!(meta["instance.b"].contains("{6b2f0c1e-gain-fixture-0007}"), "{}", meta["instance.b"]);
    assert_eq!(meta["connections"], r#"[["a.x","b.u"],["b.y","c.u"]]"#);
    assert_eq!(meta["algorithm"], r#""jacobi""#);
    let attachments: Vec<String> = summary.attachment_indexes.iter().map(|a| a.name.clone()).collect();
    assert_eq!(
        attachments,
        ["scenario.yaml", "a/modelDescription.xml", "b/modelDescription.xml", "c/modelDescription.xml"]
    );
}

#[test]
fn a_system_written_as_ssp_runs_from_the_archive_bit_for_bit() {
    let d = tempfile::tempdir().unwrap();
    let yaml = system_scenario(
        d.path(),
        &chain(6.0, 0.5, "", 1).replace("  a.u: 1.0\n", "  a.u: 1.0\n  a.x0: 0.25\n  b.k: 3.0\n"),
    );
    let ssp = d.path().join("chain.ssp");
    let o = runner(&["ssp", yaml.to_str().unwrap(), "-o", ssp.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The archive: the description, each FMU once, the values of the instances that have some,
    // the one case's values for the whole system.
    let names = entry_names(&ssp);
    let case = Plan::from_yaml_file(&yaml).unwrap().cases[0].id.clone();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd".to_string(),
            "resources/a.ssv".into(),
            "resources/b.ssv".into(),
            format!("resources/cases/{case}.ssv"),
            "resources/gain.fmu".into(),
            "resources/integrator.fmu".into()
        ]
    );
    // Run from the archive: the same values as from the YAML system.
    let from_ssp = d.path().join("from-ssp.yaml");
    std::fs::write(
        &from_ssp,
        "system:\n  ssp: chain.ssp\nstep: 0.5\noutputs: [a.x, b.u, b.y, c.u, c.x]\nmetrics:\n  c.x: [final]\n",
    )
    .unwrap();
    let (a, ra) = run_in_process(&yaml, 0);
    let (b, rb) = run_in_process(&from_ssp, 0);
    assert_eq!(rb.final_time_s, 6.0, "the stop time comes from the archive's DefaultExperiment");
    assert_eq!(a.points.len(), b.points.len());
    for ((ta, sa), (tb, sb)) in a.points.iter().zip(&b.points) {
        assert_eq!(ta.time, tb.time);
        assert_eq!(sa.reals, sb.reals);
    }
    assert_eq!(ra.metrics, rb.metrics);
    // x0 = 0.25 and k = 3 reached the instances through the .ssv files.
    assert_eq!(b.points[0].1.reals[..3], [0.25, 0.25, 0.75]);
    // The command line runs the archive in case workers (the FMUs unpacked by the parent): the
    // same metric.
    let out = d.path().join("out");
    let o = runner(&["run", from_ssp.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let want = format!("{:?}", rb.metric("c.x.final").unwrap());
    assert!(summary.contains(&want), "c.x.final {want} missing from\n{summary}");
    // The scenario's own parameters override the archive's bindings.
    std::fs::write(&from_ssp, "system:\n  ssp: chain.ssp\nstep: 0.5\nparameters:\n  b.k: 5.0\noutputs: [b.y]\n")
        .unwrap();
    let (c, _) = run_in_process(&from_ssp, 0);
    assert_eq!(c.points[0].1.reals[0], 1.25);
}

/// The entries of the zip archive at `path`, sorted.
fn entry_names(path: &Path) -> Vec<String> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut names: Vec<String> = (0..zip.len()).map(|i| zip.by_index(i).unwrap().name().to_string()).collect();
    names.sort();
    names
}

/// The text of entry `name` of the zip archive at `path`.
fn entry_text(path: &Path, name: &str) -> String {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    std::io::read_to_string(zip.by_name(name).unwrap()).unwrap()
}

#[test]
fn an_ssp_archive_carries_every_case_and_binds_the_one_asked_for() {
    let d = tempfile::tempdir().unwrap();
    let yaml = system_scenario(
        d.path(),
        &format!("{}matrix:\n  product:\n    b.k: [2.0, 5.0, -1.5]\n", chain(3.0, 0.5, "", 1)),
    );
    let ids: Vec<String> = Plan::from_yaml_file(&yaml).unwrap().cases.iter().map(|c| c.id.clone()).collect();
    let ssp = d.path().join("m.ssp");
    let o = runner(&["ssp", yaml.to_str().unwrap(), "-o", ssp.to_str().unwrap(), "--case", "1"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let names = entry_names(&ssp);
    for id in &ids {
        assert!(names.contains(&format!("resources/cases/{id}.ssv")), "{id} missing from {names:?}");
    }
    // Every case for the whole system (hierarchical names), each named by its id; the bound
    // case's values on the components, their sets named by its id too (ecos selects a set by
    // name and applies it to every component).
    for (id, k) in ids.iter().zip(["2.0", "5.0", "-1.5"]) {
        let t = entry_text(&ssp, &format!("resources/cases/{id}.ssv"));
        assert!(t.contains(&format!("name=\"{id}\"")), "{t}");
        assert!(t.contains(&format!("<ssv:Parameter name=\"b.k\"><ssv:Real value=\"{k}\"/>")), "{t}");
        assert!(t.contains("<ssv:Parameter name=\"a.u\">"), "{t}");
    }
    for c in ["a", "b"] {
        let t = entry_text(&ssp, &format!("resources/{c}.ssv"));
        assert!(t.contains(&format!("name=\"{}\"", ids[1])), "{t}");
    }
    assert!(entry_text(&ssp, "resources/b.ssv").contains("<ssv:Parameter name=\"k\"><ssv:Real value=\"5.0\"/>"));
    // The parameters get connectors of kind parameter (the variables' causality), the
    // connected variables theirs.
    let ssd = entry_text(&ssp, "SystemStructure.ssd");
    for want in [
        r#"<ssd:Connector name="k" kind="parameter"><ssc:Real/></ssd:Connector>"#,
        r#"<ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>"#,
        r#"<ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>"#,
    ] {
        assert!(ssd.contains(want), "{want} missing from\n{ssd}");
    }
    // Run from the archive: the bound case (k = 5), bit for bit, not the first.
    let from_ssp = d.path().join("from-ssp.yaml");
    std::fs::write(&from_ssp, "system:\n  ssp: m.ssp\nstep: 0.5\noutputs: [a.x, b.u, b.y, c.u, c.x]\n").unwrap();
    let (b, _) = run_in_process(&from_ssp, 0);
    let reals = |k: &Keep| k.points.iter().map(|(_, s)| s.reals.clone()).collect::<Vec<_>>();
    assert_eq!(reals(&b), reals(&run_in_process(&yaml, 1).0));
    assert_ne!(reals(&b), reals(&run_in_process(&yaml, 0).0));
    // A case the plan does not have is refused, naming the count, and no archive is left.
    let bad = d.path().join("bad.ssp");
    let o = runner(&["ssp", yaml.to_str().unwrap(), "-o", bad.to_str().unwrap(), "--case", "3"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("the plan has no case 3 (3 cases)"), "{err}");
    assert!(!bad.exists());
}

/// Archive entries: (name, bytes).
type Entries<'a> = Vec<(&'a str, Vec<u8>)>;

/// Writes `entries` as a zip at `path`.
fn zip_with(path: &Path, entries: &[(&str, Vec<u8>)]) {
    use std::io::Write;
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (n, data) in entries {
        z.start_file(*n, zip::write::SimpleFileOptions::default()).unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

#[test]
fn a_bad_ssp_archive_is_a_scenario_error_naming_the_element_and_the_file() {
    let d = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string({
        let yaml = system_scenario(d.path(), &chain(2.0, 1.0, "", 1));
        let ssp = d.path().join("good.ssp");
        assert!(runner(&["ssp", yaml.to_str().unwrap(), "-o", ssp.to_str().unwrap()]).status.success());
        let mut z = zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap()).unwrap();
        let mut s = String::new();
        std::io::Read::read_to_string(&mut z.by_name("SystemStructure.ssd").unwrap(), &mut s).unwrap();
        let p = d.path().join("ssd.xml");
        std::fs::write(&p, &s).unwrap();
        p
    })
    .unwrap();
    let fmus = || {
        vec![
            ("resources/integrator.fmu", std::fs::read(fmu("integrator")).unwrap()),
            ("resources/gain.fmu", std::fs::read(fmu("gain")).unwrap()),
        ]
    };
    let ssv = ("resources/a.ssv", b"<ssv:ParameterSet version=\"1.0\" name=\"a\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"><ssv:Parameters><ssv:Parameter name=\"u\"><ssv:Real value=\"1.0\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>".to_vec());
    let cases: Vec<(&str, Entries, &str)> = vec![
        ("no ssd", fmus(), "no SystemStructure.ssd in the archive"),
        ("malformed", vec![("SystemStructure.ssd", good.replace("<ssd:Connections>", "<ssd:Connections <").into_bytes()), ssv.clone()], "malformed XML"),
        ("missing fmu", vec![("SystemStructure.ssd", good.clone().into_bytes()), ssv.clone(), fmus().remove(0)], "component 'b' names the FMU 'resources/gain.fmu', which is not in the archive"),
        (
            "unsupported",
            [vec![("SystemStructure.ssd", good.replace("<ssd:Connections>", "<ssd:Connections><ssd:Connection startConnector=\"x\" endElement=\"b\" endConnector=\"u\"/>").into_bytes()), ssv.clone()], fmus()].concat(),
            "connections to the system's own connectors are not supported",
        ),
        (
            "a component named as a path",
            [vec![("SystemStructure.ssd", good.replace("<ssd:Component name=\"a\"", "<ssd:Component name=\"../../up\"").into_bytes()), ssv.clone()], fmus()].concat(),
            "instance name '../../up' must be letters, digits and '_'",
        ),
        (
            "incompatible",
            [vec![("SystemStructure.ssd", good.replace("startElement=\"a\" startConnector=\"x\"", "startElement=\"a\" startConnector=\"time\"").into_bytes()), ssv.clone()], fmus()].concat(),
            "SystemStructure.ssd, connection a.time -> b.u): connection a.time -> b.u: units differ",
        ),
    ];
    for (what, entries, want) in cases {
        let ssp = d.path().join("bad.ssp");
        zip_with(&ssp, &entries);
        let s = d.path().join("bad.yaml");
        std::fs::write(&s, "system:\n  ssp: bad.ssp\nstep: 1\nstop_time: 2\n").unwrap();
        let out = d.path().join("out");
        let o = runner(&["run", s.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(
            err.contains(want) && err.contains("bad.ssp") && err.contains("line 2"),
            "{what}: want {want:?} in {err}"
        );
        assert!(!out.exists(), "{what}: output written");
    }
}

#[test]
fn input_tables_and_events_reach_any_instance() {
    // a.u follows the table u(t) = t / 2, set at each step's start and held over the step:
    // a.x(t_n) = sum_{k<n} h u(t_k) = h^2 n (n - 1) / 4. An event sets d.u = 1 at t = 2:
    // d.x(t) = t - 2 from then on.
    let d = tempfile::tempdir().unwrap();
    let h = 0.5;
    let p = system_scenario(
        d.path(),
        "system:\n  instances:\n    a: { fmu: '{integrator}' }\n    d: { fmu: '{integrator}' }\nstop_time: 4.0\nstep: 0.5\n\
         outputs: [a.x, d.x]\ninputs:\n  a.u: [[0.0, 0.0], [4.0, 2.0]]\nevents:\n  - { time: 2.0, set: { d.u: 1.0 } }\n",
    );
    let (keep, _) = run_in_process(&p, 0);
    assert_eq!(keep.points.len(), 9);
    for (n, (at, s)) in keep.points.iter().enumerate() {
        let nf = n as f64;
        assert!((s.reals[0] - h * h * nf * (nf - 1.0) / 4.0).abs() < 1e-12, "a.x at {}: {}", at.time, s.reals[0]);
        assert_eq!(s.reals[1], (at.time - 2.0).max(0.0), "d.x at {}", at.time);
    }
}
