//! The built-in autopilot (docs/physics.md §8): external mode, CGSM and HGSM (seed 000) with their
//! phases, and the steady-glide mode; pitch held by a PID on the movable mass (seed 001) with
//! the trim position as feed-forward.
//!
//! CGSM: at the surface communication (`t_com`, 1.244 kJ) → vent to `-m_b1` → dive under the
//! pitch PID → start pumping to `+m_b2` `pump_start_above_m` above the target depth → climb once
//! `z' < 0` → surface at `z ≤ z_s`. There is no free-surface model: at the surface the vehicle is
//! held at rest in the water (velocities zero, depth held) and drifts with the surface current
//! `c_x(0)` while the engine and shifter work; at release it starts at rest at the dive pitch
//! (the pitch-over at the surface is not modelled). A cycle's range is the signed displacement
//! along the track from one surfacing to the next, the surface drift included: a glider set
//! back by a current has a negative range, and so a negative range per energy.
//! HGSM: neutral at its top depth; after the first dive it turns at `top + margin` (vent while
//! still climbing, dive once `z' > 0`) `hgsm_yoyos` times, then climbs to the surface with its
//! own, surface-referenced climb target (the yo-yo target, referenced to neutral at the top
//! depth, leaves the glider heavy at the surface).
//!
//! Cycles ([`CycleKind`]): a CGSM cycle runs surface to surface (closed at the surface
//! crossing); an HGSM mission is a descent leg (surface → bottom → top), `hgsm_yoyos − 1` yo-yos
//! (top → bottom → top) and a surfacing leg (top → bottom → surface, closed when the
//! communication at the surface is done, so that it carries the communication charge). The
//! mission ends after `max_cycles` completed cycles of the kind `count_kind` (any kind if
//! `None`), wherever that cycle ends: at the surface or at a yo-yo turn.
//! A stall is no vertical progress (`|z'|` below `stall_speed_m_s` in the glide direction) for
//! longer than `stall_time_s` in a dive or climb.

use crate::model::{AttitudeEnergy, AutopilotMode, Inputs};
use crate::physics::dynamics::{Commands, Plant, ShifterCommand, State};
use crate::physics::energy::EnergyBooking;

/// Autopilot phase; the `i32` code is the FMU output `phase`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Phase {
    /// External mode: actuators follow the inputs.
    #[default]
    External = 0,
    /// At the surface, communicating.
    Communication = 1,
    /// Venting oil / taking ballast for the dive (at the surface, or at the HGSM top turn).
    Vent = 2,
    Dive = 3,
    /// Pumping for the climb near the bottom (still descending).
    Pump = 4,
    Climb = 5,
    /// Mission complete, held at the surface.
    Finished = 6,
    SteadyGlide = 7,
    /// At the surface of a route mission, waiting for the GPS fix (before the communication).
    Fix = 8,
}

impl Phase {
    pub fn code(self) -> i32 {
        self as i32
    }
    pub fn from_code(c: i32) -> Option<Phase> {
        use Phase::*;
        [External, Communication, Vent, Dive, Pump, Climb, Finished, SteadyGlide, Fix]
            .get(usize::try_from(c).ok()?)
            .copied()
    }
}

/// What a completed cycle was; the `i32` code is the FMU output `cycle.kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CycleKind {
    /// No cycle completed yet.
    #[default]
    None = 0,
    /// Surface to surface (CGSM; an HGSM without turns at depth).
    SurfaceToSurface = 1,
    /// HGSM: surface → bottom → top depth.
    Descent = 2,
    /// HGSM: top → bottom → top depth.
    Yoyo = 3,
    /// HGSM: top → bottom → surface, and the communication there.
    Surfacing = 4,
}

/// Number of [`CycleKind`] codes.
pub const CYCLE_KINDS: usize = 5;

impl CycleKind {
    pub fn code(self) -> i32 {
        self as i32
    }
    pub fn from_code(c: i32) -> Option<CycleKind> {
        use CycleKind::*;
        [None, SurfaceToSurface, Descent, Yoyo, Surfacing].get(usize::try_from(c).ok()?).copied()
    }
}

/// Range (signed, m), energy (J) and duration (s) of one completed cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Leg {
    pub range_m: f64,
    pub energy_j: f64,
    pub time_s: f64,
}

