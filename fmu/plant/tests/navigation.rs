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

/// Fly `cfg` until `done` says so (or the mission ends), stepping 30 s; the outputs after each step.
fn fly(
    cfg: &Config,
    until_s: f64,
    mut done: impl FnMut(&glider_plant::model::Outputs) -> bool,
) -> Vec<glider_plant::model::Outputs> {
    let mut g = Glider::new(cfg).unwrap();
    let mut log = vec![];
    while g.time_s() < until_s {
        let r = g.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("t = {}: {e}", g.time_s()));
        log.push(g.outputs());
        if r.finished || done(log.last().unwrap()) {
            break;
        }
    }
    log
}

/// A cross current: `east_m_s` everywhere, the route due north.
fn cross_current_route(east_m_s: f64, correction: bool) -> Config {
    use glider_plant::config::current::CurrentKind;
    let mut cfg = route_mission(Preset::PetrelL, &[(3000.0, 0.0), (6000.0, 0.0)], 150.0);
    cfg.current.kind = CurrentKind::Uniform;
    cfg.current.uniform_y_m_s = east_m_s;
    cfg.nav.current_correction = correction;
    cfg
}

/// The current estimate after a fix is the true depth-averaged current off by exactly the fixes'
/// errors over the interval: the dead reckoning and the true position integrate the same
/// velocity through the water, so with a uniform current `c` they part at `c − c_used`, exactly,
/// and the fix `x + e_k` gives `c_used + (x + e_k − x_dr)/T = c + (e_k − e_{k−1})/T` (the start
/// being known, `e_{−1} = 0`). The bound is then `2 gps.fix_error / T` (`gps.fix_error / T` for the
/// first); the test checks the exact value, which lies inside it.
#[test]
fn the_current_estimate_at_each_fix_is_the_true_current_within_the_fix_error() {
    use glider_plant::navigation::{fix_error_m, GpsConfig};
    let c_true = [0.0, 0.1];
    let cfg = cross_current_route(c_true[1], true);
    let gps = GpsConfig { ..cfg.nav.gps };
    let log = fly(&cfg, 40_000.0, |o| o.nav_fix_count >= 2);
    let fix_at = |k: i32| log.iter().find(|o| o.nav_fix_count == k).unwrap_or_else(|| panic!("no fix {k}"));
    let (f1, f2) = (fix_at(1), fix_at(2));
    let (t1, t2) = (f1.nav_fix_time_s, f2.nav_fix_time_s);
    let (e0, e1) = (fix_error_m(&gps, 0), fix_error_m(&gps, 1));
    for (o, t, de, bound) in [
        (f1, t1, e0, gps.fix_error_m / t1),
        (f2, t2 - t1, [e1[0] - e0[0], e1[1] - e0[1]], 2.0 * gps.fix_error_m / (t2 - t1)),
    ] {
        let est = [o.nav_current_north_m_s, o.nav_current_east_m_s];
        let err = [est[0] - c_true[0], est[1] - c_true[1]];
        let want = [de[0] / t, de[1] / t];
        assert!((err[0] - want[0]).abs() < 1e-9 && (err[1] - want[1]).abs() < 1e-9, "{err:?} vs {want:?} at {t} s");
        assert!(err[0].hypot(err[1]) <= bound && err[0].hypot(err[1]) > 0.0, "{err:?}, bound {bound}");
        eprintln!(
            "fix after {t:.0} s: estimate {est:?} m/s, error {:.2e} m/s, bound {bound:.2e} m/s",
            err[0].hypot(err[1])
        );
    }
    // an exact fix gives the current itself
    let mut exact = cfg.clone();
    exact.nav.gps.fix_error_m = 0.0;
    let o = fly(&exact, 40_000.0, |o| o.nav_fix_count >= 1).pop().unwrap();
    assert!((o.nav_current_east_m_s - c_true[1]).abs() < 1e-9 && o.nav_current_north_m_s.abs() < 1e-9, "{o:?}");
}

