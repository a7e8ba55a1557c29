//! The vehicle as Foxglove's 3-D panel draws it, from a scenario's `pose:`: for every recorded
//! sample a `foxglove.FrameTransform` on [`TF_TOPIC`] (the body frame [`BODY_FRAME`] in the
//! world frame [`WORLD_FRAME`]), and every few samples a `foxglove.SceneUpdate` on
//! [`TRACK_TOPIC`] with the path flown so far as a line. JSON messages, `jsonschema` schemas:
//! the schema texts are `@foxglove/schemas`' own (version 2.1.0) without their `description`
//! texts (which would add 15 kB to every file: a schema is written twice), copied into
//! runner/src/sim/foxglove/; stage scripts/test.d/42-foxglove.sh checks that they are the
//! package's schemas less the descriptions, and every message against the package's schema.
//!
//! Foxglove's scene is right-handed with z up, so the world frame is ENU (x east, y north, z
//! up) and the body frame x forward, y port, z up. A pose given in NED (x north, y east, z down;
//! body x forward, y starboard, z down) is converted: the position (x, y, z) is (y, x, -z) in
//! the world, the attitude Euler ZYX (yaw psi, pitch theta, roll phi) is the world's Euler ZYX
//! (pi/2 - psi, -theta, phi) (docs/scale-out.md, "Looking at a flight").
use std::f64::consts::FRAC_PI_2;

use crate::scenario::pose::Frame;

/// `@foxglove/schemas` 2.1.0, `jsonschema` export, `FrameTransform` (without descriptions).
pub const FRAME_TRANSFORM_SCHEMA: &str = include_str!("foxglove/FrameTransform.json");
/// `@foxglove/schemas` 2.1.0, `jsonschema` export, `SceneUpdate` (without descriptions).
pub const SCENE_UPDATE_SCHEMA: &str = include_str!("foxglove/SceneUpdate.json");
pub const FRAME_TRANSFORM: &str = "foxglove.FrameTransform";
pub const SCENE_UPDATE: &str = "foxglove.SceneUpdate";
/// The topic of the vehicle's transforms (the name Foxglove and ROS use for transforms).
pub const TF_TOPIC: &str = "/tf";
/// The topic of the track.
pub const TRACK_TOPIC: &str = "/track";
/// The fixed world frame (ENU), the root of the transform tree.
pub const WORLD_FRAME: &str = "world";
/// The vehicle's body frame (x forward, y port, z up).
pub const BODY_FRAME: &str = "glider";
/// The most points a track message holds: past it, every other point is dropped and the
/// spacing doubles, so a message stays under about 40 kB however long the run.
pub const TRACK_MAX_POINTS: usize = 1000;

/// A unit quaternion, Foxglove's field names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

impl Quaternion {
    /// The rotation by `angle` rad about the unit axis `axis` (right hand).
    pub fn about(axis: [f64; 3], angle: f64) -> Self {
        let (s, c) = (angle / 2.0).sin_cos();
        Quaternion { x: axis[0] * s, y: axis[1] * s, z: axis[2] * s, w: c }
    }

    /// The rotation `o` first, then `self`.
    pub fn then_after(self, o: Quaternion) -> Self {
        let (a, b) = (self, o);
        Quaternion {
            w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        }
    }

    /// `v` rotated: a body vector in the parent frame.
    pub fn rotate(self, v: [f64; 3]) -> [f64; 3] {
        let p = Quaternion { x: v[0], y: v[1], z: v[2], w: 0.0 };
        let conj = Quaternion { x: -self.x, y: -self.y, z: -self.z, w: self.w };
        let r = self.then_after(p).then_after(conj);
        [r.x, r.y, r.z]
    }
}

/// Euler ZYX: the rotation Rz(yaw) Ry(pitch) Rx(roll) (yaw about the parent's z first, then
/// pitch about the new y, then roll about the body x).
pub fn zyx(yaw: f64, pitch: f64, roll: f64) -> Quaternion {
    let z = Quaternion::about([0.0, 0.0, 1.0], yaw);
    let y = Quaternion::about([0.0, 1.0, 0.0], pitch);
    let x = Quaternion::about([1.0, 0.0, 0.0], roll);
    z.then_after(y).then_after(x)
}

/// The position in the world frame (ENU, m) of a position given in `frame`.
pub fn world_position(frame: Frame, p: [f64; 3]) -> [f64; 3] {
    match frame {
        Frame::Enu => p,
        Frame::Ned => [p[1], p[0], -p[2]],
    }
}

/// The body frame's orientation in the world frame (ENU; body x forward, y port, z up) of the
/// Euler ZYX angles given in `frame`, rad.
pub fn world_rotation(frame: Frame, roll: f64, pitch: f64, yaw: f64) -> Quaternion {
    match frame {
        Frame::Enu => zyx(yaw, pitch, roll),
        Frame::Ned => zyx(FRAC_PI_2 - yaw, -pitch, roll),
    }
}

