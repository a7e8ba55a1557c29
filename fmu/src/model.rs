//! The glider instance: configuration, inputs, state, stepping and outputs.
//!
//! This is the API the FMI layer binds to. [`Config`] holds every parameter a trade study may
//! vary (SI units, small enums, fixed-size arrays so it stays cheap to clone); [`Glider::new`]
//! validates it and resolves the preset into a [`Plant`]; [`Glider::step`] advances time by
//! exactly `dt_s`, checking every solver substep against the flight envelope
//! ([`crate::envelope`]; leaving it ends the run with [`SimError::Envelope`]);
//! [`Glider::outputs`] reports everything; [`Glider::save_state`] /
//! [`Glider::restore_state`] give a versioned, pointer-free little-endian byte layout.
//!
//! Units of the engine quantities ("engine unit"):
//! - oil bladder: m³ of oil in the external bladder;
//! - piston: m of piston displacement `d_p1` (positive draws water in, heavier);
//! - water pump: kg of ballast water.

use thiserror::Error;

pub use crate::autopilot::CycleKind;
use crate::autopilot::{Autopilot, AutopilotState, Leg, Phase, CYCLE_KINDS};
pub use crate::envelope::EnvelopeQuantity;
use crate::envelope::{self, Envelope};
use crate::physics::buoyancy_engine::{Engine, OilBladder, Piston, PointMass, WaterPump};
use crate::physics::currents::{Current, PROFILE_MAX};
pub use crate::physics::dynamics::DynamicsKind;
use crate::physics::dynamics::{Aux, Plant, State, STATE_LEN};
pub use crate::physics::energy::EnergyBooking;
use crate::physics::energy::{range_per_energy_m_j, EnergyBreakdown};
use crate::physics::hull::{seed003_hull_drag_ratio, Compression, Hull};
use crate::physics::seawater::{Water, TABLE_MAX};
use crate::physics::shifter::Shifter;
use crate::physics::trim::{self, Trim};
use crate::pitch_control::{self, Design, PidGains};
pub use crate::solver::SolverKind;
pub use crate::vehicles::Preset;
use crate::vehicles::{EngineType, Vehicle};

// ---------------------------------------------------------------------------------------------
// Configuration
// ---------------------------------------------------------------------------------------------

/// Every parameter of a run. `Default` = Petrel-L, oil bladder, CGSM, 1000 m, seed-000 group 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    pub vehicle: VehicleConfig,
    pub engine: EngineConfig,
    pub water: WaterConfig,
    pub current: CurrentConfig,
    pub hull: HullConfig,
    pub autopilot: AutopilotConfig,
    pub energy: EnergyConfig,
    pub init: InitConfig,
    pub solver: SolverConfig,
    pub envelope: EnvelopeConfig,
    /// Full Leonard–Graver dynamics or the simplified seed-001 form.
    pub dynamics: DynamicsKind,
}

/// Vehicle choice and overrides of its constants (None = the preset's value).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct VehicleConfig {
    pub preset: Preset,
    /// Seed-001 wing case 1..=8 (used by the KMOU preset; validated for all).
    pub wing_case: u8,
    pub overrides: VehicleOverrides,
}

/// Overrides of the preset's vehicle constants; `None` keeps the preset's value
/// (see [`crate::vehicles`] for which values are published and which are designer's choices).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct VehicleOverrides {
    pub g_m_s2: Option<f64>,
    pub hull_mass_kg: Option<f64>,
    pub movable_mass_kg: Option<f64>,
    pub trim_mass_kg: Option<f64>,
    pub trim_mass_r1_m: Option<f64>,
    pub trim_mass_r3_m: Option<f64>,
    pub added_mass_x1_kg: Option<f64>,
    pub added_mass_x3_kg: Option<f64>,
    pub inertia_kg_m2: Option<f64>,
    pub r_p3_m: Option<f64>,
    pub hull_volume_m3: Option<f64>,
    pub k_l0: Option<f64>,
    pub k_l: Option<f64>,
    pub k_d0: Option<f64>,
    pub k_d: Option<f64>,
    pub k_m0: Option<f64>,
    pub k_m: Option<f64>,
    pub k_q1: Option<f64>,
    pub k_qv: Option<f64>,
    pub k_q2: Option<f64>,
    pub shifter_travel_m: Option<f64>,
    pub shifter_speed_m_s: Option<f64>,
    pub shifter_tau_s: Option<f64>,
    pub shifter_power_w: Option<f64>,
}

/// Buoyancy-engine kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum EngineKind {
    /// The engine the preset carries (Petrel-L: oil bladder; KMOU: piston; others: water pump).
    #[default]
    Preset,
    OilBladder,
    Piston,
    WaterPump,
}

/// Buoyancy engine: kind, ballast amounts and limits (None = preset value). Amounts are
/// magnitudes from neutral in the engine unit (module docs): the dive makes the vehicle heavier
/// by `dive_ballast`, the climb lighter by `climb_ballast` (seed 000 `m_b1`, `m_b2`; for the oil
/// bladder given as oil volume, 1 g of seed-000 oil mass ≙ 1 mL).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineConfig {
    pub kind: EngineKind,
    pub dive_ballast: Option<f64>,
    pub climb_ballast: Option<f64>,
    /// HGSM: the climb that surfaces, lighter than neutral *at the surface* by this amount
    /// (None = `climb_ballast`); the yo-yo climbs are referenced to neutral at the top depth.
    pub surfacing_ballast: Option<f64>,
    /// Engine-state limits (absolute engine unit).
    pub state_min: Option<f64>,
    pub state_max: Option<f64>,
    /// Oil bladder: valve flow m³/s (seed 000: 24 mL/s) and power W (5 W).
    pub valve_flow_m3_s: Option<f64>,
    pub valve_power_w: Option<f64>,
    /// Water pump: flow m³/s and power W. Piston: `pump_power_w` is its motor power at full
    /// speed `piston_speed_m_s` (m/s).
    pub pump_flow_m3_s: Option<f64>,
    pub pump_power_w: Option<f64>,
    pub piston_speed_m_s: Option<f64>,
    /// Piston: `rho π r²` kg/m (seed 001: 17.67), piston mass kg, its x1 position m, efficiency.
    pub piston_mass_per_stroke_kg_m: Option<f64>,
    pub piston_mass_kg: Option<f64>,
    pub piston_r1_m: Option<f64>,
    pub piston_efficiency: Option<f64>,
    /// Water pump: efficiency `η` in (0, 1] of draining against the sea pressure, which draws
    /// `P_0 + p Q / η` (designer: 0.5; seed 002 publishes none).
    pub pump_efficiency: f64,
    /// Ballast-water centre (weight-varied engines), body x1/x3, m.
    pub ballast_r1_m: Option<f64>,
    pub ballast_r3_m: Option<f64>,
    /// Smoothing time constant of the engine's rate law, s.
    pub tau_s: Option<f64>,
}

/// Water model kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum WaterKind {
    Constant,
    /// Seed 000 South China Sea fits.
    #[default]
    ScsFit,
    /// Depth table of Conservative Temperature and Absolute Salinity through TEOS-10.
    Teos10Table,
}

