//! Golden summaries: small studies on the C fixture FMUs whose `summary.csv` is compared column
//! by column with the committed copies in `runner/tests/golden/`, and each row's columns checked
//! for what they mean for its kind of case:
//!
//! - passed: `end` says why the run ended (`stop_time`, or `terminated by the FMU` at the time
//!   the FMU stopped), `final_time_s` is that time, `steps` the steps taken to it, every metric
//!   a finite number, no error;
//! - failed (the FMU's fmi2DoStep returns fmi2Error): `end` is `failed`, `final_time_s` the last
//!   communication point reached, `steps` the steps done to it, the error says why, no metric;
//! - refused (the FMU refuses its parameters when initialisation ends): failed at the start
//!   time, 0 steps, no metric;
//! - degenerate (docs/reliability.md): an output annotated `<FailsCase/>` turned true (the
//!   runner's report of a stalled glider), failed at the communication point where it did; or a
//!   metric whose output is annotated `<DefinedWhen>` and never got a value, failed at the stop
//!   time with every step taken. Neither reports a metric.
//!
//! The summary carries no wall time, so the files are the same bytes on every machine.
//! `GOLDEN_REGENERATE=1 cargo test --release -p fmu-runner --test golden` rewrites the committed
//! copies from this run (then review the diff: every changed cell is a changed result).
mod common;
use common::*;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, Quiet, RunOptions};

