//! Cycles that mean one thing: an HGSM mission is a descent leg, yo-yos and a surfacing leg, each
//! reported apart; `max_cycles` counts the kind asked for and ends the run where that cycle ends;
//! the climb that surfaces has its own, surface-referenced ballast target.

use glider::model::{AutopilotMode, Config, CycleKind, Glider, Inputs};

/// One sample of the trace: time, x, depth, total energy, phase, completed cycles.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    x: f64,
    z: f64,
    e: f64,
    cycles: i32,
}

fn fly(cfg: &Config, dt: f64) -> (Glider, Vec<Sample>) {
    let mut g = Glider::new(cfg).expect("config");
    let o = g.outputs();
    let mut tr = vec![Sample { t: o.time_s, x: o.x_m, z: o.depth_m, e: o.energy_total_j, cycles: o.cycle_count }];
    while g.time_s() < 300_000.0 {
        let r = g.step(dt, &Inputs::default()).expect("step");
        let o = g.outputs();
        tr.push(Sample { t: o.time_s, x: o.x_m, z: o.depth_m, e: o.energy_total_j, cycles: o.cycle_count });
        if r.finished || r.stalled {
            break;
        }
    }
    (g, tr)
}

fn hgsm() -> Config {
    let mut c = Config::default(); // Petrel-L, top depth 331 m, turn 20 m below it, 3 turns per surfacing
    c.autopilot.mode = AutopilotMode::Hgsm;
    c.engine.dive_ballast = Some(400e-6);
    c.engine.climb_ballast = Some(500e-6);
    c
}

/// The trace sample where the completed-cycle count reached `n`.
fn completion(tr: &[Sample], n: i32) -> Sample {
    *tr.iter().find(|s| s.cycles >= n).expect("cycle completed")
}

#[test]
fn max_cycles_of_a_kind_ends_the_run_at_that_cycle_and_reports_it() {
    // two yo-yos: the run is descent, yo-yo, yo-yo and ends at the second yo-yo's turn at depth
    let mut c = hgsm();
    c.autopilot.max_cycles = 2;
    c.autopilot.count_kind = Some(CycleKind::Yoyo);
    let dt = 1.0;
    let (g, tr) = fly(&c, dt);
    let o = g.outputs();
    assert_eq!(o.phase, glider::autopilot::Phase::Finished.code());
    assert_eq!(o.cycle_count, 3, "descent + 2 yo-yos");
    assert_eq!(o.cycle_kind, CycleKind::Yoyo.code());
    let turn = c.autopilot.hgsm_top_depth_m + c.autopilot.hgsm_turn_margin_m;
    assert!((o.depth_m - turn).abs() < 1.0, "ends at the turn at depth, not at the surface: {}", o.depth_m);
    assert!(o.surfacing.time_s == 0.0, "no surfacing leg flown");
    // the yo-yo figures are those of the second yo-yo, from the trace: between the completions
    // of cycles 2 and 3 (within one step of the interpolated crossing)
    let (a, b) = (completion(&tr, 2), completion(&tr, 3));
    let (range, time, energy) = (b.x - a.x, b.t - a.t, b.e - a.e);
    eprintln!(
        "yo-yo: {:.1} m, {:.0} s, {:.0} J (trace {range:.1} m, {time:.0} s, {energy:.0} J); F {:.4} m/J",
        o.yoyo.range_m, o.yoyo.time_s, o.yoyo.energy_j, o.yoyo_range_per_energy_m_j
    );
    let speed = 0.6; // a bound on the ground speed, m/s: one step's worth of range
    assert!((o.yoyo.range_m - range).abs() < 2.0 * speed * dt, "{} vs {range}", o.yoyo.range_m);
    assert!((o.yoyo.time_s - time).abs() < 2.0 * dt, "{} vs {time}", o.yoyo.time_s);
    assert!((o.yoyo.energy_j - energy).abs() < 2.0 * 60.0 * dt, "{} vs {energy}", o.yoyo.energy_j);
    // a yo-yo spans the top-to-bottom band twice: between 2 and 3 km of range at ±17°
    assert!(o.yoyo.range_m > 2000.0 && o.yoyo.range_m < 5000.0, "{}", o.yoyo.range_m);
    // and the descent leg before it is longer in depth, from the surface
    assert!(o.descent.range_m > o.yoyo.range_m, "{} vs {}", o.descent.range_m, o.yoyo.range_m);
    // the trace's turn depths: the shallowest point between the two completions is the turn
    let top = tr.iter().filter(|s| s.t > a.t && s.t < b.t).map(|s| s.z).fold(f64::INFINITY, f64::min);
    assert!(top > c.autopilot.hgsm_top_depth_m, "a yo-yo never surfaces: shallowest {top}");
}

