//! A study's outputs as plain tables: `fmu-runner export`.
//!
//! Reads every case file of a study folder (`<study>/<id>.mcap`, as `run` or `merge` left it) and writes CSV that any data-frame reader loads without this project's code:
//!
//! - one table per case (`<out>/cases/<id>.csv`), or with [`Layout::Long`] one table for the whole
//!   study (`<out>/outputs.csv`, the case id first); a case of a system with several topics gets a
//!   table per topic (`<id>.<topic>.csv`, `outputs.<topic>.csv`);
//! - the columns: `time [s]` first, then each recorded variable by its FMI name (in the order it
//!   was recorded; in a JSON-encoded file, the order of the message's keys), its unit in brackets when the FMU declares one (`depth [m]`,
//!   `energy.total [J]`, `phase`);
//! - `<out>/summary.csv`: the study's summary.csv with the same header convention: every parameter
//!   and metric column gets its variable's unit from the modelDescription.xml the case files carry
//!   (`depth.max [m]`; an integral's unit times seconds, `power.pump.integral [W·s]`).
//!
//! Both message encodings the runner writes are read: ros2msg + CDR (decoded by the schema text
//! in the file) and JSON. Values are written as the runner recorded them: reals in shortest
//! round-trip form (so a reader gets the same f64), integers, `true`/`false`. Every file is
//! written under a temporary name and renamed, so an interrupted export leaves no partial table.
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use crate::fmu::description::ModelDescription;
use crate::sim::case::temp_name;

/// One table per case, or one for the study.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    PerCase,
    Long,
}

#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("{0}: no case files (<id>.mcap): is it the --out folder of a `run`?")]
    NoCases(PathBuf),
    #[error("{path}: {what}")]
    Read { path: PathBuf, what: String },
    #[error("writing {path}: {source}")]
    Write { path: PathBuf, source: std::io::Error },
}

/// What an export wrote.
#[derive(Debug, Default)]
pub struct ExportReport {
    pub cases: usize,
    pub rows: usize,
    pub tables: Vec<PathBuf>,
}

/// One column: the FMI variable name (`time` for the sample time) and its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub name: String,
    pub unit: Option<String>,
}

impl Column {
    /// `name [unit]`, or the bare name without a unit.
    pub fn header(&self) -> String {
        match &self.unit {
            Some(u) if !u.is_empty() => format!("{} [{u}]", self.name),
            _ => self.name.clone(),
        }
    }
}

/// The samples of one topic of one case, every value already as its CSV text.
#[derive(Debug)]
pub struct Table {
    pub topic: String,
    pub columns: Vec<Column>,
    pub rows: Vec<Vec<String>>,
}

/// The field types the runner's ros2msg schemas use.
#[derive(Clone, Copy, Debug, PartialEq)]
enum FieldType {
    F64,
    I32,
    Bool,
    Str,
}

/// The fields of a ros2msg schema, in order: (type, field name). Comments and blank lines skipped.
fn ros2msg_fields(schema: &str) -> Result<Vec<(FieldType, String)>, String> {
    let mut out = Vec::new();
    for line in schema.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let mut it = line.split_whitespace();
        let (t, n) = (it.next().unwrap_or_default(), it.next().ok_or_else(|| format!("schema line `{line}`"))?);
        let t = match t {
            "float64" => FieldType::F64,
            "int32" => FieldType::I32,
            "bool" => FieldType::Bool,
            "string" => FieldType::Str,
            other => {
                return Err(format!("schema field type `{other}` (the runner writes float64, int32, bool, string)"))
            }
        };
        out.push((t, n.to_string()));
    }
    Ok(out)
}

