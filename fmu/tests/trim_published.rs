//! Steady glides against the published figures (docs/physics.md §6, §9).

use glider::model::{Config, Glider, WaterKind};
use glider::physics::hydrodynamics::seed001_case;
use glider::physics::trim;
use glider::vehicles::Preset;

fn lg() -> Glider {
    Glider::new(&Config::for_preset(Preset::LeonardGraver)).expect("LG config")
}

/// Leonard–Graver reference glider at ∓25°, 0.3 m/s: r_p1 ≈ ±1.983 cm, m_b ≈ 1.047/0.953 kg,
/// theta ≈ ∓22.98°, alpha ≈ ±2.02°.
#[test]
fn leonard_graver_reference_trims() {
    let g = lg();
    let p = g.plant();
    for (xi_deg, sign) in [(-25.0f64, 1.0f64), (25.0, -1.0)] {
        let t = trim::trim_for_glide(p, xi_deg.to_radians(), 0.3, 0.0).unwrap();
        let r_cm = t.r_p1_m * 100.0;
        assert!((r_cm - sign * 1.983).abs() < 0.01, "r_p1 = {r_cm} cm at xi {xi_deg}");
        // water-pump engine state is the ballast mass m_b
        assert!((t.engine_state - (1.0 + sign * 0.0473)).abs() < 5e-4, "m_b = {} kg", t.engine_state);
        assert!((t.m0_kg - sign * 0.0473).abs() < 2e-4, "m0 = {}", t.m0_kg);
        assert!((t.theta_rad.to_degrees() + sign * 22.98).abs() < 0.02, "theta = {}", t.theta_rad.to_degrees());
        assert!((t.alpha_rad.to_degrees() - sign * 2.02).abs() < 0.02, "alpha = {}", t.alpha_rad.to_degrees());
        assert!(t.stable, "LG trim must be stable, max Re = {}", t.max_real_eigenvalue);
    }
}

/// Seed 001 Table 5: speeds from force balance alone within 0.2 % (docs/physics.md §9;
/// rho π r² = 17.67 kg/m, m0 = 17.67 d_p1).
#[test]
fn seed001_table5_speeds() {
    // (case, d_p1 m, glide angle deg, published speed m/s)
    let rows = [
        (1u8, 0.087, -35.1f64, 1.0295f64),
        (2, 0.093, -33.78, 1.033),
        (3, 0.1, -26.5, 0.9535),
        (4, 0.1, -17.7, 0.7464),
        (5, 0.087, -36.0, 1.033),
        (6, 0.087, -35.8, 1.032),
    ];
    for (case, d_p1, xi_deg, v_pub) in rows {
        let mut cfg = Config::for_preset(Preset::Kmou);
        cfg.vehicle.wing_case = case;
        cfg.autopilot.refuse_unstable = false; // the trim statics only
        let g = Glider::new(&cfg).unwrap();
        let p = g.plant();
        let h = seed001_case(case).unwrap();
        assert_eq!(p.hydro.k_l, h.k_l);
        let alpha = trim::alpha_for_glide(&p.hydro, xi_deg.to_radians()).unwrap();
        // the model's own net mass at that piston position (neutral at d_p1 = 0)
        let m0 = p.net_mass_kg(0.0, d_p1);
        assert!((m0 - 17.67 * d_p1).abs() < 1e-9, "m0 {m0}");
        let v = trim::speed_for_net_mass(&p.hydro, alpha, m0, p.g_m_s2);
        let rel = (v - v_pub) / v_pub;
        assert!(rel.abs() < 0.002, "case {case}: V = {v:.4} vs {v_pub} ({:.3} %)", rel * 100.0);
    }
}

/// Petrel-L at 17° pitch glides at ≈19.8° with ≈2.8° angle of attack.
#[test]
fn petrel_glide_at_17_deg_pitch() {
    let g = Glider::new(&Config::default()).unwrap();
    for sign in [-1.0f64, 1.0] {
        let (xi, alpha) = trim::glide_for_pitch(&g.plant().hydro, sign * 17f64.to_radians()).unwrap();
        assert!((xi.to_degrees().abs() - 19.8).abs() < 0.1, "xi = {}", xi.to_degrees());
        assert!((alpha.to_degrees().abs() - 2.8).abs() < 0.1, "alpha = {}", alpha.to_degrees());
        assert!(alpha * xi < 0.0);
    }
    // minimum glide angle ≈ 13.5° (docs/physics.md §6)
    let m = trim::min_glide_angle_rad(&g.plant().hydro, true).to_degrees();
    assert!((m - 13.5).abs() < 0.1, "min glide {m}");
}

