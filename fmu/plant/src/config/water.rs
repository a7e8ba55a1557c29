//! Sea water (docs/physics.md §3): a constant, seed 000's South China Sea fits, or a TEOS-10
//! depth table, validated here.

use super::checks::{in_range, table_depth, table_rows};
use super::ConfigError;
use crate::physics::seawater::{Water, TABLE_MAX};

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

/// The water model, with gravity `g_m_s2` for its pressure; a TEOS-10 table is integrated down
/// to the deeper of its last row and `dive_depth_m`.
pub fn build(w: &WaterConfig, g: f64, dive_depth_m: f64) -> Result<Water, ConfigError> {
    Ok(match w.kind {
        WaterKind::Constant => Water::Constant {
            density_kg_m3: in_range("env.constant_density", w.density_kg_m3, 950.0, 1100.0, "950..=1100 kg/m³")?,
            temperature_c: in_range("env.constant_temperature", w.temperature_c, -3.0, 40.0, "-3..=40 °C")?,
            g_m_s2: g,
        },
        WaterKind::ScsFit => Water::ScsFit {
            g_m_s2: g,
            valid_to_m: in_range(
                "env.fit_valid_to",
                w.fit_valid_to_m,
                0.0,
                1000.0,
                "0..=1000 m (the fit's density peaks at 1000 m)",
            )?,
        },
        WaterKind::Teos10Table => {
            let n = table_rows("env.table.count", w.table_count, TABLE_MAX)?;
            for i in 0..n {
                table_depth("env.table.depth", &w.table_depth_m, i)?;
                in_range(
                    "env.table.temperature",
                    w.table_temperature_c[i],
                    -3.0,
                    40.0,
                    "-3..=40 °C (Conservative Temperature)",
                )?;
                in_range("env.table.salinity", w.table_salinity_g_kg[i], 0.0, 42.0, "0..=42 g/kg (Absolute Salinity)")?;
            }
            let max_depth = dive_depth_m.max(w.table_depth_m[n - 1]);
            Water::teos10(&w.table_depth_m[..n], &w.table_temperature_c[..n], &w.table_salinity_g_kg[..n], max_depth, g)
                .map_err(|e| ConfigError::Invalid { name: "env.table", reason: e.0 })?
        }
    })
}