/// The Mixed fixture with the runner's annotations: `above` (x > 0.5) fails the case when true,
/// `y` is defined only where `count` is non-zero.
fn annotated_mixed(dir: &Path) -> PathBuf {
    let mut zin = zip::ZipArchive::new(std::fs::File::open(fmu("mixed")).unwrap()).unwrap();
    let out = dir.join("annotated-mixed.fmu");
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&out).unwrap());
    for i in 0..zin.len() {
        let mut entry = zin.by_index(i).unwrap();
        let name = entry.name().to_string();
        let mut data = Vec::new();
        entry.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            let tool =
                |a: &str| format!("<Annotations><Tool name=\"fmu-runner\">{a}</Tool></Annotations></ScalarVariable>");
            let xml = String::from_utf8(data).unwrap();
            let above = r#"description="x above 0.5"><Boolean/></ScalarVariable>"#;
            let y = r#"description="gain*x + u"><Real unit="m"/></ScalarVariable>"#;
            assert!(xml.contains(above) && xml.contains(y), "the Mixed fixture's description changed");
            let xml = xml
                .replace(above, &above.replace("</ScalarVariable>", &tool("<FailsCase/>")))
                .replace(y, &y.replace("</ScalarVariable>", &tool(r#"<DefinedWhen variable="count"/>"#)));
            data = xml.into_bytes();
        }
        zout.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        zout.write_all(&data).unwrap();
    }
    zout.finish().unwrap();
    out
}

/// The studies: (name, FMU, scenario without its `fmu:` line). Each runs 1 s in steps of 0.1 s.
fn studies(dir: &Path) -> Vec<(&'static str, PathBuf, String)> {
    const GRID: &str = "stop_time: 1.0\nstep: 0.1\nlog_samples: false\n";
    let integrator = "matrix:\n  cases:\n    - {name: passed}\n    - {name: failed-mid, set: {fail_at: 0.45}}\n    \
        - {name: failed-first, set: {fail_at: 0.0}}\n    - {name: failed-last, set: {fail_at: 0.85}}\n\
        parameters:\n  u: 2.0\n  x0: 1.0\nmetrics:\n  x: [final, max, integral]\n  time: [final]\n";
    // u = 1 throughout: x tends to 1/k. k = 4 keeps x below 0.5; k = 1 from 0 crosses it at 0.69 s.
    let annotated = "matrix:\n  cases:\n    - {name: passed, set: {k: 4.0, x0: 0.2}}\n    \
        - {name: refused, set: {k: 0.0, x0: 0.2}}\n    - {name: flagged, set: {k: 1.0, x0: 0.0}}\n    \
        - {name: undefined, set: {k: 4.0, x0: 0.2, offset: -10}}\n\
        inputs:\n  u: [[0.0, 1.0], [1.0, 1.0]]\nmetrics:\n  lag.x: [final, min]\n  y: [final, max]\n";
    // t_end 0.5 s: terminated by the FMU there, its terminating step computed (advance 1) or not
    let stopper =
        "matrix:\n  product:\n    advance: [0.0, 1.0]\n    t_end: [0.5, 5.0]\nmetrics:\n  clock: [final, mean]\n";
    vec![
        ("integrator", fmu("integrator"), format!("{GRID}{integrator}")),
        ("annotated", annotated_mixed(dir), format!("{GRID}{annotated}")),
        ("stopper", fmu("stopper"), format!("{GRID}{stopper}")),
    ]
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// Runs the study and gives its summary.csv.
fn summary_of(dir: &Path, name: &str, fmu: &Path, scenario: &str) -> String {
    let s = dir.join(format!("{name}.yaml"));
    std::fs::write(&s, format!("fmu: '{}'\n{scenario}", fmu.display())).unwrap();
    let plan = Plan::from_yaml_file(&s).unwrap_or_else(|e| panic!("{name}: {e}"));
    let out = dir.join(name);
    let mut o = RunOptions::new(&out);
    o.threads = 2;
    run_plan(&plan, &o, &Quiet).unwrap();
    std::fs::read_to_string(out.join("summary.csv")).unwrap()
}

/// Header and rows of a CSV text.
fn table(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r.records().map(|x| x.unwrap().iter().map(String::from).collect()).collect();
    (header, rows)
}

/// Every cell where `got` differs from `want`, as "row <n> (<id>), column <name>: got .., golden
/// ..", and any difference in the header or the row count.
fn differences(got: &str, want: &str) -> Vec<String> {
    let ((gh, gr), (wh, wr)) = (table(got), table(want));
    let mut d = Vec::new();
    if gh != wh {
        d.push(format!("header: got {gh:?}, golden {wh:?}"));
        return d;
    }
    if gr.len() != wr.len() {
        d.push(format!("{} rows, golden {}", gr.len(), wr.len()));
    }
    for (i, (g, w)) in gr.iter().zip(&wr).enumerate() {
        for (c, name) in gh.iter().enumerate() {
            let (a, b) = (g.get(c).map_or("(none)", |s| s), w.get(c).map_or("(none)", |s| s));
            if a != b {
                d.push(format!("row {} ({}), column {name}: got {a:?}, golden {b:?}", i + 1, w[0]));
            }
        }
    }
    d
}

#[test]
fn summaries_equal_their_golden_copies_column_by_column() {
    let d = tempfile::tempdir().unwrap();
    let regenerate = std::env::var_os("GOLDEN_REGENERATE").is_some_and(|v| v == "1");
    let mut failures = Vec::new();
    for (name, fmu, scenario) in studies(d.path()) {
        let got = summary_of(d.path(), name, &fmu, &scenario);
        let path = golden_dir().join(format!("{name}.csv"));
        if regenerate {
            std::fs::write(&path, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (GOLDEN_REGENERATE=1 writes it from this run)", path.display()));
        failures.extend(differences(&got, &want).into_iter().map(|x| format!("{}: {x}", path.display())));
        if failures.is_empty() {
            assert_eq!(got, want, "{}: the same cells in other bytes (quoting, line ends)", path.display());
        }
    }
    assert!(failures.is_empty(), "summary.csv differs from its golden copy:\n{}", failures.join("\n"));
}

/// One summary row, by column name.
struct Row<'a> {
    header: &'a [String],
    cells: &'a [String],
}

impl Row<'_> {
    fn get(&self, column: &str) -> &str {
        let i = self.header.iter().position(|h| h == column).unwrap_or_else(|| panic!("no column {column}"));
        &self.cells[i]
    }
    fn num(&self, column: &str) -> f64 {
        let v = self.get(column);
        v.parse().unwrap_or_else(|_| panic!("{}: {column} = {v:?} is not a number", self.get("id")))
    }
    fn metrics(&self) -> Vec<&str> {
        let first = self.header.iter().position(|h| h == "steps").unwrap() + 1;
        self.cells[first..].iter().map(String::as_str).collect()
    }
}

/// The number after `key` in `text`.
fn time_in(text: &str, key: &str) -> f64 {
    let rest = text.split(key).nth(1).unwrap_or_else(|| panic!("no {key:?} in {text:?}"));
    let n: String = rest.chars().take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | 'e')).collect();
    n.parse().unwrap_or_else(|_| panic!("no number after {key:?} in {text:?}"))
}

