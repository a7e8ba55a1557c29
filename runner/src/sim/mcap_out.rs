//! One MCAP file per case: a flat message per output point on `/outputs` (ros2msg + CDR by
//! default, jsonschema + JSON as an option), log time from simulated time, channel metadata
//! mapping each field to its FMU variable and unit, a `case` metadata record, a `result`
//! metadata record, and the scenario and modelDescription.xml as attachments. No wall clock
//! anywhere, so a rerun gives the same bytes.
use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::PathBuf;

use super::case::value_text;
use super::foxglove;
pub use super::record::{slots, Sample, Slot};
use super::record::{Outcome, Point, RecordError, Recorder};
use crate::fmu::VarType;
use crate::scenario::pose::{Frame, PoseSpec};
use crate::scenario::{Case, Compression, Format, Plan, Typed, VarRef};

/// A ros2msg field name for an FMU variable name: lower case, `[a-z0-9_]`, starts with a
/// letter, unique among the fields (and never `time`).
pub fn field_names(recorded: &[VarRef]) -> Vec<String> {
    let fields: Vec<String> = recorded.iter().map(|r| ros2msg_field(&r.name)).collect();
    unique_labels(fields.iter().map(String::as_str))
}

/// `Attitude.Pitch[1]` -> `attitude_pitch_1`; a name that does not start with a letter gets `v_`.
fn ros2msg_field(name: &str) -> String {
    let mut s: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    let s = s.trim_matches('_').to_string();
    if s.starts_with(|c: char| c.is_ascii_lowercase()) {
        s
    } else {
        format!("v_{s}")
    }
}

fn ros2msg_type(t: VarType) -> &'static str {
    match t {
        VarType::Real => "float64",
        VarType::Integer | VarType::Enumeration => "int32",
        VarType::Boolean => "bool",
        VarType::String => "string",
    }
}

/// The ros2msg schema text: `float64 time` then one field per recorded variable.
pub fn ros2msg_schema(recorded: &[VarRef], fields: &[String]) -> String {
    let mut s = String::from("# Outputs of an FMI 2.0 FMU at one communication point (fmurunner)\nfloat64 time\n");
    for (r, f) in recorded.iter().zip(fields) {
        s.push_str(&format!("{} {f}\n", ros2msg_type(r.var_type)));
    }
    s
}

fn json_schema(recorded: &[VarRef]) -> String {
    let mut props = serde_json::Map::new();
    props.insert("time".into(), serde_json::json!({"type": "number"}));
    for r in recorded {
        let t = match r.var_type {
            VarType::Real => "number",
            VarType::Integer | VarType::Enumeration => "integer",
            VarType::Boolean => "boolean",
            VarType::String => "string",
        };
        props.insert(r.name.clone(), serde_json::json!({"type": t}));
    }
    serde_json::json!({"type": "object", "properties": props}).to_string()
}

/// CDR (XCDR1, little endian) of a flat message; alignment counted from after the 4-byte
/// encapsulation header.
pub fn encode_cdr(time: f64, sample: &Sample, slots: &[Slot], buf: &mut Vec<u8>) {
    fn align(buf: &mut Vec<u8>, n: usize) {
        while !(buf.len() - 4).is_multiple_of(n) {
            buf.push(0);
        }
    }
    buf.clear();
    buf.extend_from_slice(&[0x00, 0x01, 0x00, 0x00]);
    buf.extend_from_slice(&time.to_le_bytes());
    for s in slots {
        match *s {
            Slot::Real(i) => {
                align(buf, 8);
                buf.extend_from_slice(&sample.reals[i].to_le_bytes());
            }
            Slot::Int(i) => {
                align(buf, 4);
                buf.extend_from_slice(&sample.ints[i].to_le_bytes());
            }
            Slot::Bool(i) => buf.push(sample.bools[i] as u8),
            Slot::Str(i) => {
                align(buf, 4);
                let b = sample.strings[i].as_bytes();
                buf.extend_from_slice(&((b.len() + 1) as u32).to_le_bytes());
                buf.extend_from_slice(b);
                buf.push(0);
            }
        }
    }
}

/// The JSON message's keys in the order `serde_json`'s map writes them (sorted, or insertion
/// order under its `preserve_order` feature: read off a map built once), each pre-encoded as
/// `"name":`, with the slot of its value (`None`: the time).
fn json_keys(slots: &[Slot], recorded: &[VarRef]) -> Vec<(Vec<u8>, Option<Slot>)> {
    let mut m = serde_json::Map::new();
    m.insert("time".into(), serde_json::Value::Null);
    for r in recorded {
        m.insert(r.name.clone(), serde_json::Value::Null);
    }
    m.keys()
        .map(|k| {
            let mut key = serde_json::to_vec(k).expect("a string encodes");
            key.push(b':');
            let slot = recorded.iter().position(|r| r.name == *k).map(|i| slots[i]);
            (key, slot)
        })
        .collect()
}

/// One sample as a JSON object, written straight into `buf` (no map, no key copies): the same
/// bytes `serde_json` writes for the map of time and values (checked by a test).
fn encode_json(time: f64, sample: &Sample, keys: &[(Vec<u8>, Option<Slot>)], buf: &mut Vec<u8>) {
    buf.clear();
    buf.push(b'{');
    for (n, (key, slot)) in keys.iter().enumerate() {
        if n > 0 {
            buf.push(b',');
        }
        buf.extend_from_slice(key);
        let w = &mut *buf;
        let r = match *slot {
            None => serde_json::to_writer(w, &time),
            Some(Slot::Real(i)) => serde_json::to_writer(w, &sample.reals[i]),
            Some(Slot::Int(i)) => serde_json::to_writer(w, &sample.ints[i]),
            Some(Slot::Bool(i)) => serde_json::to_writer(w, &sample.bools[i]),
            Some(Slot::Str(i)) => serde_json::to_writer(w, &sample.strings[i]),
        };
        r.expect("in-memory JSON");
    }
    buf.push(b'}');
}

