//! Plans that are bounded and runs that end where they say: the case count and the step count
//! are checked before anything is allocated or run, a grid that doubles cannot represent is
//! refused at `plan`, a run takes exactly its planned steps to the stop time (one FMU and a
//! system), outputs must be finite, and declared ranges are checked at `plan`
//! (docs/reliability.md, "Plans and time grids").
mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

/// `plan` on a scenario that must be refused: (exit code, stderr).
fn plan_refused(s: &Path) -> (i32, String) {
    let o = runner(&["plan", s.to_str().unwrap()]);
    (o.status.code().unwrap(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// `run` on a scenario that must be refused before any case: (exit code, stderr); nothing written.
fn run_refused(dir: &Path, s: &Path) -> (i32, String) {
    let out = dir.join("out");
    let o = runner(&["run", s.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!out.exists(), "a refused plan left output behind: {:?}\n{err}", files(&out));
    (o.status.code().unwrap(), err)
}

/// Runs the scenario into `<dir>/out`; the case records (JSON), in case order.
fn run_ok(dir: &Path, s: &Path) -> (i32, String, Vec<serde_json::Value>) {
    let out = dir.join("out");
    let o = runner(&["run", s.to_str().unwrap(), "-o", out.to_str().unwrap(), "-j", "1"]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let mut records: Vec<serde_json::Value> = files(&out.join("cases"))
        .iter()
        .map(|f| serde_json::from_slice(&std::fs::read(out.join("cases").join(f)).unwrap()).unwrap())
        .collect();
    records.sort_by_key(|r| r["index"].as_u64());
    (o.status.code().unwrap(), err, records)
}

/// Writes `body` as a scenario, `{name}` replaced by the fixture FMU `name.fmu`'s path.
fn write_scenario(dir: &Path, body: &str) -> PathBuf {
    let mut text = body.to_string();
    for f in ["integrator", "gain", "mixed", "faulty", "fixedstep"] {
        text = text.replace(&format!("{{{f}}}"), &fmu(f).display().to_string());
    }
    let p = dir.join("scenario.yaml");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_matrix_above_max_cases_is_refused_before_it_is_expanded() {
    // 7 axes of 10 values (10^7 cases) once grew to 5.9 GB in 13 s and aborted, in `plan` as in
    // `run`. Refused at once, naming the axes and their product.
    let d = tempfile::tempdir().unwrap();
    let mut body = String::from("fmu: '{mixed}'\nstop_time: 1\nstep: 1\nmatrix:\n  product:\n");
    let ten = |f: &dyn Fn(usize) -> String| (0..10).map(f).collect::<Vec<_>>().join(", ");
    for name in ["k", "x0", "u", "gain"] {
        body.push_str(&format!("    {name}: [{}]\n", ten(&|i| format!("{i}.5"))));
    }
    body.push_str(&format!("    offset: [{}]\n", ten(&|i| i.to_string())));
    body.push_str(&format!("    frozen: [{}]\n", ten(&|i| (i % 2 == 0).to_string())));
    body.push_str(&format!("    label: [{}]\n", ten(&|i| format!("l{i}"))));
    let s = write_scenario(d.path(), &body);
    let t = std::time::Instant::now();
    for (code, err) in [plan_refused(&s), run_refused(d.path(), &s)] {
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains(
                "the matrix has 10000000 cases (matrix.product 'k' (10 values) x matrix.product 'x0' (10 values) x \
                 matrix.product 'u' (10 values) x matrix.product 'gain' (10 values) x matrix.product 'offset' (10 \
                 values) x matrix.product 'frozen' (10 values) x matrix.product 'label' (10 values)), more than \
                 max_cases (100000)"
            ),
            "{err}"
        );
    }
    assert!(t.elapsed().as_secs_f64() < 10.0, "refusing took {:?}", t.elapsed());
    // Named cases and zipped rows count too, and the limit is the scenario's to set.
    let s = write_scenario(
        d.path(),
        "max_cases: 11\nfmu: '{gain}'\nstop_time: 1\nstep: 1\nmatrix:\n  product:\n    k: [1, 2, 3]\n  zip:\n    \
         u: [1, 2]\n    n: [1, 2]\n  cases:\n    - { name: one }\n    - { name: two }\n",
    );
    let (code, err) = plan_refused(&s);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(
            "the matrix has 12 cases (matrix.product 'k' (3 values) x matrix.zip (2 rows) x matrix.cases (2 named \
             cases)), more than max_cases (11)"
        ),
        "{err}"
    );
    let s = write_scenario(d.path(), "max_cases: 0\nfmu: '{gain}'\nstop_time: 1\nstep: 1\n");
    let (code, err) = plan_refused(&s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("line 1, column 12: max_cases must be a whole number from 1 to 4294967296, got 0"), "{err}");
    let s = write_scenario(
        d.path(),
        "max_cases: 3\nfmu: '{gain}'\nstop_time: 1\nstep: 1\nmatrix:\n  product:\n    k: [1, 2, 3]\n",
    );
    let o = runner(&["plan", s.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_step_count_above_max_steps_or_unrepresentable_is_refused_at_plan() {
    let d = tempfile::tempdir().unwrap();
    // A 300-digit step count: refused, its step far below the time resolution at 1e300.
    let s = write_scenario(d.path(), "fmu: '{gain}'\nstop_time: 1.0e300\nstep: 1.0e-300\n");
    for (code, err) in [plan_refused(&s), run_refused(d.path(), &s)] {
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("line 3, column 7: step 1e-300 s cannot be represented from start_time 0.0 s"), "{err}");
    }
    // 1e10 representable steps: above the default max_steps.
    let s = write_scenario(d.path(), "fmu: '{gain}'\nstop_time: 1.0e10\nstep: 1.0\n");
    let (code, err) = plan_refused(&s);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("(stop_time - start_time) / step = (10000000000 - 0) / 1 is 10000000000 communication steps, more than max_steps (1000000000)"),
        "{err}"
    );
    let s = write_scenario(d.path(), "max_steps: 9\nfmu: '{gain}'\nstop_time: 1\nstep: 0.1\n");
    let (code, err) = plan_refused(&s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is 10 communication steps, more than max_steps (9)"), "{err}");
    let s = write_scenario(d.path(), "max_steps: 10\nfmu: '{gain}'\nstop_time: 1\nstep: 0.1\n");
    assert!(runner(&["plan", s.to_str().unwrap()]).status.success());
}

#[test]
fn a_step_below_the_time_resolution_is_refused_naming_start_step_and_resolution() {
    // At 1e12 s doubles are 1.22e-4 s apart: a 1e-5 s step took 0 steps and passed.
    let d = tempfile::tempdir().unwrap();
    let s = write_scenario(
        d.path(),
        "fmu: '{integrator}'\nstart_time: 1.0e12\nstop_time: 1.000000000001e12\nstep: 1.0e-5\n",
    );
    for (code, err) in [plan_refused(&s), run_refused(d.path(), &s)] {
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains("step 1e-5 s cannot be represented from start_time 1000000000000.0 s")
                && err.contains("1.220703125e-4 s apart (the time resolution there)"),
            "{err}"
        );
    }
}

#[test]
fn a_run_at_epoch_times_takes_every_planned_step_to_the_stop_time() {
    // start 1.7e9 s, 0.5 s steps, 10 s: once 17 of 20 steps, `passed` with end=stop_time.
    let d = tempfile::tempdir().unwrap();
    let s = write_scenario(
        d.path(),
        "fmu: '{integrator}'\nstart_time: 1.7e9\nstop_time: 1700000010.0\nstep: 0.5\nparameters:\n  u: 1.0\n\
         metrics:\n  x: [final]\n  time: [final]\n",
    );
    let (code, err, records) = run_ok(d.path(), &s);
    assert_eq!(code, 0, "{err}");
    let r = &records[0];
    assert_eq!(r["status"], "passed", "{r}");
    assert_eq!(r["steps"], 20, "{r}");
    assert_eq!(r["final_time_s"], 1700000010.0, "{r}");
    let metrics = r["metrics"].as_array().unwrap();
    // x integrates u = 1 over the 10 s; the FMU's own clock is at the stop time.
    assert_eq!(metrics[0][1], 10.0, "{r}");
    assert_eq!(metrics[1][1], 1700000010.0, "{r}");
}

#[test]
fn a_system_at_epoch_times_takes_every_planned_step_and_its_macro_steps_end_on_the_grid() {
    // Two integrators, the second every 3rd point: its macro steps end on the grid (the last one
    // at the stop time), never stretched to the stop by a tolerance of 1e-9 |t|.
    let d = tempfile::tempdir().unwrap();
    let s = write_scenario(
        d.path(),
        "system:\n  instances:\n    a: { fmu: '{integrator}' }\n    c: { fmu: '{integrator}', step_multiple: 3 }\n\
         start_time: 1.7e9\nstop_time: 1700000010.0\nstep: 0.5\nparameters:\n  a.u: 1.0\n  c.u: 1.0\n\
         outputs: [a.time, c.time, c.x]\nmetrics:\n  a.x: [final]\n  c.x: [final, max]\n",
    );
    let (code, err, records) = run_ok(d.path(), &s);
    assert_eq!(code, 0, "{err}");
    let r = &records[0];
    assert_eq!(r["status"], "passed", "{r}");
    assert_eq!(r["steps"], 20, "{r}");
    assert_eq!(r["final_time_s"], 1700000010.0, "{r}");
    let m = r["metrics"].as_array().unwrap();
    assert_eq!((m[0][1].as_f64(), m[1][1].as_f64(), m[2][1].as_f64()), (Some(10.0), Some(10.0), Some(10.0)), "{r}");
}

#[test]
fn non_finite_outputs_fail_the_case_with_variable_time_and_value() {
    // y = k u overflows to +inf (and to -inf): once `passed` with inf metrics, while NaN failed.
    let d = tempfile::tempdir().unwrap();
    let s = write_scenario(
        d.path(),
        "fmu: '{gain}'\nstop_time: 2\nstep: 1\nparameters:\n  u: 1.0e300\nmatrix:\n  product:\n    k: [1.0e300, -1.0e300, 2.0]\n",
    );
    let (code, err, records) = run_ok(d.path(), &s);
    assert_eq!(code, 1, "{err}");
    assert_eq!(records.len(), 3);
    for (r, sign) in records.iter().zip(["inf", "-inf"]) {
        assert_eq!(r["status"], "failed", "{r}");
        let e = r["error"].as_str().unwrap();
        assert_eq!(e, format!("output 'y' is {sign} at t = 0 s (outputs must be finite numbers)"), "{r}");
    }
    assert_eq!(records[2]["status"], "passed", "{}", records[2]);
}

#[test]
fn a_folder_or_a_device_given_as_the_fmu_says_so() {
    let d = tempfile::tempdir().unwrap();
    std::fs::create_dir(d.path().join("model.fmu")).unwrap();
    let s = write_scenario(d.path(), "fmu: model.fmu\nstop_time: 1\nstep: 1\n");
    let (code, err) = run_refused(d.path(), &s);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("model.fmu is a folder, not an .fmu file (a zip archive)"), "{err}");
    let s = write_scenario(d.path(), "fmu: /dev/null\nstop_time: 1\nstep: 1\n");
    let (code, err) = run_refused(d.path(), &s);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("/dev/null is a device, not an .fmu file (a zip archive)"), "{err}");
    // A path under a file: the file is named.
    std::fs::write(d.path().join("notes.txt"), "text").unwrap();
    let s = write_scenario(d.path(), "fmu: notes.txt/model.fmu\nstop_time: 1\nstep: 1\n");
    let (code, err) = run_refused(d.path(), &s);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("notes.txt is a file, not a folder"), "{err}");
}

/// The Mixed fixture with declared ranges: k in [0, 10], gain at most 5 (tunable: events set it),
/// u in [-1, 1] (an input), and offset an Enumeration of type Mode (0 zero, 1 one, 5 five).
fn ranged_mixed(dir: &Path) -> PathBuf {
    use std::io::{Read, Write};
    let mut src = zip::ZipArchive::new(std::fs::File::open(fmu("mixed")).unwrap()).unwrap();
    let mut xml = String::new();
    src.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
    let edits = [
        ("<Real unit=\"1/s\" start=\"1.0\"/>", "<Real unit=\"1/s\" start=\"1.0\" min=\"0\" max=\"10\"/>"),
        (
            "description=\"output gain\"><Real start=\"2.0\"/>",
            "description=\"output gain\"><Real start=\"2.0\" max=\"5\"/>",
        ),
        (
            "description=\"input\"><Real start=\"0.0\"/>",
            "description=\"input\"><Real start=\"0.0\" min=\"-1\" max=\"1\"/>",
        ),
        (
            "<Integer start=\"0\"/></ScalarVariable>",
            "<Enumeration declaredType=\"Mode\" start=\"0\"/></ScalarVariable>",
        ),
        (
            "</TypeDefinitions>",
            "<SimpleType name=\"Mode\"><Enumeration><Item name=\"zero\" value=\"0\"/><Item name=\"one\" value=\"1\"/>\
             <Item name=\"five\" value=\"5\"/></Enumeration></SimpleType></TypeDefinitions>",
        ),
    ];
    for (from, to) in edits {
        assert_eq!(xml.matches(from).count(), 1, "{from}");
        xml = xml.replace(from, to);
    }
    let path = dir.join("ranged.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for i in 0..src.len() {
        let mut e = src.by_index(i).unwrap();
        let name = e.name().to_string();
        let mut data = Vec::new();
        e.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            data = xml.clone().into_bytes();
        }
        z.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        z.write_all(&data).unwrap();
    }
    z.finish().unwrap();
    path
}

#[test]
fn declared_ranges_are_checked_at_plan_with_the_case_and_the_values_place() {
    let d = tempfile::tempdir().unwrap();
    ranged_mixed(d.path());
    let head = "fmu: ranged.fmu\nstop_time: 1\nstep: 0.5\n";
    let refused = |body: &str| {
        let s = write_scenario(d.path(), &format!("{head}{body}"));
        let (code, err) = plan_refused(&s);
        assert_eq!(code, 2, "{body}: {err}");
        let (code, run_err) = run_refused(d.path(), &s);
        assert_eq!(code, 2, "{body}: {run_err}");
        // One message per value, not one per case.
        assert_eq!(err.matches("declared range").count() + err.matches("enumeration type").count(), 1, "{err}");
        err
    };
    // A parameter of every case.
    let err = refused("parameters:\n  k: 12.5\nmatrix:\n  product:\n    x0: [1, 2, 3]\n");
    assert!(
        err.contains("line 5, column 3: in parameters: case c0000-")
            && err.contains(
                " and 2 more of the 3 cases: 'k' = 12.5 is outside its declared range: min 0, max 10 (the model \
             description's)"
            ),
        "{err}"
    );
    // A matrix value: its own line and column, the first case that has it.
    let err = refused("matrix:\n  product:\n    x0: [1, 2]\n    k:\n      - 1.0\n      - -3.0\n");
    assert!(err.contains("line 9, column 9: in matrix.product: case c0001-"), "{err}");
    assert!(
        err.contains(" and 1 more of the 4 cases: 'k' = -3.0 is outside its declared range: min 0, max 10"),
        "{err}"
    );
    let err = refused("matrix:\n  zip:\n    k: [1.0, 2.0, 30.0]\n");
    assert!(err.contains("line 6, column 19: in matrix.zip: case c0002-"), "{err}");
    let err = refused("matrix:\n  cases:\n    - { name: hot, set: { k: 11 } }\n    - { name: cold }\n");
    assert!(err.contains("line 6, column 27: in matrix.cases 'hot': case c0000-"), "{err}");
    assert!(!err.contains("more of the"), "{err}");
    // An enumeration: only its items' values.
    let err = refused("parameters:\n  offset: 2\n");
    assert!(
        err.contains(
            "'offset' = 2 is not a value of its enumeration type 'Mode'; allowed: 0 (zero), 1 (one), 5 (five)"
        ),
        "{err}"
    );
    // Events and input tables, checked against the same declarations.
    let err = refused("events:\n  - { time: 0.5, set: { gain: 7.0 } }\n");
    assert!(err.contains("line 5, column 25: in events (t = 0.5 s): every case: 'gain' = 7.0 is outside its declared range: min none, max 5"), "{err}");
    let err = refused("inputs:\n  u: [[0, 0.5], [1, 2.0]]\n");
    assert!(
        err.contains(
            "in inputs (the point at t = 1 s): every case: 'u' = 2.0 is outside its declared range: min -1, max 1"
        ),
        "{err}"
    );
    // Inside the ranges, the plan is made (an enumeration's item value is allowed).
    let s = write_scenario(
        d.path(),
        &format!("{head}parameters:\n  offset: 5\n  k: 10\nmatrix:\n  product:\n    gain: [5, -100]\n"),
    );
    let o = runner(&["plan", s.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn an_integer_parameter_outside_its_range_fails_at_plan_not_in_every_case() {
    // Faulty's fault is an Integer in [0, 10]: 12 once passed `plan` and failed every case (exit 1).
    let d = tempfile::tempdir().unwrap();
    let s =
        write_scenario(d.path(), "fmu: '{faulty}'\nstop_time: 1\nstep: 0.5\nmatrix:\n  product:\n    fault: [0, 12]\n");
    let (code, err) = run_refused(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("line 6, column 16: in matrix.product: case c0001-"), "{err}");
    assert!(err.contains("'fault' = 12 is outside its declared range: min 0, max 10"), "{err}");
    // In parameters, the same value fails at plan too, for every case.
    let s = write_scenario(d.path(), "fmu: '{faulty}'\nstop_time: 1\nstep: 0.5\nparameters:\n  fault: 12\n");
    let (code, err) = run_refused(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("line 5, column 3") && err.contains("'fault' = 12 is outside its declared range"), "{err}");
}

#[test]
fn an_output_folder_under_a_file_is_refused_naming_the_file() {
    let d = tempfile::tempdir().unwrap();
    let s = write_scenario(d.path(), "fmu: {gain}\nstop_time: 1\nstep: 1\n");
    std::fs::write(d.path().join("notes.txt"), "text").unwrap();
    for cmd in ["run", "merge"] {
        let out = d.path().join("notes.txt/out");
        let o = runner(&[cmd, s.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(4), "{cmd}: {err}");
        assert!(
            err.contains("notes.txt/out is under") && err.contains("notes.txt, which is a file, not a folder"),
            "{cmd}: {err}"
        );
    }
    assert_eq!(std::fs::read_to_string(d.path().join("notes.txt")).unwrap(), "text");
}
