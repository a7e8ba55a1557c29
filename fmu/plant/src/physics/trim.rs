//! Steady glide (trim), docs/physics.md §6 — used for initialisation, tests and trade studies.
//!
//! Given the glide-path angle `xi`, `tan(xi) = -D/L` (seed 000 eqs 16–18, Leonard–Graver's steady
//! glide; seed 000 counts angles positive descending, so its signs are flipped here) gives
//! `alpha = (K_L/(2 K_D)) tan(xi) (-1 + sqrt(1 - 4 (K_D/K_L²) cot(xi) (K_D0 cot(xi) + K_L0)))`
//! (the one root that serves dives and climbs, the smaller in magnitude; `alpha` has the sign
//! opposite to `xi` except on steep glides with `K_L0 != 0`, where `alpha → -K_L0/K_L`), then
//! `|m0| g = V² sqrt((K_L0 + K_L alpha)² + (K_D0 + K_D alpha²)²)`, `theta = xi + alpha`, and the
//! moment balance gives
//! `r_p1 = -r_p3 tan(theta) + [(m_f3 - m_f1) v1 v3 + M_DL - g Σ_i m_i (r_i1 cosθ + r_i3 sinθ)] / (m_mm g cosθ)`.
//! Stability: the derivative is linearised numerically (central differences in
//! `theta, q, v1, v3` with the actuators held) and the largest real part of its eigenvalues is
//! reported.

use super::dynamics::{Commands, Plant, ShifterCommand, State};
use super::hydrodynamics::HydroCoeffs;
use super::linearisation::{jacobian, Coordinate};

/// Why a steady glide is not attainable.
#[derive(Debug, Clone, PartialEq)]
pub enum TrimError {
    /// No real angle of attack for this glide angle (shallower than the minimum).
    GlideAngle { xi_rad: f64, min_abs_rad: f64 },
    /// This pitch is not reached by any attainable glide.
    Pitch { theta_rad: f64, min_abs_rad: f64 },
    /// Net mass sign does not match the glide direction (e.g. buoyant on a dive).
    NetMassSign { m0_kg: f64, theta_rad: f64 },
    /// The glide at this pitch has no finite state or no finite linearisation (its eigenvalues
    /// do not converge): constants at the limits of a double.
    NotFinite { theta_rad: f64, what: &'static str },
}

impl std::fmt::Display for TrimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrimError::GlideAngle { xi_rad, min_abs_rad } => write!(
                f,
                "glide angle {:.3}° is not attainable: |xi| must be at least {:.3}°",
                xi_rad.to_degrees(),
                min_abs_rad.to_degrees()
            ),
            TrimError::Pitch { theta_rad, min_abs_rad } => write!(
                f,
                "pitch {:.3}° is not attainable in a steady glide: |theta| must be at least {:.3}° and below 90°",
                theta_rad.to_degrees(),
                min_abs_rad.to_degrees()
            ),
            TrimError::NetMassSign { m0_kg, theta_rad } => write!(
                f,
                "net mass {m0_kg:.4} kg cannot glide at pitch {:.3}° (a dive needs m0 > 0, a climb m0 < 0)",
                theta_rad.to_degrees()
            ),
            TrimError::NotFinite { theta_rad, what } => write!(
                f,
                "the steady glide at pitch {:.3}° has {what} (the vehicle constants are beyond what the model computes)",
                theta_rad.to_degrees()
            ),
        }
    }
}

/// A steady-glide solution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Trim {
    pub theta_rad: f64,
    pub alpha_rad: f64,
    /// Glide-path angle `theta - alpha`.
    pub xi_rad: f64,
    pub speed_m_s: f64,
    pub v1_m_s: f64,
    pub v3_m_s: f64,
    pub m0_kg: f64,
    pub r_p1_m: f64,
    /// Engine state giving `m0` at the trim depth.
    pub engine_state: f64,
    pub depth_m: f64,
    /// Largest real part of the eigenvalues of the linearisation, 1/s.
    pub max_real_eigenvalue: f64,
    /// Largest eigenvalue modulus, 1/s (the explicit integrator needs `step · |λ| ≲ 2.7`).
    pub max_abs_eigenvalue: f64,
    pub stable: bool,
}

