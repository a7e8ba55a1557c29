//! Equations of motion (docs/physics.md §5, in three dimensions §15): Leonard–Graver with a
//! servo-positioned movable mass, and the simplified seed-001 form (eqs 22–24) as a switch.
//!
//! States: `x, z, theta, q, v1, v3, r_p1`, the engine state, the pitch-PID integral and the
//! energy accumulators, then the lateral-directional ones: `y`, roll `phi`, heading `psi`,
//! `v2, p, r`, the roll actuator and the rudder ([`State`], a plain `Copy` struct).
//!
//! In the vertical plane (docs/physics.md §5):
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
//!
//! In three dimensions (docs/physics.md §15, Leonard and Graver 2001; Graver 2005) the same
//! Kirchhoff equations hold with vectors:
//!
//! ```text
//! M v' = (M v + P_p) × w + m0 g k_b + F - u_p
//! J w' = (J w + r_p × P_p) × w + (M v) × v + (w × r_p) × P_p + m_mm g r_p × k_b + T - r_p × u_p
//! ```
//! with `P_p = m_mm (v + w × r_p + r_p')`, `u_p = m_mm (v' + w' × r_p + w × r_p' + r_p'')`. Each
//! row is written as its vertical-plane terms, in the order of the equations above, followed by
//! the terms that vanish in the vertical plane (every one a product with `v2, p, r, r_p2`, the
//! roll, the heading, the rudder or an east current). With those zero the longitudinal rows are
//! computed by the operations of the vertical-plane model, so that model is this one's special
//! case bit for bit (the test `planar_identity`), and the 6×6 system separates into the
//! longitudinal 3×3 one above and a lateral one ([`solve_coupled`]).

use super::buoyancy_engine::{Engine, PointMass};
use super::currents::{Current, CurrentAt};
use super::hull::Hull;
use super::hydrodynamics::{Flow, HydroCoeffs, LateralCoeffs};
use super::roll_actuator::RollActuator;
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
    /// East position, m.
    pub y_m: f64,
    /// Roll (> 0 starboard wing down) and heading (clockwise from north seen from above), rad.
    pub phi_rad: f64,
    pub psi_rad: f64,
    /// Body velocity relative to the water toward starboard, m/s.
    pub v2_m_s: f64,
    /// Roll and yaw rates about the body `x1` and `x3` axes, rad/s.
    pub p_rad_s: f64,
    pub r_rad_s: f64,
    /// Roll actuator: rotation of the movable mass (rad) or its lateral shift (m).
    pub roll_actuator: f64,
    /// Rudder angle (> 0 turns the nose to starboard), rad.
    pub rudder_rad: f64,
    /// The vehicle's dead-reckoned position (north, east), m: its own estimate, integrated from
    /// its velocity through the water and the current it estimates (docs/physics.md §18).
    pub dr_north_m: f64,
    pub dr_east_m: f64,
    /// The horizontal path through the water, m: `∫ |(R v)_horizontal| dt`, what the vehicle
    /// makes through the water (its mean speed between fixes, docs/physics.md §18.1).
    pub water_path_m: f64,
}

/// Number of f64 values in a [`State`].
pub const STATE_LEN: usize = 25;
/// The components the step-size control measures: all but the dead-reckoned position and the
/// path through the water, the vehicle's estimates of what `x, y` integrate, which nothing of
/// the motion depends on but the route's guidance ([`crate::solver::control::error_norm`]).
pub const CONTROLLED_LEN: usize = 22;
/// The vertical-plane components come first; the error norm is normalised by their number, so
/// that lateral components at zero leave the step-size control as it was
/// ([`crate::solver::control::error_norm`]).
pub const PLANAR_LEN: usize = 14;