/// Resolved autopilot parameters (fixed for a run).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Autopilot {
    /// The heading loop (zero gains where none could be designed).
    pub heading: crate::heading_control::HeadingLoop,
    /// The waypoint route the mission steers along (empty: none).
    pub route: crate::navigation::Route,
    /// The horizontal speeds through the water at the dive and climb trims, m/s: what the ferry
    /// angle takes the vehicle to make in each glide.
    pub nav_speed_dive_m_s: f64,
    pub nav_speed_climb_m_s: f64,
    pub mode: AutopilotMode,
    /// Which input commands the engine in the external and guided modes.
    pub buoyancy_command: crate::config::autopilot::BuoyancyCommand,
    pub dive_pitch_rad: f64,
    pub climb_pitch_rad: f64,
    pub pump_start_depth_m: f64,
    pub surface_depth_m: f64,
    pub hgsm_turn_depth_m: f64,
    pub hgsm_yoyos: u32,
    pub max_cycles: u32,
    /// The kind `max_cycles` counts (`None`: every completed cycle).
    pub count_kind: Option<CycleKind>,
    /// Yo-yos in one deployment between surfacings, for the deployment figure of merit.
    pub deployment_yoyos: u32,
    pub kp_m_rad: f64,
    pub ki_m_rad_s: f64,
    pub kd_m_s_rad: f64,
    pub stall_speed_m_s: f64,
    pub stall_time_s: f64,
    /// Neutral engine state at the surface (reference of inputs and CGSM amounts).
    pub neutral_engine: f64,
    /// Engine targets of dive and climb (absolute engine unit).
    pub dive_target: f64,
    pub climb_target: f64,
    /// HGSM: the climb that surfaces, referenced to neutral at the surface.
    pub surfacing_climb_target: f64,
    /// Amounts (magnitudes) for the "paper" booking, engine unit.
    pub dive_amount: f64,
    pub climb_amount: f64,
    pub surfacing_climb_amount: f64,
    /// Trim movable-mass positions used as PID feed-forward, m.
    pub ff_dive_m: f64,
    pub ff_climb_m: f64,
    pub ff_surfacing_climb_m: f64,
    /// SteadyGlide: held actuators.
    pub steady_r_p1_m: f64,
    pub steady_engine: f64,
    pub hotel_power_w: f64,
    pub communication_energy_j: f64,
    pub communication_time_s: f64,
    pub booking: EnergyBooking,
    pub oil_engine: bool,
    pub attitude: AttitudeEnergy,
    pub attitude_energy_per_cycle_j: f64,
    /// Tolerance on reaching a ballast target at the surface, engine unit.
    pub engine_tol: f64,
}

/// The autopilot's dynamic (discrete) state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AutopilotState {
    pub phase: Phase,
    pub phase_time_s: f64,
    pub cycle_count: u32,
    pub yoyo_count: u32,
    pub stalled: bool,
    pub finished: bool,
    pub cycle_start_x_m: f64,
    pub cycle_start_time_s: f64,
    pub cycle_start_energy_j: f64,
    pub last_cycle_range_m: f64,
    pub last_cycle_energy_j: f64,
    pub last_cycle_time_s: f64,
    pub stall_timer_s: f64,
    /// Oil vented / pumped in the current cycle (paper booking), engine unit.
    pub vented: f64,
    pub pumped: f64,
    /// Per-cycle attitude charges booked so far, J.
    pub attitude_charged_j: f64,
    /// Kind of the last completed cycle, completed cycles of each kind, and the last completed
    /// cycle of each kind (indexed by [`CycleKind::code`]).
    pub last_kind: CycleKind,
    pub kind_counts: [u32; CYCLE_KINDS],
    pub legs: [Leg; CYCLE_KINDS],
    /// HGSM: surfaced, the surfacing leg closes when the communication is done.
    pub surfacing_pending: bool,
    /// The active waypoint of the route (its count once every one is reached).
    pub waypoint: u32,
    /// East position and heading where the current cycle began: its range is measured along
    /// that heading (docs/physics.md §7, §15).
    pub cycle_start_y_m: f64,
    pub cycle_heading_rad: f64,
    /// The closest the vehicle has come to the active waypoint (infinite until the first
    /// step toward it), m, and when, s.
    pub waypoint_best_m: f64,
    pub waypoint_best_time_s: f64,
    /// The depth-averaged current estimated at the last GPS fix (north, east; zero before the
    /// first), m/s, and when the position was last known (the last fix, or the start), s.
    pub current_estimate_m_s: [f64; 2],
    pub last_fix_time_s: f64,
    /// GPS fixes taken; the largest true distance of a waypoint when the vehicle judged it
    /// reached by its own position, m.
    pub fix_count: u32,
    pub worst_miss_m: f64,
    /// The last fix showed a current the vehicle cannot make headway against toward the active
    /// waypoint (with the current correction on).
    pub current_unstemmable: bool,
    /// The path through the water at the last fix (or the start), m, and the mean horizontal
    /// speed through the water over the interval before it (0 before the first fix), m/s.
    pub path_at_fix_m: f64,
    pub water_speed_m_s: f64,
}

/// Reals of [`AutopilotState::reals`].
pub const STATE_REALS: usize = 21;
/// Reals of [`AutopilotState::leg_reals`].
pub const STATE_LEG_REALS: usize = 3 * CYCLE_KINDS;
/// Integers of [`AutopilotState::integers`].
pub const STATE_INTEGERS: usize = 10 + CYCLE_KINDS;