/// Sea water.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaterConfig {
    pub kind: WaterKind,
    /// Constant model: density kg/m³ and temperature °C.
    pub density_kg_m3: f64,
    pub temperature_c: f64,
    /// SCS fit: depth beyond which the fit is held (its density peaks near 1000 m), m.
    pub fit_valid_to_m: f64,
    /// TEOS-10 table: number of rows and rows (depth m increasing, CT °C, SA g/kg).
    pub table_count: usize,
    pub table_depth_m: [f64; TABLE_MAX],
    pub table_temperature_c: [f64; TABLE_MAX],
    pub table_salinity_g_kg: [f64; TABLE_MAX],
}

/// Current kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CurrentKind {
    #[default]
    None,
    Uniform,
    Profile,
}

/// Water current (an external input is added on top in every kind).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CurrentConfig {
    pub kind: CurrentKind,
    pub uniform_x_m_s: f64,
    pub uniform_z_m_s: f64,
    pub profile_count: usize,
    pub profile_depth_m: [f64; PROFILE_MAX],
    pub profile_cx_m_s: [f64; PROFILE_MAX],
    pub profile_cz_m_s: [f64; PROFILE_MAX],
}

/// Hull compression model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CompressionKind {
    /// The preset's model (Petrel-L: seed-000 fit; others: rigid).
    #[default]
    Preset,
    None,
    Fit,
    Generic,
}

/// Hull options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullConfig {
    /// Seed 003 hull shape 0 (Slocum-like), 1 (1.7/1.7, −6.8 % hull drag), 2 (1.5/1.5, −7.2 %).
    pub shape: u8,
    /// Share of `K_D0` due to the hull alone, scaled by the shape's drag ratio (designer: 0.5).
    pub hull_drag_share: f64,
    pub compression: CompressionKind,
    /// Fit `dV = r1 z² + r2 z` (mL), defaults: seed 000.
    pub fit_r1_ml_m2: f64,
    pub fit_r2_ml_m: f64,
    /// Generic `V0 (1 - eps_p p + eps_T (T - T0))`.
    pub eps_p_per_pa: f64,
    pub eps_t_per_k: f64,
    pub t0_c: f64,
}

/// Autopilot mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AutopilotMode {
    /// Actuators follow [`Inputs`].
    External,
    /// Conventional gliding strategy (seed 000): surface, vent, dive, pump, climb.
    #[default]
    Cgsm,
    /// Hybrid strategy (seed 000): yo-yo between a top depth and the bottom, then surface.
    Hgsm,
    /// Actuators held at the trim of the dive (or climb) setpoint.
    SteadyGlide,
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
    /// SteadyGlide mode glides the climb instead of the dive.
    pub steady_glide_climb: bool,
    /// Refuse at initialisation a configuration the autopilot cannot fly: a pitch loop that is
    /// unstable or does not recover from a small disturbance (CGSM/HGSM), an open-loop unstable
    /// trim (steady glide). `false` flies it anyway (the flight envelope then ends the run).
    pub refuse_unstable: bool,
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

/// How the movable-mass energy is booked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AttitudeEnergy {
    /// `∫ P_mm |r_p1'|/v_mm dt` from the dynamics.
    #[default]
    Motor,
    /// A fixed charge per completed cycle (seed 000: 3.08 kJ per 1000 m cycle).
    PerCycle,
}

/// Energy model options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyConfig {
    /// Sensors + control, W (seed 000 sea trial: 0.75 W; sweeps 0.2–3.4 W).
    pub sensor_power_w: f64,
    /// Communication per surfacing, J (seed 000: 1.244 kJ) and its duration, s (designer: 300 s).
    pub communication_energy_j: f64,
    pub communication_time_s: f64,
    pub booking: EnergyBooking,
    pub attitude: AttitudeEnergy,
    pub attitude_energy_per_cycle_j: f64,
}

/// Initial state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitConfig {
    pub start_x_m: f64,
    pub start_depth_m: f64,
    /// Start on the trim of the first glide (else at rest).
    pub on_trim: bool,
    /// Released this far off the trim pitch, rad.
    pub pitch_offset_rad: f64,
}

/// Flight envelope (see [`crate::envelope`]): leaving it ends the run with
/// [`SimError::Envelope`]. Every limit must be finite and nonzero, of the sign shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvelopeConfig {
    /// |pitch| limit (wrapped pitch), rad, in (0, π]. Default 75°.
    pub max_pitch_rad: f64,
    /// Deepest allowed depth, m, > 0. None = 1.25 × the dive depth in CGSM/HGSM, 11000 m in the
    /// external and steady-glide modes.
    pub max_depth_m: Option<f64>,
    /// Speed limit through the water, m/s, > 0. Default 3 m/s.
    pub max_speed_m_s: f64,
    /// Shallowest allowed depth, m, < 0 (above the surface: out of the water). Default -1 m.
    pub min_depth_m: f64,
}

impl Default for EnvelopeConfig {
    fn default() -> Self {
        EnvelopeConfig {
            max_pitch_rad: envelope::DEFAULT_MAX_PITCH_RAD,
            max_depth_m: None,
            max_speed_m_s: envelope::DEFAULT_MAX_SPEED_M_S,
            min_depth_m: envelope::DEFAULT_MIN_DEPTH_M,
        }
    }
}

/// Integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverConfig {
    pub kind: SolverKind,
    /// Largest internal substep, s.
    pub step_s: f64,
}

/// Default internal substep, s (see `fmu/tests/convergence.rs`).
pub const DEFAULT_STEP_S: f64 = 0.5;

/// Designer's water-pump efficiency (seed 002 publishes none).
pub const DEFAULT_PUMP_EFFICIENCY: f64 = 0.5;

impl Default for EngineConfig {
    fn default() -> Self {
        EngineConfig {
            kind: EngineKind::Preset,
            dive_ballast: None,
            climb_ballast: None,
            surfacing_ballast: None,
            state_min: None,
            state_max: None,
            valve_flow_m3_s: None,
            valve_power_w: None,
            pump_flow_m3_s: None,
            pump_power_w: None,
            piston_speed_m_s: None,
            piston_mass_per_stroke_kg_m: None,
            piston_mass_kg: None,
            piston_r1_m: None,
            piston_efficiency: None,
            pump_efficiency: DEFAULT_PUMP_EFFICIENCY,
            ballast_r1_m: None,
            ballast_r3_m: None,
            tau_s: None,
        }
    }
}

impl Default for WaterConfig {
    fn default() -> Self {
        WaterConfig {
            kind: WaterKind::ScsFit,
            density_kg_m3: 1025.0,
            temperature_c: 10.0,
            fit_valid_to_m: 1000.0,
            table_count: 0,
            table_depth_m: [0.0; TABLE_MAX],
            table_temperature_c: [0.0; TABLE_MAX],
            table_salinity_g_kg: [0.0; TABLE_MAX],
        }
    }
}

impl Default for HullConfig {
    fn default() -> Self {
        HullConfig {
            shape: 0,
            hull_drag_share: 0.5,
            compression: CompressionKind::Preset,
            fit_r1_ml_m2: crate::physics::hull::PETREL_R1_ML_M2,
            fit_r2_ml_m: crate::physics::hull::PETREL_R2_ML_M,
            eps_p_per_pa: 3.0e-10,
            eps_t_per_k: 0.0,
            t0_c: 20.0,
        }
    }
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
            steady_glide_climb: false,
            refuse_unstable: true,
        }
    }
}

impl Default for EnergyConfig {
    fn default() -> Self {
        EnergyConfig {
            sensor_power_w: 0.75,
            communication_energy_j: 1244.0,
            communication_time_s: 300.0,
            booking: EnergyBooking::Physical,
            attitude: AttitudeEnergy::Motor,
            attitude_energy_per_cycle_j: 3080.0,
        }
    }
}

