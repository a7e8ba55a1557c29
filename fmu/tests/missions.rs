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
    // The cycle's bookkeeping against the motion: it started at x = 0, t = 0 and ended within the
    // last 10 s step, during which the glider, surfaced and holding its buoyancy, drifts little.
    assert!(o.x_m > 0.0 && (o.x_m - o.cycle_range_m).abs() < 10.0 * 0.5, "range {} vs x {}", o.cycle_range_m, o.x_m);
    assert!((0.0..=10.0).contains(&(o.time_s - o.cycle_time_s)), "cycle time {} at t = {}", o.cycle_time_s, o.time_s);
    assert!((o.range_per_energy_m_j - o.cycle_range_m / o.cycle_energy_j).abs() < 1e-12 * o.range_per_energy_m_j);
}

/// Seed 000 eq. 28, typed here from the paper: the oil pump's flow at gauge pressure `p_mpa`,
/// mL/min.
fn seed000_pump_flow_ml_min(p_mpa: f64) -> f64 {
    0.0158 * p_mpa.powi(3) - 0.2536 * p_mpa.powi(2) - 0.3487 * p_mpa + 101.9852
}

/// Seed 000 eq. 29, typed here from the paper: the oil pump's electrical power, W.
fn seed000_pump_power_w(p_mpa: f64) -> f64 {
    1.9168 * p_mpa + 22.7191
}

