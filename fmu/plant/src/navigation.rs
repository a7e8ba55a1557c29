//! Waypoint guidance (docs/physics.md §18): a route of up to [`WAYPOINT_MAX`] waypoints (north and
//! east metres about the origin of `x, y`) flown in order by line-of-sight guidance on the heading
//! loop ([`crate::heading_control`]); a waypoint is reached when the vehicle passes within the
//! acceptance radius of it, horizontally.
//!
//! Line of sight: on the leg from the previous waypoint (the start position for the first) to the
//! active one, the vehicle steers at the point `lookahead` metres along the leg beyond its own
//! projection onto it (the waypoint itself once that is nearer), so that it closes on the track
//! rather than chasing the waypoint's bearing. The cross-track error is the signed distance from
//! the leg (positive to starboard of it).
//!
//! Under water the vehicle knows only its dead-reckoned position: its velocity through the water
//! (its flight model, here exact) plus the current it estimates. At each surfacing it waits
//! `gps.acquisition_time` for a GPS fix (the true position plus an error within `gps.fix_error`),
//! estimates the depth-averaged current from how far the fix is from its dead reckoning, resets
//! its position to the fix and, with `nav.current_correction`, steers the next legs with the
//! heading that makes the line of sight good through that current (the ferry angle,
//! [`ferry_heading_rad`]). A waypoint is reached when the vehicle's own position is within the
//! acceptance radius of it; how far the true position was is kept ([`Route::reached`]).

use crate::config::checks::{finite, in_range, positive, positive_at_most, table_rows};
use crate::config::ConfigError;

/// The most waypoints in a route (FMI 2.0 has no arrays: the route is the indexed parameters
/// `nav.north[i]`, `nav.east[i]`, as the current profile's table).
pub const WAYPOINT_MAX: usize = 16;
/// Progress toward a waypoint counts from this much closer than the closest so far, m.
pub const PROGRESS_M: f64 = 1.0;
/// The farthest a waypoint may be from the origin, m.
pub const MAX_DISTANCE_M: f64 = 1.0e6;
/// The largest fix error accepted, m.
pub const MAX_FIX_ERROR_M: f64 = 1000.0;
/// The longest acquisition time accepted, s.
pub const MAX_ACQUISITION_S: f64 = 3600.0;

/// The route as configured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavConfig {
    pub count: usize,
    pub north_m: [f64; WAYPOINT_MAX],
    pub east_m: [f64; WAYPOINT_MAX],
    pub acceptance_radius_m: f64,
    /// Line-of-sight lookahead along the leg, m.
    pub lookahead_m: f64,
    /// The longest the vehicle may go without a GPS fix closer to the active waypoint, s: then
    /// the run fails at the fix (a current it cannot stem, a waypoint it circles).
    pub patience_s: f64,
    pub gps: GpsConfig,
    /// Steer and dead-reckon with the estimated current (false: as if there were none).
    pub current_correction: bool,
}

/// The GPS fix taken at each surfacing of a route mission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GpsConfig {
    /// The largest horizontal error of a fix, m: each fix is off the true position by a point
    /// drawn uniformly from the disc of this radius (0: exact fixes).
    pub fix_error_m: f64,
    /// The time from surfacing to the fix, s (held at the surface, drifting).
    pub acquisition_time_s: f64,
    /// The receiver's power while acquiring, W (booked as communication energy).
    pub power_w: f64,
    /// The seed of the fix errors: the same seed, the same errors.
    pub seed: u64,
}

impl Default for GpsConfig {
    fn default() -> Self {
        GpsConfig { fix_error_m: 10.0, acquisition_time_s: 60.0, power_w: 0.5, seed: 1 }
    }
}

impl Default for NavConfig {
    fn default() -> Self {
        NavConfig {
            count: 0,
            north_m: [0.0; WAYPOINT_MAX],
            east_m: [0.0; WAYPOINT_MAX],
            acceptance_radius_m: 100.0,
            lookahead_m: 500.0,
            patience_s: 10_800.0,
            gps: GpsConfig::default(),
            current_correction: true,
        }
    }
}

/// A validated route and where it starts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Route {
    pub n: usize,
    pub north_m: [f64; WAYPOINT_MAX],
    pub east_m: [f64; WAYPOINT_MAX],
    pub acceptance_radius_m: f64,
    pub lookahead_m: f64,
    pub patience_s: f64,
    /// The start position (north, east), m: the first leg's start.
    pub start_m: [f64; 2],
    pub gps: GpsConfig,
    pub current_correction: bool,
}

