//! The glider instance: inputs, state, stepping and outputs.
//!
//! This is the API the FMI layer binds to. [`Config`] ([`crate::config`]) holds every parameter
//! a trade study may vary (SI units, small enums, fixed-size arrays so it stays cheap to clone);
//! [`Glider::new`] validates it subsystem by subsystem and resolves the preset into a
//! [`Plant`]; [`Glider::step`] advances time by exactly `dt_s`, checking every solver step
//! against the flight envelope ([`crate::envelope`]; leaving it ends the run with
//! [`SimError::Envelope`]); [`Glider::outputs`] reports everything; [`Glider::save_state`] /
//! [`Glider::restore_state`] give a versioned, pointer-free little-endian byte layout.
//!
//! Units of the engine quantities ("engine unit"):
//! - oil bladder: m³ of oil in the external bladder;
//! - piston: m of piston displacement `d_p1` (positive draws water in, heavier);
//! - water pump: kg of ballast water.

use thiserror::Error;

mod stepping;

pub use crate::autopilot::CycleKind;
use crate::autopilot::{Autopilot, AutopilotState, Leg, Phase, STATE_INTEGERS, STATE_LEG_REALS, STATE_REALS};
use crate::config;
pub use crate::config::{
    AttitudeEnergy, AutopilotConfig, AutopilotMode, CompressionKind, Config, ConfigError, CurrentConfig, CurrentKind,
    EnergyConfig, EngineConfig, EngineKind, EnvelopeConfig, GainSource, HullConfig, InitConfig, SolverConfig,
    VehicleConfig, VehicleOverrides, WaterConfig, WaterKind, DEFAULT_MAX_STEP_S, DEFAULT_MIN_STEP_S,
    DEFAULT_PUMP_EFFICIENCY, DEFAULT_STEP_S, DEFAULT_TOLERANCE, DESIGN_CANDIDATES, RK4_STABLE_STEP_TIMES_RATE,
};
pub use crate::envelope::EnvelopeQuantity;
use crate::envelope::{self, Envelope};
pub use crate::physics::dynamics::DynamicsKind;
use crate::physics::dynamics::{Aux, Plant, State, STATE_LEN};
pub use crate::physics::energy::EnergyBooking;
use crate::physics::energy::{range_per_energy_m_j, EnergyBreakdown};
use crate::physics::trim::Trim;
use crate::pitch_control::Design;
use crate::solver::adaptive::{Adaptive, Limits};
use crate::solver::rosenbrock::Matrix;
pub use crate::solver::SolverKind;
pub use crate::vehicles::Preset;

// ---------------------------------------------------------------------------------------------
// Inputs, outputs, errors
// ---------------------------------------------------------------------------------------------

/// External commands (used in [`AutopilotMode::External`] and [`AutopilotMode::Guided`]; the
/// added current acts in every mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Movable-mass position command `r_p1`, m (clamped to the travel); with `pitch_hold` the
    /// pitch loop's feed-forward.
    pub movable_mass_cmd_m: f64,
    /// Engine command as an offset from neutral in the engine unit: oil bladder m³ (positive =
    /// more oil out = more buoyant), piston m `d_p1` (positive = heavier), water pump kg
    /// (positive = heavier). Clamped to the engine limits.
    pub buoyancy_cmd: f64,
    /// Engine command in the engine-independent unit, with `autopilot.buoyancy_command` = 1: the
    /// net buoyancy at the surface, kg (positive = buoyant, for every engine); the engine is
    /// driven to the state that gives it ([`Plant::engine_state_for_net_mass`]).
    pub net_buoyancy_kg: f64,
    /// Current added on top of the profile, inertial north / east / down, m/s.
    pub current_add_x_m_s: f64,
    pub current_add_y_m_s: f64,
    pub current_add_z_m_s: f64,
    /// Roll-actuator command: rotation of the movable mass, rad, or its lateral shift, m (the
    /// vehicle's `roll_kind`); clamped to the actuator's travel. Acts in every mode.
    pub roll_cmd: f64,
    /// Rudder command, rad (> 0 turns the nose to starboard); clamped to the rudder's travel
    /// (zero on a vehicle without one). Acts in every mode.
    pub rudder_cmd_rad: f64,
    /// The plant's heading loop steers the roll actuator toward `heading_cmd_rad`
    /// ([`crate::heading_control`]), in place of `roll_cmd`. Acts in every mode.
    pub heading_hold: bool,
    /// Heading setpoint under `heading_hold`, rad (clockwise from north).
    pub heading_cmd_rad: f64,
    /// The plant's pitch loop holds `pitch_cmd_rad` on the movable mass (seed 001), with
    /// `movable_mass_cmd_m` as its feed-forward; else the movable mass is positioned.
    pub pitch_hold: bool,
    /// Pitch setpoint under `pitch_hold`, rad.
    pub pitch_cmd_rad: f64,
    /// Hold the vehicle at rest at the surface (there is no free-surface model). Its start stops
    /// the vehicle; its end releases it at rest, at `pitch_cmd_rad` under `pitch_hold`
    /// ([`Glider::step`]), as the built-in autopilot releases a dive.
    pub surface_hold: bool,
    /// Communication load, W (booked as communication energy).
    pub communication_power_w: f64,
}

