//! Buoyancy engine (docs/physics.md §7): the kind, the mission's ballast amounts and every
//! engine constant, validated here. A constant the host does not set is the one the vehicle
//! carries for the engine in use: its own engine's, or for an engine of another kind the fitted
//! engine of [`crate::vehicles`] (docs/physics.md §7, "An engine of another kind").
//!
//! [`resolve`] is the one merge of the host's values with those defaults: the plant is built
//! from it and the FMI getters read it, so a host reads the value the plant uses.

use super::checks::{finite, in_range, non_negative, positive};
use super::ConfigError;
use crate::physics::buoyancy_engine::{Engine, OilBladder, Piston, WaterPump};
use crate::physics::hull::Hull;
use crate::physics::seawater::Water;
use crate::vehicles::{EngineType, StateLimits, Vehicle};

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

/// Half-width of the oil bladder fitted to a vehicle built without one, around its neutral oil
/// volume, m³ (designer, docs/physics.md §7).
pub const FITTED_BLADDER_HALF_RANGE_M3: f64 = 1.5e-3;
/// Smallest tank of the water pump fitted to a vehicle built without one, kg (designer,
/// docs/physics.md §7); otherwise twice the neutral ballast.
pub const FITTED_TANK_MIN_KG: f64 = 0.1;

/// The vehicle at the surface in the water it floats in: what the piston tank's water at
/// neutral and a fitted engine's limits follow from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Surface density of the water model, kg/m³.
    pub rho0_kg_m3: f64,
    /// Hull volume at the surface, m³.
    pub v_hull0_m3: f64,
    /// Hull, movable and trim mass, kg (the engine's own masses not included).
    pub m_fixed_kg: f64,
}

impl Surface {
    pub fn of(v: &Vehicle, hull: &Hull, water: &Water) -> Surface {
        Surface {
            rho0_kg_m3: water.surface_density_kg_m3(),
            v_hull0_m3: hull.volume_m3(0.0, 0.0, water.temperature_c(0.0)),
            m_fixed_kg: v.hull_mass_kg + v.movable_mass_kg + v.trim_mass_kg,
        }
    }
    /// Oil volume in the bladder at neutral, m³ (docs/physics.md §2).
    pub fn neutral_oil_m3(&self) -> f64 {
        self.m_fixed_kg / self.rho0_kg_m3 - self.v_hull0_m3
    }
    /// Ballast water at neutral, kg (docs/physics.md §2).
    pub fn neutral_water_kg(&self) -> f64 {
        self.rho0_kg_m3 * self.v_hull0_m3 - self.m_fixed_kg
    }
    /// Water in the piston tank at `d_p1 = 0` that makes it neutral with a piston of `m_p_kg`;
    /// negative when the hull is too small for the vehicle's mass (refused by
    /// [`super::cross::check`]).
    pub fn piston_tank_water_kg(&self, m_p_kg: f64) -> f64 {
        self.rho0_kg_m3 * self.v_hull0_m3 - (self.m_fixed_kg + m_p_kg)
    }
}

/// The state limits of an engine of `kind` fitted to a vehicle built without one (docs/physics.md
/// §7): an oil bladder `min(0, V_n − 1.5 L) ..= V_n + 1.5 L` around the neutral oil volume, a
/// water tank `0 ..= max(2 m_b,n, 0.1 kg)`; a piston tank's stroke needs no neutral (NaN).
pub fn fitted_limits(kind: EngineType, s: &Surface) -> (f64, f64) {
    match kind {
        EngineType::OilBladder => {
            let neutral = s.neutral_oil_m3();
            (0.0_f64.min(neutral - FITTED_BLADDER_HALF_RANGE_M3), neutral + FITTED_BLADDER_HALF_RANGE_M3)
        }
        EngineType::WaterPump => (0.0, (2.0 * s.neutral_water_kg()).max(FITTED_TANK_MIN_KG)),
        EngineType::Piston => (f64::NAN, f64::NAN),
    }
}

/// The engine kind in use: `engine.kind`, or the preset's.
pub fn kind(e: &EngineConfig, v: &Vehicle) -> EngineType {
    match e.kind {
        EngineKind::Preset => v.engine,
        EngineKind::OilBladder => EngineType::OilBladder,
        EngineKind::Piston => EngineType::Piston,
        EngineKind::WaterPump => EngineType::WaterPump,
    }
}