/// Simulated seconds to MCAP nanoseconds.
pub fn log_time_ns(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}

/// A buffered writer that knows its position, so `stream_position()` (which the MCAP writer asks
/// for often) does not flush the buffer and cost two system calls each time.
pub struct PosWriter<W: Write + Seek> {
    inner: BufWriter<W>,
    pos: u64,
    /// Set: the bytes written from here on are also kept, from `captured.0` on.
    capturing: std::sync::Arc<std::sync::atomic::AtomicBool>,
    captured: Option<(u64, Vec<u8>)>,
}

impl<W: Write + Seek> PosWriter<W> {
    pub fn new(inner: W) -> Self {
        Self { inner: BufWriter::with_capacity(1 << 20, inner), pos: 0, capturing: Default::default(), captured: None }
    }
    pub fn into_inner(self) -> Result<W, std::io::Error> {
        self.inner.into_inner().map_err(|e| e.into_error())
    }
}

impl<W: Write + Seek> Write for PosWriter<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        if self.capturing.load(std::sync::atomic::Ordering::Relaxed) {
            let at = self.pos;
            self.captured.get_or_insert_with(|| (at, Vec::new())).1.extend_from_slice(&buf[..n]);
        }
        self.pos += n as u64;
        Ok(n)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

impl<W: Write + Seek> Seek for PosWriter<W> {
    fn seek(&mut self, to: std::io::SeekFrom) -> std::io::Result<u64> {
        if to == std::io::SeekFrom::Current(0) {
            return Ok(self.pos);
        }
        self.pos = self.inner.seek(to)?;
        Ok(self.pos)
    }
}

pub struct CaseWriter<W: Write + Seek> {
    writer: mcap::Writer<PosWriter<W>>,
    /// The writer's [`PosWriter::capturing`]: on for the summary section.
    capturing: std::sync::Arc<std::sync::atomic::AtomicBool>,
    streams: Vec<Stream>,
    format: Format,
    buf: Vec<u8>,
    pose: Option<PoseStream>,
}

/// The Foxglove channels of a pose: where its six values sit in a sample, the two channels,
/// and the track so far.
struct PoseStream {
    frame: Frame,
    /// x, y, z, roll, pitch, yaw: indices into `Sample::reals`.
    reals: [usize; 6],
    tf: u16,
    tf_sequence: u32,
    track: u16,
    track_sequence: u32,
    path: foxglove::Track,
    /// The last sample's time and world position, and whether it joined the track.
    last: Option<(u64, [f64; 3], bool)>,
}

impl PoseStream {
    fn new<W: Write + Seek>(
        writer: &mut mcap::Writer<PosWriter<W>>,
        p: &PoseSpec,
        all_slots: &[Slot],
        recorded: &[VarRef],
    ) -> Result<Self, mcap::McapError> {
        let mut reals = [0usize; 6];
        for (k, &i) in p.recorded.iter().enumerate() {
            match all_slots[i] {
                Slot::Real(r) => reals[k] = r,
                // The plan admits Real outputs only (scenario::pose::check).
                _ => {
                    return Err(mcap::McapError::Io(std::io::Error::other(format!(
                        "the pose variable '{}' is not a Real",
                        recorded[i].name
                    ))))
                }
            }
        }
        let mut meta = BTreeMap::new();
        meta.insert("pose.frame".to_string(), p.frame.as_str().to_string());
        for (key, name) in crate::scenario::pose::KEYS.iter().zip(&p.variables) {
            meta.insert(format!("pose.{key}"), name.clone());
        }
        meta.insert("world_frame".to_string(), format!("{} (ENU: x east, y north, z up)", foxglove::WORLD_FRAME));
        let tf_schema = writer.add_schema(
            foxglove::FRAME_TRANSFORM,
            "jsonschema",
            foxglove::FRAME_TRANSFORM_SCHEMA.trim_end().as_bytes(),
        )?;
        let tf = writer.add_channel(tf_schema, foxglove::TF_TOPIC, "json", &meta)?;
        let track_schema = writer.add_schema(
            foxglove::SCENE_UPDATE,
            "jsonschema",
            foxglove::SCENE_UPDATE_SCHEMA.trim_end().as_bytes(),
        )?;
        meta.insert("track_every".to_string(), p.track_every.to_string());
        meta.insert("track_max_points".to_string(), foxglove::TRACK_MAX_POINTS.to_string());
        let track = writer.add_channel(track_schema, foxglove::TRACK_TOPIC, "json", &meta)?;
        Ok(PoseStream {
            frame: p.frame,
            reals,
            tf,
            tf_sequence: 0,
            track,
            track_sequence: 0,
            path: foxglove::Track::new(p.track_every),
            last: None,
        })
    }

    /// The transform at `ns`, and the track when a point joined it.
    fn write<W: Write + Seek>(
        &mut self,
        writer: &mut mcap::Writer<PosWriter<W>>,
        ns: u64,
        sample: &Sample,
    ) -> Result<(), mcap::McapError> {
        let v = |k: usize| sample.reals[self.reals[k]];
        let position = foxglove::world_position(self.frame, [v(0), v(1), v(2)]);
        let rotation = foxglove::world_rotation(self.frame, v(3), v(4), v(5));
        let header = |channel_id, sequence| mcap::records::MessageHeader {
            channel_id,
            sequence,
            log_time: ns,
            publish_time: ns,
        };
        writer.write_to_known_channel(
            &header(self.tf, self.tf_sequence),
            &foxglove::frame_transform(ns, position, rotation),
        )?;
        self.tf_sequence += 1;
        let joined = self.path.push(position);
        self.last = Some((ns, position, joined));
        if joined {
            self.write_track(writer, ns, position)?;
        }
        Ok(())
    }

