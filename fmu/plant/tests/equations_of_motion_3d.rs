//! The three-dimensional equations of motion (docs/physics.md §15) against identities that do
//! not use the plant's own formulas, as `equations_of_motion` checks the vertical plane:
//!
//! - Kirchhoff's form of Leonard and Graver's equations ("Model-based feedback control of
//!   autonomous underwater gliders", 2001): the inertial impulse of hull, added mass and movable
//!   mass changes at the rate of the external force (net weight, lift, drag, side force) and its
//!   moment about the inertial origin (the hydrodynamic moment with its damping, the weights of
//!   the movable and offset masses), at rolled, yawed, slipping, rotating states with the roll
//!   actuator moving, the rudder deflected, both roll kinds and every preset;
//! - a uniform current (north, east, down) changes the ground velocity only; a sheared one adds
//!   its inertial forces and their moments to the impulse rate;
//! - without hydrodynamic loads, kinetic plus potential energy is conserved along a tumbling
//!   trajectory;
//! - the vehicle is symmetric about its `x1`–`x3` plane: mirrored commands and current give the
//!   mirrored run, and with nothing lateral the lateral states stay exactly zero;
//! - the attitude's rotations are orthonormal inverses and its Euler rates are the derivative of
//!   the angles for the body rates (`R' = R [w]×`);
//! - rolled starboard wing down, the lift's horizontal part points to starboard in a dive and to
//!   port in a climb (the turn itself depends on the lateral set, docs/physics.md §15).
//!
//! The vectors, rotations, impulse and loads are written here from the physics, with the
//! plant's mass properties and coefficients as data. The file runs in about 1.5 s.

use glider_plant::model::{
    autopilot_of, CompressionKind, Config, CurrentKind, Glider, Inputs, Outputs, SolverKind, WaterKind,
};
use glider_plant::physics::dynamics::{Attitude, Commands, DynamicsKind, Plant, ShifterCommand, State, STATE_LEN};
use glider_plant::physics::hydrodynamics::{HydroCoeffs, LateralCoeffs};
use glider_plant::physics::roll_actuator::{RollActuator, RollKind};
use glider_plant::physics::shifter::Shifter;
use glider_plant::solver::rk4_step;
mod common;
use common::{cross, net_mass_kg, PRESETS};
use glider_plant::vehicles::Preset;