/// Everything a run reports (SI).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub time_s: f64,
    pub x_m: f64,
    pub depth_m: f64,
    pub pitch_rad: f64,
    pub pitch_rate_rad_s: f64,
    /// Speed relative to the water, m/s.
    pub speed_m_s: f64,
    pub alpha_rad: f64,
    /// Glide-path angle relative to the water `theta - alpha`, rad.
    pub glide_angle_rad: f64,
    /// `dz/dt` over ground, positive down, m/s.
    pub vertical_speed_m_s: f64,
    /// `dx/dt` over ground, m/s.
    pub horizontal_speed_m_s: f64,
    /// Net buoyancy `-m0 g` (positive = buoyant), N.
    pub net_buoyancy_n: f64,
    /// Engine state, engine unit (absolute), and its offset from (surface) neutral.
    pub engine_state: f64,
    pub engine_offset: f64,
    pub movable_mass_m: f64,
    pub movable_mass_cmd_m: f64,
    pub density_kg_m3: f64,
    pub temperature_c: f64,
    /// Absolute pressure, Pa.
    pub pressure_pa: f64,
    pub current_x_m_s: f64,
    pub current_z_m_s: f64,
    /// Drag power `D·V`, W.
    pub drag_power_w: f64,
    /// Phase code (see [`Phase`]): 0 external, 1 communication, 2 vent, 3 dive, 4 pump,
    /// 5 climb, 6 mission complete, 7 steady glide.
    pub phase: i32,
    pub cycle_count: i32,
    pub energy_pump_j: f64,
    pub energy_valve_j: f64,
    pub energy_movable_mass_j: f64,
    pub energy_hotel_j: f64,
    pub energy_communication_j: f64,
    pub energy_total_j: f64,
    /// Instantaneous electrical power of pump, valve and shifter, W.
    pub pump_power_w: f64,
    pub valve_power_w: f64,
    pub movable_mass_power_w: f64,
    /// Last completed cycle: range (m, the signed displacement along the track, surface drift
    /// included), energy (J), duration (s), range per energy (m/J, signed like the range).
    pub cycle_range_m: f64,
    pub cycle_energy_j: f64,
    pub cycle_time_s: f64,
    pub range_per_energy_m_j: f64,
    /// Kind code of the last completed cycle ([`CycleKind`]) and the last completed cycle of
    /// each HGSM kind with its range per energy.
    pub cycle_kind: i32,
    pub yoyo: Leg,
    pub yoyo_range_per_energy_m_j: f64,
    pub descent: Leg,
    pub descent_range_per_energy_m_j: f64,
    pub surfacing: Leg,
    pub surfacing_range_per_energy_m_j: f64,
    /// One deployment's range per energy (CGSM: the last cycle; HGSM: descent + K yo-yos +
    /// surfacing, `autopilot.deployment_yoyos` = K).
    pub deployment_range_per_energy_m_j: f64,
    /// Completed cycles of each HGSM kind: a leg's outputs are defined once one was flown.
    pub descent_count: i32,
    pub yoyo_count: i32,
    pub surfacing_count: i32,
    /// Every leg of one deployment has been flown: `deployment_range_per_energy_m_j` is defined.
    pub deployment_complete: bool,
    /// Trim of the first glide: r_p1 m, engine state, theta, alpha, speed, stable, max Re(λ).
    pub trim_r_p1_m: f64,
    pub trim_ballast: f64,
    pub trim_theta_rad: f64,
    pub trim_alpha_rad: f64,
    pub trim_speed_m_s: f64,
    pub trim_stable: bool,
    pub trim_max_real_eigenvalue: f64,
    /// The pitch loop flown: PID gains (designed or given) and its worst closed-loop pole
    /// (largest real part over the dive and climb trims), 1/s.
    pub pitch_kp_m_rad: f64,
    pub pitch_ki_m_rad_s: f64,
    pub pitch_kd_m_s_rad: f64,
    pub pitch_loop_max_real_eigenvalue: f64,
    /// The heading loop's time constant, s (zero until it is designed; the whole design is
    /// [`Glider::autopilot`]`().heading`).
    pub heading_time_constant_s: f64,
    /// The heading loop's gain and turn gain in the glide flown (the dive's while the nose is
    /// down), as the FMU reports them.
    pub heading_gain: f64,
    pub heading_turn_gain: f64,
    /// The route (docs/physics.md §18): the active waypoint (its count once every one is reached;
    /// 0 without a route), the horizontal distance to it and the signed distance from its leg
    /// (positive to starboard), m; both 0 without a route or once it is done.
    pub nav_active: i32,
    pub nav_distance_m: f64,
    pub nav_cross_track_m: f64,
    /// The vehicle's own position (dead-reckoned under water, the fix after one), north and
    /// east, m; the depth-averaged current it estimated at its last GPS fix, m/s (zero before
    /// the first); fixes taken; the largest true distance of a waypoint when the vehicle judged
    /// it reached, m (the acceptance radius with exact navigation).
    pub nav_dr_north_m: f64,
    pub nav_dr_east_m: f64,
    pub nav_current_north_m_s: f64,
    pub nav_current_east_m_s: f64,
    pub nav_fix_count: i32,
    /// When the position was last known: the last GPS fix, or the start, s.
    pub nav_fix_time_s: f64,
    pub nav_worst_miss_m: f64,
    /// The course the line of sight asks for from the vehicle's own position and the heading
    /// steered to make it good (the course less the ferry angle), rad; both 0 without a route.
    pub nav_course_rad: f64,
    pub nav_ferry_angle_rad: f64,
    /// The horizontal velocity through the water, north and east (the ground velocity less the
    /// current; zero held at the surface), m/s: what a dead reckoning integrates.
    pub water_north_m_s: f64,
    pub water_east_m_s: f64,
    /// The vehicle flown: its preset's code, its wing case and [`vehicle_tag`] of its resolved
    /// constants, for a controller to check that it is configured for the same vehicle.
    pub vehicle_preset: i32,
    pub vehicle_wing_case: i32,
    /// The buoyancy engine flown: 1 oil bladder, 2 piston, 3 water pump.
    pub engine_kind_used: i32,
    pub vehicle_tag: i32,
    /// The solver step: RK4's substep, or the error-controlled integrator's last accepted step, s.
    pub solver_step_s: f64,
    pub stalled: bool,
    /// East position, m (with `x_m` north and `depth_m` down).
    pub y_m: f64,
    /// Roll (> 0 starboard wing down) and heading (clockwise from north), rad; the heading
    /// accumulates over turns (it is not wrapped).
    pub roll_rad: f64,
    pub heading_rad: f64,
    /// Body roll and yaw rates `p`, `r`, rad/s.
    pub roll_rate_rad_s: f64,
    pub yaw_rate_rad_s: f64,
    /// Sideslip `beta = asin(v2 / V)` (> 0: the water comes from starboard), rad, and the
    /// sway velocity `v2`, m/s.
    pub sideslip_rad: f64,
    pub sway_m_s: f64,
    /// Rate of change of heading `psi'`, rad/s (> 0 turning to starboard).
    pub turn_rate_rad_s: f64,
    /// Speed over ground (horizontal) and course over ground (clockwise from north), m/s and rad.
    pub speed_over_ground_m_s: f64,
    pub course_over_ground_rad: f64,
    /// Roll actuator position (rad or m) and its command after clamping; rudder angle, rad.
    pub roll_actuator: f64,
    pub rudder_rad: f64,
    /// The roll-actuator and rudder commands in force: the inputs clamped to the travel (as the
    /// servo law takes them), in the actuator's unit.
    pub roll_cmd: f64,
    pub rudder_cmd_rad: f64,
    /// Electrical power of the roll actuator and of the rudder, W (their energy is booked under
    /// the attitude energy with the shifter's).
    pub roll_power_w: f64,
    pub rudder_power_w: f64,
    /// East component of the current at the vehicle, m/s.
    pub current_y_m_s: f64,
    /// Side force, N.
    pub side_force_n: f64,
}