/// Every engine constant as the plant takes it, before validation: the host's value where set,
/// else the vehicle's for the engine in use. `state_min`/`state_max` are those of the engine in
/// use (the piston's `state_min` is `-state_max` until set); `pump_power_w` is the piston's
/// motor power on a piston and the water pump's `P_0` otherwise; the other constants of an
/// engine not in use read the vehicle's value for that engine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineValues {
    pub kind: EngineType,
    pub state_min: f64,
    pub state_max: f64,
    pub valve_flow_m3_s: f64,
    pub valve_power_w: f64,
    pub pump_flow_m3_s: f64,
    pub pump_power_w: f64,
    pub piston_speed_m_s: f64,
    pub piston_mass_per_stroke_kg_m: f64,
    pub piston_mass_kg: f64,
    pub piston_r1_m: f64,
    pub piston_efficiency: f64,
    pub pump_efficiency: f64,
    pub ballast_r1_m: f64,
    pub ballast_r3_m: f64,
    pub tau_s: f64,
}

/// Merge the host's engine values with the vehicle's (module docs). `surface` is asked for only
/// where a fitted engine's limits follow the vehicle's neutral (NaN limits when it gives none).
pub fn resolve(e: &EngineConfig, v: &Vehicle, surface: impl FnOnce() -> Option<Surface>) -> EngineValues {
    let kind = kind(e, v);
    let specs = &v.engines;
    let fixed = |l: StateLimits| match l {
        StateLimits::Fixed { min, max } => Some((min, max)),
        StateLimits::FromNeutral => None,
    };
    let own = match kind {
        EngineType::OilBladder => fixed(specs.oil_bladder.limits_m3),
        EngineType::Piston => Some((-specs.piston.stroke_m, specs.piston.stroke_m)),
        EngineType::WaterPump => fixed(specs.water_pump.limits_kg),
    };
    let (min, max) = own.unwrap_or_else(|| {
        if e.state_min.is_some() && e.state_max.is_some() {
            (f64::NAN, f64::NAN)
        } else {
            surface().map_or((f64::NAN, f64::NAN), |s| fitted_limits(kind, &s))
        }
    });
    let state_max = e.state_max.unwrap_or(max);
    let state_min = match kind {
        // the stroke is symmetric
        EngineType::Piston => e.state_min.unwrap_or(-state_max),
        _ => e.state_min.unwrap_or(min),
    };
    let pump_power_default = match kind {
        EngineType::Piston => specs.piston.motor_power_w,
        _ => specs.water_pump.power_w,
    };
    EngineValues {
        kind,
        state_min,
        state_max,
        valve_flow_m3_s: e.valve_flow_m3_s.unwrap_or(specs.oil_bladder.valve_flow_m3_s),
        valve_power_w: e.valve_power_w.unwrap_or(specs.oil_bladder.valve_power_w),
        pump_flow_m3_s: e.pump_flow_m3_s.unwrap_or(specs.water_pump.flow_m3_s),
        pump_power_w: e.pump_power_w.unwrap_or(pump_power_default),
        piston_speed_m_s: e.piston_speed_m_s.unwrap_or(specs.piston.speed_m_s),
        piston_mass_per_stroke_kg_m: e.piston_mass_per_stroke_kg_m.unwrap_or(specs.piston.mass_per_stroke_kg_m),
        piston_mass_kg: e.piston_mass_kg.unwrap_or(specs.piston.mass_kg),
        piston_r1_m: e.piston_r1_m.unwrap_or(specs.piston.r1_m),
        piston_efficiency: e.piston_efficiency.unwrap_or(specs.piston.efficiency),
        pump_efficiency: e.pump_efficiency,
        ballast_r1_m: e.ballast_r1_m.unwrap_or(v.ballast_r1_m),
        ballast_r3_m: e.ballast_r3_m.unwrap_or(v.ballast_r3_m),
        tau_s: e.tau_s.unwrap_or(v.engine_tau_s),
    }
}

/// [`resolve`] for a whole configuration, whether valid or not: the preset's vehicle (wing case 1
/// where the wing case is invalid: the engines do not depend on it), the surface of
/// [`super::surface`] for a fitted engine's limits.
pub fn values(cfg: &super::Config) -> EngineValues {
    let vc = &cfg.vehicle;
    let v = Vehicle::preset(vc.preset, vc.wing_case)
        .or_else(|| Vehicle::preset(vc.preset, 1))
        .expect("every preset resolves with wing case 1");
    resolve(&cfg.engine, &v, || super::surface(cfg))
}

