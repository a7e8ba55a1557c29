//! Pitch damping derived from the vehicle's geometry (docs/physics.md, "Pitch damping").
//!
//! None of seeds 000, 001, 002 and 004 publishes a pitch damping, yet every real hull has one and
//! their vehicles fly to a steady glide. Two mechanisms are modelled, both from the vehicle:
//!
//! 1. **Lifting surfaces.** A wing or tail of lift slope `K_L,i` (N·s²/m² per rad) whose lift acts
//!    at the arm `l_i` aft of the centre of buoyancy sees, while the hull pitches at `q`, the
//!    induced angle of attack `q l_i / V`; its lift change `K_L,i V² · q l_i / V` at the arm
//!    `l_i` is the moment `-K_L,i l_i² V q`. Summed over the surfaces this is the
//!    speed-proportional damping `K_qV V q` with `K_qV = -Σ K_L,i l_i²` (N·s²).
//! 2. **Hull cross-flow.** A hull section at `x` moves sideways at `q x`; its viscous cross-flow
//!    drag `½ rho C_dc d (q x)|q x|` per unit length integrates over a hull of half-length
//!    `L/2` either side of the centre of buoyancy to the quadratic damping `K_q2 q|q|` with
//!    `K_q2 = -½ rho C_dc d · 2 (L/2)⁴ / 4` (N·m·s²). It does not act on small motions (its
//!    slope at `q = 0` is zero), but it bounds the pitch rate of a large one.
//!
//! For the KMOU glider, seed 001 moves one wing along the hull and publishes each case's moment
//! slope: `K_M(l) = K_M,hull - K_L,w l` is a straight line in the wing's lift-centre arm, whose
//! slope is the wing's lift slope `K_L,w` and whose intercept is the hull's own (destabilising)
//! moment. [`seed001_wing_fit`] fits it by least squares over the six position cases.
//! Where a paper gives no position ([`neutral_point_arm_m`]), the whole lift is put at the
//! vehicle's neutral point `l = -K_M / K_L` (its pitch moment slope is then all lift), capped at
//! the hull's half-length.

use super::hydrodynamics::SEED001_CASES_PER_DEG;

/// Cross-flow drag coefficient of a circular hull section (a circular cylinder at
/// sub-critical Reynolds number, `C_dc ≈ 1.2`), dimensionless.
pub const HULL_CROSSFLOW_DRAG_COEFF: f64 = 1.2;

/// Speed-proportional damping `K_qV = -K_L l²` of one lifting surface (N·s²): lift slope
/// `k_l_n_s2_m2` (N·s²/m² per rad) acting at `arm_m` from the centre of buoyancy.
pub fn lifting_surface_damping_n_s2(k_l_n_s2_m2: f64, arm_m: f64) -> f64 {
    -k_l_n_s2_m2 * arm_m * arm_m
}

/// Quadratic cross-flow damping `K_q2` (N·m·s²) of a hull of `length_m` and `diameter_m`
/// centred on the centre of buoyancy, in water of `rho_kg_m3`:
/// `-½ rho C_dc d ∫_{-L/2}^{L/2} |x|³ dx = -½ rho C_dc d (L/2)⁴ / 2`.
pub fn hull_crossflow_damping_n_m_s2(rho_kg_m3: f64, length_m: f64, diameter_m: f64) -> f64 {
    let half = 0.5 * length_m;
    -0.5 * rho_kg_m3 * HULL_CROSSFLOW_DRAG_COEFF * diameter_m * half.powi(4) / 2.0
}

/// The arm of the vehicle's neutral point aft of the centre of buoyancy, `-K_M / K_L` (m),
/// capped to `±max_arm_m` (the hull's half-length: lift cannot act outside the hull).
pub fn neutral_point_arm_m(k_m: f64, k_l: f64, max_arm_m: f64) -> f64 {
    (-k_m / k_l).clamp(-max_arm_m, max_arm_m)
}