type V3 = [f64; 3];
type M3 = [[f64; 3]; 3];

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V3, k: f64) -> V3 {
    a.map(|x| x * k)
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// `diag(d) v`.
fn diag(d: V3, v: V3) -> V3 {
    [d[0] * v[0], d[1] * v[1], d[2] * v[2]]
}
fn mat_vec(m: &M3, v: V3) -> V3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}
fn mat_mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}
fn transpose(a: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// Right-handed rotations by `a` about the `x`, `y` and `z` axes.
fn rot_x(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}
fn rot_y(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
fn rot_z(a: f64) -> M3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// Body to inertial (north, east, down): `R = Rz(psi) Ry(theta) Rx(phi)` (docs/physics.md §15).
fn rotation(s: &State) -> M3 {
    mat_mul(&rot_z(s.psi_rad), &mat_mul(&rot_y(s.theta_rad), &rot_x(s.phi_rad)))
}

/// The plant's mass properties as the equations use them: `M = diag(m_i)` (rigid mass plus added
/// mass), `J = diag(J_i)` (hull and added inertia plus the offset masses' `m (|r|² − r_i²)`, their
/// products of inertia neglected), the net mass, and the offset masses with their arms.
struct Masses {
    m: V3,
    j: V3,
    m0: f64,
    offsets: Vec<(f64, V3)>,
}

fn masses(p: &Plant, s: &State) -> Masses {
    let rho = p.water.density_kg_m3(s.z_m);
    let mp = p.mass_props(s.z_m, rho, p.water.gauge_pressure_pa(s.z_m), p.water.temperature_c(s.z_m), s.engine);
    let offsets: Vec<(f64, V3)> = mp.offsets.iter().map(|o| (o.mass_kg, [o.r1_m, 0.0, o.r3_m])).collect();
    let inertia = |i: usize| offsets.iter().map(|(m, r)| m * (dot(*r, *r) - r[i] * r[i])).sum::<f64>();
    let rigid = mp.m_rigid_kg;
    Masses {
        m: [rigid + p.m_f1_kg, rigid + p.lateral.m_f2_kg, rigid + p.m_f3_kg],
        j: [p.lateral.j1_kg_m2 + inertia(0), p.j2_kg_m2 + inertia(1), p.lateral.j3_kg_m2 + inertia(2)],
        m0: mp.m0_kg,
        offsets,
    }
}

/// The movable mass's position `r_p` and velocity in the hull `r_p'` (docs/physics.md §15):
/// rotated by `gamma` about `+x1`, `r_p = (r_p1, −r_e sin gamma, r_e cos gamma)` (Zhang, Yu, Zhang
/// and Zhang, "Spiraling motion of underwater gliders", 2013), or shifted sideways, `(r_p1, r_p2,
/// r_e)`, with the servo rates `rates` of the shifter and the roll actuator.
fn movable_mass(p: &Plant, s: &State, rates: &State) -> (V3, V3) {
    let (a, a_dot, r_e) = (s.roll_actuator, rates.roll_actuator, p.r_p3_m);
    match p.roll.kind {
        RollKind::Rotation => {
            ([s.r_p1_m, -r_e * a.sin(), r_e * a.cos()], [rates.r_p1_m, -r_e * a.cos() * a_dot, -r_e * a.sin() * a_dot])
        }
        RollKind::Shift => ([s.r_p1_m, a, r_e], [rates.r_p1_m, a_dot, 0.0]),
    }
}

/// The hydrodynamic force and moment in body axes (docs/physics.md §15, after Leonard and Graver
/// 2001): drag, side force and lift along the flow axes, obtained from the body axes by `alpha`
/// about `x2` and then `beta` about the new `x3`, `F = R_BF (−D, SF, −L)`, the static moments
/// `R_BF (M_R, M_P, M_Y)`, and the rate damping of each body axis on the body rates relative to
/// the water's rotation, `w_water` (zero but in a sheared current).
fn hydrodynamic_load(p: &Plant, s: &State, w_water: V3) -> (V3, V3) {
    let (h, l) = (&p.hydro, &p.lateral);
    let v = [s.v1_m_s, s.v2_m_s, s.v3_m_s];
    let speed = dot(v, v).sqrt();
    let (alpha, beta, delta) = (s.v3_m_s.atan2(s.v1_m_s), (s.v2_m_s / speed).asin(), s.rudder_rad);
    let v2 = speed * speed;
    let lift = (h.k_l0 + h.k_l * alpha) * v2;
    let drag = (h.k_d0 + h.k_d * alpha * alpha + l.k_db * beta * beta + l.k_d_delta * delta * delta) * v2;
    let side = (l.k_beta * beta + l.k_fs_delta * delta) * v2;
    let (m_r, m_p, m_y) =
        (l.k_mr * beta * v2, (h.k_m0 + h.k_m * alpha) * v2, (l.k_my * beta + l.k_my_delta * delta) * v2);
    // alpha about x2 carries x1 toward +x3 (a right-handed rotation by −alpha), then beta about x3
    let r_bf = mat_mul(&rot_y(-alpha), &rot_z(beta));
    let along = [r_bf[0][0], r_bf[1][0], r_bf[2][0]];
    assert!((0..3).all(|i| (along[i] - v[i] / speed).abs() < 1e-15), "the flow axis is not along the velocity");
    let force = mat_vec(&r_bf, [-drag, side, -lift]);
    let [p_rate, q, r] = [s.p_rad_s - w_water[0], s.q_rad_s - w_water[1], s.r_rad_s - w_water[2]];
    let damping = [
        (l.k_p1 + l.k_pv * speed + l.k_pv2 * v2) * p_rate,
        (h.k_q1 + h.k_qv * speed) * q + h.k_q2 * q * q.abs(),
        (l.k_r1 + l.k_rv * speed + l.k_rv2 * v2) * r,
    ];
    (force, add(mat_vec(&r_bf, [m_r, m_p, m_y]), damping))
}

/// The inertial impulse at `s` (Kirchhoff's, as Leonard and Graver use it): linear
/// `R (M v + P_p)`, `P_p = m_mm (v + w × r_p + r_p')`, and angular about the inertial origin
/// `R (J w + r_p × P_p) + X × R (M v + P_p)`.
fn impulse(p: &Plant, s: &State, cmd: &Commands) -> [f64; 6] {
    let (rates, _) = p.derivative(s, cmd);
    let ms = masses(p, s);
    let (r_p, r_p_dot) = movable_mass(p, s, &rates);
    let (v, w) = ([s.v1_m_s, s.v2_m_s, s.v3_m_s], [s.p_rad_s, s.q_rad_s, s.r_rad_s]);
    let pp = scale(add(add(v, cross(w, r_p)), r_p_dot), p.m_mm_kg);
    let r = rotation(s);
    let linear = mat_vec(&r, add(diag(ms.m, v), pp));
    let angular = add(mat_vec(&r, add(diag(ms.j, w), cross(r_p, pp))), cross([s.x_m, s.y_m, s.z_m], linear));
    [linear[0], linear[1], linear[2], angular[0], angular[1], angular[2]]
}

/// The external force in inertial axes and its moment about the inertial origin: the net
/// weight `m0 g` down at the centre of buoyancy, the hydrodynamic force and moment, and the
/// weights of the movable and offset masses at their arms (their buoyancy is in the hull's).
fn external_load(p: &Plant, s: &State) -> [f64; 6] {
    external_load_in(p, s, [0.0; 3])
}

/// [`external_load`] with the damping acting on the rates relative to the water's rotation
/// `w_water` (body axes).
fn external_load_in(p: &Plant, s: &State, w_water: V3) -> [f64; 6] {
    let (g, ms, r) = (p.g_m_s2, masses(p, s), rotation(s));
    let (f_body, t_body) = hydrodynamic_load(p, s, w_water);
    let force = add(mat_vec(&r, f_body), [0.0, 0.0, ms.m0 * g]);
    let (r_p, _) = movable_mass(p, s, &State::default());
    let mut moment = mat_vec(&r, t_body);
    for (m, arm) in std::iter::once((p.m_mm_kg, r_p)).chain(ms.offsets.iter().copied()) {
        moment = add(moment, cross(mat_vec(&r, arm), [0.0, 0.0, m * g]));
    }
    moment = add(moment, cross([s.x_m, s.y_m, s.z_m], force));
    [force[0], force[1], force[2], moment[0], moment[1], moment[2]]
}

/// `d/dt I(s(t)) = ∇I · f(s)` by a central difference along the right-hand side `f`.
fn impulse_rate(p: &Plant, s: &State, cmd: &Commands) -> [f64; 6] {
    let (f, _) = p.derivative(s, cmd);
    let eps = 1e-4;
    let (a, b) = (impulse(p, &s.add_scaled(&f, eps), cmd), impulse(p, &s.add_scaled(&f, -eps), cmd));
    std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * eps))
}

fn config(preset: Preset, case: u8, constant_water: bool) -> Config {
    let mut cfg = Config::for_preset(preset);
    cfg.vehicle.wing_case = case;
    cfg.autopilot.refuse_unstable = false;
    if constant_water {
        cfg.water.kind = WaterKind::Constant;
        cfg.hull.compression = CompressionKind::None;
    }
    cfg
}

/// A roll actuator of kind `kind`: a rotation of ±90° at 0.1 rad/s, or a shift of ±2 cm at 2 mm/s.
fn roll_actuator(kind: RollKind) -> RollActuator {
    let servo = match kind {
        RollKind::Rotation => {
            Shifter { travel_m: std::f64::consts::FRAC_PI_2, speed_m_s: 0.1, tau_s: 1.0, power_w: 2.0 }
        }
        RollKind::Shift => Shifter { travel_m: 0.02, speed_m_s: 0.002, tau_s: 1.0, power_w: 2.0 },
    };
    RollActuator { kind, servo }
}

/// Every preset with each roll kind, its lateral set completed so that every term of the loads
/// acts (sideslip drag, constant and speed-proportional roll and yaw damping, a rudder of side
/// force −10, yaw moment +7 and drag 5 per rad, designer values of docs/physics.md §16's size,
/// quadratic pitch damping), and Petrel-L with its trim mass off the centre of buoyancy (5 cm
/// forward, 1 cm down), so that an offset mass's weight and inertia enter the roll and yaw rows.
fn plants(constant_water: bool) -> Vec<(String, Plant)> {
    let mut v = Vec::new();
    for (preset, case) in PRESETS {
        let base = autopilot_of(&config(preset, case, constant_water)).unwrap_or_else(|e| panic!("{preset:?}: {e}")).1;
        for kind in [RollKind::Rotation, RollKind::Shift] {
            let mut p = base.clone();
            p.lateral = LateralCoeffs {
                k_db: 3.0,
                k_p1: -0.5,
                k_pv: -2.0,
                k_r1: -0.8,
                k_rv: -3.0,
                k_fs_delta: -10.0,
                k_my_delta: 7.0,
                k_d_delta: 5.0,
                ..p.lateral
            };
            p.hydro.k_q2 = if p.hydro.k_q2 == 0.0 { -4.0 } else { p.hydro.k_q2 };
            p.roll = roll_actuator(kind);
            p.rudder = Shifter { travel_m: 0.4, speed_m_s: 0.05, tau_s: 1.0, power_w: 1.0 };
            v.push((format!("{preset:?}/{case} {kind:?}"), p));
        }
    }
    for kind in [RollKind::Rotation, RollKind::Shift] {
        let (_, mut p) =
            v.iter().find(|(n, _)| n.starts_with("PetrelL") && n.ends_with(&format!("{kind:?}"))).cloned().unwrap();
        p.trim_mass.r1_m = 0.05;
        p.trim_mass.r3_m = 0.01;
        v.push((format!("PetrelL/1 {kind:?}, trim mass off centre"), p));
    }
    v
}