impl Default for InitConfig {
    fn default() -> Self {
        InitConfig { start_x_m: 0.0, start_depth_m: 0.0, on_trim: true, pitch_offset_rad: 0.0 }
    }
}

impl Default for SolverConfig {
    fn default() -> Self {
        SolverConfig { kind: SolverKind::Rk4, step_s: DEFAULT_STEP_S }
    }
}

impl Default for Config {
    fn default() -> Self {
        Config {
            vehicle: VehicleConfig { preset: Preset::PetrelL, wing_case: 1, overrides: VehicleOverrides::default() },
            engine: EngineConfig::default(),
            water: WaterConfig::default(),
            current: CurrentConfig::default(),
            hull: HullConfig::default(),
            autopilot: AutopilotConfig::default(),
            energy: EnergyConfig::default(),
            init: InitConfig::default(),
            solver: SolverConfig::default(),
            envelope: EnvelopeConfig::default(),
            dynamics: DynamicsKind::Full,
        }
    }
}

impl Config {
    /// A configuration for `preset` with its natural water (constant 1025 kg/m³ for all but
    /// Petrel-L's SCS fit; 998.2 kg/m³ pool for the SJTU lab glider).
    pub fn for_preset(preset: Preset) -> Config {
        let mut c = Config::default();
        c.vehicle.preset = preset;
        match preset {
            Preset::PetrelL => {}
            Preset::Kmou => {
                c.water.kind = WaterKind::Constant;
                c.water.density_kg_m3 = 1025.0;
                // its large lift slope gives a fast heave mode (≈6 1/s at 1 m/s)
                c.solver.step_s = 0.2;
            }
            Preset::SjtuLab => {
                c.water.kind = WaterKind::Constant;
                c.water.density_kg_m3 = 998.2;
                c.water.temperature_c = 20.0;
            }
            _ => {
                c.water.kind = WaterKind::Constant;
                c.water.density_kg_m3 = 1025.0;
            }
        }
        c
    }
}

// ---------------------------------------------------------------------------------------------
// Inputs, outputs, errors
// ---------------------------------------------------------------------------------------------

/// External commands (used in [`AutopilotMode::External`]; the added current acts in every mode).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Movable-mass position command `r_p1`, m (clamped to the travel).
    pub movable_mass_cmd_m: f64,
    /// Engine command as an offset from neutral in the engine unit: oil bladder m³ (positive =
    /// more oil out = more buoyant), piston m `d_p1` (positive = heavier), water pump kg
    /// (positive = heavier). Clamped to the engine limits.
    pub buoyancy_cmd: f64,
    /// Current added on top of the profile, inertial x / z (positive down), m/s.
    pub current_add_x_m_s: f64,
    pub current_add_z_m_s: f64,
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
    /// The largest solver substep used, s.
    pub solver_step_s: f64,
    pub stalled: bool,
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

/// A configuration value outside its allowed range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange { name: &'static str, value: f64, allowed: String },
    #[error("parameter `{name}` = {value} is not attainable: {reason}")]
    Unattainable { name: &'static str, value: f64, reason: String },
    #[error("parameter `{name}` is invalid: {reason}")]
    Invalid { name: &'static str, reason: String },
}

/// A failure while stepping.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    #[error("step size dt = {dt_s} s is invalid: allowed a finite value > 0")]
    BadStep { dt_s: f64 },
    #[error("state became non-finite at t = {time_s} s (phase {phase}): {what}")]
    NonFinite { time_s: f64, phase: i32, what: String },
    /// The state left the flight envelope at the end of the substep ending at `time_s`, in the
    /// autopilot phase (code) of that substep; `value` and `limit` in SI (rad, m, m/s).
    #[error("{}", envelope::message(*quantity, *value, *limit, *time_s, *phase))]
    Envelope { quantity: EnvelopeQuantity, value: f64, limit: f64, time_s: f64, phase: i32 },
}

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
// Validation helpers
// ---------------------------------------------------------------------------------------------

fn in_range(name: &'static str, v: f64, lo: f64, hi: f64, allowed: &str) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: allowed.to_string() })
    }
}

fn positive(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value > 0".into() })
    }
}

fn non_negative(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value >= 0".into() })
    }
}

fn finite(name: &'static str, v: f64) -> Result<f64, ConfigError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ConfigError::OutOfRange { name, value: v, allowed: "a finite value".into() })
    }
}

fn ov(o: Option<f64>, d: f64) -> f64 {
    o.unwrap_or(d)
}

/// Validate the envelope limits and fill in the mode's default depth limit (see
/// [`crate::envelope`]): every limit finite and nonzero, pitch in (0, π], depth and speed > 0,
/// the shallowest depth < 0 (above the surface).
fn resolve_envelope(e: &EnvelopeConfig, mode: AutopilotMode, dive_depth_m: f64) -> Result<Envelope, ConfigError> {
    let default_depth_m = match mode {
        AutopilotMode::Cgsm | AutopilotMode::Hgsm => envelope::DIVE_DEPTH_FACTOR * dive_depth_m,
        AutopilotMode::External | AutopilotMode::SteadyGlide => envelope::FULL_OCEAN_DEPTH_M,
    };
    Ok(Envelope {
        max_pitch_rad: in_range(
            "envelope.max_pitch_rad",
            e.max_pitch_rad,
            f64::MIN_POSITIVE,
            std::f64::consts::PI,
            "a finite value > 0 and <= π rad (180°)",
        )?,
        max_depth_m: positive("envelope.max_depth_m", ov(e.max_depth_m, default_depth_m))?,
        max_speed_m_s: positive("envelope.max_speed_m_s", e.max_speed_m_s)?,
        min_depth_m: in_range(
            "envelope.min_depth_m",
            e.min_depth_m,
            f64::MIN,
            -f64::MIN_POSITIVE,
            "a finite value < 0 m (above the surface: out of the water)",
        )?,
    })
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
    /// The pitch loop flown (gains and poles) and the largest solver substep, s.
    pitch_loop: Design,
    step_s: f64,
    inputs: Inputs,
    envelope: Envelope,
    config_tag: u64,
}

/// How many of the best linear pitch designs the flight tests try before the vehicle is refused.
pub const DESIGN_CANDIDATES: usize = 16;

/// RK4's stability limit on `step · |λ|` (2.78 on the real axis), with a margin for
/// transients faster than the trims (the speed-proportional damping stiffens with speed).
pub const RK4_STABLE_STEP_TIMES_RATE: f64 = 1.5;

/// Magic of the saved-state layout.
pub const STATE_MAGIC: [u8; 8] = *b"GLIDERST";
/// Version of the saved-state layout.
pub const STATE_VERSION: u32 = 2;
const N_F64: usize = 1 + STATE_LEN + 11 + 4 + 3 * CYCLE_KINDS;
const N_I32: usize = 5 + 2 + CYCLE_KINDS;
/// Length of a saved state, bytes.
pub const STATE_BYTES: usize = 8 + 4 + 8 + 8 * N_F64 + 4 * N_I32;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