/// In a 0.1 m/s current across the route the vehicle reaches every waypoint with the current
/// correction, and misses them without it.
///
/// The vehicle judges a waypoint reached when its own position is within the acceptance radius,
/// so the true distance then is at most the radius plus its navigation error. With the
/// correction and a uniform current that error is, after fix `k`, the fix's own error plus what
/// the estimate's error `(e_k − e_{k−1})/T_k` adds until the next fix: at most
/// `E (1 + 2 T_max / T_min)` over the intervals `T` between fixes (`E` = `gps.fix_error`).
/// Without it, the vehicle does not know it is set downstream, `c` times the time since the last
/// fix, and passes its waypoints farther off than that bound.
#[test]
fn a_cross_current_is_corrected_for_and_missed_without_the_correction() {
    let mut worst = vec![];
    for correction in [true, false] {
        let cfg = cross_current_route(0.1, correction);
        let log = fly(&cfg, 100_000.0, |_| false);
        let o = log.last().unwrap();
        assert_eq!(
            (o.nav_active, o.phase),
            (2, 6),
            "correction {correction}: the mission did not end at its last waypoint"
        );
        // the fixes' times and the intervals between them (the start counts as known)
        let mut times = vec![0.0];
        for w in log.windows(2) {
            if w[1].nav_fix_count > w[0].nav_fix_count {
                times.push(w[1].nav_fix_time_s);
            }
        }
        let intervals: Vec<f64> = times.windows(2).map(|t| t[1] - t[0]).collect();
        let (t_min, t_max) = intervals.iter().fold((f64::INFINITY, 0.0f64), |(a, b), t| (a.min(*t), b.max(*t)));
        let first_reached = log.iter().find(|o| o.nav_active > 0).unwrap().time_s;
        assert!(first_reached > times[1], "the first waypoint was reached before the first fix");
        let e = cfg.nav.gps.fix_error_m;
        let bound = cfg.nav.acceptance_radius_m + e * (1.0 + 2.0 * t_max / t_min);
        let ferry = log
            .iter()
            .filter(|o| o.nav_fix_count > 0 && o.depth_m > 50.0)
            .map(|o| o.nav_ferry_angle_rad.to_degrees())
            .fold(0.0f64, |a, b| a.max(b.abs()));
        let cross = log.iter().filter(|o| o.nav_fix_count > 0).map(|o| o.nav_cross_track_m.abs()).fold(0.0, f64::max);
        eprintln!(
            "correction {correction}: waypoints passed at most {:.0} m off (bound with the correction {bound:.0} m), \
             {:.0} s, {:.1} kJ, largest cross-track after the first fix {cross:.0} m, ferry angle up to {ferry:.1}°, \
             {} fixes {intervals:.0?} s apart",
            o.nav_worst_miss_m,
            o.time_s,
            o.energy_total_j / 1e3,
            o.nav_fix_count
        );
        if correction {
            assert!(o.nav_worst_miss_m <= bound, "{} m > {bound} m", o.nav_worst_miss_m);
            assert!(ferry > 5.0, "no ferry angle: {ferry}°");
        } else {
            assert!(o.nav_worst_miss_m > bound, "{} m <= {bound} m", o.nav_worst_miss_m);
            assert_eq!(ferry, 0.0);
        }
        worst.push(o.nav_worst_miss_m);
    }
}

/// A current the vehicle cannot make headway against ends the run at the first fix that shows
/// it, naming the current and the speed; without the correction (the vehicle does not know),
/// the route's patience ends it.
#[test]
fn a_current_faster_than_the_vehicle_fails_the_route_with_that_reason() {
    use glider_plant::config::current::CurrentKind;
    let mut cfg = route_mission(Preset::PetrelL, &[(0.0, 5000.0)], 150.0);
    cfg.current.kind = CurrentKind::Uniform;
    cfg.current.uniform_y_m_s = -0.6;
    let mut g = Glider::new(&cfg).unwrap();
    let err = loop {
        match g.step(30.0, &Inputs::default()) {
            Ok(_) if g.time_s() < 50_000.0 => {}
            Ok(_) => panic!("no failure by t = {}", g.time_s()),
            Err(e) => break e.to_string(),
        }
    };
    eprintln!("{err}");
    assert!(err.contains("cannot be flown") && err.contains("east -0.6"), "{err}");
    assert_eq!(g.outputs().nav_fix_count, 1, "{err}");
}

