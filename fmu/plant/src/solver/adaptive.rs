//! The error-controlled integrator's steps (docs/physics.md §13): ROS34PW2 ([`super::rosenbrock`])
//! under the step-size control of [`super::control`], with one Jacobian kept over many steps.
//! What it carries from one step to the next ([`Adaptive`]) is part of the saved FMU state, so a
//! restored instance takes exactly the steps the original would have taken.

use super::control::{error_norm, next_step, MIN_SHRINK};
use super::rosenbrock::{self, Factored, Matrix, EMBEDDED_ORDER};
use crate::physics::dynamics::{Commands, Plant, State, STATE_LEN};

/// A Jacobian is recomputed after this many accepted steps (and after every event and every
/// rejected step taken with an older one). A W-method keeps its order with any Jacobian; a
/// fresh one keeps its stability where the dynamics change along the glide.
pub const JACOBIAN_MAX_AGE: u32 = 32;

/// The step-size and Jacobian carried between steps.
#[derive(Clone, Debug, Default)]
pub struct Adaptive {
    /// The step the error control proposes next, s.
    pub h_next_s: f64,
    /// The last step taken, s (0 before the first).
    pub last_step_s: f64,
    /// The Jacobian in use and the number of steps accepted with it.
    pub jacobian: Option<Matrix>,
    pub jacobian_age: u32,
    /// The factors of `I − h γ J` for the last step length (recomputed from the Jacobian and
    /// the step, so not saved).
    factored: Option<Factored>,
    /// What the integrator has done since it was made or restored (diagnostics, not saved).
    pub counts: Counts,
}

/// Steps accepted and rejected and Jacobians evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    pub accepted: u64,
    pub rejected: u64,
    pub jacobians: u64,
}

/// The bounds and tolerance of the error control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub tolerance: f64,
    pub min_step_s: f64,
    pub max_step_s: f64,
    pub scale: [f64; STATE_LEN],
}

/// The error control cannot go on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// The step the error control needs is below `min_step_s`.
    StepTooSmall { h_s: f64 },
    /// A stage stayed non-finite down to the smallest step.
    NonFinite,
}

impl Adaptive {
    /// A fresh integrator whose first step is `h0_s`.
    pub fn new(h0_s: f64) -> Adaptive {
        Adaptive { h_next_s: h0_s, ..Adaptive::default() }
    }

    /// Forget the Jacobian (the commands changed).
    pub fn invalidate(&mut self) {
        self.jacobian = None;
        self.factored = None;
    }

    fn jacobian(&mut self, p: &Plant, s: &State, cmd: &Commands, scale: &[f64; STATE_LEN]) -> Matrix {
        if self.jacobian.is_none() || self.jacobian_age >= JACOBIAN_MAX_AGE {
            self.jacobian = Some(rosenbrock::jacobian(p, s, cmd, scale));
            self.jacobian_age = 0;
            self.counts.jacobians += 1;
            self.factored = None;
        }
        self.jacobian.unwrap_or_else(Matrix::zeros)
    }

    /// One step of exactly `h_s` without error control (the event search), `None` if it fails.
    pub fn trial(&mut self, p: &Plant, s: &State, cmd: &Commands, h_s: f64, scale: &[f64; STATE_LEN]) -> Option<State> {
        let j = self.jacobian(p, s, cmd, scale);
        let m = rosenbrock::factor(&j, h_s)?;
        rosenbrock::step(p, s, cmd, &j, &m).map(|(y1, _)| y1)
    }

    /// The longest step up to `h_max_s` (and `max_step_s`) the error control accepts from `s`:
    /// the new state and the step taken. Updates the proposal for the next step; a step
    /// shortened to `h_max_s` (a communication point or a switch time) and accepted at once
    /// does not lower it.
    pub fn attempt(
        &mut self,
        p: &Plant,
        s: &State,
        cmd: &Commands,
        h_max_s: f64,
        lim: &Limits,
    ) -> Result<(State, f64), Failure> {
        self.h_next_s = self.h_next_s.min(lim.max_step_s);
        let shortened = self.h_next_s > h_max_s;
        let mut h = self.h_next_s.min(h_max_s);
        let mut rejected = false;
        loop {
            let j = self.jacobian(p, s, cmd, &lim.scale);
            let m = match self.factored.take() {
                Some(m) if m.h_s == h => Some(m),
                _ => rosenbrock::factor(&j, h),
            };
            let result = m.as_ref().and_then(|m| rosenbrock::step(p, s, cmd, &j, m));
            self.factored = m;
            let norm = result.as_ref().map(|(y1, err)| error_norm(err.as_slice(), s, y1, lim.tolerance, &lim.scale));
            match (result, norm) {
                (Some((y1, _)), Some(norm)) if norm <= 1.0 => {
                    // no growth straight after a rejection (Hairer, Nørsett & Wanner, §II.4)
                    let proposal = next_step(h, norm, EMBEDDED_ORDER);
                    let proposal = if rejected { proposal.min(h) } else { proposal };
                    self.h_next_s =
                        if shortened && !rejected { proposal.max(self.h_next_s) } else { proposal }.min(lim.max_step_s);
                    self.jacobian_age += 1;
                    self.counts.accepted += 1;
                    self.last_step_s = h;
                    return Ok((y1, h));
                }
                (result, norm) => {
                    let fresh = self.jacobian_age == 0;
                    let shrunk = match norm {
                        Some(n) if result.is_some() && n.is_finite() => next_step(h, n, EMBEDDED_ORDER).min(h),
                        _ => h * MIN_SHRINK,
                    };
                    if shrunk < lim.min_step_s {
                        return Err(if result.is_some() {
                            Failure::StepTooSmall { h_s: shrunk }
                        } else {
                            Failure::NonFinite
                        });
                    }
                    if !fresh {
                        self.jacobian = None; // retry with a Jacobian of this state
                    }
                    h = shrunk;
                    rejected = true;
                    self.counts.rejected += 1;
                }
            }
        }
    }
}