impl AutopilotState {
    /// The last completed cycle of kind `k` (zero if none yet).
    pub fn leg(&self, k: CycleKind) -> Leg {
        self.legs[k.code() as usize]
    }

    /// The state's Reals but the legs, in the order of a saved state.
    pub fn reals(&self) -> [f64; STATE_REALS] {
        [
            self.phase_time_s,
            self.cycle_start_x_m,
            self.cycle_start_time_s,
            self.cycle_start_energy_j,
            self.last_cycle_range_m,
            self.last_cycle_energy_j,
            self.last_cycle_time_s,
            self.stall_timer_s,
            self.vented,
            self.pumped,
            self.attitude_charged_j,
            self.cycle_start_y_m,
            self.cycle_heading_rad,
            self.waypoint_best_m,
            self.waypoint_best_time_s,
            self.current_estimate_m_s[0],
            self.current_estimate_m_s[1],
            self.last_fix_time_s,
            self.worst_miss_m,
            self.path_at_fix_m,
            self.water_speed_m_s,
        ]
    }

    /// Range, energy and time of the last leg of each kind.
    pub fn leg_reals(&self) -> [f64; STATE_LEG_REALS] {
        let mut r = [0.0; STATE_LEG_REALS];
        for (k, l) in self.legs.iter().enumerate() {
            r[3 * k..3 * k + 3].copy_from_slice(&[l.range_m, l.energy_j, l.time_s]);
        }
        r
    }

    /// The phase, counters and flags, then the completed cycles of each kind.
    pub fn integers(&self) -> [i32; STATE_INTEGERS] {
        let mut i = [0; STATE_INTEGERS];
        i[..7].copy_from_slice(&[
            self.phase.code(),
            self.cycle_count as i32,
            self.yoyo_count as i32,
            self.stalled as i32,
            self.finished as i32,
            self.last_kind.code(),
            self.surfacing_pending as i32,
        ]);
        for (d, c) in i[7..7 + CYCLE_KINDS].iter_mut().zip(&self.kind_counts) {
            *d = *c as i32;
        }
        i[7 + CYCLE_KINDS] = self.waypoint as i32;
        i[8 + CYCLE_KINDS] = self.fix_count as i32;
        i[9 + CYCLE_KINDS] = self.current_unstemmable as i32;
        i
    }

    /// The state saved as [`Self::reals`], [`Self::leg_reals`] and [`Self::integers`]; `None`
    /// for a phase or cycle-kind code that does not exist.
    pub fn from_parts(
        r: &[f64; STATE_REALS],
        legs: &[f64; STATE_LEG_REALS],
        iv: &[i32; STATE_INTEGERS],
    ) -> Option<AutopilotState> {
        let mut kind_counts = [0u32; CYCLE_KINDS];
        for (k, c) in kind_counts.iter_mut().zip(&iv[7..7 + CYCLE_KINDS]) {
            *k = *c as u32;
        }
        let mut l = [Leg::default(); CYCLE_KINDS];
        for (k, leg) in l.iter_mut().enumerate() {
            *leg = Leg { range_m: legs[3 * k], energy_j: legs[3 * k + 1], time_s: legs[3 * k + 2] };
        }
        Some(AutopilotState {
            phase: Phase::from_code(iv[0])?,
            phase_time_s: r[0],
            cycle_count: iv[1] as u32,
            yoyo_count: iv[2] as u32,
            stalled: iv[3] != 0,
            finished: iv[4] != 0,
            cycle_start_x_m: r[1],
            cycle_start_time_s: r[2],
            cycle_start_energy_j: r[3],
            last_cycle_range_m: r[4],
            last_cycle_energy_j: r[5],
            last_cycle_time_s: r[6],
            stall_timer_s: r[7],
            vented: r[8],
            pumped: r[9],
            attitude_charged_j: r[10],
            last_kind: CycleKind::from_code(iv[5])?,
            kind_counts,
            legs: l,
            surfacing_pending: iv[6] != 0,
            waypoint: u32::try_from(iv[7 + CYCLE_KINDS]).ok()?,
            cycle_start_y_m: r[11],
            cycle_heading_rad: r[12],
            waypoint_best_m: r[13],
            waypoint_best_time_s: r[14],
            current_estimate_m_s: [r[15], r[16]],
            last_fix_time_s: r[17],
            worst_miss_m: r[18],
            path_at_fix_m: r[19],
            water_speed_m_s: r[20],
            fix_count: u32::try_from(iv[8 + CYCLE_KINDS]).ok()?,
            current_unstemmable: iv[9 + CYCLE_KINDS] != 0,
        })
    }
}

/// The discrete part of the autopilot at one state ([`Autopilot::mode`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub phase: Phase,
    pub cycle_count: u32,
    pub yoyo_count: u32,
    pub finished: bool,
    pub surfacing_pending: bool,
    pub shifter_clamped: bool,
    pub commands: Commands,
}