#[test]
fn a_bad_gps_configuration_is_refused_at_initialisation() {
    let mut cfg = route_mission(Preset::PetrelL, &[(1000.0, 0.0)], 100.0);
    cfg.nav.gps.acquisition_time_s = 0.0;
    let e = Glider::new(&cfg).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("gps.acquisition_time") && e.contains("0"), "{e}");
    let mut cfg = route_mission(Preset::PetrelL, &[(1000.0, 0.0)], 100.0);
    cfg.nav.gps.fix_error_m = -3.0;
    let e = Glider::new(&cfg).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("gps.fix_error") && e.contains("-3"), "{e}");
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

/// Progress is judged at the GPS fixes, where the vehicle knows where it is: Petrel-L's HGSM
/// (three yo-yos between 100 and 200 m) carried by 0.2 m/s along its first leg passes 4 m from
/// the first waypoint before its first fix, unknown to its dead reckoning, and has to come back
/// against the current. Its first fix, 609 m past the waypoint, is the record; the next, 6488 s
/// later (the interval of three yo-yos), is no better (764 m); it reaches the waypoint by its own
/// position at 17 580 s, before another fix. (Judged by the true closest approach, 4 m, a record it
/// could never beat, the patience failed it at 16 458 s; judged between fixes, 3 h after the
/// record, at 17 327 s, on its way in.)
#[test]
fn a_vehicle_carried_past_its_waypoint_before_a_fix_is_judged_from_its_fixes() {
    use glider_plant::config::current::CurrentKind;
    use glider_plant::model::AutopilotMode;
    let box_m = [(3000.0, 0.0), (3000.0, 3000.0), (0.0, 3000.0), (0.0, 0.0)];
    let mut cfg = route_mission(Preset::PetrelL, &box_m, 150.0);
    cfg.autopilot.mode = AutopilotMode::Hgsm;
    cfg.autopilot.hgsm_top_depth_m = 100.0;
    cfg.autopilot.hgsm_yoyos = 3;
    cfg.current.kind = CurrentKind::Uniform;
    cfg.current.uniform_x_m_s = 0.2;
    let mut g = Glider::new(&cfg).unwrap();
    let (mut passed_at, mut fixes) = (None, vec![]);
    while g.outputs().nav_active == 0 {
        g.step(30.0, &Inputs::default()).unwrap_or_else(|e| panic!("t = {}: {e}", g.time_s()));
        assert!(g.time_s() < 150_000.0, "waypoint 0 not reached by t = {}", g.time_s());
        let o = g.outputs();
        if passed_at.is_none() && (o.x_m - 3000.0).hypot(o.y_m) < 20.0 {
            passed_at = Some(o.time_s);
        }
        if o.nav_fix_count as usize > fixes.len() {
            fixes.push((o.nav_fix_time_s, (o.nav_dr_north_m - 3000.0).hypot(o.nav_dr_east_m)));
        }
    }
    let o = g.outputs();
    eprintln!("passed waypoint 0 at {passed_at:?} s, fixes (time, distance) {fixes:.0?}, reached it (by its own position) at {:.0} s", o.time_s);
    assert!(passed_at.unwrap() < fixes[0].0, "the case no longer passes its waypoint before the first fix");
    assert!(
        o.time_s - fixes[0].0 > cfg.nav.patience_s,
        "it no longer arrives more than the patience after its record: {fixes:?}"
    );
}
