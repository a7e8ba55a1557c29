//! The scenario file as written (YAML, read with serde-saphyr so every error has a line and
//! column). Names keep their source location so validation can point at them.
use std::fmt;

use serde::de::{Deserializer, MapAccess, Visitor};
use serde::Deserialize;
use serde_saphyr::Spanned;

/// A scalar value for a variable: `true`, `3`, `2.5`, `"text"`.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(untagged)]
pub enum Value {
    Bool(bool),
    Int(i64),
    Real(f64),
    Str(String),
}

impl Value {
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Bool(_) => "a boolean",
            Value::Int(_) => "an integer",
            Value::Real(_) => "a real number",
            Value::Str(_) => "a string",
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Bool(b) => write!(f, "{b}"),
            Value::Int(i) => write!(f, "{i}"),
            Value::Real(r) => write!(f, "{r:?}"),
            Value::Str(s) => write!(f, "{s}"),
        }
    }
}

/// A YAML mapping whose keys keep their location, in file order.
#[derive(Debug, Clone)]
pub struct SpannedMap<V>(pub Vec<(Spanned<String>, V)>);

impl<V> Default for SpannedMap<V> {
    fn default() -> Self {
        Self(Vec::new())
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for SpannedMap<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V2<V>(std::marker::PhantomData<V>);
        impl<'de, V: Deserialize<'de>> Visitor<'de> for V2<V> {
            type Value = SpannedMap<V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a mapping from variable names to values")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = m.next_entry::<Spanned<String>, V>()? {
                    if out.iter().any(|(o, _): &(Spanned<String>, V)| o.value == k.value) {
                        return Err(serde::de::Error::custom(format!("duplicate key {:?}", k.value)));
                    }
                    out.push((k, v));
                }
                Ok(SpannedMap(out))
            }
        }
        d.deserialize_map(V2(std::marker::PhantomData))
    }
}

/// Output encoding of the MCAP messages.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// ros2msg schema, CDR little-endian messages (compact, fast).
    #[default]
    Ros2msg,
    /// jsonschema schema, JSON messages (for debugging).
    Json,
}

/// Chunk compression of the MCAP files.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Compression {
    /// zstd, level 1, no worker threads (rayon owns the cores): the smallest files.
    Zstd,
    /// LZ4 frames (the default): about three quarters of zstd's cost per message for files
    /// about 3 % larger (the README's performance table).
    #[default]
    Lz4,
    /// Uncompressed chunks: larger files, less CPU per step.
    None,
}

/// A reduction of one output over the communication points of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MetricKind {
    Final,
    Min,
    Max,
    /// Arithmetic mean over the communication points (start point included).
    Mean,
    /// Trapezoidal integral over simulated time, in the variable's unit times seconds.
    Integral,
}

impl MetricKind {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Final => "final",
            Self::Min => "min",
            Self::Max => "max",
            Self::Mean => "mean",
            Self::Integral => "integral",
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedCase {
    pub name: Spanned<String>,
    #[serde(default)]
    pub set: SpannedMap<Value>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Matrix {
    /// Cartesian product of these axes, the first one varying slowest (each value keeps its
    /// place in the file, for a message about it).
    #[serde(default)]
    pub product: SpannedMap<Vec<Spanned<Value>>>,
    /// Axes of equal length taken together, row by row (innermost).
    #[serde(default)]
    pub zip: SpannedMap<Vec<Spanned<Value>>>,
    /// Named cases, each with its own overrides (outermost).
    #[serde(default)]
    pub cases: Vec<NamedCase>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedEvent {
    /// Simulated time, s: applied at the first communication point at or after it.
    pub time: Spanned<f64>,
    pub set: SpannedMap<Value>,
}

fn yes() -> bool {
    true
}

/// One instance of a system.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InstanceFile {
    /// Path of its .fmu, relative to the scenario file (the same FMU may serve several).
    pub fmu: Spanned<String>,
    /// It steps at every `step_multiple`-th communication point, over that many steps.
    #[serde(default)]
    pub step_multiple: Option<Spanned<i64>>,
}

/// A connection: `from` an output `<instance>.<variable>` `to` an input.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionFile {
    pub from: Spanned<String>,
    pub to: Spanned<String>,
}

/// Several connected FMU instances as the model of every case.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemFile {
    /// An SSP archive (relative to the scenario file) whose system this is: its components are
    /// the instances, its connections and parameter bindings are used (the scenario's own
    /// `parameters` override the bindings). Not with `instances` or `connections`.
    pub ssp: Option<Spanned<String>>,
    /// Instance name -> its FMU; names are letters, digits and `_`, and prefix the variables
    /// (`plant.depth`).
    #[serde(default)]
    pub instances: SpannedMap<InstanceFile>,
    #[serde(default)]
    pub connections: Vec<ConnectionFile>,
    /// jacobi (default) or gauss-seidel.
    #[serde(default)]
    pub algorithm: crate::system::Algorithm,
    /// Jacobi: step the instances of a communication point on parallel threads.
    #[serde(default)]
    pub parallel: bool,
    /// What to do with an algebraic loop: error (default) or break.
    #[serde(default)]
    pub loops: crate::system::Loops,
}

