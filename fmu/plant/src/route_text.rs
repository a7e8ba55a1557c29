//! The route as text: the String parameter `nav.waypoints` (docs/physics.md §18.2), parsed into
//! the waypoints (north, east) in metres about the origin of the plant's `x, y`.
//!
//! Grammar (whitespace — space, tab, line feed, carriage return — is allowed around every number
//! and separator):
//! ```text
//! waypoints = blank | [ "geo:" ] waypoint { ";" waypoint }
//! waypoint  = number "," number
//! number    = [ "+" | "-" ] ( digits [ "." [ digits ] ] | "." digits ) [ ( "e" | "E" ) [ "+" | "-" ] digits ]
//! ```
//! Without the prefix a waypoint is `north,east` in metres; after `geo:` it is
//! `latitude,longitude` in decimal degrees (north and east positive), converted on the flat
//! earth at the origin `nav.origin_latitude`, `nav.origin_longitude` ([`to_north_east`]). A blank
//! text is no route. Every refusal names the parameter and the 1-based character position.

use crate::config::ConfigError;
use crate::navigation::{NavConfig, MAX_DISTANCE_M, WAYPOINT_MAX};

/// The parameter's name, as every error names it.
pub const PARAMETER: &str = "nav.waypoints";
/// The prefix of a list of geographic waypoints.
pub const GEO_PREFIX: &str = "geo:";
/// WGS-84 semi-major axis, m.
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// The flat earth's departure from the local tangent plane the limit allows for its leading
/// term, m: the terms it neglects stay below 0.1 m there, so a waypoint is placed within 1 m.
pub const FLAT_EARTH_BUDGET_M: f64 = 0.9;
/// The farthest a geographic waypoint may be from the origin at any latitude, m (at the equator,
/// where the leading term vanishes, the flat earth departs 0.05 m from the tangent plane there).
pub const FLAT_EARTH_CAP_M: f64 = 20_000.0;

/// The route's text and the origin of its geographic waypoints.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RouteText {
    /// `nav.waypoints`.
    pub waypoints: String,
    /// `nav.origin_latitude`, degrees north.
    pub origin_latitude_deg: f64,
    /// `nav.origin_longitude`, degrees east.
    pub origin_longitude_deg: f64,
}

impl RouteText {
    /// A blank text is no route.
    pub fn is_blank(&self) -> bool {
        self.waypoints.chars().all(is_space)
    }
}

/// The route the plant flies: the indexed parameters `nav`, or the waypoints of `text` in their
/// place. Both at once is refused, naming both.
pub fn nav_config(nav: &NavConfig, text: &RouteText) -> Result<NavConfig, ConfigError> {
    if text.is_blank() {
        return Ok(*nav);
    }
    if nav.count > 0 {
        return Err(ConfigError::Invalid {
            name: PARAMETER,
            reason: format!(
                "a route is given twice: nav.waypoints is not empty and nav.count = {}; give it one way \
                 (nav.count = 0 with nav.waypoints, or nav.waypoints empty with the indexed nav.north[i], nav.east[i])",
                nav.count
            ),
        });
    }
    let points = parse(&text.waypoints, [text.origin_latitude_deg, text.origin_longitude_deg])?;
    let mut c = *nav;
    c.count = points.len();
    for (i, [n, e]) in points.into_iter().enumerate() {
        c.north_m[i] = n;
        c.east_m[i] = e;
    }
    Ok(c)
}

/// The waypoints (north, east) of `text`, m; `origin_deg` (latitude, longitude) is the origin of
/// geographic waypoints. A blank text is no waypoint.
pub fn parse(text: &str, origin_deg: [f64; 2]) -> Result<Vec<[f64; 2]>, ConfigError> {
    Parser::new(text).list(origin_deg).map_err(|reason| ConfigError::Invalid { name: PARAMETER, reason })
}

/// The radii of curvature of the WGS-84 ellipsoid at latitude `lat_rad`, m: (meridian M,
/// prime vertical N), M = a (1 − e²) / (1 − e² sin²φ)^3/2, N = a / (1 − e² sin²φ)^1/2.
pub fn radii_of_curvature_m(lat_rad: f64) -> (f64, f64) {
    let e2 = WGS84_F * (2.0 - WGS84_F);
    let w = 1.0 - e2 * lat_rad.sin().powi(2);
    (WGS84_A_M * (1.0 - e2) / (w * w.sqrt()), WGS84_A_M / w.sqrt())
}