impl Trim {
    /// The state on this trim: its pitch, velocities, movable-mass position and engine state at
    /// its depth, at rest in pitch rate, nothing accumulated.
    pub fn state(&self) -> State {
        State {
            z_m: self.depth_m,
            theta_rad: self.theta_rad,
            v1_m_s: self.v1_m_s,
            v3_m_s: self.v3_m_s,
            r_p1_m: self.r_p1_m,
            engine: self.engine_state,
            ..Default::default()
        }
    }
}

/// Smallest attainable |glide angle| (seed 000 eqs 19–20), rad: `tan|xi|min = (2 K_D/K_L)(∓K_L0/K_L + sqrt((K_L0/K_L)² + K_D0/K_D))`,
/// upper sign for dives.
pub fn min_glide_angle_rad(h: &HydroCoeffs, dive: bool) -> f64 {
    let r = h.k_l0 / h.k_l;
    let sgn = if dive { -1.0 } else { 1.0 };
    ((2.0 * h.k_d / h.k_l) * (sgn * r + (r * r + h.k_d0 / h.k_d).sqrt())).atan()
}

/// Angle of attack of the steady glide at glide-path angle `xi_rad` (None when unattainable).
pub fn alpha_for_glide(h: &HydroCoeffs, xi_rad: f64) -> Option<f64> {
    let cot = 1.0 / xi_rad.tan();
    let disc = 1.0 - 4.0 * (h.k_d / (h.k_l * h.k_l)) * cot * (h.k_d0 * cot + h.k_l0);
    if disc < 0.0 || !disc.is_finite() {
        return None;
    }
    Some((h.k_l / (2.0 * h.k_d)) * xi_rad.tan() * (-1.0 + disc.sqrt()))
}

