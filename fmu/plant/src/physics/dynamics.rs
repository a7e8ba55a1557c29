//! Vertical-plane equations of motion (docs/physics.md §5): Leonard–Graver with a servo-positioned
//! movable mass, and the simplified seed-001 form (eqs 22–24) as a switch.
//!
//! States: `x, z, theta, q, v1, v3, r_p1`, the engine state, the pitch-PID integral and the
//! energy accumulators ([`State`], a plain `Copy` struct).
//!
//! ```text
//! m1 v1' = -m3 v3 q - P3 q - m0 g sinθ + L sinα - D cosα - u1 + F_c1
//! m3 v3' =  m1 v1 q + P1 q + m0 g cosθ - L cosα - D sinα - u3 + F_c3
//! J2 q'  = (m3 - m1) v1 v3 - (r_p1 P1 + r_p3 P3) q - m_mm g (r_p1 cosθ + r_p3 sinθ)
//!          - g Σ_i m_i (r_i1 cosθ + r_i3 sinθ) + M_DL - r_p3 u1 + r_p1 u3 + M_c
//! ```
//! with `P1 = m_mm (v1 + q r_p3 + r_p1')`, `P3 = m_mm (v3 - q r_p1)` and `u = dP/dt`. The
//! shifter law gives `r_p1'' = gain·cmd' + accel_free` ([`super::shifter`]); with the PID command
//! `cmd' = kp q - ki e + kd q'`, so substituting `u` leaves a 3×3 linear system in
//! `(v1', v3', q')`, solved at every evaluation (nalgebra LU). Seed 001 eq. 7/23 print the
//! Coriolis term `+m1 v1 q` with the wrong sign; it is used with `+` here. The simplified form
//! drops the `r_p1'` and `r_p1''` terms. Weight-varied engines change `m_b` (and so `m_v, m1,
//! m3, J2`); the momentum flux of the water taken in is neglected, as in Leonard–Graver.

use super::buoyancy_engine::{Engine, PointMass};
use super::currents::{Current, CurrentAt};
use super::hull::Hull;
use super::hydrodynamics::HydroCoeffs;
use super::seawater::Water;
use super::shifter::Shifter;

/// Full Leonard–Graver dynamics or the simplified seed-001 form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DynamicsKind {
    #[default]
    Full,
    Simplified,
}

/// The dynamic state (all SI). `Copy`, so a snapshot is a copy.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    pub x_m: f64,
    /// Depth, positive down.
    pub z_m: f64,
    /// Pitch, positive nose up.
    pub theta_rad: f64,
    pub q_rad_s: f64,
    /// Body velocity relative to the water, forward and toward the belly.
    pub v1_m_s: f64,
    pub v3_m_s: f64,
    /// Movable-mass position along x1.
    pub r_p1_m: f64,
    /// Engine state (m³ bladder volume, m piston displacement or kg ballast water).
    pub engine: f64,
    /// Pitch-PID integral `∫ (theta_set - theta) dt`, rad·s.
    pub pid_integral_rad_s: f64,
    pub pump_j: f64,
    pub valve_j: f64,
    pub movable_mass_j: f64,
    pub hotel_j: f64,
    pub communication_j: f64,
}

/// Number of f64 values in a [`State`].
pub const STATE_LEN: usize = 14;

/// The components of [`State::to_array`] that [`Plant::derivative`] reads: everything but the
/// horizontal position and the energy accumulators, which nothing depends on. (The
/// error-controlled integrator differentiates only these; a W-method keeps its order with any
/// Jacobian, so a component added here late costs stability at worst, never accuracy.)
pub const RHS_READS: [usize; 8] = [1, 2, 3, 4, 5, 6, 7, 8];
/// The other components: pure integrals of the motion (the horizontal position and the energy
/// accumulators), which grow along a mission while their rates stay bounded.
pub const ACCUMULATORS: [usize; STATE_LEN - RHS_READS.len()] = [0, 9, 10, 11, 12, 13];

