//! Heading hold on the roll actuator, designed per vehicle (docs/physics.md §17), as the pitch loop
//! is ([`crate::pitch_control`]).
//!
//! The law is proportional and limited: the roll actuator is commanded to
//! `a = clamp(k wrap(psi_set - psi), ±a_max)`. What a roll setting does to the heading comes from the vehicle's
//! own steady spirals ([`crate::physics::spiral`]): at each straight-glide trim (dive and climb) a
//! small setting `a` turns the vehicle at `omega = G a`. `G` may change sign between dive and climb
//! (the tilted lift turns the two ways, docs/physics.md §15.6), and is per vehicle, so the gain is
//! `k = 1 / (G tau)` per glide: the heading then closes on its setpoint with the time constant
//! `tau`, as long as `tau` is well above the slowest lateral mode (the lag of the turn rate behind
//! the setting). `tau` is four times that mode's time constant, and at least 60 s; the closed loop
//! (lateral states, heading and actuator, linearised) must have every pole stable and at least as
//! damped as the open loop's least damped mode allows (half of it, and 0.5 at most asked).
//! `a_max` is where the turn rate stops growing with the setting: past it a larger roll turns the
//! vehicle slower or the other way (docs/physics.md §15.6), so a large heading error turns it at its
//! fastest steady spiral rate, in the right sense. It is 80 % of the setting of the fastest spiral
//! found on the branch from the straight glide, in twentieths of the travel.

pub use crate::physics::dynamics::HeadingHold;
use crate::physics::dynamics::{Commands, Plant, ShifterCommand};
use crate::physics::linearisation::{eigenvalues, jacobian, Coordinate};
use crate::physics::spiral;
use crate::physics::trim::Trim;

/// The shortest heading time constant, s.
pub const MIN_TIME_CONSTANT_S: f64 = 60.0;
/// The heading time constant over the slowest lateral mode's time constant.
pub const TIME_CONSTANT_OVER_SLOWEST_MODE: f64 = 4.0;
/// The least damping ratio of a closed-loop pole.
pub const MIN_DAMPING: f64 = 0.5;

/// The heading loop flown: its gains per glide and what they were designed from.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeadingLoop {
    /// Roll-actuator command per rad of heading error, in the dive and in the climb (roll
    /// actuator unit per rad).
    pub k_dive: f64,
    pub k_climb: f64,
    /// Turn rate per unit of roll setting at the dive and climb trims, rad/s per actuator unit.
    pub turn_gain_dive: f64,
    pub turn_gain_climb: f64,
    /// The largest command in the dive and in the climb (actuator unit).
    pub a_max_dive: f64,
    pub a_max_climb: f64,
    /// The heading's closing time constant, s.
    pub time_constant_s: f64,
    /// The closed loop's largest real part and least damping ratio over both glides.
    pub max_real_eigenvalue_1_s: f64,
    pub min_damping: f64,
}

impl HeadingLoop {
    /// The law with its setpoint, as the derivative evaluates it.
    pub fn hold(&self, setpoint_rad: f64) -> HeadingHold {
        HeadingHold {
            setpoint_rad,
            leg: None,
            k_dive: self.k_dive,
            k_climb: self.k_climb,
            a_max_dive: self.a_max_dive,
            a_max_climb: self.a_max_climb,
            ferry_current_m_s: [0.0; 2],
            ferry_speed_dive_m_s: 0.0,
            ferry_speed_climb_m_s: 0.0,
        }
    }
}

/// Why no heading loop could be designed.
#[derive(Clone, Debug, PartialEq)]
pub enum HeadingError {
    /// No steady spiral near the straight glide (the linearisation fails).
    NoTurn { glide: &'static str, why: String },
    /// The roll setting does not turn the vehicle.
    NoAuthority { glide: &'static str },
    /// No time constant gives a stable, damped loop.
    Unstable { glide: &'static str, max_real_1_s: f64, min_damping: f64 },
    /// The host's gain in one glide does not give a stable, damped loop.
    GivenUnstable {
        name: &'static str,
        k: f64,
        max_real_1_s: f64,
        min_damping: f64,
        wanted_damping: f64,
        designed: f64,
    },
}

impl std::fmt::Display for HeadingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HeadingError::NoTurn { glide, why } => write!(f, "no steady turn near the {glide} trim: {why}"),
            HeadingError::NoAuthority { glide } => write!(f, "the roll actuator does not turn the vehicle in the {glide}"),
            HeadingError::GivenUnstable { name, k, max_real_1_s, min_damping, wanted_damping, designed } => write!(
                f,
                "{name} = {k}: the heading loop is not stable and damped with it (largest real part {max_real_1_s:+.4} \
                 1/s, least damping {min_damping:.2}, at least {wanted_damping:.2} wanted); the designed gain is \
                 {designed:.4} (autopilot.heading_gains = 0 flies it)"
            ),
            HeadingError::Unstable { glide, max_real_1_s, min_damping } => write!(
                f,
                "the heading loop in the {glide} is not stable and damped at any time constant tried (largest real part \
                 {max_real_1_s:+.4} 1/s, least damping {min_damping:.2})"
            ),
        }
    }
}