    fn write_track<W: Write + Seek>(
        &mut self,
        writer: &mut mcap::Writer<PosWriter<W>>,
        ns: u64,
        position: [f64; 3],
    ) -> Result<(), mcap::McapError> {
        let msg = foxglove::track_update(ns, &self.path.through(position));
        let header = mcap::records::MessageHeader {
            channel_id: self.track,
            sequence: self.track_sequence,
            log_time: ns,
            publish_time: ns,
        };
        self.track_sequence += 1;
        writer.write_to_known_channel(&header, &msg)
    }

    /// The track through the last sample, unless its message was written with it.
    fn close<W: Write + Seek>(&mut self, writer: &mut mcap::Writer<PosWriter<W>>) -> Result<(), mcap::McapError> {
        match self.last.take() {
            Some((ns, position, false)) => self.write_track(writer, ns, position),
            _ => Ok(()),
        }
    }
}

/// One channel and the part of each sample it carries.
struct Stream {
    channel: u16,
    sequence: u32,
    slots: Vec<Slot>,
    /// JSON: the keys in the order they are written, each with its value's slot.
    json_keys: Vec<(Vec<u8>, Option<Slot>)>,
}

/// A channel of the file: its topic, its message type and the recorded variables it carries,
/// each under a label (the field's name before [`field_names`] makes it a ros2msg field).
#[derive(Debug, Clone, PartialEq)]
pub struct Topic {
    pub topic: String,
    /// The message type: `fmurunner/msg/<type>` (ros2msg) or `fmurunner.<type>` (JSON).
    pub message_type: String,
    /// (index into the recorded variables, label).
    pub fields: Vec<(usize, String)>,
}

impl Topic {
    /// The one channel of a single FMU's file: [`TOPIC`], every recorded variable by its name.
    pub fn outputs(recorded: &[VarRef]) -> Topic {
        Topic {
            topic: TOPIC.into(),
            message_type: "Outputs".into(),
            fields: recorded.iter().enumerate().map(|(i, r)| (i, r.name.clone())).collect(),
        }
    }
}

/// The channels of a case's file: [`Topic::outputs`] for one FMU; for a system, one topic
/// `/<instance>/outputs` per instance with recorded variables (labelled by the instance's own
/// names) and `/connections`, each connection's value as its destination input received it
/// (labelled `from -> to`).
pub fn topics(plan: &Plan) -> Vec<Topic> {
    let Some(w) = &plan.model.wiring else {
        return vec![Topic::outputs(&plan.recorded)];
    };
    let mut out = Vec::new();
    for spec in &w.instances {
        let prefix = format!("{}.", spec.name);
        let fields: Vec<(usize, String)> = plan
            .recorded
            .iter()
            .enumerate()
            .filter_map(|(i, r)| r.name.strip_prefix(&prefix).map(|local| (i, local.to_string())))
            .collect();
        if !fields.is_empty() {
            out.push(Topic {
                topic: format!("/{}/outputs", spec.name),
                message_type: format!("{}Outputs", camel(&spec.name)),
                fields,
            });
        }
    }
    let conns: Vec<(usize, String)> = w
        .connections
        .iter()
        .filter_map(|c| plan.recorded.iter().position(|r| r.name == c.to.name).map(|i| (i, c.label())))
        .collect();
    if !conns.is_empty() {
        out.push(Topic { topic: "/connections".into(), message_type: "Connections".into(), fields: conns });
    }
    out
}

/// The labels with `time` and repeats renamed `<label>_2`, `_3`, ...: a message's field names.
fn unique_labels<'a>(labels: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut used: Vec<String> = vec!["time".into()];
    labels
        .map(|l| {
            let mut cand = l.to_string();
            let mut k = 2;
            while used.contains(&cand) {
                cand = format!("{l}_{k}");
                k += 1;
            }
            used.push(cand.clone());
            cand
        })
        .collect()
}

/// `wing_2a` -> `Wing2a`: a ros2msg type name part.
fn camel(name: &str) -> String {
    let mut out = String::new();
    let mut up = true;
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(if up { c.to_ascii_uppercase() } else { c });
            up = false;
        } else {
            up = true;
        }
    }
    if !out.starts_with(|c: char| c.is_ascii_alphabetic()) {
        out.insert(0, 'I');
    }
    out
}

pub const TOPIC: &str = "/outputs";

/// How the messages are framed in the file: the chunk size and which CRCs are computed. The
/// defaults are the measured choice (`cargo bench -p fmu-runner --bench logging`, README
/// "Performance"); the other settings are there to measure against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Framing {
    /// Uncompressed bytes of messages per chunk.
    pub chunk_size: u64,
    /// A CRC of each chunk's uncompressed records. The data section's CRC (over the bytes as
    /// written) is always computed, so a reader that streams the whole file can check it even
    /// without these.
    pub chunk_crcs: bool,
    /// A message index after each chunk (each message's time and offset in it), for readers
    /// that seek to a time inside a chunk; the chunk index (a chunk's time range) is always
    /// written.
    pub message_indexes: bool,
}

impl Default for Framing {
    fn default() -> Self {
        Framing {
            chunk_size: DEFAULT_CHUNK_SIZE,
            chunk_crcs: DEFAULT_CHUNK_CRCS,
            message_indexes: DEFAULT_MESSAGE_INDEXES,
        }
    }
}