impl State {
    pub fn to_array(&self) -> [f64; STATE_LEN] {
        [
            self.x_m,
            self.z_m,
            self.theta_rad,
            self.q_rad_s,
            self.v1_m_s,
            self.v3_m_s,
            self.r_p1_m,
            self.engine,
            self.pid_integral_rad_s,
            self.pump_j,
            self.valve_j,
            self.movable_mass_j,
            self.hotel_j,
            self.communication_j,
        ]
    }
    pub fn from_array(a: &[f64; STATE_LEN]) -> State {
        State {
            x_m: a[0],
            z_m: a[1],
            theta_rad: a[2],
            q_rad_s: a[3],
            v1_m_s: a[4],
            v3_m_s: a[5],
            r_p1_m: a[6],
            engine: a[7],
            pid_integral_rad_s: a[8],
            pump_j: a[9],
            valve_j: a[10],
            movable_mass_j: a[11],
            hotel_j: a[12],
            communication_j: a[13],
        }
    }
    /// `self + h * d` field by field.
    #[inline]
    pub fn add_scaled(&self, d: &State, h: f64) -> State {
        let (a, b) = (self.to_array(), d.to_array());
        let mut r = [0.0; STATE_LEN];
        for i in 0..STATE_LEN {
            r[i] = a[i] + h * b[i];
        }
        State::from_array(&r)
    }
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
    /// The energy accumulators integrate non-negative powers, so none may be below its value at
    /// `before`: each is raised to it if it is. (A method with a negative weight, as the
    /// error-controlled integrator has, can give a step's increment a negative sign at rounding
    /// level while a power is nearly zero.)
    pub fn keep_energies_from_decreasing(&mut self, before: &State) {
        for (e, b) in [
            (&mut self.pump_j, before.pump_j),
            (&mut self.valve_j, before.valve_j),
            (&mut self.movable_mass_j, before.movable_mass_j),
            (&mut self.hotel_j, before.hotel_j),
            (&mut self.communication_j, before.communication_j),
        ] {
            *e = e.max(b);
        }
    }
    /// Angle of attack `alpha = atan2(v3, v1)` (docs/physics.md §1), rad.
    pub fn alpha_rad(&self) -> f64 {
        self.v3_m_s.atan2(self.v1_m_s)
    }
}

/// Movable-mass command law held over one solver step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShifterCommand {
    /// A fixed position command, m.
    Fixed(f64),
    /// Pitch PID on the movable mass (seed 001): `cmd = ff - kp e - ki ∫e + kd q`,
    /// `e = wrap(set - theta)` (moving the mass forward pitches the nose down).
    Pid { setpoint_rad: f64, feedforward_m: f64, kp_m_rad: f64, ki_m_rad_s: f64, kd_m_s_rad: f64 },
}

impl ShifterCommand {
    /// The raw position command at state `s` (before the shifter clamps it to its travel), m.
    #[inline]
    pub fn position_m(&self, s: &State) -> f64 {
        match *self {
            ShifterCommand::Fixed(r) => r,
            ShifterCommand::Pid { setpoint_rad, feedforward_m, kp_m_rad, ki_m_rad_s, kd_m_s_rad } => {
                let e = wrap_angle_rad(setpoint_rad - s.theta_rad);
                feedforward_m - kp_m_rad * e - ki_m_rad_s * s.pid_integral_rad_s + kd_m_s_rad * s.q_rad_s
            }
        }
    }
}

/// Everything the autopilot (or the FMU inputs) hold constant over one solver step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Commands {
    pub shifter: ShifterCommand,
    /// Engine target in the engine's absolute unit.
    pub engine_target: f64,
    /// Hold the vehicle at the surface (there is no free-surface model): at rest in the water,
    /// depth held, drifting with the surface current.
    pub hold: bool,
    pub hotel_power_w: f64,
    pub communication_power_w: f64,
    /// Booking factors (1 = book, 0 = do not) for pump and valve energy ("paper" booking).
    pub book_pump: f64,
    pub book_valve: f64,
    /// External current added on top of the profile, m/s.
    pub current_add_x_m_s: f64,
    pub current_add_z_m_s: f64,
}

impl Commands {
    /// Actuators held (shifter command and engine target), no hotel or communication load, no
    /// energy booking, no added current: the plant alone, as the trim linearisation and the
    /// dynamics checks evaluate it.
    pub fn held(shifter: ShifterCommand, engine_target: f64) -> Commands {
        Commands {
            shifter,
            engine_target,
            hold: false,
            hotel_power_w: 0.0,
            communication_power_w: 0.0,
            book_pump: 0.0,
            book_valve: 0.0,
            current_add_x_m_s: 0.0,
            current_add_z_m_s: 0.0,
        }
    }
}

