//! `fmu-runner merge`: the merged summary.csv of N shards is byte for byte a
//! single-machine run's; a folder with missing cases is listed by id and gets no summary; a
//! rerun of one shard fills exactly its gaps; a changed YAML or another study's folder is a clear
//! error that writes nothing; plan.json is the same whole file from every shard.
mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use fmu_runner::scenario::Plan;
use fmu_runner::sim::StudyId;

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

fn code_err(o: &Output) -> (i32, String) {
    (o.status.code().unwrap(), String::from_utf8_lossy(&o.stderr).into_owned())
}

fn run(s: &Path, out: &Path, extra: &[&str]) -> (i32, String) {
    let mut a = vec!["run", s.to_str().unwrap(), "--out", out.to_str().unwrap()];
    a.extend_from_slice(extra);
    code_err(&runner(&a))
}

fn merge(s: &Path, out: &Path) -> (i32, String) {
    code_err(&runner(&["merge", s.to_str().unwrap(), "--out", out.to_str().unwrap()]))
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    files(dir)
        .into_iter()
        .map(|f| {
            let b = std::fs::read(dir.join(&f)).unwrap();
            (f, b)
        })
        .collect()
}

/// 12 cases of the mixed fixture, the metrics of every kind.
const STUDY: &str = "fmu: {fmu}\nstop_time: 0.5\nstep: 0.01\nparameters:\n  label: m\n\
    matrix:\n  product:\n    k: [0.5, 1.0, 2.0]\n    x0: [0.0, 1.0]\n  zip:\n    gain: [1.0, 2.0]\n    offset: [0, 7]\n\
    metrics:\n  y: [final, min, max, mean, integral]\n  count: [final]\n";

/// 6 cases of the failer fixture, 2 of which fail (an FMI error and a NaN output).
const FAILING: &str = "fmu: {fmu}\nstop_time: 1.0\nstep: 0.1\nmatrix:\n  product:\n    fail_time: [0.3, 5.0, 7.0]\n    nan_time: [9.0, 0.5]\n\
    metrics:\n  y: [mean]\n";

fn shards_then_merge(s: &Path, out: &Path, count: usize) -> (i32, String) {
    for i in 0..count {
        let (code, err) = run(s, out, &["--shard", &format!("{i}/{count}"), "-j", "2"]);
        assert!(code == 0 || code == 1, "shard {i}/{count}: {err}");
        assert!(!out.join("summary.csv").exists(), "shard {i}/{count} wrote summary.csv");
    }
    merge(s, out)
}

#[test]
fn merged_summary_is_the_single_machine_summary_byte_for_byte() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let (code, err) = run(&s, &d.path().join("single"), &["-j", "1"]);
    assert_eq!(code, 0, "{err}");
    let single = std::fs::read(d.path().join("single/summary.csv")).unwrap();
    assert_eq!(String::from_utf8_lossy(&single).lines().count(), 13);
    for count in [1, 3, 5, 12, 13] {
        let out = d.path().join(format!("sharded-{count}"));
        let (code, err) = shards_then_merge(&s, &out, count);
        assert_eq!(code, 0, "{count} shards: {err}");
        assert!(err.contains("12 of 12 case(s) present, 0 failed"), "{err}");
        assert_eq!(
            std::fs::read(out.join("summary.csv")).unwrap(),
            single,
            "merge of {count} shards differs from one run"
        );
        let timing = std::fs::read_to_string(out.join("timing.csv")).unwrap();
        assert_eq!(timing.lines().count(), 13, "{timing}");
        // The case files and plan.json too; only the timing tables differ.
        let (a, b) = (snapshot(&d.path().join("single")), snapshot(&out));
        for (f, bytes) in &a {
            if f.ends_with(".mcap") || f.ends_with(".log") || f == "plan.json" || f == "summary.csv" {
                assert_eq!(Some(bytes), b.get(f), "{f} differs after {count} shards");
            }
        }
        // Merging twice gives the same again.
        let (code, _) = merge(&s, &out);
        assert_eq!(code, 0);
        assert_eq!(std::fs::read(out.join("summary.csv")).unwrap(), single);
    }
}

