//! Autopilot and mission (docs/physics.md §8, §11, §12): the mode, the mission's depths and
//! pitch setpoints (the preset's until set), the HGSM and stall options, validated here; the
//! pitch loop to fly (designed or given, refused where it cannot fly the vehicle); the resolved
//! [`Autopilot`].

use super::checks::{finite, in_range, ov, positive};
use super::cross::Operating;
use super::solver::RK4_STABLE_STEP_TIMES_RATE;
use super::{Config, ConfigError, EnergyConfig};
use crate::autopilot::Autopilot;
pub use crate::autopilot::CycleKind;
use crate::physics::buoyancy_engine::Engine;
use crate::physics::dynamics::Plant;
use crate::physics::trim::Trim;
use crate::pitch_control::{self, Design, PidGains};
use crate::vehicles::{Preset, Vehicle};

/// Autopilot mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AutopilotMode {
    /// Actuators follow [`Inputs`](crate::model::Inputs).
    External,
    /// Conventional gliding strategy (seed 000): surface, vent, dive, pump, climb.
    #[default]
    Cgsm,
    /// Hybrid strategy (seed 000): yo-yo between a top depth and the bottom, then surface.
    Hgsm,
    /// Actuators held at the trim of the dive (or climb) setpoint.
    SteadyGlide,
    /// Guided by a controller outside the plant (the Autopilot FMU, or a user's): the actuators
    /// follow [`Inputs`](crate::model::Inputs) as in [`AutopilotMode::External`], and the plant
    /// is set up as for a CGSM mission: its pitch loop designed and checked for the mission's
    /// dive and climb, the mission's depth envelope, a start at the surface at rest at neutral.
    /// The controller gives the phase's commands: the pitch setpoint the plant's pitch loop holds
    /// (`control.pitch_hold`), the surface hold and the communication load.
    Guided,
}

impl AutopilotMode {
    /// A mission is flown with the plant's pitch loop and depth limits (CGSM, HGSM, guided).
    pub fn flies_mission(self) -> bool {
        matches!(self, AutopilotMode::Cgsm | AutopilotMode::Hgsm | AutopilotMode::Guided)
    }
}

/// Autopilot and mission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutopilotConfig {
    pub mode: AutopilotMode,
    /// Pitch setpoints, rad (dive negative, climb positive). None = the preset's ±pitch.
    pub dive_pitch_rad: Option<f64>,
    pub climb_pitch_rad: Option<f64>,
    /// Target (bottom) depth, m. None = preset.
    pub dive_depth_m: Option<f64>,
    /// Start pumping this far above the target depth (seed 000: 50 m). None = preset.
    pub pump_start_above_m: Option<f64>,
    /// Surface depth `z_s`: the climb ends at `z ≤ z_s`. None = preset.
    pub surface_depth_m: Option<f64>,
    /// HGSM top depth (Petrel-L: 331 m), the turn margin below it, yo-yos per surfacing.
    pub hgsm_top_depth_m: f64,
    pub hgsm_turn_margin_m: f64,
    pub hgsm_yoyos: u32,
    /// Stop after this many completed cycles of the kind `count_kind` (0 = run on), wherever
    /// the last one ends (at the surface or at a yo-yo turn).
    pub max_cycles: u32,
    /// The cycle kind `max_cycles` counts: `None` every completed cycle.
    pub count_kind: Option<CycleKind>,
    /// Yo-yos of one HGSM deployment between surfacings, for `deployment.range_per_energy`.
    pub deployment_yoyos: u32,
    /// Where the pitch-PID gains come from (default: designed for the vehicle).
    pub gains: GainSource,
    /// Pitch PID on the movable mass, used when `gains` is [`GainSource::Given`]: m/rad,
    /// m/(rad·s), m·s/rad.
    pub kp_m_rad: f64,
    pub ki_m_rad_s: f64,
    pub kd_m_s_rad: f64,
    /// Stall: vertical progress below this speed for longer than `stall_time_s`.
    pub stall_speed_m_s: f64,
    pub stall_time_s: f64,
    /// Which input commands the engine in the external and guided modes.
    pub buoyancy_command: BuoyancyCommand,
    /// Where the heading loop's gains come from (default: designed for the vehicle when first
    /// needed), and the host's, roll-actuator command per rad of heading error in the dive and in
    /// the climb (docs/physics.md §17).
    pub heading_gains: GainSource,
    pub heading_k_dive: f64,
    pub heading_k_climb: f64,
    /// SteadyGlide mode glides the climb instead of the dive.
    pub steady_glide_climb: bool,
    /// Refuse at initialisation a configuration the autopilot cannot fly: a pitch loop that is
    /// unstable or does not recover from a small disturbance (CGSM/HGSM), an open-loop unstable
    /// trim (steady glide). `false` flies it anyway (the flight envelope then ends the run).
    pub refuse_unstable: bool,
}