/// The guidance at one position.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Guidance {
    /// The heading to steer, rad (clockwise from north).
    pub bearing_rad: f64,
    /// Horizontal distance to the active waypoint, m.
    pub distance_m: f64,
    /// Signed distance from the leg, positive to starboard of it, m.
    pub cross_track_m: f64,
}

/// Validate the route: at most [`WAYPOINT_MAX`] waypoints, each finite and within
/// [`MAX_DISTANCE_M`] of the origin, the acceptance radius and lookahead positive.
pub fn build(c: &NavConfig, start_m: [f64; 2]) -> Result<Route, ConfigError> {
    let n = if c.count == 0 { 0 } else { table_rows("nav.count", c.count, WAYPOINT_MAX)? };
    let allowed = "-1e6..=1e6 m (within 1000 km of the origin)";
    for i in 0..n {
        in_range("nav.north", finite("nav.north", c.north_m[i])?, -MAX_DISTANCE_M, MAX_DISTANCE_M, allowed)?;
        in_range("nav.east", finite("nav.east", c.east_m[i])?, -MAX_DISTANCE_M, MAX_DISTANCE_M, allowed)?;
    }
    Ok(Route {
        n,
        north_m: c.north_m,
        east_m: c.east_m,
        acceptance_radius_m: positive("nav.acceptance_radius", c.acceptance_radius_m)?,
        lookahead_m: positive("nav.lookahead", c.lookahead_m)?,
        patience_s: positive("nav.patience", c.patience_s)?,
        start_m,
        gps: GpsConfig {
            fix_error_m: in_range("gps.fix_error", c.gps.fix_error_m, 0.0, MAX_FIX_ERROR_M, "0..=1000 m")?,
            acquisition_time_s: positive_at_most(
                "gps.acquisition_time",
                c.gps.acquisition_time_s,
                MAX_ACQUISITION_S,
                "s",
            )?,
            power_w: in_range("gps.power", c.gps.power_w, 0.0, 100.0, "0..=100 W")?,
            seed: c.gps.seed,
        },
        current_correction: c.current_correction,
    })
}

impl Route {
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    /// Waypoint `i` (north, east), m.
    pub fn waypoint(&self, i: usize) -> [f64; 2] {
        [self.north_m[i], self.east_m[i]]
    }
    /// The start of the leg to waypoint `i`: the previous waypoint, or the start position.
    pub fn leg_start(&self, i: usize) -> [f64; 2] {
        if i == 0 {
            self.start_m
        } else {
            self.waypoint(i - 1)
        }
    }
    /// Waypoint `active` is reached from position `p`.
    pub fn reached(&self, active: usize, p: [f64; 2]) -> bool {
        active < self.n && distance(p, self.waypoint(active)) <= self.acceptance_radius_m
    }
    /// The leg to waypoint `active` (< n).
    pub fn leg(&self, active: usize) -> Leg {
        Leg { a: self.leg_start(active), b: self.waypoint(active), lookahead_m: self.lookahead_m }
    }
    /// The guidance toward waypoint `active` (< n) from position `p` (north, east).
    pub fn guidance(&self, active: usize, p: [f64; 2]) -> Guidance {
        self.leg(active).guidance(p)
    }
}

/// One leg of the route as the heading loop follows it inside the derivative: from `a` to the
/// waypoint `b` (north, east), with the lookahead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub lookahead_m: f64,
}

impl Leg {
    /// The line-of-sight heading from `p`, rad.
    #[inline]
    pub fn bearing_rad(&self, p: [f64; 2]) -> f64 {
        self.guidance(p).bearing_rad
    }

    /// The guidance from `p`.
    pub fn guidance(&self, p: [f64; 2]) -> Guidance {
        let (a, b) = (self.a, self.b);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = d[0].hypot(d[1]);
        let to_b = distance(p, b);
        let (target, cross) = if len > 0.0 {
            let u = [d[0] / len, d[1] / len];
            let along = ((p[0] - a[0]) * u[0] + (p[1] - a[1]) * u[1]).clamp(0.0, len);
            let cross = u[0] * (p[1] - a[1]) - u[1] * (p[0] - a[0]);
            let ahead = (along + self.lookahead_m).min(len);
            ([a[0] + ahead * u[0], a[1] + ahead * u[1]], cross)
        } else {
            (b, 0.0)
        };
        // within the lookahead of the waypoint, steer at the waypoint itself
        let target = if to_b <= self.lookahead_m { b } else { target };
        Guidance { bearing_rad: (target[1] - p[1]).atan2(target[0] - p[0]), distance_m: to_b, cross_track_m: cross }
    }
}

