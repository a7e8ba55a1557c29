//! Dynamics: release off trim settles on the trim (stable presets), full vs simplified agree on
//! steady glides, currents (uniform: ground velocity only; shear: docs/physics.md §5), state
//! save/restore, determinism.

use glider::model::{
    AutopilotMode, CompressionKind, Config, CurrentKind, DynamicsKind, Glider, Inputs, StateError, WaterKind,
};
use glider::physics::dynamics::{solve_arrow3, Commands, Plant, ShifterCommand, State};
use glider::physics::hydrodynamics::HydroCoeffs;
use glider::solver::{rk4_step, SolverKind};
use glider::vehicles::Preset;

/// SteadyGlide from `start_depth_m`, released `offset_deg` off the trim pitch, in depth-independent
/// water (constant density, rigid hull) so the trim is the same all the way down.
fn steady(preset: Preset, wing_case: u8, offset_deg: f64) -> Config {
    let mut cfg = Config::for_preset(preset);
    cfg.vehicle.wing_case = wing_case;
    cfg.water.kind = WaterKind::Constant;
    cfg.hull.compression = CompressionKind::None;
    cfg.autopilot.mode = AutopilotMode::SteadyGlide;
    cfg.init.start_depth_m = 50.0;
    cfg.init.pitch_offset_rad = offset_deg.to_radians();
    cfg
}

fn run_for(g: &mut Glider, t_s: f64) {
    while g.time_s() < t_s - 1e-9 {
        g.step(10.0, &Inputs::default()).expect("step");
    }
}

/// Every preset's open-loop stability is known before the model runs: the published pitch-moment
/// slope `K_M` is negative (restoring) for Petrel-L, Leonard–Graver, SJTU and the KMOU wing cases
/// 01, 05, 06, and positive for KMOU 02 (seed 001 Table 3) and UTP (seed 004, `K_M = +2.442`;
/// docs/physics.md §4 and §10). A stable one released 5° off its trim must settle on it; an
/// unstable one must be refused for a steady glide (which holds the actuators) and its trim must
/// be unstable. Neither may turn into the other.
#[test]
fn released_off_trim_settles_on_trim_for_stable_presets() {
    let cases = [
        (Preset::PetrelL, 1u8, true),
        (Preset::LeonardGraver, 1, true),
        (Preset::SjtuLab, 1, true),
        (Preset::Kmou, 5, true),
        (Preset::Kmou, 6, true),
        (Preset::Utp, 1, false),
        (Preset::Kmou, 1, true),
        (Preset::Kmou, 2, false),
    ];
    for (preset, case, stable) in cases {
        let cfg = steady(preset, case, 5.0);
        let mut g = match Glider::new(&cfg) {
            Ok(g) => {
                assert!(stable, "{preset:?}/{case}: an open-loop unstable trim was flown in a steady glide");
                g
            }
            Err(e) => {
                let mut fly = cfg.clone();
                fly.autopilot.refuse_unstable = false;
                let t = *Glider::new(&fly).unwrap().trim();
                assert!(!stable, "{preset:?}/{case}: a stable trim was refused: {e}");
                assert!(!t.stable && e.to_string().contains("open-loop unstable"), "{preset:?}/{case}: {e}");
                continue;
            }
        };
        let t = *g.trim();
        eprintln!(
            "{preset:?} case {case}: trim theta {:.3}° V {:.3} m/s stable {} max Re {:.4}",
            t.theta_rad.to_degrees(),
            t.speed_m_s,
            t.stable,
            t.max_real_eigenvalue
        );
        assert!(t.stable, "{preset:?}/{case}: the trim is unstable (max Re {})", t.max_real_eigenvalue);
        // settle: 14 time constants of the slowest mode, at least 600 s
        let t_end = (14.0 / -t.max_real_eigenvalue).clamp(600.0, 20_000.0);
        run_for(&mut g, t_end.ceil());
        let o = g.outputs();
        assert!(
            (o.pitch_rad - t.theta_rad).abs() < 1e-6,
            "{preset:?}/{case}: pitch {} vs trim {} after {t_end} s",
            o.pitch_rad,
            t.theta_rad
        );
        assert!(
            (o.speed_m_s - t.speed_m_s).abs() < 1e-6,
            "{preset:?}/{case}: speed {} vs {}",
            o.speed_m_s,
            t.speed_m_s
        );
        assert!((o.alpha_rad - t.alpha_rad).abs() < 1e-6);
    }
}