/// What a step did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// The mission is complete (max_cycles done); further steps hold at the surface.
    pub finished: bool,
    /// A stall was detected during (or before) this step.
    pub stalled: bool,
    /// Cycles completed during this step.
    pub cycles_completed: u32,
}

/// A failure while stepping.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    #[error("step size dt = {dt_s} s is invalid: allowed a finite value > 0")]
    BadStep { dt_s: f64 },
    /// A step longer than [`Glider::max_step_s`]: refused before any work, the state unchanged.
    #[error(
        "step size dt = {dt_s:e} s is longer than the longest step {max_s:e} s (at most {MAX_STEP_S:e} s, and at \
         most {MAX_SOLVER_STEPS_PER_STEP} solver steps of {solver_step_s:e} s): split it into shorter steps"
    )]
    StepTooLong { dt_s: f64, max_s: f64, solver_step_s: f64 },
    /// The error-controlled integrator took [`MAX_SOLVER_STEPS_PER_STEP`] steps without reaching
    /// the end of the step.
    #[error(
        "the error-controlled integrator took {MAX_SOLVER_STEPS_PER_STEP} steps from t = {time_s} s (phase {phase}) \
         without reaching the end of the step at t = {end_s} s: raise solver.tolerance (now {tolerance:e}) or take \
         shorter steps"
    )]
    TooManySolverSteps { time_s: f64, end_s: f64, phase: i32, tolerance: f64 },
    /// The route made no progress: the vehicle came no closer to the active waypoint for longer
    /// than `nav.patience`.
    #[error(
        "the route makes no progress at t = {time_s:.0} s: waypoint {waypoint} (counted from 0) came no closer, at \
         the vehicle's GPS fixes, than {closest_m:.0} m in the last {since_s:.0} s (nav.patience = {patience_s} s, nav.acceptance_radius = \
         {radius_m} m): a current the vehicle cannot stem, or a turn it cannot make (docs/physics.md §18)"
    )]
    RouteStalled { time_s: f64, waypoint: u32, closest_m: f64, since_s: f64, patience_s: f64, radius_m: f64 },
    /// A GPS fix showed a depth-averaged current the vehicle cannot make headway against toward
    /// the active waypoint (with `nav.current_correction`).
    #[error(
        "the route cannot be flown at t = {time_s:.0} s: the current estimated at the GPS fix (north {north_m_s:+.3}, \
         east {east_m_s:+.3} m/s) leaves no headway toward waypoint {waypoint} (counted from 0; course \
         {course_deg:.0}°) at the mean horizontal speed through the water it made since the fix before, \
         {speed_m_s:.3} m/s (docs/physics.md §18)"
    )]
    CurrentTooStrong { time_s: f64, waypoint: u32, north_m_s: f64, east_m_s: f64, course_deg: f64, speed_m_s: f64 },
    /// `control.heading_hold` on a vehicle for which no heading loop could be designed.
    #[error("the heading hold is not available at t = {time_s} s: {reason}; steer with control.roll instead")]
    NoHeadingLoop { time_s: f64, reason: String },
    #[error("state became non-finite at t = {time_s} s (phase {phase}): {what}")]
    NonFinite { time_s: f64, phase: i32, what: String },
    /// The error control needs a step below `solver.min_step` at `time_s`.
    #[error(
        "the error control needs a step of {h_s:.3e} s at t = {time_s} s (phase {phase}), below solver.min_step = \
         {min_step_s:e} s: lower solver.min_step, raise solver.tolerance (now {tolerance:e}) or use solver.kind = 0 (RK4)"
    )]
    StepTooSmall { time_s: f64, phase: i32, h_s: f64, min_step_s: f64, tolerance: f64 },
    /// The state left the flight envelope at the end of the solver step ending at `time_s` (with
    /// the error-controlled integrator, where the limit is crossed), in the autopilot phase (code)
    /// of that step; `value` and `limit` in SI (rad, m, m/s).
    #[error("{}", envelope::message(*quantity, *value, *limit, *time_s, *phase))]
    Envelope { quantity: EnvelopeQuantity, value: f64, limit: f64, time_s: f64, phase: i32 },
}

/// The longest step [`Glider::step`] takes, s (11.6 days; a CGSM cycle to 1000 m takes about
/// 4 h). Longer steps are refused: the work of a step grows with its length.
pub const MAX_STEP_S: f64 = 1e6;
/// The most solver steps one [`Glider::step`] may take (RK4 substeps, or the error-controlled
/// integrator's steps): 1e7 RK4 substeps take about 4 s.
pub const MAX_SOLVER_STEPS_PER_STEP: u64 = 10_000_000;

/// A failure restoring a saved state.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateError {
    #[error("saved state has bad magic (not a glider state)")]
    BadMagic,
    #[error("saved state version {found} is not supported (expected {expected})")]
    Version { found: u32, expected: u32 },
    #[error("saved state length {found} bytes, expected {expected}")]
    Length { found: usize, expected: usize },
    #[error("saved state was written by a glider with a different configuration")]
    ConfigMismatch,
}

// ---------------------------------------------------------------------------------------------
// The glider
// ---------------------------------------------------------------------------------------------

/// One glider instance. `Clone + Send`; no global state.
#[derive(Clone, Debug)]
pub struct Glider {
    cfg: Config,
    plant: Plant,
    ap: Autopilot,
    aps: AutopilotState,
    state: State,
    time_s: f64,
    trim: Trim,
    /// The pitch loop flown (gains and poles) and RK4's substep, s (also the error-controlled
    /// integrator's first step).
    pitch_loop: Design,
    step_s: f64,
    /// RK4's substep while the flight is three-dimensional ([`Glider::flies_3d`]), s (`step_s` with
    /// the error-controlled integrator, which does not use it).
    step_3d_s: f64,
    /// The error-controlled integrator's step proposal and Jacobian, and its tolerance.
    adaptive: Adaptive,
    limits: Limits,
    inputs: Inputs,
    envelope: Envelope,
    config_tag: u64,
    /// [`vehicle_tag`] of the plant (computed once: the outputs allocate nothing).
    vehicle_tag: i32,
    /// The heading loop's design: not yet made, made (in `ap.heading`), or why none could be.
    heading: HeadingDesign,
    /// The mission's dive and climb trims, which the heading loop is designed at.
    heading_trims: [Trim; 2],
}

