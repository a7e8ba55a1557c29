//! Bounded Nelder–Mead simplex search with batched (parallel) evaluations.
//!
//! The method is the classic Nelder–Mead (1965) with the standard coefficients
//! (reflection 1, expansion 2, contraction ½, shrink ½; Lagarias et al. 1998 ordering rules).
//! Bounds are handled by searching in the unit cube `u ∈ [0,1]^n` (`x = lo + u (hi - lo)`) and
//! projecting every trial point onto it, so every evaluation is feasible with respect to the
//! parameter bounds. Metric constraints are the caller's business (see the penalty in
//! `optimize.rs`); a failed evaluation is `f64::INFINITY` and is simply worse than any other.
//!
//! Parallelism where the method allows it: the initial simplex (n + 1 points) is evaluated as one
//! batch, and each iteration evaluates its reflection, expansion and both contractions as one batch
//! of four (speculatively: the sequential decision rule then picks among them, so the search path
//! is exactly that of the sequential method, only the evaluation count grows), and a shrink
//! evaluates its n new points as one batch. The result is independent of the thread count.

/// Search settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Stop after this many objective evaluations (the speculative ones included).
    pub max_evaluations: usize,
    /// Stop when the simplex spans less than this in every unit-cube coordinate
    /// and the objective values differ by less than `f_tolerance`.
    pub x_tolerance: f64,
    /// See `x_tolerance` (absolute, in objective units).
    pub f_tolerance: f64,
    /// Edge of the initial simplex, as a fraction of each parameter's range.
    pub initial_step: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { max_evaluations: 200, x_tolerance: 1e-4, f_tolerance: 1e-9, initial_step: 0.15 }
    }
}

/// Outcome of a search (minimisation).
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Best point found, in parameter units.
    pub x: Vec<f64>,
    /// Objective value at `x`.
    pub f: f64,
    /// Objective evaluations spent.
    pub evaluations: usize,
    /// Simplex iterations done.
    pub iterations: usize,
    /// Whether the tolerances were met (false: the evaluation budget ran out).
    pub converged: bool,
}

/// Box bounds; `lo[i] < hi[i]` for every parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
}

impl Bounds {
    fn to_x(&self, u: &[f64]) -> Vec<f64> {
        u.iter().zip(self.lo.iter().zip(&self.hi)).map(|(u, (lo, hi))| lo + u.clamp(0.0, 1.0) * (hi - lo)).collect()
    }
    fn to_u(&self, x: &[f64]) -> Vec<f64> {
        x.iter().zip(self.lo.iter().zip(&self.hi)).map(|(x, (lo, hi))| ((x - lo) / (hi - lo)).clamp(0.0, 1.0)).collect()
    }
}

fn project(u: Vec<f64>) -> Vec<f64> {
    u.into_iter().map(|v| v.clamp(0.0, 1.0)).collect()
}

fn affine(a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
    // a + t (b - a)
    project(a.iter().zip(b).map(|(a, b)| a + t * (b - a)).collect())
}