/// External mode on a steady glide, then the movable-mass command steps by 4 mm: the mass moves
/// (`r_p1' != 0`), so the full form (servo-mass `u = dP/dt`) and the simplified seed-001 form
/// (no `r_p1'`, `r_p1''` terms) differ during the transient, and both settle onto the same new
/// steady glide (docs/physics.md §5). In a steady glide with the shifter at rest the two forms are
/// identical by construction, so the transient is what makes this comparison able to fail.
#[test]
fn full_and_simplified_dynamics_agree_on_steady_glides() {
    for (preset, case) in [(Preset::PetrelL, 1u8), (Preset::LeonardGraver, 1), (Preset::Kmou, 6)] {
        let mut a = steady(preset, case, 0.0);
        a.autopilot.mode = AutopilotMode::External;
        a.dynamics = DynamicsKind::Full;
        let mut b = a.clone();
        b.dynamics = DynamicsKind::Simplified;
        let (mut ga, mut gb) = (Glider::new(&a).unwrap(), Glider::new(&b).unwrap());
        let t = *ga.trim();
        let inp = Inputs {
            movable_mass_cmd_m: t.r_p1_m + 0.004,
            buoyancy_cmd: t.engine_state - ga.autopilot().neutral_engine,
            ..Default::default()
        };
        let mut max_dq: f64 = 0.0;
        while ga.time_s() < 3000.0 - 1e-9 {
            ga.step(1.0, &inp).unwrap();
            gb.step(1.0, &inp).unwrap();
            max_dq = max_dq.max((ga.state().q_rad_s - gb.state().q_rad_s).abs());
        }
        let (oa, ob) = (ga.outputs(), gb.outputs());
        eprintln!(
            "{preset:?}: max |q_full - q_simpl| {max_dq:.3e} rad/s; final pitch {:.4}° (trim {:.4}°)",
            oa.pitch_rad.to_degrees(),
            t.theta_rad.to_degrees()
        );
        assert!(max_dq > 1e-7, "{preset:?}: the r_p1' terms left no trace ({max_dq:e})");
        assert!(
            (oa.movable_mass_m - inp.movable_mass_cmd_m).abs() < 1e-9,
            "{preset:?}: shifter did not reach its command"
        );
        assert!((oa.pitch_rad - t.theta_rad).abs() > 1e-3, "{preset:?}: the new glide must differ from the old trim");
        assert!((oa.pitch_rad - ob.pitch_rad).abs() < 1e-8, "{preset:?}: {} vs {}", oa.pitch_rad, ob.pitch_rad);
        assert!((oa.speed_m_s - ob.speed_m_s).abs() < 1e-8);
        assert!((oa.glide_angle_rad - ob.glide_angle_rad).abs() < 1e-8);
        assert!(oa.pitch_rate_rad_s.abs() < 1e-9 && ob.pitch_rate_rad_s.abs() < 1e-9);
    }
}

/// Body-frame impulse `p = M v + P_p` (M without the movable mass), angular impulse
/// `J2 q + (r_p × P_p)_y`, rotated into the inertial frame; the angular one about the inertial
/// origin. For the Leonard–Graver equations these are Kirchhoff's integrals.
fn inertial_impulse(p: &Plant, s: &State, r_p1_dot: f64) -> [f64; 3] {
    let rho = p.water.density_kg_m3(s.z_m);
    let mp = p.mass_props(s.z_m, rho, p.water.gauge_pressure_pa(s.z_m), p.water.temperature_c(s.z_m), s.engine);
    let (m1, m3) = (mp.m_rigid_kg + p.m_f1_kg, mp.m_rigid_kg + p.m_f3_kg);
    let (v1, v3, q, r1, r3) = (s.v1_m_s, s.v3_m_s, s.q_rad_s, s.r_p1_m, p.r_p3_m);
    let pp1 = p.m_mm_kg * (v1 + q * r3 + r_p1_dot);
    let pp3 = p.m_mm_kg * (v3 - q * r1);
    let (b1, b3) = (m1 * v1 + pp1, m3 * v3 + pp3);
    let (st, ct) = s.theta_rad.sin_cos();
    let (px, pz) = (b1 * ct + b3 * st, -b1 * st + b3 * ct);
    let h = mp.j2_kg_m2 * q + (r3 * pp1 - r1 * pp3);
    // (X × P)_y = z P_x - x P_z in (x, z) with z down and y = z × x
    [px, pz, h + s.z_m * px - s.x_m * pz]
}

