//! Mission accounting (docs/physics §7–8): the surface drift, the signed cycle range and the
//! engines' electrical energy against the hydraulic work they do.

use glider::autopilot::Phase;
use glider::model::{Config, CurrentKind, Glider, Inputs, Outputs};

/// Fly `cfg` one solver substep per call until the mission ends; the outputs after every
/// substep (the first row is the initial state).
fn trace(cfg: &Config, inputs: &Inputs) -> (Glider, Vec<Outputs>) {
    let mut g = Glider::new(cfg).unwrap();
    let mut rows = vec![g.outputs()];
    loop {
        let r = g.step(cfg.solver.step_s, inputs).unwrap();
        rows.push(g.outputs());
        if r.finished {
            return (g, rows);
        }
        assert!(g.time_s() < 100_000.0, "the mission did not end");
    }
}

fn uniform_current(cfg: &mut Config, cx_m_s: f64) {
    cfg.current.kind = CurrentKind::Uniform;
    cfg.current.uniform_x_m_s = cx_m_s;
}

/// At the surface (communication, then venting for the dive) the depth is held and the glider
/// drifts with the surface current, the host's added current included: 0.1 m/s × the surface
/// time, to rounding.
#[test]
fn at_the_surface_the_glider_drifts_with_the_surface_current() {
    // (configured current at the surface, added current input): 0.1 m/s in all three
    for (configured, added) in [(0.1, 0.0), (0.0, 0.1), (0.04, 0.06)] {
        let mut cfg = Config::default(); // starts at the surface
        if configured != 0.0 {
            // a depth profile: only its surface value may move a glider at the surface
            cfg.current.kind = CurrentKind::Profile;
            cfg.current.profile_count = 2;
            cfg.current.profile_depth_m[..2].copy_from_slice(&[0.0, 200.0]);
            cfg.current.profile_cx_m_s[..2].copy_from_slice(&[configured, -0.3]);
        }
        let inputs = Inputs {
            current_add_x_m_s: added,
            ..Default::default()
        };
        let mut g = Glider::new(&cfg).unwrap();
        let (x0, z0) = (g.state().x_m, g.state().z_m);
        while g.phase() != Phase::Dive {
            g.step(cfg.solver.step_s, &inputs).unwrap();
            assert_eq!(g.state().z_m, z0, "the depth is held at the surface");
            if g.phase() == Phase::Communication {
                assert_eq!(g.outputs().horizontal_speed_m_s, 0.1);
            }
        }
        // released at the end of the last held substep
        let surface_s = g.time_s();
        let want = 0.1 * surface_s;
        let dx = g.state().x_m - x0;
        eprintln!("current {configured} + {added}: {surface_s} s at the surface, drift {dx} m");
        assert!(
            surface_s > cfg.energy.communication_time_s + 30.0,
            "communication + vent"
        );
        assert!(((dx - want) / want).abs() < 1e-9, "drift {dx} m, want {want} m");
    }
}

/// A glider flying against a current faster than its own horizontal speed is set back: its
/// cycle range and range per energy are negative. A uniform current leaves the flight through
/// the water unchanged, so the range is the still-water range plus `c_x T` (to rounding), and
/// the mean ground speed of the trace times the cycle time says the same.
#[test]
fn a_glider_against_a_faster_current_has_negative_range() {
    let c_x = -0.5;
    let mut still = Config::default();
    still.autopilot.max_cycles = 1;
    let mut against = still.clone();
    uniform_current(&mut against, c_x);
    let (gs, _) = trace(&still, &Inputs::default());
    let (ga, rows) = trace(&against, &Inputs::default());
    let (s, a) = (gs.outputs(), ga.outputs());
    let own_speed = s.cycle_range_m / s.cycle_time_s;
    eprintln!(
        "still water: range {:.1} m in {:.1} s ({own_speed:.3} m/s); against {c_x} m/s: range {:.1} m, F {:.4e} m/J",
        s.cycle_range_m, s.cycle_time_s, a.cycle_range_m, a.range_per_energy_m_j
    );
    assert!(own_speed > 0.0 && own_speed < -c_x, "the current must be the faster");
    assert!(a.cycle_range_m < 0.0 && a.range_per_energy_m_j < 0.0);
    assert_eq!((a.cycle_time_s, a.cycle_energy_j), (s.cycle_time_s, s.cycle_energy_j));
    assert_eq!(a.range_per_energy_m_j, a.cycle_range_m / a.cycle_energy_j);
    let want = s.cycle_range_m + c_x * a.cycle_time_s;
    assert!(
        ((a.cycle_range_m - want) / want).abs() < 1e-9,
        "{} vs {want}",
        a.cycle_range_m
    );
    // trapezoid of the ground speed over the trace, up to the surfacing (the cycle's end lies
    // inside the last climb substep)
    let t_end = a.cycle_time_s;
    let mut from_trace = 0.0;
    for w in rows.windows(2) {
        if w[0].time_s < t_end {
            let dt = w[1].time_s.min(t_end) - w[0].time_s;
            from_trace += 0.5 * dt * (w[0].horizontal_speed_m_s + w[1].horizontal_speed_m_s);
        }
    }
    let mean_ground_speed = from_trace / t_end;
    eprintln!("mean ground speed {mean_ground_speed:.4} m/s x {t_end:.1} s = {from_trace:.1} m");
    assert!(mean_ground_speed < 0.0);
    assert!(
        ((a.cycle_range_m - from_trace) / a.cycle_range_m).abs() < 1e-3,
        "{} vs {from_trace}",
        a.cycle_range_m
    );
}
