//! The flight envelope (docs/physics §8): a run that leaves it ends with `SimError::Envelope`
//! naming the quantity, its value, the limit and the time; an unflyable vehicle is a failed run.

use glider::envelope::wrapped_pitch_rad;
use glider::model::{Config, EnvelopeQuantity, Glider, Inputs, SimError, SolverKind};
use glider::physics::dynamics::State;
use glider::vehicles::Preset;

/// The fields of the envelope error `e` (panics on any other result).
fn breach(e: SimError) -> (EnvelopeQuantity, f64, f64, f64, i32) {
    match e {
        SimError::Envelope { quantity, value, limit, time_s, phase } => (quantity, value, limit, time_s, phase),
        other => panic!("expected an envelope error, got {other}"),
    }
}

/// Fly `cfg` until it fails (or `t_max_s`), `dt_s` per call.
fn fly(cfg: &Config, dt_s: f64, t_max_s: f64) -> Result<Glider, Box<(SimError, Glider)>> {
    let mut g = Glider::new(cfg).expect("config");
    while g.time_s() < t_max_s {
        match g.step(dt_s, &Inputs::default()) {
            Ok(r) if r.finished => break,
            Ok(_) => {}
            Err(e) => return Err(Box::new((e, g))),
        }
    }
    Ok(g)
}

/// Fly `cfg` with the envelope wide open, one solver substep per call, and return the time,
/// phase and value of the first substep whose state `value_of` reports (an independent search
/// for the breach the envelope must report).
fn first_substep(cfg: &Config, value_of: impl Fn(&State) -> Option<f64>) -> (f64, i32, f64) {
    let mut open = cfg.clone();
    open.envelope.max_pitch_rad = std::f64::consts::PI;
    open.envelope.max_depth_m = Some(1e5);
    open.envelope.max_speed_m_s = 1e3;
    open.envelope.min_depth_m = -1e4;
    let mut g = Glider::new(&open).unwrap();
    let h = open.solver.step_s;
    loop {
        assert!(g.time_s() < 200_000.0, "the unconstrained mission ran 200000 s");
        let phase = g.phase().code();
        let r = g.step(h, &Inputs::default()).unwrap();
        // the autopilot may edit the state after the substep (surface hold, release pitch); the
        // envelope sees the integrator's result, which these edits never move out of bounds
        if let Some(v) = value_of(g.state()) {
            return (g.time_s(), phase, v);
        }
        assert!(!r.finished, "the unconstrained mission never crossed the limit");
    }
}

/// One Petrel-L CGSM cycle flown with RK4: the breach the envelope reports is compared with an
/// independent search substep by substep ([`first_substep`]), which needs RK4's fixed substeps.
fn petrel_mission() -> Config {
    let mut cfg = Config::default();
    cfg.solver.kind = SolverKind::Rk4;
    cfg.autopilot.max_cycles = 1;
    cfg
}

/// Seed 001's KMOU glider with wing case 04 (its own K_M > 0), a much larger positive moment
/// slope (still trimmable within the ±8 cm shifter), no pitch damping at all and both PID gains
/// of the wrong sign: it pitches over within seconds of its release and must fail, naming pitch.
#[test]
fn an_unflyable_glider_ends_with_an_envelope_error_naming_pitch() {
    let mut cfg = Config::for_preset(Preset::Kmou);
    cfg.vehicle.wing_case = 4;
    cfg.vehicle.overrides.k_m = Some(200.0);
    cfg.vehicle.overrides.k_q1 = Some(0.0);
    cfg.vehicle.overrides.k_qv = Some(0.0);
    cfg.vehicle.overrides.k_q2 = Some(0.0);
    // the host's gains, and fly it although the FMU would refuse it
    cfg.autopilot.gains = glider::model::GainSource::Given;
    cfg.autopilot.refuse_unstable = false;
    cfg.autopilot.kp_m_rad = -0.05;
    cfg.autopilot.kd_m_s_rad = -0.1;
    let g0 = Glider::new(&cfg).unwrap();
    assert!(!g0.trim().stable, "the test needs an unstable trim");
    let release_s = {
        let mut g = g0.clone();
        while g.phase().code() != 3 {
            assert!(g.time_s() < 10_000.0, "no dive within 10000 s");
            g.step(cfg.solver.step_s, &Inputs::default()).unwrap();
        }
        g.time_s()
    };
    let (e, g) = *fly(&cfg, 10.0, 10_000.0).expect_err("the unflyable glider must fail");
    let msg = e.to_string();
    eprintln!("{msg}");
    let (quantity, value, limit, time_s, phase) = breach(e);
    assert_eq!(quantity, EnvelopeQuantity::Pitch, "{msg}");
    assert_eq!(limit, cfg.envelope.max_pitch_rad);
    assert!(value > limit && value <= std::f64::consts::PI, "{msg}");
    assert_eq!(phase, 3, "it pitches over in its first dive: {msg}");
    assert!(time_s > release_s && time_s < release_s + 60.0, "released at {release_s} s, breach at {time_s} s");
    // the glider keeps the breaching substep, which the message reports
    assert_eq!((g.time_s(), wrapped_pitch_rad(g.state().theta_rad).abs()), (time_s, value));
    assert!(
        msg.starts_with(&format!("flight envelope left at t = {time_s:.1} s (phase 3 dive): |pitch| = "))
            && msg.contains(&format!("° exceeds envelope.max_pitch = {}°", limit.to_degrees().round())),
        "{msg}"
    );
}