/// Without hydrodynamic forces and gravity the full equations (docs/physics.md §5, the movable mass
/// driven by its servo law, `u = dP/dt` substituted) must conserve the inertial linear and
/// angular impulse while the mass moves: this checks the Coriolis signs (`-m3 v3 q - P3 q`,
/// `+m1 v1 q + P1 q`), the `-(r_p1 P1 + r_p3 P3) q` and Munk terms and the 3×3 solve
/// independently of the code's own formulas. The simplified form drops `r_p1'`, `r_p1''` and
/// must visibly fail. With gravity back on, `P_z` grows at `m0 g` and `P_x` stays.
#[test]
fn full_dynamics_conserve_impulse_without_external_forces() {
    let g0 = Glider::new(&steady(Preset::PetrelL, 1, 0.0)).unwrap();
    let mut p: Plant = g0.plant().clone();
    p.g_m_s2 = 0.0;
    p.hydro =
        HydroCoeffs { k_l0: 0.0, k_l: 0.0, k_d0: 0.0, k_d: 0.0, k_m0: 0.0, k_m: 0.0, k_q1: 0.0, k_qv: 0.0, k_q2: 0.0 };
    let start = State {
        z_m: 100.0,
        theta_rad: -0.3,
        q_rad_s: 0.002,
        v1_m_s: 0.5,
        v3_m_s: 0.02,
        r_p1_m: -0.01,
        engine: g0.state().engine,
        ..Default::default()
    };
    let commands = Commands::held;
    let fixed = commands(ShifterCommand::Fixed(0.03), start.engine);
    let pid = commands(
        ShifterCommand::Pid {
            setpoint_rad: -0.25,
            feedforward_m: 0.0,
            kp_m_rad: 0.01,
            ki_m_rad_s: 1e-4,
            kd_m_s_rad: 0.01,
        },
        start.engine,
    );
    // worst relative drift of the three integrals over 30 s (h = 0.02 s; without hydrodynamics
    // the Munk moment soon tumbles the hull, which is fine for the check but saturates the PID)
    let drift = |p: &Plant, cmd: &Commands| -> (f64, f64) {
        let (mut s, h) = (start, 0.02);
        let i0 = inertial_impulse(p, &s, p.derivative(&s, cmd).0.r_p1_m);
        let (mut worst, mut moved) = (0.0f64, 0.0f64);
        for _ in 0..1500 {
            s = rk4_step(p, &s, cmd, h);
            let (d, aux) = p.derivative(&s, cmd);
            assert!(aux.r_p1_cmd_m.abs() < p.shifter.travel_m, "command saturated: {}", aux.r_p1_cmd_m);
            moved = moved.max(d.r_p1_m.abs());
            let i = inertial_impulse(p, &s, d.r_p1_m);
            let scale = i0[0].hypot(i0[1]);
            for j in 0..3 {
                worst = worst.max((i[j] - i0[j]).abs() / scale);
            }
        }
        (worst, moved)
    };
    for (name, cmd) in [("fixed", &fixed), ("pid", &pid)] {
        let (full, moved) = drift(&p, cmd);
        let mut ps = p.clone();
        ps.dynamics = DynamicsKind::Simplified;
        let (simpl, _) = drift(&ps, cmd);
        eprintln!("{name}: relative impulse drift full {full:.2e}, simplified {simpl:.2e}, max |r_p1'| {moved:.2e}");
        assert!(moved > 1e-3, "{name}: the mass must move");
        assert!(full < 1e-7, "{name}: full dynamics drift {full:e}");
        assert!(simpl > 1e-3, "{name}: simplified drift {simpl:e} (the check must see it)");
    }
    // gravity and buoyancy: a 0.5 kg heavy vehicle, no hydrodynamics
    let mut pg = p.clone();
    pg.g_m_s2 = g0.plant().g_m_s2;
    let mut heavy = start;
    heavy.engine = pg.engine_state_for_net_mass(0.0, 0.5);
    let gworst = {
        let cmd = commands(ShifterCommand::Fixed(0.03), heavy.engine);
        let (mut s, h) = (heavy, 0.02);
        let i0 = inertial_impulse(&pg, &s, pg.derivative(&s, &cmd).0.r_p1_m);
        let m0g = pg.net_mass_kg(s.z_m, s.engine) * pg.g_m_s2;
        assert!((m0g - 0.5 * pg.g_m_s2).abs() < 1e-9);
        assert!(pg.derivative(&s, &cmd).0.engine == 0.0, "engine must hold");
        let mut worst = 0.0f64;
        for k in 1..=1500 {
            s = rk4_step(&pg, &s, &cmd, h);
            let d = pg.derivative(&s, &cmd).0;
            let i = inertial_impulse(&pg, &s, d.r_p1_m);
            worst = worst.max((i[0] - i0[0]).abs()).max((i[1] - i0[1] - m0g * k as f64 * h).abs());
        }
        worst
    };
    // P_z reaches ≈150 N·s in 30 s: 1e-5 N·s is 1e-7 relative
    assert!(gworst < 1e-5, "with gravity: impulse off by {gworst} N·s");
}