#[test]
fn a_whole_hgsm_mission_reports_descent_yoyos_and_surfacing_apart() {
    let mut c = hgsm();
    c.autopilot.max_cycles = 1;
    c.autopilot.count_kind = Some(CycleKind::Surfacing);
    let (g, tr) = fly(&c, 2.0);
    let o = g.outputs();
    assert_eq!(o.cycle_count, 4, "descent, 2 yo-yos, surfacing (3 turns at depth)");
    assert_eq!(o.cycle_kind, CycleKind::Surfacing.code());
    assert!(o.depth_m < 1.0, "ends at the surface");
    // the surfacing leg carries the communication at the surface: its energy is at least the
    // communication charge, and its time at least the communication time
    assert!(o.surfacing.energy_j > c.energy.communication_energy_j);
    assert!(o.surfacing.time_s > c.energy.communication_time_s);
    // the legs add up to the whole run (time and energy)
    let last = tr.last().unwrap();
    let legs_time = o.descent.time_s + 2.0 * o.yoyo.time_s + o.surfacing.time_s;
    eprintln!(
        "descent {:?} yoyo {:?} surfacing {:?}; run {:.0} s, {:.0} J; deployment F {:.4} m/J",
        o.descent, o.yoyo, o.surfacing, last.t, last.e, o.deployment_range_per_energy_m_j
    );
    // the two yo-yos are alike but not equal: allow their difference
    assert!((legs_time - last.t).abs() < 0.02 * last.t, "{legs_time} vs {}", last.t);
    // deployment figure: descent + 10 yo-yos + surfacing
    let k = c.autopilot.deployment_yoyos as f64;
    let want = (o.descent.range_m + k * o.yoyo.range_m + o.surfacing.range_m)
        / (o.descent.energy_j + k * o.yoyo.energy_j + o.surfacing.energy_j);
    assert!((o.deployment_range_per_energy_m_j - want).abs() < 1e-12);
    assert!(o.deployment_range_per_energy_m_j > 0.0);
}

/// With a small yo-yo climb ballast, referenced to neutral at the 331 m top depth, the glider is
/// still heavy at the surface (it gains buoyancy with depth: neutral at the surface needs more
/// oil than neutral at 331 m), so a surfacing climb with the yo-yo target stalls; the
/// surface-referenced target flies it.
#[test]
fn the_surfacing_climb_has_its_own_surface_referenced_target() {
    let mut c = hgsm();
    c.engine.climb_ballast = Some(390e-6);
    c.autopilot.max_cycles = 1;
    c.autopilot.count_kind = Some(CycleKind::Surfacing);
    // the old behaviour: the surfacing climb to the yo-yo target, i.e. lighter than surface
    // neutral by the climb ballast less the neutral shift between the surface and 331 m
    let g = Glider::new(&c).unwrap();
    let ap = *g.autopilot();
    let shift = g.plant().neutral_engine_state(0.0) - g.plant().neutral_engine_state(c.autopilot.hgsm_top_depth_m);
    eprintln!("neutral shift between the surface and 331 m: {:.1} mL", shift * 1e6);
    assert!(shift > 300e-6 && shift < 600e-6, "Petrel-L's neutral moves by {shift} m3 over 331 m");
    assert!((ap.surfacing_climb_target - (g.plant().neutral_engine_state(0.0) + 390e-6)).abs() < 1e-12);
    let mut yoyo_target = c.clone();
    yoyo_target.engine.surfacing_ballast = Some(390e-6 - shift);
    let (g_old, _) = fly(&yoyo_target, 5.0);
    let o = g_old.outputs();
    assert!(
        o.stalled && o.phase == glider::autopilot::Phase::Climb.code(),
        "the yo-yo target stalls on the surfacing climb"
    );
    assert_eq!(o.cycle_count, 3, "stalled after the descent and two yo-yos");
    let (g_new, _) = fly(&c, 5.0);
    let o = g_new.outputs();
    assert!(!o.stalled, "the surface target surfaces");
    assert_eq!(o.cycle_kind, CycleKind::Surfacing.code());
    assert_eq!(o.cycle_count, 4);
}

/// CGSM is unchanged: every cycle is surface to surface, closed at the surface crossing.
#[test]
fn cgsm_cycles_are_surface_to_surface() {
    let mut c = Config::default();
    c.autopilot.max_cycles = 2;
    let (g, _) = fly(&c, 5.0);
    let o = g.outputs();
    assert_eq!(o.cycle_kind, CycleKind::SurfaceToSurface.code());
    assert_eq!(o.cycle_count, 2);
    assert_eq!(o.deployment_range_per_energy_m_j, o.range_per_energy_m_j);
    assert_eq!(o.yoyo.time_s, 0.0);
}
