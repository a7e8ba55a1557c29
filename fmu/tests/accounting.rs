//! Mission accounting (docs/physics §7–8): the surface drift, the signed cycle range and the
//! engines' electrical energy against the hydraulic work they do.

use glider::autopilot::Phase;
use glider::model::{Config, CurrentKind, Glider, Inputs, Outputs};
use glider::physics::buoyancy_engine::Engine;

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
/// time, to rounding. Flown with RK4, one substep per call, so that the release falls at the end
/// of a call and the surface time is the time of the last held call (the error-controlled
/// integrator releases inside a call, where the switch is crossed).
#[test]
fn at_the_surface_the_glider_drifts_with_the_surface_current() {
    // (configured current at the surface, added current input): 0.1 m/s in all three
    for (configured, added) in [(0.1, 0.0), (0.0, 0.1), (0.04, 0.06)] {
        let mut cfg = Config::default(); // starts at the surface
        cfg.solver.kind = glider::model::SolverKind::Rk4;
        if configured != 0.0 {
            // a depth profile: only its surface value may move a glider at the surface
            cfg.current.kind = CurrentKind::Profile;
            cfg.current.profile_count = 2;
            cfg.current.profile_depth_m[..2].copy_from_slice(&[0.0, 200.0]);
            cfg.current.profile_cx_m_s[..2].copy_from_slice(&[configured, -0.3]);
        }
        let inputs = Inputs { current_add_x_m_s: added, ..Default::default() };
        let mut g = Glider::new(&cfg).unwrap();
        let (x0, z0) = (g.state().x_m, g.state().z_m);
        while g.phase() != Phase::Dive {
            assert!(g.time_s() < 10_000.0, "no dive within 10000 s");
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
        assert!(surface_s > cfg.energy.communication_time_s + 30.0, "communication + vent");
        assert!(((dx - want) / want).abs() < 1e-9, "drift {dx} m, want {want} m");
    }
}

/// A glider flying against a current faster than its own horizontal speed is set back: its
/// cycle range and range per energy are negative. A uniform current leaves the flight through
/// the water unchanged, so the range is the still-water range plus `c_x T` (to rounding), and
/// the mean ground speed of the trace times the cycle time says the same. (Time and energy agree
/// to 1e-9, not bit for bit: the error control weighs the position, which the current changes,
/// so its steps differ in the last digits.)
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
    let close = |x: f64, y: f64| ((x - y) / y).abs() < 1e-9;
    assert!(close(a.cycle_time_s, s.cycle_time_s) && close(a.cycle_energy_j, s.cycle_energy_j), "{a:?}\n{s:?}");
    assert_eq!(a.range_per_energy_m_j, a.cycle_range_m / a.cycle_energy_j);
    let want = s.cycle_range_m + c_x * a.cycle_time_s;
    assert!(((a.cycle_range_m - want) / want).abs() < 1e-9, "{} vs {want}", a.cycle_range_m);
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
    assert!(((a.cycle_range_m - from_trace) / a.cycle_range_m).abs() < 1e-3, "{} vs {from_trace}", a.cycle_range_m);
}

/// Volume pushed out against the sea between two rows, m³ (negative: taken in), from the
/// engine-state change: oil into the bladder, water out of the piston tank or the pump's tank.
fn volume_out_m3(engine: &Engine, from: &Outputs, to: &Outputs) -> f64 {
    let ds = to.engine_state - from.engine_state;
    match engine {
        Engine::OilBladder(_) => ds,
        Engine::Piston(p) => -ds * p.mass_per_stroke_kg_m / p.rho_ref_kg_m3,
        Engine::WaterPump(w) => -ds / w.rho_ref_kg_m3,
    }
}

/// `∫ p dV` over the volume pushed out against the sea, from the trace: the gauge pressure of
/// the water model at each substep's mean depth times the volume pushed out in it. With
/// `first_m3`, only the first that much volume pushed out counts.
fn hydraulic_work_j(g: &Glider, rows: &[Outputs], first_m3: Option<f64>) -> f64 {
    let water = &g.plant().water;
    let mut left = first_m3.unwrap_or(f64::INFINITY);
    let mut w = 0.0;
    for r in rows.windows(2) {
        let dv = volume_out_m3(&g.plant().engine, &r[0], &r[1]).max(0.0).min(left);
        left -= dv;
        w += water.gauge_pressure_pa(0.5 * (r[0].depth_m + r[1].depth_m)) * dv;
    }
    w
}