#[test]
fn uniform_current_changes_ground_velocity_only() {
    // exactly with RK4; to 1e-9 with the error-controlled integrator, whose error norm weighs
    // the position the current changes, so that its steps differ in the last digits
    for (kind, tol) in [(SolverKind::Rk4, 0.0), (SolverKind::Rosenbrock, 1e-9)] {
        uniform_current_leaves_the_flow_through_the_water(kind, tol);
    }
}

fn uniform_current_leaves_the_flow_through_the_water(kind: SolverKind, tol: f64) {
    let mut base = steady(Preset::LeonardGraver, 1, 4.0);
    base.solver.kind = kind;
    let mut cur = base.clone();
    cur.current.kind = CurrentKind::Uniform;
    cur.current.uniform_x_m_s = 0.2;
    cur.current.uniform_z_m_s = 0.05;
    let (mut g0, mut g1) = (Glider::new(&base).unwrap(), Glider::new(&cur).unwrap());
    // the same uniform current given as the external input instead
    let mut g2 = Glider::new(&base).unwrap();
    let inp = Inputs { current_add_x_m_s: 0.2, current_add_z_m_s: 0.05, ..Default::default() };
    let t = 1000.0;
    while g0.time_s() < t {
        g0.step(10.0, &Inputs::default()).unwrap();
        g1.step(10.0, &Inputs::default()).unwrap();
        g2.step(10.0, &inp).unwrap();
    }
    let (s0, s1, s2) = (g0.state(), g1.state(), g2.state());
    let same = |a: f64, b: f64| (a - b).abs() <= tol * b.abs().max(1e-3);
    for s in [s1, s2] {
        assert!(same(s.theta_rad, s0.theta_rad), "{kind:?}: {} vs {}", s.theta_rad, s0.theta_rad);
        assert!(same(s.v1_m_s, s0.v1_m_s) && same(s.v3_m_s, s0.v3_m_s), "{kind:?}");
        assert!(same(s.q_rad_s, s0.q_rad_s), "{kind:?}: {} vs {}", s.q_rad_s, s0.q_rad_s);
        assert!((s.x_m - s0.x_m - 0.2 * t).abs() < 1e-6, "x {} vs {}", s.x_m, s0.x_m);
        assert!((s.z_m - s0.z_m - 0.05 * t).abs() < 1e-6);
    }
    let o = g1.outputs();
    assert!(
        (o.current_x_m_s - 0.2).abs() < 1e-15
            && (o.horizontal_speed_m_s - g0.outputs().horizontal_speed_m_s - 0.2).abs() < 1e-9
    );
}