/// Where the heading loop's design stands.
#[derive(Clone, Debug, PartialEq)]
enum HeadingDesign {
    NotYet,
    Designed,
    Failed(String),
}

/// Magic of the saved-state layout.
pub const STATE_MAGIC: [u8; 8] = *b"GLIDERST";
/// Version of the saved-state layout.
pub const STATE_VERSION: u32 = 6;
/// The error-controlled integrator's part: next and last step, the Jacobian.
const N_SOLVER_F64: usize = 2 + STATE_LEN * crate::solver::rosenbrock::CORE;
const N_F64: usize = 1 + STATE_LEN + STATE_REALS + N_INPUT_F64 + STATE_LEG_REALS + N_SOLVER_F64;
/// The autopilot's integers, the integrator's Jacobian flag and age, the inputs' Booleans.
const N_I32: usize = STATE_INTEGERS + 2 + 3 + 1;
/// The inputs' Real part in the saved state.
const N_INPUT_F64: usize = 11;
/// Length of a saved state, bytes.
pub const STATE_BYTES: usize = 8 + 4 + 8 + 8 * N_F64 + 4 * N_I32;

/// FNV-1a from the usual offset basis (the one of the FMI definitions crate).
fn fnv1a(bytes: &[u8]) -> u64 {
    fmi2_export::fmi2::fnv1a64(fmi2_export::fmi2::FNV_OFFSET_BASIS, bytes)
}

/// A tag of the vehicle `p` is (31 bits of FNV-1a over its resolved constants: masses, hull,
/// hydrodynamic and lateral coefficients, buoyancy engine, shifter, roll actuator, rudder; not
/// the water, the current or the form of the equations, which are not the vehicle): the same
/// vehicle, the same tag, whoever resolved it (the plant, or the Autopilot FMU from its preset).
pub fn vehicle_tag(p: &Plant) -> i32 {
    let vehicle = format!(
        "{:?}{:?}",
        (p.m_h_kg, p.m_mm_kg, &p.trim_mass, p.m_f1_kg, p.m_f3_kg, p.j2_kg_m2, p.r_p3_m),
        (&p.hydro, &p.hull, &p.engine, &p.shifter, &p.lateral, &p.roll, &p.rudder),
    );
    (fnv1a(vehicle.as_bytes()) & 0x7fff_ffff) as i32
}

/// A servo's command as its rate law takes it: clamped to `±travel` ([`crate::physics::shifter`]).
fn clamp_to_travel(cmd: f64, travel: f64) -> f64 {
    cmd.clamp(-travel, travel)
}

fn leg_range_per_energy(l: Leg) -> f64 {
    range_per_energy_m_j(l.range_m, l.energy_j)
}

/// One deployment's range per energy: CGSM (and an HGSM without turns) its last cycle; HGSM a
/// descent leg, `deployment_yoyos` yo-yos and a surfacing leg, each its last completed one (0
/// until each kind has been flown; with no yo-yos in the deployment, no yo-yo is needed).
fn deployment_range_per_energy(ap: &Autopilot, aps: &AutopilotState) -> f64 {
    match deployment_legs(ap, aps) {
        None => 0.0,
        Some(Deployment::Cycle) => leg_range_per_energy(aps.leg(CycleKind::SurfaceToSurface)),
        Some(Deployment::Hgsm) => {
            let k = ap.deployment_yoyos as f64;
            let (d, y, s) = (aps.leg(CycleKind::Descent), aps.leg(CycleKind::Yoyo), aps.leg(CycleKind::Surfacing));
            range_per_energy_m_j(d.range_m + k * y.range_m + s.range_m, d.energy_j + k * y.energy_j + s.energy_j)
        }
    }
}

/// What one deployment is made of, once every part of it has been flown.
enum Deployment {
    /// A surface-to-surface cycle (CGSM, an HGSM without turns).
    Cycle,
    /// A descent leg, `deployment_yoyos` yo-yos and a surfacing leg.
    Hgsm,
}

/// The deployment whose parts have all been flown (`None`: not yet), as
/// [`deployment_range_per_energy`] reduces it.
fn deployment_legs(ap: &Autopilot, aps: &AutopilotState) -> Option<Deployment> {
    let n = |k: CycleKind| aps.kind_counts[k.code() as usize];
    if n(CycleKind::Descent) == 0 || n(CycleKind::Surfacing) == 0 {
        return (n(CycleKind::SurfaceToSurface) > 0).then_some(Deployment::Cycle);
    }
    (ap.deployment_yoyos == 0 || n(CycleKind::Yoyo) > 0).then_some(Deployment::Hgsm)
}

/// What a configuration resolves to before its pitch loop: the plant, the mission and its
/// operating points (trims, engine targets), the flight envelope.
struct Resolution {
    plant: Plant,
    mission: config::Mission,
    op: config::cross::Operating,
    flight_envelope: Envelope,
    route: crate::navigation::Route,
}

/// Validate `cfg` but its pitch loop and resolve it: each subsystem validates and builds its own
/// part ([`crate::config`]), the checks across subsystems follow in one place
/// ([`config::cross::check`]).
fn resolve(cfg: &Config) -> Result<Resolution, ConfigError> {
    let (plant, vehicle) = config::build_plant(cfg)?;
    let a = &cfg.autopilot;
    let mission = config::autopilot::mission(a, &vehicle)?;
    config::energy::validate(&cfg.energy)?;
    config::solver::validate(&cfg.solver)?;
    config::init::validate(&cfg.init)?;
    let flight_envelope = config::envelope::build(&cfg.envelope, a.mode, mission.dive_depth_m)?;
    let amounts = config::engine::amounts(&cfg.engine, &vehicle)?;
    let op = config::cross::check(cfg, &plant, &mission, &amounts)?;
    let nav = crate::route_text::nav_config(&cfg.nav, &cfg.route_text)?;
    let route = crate::navigation::build(&nav, [cfg.init.start_x_m, 0.0])?;
    Ok(Resolution { plant, mission, op, flight_envelope, route })
}

