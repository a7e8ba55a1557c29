//! What a host can verify about the outputs without trusting the code that computes them, read
//! through the C ABI over one whole CGSM cycle of the default Petrel-L mission started at a
//! non-zero time. The meaning of every output used is written out here by hand (not taken from
//! the variable table's descriptions):
//! - `time` is the start time plus the time stepped;
//! - `depth` (m, down) and `position.x` (m, along the track) change over a step as the trapezoid
//!   of `velocity.vertical` and `velocity.horizontal` (over ground) says;
//! - every energy counter (J) never decreases, and each is the time integral of its power
//!   output (W), integrated here independently (trapezoid over the steps);
//! - the valve spends energy only while oil flows back in (`engine.state`, the external oil
//!   volume of Petrel-L's oil bladder, falls: the glider gets heavier), the pump only while it
//!   pushes oil out (`engine.state` rises);
//! - `buoyancy.net` (N, positive = buoyant) is negative while diving (phase 3) and positive
//!   while climbing (phase 5).
mod fmi_common;
use fmi_common::*;
use glider::fmi::*;

const T0: f64 = 1000.0;
const H: f64 = 1.0;
const MAX_STEPS: usize = 30_000;

const VENT: i32 = 2;
const DIVE: i32 = 3;
const PUMP: i32 = 4;
const CLIMB: i32 = 5;

struct Sample {
    time: f64,
    depth: f64,
    x: f64,
    w: f64,
    u: f64,
    net: f64,
    phase: i32,
    cycles: i32,
    engine: f64,
    /// (energy counter, its power) for pump, valve, movable mass, hotel, communication.
    energy: [(f64, f64); 5],
    total: f64,
}

fn int(h: &Host, name: &str) -> i32 {
    let r = vr(name);
    let mut v = 0;
    h.ok(unsafe { fmi2GetInteger(h.c, &r, 1, &mut v) }, "fmi2GetInteger");
    v
}

fn sample(h: &Host) -> Sample {
    let e = |n: &str| h.real(&format!("energy.{n}"));
    let p = |n: &str| if n == "hotel" || n == "communication" { f64::NAN } else { h.real(&format!("power.{n}")) };
    let names = ["pump", "valve", "movable_mass", "hotel", "communication"];
    Sample {
        time: h.real("time"),
        depth: h.real("depth"),
        x: h.real("position.x"),
        w: h.real("velocity.vertical"),
        u: h.real("velocity.horizontal"),
        net: h.real("buoyancy.net"),
        phase: int(h, "phase"),
        cycles: int(h, "cycle.count"),
        engine: h.real("engine.state"),
        energy: names.map(|n| (e(n), p(n))),
        total: h.real("energy.total"),
    }
}

#[test]
fn a_whole_cycle_obeys_what_a_host_can_check() {
    for solver_kind in [0, 1] {
        a_whole_cycle_with(solver_kind);
    }
}