/// A resolved plant: every constant the derivative needs, precomputed once.
#[derive(Clone, Debug, PartialEq)]
pub struct Plant {
    pub g_m_s2: f64,
    pub m_h_kg: f64,
    pub m_mm_kg: f64,
    pub trim_mass: PointMass,
    pub m_f1_kg: f64,
    pub m_f3_kg: f64,
    /// Rotational inertia of hull (incl. added inertia), without offset point masses, kg·m².
    pub j2_kg_m2: f64,
    pub r_p3_m: f64,
    pub hydro: HydroCoeffs,
    pub hull: Hull,
    pub water: Water,
    pub engine: Engine,
    pub shifter: Shifter,
    pub current: Current,
    pub dynamics: DynamicsKind,
}

/// Auxiliary quantities at one evaluation (for outputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Aux {
    pub speed_m_s: f64,
    pub alpha_rad: f64,
    pub lift_n: f64,
    pub drag_n: f64,
    pub m0_kg: f64,
    pub density_kg_m3: f64,
    pub temperature_c: f64,
    pub gauge_pressure_pa: f64,
    pub current: CurrentAt,
    pub r_p1_cmd_m: f64,
    pub pump_power_w: f64,
    pub valve_power_w: f64,
    pub movable_mass_power_w: f64,
    pub hull_volume_m3: f64,
}

/// Mass properties at one engine state and depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProps {
    /// Vehicle mass `m_v`.
    pub m_v_kg: f64,
    /// Rigid mass without the movable mass (`m_h + m_w + m_b + m_p`).
    pub m_rigid_kg: f64,
    pub m0_kg: f64,
    pub j2_kg_m2: f64,
    /// Offset masses other than the movable mass: trim, ballast, piston.
    pub offsets: [PointMass; 3],
    pub hull_volume_m3: f64,
}

impl Plant {
    /// Mass properties at depth `z_m` (density `rho`, gauge pressure, temperature) and engine state.
    #[inline]
    pub fn mass_props(&self, z_m: f64, rho: f64, p_gauge_pa: f64, t_c: f64, engine_state: f64) -> MassProps {
        let load = self.engine.load(engine_state);
        let offsets = [self.trim_mass, load.ballast, load.piston];
        let m_offsets: f64 = offsets.iter().map(|m| m.mass_kg).sum();
        let m_rigid = self.m_h_kg + m_offsets;
        let m_v = m_rigid + self.m_mm_kg;
        let v_hull = self.hull.volume_m3(z_m, p_gauge_pa, t_c);
        let m0 = m_v - rho * (v_hull + load.v_ext_m3);
        let j2 = self.j2_kg_m2 + offsets.iter().map(|m| m.mass_kg * (m.r1_m * m.r1_m + m.r3_m * m.r3_m)).sum::<f64>();
        MassProps { m_v_kg: m_v, m_rigid_kg: m_rigid, m0_kg: m0, j2_kg_m2: j2, offsets, hull_volume_m3: v_hull }
    }

    /// Net (excess) mass `m0 = m_v - rho(z) V_disp(z)` at depth and engine state, kg.
    pub fn net_mass_kg(&self, z_m: f64, engine_state: f64) -> f64 {
        let rho = self.water.density_kg_m3(z_m);
        self.mass_props(z_m, rho, self.water.gauge_pressure_pa(z_m), self.water.temperature_c(z_m), engine_state).m0_kg
    }

    /// Engine state at which the vehicle has net mass `m0_kg` at depth `z_m` (exact: `m0` is
    /// affine in the engine state for all three engines). Not clamped.
    pub fn engine_state_for_net_mass(&self, z_m: f64, m0_kg: f64) -> f64 {
        let rho = self.water.density_kg_m3(z_m);
        let a = self.net_mass_kg(z_m, 0.0);
        let b = self.net_mass_kg(z_m, 1e-3);
        let slope = (b - a) / 1e-3;
        let _ = rho;
        (m0_kg - a) / slope
    }

    /// Neutral engine state at depth `z_m` (docs/physics.md §2; with `z = 0` the reference of every
    /// ballast setpoint; HGSM uses its top depth).
    pub fn neutral_engine_state(&self, z_m: f64) -> f64 {
        self.engine_state_for_net_mass(z_m, 0.0)
    }

