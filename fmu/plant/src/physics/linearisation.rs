//! Linearisation of the plant about a state (docs/physics.md §6 for the trim's stability, §11 for
//! the pitch loop's design): the Jacobian of [`Plant::derivative`] itself, by central
//! differences, in the state coordinates a caller names, with the commands held.

use nalgebra::SMatrix;

use super::dynamics::{Commands, Plant, State};

/// A coordinate of the state the linearisation perturbs (and whose rate it reads).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinate {
    Pitch,
    PitchRate,
    V1,
    V3,
    MovableMass,
    PidIntegral,
}

impl Coordinate {
    /// This coordinate of `s`.
    pub fn of(self, s: &State) -> f64 {
        match self {
            Coordinate::Pitch => s.theta_rad,
            Coordinate::PitchRate => s.q_rad_s,
            Coordinate::V1 => s.v1_m_s,
            Coordinate::V3 => s.v3_m_s,
            Coordinate::MovableMass => s.r_p1_m,
            Coordinate::PidIntegral => s.pid_integral_rad_s,
        }
    }
    fn add(self, s: &mut State, d: f64) {
        match self {
            Coordinate::Pitch => s.theta_rad += d,
            Coordinate::PitchRate => s.q_rad_s += d,
            Coordinate::V1 => s.v1_m_s += d,
            Coordinate::V3 => s.v3_m_s += d,
            Coordinate::MovableMass => s.r_p1_m += d,
            Coordinate::PidIntegral => s.pid_integral_rad_s += d,
        }
    }
}

/// `J[i][j] = (f_i(x + h_j e_j) − f_i(x − h_j e_j)) / (2 h_j)` over the coordinates `coords`
/// (each perturbed by its step `steps_j`) of the right-hand side at `base` under `cmd`.
pub fn jacobian<const N: usize>(
    p: &Plant,
    base: &State,
    cmd: &Commands,
    coords: &[Coordinate; N],
    steps: &[f64; N],
) -> SMatrix<f64, N, N> {
    let mut jac = SMatrix::<f64, N, N>::zeros();
    for (j, (cj, &h)) in coords.iter().zip(steps).enumerate() {
        let (mut sp, mut sm) = (*base, *base);
        cj.add(&mut sp, h);
        cj.add(&mut sm, -h);
        let (dp, _) = p.derivative(&sp, cmd);
        let (dm, _) = p.derivative(&sm, cmd);
        for (i, ci) in coords.iter().enumerate() {
            jac[(i, j)] = (ci.of(&dp) - ci.of(&dm)) / (2.0 * h);
        }
    }
    jac
}