/// Seed 001's wing lift-centre arm aft of the centre of buoyancy for wing cases 1–8, m: case 01
/// 245 mm, cases 02/03/04 moved 150/250/360 mm forward, 05/06 moved 250/460 mm aft; the swept
/// shapes 07/08 at 270.6 and 294.4 mm (seed 001, wing-position and wing-shape cases).
pub const SEED001_WING_ARM_M: [f64; 8] = [0.245, 0.095, -0.005, -0.115, 0.495, 0.705, 0.2706, 0.2944];

/// Least-squares line `K_M = K_M,hull - K_L,w · l` through seed 001's six wing-position cases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WingFit {
    /// Lift slope of the wing, N·s²/m² per rad.
    pub wing_lift_slope: f64,
    /// The hull's own moment slope (wing removed), N·m·s²/m² per rad.
    pub hull_moment_slope: f64,
    /// Largest residual of the six cases, N·m·s²/m² per rad.
    pub max_residual: f64,
}

/// Fit [`WingFit`] to seed 001 cases 01–06 (moment slopes converted to per rad).
pub fn seed001_wing_fit() -> WingFit {
    let d = 180.0 / std::f64::consts::PI;
    let pts: Vec<(f64, f64)> = (0..6).map(|i| (SEED001_WING_ARM_M[i], SEED001_CASES_PER_DEG[i][5] * d)).collect();
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let sxy: f64 = pts.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = pts.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let max_residual = pts.iter().map(|(x, y)| (y - (intercept + slope * x)).abs()).fold(0.0, f64::max);
    WingFit { wing_lift_slope: -slope, hull_moment_slope: intercept, max_residual }
}