/// The heading that makes good the course `course_rad` through the current `current_m_s`
/// (north, east) at the horizontal speed through the water `speed_m_s`: the velocity
/// `speed (cos psi, sin psi) + c` points along the course when `speed sin(psi − chi)` cancels the
/// current's component across it, `psi = chi − asin(c_perp / speed)` (the ferry angle). A current
/// across the course at least as fast as the vehicle is met head-on across it (a right angle);
/// with no current, or no speed, the course itself.
#[inline]
pub fn ferry_heading_rad(course_rad: f64, current_m_s: [f64; 2], speed_m_s: f64) -> f64 {
    if current_m_s == [0.0, 0.0] || speed_m_s <= 0.0 {
        return course_rad;
    }
    let (s, c) = course_rad.sin_cos();
    let across = -current_m_s[0] * s + current_m_s[1] * c;
    course_rad - (across / speed_m_s).clamp(-1.0, 1.0).asin()
}

/// The speed over the ground along the course `course_rad` when steering its ferry heading
/// through `current_m_s` at `speed_m_s` through the water: `sqrt(speed² − c_perp²) + c_along`;
/// negative infinity when the current across the course is at least as fast as the vehicle
/// (the course cannot be held). The route can be flown only where this is positive.
pub fn progress_speed_m_s(course_rad: f64, current_m_s: [f64; 2], speed_m_s: f64) -> f64 {
    let (s, c) = course_rad.sin_cos();
    let across = -current_m_s[0] * s + current_m_s[1] * c;
    let along = current_m_s[0] * c + current_m_s[1] * s;
    if across.abs() >= speed_m_s {
        f64::NEG_INFINITY
    } else {
        (speed_m_s * speed_m_s - across * across).sqrt() + along
    }
}