/// Decodes one CDR message (XCDR1, little endian, the 4-byte encapsulation header first; alignment
/// counted from after it) into the text of each field.
fn decode_cdr(data: &[u8], fields: &[(FieldType, String)]) -> Result<Vec<String>, String> {
    if data.len() < 4 || data[..2] != [0x00, 0x01] {
        return Err("a CDR message without the little-endian encapsulation header".into());
    }
    let body = &data[4..];
    let mut at = 0usize;
    let mut take = |n: usize, align: usize| -> Result<&[u8], String> {
        at = at.div_ceil(align) * align;
        let s = body.get(at..at + n).ok_or("a CDR message shorter than its schema")?;
        at += n;
        Ok(s)
    };
    let mut out = Vec::with_capacity(fields.len());
    for (t, _) in fields {
        out.push(match t {
            FieldType::F64 => real_text(f64::from_le_bytes(take(8, 8)?.try_into().unwrap())),
            FieldType::I32 => i32::from_le_bytes(take(4, 4)?.try_into().unwrap()).to_string(),
            FieldType::Bool => (take(1, 1)?[0] != 0).to_string(),
            FieldType::Str => {
                let n = u32::from_le_bytes(take(4, 4)?.try_into().unwrap()) as usize;
                let b = take(n, 1)?;
                String::from_utf8_lossy(b.strip_suffix(&[0]).unwrap_or(b)).into_owned()
            }
        });
    }
    if at != body.len() {
        return Err(format!("{} bytes after the schema's last field", body.len() - at));
    }
    Ok(out)
}

/// A real as the shortest text that reads back as the same f64 (`inf`, `-inf`, `NaN` as such).
fn real_text(v: f64) -> String {
    format!("{v:?}")
}

fn json_text(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::Number(n) => match n.as_i64() {
            Some(i) if !n.is_f64() => i.to_string(),
            _ => real_text(n.as_f64().unwrap_or(f64::NAN)),
        },
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Bool(b) => b.to_string(),
        serde_json::Value::Null => String::new(),
        other => other.to_string(),
    }
}

/// The channel metadata of one field (`field.<key>`): the FMU variable and unit.
#[derive(serde::Deserialize)]
struct FieldMeta {
    variable: Option<String>,
    unit: Option<String>,
}

fn field_column(meta: &BTreeMap<String, String>, key: &str) -> Result<Column, String> {
    if key == "time" {
        return Ok(Column { name: "time".into(), unit: Some("s".into()) });
    }
    let text = meta.get(&format!("field.{key}")).ok_or_else(|| format!("no channel metadata for field `{key}`"))?;
    let m: FieldMeta = serde_json::from_str(text).map_err(|e| format!("channel metadata of field `{key}`: {e}"))?;
    Ok(Column { name: m.variable.unwrap_or_else(|| key.to_string()), unit: m.unit })
}

/// How a channel's messages decode: CDR by the schema's fields, or JSON by its keys (`time`
/// first, then the keys in the order the message has them), taken from the first message.
enum Decoder {
    Cdr(Vec<(FieldType, String)>),
    Json(Vec<String>),
}

/// The table and decoder of a channel, from its schema (CDR) or its first message (JSON).
fn open_channel(ch: &mcap::Channel, first: &[u8]) -> Result<(Table, Decoder), String> {
    let decoder = match ch.message_encoding.as_str() {
        "cdr" => {
            let schema = ch.schema.as_ref().ok_or("a CDR channel without a schema")?;
            Decoder::Cdr(ros2msg_fields(&String::from_utf8_lossy(&schema.data))?)
        }
        "json" => {
            let obj: serde_json::Map<String, serde_json::Value> =
                serde_json::from_slice(first).map_err(|e| format!("a JSON message: {e}"))?;
            if !obj.contains_key("time") {
                return Err("a JSON message without `time`".into());
            }
            let keys = std::iter::once("time".to_string()).chain(obj.keys().filter(|k| *k != "time").cloned());
            Decoder::Json(keys.collect())
        }
        other => return Err(format!("message encoding `{other}` (the runner writes cdr or json)")),
    };
    let keys: Vec<&str> = match &decoder {
        Decoder::Cdr(fields) => fields.iter().map(|(_, k)| k.as_str()).collect(),
        Decoder::Json(keys) => keys.iter().map(String::as_str).collect(),
    };
    let columns = keys.iter().map(|k| field_column(&ch.metadata, k)).collect::<Result<_, _>>()?;
    Ok((Table { topic: ch.topic.clone(), columns, rows: Vec::new() }, decoder))
}

/// A channel of Foxglove's schemas (`/tf`, `/track`: the pose, for the 3-D panel): drawn from
/// recorded outputs that have their own table, so not a table itself.
fn is_view(ch: &mcap::Channel) -> bool {
    ch.schema.as_ref().is_some_and(|s| s.name.starts_with("foxglove."))
}