/// Energy booked so far under the autopilot's options.
pub fn booked_movable_mass_j(ap: &Autopilot, aps: &AutopilotState, s: &State) -> f64 {
    match ap.attitude {
        AttitudeEnergy::Motor => s.movable_mass_j,
        AttitudeEnergy::PerCycle => aps.attitude_charged_j,
    }
}

/// Total booked energy, J.
pub fn booked_total_j(ap: &Autopilot, aps: &AutopilotState, s: &State) -> f64 {
    s.pump_j + s.valve_j + booked_movable_mass_j(ap, aps, s) + s.hotel_j + s.communication_j
}

impl Autopilot {
    fn pid(&self, setpoint_rad: f64, ff_m: f64) -> ShifterCommand {
        ShifterCommand::Pid {
            setpoint_rad,
            feedforward_m: ff_m,
            kp_m_rad: self.kp_m_rad,
            ki_m_rad_s: self.ki_m_rad_s,
            kd_m_s_rad: self.kd_m_s_rad,
        }
    }

    /// This climb surfaces: an HGSM that has made its turns at depth (or makes none).
    fn climb_surfaces(&self, aps: &AutopilotState) -> bool {
        self.mode == AutopilotMode::Hgsm && aps.yoyo_count >= self.hgsm_yoyos
    }

    /// Engine target, feed-forward and paper-booking amount of the climb now flown.
    fn climb(&self, aps: &AutopilotState) -> (f64, f64, f64) {
        if self.climb_surfaces(aps) {
            (self.surfacing_climb_target, self.ff_surfacing_climb_m, self.surfacing_climb_amount)
        } else {
            (self.climb_target, self.ff_climb_m, self.climb_amount)
        }
    }

    /// PID toward the dive pitch while heavy, the climb pitch once buoyant.
    fn pid_by_buoyancy(&self, aps: &AutopilotState, plant: &Plant, s: &State) -> ShifterCommand {
        if plant.net_mass_kg(s.z_m, s.engine) > 0.0 {
            self.pid(self.dive_pitch_rad, self.ff_dive_m)
        } else {
            self.pid(self.climb_pitch_rad, self.climb(aps).1)
        }
    }

    /// The roll actuator's command at `s` (before its travel clamps it): the heading loop's under
    /// the heading hold, else the host's.
    pub fn roll_command(&self, aps: &AutopilotState, s: &State, inputs: &Inputs) -> f64 {
        match self.heading_hold(aps, inputs) {
            Some(h) => h.command(s),
            None => inputs.roll_cmd,
        }
    }

    /// The heading loop's law in force: the host's heading under its heading hold, else the
    /// route's line of sight on the leg to the active waypoint of a CGSM or HGSM mission (the
    /// bearing follows the position inside the derivative); `None`: the roll actuator follows the
    /// host's command.
    pub fn heading_hold(&self, aps: &AutopilotState, inputs: &Inputs) -> Option<crate::physics::dynamics::HeadingHold> {
        if inputs.heading_hold {
            Some(self.heading.hold(inputs.heading_cmd_rad))
        } else if self.navigates() && (aps.waypoint as usize) < self.route.n {
            Some(crate::physics::dynamics::HeadingHold {
                leg: Some(self.route.leg(aps.waypoint as usize)),
                ferry_current_m_s: self.current_used_m_s(aps),
                ferry_speed_dive_m_s: self.nav_speed_dive_m_s,
                ferry_speed_climb_m_s: self.nav_speed_climb_m_s,
                ..self.heading.hold(0.0)
            })
        } else {
            None
        }
    }

    /// The route makes no progress: at its last fix the vehicle had come no closer to the active
    /// waypoint than at a fix longer than the route's patience before (`None`: it had, or there
    /// is no route). Judged at the fixes only, where the vehicle knows where it is, so that an
    /// interval between fixes longer than the patience (an HGSM's yo-yos) is not a failure by
    /// itself.
    fn route_stalled(&self, aps: &AutopilotState) -> Option<(u32, f64, f64)> {
        let since = aps.last_fix_time_s - aps.waypoint_best_time_s;
        (self.navigates() && (aps.waypoint as usize) < self.route.n && since > self.route.patience_s).then_some((
            aps.waypoint,
            aps.waypoint_best_m,
            since,
        ))
    }