/// The turn rate per unit of roll setting at `trim` (the spiral at 1 % of the actuator's travel),
/// rad/s per unit, and the largest command: 80 % of the setting, in twentieths of the travel along
/// the branch, up to which the turn rate still grows (both senses alike, the vehicle being
/// symmetric).
fn turn_gain(p: &Plant, trim: &Trim) -> Result<(f64, f64), String> {
    let travel = p.roll.servo.travel_m;
    let a = 0.01 * travel;
    let s = spiral::solve(p, trim, a, 0.0, 1).map_err(|e| e.to_string())?;
    let g = s.turn_rate_rad_s / a;
    let mut x = [s.speed_m_s, s.alpha_rad, s.beta_rad, s.phi_rad, s.theta_rad, s.turn_rate_rad_s];
    let (mut best, mut at) = (s.turn_rate_rad_s * g.signum(), a);
    for k in 1..=20 {
        let setting = travel * k as f64 / 20.0;
        let st = spiral::Setting {
            r_p1_m: trim.r_p1_m,
            engine_state: trim.engine_state,
            roll_actuator: setting,
            rudder_rad: 0.0,
            depth_m: trim.depth_m,
        };
        match spiral::solve_from(p, &st, x) {
            Ok(sp) if sp.turn_rate_rad_s * g.signum() > best => {
                best = sp.turn_rate_rad_s * g.signum();
                at = setting;
                x = [sp.speed_m_s, sp.alpha_rad, sp.beta_rad, sp.phi_rad, sp.theta_rad, sp.turn_rate_rad_s];
            }
            _ => break,
        }
    }
    Ok((g, 0.8 * at))
}

/// The closed loop linearised at `trim` with gain `k`: the Jacobian of `(v2, p, r, phi, psi,
/// roll actuator)` by central differences, the roll command following the heading, and its
/// eigenvalues' largest real part and least damping ratio (`k = 0`: the open loop's lateral modes).
fn closed_loop(p: &Plant, trim: &Trim, k: f64) -> Option<(f64, f64)> {
    let hold = HeadingHold {
        setpoint_rad: 0.0,
        leg: None,
        k_dive: k,
        k_climb: k,
        a_max_dive: f64::INFINITY,
        a_max_climb: f64::INFINITY,
        ferry_current_m_s: [0.0; 2],
        ferry_speed_dive_m_s: 0.0,
        ferry_speed_climb_m_s: 0.0,
    };
    // the law acts inside the derivative, so the commands are held as for any linearisation
    let cmd = Commands { heading: Some(hold), ..Commands::held(ShifterCommand::Fixed(trim.r_p1_m), trim.engine_state) };
    let coords = [
        Coordinate::Sway,
        Coordinate::RollRate,
        Coordinate::YawRate,
        Coordinate::Roll,
        Coordinate::Heading,
        Coordinate::RollActuator,
    ];
    let h = [1e-6 * trim.speed_m_s.max(1e-3), 1e-6, 1e-6, 1e-6, 1e-6, 1e-6 * p.roll.servo.travel_m.max(1e-3)];
    let jac = jacobian(p, &trim.state(), &cmd, &coords, &h);
    let ev = eigenvalues(jac)?;
    // the heading is neutral in the open loop and the actuator holds its command: their two
    // zero (or actuator) modes are real and count as damped
    let max_real = ev.iter().map(|c| c.re).fold(f64::NEG_INFINITY, f64::max);
    let damping = ev.iter().filter(|c| c.im.abs() > 1e-9).map(|c| -c.re / c.norm()).fold(1.0, f64::min);
    Some((max_real, damping))
}