#[test]
fn failed_cases_are_rows_and_listed_by_id() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "failer", FAILING);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let (code, err) = run(&s, &d.path().join("single"), &[]);
    assert_eq!(code, 1, "{err}");
    let single = std::fs::read(d.path().join("single/summary.csv")).unwrap();
    let out = d.path().join("sharded");
    let (code, err) = shards_then_merge(&s, &out, 4);
    assert_eq!(code, 1, "{err}");
    assert_eq!(std::fs::read(out.join("summary.csv")).unwrap(), single, "failed rows merge like one run");
    // fail_time 0.3 fails both of its cases; nan_time 0.5 the other two's second ones.
    let failed: Vec<&str> =
        err.lines().filter_map(|l| l.strip_prefix("failed: ")).map(|l| l.split(':').next().unwrap()).collect();
    let want: Vec<&str> = [0, 1, 3, 5].iter().map(|&k| plan.cases[k].id.as_str()).collect();
    assert_eq!(failed, want, "{err}");
    assert!(err.contains("failing on purpose at t=0.3") && err.contains("output 'z' is NaN at t = 0.5"), "{err}");
    assert!(err.contains("6 of 6 case(s) present, 4 failed"), "{err}");
}

#[test]
fn missing_cases_are_listed_nothing_is_written_and_a_shard_rerun_fills_the_gaps() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let (code, err) = run(&s, &d.path().join("single"), &[]);
    assert_eq!(code, 0, "{err}");
    let single = std::fs::read(d.path().join("single/summary.csv")).unwrap();
    let out = d.path().join("out");
    for i in [0, 2] {
        assert_eq!(run(&s, &out, &["--shard", &format!("{i}/3")]).0, 0);
    }
    let before = snapshot(&out);
    let (code, err) = merge(&s, &out);
    assert_eq!(code, 1, "{err}");
    let missing: Vec<&str> = err.lines().filter_map(|l| l.strip_prefix("missing: ")).collect();
    let want: Vec<&str> = plan.cases.iter().filter(|c| c.index % 3 == 1).map(|c| c.id.as_str()).collect();
    assert_eq!(missing, want, "{err}");
    assert!(err.contains("4 of 12 case(s) missing") && err.contains("no summary.csv written"), "{err}");
    assert_eq!(snapshot(&out), before, "a merge of an incomplete folder changed it");

    // Shard 1 runs, then loses one case (killed before its record was renamed): merge names it.
    assert_eq!(run(&s, &out, &["--shard", "1/3"]).0, 0);
    let lost = &plan.cases[7];
    std::fs::remove_file(out.join("cases").join(format!("{}.json", lost.id))).unwrap();
    let (code, err) = merge(&s, &out);
    assert_eq!(code, 1);
    assert_eq!(
        err.lines().filter_map(|l| l.strip_prefix("missing: ")).collect::<Vec<_>>(),
        vec![lost.id.as_str()],
        "{err}"
    );
    assert!(!out.join("summary.csv").exists());
    // A passed record whose MCAP is gone is missing too.
    let gone = &plan.cases[4];
    std::fs::remove_file(out.join(format!("{}.mcap", gone.id))).unwrap();
    let (_, err) = merge(&s, &out);
    assert_eq!(
        err.lines().filter_map(|l| l.strip_prefix("missing: ")).collect::<Vec<_>>(),
        vec![gone.id.as_str(), lost.id.as_str()],
        "{err}"
    );
    // What a killed shard leaves under temporary names: its rerun removes its own cases' only.
    let stale = [
        format!("{}.mcap.tmp-99999", lost.id),
        format!("{}.log.tmp-99999", lost.id),
        format!("cases/{}.json.tmp-host-1", lost.id),
    ];
    let others = format!("{}.mcap.tmp-99999", plan.cases[0].id);
    for f in stale.iter().chain([&others]) {
        std::fs::write(out.join(f), b"partial").unwrap();
    }
    let (code, _) = merge(&s, &out);
    assert_eq!(code, 1, "temporaries are no case files");
    // Rerunning shard 1 runs exactly those two again.
    let (code, err) = run(&s, &out, &["--shard", "1/3", "-j", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("2 of 4 case(s) already complete"), "{err}");
    for f in &stale {
        assert!(!out.join(f).exists(), "{f} left after the rerun");
    }
    assert!(out.join(&others).exists(), "a rerun of shard 1 removed shard 0's temporary");
    std::fs::remove_file(out.join(&others)).unwrap();
    let (code, err) = merge(&s, &out);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(out.join("summary.csv")).unwrap(), single);
}