/// Whether each chunk is followed by its message index: yes. The indexed reader of `@mcap/core`,
/// which Foxglove opens a file with, refuses a file whose chunk indexes list no message index
/// ("a chunk index without message indexes and non-zero start and end times"); the stage
/// scripts/test.d/42-foxglove.sh reads every kind of file the runner writes with it. The index
/// costs 16 bytes a message (README, "Performance").
pub const DEFAULT_MESSAGE_INDEXES: bool = true;

/// The chunk size of the runner's files, bytes (the mcap library's own default: 64 KiB chunks
/// cost more a message, 4 MiB ones no less).
pub const DEFAULT_CHUNK_SIZE: u64 = 768 * 1024;
/// Whether chunks carry their own CRC: yes. A reader that seeks to a chunk checks it (the data
/// section's CRC is checked only by one that streams the whole file); it costs 5–15 % of a
/// message's logging.
pub const DEFAULT_CHUNK_CRCS: bool = true;

impl<W: Write + Seek> CaseWriter<W> {
    pub fn new(
        out: W,
        format: Format,
        compression: Compression,
        recorded: &[VarRef],
        model_identifier: &str,
    ) -> Result<Self, mcap::McapError> {
        Self::with_framing(out, format, compression, Framing::default(), recorded, model_identifier)
    }

    /// [`CaseWriter::new`] with another framing than the default.
    pub fn with_framing(
        out: W,
        format: Format,
        compression: Compression,
        framing: Framing,
        recorded: &[VarRef],
        model_identifier: &str,
    ) -> Result<Self, mcap::McapError> {
        Self::with_topics(out, format, compression, framing, recorded, &[Topic::outputs(recorded)], model_identifier)
    }

    /// A writer with one channel per topic, each carrying its fields of every sample.
    pub fn with_topics(
        out: W,
        format: Format,
        compression: Compression,
        framing: Framing,
        recorded: &[VarRef],
        topics: &[Topic],
        model_identifier: &str,
    ) -> Result<Self, mcap::McapError> {
        Self::with_pose(out, format, compression, framing, recorded, topics, model_identifier, None)
    }

    /// [`CaseWriter::with_topics`], and with a pose the Foxglove channels [`foxglove::TF_TOPIC`]
    /// and [`foxglove::TRACK_TOPIC`] after the topics' (JSON in either format; a ros2msg file
    /// with them has no `ros2` profile, whose channels are CDR only).
    #[allow(clippy::too_many_arguments)]
    pub fn with_pose(
        out: W,
        format: Format,
        compression: Compression,
        framing: Framing,
        recorded: &[VarRef],
        topics: &[Topic],
        model_identifier: &str,
        pose: Option<&PoseSpec>,
    ) -> Result<Self, mcap::McapError> {
        let opts = mcap::WriteOptions::new()
            .compression(match compression {
                Compression::Zstd => Some(mcap::Compression::Zstd),
                Compression::Lz4 => Some(mcap::Compression::Lz4),
                Compression::None => None,
            })
            .compression_level(1)
            .compression_threads(0)
            .chunk_size(Some(framing.chunk_size))
            .calculate_chunk_crcs(framing.chunk_crcs)
            .emit_message_indexes(framing.message_indexes)
            .calculate_data_section_crc(true)
            .profile(match (format, pose) {
                (Format::Ros2msg, None) => "ros2",
                _ => "",
            })
            .library(format!("fmurunner {}", env!("CARGO_PKG_VERSION")));
        let out = PosWriter::new(out);
        let capturing = out.capturing.clone();
        let mut writer = opts.create(out)?;
        let (all_slots, _) = slots(recorded);
        let mut streams = Vec::new();
        for t in topics {
            // The topic's variables under their labels, made unique (a label `time` would be the
            // message's own time).
            let labels = unique_labels(t.fields.iter().map(|(_, l)| l.as_str()));
            let sub: Vec<VarRef> = t
                .fields
                .iter()
                .zip(&labels)
                .map(|((i, _), label)| VarRef { name: label.clone(), ..recorded[*i].clone() })
                .collect();
            let fields = field_names(&sub);
            let schema = match format {
                Format::Ros2msg => writer.add_schema(
                    &format!("fmurunner/msg/{}", t.message_type),
                    "ros2msg",
                    ros2msg_schema(&sub, &fields).as_bytes(),
                )?,
                Format::Json => writer.add_schema(
                    &format!("fmurunner.{}", t.message_type),
                    "jsonschema",
                    json_schema(&sub).as_bytes(),
                )?,
            };
            let mut meta = BTreeMap::new();
            meta.insert("model_identifier".to_string(), model_identifier.to_string());
            meta.insert(
                "field.time".to_string(),
                serde_json::json!({"variable": null, "unit": "s", "type": "Real", "description": "simulated time"})
                    .to_string(),
            );
            for (((i, _), label), f) in t.fields.iter().zip(&labels).zip(&fields) {
                let r = &recorded[*i];
                let key = match format {
                    Format::Ros2msg => f.clone(),
                    Format::Json => label.clone(),
                };
                meta.insert(
                    format!("field.{key}"),
                    serde_json::json!({"variable": r.name, "unit": r.unit, "type": r.var_type.as_str(), "value_reference": r.value_reference}).to_string(),
                );
            }
            let encoding = match format {
                Format::Ros2msg => "cdr",
                Format::Json => "json",
            };
            let channel = writer.add_channel(schema, &t.topic, encoding, &meta)?;
            let slots: Vec<Slot> = t.fields.iter().map(|(i, _)| all_slots[*i]).collect();
            let json_keys = if format == Format::Json { json_keys(&slots, &sub) } else { Vec::new() };
            streams.push(Stream { channel, sequence: 0, slots, json_keys });
        }
        let pose = match pose {
            None => None,
            Some(p) => Some(PoseStream::new(&mut writer, p, &all_slots, recorded)?),
        };
        Ok(Self { writer, capturing, streams, format, buf: Vec::with_capacity(256), pose })
    }

