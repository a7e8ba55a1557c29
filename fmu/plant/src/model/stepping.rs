//! How [`Glider::step`] advances time (docs/physics.md §13): equal RK4 substeps, or the
//! error-controlled integrator's steps with the autopilot's switches located as events. Both end
//! every step in [`Glider::commit`]: the non-finite check, the flight envelope, then the
//! autopilot's phase logic.

use super::{Glider, Inputs, SimError, StepReport};
use crate::autopilot::Mode;
use crate::physics::dynamics::{Commands, State};
use crate::solver::adaptive::Failure;

/// The event search stops when the switch is bracketed this finely, per unit of tolerance:
/// 1 ms at the default tolerance of 1e-6.
pub const EVENT_TIME_PER_TOLERANCE_S: f64 = 1e3;

impl Glider {
    /// `n = ceil(dt / step_s)` equal RK4 substeps, the commands refreshed before each.
    pub(super) fn step_rk4(&mut self, dt_s: f64, inputs: &Inputs) -> Result<StepReport, SimError> {
        let n = crate::solver::substeps(dt_s, self.rk4_substep_s(inputs));
        let h = dt_s / n as f64;
        let t0 = self.time_s;
        let mut report = StepReport::default();
        for i in 0..n {
            let cmd = self.ap.commands(&self.aps, &self.plant, &self.state, inputs);
            let old = self.state;
            let s = crate::solver::rk4_step(&self.plant, &old, &cmd, h);
            self.commit(&old, s, &cmd, h, t0 + (i + 1) as f64 * h, &mut report)?;
        }
        self.time_s = t0 + dt_s;
        Ok(report)
    }

    /// The error-controlled steps up to `time_s + dt_s`, each as long as the tolerance allows
    /// (at most `solver.max_step`, ending at the communication point and at the end of the
    /// communication phase). A step inside which the autopilot's [`Mode`] changes (or the
    /// envelope is left) is cut back by bisection to just after the change, so the switch
    /// happens within `EVENT_TIME_PER_TOLERANCE_S · tolerance` of where it is crossed.
    pub(super) fn step_adaptive(&mut self, dt_s: f64, inputs: &Inputs) -> Result<StepReport, SimError> {
        let t_end = self.time_s + dt_s;
        let mut report = StepReport::default();
        let mut mode = self.ap.mode(&self.aps, &self.plant, &self.state, inputs);
        let t_start = self.time_s;
        for _ in 0..super::MAX_SOLVER_STEPS_PER_STEP {
            let remaining = t_end - self.time_s;
            let switch = self.ap.time_to_switch_s(&self.aps).filter(|t| *t > 1e-9);
            let h_max = remaining.min(switch.unwrap_or(f64::INFINITY));
            let (old, cmd) = (self.state, mode.commands);
            let (mut s, mut h) =
                self.adaptive.attempt(&self.plant, &old, &cmd, h_max, &self.limits).map_err(|f| self.failure(f))?;
            let timed = switch.is_some_and(|t| h >= t);
            if !timed && self.changes_mode(&old, &s, &cmd, h, &mode, inputs) {
                (s, h) = self.locate(&old, s, &cmd, h, &mode, inputs);
            }
            s.keep_energies_from_decreasing(&old);
            let last = h >= remaining;
            let time = if last { t_end } else { self.time_s + h };
            self.commit(&old, s, &cmd, h, time, &mut report)?;
            let next = self.ap.mode(&self.aps, &self.plant, &self.state, inputs);
            if next != mode {
                self.adaptive.invalidate();
            }
            mode = next;
            if last {
                return Ok(report);
            }
        }
        Err(SimError::TooManySolverSteps {
            time_s: t_start,
            end_s: t_end,
            phase: self.aps.phase.code(),
            tolerance: self.limits.tolerance,
        })
    }

    /// The state `s` after a step of `h_s` from `old` ends in another mode than `mode` (or out
    /// of the envelope, or not finite): the autopilot's logic run on a copy.
    fn changes_mode(&self, old: &State, s: &State, cmd: &Commands, h_s: f64, mode: &Mode, inputs: &Inputs) -> bool {
        if !s.is_finite() || self.envelope.check(s).is_some() {
            return true;
        }
        let (mut aps, mut edited) = (self.aps, *s);
        let cycles = self.ap.update(&mut aps, old, &mut edited, self.z_dot_m_s(s, cmd), h_s, self.time_s + h_s);
        cycles > 0 || self.ap.mode(&aps, &self.plant, &edited, inputs) != *mode
    }

    /// Bisect `(0, h_s]` for the shortest step from `old` that ends in a new mode, to within the
    /// event resolution; returns that step's state and length.
    fn locate(
        &mut self,
        old: &State,
        s: State,
        cmd: &Commands,
        h_s: f64,
        mode: &Mode,
        inputs: &Inputs,
    ) -> (State, f64) {
        let resolution = EVENT_TIME_PER_TOLERANCE_S * self.limits.tolerance;
        let (mut lo, mut hi, mut s_hi) = (0.0, h_s, s);
        while hi - lo > resolution {
            let mid = 0.5 * (lo + hi);
            match self.adaptive.trial(&self.plant, old, cmd, mid, &self.limits.scale) {
                Some(sm) if !self.changes_mode(old, &sm, cmd, mid, mode, inputs) => lo = mid,
                Some(sm) => (hi, s_hi) = (mid, sm),
                None => break,
            }
        }
        (s_hi, hi)
    }

    /// The ground vertical speed at `s` under `cmd` (zero while held at the surface), m/s.
    fn z_dot_m_s(&self, s: &State, cmd: &Commands) -> f64 {
        let c = self.plant.current.at(s.z_m, cmd.current_add_m_s);
        if cmd.hold {
            0.0
        } else {
            s.attitude().to_inertial(s.velocity_m_s())[2] + c.cz_m_s
        }
    }

    /// End a step of `h_s` from `old` to `s` at `time_s`: the non-finite check, the envelope, the
    /// autopilot's phase logic (which may edit the state), then the new state and time.
    fn commit(
        &mut self,
        old: &State,
        mut s: State,
        cmd: &Commands,
        h_s: f64,
        time_s: f64,
        report: &mut StepReport,
    ) -> Result<(), SimError> {
        if !s.is_finite() {
            return Err(SimError::NonFinite {
                time_s: self.time_s,
                phase: self.aps.phase.code(),
                what: format!("{s:?}"),
            });
        }
        if let Some(b) = self.envelope.check(&s) {
            let phase = self.aps.phase.code();
            self.state = s;
            self.time_s = time_s;
            return Err(SimError::Envelope { quantity: b.quantity, value: b.value, limit: b.limit, time_s, phase });
        }
        let z_dot = self.z_dot_m_s(&s, cmd);
        report.cycles_completed += self.ap.update(&mut self.aps, old, &mut s, z_dot, h_s, time_s);
        self.state = s;
        self.time_s = time_s;
        let own = [self.state.dr_north_m, self.state.dr_east_m];
        if let Some(e) = self.ap.route_failure(&self.aps, own, time_s) {
            return Err(e);
        }
        Ok(())
    }

    fn failure(&self, f: Failure) -> SimError {
        let phase = self.aps.phase.code();
        match f {
            Failure::StepTooSmall { h_s } => SimError::StepTooSmall {
                time_s: self.time_s,
                phase,
                h_s,
                min_step_s: self.cfg.solver.min_step_s,
                tolerance: self.cfg.solver.tolerance,
            },
            Failure::NonFinite => {
                SimError::NonFinite { time_s: self.time_s, phase, what: "a solver stage at the smallest step".into() }
            }
        }
    }
}