/// Minimises `f` over `bounds` starting from `x0`. `evaluate` receives a batch of points (in
/// parameter units) and returns their objective values in the same order; it may evaluate them in
/// parallel. Non-finite values are treated as +∞.
pub fn minimize<E>(mut evaluate: E, x0: &[f64], bounds: &Bounds, settings: &Settings) -> Outcome
where
    E: FnMut(&[Vec<f64>]) -> Vec<f64>,
{
    let n = x0.len();
    let mut evaluations = 0usize;
    let mut eval = |us: &[Vec<f64>], evaluations: &mut usize| -> Vec<f64> {
        let xs: Vec<Vec<f64>> = us.iter().map(|u| bounds.to_x(u)).collect();
        *evaluations += xs.len();
        evaluate(&xs).into_iter().map(|v| if v.is_finite() { v } else { f64::INFINITY }).collect()
    };
    // Initial simplex: x0 and one step along each axis (stepping inward at an upper bound).
    let u0 = bounds.to_u(x0);
    let mut simplex: Vec<Vec<f64>> = vec![u0.clone()];
    for i in 0..n {
        let mut u = u0.clone();
        u[i] = if u[i] + settings.initial_step <= 1.0 {
            u[i] + settings.initial_step
        } else {
            u[i] - settings.initial_step
        };
        simplex.push(u);
    }
    let mut values = eval(&simplex, &mut evaluations);
    let mut iterations = 0usize;
    let mut converged = false;
    while evaluations < settings.max_evaluations {
        // Order: best first; ties keep insertion order (stable sort), so the path is deterministic.
        let mut order: Vec<usize> = (0..=n).collect();
        order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        simplex = order.iter().map(|&i| simplex[i].clone()).collect();
        values = order.iter().map(|&i| values[i]).collect();
        let span = (0..n)
            .map(|j| {
                simplex.iter().map(|p| p[j]).fold(f64::NEG_INFINITY, f64::max)
                    - simplex.iter().map(|p| p[j]).fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        let fspread = values[n] - values[0];
        if span < settings.x_tolerance && fspread.abs() < settings.f_tolerance.max(0.0) + f64::EPSILON * values[0].abs()
        {
            converged = true;
            break;
        }
        iterations += 1;
        let centroid: Vec<f64> = (0..n).map(|j| simplex[..n].iter().map(|p| p[j]).sum::<f64>() / n as f64).collect();
        let worst = simplex[n].clone();
        // Candidates: reflection (t = -1 from the centroid toward the worst), expansion (-2),
        // outside contraction (-½), inside contraction (+½).
        let cands = vec![
            affine(&centroid, &worst, -1.0),
            affine(&centroid, &worst, -2.0),
            affine(&centroid, &worst, -0.5),
            affine(&centroid, &worst, 0.5),
        ];
        let fc = eval(&cands, &mut evaluations);
        let (fr, fe, foc, fic) = (fc[0], fc[1], fc[2], fc[3]);
        let replace = if fr < values[0] {
            Some(if fe < fr { (cands[1].clone(), fe) } else { (cands[0].clone(), fr) })
        } else if fr < values[n - 1] {
            Some((cands[0].clone(), fr))
        } else if fr < values[n] {
            if foc <= fr {
                Some((cands[2].clone(), foc))
            } else {
                None
            }
        } else if fic < values[n] {
            Some((cands[3].clone(), fic))
        } else {
            None
        };
        match replace {
            Some((p, v)) => {
                simplex[n] = p;
                values[n] = v;
            }
            None => {
                // Shrink toward the best vertex.
                let best = simplex[0].clone();
                let shrunk: Vec<Vec<f64>> = simplex[1..].iter().map(|p| affine(&best, p, 0.5)).collect();
                let fs = eval(&shrunk, &mut evaluations);
                for (i, (p, v)) in shrunk.into_iter().zip(fs).enumerate() {
                    simplex[i + 1] = p;
                    values[i + 1] = v;
                }
            }
        }
    }
    let best = (0..=n).min_by(|&a, &b| values[a].total_cmp(&values[b])).unwrap_or(0);
    Outcome { x: bounds.to_x(&simplex[best]), f: values[best], evaluations, iterations, converged }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rosenbrock(x: &[f64]) -> f64 {
        (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2)
    }

    #[test]
    fn finds_the_rosenbrock_minimum() {
        let b = Bounds { lo: vec![-2.0, -1.0], hi: vec![2.0, 3.0] };
        let s = Settings { max_evaluations: 4000, x_tolerance: 1e-7, f_tolerance: 1e-14, initial_step: 0.2 };
        let out = minimize(|xs| xs.iter().map(|x| rosenbrock(x)).collect(), &[-1.2, 1.0], &b, &s);
        assert!(out.converged, "{out:?}");
        assert!((out.x[0] - 1.0).abs() < 1e-4 && (out.x[1] - 1.0).abs() < 1e-4, "{out:?}");
    }

    #[test]
    fn respects_bounds_when_the_minimum_is_outside() {
        // Unconstrained minimum at (3, -3); box [0,1]x[0,1] → constrained minimum at (1, 0).
        let b = Bounds { lo: vec![0.0, 0.0], hi: vec![1.0, 1.0] };
        let mut seen_outside = false;
        let out = minimize(
            |xs| {
                xs.iter()
                    .map(|x| {
                        seen_outside |= x.iter().any(|v| !(0.0..=1.0).contains(v));
                        (x[0] - 3.0).powi(2) + (x[1] + 3.0).powi(2)
                    })
                    .collect()
            },
            &[0.5, 0.5],
            &b,
            &Settings::default(),
        );
        assert!(!seen_outside);
        assert!((out.x[0] - 1.0).abs() < 1e-3 && out.x[1].abs() < 1e-3, "{out:?}");
    }

    #[test]
    fn failed_evaluations_are_avoided() {
        // f is undefined (NaN) for x > 0.6: the search must end in the defined region at 0.6-.
        let b = Bounds { lo: vec![0.0], hi: vec![1.0] };
        let out = minimize(
            |xs| xs.iter().map(|x| if x[0] > 0.6 { f64::NAN } else { -x[0] }).collect(),
            &[0.1],
            &b,
            &Settings::default(),
        );
        assert!(out.x[0] <= 0.6 && out.x[0] > 0.59, "{out:?}");
    }

    #[test]
    fn batch_sizes_follow_the_method() {
        let b = Bounds { lo: vec![0.0; 3], hi: vec![1.0; 3] };
        let mut sizes = Vec::new();
        let _ = minimize(
            |xs| {
                sizes.push(xs.len());
                xs.iter().map(|x| x.iter().map(|v| (v - 0.3).powi(2)).sum()).collect()
            },
            &[0.9, 0.9, 0.9],
            &b,
            &Settings { max_evaluations: 60, ..Settings::default() },
        );
        assert_eq!(sizes[0], 4);
        assert!(sizes[1..].iter().all(|&s| s == 4 || s == 3), "{sizes:?}");
    }
}