#[test]
fn a_changed_yaml_is_refused_and_nothing_is_written() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let out = d.path().join("out");
    assert_eq!(run(&s, &out, &["--shard", "0/2"]).0, 0);
    let before = snapshot(&out);
    // The same study with one value changed.
    let text = std::fs::read_to_string(&s).unwrap().replace("k: [0.5, 1.0, 2.0]", "k: [0.5, 1.0, 3.0]");
    std::fs::write(&s, text).unwrap();
    for args in [vec!["--shard", "1/2"], vec!["--shard", "0/2"], vec![]] {
        let (code, err) = run(&s, &out, &args);
        assert_eq!(code, 4, "{args:?}: {err}");
        assert!(
            err.contains("holds another study")
                && err.contains("the scenario file differs")
                && err.contains("use another --out folder"),
            "{err}"
        );
        assert!(err.contains("case 8 is c0008-") && err.contains(&out.display().to_string()), "{err}");
        assert_eq!(snapshot(&out), before, "{args:?}: the refused run changed the folder");
    }
    let (code, err) = merge(&s, &out);
    assert_eq!(code, 4, "{err}");
    assert!(err.contains("holds another study"), "{err}");
    assert_eq!(snapshot(&out), before);
    // --no-resume on a whole run takes the folder over for the new plan (not for a shard).
    let (code, err) = run(&s, &out, &["--no-resume", "--shard", "1/2"]);
    assert_eq!(code, 4, "{err}");
    assert_eq!(snapshot(&out), before);
    let (code, err) = run(&s, &out, &["--no-resume"]);
    assert_eq!(code, 0, "{err}");
    let plan = Plan::from_yaml_file(&s).unwrap();
    assert_eq!(std::fs::read(out.join("plan.json")).unwrap(), StudyId::of(&plan).to_bytes());
    assert_eq!(merge(&s, &out).0, 0);
}

#[test]
fn a_folder_of_another_study_is_refused_and_nothing_is_written() {
    let d = tempfile::tempdir().unwrap();
    let a = scenario(d.path(), "mixed", STUDY);
    let out = d.path().join("out");
    assert_eq!(run(&a, &out, &[]).0, 0);
    let b_dir = d.path().join("b");
    std::fs::create_dir(&b_dir).unwrap();
    let b = scenario(&b_dir, "failer", FAILING);
    // With plan.json: another study.
    let before = snapshot(&out);
    let (code, err) = run(&b, &out, &["--shard", "0/2"]);
    assert_eq!(code, 4, "{err}");
    assert!(err.contains("holds another study") && err.contains("the FMU differs"), "{err}");
    assert_eq!(snapshot(&out), before);
    // Without plan.json (an older runner's folder, or one copied by hand): its files name it.
    std::fs::remove_file(out.join("plan.json")).unwrap();
    let before = snapshot(&out);
    let (code, err) = run(&b, &out, &[]);
    assert_eq!(code, 4, "{err}");
    assert!(
        err.contains("holds files of another study and no plan.json")
            && err.contains("cases/c0000-")
            && err.contains("and 20 more"),
        "{err}"
    );
    assert_eq!(snapshot(&out), before);
    let (code, err) = merge(&b, &out);
    assert_eq!(code, 4, "{err}");
    assert_eq!(snapshot(&out), before);
    // The study's own folder without plan.json is adopted (every record is this plan's).
    let (code, err) = run(&a, &out, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("12 of 12 case(s) already complete"), "{err}");
    assert!(out.join("plan.json").is_file());
    // A plan.json that is not one: named, nothing written.
    std::fs::write(out.join("plan.json"), b"{\"study\": 1}\n").unwrap();
    let before = snapshot(&out);
    let (code, err) = run(&a, &out, &["--shard", "0/2"]);
    assert_eq!(code, 4, "{err}");
    assert!(err.contains("plan.json is not a plan.json of fmu-runner"), "{err}");
    assert_eq!(snapshot(&out), before);
}

