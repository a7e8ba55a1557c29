//! Sea water: density, temperature and pressure as functions of depth (docs/physics.md §3).
//!
//! Three models:
//! - constant density and temperature (e.g. 1025 kg/m³ open sea, 998.2 kg/m³ for the seed-002 pool);
//! - the seed-000 South China Sea polynomial fits of density and temperature (seed 000, Fig. 4 fits);
//! - a depth table of Conservative Temperature and Absolute Salinity whose in-situ density comes
//!   from TEOS-10 (`gsw::volume::rho`, the 75-term polynomial). The crate's compressibility
//!   `kappa` is 3.5–12 % low and is not used anywhere: the density itself carries the pressure
//!   effect.
//!
//! Pressure is `p = p_atm + ∫ rho g dz` (absolute, Pa); [`Water::gauge_pressure_pa`] is the part
//! above atmospheric.

/// Standard atmospheric pressure, Pa.
pub const P_ATM_PA: f64 = 101_325.0;

/// Maximum number of breakpoints of a TEOS-10 depth table.
pub const TABLE_MAX: usize = 16;

/// Number of points of the precomputed TEOS-10 density/pressure grid.
const GRID_N: usize = 257;

/// Seed 000 South China Sea density fit `rho(z) = p1 z^4 + p2 z^3 + p3 z^2 + p4 z + p5`, kg/m³,
/// `z` depth in m (signs resolved in docs/physics.md §3).
pub const SCS_RHO: [f64; 5] = [-4.8547e-11, 1.1823e-7, -1.0165e-4, 0.0422, 1021.6];
/// Seed 000 South China Sea temperature fit `T(z) = q1 z^4 + ... + q5`, °C.
pub const SCS_T: [f64; 5] = [1.3811e-10, -3.4465e-7, 3.0883e-4, -0.1265, 28.7196];

fn poly4(c: &[f64; 5], z: f64) -> f64 {
    (((c[0] * z + c[1]) * z + c[2]) * z + c[3]) * z + c[4]
}

/// `∫_0^z poly4(c, s) ds`.
fn poly4_integral(c: &[f64; 5], z: f64) -> f64 {
    ((((c[0] / 5.0 * z + c[1] / 4.0) * z + c[2] / 3.0) * z + c[3] / 2.0) * z + c[4]) * z
}

/// Water properties at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaterState {
    pub density_kg_m3: f64,
    pub temperature_c: f64,
    /// Absolute pressure, Pa.
    pub pressure_pa: f64,
}

/// A resolved water model (precomputed once in `Glider::new`).
// The TEOS-10 grid is stored inline (no Box) so the derivative never chases a pointer.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Water {
    Constant {
        density_kg_m3: f64,
        temperature_c: f64,
        g_m_s2: f64,
    },
    /// Seed 000 South China Sea fits; depths beyond `valid_to_m` use the fit at `valid_to_m`
    /// (the fit is a quartic and leaves its data range quickly).
    ScsFit {
        g_m_s2: f64,
        valid_to_m: f64,
    },
    /// TEOS-10 density on a uniform depth grid from the table (linear interpolation of CT, SA
    /// between breakpoints, held constant beyond the ends).
    Teos10 {
        g_m_s2: f64,
        grid_dz_m: f64,
        rho: [f64; GRID_N],
        ct: [f64; GRID_N],
        p_gauge: [f64; GRID_N],
    },
}

/// Error building a TEOS-10 table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableError(pub String);

