//! Autopilot missions: CGSM cycle through all five phases, HGSM below its top depth, stall,
//! energy closure (docs/physics.md §7–8).

use glider::autopilot::Phase;
use glider::model::{AutopilotMode, Config, Glider, Inputs};

/// Run until `max_cycles` are done (or `t_max_s`), recording the phases seen and min/max depth.
/// Panics if the vehicle tumbles (|pitch| ≥ 90°).
pub fn run(cfg: &Config, dt_s: f64, t_max_s: f64) -> (Glider, Vec<i32>, f64, f64) {
    let mut g = Glider::new(cfg).expect("config");
    let mut phases = vec![g.outputs().phase];
    let (mut zmin, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY);
    while g.time_s() < t_max_s {
        let r = g.step(dt_s, &Inputs::default()).expect("step");
        let o = g.outputs();
        if *phases.last().unwrap() != o.phase {
            phases.push(o.phase);
        }
        assert!(
            o.pitch_rad.abs() < std::f64::consts::FRAC_PI_2,
            "tumbled at t = {} s: pitch {} rad",
            o.time_s,
            o.pitch_rad
        );
        zmin = zmin.min(o.depth_m);
        zmax = zmax.max(o.depth_m);
        if r.finished || r.stalled {
            break;
        }
    }
    (g, phases, zmin, zmax)
}

fn cgsm_one_cycle() -> Config {
    let mut cfg = Config::default(); // Petrel-L, 1000 m, seed-000 group 1 (780 g / 1060 g, 17°)
    cfg.autopilot.max_cycles = 1;
    cfg
}

#[test]
fn petrel_cgsm_cycle_runs_all_phases_and_surfaces() {
    let (g, phases, _zmin, zmax) = run(&cgsm_one_cycle(), 10.0, 40_000.0);
    let o = g.outputs();
    eprintln!(
        "phases {phases:?}; t = {:.0} s, range {:.1} m, energy {:.1} J, F {:.4} m/J, zmax {zmax:.1}",
        o.cycle_time_s, o.cycle_range_m, o.cycle_energy_j, o.range_per_energy_m_j
    );
    eprintln!(
        "energy: pump {:.1} valve {:.1} mm {:.1} hotel {:.1} comm {:.1}",
        o.energy_pump_j, o.energy_valve_j, o.energy_movable_mass_j, o.energy_hotel_j, o.energy_communication_j
    );
    assert!(!o.stalled);
    assert_eq!(o.phase, Phase::Finished.code());
    assert_eq!(o.cycle_count, 1);
    let want = [1, 2, 3, 4, 5, 6];
    assert_eq!(phases, want, "phase sequence");
    // pumping starts 50 m above the 1000 m target; the turn comes a few metres below that
    assert!(zmax > 950.0 && zmax < 1000.0, "bottom {zmax}");
    assert!(o.depth_m <= 0.5);
    assert!(o.cycle_range_m > 3000.0 && o.cycle_range_m < 8000.0, "range {}", o.cycle_range_m);
    assert!(o.cycle_time_s > 3.0 * 3600.0 && o.cycle_time_s < 6.0 * 3600.0, "time {}", o.cycle_time_s);
}

#[test]
fn energy_closes() {
    let (g, ..) = run(&cgsm_one_cycle(), 10.0, 40_000.0);
    let o = g.outputs();
    let sum =
        o.energy_pump_j + o.energy_valve_j + o.energy_movable_mass_j + o.energy_hotel_j + o.energy_communication_j;
    assert!((sum - o.energy_total_j).abs() <= 1e-9 * o.energy_total_j);
    assert!((o.energy_communication_j - 1244.0).abs() < 1e-6, "comm {}", o.energy_communication_j);
    assert!((o.energy_hotel_j - 0.75 * o.time_s).abs() < 1e-6 * o.energy_hotel_j);
    // the mission ended within the last 10 s output step; only hotel load runs after it
    assert!(
        (o.energy_total_j - o.cycle_energy_j) >= 0.0 && (o.energy_total_j - o.cycle_energy_j) <= 0.75 * 10.0 + 1e-6
    );
}

#[test]
fn pump_energy_is_the_integral_of_pump_power() {
    // Trapezoid integral of the reported pump power with a fine output step
    let mut g = Glider::new(&cgsm_one_cycle()).unwrap();
    let mut last = g.outputs();
    let mut integral = 0.0;
    let dt = 0.5;
    loop {
        let r = g.step(dt, &Inputs::default()).unwrap();
        let o = g.outputs();
        integral += 0.5 * dt * (last.pump_power_w + o.pump_power_w);
        last = o;
        if r.finished {
            break;
        }
    }
    let e = last.energy_pump_j;
    assert!(e > 1000.0, "pump energy {e}");
    assert!(((integral - e) / e).abs() < 2e-3, "∫P dt = {integral} vs {e}");
}