/// Foxglove's `time`: seconds and nanoseconds of `ns`.
fn stamp(ns: u64) -> serde_json::Value {
    serde_json::json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

/// The `foxglove.FrameTransform` of the body at `ns`, as JSON.
pub fn frame_transform(ns: u64, position: [f64; 3], q: Quaternion) -> Vec<u8> {
    let m = serde_json::json!({
        "timestamp": stamp(ns),
        "parent_frame_id": WORLD_FRAME,
        "child_frame_id": BODY_FRAME,
        "translation": {"x": position[0], "y": position[1], "z": position[2]},
        "rotation": {"x": q.x, "y": q.y, "z": q.z, "w": q.w},
    });
    serde_json::to_vec(&m).expect("in-memory JSON")
}

/// A coordinate of the track, to the millimetre (the track is for the eye; `/tf` and the
/// outputs keep every digit).
fn mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

/// The `foxglove.SceneUpdate` of the track at `ns`: one entity `track` in the world frame, a
/// line strip through `points` (world, m), 2 px wide, orange, replacing the one before.
pub fn track_update(ns: u64, points: &[[f64; 3]]) -> Vec<u8> {
    let pts: Vec<serde_json::Value> =
        points.iter().map(|p| serde_json::json!({"x": mm(p[0]), "y": mm(p[1]), "z": mm(p[2])})).collect();
    let origin = serde_json::json!({
        "position": {"x": 0.0, "y": 0.0, "z": 0.0},
        "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
    });
    let m = serde_json::json!({
        "deletions": [],
        "entities": [{
            "timestamp": stamp(ns),
            "frame_id": WORLD_FRAME,
            "id": "track",
            "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": false,
            "metadata": [],
            "arrows": [], "cubes": [], "spheres": [], "cylinders": [],
            "lines": [{
                "type": 0,
                "pose": origin,
                "thickness": 2.0,
                "scale_invariant": true,
                "points": pts,
                "color": {"r": 1.0, "g": 0.55, "b": 0.0, "a": 1.0},
                "colors": [],
                "indices": [],
            }],
            "triangles": [], "texts": [], "models": [],
        }],
    });
    serde_json::to_vec(&m).expect("in-memory JSON")
}

/// The path so far: a point every `every` recorded samples (from the first), at most
/// [`TRACK_MAX_POINTS`] of them; past that every other point is dropped and `every` doubles.
#[derive(Debug, Clone)]
pub struct Track {
    every: u64,
    seen: u64,
    points: Vec<[f64; 3]>,
}

impl Track {
    pub fn new(every: u64) -> Self {
        Track { every: every.max(1), seen: 0, points: Vec::new() }
    }

    /// One recorded sample's position: true if it became a point of the track.
    pub fn push(&mut self, p: [f64; 3]) -> bool {
        let kept = self.seen.is_multiple_of(self.every);
        self.seen += 1;
        if kept {
            self.points.push(p);
            if self.points.len() > TRACK_MAX_POINTS {
                self.points = self.points.iter().step_by(2).copied().collect();
                self.every *= 2;
            }
        }
        kept
    }

    /// The points, and `last` after them unless it is the last point already.
    pub fn through(&self, last: [f64; 3]) -> Vec<[f64; 3]> {
        let mut v = self.points.clone();
        if v.last() != Some(&last) {
            v.push(last);
        }
        v
    }

    /// The current spacing, recorded samples.
    pub fn every(&self) -> u64 {
        self.every
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    const DEG: f64 = std::f64::consts::PI / 180.0;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    /// The body axes of a known attitude, derived by hand in the world (ENU). Heading 90 deg
    /// (east), pitch +20 deg (nose up), roll +10 deg (starboard wing down), in NED:
    /// - forward: east and up by the pitch: (cos 20, 0, sin 20);
    /// - port (the body's +y): north, tipped up by the roll and back by the pitch:
    ///   (-sin 20 sin 10, cos 10, cos 20 sin 10);
    /// - up through the deck: back (west) by the pitch, to starboard (south) by the roll:
    ///   (-sin 20 cos 10, -sin 10, cos 20 cos 10).
    ///
    /// Two-sided: each of the three angles with the other sign (a yaw, pitch or roll sign
    /// convention flipped) gives axes this check refuses.
    #[test]
    fn ned_euler_angles_give_the_body_axes_derived_by_hand() {
        let (s20, c20, s10, c10) = ((20.0 * DEG).sin(), (20.0 * DEG).cos(), (10.0 * DEG).sin(), (10.0 * DEG).cos());
        let want = [[c20, 0.0, s20], [-s20 * s10, c10, c20 * s10], [-s20 * c10, -s10, c20 * c10]];
        let axes = |q: Quaternion| [q.rotate([1.0, 0.0, 0.0]), q.rotate([0.0, 1.0, 0.0]), q.rotate([0.0, 0.0, 1.0])];
        let matches = |roll: f64, pitch: f64, yaw: f64| {
            let got = axes(world_rotation(Frame::Ned, roll * DEG, pitch * DEG, yaw * DEG));
            got.iter().zip(&want).all(|(g, w)| close(*g, *w))
        };
        let q = world_rotation(Frame::Ned, 10.0 * DEG, 20.0 * DEG, 90.0 * DEG);
        assert!(matches(10.0, 20.0, 90.0), "{:?} vs {want:?}", axes(q));
        assert!((q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0).abs() < 1e-15, "a unit quaternion");
        assert!(!matches(-10.0, 20.0, 90.0), "the roll's sign is seen");
        assert!(!matches(10.0, -20.0, 90.0), "the pitch's sign is seen");
        assert!(!matches(10.0, 20.0, -90.0), "the yaw's sign is seen");
        // Level and heading north: forward is the world's y, port its -x (west), up its z.
        let level = axes(world_rotation(Frame::Ned, 0.0, 0.0, 0.0));
        assert!(
            close(level[0], [0.0, 1.0, 0.0]) && close(level[1], [-1.0, 0.0, 0.0]) && close(level[2], [0.0, 0.0, 1.0])
        );
    }

    /// The same attitude given in ENU (yaw 0: east; pitch -20 deg: nose up about the port axis;
    /// roll 10 deg) gives the same axes; the position maps (north, east, down) to (east, north, up).
    #[test]
    fn enu_is_taken_as_it_is_and_ned_positions_swap_and_flip() {
        let a = world_rotation(Frame::Ned, 10.0 * DEG, 20.0 * DEG, 90.0 * DEG);
        let b = world_rotation(Frame::Enu, 10.0 * DEG, -20.0 * DEG, 0.0);
        for v in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
            assert!(close(a.rotate(v), b.rotate(v)), "{v:?}");
        }
        assert_eq!(world_position(Frame::Ned, [100.0, -20.0, 30.0]), [-20.0, 100.0, -30.0]);
        assert_eq!(world_position(Frame::Enu, [100.0, -20.0, 30.0]), [100.0, -20.0, 30.0]);
    }

    /// The track keeps a point every `every` samples, ends at the newest position, and past
    /// its limit halves its points and doubles its spacing: the points stay on the grid of the
    /// new spacing.
    #[test]
    fn the_track_thins_itself_out_and_stays_on_its_grid() {
        let mut t = Track::new(3);
        let kept: Vec<u64> = (0..10).filter(|&k| t.push([k as f64, 0.0, 0.0])).collect();
        assert_eq!(kept, vec![0, 3, 6, 9]);
        assert_eq!(t.through([9.0, 0.0, 0.0]).len(), 4, "the newest is a point already");
        assert_eq!(t.through([10.0, 0.0, 0.0]).last(), Some(&[10.0, 0.0, 0.0]));
        let mut t = Track::new(1);
        for k in 0..5000u64 {
            t.push([k as f64, 0.0, 0.0]);
            assert!(t.points.len() <= TRACK_MAX_POINTS);
        }
        let every = t.every();
        assert_eq!(every, 8);
        assert!(t.points.iter().all(|p| (p[0] as u64).is_multiple_of(every)), "on the grid of {every}");
        assert_eq!(t.points[0][0], 0.0, "the start is kept");
    }

    /// The messages carry every key of their schema's `required` lists (the full check is the
    /// stage's, against `@foxglove/schemas` with a JSON-schema validator).
    #[test]
    fn messages_have_the_required_keys_of_the_schemas() {
        fn required(schema: &serde_json::Value, msg: &serde_json::Value, at: &str) {
            if let Some(req) = schema.get("required").and_then(|r| r.as_array()) {
                for k in req {
                    let k = k.as_str().unwrap();
                    assert!(msg.get(k).is_some(), "{at}: no `{k}`");
                }
            }
            if let (Some(props), Some(obj)) = (schema.get("properties"), msg.as_object()) {
                for (k, v) in obj {
                    let sub = &props[k.as_str()];
                    assert!(!sub.is_null(), "{at}: `{k}` is not in the schema");
                    required(sub, v, &format!("{at}.{k}"));
                }
            }
            if let (Some(items), Some(arr)) = (schema.get("items"), msg.as_array()) {
                for (i, v) in arr.iter().enumerate() {
                    required(items, v, &format!("{at}[{i}]"));
                }
            }
        }
        let tf: serde_json::Value = serde_json::from_str(FRAME_TRANSFORM_SCHEMA).unwrap();
        assert_eq!(tf["title"], FRAME_TRANSFORM);
        let m = frame_transform(1_500_000_000, [1.0, 2.0, 3.0], zyx(0.1, 0.2, 0.3));
        let m: serde_json::Value = serde_json::from_slice(&m).unwrap();
        required(&tf, &m, "FrameTransform");
        assert_eq!((m["timestamp"]["sec"].as_u64(), m["timestamp"]["nsec"].as_u64()), (Some(1), Some(500_000_000)));
        let su: serde_json::Value = serde_json::from_str(SCENE_UPDATE_SCHEMA).unwrap();
        assert_eq!(su["title"], SCENE_UPDATE);
        let m = track_update(7, &[[0.0, 0.0, 0.0], [1.23456, 2.0, -3.0]]);
        let m: serde_json::Value = serde_json::from_slice(&m).unwrap();
        required(&su, &m, "SceneUpdate");
        assert_eq!(m["entities"][0]["lines"][0]["points"][1]["x"], 1.235);
    }
}