/// Fly `cfg` with the tight limit in place and check the breach is the one an independent,
/// wide-open run finds first: same quantity, time, phase and value, beyond the limit.
fn assert_trips(cfg: &Config, quantity: EnvelopeQuantity, limit: f64, found: (f64, i32, f64)) -> String {
    let (t_first, phase_first, v_first) = found;
    // 10 s communication steps: the breach is found inside the step, at its substep
    let (e, _) = *fly(cfg, 10.0, 40_000.0).expect_err("the tight limit must trip");
    let msg = e.to_string();
    eprintln!("{msg}");
    let (q, value, lim, time_s, phase) = breach(e);
    assert_eq!((q, lim), (quantity, limit), "{msg}");
    assert_eq!((time_s, phase, value), (t_first, phase_first, v_first), "{msg}");
    assert!(msg.contains(quantity.parameter()), "{msg}");
    msg
}

#[test]
fn a_tight_depth_limit_trips_in_the_dive() {
    let mut cfg = petrel_mission();
    cfg.envelope.max_depth_m = Some(500.0);
    let found = first_substep(&cfg, |s| (s.z_m > 500.0).then_some(s.z_m));
    assert!(found.2 > 500.0 && found.2 < 500.1, "{found:?}");
    // 500 m at a little over 0.1 m/s of descent after the 5-minute surface phase
    assert!(found.0 > 2000.0 && found.0 < 6000.0 && found.1 == 3, "{found:?}");
    assert_trips(&cfg, EnvelopeQuantity::Depth, 500.0, found);
}

#[test]
fn a_tight_speed_limit_trips() {
    let mut cfg = petrel_mission();
    cfg.envelope.max_speed_m_s = 0.6; // the dive trim glides at 0.50 m/s
    let speed = |s: &State| s.v1_m_s.hypot(s.v3_m_s);
    let found = first_substep(&cfg, |s| (speed(s) > 0.6).then_some(speed(s)));
    assert!(found.2 > 0.6 && found.2 < 0.61, "{found:?}");
    assert_trips(&cfg, EnvelopeQuantity::Speed, 0.6, found);
}

#[test]
fn a_tight_pitch_limit_trips() {
    let mut cfg = petrel_mission();
    let limit = 18f64.to_radians(); // the mission's setpoints are ±17°
    cfg.envelope.max_pitch_rad = limit;
    let pitch = |s: &State| wrapped_pitch_rad(s.theta_rad).abs();
    let found = first_substep(&cfg, |s| (pitch(s) > limit).then_some(pitch(s)));
    // right after the release at rest at -17°: the pitch-over overshoots the setpoint
    assert!(found.2 > limit && found.2 < 30f64.to_radians() && found.1 == 3, "{found:?}");
    assert_trips(&cfg, EnvelopeQuantity::Pitch, limit, found);
}

/// With the surface threshold at the surface itself the last climb step overshoots it: a
/// shallowest depth just above the surface trips there, as the glider leaves the water.
#[test]
fn leaving_the_water_trips_at_the_surfacing() {
    let mut cfg = petrel_mission();
    cfg.autopilot.surface_depth_m = Some(0.0);
    cfg.envelope.min_depth_m = -1e-3;
    let found = first_substep(&cfg, |s| (s.z_m < -1e-3).then_some(s.z_m));
    assert!(found.2 < -1e-3 && found.2 > -0.2, "{found:?}");
    assert_eq!(found.1, 5, "the climb overshoots the surface: {found:?}");
    assert!(found.0 > 3.0 * 3600.0, "{found:?}");
    let msg = assert_trips(&cfg, EnvelopeQuantity::LeftWater, -1e-3, found);
    assert!(msg.contains("(out of the water)"), "{msg}");
}

/// The default envelope leaves a normal mission alone: Petrel-L flies two CGSM cycles inside it.
#[test]
fn the_default_envelope_leaves_a_normal_mission_alone() {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 2;
    let g = fly(&cfg, 10.0, 80_000.0).unwrap_or_else(|b| panic!("{}", b.0));
    assert_eq!(g.outputs().cycle_count, 2);
}

