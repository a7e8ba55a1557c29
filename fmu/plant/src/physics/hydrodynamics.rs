//! Hydrodynamic forces and moment in the vertical plane (docs/physics.md §4, Leonard–Graver model).
//!
//! `L = (K_L0 + K_L alpha) V^2`, `D = (K_D0 + K_D alpha^2) V^2`,
//! `M_DL = (K_M0 + K_M alpha) V^2 + (K_q1 + K_qV V) q + K_q2 q|q|`, alpha in rad, V in m/s.
//! `K_qV V q` is the damping of the lifting surfaces, proportional to speed
//! ([`super::pitch_damping`]); `K_q1` a constant (published, Leonard–Graver) linear damping.
//! A statically stable hull has `K_M < 0`. Per-degree sets (seed 001) are converted once by
//! [`HydroCoeffs::from_per_degree`].

/// Hydrodynamic coefficients, per radian (N·s²/m², N·s²/(m²·rad) …; `K_q1` N·m·s, `K_qV` N·s²,
/// `K_q2` N·m·s²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydroCoeffs {
    pub k_l0: f64,
    pub k_l: f64,
    pub k_d0: f64,
    pub k_d: f64,
    pub k_m0: f64,
    pub k_m: f64,
    pub k_q1: f64,
    /// Speed-proportional pitch damping: the moment is `K_qV V q`, N·s².
    pub k_qv: f64,
    pub k_q2: f64,
}

/// Lift, drag (N) and hydrodynamic pitching moment (N·m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydroForces {
    pub lift_n: f64,
    pub drag_n: f64,
    pub moment_nm: f64,
}

impl HydroCoeffs {
    /// Convert a seed-001 per-degree set (alpha in degrees): `K_L/rad = K_L/deg · 180/π`,
    /// `K_D/rad² = K_D/deg² · (180/π)²`, `K_M/rad = K_M/deg · 180/π`; constant terms unchanged.
    pub fn from_per_degree(k_l0: f64, k_l_deg: f64, k_d0: f64, k_d_deg2: f64, k_m0: f64, k_m_deg: f64) -> Self {
        let d = 180.0 / std::f64::consts::PI;
        HydroCoeffs {
            k_l0,
            k_l: k_l_deg * d,
            k_d0,
            k_d: k_d_deg2 * d * d,
            k_m0,
            k_m: k_m_deg * d,
            k_q1: 0.0,
            k_qv: 0.0,
            k_q2: 0.0,
        }
    }

    /// Lift coefficient `K_L0 + K_L alpha` (N·s²/m²).
    #[inline]
    pub fn lift_coeff(&self, alpha_rad: f64) -> f64 {
        self.k_l0 + self.k_l * alpha_rad
    }

    /// Drag coefficient `K_D0 + K_D alpha²` (N·s²/m²).
    #[inline]
    pub fn drag_coeff(&self, alpha_rad: f64) -> f64 {
        self.k_d0 + self.k_d * alpha_rad * alpha_rad
    }

    /// Forces at speed `v_m_s`, angle of attack `alpha_rad` and (water-relative) pitch rate `q_rad_s`.
    #[inline]
    pub fn forces(&self, v_m_s: f64, alpha_rad: f64, q_rad_s: f64) -> HydroForces {
        let v2 = v_m_s * v_m_s;
        HydroForces {
            lift_n: self.lift_coeff(alpha_rad) * v2,
            drag_n: self.drag_coeff(alpha_rad) * v2,
            moment_nm: (self.k_m0 + self.k_m * alpha_rad) * v2
                + (self.k_q1 + self.k_qv * v_m_s) * q_rad_s
                + self.k_q2 * q_rad_s * q_rad_s.abs(),
        }
    }
}

