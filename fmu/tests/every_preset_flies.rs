//! Every preset flies its missions without losing control, or is refused at initialisation
//! with the reason: all eight KMOU wing cases, Petrel-L, SJTU, UTP and Leonard–Graver × CGSM
//! (two cycles), HGSM (two cycles) and the steady glide × no current and ±0.1 m/s along track.
//! At every communication step |pitch| < 60° and the step succeeds (a run that leaves the
//! flight envelope or turns non-finite is a failed step).

use glider::model::{AutopilotMode, Config, CurrentKind, Glider, Inputs};
use glider::vehicles::Preset;

const MAX_PITCH_DEG: f64 = 60.0;

fn vehicles() -> Vec<(Preset, u8)> {
    let mut v = vec![(Preset::PetrelL, 1), (Preset::SjtuLab, 1), (Preset::Utp, 1), (Preset::LeonardGraver, 1)];
    v.extend((1..=8).map(|w| (Preset::Kmou, w)));
    v
}

fn config(p: Preset, wing: u8, mode: AutopilotMode, current_m_s: f64) -> Config {
    let mut c = Config::for_preset(p);
    c.vehicle.wing_case = wing;
    c.autopilot.mode = mode;
    c.autopilot.max_cycles = 2;
    if mode == AutopilotMode::Hgsm && p != Preset::PetrelL {
        // a top depth at a third of the preset's dive depth (Petrel-L: seed 000's 331 m)
        let dive = glider::vehicles::Vehicle::preset(p, wing).unwrap().dive_depth_m;
        c.autopilot.hgsm_top_depth_m = dive / 3.0;
        c.autopilot.hgsm_turn_margin_m = dive / 20.0;
    }
    if current_m_s != 0.0 {
        c.current.kind = CurrentKind::Uniform;
        c.current.uniform_x_m_s = current_m_s;
    }
    c
}

/// Fly to the end of the mission (steady glide: to 90 % of the preset's dive depth); returns
/// the largest |pitch| seen, deg, and the phases' count of completed cycles.
fn fly(cfg: &Config) -> Result<(f64, i32), String> {
    let mut g = Glider::new(cfg).map_err(|e| format!("refused: {e}"))?;
    let dive = glider::vehicles::Vehicle::preset(cfg.vehicle.preset, cfg.vehicle.wing_case).unwrap().dive_depth_m;
    let mut max_pitch: f64 = 0.0;
    let dt = 2.0;
    while g.time_s() < 200_000.0 {
        let r = g.step(dt, &Inputs::default()).map_err(|e| format!("step failed: {e}"))?;
        let o = g.outputs();
        max_pitch = max_pitch.max(o.pitch_rad.abs().to_degrees());
        if max_pitch >= MAX_PITCH_DEG {
            return Err(format!("|pitch| = {max_pitch:.1}° at t = {:.0} s, depth {:.1} m", o.time_s, o.depth_m));
        }
        if r.stalled {
            return Err(format!("stalled at t = {:.0} s, depth {:.1} m", o.time_s, o.depth_m));
        }
        let steady_done = cfg.autopilot.mode == AutopilotMode::SteadyGlide && o.depth_m > 0.9 * dive;
        if r.finished || steady_done {
            return Ok((max_pitch, o.cycle_count));
        }
    }
    Err("did not finish within 200,000 s".into())
}

#[test]
fn every_preset_flies_its_missions_or_is_refused_with_the_reason() {
    let mut flown = 0;
    let mut refused = Vec::new();
    for (p, wing) in vehicles() {
        for mode in [AutopilotMode::Cgsm, AutopilotMode::Hgsm, AutopilotMode::SteadyGlide] {
            for current in [0.0, 0.1, -0.1] {
                let cfg = config(p, wing, mode, current);
                let what = format!("{p:?} wing {wing} {mode:?} current {current:+}");
                match fly(&cfg) {
                    Ok((max_pitch, cycles)) => {
                        eprintln!("{what}: flown, max |pitch| {max_pitch:.1}°, {cycles} cycles");
                        if mode != AutopilotMode::SteadyGlide {
                            assert!(cycles >= 2, "{what}: {cycles} cycles"); // HGSM counts its yo-yos too
                        }
                        flown += 1;
                    }
                    Err(e) if e.starts_with("refused: ") => {
                        // the only refusal allowed: a vehicle the autopilot cannot fly
                        assert!(
                            e.contains("cannot be flown by the pitch autopilot") || e.contains("open-loop unstable"),
                            "{what}: {e}"
                        );
                        // and it is refused for the vehicle, whatever the current
                        let mut anyway = cfg.clone();
                        anyway.autopilot.refuse_unstable = false;
                        let g = Glider::new(&anyway).expect("flies anyway when asked");
                        let unstable_loop = g.outputs().pitch_loop_max_real_eigenvalue >= 0.0;
                        let unstable_trim = !g.trim().stable;
                        assert!(
                            unstable_loop
                                || unstable_trim
                                || e.contains("does not recover")
                                || e.contains("in the turn"),
                            "{what}: {e}"
                        );
                        eprintln!("{what}: {e}");
                        refused.push(what);
                    }
                    Err(e) => panic!("{what}: {e}"),
                }
            }
        }
    }
    eprintln!("{flown} flown, {} refused", refused.len());
    // what must fly: the statically stable presets under the autopilot
    for must in ["PetrelL wing 1 Cgsm", "LeonardGraver wing 1 Cgsm", "Kmou wing 1 Cgsm", "Kmou wing 6 Cgsm"] {
        assert!(!refused.iter().any(|r| r.starts_with(must)), "{must} refused");
    }
    assert!(flown >= 60, "only {flown} flown");
}

