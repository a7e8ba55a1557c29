//! Hull (docs/physics.md §2, §4): the seed-003 hull shape, which scales the hull's share of
//! `K_D0`, and the compression model, validated here.

use super::checks::{finite, in_range};
use super::ConfigError;
use crate::physics::hull::{seed003_hull_drag_ratio, Compression, Hull};
use crate::vehicles::Vehicle;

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

/// The factor `1 − share + share · ratio` the hull shape puts on `K_D0` (seed 003: the hull's
/// drag ratio applies to the hull's share of the vehicle's drag).
pub fn shape_drag_factor(hc: &HullConfig) -> Result<f64, ConfigError> {
    let ratio = seed003_hull_drag_ratio(hc.shape).ok_or(ConfigError::OutOfRange {
        name: "hull.shape",
        value: hc.shape as f64,
        allowed: "0, 1 or 2 (seed 003 hulls)".into(),
    })?;
    let share = in_range("hull.drag_share", hc.hull_drag_share, 0.0, 1.0, "0..=1")?;
    Ok(1.0 - share + share * ratio)
}

/// The hull of vehicle `v`: its surface volume and the compression model chosen.
pub fn build(hc: &HullConfig, v: &Vehicle) -> Result<Hull, ConfigError> {
    let compression = match hc.compression {
        CompressionKind::Preset => v.compression,
        CompressionKind::None => Compression::None,
        CompressionKind::Fit => Compression::Fit {
            r1_ml_m2: finite("hull.fit_r1", hc.fit_r1_ml_m2)?,
            r2_ml_m: finite("hull.fit_r2", hc.fit_r2_ml_m)?,
        },
        CompressionKind::Generic => Compression::Generic {
            eps_p_per_pa: in_range("hull.eps_p", hc.eps_p_per_pa, -1e-8, 1e-8, "-1e-8..=1e-8 1/Pa")?,
            eps_t_per_k: in_range("hull.eps_t", hc.eps_t_per_k, -1e-3, 1e-3, "-1e-3..=1e-3 1/K")?,
            t0_c: in_range("hull.t0", hc.t0_c, -5.0, 50.0, "-5..=50 °C")?,
        },
    };
    Ok(Hull { v0_m3: v.hull_volume_m3, compression })
}