    /// One message per topic at `time` (and a pose's transform, and its track every few).
    pub fn write_sample(&mut self, time: f64, sample: &Sample) -> Result<(), mcap::McapError> {
        let ns = log_time_ns(time);
        if let Some(p) = &mut self.pose {
            p.write(&mut self.writer, ns, sample)?;
        }
        for st in &mut self.streams {
            match self.format {
                Format::Ros2msg => encode_cdr(time, sample, &st.slots, &mut self.buf),
                Format::Json => encode_json(time, sample, &st.json_keys, &mut self.buf),
            }
            let header = mcap::records::MessageHeader {
                channel_id: st.channel,
                sequence: st.sequence,
                log_time: ns,
                publish_time: ns,
            };
            st.sequence += 1;
            self.writer.write_to_known_channel(&header, &self.buf)?;
        }
        Ok(())
    }

    /// A metadata record. A pose's track gets its message through the last sample first, so a
    /// case's track ends in the data before the `result` record (in the same chunk as the samples).
    pub fn metadata(&mut self, name: &str, metadata: BTreeMap<String, String>) -> Result<(), mcap::McapError> {
        if let Some(p) = &mut self.pose {
            p.close(&mut self.writer)?;
        }
        self.writer.write_metadata(&mcap::records::Metadata { name: name.to_string(), metadata })
    }

    pub fn attach(&mut self, name: &str, media_type: &str, data: &[u8]) -> Result<(), mcap::McapError> {
        self.writer.attach(&mcap::Attachment {
            log_time: 0,
            create_time: 0,
            name: name.to_string(),
            media_type: media_type.to_string(),
            data: Cow::Borrowed(data),
        })
    }

    /// Writes the summary section and flushes; the file is complete after this. A pose's track
    /// gets its last message first, ending at the last sample, however the run ended.
    pub fn finish(mut self) -> Result<W, std::io::Error> {
        if let Some(p) = &mut self.pose {
            p.close(&mut self.writer).map_err(std::io::Error::other)?;
        }
        // The last chunk out, then the summary section kept as it is written, to be put in
        // order (the mcap crate writes its schemas and channels in a hash map's order, which
        // differs from one writer to the next: a rerun must give the same bytes).
        self.writer.flush().map_err(std::io::Error::other)?;
        self.capturing.store(true, std::sync::atomic::Ordering::Relaxed);
        self.writer.finish().map_err(std::io::Error::other)?;
        let mut out = self.writer.into_inner();
        out.capturing.store(false, std::sync::atomic::Ordering::Relaxed);
        if let Some((start, tail)) = out.captured.take() {
            if let Some((at, bytes)) = ordered_summary(start, &tail) {
                out.seek(std::io::SeekFrom::Start(at))?;
                out.write_all(&bytes)?;
            }
        }
        out.into_inner()
    }
}

/// The end of a file, `tail` (written from offset `start` on, through the footer and the closing
/// magic), with the schema and channel records of its summary section each in the order of their
/// ids and the footer's summary CRC recomputed: the offset and the bytes that replace those from
/// there up to the end of the footer's CRC. `None` if there is nothing to reorder or the tail is
/// not the end of an MCAP file with its summary in it. The groups keep their places and lengths,
/// so the summary offsets stay right.
pub fn ordered_summary(start: u64, tail: &[u8]) -> Option<(u64, Vec<u8>)> {
    const MAGIC: usize = 8;
    const FOOTER: usize = 1 + 8 + 8 + 8 + 4;
    let footer_at = tail.len().checked_sub(MAGIC + FOOTER)?;
    let footer = &tail[footer_at..tail.len() - MAGIC];
    let u64_at = |b: &[u8], i: usize| u64::from_le_bytes(b[i..i + 8].try_into().expect("8 bytes"));
    if footer[0] != 0x02 || u64_at(footer, 1) != 20 {
        return None;
    }
    let summary_start = u64_at(footer, 9);
    let from = usize::try_from(summary_start.checked_sub(start)?).ok()?;
    if summary_start == 0 || from > footer_at {
        return None;
    }
    let summary = &tail[from..footer_at];
    // The records: (opcode, its bytes).
    let mut records: Vec<(u8, &[u8])> = Vec::new();
    let mut i = 0;
    while i < summary.len() {
        let len = usize::try_from(u64_at(summary.get(i..i + 9)?, 1)).ok()?;
        let end = (i + 9).checked_add(len).filter(|&e| e <= summary.len())?;
        if matches!(summary[i], 0x03 | 0x04) && len < 2 {
            return None; // a schema or channel record without its id
        }
        records.push((summary[i], &summary[i..end]));
        i = end;
    }
    let id = |r: &[u8]| u16::from_le_bytes([r[9], r[10]]);
    let mut out = Vec::with_capacity(summary.len() + FOOTER);
    let mut k = 0;
    while k < records.len() {
        let op = records[k].0;
        let run = records[k..].iter().take_while(|r| r.0 == op).count();
        let mut group: Vec<&[u8]> = records[k..k + run].iter().map(|r| r.1).collect();
        // Schema (0x03) and channel (0x04) records begin with their u16 id.
        if op == 0x03 || op == 0x04 {
            group.sort_by_key(|r| id(r));
        }
        group.iter().for_each(|r| out.extend_from_slice(r));
        k += run;
    }
    out.extend_from_slice(&footer[..FOOTER - 4]);
    let old_crc = u32::from_le_bytes(footer[FOOTER - 4..].try_into().expect("4 bytes"));
    let crc = if old_crc == 0 { 0 } else { crc32(&out) };
    out.extend_from_slice(&crc.to_le_bytes());
    Some((summary_start, out))
}