/// The roll actuator's position (starboard wing down: the mass to starboard) and a command off it.
fn roll_setting(p: &Plant) -> (f64, f64) {
    match p.roll.kind {
        RollKind::Rotation => (-0.35, -0.3),
        RollKind::Shift => (0.008, 0.009),
    }
}

/// Generic three-dimensional states: rolled, yawed, slipping, rotating about every axis, the
/// roll actuator off centre and moving, the movable mass moving (toward a fixed command or under
/// the pitch PID), the rudder deflected and moving, away from the origin; a dive and a climb.
fn generic_states(p: &Plant) -> Vec<(State, Commands)> {
    let (a, a_cmd) = roll_setting(p);
    let dive = State {
        x_m: 35.0,
        y_m: -20.0,
        z_m: 120.0,
        theta_rad: -0.45,
        phi_rad: 0.3,
        psi_rad: 0.7,
        q_rad_s: 0.03,
        p_rad_s: 0.02,
        r_rad_s: -0.025,
        v1_m_s: 0.55,
        v2_m_s: 0.04,
        v3_m_s: 0.04,
        r_p1_m: 0.004,
        roll_actuator: a,
        rudder_rad: 0.12,
        engine: p.engine_state_for_net_mass(120.0, net_mass_kg(p)),
        pid_integral_rad_s: 0.2,
        ..Default::default()
    };
    let climb = State {
        theta_rad: 0.5,
        phi_rad: -0.25,
        psi_rad: 2.6,
        q_rad_s: -0.04,
        p_rad_s: -0.03,
        r_rad_s: 0.035,
        v2_m_s: -0.05,
        v3_m_s: -0.05,
        r_p1_m: -0.006,
        roll_actuator: -0.6 * a,
        rudder_rad: -0.08,
        engine: p.engine_state_for_net_mass(120.0, -0.8 * net_mass_kg(p)),
        ..dive
    };
    let travel = p.shifter.travel_m;
    let pid = ShifterCommand::Pid {
        setpoint_rad: -0.3,
        feedforward_m: 0.3 * travel,
        kp_m_rad: 0.1 * travel,
        ki_m_rad_s: 1e-3 * travel,
        kd_m_s_rad: 2.0 * travel,
    };
    let cmd = |s: &State, shifter, roll_cmd: f64, rudder_cmd_rad: f64| Commands {
        roll_cmd,
        rudder_cmd_rad,
        ..Commands::held(shifter, s.engine)
    };
    vec![
        (dive, cmd(&dive, ShifterCommand::Fixed(0.5 * travel), a_cmd, 0.05)),
        (dive, cmd(&dive, pid, a_cmd, 0.2)),
        (climb, cmd(&climb, ShifterCommand::Fixed(-0.5 * travel), -0.6 * a_cmd, -0.1)),
        (climb, cmd(&climb, ShifterCommand::Fixed(climb.r_p1_m), -0.5 * a_cmd, 0.0)),
    ]
}

/// docs/physics.md §15 are Leonard and Graver's equations, Kirchhoff's in the body frame: in the
/// inertial frame the impulse of hull, added mass and movable mass changes at the rate of the
/// external force, and its moment about the inertial origin at the rate of the external moment
/// about it; the internal force on the movable mass cancels. All six components, at rolled,
/// yawed, slipping states rotating about every axis, check every term of the six rows
/// (Coriolis and Munk in all axes, the movable mass's momentum with its lateral offset and its
/// moving roll actuator, the weights' moments, the flow-frame rotation of the loads, the
/// damping, the rudder), the 6×6 solve and the kinematics (position and Euler-angle rates).
#[test]
fn the_impulse_changes_at_the_rate_of_the_external_force_and_moment_in_three_dimensions() {
    for (name, p) in plants(false) {
        assert_eq!(p.dynamics, DynamicsKind::Full);
        for (k, (s, cmd)) in generic_states(&p).into_iter().enumerate() {
            let (rate, load) = (impulse_rate(&p, &s, &cmd), external_load(&p, &s));
            let (d, _) = p.derivative(&s, &cmd);
            // the loads are hundredths of a newton to newtons; the difference is rounding and the
            // central difference's O(ε²), at most 1.2e-9 of the scale (measured), the moment's
            // about the origin as much times the arm
            let scale = load[..3].iter().map(|f| f.abs()).sum::<f64>() + 1.0;
            for i in 0..6 {
                let arm = if i >= 3 { 1.0 + s.x_m.abs() + s.y_m.abs() + s.z_m.abs() } else { 1.0 };
                assert!(
                    (rate[i] - load[i]).abs() < 1e-8 * scale * arm,
                    "{name}, state {k}, component {i} (x, y, z, roll, pitch, yaw): impulse rate {} vs external load {} \
                     (difference {:e})",
                    rate[i],
                    load[i],
                    rate[i] - load[i]
                );
            }
            // the checks are not trivial: the actuators move (the shifter but in the last state),
            // the hull accelerates in every axis
            assert!(d.roll_actuator.abs() > 1e-4 && d.rudder_rad.abs() > 1e-4 || k == 3, "{name}, state {k}: {d:?}");
            assert!(k == 3 || d.r_p1_m.abs() > 1e-5, "{name}, state {k}: r_p1' = {}", d.r_p1_m);
            assert!(d.engine == 0.0, "{name}, state {k}: the engine moves");
            let acc = [d.v1_m_s, d.v2_m_s, d.v3_m_s, d.p_rad_s, d.q_rad_s, d.r_rad_s];
            assert!(acc.iter().all(|a| a.abs() > 1e-6), "{name}, state {k}: accelerations {acc:?}");
        }
    }
}

