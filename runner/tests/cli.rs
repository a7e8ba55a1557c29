//! The `fmu-runner` command line on bad input: each kind of mistake has its own clear message
//! and exit code, and leaves no output behind.
mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Output};

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

/// Runs `run` on the scenario; returns (exit code, stderr) and asserts nothing was written.
fn run_bad(dir: &Path, scenario: &Path) -> (i32, String) {
    let out = dir.join("out");
    let o = runner(&["run", scenario.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!out.exists(), "bad input left output behind: {:?}\n{err}", files(&out));
    (o.status.code().unwrap(), err)
}

const GOOD: &str = "fmu: {fmu}\nstop_time: 0.5\nstep: 0.1\nparameters:\n  k: 2.0\n";

#[test]
fn malformed_yaml() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: [1.0\nstep: 0.1\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a valid scenario file") && err.contains("line"), "{err}");
}

#[test]
fn unknown_field_in_yaml() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1\nstpe: 0.1\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("stpe") && err.contains("line 3"), "{err}");
}

#[test]
fn unknown_variable_names_line_and_nearest() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nparameters:\n  gian: 2.0\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("unknown variable 'gian'")
            && err.contains("line 5, column 3")
            && err.contains("did you mean 'gain'"),
        "{err}"
    );
}

/// Found by the scenario fuzz target: a timeout too large for a Duration made the runner panic.
#[test]
fn timeouts_that_are_not_a_duration_are_refused() {
    for t in ["1e30", "0", "-5", ".inf", ".nan"] {
        let d = tempfile::tempdir().unwrap();
        let s = scenario(d.path(), "mixed", &format!("fmu: {{fmu}}\nstop_time: 1\nstep: 0.1\ntimeout_s: {t}\n"));
        let (code, err) = run_bad(d.path(), &s);
        assert_eq!(code, 2, "timeout_s {t}: {err}");
        assert!(err.contains("timeout_s must be a positive number of seconds up to 1e9"), "timeout_s {t}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn wrong_type() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nparameters:\n  offset: 2.5\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("wrong type for 'offset'") && err.contains("Integer") && err.contains("line 5"), "{err}");
}

#[test]
fn parameter_given_to_an_output() {
    let d = tempfile::tempdir().unwrap();
    let s =
        scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nmatrix:\n  product:\n    y: [1.0, 2.0]\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("'y' cannot be given a value before initialisation: it has causality output")
            && err.contains("it cannot be set in any state")
            && err.contains("line 6"),
        "{err}"
    );
}

#[test]
fn missing_fmu() {
    let d = tempfile::tempdir().unwrap();
    let s = d.path().join("s.yaml");
    std::fs::write(&s, "fmu: nowhere.fmu\nstop_time: 1\nstep: 0.1\n").unwrap();
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("nowhere.fmu") && err.contains("not found"), "{err}");
}

#[test]
fn broken_fmus_each_have_their_own_error() {
    for (name, needle) in [
        ("corrupt", "is not a valid zip archive"),
        ("zipslip", "escapes the extraction folder"),
        ("symlink", "is a symbolic link"),
        ("missing_binary", "binaries/linux64/Mixed.so"),
        ("missing_symbol", "does not export the FMI 2.0 function fmi2CancelStep"),
    ] {
        let d = tempfile::tempdir().unwrap();
        let s = scenario(d.path(), name, GOOD);
        let (code, err) = run_bad(d.path(), &s);
        assert_eq!(code, 3, "{name}: {err}");
        assert!(err.contains(needle), "{name}: {err}");
        assert!(!d.path().join("escaped.txt").exists());
    }
}

#[test]
fn fixed_step_fmu_refuses_a_ragged_grid() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "fixedstep", "fmu: {fmu}\nstop_time: 1.1\nstep: 0.25\n");
    let (code, err) = run_bad(d.path(), &s);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("canHandleVariableCommunicationStepSize"), "{err}");
}

#[test]
fn plan_prints_cases_without_running() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nmatrix:\n  product:\n    k: [1, 2, 3]\n");
    let o = runner(&["plan", s.to_str().unwrap()]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    let ids: Vec<&str> = text.lines().filter(|l| l.starts_with('c')).collect();
    assert_eq!(ids.len(), 3, "{text}");
    assert!(ids[0].starts_with("c0000-") && ids[0].contains("k=1.0"), "{text}");
    let again = runner(&["plan", s.to_str().unwrap()]);
    assert_eq!(again.stdout, o.stdout, "plan is deterministic");
    assert_eq!(files(d.path()), vec!["scenario.yaml"]);
}