/// The autopilot `cfg` resolves to, the plant it reads and the state it starts in, for a
/// controller outside the plant whose pitch commands the guided plant's own loop closes (the
/// Autopilot FMU): every check and value of [`Glider::new`] but the pitch loop, whose design (the
/// costly part of an initialisation) is the plant's; the gains held are the host's
/// (`autopilot.kp/ki/kd`) and command nothing.
pub fn autopilot_of(cfg: &Config) -> Result<(Autopilot, Plant, AutopilotState), ConfigError> {
    let Resolution { plant, mission, op, route, .. } = resolve(cfg)?;
    let a = &cfg.autopilot;
    let gains =
        crate::pitch_control::PidGains { kp_m_rad: a.kp_m_rad, ki_m_rad_s: a.ki_m_rad_s, kd_m_s_rad: a.kd_m_s_rad };
    let given = Design { gains, poles: crate::pitch_control::worst_poles(&plant, &[op.t_dive, op.t_climb], &gains) };
    let ap = config::autopilot::build(a, &cfg.energy, &mission, &op, &given, &route, &plant.engine);
    let (_, aps) = config::init::initial_state(&cfg.init, a.mode, &mission, &op);
    Ok((ap, plant, aps))
}

impl Glider {
    /// Validate `cfg` and build the instance, initialised as `cfg.init` says: each subsystem
    /// validates and builds its own part ([`crate::config`]), the checks across subsystems
    /// follow in one place ([`config::cross::check`]), then the pitch loop, the substep and the
    /// initial state.
    pub fn new(cfg: &Config) -> Result<Glider, ConfigError> {
        let Resolution { plant, mission, op, flight_envelope, route } = resolve(cfg)?;
        let a = &cfg.autopilot;
        let pitch_loop = config::autopilot::pitch_loop(cfg, &plant, &op.t_dive, &op.t_climb, &op.first)?;
        if a.refuse_unstable {
            config::lateral::check_stability(&plant, &[op.t_dive, op.t_climb])?;
        }
        let step_s = config::solver::substep_s(&cfg.solver, &plant, &op, &pitch_loop)?;
        // only RK4 takes it (three eigenvalue problems, not worth an error-controlled run's start)
        let step_3d_s = match cfg.solver.kind {
            SolverKind::Rk4 => config::solver::lateral_substep_s(&plant, &op, step_s),
            SolverKind::Rosenbrock => step_s,
        };
        // the heading loop is designed when a heading hold is first asked for (its spirals cost more
        // than the rest of the initialisation), at once for a mission along a route
        let ap = config::autopilot::build(a, &cfg.energy, &mission, &op, &pitch_loop, &route, &plant.engine);
        let heading_trims = [op.t_dive, op.t_climb];
        let (s, aps) = config::init::initial_state(&cfg.init, a.mode, &mission, &op);
        let first = op.first;
        // The tag of the resolved model (plant, autopilot, envelope, loop, substep, initial
        // state), not of the configuration's wording: an override equal to the preset's value
        // is the same model.
        let config_tag = fnv1a(
            format!(
                "{plant:?}{ap:?}{flight_envelope:?}{pitch_loop:?}{step_s:?}{step_3d_s:?}{s:?}{first:?}{:?}{:?}",
                cfg.dynamics, cfg.solver
            )
            .as_bytes(),
        );
        let (lo, hi) = plant.engine.limits();
        let limits = Limits {
            tolerance: cfg.solver.tolerance,
            min_step_s: cfg.solver.min_step_s,
            max_step_s: cfg.solver.max_step_s,
            scale: crate::solver::control::component_scales(hi - lo, 0.1 * plant.roll.servo.travel_m.max(1e-3)),
        };
        // the first step: RK4's stable substep, which the error control then lengthens
        let adaptive = Adaptive::new(step_s.min(cfg.solver.max_step_s));
        let (time_s, inputs, envelope, cfg) = (0.0, Inputs::default(), flight_envelope, cfg.clone());
        let tag = vehicle_tag(&plant);
        let mut g = Glider {
            cfg,
            plant,
            ap,
            aps,
            state: s,
            time_s,
            trim: first,
            pitch_loop,
            step_s,
            step_3d_s,
            adaptive,
            limits,
            inputs,
            envelope,
            config_tag,
            vehicle_tag: tag,
            heading: HeadingDesign::NotYet,
            heading_trims,
        };
        // the host's heading gains are checked here, as its pitch gains are
        let given = g.cfg.autopilot.heading_gains == config::autopilot::GainSource::Given;
        if given {
            let a = &g.cfg.autopilot;
            config::checks::finite("autopilot.heading_k_dive", a.heading_k_dive)?;
            config::checks::finite("autopilot.heading_k_climb", a.heading_k_climb)?;
            g.design_heading();
            if let HeadingDesign::Failed(e) = &g.heading {
                let a = &g.cfg.autopilot;
                let (name, value) =
                    [("autopilot.heading_k_dive", a.heading_k_dive), ("autopilot.heading_k_climb", a.heading_k_climb)]
                        .into_iter()
                        .find(|(n, _)| e.starts_with(n))
                        .unwrap_or(("autopilot.heading_gains", 1.0));
                // the heading loop's message names the gain and its value first: not twice
                let why = e.strip_prefix(name).and_then(|r| r.split_once(": ")).map_or(e.as_str(), |(_, r)| r);
                return Err(ConfigError::Unattainable { name, value, reason: why.to_string() });
            }
        }
        if g.ap.navigates() {
            g.design_heading();
            if let HeadingDesign::Failed(e) = &g.heading {
                return Err(ConfigError::Unattainable {
                    name: if g.cfg.route_text.is_blank() { "nav.count" } else { crate::route_text::PARAMETER },
                    value: g.ap.route.n as f64,
                    reason: format!("the route needs the heading loop, and none can be designed: {e}"),
                });
            }
        }
        Ok(g)
    }