    /// How the route fails at `time_s`, the vehicle's own position at `own_m` (docs/physics.md
    /// §18): a current the last fix showed it cannot make headway against, or no progress at its
    /// fixes for `nav.patience` (`None`: neither). One place for the plant's built-in autopilot and
    /// the Autopilot FMU.
    pub fn route_failure(&self, aps: &AutopilotState, own_m: [f64; 2], time_s: f64) -> Option<crate::model::SimError> {
        use crate::model::SimError;
        if aps.current_unstemmable {
            let (_, course) = self.progress_toward_waypoint(aps, own_m);
            return Some(SimError::CurrentTooStrong {
                time_s,
                waypoint: aps.waypoint,
                north_m_s: aps.current_estimate_m_s[0],
                east_m_s: aps.current_estimate_m_s[1],
                course_deg: course.to_degrees(),
                speed_m_s: aps.water_speed_m_s,
            });
        }
        let (waypoint, closest_m, since_s) = self.route_stalled(aps)?;
        Some(SimError::RouteStalled {
            time_s,
            waypoint,
            closest_m,
            since_s,
            patience_s: self.route.patience_s,
            radius_m: self.route.acceptance_radius_m,
        })
    }

    /// The current the vehicle's dead reckoning and heading account for: its estimate along a
    /// route with the current correction on, else none (north, east), m/s.
    pub fn current_used_m_s(&self, aps: &AutopilotState) -> [f64; 2] {
        if self.navigates() && self.route.current_correction {
            aps.current_estimate_m_s
        } else {
            [0.0; 2]
        }
    }

    /// The speed the vehicle makes toward the active waypoint from its own position `p` through
    /// the estimated current, steering the ferry heading at the mean horizontal speed through the
    /// water it made over the last interval between fixes (its path through the water over the
    /// time: surface time and yo-yo turns included), m/s; the course to it, rad.
    pub fn progress_toward_waypoint(&self, aps: &AutopilotState, p: [f64; 2]) -> (f64, f64) {
        let course = self.route.guidance(aps.waypoint as usize, p).bearing_rad;
        (crate::navigation::progress_speed_m_s(course, aps.current_estimate_m_s, aps.water_speed_m_s), course)
    }

    /// The GPS fix at the end of the acquisition (docs/physics.md §18): the true position off by
    /// the fix's error; the current estimate from how far the dead reckoning was from it; the
    /// dead-reckoned position reset to it. With the current correction on, a current the vehicle
    /// cannot make headway against toward the active waypoint is marked.
    fn take_fix(&self, aps: &mut AutopilotState, s: &mut State, time_s: f64) {
        let e = crate::navigation::fix_error_m(&self.route.gps, aps.fix_count);
        let fix = [s.x_m + e[0], s.y_m + e[1]];
        let interval_s = time_s - aps.last_fix_time_s;
        let (dr, used) = ([s.dr_north_m, s.dr_east_m], self.current_used_m_s(aps));
        if interval_s > 0.0 {
            aps.current_estimate_m_s = crate::navigation::current_estimate_m_s(used, fix, dr, interval_s);
            aps.water_speed_m_s = (s.water_path_m - aps.path_at_fix_m) / interval_s;
        }
        aps.path_at_fix_m = s.water_path_m;
        s.dr_north_m = fix[0];
        s.dr_east_m = fix[1];
        aps.last_fix_time_s = time_s;
        aps.fix_count += 1;
        if (aps.waypoint as usize) < self.route.n {
            // Progress is judged where the vehicle knows where it is, at its fixes: a true approach
            // it could not know of (carried across the waypoint before a fix), or a dead reckoning
            // that had not yet learnt the current, must not stand as a record it can never beat.
            let d = crate::navigation::distance(fix, self.route.waypoint(aps.waypoint as usize));
            if d < aps.waypoint_best_m - crate::navigation::PROGRESS_M {
                aps.waypoint_best_m = d;
                aps.waypoint_best_time_s = time_s;
            }
            if self.route.current_correction {
                aps.current_unstemmable = self.progress_toward_waypoint(aps, fix).0 <= 0.0;
            }
        }
    }

    /// The mission steers along a route (CGSM or HGSM with waypoints).
    pub fn navigates(&self) -> bool {
        !self.route.is_empty() && matches!(self.mode, AutopilotMode::Cgsm | AutopilotMode::Hgsm)
    }

