//! Integrators on the plain `Copy` state (docs/physics.md §13), the commands held over each
//! step (the autopilot updates them between steps):
//!
//! - [`SolverKind::Rk4`]: classical fixed-step RK4. `Glider::step` splits an FMU step `dt` into
//!   `n = ceil(dt / step_s)` equal substeps, so results are deterministic and independent of how
//!   a master chops time as long as the substep length is the same.
//! - [`SolverKind::Rosenbrock`]: the linearly implicit ROS34PW2 ([`rosenbrock`]) with its
//!   embedded error estimate ([`control`]), its steps limited by the tolerance and not by the
//!   fast pitch mode, the autopilot's phase switches and the actuator limits located as events
//!   between steps.

pub mod adaptive;
pub mod control;
pub mod rosenbrock;

use crate::physics::dynamics::{Commands, Plant, State};

/// Integrator choice; the `i32` code is the FMU parameter `solver.kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SolverKind {
    /// Classical 4th-order Runge–Kutta, fixed step.
    Rk4 = 0,
    /// ROS34PW2, error-controlled steps, events located.
    #[default]
    Rosenbrock = 1,
}

impl SolverKind {
    pub fn code(self) -> i32 {
        self as i32
    }
    pub fn from_code(c: i32) -> Option<SolverKind> {
        [SolverKind::Rk4, SolverKind::Rosenbrock].get(usize::try_from(c).ok()?).copied()
    }
}

/// One RK4 step of length `h_s` with `cmd` held.
#[inline]
pub fn rk4_step(p: &Plant, s: &State, cmd: &Commands, h_s: f64) -> State {
    let (k1, _) = p.derivative(s, cmd);
    let (k2, _) = p.derivative(&s.add_scaled(&k1, 0.5 * h_s), cmd);
    let (k3, _) = p.derivative(&s.add_scaled(&k2, 0.5 * h_s), cmd);
    let (k4, _) = p.derivative(&s.add_scaled(&k3, h_s), cmd);
    let (a, b1, b2, b3, b4) = (s.to_array(), k1.to_array(), k2.to_array(), k3.to_array(), k4.to_array());
    let mut r = [0.0; crate::physics::dynamics::STATE_LEN];
    for i in 0..r.len() {
        r[i] = a[i] + h_s / 6.0 * (b1[i] + 2.0 * b2[i] + 2.0 * b3[i] + b4[i]);
    }
    State::from_array(&r)
}

/// Number of equal substeps for an interval `dt_s` with maximum substep `step_s`.
pub fn substeps(dt_s: f64, step_s: f64) -> u64 {
    let n = (dt_s / step_s * (1.0 - 1e-12)).ceil();
    if n < 1.0 {
        1
    } else {
        n as u64
    }
}
