//! The guided mode (docs/physics.md §8): the plant set up for the mission as the CGSM would be,
//! the commands from its inputs. Each expectation is the built-in autopilot's own behaviour or a
//! physical identity, not the guided code's output:
//! - it starts where the CGSM starts: at the surface at rest at neutral, on the dive trim's pitch
//!   and movable-mass position, with the pitch loop the CGSM designs for the same mission;
//! - under the pitch hold the plant's loop settles the glide on the setpoint with the trim's
//!   feed-forward, as the CGSM's dive does;
//! - the surface hold keeps the vehicle at rest where it is; its start stops a moving vehicle; its
//!   end releases it at rest at the setpoint pitch;
//! - the communication load is booked as communication energy: power × time;
//! - a saved state carries the new inputs.
use glider::model::{AutopilotMode, Config, Glider, Inputs};
use glider::vehicles::Preset;

fn kmou(mode: AutopilotMode) -> Config {
    let mut c = Config::for_preset(Preset::Kmou);
    c.autopilot.mode = mode;
    c
}

#[test]
fn a_guided_plant_starts_as_the_cgsm_one_with_its_pitch_loop() {
    let (g, c) = (Glider::new(&kmou(AutopilotMode::Guided)).unwrap(), Glider::new(&kmou(AutopilotMode::Cgsm)).unwrap());
    assert_eq!(g.state(), c.state(), "the same start: at rest at the surface, neutral, on the dive trim");
    assert_eq!(g.pitch_loop(), c.pitch_loop(), "the loop designed for the same mission");
    assert_eq!(g.step_s(), c.step_s());
    assert_eq!(g.outputs().phase, 0, "the phase is external: the commands come from the inputs");
    // the external mode starts on the trim of the first glide instead, gliding
    let e = Glider::new(&kmou(AutopilotMode::External)).unwrap();
    assert!(e.state().v1_m_s > 0.1, "{:?}", e.state());
}

#[test]
fn the_pitch_hold_settles_the_glide_on_the_setpoint() {
    let mut g = Glider::new(&kmou(AutopilotMode::Guided)).unwrap();
    let (ap, trim) = (*g.autopilot(), *g.trim());
    let dive = Inputs {
        pitch_hold: true,
        pitch_cmd_rad: ap.dive_pitch_rad,
        movable_mass_cmd_m: ap.ff_dive_m,
        buoyancy_cmd: ap.dive_target - ap.neutral_engine,
        ..Inputs::default()
    };
    for _ in 0..400 {
        g.step(1.0, &dive).unwrap();
    }
    let o = g.outputs();
    assert!(
        (o.pitch_rad - ap.dive_pitch_rad).abs() < 2e-3,
        "pitch {} rad, setpoint {}",
        o.pitch_rad,
        ap.dive_pitch_rad
    );
    // the dive's trim: the same glide the CGSM flies
    assert!((o.speed_m_s - trim.speed_m_s).abs() < 0.01 * trim.speed_m_s, "{} against {}", o.speed_m_s, trim.speed_m_s);
    assert!((o.movable_mass_m - trim.r_p1_m).abs() < 2e-3, "{} against {}", o.movable_mass_m, trim.r_p1_m);
    assert!(o.depth_m > 100.0, "diving: {} m", o.depth_m);
}

#[test]
fn the_surface_hold_stops_holds_and_releases_at_the_setpoint_pitch() {
    let mut g = Glider::new(&kmou(AutopilotMode::Guided)).unwrap();
    let ap = *g.autopilot();
    let glide = Inputs {
        pitch_hold: true,
        pitch_cmd_rad: ap.dive_pitch_rad,
        movable_mass_cmd_m: ap.ff_dive_m,
        buoyancy_cmd: ap.dive_target - ap.neutral_engine,
        ..Inputs::default()
    };
    for _ in 0..60 {
        g.step(1.0, &glide).unwrap();
    }
    assert!(g.state().v1_m_s > 0.1, "gliding: {:?}", g.state());
    let held = Inputs { surface_hold: true, pitch_hold: false, movable_mass_cmd_m: ap.ff_dive_m, ..glide };
    g.step(1.0, &held).unwrap();
    let at = *g.state();
    assert_eq!((at.v1_m_s, at.v3_m_s, at.q_rad_s), (0.0, 0.0, 0.0), "stopped: {at:?}");
    for _ in 0..30 {
        g.step(1.0, &held).unwrap();
    }
    assert_eq!(g.state().z_m, at.z_m, "held at its depth");
    // release at a pitch away from the present one: it starts there, at rest
    let release = Inputs { pitch_cmd_rad: -0.3, ..glide };
    assert!((g.state().theta_rad + 0.3).abs() > 0.05);
    g.step(1e-3, &release).unwrap();
    assert!((g.state().theta_rad + 0.3).abs() < 1e-3, "released at {} rad", g.state().theta_rad);
    assert!(g.state().v1_m_s.abs() < 1e-3, "{:?}", g.state());
}

#[test]
fn the_communication_load_is_booked_as_communication_energy() {
    let mut g = Glider::new(&kmou(AutopilotMode::Guided)).unwrap();
    // held, talking, the pitch loop on: every new input set, for the saved state below
    let talk = Inputs {
        surface_hold: true,
        pitch_hold: true,
        pitch_cmd_rad: -0.2,
        communication_power_w: 4.0,
        ..Inputs::default()
    };
    for _ in 0..100 {
        g.step(1.0, &talk).unwrap();
    }
    let e = g.energy();
    assert!((e.communication_j - 400.0).abs() < 1e-6, "{} J", e.communication_j);
    // and a saved state carries what the inputs were
    let bytes = g.save_state();
    let mut h = Glider::new(&kmou(AutopilotMode::Guided)).unwrap();
    h.restore_state(&bytes).unwrap();
    assert_eq!(h.save_state(), bytes);
    let quiet = Inputs { surface_hold: true, ..Inputs::default() };
    // the restored instance knows the hold was on: clearing the load is no release
    h.step(1.0, &quiet).unwrap();
    assert_eq!(h.state().theta_rad, g.state().theta_rad);
    // and that the loop was on: ending the hold under it releases at the setpoint
    let mut k = Glider::new(&kmou(AutopilotMode::Guided)).unwrap();
    k.restore_state(&bytes).unwrap();
    k.step(1e-3, &Inputs { surface_hold: false, ..talk }).unwrap();
    assert!((k.state().theta_rad + 0.2).abs() < 1e-3, "released at {} rad", k.state().theta_rad);
}
