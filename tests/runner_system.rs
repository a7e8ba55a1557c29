//! The glider, the Autopilot and the Ocean FMU as systems through the runner. Needs
//! target/fmu/{Glider,Autopilot,Ocean}.fmu packed from the current source
//! (scripts/test.d/10-pack-fmu.sh packs them; a stale one is refused, tests/packed).
//! - The plant driven by the ocean (Gauss-Seidel, the plant first) flies bit for bit the mission
//!   of the plant alone with the same tide set by an event at every communication point: the
//!   ocean's current at the step's start is what the plant holds over the step either way.
//! - The plant in guided mode flown by the Autopilot FMU, in the current of the Ocean FMU, flies
//!   the built-in autopilot's mission within the bounds that follow from the exchange's delay
//!   (each switch acts one to two steps late under Jacobi), and the differences halve with the
//!   step: they are the sampling's, not another model's.
//! - scenarios/system-tide.yaml (the three FMUs) passes every case and each one is physical: the
//!   glider dives to its target, keeps its pitch inside ±60°, and a tide along the track
//!   lengthens the cycle's range, one against it shortens it, compared at the same wing case.
mod packed;
use packed::packed;
use std::f64::consts::PI;
use std::path::Path;

use fmu_runner::scenario::Plan;
use fmu_runner::sim::{run_plan, CaseStatus, Quiet, RunOptions};

