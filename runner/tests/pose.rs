//! A scenario's `pose:` (docs/scale-out.md, "Looking at a flight"): the case file gets
//! Foxglove's `/tf` (a `foxglove.FrameTransform` per recorded sample) and `/track` (a
//! `foxglove.SceneUpdate` line every few samples), which agree with the recorded outputs; the
//! outputs' own channel is the same bytes as without a pose; a pose that does not fit the FMU is
//! refused at `plan` with the key, the line and column and what is allowed.
mod common;
use common::*;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Output};

use fmu_runner::sim::foxglove::Quaternion;

fn runner(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fmu-runner")).args(args).output().unwrap()
}

/// The van der Pol oscillator's two states make every coordinate and angle: both swing through
/// about +-2, so the angles cover every quadrant's signs over the run.
const POSE: &str =
    "pose:\n  frame: NED\n  x: x0\n  y: x1\n  z: x0\n  roll: x1\n  pitch: x0\n  yaw: x1\n  track_every: 3\n";
const BASE: &str = "fmu: {fmu}\nstop_time: 6.0\nstep: 0.1\nformat: FORMAT\n";

/// Runs the scenario `text` (the van der Pol fixture) with the runner's command line (cases in
/// worker processes, as by default) and gives the case file's bytes.
fn run_case(dir: &Path, name: &str, text: &str) -> Vec<u8> {
    let sub = dir.join(name);
    std::fs::create_dir_all(&sub).unwrap();
    let scenario = scenario(&sub, "vanderpol", text);
    let out = sub.join("out");
    let o = runner(&["run", scenario.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mcap = std::fs::read_dir(&out)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|x| x == "mcap"));
    std::fs::read(mcap.expect("a case file")).unwrap()
}

/// Messages by topic: (log time, data).
fn by_topic(bytes: &[u8]) -> BTreeMap<String, Vec<(u64, Vec<u8>)>> {
    let mut out: BTreeMap<String, Vec<(u64, Vec<u8>)>> = BTreeMap::new();
    for m in mcap::MessageStream::new(bytes).unwrap() {
        let m = m.unwrap();
        out.entry(m.channel.topic.clone()).or_default().push((m.log_time, m.data.to_vec()));
    }
    out
}

fn json(data: &[u8]) -> serde_json::Value {
    serde_json::from_slice(data).unwrap()
}

/// The body's forward and up axes in the world (ENU) for NED Euler angles, from the rotation
/// matrix Rz(psi) Ry(theta) Rx(phi) written out (its first and third columns, NED), each NED
/// vector (n, e, d) taken to ENU as (e, n, -d) and the body's down turned up.
fn axes_by_hand(roll: f64, pitch: f64, yaw: f64) -> [[f64; 3]; 2] {
    let (sf, cf, st, ct, sp, cp) = (roll.sin(), roll.cos(), pitch.sin(), pitch.cos(), yaw.sin(), yaw.cos());
    let forward = [ct * cp, ct * sp, -st];
    let down = [cp * st * cf + sp * sf, sp * st * cf - cp * sf, ct * cf];
    [[forward[1], forward[0], -forward[2]], [-down[1], -down[0], down[2]]]
}