/// CRC-32 (IEEE 802.3, reflected, as MCAP's CRCs are).
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { (c >> 1) ^ 0xEDB8_8320 } else { c >> 1 };
        }
    }
    !c
}

/// The [`Recorder`] of `fmu-runner run`: one case's MCAP file at `path`, created at `start` with
/// the channel, the `case` metadata and the attachments; the samples kept; the `result` metadata
/// at `finish`, which completes the file. Nothing else (the caller names and renames the file).
pub struct McapRecorder {
    path: PathBuf,
    every: Option<u64>,
    writer: Option<CaseWriter<File>>,
}

impl McapRecorder {
    /// `every`: keep the sample of every `every`-th step, the first and the last; `None`: no
    /// samples (the file has the case and result records only: `log_samples: false`).
    pub fn new(path: impl Into<PathBuf>, every: Option<u64>) -> Self {
        Self { path: path.into(), every, writer: None }
    }

    fn writer(&mut self) -> Result<&mut CaseWriter<File>, RecordError> {
        self.writer.as_mut().ok_or_else(not_started)
    }
}

fn not_started() -> RecordError {
    RecordError::new("the MCAP recorder was not started")
}

impl Recorder for McapRecorder {
    fn start(&mut self, plan: &Plan, case: &Case, model_identifier: &str) -> Result<(), RecordError> {
        let file = File::create(&self.path).map_err(|e| RecordError::io(self.path.display(), &e))?;
        let at = |e: mcap::McapError| RecordError::from(e).at(&self.path);
        let (format, compression, framing) = (plan.format, plan.compression, Framing::default());
        let mut writer = CaseWriter::with_pose(
            file,
            format,
            compression,
            framing,
            &plan.recorded,
            &topics(plan),
            model_identifier,
            // No samples (`log_samples: false`), no pose channels.
            plan.pose.as_ref().filter(|_| self.every.is_some()),
        )
        .map_err(at)?;
        writer.metadata("case", case_metadata(plan, case, model_identifier)).map_err(at)?;
        if plan.scenario_text.len() <= SCENARIO_ATTACHMENT_MAX_BYTES {
            writer.attach("scenario.yaml", "application/yaml", plan.scenario_text.as_bytes()).map_err(at)?;
        }
        if let Some(w) = &plan.model.wiring {
            writer.metadata("system", system_metadata(plan, w)).map_err(at)?;
            for m in &plan.model.members {
                let name = format!("{}/modelDescription.xml", m.name);
                writer.attach(&name, "application/xml", m.fmu.description_xml.as_bytes()).map_err(at)?;
            }
        } else {
            let xml = &plan.model.members[0].fmu.description_xml;
            writer.attach("modelDescription.xml", "application/xml", xml.as_bytes()).map_err(at)?;
        }
        self.writer = Some(writer);
        Ok(())
    }

    fn sample(&mut self, at: Point, values: &Sample) -> Result<(), RecordError> {
        if self.every.is_some_and(|n| at.edge || at.step.is_multiple_of(n)) {
            let path = self.path.clone();
            self.writer()?.write_sample(at.time, values).map_err(|e| RecordError::from(e).at(&path))?;
        }
        Ok(())
    }

    fn finish(&mut self, outcome: &Outcome) -> Result<(), RecordError> {
        let mut writer = self.writer.take().ok_or_else(not_started)?;
        let at = |e: mcap::McapError| RecordError::from(e).at(&self.path);
        writer.metadata("result", result_metadata(outcome)).map_err(at)?;
        // No fsync: the caller's rename makes the file whole against an interrupted process; the
        // page cache is the OS's business (an fsync per case costs more than the case).
        writer.finish().map(drop).map_err(|e| RecordError::from(e).at(&self.path))
    }
}

/// The largest scenario attached to every case file, bytes. A scenario grows with its matrix
/// (a generated axis of 10,000 values is about 100 kB), and a copy in each of its cases' files
/// would make a study's size and time grow with the square of its cases; a larger scenario is
/// named by its size in the case metadata (`scenario_attached`), the case's own values being
/// there in full.
pub const SCENARIO_ATTACHMENT_MAX_BYTES: usize = 64 * 1024;

/// The `case` metadata record: the case, the FMU, the runner and the plan's grid.
fn case_metadata(plan: &Plan, case: &Case, model_identifier: &str) -> BTreeMap<String, String> {
    let md = plan.description();
    let mut meta = BTreeMap::new();
    meta.insert("case_id".into(), case.id.clone());
    meta.insert("case_index".into(), case.index.to_string());
    meta.insert("case_name".into(), case.name.clone().unwrap_or_default());
    meta.insert("fmu_guid".into(), md.guid.clone());
    meta.insert("fmu_model_name".into(), md.model_name.clone());
    meta.insert("fmu_model_identifier".into(), model_identifier.to_string());
    meta.insert("runner".into(), format!("fmurunner {}", env!("CARGO_PKG_VERSION")));
    meta.insert("runner_version".into(), env!("CARGO_PKG_VERSION").into());
    meta.insert("plan_fingerprint".into(), plan.fingerprint.clone());
    meta.insert("start_time_s".into(), format!("{:?}", plan.start_time));
    meta.insert("stop_time_s".into(), format!("{:?}", plan.stop_time));
    meta.insert("step_s".into(), format!("{:?}", plan.step));
    meta.insert("output_every_steps".into(), plan.output_every.to_string());
    let scenario_bytes = plan.scenario_text.len();
    meta.insert(
        "scenario_attached".into(),
        if scenario_bytes <= SCENARIO_ATTACHMENT_MAX_BYTES {
            "yes".into()
        } else {
            format!(
                "no: {scenario_bytes} bytes, more than {SCENARIO_ATTACHMENT_MAX_BYTES}; the scenario is the file whose FNV-1a 64 is plan.json's scenario_hash (plan_fingerprint covers it too)"
            )
        },
    );
    let params: serde_json::Map<String, serde_json::Value> = case
        .assignments
        .iter()
        .map(|a| {
            let v = match &a.value {
                Typed::Real(r) => serde_json::json!(r),
                Typed::Integer(i) => serde_json::json!(i),
                Typed::Boolean(b) => serde_json::json!(b),
                Typed::String(s) => serde_json::json!(s),
            };
            (a.name.clone(), v)
        })
        .collect();
    meta.insert("parameters".into(), serde_json::Value::Object(params).to_string());
    for a in &case.assignments {
        meta.insert(format!("parameter.{}", a.name), value_text(&a.value));
    }
    meta
}

