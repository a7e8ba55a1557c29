//! Waypoint guidance (docs/physics.md §18): a CGSM mission along a route reaches every waypoint in
//! order, passing within the acceptance radius, and ends at the surfacing after the last; its
//! track stays near the legs (line of sight); a route is refused where the heading loop cannot
//! be designed.

use glider_plant::model::{Config, Glider, Inputs};
use glider_plant::vehicles::Preset;

fn route_mission(preset: Preset, waypoints: &[(f64, f64)], radius_m: f64) -> Config {
    let mut cfg = Config::for_preset(preset);
    cfg.autopilot.dive_depth_m = Some(200.0);
    cfg.nav.count = waypoints.len();
    for (i, (n, e)) in waypoints.iter().enumerate() {
        cfg.nav.north_m[i] = *n;
        cfg.nav.east_m[i] = *e;
    }
    cfg.nav.acceptance_radius_m = radius_m;
    cfg
}

#[test]
fn a_cgsm_mission_flies_a_waypoint_box_and_ends_after_the_last() {
    let box_m = [(1500.0, 0.0), (1500.0, 1500.0), (0.0, 1500.0), (0.0, 0.0)];
    let cfg = route_mission(Preset::PetrelL, &box_m, 150.0);
    let mut g = Glider::new(&cfg).unwrap();
    let (mut reached_at, mut closest) = (vec![], [f64::INFINITY; 4]);
    let mut worst_cross = 0.0f64;
    let mut last = 0;
    while g.time_s() < 200_000.0 {
        let r = g.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("t = {}: {e}", g.time_s()));
        let o = g.outputs();
        for (i, (n, e)) in box_m.iter().enumerate() {
            closest[i] = closest[i].min((o.x_m - n).hypot(o.y_m - e));
        }
        if o.nav_active != last {
            assert_eq!(o.nav_active, last + 1, "waypoints out of order");
            reached_at.push(o.time_s);
            last = o.nav_active;
        }
        if o.nav_active < 4 && o.time_s > 3000.0 {
            worst_cross = worst_cross.max(o.nav_cross_track_m.abs());
        }
        if r.finished {
            break;
        }
    }
    let o = g.outputs();
    assert!(g.outputs().cycle_count > 0);
    assert_eq!(o.nav_active, 4, "reached {reached_at:?}, closest {closest:?}");
    for (i, c) in closest.iter().enumerate() {
        assert!(*c <= 150.0 + 30.0 * 0.6, "waypoint {i}: closest {c} m");
    }
    assert!(o.phase == 6, "the mission did not end after the last waypoint: phase {}", o.phase);
    eprintln!("box of 1.5 km: waypoints reached at {reached_at:?} s, closest {closest:?} m, largest cross-track {worst_cross:.0} m after the first leg's start, {} cycles, {:.0} kJ", o.cycle_count, o.energy_total_j / 1e3);
}

#[test]
fn a_route_on_a_vehicle_without_roll_travel_is_refused() {
    let mut cfg = route_mission(Preset::PetrelL, &[(1000.0, 0.0)], 100.0);
    cfg.vehicle.lateral.roll_travel = Some(0.0);
    let e = Glider::new(&cfg).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("nav.count") && e.contains("heading loop"), "{e}");
}

/// A waypoint the vehicle cannot reach ends the run as a failure naming it, not as a timeout: a
/// 400 m leg needs a sharper turn than Petrel-L makes at its limited roll, and it circles the
/// waypoint at some 280 m; after `nav.patience` without coming closer the step fails.
#[test]
fn a_waypoint_the_vehicle_circles_fails_the_run_after_the_patience() {
    let mut cfg = route_mission(Preset::PetrelL, &[(400.0, 0.0), (400.0, 400.0)], 80.0);
    cfg.nav.patience_s = 4000.0;
    let mut g = Glider::new(&cfg).unwrap();
    let err = loop {
        match g.step(30.0, &Inputs::default()) {
            Ok(_) if g.time_s() < 100_000.0 => {}
            Ok(_) => panic!("no failure by t = {}", g.time_s()),
            Err(e) => break e,
        }
    };
    let text = err.to_string();
    assert!(
        text.contains("no progress") && text.contains("waypoint 1") && text.contains("nav.patience = 4000"),
        "{text}"
    );
    assert!(g.time_s() > 4000.0, "failed at {}", g.time_s());
    eprintln!("{text}");
}