#[test]
fn merge_needs_a_study_folder() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let none = d.path().join("none");
    let (code, err) = merge(&s, &none);
    assert_eq!(code, 4, "{err}");
    assert!(err.contains("nothing to merge") && err.contains("does not exist"), "{err}");
    assert!(!none.exists());
    std::fs::create_dir(&none).unwrap();
    let (code, err) = merge(&s, &none);
    assert_eq!(code, 4, "{err}");
    assert!(err.contains("nothing to merge") && err.contains("no plan.json"), "{err}");
    assert_eq!(files(&none), Vec::<String>::new());
    // A bad scenario is the scenario's error (exit 2), as for run.
    let bad = d.path().join("bad.yaml");
    std::fs::write(&bad, "fmu: x.fmu\nstpe: 1\n").unwrap();
    let (code, err) = merge(&bad, &none);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("stpe"), "{err}");
}

#[test]
fn shards_started_together_write_one_whole_plan_json() {
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out: PathBuf = d.path().join("out");
    let children: Vec<_> = (0..6)
        .map(|i| {
            Command::new(env!("CARGO_BIN_EXE_fmu-runner"))
                .args([
                    "run",
                    s.to_str().unwrap(),
                    "--out",
                    out.to_str().unwrap(),
                    "--shard",
                    &format!("{i}/6"),
                    "-j",
                    "1",
                ])
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(std::fs::read(out.join("plan.json")).unwrap(), StudyId::of(&plan).to_bytes());
    let f = files(&out);
    assert!(f.iter().all(|x| !x.contains(".tmp-")), "{f:?}");
    assert_eq!(f.iter().filter(|x| x.starts_with("timing-")).count(), 6);
    assert_eq!(merge(&s, &out).0, 0);
}

#[test]
fn a_shard_rerun_leaves_the_temporaries_of_a_live_run_of_its_cases_alone() {
    use std::os::unix::io::AsRawFd;
    let d = tempfile::tempdir().unwrap();
    let s = scenario(d.path(), "mixed", STUDY);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let (code, err) = shards_then_merge(&s, &out, 3);
    assert_eq!(code, 0, "{err}");
    let lost = &plan.cases[4];
    std::fs::remove_file(out.join("cases").join(format!("{}.json", lost.id))).unwrap();
    // The same shard still running on node b (its owner lock held) and a dead run from node c.
    let lock = std::fs::File::create(out.join(".owner-nodeb-42.lock")).unwrap();
    assert_eq!(unsafe { libc::flock(lock.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) }, 0);
    std::fs::File::create(out.join(".owner-nodec-7.lock")).unwrap();
    let live = format!("{}.mcap.tmp-nodeb-42", lost.id);
    let dead = format!("{}.mcap.tmp-nodec-7", lost.id);
    for f in [&live, &dead] {
        std::fs::write(out.join(f), b"partial").unwrap();
    }
    let (code, err) = run(&s, &out, &["--shard", "1/3", "-j", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.join(&live).exists(), "the rerun removed a live run's temporary");
    assert!(out.join(".owner-nodeb-42.lock").exists(), "the rerun removed a live run's lock file");
    assert!(!out.join(&dead).exists() && !out.join(".owner-nodec-7.lock").exists(), "a dead run's files stayed");
    let f = files(&out);
    assert!(!f.iter().any(|x| x.contains(".owner-") && !x.contains("nodeb-42")), "{f:?}");
    // Once the live run is gone, the next rerun of that case clears its files too.
    drop(lock);
    std::fs::remove_file(out.join("cases").join(format!("{}.json", lost.id))).unwrap();
    let (code, err) = run(&s, &out, &["--shard", "1/3", "-j", "1"]);
    assert_eq!(code, 0, "{err}");
    let f = files(&out);
    assert!(f.iter().all(|x| !x.contains(".tmp-") && !x.contains(".owner-")), "{f:?}");
    let (code, err) = merge(&s, &out);
    assert_eq!(code, 0, "{err}");
}
