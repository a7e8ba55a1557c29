//! The configuration of a run, by subsystem: each file holds its subsystem's part of
//! [`Config`], validates it and builds that part of the plant; the checks that need two or more
//! subsystems together are all in [`cross::check`].
//!
//! | file | validates and builds |
//! |---|---|
//! | [`vehicle`] | preset, wing case, the vehicle constants and hydrodynamic coefficients → [`Vehicle`] |
//! | [`lateral`] | the lateral-directional constants, roll actuator and rudder → [`Lateral`](crate::vehicles::lateral::Lateral) |
//! | [`hull`] | seed-003 hull shape (its `K_D0` factor), compression model → [`Hull`] |
//! | [`water`] | constant, SCS fit or TEOS-10 table → [`Water`] |
//! | [`engine`] | engine kind and constants → [`Engine`]; the ballast amounts |
//! | [`current`] | uniform or profile current → [`Current`] |
//! | [`autopilot`] | mission depths and pitches, HGSM, stall → [`Mission`]; the pitch loop; [`Autopilot`] |
//! | [`energy`] | hotel load, communication, attitude charge |
//! | [`init`] | start position, release offset; the initial state |
//! | [`envelope`] | flight-envelope limits → [`Envelope`] |
//! | [`solver`] | the integrator, its tolerance and step bounds; RK4's substep the fastest mode allows |
//! | [`cross`] | everything across subsystems: piston tank, start depth, attainable pitches, ballast within the engine, trims, shifter travel |
//!
//! Every error names the configuration path of the value (`vehicle.overrides.hull_mass_kg`,
//! `engine.tau_s`); the FMI layer adds the FMI parameter it maps to.
//!
//! [`Hull`]: crate::physics::hull::Hull
//! [`Water`]: crate::physics::seawater::Water
//! [`Engine`]: crate::physics::buoyancy_engine::Engine
//! [`Current`]: crate::physics::currents::Current
//! [`Autopilot`]: crate::autopilot::Autopilot
//! [`Envelope`]: crate::envelope::Envelope

pub mod autopilot;
pub(crate) mod checks;
pub mod cross;
pub mod current;
pub mod energy;
pub mod engine;
pub mod envelope;
pub mod hull;
pub mod init;
pub mod lateral;
pub mod solver;
pub mod vehicle;
pub mod water;

use thiserror::Error;

pub use autopilot::{AutopilotConfig, AutopilotMode, GainSource, Mission, DESIGN_CANDIDATES};
pub use current::{CurrentConfig, CurrentKind};
pub use energy::{AttitudeEnergy, EnergyBooking, EnergyConfig};
pub use engine::{EngineConfig, EngineKind, DEFAULT_PUMP_EFFICIENCY};
pub use envelope::EnvelopeConfig;
pub use hull::{CompressionKind, HullConfig};
pub use init::InitConfig;
pub use solver::{
    SolverConfig, SolverKind, DEFAULT_MAX_STEP_S, DEFAULT_MIN_STEP_S, DEFAULT_STEP_S, DEFAULT_TOLERANCE,
    RK4_STABLE_STEP_TIMES_RATE,
};
pub use vehicle::{VehicleConfig, VehicleOverrides};
pub use water::{WaterConfig, WaterKind};

use crate::physics::buoyancy_engine::PointMass;
pub use crate::physics::dynamics::DynamicsKind;
use crate::physics::dynamics::Plant;
use crate::physics::hull::Hull;
use crate::physics::seawater::Water;
use crate::physics::shifter::Shifter;
pub use crate::vehicles::Preset;
use crate::vehicles::Vehicle;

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
    /// The waypoint route (none by default: the mission flies its heading).
    pub nav: crate::navigation::NavConfig,
    /// The route as text (`nav.waypoints`), in place of the indexed waypoints of `nav`.
    pub route_text: crate::route_text::RouteText,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            vehicle: VehicleConfig {
                preset: Preset::PetrelL,
                wing_case: 1,
                overrides: VehicleOverrides::default(),
                lateral: Default::default(),
            },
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
            nav: Default::default(),
            route_text: Default::default(),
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

/// Build the plant: each subsystem validates and builds its part, in this order (the first
/// error found is returned); the checks across subsystems follow in [`cross::check`].
pub fn build_plant(cfg: &Config) -> Result<(Plant, Vehicle), ConfigError> {
    let (v, hull, water) = vehicle_hull_water(cfg)?;
    let engine = engine::build(&cfg.engine, &v, &engine::Surface::of(&v, &hull, &water))?;
    let current = current::build(&cfg.current)?;
    let lat = lateral::resolve(crate::vehicles::lateral::of(cfg.vehicle.preset, &v), &cfg.vehicle.lateral)?;
    let plant = Plant {
        g_m_s2: v.g_m_s2,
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
        lateral: lat.coeffs,
        roll: lat.roll,
        rudder: lat.rudder,
    };
    Ok((plant, v))
}

/// The vehicle (hull shape applied to its drag), its hull and the water it floats in: what the
/// engine is sized against.
fn vehicle_hull_water(cfg: &Config) -> Result<(Vehicle, Hull, Water), ConfigError> {
    let mut v = vehicle::resolve(&cfg.vehicle)?;
    v.hydro.k_d0 *= hull::shape_drag_factor(&cfg.hull)?;
    let hull = hull::build(&cfg.hull, &v)?;
    let dive_depth_m = cfg.autopilot.dive_depth_m.unwrap_or(v.dive_depth_m);
    let water = water::build(&cfg.water, v.g_m_s2, dive_depth_m)?;
    Ok((v, hull, water))
}

/// The vehicle at the surface as the plant is built with it; None while the vehicle, hull or
/// water configuration is invalid.
pub fn surface(cfg: &Config) -> Option<engine::Surface> {
    vehicle_hull_water(cfg).ok().map(|(v, hull, water)| engine::Surface::of(&v, &hull, &water))
}