/// The eight seed-001 wing cases, per degree: `(K_L0, K_L, K_D0, K_D, K_M0, K_M)` (seed 001 Tables 2–3).
pub const SEED001_CASES_PER_DEG: [[f64; 6]; 8] = [
    [-0.1934, 10.5922, 7.9796, 0.1662, 0.148, -0.5864],
    [-0.2634, 10.6413, 8.1597, 0.1651, 0.1824, 0.8145],
    [-0.0963, 10.5608, 8.0809, 0.1632, 0.1614, 1.7979],
    [-0.1152, 10.4261, 8.1831, 0.1598, 0.134, 2.8886],
    [-0.3027, 10.7426, 8.1182, 0.1652, 0.2274, -3.1496],
    [-0.5554, 10.657, 8.0642, 0.1674, 0.4025, -5.10375],
    [-0.1091, 10.3208, 8.0697, 0.1563, 0.1597, -0.737],
    [-0.2144, 10.2841, 7.9619, 0.1566, 0.1747, -0.9321],
];

/// Seed-001 wing case `1..=8` converted to per-radian coefficients.
pub fn seed001_case(case: u8) -> Option<HydroCoeffs> {
    if !(1..=8).contains(&case) {
        return None;
    }
    let c = SEED001_CASES_PER_DEG[(case - 1) as usize];
    Some(HydroCoeffs::from_per_degree(c[0], c[1], c[2], c[3], c[4], c[5]))
}

#[cfg(test)]
mod tests {
    use super::*;
    /// Every seed-001 case (docs/physics.md §4 table) gives the same lift, drag and moment with alpha
    /// in radians as the per-degree set with alpha in degrees.
    /// Pitch damping opposes the pitch rate whatever its sign: the moment of every damping term
    /// is odd in q (a quadratic term written q² instead of q|q| would push a nose-down rotation
    /// further) and never adds energy (M q ≤ 0).
    #[test]
    fn pitch_damping_is_odd_and_dissipative() {
        let none = HydroCoeffs::from_per_degree(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let terms = [
            HydroCoeffs { k_q1: -5.0, ..none },
            HydroCoeffs { k_qv: -160.6, ..none },
            HydroCoeffs { k_q2: -12.0, ..none },
        ];
        for (k, c) in terms.iter().enumerate() {
            for q in [0.01, 0.2, 1.5] {
                let up = c.forces(0.5, 0.0, q).moment_nm;
                let down = c.forces(0.5, 0.0, -q).moment_nm;
                assert!(up != 0.0, "term {k}: no moment at q = {q}");
                assert!((up + down).abs() < 1e-12 * up.abs(), "term {k}, q = ±{q}: {up} and {down} are not opposite");
                assert!(up * q < 0.0 && down * -q < 0.0, "term {k}, q = ±{q}: the moment drives the rotation");
            }
        }
    }

    #[test]
    fn per_degree_conversion() {
        let table = [
            [-0.1934, 10.5922, 7.9796, 0.1662, 0.148, -0.5864],
            [-0.2634, 10.6413, 8.1597, 0.1651, 0.1824, 0.8145],
            [-0.0963, 10.5608, 8.0809, 0.1632, 0.1614, 1.7979],
            [-0.1152, 10.4261, 8.1831, 0.1598, 0.134, 2.8886],
            [-0.3027, 10.7426, 8.1182, 0.1652, 0.2274, -3.1496],
            [-0.5554, 10.657, 8.0642, 0.1674, 0.4025, -5.10375],
            [-0.1091, 10.3208, 8.0697, 0.1563, 0.1597, -0.737],
            [-0.2144, 10.2841, 7.9619, 0.1566, 0.1747, -0.9321],
        ];
        for (i, k) in table.iter().enumerate() {
            let c = seed001_case(i as u8 + 1).unwrap();
            let (a_deg, v) = (-3.5f64, 0.8f64);
            let f = c.forces(v, a_deg.to_radians(), 0.0);
            let v2 = v * v;
            let want = [(k[0] + k[1] * a_deg) * v2, (k[2] + k[3] * a_deg * a_deg) * v2, (k[4] + k[5] * a_deg) * v2];
            for (got, want) in [f.lift_n, f.drag_n, f.moment_nm].into_iter().zip(want) {
                assert!((got - want).abs() < 1e-12 * (1.0 + want.abs()), "case {}: {got} vs {want}", i + 1);
            }
            // sign of the moment slope is kept (cases 02–04 destabilising)
            assert_eq!(c.k_m > 0.0, (2..=4).contains(&(i + 1)));
        }
        assert!(seed001_case(0).is_none() && seed001_case(9).is_none());
    }
}
