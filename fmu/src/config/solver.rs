//! Integrator (docs/physics.md §13): the largest substep the host allows, validated here, and
//! the substep the plant's fastest mode allows.

use super::checks::in_range;
use super::cross::Operating;
use super::ConfigError;
use crate::physics::dynamics::Plant;
use crate::pitch_control::Design;
pub use crate::solver::SolverKind;

/// Integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverConfig {
    pub kind: SolverKind,
    /// Largest internal substep, s.
    pub step_s: f64,
}

/// Default internal substep, s (see `fmu/tests/convergence.rs`).
pub const DEFAULT_STEP_S: f64 = 0.5;

/// RK4's stability limit on `step · |λ|` (2.78 on the real axis), with a margin for
/// transients faster than the trims (the speed-proportional damping stiffens with speed).
pub const RK4_STABLE_STEP_TIMES_RATE: f64 = 1.5;

impl Default for SolverConfig {
    fn default() -> Self {
        SolverConfig { kind: SolverKind::Rk4, step_s: DEFAULT_STEP_S }
    }
}

/// Check the host's largest substep.
pub fn validate(s: &SolverConfig) -> Result<(), ConfigError> {
    in_range("solver.step", s.step_s, 1e-4, 100.0, "1e-4..=100 s")?;
    Ok(())
}

/// The substep (docs/physics.md §13): explicit RK4 is stable for `step · |λ| ≲ 2.78`, so the
/// substep is at most [`RK4_STABLE_STEP_TIMES_RATE`] over the fastest mode of the trims, the
/// pitch loop and the actuator laws (rate ≈ err/tau near the target); `solver.step_s` is the
/// largest substep the host allows.
pub fn substep_s(s: &SolverConfig, plant: &Plant, op: &Operating, pitch_loop: &Design) -> f64 {
    let fastest = [
        op.t_dive.max_abs_eigenvalue,
        op.t_climb.max_abs_eigenvalue,
        op.first.max_abs_eigenvalue,
        pitch_loop.poles.max_abs_1_s,
        1.0 / plant.shifter.tau_s,
        1.0 / plant.engine.tau_s(),
    ]
    .into_iter()
    .fold(0.0, f64::max);
    s.step_s.min(RK4_STABLE_STEP_TIMES_RATE / fastest)
}
