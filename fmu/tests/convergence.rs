//! Integration error: the range of one Petrel-L 1000 m CGSM cycle converges with the substep;
//! the default `solver.step_s` is within 1e-4 relative of a fine-step reference.

use glider::model::{Config, Glider, Inputs, DEFAULT_STEP_S};

fn cycle_range(step_s: f64) -> f64 {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    cfg.solver.step_s = step_s;
    let mut g = Glider::new(&cfg).unwrap();
    loop {
        let r = g.step(10.0, &Inputs::default()).unwrap();
        if r.finished {
            break;
        }
        assert!(g.time_s() < 40_000.0);
    }
    g.outputs().cycle_range_m
}

#[test]
fn cycle_range_converges_and_default_step_is_accurate() {
    let reference = cycle_range(0.05);
    let mut report = String::new();
    let mut errs = Vec::new();
    for step in [2.0, 1.0, 0.5, 0.25, 0.1] {
        let rel = (cycle_range(step) - reference).abs() / reference;
        report += &format!("step {step} s: rel. range error {rel:.2e}\n");
        errs.push((step, rel));
    }
    eprintln!("reference range {reference:.3} m\n{report}");
    let at_default = errs.iter().find(|(s, _)| *s == DEFAULT_STEP_S).map(|e| e.1).unwrap();
    assert!(at_default < 1e-4, "default step {DEFAULT_STEP_S} s: {at_default:.2e}\n{report}");
    // coarser steps are worse than the default (the test can see a broken integrator)
    let coarse = errs.iter().find(|(s, _)| *s == 2.0).map(|e| e.1).unwrap();
    assert!(coarse > at_default, "{report}");
}