/// Every topic of one case file as a table, in the order of the channels' ids (a pose's
/// Foxglove channels left out).
pub fn read_case(bytes: &[u8]) -> Result<Vec<Table>, String> {
    let mut tables: BTreeMap<u16, (Table, Decoder)> = BTreeMap::new();
    for m in mcap::MessageStream::new(bytes).map_err(|e| e.to_string())? {
        let m = m.map_err(|e| e.to_string())?;
        let ch = &m.channel;
        if is_view(ch) {
            continue;
        }
        let (table, decoder) = match tables.entry(ch.id) {
            std::collections::btree_map::Entry::Occupied(o) => o.into_mut(),
            std::collections::btree_map::Entry::Vacant(v) => v.insert(open_channel(ch, &m.data)?),
        };
        let row = match decoder {
            Decoder::Cdr(fields) => decode_cdr(&m.data, fields)?,
            Decoder::Json(keys) => {
                let obj: serde_json::Map<String, serde_json::Value> =
                    serde_json::from_slice(&m.data).map_err(|e| format!("a JSON message: {e}"))?;
                if obj.len() != keys.len() {
                    return Err(format!("a JSON message of {} keys on a channel of {}", obj.len(), keys.len()));
                }
                keys.iter()
                    .map(|k| obj.get(k).map(json_text).ok_or_else(|| format!("a JSON message without `{k}`")))
                    .collect::<Result<_, _>>()?
            }
        };
        if row.len() != table.columns.len() {
            return Err(format!("a message of {} fields on a channel of {}", row.len(), table.columns.len()));
        }
        table.rows.push(row);
    }
    // A channel without a message (a case refused at initialisation) still gets its table: the
    // header alone, its columns from the schema (CDR) or the field metadata (JSON: `time` first).
    if let Some(summary) = mcap::Summary::read(bytes).map_err(|e| e.to_string())? {
        let silent: Vec<_> =
            summary.channels.values().filter(|c| !tables.contains_key(&c.id) && !is_view(c)).cloned().collect();
        for ch in silent {
            let keys: Vec<String> = match ch.message_encoding.as_str() {
                "cdr" => {
                    let schema = ch.schema.as_ref().ok_or("a CDR channel without a schema")?;
                    ros2msg_fields(&String::from_utf8_lossy(&schema.data))?.into_iter().map(|(_, k)| k).collect()
                }
                _ => {
                    let fields = ch.metadata.keys().filter_map(|k| k.strip_prefix("field.")).filter(|k| *k != "time");
                    std::iter::once("time".to_string()).chain(fields.map(String::from)).collect()
                }
            };
            let columns = keys.iter().map(|k| field_column(&ch.metadata, k)).collect::<Result<_, _>>()?;
            tables.insert(ch.id, (Table { topic: ch.topic.clone(), columns, rows: Vec::new() }, Decoder::Json(keys)));
        }
    }
    Ok(tables.into_values().map(|(t, _)| t).collect())
}

/// The model descriptions a case file carries: `modelDescription.xml`, or one per system member
/// (`<member>/modelDescription.xml`), keyed by member name ("" for a single FMU).
fn descriptions(bytes: &[u8], path: &Path) -> Result<Vec<(String, ModelDescription)>, String> {
    let summary = mcap::Summary::read(bytes).map_err(|e| e.to_string())?.ok_or("no summary section")?;
    let mut out = Vec::new();
    for index in &summary.attachment_indexes {
        let member = match index.name.strip_suffix("modelDescription.xml") {
            Some(m) => m.trim_end_matches('/').to_string(),
            None => continue,
        };
        let a = mcap::read::attachment(bytes, index).map_err(|e| e.to_string())?;
        let md = ModelDescription::parse(&String::from_utf8_lossy(&a.data), path).map_err(|e| e.to_string())?;
        out.push((member, md));
    }
    Ok(out)
}