/// A uniform, steady current leaves the water frame inertial (docs/physics.md §15): the motion
/// through the water is the same, bit for bit, and the ground velocity gains the current's three
/// components, whether the profile gives it or the host adds it, at rolled and yawed states.
/// Held at the surface, the vehicle drifts with the surface current, north and east.
#[test]
fn a_uniform_current_adds_to_the_ground_velocity_only_in_three_dimensions() {
    use glider_plant::physics::currents::Current;
    let c = [0.2, -0.15, -0.05];
    for (name, still) in plants(false) {
        let mut moving = still.clone();
        moving.current = Current::Uniform { cx_m_s: c[0], cy_m_s: c[1], cz_m_s: c[2] };
        for (k, (s, cmd)) in generic_states(&still).into_iter().enumerate() {
            let added = Commands { current_add_m_s: c, ..cmd };
            let (d0, _) = still.derivative(&s, &cmd);
            let (a0, b) = (d0.to_array(), [d0.x_m, d0.y_m, d0.z_m]);
            for (how, d) in [("profile", moving.derivative(&s, &cmd).0), ("input", still.derivative(&s, &added).0)] {
                let a = d.to_array();
                for (i, got) in [d.x_m, d.y_m, d.z_m].into_iter().enumerate() {
                    assert!((got - b[i] - c[i]).abs() < 1e-15, "{name}, state {k}, {how}: ground velocity {i}");
                }
                for i in (0..STATE_LEN).filter(|&i| ![0, 1, 14].contains(&i)) {
                    assert!(a[i] == a0[i], "{name}, state {k}, {how}: component {i} of the motion through the water");
                }
            }
            let (d, _) = moving.derivative(&s, &Commands { hold: true, ..cmd });
            assert_eq!([d.x_m, d.y_m, d.z_m], [c[0], c[1], 0.0], "{name}, state {k}, held");
            assert_eq!([d.v1_m_s, d.v2_m_s, d.v3_m_s, d.p_rad_s, d.q_rad_s, d.r_rad_s], [0.0; 6], "{name}, held");
        }
    }
}

/// In a current sheared in depth (docs/physics.md §15) the water's acceleration `a_w = c_z ∂c/∂z`
/// acts on the net mass as extra gravity and the vehicle's mass carried into water that moves
/// differently meets `−m_v (∂c/∂z) z_r'`, `z_r' = z' − c_z` (both inertial vectors), each mass
/// at its arm, so that their moments act on the movable and offset masses; and the damping acts on
/// the rates relative to the water's rotation `½ Rᵀ (−∂c_E/∂z, ∂c_N/∂z, 0)`. So the impulse changes
/// at the rate of the still water's load, with that damping, plus those forces and their moments
/// (and, about the inertial origin, `c × P`: the position moves at `R v + c`).
/// All three components of the current are sheared, so that every term of `Rᵀ ∂c/∂z` counts.
#[test]
fn a_sheared_current_adds_its_inertial_forces_to_the_impulse_rate_in_three_dimensions() {
    use glider_plant::physics::currents::{Current, PROFILE_MAX};
    let (shear, w0) = ([2e-3, -1.5e-3, 4e-4], 0.05);
    let mut depth_m = [0.0; PROFILE_MAX];
    let (mut cx_m_s, mut cy_m_s, mut cz_m_s) = ([0.0; PROFILE_MAX], [0.0; PROFILE_MAX], [0.0; PROFILE_MAX]);
    depth_m[..2].copy_from_slice(&[0.0, 500.0]);
    cx_m_s[..2].copy_from_slice(&[0.1, 0.1 + shear[0] * 500.0]);
    cy_m_s[..2].copy_from_slice(&[-0.05, -0.05 + shear[1] * 500.0]);
    cz_m_s[..2].copy_from_slice(&[w0, w0 + shear[2] * 500.0]);
    for (name, still) in plants(false) {
        let mut p = still.clone();
        p.current = Current::Profile { n: 2, depth_m, cx_m_s, cy_m_s, cz_m_s };
        for (k, (s, cmd)) in generic_states(&p).into_iter().enumerate() {
            let (d, _) = p.derivative(&s, &cmd);
            let r = rotation(&s);
            let vorticity = mat_vec(&transpose(&r), [-0.5 * shear[1], 0.5 * shear[0], 0.0]);
            let (rate, load) = (impulse_rate(&p, &s, &cmd), external_load_in(&p, &s, vorticity));
            let cz = w0 + shear[2] * s.z_m;
            let zr_dot = d.z_m - cz;
            let ms = masses(&p, &s);
            let m_v = p
                .mass_props(
                    s.z_m,
                    p.water.density_kg_m3(s.z_m),
                    p.water.gauge_pressure_pa(s.z_m),
                    p.water.temperature_c(s.z_m),
                    s.engine,
                )
                .m_v_kg;
            // the extra acceleration of the water every mass sees, inertial: a_w + (∂c/∂z) z_r'
            let per_kg = shear.map(|sh| -(cz * sh + sh * zr_dot));
            let mut force = shear.map(|sh| -ms.m0 * cz * sh - m_v * sh * zr_dot);
            let (r_p, _) = movable_mass(&p, &s, &State::default());
            let mut moment = [0.0; 3];
            for (m, arm) in std::iter::once((p.m_mm_kg, r_p)).chain(ms.offsets.iter().copied()) {
                moment = add(moment, cross(mat_vec(&r, arm), scale(per_kg, m)));
            }
            moment = add(moment, cross([s.x_m, s.y_m, s.z_m], force));
            // the position moves at R v + c: about the inertial origin the angular impulse also
            // changes by c × P, the linear impulse carried with the water
            let imp = impulse(&p, &s, &cmd);
            let c = [d.x_m, d.y_m, d.z_m];
            let ground = mat_vec(&r, [s.v1_m_s, s.v2_m_s, s.v3_m_s]);
            let c = [c[0] - ground[0], c[1] - ground[1], c[2] - ground[2]];
            moment = add(moment, cross(c, [imp[0], imp[1], imp[2]]));
            let extra = [force[0], force[1], force[2], moment[0], moment[1], moment[2]];
            let scale_n = load[..3].iter().map(|f| f.abs()).sum::<f64>() + 1.0;
            for i in 0..6 {
                let arm = if i >= 3 { 1.0 + s.x_m.abs() + s.y_m.abs() + s.z_m.abs() } else { 1.0 };
                let want = load[i] + extra[i];
                assert!(
                    (rate[i] - want).abs() < 1e-8 * scale_n * arm,
                    "{name}, state {k}, component {i} (x, y, z, roll, pitch, yaw): impulse rate {} vs {want} \
                     (still-water load {}, current {})",
                    rate[i],
                    load[i],
                    extra[i]
                );
            }
            force = force.map(f64::abs);
            assert!(force.iter().all(|f| *f > 1e-4), "{name}, state {k}: the current's force {force:?} is too small");
        }
    }
}