/// What each kind of row must say, column by column (independent of the golden copies: these
/// hold for any run of these studies, regenerated or not).
#[test]
fn every_column_means_what_its_kind_of_row_says() {
    let d = tempfile::tempdir().unwrap();
    let (start, stop, step) = (0.0, 1.0, 0.1);
    let steps_to = |t: f64| ((t - start) / step).round().to_string();
    let mut kinds = Vec::new();
    for (name, fmu, scenario) in studies(d.path()) {
        let text = summary_of(d.path(), name, &fmu, &scenario);
        let (header, rows) = table(&text);
        let fixed = ["status", "error", "end", "final_time_s", "steps"];
        let at = header.iter().position(|h| h == "status").unwrap();
        assert_eq!(header[at..at + 5], fixed, "{name}: the fixed columns in their order");
        for cells in &rows {
            assert_eq!(
                cells.len(),
                header.len(),
                "{name}: row {cells:?} has {} cells, the header {}",
                cells.len(),
                header.len()
            );
            let r = Row { header: &header, cells };
            let id = r.get("id").to_string();
            let (status, error, end) = (r.get("status"), r.get("error"), r.get("end"));
            let t = r.num("final_time_s");
            let steps = r.get("steps");
            let kind = match (name, status) {
                (_, "passed") => {
                    assert_eq!(error, "", "{id}: a passed case has no error");
                    assert!(
                        r.metrics().iter().all(|m| m.parse::<f64>().is_ok_and(f64::is_finite)),
                        "{id}: {:?}",
                        r.metrics()
                    );
                    match end {
                        "stop_time" => assert_eq!(t, stop, "{id}: a run to its stop time ends there"),
                        // the Stopper stops at the step from t_end, one step further if it computes it
                        "terminated by the FMU" => {
                            let want = r.num("t_end") + r.num("advance") * step;
                            assert!((t - want).abs() < 1e-12, "{id}: the FMU stopped at {want} s, the row says {t} s");
                        }
                        other => panic!("{id}: end {other:?} for a passed case"),
                    }
                    assert_eq!(
                        steps,
                        steps_to(t),
                        "{id}: steps = {steps}, but final_time_s {t} s is {} steps of {step} s",
                        steps_to(t)
                    );
                    end.to_string()
                }
                (_, "failed") => {
                    assert_eq!(end, "failed", "{id}");
                    assert!(
                        r.metrics().iter().all(|m| m.is_empty()),
                        "{id}: a failed case reports no metric: {:?}",
                        r.metrics()
                    );
                    assert_eq!(
                        steps,
                        steps_to(t),
                        "{id}: steps = {steps}, but final_time_s {t} s is {} steps of {step} s",
                        steps_to(t)
                    );
                    let (kind, at) = if error.contains("k must be positive") {
                        ("refused", start)
                    } else if error.starts_with("fmi2DoStep returned fmi2Error") {
                        // the step from the time in the FMU's message (printed with %g) failed:
                        // the run reached that time, the first step at or after fail_at
                        let at = time_in(error, "failed on purpose at t = ");
                        let fail_at = r.num("fail_at");
                        assert!(at >= fail_at && at - step < fail_at, "{id}: failed at {at} s, fail_at {fail_at} s");
                        ("failed", (at / step).round() * step)
                    } else if error.starts_with("output 'above' is true at t = ") {
                        // x = 1 - exp(-t) crosses 0.5 at ln 2 = 0.693 s: the point after it
                        let at = time_in(error, "is true at t = ");
                        assert_eq!(at, 7.0 * step, "{id}");
                        ("flagged", at)
                    } else if error.contains("without a value for y.final") {
                        ("undefined", stop)
                    } else {
                        panic!("{id}: unexpected error {error:?}")
                    };
                    assert!((t - at).abs() < 1e-12, "{id} ({kind}): final_time_s {t} is not when it ended: {error}");
                    kind.to_string()
                }
                (_, other) => panic!("{id}: status {other:?}"),
            };
            kinds.push(kind);
        }
    }
    kinds.sort();
    kinds.dedup();
    assert_eq!(kinds, ["failed", "flagged", "refused", "stop_time", "terminated by the FMU", "undefined"]);
}