#[test]
fn hgsm_stays_below_its_top_depth() {
    let mut cfg = Config::default();
    cfg.autopilot.mode = AutopilotMode::Hgsm;
    cfg.autopilot.hgsm_yoyos = 2;
    cfg.autopilot.max_cycles = 3; // two yo-yos then the surfacing climb
    cfg.engine.dive_ballast = Some(450e-6);
    cfg.engine.climb_ballast = Some(550e-6);
    let top = cfg.autopilot.hgsm_top_depth_m;
    let mut g = Glider::new(&cfg).unwrap();
    let mut after_first_bottom = false;
    let mut min_between = f64::INFINITY;
    let mut surfaced = false;
    while g.time_s() < 100_000.0 {
        let r = g.step(10.0, &Inputs::default()).unwrap();
        let o = g.outputs();
        assert!(!o.stalled, "stalled at {} m", o.depth_m);
        // a bottom-heavy glider does not loop at the slow bottom turnaround
        assert!(
            o.pitch_rad.abs() < std::f64::consts::FRAC_PI_2,
            "tumbled at t = {} s, depth {:.1} m, phase {}: pitch {:.1}°",
            o.time_s,
            o.depth_m,
            o.phase,
            o.pitch_rad.to_degrees()
        );
        if o.phase == Phase::Pump.code() {
            after_first_bottom = true;
        }
        let yoyos_left = o.cycle_count < 2;
        if after_first_bottom && yoyos_left {
            min_between = min_between.min(o.depth_m);
        }
        if r.finished {
            surfaced = o.depth_m <= 0.5;
            break;
        }
    }
    eprintln!("HGSM min depth during yo-yos {min_between:.1} m (top {top} m)");
    assert!(min_between >= top, "rose to {min_between} m above the top depth {top} m");
    assert!(min_between < top + 60.0);
    assert!(surfaced, "HGSM must surface at the end");
}

/// With the physical sign of the buoyancy gain, m_b1 = 660 g (seed 000's lower side bound, here
/// 660 mL) leaves too little driving force at the bottom of a 1000 m dive (docs/physics.md §8): the
/// glider stalls there, short of the pump-start depth; 700 mL still reaches it.
#[test]
fn too_little_dive_ballast_stalls() {
    let mut cfg = cgsm_one_cycle();
    cfg.engine.dive_ballast = Some(660e-6);
    cfg.autopilot.stall_time_s = 600.0;
    let (g, _, _, zmax) = run(&cfg, 10.0, 40_000.0);
    let o = g.outputs();
    assert!(o.stalled, "expected a stall, zmax {zmax}");
    assert!(zmax > 800.0 && zmax < 950.0, "stall depth {zmax}");
    assert!(o.net_buoyancy_n.abs() < 0.05, "stalled where the net force vanishes: {} N", o.net_buoyancy_n);
    cfg.engine.dive_ballast = Some(700e-6);
    let (g, _, _, zmax) = run(&cfg, 10.0, 40_000.0);
    assert!(!g.outputs().stalled && zmax > 950.0, "700 mL: zmax {zmax}");
}

/// Every preset with a statically stable trim flies its own default CGSM cycle (its engine
/// kind, depth and setpoints). The UTP set (seed 004, K_M > 0) has an unstable open-loop trim,
/// reported as such; its designed pitch loop flies it (fmu/tests/every_preset_flies.rs).
#[test]
fn every_stable_preset_completes_a_cgsm_cycle() {
    use glider::vehicles::Preset;
    let utp = Glider::new(&Config::for_preset(Preset::Utp)).unwrap();
    assert!(!utp.trim().stable && utp.outputs().trim_max_real_eigenvalue > 0.0);
    for p in [Preset::PetrelL, Preset::Kmou, Preset::SjtuLab, Preset::LeonardGraver] {
        let mut cfg = Config::for_preset(p);
        cfg.autopilot.max_cycles = 1;
        let (g, phases, _, zmax) = run(&cfg, 5.0, 100_000.0);
        let o = g.outputs();
        eprintln!(
            "{p:?}: phases {phases:?} bottom {zmax:.1} m, cycle {:.0} s, range {:.1} m, energy {:.0} J, F {:.4} m/J, trim stable {}",
            o.cycle_time_s, o.cycle_range_m, o.cycle_energy_j, o.range_per_energy_m_j, o.trim_stable
        );
        assert!(!o.stalled, "{p:?} stalled");
        assert_eq!(phases, [1, 2, 3, 4, 5, 6], "{p:?}");
        assert!(o.cycle_range_m > 0.0 && o.range_per_energy_m_j > 0.0);
    }
}