/// The presets whose default CGSM cycle stays inside the default envelope.
#[test]
fn petrel_kmou_and_leonard_graver_fly_their_default_mission_inside_the_default_envelope() {
    for p in [Preset::PetrelL, Preset::Kmou, Preset::LeonardGraver] {
        let mut cfg = Config::for_preset(p);
        cfg.autopilot.max_cycles = 1;
        let g = fly(&cfg, 10.0, 100_000.0).unwrap_or_else(|b| panic!("{p:?}: {}", b.0));
        assert_eq!(g.outputs().cycle_count, 1, "{p:?}");
    }
}

/// With the derived pitch damping and their designed pitch loops, the SJTU lab glider (once
/// swinging to 82° at its release) and the UTP preset (an unstable trim, once looping at its
/// bottom turn) fly their default missions inside the default envelope.
#[test]
fn sjtu_and_utp_fly_their_default_mission_inside_the_default_envelope() {
    for p in [Preset::SjtuLab, Preset::Utp] {
        let mut cfg = Config::for_preset(p);
        cfg.autopilot.max_cycles = 1;
        let g = fly(&cfg, 10.0, 100_000.0).unwrap_or_else(|b| panic!("{p:?}: {}", b.0));
        assert_eq!(g.outputs().cycle_count, 1, "{p:?}");
    }
}

/// The error-controlled integrator locates a breach as it locates the autopilot's switches: the
/// run ends where the limit is crossed, its value beyond the limit by no more than the quantity
/// changes in the event resolution (10 ms), and near the time RK4's substep search finds.
#[test]
fn the_error_controlled_integrator_locates_the_breach() {
    let pitch_limit = 18f64.to_radians();
    type Value = fn(&State) -> f64;
    let cases: [(EnvelopeQuantity, f64, f64, Value); 3] = [
        (EnvelopeQuantity::Depth, 500.0, 0.01, |s| s.z_m),
        (EnvelopeQuantity::Speed, 0.6, 1e-4, |s| s.v1_m_s.hypot(s.v3_m_s)),
        (EnvelopeQuantity::Pitch, pitch_limit, 0.05f64.to_radians(), |s| wrapped_pitch_rad(s.theta_rad).abs()),
    ];
    for (quantity, limit, margin, value_of) in cases {
        let mut rk4 = petrel_mission();
        let mut ros = petrel_mission();
        ros.solver.kind = SolverKind::Rosenbrock;
        for c in [&mut rk4, &mut ros] {
            match quantity {
                EnvelopeQuantity::Depth => c.envelope.max_depth_m = Some(limit),
                EnvelopeQuantity::Speed => c.envelope.max_speed_m_s = limit,
                _ => c.envelope.max_pitch_rad = limit,
            }
        }
        let (t_rk4, _, _) = first_substep(&rk4, |s| (value_of(s) > limit).then_some(value_of(s)));
        let (e, g) = *fly(&ros, 10.0, 40_000.0).expect_err("the tight limit must trip");
        let msg = e.to_string();
        let (q, value, lim, time_s, _) = breach(e);
        assert_eq!((q, lim), (quantity, limit), "{msg}");
        assert!(value > limit && value < limit + margin, "{msg}: {value} beyond {limit} by more than {margin}");
        assert_eq!((g.time_s(), value_of(g.state())), (time_s, value), "{msg}");
        assert!((time_s - t_rk4).abs() < 1.0, "{msg}: RK4's search finds {t_rk4} s");
        eprintln!("{msg} (RK4's substep search: {t_rk4} s)");
    }
}

/// RK4 overshoots the surface by up to one substep of climb, up to 10 cm
/// ([`leaving_the_water_trips_at_the_surfacing`]); the error-controlled integrator ends the climb
/// where the surface is crossed, to within its event resolution (10 ms, 2 mm of climb), so the
/// same mission with the envelope 1 cm above the surface surfaces without leaving the water.
#[test]
fn the_error_controlled_integrator_surfaces_without_leaving_the_water() {
    let mut cfg = petrel_mission();
    cfg.solver.kind = SolverKind::Rosenbrock;
    cfg.autopilot.surface_depth_m = Some(0.0);
    cfg.envelope.min_depth_m = -0.01;
    let g = fly(&cfg, 10.0, 40_000.0).unwrap_or_else(|b| panic!("{}", b.0));
    assert_eq!(g.outputs().cycle_count, 1);
    assert!(g.state().z_m <= 0.0 && g.state().z_m > -0.005, "surfaced at {} m", g.state().z_m);
    // RK4 on the same mission leaves the water
    cfg.solver.kind = SolverKind::Rk4;
    let (e, _) = *fly(&cfg, 10.0, 40_000.0).expect_err("RK4 overshoots the surface");
    assert_eq!(breach(e).0, EnvelopeQuantity::LeftWater);
}