    /// Commands held over the next solver step.
    pub fn commands(&self, aps: &AutopilotState, plant: &Plant, s: &State, inputs: &Inputs) -> Commands {
        let mut c = Commands {
            shifter: ShifterCommand::Fixed(s.r_p1_m),
            engine_target: s.engine,
            hold: false,
            hotel_power_w: self.hotel_power_w,
            communication_power_w: 0.0,
            book_pump: 1.0,
            book_valve: 1.0,
            current_add_m_s: [inputs.current_add_x_m_s, inputs.current_add_y_m_s, inputs.current_add_z_m_s],
            roll_cmd: inputs.roll_cmd,
            rudder_cmd_rad: inputs.rudder_cmd_rad,
            heading: self.heading_hold(aps, inputs),
            current_estimate_m_s: self.current_used_m_s(aps),
        };
        let turning_at_depth = self.mode == AutopilotMode::Hgsm && aps.yoyo_count > 0;
        match aps.phase {
            Phase::External => {
                c.shifter = if inputs.pitch_hold {
                    self.pid(inputs.pitch_cmd_rad, inputs.movable_mass_cmd_m)
                } else {
                    ShifterCommand::Fixed(inputs.movable_mass_cmd_m)
                };
                c.engine_target = match self.buoyancy_command {
                    crate::config::autopilot::BuoyancyCommand::EngineUnit => self.neutral_engine + inputs.buoyancy_cmd,
                    // net buoyancy B at the surface: net mass -B there
                    crate::config::autopilot::BuoyancyCommand::NetBuoyancyKg => {
                        plant.engine_state_for_net_mass(0.0, -inputs.net_buoyancy_kg)
                    }
                };
                c.hold = inputs.surface_hold;
                c.communication_power_w = inputs.communication_power_w;
            }
            Phase::SteadyGlide => {
                c.shifter = ShifterCommand::Fixed(self.steady_r_p1_m);
                c.engine_target = self.steady_engine;
            }
            Phase::Communication => {
                c.hold = true;
                c.shifter = ShifterCommand::Fixed(self.ff_dive_m);
                c.communication_power_w = self.communication_energy_j / self.communication_time_s;
            }
            Phase::Fix => {
                c.hold = true;
                c.shifter = ShifterCommand::Fixed(self.ff_dive_m);
                c.communication_power_w = self.route.gps.power_w;
            }
            Phase::Vent => {
                c.engine_target = self.dive_target;
                if turning_at_depth {
                    c.shifter = self.pid_by_buoyancy(aps, plant, s);
                } else {
                    c.hold = true;
                    c.shifter = ShifterCommand::Fixed(self.ff_dive_m);
                }
            }
            Phase::Dive => {
                c.engine_target = self.dive_target;
                c.shifter = self.pid(self.dive_pitch_rad, self.ff_dive_m);
            }
            Phase::Pump => {
                c.engine_target = self.climb(aps).0;
                c.shifter = self.pid_by_buoyancy(aps, plant, s);
            }
            Phase::Climb => {
                let (target, ff, _) = self.climb(aps);
                c.engine_target = target;
                c.shifter = self.pid(self.climb_pitch_rad, ff);
            }
            Phase::Finished => {
                c.hold = true;
            }
        }
        if self.booking == EnergyBooking::Paper && self.oil_engine {
            c.book_valve = if aps.vented < self.dive_amount { 1.0 } else { 0.0 };
            c.book_pump = if aps.pumped < self.climb(aps).2 { 1.0 } else { 0.0 };
        }
        c
    }

    /// The discrete part of the autopilot at state `s`: its phase and counters, the commands it
    /// holds (which climb, which pitch, which booking) and whether the movable-mass command is
    /// clamped at the travel. Between two states inside one solver step it is constant unless an
    /// event happened there: a phase switch, the PID's pitch changing with the sign of the net
    /// buoyancy, a booking amount reached, the command reaching the travel. The error-controlled
    /// integrator locates where it changes (docs/physics.md §13).
    pub fn mode(&self, aps: &AutopilotState, plant: &Plant, s: &State, inputs: &Inputs) -> Mode {
        let commands = self.commands(aps, plant, s, inputs);
        Mode {
            phase: aps.phase,
            cycle_count: aps.cycle_count,
            yoyo_count: aps.yoyo_count,
            finished: aps.finished,
            surfacing_pending: aps.surfacing_pending,
            shifter_clamped: commands.shifter.position_m(s).abs() > plant.shifter.travel_m,
            commands,
        }
    }

    /// Time left until a switch the phase's clock decides (the end of the communication or of
    /// the GPS acquisition), s.
    pub fn time_to_switch_s(&self, aps: &AutopilotState) -> Option<f64> {
        let end = match aps.phase {
            Phase::Communication => self.communication_time_s,
            Phase::Fix => self.route.gps.acquisition_time_s,
            _ => return None,
        };
        Some((end - aps.phase_time_s).max(0.0))
    }

    fn enter(&self, aps: &mut AutopilotState, phase: Phase) {
        aps.phase = phase;
        aps.phase_time_s = 0.0;
        aps.stall_timer_s = 0.0;
    }