/// The simplified seed-001 form drops the movable mass's servo terms `r_p'`, `r_p''` (docs/physics.md
/// §5), of the roll actuator too: it is Kirchhoff's while the shifter and the roll actuator are
/// at rest, at the rolled, yawed, slipping states, and must not be once either moves.
#[test]
fn the_simplified_form_keeps_the_impulse_identity_only_with_the_actuators_at_rest() {
    for (name, mut p) in plants(false).into_iter().step_by(3) {
        p.dynamics = DynamicsKind::Simplified;
        let err = |s: &State, cmd: &Commands| {
            let (rate, load) = (impulse_rate(&p, s, cmd), external_load(&p, s));
            (0..6).map(|i| (rate[i] - load[i]).abs()).fold(0.0, f64::max)
        };
        for (k, (s, cmd)) in generic_states(&p).into_iter().enumerate() {
            let at_rest = Commands { roll_cmd: s.roll_actuator, shifter: ShifterCommand::Fixed(s.r_p1_m), ..cmd };
            let rolling = Commands { shifter: ShifterCommand::Fixed(s.r_p1_m), ..cmd };
            assert!(err(&s, &at_rest) < 1e-6, "{name}, state {k}, at rest: {}", err(&s, &at_rest));
            assert!(err(&s, &rolling) > 1e-3, "{name}, state {k}, rolling: {}", err(&s, &rolling));
        }
    }
}

/// Kinetic energy `½ vᵀM v + ½ wᵀJ w + ½ m_mm |v + w × r_p + r_p'|²` (`r_p'` from the servo
/// rates `rates`) and the potential of the weights and the buoyancy in water of constant density,
/// `−g (m0 z + m_mm z_p + Σ m_i z_i)`, `z_·` the depth of each mass below the centre of buoyancy.
fn mechanical_energy_j(p: &Plant, s: &State, rates: &State) -> f64 {
    let (ms, r) = (masses(p, s), rotation(s));
    let (r_p, r_p_dot) = movable_mass(p, s, rates);
    let (v, w) = ([s.v1_m_s, s.v2_m_s, s.v3_m_s], [s.p_rad_s, s.q_rad_s, s.r_rad_s]);
    let vp = add(add(v, cross(w, r_p)), r_p_dot);
    let kinetic = 0.5 * (dot(v, diag(ms.m, v)) + dot(w, diag(ms.j, w)) + p.m_mm_kg * dot(vp, vp));
    let depth_below = |arm: V3| mat_vec(&r, arm)[2];
    let mut weights = ms.m0 * s.z_m + p.m_mm_kg * depth_below(r_p);
    for (m, arm) in &ms.offsets {
        weights += m * depth_below(*arm);
    }
    kinetic - p.g_m_s2 * weights
}