/// The components of [`State::to_array`] that [`Plant::derivative`] reads: everything but the
/// horizontal position and the energy accumulators, which nothing depends on. (The
/// error-controlled integrator differentiates only these; a W-method keeps its order with any
/// Jacobian, so a component added here late costs stability at worst, never accuracy.)
pub const RHS_READS: [usize; 15] = [1, 2, 3, 4, 5, 6, 7, 8, 15, 16, 17, 18, 19, 20, 21];
/// The other components: pure integrals of the motion (the horizontal position and the energy
/// accumulators), which grow along a mission while their rates stay bounded.
pub const ACCUMULATORS: [usize; STATE_LEN - RHS_READS.len()] = [0, 9, 10, 11, 12, 13, 14, 22, 23, 24];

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
            self.y_m,
            self.phi_rad,
            self.psi_rad,
            self.v2_m_s,
            self.p_rad_s,
            self.r_rad_s,
            self.roll_actuator,
            self.rudder_rad,
            self.dr_north_m,
            self.dr_east_m,
            self.water_path_m,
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
            y_m: a[14],
            phi_rad: a[15],
            psi_rad: a[16],
            v2_m_s: a[17],
            p_rad_s: a[18],
            r_rad_s: a[19],
            roll_actuator: a[20],
            rudder_rad: a[21],
            dr_north_m: a[22],
            dr_east_m: a[23],
            water_path_m: a[24],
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
    /// The body velocity relative to the water, `(v1, v2, v3)`, m/s.
    pub fn velocity_m_s(&self) -> [f64; 3] {
        [self.v1_m_s, self.v2_m_s, self.v3_m_s]
    }
    /// The attitude `(phi, theta, psi)`, rad.
    pub fn attitude(&self) -> Attitude {
        Attitude::of(self.phi_rad, self.theta_rad, self.psi_rad)
    }
    /// The lateral motion stopped: no sideslip, roll or yaw rate (the vehicle at rest keeps its
    /// roll and heading).
    pub fn stop_lateral(&mut self) {
        self.v2_m_s = 0.0;
        self.p_rad_s = 0.0;
        self.r_rad_s = 0.0;
    }
}

/// The sines and cosines of the Euler angles (ZYX: heading, pitch, roll; docs/physics.md §15),
/// and the rotations between body and inertial (north-east-down) axes, applied one axis at a
/// time: with roll and heading zero each is the vertical-plane rotation by the pitch, bit for
/// bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attitude {
    pub sphi: f64,
    pub cphi: f64,
    pub st: f64,
    pub ct: f64,
    pub spsi: f64,
    pub cpsi: f64,
}