/// No engine books less electrical energy than the hydraulic work `∫ p dV` it does against the
/// sea over a cycle (the pump phase near the bottom is where it is done): the oil bladder
/// (Petrel-L), the piston (KMOU) and the water pump (SJTU lab glider, Leonard–Graver), under
/// both energy bookings.
///
/// The "paper" booking (seed 000, oil bladder only) books the pump only for the first `m_b2` of
/// oil it pumps in a cycle, though an oil-balanced cycle pumps `m_b1 + m_b2`: its inequality
/// compares against the work of that first `m_b2`, pumped where the paper books it. The
/// weight-varied engines book physically under either option.
#[test]
fn every_engine_books_at_least_the_hydraulic_work() {
    use glider::model::EnergyBooking;
    use glider::vehicles::Preset;
    for preset in [Preset::PetrelL, Preset::Kmou, Preset::SjtuLab, Preset::LeonardGraver] {
        let mut booked = Vec::new();
        for booking in [EnergyBooking::Physical, EnergyBooking::Paper] {
            let mut cfg = Config::for_preset(preset);
            cfg.autopilot.max_cycles = 1;
            cfg.energy.booking = booking;
            if preset == Preset::SjtuLab {
                // its release from rest swings to 82° (see missions.rs): not what this test is about
                cfg.envelope.max_pitch_rad = std::f64::consts::FRAC_PI_2;
            }
            let (g, rows) = trace(&cfg, &Inputs::default());
            let o = g.outputs();
            let paper_oil = booking == EnergyBooking::Paper && matches!(g.plant().engine, Engine::OilBladder(_));
            let first = paper_oil.then_some(g.autopilot().climb_amount);
            let work = hydraulic_work_j(&g, &rows, first);
            let pushed_out_m3: f64 =
                rows.windows(2).map(|r| volume_out_m3(&g.plant().engine, &r[0], &r[1]).max(0.0)).sum();
            eprintln!(
                "{preset:?} {booking:?}: pump energy {:.1} J >= hydraulic work {work:.1} J ({:.2}x), {:.1} mL pushed out",
                o.energy_pump_j,
                o.energy_pump_j / work,
                pushed_out_m3 * 1e6
            );
            assert!(work > 0.0 && pushed_out_m3 > 0.0, "{preset:?}: the cycle must pump");
            assert!(o.energy_pump_j >= work, "{preset:?} {booking:?}: {} J < {work} J", o.energy_pump_j);
            booked.push(o.energy_pump_j);
            if let (Engine::WaterPump(w), EnergyBooking::Physical) = (g.plant().engine, booking) {
                // the electrical model exactly: P_0 for every kg moved at full flow, plus p dV / η
                let moved_kg: f64 = rows.windows(2).map(|r| (r[1].engine_state - r[0].engine_state).abs()).sum();
                let fixed_j = w.power_w * moved_kg / (w.rho_ref_kg_m3 * w.flow_m3_s);
                let want = fixed_j + work / w.efficiency;
                assert!(((o.energy_pump_j - want) / want).abs() < 2e-3, "{} J vs {want} J", o.energy_pump_j);
                if preset == Preset::LeonardGraver {
                    // 20 mL/s against 1 MPa is 20 W, twice its fixed 10 W draw: a pump booked at
                    // a constant power would fail the inequality here
                    assert!(fixed_j < work, "fixed draw {fixed_j} J vs work {work} J");
                }
            }
        }
        if matches!(preset, Preset::PetrelL) {
            assert!(booked[1] < booked[0], "paper books less pumping than physical");
        } else {
            assert_eq!(booked[0], booked[1], "{preset:?} books physically under both options");
        }
    }
}

/// The end of the surface communication is a switch the phase clock decides: the
/// error-controlled integrator ends a step on it exactly, so the communication phase books
/// exactly `energy.communication_energy` (1244 J over 300 s), whatever the communication step.
#[test]
fn the_communication_phase_books_exactly_its_energy() {
    for dt in [7.0, 10.0, 60.0] {
        let cfg = Config::default();
        assert_eq!(cfg.solver.kind, glider::model::SolverKind::Rosenbrock);
        let mut g = Glider::new(&cfg).unwrap();
        while g.phase() == Phase::Communication {
            g.step(dt, &Inputs::default()).unwrap();
            assert!(g.time_s() < 1000.0);
        }
        let e = g.outputs().energy_communication_j;
        assert!((e - cfg.energy.communication_energy_j).abs() < 1e-9, "dt {dt}: {e} J");
    }
}