    /// Close the cycle at the crossing of depth `z_cross_m` inside the last step (linear
    /// interpolation between `old` and `s`, so range and time do not carry the step's overshoot).
    #[allow(clippy::too_many_arguments)]
    fn complete_cycle(
        &self,
        aps: &mut AutopilotState,
        kind: CycleKind,
        old: &State,
        s: &State,
        z_cross_m: f64,
        h_s: f64,
        time_s: f64,
    ) {
        if self.attitude == AttitudeEnergy::PerCycle {
            aps.attitude_charged_j += self.attitude_energy_per_cycle_j;
        }
        let dz = old.z_m - s.z_m;
        let f = if dz > 0.0 { ((old.z_m - z_cross_m) / dz).clamp(0.0, 1.0) } else { 1.0 };
        let (e_old, e_new) = (booked_total_j(self, aps, old), booked_total_j(self, aps, s));
        let e = e_old + f * (e_new - e_old);
        let x = old.x_m + f * (s.x_m - old.x_m);
        let y = old.y_m + f * (s.y_m - old.y_m);
        let heading = old.psi_rad + f * (s.psi_rad - old.psi_rad);
        let t = time_s - h_s + f * h_s;
        // signed: a glider set back by a current has a negative range (docs/physics §8); along
        // the heading the cycle began on (north in the vertical plane: the range is then the
        // north displacement, bit for bit)
        let (sh, ch) = crate::physics::dynamics::sin_cos(aps.cycle_heading_rad);
        aps.last_cycle_range_m = (x - aps.cycle_start_x_m) * ch + (y - aps.cycle_start_y_m) * sh;
        aps.cycle_start_y_m = y;
        aps.cycle_heading_rad = heading;
        aps.last_cycle_energy_j = e - aps.cycle_start_energy_j;
        aps.last_cycle_time_s = t - aps.cycle_start_time_s;
        aps.cycle_start_x_m = x;
        aps.cycle_start_energy_j = e;
        aps.cycle_start_time_s = t;
        aps.cycle_count += 1;
        aps.vented = 0.0;
        aps.pumped = 0.0;
        aps.last_kind = kind;
        aps.kind_counts[kind.code() as usize] += 1;
        aps.legs[kind.code() as usize] =
            Leg { range_m: aps.last_cycle_range_m, energy_j: aps.last_cycle_energy_j, time_s: aps.last_cycle_time_s };
    }

    /// The mission is complete: `max_cycles` cycles of the counted kind are done.
    fn mission_complete(&self, aps: &AutopilotState) -> bool {
        let done = match self.count_kind {
            None => aps.cycle_count,
            Some(k) => aps.kind_counts[k.code() as usize],
        };
        self.max_cycles > 0 && done >= self.max_cycles || self.navigates() && aps.waypoint as usize >= self.route.n
    }

    fn finish(&self, aps: &mut AutopilotState, s: &mut State) {
        Self::surface_hold(s);
        aps.finished = true;
        self.enter(aps, Phase::Finished);
    }

    fn surface_hold(s: &mut State) {
        s.v1_m_s = 0.0;
        s.v3_m_s = 0.0;
        s.q_rad_s = 0.0;
        s.stop_lateral();
    }

    /// Phase transitions after a step of `h_s` ending at `time_s`; `z_dot_m_s` is the ground
    /// vertical speed at the new state. May edit the state (surface hold, release pitch).
    /// Returns the number of cycles completed.
    pub fn update(
        &self,
        aps: &mut AutopilotState,
        old: &State,
        s: &mut State,
        z_dot_m_s: f64,
        h_s: f64,
        time_s: f64,
    ) -> u32 {
        aps.phase_time_s += h_s;
        if self.navigates() && (aps.waypoint as usize) < self.route.n {
            // the vehicle judges its arrival by its own position; how far it truly was is kept
            let (own, p) = ([s.dr_north_m, s.dr_east_m], [s.x_m, s.y_m]);
            if self.route.reached(aps.waypoint as usize, own) {
                let miss = crate::navigation::distance(p, self.route.waypoint(aps.waypoint as usize));
                aps.worst_miss_m = aps.worst_miss_m.max(miss);
                aps.waypoint += 1;
                aps.waypoint_best_m = f64::INFINITY;
                aps.waypoint_best_time_s = time_s;
            }
        }
        let de = s.engine - old.engine;
        if self.oil_engine {
            if de > 0.0 {
                aps.pumped += de;
            } else {
                aps.vented -= de;
            }
        }
        let before = aps.cycle_count;
        let hgsm = self.mode == AutopilotMode::Hgsm;
        match aps.phase {
            Phase::External | Phase::SteadyGlide | Phase::Finished => {}
            Phase::Fix => {
                if aps.phase_time_s >= self.route.gps.acquisition_time_s - 1e-9 {
                    self.take_fix(aps, s, time_s);
                    self.enter(aps, Phase::Communication);
                }
            }
            Phase::Communication => {
                if aps.phase_time_s >= self.communication_time_s - 1e-9 {
                    if aps.surfacing_pending {
                        // the HGSM's surfacing leg ends with its communication
                        aps.surfacing_pending = false;
                        self.complete_cycle(aps, CycleKind::Surfacing, old, s, s.z_m, h_s, time_s);
                        if self.mission_complete(aps) {
                            self.finish(aps, s);
                            return aps.cycle_count - before;
                        }
                    }
                    self.enter(aps, Phase::Vent);
                }
            }
            Phase::Vent => {
                if hgsm && aps.yoyo_count > 0 {
                    if z_dot_m_s > 0.0 {
                        self.enter(aps, Phase::Dive);
                    }
                } else if (s.engine - self.dive_target).abs() <= self.engine_tol {
                    // release at rest at the dive pitch
                    Self::surface_hold(s);
                    s.theta_rad = self.dive_pitch_rad;
                    self.enter(aps, Phase::Dive);
                }
            }
            Phase::Dive => {
                if s.z_m >= self.pump_start_depth_m {
                    self.enter(aps, Phase::Pump);
                } else {
                    self.track_stall(aps, z_dot_m_s, h_s);
                }
            }
            Phase::Pump => {
                if z_dot_m_s < 0.0 {
                    self.enter(aps, Phase::Climb);
                }
            }
            Phase::Climb => {
                if hgsm && aps.yoyo_count < self.hgsm_yoyos && s.z_m <= self.hgsm_turn_depth_m {
                    let kind = if aps.yoyo_count == 0 { CycleKind::Descent } else { CycleKind::Yoyo };
                    aps.yoyo_count += 1;
                    self.complete_cycle(aps, kind, old, s, self.hgsm_turn_depth_m, h_s, time_s);
                    if self.mission_complete(aps) {
                        self.finish(aps, s);
                    } else {
                        self.enter(aps, Phase::Vent);
                    }
                } else if s.z_m <= self.surface_depth_m {
                    let surfacing_leg = hgsm && self.hgsm_yoyos > 0;
                    aps.yoyo_count = 0;
                    Self::surface_hold(s);
                    if surfacing_leg {
                        aps.surfacing_pending = true;
                        self.enter(aps, self.at_surface());
                    } else {
                        self.complete_cycle(
                            aps,
                            CycleKind::SurfaceToSurface,
                            old,
                            s,
                            self.surface_depth_m,
                            h_s,
                            time_s,
                        );
                        if self.mission_complete(aps) {
                            self.finish(aps, s);
                        } else {
                            self.enter(aps, self.at_surface());
                        }
                    }
                } else {
                    self.track_stall(aps, -z_dot_m_s, h_s);
                }
            }
        }
        aps.cycle_count - before
    }