/// The flat-earth (north, east) of `point_deg` (latitude, longitude) about `origin_deg`, m:
/// north = M(φ0) (φ − φ0), east = N(φ0) cos φ0 (λ − λ0), the longitude difference taken the short
/// way round (within ±180°).
pub fn to_north_east(origin_deg: [f64; 2], point_deg: [f64; 2]) -> [f64; 2] {
    let lat0 = origin_deg[0].to_radians();
    let (m, n) = radii_of_curvature_m(lat0);
    let dlon_deg = (point_deg[1] - origin_deg[1] + 180.0).rem_euclid(360.0) - 180.0;
    [m * (point_deg[0] - origin_deg[0]).to_radians(), n * lat0.cos() * dlon_deg.to_radians()]
}

/// The farthest from the origin at latitude `lat0_deg` a geographic waypoint may be, m: where
/// the flat earth's leading departure from the local tangent plane, d² tan|φ0| / (√3 N) at the
/// worst bearing, reaches [`FLAT_EARTH_BUDGET_M`]; at most [`FLAT_EARTH_CAP_M`].
pub fn flat_earth_limit_m(lat0_deg: f64) -> f64 {
    let lat0 = lat0_deg.abs().to_radians();
    let (_, n) = radii_of_curvature_m(lat0);
    let t = lat0.tan();
    if t <= 0.0 {
        return FLAT_EARTH_CAP_M;
    }
    (3f64.sqrt() * n * FLAT_EARTH_BUDGET_M / t).sqrt().min(FLAT_EARTH_CAP_M)
}

fn is_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\n' | '\r')
}

const GRAMMAR: &str =
    r#"(grammar: "north,east; north,east; ..." in metres, or "geo: latitude,longitude; ..." in degrees)"#;

/// A scanner over the text's characters; positions are 1-based character counts.
struct Parser {
    chars: Vec<char>,
    at: usize,
}

impl Parser {
    fn new(text: &str) -> Parser {
        Parser { chars: text.chars().collect(), at: 0 }
    }
    fn peek(&self) -> Option<char> {
        self.chars.get(self.at).copied()
    }
    fn skip_space(&mut self) {
        while self.peek().is_some_and(is_space) {
            self.at += 1;
        }
    }
    /// The 1-based position of the next character.
    fn position(&self) -> usize {
        self.at + 1
    }
    fn found(&self) -> String {
        match self.peek() {
            Some(c) => format!("found '{}'", c.escape_debug()),
            None => "found the end of the text".into(),
        }
    }
    fn fail(&self, what: &str) -> String {
        format!("at character {}: {what}, {} {GRAMMAR}", self.position(), self.found())
    }
    fn starts_with(&self, s: &str) -> bool {
        let mut k = self.at;
        s.chars().all(|c| {
            let same = self.chars.get(k) == Some(&c);
            k += 1;
            same
        })
    }

    fn list(&mut self, origin_deg: [f64; 2]) -> Result<Vec<[f64; 2]>, String> {
        self.skip_space();
        let geo = self.starts_with(GEO_PREFIX);
        if geo {
            self.at += GEO_PREFIX.chars().count();
            check_origin(origin_deg)?;
            self.skip_space();
        } else if self.peek().is_none() {
            return Ok(Vec::new());
        }
        let mut points = Vec::new();
        loop {
            self.skip_space();
            let start = self.position();
            match self.peek() {
                None if points.is_empty() => return Err(self.fail("expected a waypoint after 'geo:'")),
                None => return Err(self.fail("expected a waypoint (an empty entry after the last ';')")),
                Some(';') => return Err(self.fail("expected a waypoint (an empty entry before this ';')")),
                Some(_) => {}
            }
            if points.len() == WAYPOINT_MAX {
                return Err(format!(
                    "at character {start}: waypoint {} is one more than a route may have ({WAYPOINT_MAX})",
                    WAYPOINT_MAX + 1
                ));
            }
            let a = self.number(if geo { "a latitude" } else { "a north coordinate" }, None)?;
            self.skip_space();
            if self.peek() != Some(',') {
                return Err(self.fail("expected ',' after the first number of a waypoint"));
            }
            self.at += 1;
            self.skip_space();
            let b = self.number(if geo { "a longitude" } else { "an east coordinate" }, Some(','))?;
            let k = points.len() + 1;
            let p = if geo { geographic(k, start, a, b, origin_deg)? } else { [a.0, b.0] };
            let d = p[0].hypot(p[1]);
            if d > MAX_DISTANCE_M {
                return Err(format!(
                    "at character {start}: waypoint {k} ({} m north, {} m east) is {d:.0} m from the origin, \
                     farther than the {MAX_DISTANCE_M:e} m a waypoint may be",
                    p[0], p[1]
                ));
            }
            points.push(p);
            self.skip_space();
            match self.peek() {
                None => return Ok(points),
                Some(';') => self.at += 1,
                Some(_) => return Err(self.fail(&format!("expected ';' or the end of the text after waypoint {k}"))),
            }
        }
    }