    pub fn config(&self) -> &Config {
        &self.cfg
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    /// The resolved plant (constants of the equations).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }
    /// The resolved autopilot parameters.
    pub fn autopilot(&self) -> &Autopilot {
        &self.ap
    }
    /// The dynamic state.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// The trim of the first glide (computed at initialisation).
    pub fn trim(&self) -> &Trim {
        &self.trim
    }
    /// The pitch loop flown: its gains (designed or given) and worst poles over the trims.
    pub fn pitch_loop(&self) -> &Design {
        &self.pitch_loop
    }
    /// RK4's substep, s (`solver.step_s`, or less where the fastest mode needs it).
    pub fn step_s(&self) -> f64 {
        self.step_s
    }
    /// The error-controlled integrator's steps accepted and rejected and Jacobians evaluated,
    /// since this instance was made or its state restored (zero with RK4).
    pub fn solver_counts(&self) -> crate::solver::adaptive::Counts {
        self.adaptive.counts
    }
    /// The longest step [`Glider::step`] takes, s: [`MAX_STEP_S`], and at most
    /// [`MAX_SOLVER_STEPS_PER_STEP`] times RK4's substep (the error-controlled integrator's
    /// `solver.max_step`), so that a step's work is bounded.
    pub fn max_step_s(&self) -> f64 {
        MAX_STEP_S.min(MAX_SOLVER_STEPS_PER_STEP as f64 * self.solver_step_bound_s())
    }
    /// The longest solver step: RK4's substep, or the error-controlled integrator's
    /// `solver.max_step`, s.
    fn solver_step_bound_s(&self) -> f64 {
        match self.cfg.solver.kind {
            SolverKind::Rk4 => self.rk4_substep_s(&self.inputs),
            SolverKind::Rosenbrock => self.cfg.solver.max_step_s,
        }
    }
    /// The flight is out of the vertical plane, or the commands `inputs` lead to take it out
    /// ([`Plant::is_planar`] on the autopilot's own commands): a roll, heading, sway, roll or yaw
    /// rate, a roll actuator or rudder off centre or commanded off it, the heading loop (the
    /// host's heading hold or a route), an east current.
    pub fn flies_3d(&self, inputs: &Inputs) -> bool {
        let cmd = self.ap.commands(&self.aps, &self.plant, &self.state, inputs);
        !self.plant.is_planar(&self.state, &cmd)
    }
    /// The route's guidance at the present position (None without a route or once it is done).
    pub fn nav_guidance(&self) -> Option<crate::navigation::Guidance> {
        let (r, i) = (&self.ap.route, self.aps.waypoint as usize);
        (self.ap.navigates() && i < r.n).then(|| r.guidance(i, [self.state.x_m, self.state.y_m]))
    }
    /// The route's course from the vehicle's own position and the heading it steers for it
    /// (rad; None without a route or once it is done).
    pub fn nav_steering(&self) -> Option<(f64, f64)> {
        let hold = self.ap.heading_hold(&self.aps, &Inputs { heading_hold: false, ..self.inputs })?;
        let leg = hold.leg?;
        let s = &self.state;
        Some((leg.bearing_rad([s.dr_north_m, s.dr_east_m]), hold.route_heading_rad(&leg, s)))
    }
    /// RK4's substep for a step with `inputs`: the vertical plane's, or the shorter one the
    /// lateral modes need while the flight is three-dimensional, s.
    pub fn rk4_substep_s(&self, inputs: &Inputs) -> f64 {
        if self.flies_3d(inputs) {
            self.step_3d_s
        } else {
            self.step_s
        }
    }
    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.aps.phase
    }
    /// The resolved flight envelope.
    pub fn envelope(&self) -> &Envelope {
        &self.envelope
    }
    /// The error-controlled integrator's tolerance and step bounds as it uses them.
    pub fn solver_limits(&self) -> &Limits {
        &self.limits
    }