/// With RK4, a route started below the surface takes the lateral substep from its first step:
/// the route's heading loop takes the flight out of the vertical plane although the state is
/// still in it (it once took the vertical plane's substep for that step, and rolled past the
/// envelope's 80° within 5 s).
#[test]
fn an_rk4_route_started_at_depth_takes_the_lateral_substep_from_the_first_step() {
    use glider_plant::model::SolverKind;
    let mut cfg = route_mission(Preset::PetrelL, &[(0.0, 3000.0)], 150.0);
    cfg.solver.kind = SolverKind::Rk4;
    cfg.init.start_depth_m = 50.0;
    let mut g = Glider::new(&cfg).unwrap();
    let planar = g.step_s();
    for _ in 0..400 {
        g.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("t = {}: {e}", g.time_s()));
        assert!(g.outputs().solver_step_s < planar);
    }
    let o = g.outputs();
    assert_eq!(o.nav_active, 1, "the waypoint 3 km east was not reached by t = {}: y = {}", o.time_s, o.y_m);
}

/// A route given as the text `nav.waypoints` flies exactly as the same route given by the
/// indexed parameters: the same outputs and the same saved state, bit for bit, at every
/// communication point of the box mission to its end.
#[test]
fn a_text_route_flies_as_the_same_indexed_route_bit_for_bit() {
    let box_m = [(1500.0, 0.0), (1500.0, 1500.0), (0.0, 1500.0), (0.0, 0.0)];
    let indexed = route_mission(Preset::PetrelL, &box_m, 150.0);
    let mut text = route_mission(Preset::PetrelL, &[], 150.0);
    text.route_text.waypoints = " 1500,0; 1500, 1500;\n0,1.5e3 ; 0,0".into();
    let (mut a, mut b) = (Glider::new(&indexed).unwrap(), Glider::new(&text).unwrap());
    assert!(a.save_state() == b.save_state(), "the initial states differ");
    let mut steps = 0;
    loop {
        let ra = a.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("indexed, t = {}: {e}", a.time_s()));
        let rb = b.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("text, t = {}: {e}", b.time_s()));
        steps += 1;
        assert_eq!(format!("{:?}", a.outputs()), format!("{:?}", b.outputs()), "outputs at t = {}", a.time_s());
        assert!(a.save_state() == b.save_state(), "the saved states differ at t = {}", a.time_s());
        assert_eq!(ra.finished, rb.finished);
        if ra.finished {
            break;
        }
        assert!(a.time_s() < 200_000.0, "the box mission did not end");
    }
    assert_eq!(a.outputs().nav_active, 4, "every waypoint reached");
    eprintln!("text and indexed box routes: {steps} steps of 30 s, the same bits to t = {} s", a.time_s());
}

/// Both ways at once are refused naming both, by the plant as at fmi2ExitInitializationMode.
#[test]
fn a_route_given_both_ways_is_refused_naming_both() {
    let mut cfg = route_mission(Preset::PetrelL, &[(1000.0, 0.0)], 100.0);
    cfg.route_text.waypoints = "1000,0".into();
    let e = Glider::new(&cfg).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("nav.waypoints") && e.contains("nav.count = 1"), "{e}");
    // and a text route that needs the heading loop where none can be designed names the text
    let mut cfg = route_mission(Preset::PetrelL, &[], 100.0);
    cfg.route_text.waypoints = "1000,0".into();
    cfg.vehicle.lateral.roll_travel = Some(0.0);
    let e = Glider::new(&cfg).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("nav.waypoints") && e.contains("heading loop"), "{e}");
}
