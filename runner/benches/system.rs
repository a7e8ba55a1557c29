//! System benchmark (bench binary): `cargo bench -p fmu-runner --bench system [-- --repeat N]`.
//! Needs the fixture FMUs (built here from tests/fixtures) and target/fmu/{Glider,Ocean,Autopilot}.fmu
//! (scripts/test.d/10-pack-fmu.sh). Every figure is CPU time per
//! communication step of one case run through the runner's execution with no recorder (logging
//! off), the best of N alternating repeats, so the figures of one table were measured side by side:
//! 1. the master's overhead: two `gain` fixtures as a system with 0 connections against the same
//!    two with 3 (Real, Integer, Boolean), and a one-instance system against the FMU alone: the
//!    cost of the master per step and per connection;
//! 2. the glider: the plant alone with its built-in current against the plant driven by the Ocean
//!    FMU (two connections in, one out), on one KMOU CGSM cycle at 1 s and at 10 s steps;
//! 3. the three-FMU system of scenarios/system-tide.yaml (the plant in guided mode, the Autopilot
//!    and the Ocean FMU, 15 connections, Jacobi) against the plant alone with its built-in
//!    autopilot, on the same cycle at 1 s and 0.5 s (a step count of its own: the sampled
//!    autopilot's cycle is a few steps longer).
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{execute, CaseStatus, NoRecorder};