/// The unit of a summary column: a parameter (`vehicle.preset`) or a metric (`depth.max`,
/// `<member>.<variable>.<stat>` in a system), from the descriptions; `None` for the runner's own
/// columns and unitless variables.
fn summary_unit(column: &str, mds: &[(String, ModelDescription)]) -> Option<String> {
    let unit_of = |name: &str| -> Option<String> {
        mds.iter().find_map(|(member, md)| {
            let local = if member.is_empty() { Some(name) } else { name.strip_prefix(&format!("{member}.")) };
            local.and_then(|n| md.variable(n)).and_then(|v| v.unit.clone())
        })
    };
    if let Some(u) = unit_of(column) {
        return Some(u);
    }
    let (var, stat) = column.rsplit_once('.')?;
    let u = unit_of(var)?;
    match stat {
        "final" | "min" | "max" | "mean" => Some(u),
        "integral" => Some(format!("{u}·s")),
        _ => None,
    }
}

fn csv_err(path: &Path) -> impl Fn(csv::Error) -> ExportError + '_ {
    move |e| ExportError::Write { path: path.to_path_buf(), source: std::io::Error::other(e) }
}

/// Writes `path` through a temporary name and a rename.
fn write_table(
    path: &Path,
    body: impl FnOnce(&mut csv::Writer<BufWriter<File>>) -> csv::Result<()>,
) -> Result<(), ExportError> {
    let tmp = temp_name(path);
    let werr = |source| ExportError::Write { path: path.to_path_buf(), source };
    let file = File::create(&tmp).map_err(werr)?;
    let mut w = csv::Writer::from_writer(BufWriter::new(file));
    let r = body(&mut w).map_err(csv_err(path)).and_then(|_| {
        let inner =
            w.into_inner().map_err(|e| ExportError::Write { path: path.to_path_buf(), source: e.into_error() })?;
        inner.into_inner().map_err(|e| werr(e.into_error()))?.sync_all().map_err(werr)
    });
    if let Err(e) = r {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, path).map_err(werr)
}

/// A topic as a file-name part: `/outputs` -> `outputs`, `/glider/outputs` -> `glider_outputs`.
fn topic_slug(topic: &str) -> String {
    topic.trim_matches('/').chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect()
}

