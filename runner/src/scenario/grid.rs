//! The communication grid of a case: `t_k = start + k step` for `k < N`, and `t_N = stop`, with
//! the step count `N` decided once, when the plan is made, in floating point and checked
//! (docs/reliability.md, "Plans and time grids"). The step loop of one FMU and the master of a system both
//! walk this grid, so a run ends after exactly `N` steps at exactly the stop time, and a step
//! that would not advance time in doubles is refused before any case runs.
// The checks are written `!(x >= y)` on purpose: a NaN must fail them.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

/// A step must span at least this many times the spacing of doubles (the time resolution) at
/// the grid's largest |t|: then every step is represented to within 0.1 % of its length.
pub const MIN_STEP_RESOLUTIONS: f64 = 1000.0;

/// The stop time counts as reached by `start + N step` within this fraction of the step (or
/// within 4 resolutions of a double there, if that is more): a shorter remainder is not a step
/// of its own.
pub const END_TOLERANCE: f64 = 1e-9;

/// The spacing of doubles at `t` (the distance from |t| to the next larger double), s.
pub fn resolution_at(t: f64) -> f64 {
    let a = t.abs();
    if !a.is_finite() {
        return f64::INFINITY;
    }
    f64::from_bits(a.to_bits() + 1) - a
}

/// A planned communication grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub start_s: f64,
    pub stop_s: f64,
    pub step_s: f64,
    /// The number of communication steps, `N`.
    pub steps: u64,
    /// `stop - start` is a whole number of steps (to the tolerance): every step is `step_s`
    /// long; otherwise the last one is shorter.
    pub whole: bool,
}

/// Why a grid cannot be planned.
#[derive(Debug, Clone, PartialEq)]
pub enum GridError {
    /// Not `start < stop`, both finite, and `step` positive and finite.
    Bounds { start_s: f64, stop_s: f64, step_s: f64 },
    /// The step is below [`MIN_STEP_RESOLUTIONS`] resolutions of a double at `at_s`. This also
    /// bounds the step count: |t| / resolution is below 2^53, so a grid has fewer than 2^53 / 1000
    /// steps, and `k step` is exact in the integer `k`.
    Unrepresentable { start_s: f64, step_s: f64, at_s: f64, resolution_s: f64 },
}

impl std::fmt::Display for GridError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GridError::Bounds { start_s, stop_s, step_s } => write!(
                f,
                "the time grid needs finite start_time < stop_time and a positive finite step; got start_time \
                 {start_s:?}, stop_time {stop_s:?}, step {step_s:?}"
            ),
            GridError::Unrepresentable { start_s, step_s, at_s, resolution_s } => write!(
                f,
                "step {step_s:?} s cannot be represented from start_time {start_s:?} s: at t = {at_s:?} s doubles are \
                 {resolution_s:e} s apart (the time resolution there), and a step needs at least \
                 {MIN_STEP_RESOLUTIONS} of them ({:e} s); use a larger step or a start_time nearer 0",
                MIN_STEP_RESOLUTIONS * resolution_s
            ),
        }
    }
}

impl Grid {
    /// Plans the grid from `start_s` to `stop_s` in steps of `step_s`.
    pub fn new(start_s: f64, stop_s: f64, step_s: f64) -> Result<Grid, GridError> {
        // Written so that a NaN fails it.
        let valid = start_s.is_finite() && stop_s.is_finite() && stop_s > start_s && step_s > 0.0 && step_s.is_finite();
        if !valid {
            return Err(GridError::Bounds { start_s, stop_s, step_s });
        }
        let at_s = start_s.abs().max(stop_s.abs());
        let resolution_s = resolution_at(at_s);
        if !(step_s >= MIN_STEP_RESOLUTIONS * resolution_s) {
            return Err(GridError::Unrepresentable { start_s, step_s, at_s, resolution_s });
        }
        let n = (stop_s - start_s) / step_s;
        let tolerance = Self::tolerance(step_s, resolution_s);
        let rounded = n.round();
        let whole = rounded >= 1.0 && (stop_s - (start_s + rounded * step_s)).abs() <= tolerance;
        let steps = if whole { rounded } else { n.ceil().max(1.0) };
        Ok(Grid { start_s, stop_s, step_s, steps: steps as u64, whole })
    }

    fn tolerance(step_s: f64, resolution_s: f64) -> f64 {
        (END_TOLERANCE * step_s).max(4.0 * resolution_s)
    }

    /// How near two times on this grid count as the same time, s: [`END_TOLERANCE`] of the step
    /// (at least 4 resolutions of a double at the grid's largest |t|).
    pub fn tolerance_s(&self) -> f64 {
        Self::tolerance(self.step_s, resolution_at(self.start_s.abs().max(self.stop_s.abs())))
    }

    /// The communication point `t_k`: the stop time for `k >= N`.
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.steps {
            self.stop_s
        } else {
            self.start_s + k as f64 * self.step_s
        }
    }

    /// Is `a` at or before `b`, to the grid's tolerance (an event at `a` is due at point `b`)?
    pub fn at_or_before(&self, a: f64, b: f64) -> bool {
        a <= b + self.tolerance_s()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_whole_number_of_steps_ends_at_the_stop_time() {
        let g = Grid::new(0.0, 1.0, 0.1).unwrap();
        assert_eq!((g.steps, g.whole), (10, true));
        assert_eq!(g.time(10), 1.0);
        assert_eq!(g.time(3), 0.30000000000000004);
        // A remainder above the tolerance is a last, shorter step.
        let g = Grid::new(0.0, 1.05, 0.1).unwrap();
        assert_eq!((g.steps, g.whole), (11, false));
        assert_eq!(g.time(11), 1.05);
    }

    #[test]
    fn epoch_times_keep_every_step() {
        // At 1.7e9 s, 1e-9 |t| is 1.7 s: three 0.5 s steps were once taken as "at the stop".
        let g = Grid::new(1.7e9, 1.7e9 + 10.0, 0.5).unwrap();
        assert_eq!((g.steps, g.whole), (20, true));
        for k in 0..g.steps {
            assert!(g.time(k + 1) > g.time(k), "step {k} does not advance time");
        }
    }

    #[test]
    fn steps_below_the_resolution_are_refused() {
        let e = Grid::new(1e12, 1e12 + 1.0, 1e-5).unwrap_err();
        assert!(matches!(e, GridError::Unrepresentable { resolution_s, .. } if resolution_s == 1.220703125e-4));
        assert!(e.to_string().contains("1.220703125e-4 s apart"), "{e}");
        // The smallest accepted step there: 1000 resolutions.
        assert!(Grid::new(1e12, 1e12 + 10.0, 0.123).is_ok());
        assert!(Grid::new(1e12, 1e12 + 10.0, 0.12).is_err());
    }

    #[test]
    fn absurd_grids_are_refused_in_floating_point() {
        // A 300-digit step count: its step is far below the resolution at 1e300.
        assert!(matches!(Grid::new(0.0, 1e300, 1e-300), Err(GridError::Unrepresentable { .. })));
        assert!(matches!(Grid::new(0.0, 1.0, f64::NAN), Err(GridError::Bounds { .. })));
        assert!(matches!(Grid::new(f64::NAN, 1.0, 0.1), Err(GridError::Bounds { .. })));
        assert!(matches!(Grid::new(1.0, 1.0, 0.1), Err(GridError::Bounds { .. })));
    }
}