    /// The right-hand side: `d state / dt` and auxiliary outputs.
    #[inline]
    pub fn derivative(&self, s: &State, cmd: &Commands) -> (State, Aux) {
        let g = self.g_m_s2;
        let z = s.z_m;
        let rho = self.water.density_kg_m3(z);
        let p_gauge = self.water.gauge_pressure_pa(z);
        let t_c = self.water.temperature_c(z);
        let mp = self.mass_props(z, rho, p_gauge, t_c, s.engine);
        let (m0, m_mm, r_p3) = (mp.m0_kg, self.m_mm_kg, self.r_p3_m);
        let m1 = mp.m_rigid_kg + self.m_f1_kg;
        let m3 = mp.m_rigid_kg + self.m_f3_kg;

        let (st, ct) = s.theta_rad.sin_cos();
        let (v1, v3, q, r_p1) = (s.v1_m_s, s.v3_m_s, s.q_rad_s, s.r_p1_m);
        let speed = (v1 * v1 + v3 * v3).sqrt();
        let alpha = if speed > 0.0 { v3.atan2(v1) } else { 0.0 };
        let (sa, ca) = if speed > 0.0 {
            let inv = 1.0 / speed;
            (v3 * inv, v1 * inv)
        } else {
            (0.0, 1.0)
        };

        // Current and its shear (docs/physics.md §5)
        let c = self.current.at(z, cmd.current_add_x_m_s, cmd.current_add_z_m_s);
        let zr_dot = -v1 * st + v3 * ct; // z_r' = z' - c_z
        let (ax, az) = (c.cz_m_s * c.dcx_dz_1_s, c.cz_m_s * c.dcz_dz_1_s); // a_w = c_z ∂c/∂z
        let (a1, a3) = (ax * ct - az * st, ax * st + az * ct);
        let (s1, s3) = (c.dcx_dz_1_s * ct - c.dcz_dz_1_s * st, c.dcx_dz_1_s * st + c.dcz_dz_1_s * ct);
        let q_rel = q - 0.5 * c.dcx_dz_1_s;

        let hf = self.hydro.forces(speed, alpha, q_rel);

        // Shifter command and kinematics
        let cmd_m = cmd.shifter.position_m(s);
        let pid = match cmd.shifter {
            ShifterCommand::Fixed(_) => None,
            ShifterCommand::Pid { setpoint_rad, kp_m_rad, ki_m_rad_s, kd_m_s_rad, .. } => {
                Some((wrap_angle_rad(setpoint_rad - s.theta_rad), kp_m_rad, ki_m_rad_s, kd_m_s_rad))
            }
        };
        let sh = self.shifter.rate(r_p1, cmd_m);
        let full = self.dynamics == DynamicsKind::Full && !cmd.hold;
        let (rd, a_free, b_q) = if full {
            match pid {
                Some((e, kp, ki, kd)) => {
                    (sh.rate_m_s, sh.accel_free_m_s2 + sh.gain_cmd_rate * (kp * q - ki * e), sh.gain_cmd_rate * kd)
                }
                None => (sh.rate_m_s, sh.accel_free_m_s2, 0.0),
            }
        } else {
            (0.0, 0.0, 0.0)
        };

        let mut d = State::default();
        if !cmd.hold {
            let p1 = m_mm * (v1 + q * r_p3 + rd);
            let p3 = m_mm * (v3 - q * r_p1);
            let f1 = -m0 * g * st + hf.lift_n * sa - hf.drag_n * ca - m0 * a1 - mp.m_v_kg * s1 * zr_dot;
            let f3 = m0 * g * ct - hf.lift_n * ca - hf.drag_n * sa - m0 * a3 - mp.m_v_kg * s3 * zr_dot;
            let mut m_q = (m3 - m1) * v1 * v3 - (r_p1 * p1 + r_p3 * p3) * q - m_mm * g * (r_p1 * ct + r_p3 * st)
                + hf.moment_nm
                - m_mm * (r_p3 * a1 - r_p1 * a3)
                - m_mm * zr_dot * (r_p3 * s1 - r_p1 * s3);
            for o in &mp.offsets {
                m_q -= o.mass_kg
                    * (g * (o.r1_m * ct + o.r3_m * st)
                        + (o.r3_m * a1 - o.r1_m * a3)
                        + zr_dot * (o.r3_m * s1 - o.r1_m * s3));
            }
            // 3×3 system [[a11, 0, a13], [0, a22, a23], [a31, a32, a33]] (v1', v3', q')' = r,
            // solved by elimination of its structural zeros
            let a11 = m1 + m_mm;
            let a13 = m_mm * (r_p3 + b_q);
            let a22 = m3 + m_mm;
            let a23 = -m_mm * r_p1;
            let a31 = m_mm * r_p3;
            let a32 = -m_mm * r_p1;
            let a33 = mp.j2_kg_m2 + m_mm * r_p3 * (r_p3 + b_q) + m_mm * r_p1 * r_p1;
            let r1 = f1 - m3 * v3 * q - p3 * q - m_mm * a_free;
            let r2 = f3 + m1 * v1 * q + p1 * q + m_mm * q * rd;
            let r3 = m_q - m_mm * r_p3 * a_free - m_mm * r_p1 * q * rd;
            let acc = solve_arrow3(a11, a13, a22, a23, a31, a32, a33, r1, r2, r3);
            d.x_m = v1 * ct + v3 * st + c.cx_m_s;
            d.z_m = -v1 * st + v3 * ct + c.cz_m_s;
            d.theta_rad = q;
            d.q_rad_s = acc[2];
            d.v1_m_s = acc[0];
            d.v3_m_s = acc[1];
        } else {
            d.x_m = surface_drift_m_s(&self.current, cmd);
        }
        d.r_p1_m = sh.rate_m_s;
        let er = self.engine.rate(s.engine, cmd.engine_target, p_gauge, g, z);
        d.engine = er.rate;
        // PID integral with anti-windup: it stops while the command is beyond the travel
        d.pid_integral_rad_s = match pid {
            Some((e, ..)) if !cmd.hold && !sh.clamped => e,
            _ => 0.0,
        };
        let mm_power = self.shifter.power_w(sh.rate_m_s);
        d.pump_j = er.pump_power_w * cmd.book_pump;
        d.valve_j = er.valve_power_w * cmd.book_valve;
        d.movable_mass_j = mm_power;
        d.hotel_j = cmd.hotel_power_w;
        d.communication_j = cmd.communication_power_w;

        let aux = Aux {
            speed_m_s: speed,
            alpha_rad: alpha,
            lift_n: hf.lift_n,
            drag_n: hf.drag_n,
            m0_kg: m0,
            density_kg_m3: rho,
            temperature_c: t_c,
            gauge_pressure_pa: p_gauge,
            current: c,
            r_p1_cmd_m: cmd_m,
            pump_power_w: er.pump_power_w,
            valve_power_w: er.valve_power_w,
            movable_mass_power_w: mm_power,
            hull_volume_m3: mp.hull_volume_m3,
        };
        (d, aux)
    }
}