/// The plants of [`plants`] in water of constant density around a rigid hull, without
/// hydrodynamic loads: every coefficient of lift, drag, side force, moment and damping zero, the
/// added masses and inertias kept (KMOU's second wing case is then its first, and left out).
fn plants_without_hydrodynamics() -> Vec<(String, Plant)> {
    let mut v: Vec<_> = plants(true).into_iter().filter(|(name, _)| !name.starts_with("Kmou/2")).collect();
    for (_, p) in &mut v {
        p.hydro = HydroCoeffs::from_per_degree(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let l = p.lateral;
        p.lateral =
            LateralCoeffs { m_f2_kg: l.m_f2_kg, j1_kg_m2: l.j1_kg_m2, j3_kg_m2: l.j3_kg_m2, ..Default::default() };
    }
    v
}

/// Without hydrodynamic loads the only work done on the vehicle is the actuators' (docs/physics.md
/// §15): the mechanical energy changes at the power the hull puts into the movable mass as it
/// moves it, `ũ_p · r_p'`, with `ũ_p = u_p + w × P_p − m_mm g k_b` the force of the hull on the
/// mass (Leonard and Graver 2001) and `u_p = m_mm (v' + w' × r_p + w × r_p' + r_p'')`. At the
/// generic states the shifter and the roll actuator move (toward a fixed command or under the
/// pitch PID), so this checks the servo terms `r_p'`, `r_p''` of both roll kinds; `r_p''` is a
/// central difference of `r_p'` along the motion, the energy's rate one of the energy.
#[test]
fn the_energy_changes_at_the_power_the_actuators_put_into_the_movable_mass() {
    for (name, p) in plants_without_hydrodynamics() {
        for (k, (s, cmd)) in generic_states(&p).into_iter().enumerate() {
            let (f, _) = p.derivative(&s, &cmd);
            let eps = 1e-4;
            let (ahead, behind) = (s.add_scaled(&f, eps), s.add_scaled(&f, -eps));
            let (fa, fb) = (p.derivative(&ahead, &cmd).0, p.derivative(&behind, &cmd).0);
            let energy_rate =
                (mechanical_energy_j(&p, &ahead, &fa) - mechanical_energy_j(&p, &behind, &fb)) / (2.0 * eps);
            let (r_p, r_p_dot) = movable_mass(&p, &s, &f);
            let (rda, rdb) = (movable_mass(&p, &ahead, &fa).1, movable_mass(&p, &behind, &fb).1);
            let r_p_ddot: V3 = std::array::from_fn(|i| (rda[i] - rdb[i]) / (2.0 * eps));
            let (v, w) = ([s.v1_m_s, s.v2_m_s, s.v3_m_s], [s.p_rad_s, s.q_rad_s, s.r_rad_s]);
            let (v_dot, w_dot) = ([f.v1_m_s, f.v2_m_s, f.v3_m_s], [f.p_rad_s, f.q_rad_s, f.r_rad_s]);
            let mm = p.m_mm_kg;
            let u_p = scale(add(add(v_dot, cross(w_dot, r_p)), add(cross(w, r_p_dot), r_p_ddot)), mm);
            let pp = scale(add(add(v, cross(w, r_p)), r_p_dot), mm);
            let k_b = mat_vec(&transpose(&rotation(&s)), [0.0, 0.0, 1.0]);
            let on_mass = add(add(u_p, cross(w, pp)), scale(k_b, -mm * p.g_m_s2));
            let power = dot(on_mass, r_p_dot);
            assert!(
                (energy_rate - power).abs() < 1e-7 * (power.abs() + 1e-3),
                "{name}, state {k}: the energy changes at {energy_rate:e} W, the actuators put in {power:e} W"
            );
            assert!(power.abs() > 1e-4, "{name}, state {k}: the actuators put in only {power:e} W");
        }
    }
}

/// The worst energy error along 60 s of RK4 at step `h_s` from `s`, with the actuators held, the
/// end state and the largest excursion of roll, pitch and heading from their start.
fn energy_drift_j(p: &Plant, s: &State, cmd: &Commands, h_s: f64) -> (f64, State, V3) {
    let at_rest = State::default();
    let (e0, start, mut s, mut worst, mut excursion) =
        (mechanical_energy_j(p, s, &at_rest), *s, *s, 0.0f64, [0.0f64; 3]);
    for _ in 0..(60.0 / h_s).round() as usize {
        s = rk4_step(p, &s, cmd, h_s);
        worst = worst.max((mechanical_energy_j(p, &s, &at_rest) - e0).abs());
        for (x, d) in excursion.iter_mut().zip([
            s.phi_rad - start.phi_rad,
            s.theta_rad - start.theta_rad,
            s.psi_rad - start.psi_rad,
        ]) {
            *x = x.max(d.abs());
        }
    }
    (worst, s, excursion)
}

/// Without hydrodynamic loads (every coefficient of lift, drag, side force, moment and damping
/// zero; the added masses and inertias kept), in water of constant density around a rigid hull,
/// with the movable mass, the roll actuator (off centre) and the engine held, nothing dissipates:
/// kinetic plus potential energy is conserved while the hull sinks, rolls, pitches and yaws. RK4
/// at 10 ms and 5 ms: the error falls with the step (fourth order) to below 1e-8 of the energy
/// exchanged. A wrong sign in a gyroscopic term (`(M v + P_p) × w`, `(J w + r_p × P_p) × w`, the
/// Munk moments, `(w × r_p) × P_p`) or in a weight's moment makes or destroys energy.
#[test]
fn energy_is_conserved_without_hydrodynamic_loads_in_a_tumble() {
    for (name, p) in plants_without_hydrodynamics() {
        let engine = p.engine_state_for_net_mass(50.0, net_mass_kg(&p));
        let (a, _) = roll_setting(&p);
        let s = State {
            z_m: 50.0,
            theta_rad: -0.4,
            phi_rad: 0.2,
            psi_rad: 0.3,
            q_rad_s: 0.02,
            p_rad_s: 0.06,
            r_rad_s: -0.04,
            v1_m_s: 0.4,
            v2_m_s: 0.05,
            v3_m_s: 0.03,
            r_p1_m: 0.3 * p.shifter.travel_m,
            roll_actuator: a,
            rudder_rad: 0.1,
            engine,
            ..Default::default()
        };
        let cmd = Commands {
            roll_cmd: a,
            rudder_cmd_rad: s.rudder_rad,
            ..Commands::held(ShifterCommand::Fixed(s.r_p1_m), engine)
        };
        // the step: 5 ms, or less on a vehicle whose roll pendulum swings faster than 1 rad/s
        // (the UTP glider's roll inertia is 0.004 kg·m²)
        let (m, r_e) = (p.m_mm_kg, p.r_p3_m.abs());
        let roll_rad_s = (m * p.g_m_s2 * r_e / (p.lateral.j1_kg_m2 + m * r_e * r_e)).sqrt();
        let h = 0.005 / roll_rad_s.max(1.0);
        let (coarse, ..) = energy_drift_j(&p, &s, &cmd, 2.0 * h);
        let (worst, end, excursion) = energy_drift_j(&p, &s, &cmd, h);
        let exchanged = p.net_mass_kg(end.z_m, end.engine) * p.g_m_s2 * (end.z_m - s.z_m);
        let d = p.derivative(&end, &cmd).0;
        assert!(
            end.r_p1_m == s.r_p1_m && end.roll_actuator == a && end.rudder_rad == s.rudder_rad && d.engine == 0.0,
            "{name}: actuators moved"
        );
        assert!(exchanged > 1.0, "{name}: nothing sank");
        for (what, moved) in ["roll", "pitch", "heading"].into_iter().zip(excursion) {
            assert!(moved > 0.05, "{name}: the {what} moved by {moved} rad at most");
        }
        eprintln!(
            "{name}: energy off by {worst:.3e} J at {:.1} ms, {coarse:.3e} J at twice that, of {exchanged:.1} J exchanged",
            h * 1e3
        );
        assert!(worst < 1e-8 * exchanged, "{name}: energy off by {worst:.3e} J of {exchanged:.1} J exchanged");
        // fourth order: halving the step divides the error by 16 (measured 22 to 24); an error of
        // the equations would stay as it is
        assert!(8.0 * worst < coarse, "{name}: the error does not fall with the step ({coarse:e} J to {worst:e} J)");
    }
}

/// The attitudes the rotation checks use: level, rolled, pitched, yawed and all three, up to 80°
/// of pitch and headings past a half turn.
const ATTITUDES: [(f64, f64, f64); 6] =
    [(0.0, 0.0, 0.0), (0.4, 0.0, 0.0), (0.0, -0.6, 0.0), (0.0, 0.0, 2.4), (0.3, -0.45, 0.7), (-1.1, 1.4, -2.9)];

/// `Attitude::to_inertial` is `Rz(psi) Ry(theta) Rx(phi)` (docs/physics.md §15) and `to_body` its
/// inverse; the rotation is proper (orthonormal, right-handed); `down()` is the inertial down
/// axis in body axes; and `euler_rates` gives the Euler angles' derivative for the body rates:
/// moving the angles at those rates moves `R` at `R' = R [w]×` (central differences).
#[test]
fn the_attitude_rotates_and_its_euler_rates_follow_the_body_rates() {
    let basis = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let close = |a: V3, b: V3, tol: f64| (0..3).all(|i| (a[i] - b[i]).abs() < tol);
    for (phi, theta, psi) in ATTITUDES {
        let att = Attitude::of(phi, theta, psi);
        let r = rotation(&State { phi_rad: phi, theta_rad: theta, psi_rad: psi, ..Default::default() });
        let cols = basis.map(|e| att.to_inertial(e));
        for (i, e) in basis.iter().enumerate() {
            let want = mat_vec(&r, *e);
            assert!(close(cols[i], want, 1e-15), "({phi}, {theta}, {psi}): R e{i} = {:?}, want {want:?}", cols[i]);
            assert!(close(att.to_body(cols[i]), *e, 1e-15), "({phi}, {theta}, {psi}): Rᵀ R e{i} ≠ e{i}");
            assert!(close(att.to_body(*e), mat_vec(&transpose(&r), *e), 1e-15), "({phi}, {theta}, {psi}): Rᵀ e{i}");
            for (j, c) in cols.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((dot(cols[i], *c) - want).abs() < 1e-15, "({phi}, {theta}, {psi}): columns {i}, {j}");
            }
        }
        assert!(close(cross(cols[0], cols[1]), cols[2], 1e-15), "({phi}, {theta}, {psi}): not right-handed");
        assert!(close(att.down(), att.to_body([0.0, 0.0, 1.0]), 1e-16), "({phi}, {theta}, {psi}): down()");
        // a vector through and back, away from the axes
        let b = [0.3, -1.7, 2.2];
        assert!(close(att.to_body(att.to_inertial(b)), b, 1e-14) && close(att.to_inertial(att.to_body(b)), b, 1e-14));

        for w in [[0.05, 0.0, 0.0], [0.0, 0.05, 0.0], [0.0, 0.0, 0.05], [0.02, -0.03, 0.04]] {
            let rates = att.euler_rates(w[0], w[1], w[2]);
            let h = 1e-5;
            let at = |k: f64| {
                rotation(&State {
                    phi_rad: phi + k * rates[0],
                    theta_rad: theta + k * rates[1],
                    psi_rad: psi + k * rates[2],
                    ..Default::default()
                })
            };
            let (plus, minus) = (at(h), at(-h));
            let skew = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
            let want = mat_mul(&r, &skew);
            for i in 0..3 {
                for j in 0..3 {
                    let fd = (plus[i][j] - minus[i][j]) / (2.0 * h);
                    assert!(
                        (fd - want[i][j]).abs() < 1e-9,
                        "({phi}, {theta}, {psi}), w = {w:?}: R'[{i}][{j}] = {fd} from the Euler rates {rates:?}, \
                         R [w]× gives {}",
                        want[i][j]
                    );
                }
            }
        }
    }
}

