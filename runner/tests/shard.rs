//! Shards of a study: every case in exactly one shard, in the library (studies of 1 to 50
//! cases over N = 1..7) and through the command line (each shard run alone into its own folder
//! writes exactly its cases' files and no summary.csv); every bad `--shard` is a clear error that
//! writes nothing.
mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Output};

use fmu_runner::scenario::Plan;
use fmu_runner::shard::Shard;
use fmu_runner::sim::executor::{selected_cases, shard_timing_name};

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

/// A study of `n` short cases of the `mixed` fixture (one product axis `k`).
fn study(dir: &Path, n: usize) -> std::path::PathBuf {
    let ks: Vec<String> = (1..=n).map(|k| format!("{k}.0")).collect();
    scenario(
        dir,
        "mixed",
        &format!("fmu: {{fmu}}\nstop_time: 0.2\nstep: 0.1\nmatrix:\n  product:\n    k: [{}]\n", ks.join(", ")),
    )
}

#[test]
fn every_case_is_in_exactly_one_shard_of_the_plan() {
    for n in 1..=50 {
        let d = tempfile::tempdir().unwrap();
        let plan = Plan::from_yaml_file(&study(d.path(), n)).unwrap();
        assert_eq!(plan.cases.len(), n);
        for count in 1..=7 {
            let mut owner = vec![None; n];
            for i in 0..count {
                let shard = Shard::new(i, count).unwrap();
                let mine = selected_cases(&plan, Some(shard), None);
                // In plan order, round robin: case k belongs to shard k mod N.
                assert!(
                    mine.windows(2).all(|w| w[0].index < w[1].index),
                    "{n} cases, shard {shard}: not in plan order"
                );
                for c in &mine {
                    assert_eq!(c.index % count, i, "{n} cases: case {} in shard {shard}", c.index);
                    assert!(
                        owner[c.index].replace(i).is_none(),
                        "{n} cases: case {} in two shards of {count}",
                        c.index
                    );
                }
                let len = mine.len();
                assert!(len == n / count || len == n / count + 1, "{n} cases, shard {shard}: {len} cases");
            }
            assert!(
                owner.iter().all(Option::is_some),
                "{n} cases over {count} shards: some case in no shard: {owner:?}"
            );
        }
        // `only` narrows a shard, never widens it.
        let sh = Shard::new(1, 3).unwrap();
        let picked: Vec<usize> =
            selected_cases(&plan, Some(sh), Some(&[0, 1, 2, 4, 7])).iter().map(|c| c.index).collect();
        assert_eq!(picked, [1, 4, 7].into_iter().filter(|&k| k < n).collect::<Vec<_>>());
    }
}

#[test]
fn each_shard_run_alone_writes_exactly_its_own_cases() {
    for n in [1, 5, 12] {
        let d = tempfile::tempdir().unwrap();
        let s = study(d.path(), n);
        let plan = Plan::from_yaml_file(&s).unwrap();
        for count in 1..=7 {
            let mut seen: Vec<usize> = Vec::new();
            for i in 0..count {
                let out = d.path().join(format!("out-{i}of{count}"));
                let o = runner(&[
                    "run",
                    s.to_str().unwrap(),
                    "--out",
                    out.to_str().unwrap(),
                    "--shard",
                    &format!("{i}/{count}"),
                    "-j",
                    "1",
                ]);
                assert_eq!(
                    o.status.code(),
                    Some(0),
                    "{n} cases, shard {i}/{count}: {}",
                    String::from_utf8_lossy(&o.stderr)
                );
                let f = files(&out);
                let ids: Vec<&str> =
                    plan.cases.iter().filter(|c| c.index % count == i).map(|c| c.id.as_str()).collect();
                let mut expected: Vec<String> =
                    vec!["plan.json".into(), shard_timing_name(Shard::new(i, count).unwrap())];
                for id in &ids {
                    expected.extend([format!("{id}.mcap"), format!("{id}.log"), format!("cases/{id}.json")]);
                }
                expected.sort();
                assert_eq!(f, expected, "{n} cases, shard {i}/{count}: other files than its own (no summary.csv)");
                let timing =
                    std::fs::read_to_string(out.join(shard_timing_name(Shard::new(i, count).unwrap()))).unwrap();
                let timed: Vec<&str> = timing.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
                assert_eq!(timed, ids, "timing rows of shard {i}/{count}");
                for c in &plan.cases {
                    if out.join(format!("{}.mcap", c.id)).exists() {
                        seen.push(c.index);
                    }
                }
            }
            seen.sort();
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "{n} cases over {count} shards run alone");
        }
    }
}

