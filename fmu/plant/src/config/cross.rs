//! The checks that span subsystems, all in [`check`]: each subsystem has validated its own
//! values (and the plant is built from them); what is left needs two or more of them together.
//! The errors name the FMI-facing configuration path of the value the host would change.

use super::engine::Amounts;
use super::{AutopilotMode, Config, ConfigError, Mission};
use crate::physics::buoyancy_engine::Engine;
use crate::physics::dynamics::Plant;
use crate::physics::trim::{self, Trim};

/// The operating points of the mission on the plant: neutral, the ballast targets and the trims.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operating {
    /// Depth the yo-yo ballast is referenced to (0; HGSM: its top depth), m.
    pub ref_depth_m: f64,
    /// Neutral engine state at that depth and at the surface.
    pub neutral_ref: f64,
    pub neutral_surface: f64,
    /// Ballast amounts from neutral and the engine targets they give.
    pub dive_amount: f64,
    pub climb_amount: f64,
    pub surfacing_amount: f64,
    pub dive_target: f64,
    pub climb_target: f64,
    pub surfacing_target: f64,
    /// Trims of the dive and the climb at the reference depth (the pitch loop's feed-forward),
    /// the HGSM surfacing climb's movable-mass position, and the first glide's trim at the
    /// start depth.
    pub t_dive: Trim,
    pub t_climb: Trim,
    pub ff_surfacing_climb_m: f64,
    pub first: Trim,
}

/// Every check across subsystems, in this order:
///
/// 1. the piston tank's water at neutral (vehicle mass, hull volume, water density) is not
///    negative (`vehicle.overrides.hull_volume_m3`);
/// 2. a CGSM/HGSM mission starts above its dive depth, any other within 11 000 m
///    (`init.start_depth_m`);
/// 3. the pitch setpoints are attainable steady glides of the hydrodynamics (docs/physics.md §6;
///    `autopilot.dive_pitch_rad`, `autopilot.climb_pitch_rad`);
/// 4. the ballast targets fit the engine's limits around neutral at the reference depth
///    (`engine.dive_ballast`, `engine.climb_ballast`) and, in the HGSM, the surfacing climb's
///    around neutral at the surface (`engine.surfacing_ballast`);
/// 5. the dive and climb (the HGSM surfacing climb, the first glide) have steady glides at their
///    targets (net mass of the glide's sign, docs/physics.md §6);
/// 6. those trims' movable-mass positions lie within the shifter's travel (the pitch setpoint
///    names the trim).
pub fn check(cfg: &Config, plant: &Plant, m: &Mission, amounts: &Amounts) -> Result<Operating, ConfigError> {
    let a = &cfg.autopilot;
    // 1. the piston tank
    if let Engine::Piston(p) = plant.engine {
        if p.m_bi_kg < 0.0 {
            return Err(ConfigError::Unattainable {
                name: "vehicle.hull_volume",
                value: plant.hull.v0_m3,
                reason: format!(
                    "the piston tank needs {:.4} kg of water at neutral (hull volume too small for the vehicle mass)",
                    p.m_bi_kg
                ),
            });
        }
    }

    // 2. the start depth
    let flies_mission = a.mode.flies_mission();
    let max_start = if flies_mission { m.dive_depth_m } else { 11000.0 };
    let start_z =
        super::checks::in_range("init.depth", cfg.init.start_depth_m, 0.0, max_start, &format!("0..={max_start} m"))?;

    // 3. attainable pitch setpoints
    for (name, p) in [("autopilot.dive_pitch", m.dive_pitch_rad), ("autopilot.climb_pitch", m.climb_pitch_rad)] {
        if let Err(e) = trim::glide_for_pitch(&plant.hydro, p) {
            return Err(ConfigError::Unattainable { name, value: p, reason: e.to_string() });
        }
    }

    // 4. ballast targets relative to neutral (surface; HGSM: top depth)
    let hgsm = a.mode == AutopilotMode::Hgsm;
    let ref_depth = if hgsm { a.hgsm_top_depth_m } else { 0.0 };
    let neutral_ref = plant.neutral_engine_state(ref_depth);
    let neutral_surface = plant.neutral_engine_state(0.0);
    let hs = plant.engine.heavier_sign();
    let (dive_amount, climb_amount, surfacing_amount) = (amounts.dive, amounts.climb, amounts.surfacing);
    let (lo, hi) = plant.engine.limits();
    let outside = |t: f64| t < lo - 1e-12 || t > hi + 1e-12;
    let dive_target = neutral_ref + hs * dive_amount;
    let climb_target = neutral_ref - hs * climb_amount;
    if outside(dive_target) {
        let dive_room = if hs > 0.0 { hi - neutral_ref } else { neutral_ref - lo };
        return Err(ConfigError::OutOfRange {
            name: "engine.dive_ballast",
            value: dive_amount,
            allowed: format!("0..={dive_room:.6e} (engine limits {lo:.6e}..{hi:.6e} around neutral {neutral_ref:.6e})"),
        });
    }
    if outside(climb_target) {
        let climb_room = if hs > 0.0 { neutral_ref - lo } else { hi - neutral_ref };
        return Err(ConfigError::OutOfRange {
            name: "engine.climb_ballast",
            value: climb_amount,
            allowed: format!(
                "0..={climb_room:.6e} (engine limits {lo:.6e}..{hi:.6e} around neutral {neutral_ref:.6e})"
            ),
        });
    }
    // HGSM: the climb that surfaces, referenced to neutral at the surface (a negative amount
    // leaves the glider heavy at the surface: that climb stalls short of it, as a climb to the
    // yo-yo target does when the yo-yo ballast is small)
    let surfacing_target = neutral_surface - hs * surfacing_amount;
    if hgsm && outside(surfacing_target) {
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

    // 5. trims: feed-forward of dive and climb, the first glide
    let trim_at = |name: &'static str, pitch: f64, target: f64, z: f64| {
        trim::trim_for_pitch(plant, pitch, target, z).map_err(|e| ConfigError::Unattainable {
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
    let t_dive = trim_at("engine.dive_ballast", m.dive_pitch_rad, dive_target, ref_depth)?;
    let t_climb = trim_at("engine.climb_ballast", m.climb_pitch_rad, climb_target, ref_depth)?;
    let ff_surfacing_climb_m = if hgsm {
        trim::trim_for_pitch(plant, m.climb_pitch_rad, surfacing_target, ref_depth)
            .map_err(|e| ConfigError::Unattainable {
                name: "engine.surfacing_ballast",
                value: surfacing_amount,
                reason: e.to_string(),
            })?
            .r_p1_m
    } else {
        t_climb.r_p1_m
    };
    let first = if a.mode == AutopilotMode::SteadyGlide && a.steady_glide_climb {
        trim_at("engine.climb_ballast", m.climb_pitch_rad, climb_target, start_z)?
    } else {
        trim_at("engine.dive_ballast", m.dive_pitch_rad, dive_target, start_z)?
    };

    // 6. the trims within the shifter's travel
    for (t, name) in [(&t_dive, "autopilot.dive_pitch"), (&t_climb, "autopilot.climb_pitch")] {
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

    Ok(Operating {
        ref_depth_m: ref_depth,
        neutral_ref,
        neutral_surface,
        dive_amount,
        climb_amount,
        surfacing_amount,
        dive_target,
        climb_target,
        surfacing_target,
        t_dive,
        t_climb,
        ff_surfacing_climb_m,
        first,
    })
}