    /// The first phase at the surface: the GPS fix along a route, else the communication.
    fn at_surface(&self) -> Phase {
        if self.navigates() {
            Phase::Fix
        } else {
            Phase::Communication
        }
    }

    fn track_stall(&self, aps: &mut AutopilotState, progress_m_s: f64, h_s: f64) {
        if progress_m_s < self.stall_speed_m_s {
            aps.stall_timer_s += h_s;
            if aps.stall_timer_s > self.stall_time_s {
                aps.stalled = true;
            }
        } else {
            aps.stall_timer_s = 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_saved_parts_of_a_state_read_back_as_the_same_state() {
        // every field its own value, so that a value read from another's place shows
        let mut legs = [Leg::default(); CYCLE_KINDS];
        for (k, l) in legs.iter_mut().enumerate() {
            let k = k as f64;
            *l = Leg { range_m: 100.0 + k, energy_j: 200.0 + k, time_s: 300.0 + k };
        }
        let s = AutopilotState {
            phase: Phase::Pump,
            phase_time_s: 1.0,
            cycle_count: 2,
            yoyo_count: 3,
            stalled: true,
            finished: false,
            cycle_start_x_m: 4.0,
            cycle_start_time_s: 5.0,
            cycle_start_energy_j: 6.0,
            last_cycle_range_m: 7.0,
            last_cycle_energy_j: 8.0,
            last_cycle_time_s: 9.0,
            stall_timer_s: 10.0,
            vented: 11.0,
            pumped: 12.0,
            attitude_charged_j: 13.0,
            last_kind: CycleKind::Yoyo,
            kind_counts: [14, 15, 16, 17, 18],
            legs,
            surfacing_pending: true,
            cycle_start_y_m: 19.0,
            cycle_heading_rad: 20.0,
            waypoint: 21,
            waypoint_best_m: 22.0,
            waypoint_best_time_s: 23.0,
            current_estimate_m_s: [24.0, 25.0],
            last_fix_time_s: 26.0,
            fix_count: 27,
            worst_miss_m: 29.0,
            current_unstemmable: true,
            path_at_fix_m: 30.0,
            water_speed_m_s: 31.0,
        };
        assert_eq!(AutopilotState::from_parts(&s.reals(), &s.leg_reals(), &s.integers()), Some(s));
        let mut bad = s.integers();
        bad[0] = 99;
        assert_eq!(AutopilotState::from_parts(&s.reals(), &s.leg_reals(), &bad), None, "no phase 99");
        let mut bad = s.integers();
        bad[5] = 99;
        assert_eq!(AutopilotState::from_parts(&s.reals(), &s.leg_reals(), &bad), None, "no cycle kind 99");
    }
}