/// Runs `run` with `extra` arguments; asserts exit code 2, nothing written, and returns stderr.
fn refused(extra: &[&str], env: &[(&str, &str)]) -> String {
    let d = tempfile::tempdir().unwrap();
    let s = study(d.path(), 4);
    let out = d.path().join("out");
    let mut args = vec!["run", s.to_str().unwrap(), "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_fmu-runner"));
    cmd.args(&args);
    for v in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_MAX",
        "SLURM_ARRAY_TASK_STEP",
        "SLURM_CPUS_PER_TASK",
        "JOB_COMPLETION_INDEX",
        "AWS_BATCH_JOB_ARRAY_INDEX",
    ] {
        cmd.env_remove(v);
    }
    cmd.envs(env.iter().copied());
    let o = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
    assert!(!out.exists(), "{extra:?} left output behind: {:?}", files(&out));
    assert_eq!(files(d.path()), vec!["scenario.yaml"], "{extra:?}");
    err
}

#[test]
fn bad_shards_are_clear_errors_and_write_nothing() {
    let e = refused(&["--shard", "4/4"], &[]);
    assert!(
        e.contains(r#"invalid --shard "4/4""#)
            && e.contains("the index 4 is not below the count 4")
            && e.contains("allowed: i/N"),
        "{e}"
    );
    let e = refused(&["--shard", "0/0"], &[]);
    assert!(e.contains(r#"invalid --shard "0/0""#) && e.contains("the count N must be at least 1"), "{e}");
    let e = refused(&["--shard", "x/4"], &[]);
    assert!(e.contains(r#"invalid --shard "x/4""#) && e.contains(r#"the index i "x" is not a whole number"#), "{e}");
    let e = refused(&["--shard", "1/two"], &[]);
    assert!(e.contains(r#"invalid --shard "1/two""#) && e.contains("not a whole number"), "{e}");
    let e = refused(&["--shard=-1/4"], &[]);
    assert!(e.contains(r#"invalid --shard "-1/4""#), "{e}");
    let e = refused(&["--shard-count", "4"], &[]);
    assert!(e.contains("--shard-count 4 without --shard") && e.contains("allowed:"), "{e}");
    let e = refused(&["--shard", "auto"], &[]);
    assert!(e.contains("--shard auto: no scheduler array variable is set") && e.contains("SLURM_ARRAY_TASK_ID"), "{e}");
    let e = refused(&["--shard", "auto"], &[("JOB_COMPLETION_INDEX", "2")]);
    assert!(e.contains(r#"JOB_COMPLETION_INDEX="2""#) && e.contains("--shard-count"), "{e}");
    let e = refused(&["--shard", "auto", "--shard-count", "2"], &[("AWS_BATCH_JOB_ARRAY_INDEX", "2")]);
    assert!(e.contains("AWS_BATCH_JOB_ARRAY_INDEX") && e.contains('2'), "{e}");
}

#[test]
fn shard_auto_takes_its_cases_from_the_scheduler() {
    let d = tempfile::tempdir().unwrap();
    let s = study(d.path(), 7);
    let plan = Plan::from_yaml_file(&s).unwrap();
    let out = d.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_fmu-runner"))
        .args(["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--shard", "auto", "--shard-count", "3"])
        .env("JOB_COMPLETION_INDEX", "1")
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("AWS_BATCH_JOB_ARRAY_INDEX")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let mcaps: Vec<String> = files(&out).into_iter().filter(|f| f.ends_with(".mcap")).collect();
    let want: Vec<String> = [1, 4].iter().map(|&k| format!("{}.mcap", plan.cases[k].id)).collect();
    assert_eq!(mcaps, want);
    assert!(out.join("timing-1of3.csv").is_file() && !out.join("summary.csv").exists());
}