/// One cycle with integrator `solver_kind` (0 RK4, 1 error-controlled).
fn a_whole_cycle_with(solver_kind: i32) {
    let mut h = Host::new("identities");
    assert_eq!(h.set_int("solver.kind", solver_kind), fmi2_export::types::fmi2OK);
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 0, 0.0, T0, 0, 0.0), "fmi2SetupExperiment");
        h.ok(fmi2EnterInitializationMode(h.c), "fmi2EnterInitializationMode");
        h.ok(fmi2ExitInitializationMode(h.c), "fmi2ExitInitializationMode");
    }
    h.t = T0;
    let mut prev = sample(&h);
    assert_eq!(prev.time, T0, "time at the start is the start time");
    let mut integral = [0.0f64; 3]; // pump, valve, movable mass: trapezoid of their powers
    let mut seen = [false; 6];
    let (mut dive_net_max, mut climb_net_min) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut steps = 0;
    while prev.cycles < 1 {
        assert!(steps < MAX_STEPS, "no complete cycle within {MAX_STEPS} s");
        let s = h.step(H);
        h.ok(s, "fmi2DoStep");
        steps += 1;
        let now = sample(&h);
        // Time.
        assert!((now.time - (T0 + steps as f64 * H)).abs() < 1e-9, "time {} after {steps} steps from {T0}", now.time);
        // Kinematics: the trapezoid of the velocities over a 1 s step (the plant takes its own
        // steps inside it; 2 cm covers the trapezoid's own error). Not over a step in which the
        // phase changes: the velocities jump there (held at rest on surfacing, released at rest).
        let dz = now.depth - prev.depth;
        let dx = now.x - prev.x;
        let smooth = now.phase == prev.phase;
        assert!(
            !smooth || (dz - H * (now.w + prev.w) / 2.0).abs() < 0.02,
            "t={}: depth moved {dz} m, velocities say {}",
            now.time,
            H * (now.w + prev.w) / 2.0
        );
        assert!(
            !smooth || (dx - H * (now.u + prev.u) / 2.0).abs() < 0.02,
            "t={}: x moved {dx} m, velocities say {}",
            now.time,
            H * (now.u + prev.u) / 2.0
        );
        // Energies: never decreasing; which device spends in which phase.
        for k in 0..5 {
            assert!(
                now.energy[k].0 >= prev.energy[k].0,
                "t={}: energy counter {k} decreased: {} -> {} (phase {})",
                now.time,
                prev.energy[k].0,
                now.energy[k].0,
                now.phase
            );
        }
        assert!(now.total >= prev.total);
        let spent = |k: usize| now.energy[k].0 - prev.energy[k].0;
        let oil_out = now.engine - prev.engine;
        if spent(1) > 1e-6 {
            assert!(
                oil_out < 0.0,
                "t={}: the valve spent {} J while the external oil changed by {oil_out} m3",
                now.time,
                spent(1)
            );
        }
        if spent(0) > 1e-6 {
            assert!(
                oil_out > 0.0,
                "t={}: the pump spent {} J while the external oil changed by {oil_out} m3",
                now.time,
                spent(0)
            );
        }
        for (k, i) in integral.iter_mut().enumerate() {
            *i += H * (now.energy[k].1 + prev.energy[k].1) / 2.0;
        }
        // Buoyancy: heavy on the way down, light on the way up (past the first minute of the
        // phase, when the engine has moved).
        if now.phase == DIVE && now.depth > 50.0 {
            dive_net_max = dive_net_max.max(now.net);
        }
        if now.phase == CLIMB && now.depth > 50.0 {
            climb_net_min = climb_net_min.min(now.net);
        }
        seen[now.phase.clamp(0, 5) as usize] = true;
        prev = now;
    }
    assert!(
        seen[VENT as usize] && seen[DIVE as usize] && seen[PUMP as usize] && seen[CLIMB as usize],
        "phases seen {seen:?}"
    );
    assert!(prev.depth.abs() < 5.0, "the cycle ends at the surface, not at {} m", prev.depth);
    assert!(dive_net_max < 0.0, "net buoyancy during the dive reached {dive_net_max} N (must stay negative)");
    assert!(climb_net_min > 0.0, "net buoyancy during the climb fell to {climb_net_min} N (must stay positive)");
    // Each counter is its power's integral (the trapezoid's error: a few steps at each switch).
    for (k, name) in ["pump", "valve", "movable mass"].iter().enumerate() {
        let e = prev.energy[k].0;
        assert!(e > 0.0, "{name}: no energy spent in a whole cycle");
        assert!(
            (e - integral[k]).abs() <= 0.02 * e + 2.0 * 10.0,
            "{name}: counter {e} J, integral of its power {} J",
            integral[k]
        );
    }
    // The total is the sum of the parts (a second derivation of the same total: the counters
    // above are each checked against their power).
    let parts: f64 = prev.energy.iter().map(|e| e.0).sum();
    assert!((prev.total - parts).abs() <= 1e-9 * prev.total, "total {} J, parts {parts} J", prev.total);
}