/// Build the plant from a validated configuration.
fn build_plant(cfg: &Config) -> Result<(Plant, Vehicle), ConfigError> {
    let vc = &cfg.vehicle;
    let wing = vc.wing_case;
    if !(1..=8).contains(&wing) {
        return Err(ConfigError::OutOfRange {
            name: "vehicle.wing_case",
            value: wing as f64,
            allowed: "an integer 1..=8 (seed 001 wing cases)".into(),
        });
    }
    let mut v = Vehicle::preset(vc.preset, wing)
        .ok_or(ConfigError::Invalid { name: "vehicle.preset", reason: "unknown preset".into() })?;
    let o = &vc.overrides;
    v.g_m_s2 = in_range("vehicle.overrides.g_m_s2", ov(o.g_m_s2, v.g_m_s2), 0.1, 30.0, "0.1..=30 m/s²")?;
    v.hull_mass_kg = positive("vehicle.overrides.hull_mass_kg", ov(o.hull_mass_kg, v.hull_mass_kg))?;
    v.movable_mass_kg = positive("vehicle.overrides.movable_mass_kg", ov(o.movable_mass_kg, v.movable_mass_kg))?;
    v.trim_mass_kg = non_negative("vehicle.overrides.trim_mass_kg", ov(o.trim_mass_kg, v.trim_mass_kg))?;
    v.trim_mass_r1_m =
        in_range("vehicle.overrides.trim_mass_r1_m", ov(o.trim_mass_r1_m, v.trim_mass_r1_m), -5.0, 5.0, "-5..=5 m")?;
    v.trim_mass_r3_m =
        in_range("vehicle.overrides.trim_mass_r3_m", ov(o.trim_mass_r3_m, v.trim_mass_r3_m), -1.0, 1.0, "-1..=1 m")?;
    v.added_mass_x1_kg =
        non_negative("vehicle.overrides.added_mass_x1_kg", ov(o.added_mass_x1_kg, v.added_mass_x1_kg))?;
    v.added_mass_x3_kg =
        non_negative("vehicle.overrides.added_mass_x3_kg", ov(o.added_mass_x3_kg, v.added_mass_x3_kg))?;
    v.inertia_kg_m2 = positive("vehicle.overrides.inertia_kg_m2", ov(o.inertia_kg_m2, v.inertia_kg_m2))?;
    v.r_p3_m = in_range("vehicle.overrides.r_p3_m", ov(o.r_p3_m, v.r_p3_m), -1.0, 1.0, "-1..=1 m")?;
    v.hull_volume_m3 = positive("vehicle.overrides.hull_volume_m3", ov(o.hull_volume_m3, v.hull_volume_m3))?;
    let h = &mut v.hydro;
    h.k_l0 = finite("vehicle.overrides.k_l0", ov(o.k_l0, h.k_l0))?;
    h.k_l = positive("vehicle.overrides.k_l", ov(o.k_l, h.k_l))?;
    h.k_d0 = positive("vehicle.overrides.k_d0", ov(o.k_d0, h.k_d0))?;
    h.k_d = positive("vehicle.overrides.k_d", ov(o.k_d, h.k_d))?;
    h.k_m0 = finite("vehicle.overrides.k_m0", ov(o.k_m0, h.k_m0))?;
    h.k_m = finite("vehicle.overrides.k_m", ov(o.k_m, h.k_m))?;
    h.k_q1 = finite("vehicle.overrides.k_q1", ov(o.k_q1, h.k_q1))?;
    h.k_qv = finite("vehicle.overrides.k_qv", ov(o.k_qv, h.k_qv))?;
    h.k_q2 = finite("vehicle.overrides.k_q2", ov(o.k_q2, h.k_q2))?;
    v.shifter_travel_m = in_range(
        "vehicle.overrides.shifter_travel_m",
        ov(o.shifter_travel_m, v.shifter_travel_m),
        1e-4,
        2.0,
        "1e-4..=2 m",
    )?;
    v.shifter_speed_m_s =
        positive("vehicle.overrides.shifter_speed_m_s", ov(o.shifter_speed_m_s, v.shifter_speed_m_s))?;
    v.shifter_tau_s = positive("vehicle.overrides.shifter_tau_s", ov(o.shifter_tau_s, v.shifter_tau_s))?;
    v.shifter_power_w = non_negative("vehicle.overrides.shifter_power_w", ov(o.shifter_power_w, v.shifter_power_w))?;

    // Hull shape (seed 003): scale the hull share of K_D0.
    let hc = &cfg.hull;
    let ratio = seed003_hull_drag_ratio(hc.shape).ok_or(ConfigError::OutOfRange {
        name: "hull.shape",
        value: hc.shape as f64,
        allowed: "0, 1 or 2 (seed 003 hulls)".into(),
    })?;
    let share = in_range("hull.hull_drag_share", hc.hull_drag_share, 0.0, 1.0, "0..=1")?;
    v.hydro.k_d0 *= 1.0 - share + share * ratio;
    let compression = match hc.compression {
        CompressionKind::Preset => v.compression,
        CompressionKind::None => Compression::None,
        CompressionKind::Fit => Compression::Fit {
            r1_ml_m2: finite("hull.fit_r1_ml_m2", hc.fit_r1_ml_m2)?,
            r2_ml_m: finite("hull.fit_r2_ml_m", hc.fit_r2_ml_m)?,
        },
        CompressionKind::Generic => Compression::Generic {
            eps_p_per_pa: in_range("hull.eps_p_per_pa", hc.eps_p_per_pa, -1e-8, 1e-8, "-1e-8..=1e-8 1/Pa")?,
            eps_t_per_k: in_range("hull.eps_t_per_k", hc.eps_t_per_k, -1e-3, 1e-3, "-1e-3..=1e-3 1/K")?,
            t0_c: in_range("hull.t0_c", hc.t0_c, -5.0, 50.0, "-5..=50 °C")?,
        },
    };

    // Water
    let w = &cfg.water;
    let g = v.g_m_s2;
    let water = match w.kind {
        WaterKind::Constant => Water::Constant {
            density_kg_m3: in_range("water.density_kg_m3", w.density_kg_m3, 950.0, 1100.0, "950..=1100 kg/m³")?,
            temperature_c: in_range("water.temperature_c", w.temperature_c, -3.0, 40.0, "-3..=40 °C")?,
            g_m_s2: g,
        },
        WaterKind::ScsFit => Water::ScsFit {
            g_m_s2: g,
            valid_to_m: in_range(
                "water.fit_valid_to_m",
                w.fit_valid_to_m,
                0.0,
                1000.0,
                "0..=1000 m (the fit's density peaks at 1000 m)",
            )?,
        },
        WaterKind::Teos10Table => {
            let n = w.table_count;
            if !(1..=TABLE_MAX).contains(&n) {
                return Err(ConfigError::OutOfRange {
                    name: "water.table_count",
                    value: n as f64,
                    allowed: format!("1..={TABLE_MAX}"),
                });
            }
            for i in 0..n {
                in_range("water.table_depth_m", w.table_depth_m[i], 0.0, 11000.0, "0..=11000 m, strictly increasing")?;
                if i > 0 && w.table_depth_m[i] <= w.table_depth_m[i - 1] {
                    return Err(ConfigError::OutOfRange {
                        name: "water.table_depth_m",
                        value: w.table_depth_m[i],
                        allowed: format!("strictly increasing (row {i} must exceed {})", w.table_depth_m[i - 1]),
                    });
                }
                in_range(
                    "water.table_temperature_c",
                    w.table_temperature_c[i],
                    -3.0,
                    40.0,
                    "-3..=40 °C (Conservative Temperature)",
                )?;
                in_range(
                    "water.table_salinity_g_kg",
                    w.table_salinity_g_kg[i],
                    0.0,
                    42.0,
                    "0..=42 g/kg (Absolute Salinity)",
                )?;
            }
            let max_depth = cfg.autopilot.dive_depth_m.unwrap_or(v.dive_depth_m).max(w.table_depth_m[n - 1]);
            Water::teos10(&w.table_depth_m[..n], &w.table_temperature_c[..n], &w.table_salinity_g_kg[..n], max_depth, g)
                .map_err(|e| ConfigError::Invalid { name: "water.table", reason: e.0 })?
        }
    };
    let rho0 = water.surface_density_kg_m3();

    // Engine
    let e = &cfg.engine;
    let kind = match e.kind {
        EngineKind::Preset => v.engine,
        EngineKind::OilBladder => EngineType::OilBladder,
        EngineKind::Piston => EngineType::Piston,
        EngineKind::WaterPump => EngineType::WaterPump,
    };
    let kind_changed = kind != v.engine;
    let tau = positive("engine.tau_s", ov(e.tau_s, v.engine_tau_s))?;
    let m_fixed = v.hull_mass_kg + v.movable_mass_kg + v.trim_mass_kg;
    let hull = Hull { v0_m3: v.hull_volume_m3, compression };
    let v_hull0 = hull.volume_m3(0.0, 0.0, water.temperature_c(0.0));
    let engine = match kind {
        EngineType::OilBladder => {
            let neutral = m_fixed / rho0 - v_hull0;
            let (dmin, dmax) = if kind_changed {
                (0.0_f64.min(neutral - 1.5e-3), neutral + 1.5e-3)
            } else {
                (v.engine_min, v.engine_max)
            };
            Engine::OilBladder(OilBladder {
                min_m3: finite("engine.state_min", ov(e.state_min, dmin))?,
                max_m3: finite("engine.state_max", ov(e.state_max, dmax))?,
                valve_flow_m3_s: positive(
                    "engine.valve_flow_m3_s",
                    ov(e.valve_flow_m3_s, if kind_changed { 24e-6 } else { v.valve_flow_m3_s }),
                )?,
                valve_power_w: non_negative(
                    "engine.valve_power_w",
                    ov(e.valve_power_w, if kind_changed { 5.0 } else { v.valve_power_w }),
                )?,
                tau_s: tau,
                fit_rho_kg_m3: rho0,
            })
        }
        EngineType::Piston => {
            let mps = positive(
                "engine.piston_mass_per_stroke_kg_m",
                ov(e.piston_mass_per_stroke_kg_m, if kind_changed { 17.67 } else { v.piston_mass_per_stroke_kg_m }),
            )?;
            let m_p = non_negative(
                "engine.piston_mass_kg",
                ov(e.piston_mass_kg, if kind_changed { 1.0 } else { v.piston_mass_kg }),
            )?;
            let m_bi = rho0 * v_hull0 - (m_fixed + m_p);
            if m_bi < 0.0 {
                return Err(ConfigError::Unattainable { name: "vehicle.overrides.hull_volume_m3", value: v.hull_volume_m3, reason: format!("the piston tank needs {:.4} kg of water at neutral (hull volume too small for the vehicle mass)", m_bi) });
            }
            let stroke_max =
                finite("engine.state_max", ov(e.state_max, if kind_changed { 0.1 } else { v.engine_max }))?;
            let stroke_min = finite("engine.state_min", ov(e.state_min, -stroke_max))?;
            if (stroke_min + stroke_max).abs() > 1e-12 {
                return Err(ConfigError::Invalid {
                    name: "engine.state_min",
                    reason: format!("the piston stroke is symmetric: state_min must be -state_max = {}", -stroke_max),
                });
            }
            Engine::Piston(Piston {
                mass_per_stroke_kg_m: mps,
                stroke_m: positive("engine.state_max", stroke_max)?,
                m_bi_kg: m_bi,
                r_bi1_m: finite("engine.ballast_r1_m", ov(e.ballast_r1_m, v.ballast_r1_m))?,
                r_b3_m: finite("engine.ballast_r3_m", ov(e.ballast_r3_m, v.ballast_r3_m))?,
                m_p_kg: m_p,
                r_pi1_m: finite("engine.piston_r1_m", ov(e.piston_r1_m, v.piston_r1_m))?,
                r_pi3_m: 0.0,
                speed_m_s: positive(
                    "engine.piston_speed_m_s",
                    ov(e.piston_speed_m_s, if kind_changed { 0.002 } else { v.piston_speed_m_s }),
                )?,
                motor_power_w: non_negative(
                    "engine.pump_power_w",
                    ov(e.pump_power_w, if kind_changed { 5.0 } else { v.pump_power_w }),
                )?,
                efficiency: in_range(
                    "engine.piston_efficiency",
                    ov(e.piston_efficiency, v.piston_efficiency),
                    0.01,
                    1.0,
                    "0.01..=1",
                )?,
                tau_s: tau,
                rho_ref_kg_m3: rho0,
            })
        }
        EngineType::WaterPump => {
            let neutral = rho0 * v_hull0 - m_fixed;
            let (dmin, dmax) =
                if kind_changed { (0.0, (2.0 * neutral).max(0.1)) } else { (v.engine_min, v.engine_max) };
            Engine::WaterPump(WaterPump {
                min_kg: finite("engine.state_min", ov(e.state_min, dmin))?,
                max_kg: finite("engine.state_max", ov(e.state_max, dmax))?,
                flow_m3_s: positive(
                    "engine.pump_flow_m3_s",
                    ov(e.pump_flow_m3_s, if kind_changed { 10e-6 } else { v.pump_flow_m3_s }),
                )?,
                power_w: non_negative(
                    "engine.pump_power_w",
                    ov(e.pump_power_w, if kind_changed { 10.0 } else { v.pump_power_w }),
                )?,
                efficiency: in_range(
                    "engine.pump_efficiency",
                    e.pump_efficiency,
                    f64::MIN_POSITIVE,
                    1.0,
                    "a finite value > 0 and <= 1",
                )?,
                r_b1_m: finite("engine.ballast_r1_m", ov(e.ballast_r1_m, v.ballast_r1_m))?,
                r_b3_m: finite("engine.ballast_r3_m", ov(e.ballast_r3_m, v.ballast_r3_m))?,
                tau_s: tau,
                rho_ref_kg_m3: rho0,
            })
        }
    };
    let (lo, hi) = engine.limits();
    if lo >= hi {
        return Err(ConfigError::OutOfRange {
            name: "engine.state_max",
            value: hi,
            allowed: format!("greater than engine.state_min = {lo}"),
        });
    }

    // Current
    let c = &cfg.current;
    let current = match c.kind {
        CurrentKind::None => Current::None,
        CurrentKind::Uniform => Current::Uniform {
            cx_m_s: in_range("current.uniform_x_m_s", c.uniform_x_m_s, -5.0, 5.0, "-5..=5 m/s")?,
            cz_m_s: in_range("current.uniform_z_m_s", c.uniform_z_m_s, -1.0, 1.0, "-1..=1 m/s")?,
        },
        CurrentKind::Profile => {
            let n = c.profile_count;
            if !(1..=PROFILE_MAX).contains(&n) {
                return Err(ConfigError::OutOfRange {
                    name: "current.profile_count",
                    value: n as f64,
                    allowed: format!("1..={PROFILE_MAX}"),
                });
            }
            for i in 0..n {
                in_range(
                    "current.profile_depth_m",
                    c.profile_depth_m[i],
                    0.0,
                    11000.0,
                    "0..=11000 m, strictly increasing",
                )?;
                if i > 0 && c.profile_depth_m[i] <= c.profile_depth_m[i - 1] {
                    return Err(ConfigError::OutOfRange {
                        name: "current.profile_depth_m",
                        value: c.profile_depth_m[i],
                        allowed: format!("strictly increasing (row {i} must exceed {})", c.profile_depth_m[i - 1]),
                    });
                }
                in_range("current.profile_cx_m_s", c.profile_cx_m_s[i], -5.0, 5.0, "-5..=5 m/s")?;
                in_range("current.profile_cz_m_s", c.profile_cz_m_s[i], -1.0, 1.0, "-1..=1 m/s")?;
            }
            Current::Profile { n, depth_m: c.profile_depth_m, cx_m_s: c.profile_cx_m_s, cz_m_s: c.profile_cz_m_s }
        }
    };

    let plant = Plant {
        g_m_s2: g,
        m_h_kg: v.hull_mass_kg,
        m_mm_kg: v.movable_mass_kg,
        trim_mass: PointMass { mass_kg: v.trim_mass_kg, r1_m: v.trim_mass_r1_m, r3_m: v.trim_mass_r3_m },
        m_f1_kg: v.added_mass_x1_kg,
        m_f3_kg: v.added_mass_x3_kg,
        j2_kg_m2: v.inertia_kg_m2,
        r_p3_m: v.r_p3_m,
        hydro: v.hydro,
        hull,
        water,
        engine,
        shifter: Shifter {
            travel_m: v.shifter_travel_m,
            speed_m_s: v.shifter_speed_m_s,
            tau_s: v.shifter_tau_s,
            power_w: v.shifter_power_w,
        },
        current,
        dynamics: cfg.dynamics,
    };
    Ok((plant, v))
}