#[test]
fn transforms_and_track_follow_the_recorded_outputs() {
    let d = tempfile::tempdir().unwrap();
    let json_base = BASE.replace("FORMAT", "json");
    let bytes = run_case(d.path(), "json", &format!("{json_base}{POSE}"));
    let topics = by_topic(&bytes);
    assert_eq!(topics.keys().collect::<Vec<_>>(), ["/outputs", "/tf", "/track"]);
    let outputs = &topics["/outputs"];
    let tf = &topics["/tf"];
    assert_eq!(outputs.len(), 61, "t = 0, 0.1, ..., 6");
    assert_eq!(tf.len(), outputs.len(), "a transform per recorded sample");
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    let schema_of = |topic: &str| {
        let ch = summary.channels.values().find(|c| c.topic == topic).unwrap();
        let s = ch.schema.as_ref().unwrap();
        (s.name.clone(), s.encoding.clone(), ch.message_encoding.clone(), ch.metadata.clone())
    };
    let (name, encoding, message_encoding, meta) = schema_of("/tf");
    assert_eq!(
        (name.as_str(), encoding.as_str(), message_encoding.as_str()),
        ("foxglove.FrameTransform", "jsonschema", "json")
    );
    assert_eq!((meta["pose.frame"].as_str(), meta["pose.yaw"].as_str()), ("NED", "x1"));
    assert_eq!(schema_of("/track").0, "foxglove.SceneUpdate");

    let mut checked = 0;
    for (k, ((t_out, out), (t_tf, tfm))) in outputs.iter().zip(tf).enumerate() {
        assert_eq!(t_out, t_tf, "sample {k}: the same log time");
        let (o, m) = (json(out), json(tfm));
        let (x0, x1) = (o["x0"].as_f64().unwrap(), o["x1"].as_f64().unwrap());
        let ns = m["timestamp"]["sec"].as_u64().unwrap() * 1_000_000_000 + m["timestamp"]["nsec"].as_u64().unwrap();
        assert_eq!(ns, *t_tf, "sample {k}: the stamp is the log time");
        assert_eq!((m["parent_frame_id"].as_str(), m["child_frame_id"].as_str()), (Some("world"), Some("glider")));
        // x north = x0, y east = x1, z down = x0: in ENU (east, north, up) = (x1, x0, -x0), every digit.
        let tr = &m["translation"];
        assert_eq!(
            [tr["x"].as_f64(), tr["y"].as_f64(), tr["z"].as_f64()],
            [Some(x1), Some(x0), Some(-x0)],
            "sample {k}"
        );
        let r = &m["rotation"];
        let q = Quaternion {
            x: r["x"].as_f64().unwrap(),
            y: r["y"].as_f64().unwrap(),
            z: r["z"].as_f64().unwrap(),
            w: r["w"].as_f64().unwrap(),
        };
        assert!((q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0).abs() < 1e-12, "sample {k}: a unit quaternion");
        let [forward, up] = axes_by_hand(x1, x0, x1);
        for (axis, (body, want)) in [("forward", ([1.0, 0.0, 0.0], forward)), ("up", ([0.0, 0.0, 1.0], up))] {
            let got = q.rotate(body);
            assert!(
                got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-9),
                "sample {k} (t = {}): {axis} {got:?}, by hand {want:?}",
                o["time"]
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 61);
    // Several signs of each angle were met (the check above is not of one quadrant only).
    let signs: std::collections::BTreeSet<(bool, bool)> = outputs
        .iter()
        .map(|(_, o)| json(o))
        .map(|o| (o["x0"].as_f64().unwrap() > 0.0, o["x1"].as_f64().unwrap() > 0.0))
        .collect();
    assert_eq!(signs.len(), 4, "x0 and x1 took both signs together: {signs:?}");

    // The track: at samples 0, 3, ..., 60 (the last is one), each message the path so far,
    // the last point the vehicle's position to the millimetre.
    let track = &topics["/track"];
    assert_eq!(track.len(), 21);
    let points = |data: &[u8]| json(data)["entities"][0]["lines"][0]["points"].as_array().unwrap().clone();
    assert_eq!(points(&track[0].1).len(), 1);
    let last = points(&track[20].1);
    assert_eq!(last.len(), 21);
    let end = json(&tf[60].1)["translation"].clone();
    for c in ["x", "y", "z"] {
        assert!((last[20][c].as_f64().unwrap() - end[c].as_f64().unwrap()).abs() <= 0.0005, "{c}");
    }
    assert_eq!(track[20].0, tf[60].0, "the last track message is at the last sample");
}

/// The outputs' channel of a file with a pose is the same schema, metadata and message bytes as
/// without one (the pose's variables recorded anyway here), in both formats; a ros2msg file with
/// a pose has no `ros2` profile (its Foxglove channels are JSON).
#[test]
fn a_pose_leaves_the_outputs_channel_as_it_was() {
    let d = tempfile::tempdir().unwrap();
    for format in ["json", "ros2msg"] {
        let base = BASE.replace("FORMAT", format);
        let with = run_case(d.path(), &format!("{format}-with"), &format!("{base}{POSE}"));
        let without = run_case(d.path(), &format!("{format}-without"), &base);
        assert_eq!(by_topic(&with)["/outputs"], by_topic(&without)["/outputs"], "{format}");
        let channel = |b: &[u8]| {
            let s = mcap::Summary::read(b).unwrap().unwrap();
            let c = s.channels.values().find(|c| c.topic == "/outputs").unwrap().clone();
            (
                c.metadata.clone(),
                c.message_encoding.clone(),
                c.schema.as_ref().map(|s| (s.name.clone(), s.data.to_vec())),
            )
        };
        assert_eq!(channel(&with), channel(&without), "{format}");
        let profile = |b: &[u8]| match mcap::read::LinearReader::new(b).unwrap().next().unwrap().unwrap() {
            mcap::records::Record::Header(h) => h.profile,
            other => panic!("{other:?}"),
        };
        let want = if format == "ros2msg" { "ros2" } else { "" };
        assert_eq!((profile(&with).as_str(), profile(&without).as_str()), ("", want), "{format}");
    }
}

/// `plan` refuses a pose that does not fit: exit 2, the key, the line and column, what is
/// allowed; nothing is planned.
#[test]
fn a_bad_pose_is_refused_at_plan_naming_the_key() {
    let d = tempfile::tempdir().unwrap();
    let base = BASE.replace("FORMAT", "json");
    let cases: [(&str, String, &[&str]); 6] = [
        (
            "missing",
            POSE.replace("  yaw: x1\n", ""),
            &["line 6, column 3", "missing key 'yaw'", "Real output", "pose takes frame (NED or ENU)"],
        ),
        (
            "unknown variable",
            POSE.replace("pitch: x0", "pitch: x9"),
            &["line 11, column 10", "unknown variable 'x9' in pose.pitch", "did you mean"],
        ),
        (
            "not an output",
            POSE.replace("roll: x1", "roll: mu"),
            &[
                "line 10, column 9",
                "pose.roll: 'mu' is a Real with causality parameter",
                "a pose takes Real outputs",
                "'x0', 'x1'",
            ],
        ),
        ("frame", POSE.replace("NED", "NWU"), &["line 6, column 10", "pose.frame: 'NWU'", "allowed: NED, ENU"]),
        (
            "track_every",
            POSE.replace("track_every: 3", "track_every: 0"),
            &["line 13, column 16", "pose.track_every", "from 1 to 1000000, got 0"],
        ),
        ("unknown key", POSE.replace("  yaw: x1\n", "  heading: x1\n"), &["line 12", "heading", "yaw"]),
    ];
    for (what, pose, want) in cases {
        let sub = d.path().join(what.replace(' ', "-"));
        std::fs::create_dir_all(&sub).unwrap();
        let s = scenario(&sub, "vanderpol", &format!("{base}{pose}"));
        let o = runner(&["plan", s.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        for w in want {
            assert!(err.contains(w), "{what}: no {w:?} in\n{err}");
        }
    }
}

/// `fmu-runner export` of a study with a pose: the outputs' table alone, as without a pose (the
/// Foxglove channels are views of the outputs; their JSON has no `time` to be a table's).
#[test]
fn export_leaves_the_foxglove_channels_out() {
    let d = tempfile::tempdir().unwrap();
    for (name, pose) in [("with", POSE), ("without", "")] {
        let base = BASE.replace("FORMAT", "ros2msg");
        run_case(d.path(), name, &format!("{base}{pose}"));
        let (out, csv) = (d.path().join(name).join("out"), d.path().join(name).join("csv"));
        let o = runner(&["export", out.to_str().unwrap(), "-o", csv.to_str().unwrap()]);
        assert!(o.status.success(), "{name}: {}", String::from_utf8_lossy(&o.stderr));
    }
    let tables = |name: &str| files(&d.path().join(name).join("csv"));
    assert_eq!(tables("with"), tables("without"));
    for t in tables("with").iter().filter(|t| t.ends_with(".csv")) {
        let read = |name: &str| std::fs::read_to_string(d.path().join(name).join("csv").join(t)).unwrap();
        assert_eq!(read("with"), read("without"), "{t}");
    }
}

/// Metrics only (`log_samples: false`): no samples, so no pose channels either; the file is the
/// one without a pose.
#[test]
fn metrics_only_files_have_no_pose_channels() {
    let d = tempfile::tempdir().unwrap();
    let base = format!("log_samples: false\n{}", BASE.replace("FORMAT", "ros2msg"));
    let with = run_case(d.path(), "with", &format!("{base}{POSE}"));
    let without = run_case(d.path(), "without", &base);
    let topics = |b: &[u8]| {
        let s = mcap::Summary::read(b).unwrap().unwrap();
        let mut t: Vec<String> = s.channels.values().map(|c| c.topic.clone()).collect();
        t.sort();
        t
    };
    assert_eq!(topics(&with), ["/outputs"]);
    assert_eq!(topics(&with), topics(&without));
}