/// `K_qV` of KMOU wing case `case` (1..=8), N·s²: the fitted wing lift slope, scaled for the
/// swept shapes 07/08 by their total lift slope relative to case 01, at the case's arm.
pub fn seed001_wing_damping_n_s2(case: u8) -> Option<f64> {
    if !(1..=8).contains(&case) {
        return None;
    }
    let i = (case - 1) as usize;
    let fit = seed001_wing_fit();
    let shape_scale = SEED001_CASES_PER_DEG[i][1] / SEED001_CASES_PER_DEG[0][1];
    let k_l_wing = fit.wing_lift_slope * if i >= 6 { shape_scale } else { 1.0 };
    Some(lifting_surface_damping_n_s2(k_l_wing, SEED001_WING_ARM_M[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wing-position cases lie on one line in the arm: a wing lift slope close to (below)
    /// the vehicle's total lift slope, a destabilising hull moment, small residuals.
    /// The arms as the paper describes the wing cases: case 01 at 245 mm, cases 02/03/04 moved
    /// 150/250/360 mm forward, 05/06 moved 250/460 mm aft.
    #[test]
    fn seed001_wing_arms_follow_the_papers_moves() {
        let moves_mm = [0.0, -150.0, -250.0, -360.0, 250.0, 460.0];
        for (i, m) in moves_mm.iter().enumerate() {
            let want = (245.0 + m) / 1000.0;
            assert!(
                (SEED001_WING_ARM_M[i] - want).abs() < 1e-12,
                "case {:02}: {} m vs {want} m",
                i + 1,
                SEED001_WING_ARM_M[i]
            );
        }
    }

    /// The fit against the closed-form least-squares line `slope = (n Σxy − Σx Σy) / (n Σx² − (Σx)²)`,
    /// computed here from the raw sums (a second derivation).
    #[test]
    fn the_wing_fit_is_the_least_squares_line() {
        let d = 180.0 / std::f64::consts::PI;
        let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..6 {
            let (x, y) = (SEED001_WING_ARM_M[i], SEED001_CASES_PER_DEG[i][5] * d);
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
        }
        let n = 6.0;
        let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        let intercept = (sy - slope * sx) / n;
        let f = seed001_wing_fit();
        assert!((f.wing_lift_slope + slope).abs() < 1e-9 * slope.abs(), "{f:?} vs slope {slope}");
        assert!((f.hull_moment_slope - intercept).abs() < 1e-9 * intercept.abs(), "{f:?} vs intercept {intercept}");
    }

    /// The swept wings 07/08 have the fitted wing lift slope scaled by their total lift slope
    /// against case 01's (seed 001 Table 3), at their own arms; cases 01–06 the fitted slope.
    #[test]
    fn swept_wings_scale_the_wing_lift_by_their_total_lift() {
        let f = seed001_wing_fit();
        for case in 1..=8u8 {
            let i = (case - 1) as usize;
            let scale = if case >= 7 { SEED001_CASES_PER_DEG[i][1] / SEED001_CASES_PER_DEG[0][1] } else { 1.0 };
            let want = -(f.wing_lift_slope * scale) * SEED001_WING_ARM_M[i].powi(2);
            let got = seed001_wing_damping_n_s2(case).unwrap();
            assert!((got - want).abs() < 1e-12 * want.abs(), "case {case:02}: {got} vs {want}");
        }
        assert!((SEED001_CASES_PER_DEG[6][1] / SEED001_CASES_PER_DEG[0][1] - 1.0).abs() > 1e-3, "case 07's scale is 1");
        assert_eq!(seed001_wing_damping_n_s2(0), None);
        assert_eq!(seed001_wing_damping_n_s2(9), None);
    }

    #[test]
    fn seed001_moment_slopes_are_a_line_in_the_wing_arm() {
        let f = seed001_wing_fit();
        let d = 180.0 / std::f64::consts::PI;
        let k_l_total = SEED001_CASES_PER_DEG[0][1] * d;
        assert!(f.wing_lift_slope > 0.8 * k_l_total && f.wing_lift_slope < k_l_total, "{f:?} vs total {k_l_total}");
        assert!(f.hull_moment_slope > 0.0, "a bare hull is destabilising (Munk): {f:?}");
        assert!(f.max_residual < 0.1 * f.wing_lift_slope * 0.1, "{f:?}");
        // two-point check independent of the fit: cases 05 and 06 are 210 mm apart
        let two_point = (SEED001_CASES_PER_DEG[4][5] - SEED001_CASES_PER_DEG[5][5]) * d / 0.21;
        assert!((two_point - f.wing_lift_slope).abs() < 0.1 * two_point, "{two_point} vs {f:?}");
    }

    #[test]
    fn damping_formulas() {
        // -K_L l²: 607 N·s²/m² at 0.245 m ≈ -36.4 N·s² (≈ -37 N·m·s at 1 m/s)
        assert!((lifting_surface_damping_n_s2(607.0, 0.245) + 36.43).abs() < 0.01);
        assert_eq!(lifting_surface_damping_n_s2(607.0, -0.2), lifting_surface_damping_n_s2(607.0, 0.2));
        // ∫_{-a}^{a} |x|³ dx = a⁴/2, by a midpoint sum
        let (rho, l, dia) = (1025.0, 1.8, 0.22);
        let n = 20000;
        let a = l / 2.0;
        let sum: f64 = (0..n)
            .map(|k| {
                let x = -a + (k as f64 + 0.5) * (2.0 * a / n as f64);
                x.abs().powi(3) * (2.0 * a / n as f64)
            })
            .sum();
        let want = -0.5 * rho * HULL_CROSSFLOW_DRAG_COEFF * dia * sum;
        let got = hull_crossflow_damping_n_m_s2(rho, l, dia);
        assert!((got - want).abs() < 1e-6 * want.abs(), "{got} vs {want}");
        assert_eq!(neutral_point_arm_m(-311.53, 604.2496, 1.0), 311.53 / 604.2496);
        assert_eq!(neutral_point_arm_m(-328.0, 265.0, 0.75), 0.75);
        assert!(neutral_point_arm_m(2.442, 6.62, 1.0) < 0.0);
        assert!(seed001_wing_damping_n_s2(0).is_none() && seed001_wing_damping_n_s2(9).is_none());
    }
}