/// Seed 000's "paper" booking charges only m_b1 through the valve and m_b2 through the pump;
/// the physical booking charges what the engine really moves (m_b1 + m_b2 each way after the
/// first dive, and here the first dive from neutral vents only m_b1).
#[test]
fn paper_booking_charges_less_pump_energy_than_physical() {
    let mut phys = Config::default();
    phys.autopilot.max_cycles = 2;
    let mut paper = phys.clone();
    paper.energy.booking = glider::model::EnergyBooking::Paper;
    let (gp, ..) = run(&phys, 10.0, 80_000.0);
    let (gq, ..) = run(&paper, 10.0, 80_000.0);
    let (a, b) = (gp.outputs(), gq.outputs());
    eprintln!(
        "cycle 2 physical: pump {:.0} J valve {:.0} J total {:.0} J F {:.4} m/J | paper: pump {:.0} J valve {:.0} J total {:.0} J F {:.4} m/J",
        a.energy_pump_j, a.energy_valve_j, a.cycle_energy_j, a.range_per_energy_m_j, b.energy_pump_j, b.energy_valve_j, b.cycle_energy_j, b.range_per_energy_m_j
    );
    // same trajectory, different booking
    assert_eq!(a.cycle_range_m, b.cycle_range_m);
    assert!(b.energy_pump_j < 0.75 * a.energy_pump_j);
    assert!(b.energy_valve_j < a.energy_valve_j);
    assert!(b.range_per_energy_m_j > a.range_per_energy_m_j);
    // per-cycle attitude charge books 3.08 kJ per completed cycle
    let mut att = Config::default();
    att.autopilot.max_cycles = 2;
    att.energy.attitude = glider::model::AttitudeEnergy::PerCycle;
    let (ga, ..) = run(&att, 10.0, 80_000.0);
    assert!((ga.outputs().energy_movable_mass_j - 2.0 * 3080.0).abs() < 1e-9);
}

/// The TEOS-10 table water model and the generic hull compression run a full cycle.
#[test]
fn teos10_water_and_generic_hull_run() {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    cfg.water.kind = glider::model::WaterKind::Teos10Table;
    cfg.water.table_count = 4;
    cfg.water.table_depth_m[..4].copy_from_slice(&[0.0, 100.0, 500.0, 1000.0]);
    cfg.water.table_temperature_c[..4].copy_from_slice(&[28.0, 20.0, 8.0, 4.5]);
    cfg.water.table_salinity_g_kg[..4].copy_from_slice(&[34.2, 34.6, 34.5, 34.6]);
    cfg.hull.compression = glider::model::CompressionKind::Generic;
    cfg.hull.eps_p_per_pa = 2.5e-10;
    let (g, phases, _, _) = run(&cfg, 10.0, 40_000.0);
    let o = g.outputs();
    assert_eq!(phases, [1, 2, 3, 4, 5, 6]);
    assert!(o.density_kg_m3 > 1020.0 && o.density_kg_m3 < 1024.0, "{}", o.density_kg_m3);
}

/// Seed 000 Table 3 (simulation: group 1 234 min / 5146 m / 0.1204 m/J, group 2 287 min /
/// 5635 m / 0.1316 m/J) was matched with the unphysical sign of the buoyancy change; the
/// physically signed model glides slower near the bottom, so its cycles are longer (docs/physics.md
/// §2): +4.7 % and +21.5 % in time, +2.6 % and +2.3 % in range. The model's numbers are pinned
/// two-sided at the precision they are quoted (0.1 min, 1 m, 0.0001 m/J), so any change to the
/// model that moves them shows here; the seed's beside them. F here books the model's default
/// energy (every device, 0.75 W sensors); the Table 3 study (docs/studies.md §2) books the paper's
/// and gives 0.1192 and 0.1234 m/J against the seed's 0.1204 and 0.1316.
#[test]
fn seed000_table3_cycles_are_longer_with_the_physical_sign() {
    // (m_b1, m_b2, pitch, seed time, seed range, model time, model range, model F)
    for (b1, b2, pitch_deg, t_table_min, x_table_m, t_model_min, x_model_m, f_model) in [
        (780e-6, 1060e-6, 17f64, 234.0, 5146.0, "245.0", "5280", "0.0858"),
        (690e-6, 980e-6, 15f64, 287.0, 5635.0, "348.7", "5762", "0.0931"),
    ] {
        let mut cfg = Config::default();
        cfg.autopilot.max_cycles = 2; // the second cycle starts oil-balanced
        cfg.engine.dive_ballast = Some(b1);
        cfg.engine.climb_ballast = Some(b2);
        cfg.autopilot.dive_pitch_rad = Some(-pitch_deg.to_radians());
        cfg.autopilot.climb_pitch_rad = Some(pitch_deg.to_radians());
        let (g, ..) = run(&cfg, 10.0, 100_000.0);
        let o = g.outputs();
        let t_min = o.cycle_time_s / 60.0;
        eprintln!(
            "m_b1 {b1:e} m³: cycle {t_min:.1} min (Table 3: {t_table_min}), range {:.0} m (Table 3: {x_table_m}), F {:.4} m/J",
            o.cycle_range_m, o.range_per_energy_m_j
        );
        assert!(!o.stalled && o.cycle_count == 2);
        assert!(t_min > t_table_min, "cycle {t_min} min should exceed Table 3's {t_table_min}");
        // Pinned as quoted: the printed digits must not change.
        assert_eq!(format!("{t_min:.1}"), t_model_min, "cycle time, min");
        assert_eq!(format!("{:.0}", o.cycle_range_m), x_model_m, "range, m");
        assert_eq!(format!("{:.4}", o.range_per_energy_m_j), f_model, "F, m/J");
    }
}