#[test]
fn shear_profile_changes_the_relative_flow_as_section_5_says() {
    // Petrel-L, constant water; a linear shear c_x = 0.1 + 1e-3 z between 0 and 1000 m, c_z = 0.
    let mut cfg = steady(Preset::PetrelL, 1, 0.0);
    cfg.current.kind = CurrentKind::Profile;
    cfg.current.profile_count = 2;
    cfg.current.profile_depth_m[..2].copy_from_slice(&[0.0, 1000.0]);
    cfg.current.profile_cx_m_s[..2].copy_from_slice(&[0.1, 1.1]);
    let sheared = Glider::new(&cfg).unwrap();
    let flat = Glider::new(&steady(Preset::PetrelL, 1, 0.0)).unwrap();
    let p = sheared.plant();
    let s: State = *sheared.state(); // on the dive trim at 50 m
    let cmd = Commands { book_pump: 1.0, book_valve: 1.0, ..Commands::held(ShifterCommand::Fixed(s.r_p1_m), s.engine) };
    let (d_flat, _) = flat.plant().derivative(&s, &cmd);
    let (d_shear, aux) = p.derivative(&s, &cmd);
    assert!((aux.current.cx_m_s - 0.15).abs() < 1e-12 && (aux.current.dcx_dz_1_s - 1e-3).abs() < 1e-15);
    // on the trim the no-shear accelerations vanish
    assert!(d_flat.v1_m_s.abs() < 1e-9 && d_flat.v3_m_s.abs() < 1e-9 && d_flat.q_rad_s.abs() < 1e-9);
    // expected: forces -m_v s z_r', pitch -m_mm z_r' (r_p3 s1 - r_p1 s3), s = R^T (dcx/dz, 0)
    let (st, ct) = s.theta_rad.sin_cos();
    let shear = 1e-3;
    let (s1, s3) = (shear * ct, shear * st);
    let zr = -s.v1_m_s * st + s.v3_m_s * ct;
    let m_rigid = p.m_h_kg + p.trim_mass.mass_kg; // oil bladder: no ballast water
    let m_v = m_rigid + p.m_mm_kg;
    let (m1, m3) = (m_rigid + p.m_f1_kg, m_rigid + p.m_f3_kg);
    let mm = p.m_mm_kg;
    let j2 = p.j2_kg_m2 + p.trim_mass.mass_kg * (p.trim_mass.r1_m.powi(2) + p.trim_mass.r3_m.powi(2));
    // pitch damping (K_q1 + K_qV V) on q - ½ dcx/dz, q = 0 on the trim
    let speed = s.v1_m_s.hypot(s.v3_m_s);
    let q_rel = -0.5 * shear;
    let dm = (p.hydro.k_q1 + p.hydro.k_qv * speed) * q_rel + p.hydro.k_q2 * q_rel * q_rel.abs();
    let x = solve_arrow3(
        m1 + mm,
        mm * p.r_p3_m,
        m3 + mm,
        -mm * s.r_p1_m,
        mm * p.r_p3_m,
        -mm * s.r_p1_m,
        j2 + mm * (p.r_p3_m.powi(2) + s.r_p1_m.powi(2)),
        -m_v * s1 * zr,
        -m_v * s3 * zr,
        -mm * zr * (p.r_p3_m * s1 - s.r_p1_m * s3) + dm,
    );
    let got = [d_shear.v1_m_s - d_flat.v1_m_s, d_shear.v3_m_s - d_flat.v3_m_s, d_shear.q_rad_s - d_flat.q_rad_s];
    for i in 0..3 {
        assert!((got[i] - x[i]).abs() < 1e-9 * (1.0 + x[i].abs()) + 1e-12, "component {i}: {} vs {}", got[i], x[i]);
    }
    assert!(x[0].abs() > 1e-6, "the shear term must be visible: {x:?}");
    // ground velocity also carries the local current
    assert!((d_shear.x_m - d_flat.x_m - 0.15).abs() < 1e-12);
    // and over a glide the relative flow departs from the trim
    let mut g = sheared.clone();
    run_for(&mut g, 500.0);
    let o = g.outputs();
    assert!((o.speed_m_s - flat.trim().speed_m_s).abs() > 1e-5, "relative speed unchanged: {}", o.speed_m_s);
}