/// The buoyancy engine of vehicle `v` at the surface `surface`, every constant checked.
pub fn build(e: &EngineConfig, v: &Vehicle, surface: &Surface) -> Result<Engine, ConfigError> {
    let x = resolve(e, v, || Some(*surface));
    let rho0 = surface.rho0_kg_m3;
    let tau = positive("engine.tau", x.tau_s)?;
    let engine = match x.kind {
        EngineType::OilBladder => Engine::OilBladder(OilBladder {
            min_m3: finite("engine.state_min", x.state_min)?,
            max_m3: finite("engine.state_max", x.state_max)?,
            valve_flow_m3_s: positive("engine.valve_flow", x.valve_flow_m3_s)?,
            valve_power_w: non_negative("engine.valve_power", x.valve_power_w)?,
            tau_s: tau,
            fit_rho_kg_m3: rho0,
        }),
        EngineType::Piston => {
            let mps = positive("engine.piston_mass_per_stroke", x.piston_mass_per_stroke_kg_m)?;
            let m_p = non_negative("engine.piston_mass", x.piston_mass_kg)?;
            let stroke_max = finite("engine.state_max", x.state_max)?;
            let stroke_min = finite("engine.state_min", x.state_min)?;
            if (stroke_min + stroke_max).abs() > 1e-12 {
                return Err(ConfigError::Invalid {
                    name: "engine.state_min",
                    reason: format!("the piston stroke is symmetric: state_min must be -state_max = {}", -stroke_max),
                });
            }
            Engine::Piston(Piston {
                mass_per_stroke_kg_m: mps,
                stroke_m: positive("engine.state_max", stroke_max)?,
                m_bi_kg: surface.piston_tank_water_kg(m_p),
                r_bi1_m: finite("engine.ballast_r1", x.ballast_r1_m)?,
                r_b3_m: finite("engine.ballast_r3", x.ballast_r3_m)?,
                m_p_kg: m_p,
                r_pi1_m: finite("engine.piston_r1", x.piston_r1_m)?,
                r_pi3_m: 0.0,
                speed_m_s: positive("engine.piston_speed", x.piston_speed_m_s)?,
                motor_power_w: non_negative("engine.pump_power", x.pump_power_w)?,
                efficiency: in_range("engine.piston_efficiency", x.piston_efficiency, 0.01, 1.0, "0.01..=1")?,
                tau_s: tau,
                rho_ref_kg_m3: rho0,
            })
        }
        EngineType::WaterPump => Engine::WaterPump(WaterPump {
            min_kg: finite("engine.state_min", x.state_min)?,
            max_kg: finite("engine.state_max", x.state_max)?,
            flow_m3_s: positive("engine.pump_flow", x.pump_flow_m3_s)?,
            power_w: non_negative("engine.pump_power", x.pump_power_w)?,
            efficiency: in_range(
                "engine.pump_efficiency",
                x.pump_efficiency,
                f64::MIN_POSITIVE,
                1.0,
                "a finite value > 0 and <= 1",
            )?,
            r_b1_m: finite("engine.ballast_r1", x.ballast_r1_m)?,
            r_b3_m: finite("engine.ballast_r3", x.ballast_r3_m)?,
            tau_s: tau,
            rho_ref_kg_m3: rho0,
        }),
    };
    let (lo, hi) = engine.limits();
    if lo >= hi {
        return Err(ConfigError::OutOfRange {
            name: "engine.state_max",
            value: hi,
            allowed: format!("greater than engine.state_min = {lo}"),
        });
    }
    Ok(engine)
}

/// The mission's ballast amounts from neutral in the engine unit: the dive makes the vehicle
/// heavier by `dive`, the climb lighter by `climb` (both > 0), the HGSM's surfacing climb lighter
/// than surface neutral by `surfacing` (finite; `climb` until set). Whether they fit the engine
/// around neutral is a check across subsystems ([`super::cross::check`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Amounts {
    pub dive: f64,
    pub climb: f64,
    pub surfacing: f64,
}

/// The host's ballast amounts, else the preset's.
pub fn amounts(e: &EngineConfig, v: &Vehicle) -> Result<Amounts, ConfigError> {
    let dive = positive("engine.dive_ballast", e.dive_ballast.unwrap_or(v.dive_ballast))?;
    let climb = positive("engine.climb_ballast", e.climb_ballast.unwrap_or(v.climb_ballast))?;
    let surfacing = finite("engine.surfacing_ballast", e.surfacing_ballast.unwrap_or(climb))?;
    Ok(Amounts { dive, climb, surfacing })
}