/// The heading loop with the host's gains `(k_dive, k_climb)`, checked as the design checks its
/// own: at each glide's trim the closed loop must be stable and at least as damped as the design
/// asks ([`MIN_DAMPING`], or half the open loop's least damped mode). The largest command and the
/// turn gains are the design's; the time constant reported is the slower glide's `1 / (G k)`.
pub fn given(p: &Plant, dive: &Trim, climb: &Trim, k: (f64, f64)) -> Result<HeadingLoop, HeadingError> {
    let designed = design(p, dive, climb)?;
    let open = [dive, climb].iter().map(|t| closed_loop(p, t, 0.0).map_or(0.0, |(_, d)| d)).fold(1.0f64, f64::min);
    let wanted = MIN_DAMPING.min(0.5 * open);
    let mut worst = (f64::NEG_INFINITY, 1.0f64);
    for (name, t, k, d) in [
        ("autopilot.heading_k_dive", dive, k.0, designed.k_dive),
        ("autopilot.heading_k_climb", climb, k.1, designed.k_climb),
    ] {
        let (re, damping) = closed_loop(p, t, k).unwrap_or((f64::NAN, 0.0));
        if !(re < 0.0 && damping >= wanted) {
            return Err(HeadingError::GivenUnstable {
                name,
                k,
                max_real_1_s: re,
                min_damping: damping,
                wanted_damping: wanted,
                designed: d,
            });
        }
        worst = (worst.0.max(re), worst.1.min(damping));
    }
    let tau = [(designed.turn_gain_dive, k.0), (designed.turn_gain_climb, k.1)]
        .iter()
        .map(|(g, k)| 1.0 / (g * k))
        .fold(0.0f64, f64::max);
    Ok(HeadingLoop {
        k_dive: k.0,
        k_climb: k.1,
        time_constant_s: tau,
        max_real_eigenvalue_1_s: worst.0,
        min_damping: worst.1,
        ..designed
    })
}

/// The heading loop for the straight glides `dive` and `climb`.
pub fn design(p: &Plant, dive: &Trim, climb: &Trim) -> Result<HeadingLoop, HeadingError> {
    let mut slowest = 0.0f64;
    let mut open_damping = 1.0f64;
    let mut gains = [(0.0, 0.0); 2];
    for (g, (name, t)) in gains.iter_mut().zip([("dive", dive), ("climb", climb)]) {
        *g = turn_gain(p, t).map_err(|why| HeadingError::NoTurn { glide: name, why })?;
        if !(g.0.is_finite() && g.0.abs() > 1e-9) {
            return Err(HeadingError::NoAuthority { glide: name });
        }
        let ev = spiral::lateral_eigenvalues(p, t)
            .ok_or(HeadingError::NoTurn { glide: name, why: "the lateral linearisation is not finite".into() })?;
        let slow = ev.iter().map(|c| -c.re).filter(|r| *r > 0.0).fold(f64::INFINITY, f64::min);
        slowest = slowest.max(1.0 / slow);
        open_damping = open_damping.min(closed_loop(p, t, 0.0).map_or(0.0, |(_, d)| d));
    }
    let min_damping = MIN_DAMPING.min(0.5 * open_damping);
    let mut tau = (TIME_CONSTANT_OVER_SLOWEST_MODE * slowest).max(MIN_TIME_CONSTANT_S);
    let mut last = (f64::NAN, 0.0, "dive");
    for _ in 0..6 {
        let (k_dive, k_climb) = (1.0 / (gains[0].0 * tau), 1.0 / (gains[1].0 * tau));
        let loops = [("dive", dive, k_dive), ("climb", climb, k_climb)].map(|(n, t, k)| (n, closed_loop(p, t, k)));
        let mut worst = (f64::NEG_INFINITY, 1.0f64, "dive");
        for (n, r) in loops {
            let (re, d) = r.unwrap_or((f64::NAN, 0.0));
            if re.is_nan() || re > worst.0 || d < worst.1 {
                worst.2 = n;
            }
            let re_worst = if re.is_nan() || worst.0.is_nan() { f64::NAN } else { worst.0.max(re) };
            worst = (re_worst, worst.1.min(d), worst.2);
        }
        if worst.0 < 0.0 && worst.1 >= min_damping {
            return Ok(HeadingLoop {
                k_dive,
                k_climb,
                turn_gain_dive: gains[0].0,
                turn_gain_climb: gains[1].0,
                a_max_dive: gains[0].1,
                a_max_climb: gains[1].1,
                time_constant_s: tau,
                max_real_eigenvalue_1_s: worst.0,
                min_damping: worst.1,
            });
        }
        last = worst;
        tau *= 2.0;
    }
    Err(HeadingError::Unstable { glide: last.2, max_real_1_s: last.0, min_damping: last.1 })
}