/// A vertical current through a shear (docs/physics.md §5): `a_w = c_z ∂c/∂z` acts as extra gravity
/// (`F_c = -m0 (a_1, a_3)`, pitch `-m_mm (r_p3 a_1 - r_p1 a_3)`), the shear term `-m_v s z_r'`
/// uses `z_r' = z' - c_z`, and the pitch damping sees `q - ½ ∂c_x/∂z` (Leonard–Graver reference:
/// `K_q1 = K_q2 = -50`, so the damping term is visible; the Petrel-L test above has `K_q = 0`).
/// Each term is checked on its own: dropping any one of them breaks the match.
#[test]
fn vertical_current_through_shear_adds_water_acceleration_and_relative_damping() {
    let (w, shear) = (0.2, 2e-3);
    let mut cfg = steady(Preset::LeonardGraver, 1, 0.0);
    cfg.current.kind = CurrentKind::Profile;
    cfg.current.profile_count = 2;
    cfg.current.profile_depth_m[..2].copy_from_slice(&[0.0, 500.0]);
    cfg.current.profile_cx_m_s[..2].copy_from_slice(&[0.1, 0.1 + shear * 500.0]);
    cfg.current.profile_cz_m_s[..2].copy_from_slice(&[w, w]);
    let sheared = Glider::new(&cfg).unwrap();
    let flat = Glider::new(&steady(Preset::LeonardGraver, 1, 0.0)).unwrap();
    let p = sheared.plant();
    let mut s: State = *sheared.state();
    s.q_rad_s = 0.004; // off the trim in pitch rate, so q and q_rel differ in q|q|
    let cmd = Commands::held(ShifterCommand::Fixed(s.r_p1_m), s.engine);
    let (d_flat, _) = flat.plant().derivative(&s, &cmd);
    let (d_cur, aux) = p.derivative(&s, &cmd);
    assert!((aux.current.dcx_dz_1_s - shear).abs() < 1e-15 && (aux.current.cz_m_s - w).abs() < 1e-15);
    let (st, ct) = s.theta_rad.sin_cos();
    let m0 = p.net_mass_kg(s.z_m, s.engine);
    let mp = p.mass_props(s.z_m, 1.0, 0.0, 0.0, s.engine); // m_v and offsets do not depend on rho
    let (m_v, mm, r1, r3) = (mp.m_v_kg, p.m_mm_kg, s.r_p1_m, p.r_p3_m);
    let (m1, m3) = (mp.m_rigid_kg + p.m_f1_kg, mp.m_rigid_kg + p.m_f3_kg);
    assert!(mp.offsets.iter().all(|o| o.r1_m == 0.0 && o.r3_m == 0.0), "LG ballast at the CB");
    let (ax, az) = (w * shear, 0.0);
    let (a1, a3) = (ax * ct - az * st, ax * st + az * ct);
    let (s1, s3) = (shear * ct, shear * st);
    let zr = -s.v1_m_s * st + s.v3_m_s * ct; // z' - c_z
    let k = &p.hydro;
    let damp = |q: f64| k.k_q1 * q + k.k_q2 * q * q.abs();
    let q_rel = s.q_rad_s - 0.5 * shear;
    let solve = |f1: f64, f3: f64, m: f64| {
        solve_arrow3(
            m1 + mm,
            mm * r3,
            m3 + mm,
            -mm * r1,
            mm * r3,
            -mm * r1,
            mp.j2_kg_m2 + mm * (r3 * r3 + r1 * r1),
            f1,
            f3,
            m,
        )
    };
    let terms = |water_acc: bool, shear_force: bool, rel_damping: bool| {
        let (mut f1, mut f3, mut m) = (0.0, 0.0, 0.0);
        if water_acc {
            f1 -= m0 * a1;
            f3 -= m0 * a3;
            m -= mm * (r3 * a1 - r1 * a3);
        }
        if shear_force {
            f1 -= m_v * s1 * zr;
            f3 -= m_v * s3 * zr;
            m -= mm * zr * (r3 * s1 - r1 * s3);
        }
        if rel_damping {
            m += damp(q_rel) - damp(s.q_rad_s);
        }
        solve(f1, f3, m)
    };
    let got = [d_cur.v1_m_s - d_flat.v1_m_s, d_cur.v3_m_s - d_flat.v3_m_s, d_cur.q_rad_s - d_flat.q_rad_s];
    let err = |x: [f64; 3]| (0..3).map(|i| (got[i] - x[i]).abs()).fold(0.0, f64::max);
    let tol = 1e-12;
    let all = terms(true, true, true);
    assert!(err(all) < tol, "{got:?} vs {all:?}");
    for (name, x) in
        [("a_w", terms(false, true, true)), ("shear", terms(true, false, true)), ("damping", terms(true, true, false))]
    {
        assert!(err(x) > 100.0 * tol, "without the {name} term the check still passes: {}", err(x));
    }
    // position rates carry the local current, z' including c_z
    assert!((d_cur.z_m - d_flat.z_m - w).abs() < 1e-12);
    assert!((d_cur.x_m - d_flat.x_m - aux.current.cx_m_s).abs() < 1e-12);
}