impl Attitude {
    #[inline]
    pub fn of(phi: f64, theta: f64, psi: f64) -> Attitude {
        let (sphi, cphi) = sin_cos(phi);
        let (st, ct) = theta.sin_cos();
        let (spsi, cpsi) = sin_cos(psi);
        Attitude { sphi, cphi, st, ct, spsi, cpsi }
    }
    /// `R b = Rz(psi) Ry(theta) Rx(phi) b`: body to inertial.
    #[inline]
    pub fn to_inertial(&self, b: [f64; 3]) -> [f64; 3] {
        let (x1, x2, x3) = (b[0], b[1] * self.cphi - b[2] * self.sphi, b[1] * self.sphi + b[2] * self.cphi);
        let (h1, h2, h3) = (x1 * self.ct + x3 * self.st, x2, -x1 * self.st + x3 * self.ct);
        [h1 * self.cpsi - h2 * self.spsi, h1 * self.spsi + h2 * self.cpsi, h3]
    }
    /// `R^T a`: inertial to body.
    #[inline]
    pub fn to_body(&self, a: [f64; 3]) -> [f64; 3] {
        let (g1, g2, g3) = (a[0] * self.cpsi + a[1] * self.spsi, -a[0] * self.spsi + a[1] * self.cpsi, a[2]);
        let (e1, e2, e3) = (g1 * self.ct - g3 * self.st, g2, g1 * self.st + g3 * self.ct);
        [e1, e2 * self.cphi + e3 * self.sphi, -e2 * self.sphi + e3 * self.cphi]
    }
    /// The inertial down axis in body axes, `k_b = R^T (0, 0, 1) = (-sin θ, sin φ cos θ, cos θ cos φ)`.
    #[inline]
    pub fn down(&self) -> [f64; 3] {
        [-self.st, self.sphi * self.ct, self.ct * self.cphi]
    }
    /// Euler-angle rates from body rates: `(phi', theta', psi')` (singular at |theta| = 90°; the
    /// flight envelope ends a run before it, docs/physics.md §15).
    #[inline]
    pub fn euler_rates(&self, p: f64, q: f64, r: f64) -> [f64; 3] {
        let yaw_part = q * self.sphi + r * self.cphi;
        [p + yaw_part * (self.st / self.ct), q * self.cphi - r * self.sphi, yaw_part / self.ct]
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
    /// External current added on top of the profile (north, east, down), m/s.
    pub current_add_m_s: [f64; 3],
    /// Roll-actuator command (rad of rotation or m of shift) and rudder command, rad; clamped
    /// to their travel.
    pub roll_cmd: f64,
    pub rudder_cmd_rad: f64,
    /// Heading hold: the roll actuator steered toward a heading, in place of `roll_cmd`
    /// ([`crate::heading_control`]).
    pub heading: Option<HeadingHold>,
    /// The depth-averaged current the vehicle's dead reckoning adds (north, east), m/s: its
    /// estimate from the last GPS fix, or zero (docs/physics.md §18).
    pub current_estimate_m_s: [f64; 2],
}

/// The heading loop's law inside the derivative, so that it acts continuously: the roll command
/// `k wrap(psi_set - psi)`, with the dive's gain while the nose is down and the climb's otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeadingHold {
    /// The heading to hold, rad; with `leg`, the route's line of sight at the state instead.
    pub setpoint_rad: f64,
    pub leg: Option<crate::navigation::Leg>,
    pub k_dive: f64,
    pub k_climb: f64,
    /// The largest command in the dive and the climb (actuator unit).
    pub a_max_dive: f64,
    pub a_max_climb: f64,
    /// Along a route: the current to correct the heading for (zero: steer the line of sight
    /// itself) and the horizontal speeds through the water in the dive and the climb, m/s
    /// ([`crate::navigation::ferry_heading_rad`]).
    pub ferry_current_m_s: [f64; 2],
    pub ferry_speed_dive_m_s: f64,
    pub ferry_speed_climb_m_s: f64,
}

impl HeadingHold {
    /// The gain and the largest command in force at `s`.
    #[inline]
    pub fn gain(&self, s: &State) -> (f64, f64) {
        if s.theta_rad < 0.0 {
            (self.k_dive, self.a_max_dive)
        } else {
            (self.k_climb, self.a_max_climb)
        }
    }
    /// The roll command at `s` and its rate per unit of heading rate (zero where limited).
    #[inline]
    pub fn command_and_slope(&self, s: &State) -> (f64, f64) {
        let (k, a_max) = self.gain(s);
        let setpoint = match &self.leg {
            Some(leg) => self.route_heading_rad(leg, s),
            None => self.setpoint_rad,
        };
        let a = k * wrap_angle_rad(setpoint - s.psi_rad);
        if a.abs() <= a_max {
            (a, -k)
        } else {
            (a_max.copysign(a), 0.0)
        }
    }
    /// Along a route, the heading to steer at `s`: the line of sight from the dead-reckoned
    /// position, corrected for the current ([`crate::navigation::ferry_heading_rad`]).
    #[inline]
    pub fn route_heading_rad(&self, leg: &crate::navigation::Leg, s: &State) -> f64 {
        let course = leg.bearing_rad([s.dr_north_m, s.dr_east_m]);
        let speed = if s.theta_rad < 0.0 { self.ferry_speed_dive_m_s } else { self.ferry_speed_climb_m_s };
        crate::navigation::ferry_heading_rad(course, self.ferry_current_m_s, speed)
    }
    /// The roll command at `s`.
    #[inline]
    pub fn command(&self, s: &State) -> f64 {
        self.command_and_slope(s).0
    }
}