/// The scenario file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Path of the .fmu, relative to the scenario file (or a `system`).
    pub fmu: Option<Spanned<String>>,
    /// Several connected FMUs instead of one `fmu`.
    pub system: Option<SystemFile>,
    /// Start time, s (default: the FMU's DefaultExperiment, else 0).
    pub start_time: Option<f64>,
    /// Stop time, s (default: the FMU's DefaultExperiment).
    pub stop_time: Option<f64>,
    /// Communication step, s (default: the FMU's DefaultExperiment stepSize).
    pub step: Option<Spanned<f64>>,
    /// The most communication steps a case may take, (stop_time - start_time) / step (default
    /// 1e9; at most 2^53): a plan above it is refused.
    pub max_steps: Option<Spanned<i64>>,
    /// The most cases the matrix may expand to (default 100,000; at most 2^32): a plan above it
    /// is refused before a case is made.
    pub max_cases: Option<Spanned<i64>>,
    /// Output interval, s: a multiple of `step` (default: `step`).
    pub output_interval: Option<Spanned<f64>>,
    /// Variables recorded (default: every causality="output" variable).
    pub outputs: Option<Vec<Spanned<String>>>,
    /// Per-case wall-clock limit, s.
    pub timeout_s: Option<f64>,
    /// Per-case memory limit, MiB: the data segment of the case's process (heap and anonymous
    /// mappings, `RLIMIT_DATA`). Enforced only when cases run in their own processes.
    pub memory_limit_mb: Option<Spanned<f64>>,
    /// Message encoding: ros2msg (default) or json.
    #[serde(default)]
    pub format: Format,
    /// MCAP chunk compression: lz4 (default), zstd or none.
    #[serde(default)]
    pub compression: Compression,
    /// Write the per-step messages (default true). False is the metrics-only mode: every case
    /// still gets its MCAP file with the case and result metadata and the attachments, its row
    /// and metrics, but no message per step.
    #[serde(default = "yes")]
    pub log_samples: bool,
    /// Fixed parameters of every case.
    #[serde(default)]
    pub parameters: SpannedMap<Value>,
    #[serde(default)]
    pub matrix: Matrix,
    #[serde(default)]
    pub events: Vec<TimedEvent>,
    /// Input signals: variable -> [[time_s, value], ...], linear between points, held outside.
    #[serde(default)]
    pub inputs: SpannedMap<Vec<[f64; 2]>>,
    /// Reductions: variable -> [final, min, max, mean, integral].
    #[serde(default)]
    pub metrics: SpannedMap<Vec<MetricKind>>,
    /// The vehicle's pose: which outputs place and orient it, for the `/tf` and `/track`
    /// channels Foxglove's 3-D panel draws (docs/scale-out.md, "Looking at a flight").
    pub pose: Option<Spanned<PoseFile>>,
}

/// `pose:` as written: the frame, and the Real output of each coordinate and Euler angle. Every
/// key but `track_every` is checked for at plan time (a missing one is named), so all are
/// optional here.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseFile {
    /// `NED` (x north, y east, z down; roll, pitch, yaw of a body x forward, y starboard, z
    /// down) or `ENU` (x east, y north, z up; body x forward, y port, z up).
    pub frame: Option<Spanned<String>>,
    pub x: Option<Spanned<String>>,
    pub y: Option<Spanned<String>>,
    pub z: Option<Spanned<String>>,
    /// Euler ZYX angles, rad: yaw about z, then pitch about the new y, then roll about x.
    pub roll: Option<Spanned<String>>,
    pub pitch: Option<Spanned<String>>,
    pub yaw: Option<Spanned<String>>,
    /// A point of the track every this many recorded samples (default 10).
    pub track_every: Option<Spanned<i64>>,
}