#[test]
fn save_restore_continues_bit_identically() {
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    let mut a = Glider::new(&cfg).unwrap();
    run_for(&mut a, 5000.0); // mid-dive
    let bytes = a.save_state();
    assert_eq!(bytes.len(), glider::model::STATE_BYTES);
    let mut b = Glider::new(&cfg).unwrap();
    b.restore_state(&bytes).unwrap();
    for _ in 0..600 {
        a.step(10.0, &Inputs::default()).unwrap();
        b.step(10.0, &Inputs::default()).unwrap();
    }
    assert_eq!(a.state().to_array().map(f64::to_bits), b.state().to_array().map(f64::to_bits));
    assert_eq!(a.outputs(), b.outputs());
    assert_eq!(a.save_state(), b.save_state());
    // errors leave the instance untouched
    let before = b.save_state();
    assert_eq!(
        b.restore_state(&bytes[..bytes.len() - 1]),
        Err(StateError::Length { found: bytes.len() - 1, expected: bytes.len() })
    );
    assert_eq!(b.restore_state(b"not a state at all, definitely"), Err(StateError::BadMagic));
    let mut other = cfg.clone();
    other.energy.sensor_power_w = 1.0;
    let mut c = Glider::new(&other).unwrap();
    assert_eq!(c.restore_state(&bytes), Err(StateError::ConfigMismatch));
    assert_eq!(b.save_state(), before);
}

#[test]
fn runs_are_bit_identical_across_threads() {
    let run = || {
        let mut cfg = Config::default();
        cfg.autopilot.max_cycles = 1;
        let mut g = Glider::new(&cfg).unwrap();
        run_for(&mut g, 8000.0);
        g.state().to_array().map(f64::to_bits)
    };
    let h = std::thread::spawn(run);
    let here = run();
    assert_eq!(h.join().unwrap(), here);
}

#[test]
fn step_advances_exactly_dt_in_equal_substeps() {
    let mut g = Glider::new(&Config::default()).unwrap();
    g.step(0.3, &Inputs::default()).unwrap();
    g.step(1.7, &Inputs::default()).unwrap();
    assert!((g.time_s() - 2.0).abs() < 1e-15);
    // with RK4, the same interval in one call or many calls of the same substep length agree
    // (the error-controlled integrator's steps end at the communication points)
    let mut cfg = steady(Preset::LeonardGraver, 1, 2.0);
    cfg.solver.kind = SolverKind::Rk4;
    cfg.solver.step_s = 0.25; // below LG's RK4 limit (1.5 over its fastest mode): used as is
    let (mut a, mut b) = (Glider::new(&cfg).unwrap(), Glider::new(&cfg).unwrap());
    assert_eq!(a.step_s(), 0.25);
    a.step(10.0, &Inputs::default()).unwrap();
    for _ in 0..40 {
        b.step(0.25, &Inputs::default()).unwrap();
    }
    assert!((a.state().theta_rad - b.state().theta_rad).abs() < 1e-13);
}

#[test]
fn glider_is_clone_and_send_and_config_is_cheap() {
    fn assert_traits<T: Clone + Send + 'static>() {}
    assert_traits::<Glider>();
    assert_traits::<Config>();
    // fixed-size arrays only: a Config is a flat value
    assert!(std::mem::size_of::<Config>() < 4096, "{}", std::mem::size_of::<Config>());
}
