//! Hull compression and the buoyancy change it causes (docs/physics.md §2, seed 000 eqs 1–6).
//!
//! The Petrel-L FEA fit (seed 000, thermal effect included) gives the volume lost at depth `z`
//! as `dV = r1 z^2 + r2 z` in **mL** (`r1 = -1.384e-4`, `r2 = 0.386675`, ≈248 mL at 1000 m).
//! The generic alternative is `V_hull = V0 (1 - eps_p p_gauge + eps_T (T - T0))`.
//! The hull is less compressible than sea water, so the glider *gains* buoyancy with depth
//! (seed 000 eq. 1; its eq. 6 as printed drops the `rho(Z) V0` term and is not used).

/// Seed 000 hull-compression fit coefficient `r1`, mL/m².
pub const PETREL_R1_ML_M2: f64 = -1.384e-4;
/// Seed 000 hull-compression fit coefficient `r2`, mL/m.
pub const PETREL_R2_ML_M: f64 = 0.386675;

/// How the hull volume changes with depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Compression {
    /// Rigid hull.
    None,
    /// Seed 000 fit `dV = r1 z^2 + r2 z` (mL, z in m).
    Fit { r1_ml_m2: f64, r2_ml_m: f64 },
    /// Generic `V0 (1 - eps_p p + eps_T (T - T0))`, `eps_p` 1/Pa, `eps_T` 1/K.
    Generic { eps_p_per_pa: f64, eps_t_per_k: f64, t0_c: f64 },
}

/// Hull volume model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hull {
    /// Hull volume at the surface (before compression), m³.
    pub v0_m3: f64,
    pub compression: Compression,
}

impl Hull {
    /// Hull volume at depth `z_m` with gauge pressure `p_gauge_pa` and temperature `t_c`, m³.
    pub fn volume_m3(&self, z_m: f64, p_gauge_pa: f64, t_c: f64) -> f64 {
        match self.compression {
            Compression::None => self.v0_m3,
            Compression::Fit { r1_ml_m2, r2_ml_m } => {
                let z = z_m.max(0.0);
                self.v0_m3 - (r1_ml_m2 * z * z + r2_ml_m * z) * 1e-6
            }
            Compression::Generic { eps_p_per_pa, eps_t_per_k, t0_c } => {
                self.v0_m3 * (1.0 - eps_p_per_pa * p_gauge_pa + eps_t_per_k * (t_c - t0_c))
            }
        }
    }
}

/// Buoyancy change of the hull between the surface and depth (seed 000 eq. 1, docs/physics.md §2):
/// `dB = g [rho(z) V_hull(z) - rho_0 V_hull(0)]`, N; positive = the glider is lighter in water.
pub fn buoyancy_change_n(g_m_s2: f64, rho_z: f64, v_hull_z_m3: f64, rho_0: f64, v_hull_0_m3: f64) -> f64 {
    g_m_s2 * (rho_z * v_hull_z_m3 - rho_0 * v_hull_0_m3)
}

/// Seed 003 hull shapes: drag ratio of the hull alone at 1 m/s relative to the Slocum-like
/// baseline (shape 0: exponents 2.3/3; shape 1: 1.7/1.7, −6.8 %; shape 2: 1.5/1.5, −7.2 %).
/// Displacement is not re-derived from the shape (the reshaped hulls have 7.3 % and 8.6 % less
/// volume in seed 003); only the hull share of `K_D0` is scaled.
pub fn seed003_hull_drag_ratio(shape: u8) -> Option<f64> {
    match shape {
        0 => Some(1.0),
        1 => Some(1.0 - 0.068),
        2 => Some(1.0 - 0.072),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generic hull: `V = V0 (1 − ε_p p + ε_T (T − T0))`, by hand: 50 L, 3e-10 /Pa at 10 MPa
    /// (−0.3 %), 1e-4 /K at 16 K below T0 (−0.16 %): 49.77 L; depth enters only through `p`.
    #[test]
    fn the_generic_hull_shrinks_with_pressure_and_cold() {
        let h = Hull {
            v0_m3: 0.05,
            compression: Compression::Generic { eps_p_per_pa: 3e-10, eps_t_per_k: 1e-4, t0_c: 20.0 },
        };
        let v = h.volume_m3(1000.0, 1e7, 4.0);
        assert!((v - 0.05 * (1.0 - 0.003 - 0.0016)).abs() < 1e-15, "{v}");
        assert!((h.volume_m3(0.0, 1e7, 20.0) - 0.05 * 0.997).abs() < 1e-15);
        assert_eq!(h.volume_m3(500.0, 0.0, 20.0), 0.05);
    }

    #[test]
    fn petrel_fit_loses_248_ml_at_1000_m() {
        let h =
            Hull { v0_m3: 0.091, compression: Compression::Fit { r1_ml_m2: PETREL_R1_ML_M2, r2_ml_m: PETREL_R2_ML_M } };
        let dv_ml = (h.v0_m3 - h.volume_m3(1000.0, 0.0, 0.0)) * 1e6;
        assert!((dv_ml - 248.3).abs() < 0.1, "{dv_ml}");
    }
}