impl Commands {
    /// The roll actuator's command at `s`: the heading loop's, or `roll_cmd`.
    #[inline]
    pub fn roll_position(&self, s: &State) -> f64 {
        match self.heading {
            Some(h) => h.command(s),
            None => self.roll_cmd,
        }
    }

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
            current_add_m_s: [0.0; 3],
            roll_cmd: 0.0,
            rudder_cmd_rad: 0.0,
            heading: None,
            current_estimate_m_s: [0.0; 2],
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
    /// Lateral-directional coefficients, the roll actuator and the rudder (docs/physics.md §15).
    pub lateral: LateralCoeffs,
    pub roll: RollActuator,
    pub rudder: Shifter,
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
    pub beta_rad: f64,
    pub side_force_n: f64,
    pub roll_power_w: f64,
    pub rudder_power_w: f64,
    /// Ground velocity (north, east, down), m/s.
    pub ground_velocity_m_s: [f64; 3],
    /// Horizontal velocity through the water (north, east), m/s: `R v` (zero held at the surface).
    pub water_velocity_m_s: [f64; 2],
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
    /// Roll and yaw inertia with the offset masses (their products of inertia neglected), kg·m².
    pub j1_kg_m2: f64,
    pub j3_kg_m2: f64,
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
        let j1 = self.lateral.j1_kg_m2 + offsets.iter().map(|m| m.mass_kg * m.r3_m * m.r3_m).sum::<f64>();
        let j3 = self.lateral.j3_kg_m2 + offsets.iter().map(|m| m.mass_kg * m.r1_m * m.r1_m).sum::<f64>();
        MassProps {
            m_v_kg: m_v,
            m_rigid_kg: m_rigid,
            m0_kg: m0,
            j2_kg_m2: j2,
            j1_kg_m2: j1,
            j3_kg_m2: j3,
            offsets,
            hull_volume_m3: v_hull,
        }
    }

    /// The flight at `s` under `cmd` stays in the vertical plane: nothing lateral in the state (no
    /// roll, heading, sway, roll or yaw rate, the roll actuator and rudder centred) and nothing
    /// that would take it out (roll and rudder commands, an east current). Then every lateral
    /// component of the derivative is exactly zero, and stays so under any change of the
    /// vertical-plane components.
    pub fn is_planar(&self, s: &State, cmd: &Commands) -> bool {
        [s.phi_rad, s.psi_rad, s.v2_m_s, s.p_rad_s, s.r_rad_s, s.roll_actuator, s.rudder_rad]
            .iter()
            .chain(&[cmd.roll_cmd, cmd.rudder_cmd_rad, cmd.current_add_m_s[1]])
            .all(|v| *v == 0.0)
            && cmd.heading.is_none()
            && !self.current.has_east()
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
        let (m0, m_mm) = (mp.m0_kg, self.m_mm_kg);
        let m1 = mp.m_rigid_kg + self.m_f1_kg;
        let m2 = mp.m_rigid_kg + self.lateral.m_f2_kg;
        let m3 = mp.m_rigid_kg + self.m_f3_kg;

        let att = s.attitude();
        let st = att.st;
        let k = att.down();
        let (v1, v2, v3) = (s.v1_m_s, s.v2_m_s, s.v3_m_s);
        let (p, q, r) = (s.p_rad_s, s.q_rad_s, s.r_rad_s);
        let flow = Flow::of(v1, v2, v3);
        let (speed, alpha, sa, ca) = (flow.speed_m_s, flow.alpha_rad, flow.sa, flow.ca);

        // Current and its shear (docs/physics.md §5, §15), in body axes
        let c = self.current.at(z, cmd.current_add_m_s);
        let ground = att.to_inertial([v1, v2, v3]);
        let zr_dot = ground[2]; // z_r' = z' - c_z
        let dc_dz = [c.dcx_dz_1_s, c.dcy_dz_1_s, c.dcz_dz_1_s];
        let [a1, a2, a3] = att.to_body(dc_dz.map(|d| c.cz_m_s * d)); // a_w = c_z ∂c/∂z
        let [s1, s2, s3] = att.to_body(dc_dz);
        let vort = att.to_body([-c.dcy_dz_1_s, c.dcx_dz_1_s, 0.0]);
        let w_rel = [p - 0.5 * vort[0], q - 0.5 * vort[1], r - 0.5 * vort[2]];

        // Rudder and roll actuator (their commands are held over a step, but for the heading
        // loop's, whose rate enters `r_p''` below)
        let rud = self.rudder.rate(s.rudder_rad, cmd.rudder_cmd_rad);
        let roll = self.roll.servo.rate(s.roll_actuator, cmd.roll_position(s));
        let off = self.roll.offset(s.roll_actuator, self.r_p3_m);
        let (r_p2, r_p3) = (off.r_p2_m, off.r_p3_m);

        let hl = self.hydro.body_loads(&self.lateral, &flow, w_rel, s.rudder_rad);
        let (lift, drag, side) = (hl.lift_n, hl.drag_n, hl.side_force_n);
        let (cb, sb) = (flow.cb, flow.sb);

        // Shifter command and kinematics
        let r_p1 = s.r_p1_m;
        let cmd_m = cmd.shifter.position_m(s);
        let pid = match cmd.shifter {
            ShifterCommand::Fixed(_) => None,
            ShifterCommand::Pid { setpoint_rad, kp_m_rad, ki_m_rad_s, kd_m_s_rad, .. } => {
                Some((wrap_angle_rad(setpoint_rad - s.theta_rad), kp_m_rad, ki_m_rad_s, kd_m_s_rad))
            }
        };
        let sh = self.shifter.rate(r_p1, cmd_m);
        let full = self.dynamics == DynamicsKind::Full && !cmd.hold;
        // the PID command's rate `kp theta' - ki e + kd q'` takes the pitch rate of the Euler angle,
        // `theta' = q cos phi - r sin phi`, not the body rate `q` (the same in the vertical plane)
        let euler = att.euler_rates(p, q, r);
        let (rd, a_free, b_q) = if full {
            match pid {
                Some((e, kp, ki, kd)) => (
                    sh.rate_m_s,
                    sh.accel_free_m_s2 + sh.gain_cmd_rate * (kp * euler[1] - ki * e),
                    sh.gain_cmd_rate * kd,
                ),
                None => (sh.rate_m_s, sh.accel_free_m_s2, 0.0),
            }
        } else {
            (0.0, 0.0, 0.0)
        };
        // r_p' and the part of r_p'' known before the accelerations, lateral and vertical
        // the heading loop's command rate is `-k psi'` (its setpoint is held)
        let roll_cmd_rate = cmd.heading.map_or(0.0, |h| h.command_and_slope(s).1 * euler[2]);
        let (ad, add) =
            if full { (roll.rate_m_s, roll.accel_free_m_s2 + roll.gain_cmd_rate * roll_cmd_rate) } else { (0.0, 0.0) };
        let (rd2, rd3) = (ad * off.d_r_p2, ad * off.d_r_p3);
        let (rdd2, rdd3) = (add * off.d_r_p2 + ad * ad * off.dd_r_p2, add * off.d_r_p3 + ad * ad * off.dd_r_p3);

        let mut d = State::default();
        if !cmd.hold {
            let p1 = m_mm * (v1 + q * r_p3 + rd - r * r_p2);
            let p2 = m_mm * (v2 + r * r_p1 - p * r_p3 + rd2);
            let p3 = m_mm * (v3 - q * r_p1 + p * r_p2 + rd3);
            // m0 g k_b + F + the current's forces; the lateral terms last
            let f1 = -m0 * g * st + lift * sa - drag * ca * cb - m0 * a1 - mp.m_v_kg * s1 * zr_dot - side * ca * sb;
            let f2 = m0 * g * k[1] + side * cb - drag * sb - m0 * a2 - mp.m_v_kg * s2 * zr_dot;
            let f3 = m0 * g * k[2] - lift * ca - drag * sa * cb - m0 * a3 - mp.m_v_kg * s3 * zr_dot - side * sa * sb;
            // the pitching moment of §5, then the terms of §15 that vanish in the vertical plane
            let mut m_q = (m3 - m1) * v1 * v3 - (r_p1 * p1 + r_p3 * p3) * q - m_mm * g * (r_p1 * k[2] + r_p3 * st)
                + hl.moment_nm[1]
                - m_mm * (r_p3 * a1 - r_p1 * a3)
                - m_mm * zr_dot * (r_p3 * s1 - r_p1 * s3);
            for o in &mp.offsets {
                m_q -= o.mass_kg
                    * (g * (o.r1_m * k[2] + o.r3_m * st)
                        + (o.r3_m * a1 - o.r1_m * a3)
                        + zr_dot * (o.r3_m * s1 - o.r1_m * s3));
            }
            // h = J w + r_p × P_p, u = w × r_p
            let h1 = mp.j1_kg_m2 * p + (r_p2 * p3 - r_p3 * p2);
            let h2 = mp.j2_kg_m2 * q + (r_p3 * p1 - r_p1 * p3);
            let h3 = mp.j3_kg_m2 * r + (r_p1 * p2 - r_p2 * p1);
            let (u1, u2, u3) = (q * r_p3 - r * r_p2, r * r_p1 - p * r_p3, p * r_p2 - q * r_p1);
            m_q += (h3 * p - h1 * r) + r_p2 * (p * p1 + r * p3);
            // roll and yaw moments: h × w + (M v) × v + u × P_p + m_mm g r_p × k_b + T + currents
            let mut m_p = (h2 * r - h3 * q)
                + (m2 - m3) * v2 * v3
                + (u2 * p3 - u3 * p2)
                + m_mm * g * (r_p2 * k[2] - r_p3 * k[1])
                + hl.moment_nm[0]
                - m_mm * (r_p2 * a3 - r_p3 * a2)
                - m_mm * zr_dot * (r_p2 * s3 - r_p3 * s2);
            let mut m_r = (h1 * q - h2 * p)
                + (m1 - m2) * v1 * v2
                + (u1 * p2 - u2 * p1)
                + m_mm * g * (r_p1 * k[1] - r_p2 * k[0])
                + hl.moment_nm[2]
                - m_mm * (r_p1 * a2 - r_p2 * a1)
                - m_mm * zr_dot * (r_p1 * s2 - r_p2 * s1);
            for o in &mp.offsets {
                // offset masses lie in the plane of symmetry (r_i2 = 0)
                m_p -= o.mass_kg * (g * (o.r3_m * k[1]) - o.r3_m * a2 - zr_dot * o.r3_m * s2);
                m_r -= o.mass_kg * (-g * (o.r1_m * k[1]) + o.r1_m * a2 + zr_dot * o.r1_m * s2);
            }
            // c = m_mm (w × r_p' + r_p'') without the unknown accelerations; its vertical-plane
            // parts (the shifter's a_free and q r_p1') stay in the rows below as before
            let (wr1, wr2, wr3) = (q * rd3 - r * rd2, r * rd - p * rd3, p * rd2 - q * rd);
            let c1x = m_mm * (q * rd3 - r * rd2);
            let c2 = m_mm * (wr2 + rdd2);
            let c3x = m_mm * (p * rd2 + rdd3);
            let c1 = m_mm * (wr1 + a_free);
            let c3 = m_mm * (wr3 + rdd3);
            // right-hand sides, longitudinal (v1, v3, q) as in §5 and then their lateral terms
            let r1 = f1 - m3 * v3 * q - p3 * q - m_mm * a_free + ((m2 * v2 + p2) * r - c1x);
            let r2 = f3 + m1 * v1 * q + p1 * q + m_mm * q * rd + (-(m2 * v2 + p2) * p - c3x);
            let r3 = m_q - m_mm * r_p3 * a_free - m_mm * r_p1 * q * rd - (r_p3 * c1x - r_p1 * c3x);
            // lateral (v2, p, r)
            let t1 = f2 + (m3 * v3 + p3) * p - (m1 * v1 + p1) * r - c2;
            let t2 = m_p - (r_p2 * c3 - r_p3 * c2);
            let t3 = m_r - (r_p1 * c2 - r_p2 * c1);
            // the 6×6 mass matrix: longitudinal arrow block, lateral block, their coupling
            let a11 = m1 + m_mm;
            let a13 = m_mm * (r_p3 + b_q);
            let a22 = m3 + m_mm;
            let a23 = -m_mm * r_p1;
            let a31 = m_mm * r_p3;
            let a32 = -m_mm * r_p1;
            let a33 = mp.j2_kg_m2 + m_mm * r_p3 * (r_p3 + b_q) + m_mm * r_p1 * r_p1;
            let long = [a11, a13, a22, a23, a31, a32, a33];
            let lat = [
                [m2 + m_mm, -m_mm * r_p3, m_mm * r_p1],
                [-m_mm * r_p3, mp.j1_kg_m2 + m_mm * (r_p2 * r_p2 + r_p3 * r_p3), -m_mm * r_p1 * r_p3],
                [m_mm * r_p1, -m_mm * r_p1 * r_p3, mp.j3_kg_m2 + m_mm * (r_p1 * r_p1 + r_p2 * r_p2)],
            ];
            // rows (v1, v3, q) × columns (v2, p, r), and rows (v2, p, r) × columns (v1, v3, q)
            let lt =
                [[0.0, 0.0, -m_mm * r_p2], [0.0, m_mm * r_p2, 0.0], [0.0, -m_mm * r_p1 * r_p2, -m_mm * r_p2 * r_p3]];
            let tl = [
                [0.0, 0.0, 0.0],
                [0.0, m_mm * r_p2, -m_mm * r_p1 * r_p2],
                [-m_mm * r_p2, 0.0, -m_mm * r_p2 * (r_p3 + b_q)],
            ];
            let (acc, lat_acc) = solve_coupled(&long, &lat, &lt, &tl, [r1, r2, r3], [t1, t2, t3]);
            d.x_m = ground[0] + c.cx_m_s;
            d.y_m = ground[1] + c.cy_m_s;
            d.z_m = ground[2] + c.cz_m_s;
            d.dr_north_m = ground[0] + cmd.current_estimate_m_s[0];
            d.dr_east_m = ground[1] + cmd.current_estimate_m_s[1];
            d.water_path_m = ground[0].hypot(ground[1]);
            d.theta_rad = euler[1];
            d.phi_rad = euler[0];
            d.psi_rad = euler[2];
            d.q_rad_s = acc[2];
            d.v1_m_s = acc[0];
            d.v3_m_s = acc[1];
            d.v2_m_s = lat_acc[0];
            d.p_rad_s = lat_acc[1];
            d.r_rad_s = lat_acc[2];
        } else {
            let drift = surface_drift_m_s(&self.current, cmd);
            d.x_m = drift[0];
            d.y_m = drift[1];
            d.dr_north_m = cmd.current_estimate_m_s[0];
            d.dr_east_m = cmd.current_estimate_m_s[1];
        }
        d.r_p1_m = sh.rate_m_s;
        d.roll_actuator = roll.rate_m_s;
        d.rudder_rad = rud.rate_m_s;
        let er = self.engine.rate(s.engine, cmd.engine_target, p_gauge, g, z);
        d.engine = er.rate;
        // PID integral with anti-windup: it stops while the command is beyond the travel
        d.pid_integral_rad_s = match pid {
            Some((e, ..)) if !cmd.hold && !sh.clamped => e,
            _ => 0.0,
        };
        let mm_power = self.shifter.power_w(sh.rate_m_s);
        let roll_power = self.roll.servo.power_w(roll.rate_m_s);
        let rudder_power = self.rudder.power_w(rud.rate_m_s);
        d.pump_j = er.pump_power_w * cmd.book_pump;
        d.valve_j = er.valve_power_w * cmd.book_valve;
        // the attitude actuators: shifter, roll actuator, rudder
        d.movable_mass_j = mm_power + roll_power + rudder_power;
        d.hotel_j = cmd.hotel_power_w;
        d.communication_j = cmd.communication_power_w;

        let aux = Aux {
            speed_m_s: speed,
            alpha_rad: alpha,
            lift_n: lift,
            drag_n: drag,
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
            beta_rad: flow.beta_rad,
            side_force_n: side,
            roll_power_w: roll_power,
            rudder_power_w: rudder_power,
            ground_velocity_m_s: [d.x_m, d.y_m, d.z_m],
            water_velocity_m_s: if cmd.hold { [0.0; 2] } else { [ground[0], ground[1]] },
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

/// Ground velocity (north, east) of a vehicle held at the surface (docs/physics §8: there is no
/// free-surface model): the depth is held and the vehicle drifts with the surface current
/// `c(0)`, the host's added current included.
#[inline]
pub fn surface_drift_m_s(current: &Current, cmd: &Commands) -> [f64; 2] {
    let c = current.at(0.0, cmd.current_add_m_s);
    [c.cx_m_s, c.cy_m_s]
}

/// `(sin a, cos a)`, with `a = ±0` answered without the library call (the result is the same:
/// `(±0, 1)`): the roll, the heading and the roll actuator are zero in the vertical plane, where
/// their three sines and cosines would otherwise be much of the cost of a derivative.
#[inline]
pub fn sin_cos(a: f64) -> (f64, f64) {
    if a == 0.0 {
        (a, 1.0)
    } else {
        a.sin_cos()
    }
}

/// Solve the 6×6 system `[[L, LT], [TL, T]] (x_L, x_T) = (b_L, b_T)` of the three-dimensional
/// equations by its blocks: `L` the longitudinal arrow matrix `[a11, a13, a22, a23, a31, a32,
/// a33]` of (v1', v3', q') ([`solve_arrow3`]), `T` the lateral 3×3 of (v2', p', r'), `LT` and
/// `TL` their coupling (zero without a lateral offset of the movable mass). With the Schur
/// complement `S = T - TL L⁻¹ LT`: `x_T = S⁻¹ (b_T - TL L⁻¹ b_L)`, `x_L = L⁻¹ b_L - L⁻¹ LT x_T`;
/// with no coupling and `b_T = 0`, `x_L` is the arrow solve bit for bit and `x_T = 0`. NaN
/// where singular.
#[inline]
pub fn solve_coupled(
    long: &[f64; 7],
    lat: &[[f64; 3]; 3],
    lt: &[[f64; 3]; 3],
    tl: &[[f64; 3]; 3],
    b_l: [f64; 3],
    b_t: [f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let [a11, a13, a22, a23, a31, a32, a33] = *long;
    let arrow = |r: [f64; 3]| solve_arrow3(a11, a13, a22, a23, a31, a32, a33, r[0], r[1], r[2]);
    let y = arrow(b_l);
    // a zero column of the coupling solves to zero, and a zero right-hand side of the lateral
    // block too: in the vertical plane no solve is needed to know it
    let cols: [[f64; 3]; 3] = std::array::from_fn(|j| {
        let c = [lt[0][j], lt[1][j], lt[2][j]];
        if c == [0.0; 3] {
            [0.0; 3]
        } else {
            arrow(c)
        }
    });
    let rhs = nalgebra::Vector3::from_fn(|i, _| b_t[i] - (tl[i][0] * y[0] + tl[i][1] * y[1] + tl[i][2] * y[2]));
    let x_t = if rhs.iter().all(|v| *v == 0.0) {
        [0.0; 3]
    } else {
        let schur = nalgebra::Matrix3::from_fn(|i, j| {
            lat[i][j] - (tl[i][0] * cols[j][0] + tl[i][1] * cols[j][1] + tl[i][2] * cols[j][2])
        });
        match schur.lu().solve(&rhs) {
            Some(x) => [x[0], x[1], x[2]],
            None => [f64::NAN; 3],
        }
    };
    let x_l = std::array::from_fn(|i| y[i] - (cols[0][i] * x_t[0] + cols[1][i] * x_t[1] + cols[2][i] * x_t[2]));
    (x_l, x_t)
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