#[test]
fn exit_code_says_whether_all_cases_passed() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "failer",
        "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nmatrix:\n  product:\n    fail_time: [0.5, 5.0]\n",
    );
    let out = d.path().join("out");
    let o = runner(&["run", s.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    let s2 = scenario(d.path(), "failer", "fmu: {fmu}\nstop_time: 1\nstep: 0.1\n");
    let o = runner(&["run", s2.to_str().unwrap(), "-o", d.path().join("out2").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn ctrl_c_stops_cleanly_and_a_rerun_finishes() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "mixed",
        "fmu: {fmu}\nstop_time: 100.0\nstep: 1.0e-3\noutput_interval: 0.1\nmatrix:\n  product:\n    k: [1, 2, 3, 4, 5, 6, 7, 8]\n    x0: [1, 2, 3, 4]\n",
    );
    let out = d.path().join("out");
    let child = Command::new(env!("CARGO_BIN_EXE_fmu-runner"))
        .args(["run", s.to_str().unwrap(), "-o", out.to_str().unwrap(), "-j", "1"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the first finished case, then interrupt.
    let t0 = std::time::Instant::now();
    while files(&out.join("cases")).is_empty() {
        assert!(t0.elapsed().as_secs() < 60, "no case finished");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    // SAFETY: sends SIGINT to our own child.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    let f = files(&out);
    assert!(f.iter().all(|x| !x.contains(".tmp-")), "temporaries left: {f:?}");
    let done = f.iter().filter(|x| x.ends_with(".mcap")).count();
    assert!((1..32).contains(&done), "{done} cases done");
    assert_eq!(f.iter().filter(|x| x.starts_with("cases/")).count(), done);
    let o = runner(&["run", s.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains(&format!("{done} of 32 case(s) already complete")), "{err}");
    assert_eq!(files(&out).iter().filter(|x| x.ends_with(".mcap")).count(), 32);
}

#[test]
fn an_output_path_that_is_a_file() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", GOOD);
    let file = d.path().join("results");
    std::fs::write(&file, "keep me").unwrap();
    let o = runner(&["run", s.to_str().unwrap(), "-o", file.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(4), "{err}");
    assert!(err.contains("is a file, not a folder"), "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
}

#[test]
fn a_variable_set_in_parameters_and_in_the_matrix_is_refused_naming_both_places() {
    // Once the matrix's values overrode the constant without a word: a sweep over `gain` with
    // `gain: 9` left in parameters ran the sweep, and a reader of the file believed 9.
    let d = tempfile::tempdir().unwrap();
    for (role, matrix, line) in [
        ("matrix.product", "  product:\n    gain: [1.0, 3.0]\n", "line 9, column 5"),
        ("matrix.zip", "  zip:\n    gain: [1.0, 3.0]\n", "line 9, column 5"),
        ("matrix.cases 'strong'", "  cases:\n    - name: strong\n      set: {gain: 3.0}\n", "line 10, column 13"),
    ] {
        let body =
            format!("fmu: {{fmu}}\nstop_time: 0.5\nstep: 0.1\nparameters:\n  k: 2.0\n  gain: 9.0\nmatrix:\n{matrix}");
        let s = scenario(d.path(), "mixed", &body);
        let (code, err) = run_bad(d.path(), &s);
        assert_eq!(code, 2, "{role}: {err}");
        assert!(
            err.contains("'gain' is set twice: in parameters (line 6, column 3) and in ")
                && err.contains(role)
                && err.contains(line),
            "{role}: {err}"
        );
        assert!(!err.contains("'k'"), "{role}: k is set once: {err}");
    }
}

#[test]
fn plan_prints_the_constants_once_and_each_case_with_what_varies() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(
        d.path(),
        "mixed",
        "fmu: {fmu}\nstop_time: 1\nstep: 0.1\nparameters:\n  gain: 4.0\nmatrix:\n  product:\n    k: [1, 2]\n",
    );
    let o = runner(&["plan", s.to_str().unwrap()]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.contains(&"# in every case: gain=4.0"), "{text}");
    let cases: Vec<&str> = lines.iter().copied().filter(|l| l.starts_with('c')).collect();
    assert_eq!(cases.len(), 2, "{text}");
    assert!(cases[0].ends_with("  k=1.0") && cases[1].ends_with("  k=2.0"), "{text}");
    assert!(cases.iter().all(|l| !l.contains("gain")), "the constant is not repeated: {text}");
}