fn plan(dir: &Path, name: &str, text: &str) -> Plan {
    let text = text
        .replace("../target/fmu/Glider.fmu", &packed("Glider.fmu").display().to_string())
        .replace("../target/fmu/Ocean.fmu", &packed("Ocean.fmu").display().to_string())
        .replace("../target/fmu/Autopilot.fmu", &packed("Autopilot.fmu").display().to_string());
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
        assert_eq!(r.end, "terminated by the FMU", "{}: the autopilot ends the mission after its cycle", r.id);
        // KMOU dives to 200 m and starts the climb ballast 50 m above it
        let depth = m("plant.depth.max");
        assert!((150.0..205.0).contains(&depth), "{}: the glider dives to its target ({depth} m)", r.id);
        let pitch = m("plant.attitude.pitch.min").abs().max(m("plant.attitude.pitch.max").abs());
        assert!(pitch < 60f64.to_radians(), "{}: pitch reached {pitch} rad", r.id);
        assert!(m("plant.flow.speed.max") < 2.0, "{}: speed {} m/s", r.id, m("plant.flow.speed.max"));
        assert!(m("autopilot.cycle.energy.final") > 0.0, "{}", r.id);
        assert!((600.0..2000.0).contains(&m("autopilot.cycle.time.final")), "{}", r.id);
        let p = |n: &str| r.parameters.iter().find(|(k, _)| k == n).map(|(_, v)| v.clone()).unwrap();
        assert_eq!(p("plant.vehicle.wing_case"), p("autopilot.vehicle.wing_case"));
        by.insert((p("plant.vehicle.wing_case"), p("ocean.tide.phase")), m("autopilot.cycle.range.final"));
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

/// The plant in guided mode, the Autopilot FMU and the Ocean FMU (a uniform current), Jacobi at
/// step `h` (the connections of scenarios/system-tide.yaml), the KMOU mission `mission` set on
/// the autopilot.
fn guided_system(h: f64, current_m_s: f64, mission: &[(&str, &str)]) -> String {
    let study =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/system-tide.yaml")).unwrap();
    let system = &study[study.find("system:").unwrap()..study.find("stop_time:").unwrap()];
    let mission: String = mission.iter().map(|(k, v)| format!("  autopilot.{k}: {v}\n")).collect();
    format!(
        "{system}stop_time: 8000.0\nstep: {h:?}\noutputs: [plant.depth]\nparameters:\n  plant.vehicle.preset: 1\n  \
         plant.autopilot.mode: 4\n  autopilot.vehicle.preset: 1\n{mission}  ocean.current.mean_x: {current_m_s:?}\n\
         metrics:\n  autopilot.cycle.range: [final]\n  autopilot.cycle.energy: [final]\n  autopilot.cycle.time: [final]\n  \
         autopilot.cycle.count: [final]\n  autopilot.cycle.kind: [final]\n  plant.depth: [max]\n  \
         plant.attitude.pitch: [min, max]\n  autopilot.phase: [max]\n"
    )
}

/// The Glider FMU alone flying the KMOU mission `mission` with its built-in autopilot in a
/// uniform current from its own profile, at 1 s.
fn built_in(current_m_s: f64, mission: &[(&str, &str)]) -> String {
    let mission: String = mission.iter().map(|(k, v)| format!("  {k}: {v}\n")).collect();
    format!(
        "fmu: ../target/fmu/Glider.fmu\nstop_time: 8000.0\nstep: 1.0\noutputs: [depth]\nparameters:\n  \
         vehicle.preset: 1\n{mission}  current.kind: 1\n  current.uniform_x: {current_m_s:?}\nmetrics:\n  \
         cycle.range: [final]\n  cycle.energy: [final]\n  cycle.time: [final]\n  cycle.count: [final]\n  \
         cycle.kind: [final]\n  depth: [max]\n  velocity.vertical: [min, max]\n  velocity.horizontal: [max]\n  \
         energy.hotel: [final]\n  energy.pump: [final]\n  attitude.pitch: [min, max]\n"
    )
}

#[test]
fn the_autopilot_fmu_flies_the_built_in_mission_within_the_delay_of_the_exchange() {
    let d = tempfile::tempdir().unwrap();
    let c = 0.1;
    let cgsm = [("autopilot.mode", "1"), ("autopilot.max_cycles", "2")];
    let single = plan(d.path(), "single.yaml", &built_in(c, &cgsm));
    let b = run(&single, &d.path().join("single"));
    let b = &b.results[0];
    assert_eq!(b.status, CaseStatus::Passed, "{:?}", b.error);
    let bm = |k: &str| b.metric(k).unwrap_or_else(|| panic!("built-in: no {k}"));
    let (range, energy, time, depth) =
        (bm("cycle.range.final"), bm("cycle.energy.final"), bm("cycle.time.final"), bm("depth.max"));
    // the built-in run the bounds are taken from: KMOU's mission to 200 m, pumping from 150 m
    let (w_dive, w_climb) = (bm("velocity.vertical.max"), -bm("velocity.vertical.min"));
    let u_max = bm("velocity.horizontal.max");
    let hotel_w = bm("energy.hotel.final") / b.final_time_s;
    let pump_start_m = 150.0;
    assert!(w_dive > 0.1 && w_climb > 0.1 && u_max > 0.1, "{w_dive} {w_climb} {u_max}");

    let mut differences = vec![];
    for h in [1.0, 0.5] {
        let p = plan(d.path(), &format!("system-{h}.yaml"), &guided_system(h, c, &cgsm));
        let a = run(&p, &d.path().join(format!("system-{h}")));
        let a = &a.results[0];
        assert_eq!(a.status, CaseStatus::Passed, "h = {h}: {:?}", a.error);
        assert_eq!(a.end, "terminated by the FMU", "h = {h}: the autopilot ends the mission");
        let am = |k: &str| a.metric(k).unwrap_or_else(|| panic!("system: no {k}"));
        // The envelope of the flight: to the target depth and back at the mission's pitches.
        assert!(am("plant.attitude.pitch.min") > bm("attitude.pitch.min") - 0.02, "h = {h}");
        assert!(am("plant.attitude.pitch.max") < bm("attitude.pitch.max") + 0.02, "h = {h}");
        assert_eq!(am("autopilot.phase.max"), 6.0, "h = {h}: the mission ends finished");
        let diff = [
            am("autopilot.cycle.time.final") - time,
            am("autopilot.cycle.range.final") - range,
            am("autopilot.cycle.energy.final") - energy,
            am("plant.depth.max") - depth,
            a.final_time_s - b.final_time_s,
        ];
        // Under Jacobi a switch acts between one and two steps after the built-in autopilot's
        // located one: delay < 2h. The second cycle (the one compared) starts at the first
        // surfacing, where the hold comes late: the glider goes on up for the delay and dives
        // back through that height. Two switches at the surface (the communication's end, the
        // release) lengthen the cycle by their delay; two at depth (the pump start, the pitch
        // switch at neutral buoyancy) by their delay going on down and by the climb back from
        // that far below. The first cycle has all but the surfacing's; the mission ends at the
        // step after the second surfacing.
        let delay = 2.0 * h;
        let at_depth = delay * (1.0 + w_dive / w_climb);
        let at_surfacing = delay * (1.0 + w_climb / w_dive);
        let bound_time = at_surfacing + 2.0 * delay + 2.0 * at_depth;
        let bound_mission = 2.0 * bound_time - at_surfacing + delay;
        let bound_range = 2.0 * delay * c.abs() + (at_surfacing + 2.0 * at_depth) * u_max;
        let bound_depth = 2.0 * delay * w_dive;
        // the hotel load over the longer cycle, and the pump's work at most deeper by that much
        let pump_per_cycle_j = bm("energy.pump.final") / 2.0;
        let bound_energy = hotel_w * bound_time + pump_per_cycle_j * bound_depth / pump_start_m;
        for (what, d, bound) in [
            ("mission time (s)", diff[4], bound_mission),
            ("cycle time (s)", diff[0], bound_time),
            ("cycle range (m)", diff[1], bound_range),
            ("cycle energy (J)", diff[2], bound_energy),
            ("depth reached (m)", diff[3], bound_depth),
        ] {
            eprintln!("h = {h}: {what}: built-in and system differ by {d:+.4}, bound {bound:.4}");
            assert!(
                d.abs() <= bound,
                "h = {h}: {what} differs by {d}, more than the exchange's delay allows ({bound})"
            );
        }
        differences.push(diff);
    }
    // The differences are first order in the step: halving it halves them (they vanish with
    // the exchange's delay; a different model would leave a difference at any step).
    for (i, what) in ["cycle time", "cycle range", "cycle energy", "depth reached"].iter().enumerate() {
        let ratio = differences[0][i] / differences[1][i];
        assert!((1.6..2.6).contains(&ratio), "{what}: {} at 1 s, {} at 0.5 s", differences[0][i], differences[1][i]);
    }
}

#[test]
fn the_autopilot_fmu_flies_the_built_in_hgsm_legs_converging_with_the_step() {
    // KMOU's HGSM: a descent leg to 200 m and back to 60 m, a yo-yo, a surfacing leg.
    let d = tempfile::tempdir().unwrap();
    let hgsm = [
        ("autopilot.mode", "2"),
        ("autopilot.hgsm_top_depth", "60.0"),
        ("autopilot.hgsm_yoyos", "2"),
        ("autopilot.cycle_kind", "4"),
        ("autopilot.max_cycles", "1"),
    ];
    let b = run(&plan(d.path(), "single.yaml", &built_in(0.1, &hgsm)), &d.path().join("single"));
    let b = &b.results[0];
    assert_eq!(b.status, CaseStatus::Passed, "{:?}", b.error);
    let bm = |k: &str| b.metric(k).unwrap_or_else(|| panic!("built-in: no {k}"));
    assert_eq!((bm("cycle.count.final"), bm("cycle.kind.final")), (3.0, 4.0), "descent, yo-yo, surfacing");
    let mut differences = vec![];
    for h in [1.0, 0.5] {
        let p = plan(d.path(), &format!("system-{h}.yaml"), &guided_system(h, 0.1, &hgsm));
        let a = run(&p, &d.path().join(format!("system-{h}")));
        let a = &a.results[0];
        assert_eq!(a.status, CaseStatus::Passed, "h = {h}: {:?}", a.error);
        let am = |k: &str| a.metric(k).unwrap_or_else(|| panic!("system: no {k}"));
        assert_eq!((am("autopilot.cycle.count.final"), am("autopilot.cycle.kind.final")), (3.0, 4.0), "h = {h}");
        assert!(am("plant.attitude.pitch.min") > bm("attitude.pitch.min") - 0.02, "h = {h}");
        assert!(am("plant.attitude.pitch.max") < bm("attitude.pitch.max") + 0.02, "h = {h}");
        let diff = [
            a.final_time_s - b.final_time_s,
            am("autopilot.cycle.time.final") - bm("cycle.time.final"),
            am("autopilot.cycle.range.final") - bm("cycle.range.final"),
            am("plant.depth.max") - bm("depth.max"),
            am("autopilot.cycle.energy.final") - bm("cycle.energy.final"),
        ];
        eprintln!(
            "HGSM, h = {h}: mission time, surfacing leg's time, range, depth reached, energy differ by {diff:+.4?}"
        );
        // late, never early: every switch of the sampled autopilot comes after the built-in's
        assert!(diff.iter().all(|d| *d > 0.0), "h = {h}: {diff:?}");
        differences.push(diff);
    }
    // First order in the step, as for the CGSM; the surfacing leg's energy converges too, but not
    // in proportion at these coarse steps (docs/systems.md), so it is only asked to shrink.
    for (i, what) in ["mission time", "leg time", "leg range", "depth reached"].iter().enumerate() {
        let ratio = differences[0][i] / differences[1][i];
        assert!((1.5..2.6).contains(&ratio), "{what}: {} at 1 s, {} at 0.5 s", differences[0][i], differences[1][i]);
    }
    assert!(differences[1][4] < 0.7 * differences[0][4], "leg energy: {differences:?}");
    assert!(differences[0][4] < 0.01 * bm("cycle.energy.final"));
}

/// The route of scenarios/system-waypoints.yaml (Petrel-L's CGSM to 200 m, waypoints 3 km and
/// 6 km north, 150 m acceptance radius) in a steady 0.1 m/s current across it, with the
/// navigation's outputs as metrics; `prefix` is `autopilot.` for the system, empty for the plant.
fn route_metrics(prefix: &str) -> String {
    ["nav.active", "nav.worst_miss", "nav.current_north", "nav.current_east", "nav.fix_count"]
        .iter()
        .map(|m| format!("  {prefix}{m}: [final]\n"))
        .collect()
}

/// The three FMUs of scenarios/system-waypoints.yaml, Jacobi at step `h`, the route on the
/// Autopilot FMU, a steady current of `east_m_s` across the route from the Ocean FMU.
fn route_system(h: f64, east_m_s: f64) -> String {
    let study =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/system-waypoints.yaml")).unwrap();
    let system = &study[study.find("system:").unwrap()..study.find("stop_time:").unwrap()];
    format!(
        "{system}stop_time: 40000.0\nstep: {h:?}\noutputs: [plant.depth]\nparameters:\n  plant.vehicle.preset: 0\n  \
         plant.autopilot.mode: 4\n  plant.autopilot.dive_depth: 200.0\n  autopilot.vehicle.preset: 0\n  \
         autopilot.autopilot.mode: 1\n  autopilot.autopilot.dive_depth: 200.0\n  autopilot.autopilot.max_cycles: 0\n  \
         autopilot.nav.count: 2\n  autopilot.nav.north[1]: 3000.0\n  autopilot.nav.north[2]: 6000.0\n  \
         autopilot.nav.acceptance_radius: 150.0\n  ocean.current.mean_y: {east_m_s:?}\nmetrics:\n{}  \
         plant.energy.total: [final]\n  plant.position.x: [final]\n  plant.attitude.pitch: [min, max]\n  \
         autopilot.phase: [final]\n",
        route_metrics("autopilot.")
    )
}

/// The Autopilot FMU flies the built-in autopilot's route (docs/physics.md §18, docs/systems.md
/// "A route flown by the Autopilot FMU"): the same waypoints reached after the same number of
/// GPS fixes, the same current estimate, the mission's end and energy within the delay of the
/// exchange, and the differences halve with the step. The autopilot FMU dead-reckons from the
/// plant's sampled velocity through the water; its estimate is within the fixes' error of the true
/// current, as the built-in one is.
#[test]
fn the_autopilot_fmu_flies_the_built_in_route_within_the_delay_of_the_exchange() {
    let d = tempfile::tempdir().unwrap();
    let c = 0.1;
    let single = format!(
        "fmu: ../target/fmu/Glider.fmu\nstop_time: 40000.0\nstep: 1.0\noutputs: [depth]\nparameters:\n  \
         vehicle.preset: 0\n  autopilot.mode: 1\n  autopilot.dive_depth: 200.0\n  nav.count: 2\n  \
         nav.north[1]: 3000.0\n  nav.north[2]: 6000.0\n  nav.acceptance_radius: 150.0\n  current.kind: 1\n  \
         current.uniform_y: {c:?}\nmetrics:\n{}  energy.total: [final]\n  energy.hotel: [final]\n  energy.pump: [final]\n  \
         velocity.vertical: [min, max]\n  position.x: [final]\n  attitude.pitch: [min, max]\n",
        route_metrics("")
    );
    let b = run(&plan(d.path(), "single.yaml", &single), &d.path().join("single"));
    let b = &b.results[0];
    assert_eq!(b.status, CaseStatus::Passed, "{:?}", b.error);
    let bm = |k: &str| b.metric(k).unwrap_or_else(|| panic!("built-in: no {k}"));
    let fixes = bm("nav.fix_count.final");
    assert_eq!((bm("nav.active.final"), fixes), (2.0, 6.0), "the built-in route");
    let (w_dive, w_climb) = (bm("velocity.vertical.max"), -bm("velocity.vertical.min"));
    let hotel_w = bm("energy.hotel.final") / b.final_time_s;
    // Petrel-L pumps from 50 m above the 200 m target
    let (pump_j, pump_start_m) = (bm("energy.pump.final"), 150.0);
    let mut differences = vec![];
    for h in [1.0, 0.5] {
        let a = run(&plan(d.path(), &format!("route-{h}.yaml"), &route_system(h, c)), &d.path().join(format!("r{h}")));
        let a = &a.results[0];
        assert_eq!(a.status, CaseStatus::Passed, "h = {h}: {:?}", a.error);
        assert_eq!(a.end, "terminated by the FMU", "h = {h}: the autopilot ends the mission");
        let am = |k: &str| a.metric(k).unwrap_or_else(|| panic!("system: no {k}"));
        assert_eq!(am("autopilot.phase.final"), 6.0, "h = {h}: the mission ends finished");
        assert_eq!((am("autopilot.nav.active.final"), am("autopilot.nav.fix_count.final")), (2.0, fixes), "h = {h}");
        assert!(am("plant.attitude.pitch.min") > bm("attitude.pitch.min") - 0.02, "h = {h}");
        assert!(am("plant.attitude.pitch.max") < bm("attitude.pitch.max") + 0.02, "h = {h}");
        // the last fix's estimate: the true current within 2 gps.fix_error over the interval
        // (10 m over some 2800 s), in both
        for (who, n, e) in [
            ("built-in", bm("nav.current_north.final"), bm("nav.current_east.final")),
            ("system", am("autopilot.nav.current_north.final"), am("autopilot.nav.current_east.final")),
        ] {
            assert!(n.hypot(e - c) <= 2.0 * 10.0 / 2700.0, "h = {h}, {who}: estimate ({n}, {e}) m/s");
        }
        // Each of a cycle's switches acts up to 2h late (docs/systems.md, "The Autopilot FMU
        // against the built-in autopilot"), the end of the GPS acquisition too; the route's
        // cycles are the fixes and the last one.
        let delay = 2.0 * h;
        let at_depth = delay * (1.0 + w_dive / w_climb);
        let at_surfacing = delay * (1.0 + w_climb / w_dive);
        let bound_cycle = at_surfacing + 3.0 * delay + 2.0 * at_depth;
        let bound_mission = (fixes + 1.0) * bound_cycle;
        let diff = [
            a.final_time_s - b.final_time_s,
            am("plant.energy.total.final") - bm("energy.total.final"),
            am("plant.position.x.final") - bm("position.x.final"),
        ];
        for (what, d, bound) in [
            ("mission time (s)", diff[0], bound_mission),
            // the hotel load over the longer mission, and the pump's work at most deeper by
            // 2 delays of the dive at every turn (pressure grows with depth)
            ("mission energy (J)", diff[1], hotel_w * bound_mission + pump_j * 2.0 * delay * w_dive / pump_start_m),
        ] {
            eprintln!("h = {h}: {what}: built-in and system differ by {d:+.3}, bound {bound:.3}");
            assert!(d.abs() <= bound, "h = {h}: {what} differs by {d}, more than the delay allows ({bound})");
        }
        eprintln!(
            "h = {h}: end position north differs by {:+.2} m, worst miss {:.1} m vs {:.1} m",
            diff[2],
            am("autopilot.nav.worst_miss.final"),
            bm("nav.worst_miss.final")
        );
        differences.push(diff);
    }
    for (i, what) in ["mission time", "mission energy", "end position"].iter().enumerate() {
        let ratio = differences[0][i] / differences[1][i];
        assert!((1.5..2.7).contains(&ratio), "{what}: {} at 1 s, {} at 0.5 s", differences[0][i], differences[1][i]);
    }
}

/// scenarios/system-waypoints.yaml: the three FMUs fly the route across a 0.1 m/s current with a
/// tide on both components, with the current correction on and off. Both reach their waypoints
/// by the autopilot's own position, diving to the target and keeping a sane attitude; with the
/// correction the true distance at each is within the navigation error the fixes allow — the
/// radius, the fix's error plus the estimate's error over an interval, `E (1 + 2·1.1)` for
/// intervals within 10 % of each other, and what the tide's change over an interval (at most
/// `A 2π T / period`, 0.012 m/s) adds in half an interval (17 m) — and without it the vehicle
/// passes its waypoints farther off than that.
#[test]
fn the_waypoint_system_reaches_its_waypoints_and_the_correction_keeps_it_on_them() {
    let d = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/system-waypoints.yaml")).unwrap();
    let plan = plan(d.path(), "system-waypoints.yaml", &text);
    assert_eq!(plan.cases.len(), 2);
    let report = run(&plan, &d.path().join("out"));
    let (radius, fix_error, interval_s, tide, period) = (150.0, 10.0, 2800.0, 0.03, 44_712.0);
    let tide_m = 0.5 * interval_s * tide * std::f64::consts::TAU * interval_s / period;
    let bound = radius + fix_error * (1.0 + 2.0 * 1.1) + tide_m;
    let mut miss = std::collections::BTreeMap::new();
    for r in &report.results {
        assert_eq!(r.status, CaseStatus::Passed, "{}: {:?}", r.id, r.error);
        assert_eq!(r.end, "terminated by the FMU", "{}: the route ends the mission", r.id);
        let m = |k: &str| r.metric(k).unwrap_or_else(|| panic!("{}: no {k}", r.id));
        assert_eq!(m("autopilot.nav.active.final"), 2.0, "{}", r.id);
        assert!((150.0..205.0).contains(&m("plant.depth.max")), "{}: depth {}", r.id, m("plant.depth.max"));
        let pitch = m("plant.attitude.pitch.min").abs().max(m("plant.attitude.pitch.max").abs());
        let roll = m("plant.attitude.roll.min").abs().max(m("plant.attitude.roll.max").abs());
        assert!(pitch < 60f64.to_radians() && roll < 45f64.to_radians(), "{}: pitch {pitch}, roll {roll} rad", r.id);
        // the estimate of the 0.1 m/s across: within the fixes' error and the tide's amplitude
        let (n, e) = (m("autopilot.nav.current_north.final"), m("autopilot.nav.current_east.final"));
        assert!(n.hypot(e - 0.1) <= tide + 2.0 * fix_error / interval_s, "{}: estimate ({n}, {e})", r.id);
        let p = |n: &str| r.parameters.iter().find(|(k, _)| k == n).map(|(_, v)| v.clone()).unwrap();
        miss.insert(p("autopilot.nav.current_correction"), m("autopilot.nav.worst_miss.final"));
    }
    eprintln!(
        "worst miss with the correction {:.0} m, without {:.0} m, bound {bound:.0} m",
        miss["true"], miss["false"]
    );
    assert!(miss["true"] <= bound && miss["false"] > bound, "{miss:?}, bound {bound}");
}

/// A plant and an autopilot set for different vehicles are refused at the first step (before
/// the glider moves), naming both: scenarios/system-tide.yaml's connections with the plant
/// KMOU and the autopilot Petrel-L fail at once, not 433 s in with an envelope error; the plant's
/// Petrel-L with another shifter motor than its preset's, under the autopilot's plain Petrel-L,
/// fails naming the vehicle's tags. The same pair agreeing flies (the other tests here).
#[test]
fn a_plant_and_an_autopilot_set_for_different_vehicles_are_refused_at_the_first_step_naming_both() {
    let d = tempfile::tempdir().unwrap();
    let study =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/system-tide.yaml")).unwrap();
    let system = &study[study.find("system:").unwrap()..study.find("stop_time:").unwrap()];
    for (name, plant, want) in [
        ("preset", "plant.vehicle.preset: 1\n", ["vehicle.preset = 1 (Kmou)", "vehicle.preset = 0 (PetrelL)"]),
        (
            "override",
            "plant.vehicle.preset: 0\n  plant.vehicle.shifter_power: 7.5\n",
            ["the plant's vehicle (vehicle.tag = ", "is not the one this autopilot resolves"],
        ),
    ] {
        let text = format!(
            "{system}stop_time: 2000.0\nstep: 1.0\noutputs: [plant.depth]\nparameters:\n  {plant}  \
             plant.autopilot.mode: 4\n  autopilot.vehicle.preset: 0\n  autopilot.autopilot.mode: 1\n"
        );
        let r = run(&plan(d.path(), &format!("{name}.yaml"), &text), &d.path().join(name));
        let r = &r.results[0];
        let e = r.error.clone().unwrap_or_default();
        assert_ne!(r.status, CaseStatus::Passed, "{name}: a mismatched pair flew");
        assert!(want.iter().all(|w| e.contains(w)), "{name}: {e}");
        assert!(r.final_time_s < 1.5, "{name}: refused at t = {} s, not at the first step", r.final_time_s);
        eprintln!("{name}: {e}");
    }
}
