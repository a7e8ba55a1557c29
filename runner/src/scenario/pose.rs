//! The vehicle's pose as a scenario declares it (`pose:`): the frame the FMU's outputs are in and
//! the Real output of each coordinate and Euler angle, checked against the model description.
//! The runner draws nothing of its own from them; `sim::foxglove` turns each recorded sample into
//! the transform and track Foxglove's 3-D panel shows (docs/scale-out.md, "Looking at a flight").
use serde_saphyr::Spanned;

use super::model::PoseFile;
use super::validate::{issue_at, lookup, Issue};
use crate::fmu::{Causality, ModelDescription, ScalarVariable, VarType};

/// The frame a pose's outputs are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Frame {
    /// x north, y east, z down; the body x forward, y starboard, z down; yaw clockwise from
    /// north seen from above, pitch nose up, roll starboard side down.
    Ned,
    /// x east, y north, z up; the body x forward, y port, z up; yaw counter-clockwise from
    /// east, pitch nose down, roll starboard side down.
    Enu,
}

impl Frame {
    pub fn as_str(self) -> &'static str {
        match self {
            Frame::Ned => "NED",
            Frame::Enu => "ENU",
        }
    }
}

/// The keys of `pose:` that name an output, in the order [`PoseSpec::recorded`] keeps them.
pub const KEYS: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
/// A track point every this many recorded samples unless `track_every` says otherwise.
pub const DEFAULT_TRACK_EVERY: u64 = 10;
/// The largest `track_every`.
pub const MAX_TRACK_EVERY: u64 = 1_000_000;

/// A checked pose: its frame, the index in `Plan::recorded` of each of [`KEYS`], and the
/// track's spacing in recorded samples.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PoseSpec {
    pub frame: Frame,
    /// Indices into `Plan::recorded`: x, y, z, roll, pitch, yaw.
    pub recorded: [usize; 6],
    /// Variable names, in the same order (for the case metadata).
    pub variables: [String; 6],
    pub track_every: u64,
}

/// What each key of [`KEYS`] is, for a message about it.
fn meaning(key: &str) -> &'static str {
    match key {
        "x" => "the first coordinate in m: north in NED, east in ENU",
        "y" => "the second coordinate in m: east in NED, north in ENU",
        "z" => "the third coordinate in m: down in NED, up in ENU",
        "roll" => "the roll angle in rad: Euler ZYX, about the body x axis, last",
        "pitch" => "the pitch angle in rad: Euler ZYX, about the body y axis, second",
        _ => "the yaw angle in rad: Euler ZYX, about the frame's z axis, first",
    }
}

const ALLOWED_KEYS: &str =
    "pose takes frame (NED or ENU), x, y, z, roll, pitch, yaw (each a Real output) and optionally track_every";

/// Checks `pose` against the model description: the frame, then each of [`KEYS`] present and a
/// Real output. Gives the frame, the variables in [`KEYS`] order and the track spacing, or every
/// problem found.
pub fn check<'m>(
    pose: &Spanned<PoseFile>,
    md: &'m ModelDescription,
) -> Result<(Frame, Vec<&'m ScalarVariable>, u64), Vec<Issue>> {
    let p = &pose.value;
    let mut issues = Vec::new();
    let frame = match &p.frame {
        None => {
            issues.push(issue_at(pose, format!("pose: missing key 'frame' (NED or ENU); {ALLOWED_KEYS}")));
            Frame::Ned
        }
        Some(f) => match f.value.as_str() {
            "NED" => Frame::Ned,
            "ENU" => Frame::Enu,
            other => {
                issues.push(issue_at(
                    f,
                    format!("pose.frame: '{other}' is not a frame the runner knows; allowed: NED, ENU"),
                ));
                Frame::Ned
            }
        },
    };
    let given = [&p.x, &p.y, &p.z, &p.roll, &p.pitch, &p.yaw];
    let mut vars = Vec::new();
    for (key, name) in KEYS.iter().zip(given) {
        let Some(name) = name else {
            issues.push(issue_at(
                pose,
                format!("pose: missing key '{key}', {}, a Real output; {ALLOWED_KEYS}", meaning(key)),
            ));
            continue;
        };
        match lookup(md, name, &format!("pose.{key}")) {
            Ok((_, v)) if v.var_type == VarType::Real && v.causality == Causality::Output => vars.push(v),
            Ok((_, v)) => issues.push(issue_at(
                name,
                format!(
                    "pose.{key}: '{}' is a {} with causality {}; a pose takes Real outputs ({key}: {}), e.g. {}",
                    v.name,
                    v.var_type.as_str(),
                    v.causality.as_str(),
                    meaning(key),
                    real_outputs(md)
                ),
            )),
            Err(i) => issues.push(i),
        }
    }
    let track_every = match &p.track_every {
        None => DEFAULT_TRACK_EVERY,
        Some(n) if n.value >= 1 && n.value as u64 <= MAX_TRACK_EVERY => n.value as u64,
        Some(n) => {
            issues.push(issue_at(
                n,
                format!(
                    "pose.track_every must be a whole number of recorded samples from 1 to {MAX_TRACK_EVERY}, got {}",
                    n.value
                ),
            ));
            DEFAULT_TRACK_EVERY
        }
    };
    if issues.is_empty() {
        Ok((frame, vars, track_every))
    } else {
        Err(issues)
    }
}

/// Up to four of the FMU's Real outputs, quoted, for a message.
fn real_outputs(md: &ModelDescription) -> String {
    let names: Vec<String> = md
        .output_variables()
        .filter(|v| v.var_type == VarType::Real)
        .take(4)
        .map(|v| format!("'{}'", v.name))
        .collect();
    if names.is_empty() {
        "none: this FMU has no Real output".into()
    } else {
        names.join(", ")
    }
}