/// `a` wrapped into `(-π, π]`: the pitch error of a hull that has looped is its error modulo a
/// turn (otherwise one loop commands full travel for ever), and the flight envelope checks the
/// wrapped pitch.
#[inline]
pub fn wrap_angle_rad(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if a > -PI && a <= PI {
        return a;
    }
    let w = a.rem_euclid(TAU);
    if w > PI {
        w - TAU
    } else {
        w
    }
}

/// Ground speed of a vehicle held at the surface (docs/physics §8: there is no free-surface
/// model): the depth is held and the vehicle drifts with the surface current `c_x(0)`, the
/// host's added current included.
#[inline]
pub fn surface_drift_m_s(current: &Current, cmd: &Commands) -> f64 {
    current.at(0.0, cmd.current_add_x_m_s, cmd.current_add_z_m_s).cx_m_s
}

/// Solve `[[a11, 0, a13], [0, a22, a23], [a31, a32, a33]] x = r` (the structure of the
/// vertical-plane mass matrix) by elimination. Returns NaN when singular.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn solve_arrow3(
    a11: f64,
    a13: f64,
    a22: f64,
    a23: f64,
    a31: f64,
    a32: f64,
    a33: f64,
    r1: f64,
    r2: f64,
    r3: f64,
) -> [f64; 3] {
    let (i11, i22) = (1.0 / a11, 1.0 / a22);
    let schur = a33 - a31 * a13 * i11 - a32 * a23 * i22;
    let x3 = (r3 - a31 * r1 * i11 - a32 * r2 * i22) / schur;
    [(r1 - a13 * x3) * i11, (r2 - a23 * x3) * i22, x3]
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};

    #[test]
    fn arrow_solve_matches_lu() {
        let (a11, a13, a22, a23, a31, a32, a33) = (100.0, 0.3, 180.0, -0.2, 0.35, -0.25, 30.0);
        let (r1, r2, r3) = (1.5, -2.0, 0.7);
        let x = solve_arrow3(a11, a13, a22, a23, a31, a32, a33, r1, r2, r3);
        let m = Matrix3::new(a11, 0.0, a13, 0.0, a22, a23, a31, a32, a33);
        let y = m.lu().solve(&Vector3::new(r1, r2, r3)).unwrap();
        for i in 0..3 {
            assert!((x[i] - y[i]).abs() < 1e-14 * (1.0 + y[i].abs()), "{x:?} vs {y:?}");
        }
    }
}