/// The error of fix number `k` (counted from 0) under `gps` (north, east), m: a point drawn
/// uniformly from the disc of radius `fix_error_m`, from a generator seeded by the seed and `k`
/// (SplitMix64, Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators").
pub fn fix_error_m(gps: &GpsConfig, k: u32) -> [f64; 2] {
    if gps.fix_error_m == 0.0 {
        return [0.0; 2];
    }
    let mut x = gps.seed ^ (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut next = || {
        x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = x;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let (u, v) = (next(), next());
    let r = gps.fix_error_m * u.sqrt();
    let (s, c) = (std::f64::consts::TAU * v).sin_cos();
    [r * c, r * s]
}

/// The depth-averaged current a fix gives (north, east), m/s: the current the dead reckoning
/// added, `used_m_s`, plus what it missed, `(fix − dead reckoning) / interval` (the interval
/// since the position was last known).
pub fn current_estimate_m_s(used_m_s: [f64; 2], fix_m: [f64; 2], dr_m: [f64; 2], interval_s: f64) -> [f64; 2] {
    [used_m_s[0] + (fix_m[0] - dr_m[0]) / interval_s, used_m_s[1] + (fix_m[1] - dr_m[1]) / interval_s]
}

pub fn distance(p: [f64; 2], q: [f64; 2]) -> f64 {
    (q[0] - p[0]).hypot(q[1] - p[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a leg due east the bearing points along it from on the track, toward it from either
    /// side, at the waypoint once within the lookahead; the cross-track error is the distance
    /// from the leg, positive to starboard (south of an eastward leg).
    #[test]
    fn line_of_sight_closes_on_the_leg() {
        let mut c = NavConfig { count: 1, lookahead_m: 100.0, ..NavConfig::default() };
        c.east_m[0] = 1000.0;
        let r = build(&c, [0.0, 0.0]).unwrap();
        let g = r.guidance(0, [0.0, 200.0]);
        assert!((g.bearing_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12 && g.cross_track_m.abs() < 1e-12);
        let south = r.guidance(0, [-100.0, 200.0]);
        assert!((south.bearing_rad - std::f64::consts::FRAC_PI_4).abs() < 1e-12, "{south:?}");
        assert!((south.cross_track_m - 100.0).abs() < 1e-9, "{south:?}");
        let north = r.guidance(0, [100.0, 200.0]);
        assert!((north.bearing_rad - 3.0 * std::f64::consts::FRAC_PI_4).abs() < 1e-12 && north.cross_track_m < 0.0);
        let near = r.guidance(0, [50.0, 950.0]);
        assert!((near.bearing_rad - 50.0f64.atan2(-50.0)).abs() < 1e-12, "{near:?}");
        assert!(r.reached(0, [0.0, 905.0]) && !r.reached(0, [0.0, 850.0]));
    }

    /// The ferry heading's ground velocity points along the course (a second derivation: the
    /// velocity triangle itself), and the progress speed is its length; a current across faster
    /// than the vehicle cannot be stemmed.
    #[test]
    fn the_ferry_heading_makes_the_course_good() {
        for (course, c, u) in [(0.0, [0.0, 0.1], 0.3), (1.0, [-0.2, 0.05], 0.35), (-2.5, [0.1, -0.15], 0.25)] {
            let psi = ferry_heading_rad(course, c, u);
            let g = [u * psi.cos() + c[0], u * psi.sin() + c[1]];
            let across = -g[0] * course.sin() + g[1] * course.cos();
            let along = g[0] * course.cos() + g[1] * course.sin();
            assert!(across.abs() < 1e-12 && along > 0.0, "{course} {c:?}: {g:?}");
            assert!((progress_speed_m_s(course, c, u) - along).abs() < 1e-12);
        }
        // due north through 0.1 m/s east at 0.3 m/s: 19.47° to port of the course
        let psi = ferry_heading_rad(0.0, [0.0, 0.1], 0.3);
        assert!((psi + (1.0f64 / 3.0).asin()).abs() < 1e-12 && psi.to_degrees() < -19.4);
        assert_eq!(ferry_heading_rad(0.7, [0.0, 0.0], 0.3), 0.7);
        assert_eq!(progress_speed_m_s(0.0, [0.0, 0.4], 0.3), f64::NEG_INFINITY);
        assert!(progress_speed_m_s(0.0, [-0.35, 0.0], 0.3) < 0.0, "head current faster than the vehicle");
    }

    /// Fix errors lie within the disc, are spread over it (mean radius 2/3 of it, uniform in
    /// area), repeat with the seed and differ between fixes and seeds.
    #[test]
    fn fix_errors_are_uniform_in_the_disc_and_repeatable() {
        let gps = GpsConfig { fix_error_m: 10.0, ..GpsConfig::default() };
        let n = 20_000;
        let mut mean_r = 0.0;
        let mut mean = [0.0; 2];
        for k in 0..n {
            let e = fix_error_m(&gps, k);
            let r = e[0].hypot(e[1]);
            assert!(r <= 10.0);
            mean_r += r / n as f64;
            mean[0] += e[0] / n as f64;
            mean[1] += e[1] / n as f64;
        }
        assert!((mean_r - 20.0 / 3.0).abs() < 0.1, "{mean_r}");
        assert!(mean[0].abs() < 0.15 && mean[1].abs() < 0.15, "{mean:?}");
        assert_eq!(fix_error_m(&gps, 3), fix_error_m(&gps, 3));
        assert_ne!(fix_error_m(&gps, 3), fix_error_m(&gps, 4));
        assert_ne!(fix_error_m(&gps, 3), fix_error_m(&GpsConfig { seed: 2, ..gps }, 3));
        assert_eq!(fix_error_m(&GpsConfig { fix_error_m: 0.0, ..gps }, 3), [0.0; 2]);
    }

    #[test]
    fn a_bad_route_is_refused_naming_the_parameter() {
        let c = NavConfig { count: WAYPOINT_MAX + 1, ..NavConfig::default() };
        assert!(build(&c, [0.0; 2]).unwrap_err().to_string().contains("nav.count"));
        let mut c = NavConfig { count: 2, ..NavConfig::default() };
        c.east_m[1] = 2e6;
        assert!(build(&c, [0.0; 2]).unwrap_err().to_string().contains("nav.east"));
        let c = NavConfig { count: 1, acceptance_radius_m: 0.0, ..NavConfig::default() };
        assert!(build(&c, [0.0; 2]).unwrap_err().to_string().contains("nav.acceptance_radius"));
        for (gps, name) in [
            (GpsConfig { acquisition_time_s: 0.0, ..GpsConfig::default() }, "gps.acquisition_time"),
            (GpsConfig { acquisition_time_s: -5.0, ..GpsConfig::default() }, "gps.acquisition_time"),
            (GpsConfig { fix_error_m: -1.0, ..GpsConfig::default() }, "gps.fix_error"),
            (GpsConfig { fix_error_m: f64::NAN, ..GpsConfig::default() }, "gps.fix_error"),
            (GpsConfig { power_w: -0.1, ..GpsConfig::default() }, "gps.power"),
        ] {
            let c = NavConfig { count: 1, gps, ..NavConfig::default() };
            let e = build(&c, [0.0; 2]).unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
        }
    }
}