/// The case files of a study folder (`<id>.mcap`, beside summary.csv), sorted by id.
fn case_files(study: &Path) -> Result<Vec<(String, PathBuf)>, ExportError> {
    let rd = std::fs::read_dir(study).map_err(|_| ExportError::NoCases(study.to_path_buf()))?;
    let mut files: Vec<(String, PathBuf)> = rd
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .filter_map(|p| Some((p.file_stem()?.to_str()?.to_string(), p.clone())))
        .filter(|(id, _)| !id.contains(".tmp-"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(ExportError::NoCases(study.to_path_buf()));
    }
    Ok(files)
}

/// A long table being gathered: its path, its columns, its rows (the case id first).
type LongTable = (PathBuf, Vec<Column>, Vec<Vec<String>>);

/// Exports the study folder `study` into `out` (created if missing); see the module docs.
pub fn export_study(study: &Path, out: &Path, layout: Layout) -> Result<ExportReport, ExportError> {
    let files = case_files(study)?;
    let mkdir =
        |d: &Path| std::fs::create_dir_all(d).map_err(|source| ExportError::Write { path: d.to_path_buf(), source });
    mkdir(out)?;
    if layout == Layout::PerCase {
        mkdir(&out.join("cases"))?;
    }
    let mut report = ExportReport { cases: files.len(), ..Default::default() };
    let mut mds = None;
    // The long layout: one open writer per topic, its columns fixed by the first case with it.
    let mut long: BTreeMap<String, LongTable> = BTreeMap::new();
    for (id, path) in &files {
        let read_err = |what: String| ExportError::Read { path: path.clone(), what };
        let bytes = std::fs::read(path).map_err(|e| read_err(e.to_string()))?;
        let tables = read_case(&bytes).map_err(read_err)?;
        if mds.is_none() {
            mds = Some(descriptions(&bytes, path).map_err(read_err)?);
        }
        let several = tables.len() > 1;
        for t in tables {
            report.rows += t.rows.len();
            let slug = topic_slug(&t.topic);
            match layout {
                Layout::PerCase => {
                    let name = if several { format!("{id}.{slug}.csv") } else { format!("{id}.csv") };
                    let p = out.join("cases").join(name);
                    write_table(&p, |w| {
                        w.write_record(t.columns.iter().map(Column::header))?;
                        t.rows.iter().try_for_each(|r| w.write_record(r))
                    })?;
                    report.tables.push(p);
                }
                Layout::Long => {
                    let key = if several { slug } else { String::new() };
                    let entry = long.entry(key.clone()).or_insert_with(|| {
                        let name =
                            if key.is_empty() { "outputs.csv".to_string() } else { format!("outputs.{key}.csv") };
                        (out.join(name), t.columns.clone(), Vec::new())
                    });
                    if entry.1 != t.columns {
                        return Err(read_err(format!(
                            "topic {} records other variables than the earlier cases' ({} columns, not {}): export it per case",
                            t.topic,
                            t.columns.len(),
                            entry.1.len()
                        )));
                    }
                    entry.2.extend(t.rows.into_iter().map(|mut r| {
                        r.insert(0, id.clone());
                        r
                    }));
                }
            }
        }
    }
    for (path, columns, rows) in long.into_values() {
        write_table(&path, |w| {
            w.write_record(std::iter::once("case".to_string()).chain(columns.iter().map(Column::header)))?;
            rows.iter().try_for_each(|r| w.write_record(r))
        })?;
        report.tables.push(path);
    }
    let summary = study.join("summary.csv");
    if summary.is_file() {
        let mds = mds.unwrap_or_default();
        let read_err = |what: String| ExportError::Read { path: summary.clone(), what };
        let mut r = csv::Reader::from_path(&summary).map_err(|e| read_err(e.to_string()))?;
        let header: Vec<String> = r
            .headers()
            .map_err(|e| read_err(e.to_string()))?
            .iter()
            .map(|c| Column { name: c.to_string(), unit: summary_unit(c, &mds) }.header())
            .collect();
        let rows: Vec<csv::StringRecord> =
            r.records().collect::<Result<_, _>>().map_err(|e| read_err(e.to_string()))?;
        let p = out.join("summary.csv");
        write_table(&p, |w| {
            w.write_record(&header)?;
            rows.iter().try_for_each(|row| w.write_record(row))
        })?;
        report.tables.push(p);
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cdr_decodes_what_the_recorder_encodes_with_alignment() {
        // float64 time, bool, float64 (aligned to 8 after the bool), int32, string.
        let fields = ros2msg_fields("# c\nfloat64 time\nbool b\nfloat64 x\nint32 n\nstring s\n").unwrap();
        let mut m = vec![0x00, 0x01, 0x00, 0x00];
        m.extend_from_slice(&1.5f64.to_le_bytes());
        m.push(1);
        m.extend_from_slice(&[0; 7]);
        m.extend_from_slice(&(-0.1f64).to_le_bytes());
        m.extend_from_slice(&(-7i32).to_le_bytes());
        m.extend_from_slice(&3u32.to_le_bytes());
        m.extend_from_slice(b"ab\0");
        assert_eq!(decode_cdr(&m, &fields).unwrap(), ["1.5", "true", "-0.1", "-7", "ab"]);
        assert!(decode_cdr(&m[..m.len() - 4], &fields).is_err(), "a short message is an error");
    }

    #[test]
    fn summary_columns_take_their_variables_units() {
        let xml = r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
<CoSimulation modelIdentifier="m"/><ModelVariables>
<ScalarVariable name="depth" valueReference="0" causality="output"><Real unit="m"/></ScalarVariable>
<ScalarVariable name="power.pump" valueReference="1" causality="output"><Real unit="W"/></ScalarVariable>
<ScalarVariable name="phase" valueReference="2" causality="output"><Integer/></ScalarVariable>
</ModelVariables><ModelStructure/></fmiModelDescription>"#;
        let md = ModelDescription::parse(xml, Path::new("m.xml")).unwrap();
        let mds = vec![(String::new(), md)];
        assert_eq!(summary_unit("depth.max", &mds).as_deref(), Some("m"));
        assert_eq!(summary_unit("power.pump.integral", &mds).as_deref(), Some("W·s"));
        assert_eq!(summary_unit("phase.final", &mds), None);
        assert_eq!(summary_unit("final_time_s", &mds), None);
        let sys = vec![("glider".to_string(), mds.into_iter().next().unwrap().1)];
        assert_eq!(summary_unit("glider.depth.mean", &sys).as_deref(), Some("m"));
        assert_eq!(summary_unit("depth.mean", &sys), None, "a system's column names its member");
    }
}