/// Glide angle and angle of attack for a steady glide at pitch `theta_rad` (bisection on `xi`).
pub fn glide_for_pitch(h: &HydroCoeffs, theta_rad: f64) -> Result<(f64, f64), TrimError> {
    let dive = theta_rad < 0.0;
    let sgn = if dive { -1.0 } else { 1.0 };
    let xi_min = min_glide_angle_rad(h, dive);
    // pitch(xi) = xi + alpha(xi) on the branch from |xi| = xi_min to 90°
    let pitch = |xi_abs: f64| -> Option<f64> { alpha_for_glide(h, sgn * xi_abs).map(|a| sgn * xi_abs + a) };
    let lo0 = xi_min * (1.0 + 1e-12) + 1e-12;
    let hi0 = std::f64::consts::FRAC_PI_2 - 1e-9;
    let err = TrimError::Pitch { theta_rad, min_abs_rad: pitch(lo0).map(f64::abs).unwrap_or(xi_min) };
    let (Some(p_lo), Some(p_hi)) = (pitch(lo0), pitch(hi0)) else {
        return Err(err);
    };
    let f = |p: f64| sgn * (p - theta_rad);
    if f(p_lo) > 0.0 || f(p_hi) < 0.0 || theta_rad.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(err);
    }
    let (mut lo, mut hi) = (lo0, hi0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        match pitch(mid) {
            Some(p) if f(p) < 0.0 => lo = mid,
            Some(_) => hi = mid,
            None => lo = mid,
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    let xi_abs = 0.5 * (lo + hi);
    let xi = sgn * xi_abs;
    Ok((xi, alpha_for_glide(h, xi).unwrap_or(0.0)))
}

/// Speed of the steady glide with net mass `m0_kg`: `V² = |m0| g / sqrt(L_c² + D_c²)`.
pub fn speed_for_net_mass(h: &HydroCoeffs, alpha_rad: f64, m0_kg: f64, g: f64) -> f64 {
    (m0_kg.abs() * g / h.lift_coeff(alpha_rad).hypot(h.drag_coeff(alpha_rad))).sqrt()
}

/// Net mass for a steady glide at speed `speed_m_s`, sign `+` for dives.
pub fn net_mass_for_speed(h: &HydroCoeffs, alpha_rad: f64, speed_m_s: f64, g: f64, dive: bool) -> f64 {
    let m = speed_m_s * speed_m_s * h.lift_coeff(alpha_rad).hypot(h.drag_coeff(alpha_rad)) / g;
    if dive {
        m
    } else {
        -m
    }
}

/// Movable-mass position of the moment balance (docs/physics.md §6) for a glide at depth `z_m` with
/// engine state `engine_state`.
pub fn movable_mass_position_m(p: &Plant, theta: f64, alpha: f64, speed: f64, z_m: f64, engine_state: f64) -> f64 {
    let g = p.g_m_s2;
    let rho = p.water.density_kg_m3(z_m);
    let mp = p.mass_props(z_m, rho, p.water.gauge_pressure_pa(z_m), p.water.temperature_c(z_m), engine_state);
    let (v1, v3) = (speed * alpha.cos(), speed * alpha.sin());
    let m_dl = p.hydro.forces(speed, alpha, 0.0).moment_nm;
    let (st, ct) = theta.sin_cos();
    let sigma: f64 = mp.offsets.iter().map(|o| o.mass_kg * (o.r1_m * ct + o.r3_m * st)).sum();
    -p.r_p3_m * theta.tan() + ((p.m_f3_kg - p.m_f1_kg) * v1 * v3 + m_dl - g * sigma) / (p.m_mm_kg * g * ct)
}

fn finish(
    p: &Plant,
    theta: f64,
    alpha: f64,
    speed: f64,
    m0: f64,
    engine_state: f64,
    z_m: f64,
) -> Result<Trim, TrimError> {
    let r_p1 = movable_mass_position_m(p, theta, alpha, speed, z_m, engine_state);
    let mut t = Trim {
        theta_rad: theta,
        alpha_rad: alpha,
        xi_rad: theta - alpha,
        speed_m_s: speed,
        v1_m_s: speed * alpha.cos(),
        v3_m_s: speed * alpha.sin(),
        m0_kg: m0,
        r_p1_m: r_p1,
        engine_state,
        depth_m: z_m,
        max_real_eigenvalue: 0.0,
        max_abs_eigenvalue: 0.0,
        stable: false,
    };
    if ![t.alpha_rad, t.speed_m_s, t.m0_kg, t.r_p1_m, t.engine_state].iter().all(|x| x.is_finite()) {
        return Err(TrimError::NotFinite { theta_rad: theta, what: "no finite state" });
    }
    (t.max_real_eigenvalue, t.max_abs_eigenvalue) = eigenvalue_bounds(p, &t).ok_or(TrimError::NotFinite {
        theta_rad: theta,
        what: "no finite linearisation (its eigenvalues do not converge)",
    })?;
    t.stable = t.max_real_eigenvalue < 0.0;
    Ok(t)
}

/// Trim for glide-path angle `xi_rad` at speed `speed_m_s` and depth `z_m` (the Leonard–Graver
/// style specification). The engine state is the one giving the needed `m0` (not clamped).
pub fn trim_for_glide(p: &Plant, xi_rad: f64, speed_m_s: f64, z_m: f64) -> Result<Trim, TrimError> {
    let h = &p.hydro;
    let alpha = alpha_for_glide(h, xi_rad)
        .ok_or(TrimError::GlideAngle { xi_rad, min_abs_rad: min_glide_angle_rad(h, xi_rad < 0.0) })?;
    let m0 = net_mass_for_speed(h, alpha, speed_m_s, p.g_m_s2, xi_rad < 0.0);
    let es = p.engine_state_for_net_mass(z_m, m0);
    finish(p, xi_rad + alpha, alpha, speed_m_s, m0, es, z_m)
}

/// Trim for pitch `theta_rad` with the engine at `engine_state`, at depth `z_m` (the autopilot's
/// specification: a pitch setpoint and a ballast amount).
pub fn trim_for_pitch(p: &Plant, theta_rad: f64, engine_state: f64, z_m: f64) -> Result<Trim, TrimError> {
    let h = &p.hydro;
    let (xi, alpha) = glide_for_pitch(h, theta_rad)?;
    let m0 = p.net_mass_kg(z_m, engine_state);
    if m0 * theta_rad >= 0.0 {
        return Err(TrimError::NetMassSign { m0_kg: m0, theta_rad });
    }
    let speed = speed_for_net_mass(h, alpha, m0, p.g_m_s2);
    let _ = xi;
    finish(p, theta_rad, alpha, speed, m0, engine_state, z_m)
}

/// Largest real part and largest modulus of the eigenvalues of the linearised dynamics about
/// the trim, with the actuators held at the trim (numerical Jacobian in `theta, q, v1, v3`); None
/// when the linearisation is not finite or its eigenvalues do not converge
/// ([`super::linearisation::eigenvalues`]).
pub fn eigenvalue_bounds(p: &Plant, t: &Trim) -> Option<(f64, f64)> {
    let cmd = Commands::held(ShifterCommand::Fixed(t.r_p1_m), t.engine_state);
    let speed_scale = t.speed_m_s.max(1e-3);
    let jac = jacobian(
        p,
        &t.state(),
        &cmd,
        &[Coordinate::Pitch, Coordinate::PitchRate, Coordinate::V1, Coordinate::V3],
        &[1e-6 * 1.0, 1e-6 * 1.0, 1e-6 * speed_scale, 1e-6 * speed_scale],
    );
    let ev = super::linearisation::eigenvalues(jac)?;
    Some((ev.iter().map(|c| c.re).fold(f64::NEG_INFINITY, f64::max), ev.iter().map(|c| c.norm()).fold(0.0, f64::max)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::hydrodynamics::seed001_case;
    use crate::vehicles::UTP_HYDRO;

    /// docs/physics.md §6: the alpha root satisfies `tan(xi) = -D/L` with alpha opposite to xi, for
    /// dives and climbs; the shallowest attainable angle is where the root stops being real, and
    /// with `K_L0 != 0` it differs between dive and climb (upper sign for dives).
    #[test]
    fn alpha_root_and_attainable_angles_with_nonzero_k_l0() {
        for (name, h) in [("seed001 case 06", seed001_case(6).unwrap()), ("UTP", UTP_HYDRO)] {
            let (dive_min, climb_min) = (min_glide_angle_rad(&h, true), min_glide_angle_rad(&h, false));
            for (dive, xi_min) in [(true, dive_min), (false, climb_min)] {
                let sgn = if dive { -1.0 } else { 1.0 };
                assert!(alpha_for_glide(&h, sgn * xi_min * (1.0 - 1e-6)).is_none(), "{name} dive {dive}");
                assert!(alpha_for_glide(&h, sgn * xi_min * (1.0 + 1e-6)).is_some(), "{name} dive {dive}");
                for xi_abs in [xi_min * 1.01, 0.5, 1.2] {
                    let xi = sgn * xi_abs;
                    let a = alpha_for_glide(&h, xi).unwrap();
                    // opposite signs hold near the shallowest glide; on steep glides a nonzero K_L0
                    // can need alpha of the same sign (UTP dives at 69°: alpha -0.6°)
                    if xi_abs < 0.6 {
                        assert!(a * xi < 0.0, "{name}: alpha {a} for xi {xi}");
                    }
                    // the small root: the other root of K_D a² + K_L tan(xi) a + K_L0 tan(xi) + K_D0
                    let other = -h.k_l * xi.tan() / h.k_d - a;
                    assert!(a.abs() < other.abs(), "{name}: {a} vs {other}");
                    let (l, d) = (h.lift_coeff(a), h.drag_coeff(a));
                    assert!((xi.tan() + d / l).abs() < 1e-9 * (1.0 + xi.tan().abs()), "{name} xi {xi}");
                }
            }
            // K_L0 < 0 (seed 001) makes dives need the steeper minimum, K_L0 > 0 (UTP) climbs
            assert_eq!(dive_min > climb_min, h.k_l0 < 0.0, "{name}: {dive_min} vs {climb_min}");
        }
    }
}