impl Water {
    /// Build the TEOS-10 table model from `n` breakpoints (depth m increasing, CT °C, SA g/kg),
    /// gridded down to `max_depth_m`.
    pub fn teos10(
        depth_m: &[f64],
        ct_c: &[f64],
        sa_g_kg: &[f64],
        max_depth_m: f64,
        g_m_s2: f64,
    ) -> Result<Water, TableError> {
        let n = depth_m.len();
        if n == 0 || n > TABLE_MAX || ct_c.len() != n || sa_g_kg.len() != n {
            return Err(TableError(format!("water.table_count = {n}, allowed 1..={TABLE_MAX}")));
        }
        let interp = |v: &[f64], z: f64| -> f64 { piecewise_linear(depth_m, v, z) };
        let dz = max_depth_m.max(depth_m[n - 1]).max(10.0) / (GRID_N - 1) as f64;
        let mut rho = [0.0; GRID_N];
        let mut ct = [0.0; GRID_N];
        let mut p_gauge = [0.0; GRID_N];
        // March down: pressure from the density above (trapezoid, two fixed-point passes).
        for i in 0..GRID_N {
            let z = i as f64 * dz;
            let (sa_i, ct_i) = (interp(sa_g_kg, z), interp(ct_c, z));
            let p_prev = if i == 0 { 0.0 } else { p_gauge[i - 1] };
            let rho_prev = if i == 0 { 0.0 } else { rho[i - 1] };
            let mut p = p_prev;
            let mut r = 0.0;
            for _ in 0..3 {
                r = gsw::volume::rho(sa_i, ct_i, p / 1e4)
                    .map_err(|e| TableError(format!("TEOS-10 density at {z:.1} m: {e:?}")))?;
                p = if i == 0 { 0.0 } else { p_prev + 0.5 * (r + rho_prev) * g_m_s2 * dz };
            }
            rho[i] = r;
            ct[i] = ct_i;
            p_gauge[i] = p;
        }
        Ok(Water::Teos10 { g_m_s2, grid_dz_m: dz, rho, ct, p_gauge })
    }

    fn grid(&self, arr: &[f64; GRID_N], dz: f64, z: f64) -> f64 {
        let s = (z.max(0.0) / dz).min((GRID_N - 1) as f64);
        let i = (s as usize).min(GRID_N - 2);
        let f = s - i as f64;
        arr[i] + f * (arr[i + 1] - arr[i])
    }

    /// In-situ density, kg/m³, at depth `z_m` (negative depths use the surface value).
    pub fn density_kg_m3(&self, z_m: f64) -> f64 {
        let z = z_m.max(0.0);
        match self {
            Water::Constant { density_kg_m3, .. } => *density_kg_m3,
            Water::ScsFit { valid_to_m, .. } => poly4(&SCS_RHO, z.min(*valid_to_m)),
            Water::Teos10 { grid_dz_m, rho, .. } => self.grid(rho, *grid_dz_m, z),
        }
    }

    /// Temperature, °C (Conservative Temperature for the TEOS-10 table).
    pub fn temperature_c(&self, z_m: f64) -> f64 {
        let z = z_m.max(0.0);
        match self {
            Water::Constant { temperature_c, .. } => *temperature_c,
            Water::ScsFit { valid_to_m, .. } => poly4(&SCS_T, z.min(*valid_to_m)),
            Water::Teos10 { grid_dz_m, ct, .. } => self.grid(ct, *grid_dz_m, z),
        }
    }

    /// Hydrostatic gauge pressure `∫_0^z rho g dz`, Pa.
    pub fn gauge_pressure_pa(&self, z_m: f64) -> f64 {
        let z = z_m.max(0.0);
        match self {
            Water::Constant { density_kg_m3, g_m_s2, .. } => density_kg_m3 * g_m_s2 * z,
            Water::ScsFit { g_m_s2, valid_to_m } => {
                let zc = z.min(*valid_to_m);
                g_m_s2 * (poly4_integral(&SCS_RHO, zc) + (z - zc) * poly4(&SCS_RHO, zc))
            }
            Water::Teos10 { grid_dz_m, p_gauge, rho, g_m_s2, .. } => {
                let zmax = *grid_dz_m * (GRID_N - 1) as f64;
                if z <= zmax {
                    self.grid(p_gauge, *grid_dz_m, z)
                } else {
                    p_gauge[GRID_N - 1] + rho[GRID_N - 1] * g_m_s2 * (z - zmax)
                }
            }
        }
    }

    /// All water properties at `z_m`.
    pub fn at(&self, z_m: f64) -> WaterState {
        WaterState {
            density_kg_m3: self.density_kg_m3(z_m),
            temperature_c: self.temperature_c(z_m),
            pressure_pa: P_ATM_PA + self.gauge_pressure_pa(z_m),
        }
    }

    /// Surface density `rho(0)`, the reference of every ballast setpoint (docs/physics.md §2).
    pub fn surface_density_kg_m3(&self) -> f64 {
        self.density_kg_m3(0.0)
    }
}

