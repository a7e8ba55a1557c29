//! Integrator (docs/physics.md §13): the kind, RK4's largest substep and the error-controlled
//! integrator's tolerance and step bounds, validated here, and the substep the plant's fastest
//! mode allows RK4.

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
    /// RK4: largest internal substep, s.
    pub step_s: f64,
    /// Error-controlled integrator: tolerance of the local error (relative for large state
    /// components, absolute in units of each component's scale for small ones).
    pub tolerance: f64,
    /// Error-controlled integrator: the smallest step the error control may take (a step to a
    /// communication point or an event may be shorter), s.
    pub min_step_s: f64,
    /// Error-controlled integrator: the largest step, s.
    pub max_step_s: f64,
}

/// Default internal substep, s (see `fmu/tests/convergence.rs`).
pub const DEFAULT_STEP_S: f64 = 0.5;
/// Default tolerance of the error-controlled integrator (see `fmu/tests/convergence.rs`).
pub const DEFAULT_TOLERANCE: f64 = 1e-5;
/// Default smallest and largest step of the error-controlled integrator, s.
pub const DEFAULT_MIN_STEP_S: f64 = 1e-6;
pub const DEFAULT_MAX_STEP_S: f64 = 100.0;

/// RK4's stability limit on `step · |λ|` (2.78 on the real axis), with a margin for
/// transients faster than the trims (the speed-proportional damping stiffens with speed).
pub const RK4_STABLE_STEP_TIMES_RATE: f64 = 1.5;

impl Default for SolverConfig {
    fn default() -> Self {
        SolverConfig {
            kind: SolverKind::Rosenbrock,
            step_s: DEFAULT_STEP_S,
            tolerance: DEFAULT_TOLERANCE,
            min_step_s: DEFAULT_MIN_STEP_S,
            max_step_s: DEFAULT_MAX_STEP_S,
        }
    }
}

/// Check the host's largest substep, the tolerance and the step bounds (all of them, whichever
/// kind is chosen, so that a bad value is reported where it was set).
pub fn validate(s: &SolverConfig) -> Result<(), ConfigError> {
    in_range("solver.step", s.step_s, 1e-4, 100.0, "1e-4..=100 s")?;
    in_range("solver.tolerance", s.tolerance, 1e-12, 1e-2, "a finite value in 1e-12..=1e-2")?;
    in_range("solver.max_step", s.max_step_s, 1e-3, 1e4, "1e-3..=1e4 s")?;
    let allowed = format!("1e-12 s up to solver.max_step = {} s", s.max_step_s);
    in_range("solver.min_step", s.min_step_s, 1e-12, s.max_step_s, &allowed)?;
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
