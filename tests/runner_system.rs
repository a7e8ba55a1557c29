//! The glider and the Ocean FMU as a system through the runner. Needs target/fmu/Glider.fmu and
//! target/fmu/Ocean.fmu (scripts/test.d/10-pack-fmu.sh packs both).
//! - The plant driven by the ocean (Gauss-Seidel, the plant first) flies bit for bit the mission
//!   of the plant alone with the same tide set by an event at every communication point: the
//!   ocean's current at the step's start is what the plant holds over the step either way.
//! - scenarios/system-tide.yaml passes every case and each one is physical: the glider dives to
//!   its target, keeps its pitch inside ±60°, and a tide along the track lengthens the cycle's
//!   range, one against it shortens it, compared at the same wing case.
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, CaseStatus, Quiet, RunOptions};

fn packed(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu").join(name);
    assert!(p.is_file(), "{} is missing: pack it with scripts/test.d/10-pack-fmu.sh", p.display());
    std::fs::canonicalize(p).unwrap()
}

fn plan(dir: &Path, name: &str, text: &str) -> Plan {
    let text = text
        .replace("../target/fmu/Glider.fmu", &packed("Glider.fmu").display().to_string())
        .replace("../target/fmu/Ocean.fmu", &packed("Ocean.fmu").display().to_string());
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    Plan::from_yaml_file(&p).unwrap_or_else(|e| panic!("{e}"))
}

fn run(plan: &Plan, out: &Path) -> fmu_runner::sim::BatchReport {
    let mut o = RunOptions::new(out);
    o.threads = 2;
    run_plan(plan, &o, &Quiet).unwrap()
}

#[test]
fn the_plant_in_the_ocean_fmu_flies_the_plant_alone_with_the_tide_as_an_input() {
    let d = tempfile::tempdir().unwrap();
    let (amplitude, period, phase, h, stop) = (0.3, 1800.0, 0.7, 10.0, 3000.0);
    let common = "stop_time: 3000.0\nstep: 10.0\n";
    let system = plan(
        d.path(),
        "system.yaml",
        &format!(
            "system:\n  algorithm: gauss-seidel\n  instances:\n    plant: {{ fmu: ../target/fmu/Glider.fmu }}\n    \
             ocean: {{ fmu: ../target/fmu/Ocean.fmu }}\n  connections:\n    - {{ from: plant.depth, to: ocean.depth }}\n    \
             - {{ from: ocean.current.x, to: plant.current.added_x }}\n{common}outputs: [plant.position.x, plant.depth]\n\
             parameters:\n  plant.vehicle.preset: 1\n  plant.autopilot.mode: 1\n  plant.autopilot.max_cycles: 1\n  \
             ocean.tide.amplitude_x: {amplitude:?}\n  ocean.tide.period: {period:?}\n  ocean.tide.phase: {phase:?}\n\
             metrics:\n  plant.cycle.range: [final]\n  plant.position.x: [final]\n"
        ),
    );
    // The tide at every communication point, by its definition (docs/systems.md), as events (an
    // input table would interpolate, v0 + (v1 - v0) * 1, which need not be v1 to the last bit).
    let n = (stop / h) as usize;
    let events: Vec<String> = (0..=n)
        .map(|k| {
            let t = k as f64 * h;
            format!(
                "  - {{ time: {t:?}, set: {{ current.added_x: {:?} }} }}",
                amplitude * (2.0 * PI * t / period + phase).cos()
            )
        })
        .collect();
    let single = plan(
        d.path(),
        "single.yaml",
        &format!(
            "fmu: ../target/fmu/Glider.fmu\n{common}outputs: [position.x, depth]\nparameters:\n  vehicle.preset: 1\n  \
             autopilot.mode: 1\n  autopilot.max_cycles: 1\n  current.added_x: {:?}\nevents:\n{}\nmetrics:\n  \
             cycle.range: [final]\n  position.x: [final]\n",
            amplitude * phase.cos(),
            events.join("\n")
        ),
    );
    let a = run(&system, &d.path().join("system"));
    let b = run(&single, &d.path().join("single"));
    let (a, b) = (&a.results[0], &b.results[0]);
    assert_eq!(a.status, CaseStatus::Passed, "{:?}", a.error);
    assert_eq!(b.status, CaseStatus::Passed, "{:?}", b.error);
    assert_eq!(a.end, "terminated by the FMU", "the plant ends the mission after its cycle");
    assert_eq!((a.final_time_s, a.steps), (b.final_time_s, b.steps));
    let range = a.metric("plant.cycle.range.final").unwrap();
    assert_eq!(range.to_bits(), b.metric("cycle.range.final").unwrap().to_bits(), "{range}");
    assert_eq!(a.metric("plant.position.x.final").unwrap().to_bits(), b.metric("position.x.final").unwrap().to_bits());
    assert!(range > 100.0, "one KMOU cycle covers ground: {range} m");
}

#[test]
fn the_system_study_passes_and_each_case_is_physical() {
    let d = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/system-tide.yaml")).unwrap();
    let plan = plan(d.path(), "system-tide.yaml", &text);
    assert_eq!(plan.cases.len(), 18);
    let report = run(&plan, &d.path().join("out"));
    let mut by: std::collections::BTreeMap<(String, String), f64> = Default::default();
    for r in &report.results {
        assert_eq!(r.status, CaseStatus::Passed, "{}: {:?}", r.id, r.error);
        let m = |k: &str| r.metric(k).unwrap_or_else(|| panic!("{}: no {k}", r.id));
        assert!(m("plant.depth.max") > 50.0, "{}: the glider dives ({} m)", r.id, m("plant.depth.max"));
        let pitch = m("plant.attitude.pitch.min").abs().max(m("plant.attitude.pitch.max").abs());
        assert!(pitch < 60f64.to_radians(), "{}: pitch reached {pitch} rad", r.id);
        assert!(m("plant.cycle.energy.final") > 0.0 && m("plant.cycle.time.final") > 0.0, "{}", r.id);
        let p = |n: &str| r.parameters.iter().find(|(k, _)| k == n).map(|(_, v)| v.clone()).unwrap();
        by.insert((p("plant.vehicle.wing_case"), p("ocean.tide.phase")), m("plant.cycle.range.final"));
        // The mean current the glider met has the tide's sign at the phase it starts in.
        let c = m("ocean.current.x.mean");
        match p("ocean.tide.phase").as_str() {
            "0.0" => assert!(c > 0.0, "{}: {c}", r.id),
            "3.141592653589793" => assert!(c < 0.0, "{}: {c}", r.id),
            _ => {}
        }
    }
    // A cycle is much shorter than the tide: flood (phase 0) carries the glider along the track,
    // ebb (phase pi) sets it back, at every wing case.
    for w in [1, 2, 5, 6, 7, 8] {
        let w = w.to_string();
        let flood = by[&(w.clone(), "0.0".to_string())];
        let ebb = by[&(w.clone(), "3.141592653589793".to_string())];
        assert!(flood > ebb + 100.0, "wing case {w}: range {flood} m at flood, {ebb} m at ebb");
    }
}