    /// Advance time by exactly `dt_s`: in `n = ceil(dt / step_s)` equal RK4 substeps, or in the
    /// error-controlled integrator's steps with the events located ([`SolverKind`]).
    ///
    /// Every step's result is checked against the flight envelope (after the non-finite check,
    /// before the autopilot acts on it). Leaving it returns [`SimError::Envelope`] and keeps the
    /// breaching step's state and time (so [`Glider::outputs`] shows the breach); the run cannot
    /// go on from there in any meaningful way.
    pub fn step(&mut self, dt_s: f64, inputs: &Inputs) -> Result<StepReport, SimError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(SimError::BadStep { dt_s });
        }
        let max_s = self.max_step_s();
        if dt_s > max_s {
            return Err(SimError::StepTooLong { dt_s, max_s, solver_step_s: self.solver_step_bound_s() });
        }
        if inputs.heading_hold {
            self.design_heading();
            if let HeadingDesign::Failed(reason) = &self.heading {
                return Err(SimError::NoHeadingLoop { time_s: self.time_s, reason: reason.clone() });
            }
        }
        if self.aps.phase == Phase::External {
            self.apply_holds(inputs);
        }
        self.inputs = *inputs;
        let mut report = match self.cfg.solver.kind {
            SolverKind::Rk4 => self.step_rk4(dt_s, inputs)?,
            SolverKind::Rosenbrock => self.step_adaptive(dt_s, inputs)?,
        };
        report.finished = self.aps.finished;
        report.stalled = self.aps.stalled;
        Ok(report)
    }

    /// The starts and ends of the surface hold between the last inputs and `inputs`: a start
    /// stops the vehicle (the built-in autopilot's surfacing); an end releases it at rest, at the
    /// pitch setpoint under the pitch hold (its release of a dive: the pitch-over at the surface
    /// is not modelled).
    fn apply_holds(&mut self, inputs: &Inputs) {
        let (was, is) = (self.inputs.surface_hold, inputs.surface_hold);
        if was != is {
            self.state.v1_m_s = 0.0;
            self.state.v3_m_s = 0.0;
            self.state.q_rad_s = 0.0;
            self.state.stop_lateral();
        }
        if was && !is && inputs.pitch_hold {
            self.state.theta_rad = inputs.pitch_cmd_rad;
        }
    }

    /// Evaluate the right-hand side at the current state (for outputs and tests).
    pub fn evaluate(&self) -> (State, Aux) {
        let cmd = self.ap.commands(&self.aps, &self.plant, &self.state, &self.inputs);
        self.plant.derivative(&self.state, &cmd)
    }

    /// Energy by subsystem as booked under the configured options, J.
    pub fn energy(&self) -> EnergyBreakdown {
        let s = &self.state;
        EnergyBreakdown {
            pump_j: s.pump_j,
            valve_j: s.valve_j,
            movable_mass_j: crate::autopilot::booked_movable_mass_j(&self.ap, &self.aps, s),
            hotel_j: s.hotel_j,
            communication_j: s.communication_j,
        }
    }

    /// Everything a run reports.
    pub fn outputs(&self) -> Outputs {
        let s = &self.state;
        let (d, aux) = self.evaluate();
        let en = self.energy();
        let aps = &self.aps;
        let (guidance, steering) = (self.nav_guidance(), self.nav_steering());
        Outputs {
            time_s: self.time_s,
            x_m: s.x_m,
            depth_m: s.z_m,
            pitch_rad: s.theta_rad,
            pitch_rate_rad_s: s.q_rad_s,
            speed_m_s: aux.speed_m_s,
            alpha_rad: aux.alpha_rad,
            glide_angle_rad: if aux.speed_m_s > 0.0 { s.theta_rad - aux.alpha_rad } else { 0.0 },
            vertical_speed_m_s: d.z_m,
            horizontal_speed_m_s: d.x_m,
            net_buoyancy_n: -aux.m0_kg * self.plant.g_m_s2,
            engine_state: s.engine,
            engine_offset: s.engine - self.ap.neutral_engine,
            movable_mass_m: s.r_p1_m,
            movable_mass_cmd_m: aux.r_p1_cmd_m,
            density_kg_m3: aux.density_kg_m3,
            temperature_c: aux.temperature_c,
            pressure_pa: aux.gauge_pressure_pa + crate::physics::seawater::P_ATM_PA,
            current_x_m_s: aux.current.cx_m_s,
            current_z_m_s: aux.current.cz_m_s,
            drag_power_w: aux.drag_n * aux.speed_m_s,
            phase: aps.phase.code(),
            cycle_count: aps.cycle_count as i32,
            energy_pump_j: en.pump_j,
            energy_valve_j: en.valve_j,
            energy_movable_mass_j: en.movable_mass_j,
            energy_hotel_j: en.hotel_j,
            energy_communication_j: en.communication_j,
            energy_total_j: en.total_j(),
            pump_power_w: aux.pump_power_w,
            valve_power_w: aux.valve_power_w,
            movable_mass_power_w: aux.movable_mass_power_w,
            cycle_range_m: aps.last_cycle_range_m,
            cycle_energy_j: aps.last_cycle_energy_j,
            cycle_time_s: aps.last_cycle_time_s,
            range_per_energy_m_j: range_per_energy_m_j(aps.last_cycle_range_m, aps.last_cycle_energy_j),
            cycle_kind: aps.last_kind.code(),
            yoyo: aps.leg(CycleKind::Yoyo),
            yoyo_range_per_energy_m_j: leg_range_per_energy(aps.leg(CycleKind::Yoyo)),
            descent: aps.leg(CycleKind::Descent),
            descent_range_per_energy_m_j: leg_range_per_energy(aps.leg(CycleKind::Descent)),
            surfacing: aps.leg(CycleKind::Surfacing),
            surfacing_range_per_energy_m_j: leg_range_per_energy(aps.leg(CycleKind::Surfacing)),
            deployment_range_per_energy_m_j: deployment_range_per_energy(&self.ap, aps),
            descent_count: aps.kind_counts[CycleKind::Descent.code() as usize] as i32,
            yoyo_count: aps.kind_counts[CycleKind::Yoyo.code() as usize] as i32,
            surfacing_count: aps.kind_counts[CycleKind::Surfacing.code() as usize] as i32,
            deployment_complete: deployment_legs(&self.ap, aps).is_some(),
            trim_r_p1_m: self.trim.r_p1_m,
            trim_ballast: self.trim.engine_state,
            trim_theta_rad: self.trim.theta_rad,
            trim_alpha_rad: self.trim.alpha_rad,
            trim_speed_m_s: self.trim.speed_m_s,
            trim_stable: self.trim.stable,
            trim_max_real_eigenvalue: self.trim.max_real_eigenvalue,
            pitch_kp_m_rad: self.pitch_loop.gains.kp_m_rad,
            pitch_ki_m_rad_s: self.pitch_loop.gains.ki_m_rad_s,
            pitch_kd_m_s_rad: self.pitch_loop.gains.kd_m_s_rad,
            pitch_loop_max_real_eigenvalue: self.pitch_loop.poles.max_real_1_s,
            heading_time_constant_s: self.ap.heading.time_constant_s,
            nav_active: aps.waypoint as i32,
            nav_distance_m: guidance.map_or(0.0, |g| g.distance_m),
            nav_cross_track_m: guidance.map_or(0.0, |g| g.cross_track_m),
            nav_dr_north_m: s.dr_north_m,
            nav_dr_east_m: s.dr_east_m,
            nav_current_north_m_s: aps.current_estimate_m_s[0],
            nav_current_east_m_s: aps.current_estimate_m_s[1],
            nav_fix_count: aps.fix_count as i32,
            nav_fix_time_s: aps.last_fix_time_s,
            nav_worst_miss_m: aps.worst_miss_m,
            nav_course_rad: steering.map_or(0.0, |(course, _)| course),
            nav_ferry_angle_rad: steering.map_or(0.0, |(course, heading)| course - heading),
            vehicle_preset: self.cfg.vehicle.preset.code(),
            vehicle_wing_case: self.cfg.vehicle.wing_case as i32,
            engine_kind_used: match self.plant.engine {
                crate::physics::buoyancy_engine::Engine::OilBladder(_) => 1,
                crate::physics::buoyancy_engine::Engine::Piston(_) => 2,
                crate::physics::buoyancy_engine::Engine::WaterPump(_) => 3,
            },
            vehicle_tag: self.vehicle_tag,
            water_north_m_s: aux.water_velocity_m_s[0],
            water_east_m_s: aux.water_velocity_m_s[1],
            heading_gain: if s.theta_rad < 0.0 { self.ap.heading.k_dive } else { self.ap.heading.k_climb },
            heading_turn_gain: if s.theta_rad < 0.0 {
                self.ap.heading.turn_gain_dive
            } else {
                self.ap.heading.turn_gain_climb
            },
            solver_step_s: match self.cfg.solver.kind {
                SolverKind::Rk4 => self.rk4_substep_s(&self.inputs),
                SolverKind::Rosenbrock if self.adaptive.last_step_s > 0.0 => self.adaptive.last_step_s,
                SolverKind::Rosenbrock => self.adaptive.h_next_s,
            },
            stalled: aps.stalled,
            y_m: s.y_m,
            roll_rad: s.phi_rad,
            heading_rad: s.psi_rad,
            roll_rate_rad_s: s.p_rad_s,
            yaw_rate_rad_s: s.r_rad_s,
            sideslip_rad: aux.beta_rad,
            sway_m_s: s.v2_m_s,
            turn_rate_rad_s: d.psi_rad,
            speed_over_ground_m_s: d.x_m.hypot(d.y_m),
            course_over_ground_rad: d.y_m.atan2(d.x_m),
            roll_actuator: s.roll_actuator,
            rudder_rad: s.rudder_rad,
            roll_cmd: clamp_to_travel(self.ap.roll_command(aps, s, &self.inputs), self.plant.roll.servo.travel_m),
            rudder_cmd_rad: clamp_to_travel(self.inputs.rudder_cmd_rad, self.plant.rudder.travel_m),
            roll_power_w: aux.roll_power_w,
            rudder_power_w: aux.rudder_power_w,
            current_y_m_s: aux.current.cy_m_s,
            side_force_n: aux.side_force_n,
        }
    }

    /// Serialise the dynamic state: magic, version, configuration tag, then every f64 and i32
    /// of the state, autopilot and last inputs, little-endian, fixed length [`STATE_BYTES`].
    pub fn save_state(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(STATE_BYTES);
        out.extend_from_slice(&STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&self.config_tag.to_le_bytes());
        let a = &self.aps;
        let mut f = vec![self.time_s];
        f.extend_from_slice(&self.state.to_array());
        f.extend_from_slice(&a.reals());
        let i = &self.inputs;
        f.extend_from_slice(&[
            i.movable_mass_cmd_m,
            i.buoyancy_cmd,
            i.current_add_x_m_s,
            i.current_add_z_m_s,
            i.pitch_cmd_rad,
            i.communication_power_w,
            i.current_add_y_m_s,
            i.roll_cmd,
            i.rudder_cmd_rad,
            i.heading_cmd_rad,
            i.net_buoyancy_kg,
        ]);
        f.extend_from_slice(&a.leg_reals());
        let ad = &self.adaptive;
        f.extend_from_slice(&[ad.h_next_s, ad.last_step_s]);
        f.extend_from_slice(ad.jacobian.unwrap_or_else(Matrix::zeros).as_slice());
        debug_assert_eq!(f.len(), N_F64);
        for v in f {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for v in a
            .integers()
            .into_iter()
            .chain([self.adaptive.jacobian.is_some() as i32, self.adaptive.jacobian_age as i32])
            .chain([i.pitch_hold as i32, i.surface_hold as i32, i.heading_hold as i32])
            .chain([(self.heading != HeadingDesign::NotYet) as i32])
        {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    /// Restore a state written by [`Glider::save_state`] of a glider with the same configuration.
    /// On error nothing is changed.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), StateError> {
        if bytes.len() < 12 || bytes[..8] != STATE_MAGIC {
            return Err(StateError::BadMagic);
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap_or([0; 4]));
        if version != STATE_VERSION {
            return Err(StateError::Version { found: version, expected: STATE_VERSION });
        }
        if bytes.len() != STATE_BYTES {
            return Err(StateError::Length { found: bytes.len(), expected: STATE_BYTES });
        }
        let tag = u64::from_le_bytes(bytes[12..20].try_into().unwrap_or([0; 8]));
        if tag != self.config_tag {
            return Err(StateError::ConfigMismatch);
        }
        let mut f = [0.0f64; N_F64];
        let mut off = 20;
        for v in f.iter_mut() {
            *v = f64::from_le_bytes(bytes[off..off + 8].try_into().unwrap_or([0; 8]));
            off += 8;
        }
        let mut iv = [0i32; N_I32];
        for v in iv.iter_mut() {
            *v = i32::from_le_bytes(bytes[off..off + 4].try_into().unwrap_or([0; 4]));
            off += 4;
        }
        // the layout of save_state: time, state, autopilot reals, inputs, legs, the integrator
        let (ra, ri) = (1 + STATE_LEN, 1 + STATE_LEN + STATE_REALS);
        let rl = ri + N_INPUT_F64;
        let o = rl + STATE_LEG_REALS;
        let (mut reals, mut legs, mut ints) = ([0.0; STATE_REALS], [0.0; STATE_LEG_REALS], [0; STATE_INTEGERS]);
        reals.copy_from_slice(&f[ra..ri]);
        legs.copy_from_slice(&f[rl..o]);
        ints.copy_from_slice(&iv[..STATE_INTEGERS]);
        let aps = AutopilotState::from_parts(&reals, &legs, &ints).ok_or(StateError::BadMagic)?;
        let mut adaptive = Adaptive::new(f[o]);
        adaptive.last_step_s = f[o + 1];
        adaptive.jacobian = (iv[STATE_INTEGERS] != 0).then(|| Matrix::from_column_slice(&f[o + 2..o + N_SOLVER_F64]));
        adaptive.jacobian_age = iv[STATE_INTEGERS + 1] as u32;
        let mut sa = [0.0; STATE_LEN];
        sa.copy_from_slice(&f[1..1 + STATE_LEN]);
        let r = &f[ri..rl];
        self.time_s = f[0];
        self.adaptive = adaptive;
        self.state = State::from_array(&sa);
        self.aps = aps;
        self.inputs = Inputs {
            movable_mass_cmd_m: r[0],
            buoyancy_cmd: r[1],
            current_add_x_m_s: r[2],
            current_add_z_m_s: r[3],
            pitch_cmd_rad: r[4],
            communication_power_w: r[5],
            current_add_y_m_s: r[6],
            roll_cmd: r[7],
            rudder_cmd_rad: r[8],
            heading_cmd_rad: r[9],
            net_buoyancy_kg: r[10],
            heading_hold: iv[STATE_INTEGERS + 4] != 0,
            pitch_hold: iv[STATE_INTEGERS + 2] != 0,
            surface_hold: iv[STATE_INTEGERS + 3] != 0,
        };
        // the heading loop as the saved instance had it (its design is a pure function of the
        // plant and the trims, so it is made again rather than saved)
        self.heading = HeadingDesign::NotYet;
        self.ap.heading = Default::default();
        if iv[STATE_INTEGERS + 5] != 0 {
            self.design_heading();
        }
        Ok(())
    }

    /// Design the heading loop at the mission's trims, once.
    fn design_heading(&mut self) {
        if self.heading == HeadingDesign::NotYet {
            let [dive, climb] = &self.heading_trims;
            let a = &self.cfg.autopilot;
            let loop_ = match a.heading_gains {
                config::autopilot::GainSource::Designed => crate::heading_control::design(&self.plant, dive, climb),
                config::autopilot::GainSource::Given => {
                    crate::heading_control::given(&self.plant, dive, climb, (a.heading_k_dive, a.heading_k_climb))
                }
            };
            self.heading = match loop_ {
                Ok(h) => {
                    self.ap.heading = h;
                    HeadingDesign::Designed
                }
                Err(e) => HeadingDesign::Failed(e.to_string()),
            };
        }
    }
}