/// The roll command that carries the movable mass to starboard (rolling starboard wing down):
/// a rotation by −0.3 rad (docs/physics.md §15: a positive rotation carries it to port), or a
/// shift of +1 cm.
fn starboard_roll_cmd(p: &Plant) -> f64 {
    match p.roll.kind {
        RollKind::Rotation => -0.3,
        RollKind::Shift => 0.01,
    }
}

/// The presets flown whole: each with its own roll actuator, and a rudder (0.3 rad of travel,
/// side force −10, yaw moment +7 and drag 5 per rad; no preset has one).
fn mission_config(preset: Preset) -> Config {
    let mut cfg = Config::for_preset(preset);
    let l = &mut cfg.vehicle.lateral;
    l.rudder_travel_rad = Some(0.3);
    l.k_fs_delta = Some(-10.0);
    l.k_my_delta = Some(7.0);
    l.k_d_delta = Some(5.0);
    cfg
}

const MISSION_PRESETS: [Preset; 5] =
    [Preset::PetrelL, Preset::LeonardGraver, Preset::SjtuLab, Preset::Kmou, Preset::Utp];

/// Every communication step (60 s) of a mission of at most 3 h: the state and outputs after each,
/// and the error that ended it early (a flight-envelope limit), if one did.
fn fly(cfg: &Config, inputs: &Inputs) -> (Vec<(State, Outputs)>, Option<String>) {
    let mut g = Glider::new(cfg).unwrap_or_else(|e| panic!("{:?}: {e}", cfg.vehicle.preset));
    let mut v = Vec::new();
    for _ in 0..180 {
        match g.step(60.0, inputs) {
            Ok(_) => v.push((*g.state(), g.outputs())),
            Err(e) => return (v, Some(e.to_string())),
        }
        if v.last().is_some_and(|(_, o)| o.phase == 6) {
            break;
        }
    }
    (v, None)
}

/// The outputs of the mirrored run: every lateral quantity with its sign changed.
fn mirrored(o: &Outputs) -> Outputs {
    Outputs {
        y_m: -o.y_m,
        roll_rad: -o.roll_rad,
        heading_rad: -o.heading_rad,
        roll_rate_rad_s: -o.roll_rate_rad_s,
        yaw_rate_rad_s: -o.yaw_rate_rad_s,
        sideslip_rad: -o.sideslip_rad,
        sway_m_s: -o.sway_m_s,
        turn_rate_rad_s: -o.turn_rate_rad_s,
        course_over_ground_rad: -o.course_over_ground_rad,
        roll_actuator: -o.roll_actuator,
        rudder_rad: -o.rudder_rad,
        // the commands in force; the actuators' power is even
        roll_cmd: -o.roll_cmd,
        rudder_cmd_rad: -o.rudder_cmd_rad,
        current_y_m_s: -o.current_y_m_s,
        side_force_n: -o.side_force_n,
        nav_dr_east_m: -o.nav_dr_east_m,
        water_east_m_s: -o.water_east_m_s,
        ..*o
    }
}

/// The vehicle is symmetric about its `x1`–`x3` plane (docs/physics.md §15), so a mission with
/// roll command +a, rudder +d and an east current +c (a profile sheared in depth, so that its
/// shear acts, and the host's added current) is the mirror image of the mission with −a, −d,
/// −c: east position, roll, heading, sway, roll and yaw rates, roll actuator and rudder change
/// sign, everything else is the same. Every preset, a whole CGSM mission. The equations are odd
/// and even term by term, so with RK4 the mirror holds bit for bit. (Not with the
/// error-controlled integrator: its Jacobian is a one-sided difference, a step `+h` in a lateral
/// component is `−h` in the mirror, and the two runs part by 5e-6 of a value within 3 h.)
#[test]
fn mirrored_commands_and_current_fly_the_mirrored_mission() {
    for preset in MISSION_PRESETS {
        let mut base = mission_config(preset);
        base.solver.kind = SolverKind::Rk4;
        base.autopilot.refuse_unstable = false; // SJTU's pitch loop under RK4
        let preset = format!("{preset:?}");
        let roll = starboard_roll_cmd(&autopilot_of(&base).unwrap().1);
        let run = |sign: f64| {
            let mut cfg = base.clone();
            let c = &mut cfg.current;
            c.kind = CurrentKind::Profile;
            c.profile_count = 2;
            c.profile_depth_m[..2].copy_from_slice(&[0.0, 1000.0]);
            c.profile_cx_m_s[..2].copy_from_slice(&[0.05, 0.1]);
            c.profile_cy_m_s[..2].copy_from_slice(&[sign * 0.1, sign * 0.3]);
            let inputs = Inputs {
                roll_cmd: sign * roll,
                rudder_cmd_rad: sign * 0.1,
                current_add_y_m_s: sign * 0.02,
                ..Inputs::default()
            };
            fly(&cfg, &inputs)
        };
        let ((plus, plus_end), (minus, minus_end)) = (run(1.0), run(-1.0));
        assert_eq!(plus.len(), minus.len(), "{preset}: the missions differ in length");
        assert_eq!(plus_end, minus_end, "{preset}: the missions end differently");
        let (last, _) = plus.last().unwrap();
        assert!(
            last.y_m.abs() > 1.0 && last.phi_rad.abs() > 0.01 && last.psi_rad.abs() > 0.1,
            "{preset}: no lateral motion to mirror: {last:?}"
        );
        for (k, ((sp, op), (sm, om))) in plus.iter().zip(&minus).enumerate() {
            let (a, b) = (sp.to_array(), sm.to_array());
            for i in 0..STATE_LEN {
                // the lateral components are 14..22 (y, phi, psi, v2, p, r, roll actuator, rudder);
                // of the dead-reckoned position that follows, the east one
                let want = if (14..22).contains(&i) || i == 23 { -a[i] } else { a[i] };
                assert!(b[i] == want, "{preset}, step {k}, state component {i}: {} mirrored is {want}", b[i]);
            }
            assert_eq!(*om, mirrored(op), "{preset}, step {k}: the outputs are not mirrored");
        }
        eprintln!(
            "{preset}: {} steps mirrored bit for bit ({})",
            plus.len(),
            plus_end.as_deref().unwrap_or("3 h or the mission flown")
        );
    }
}

