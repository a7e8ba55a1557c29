//! Integration error of one Petrel-L 1000 m CGSM cycle (range, time, energy) against a
//! fine-step RK4 reference: RK4's range converges with the substep and its default
//! `solver.step_s` is within 1e-4 of the reference; the error-controlled integrator at its
//! default tolerance is within 2e-5 on all three, at every communication step from 1 s to
//! 1000 s (its phase switches are located, not rounded to a step), and its error follows the
//! tolerance.

use glider::model::{Config, Glider, Inputs, SolverKind, DEFAULT_STEP_S, DEFAULT_TOLERANCE};

/// Range (m), duration (s) and energy (J) of the cycle.
type Cycle = [f64; 3];

fn cycle(cfg: &Config, dt_s: f64) -> Cycle {
    let mut cfg = cfg.clone();
    cfg.autopilot.max_cycles = 1;
    let mut g = Glider::new(&cfg).unwrap();
    loop {
        let r = g.step(dt_s, &Inputs::default()).unwrap();
        if r.finished {
            break;
        }
        assert!(g.time_s() < 40_000.0);
    }
    let o = g.outputs();
    [o.cycle_range_m, o.cycle_time_s, o.cycle_energy_j]
}

fn rk4(step_s: f64) -> Cycle {
    let mut cfg = Config::default();
    cfg.solver.kind = SolverKind::Rk4;
    cfg.solver.step_s = step_s;
    cycle(&cfg, 10.0)
}

fn rosenbrock(tolerance: f64, dt_s: f64) -> Cycle {
    let mut cfg = Config::default();
    cfg.solver.kind = SolverKind::Rosenbrock;
    cfg.solver.tolerance = tolerance;
    cycle(&cfg, dt_s)
}

/// The largest relative difference of range, time and energy.
fn rel(a: Cycle, reference: Cycle) -> f64 {
    (0..3).map(|i| ((a[i] - reference[i]) / reference[i]).abs()).fold(0.0, f64::max)
}

/// The reference: RK4 at 0.02 s (its switches are rounded to 0.02 s, about 1e-6 of the cycle).
fn reference() -> Cycle {
    rk4(0.02)
}

#[test]
fn cycle_range_converges_and_default_step_is_accurate() {
    let reference = reference();
    let mut report = String::new();
    let mut errs = Vec::new();
    for step in [2.0, 1.0, 0.5, 0.25, 0.1] {
        let r = rk4(step);
        let range_rel = ((r[0] - reference[0]) / reference[0]).abs();
        report += &format!(
            "step {step} s: rel. range error {range_rel:.2e}, largest of range/time/energy {:.2e}\n",
            rel(r, reference)
        );
        errs.push((step, range_rel));
    }
    eprintln!("reference {reference:?}\n{report}");
    let at_default = errs.iter().find(|(s, _)| *s == DEFAULT_STEP_S).map(|e| e.1).unwrap();
    assert!(at_default < 1e-4, "default step {DEFAULT_STEP_S} s: {at_default:.2e}\n{report}");
    // coarser steps are worse than the default (the test can see a broken integrator)
    let coarse = errs.iter().find(|(s, _)| *s == 2.0).map(|e| e.1).unwrap();
    assert!(coarse > at_default, "{report}");
}

#[test]
fn error_controlled_cycle_is_accurate_at_every_communication_step() {
    let reference = reference();
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for dt in [1.0, 10.0, 100.0, 1000.0] {
        let c = rosenbrock(DEFAULT_TOLERANCE, dt);
        let e = rel(c, reference);
        report += &format!("dt {dt} s: {c:?}, largest rel. error {e:.2e}\n");
        worst = worst.max(e);
    }
    eprintln!("reference {reference:?}\n{report}");
    assert!(worst < 2e-5, "tolerance {DEFAULT_TOLERANCE}: {worst:.2e}\n{report}");
}

#[test]
fn error_controlled_cycle_error_follows_the_tolerance() {
    let reference = reference();
    let loose = rel(rosenbrock(1e-2, 100.0), reference);
    let tight = rel(rosenbrock(1e-7, 100.0), reference);
    eprintln!("tolerance 1e-2: {loose:.2e}; 1e-7: {tight:.2e}");
    // a loose tolerance is visibly worse, a tight one near the reference's own error
    assert!(loose > 10.0 * tight, "1e-2: {loose:.2e}, 1e-7: {tight:.2e}");
    assert!(tight < 5e-6, "1e-7: {tight:.2e}");
}

/// The error-controlled integrator renews its Jacobian after events, rejected steps and every
/// 32 steps, not every step: over a cycle at a 10 s communication step, about one Jacobian per
/// ten accepted steps, and rejections a small share. And it keeps its step proposal across
/// communication points: 1,939 steps for the 1,466 communication steps and the transients (the
/// bound leaves 3 %; proposals lowered at every communication point take 2,082).
#[test]
fn error_controlled_cycle_reuses_its_jacobian() {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    let mut g = Glider::new(&cfg).unwrap();
    while !g.step(10.0, &Inputs::default()).unwrap().finished {
        assert!(g.time_s() < 40_000.0);
    }
    let n = g.solver_counts();
    eprintln!("{n:?}");
    assert!(n.accepted >= 1466 && n.accepted <= 2000, "{n:?}: at least one step per communication step");
    assert!(n.jacobians * 5 < n.accepted && n.jacobians >= n.accepted / 32, "{n:?}");
    assert!(n.rejected * 10 < n.accepted, "{n:?}");
}