fn leg_range_per_energy(l: Leg) -> f64 {
    range_per_energy_m_j(l.range_m, l.energy_j)
}

/// One deployment's range per energy: CGSM (and an HGSM without turns) its last cycle; HGSM a
/// descent leg, `deployment_yoyos` yo-yos and a surfacing leg, each its last completed one (0
/// until each kind has been flown; with no yo-yos in the deployment, no yo-yo is needed).
fn deployment_range_per_energy(ap: &Autopilot, aps: &AutopilotState) -> f64 {
    let n = |k: CycleKind| aps.kind_counts[k.code() as usize];
    if n(CycleKind::Descent) == 0 || n(CycleKind::Surfacing) == 0 {
        return if n(CycleKind::SurfaceToSurface) > 0 {
            leg_range_per_energy(aps.leg(CycleKind::SurfaceToSurface))
        } else {
            0.0
        };
    }
    let k = ap.deployment_yoyos as f64;
    if k > 0.0 && n(CycleKind::Yoyo) == 0 {
        return 0.0;
    }
    let (d, y, s) = (aps.leg(CycleKind::Descent), aps.leg(CycleKind::Yoyo), aps.leg(CycleKind::Surfacing));
    range_per_energy_m_j(d.range_m + k * y.range_m + s.range_m, d.energy_j + k * y.energy_j + s.energy_j)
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
fn resolve_pitch_loop(
    cfg: &Config,
    plant: &Plant,
    t_dive: &Trim,
    t_climb: &Trim,
    first: &Trim,
) -> Result<Design, ConfigError> {
    let a = &cfg.autopilot;
    let trims = [*t_dive, *t_climb];
    let given = PidGains {
        kp_m_rad: finite("autopilot.kp_m_rad", a.kp_m_rad)?,
        ki_m_rad_s: finite("autopilot.ki_m_rad_s", a.ki_m_rad_s)?,
        kd_m_s_rad: finite("autopilot.kd_m_s_rad", a.kd_m_s_rad)?,
    };
    let flies_pid = matches!(a.mode, AutopilotMode::Cgsm | AutopilotMode::Hgsm);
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
    let step_for = |d: &Design| cfg.solver.step_s.min(RK4_STABLE_STEP_TIMES_RATE / d.poles.max_abs_1_s);
    let mut first_failure = None;
    for d in &candidates {
        match pitch_control::flight_check(plant, t_dive, t_climb, d, step_for(d)) {
            Ok(()) => return Ok(*d),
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
            name: "autopilot.kp_m_rad",
            value: g.kp_m_rad,
            allowed: format!(
                "gains that fly {name} ({gains_text}: the closed loop fails, {why}); the designed gains \
                 (autopilot.gains = 0) do, or {escape}"
            ),
        },
    })
}