/// Petrel-L buoyancy gain at 1000 m: ≈6.4 N with the paper's rho0 = 1021.8 (6.6 N with the fit's
/// own surface density); pump 22.7 W at the surface, 41.9 W at 10 MPa.
#[test]
fn petrel_buoyancy_gain_and_pump_power() {
    use glider::physics::buoyancy_engine::{petrel_pump_power_w, Engine};
    use glider::physics::hull::buoyancy_change_n;
    let g = Glider::new(&Config::default()).unwrap();
    let p = g.plant();
    let (w, h) = (&p.water, &p.hull);
    let v0 = h.volume_m3(0.0, 0.0, w.temperature_c(0.0));
    let v1000 = h.volume_m3(1000.0, w.gauge_pressure_pa(1000.0), w.temperature_c(1000.0));
    let db_paper = buoyancy_change_n(p.g_m_s2, w.density_kg_m3(1000.0), v1000, 1021.8, v0);
    let db_fit = buoyancy_change_n(p.g_m_s2, w.density_kg_m3(1000.0), v1000, w.density_kg_m3(0.0), v0);
    assert!((db_paper - 6.4).abs() < 0.05, "dB = {db_paper}");
    assert!((db_fit - 6.6).abs() < 0.05, "dB = {db_fit}");
    // the same from the plant's net mass at fixed bladder volume
    let e = g.state().engine;
    let dm0 = p.net_mass_kg(0.0, e) - p.net_mass_kg(1000.0, e);
    let expected = db_fit / p.g_m_s2 + (w.density_kg_m3(1000.0) - w.density_kg_m3(0.0)) * e;
    assert!((dm0 - expected).abs() < 1e-9, "{dm0} vs {expected}");
    assert!(matches!(p.engine, Engine::OilBladder(_)));
    // the plant's pump power at the surface and at 10 MPa gauge (rho0 g z = 10 MPa)
    let z10 = 10e6 / (w.density_kg_m3(0.0) * p.g_m_s2);
    let at = |z: f64| p.engine.rate(1e-3, 2e-3, 0.0, p.g_m_s2, z).pump_power_w;
    assert!((at(0.0) - 22.7).abs() < 0.05, "{}", at(0.0));
    assert!((at(z10) - 41.9).abs() < 0.05, "{}", at(z10));
    // 1 L from target the engine runs at full speed (rate law within 1e-5 of its limit)
    assert!((petrel_pump_power_w(10.0) - at(z10)).abs() < 1e-4 * 41.9);
}

/// Stability of each preset's trim is reported (docs/physics.md §4: seed-001 cases 02–04 and UTP
/// have `K_M > 0`). With the KMOU preset's designer geometry the destabilising cases are
/// exactly those with `K_M > 0`, and the report is true to the dynamics: an unstable trim
/// released 0.1° off departs from it, a stable one returns.
#[test]
fn trim_stability_is_reported() {
    for case in 1..=8u8 {
        let mut cfg = Config::for_preset(Preset::Kmou);
        cfg.vehicle.wing_case = case;
        cfg.water.kind = WaterKind::Constant;
        cfg.autopilot.mode = glider::model::AutopilotMode::SteadyGlide;
        cfg.init.start_depth_m = 50.0;
        cfg.init.pitch_offset_rad = 0.1f64.to_radians();
        cfg.autopilot.refuse_unstable = false; // the trim statics only
        let mut g = Glider::new(&cfg).unwrap();
        let t = *g.trim();
        let k_m = g.plant().hydro.k_m;
        eprintln!("KMOU case {case}: K_M = {k_m:.3}/rad stable = {} max Re = {:.4}", t.stable, t.max_real_eigenvalue);
        assert!(t.max_real_eigenvalue.is_finite());
        assert_eq!(t.stable, k_m < 0.0, "case {case}: K_M {k_m}, max Re {}", t.max_real_eigenvalue);
        assert_eq!(g.outputs().trim_stable, t.stable);
        // 12 e-folding times of the fastest-growing (or slowest-decaying) mode
        let t_end = (12.0 / t.max_real_eigenvalue.abs()).min(2000.0);
        let mut off = 0.0f64;
        while g.time_s() < t_end {
            match g.step(0.2, &glider::model::Inputs::default()) {
                Ok(_) => off = (g.state().theta_rad - t.theta_rad).abs(),
                Err(_) => {
                    off = f64::INFINITY;
                    break;
                }
            }
            if off > 0.2 {
                break;
            }
        }
        if t.stable {
            assert!(off < 1e-4, "case {case}: stable trim but pitch is {off} rad off after {t_end} s");
        } else {
            assert!(off > 0.01, "case {case}: unstable trim but pitch only {off} rad off");
        }
    }
}

/// Seed 001 Table 4 (±25°, 0.4 m/s): the piston inputs d_p1 follow from force balance (within
/// 1 %); the shifter inputs d_m1 depend on the unpublished mass geometry and are only reported.
#[test]
fn seed001_table4_piston_inputs() {
    let dive_dp1 = [0.01852, 0.01896, 0.01874, 0.019, 0.01883, 0.01878];
    let climb_dp1 = [-0.01847, -0.01889, -0.01872, -0.01897, -0.01875, -0.01864];
    let dive_dm1 = [0.04036, 0.04522, 0.04858, 0.05255, 0.03163, 0.02498];
    for case in 1..=6u8 {
        let mut cfg = Config::for_preset(Preset::Kmou);
        cfg.vehicle.wing_case = case;
        cfg.autopilot.refuse_unstable = false; // the trim statics only
        let g = Glider::new(&cfg).unwrap();
        let i = (case - 1) as usize;
        for (xi_deg, want) in [(-25.0f64, dive_dp1[i]), (25.0, climb_dp1[i])] {
            let t = trim::trim_for_glide(g.plant(), xi_deg.to_radians(), 0.4, 0.0).unwrap();
            let rel = (t.engine_state - want) / want;
            if xi_deg < 0.0 {
                eprintln!(
                    "case {case}: d_p1 {:.5} m (Table 4 {want}), d_m1 {:.5} m (Table 4 {}; designer geometry)",
                    t.engine_state, t.r_p1_m, dive_dm1[i]
                );
            }
            assert!(rel.abs() < 0.01, "case {case} xi {xi_deg}: d_p1 {} vs {want}", t.engine_state);
        }
    }
}