/// With the roll actuator and rudder centred, no east current and no lateral motion at the start,
/// nothing drives the lateral states: they stay exactly zero along a whole CGSM mission of every
/// preset (the vertical-plane model is the special case, docs/physics.md §15).
#[test]
fn with_nothing_lateral_the_lateral_states_stay_exactly_zero() {
    for preset in MISSION_PRESETS {
        let (run, end) = fly(&mission_config(preset), &Inputs::default());
        assert!(end.is_none(), "{preset:?}: {end:?}");
        assert!(run.len() > 10, "{preset:?}: the mission ended after {} steps", run.len());
        for (k, (s, o)) in run.iter().enumerate() {
            let a = s.to_array();
            let lateral = [&a[14..22], &a[23..24]].concat();
            assert!(lateral.iter().all(|x| *x == 0.0), "{preset:?}, step {k}: lateral states {lateral:?}");
            let outputs = [o.sideslip_rad, o.turn_rate_rad_s, o.side_force_n, o.current_y_m_s];
            assert!(outputs.iter().all(|x| *x == 0.0), "{preset:?}, step {k}: lateral outputs {outputs:?}");
        }
    }
}

/// docs/physics.md §15: rolled starboard wing down, the lift (across the velocity, toward `−x3`
/// of the flow axes in a dive, `alpha > 0`, toward `+x3` in a climb) tilts with the wings, so its
/// horizontal part points to starboard in a dive and to port in a climb (and the other way
/// rolled port wing down). Every preset flies CGSM cycles with the movable mass carried to
/// starboard by its own roll actuator; every 5 s of gliding (pitch rate below 0.01 rad/s, lift
/// and angle of attack of the glide's sign) rolled less than 90° the plant's lift, turned into
/// inertial axes, is checked. The turn that follows depends on the lateral set (the
/// slip's side force and yaw moment oppose the tilted lift), so it is reported, not asserted.
#[test]
fn rolled_starboard_down_the_lift_tilts_to_starboard_in_a_dive_and_to_port_in_a_climb() {
    for preset in MISSION_PRESETS {
        let mut g = Glider::new(&Config::for_preset(preset)).unwrap_or_else(|e| panic!("{preset:?}: {e}"));
        let inputs = Inputs { roll_cmd: starboard_roll_cmd(g.plant()), ..Inputs::default() };
        let (mut checked, mut turns, mut to_starboard_roll) = ([0usize; 2], [Vec::new(), Vec::new()], [0usize; 2]);
        let mut ended = String::from("3 h flown");
        for _ in 0..(3 * 720) {
            if let Err(e) = g.step(5.0, &inputs) {
                ended = format!("ended: {e}");
                break;
            }
            let (p, s, o) = (g.plant(), *g.state(), g.outputs());
            let climb = match o.phase {
                3 => 0,
                5 => 1,
                _ => continue,
            };
            let (_, aux) = p.derivative(&s, &Commands::held(ShifterCommand::Fixed(s.r_p1_m), s.engine));
            let alpha = aux.alpha_rad;
            // gliding: the lift across the path toward the hull's top in a dive, its belly in a climb
            let gliding = s.q_rad_s.abs() < 1e-2 && (alpha > 0.0) == (climb == 0) && (aux.lift_n > 0.0) == (climb == 0);
            if !gliding || s.phi_rad == 0.0 || s.phi_rad.abs() >= std::f64::consts::FRAC_PI_2 {
                continue;
            }
            // the lift along −x3 of the flow axes: L (sin alpha, 0, −cos alpha) in body axes
            let lift = mat_vec(&rotation(&s), [aux.lift_n * alpha.sin(), 0.0, -aux.lift_n * alpha.cos()]);
            let to_starboard = dot(lift, [-s.psi_rad.sin(), s.psi_rad.cos(), 0.0]);
            // rolled to starboard it tilts to starboard in a dive; to port in a climb; mirrored for
            // a roll to port
            let want = s.phi_rad.signum() * if climb == 1 { -1.0 } else { 1.0 };
            assert!(
                to_starboard * want > 0.0,
                "{preset:?} at {} s (phase {}): the lift's horizontal part toward starboard is {to_starboard} N (lift {} \
                 N, alpha {alpha}, roll {} rad)",
                o.time_s,
                o.phase,
                aux.lift_n,
                s.phi_rad
            );
            checked[climb] += 1;
            to_starboard_roll[climb] += usize::from(s.phi_rad > 0.0);
            turns[climb].push(o.turn_rate_rad_s);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
        };
        let (dive_turn, climb_turn) = (median(&mut turns[0]), median(&mut turns[1]));
        eprintln!(
            "{preset:?}: {} dive and {} climb states checked ({} and {} rolled to starboard); median turn rate \
             {dive_turn:+.5} rad/s diving, {climb_turn:+.5} rad/s climbing (> 0 to starboard); {ended}",
            checked[0], checked[1], to_starboard_roll[0], to_starboard_roll[1]
        );
        // a mission that ends early still shows its dive
        assert!(checked[0] >= 5, "{preset:?}: {} gliding dive states checked", checked[0]);
    }
}