/// The input that commands the buoyancy engine in the external and guided modes; the `i32`
/// code is the FMU parameter `autopilot.buoyancy_command`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BuoyancyCommand {
    /// `control.buoyancy`: an offset from neutral in the engine's own unit and sense.
    #[default]
    EngineUnit = 0,
    /// `control.net_buoyancy`: the net buoyancy at the surface, kg, positive buoyant.
    NetBuoyancyKg = 1,
}

/// Source of the pitch-PID gains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GainSource {
    /// Designed at initialisation from the linearised plant ([`crate::pitch_control::design`]).
    #[default]
    Designed,
    /// The host's `kp_m_rad`, `ki_m_rad_s`, `kd_m_s_rad`.
    Given,
}

impl Default for AutopilotConfig {
    fn default() -> Self {
        AutopilotConfig {
            mode: AutopilotMode::Cgsm,
            dive_pitch_rad: None,
            climb_pitch_rad: None,
            dive_depth_m: None,
            pump_start_above_m: None,
            surface_depth_m: None,
            hgsm_top_depth_m: 331.0,
            hgsm_turn_margin_m: 20.0,
            hgsm_yoyos: 3,
            max_cycles: 0,
            count_kind: None,
            deployment_yoyos: 10,
            gains: GainSource::Designed,
            kp_m_rad: 0.05,
            ki_m_rad_s: 0.002,
            kd_m_s_rad: 0.1,
            stall_speed_m_s: 0.01,
            stall_time_s: 600.0,
            buoyancy_command: BuoyancyCommand::EngineUnit,
            heading_gains: GainSource::Designed,
            heading_k_dive: 0.0,
            heading_k_climb: 0.0,
            steady_glide_climb: false,
            refuse_unstable: true,
        }
    }
}

/// The finest substep the pitch loop's flight tests take where RK4's stability allows a longer
/// one, s: a host's finer `solver.step` (down to 1e-4 s) would make them take up to 50 times
/// as long for the same verdict.
pub const FLIGHT_TEST_MIN_STEP_S: f64 = 0.005;

/// How many of the best linear pitch designs the flight tests try before the vehicle is refused.
pub const DESIGN_CANDIDATES: usize = 16;

/// The mission as flown: depths (m) and pitch setpoints (rad), the host's or the preset's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mission {
    pub dive_depth_m: f64,
    pub pump_start_above_m: f64,
    pub surface_depth_m: f64,
    pub dive_pitch_rad: f64,
    pub climb_pitch_rad: f64,
}

impl Mission {
    /// Depth where the climb ballast is set, m.
    pub fn pump_start_depth_m(&self) -> f64 {
        self.dive_depth_m - self.pump_start_above_m
    }
}

/// The mission of vehicle `v`, every depth, pitch and stall option checked against the others
/// of the mission (the pitches' attainability needs the plant: [`super::cross::check`]).
pub fn mission(a: &AutopilotConfig, v: &Vehicle) -> Result<Mission, ConfigError> {
    let dive_depth = in_range("autopilot.dive_depth", ov(a.dive_depth_m, v.dive_depth_m), 1.0, 11000.0, "1..=11000 m")?;
    let pump_above = ov(a.pump_start_above_m, v.pump_start_above_m);
    in_range(
        "autopilot.pump_start_above",
        pump_above,
        0.0,
        dive_depth,
        &format!("0..={dive_depth} m (the dive depth)"),
    )?;
    let surface = ov(a.surface_depth_m, v.surface_depth_m);
    in_range(
        "autopilot.surface_depth",
        surface,
        0.0,
        dive_depth - pump_above,
        &format!("0..={} m (above the pump start depth)", dive_depth - pump_above),
    )?;
    let dive_pitch = ov(a.dive_pitch_rad, -v.pitch_rad);
    let climb_pitch = ov(a.climb_pitch_rad, v.pitch_rad);
    in_range("autopilot.dive_pitch", dive_pitch, -1.5, -1e-3, "-1.5..=-0.001 rad (a dive pitches nose down)")?;
    in_range("autopilot.climb_pitch", climb_pitch, 1e-3, 1.5, "0.001..=1.5 rad (a climb pitches nose up)")?;
    if a.mode == AutopilotMode::Hgsm {
        in_range(
            "autopilot.hgsm_top_depth",
            a.hgsm_top_depth_m,
            surface,
            dive_depth - pump_above,
            &format!("{surface}..={} m (between surface and pump start)", dive_depth - pump_above),
        )?;
        in_range(
            "autopilot.hgsm_turn_margin",
            a.hgsm_turn_margin_m,
            0.0,
            dive_depth - pump_above - a.hgsm_top_depth_m,
            "0.. (top + margin above the pump start depth)",
        )?;
    }
    positive("autopilot.stall_speed", a.stall_speed_m_s)?;
    positive("autopilot.stall_time", a.stall_time_s)?;
    Ok(Mission {
        dive_depth_m: dive_depth,
        pump_start_above_m: pump_above,
        surface_depth_m: surface,
        dive_pitch_rad: dive_pitch,
        climb_pitch_rad: climb_pitch,
    })
}