/// The `system` metadata record of a system's case: the algorithm, each instance (`instance.<name>`:
/// its FMU's file, GUID and step multiple, as JSON) and the connections (`connections`: a JSON list
/// of [from, to]; also one `connection.<k>` entry each, `from -> to`).
fn system_metadata(plan: &Plan, w: &crate::system::Wiring) -> BTreeMap<String, String> {
    let mut meta = BTreeMap::new();
    meta.insert("algorithm".into(), serde_json::json!(w.algorithm.as_str()).to_string());
    meta.insert("parallel".into(), w.parallel.to_string());
    let names: Vec<&str> = w.instances.iter().map(|i| i.name.as_str()).collect();
    meta.insert("instances".into(), serde_json::json!(names).to_string());
    for (spec, m) in w.instances.iter().zip(&plan.model.members) {
        let info = serde_json::json!({
            "fmu": m.fmu.path.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default(),
            "guid": m.fmu.description.guid,
            "model_identifier": m.fmu.description.co_simulation.model_identifier,
            "step_multiple": spec.step_multiple,
        });
        meta.insert(format!("instance.{}", spec.name), info.to_string());
    }
    let pairs: Vec<[&str; 2]> = w.connections.iter().map(|c| [c.from.name.as_str(), c.to.name.as_str()]).collect();
    meta.insert("connections".into(), serde_json::json!(pairs).to_string());
    for (k, c) in w.connections.iter().enumerate() {
        meta.insert(format!("connection.{k}"), c.label());
    }
    meta.insert("warnings".into(), serde_json::json!(w.warnings).to_string());
    meta
}

/// The `result` metadata record: status, final time, steps and every metric as reached.
fn result_metadata(outcome: &Outcome) -> BTreeMap<String, String> {
    let mut res = BTreeMap::new();
    res.insert("status".to_string(), outcome.status.to_string());
    res.insert("final_time_s".into(), format!("{:?}", outcome.final_time_s));
    res.insert("steps".into(), outcome.steps.to_string());
    for (column, value) in outcome.metrics {
        res.insert(format!("metric.{column}"), format!("{value:?}"));
    }
    res
}

#[cfg(test)]
mod tests {
    use super::*;
    fn v(n: &str, t: VarType) -> VarRef {
        VarRef { name: n.into(), value_reference: 0, var_type: t, unit: None }
    }
    /// The direct JSON writer gives the bytes serde_json writes for the map of time and values
    /// (key order, number formats, a non-finite Real as null, escapes, a variable named `time`).
    #[test]
    fn json_matches_the_serde_json_map() {
        let rec = [
            v("z.depth", VarType::Real),
            v("a \"quoted\" name", VarType::Real),
            v("n", VarType::Integer),
            v("flag", VarType::Boolean),
            v("label", VarType::String),
            v("nan", VarType::Real),
            v("time", VarType::Real),
        ];
        let (slots, _) = slots(&rec);
        let s = Sample {
            reals: vec![1234.5678901234567, -1e-300, f64::NAN, 7.0],
            ints: vec![-42],
            bools: vec![true],
            strings: vec!["tab\t and \u{e9}".into()],
        };
        let mut reference = serde_json::Map::new();
        reference.insert("time".into(), serde_json::json!(0.1));
        for (sl, r) in slots.iter().zip(&rec) {
            let v = match *sl {
                Slot::Real(i) => serde_json::json!(s.reals[i]),
                Slot::Int(i) => serde_json::json!(s.ints[i]),
                Slot::Bool(i) => serde_json::json!(s.bools[i]),
                Slot::Str(i) => serde_json::json!(s.strings[i]),
            };
            reference.insert(r.name.clone(), v);
        }
        let want = serde_json::to_vec(&serde_json::Value::Object(reference)).unwrap();
        let mut got = Vec::new();
        encode_json(0.1, &s, &json_keys(&slots, &rec), &mut got);
        assert_eq!(String::from_utf8(got).unwrap(), String::from_utf8(want).unwrap());
    }