    /// A number (its value and 1-based position); `after` names the separator before it.
    fn number(&mut self, what: &str, after: Option<char>) -> Result<(f64, usize), String> {
        let start = self.at;
        let is = |p: &Parser, f: fn(char) -> bool| p.peek().is_some_and(f);
        let digits = |p: &mut Parser| {
            let s = p.at;
            while is(p, |c| c.is_ascii_digit()) {
                p.at += 1;
            }
            p.at - s
        };
        if is(self, |c| c == '+' || c == '-') {
            self.at += 1;
        }
        let mut mantissa = digits(self);
        if self.peek() == Some('.') {
            self.at += 1;
            mantissa += digits(self);
        }
        if mantissa == 0 {
            self.at = start;
            let expected = match after {
                Some(c) => format!("expected {what} after '{c}'"),
                None => format!("expected {what}"),
            };
            return Err(self.fail(&expected));
        }
        if is(self, |c| c == 'e' || c == 'E') {
            self.at += 1;
            if is(self, |c| c == '+' || c == '-') {
                self.at += 1;
            }
            if digits(self) == 0 {
                return Err(self.fail("expected the digits of an exponent"));
            }
        }
        let text: String = self.chars[start..self.at].iter().collect();
        let value: f64 = text.parse().map_err(|e| format!("at character {}: '{text}': {e}", start + 1))?;
        if !value.is_finite() {
            return Err(format!(
                "at character {}: the number '{text}' is not finite (it overflows a double) {GRAMMAR}",
                start + 1
            ));
        }
        Ok((value, start + 1))
    }
}

/// The origin of geographic waypoints is a place on the earth.
fn check_origin(origin_deg: [f64; 2]) -> Result<(), String> {
    let [lat, lon] = origin_deg;
    if !(lat.is_finite() && lat.abs() < 90.0 && lon.is_finite() && lon.abs() <= 180.0) {
        return Err(format!(
            "geographic waypoints need an origin with nav.origin_latitude in (-90, 90) degrees (east is undefined \
             at a pole) and nav.origin_longitude in [-180, 180] degrees; the origin is ({lat}, {lon})"
        ));
    }
    Ok(())
}