/// The autopilot flying mission `m` at the operating points `op` with the pitch loop `pitch_loop`.
pub fn build(
    a: &AutopilotConfig,
    en: &EnergyConfig,
    m: &Mission,
    op: &Operating,
    pitch_loop: &Design,
    route: &crate::navigation::Route,
    engine: &Engine,
) -> Autopilot {
    Autopilot {
        mode: a.mode,
        buoyancy_command: a.buoyancy_command,
        dive_pitch_rad: m.dive_pitch_rad,
        climb_pitch_rad: m.climb_pitch_rad,
        pump_start_depth_m: m.pump_start_depth_m(),
        surface_depth_m: m.surface_depth_m,
        hgsm_turn_depth_m: a.hgsm_top_depth_m + a.hgsm_turn_margin_m,
        hgsm_yoyos: a.hgsm_yoyos,
        max_cycles: a.max_cycles,
        count_kind: a.count_kind,
        deployment_yoyos: a.deployment_yoyos,
        kp_m_rad: pitch_loop.gains.kp_m_rad,
        ki_m_rad_s: pitch_loop.gains.ki_m_rad_s,
        kd_m_s_rad: pitch_loop.gains.kd_m_s_rad,
        stall_speed_m_s: a.stall_speed_m_s,
        stall_time_s: a.stall_time_s,
        neutral_engine: op.neutral_surface,
        dive_target: op.dive_target,
        climb_target: op.climb_target,
        surfacing_climb_target: op.surfacing_target,
        dive_amount: op.dive_amount,
        climb_amount: op.climb_amount,
        surfacing_climb_amount: op.surfacing_amount,
        ff_dive_m: op.t_dive.r_p1_m,
        ff_climb_m: op.t_climb.r_p1_m,
        ff_surfacing_climb_m: op.ff_surfacing_climb_m,
        steady_r_p1_m: op.first.r_p1_m,
        steady_engine: op.first.engine_state,
        hotel_power_w: en.sensor_power_w,
        communication_energy_j: en.communication_energy_j,
        communication_time_s: en.communication_time_s,
        booking: en.booking,
        oil_engine: matches!(engine, Engine::OilBladder(_)),
        attitude: en.attitude,
        attitude_energy_per_cycle_j: en.attitude_energy_per_cycle_j,
        engine_tol: 1e-3 * op.dive_amount,
        // designed when first needed (crate::model::Glider)
        heading: Default::default(),
        route: *route,
        nav_speed_dive_m_s: op.t_dive.speed_m_s * op.t_dive.xi_rad.cos(),
        nav_speed_climb_m_s: op.t_climb.speed_m_s * op.t_climb.xi_rad.cos(),
    }
}

/// The vehicle's name in messages: the preset, with the wing case for the KMOU glider.
fn vehicle_name(cfg: &Config) -> String {
    match cfg.vehicle.preset {
        Preset::Kmou => format!("KMOU wing case {:02}", cfg.vehicle.wing_case),
        p => p.name().to_string(),
    }
}