impl Glider {
    /// Validate `cfg` and build the instance, initialised as `cfg.init` says.
    pub fn new(cfg: &Config) -> Result<Glider, ConfigError> {
        let (plant, v) = build_plant(cfg)?;
        let a = &cfg.autopilot;
        let en = &cfg.energy;
        let dive_depth =
            in_range("autopilot.dive_depth_m", ov(a.dive_depth_m, v.dive_depth_m), 1.0, 11000.0, "1..=11000 m")?;
        let pump_above = ov(a.pump_start_above_m, v.pump_start_above_m);
        in_range(
            "autopilot.pump_start_above_m",
            pump_above,
            0.0,
            dive_depth,
            &format!("0..={dive_depth} m (the dive depth)"),
        )?;
        let surface = ov(a.surface_depth_m, v.surface_depth_m);
        in_range(
            "autopilot.surface_depth_m",
            surface,
            0.0,
            dive_depth - pump_above,
            &format!("0..={} m (above the pump start depth)", dive_depth - pump_above),
        )?;
        let dive_pitch = ov(a.dive_pitch_rad, -v.pitch_rad);
        let climb_pitch = ov(a.climb_pitch_rad, v.pitch_rad);
        in_range("autopilot.dive_pitch_rad", dive_pitch, -1.5, -1e-3, "-1.5..=-0.001 rad (a dive pitches nose down)")?;
        in_range("autopilot.climb_pitch_rad", climb_pitch, 1e-3, 1.5, "0.001..=1.5 rad (a climb pitches nose up)")?;
        for (name, p) in [("autopilot.dive_pitch_rad", dive_pitch), ("autopilot.climb_pitch_rad", climb_pitch)] {
            if let Err(e) = trim::glide_for_pitch(&plant.hydro, p) {
                return Err(ConfigError::Unattainable { name, value: p, reason: e.to_string() });
            }
        }
        let hgsm = a.mode == AutopilotMode::Hgsm;
        if hgsm {
            in_range(
                "autopilot.hgsm_top_depth_m",
                a.hgsm_top_depth_m,
                surface,
                dive_depth - pump_above,
                &format!("{surface}..={} m (between surface and pump start)", dive_depth - pump_above),
            )?;
            in_range(
                "autopilot.hgsm_turn_margin_m",
                a.hgsm_turn_margin_m,
                0.0,
                dive_depth - pump_above - a.hgsm_top_depth_m,
                "0.. (top + margin above the pump start depth)",
            )?;
        }
        positive("autopilot.stall_speed_m_s", a.stall_speed_m_s)?;
        positive("autopilot.stall_time_s", a.stall_time_s)?;
        in_range("energy.sensor_power_w", en.sensor_power_w, 0.0, 1000.0, "0..=1000 W")?;
        non_negative("energy.communication_energy_j", en.communication_energy_j)?;
        positive("energy.communication_time_s", en.communication_time_s)?;
        non_negative("energy.attitude_energy_per_cycle_j", en.attitude_energy_per_cycle_j)?;
        in_range("solver.step_s", cfg.solver.step_s, 1e-4, 100.0, "1e-4..=100 s")?;
        let max_start = if matches!(a.mode, AutopilotMode::Cgsm | AutopilotMode::Hgsm) { dive_depth } else { 11000.0 };
        in_range("init.start_depth_m", cfg.init.start_depth_m, 0.0, max_start, &format!("0..={max_start} m"))?;
        finite("init.start_x_m", cfg.init.start_x_m)?;
        in_range("init.pitch_offset_rad", cfg.init.pitch_offset_rad, -0.5, 0.5, "-0.5..=0.5 rad")?;
        let flight_envelope = resolve_envelope(&cfg.envelope, a.mode, dive_depth)?;

        // Ballast targets relative to neutral (surface; HGSM: top depth)
        let ref_depth = if hgsm { a.hgsm_top_depth_m } else { 0.0 };
        let neutral_ref = plant.neutral_engine_state(ref_depth);
        let neutral_surface = plant.neutral_engine_state(0.0);
        let hs = plant.engine.heavier_sign();
        let dive_amount = positive("engine.dive_ballast", ov(cfg.engine.dive_ballast, v.dive_ballast))?;
        let climb_amount = positive("engine.climb_ballast", ov(cfg.engine.climb_ballast, v.climb_ballast))?;
        let (lo, hi) = plant.engine.limits();
        let dive_target = neutral_ref + hs * dive_amount;
        let climb_target = neutral_ref - hs * climb_amount;
        let room = |t: f64| if hs > 0.0 { hi - neutral_ref } else { neutral_ref - lo } + 0.0 * t;
        if dive_target < lo - 1e-12 || dive_target > hi + 1e-12 {
            return Err(ConfigError::OutOfRange {
                name: "engine.dive_ballast",
                value: dive_amount,
                allowed: format!(
                    "0..={:.6e} (engine limits {lo:.6e}..{hi:.6e} around neutral {neutral_ref:.6e})",
                    room(0.0)
                ),
            });
        }
        let climb_room = if hs > 0.0 { neutral_ref - lo } else { hi - neutral_ref };
        if climb_target < lo - 1e-12 || climb_target > hi + 1e-12 {
            return Err(ConfigError::OutOfRange {
                name: "engine.climb_ballast",
                value: climb_amount,
                allowed: format!(
                    "0..={climb_room:.6e} (engine limits {lo:.6e}..{hi:.6e} around neutral {neutral_ref:.6e})"
                ),
            });
        }

        // HGSM: the climb that surfaces, referenced to neutral at the surface
        // (a negative amount leaves the glider heavy at the surface: that climb stalls short of
        // it, as a climb to the yo-yo target does when the yo-yo ballast is small)
        let surfacing_amount = finite("engine.surfacing_ballast", ov(cfg.engine.surfacing_ballast, climb_amount))?;
        let surfacing_target = neutral_surface - hs * surfacing_amount;
        if hgsm && (surfacing_target < lo - 1e-12 || surfacing_target > hi + 1e-12) {
            let (a, b) = if hs > 0.0 {
                (neutral_surface - hi, neutral_surface - lo)
            } else {
                (lo - neutral_surface, hi - neutral_surface)
            };
            return Err(ConfigError::OutOfRange {
                name: "engine.surfacing_ballast",
                value: surfacing_amount,
                allowed: format!(
                    "{a:.6e}..={b:.6e} (engine limits {lo:.6e}..{hi:.6e} around surface neutral {neutral_surface:.6e})"
                ),
            });
        }

        // Trims: feed-forward of dive and climb, the first glide
        let start_z = cfg.init.start_depth_m;
        let trim_at = |name: &'static str, pitch: f64, target: f64, z: f64| {
            trim::trim_for_pitch(&plant, pitch, target, z).map_err(|e| ConfigError::Unattainable {
                name,
                value: if name.contains("ballast") {
                    if pitch < 0.0 {
                        dive_amount
                    } else {
                        climb_amount
                    }
                } else {
                    pitch
                },
                reason: e.to_string(),
            })
        };
        let t_dive = trim_at("engine.dive_ballast", dive_pitch, dive_target, ref_depth)?;
        let t_climb = trim_at("engine.climb_ballast", climb_pitch, climb_target, ref_depth)?;
        let ff_surfacing_climb = if hgsm {
            trim::trim_for_pitch(&plant, climb_pitch, surfacing_target, ref_depth)
                .map_err(|e| ConfigError::Unattainable {
                    name: "engine.surfacing_ballast",
                    value: surfacing_amount,
                    reason: e.to_string(),
                })?
                .r_p1_m
        } else {
            t_climb.r_p1_m
        };
        let steady_climb = a.mode == AutopilotMode::SteadyGlide && a.steady_glide_climb;
        let first = if steady_climb {
            trim_at("engine.climb_ballast", climb_pitch, climb_target, start_z)?
        } else {
            trim_at("engine.dive_ballast", dive_pitch, dive_target, start_z)?
        };
        let pitch_loop = resolve_pitch_loop(cfg, &plant, &t_dive, &t_climb, &first)?;
        // Explicit RK4 is stable for step·|λ| ≲ 2.78: the substep is at most 1.5 over the
        // fastest mode of the trims, the pitch loop and the actuator laws (rate ≈ err/tau near
        // the target); `solver.step_s` is the largest substep the host allows.
        let engine_tau = match plant.engine {
            Engine::OilBladder(o) => o.tau_s,
            Engine::Piston(p) => p.tau_s,
            Engine::WaterPump(w) => w.tau_s,
        };
        let fastest = [
            t_dive.max_abs_eigenvalue,
            t_climb.max_abs_eigenvalue,
            first.max_abs_eigenvalue,
            pitch_loop.poles.max_abs_1_s,
            1.0 / plant.shifter.tau_s,
            1.0 / engine_tau,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        let step_s = cfg.solver.step_s.min(RK4_STABLE_STEP_TIMES_RATE / fastest);
        for (t, name) in [(&t_dive, "autopilot.dive_pitch_rad"), (&t_climb, "autopilot.climb_pitch_rad")] {
            if t.r_p1_m.abs() > plant.shifter.travel_m {
                return Err(ConfigError::Unattainable {
                    name,
                    value: t.theta_rad,
                    reason: format!(
                        "the trim needs r_p1 = {:.4} m, beyond the shifter travel ±{} m",
                        t.r_p1_m, plant.shifter.travel_m
                    ),
                });
            }
        }

        let ap = Autopilot {
            mode: a.mode,
            dive_pitch_rad: dive_pitch,
            climb_pitch_rad: climb_pitch,
            pump_start_depth_m: dive_depth - pump_above,
            surface_depth_m: surface,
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
            neutral_engine: neutral_surface,
            dive_target,
            climb_target,
            surfacing_climb_target: surfacing_target,
            dive_amount,
            climb_amount,
            surfacing_climb_amount: surfacing_amount,
            ff_dive_m: t_dive.r_p1_m,
            ff_climb_m: t_climb.r_p1_m,
            ff_surfacing_climb_m: ff_surfacing_climb,
            steady_r_p1_m: first.r_p1_m,
            steady_engine: first.engine_state,
            hotel_power_w: en.sensor_power_w,
            communication_energy_j: en.communication_energy_j,
            communication_time_s: en.communication_time_s,
            booking: en.booking,
            oil_engine: matches!(plant.engine, Engine::OilBladder(_)),
            attitude: en.attitude,
            attitude_energy_per_cycle_j: en.attitude_energy_per_cycle_j,
            engine_tol: 1e-3 * dive_amount,
        };

        // Initial state
        let ini = &cfg.init;
        let mut s = State { x_m: ini.start_x_m, z_m: start_z, ..Default::default() };
        let at_surface = start_z <= surface;
        let phase = match a.mode {
            AutopilotMode::External => Phase::External,
            AutopilotMode::SteadyGlide => Phase::SteadyGlide,
            AutopilotMode::Cgsm | AutopilotMode::Hgsm => {
                if at_surface {
                    Phase::Communication
                } else {
                    Phase::Dive
                }
            }
        };
        if phase == Phase::Communication {
            s.theta_rad = first.theta_rad;
            s.r_p1_m = first.r_p1_m;
            s.engine = neutral_ref;
        } else if ini.on_trim {
            s.theta_rad = first.theta_rad + ini.pitch_offset_rad;
            s.v1_m_s = first.v1_m_s;
            s.v3_m_s = first.v3_m_s;
            s.r_p1_m = first.r_p1_m;
            s.engine = first.engine_state;
        } else {
            s.theta_rad = ini.pitch_offset_rad;
            s.engine = if phase == Phase::External { neutral_surface } else { first.engine_state };
        }
        let aps = AutopilotState { phase, cycle_start_x_m: s.x_m, ..Default::default() };
        // The tag of the resolved model (plant, autopilot, envelope, loop, substep, initial
        // state), not of the configuration's wording: an override equal to the preset's value
        // is the same model.
        let config_tag = fnv1a(
            format!("{plant:?}{ap:?}{flight_envelope:?}{pitch_loop:?}{step_s:?}{s:?}{first:?}{:?}", cfg.dynamics)
                .as_bytes(),
        );
        Ok(Glider {
            cfg: cfg.clone(),
            plant,
            ap,
            aps,
            state: s,
            time_s: 0.0,
            trim: first,
            pitch_loop,
            step_s,
            inputs: Inputs::default(),
            envelope: flight_envelope,
            config_tag,
        })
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
    /// The largest solver substep used, s (`solver.step_s`, or less where the fastest mode
    /// needs it).
    pub fn step_s(&self) -> f64 {
        self.step_s
    }
    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.aps.phase
    }
    /// The resolved flight envelope.
    pub fn envelope(&self) -> &Envelope {
        &self.envelope
    }