/// Piecewise-linear interpolation over increasing breakpoints `xs`, held constant beyond the ends.
pub fn piecewise_linear(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return 0.0;
    }
    if x <= xs[0] {
        return ys[0];
    }
    for i in 1..n {
        if x <= xs[i] {
            let f = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
            return ys[i - 1] + f * (ys[i] - ys[i - 1]);
        }
    }
    ys[n - 1]
}

/// Slope of [`piecewise_linear`] at `x` (0 outside the breakpoints).
pub fn piecewise_slope(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n < 2 || x <= xs[0] || x > xs[n - 1] {
        return 0.0;
    }
    for i in 1..n {
        if x <= xs[i] {
            return (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1]);
        }
    }
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scs_fit_matches_published_values() {
        let w = Water::ScsFit { g_m_s2: 9.8, valid_to_m: 1200.0 };
        assert!((w.density_kg_m3(1000.0) - 1031.8).abs() < 0.1, "{}", w.density_kg_m3(1000.0));
        assert!((w.temperature_c(1000.0) - 4.5).abs() < 0.2, "{}", w.temperature_c(1000.0));
        assert!((w.density_kg_m3(0.0) - 1021.6).abs() < 1e-12);
    }

    /// Simpson's rule over the density profile itself, 1 m panels: an integral computed apart
    /// from the pressure code.
    fn simpson_gauge_pressure_pa(w: &Water, g_m_s2: f64, z_m: f64) -> f64 {
        let n = (z_m as usize).max(2) & !1;
        let h = z_m / n as f64;
        let f = |k: usize| w.density_kg_m3(k as f64 * h) * g_m_s2;
        let mut sum = f(0) + f(n);
        for k in 1..n {
            sum += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k);
        }
        sum * h / 3.0
    }

    /// The gauge pressure is the integral of ρ g over depth, for every water model, to 0.01 dbar
    /// (100 Pa) down to 1500 m (a 1.7 dbar error at 1000 m fails).
    /// The state's pressure is absolute: one standard atmosphere (101,325 Pa) at the surface,
    /// plus the water column, about 1.0 MPa more per 100 m (`rho g` ≈ 1025 · 9.81 Pa/m).
    #[test]
    fn the_water_state_carries_the_absolute_pressure() {
        let w = Water::Constant { density_kg_m3: 1025.0, temperature_c: 10.0, g_m_s2: 9.81 };
        assert_eq!(w.at(0.0).pressure_pa, 101_325.0);
        let p100 = w.at(100.0).pressure_pa;
        assert!((p100 - (101_325.0 + 1025.0 * 9.81 * 100.0)).abs() < 1e-6, "{p100}");
        let s = w.at(500.0);
        assert_eq!((s.density_kg_m3, s.temperature_c), (1025.0, 10.0));
    }

    #[test]
    fn gauge_pressure_is_the_integral_of_the_density() {
        let g = 9.81;
        let models = [
            Water::Constant { density_kg_m3: 1025.0, temperature_c: 10.0, g_m_s2: g },
            Water::ScsFit { g_m_s2: g, valid_to_m: 1200.0 },
            Water::teos10(&[0.0, 200.0, 1000.0, 2000.0], &[24.0, 15.0, 4.0, 2.5], &[34.0, 34.8, 34.6, 34.7], 2000.0, g)
                .unwrap(),
        ];
        for (k, w) in models.iter().enumerate() {
            for z in [10.0, 250.0, 1000.0, 1500.0] {
                let want = simpson_gauge_pressure_pa(w, g, z);
                let got = w.gauge_pressure_pa(z);
                assert!((got - want).abs() < 100.0, "model {k}, {z} m: {got} Pa vs Simpson {want} Pa");
            }
        }
    }

    #[test]
    fn teos10_density_and_pressure_are_sane() {
        let w = Water::teos10(&[0.0, 1000.0], &[20.0, 4.0], &[35.0, 35.0], 1000.0, 9.81).unwrap();
        let r0 = w.density_kg_m3(0.0);
        let r1 = w.density_kg_m3(1000.0);
        assert!((r0 - 1024.8).abs() < 0.5, "{r0}");
        // 4 °C, 35 g/kg at ~10 MPa: about 1032.2 kg/m³ (TEOS-10 check value region)
        assert!(r1 > 1031.0 && r1 < 1033.5, "{r1}");
        let p = w.gauge_pressure_pa(1000.0);
        assert!((p / 1e6 - 10.08).abs() < 0.1, "{p}");
    }
}