/// Waypoint `k` (starting at character `start`) of latitude `lat` and longitude `lon` (each with
/// its position) as flat-earth (north, east) about `origin_deg`, within the flat earth's limit.
fn geographic(
    k: usize,
    start: usize,
    (lat, lat_at): (f64, usize),
    (lon, lon_at): (f64, usize),
    origin_deg: [f64; 2],
) -> Result<[f64; 2], String> {
    if lat.abs() > 90.0 {
        return Err(format!("at character {lat_at}: latitude {lat} is outside [-90, 90] degrees {GRAMMAR}"));
    }
    if lon.abs() > 180.0 {
        return Err(format!("at character {lon_at}: longitude {lon} is outside [-180, 180] degrees {GRAMMAR}"));
    }
    let p = to_north_east(origin_deg, [lat, lon]);
    let d = p[0].hypot(p[1]);
    let limit = flat_earth_limit_m(origin_deg[0]);
    if d > limit {
        return Err(format!(
            "at character {start}: waypoint {k} ({}, {}) is {d:.0} m from the origin ({}, {}), farther than the \
             {limit:.0} m within which the flat earth at latitude {} places a waypoint to 1 m (docs/physics.md §18.2); \
             give a longer route in metres from a projection",
            lat, lon, origin_deg[0], origin_deg[1], origin_deg[0]
        ));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(text: &str) -> String {
        match parse(text, [45.0, -5.0]) {
            Err(ConfigError::Invalid { name, reason }) => {
                assert_eq!(name, PARAMETER);
                reason
            }
            other => panic!("{text:?}: expected a refusal, got {other:?}"),
        }
    }

    fn assert_refused(text: &str, at: usize, words: &[&str]) {
        let r = refusal(text);
        assert!(r.starts_with(&format!("at character {at}: ")), "{text:?}: {r}");
        for w in words {
            assert!(r.contains(w), "{text:?}: {r} lacks {w:?}");
        }
    }

    #[test]
    fn a_valid_list_reads_back_exactly() {
        let text = " 1000,0 ;\t2000.5, -3e2;\n-0.25 , +.5;1E3,7. ";
        assert_eq!(parse(text, [0.0; 2]).unwrap(), [[1000.0, 0.0], [2000.5, -300.0], [-0.25, 0.5], [1000.0, 7.0]]);
        assert_eq!(parse("", [0.0; 2]).unwrap(), Vec::<[f64; 2]>::new());
        assert_eq!(parse(" \t\n", [0.0; 2]).unwrap(), Vec::<[f64; 2]>::new());
        // written back with Rust's round-trip formatting and read again: the same doubles
        let points: Vec<[f64; 2]> =
            (0..WAYPOINT_MAX).map(|i| [0.1 * i as f64 - 7.3e3, 1.0 / (i as f64 + 3.0)]).collect();
        let written: Vec<String> = points.iter().map(|[n, e]| format!("{n:?},{e:?}")).collect();
        assert_eq!(parse(&written.join(";"), [0.0; 2]).unwrap(), points);
    }

    #[test]
    fn each_refusal_names_its_character_position() {
        assert_refused("1000,x", 6, &["expected an east coordinate after ','", "found 'x'", "grammar:"]);
        assert_refused("1000 0", 6, &["expected ',' after the first number", "found '0'"]);
        assert_refused("1,2;;3,4", 5, &["empty entry before this ';'", "found ';'"]);
        assert_refused("1,2;", 5, &["empty entry after the last ';'", "found the end of the text"]);
        assert_refused(";1,2", 1, &["empty entry"]);
        assert_refused("1,2 x", 5, &["expected ';' or the end of the text after waypoint 1", "found 'x'"]);
        assert_refused("1,2;3,4)", 8, &["after waypoint 2", "found ')'"]);
        assert_refused("1,2;inf,3", 5, &["expected a north coordinate", "found 'i'"]);
        assert_refused("1,2;NaN,3", 5, &["found 'N'"]);
        assert_refused("1,1e999", 3, &["'1e999' is not finite"]);
        assert_refused("1,2e", 5, &["digits of an exponent"]);
        assert_refused("1,.", 3, &["expected an east coordinate"]);
        assert_refused("1,2;1000001,0", 5, &["waypoint 2", "1000001 m from the origin", "1e6 m"]);
        assert_refused("800000,800000", 1, &["1131371 m from the origin"]);
        // positions count characters, not bytes: 'é' is two bytes of UTF-8
        assert_refused("1,2;é", 5, &["found 'é'"]);
        assert_refused("1,2;3,4\u{e9}", 8, &["found 'é'"]);
        let seventeen = vec!["1,1"; WAYPOINT_MAX + 1].join(";");
        assert_refused(&seventeen, 4 * WAYPOINT_MAX + 1, &["waypoint 17 is one more than a route may have (16)"]);
        assert_eq!(parse(&vec!["1,1"; WAYPOINT_MAX].join(";"), [0.0; 2]).unwrap().len(), WAYPOINT_MAX);
        // the message as a whole, as the FMU logs it
        let e = parse("1000,0; 2000,x", [0.0; 2]).unwrap_err().to_string();
        assert_eq!(
            e,
            "parameter `nav.waypoints` is invalid: at character 14: expected an east coordinate after ',', found 'x' \
             (grammar: \"north,east; north,east; ...\" in metres, or \"geo: latitude,longitude; ...\" in degrees)"
        );
    }

    #[test]
    fn geographic_refusals_name_the_position() {
        assert_refused("geo: 45.01,-5; 91,-5", 16, &["latitude 91 is outside [-90, 90]"]);
        assert_refused("geo: 45.01,-181", 12, &["longitude -181 is outside [-180, 180]"]);
        assert_refused("geo: 45.01,-5; 45.1,-5", 16, &["waypoint 2", "farther than the 3156 m", "latitude 45"]);
        assert_refused("geo:", 5, &["expected a waypoint", "found the end of the text"]);
        assert_refused("geo: 45.01;-5", 11, &["expected ','"]);
        let e = parse("geo: 1,1", [90.0, 0.0]).unwrap_err().to_string();
        assert!(e.contains("nav.origin_latitude in (-90, 90)") && e.contains("(90, 0)"), "{e}");
        // the prefix only at the start; "geo:" later is garbage
        assert_refused("1,2;geo:1,2", 5, &["found 'g'"]);
    }

    /// One minute of latitude is the nautical mile, 1852 m, by definition the mean: the meridian
    /// arc of 1' is 1842.9 m at the equator and 1861.6 m at the poles (from M at 0° and 90°), so
    /// 1852 m is met within 0.02 % at 45° and within 0.6 % anywhere.
    #[test]
    fn a_minute_of_latitude_is_a_nautical_mile() {
        let minute = |lat: f64| to_north_east([lat, 0.0], [lat + 1.0 / 60.0, 0.0])[0];
        assert!((minute(45.0) - 1852.0).abs() < 0.4, "{}", minute(45.0));
        assert!((minute(0.0) - 1842.9).abs() < 0.1, "{}", minute(0.0));
        assert!((minute(89.0) - 1861.6).abs() < 0.1, "{}", minute(89.0));
        for lat in [-60.0, -10.0, 30.0, 70.0] {
            assert!((minute(lat) - 1852.0).abs() < 0.006 * 1852.0, "{lat}: {}", minute(lat));
        }
        assert_eq!(to_north_east([45.0, 10.0], [45.0 + 1.0 / 60.0, 10.0])[1], 0.0);
    }

    /// 0.001° of longitude at 60°N: the parallel's radius is N cos φ = a cos φ / (1 − e² sin²φ)^½
    /// = 3 197 104.6 m (a = 6 378 137 m, e² = 0.006 694 380 0), so the arc is 55.800 m — half of
    /// the equator's 111.32 m per 0.001°·1000, a little more for the flattening; and the longitude
    /// difference is taken the short way across ±180°.
    #[test]
    fn a_thousandth_of_a_degree_of_longitude_at_60_north() {
        let east = to_north_east([60.0, 0.0], [60.0, 0.001])[1];
        let by_hand = 3_197_104.6 * 0.001f64.to_radians();
        assert!((east - by_hand).abs() < 1e-4, "{east} vs {by_hand}");
        assert!(east > 55.79 && east < 55.81, "{east}");
        let across = to_north_east([60.0, 179.9995], [60.0, -179.9995])[1];
        assert!((across - east).abs() < 1e-6, "{across}");
    }

    /// The exact local tangent plane at the origin (geodetic to earth-centred coordinates, then
    /// rotated into north and east), derived here independently of the radii of curvature.
    fn tangent_plane(origin_deg: [f64; 2], point_deg: [f64; 2]) -> [f64; 2] {
        let e2 = WGS84_F * (2.0 - WGS84_F);
        let ecef = |[lat, lon]: [f64; 2]| {
            let (p, l) = (lat.to_radians(), lon.to_radians());
            let n = WGS84_A_M / (1.0 - e2 * p.sin().powi(2)).sqrt();
            [n * p.cos() * l.cos(), n * p.cos() * l.sin(), n * (1.0 - e2) * p.sin()]
        };
        let (o, q) = (ecef(origin_deg), ecef(point_deg));
        let d = [q[0] - o[0], q[1] - o[1], q[2] - o[2]];
        let (p0, l0) = (origin_deg[0].to_radians(), origin_deg[1].to_radians());
        let east = -l0.sin() * d[0] + l0.cos() * d[1];
        let north = -p0.sin() * l0.cos() * d[0] - p0.sin() * l0.sin() * d[1] + p0.cos() * d[2];
        [north, east]
    }

    /// The point `d_m` from `origin_deg` toward `bearing_rad` on the flat earth (its inverse).
    fn at(origin_deg: [f64; 2], d_m: f64, bearing_rad: f64) -> [f64; 2] {
        let (m, n) = radii_of_curvature_m(origin_deg[0].to_radians());
        let lat = origin_deg[0] + (d_m * bearing_rad.cos() / m).to_degrees();
        let lon = origin_deg[1] + (d_m * bearing_rad.sin() / (n * origin_deg[0].to_radians().cos())).to_degrees();
        [lat, lon]
    }

    /// Within the limit the flat earth places every waypoint within 1 m of the tangent plane's
    /// position, at every latitude and bearing; a quarter beyond it (where the cap does not
    /// bind) it misses by more than 1 m: the limit is neither loose nor much too tight.
    #[test]
    fn the_flat_earth_is_within_1_m_inside_its_limit_and_not_beyond() {
        let mut worst_inside = (0.0, 0.0);
        for lat10 in -895..=895 {
            let origin = [lat10 as f64 / 10.0, 12.5];
            let limit = flat_earth_limit_m(origin[0]);
            let miss = |d: f64| {
                (0..180)
                    .map(|b| {
                        let p = at(origin, d, (2 * b) as f64 * 1f64.to_radians());
                        let (f, t) = (to_north_east(origin, p), tangent_plane(origin, p));
                        (f[0] - t[0]).hypot(f[1] - t[1])
                    })
                    .fold(0.0, f64::max)
            };
            let inside = miss(limit);
            if inside > worst_inside.0 {
                worst_inside = (inside, origin[0]);
            }
            assert!(inside < 1.0, "latitude {}: {inside} m at the limit {limit} m", origin[0]);
            if limit < FLAT_EARTH_CAP_M {
                let beyond = miss(1.25 * limit);
                assert!(beyond > 1.0, "latitude {}: only {beyond} m at 1.25 x {limit} m", origin[0]);
            }
        }
        eprintln!(
            "flat earth at its limit: at most {:.3} m off the tangent plane (origin at {}°)",
            worst_inside.0, worst_inside.1
        );
        assert!(worst_inside.0 > 0.85, "the budget is used: {worst_inside:?}");
        // the documented limits (docs/physics.md §18.2)
        let documented = [
            (0.0, 20_000.0),
            (1.42, 20_000.0),
            (10.0, 7510.0),
            (30.0, 4152.0),
            (45.0, 3156.0),
            (60.0, 2399.0),
            (80.0, 1326.0),
            (89.0, 417.0),
        ];
        for (lat, want) in documented {
            assert!((flat_earth_limit_m(lat) - want).abs() < 1.0, "{lat}: {}", flat_earth_limit_m(lat));
            assert_eq!(flat_earth_limit_m(-lat), flat_earth_limit_m(lat));
        }
    }

    #[test]
    fn geographic_waypoints_become_metres_about_the_origin() {
        let origin = [45.0, -5.0];
        let got = parse(" geo: 45.01 , -5 ; 45,-4.98;45.0,-5.0", origin).unwrap();
        assert_eq!(got, [to_north_east(origin, [45.01, -5.0]), to_north_east(origin, [45.0, -4.98]), [0.0, 0.0]]);
        assert!((got[0][0] - 1111.32).abs() < 0.01 && got[0][1] == 0.0, "{:?}", got[0]);
        assert!((got[1][1] - 1576.94).abs() < 0.01 && got[1][0] == 0.0, "{:?}", got[1]);
    }

    #[test]
    fn a_text_route_and_an_indexed_route_are_not_both_taken() {
        let text = RouteText { waypoints: "1000,0; 0,1000".into(), ..RouteText::default() };
        let c = nav_config(&NavConfig::default(), &text).unwrap();
        assert_eq!((c.count, &c.north_m[..3], &c.east_m[..3]), (2, &[1000.0, 0.0, 0.0][..], &[0.0, 1000.0, 0.0][..]));
        let indexed = NavConfig { count: 1, ..NavConfig::default() };
        let e = nav_config(&indexed, &text).unwrap_err().to_string();
        assert!(e.contains("nav.waypoints") && e.contains("nav.count = 1"), "{e}");
        // a blank text leaves the indexed route as it is
        let blank = RouteText { waypoints: " \n".into(), ..RouteText::default() };
        assert_eq!(nav_config(&indexed, &blank).unwrap(), indexed);
    }
}