    /// Advance time by exactly `dt_s` in `n = ceil(dt / step_s)` equal RK4 substeps.
    ///
    /// Every substep's result is checked against the flight envelope (after the non-finite
    /// check, before the autopilot acts on it). Leaving it returns [`SimError::Envelope`] and
    /// keeps the breaching substep's state and time (so [`Glider::outputs`] shows the breach);
    /// the run cannot go on from there in any meaningful way.
    pub fn step(&mut self, dt_s: f64, inputs: &Inputs) -> Result<StepReport, SimError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(SimError::BadStep { dt_s });
        }
        self.inputs = *inputs;
        let n = crate::solver::substeps(dt_s, self.step_s);
        let h = dt_s / n as f64;
        let t0 = self.time_s;
        let mut report = StepReport::default();
        for i in 0..n {
            let cmd = self.ap.commands(&self.aps, &self.plant, &self.state, inputs);
            let old = self.state;
            let mut s = crate::solver::rk4_step(&self.plant, &old, &cmd, h);
            if !s.is_finite() {
                return Err(SimError::NonFinite {
                    time_s: self.time_s,
                    phase: self.aps.phase.code(),
                    what: format!("{s:?}"),
                });
            }
            let time = t0 + (i + 1) as f64 * h;
            if let Some(b) = self.envelope.check(&s) {
                let phase = self.aps.phase.code();
                self.state = s;
                self.time_s = time;
                return Err(SimError::Envelope {
                    quantity: b.quantity,
                    value: b.value,
                    limit: b.limit,
                    time_s: time,
                    phase,
                });
            }
            let c = self.plant.current.at(s.z_m, inputs.current_add_x_m_s, inputs.current_add_z_m_s);
            let (st, ct) = s.theta_rad.sin_cos();
            let z_dot = if cmd.hold { 0.0 } else { -s.v1_m_s * st + s.v3_m_s * ct + c.cz_m_s };
            report.cycles_completed += self.ap.update(&mut self.aps, &old, &mut s, z_dot, h, time);
            self.state = s;
            self.time_s = time;
        }
        self.time_s = t0 + dt_s;
        report.finished = self.aps.finished;
        report.stalled = self.aps.stalled;
        Ok(report)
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
            solver_step_s: self.step_s,
            stalled: aps.stalled,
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
        f.extend_from_slice(&[
            a.phase_time_s,
            a.cycle_start_x_m,
            a.cycle_start_time_s,
            a.cycle_start_energy_j,
            a.last_cycle_range_m,
            a.last_cycle_energy_j,
            a.last_cycle_time_s,
            a.stall_timer_s,
            a.vented,
            a.pumped,
            a.attitude_charged_j,
        ]);
        let i = &self.inputs;
        f.extend_from_slice(&[i.movable_mass_cmd_m, i.buoyancy_cmd, i.current_add_x_m_s, i.current_add_z_m_s]);
        for l in &a.legs {
            f.extend_from_slice(&[l.range_m, l.energy_j, l.time_s]);
        }
        debug_assert_eq!(f.len(), N_F64);
        for v in f {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for v in [
            a.phase.code(),
            a.cycle_count as i32,
            a.yoyo_count as i32,
            a.stalled as i32,
            a.finished as i32,
            a.last_kind.code(),
            a.surfacing_pending as i32,
        ]
        .into_iter()
        .chain(a.kind_counts.iter().map(|c| *c as i32))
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
        let phase = Phase::from_code(iv[0]).ok_or(StateError::BadMagic)?;
        let last_kind = CycleKind::from_code(iv[5]).ok_or(StateError::BadMagic)?;
        let mut kind_counts = [0u32; CYCLE_KINDS];
        for (k, c) in kind_counts.iter_mut().zip(&iv[7..]) {
            *k = *c as u32;
        }
        let mut legs = [Leg::default(); CYCLE_KINDS];
        for (k, l) in legs.iter_mut().enumerate() {
            let o = 1 + STATE_LEN + 15 + 3 * k;
            *l = Leg { range_m: f[o], energy_j: f[o + 1], time_s: f[o + 2] };
        }
        let mut sa = [0.0; STATE_LEN];
        sa.copy_from_slice(&f[1..1 + STATE_LEN]);
        let r = &f[1 + STATE_LEN..];
        self.time_s = f[0];
        self.state = State::from_array(&sa);
        self.aps = AutopilotState {
            phase,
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
            last_kind,
            kind_counts,
            legs,
            surfacing_pending: iv[6] != 0,
        };
        self.inputs = Inputs {
            movable_mass_cmd_m: r[11],
            buoyancy_cmd: r[12],
            current_add_x_m_s: r[13],
            current_add_z_m_s: r[14],
        };
        Ok(())
    }
}
