//! Step-size control for the error-controlled integrator (docs/physics.md §13): the weighted RMS
//! norm of the local error estimate and the step-size update of an embedded pair
//! (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4).

use crate::physics::dynamics::{State, ACCUMULATORS, CONTROLLED_LEN, PLANAR_LEN, STATE_LEN};

/// Safety factor on the step the error estimate predicts.
pub const SAFETY: f64 = 0.9;
/// Largest growth and shrink of the step from one step to the next.
pub const MAX_GROWTH: f64 = 2.0;
pub const MIN_SHRINK: f64 = 0.2;

/// The magnitude each state component is measured in, for its absolute tolerance
/// (`tolerance × scale`) and its difference quotient: 1 m of position, 0.1 rad of pitch,
/// 0.01 rad/s of pitch rate, 0.1 m/s of speed, 1 cm of movable mass, the engine's full range,
/// 0.1 rad·s of PID integral and 1 J of energy; of the lateral ones 1 m of east position, 0.1 rad
/// of roll and heading, 0.1 m/s of sway, 0.1 rad/s of roll and yaw rate, a tenth of the roll
/// actuator's travel and 0.1 rad of rudder.
pub fn component_scales(engine_range: f64, roll_range: f64) -> [f64; STATE_LEN] {
    let s = State {
        x_m: 1.0,
        z_m: 1.0,
        theta_rad: 0.1,
        q_rad_s: 0.1,
        v1_m_s: 0.1,
        v3_m_s: 0.1,
        r_p1_m: 0.01,
        engine: engine_range,
        pid_integral_rad_s: 1.0,
        pump_j: 10.0,
        valve_j: 10.0,
        movable_mass_j: 10.0,
        hotel_j: 10.0,
        communication_j: 10.0,
        y_m: 1.0,
        phi_rad: 0.1,
        psi_rad: 0.1,
        v2_m_s: 0.1,
        p_rad_s: 0.1,
        r_rad_s: 0.1,
        roll_actuator: roll_range,
        rudder_rad: 0.1,
        dr_north_m: 1.0,
        dr_east_m: 1.0,
        water_path_m: 1.0,
    };
    s.to_array()
}

/// Weighted RMS norm of the error estimate `err`: component `i` measured against
/// `tol · (scale_i + size_i)`, so the tolerance is relative for large components and absolute
/// (in units of the scale) for small ones. `size_i` is `max(|y0_i|, |y1_i|)`, except for the
/// accumulators ([`ACCUMULATORS`]: position and energies), where it is what the step adds,
/// `|y1_i − y0_i|`: measured against their running totals, a mission's later steps could each
/// err by `tol` of everything spent so far. The dead-reckoned position is not measured
/// ([`CONTROLLED_LEN`]). A step is accepted when the norm is ≤ 1.
pub fn error_norm(err: &[f64], y0: &State, y1: &State, tol: f64, scale: &[f64; STATE_LEN]) -> f64 {
    let (a, b) = (y0.to_array(), y1.to_array());
    let mut size: [f64; STATE_LEN] = std::array::from_fn(|i| a[i].abs().max(b[i].abs()));
    for i in ACCUMULATORS {
        size[i] = (b[i] - a[i]).abs();
    }
    let sum: f64 = (0..CONTROLLED_LEN).map(|i| (err[i] / (tol * (scale[i] + size[i]))).powi(2)).sum();
    (sum / PLANAR_LEN as f64).sqrt()
}

/// The next step from a step `h_s` whose error norm was `norm`, for an embedded solution of
/// order `q`: `h · SAFETY · norm^{−1/(q+1)}`, the change bounded to `[MIN_SHRINK, MAX_GROWTH]`.
pub fn next_step(h_s: f64, norm: f64, q: i32) -> f64 {
    let factor = if norm > 0.0 { SAFETY * norm.powf(-1.0 / (q as f64 + 1.0)) } else { MAX_GROWTH };
    h_s * factor.clamp(MIN_SHRINK, MAX_GROWTH)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_is_relative_for_large_and_absolute_for_small_components() {
        let scale = component_scales(1e-3, 0.1);
        let y = State { z_m: 1000.0, ..State::default() };
        let one = 1.0 / (PLANAR_LEN as f64).sqrt();
        // an error of tol × (1 + 1000) m in the depth alone: norm 1/√N
        let mut err = [0.0; STATE_LEN];
        err[1] = 1e-6 * 1001.0;
        let n = error_norm(&err, &y, &y, 1e-6, &scale);
        assert!((n - one).abs() < 1e-12, "{n}");
        // the same error in the movable mass (scale 1 cm, value 0) is 1e5 times larger
        let mut err2 = [0.0; STATE_LEN];
        err2[6] = 1e-6 * 1001.0;
        let n2 = error_norm(&err2, &y, &y, 1e-6, &scale);
        assert!((n2 / n - 1001.0 / 0.01).abs() < 1e-6, "{n2} / {n}");
    }

    #[test]
    fn accumulators_are_measured_against_what_the_step_adds() {
        let scale = component_scales(1e-3, 0.1);
        let y0 = State { x_m: 1000.0, pump_j: 5e4, ..State::default() };
        let y1 = State { x_m: 1003.0, pump_j: 5e4 + 90.0, ..State::default() };
        let one = 1.0 / (PLANAR_LEN as f64).sqrt();
        // x: tol × (1 m + the 3 m added), not tol × 1003 m
        let mut err = [0.0; STATE_LEN];
        err[0] = 1e-6 * 4.0;
        assert!((error_norm(&err, &y0, &y1, 1e-6, &scale) - one).abs() < 1e-12);
        // pump energy: tol × (10 J + the 90 J added)
        let mut err = [0.0; STATE_LEN];
        err[9] = 1e-6 * 100.0;
        assert!((error_norm(&err, &y0, &y1, 1e-6, &scale) - one).abs() < 1e-12);
    }

    #[test]
    fn step_update_follows_the_order_and_its_bounds() {
        // norm 1/8 with q = 2: factor 0.9 · 2
        assert!((next_step(1.0, 0.125, 2) - 1.8).abs() < 1e-12);
        // a huge error shrinks by at most MIN_SHRINK, a zero one grows by MAX_GROWTH
        assert_eq!(next_step(1.0, 1e12, 2), MIN_SHRINK);
        assert_eq!(next_step(1.0, 0.0, 2), MAX_GROWTH);
    }
}