/// Each subsystem's energy over one Petrel-L cycle, derived from the motion alone (the engine's
/// oil volume, the shifter's position, the depth and the time) and the published constants,
/// never from a power or energy output of the model, and then the total:
/// - pump: the pump moves oil at the seed-000 flow `Q(P)` for the seed-000 power `P_pump(P)`,
///   `P = rho0 g z` (the surface density, g = 9.8 m/s² of the preset), so pumping `dV` costs
///   `P_pump / Q dV`;
/// - valve: venting at 24 mL/s for 5 W costs `5 W / 24 mL/s` per mL;
/// - shifter: 6 W at its 2 mm/s top speed costs `3000 J/m` of travel;
/// - hotel: 0.75 W all the time; communication: 1.244 kJ once, at the surfacing.
///
/// Steps of 0.5 s: in one step the depth changes by at most 5 cm (under 0.2 m/s), so the fits'
/// pressure by 5e-4 MPa and the pump's cost per mL by under 3e-5 of itself; the pump and the
/// valve never run in the same step, and the shifter turns round at most once in one. The
/// tolerances follow from that: 1e-4 for the pump and the valve, and for the shifter the travel of
/// one turn-round step at top speed per turn-round counted (sign changes of its motion).
#[test]
fn energies_follow_from_the_motion_and_the_published_fits() {
    let cfg = cgsm_one_cycle();
    assert_eq!(cfg.energy.booking, glider::model::EnergyBooking::Physical);
    let mut g = Glider::new(&cfg).unwrap();
    let mut last = g.outputs();
    assert!(last.depth_m.abs() < 1e-9, "the cycle starts at the surface");
    let rho0 = last.density_kg_m3;
    let dt = 0.5;
    let (mut e_pump, mut e_valve, mut travel, mut turns) = (0.0, 0.0, 0.0, 0u32);
    let mut last_move = 0.0f64;
    loop {
        assert!(g.time_s() < 40_000.0, "the cycle did not end");
        let r = g.step(dt, &Inputs::default()).unwrap();
        let o = g.outputs();
        let dv_m3 = o.engine_state - last.engine_state;
        let p_mpa = rho0 * 9.8 * 0.5 * (o.depth_m + last.depth_m).max(0.0) / 1e6;
        if dv_m3 > 0.0 {
            let q_m3_s = seed000_pump_flow_ml_min(p_mpa) * 1e-6 / 60.0;
            e_pump += seed000_pump_power_w(p_mpa) / q_m3_s * dv_m3;
        } else {
            e_valve += 5.0 / 24e-6 * -dv_m3;
        }
        let dr = o.movable_mass_m - last.movable_mass_m;
        travel += dr.abs();
        if dr * last_move < 0.0 {
            turns += 1;
        }
        if dr != 0.0 {
            last_move = dr;
        }
        last = o;
        if r.finished {
            break;
        }
    }
    let o = last;
    let e_mm = 6.0 / 0.002 * travel;
    let e_hotel = 0.75 * o.time_s;
    let e_comm = 1244.0;
    eprintln!(
        "pump {:.3} J (model {:.3}), valve {:.3} J (model {:.3}), shifter {:.3} J over {turns} turn-rounds (model {:.3}), total {:.3} J (model {:.3})",
        e_pump,
        o.energy_pump_j,
        e_valve,
        o.energy_valve_j,
        e_mm,
        o.energy_movable_mass_j,
        e_pump + e_valve + e_mm + e_hotel + e_comm,
        o.energy_total_j
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(
        e_pump > 1000.0 && rel(o.energy_pump_j, e_pump) < 1e-4,
        "pump {} J, from the motion {e_pump} J",
        o.energy_pump_j
    );
    assert!(
        e_valve > 100.0 && rel(o.energy_valve_j, e_valve) < 1e-4,
        "valve {} J, from the motion {e_valve} J",
        o.energy_valve_j
    );
    // A turn-round inside a step hides at most one step's travel at top speed from `travel`.
    let mm_slack = 6.0 * dt * f64::from(turns + 1);
    assert!(
        e_mm > 10.0 && (o.energy_movable_mass_j - e_mm).abs() <= mm_slack,
        "shifter {} J, from the motion {e_mm} J",
        o.energy_movable_mass_j
    );
    assert!(rel(o.energy_hotel_j, e_hotel) < 1e-9, "hotel {} J", o.energy_hotel_j);
    assert!((o.energy_communication_j - e_comm).abs() < 1e-6, "communication {} J", o.energy_communication_j);
    let total = e_pump + e_valve + e_mm + e_hotel + e_comm;
    let slack = 1e-4 * (e_pump + e_valve) + mm_slack + 1e-6;
    assert!((o.energy_total_j - total).abs() <= slack, "total {} J, from the motion {total} J", o.energy_total_j);
    // The mission ended within its last step; only the hotel load runs after the cycle's end.
    let after = o.energy_total_j - o.cycle_energy_j;
    assert!((0.0..=0.75 * dt + 1e-6).contains(&after), "{after} J after the cycle");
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
    // same trajectory, different booking (to 1e-6: the error control measures the booked
    // energies too, so its steps differ slightly)
    assert!(
        ((a.cycle_range_m - b.cycle_range_m) / a.cycle_range_m).abs() < 1e-6,
        "{} vs {}",
        a.cycle_range_m,
        b.cycle_range_m
    );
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
/// and gives 0.1192 and 0.1234 m/J against the seed's 0.1204 and 0.1316. Flown with the default
/// error-controlled integrator; RK4 at its 0.5 s substep gave group 1 5280 m and 0.0858 m/J,
/// where RK4 at 0.02 s gives 5279.26 m and 0.08575 m/J.
#[test]
fn seed000_table3_cycles_are_longer_with_the_physical_sign() {
    let mut changed = Vec::new();
    // (m_b1, m_b2, pitch, seed time, seed range, model time, model range, model F)
    for (b1, b2, pitch_deg, t_table_min, x_table_m, t_model_min, x_model_m, f_model) in [
        (780e-6, 1060e-6, 17f64, 234.0, 5146.0, "245.0", "5279", "0.0857"),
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
        let got = (format!("{t_min:.1}"), format!("{:.0}", o.cycle_range_m), format!("{:.4}", o.range_per_energy_m_j));
        if got != (t_model_min.into(), x_model_m.into(), f_model.into()) {
            changed
                .push(format!("m_b1 {b1:e}: pinned ({t_model_min}, {x_model_m}, {f_model}), the model gives {got:?}"));
        }
    }
    assert!(changed.is_empty(), "cycle time (min), range (m), F (m/J):\n{}", changed.join("\n"));
}

/// The error-controlled integrator switches from pumping to the climb where the ground vertical
/// speed changes sign (the bottom of the dive), located inside the communication step: at every
/// 1 s communication point the glider still pumping is descending, and the climbing one is
/// ascending (to 0.1 mm/s; the slowest are 1.1 and 0.27 mm/s, where the vertical speed changes by
/// about 2 mm/s a second).
#[test]
fn the_climb_begins_at_the_bottom_of_the_dive() {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    let mut g = Glider::new(&cfg).unwrap();
    let (mut pumping, mut climbing) = (0, 0);
    let (mut worst_pump, mut worst_climb) = (f64::INFINITY, f64::NEG_INFINITY);
    while !g.step(1.0, &Inputs::default()).unwrap().finished {
        let o = g.outputs();
        match g.phase() {
            glider::autopilot::Phase::Pump => {
                pumping += 1;
                worst_pump = worst_pump.min(o.vertical_speed_m_s);
                assert!(
                    o.vertical_speed_m_s > -1e-4,
                    "t {}: pumping while ascending at {} m/s",
                    o.time_s,
                    o.vertical_speed_m_s
                );
            }
            glider::autopilot::Phase::Climb => {
                climbing += 1;
                worst_climb = worst_climb.max(o.vertical_speed_m_s);
                assert!(
                    o.vertical_speed_m_s < 1e-4,
                    "t {}: climbing while descending at {} m/s",
                    o.time_s,
                    o.vertical_speed_m_s
                );
            }
            _ => {}
        }
        assert!(g.time_s() < 40_000.0);
    }
    eprintln!("slowest descent pumping {worst_pump} m/s, slowest ascent climbing {worst_climb} m/s");
    assert!(pumping > 10 && climbing > 1000, "{pumping} s pumping, {climbing} s climbing");
}