/// Petrel-L's HGSM over the corners of seed 000's HGSM side bounds (dive ballast 290–600 mL,
/// climb 390–700 mL, pitch 10–30°): the slow, light-ballast turns at the bottom (where the
/// speed-proportional damping fades) never loop; |pitch| stays below 60°. A surfacing climb with
/// too little ballast may stall: that ends the run as a stall, not as lost control.
#[test]
fn petrel_hgsm_never_loops_over_seed_000_ballast_bounds() {
    for dive_ml in [290.0, 600.0] {
        for climb_ml in [390.0, 700.0] {
            for pitch_deg in [10.0f64, 30.0] {
                let mut c = Config::default();
                c.autopilot.mode = AutopilotMode::Hgsm;
                c.autopilot.max_cycles = 4;
                c.engine.dive_ballast = Some(dive_ml * 1e-6);
                c.engine.climb_ballast = Some(climb_ml * 1e-6);
                c.autopilot.dive_pitch_rad = Some(-pitch_deg.to_radians());
                c.autopilot.climb_pitch_rad = Some(pitch_deg.to_radians());
                let what = format!("HGSM {dive_ml} / {climb_ml} mL at {pitch_deg}°");
                match fly(&c) {
                    Ok((max_pitch, cycles)) => {
                        eprintln!("{what}: max |pitch| {max_pitch:.1}°, {cycles} cycles");
                        assert!(cycles >= 4, "{what}");
                    }
                    Err(e) if e.starts_with("stalled") => eprintln!("{what}: {e}"),
                    Err(e) => panic!("{what}: {e}"),
                }
            }
        }
    }
}

/// The error-controlled integrator flies every mission RK4 flies (no current), with the same
/// number of cycles, and at its default tolerance its last cycle's range, duration and energy
/// are within 1e-4 of a fine-step reference (RK4 at 0.005 s, whose own switches are rounded to 0.005 s). RK4 at its default substep is
/// reported beside it: its switches are rounded to the substep, which on short cycles costs
/// more than 1e-4 (UTP: 3.7e-3 of the range).
#[test]
fn the_error_controlled_integrator_flies_what_rk4_flies() {
    use glider::model::{Outputs, SolverKind};
    let rel = |a: &Outputs, r: &Outputs| {
        [(a.cycle_range_m, r.cycle_range_m), (a.cycle_time_s, r.cycle_time_s), (a.cycle_energy_j, r.cycle_energy_j)]
            .into_iter()
            .map(|(x, y)| ((x - y) / y).abs())
            .fold(0.0, f64::max)
    };
    let mut compared = 0;
    let mut report = String::new();
    for (p, wing) in vehicles() {
        for mode in [AutopilotMode::Cgsm, AutopilotMode::Hgsm] {
            let mut rk4 = config(p, wing, mode, 0.0);
            rk4.solver.kind = SolverKind::Rk4;
            let mut fine = rk4.clone();
            fine.solver.step_s = 0.005;
            let mut ros = rk4.clone();
            ros.solver.kind = SolverKind::Rosenbrock;
            let what = format!("{p:?} wing {wing} {mode:?}");
            match (fly_outputs(&rk4), fly_outputs(&ros)) {
                (Err(ea), Err(eb)) if ea.starts_with("refused: ") => assert_eq!(ea, eb, "{what}"),
                (Ok(a), Ok(b)) => {
                    let r = fly_outputs(&fine).unwrap();
                    assert_eq!(a.cycle_count, b.cycle_count, "{what}");
                    let (ea, eb) = (rel(&a, &r), rel(&b, &r));
                    report += &format!("{what}: error-controlled {eb:.1e}, RK4 at {} s {ea:.1e}\n", a.solver_step_s);
                    assert!(eb < 1e-4, "{what}: {eb:.2e} from the reference");
                    compared += 1;
                }
                (a, b) => panic!(
                    "{what}: RK4 {:?}, error-controlled {:?}",
                    a.map(|o| o.cycle_count),
                    b.map(|o| o.cycle_count)
                ),
            }
        }
    }
    eprintln!("{report}{compared} missions compared");
    assert!(compared >= 16, "only {compared} compared");
}

/// [`fly`], returning the outputs at the end.
fn fly_outputs(cfg: &Config) -> Result<glider::model::Outputs, String> {
    let mut g = Glider::new(cfg).map_err(|e| format!("refused: {e}"))?;
    while g.time_s() < 200_000.0 {
        let r = g.step(2.0, &Inputs::default()).map_err(|e| format!("step failed: {e}"))?;
        if r.finished {
            return Ok(g.outputs());
        }
    }
    Err("did not finish within 200,000 s".into())
}