mod common;
use common::cpu_s;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Writes `text` as a scenario in `dir` and plans it.
fn plan(dir: &Path, name: &str, text: &str) -> Plan {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    Plan::from_yaml_file(&p).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// CPU seconds per communication step of the plan's first case (no recorder) and the steps.
fn per_step(plan: &Plan) -> (f64, u64) {
    let lib = plan.model.load().unwrap();
    let never = AtomicBool::new(false);
    let c0 = cpu_s();
    let run = execute(plan, &lib, &plan.cases[0], &mut NoRecorder, &never);
    let dc = cpu_s() - c0;
    assert_eq!(run.result.status, CaseStatus::Passed, "{:?}", run.result.error);
    (dc / run.result.steps as f64, run.result.steps)
}

/// The best per-step time of each plan over `repeat` alternating rounds.
fn side_by_side(plans: &[&Plan], repeat: usize) -> Vec<(f64, u64)> {
    let mut best = vec![(f64::INFINITY, 0); plans.len()];
    for _ in 0..repeat {
        for (b, p) in best.iter_mut().zip(plans) {
            let (t, n) = per_step(p);
            if t < b.0 {
                *b = (t, n);
            }
        }
    }
    best
}

/// The glider alone flying one KMOU CGSM cycle with its built-in autopilot in a uniform 0.1 m/s
/// current, over the grid `mission` (the stop time and step lines).
fn glider_alone(glider: &str, mission: &str) -> String {
    format!(
        "fmu: '{glider}'\n{mission}parameters:\n  vehicle.preset: 1\n  autopilot.mode: 1\n  autopilot.max_cycles: 1\n  \
         current.kind: 1\n  current.uniform_x: 0.1\n"
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeat = args
        .iter()
        .position(|a| a == "--repeat")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let dir = tempfile::tempdir().unwrap();
    let fixtures = dir.path().join("fixtures");
    let st = std::process::Command::new("python3")
        .arg(root().join("tests/fixtures/build.py"))
        .arg(&fixtures)
        .status()
        .unwrap();
    assert!(st.success(), "building the fixture FMUs failed");
    let gain = fixtures.join("gain.fmu").display().to_string();

    // 1. The master's overhead on cheap FMUs (100,000 steps).
    let grid = "stop_time: 1000.0\nstep: 0.01\noutputs: [g1.y, g2.y]\n";
    let two = |connections: &str| {
        format!("system:\n  instances:\n    g1: {{ fmu: '{gain}' }}\n    g2: {{ fmu: '{gain}' }}\n  connections:{connections}\n{grid}")
    };
    let none = plan(dir.path(), "none.yaml", &two(" []"));
    let three = plan(
        dir.path(),
        "three.yaml",
        &two("\n    - { from: g1.y, to: g2.u }\n    - { from: g1.n_plus_one, to: g2.n }\n    - { from: g1.not_b, to: g2.b }"),
    );
    let alone =
        plan(dir.path(), "alone.yaml", &format!("fmu: '{gain}'\nstop_time: 1000.0\nstep: 0.01\noutputs: [y]\n"));
    let one = plan(
        dir.path(),
        "one.yaml",
        &format!("system:\n  instances:\n    g: {{ fmu: '{gain}' }}\nstop_time: 1000.0\nstep: 0.01\noutputs: [g.y]\n"),
    );
    let r = side_by_side(&[&alone, &one, &none, &three], repeat);
    let us = |x: f64| x * 1e6;
    println!("## The master on the gain fixture ({} steps, CPU per step, best of {repeat})", r[0].1);
    println!("| run | per step | against |");
    println!("|---|---|---|");
    println!("| one gain FMU alone | {:.3} µs | |", us(r[0].0));
    println!(
        "| the same as a one-instance system | {:.3} µs | +{:.3} µs: the master's own cost a step |",
        us(r[1].0),
        us(r[1].0 - r[0].0)
    );
    println!("| two gains, 0 connections | {:.3} µs | |", us(r[2].0));
    println!(
        "| two gains, 3 connections (Real, Integer, Boolean) | {:.3} µs | +{:.3} µs: {:.3} µs a connection |",
        us(r[3].0),
        us(r[3].0 - r[2].0),
        us(r[3].0 - r[2].0) / 3.0
    );

    // 2. The glider alone against the glider in the Ocean FMU.
    let glider = root().join("target/fmu/Glider.fmu");
    let ocean = root().join("target/fmu/Ocean.fmu");
    assert!(
        glider.is_file() && ocean.is_file(),
        "pack target/fmu/Glider.fmu and Ocean.fmu first (scripts/test.d/10-pack-fmu.sh)"
    );
    let (glider, ocean) = (glider.display().to_string(), ocean.display().to_string());
    println!();
    println!("## The glider alone and in the Ocean FMU (one KMOU CGSM cycle, CPU per step, best of {repeat})");
    println!("| step | glider alone (uniform current) | glider + Ocean (Gauss-Seidel, 3 connections) | ratio |");
    println!("|---|---|---|---|");
    for h in [1.0, 10.0] {
        let mission = format!("stop_time: 3000.0\nstep: {h:?}\n");
        let single = plan(dir.path(), "single.yaml", &glider_alone(&glider, &mission));
        let system = plan(
            dir.path(),
            "system.yaml",
            &format!(
                "system:\n  algorithm: gauss-seidel\n  instances:\n    plant: {{ fmu: '{glider}' }}\n    ocean: {{ fmu: '{ocean}' }}\n  \
                 connections:\n    - {{ from: plant.depth, to: ocean.depth }}\n    - {{ from: ocean.current.x, to: plant.current.added_x }}\n    \
                 - {{ from: ocean.current.z, to: plant.current.added_z }}\n{mission}parameters:\n  plant.vehicle.preset: 1\n  \
                 plant.autopilot.mode: 1\n  plant.autopilot.max_cycles: 1\n  ocean.current.mean_x: 0.1\n"
            ),
        );
        let r = side_by_side(&[&single, &system], repeat);
        assert_eq!(r[0].1, r[1].1, "the same mission, the same steps");
        println!(
            "| {h} s ({} steps) | {:.2} µs | {:.2} µs | {:.3}× |",
            r[0].1,
            us(r[0].0),
            us(r[1].0),
            r[1].0 / r[0].0
        );
    }

    // 3. The glider alone against plant + autopilot + ocean.
    let autopilot = root().join("target/fmu/Autopilot.fmu");
    assert!(autopilot.is_file(), "pack target/fmu/Autopilot.fmu first (scripts/test.d/10-pack-fmu.sh)");
    let study = std::fs::read_to_string(root().join("scenarios/system-tide.yaml")).expect("the system study");
    let system_block = study[study.find("system:").expect("a system")..study.find("stop_time:").expect("a stop time")]
        .replace("../target/fmu/Glider.fmu", &format!("'{glider}'"))
        .replace("../target/fmu/Ocean.fmu", &format!("'{ocean}'"))
        .replace("../target/fmu/Autopilot.fmu", &format!("'{}'", autopilot.display()));
    println!();
    println!(
        "## The glider alone and as plant + Autopilot + Ocean (one KMOU CGSM cycle, CPU per step, best of {repeat})"
    );
    println!(
        "| step | glider alone (built-in autopilot) | plant + Autopilot + Ocean (Jacobi, 15 connections) | ratio |"
    );
    println!("|---|---|---|---|");
    for h in [1.0, 0.5] {
        let mission = format!("stop_time: 3000.0\nstep: {h:?}\n");
        let single = plan(dir.path(), "single.yaml", &glider_alone(&glider, &mission));
        let system = plan(
            dir.path(),
            "system.yaml",
            &format!(
                "{system_block}{mission}parameters:\n  plant.vehicle.preset: 1\n  plant.autopilot.mode: 4\n  \
                 autopilot.vehicle.preset: 1\n  autopilot.autopilot.mode: 1\n  autopilot.autopilot.max_cycles: 1\n  \
                 ocean.current.mean_x: 0.1\n"
            ),
        );
        let r = side_by_side(&[&single, &system], repeat);
        println!(
            "| {h} s ({} and {} steps) | {:.2} µs | {:.2} µs | {:.3}× |",
            r[0].1,
            r[1].1,
            us(r[0].0),
            us(r[1].0),
            r[1].0 / r[0].0
        );
    }
}