    #[test]
    fn cdr_alignment() {
        let rec = [v("b", VarType::Boolean), v("x", VarType::Real), v("n", VarType::Integer), v("s", VarType::String)];
        let (slots, _) = slots(&rec);
        let s = Sample { reals: vec![2.0], ints: vec![-1], bools: vec![true], strings: vec!["ab".into()] };
        let mut buf = Vec::new();
        encode_cdr(1.0, &s, &slots, &mut buf);
        // header 4 | time 8 | bool 1 + pad 7 | f64 8 | i32 4 | len 4 | "ab\0"
        assert_eq!(buf.len(), 4 + 8 + 8 + 8 + 4 + 4 + 3);
        assert_eq!(buf[12], 1);
        assert_eq!(&buf[20..28], &2.0f64.to_le_bytes());
        assert_eq!(&buf[28..32], &(-1i32).to_le_bytes());
        assert_eq!(&buf[32..36], &3u32.to_le_bytes());
        assert_eq!(&buf[36..39], b"ab\0");
    }
    #[test]
    fn field_names_are_valid_and_unique() {
        let rec = [
            v("body.Speed", VarType::Real),
            v("body_speed", VarType::Real),
            v("2x", VarType::Real),
            v("time", VarType::Real),
        ];
        assert_eq!(field_names(&rec), vec!["body_speed", "body_speed_2", "v_2x", "time_2"]);
    }
    /// Every codec and framing writes a file the mcap crate reads back whole, its CRCs checked:
    /// the same messages, the chunks compressed as asked, a chunk CRC only when asked for and
    /// always the data section's.
    #[test]
    fn every_codec_and_framing_reads_back_with_its_crcs() {
        let rec = [v("x", VarType::Real), v("n", VarType::Integer)];
        let samples: Vec<Sample> = (0..5000)
            .map(|k| Sample { reals: vec![(k as f64 * 0.01).sin()], ints: vec![k], bools: vec![], strings: vec![] })
            .collect();
        for (compression, name) in [(Compression::Zstd, "zstd"), (Compression::Lz4, "lz4"), (Compression::None, "")] {
            for chunk_crcs in [true, false] {
                let framing = Framing { chunk_size: 16 * 1024, chunk_crcs, message_indexes: chunk_crcs };
                let mut w = CaseWriter::with_framing(
                    std::io::Cursor::new(Vec::new()),
                    Format::Ros2msg,
                    compression,
                    framing,
                    &rec,
                    "T",
                )
                .unwrap();
                for (k, s) in samples.iter().enumerate() {
                    w.write_sample(k as f64, s).unwrap();
                }
                let bytes = w.finish().unwrap().into_inner();
                let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
                assert!(summary.chunk_indexes.len() > 1, "{name}: several chunks");
                assert!(summary.chunk_indexes.iter().all(|c| c.compression == name), "{name}");
                let messages: Vec<_> = mcap::MessageStream::new(&bytes).unwrap().map(|m| m.unwrap()).collect();
                assert_eq!(messages.len(), samples.len(), "{name}");
                let mut want = Vec::new();
                encode_cdr(4999.0, &samples[4999], &slots(&rec).0, &mut want);
                assert_eq!(&messages[4999].data[..], &want[..], "{name}: the last message");
                for c in &summary.chunk_indexes {
                    let start = c.chunk_start_offset as usize;
                    let chunk =
                        mcap::parse_record(bytes[start], &bytes[start + 9..start + 9 + c.chunk_length as usize - 9]);
                    let mcap::records::Record::Chunk { header, .. } = chunk.unwrap() else { panic!("not a chunk") };
                    assert_eq!(header.uncompressed_crc != 0, chunk_crcs, "{name}, chunk CRCs {chunk_crcs}");
                }
                let data_end = mcap::read::LinearReader::new(&bytes)
                    .unwrap()
                    .map(|r| r.unwrap())
                    .find_map(|r| if let mcap::records::Record::DataEnd(d) = r { Some(d) } else { None })
                    .unwrap();
                assert_ne!(data_end.data_section_crc, 0, "{name}: the data section's CRC");
            }
        }
    }

    /// Files with many channels are the same bytes from one writer to the next (the mcap crate
    /// lists schemas and channels in its summary in a hash map's order, different each time:
    /// the runner puts them in id order), and read back whole with their summary CRC.
    #[test]
    fn the_summary_lists_schemas_and_channels_in_id_order_every_time() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        let rec: Vec<VarRef> = (0..12).map(|k| v(&format!("i{k}.x"), VarType::Real)).collect();
        let topics: Vec<Topic> = (0..12)
            .map(|k| Topic {
                topic: format!("/i{k}/outputs"),
                message_type: format!("I{k}"),
                fields: vec![(k, "x".into())],
            })
            .collect();
        let write = || {
            let mut w = CaseWriter::with_topics(
                std::io::Cursor::new(Vec::new()),
                Format::Ros2msg,
                Compression::Lz4,
                Framing::default(),
                &rec,
                &topics,
                "T",
            )
            .unwrap();
            let s = Sample { reals: (0..12).map(f64::from).collect(), ..Default::default() };
            w.write_sample(0.0, &s).unwrap();
            w.finish().unwrap().into_inner()
        };
        let first = write();
        for _ in 0..4 {
            assert!(write() == first, "the same bytes");
        }
        let summary = mcap::Summary::read(&first).unwrap().unwrap();
        assert_eq!(summary.channels.len(), 12);
        let ids: Vec<(u8, u16)> = mcap::read::LinearReader::new(&first)
            .unwrap()
            .map(|r| r.unwrap())
            .skip_while(|r| !matches!(r, mcap::records::Record::DataEnd(_)))
            .filter_map(|r| match r {
                mcap::records::Record::Schema { header, .. } => Some((3, header.id)),
                mcap::records::Record::Channel(c) => Some((4, c.id)),
                _ => None,
            })
            .collect();
        let mut sorted = ids.clone();
        sorted.sort();
        assert_eq!(ids, sorted);
        assert_eq!(ids.len(), 24);
        // The footer's CRC is the summary section's and the footer's first fields'.
        let n = first.len();
        let summary_start = u64::from_le_bytes(first[n - 8 - 29 + 9..n - 8 - 29 + 17].try_into().unwrap()) as usize;
        let crc = u32::from_le_bytes(first[n - 8 - 4..n - 8].try_into().unwrap());
        assert_ne!(crc, 0);
        assert_eq!(crc32(&first[summary_start..n - 8 - 4]), crc);
    }

    #[test]
    fn log_time_rounds() {
        assert_eq!(log_time_ns(0.1 + 0.2), 300_000_000);
    }
}