/// The pitch loop to fly: designed for the vehicle or the host's gains, checked (unless
/// `autopilot.refuse_unstable` is off) to be stable at the dive and climb trims and to recover
/// from a small disturbance through the shifter's travel and speed; a steady glide, which holds
/// the actuators, needs a stable open-loop trim.
pub fn pitch_loop(
    cfg: &Config,
    plant: &Plant,
    t_dive: &Trim,
    t_climb: &Trim,
    first: &Trim,
) -> Result<Design, ConfigError> {
    let a = &cfg.autopilot;
    let trims = [*t_dive, *t_climb];
    let given = PidGains {
        kp_m_rad: finite("autopilot.kp", a.kp_m_rad)?,
        ki_m_rad_s: finite("autopilot.ki", a.ki_m_rad_s)?,
        kd_m_s_rad: finite("autopilot.kd", a.kd_m_s_rad)?,
    };
    let flies_pid = a.mode.flies_mission();
    let given_design = Design { gains: given, poles: pitch_control::worst_poles(plant, &trims, &given) };
    let designed = a.gains == GainSource::Designed && flies_pid;
    // the best few linear designs; the flight tests below take the first that flies
    let candidates =
        if designed { pitch_control::design_candidates(plant, &trims, DESIGN_CANDIDATES) } else { vec![given_design] };
    if !a.refuse_unstable {
        return Ok(candidates[0]);
    }
    let sh = &plant.shifter;
    let name = vehicle_name(cfg);
    let who: (&'static str, f64) = if cfg.vehicle.preset == Preset::Kmou {
        ("vehicle.wing_case", cfg.vehicle.wing_case as f64)
    } else {
        ("vehicle.preset", cfg.vehicle.preset.code() as f64)
    };
    let escape = "set autopilot.refuse_unstable = false to fly it anyway";
    if a.mode == AutopilotMode::SteadyGlide && !first.stable {
        return Err(ConfigError::Unattainable {
            name: who.0,
            value: who.1,
            reason: format!(
                "{name}: the steady glide holds the actuators, and its trim at {:.1}° pitch is open-loop unstable \
                 (eigenvalue {:+.4} 1/s); fly it under the pitch autopilot (CGSM/HGSM), or {escape}",
                first.theta_rad.to_degrees(),
                first.max_real_eigenvalue
            ),
        });
    }
    if !flies_pid {
        return Ok(candidates[0]);
    }
    // the plant's own substep, but no finer than FLIGHT_TEST_MIN_STEP_S unless RK4's stability
    // needs it (a finer step changes nothing in a test of a minute or more)
    let step_for = |d: &Design| {
        cfg.solver.step_s.max(FLIGHT_TEST_MIN_STEP_S).min(RK4_STABLE_STEP_TIMES_RATE / d.poles.max_abs_1_s)
    };
    let mut first_failure = None;
    // the flight tests of all candidates share one budget of substeps and time
    let mut budget = pitch_control::FlightBudget::default();
    for d in &candidates {
        match pitch_control::flight_check(plant, t_dive, t_climb, d, step_for(d), &mut budget) {
            Ok(()) => return Ok(*d),
            Err(pitch_control::FlightFailure::OverBudget(o)) => {
                return Err(ConfigError::Unattainable {
                    name: who.0,
                    value: who.1,
                    reason: format!(
                        "{name}: the flight tests of the pitch loop (docs/physics.md §11) did not finish: {o} (the \
                         shifter's {shifter}, autopilot.gains = {gains}, solver.step = {} s); {escape}",
                        cfg.solver.step_s,
                        shifter = format_args!("travel ±{} m, speed {} m/s", sh.travel_m, sh.speed_m_s),
                        gains = if designed { 0 } else { 1 },
                    ),
                });
            }
            Err(f) => {
                first_failure.get_or_insert((*d, f));
            }
        }
    }
    let (d, why) = first_failure.expect("at least one candidate");
    let g = &d.gains;
    let gains_text =
        format!("kp = {:.4} m/rad, ki = {:.5} m/(rad·s), kd = {:.4} m·s/rad", g.kp_m_rad, g.ki_m_rad_s, g.kd_m_s_rad);
    let shifter_text = format!("travel ±{} m, speed {} m/s", sh.travel_m, sh.speed_m_s);
    let open_loop = trims
        .iter()
        .max_by(|x, y| x.max_real_eigenvalue.total_cmp(&y.max_real_eigenvalue))
        .map(|t| (t.theta_rad.to_degrees(), t.max_real_eigenvalue))
        .unwrap_or_default();
    Err(match a.gains {
        GainSource::Designed => {
            let all_unstable = candidates.iter().all(|c| c.poles.max_real_1_s >= 0.0);
            let what = match why {
                pitch_control::FlightFailure::Unstable(_) if all_unstable => format!(
                    "none of the {} best PID designs within the shifter's gain box is stable: with the best",
                    candidates.len()
                ),
                _ => format!(
                    "none of the {} best designs flies it: the best ({gains_text}, linear poles down to {:+.4} 1/s)",
                    candidates.len(),
                    d.poles.max_real_1_s
                ),
            };
            ConfigError::Unattainable {
                name: who.0,
                value: who.1,
                reason: format!(
                    "{name} cannot be flown by the pitch autopilot with its shifter ({shifter_text}): its trim at {:.1}° \
                     has the open-loop eigenvalue {:+.4} 1/s and {what}, {why}; {escape}",
                    open_loop.0, open_loop.1
                ),
            }
        }
        GainSource::Given => ConfigError::OutOfRange {
            name: "autopilot.kp",
            value: g.kp_m_rad,
            allowed: format!(
                "gains that fly {name} ({gains_text}: the closed loop fails, {why}); the designed gains \
                 (autopilot.gains = 0) do, or {escape}"
            ),
        },
    })
}
