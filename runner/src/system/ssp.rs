//! SSP 1.0 archives (System Structure and Parameterization): reading one as the system of a
//! scenario, and writing a scenario's system as one, so the same system runs in libcosim, ecos
//! and FMPy (each checked against fmu-runner: docs/systems.md, "SSP").
//!
//! What is read from `SystemStructure.ssd`: the components of the top-level system (FMUs, each
//! `source` a file of the archive), their connections, their parameter bindings (an `.ssv`
//! file of the archive, or inline `ssd:ParameterValues`; a binding's `prefix` is stripped from
//! the names) and the `DefaultExperiment`. What is refused, by name: nested systems, components
//! that are not FMUs, connections to the system's own connectors, signal dictionaries, parameter
//! mappings, and connection transformations (the runner converts no units). Connector
//! declarations are not needed: every name is checked against the FMUs' own descriptions.
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::fmu::{ModelDescription, ScalarVariable};
use crate::scenario::{Typed, Value};

/// The largest `.ssd` read from an archive, and the most `.ssv` text all its bindings read, bytes.
pub const MAX_XML_BYTES: u64 = 16 << 20;
/// The deepest element nesting of an `.ssd` (SSP needs 7 levels, inline parameter sets 10).
pub const MAX_DEPTH: usize = 64;

/// A problem with an SSP archive: the file, the element and what is wrong.
#[derive(Debug, thiserror::Error)]
#[error("SSP archive {}: {message}", .path.display())]
pub struct SspError {
    pub path: PathBuf,
    pub message: String,
}

/// One component of the system: its name and the archive entry of its FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct SspComponent {
    pub name: String,
    pub source: String,
}

/// The system an `.ssd` describes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SspSystem {
    pub name: String,
    pub components: Vec<SspComponent>,
    /// (`element.connector` of the start, of the end).
    pub connections: Vec<(String, String)>,
    /// `component.variable` -> value, from the parameter bindings, in file order.
    pub parameters: Vec<(String, Value)>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
}

fn attrs(e: &BytesStart) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|e| e.to_string())?;
        let v = a.unescape_value().map_err(|e| e.to_string())?.into_owned();
        out.push((String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned(), v));
    }
    Ok(out)
}

fn get<'a>(a: &'a [(String, String)], k: &str) -> Option<&'a str> {
    a.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str())
}

/// Reads entry `name` of the archive as text, bounded.
fn read_entry<R: Read + Seek>(zip: &mut zip::ZipArchive<R>, name: &str) -> Result<Option<String>, String> {
    let f = match zip.by_name(name) {
        Ok(f) => f,
        Err(zip::result::ZipError::FileNotFound) => return Ok(None),
        Err(e) => return Err(format!("cannot read {name}: {e}")),
    };
    let mut text = String::new();
    f.take(MAX_XML_BYTES + 1).read_to_string(&mut text).map_err(|e| format!("cannot read {name}: {e}"))?;
    if text.len() as u64 > MAX_XML_BYTES {
        return Err(format!("{name} is larger than {MAX_XML_BYTES} bytes"));
    }
    Ok(Some(text))
}

/// Parses the archive at `path` (without extracting its FMUs).
pub fn read(path: &Path) -> Result<SspSystem, SspError> {
    let err = |message: String| SspError { path: path.to_path_buf(), message };
    let file = std::fs::File::open(path).map_err(|e| err(format!("cannot open: {e}")))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| err(format!("not a zip archive: {e}")))?;
    let ssd = read_entry(&mut zip, "SystemStructure.ssd")
        .map_err(&err)?
        .ok_or_else(|| err("no SystemStructure.ssd in the archive (an SSP archive has one at its root)".into()))?;
    // Every binding reads its .ssv: bounded in all, as a hostile archive could bind one large
    // file to many components.
    let mut read_so_far = 0u64;
    let mut entry = |name: &str| {
        let text = read_entry(&mut zip, name)?;
        read_so_far += text.as_ref().map_or(0, |t| t.len() as u64);
        if read_so_far > MAX_XML_BYTES {
            return Err(format!(
                "the parameter files bound add up to more than {MAX_XML_BYTES} bytes; refused as hostile"
            ));
        }
        Ok(text)
    };
    let sys = parse_ssd(&ssd, &mut entry).map_err(&err)?;
    for c in &sys.components {
        if zip.by_name(&c.source).is_err() {
            return Err(err(format!(
                "component '{}' names the FMU '{}', which is not in the archive",
                c.name, c.source
            )));
        }
    }
    Ok(sys)
}

/// Parses `SystemStructure.ssd`; `entry` reads another file of the archive (an `.ssv`).
pub fn parse_ssd(
    xml: &str,
    entry: &mut dyn FnMut(&str) -> Result<Option<String>, String>,
) -> Result<SspSystem, String> {
    let mut reader = Reader::from_str(xml);
    let mut sys = SspSystem::default();
    let mut stack: Vec<String> = Vec::new();
    let mut component: Option<String> = None;
    let mut binding_prefix = String::new();
    let mut inline = String::new(); // inline ParameterValues, collected as text
    let mut inline_depth: Option<usize> = None;
    let mut systems = 0;
    let at = |r: &Reader<&[u8]>| format!("SystemStructure.ssd (byte {})", r.buffer_position());
    loop {
        let ev = reader.read_event().map_err(|e| format!("{}: malformed XML: {e}", at(&reader)))?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                if inline_depth.is_some_and(|d| stack.len() > d) {
                    inline.push_str(&format!("</{}>", stack.last().map(String::as_str).unwrap_or_default()));
                }
                if inline_depth == Some(stack.len()) {
                    inline_depth = None;
                    let comp = component.clone().unwrap_or_default();
                    let set = parse_ssv(&inline)
                        .map_err(|m| format!("SystemStructure.ssd: inline ParameterValues of '{comp}': {m}"))?;
                    push_parameters(&mut sys, &comp, &binding_prefix, set);
                    inline.clear();
                }
                if let Some(name) = stack.pop() {
                    if name == "Component" {
                        component = None;
                    }
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let a = attrs(&e).map_err(|m| format!("{}: malformed XML in element {name}: {m}", at(&reader)))?;
        if inline_depth.is_some() {
            // Re-serialised for the .ssv parser.
            inline.push('<');
            inline.push_str(&name);
            for (k, v) in &a {
                inline.push_str(&format!(" {k}=\"{}\"", quick_xml::escape::escape(v.as_str())));
            }
            inline.push_str(if empty { "/>" } else { ">" });
        }
        let parent = stack.last().map(String::as_str);
        match (parent, name.as_str()) {
            (None, "SystemStructureDescription") => {}
            (None, other) => {
                return Err(format!(
                    "SystemStructure.ssd: the root element is {other}, not ssd:SystemStructureDescription"
                ))
            }
            (_, "System") => {
                systems += 1;
                if systems > 1 {
                    return Err(format!(
                        "{}: a nested ssd:System is not supported (one flat system of FMUs)",
                        at(&reader)
                    ));
                }
                sys.name = get(&a, "name").unwrap_or_default().to_string();
            }
            (Some("Elements"), "Component") => {
                let cname = get(&a, "name").ok_or_else(|| format!("{}: ssd:Component without a name", at(&reader)))?;
                let ty = get(&a, "type").unwrap_or("application/x-fmu-sharedlibrary");
                if ty != "application/x-fmu-sharedlibrary" {
                    return Err(format!(
                        "component '{cname}': type {ty} is not supported (only FMUs, application/x-fmu-sharedlibrary)"
                    ));
                }
                let source = get(&a, "source").ok_or_else(|| format!("component '{cname}' has no source"))?;
                let source = source.strip_prefix("./").unwrap_or(source).to_string();
                if sys.components.iter().any(|c| c.name == cname) {
                    return Err(format!("two components are named '{cname}'"));
                }
                sys.components.push(SspComponent { name: cname.to_string(), source });
                if !empty {
                    component = Some(cname.to_string());
                }
            }
            (Some("Elements"), other) => {
                return Err(format!("{}: element ssd:{other} is not supported (only ssd:Component FMUs)", at(&reader)))
            }
            (Some("Connections"), "Connection") => {
                let (Some(se), Some(sc), Some(ee), Some(ec)) = (
                    get(&a, "startElement"),
                    get(&a, "startConnector"),
                    get(&a, "endElement"),
                    get(&a, "endConnector"),
                ) else {
                    let c = format!(
                        "{}.{} -> {}.{}",
                        get(&a, "startElement").unwrap_or("(system)"),
                        get(&a, "startConnector").unwrap_or("?"),
                        get(&a, "endElement").unwrap_or("(system)"),
                        get(&a, "endConnector").unwrap_or("?")
                    );
                    return Err(format!("connection {c}: connections to the system's own connectors are not supported (each end names a component)"));
                };
                sys.connections.push((format!("{se}.{sc}"), format!("{ee}.{ec}")));
            }
            (
                Some("Connection"),
                t @ ("LinearTransformation"
                | "BooleanMappingTransformation"
                | "IntegerMappingTransformation"
                | "EnumerationMappingTransformation"),
            ) => {
                return Err(format!(
                    "{}: ssc:{t} on a connection is not supported (values are passed unchanged)",
                    at(&reader)
                ))
            }
            (_, "SignalDictionaries") | (_, "SignalDictionary") => {
                return Err(format!("{}: ssd:SignalDictionaries are not supported", at(&reader)))
            }
            (Some("ParameterBinding"), "ParameterMapping") => {
                return Err(format!(
                    "{}: ssd:ParameterMapping is not supported (parameter names are the FMU's)",
                    at(&reader)
                ))
            }
            (Some("ParameterBindings"), "ParameterBinding") => {
                let comp = component.clone().ok_or_else(|| {
                    format!(
                        "{}: parameter bindings of the system itself are not supported (bind them to a component)",
                        at(&reader)
                    )
                })?;
                binding_prefix = get(&a, "prefix").unwrap_or_default().to_string();
                if let Some(src) = get(&a, "source") {
                    let src = src.strip_prefix("./").unwrap_or(src);
                    let text = entry(src)?.ok_or_else(|| {
                        format!("component '{comp}': the parameter binding's source '{src}' is not in the archive")
                    })?;
                    let set = parse_ssv(&text).map_err(|m| format!("{src}: {m}"))?;
                    push_parameters(&mut sys, &comp, &binding_prefix, set);
                }
            }
            (Some("ParameterBinding"), "ParameterValues") => inline_depth = Some(stack.len() + 1),
            (Some("SystemStructureDescription"), "DefaultExperiment") => {
                let num = |k: &str| -> Result<Option<f64>, String> {
                    get(&a, k)
                        .map(|v| {
                            v.trim()
                                .parse::<f64>()
                                .map_err(|_| format!("DefaultExperiment {k}=\"{v}\" is not a number"))
                        })
                        .transpose()
                };
                sys.start_time = num("startTime")?;
                sys.stop_time = num("stopTime")?;
            }
            _ => {}
        }
        if !empty {
            stack.push(name);
            if stack.len() > MAX_DEPTH {
                return Err(format!(
                    "{}: elements nested deeper than {MAX_DEPTH} levels; refused as hostile",
                    at(&reader)
                ));
            }
        } else if inline_depth == Some(stack.len() + 1) {
            inline_depth = None; // an empty ParameterValues element
        }
    }
    if systems == 0 {
        return Err("SystemStructure.ssd has no ssd:System".into());
    }
    Ok(sys)
}

fn push_parameters(sys: &mut SspSystem, comp: &str, prefix: &str, set: Vec<(String, Value)>) {
    for (name, v) in set {
        let local = name.strip_prefix(prefix).unwrap_or(&name);
        sys.parameters.push((format!("{comp}.{local}"), v));
    }
}

/// The parameters of an `.ssv` parameter set: name -> typed value.
pub fn parse_ssv(xml: &str) -> Result<Vec<(String, Value)>, String> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    loop {
        let ev = reader.read_event().map_err(|e| format!("malformed XML at byte {}: {e}", reader.buffer_position()))?;
        let e = match &ev {
            Event::Start(e) | Event::Empty(e) => e.clone(),
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let a = attrs(&e)?;
        match name.as_str() {
            "Parameter" => current = Some(get(&a, "name").ok_or("ssv:Parameter without a name")?.to_string()),
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" => {
                let Some(p) = current.take() else { continue };
                let raw = get(&a, "value").ok_or_else(|| format!("parameter '{p}': ssv:{name} without a value"))?;
                let bad = || format!("parameter '{p}': ssv:{name} value=\"{raw}\" is not a valid {name}");
                let v = match name.as_str() {
                    "Real" => Value::Real(raw.trim().parse().map_err(|_| bad())?),
                    "Integer" => Value::Int(raw.trim().parse().map_err(|_| bad())?),
                    "Boolean" => Value::Bool(match raw.trim() {
                        "true" | "1" => true,
                        "false" | "0" => false,
                        _ => return Err(bad()),
                    }),
                    "String" => Value::Str(raw.to_string()),
                    _ => return Err(format!("parameter '{p}': ssv:Enumeration values are not supported")),
                };
                out.push((p, v));
            }
            _ => {}
        }
    }
    Ok(out)
}

/// Extracts the archive's entry `source` (an FMU) into `dir`, returning the file's path.
pub fn extract_fmu(path: &Path, source: &str, dir: &Path) -> Result<PathBuf, SspError> {
    let err = |message: String| SspError { path: path.to_path_buf(), message };
    let file = std::fs::File::open(path).map_err(|e| err(format!("cannot open: {e}")))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| err(format!("not a zip archive: {e}")))?;
    let mut f = zip.by_name(source).map_err(|e| err(format!("cannot read {source}: {e}")))?;
    let name = Path::new(source).file_name().map(|n| n.to_os_string()).unwrap_or_else(|| "component.fmu".into());
    let out = dir.join(name);
    let mut w = std::fs::File::create(&out).map_err(|e| err(format!("cannot extract {source}: {e}")))?;
    let limit = crate::fmu::ArchiveLimits::default().max_total_bytes;
    let n = std::io::copy(&mut (&mut f).take(limit + 1), &mut w)
        .map_err(|e| err(format!("cannot extract {source}: {e}")))?;
    if n > limit {
        return Err(err(format!("{source} is larger than {limit} bytes")));
    }
    Ok(out)
}

/// One component of an export: the instance's name, its FMU on disk, its step multiple and its
/// model description (the variables' types, causalities and units).
pub struct ExportComponent<'a> {
    pub name: &'a str,
    pub fmu: &'a Path,
    pub step_multiple: u64,
    pub description: &'a ModelDescription,
    /// The FMU's `modelDescription.xml`, for its unit definitions (`BaseUnit` exponents).
    pub description_xml: &'a str,
}

/// One case of the scenario's matrix: its id and its values (`component.variable`, value).
pub struct ExportCase<'a> {
    pub id: &'a str,
    pub values: Vec<(&'a str, Typed)>,
}

/// What [`write`] writes: a system, its FMUs' files and every case's values, one of them bound.
pub struct Export<'a> {
    pub name: &'a str,
    pub components: Vec<ExportComponent<'a>>,
    /// (`from`, `to`), each `component.variable`.
    pub connections: Vec<(&'a str, &'a str)>,
    /// `component.variable` of the recorded variables: those that are outputs get a connector,
    /// so that a tool that records connectors (FMPy) records them.
    pub recorded: Vec<&'a str>,
    pub cases: Vec<ExportCase<'a>>,
    /// The index into `cases` of the case the components' parameter bindings carry.
    pub bound: usize,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
}

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// `x` (s, non-negative) written so that a reader that truncates `x * 1e9` to whole nanoseconds,
/// as libcosim does, gets the nearest nanosecond: the next doubles up are tried until it does.
pub fn ns_exact(x: f64) -> String {
    let want = (x * 1e9).round();
    let mut y = x;
    for _ in 0..8 {
        if (y * 1e9).trunc() == want || y <= 0.0 {
            break;
        }
        y = f64::from_bits(y.to_bits() + 1);
    }
    format!("{y:?}")
}

/// A unit definition: its name and the attributes of its `BaseUnit` (SI exponents, `factor`,
/// `offset`), the same in FMI 2.0 and SSP 1.0.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDef {
    pub name: String,
    pub base: Vec<(String, String)>,
}

/// The attributes FMI 2.0 and SSP 1.0 share on `BaseUnit`.
const BASE_UNIT_ATTRIBUTES: [&str; 10] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset"];

/// The units of a `modelDescription.xml` that have a `BaseUnit` (SSP needs one: a unit without
/// it cannot be declared, and connectors in it are written without a unit).
pub fn unit_definitions(xml: &str) -> Result<Vec<UnitDef>, String> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut stack: Vec<String> = Vec::new();
    let mut unit: Option<String> = None;
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| format!("modelDescription.xml: malformed XML at byte {}: {e}", reader.buffer_position()))?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                if stack.pop().as_deref() == Some("Unit") {
                    unit = None;
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let a = attrs(&e).map_err(|m| format!("modelDescription.xml: element {name}: {m}"))?;
        match (stack.last().map(String::as_str), name.as_str()) {
            (Some("UnitDefinitions"), "Unit") => unit = get(&a, "name").map(str::to_string),
            (Some("Unit"), "BaseUnit") => {
                if let Some(u) = &unit {
                    let base =
                        a.into_iter().filter(|(k, _)| BASE_UNIT_ATTRIBUTES.contains(&k.as_str())).collect::<Vec<_>>();
                    out.push(UnitDef { name: u.clone(), base });
                }
            }
            _ => {}
        }
        if !empty {
            stack.push(name);
        }
    }
    Ok(out)
}

/// A connector of a component: the variable, and its SSP kind (the variable's FMI 2.0
/// causality, as SSP 1.0 asks; for a connected variable of another causality, the end it is).
struct Connector<'a> {
    var: &'a ScalarVariable,
    kind: &'static str,
}

fn kind_of(v: &ScalarVariable) -> Option<&'static str> {
    use crate::fmu::Causality as C;
    match v.causality {
        C::Input => Some("input"),
        C::Output => Some("output"),
        C::Parameter => Some("parameter"),
        C::CalculatedParameter => Some("calculatedParameter"),
        _ => None,
    }
}

fn variable<'a>(c: &ExportComponent<'a>, name: &str) -> Result<&'a ScalarVariable, String> {
    c.description
        .variables
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("component '{}' ({}) has no variable '{name}'", c.name, c.fmu.display()))
}

/// The variables of `component.variable` names that belong to component `c`, each once.
fn own<'a, 'b>(c: &str, names: impl Iterator<Item = &'b str>) -> Vec<&'b str> {
    let mut out: Vec<&str> = Vec::new();
    for n in names {
        if let Some((e, v)) = n.split_once('.') {
            if e == c && !out.contains(&v) {
                out.push(v);
            }
        }
    }
    out
}

/// Component `c`'s connectors, each once: the ends of its connections, its recorded outputs, and
/// every parameter a case of the matrix sets, in that order.
fn connectors<'a>(x: &Export<'a>, c: &ExportComponent<'a>) -> Result<Vec<Connector<'a>>, String> {
    let mut out: Vec<Connector> = Vec::new();
    let mut push = |var: &'a ScalarVariable, kind: &'static str| {
        if !out.iter().any(|k| k.var.name == var.name) {
            out.push(Connector { var, kind });
        }
    };
    for (from, to) in &x.connections {
        for (end, role) in [(from, "output"), (to, "input")] {
            if let Some(name) = end.strip_prefix(c.name).and_then(|r| r.strip_prefix('.')) {
                let v = variable(c, name)?;
                push(v, kind_of(v).unwrap_or(role));
            }
        }
    }
    for name in own(c.name, x.recorded.iter().copied()) {
        let v = variable(c, name)?;
        if v.causality == crate::fmu::Causality::Output {
            push(v, "output");
        }
    }
    // A set input without a connection gets no connector: FMPy wires every input connector to
    // a connection's source (docs/systems.md, "Running an archive in other tools").
    for name in own(c.name, x.cases.iter().flat_map(|k| k.values.iter().map(|(n, _)| *n))) {
        let v = variable(c, name)?;
        if let Some(kind @ ("parameter" | "calculatedParameter")) = kind_of(v) {
            push(v, kind);
        }
    }
    Ok(out)
}

/// The units of component `c`'s FMU.
fn component_units(c: &ExportComponent) -> Result<Vec<UnitDef>, String> {
    unit_definitions(c.description_xml).map_err(|m| format!("{}: {m}", c.fmu.display()))
}

/// The units an SSD or an `.ssv` declares: each once, with the FMU that defined it. A unit
/// name that a later FMU defines differently cannot be declared twice: that FMU's variables are
/// written without a unit, and a note (for the user) names both definitions.
#[derive(Default)]
struct UsedUnits {
    list: Vec<(UnitDef, String)>,
    notes: Vec<String>,
}

impl UsedUnits {
    /// The unit of `v` (a Real) as `c`'s FMU defines it (`units`), recorded as used; `None`
    /// when the FMU gives it no `BaseUnit`.
    fn unit_of(
        &mut self,
        v: &ScalarVariable,
        c: &ExportComponent,
        units: &[UnitDef],
    ) -> Result<Option<String>, String> {
        if v.var_type != crate::fmu::VarType::Real {
            return Ok(None);
        }
        let Some(d) = v.unit.as_deref().and_then(|u| units.iter().find(|d| d.name == u)) else { return Ok(None) };
        match self.list.iter().find(|(e, _)| e.name == d.name) {
            Some((e, first)) if e.base != d.base => {
                let note = format!(
                    "the unit of {}'s variables in '{}': {} defines it as {:?}, {} as {:?}; the archive declares \
                     the first, and writes those variables of {} without a unit",
                    c.name,
                    d.name,
                    first,
                    e.base,
                    c.fmu.display(),
                    d.base,
                    c.name
                );
                if !self.notes.contains(&note) {
                    self.notes.push(note);
                }
                Ok(None)
            }
            Some(_) => Ok(Some(d.name.clone())),
            None => {
                self.list.push((d.clone(), c.fmu.display().to_string()));
                Ok(Some(d.name.clone()))
            }
        }
    }

    /// The `ssc:Units` element (in the namespace prefix `ssd` or `ssv` of its parent), or
    /// nothing if no unit is used.
    fn element(&self, parent: &str, indent: &str) -> String {
        if self.list.is_empty() {
            return String::new();
        }
        let mut s = format!("{indent}<{parent}:Units>\n");
        for (u, _) in &self.list {
            let base: String = u.base.iter().map(|(k, v)| format!(" {k}=\"{}\"", esc(v))).collect();
            s.push_str(&format!("{indent}  <ssc:Unit name=\"{}\"><ssc:BaseUnit{base}/></ssc:Unit>\n", esc(&u.name)));
        }
        s.push_str(&format!("{indent}</{parent}:Units>\n"));
        s
    }
}

/// The `ssc:` type element of a connector of `v`, whose unit (if any) is `unit`.
fn type_element(v: &ScalarVariable, unit: Option<&str>) -> String {
    match v.var_type {
        crate::fmu::VarType::Real => match unit {
            Some(u) => format!("<ssc:Real unit=\"{}\"/>", esc(u)),
            None => "<ssc:Real/>".into(),
        },
        crate::fmu::VarType::Enumeration => match &v.declared_type {
            Some(t) => format!("<ssc:Enumeration name=\"{}\"/>", esc(t)),
            None => "<ssc:Integer/>".into(),
        },
        t => format!("<ssc:{}/>", t.as_str()),
    }
}

/// The `.ssd` text of `x`; `sources[i]` is component i's FMU entry in the archive. It is written
/// as libcosim, ecos and FMPy read it (docs/systems.md, "SSP"): the `ssd:`, `ssc:`, `ssv:` and
/// `osp:` prefixes; on each component a connector (type, unit) for every connected, recorded or
/// set variable; one parameter binding per component with the bound case's values, its
/// parameter set named by the case's id; the units the connectors use; the base step as the
/// DefaultExperiment's `osp:FixedStepAlgorithm` and a step multiple as the component's
/// `osp:StepSizeHint`.
/// Returns the text and the notes on units it could not declare.
pub fn ssd_text(x: &Export, sources: &[String]) -> Result<(String, Vec<String>), String> {
    let mut used = UsedUnits::default();
    let mut enumerations: Vec<&crate::fmu::description::SimpleType> = Vec::new();
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"{}\" generationTool=\"fmurunner {}\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\">\n",
        esc(x.name),
        env!("CARGO_PKG_VERSION")
    ));
    s.push_str(&format!("  <ssd:System name=\"{}\">\n    <ssd:Elements>\n", esc(x.name)));
    let bound = x.cases.get(x.bound);
    for (i, c) in x.components.iter().enumerate() {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" source=\"{}\" type=\"application/x-fmu-sharedlibrary\">\n",
            esc(c.name),
            esc(&sources[i])
        ));
        let connectors = connectors(x, c)?;
        let units = component_units(c)?;
        if !connectors.is_empty() {
            s.push_str("        <ssd:Connectors>\n");
            for k in connectors {
                let unit = used.unit_of(k.var, c, &units)?;
                s.push_str(&format!(
                    "          <ssd:Connector name=\"{}\" kind=\"{}\">{}</ssd:Connector>\n",
                    esc(&k.var.name),
                    k.kind,
                    type_element(k.var, unit.as_deref())
                ));
                if let (crate::fmu::VarType::Enumeration, Some(t)) = (k.var.var_type, &k.var.declared_type) {
                    if let Some(t) = c.description.types.get(t) {
                        if !enumerations.iter().any(|e| e.name == t.name) {
                            enumerations.push(t);
                        }
                    }
                }
            }
            s.push_str("        </ssd:Connectors>\n");
        }
        if bound.is_some_and(|k| !own(c.name, k.values.iter().map(|(n, _)| *n)).is_empty()) {
            s.push_str(&format!(
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding source=\"resources/{}.ssv\"/>\n        </ssd:ParameterBindings>\n",
                esc(c.name)
            ));
        }
        if c.step_multiple > 1 {
            s.push_str(&format!(
                "        <ssd:Annotations>\n          <ssc:Annotation type=\"com.opensimulationplatform\">\n            \
                 <osp:StepSizeHint value=\"{}\"/>\n          </ssc:Annotation>\n        </ssd:Annotations>\n",
                ns_exact(c.step_multiple as f64 * x.step)
            ));
        }
        s.push_str("      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n");
    if !x.connections.is_empty() {
        s.push_str("    <ssd:Connections>\n");
        for (from, to) in &x.connections {
            let (se, sc) = from.split_once('.').unwrap_or((from, ""));
            let (ee, ec) = to.split_once('.').unwrap_or((to, ""));
            s.push_str(&format!(
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
                esc(se),
                esc(sc),
                esc(ee),
                esc(ec)
            ));
        }
        s.push_str("    </ssd:Connections>\n");
    }
    s.push_str("  </ssd:System>\n");
    if !enumerations.is_empty() {
        s.push_str("  <ssd:Enumerations>\n");
        for t in enumerations {
            s.push_str(&format!("    <ssc:Enumeration name=\"{}\">\n", esc(&t.name)));
            for (item, value) in &t.items {
                s.push_str(&format!("      <ssc:Item name=\"{}\" value=\"{value}\"/>\n", esc(item)));
            }
            s.push_str("    </ssc:Enumeration>\n");
        }
        s.push_str("  </ssd:Enumerations>\n");
    }
    s.push_str(&used.element("ssd", "  "));
    s.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      \
         <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          \
         <osp:FixedStepAlgorithm baseStepSize=\"{}\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    \
         </ssd:Annotations>\n  </ssd:DefaultExperiment>\n",
        ns_exact(x.start_time),
        ns_exact(x.stop_time),
        ns_exact(x.step)
    ));
    s.push_str("</ssd:SystemStructureDescription>\n");
    Ok((s, used.notes))
}

/// The `.ssv` text of a parameter set named `name` (a case's id). A Real carries its
/// variable's unit when the FMU defines it, and the set declares the units it uses. An
/// Enumeration variable's value is written as the Integer it is set with (fmi2SetInteger).
fn parameter_set_text(name: &str, values: &[Written], used: &UsedUnits) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssv:ParameterSet version=\"1.0\" name=\"{}\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\">\n  <ssv:Parameters>\n",
        esc(name)
    ));
    for w in values {
        let (t, text) = match w.value {
            Typed::Real(r) => ("Real", format!("{r:?}")),
            Typed::Integer(i) => ("Integer", i.to_string()),
            Typed::Boolean(b) => ("Boolean", b.to_string()),
            Typed::String(t) => ("String", t.clone()),
        };
        let unit = w.unit.as_ref().map(|u| format!(" unit=\"{}\"", esc(u))).unwrap_or_default();
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{}\"{unit}/></ssv:Parameter>\n",
            esc(&w.name),
            esc(&text)
        ));
    }
    s.push_str("  </ssv:Parameters>\n");
    s.push_str(&used.element("ssv", "  "));
    s.push_str("</ssv:ParameterSet>\n");
    s
}

/// One value of a parameter set as written.
struct Written<'a> {
    name: String,
    value: &'a Typed,
    unit: Option<String>,
}

/// The values of case `k` that belong to component `c`, named `<prefix><variable>`, their units
/// recorded in `used`.
fn component_values<'a>(
    c: &ExportComponent,
    k: &'a ExportCase,
    prefix: &str,
    used: &mut UsedUnits,
) -> Result<Vec<Written<'a>>, String> {
    let units = component_units(c)?;
    let mut out = Vec::new();
    for (name, v) in &k.values {
        if let Some(local) = name.strip_prefix(c.name).and_then(|r| r.strip_prefix('.')) {
            let unit = used.unit_of(variable(c, local)?, c, &units)?;
            out.push(Written { name: format!("{prefix}{local}"), value: v, unit });
        }
    }
    Ok(out)
}

/// The `.ssv` text of component `ci`'s values in the bound case: the FMU's variable names (no
/// prefix), the parameter set named by the case's id.
pub fn ssv_text(x: &Export, ci: usize) -> Result<String, String> {
    let k = x.cases.get(x.bound).ok_or_else(|| format!("there is no case {} ({} cases)", x.bound, x.cases.len()))?;
    let mut used = UsedUnits::default();
    let values = component_values(&x.components[ci], k, "", &mut used)?;
    Ok(parameter_set_text(k.id, &values, &used))
}

/// The `.ssv` text of case `ki` for the whole system: hierarchical names
/// (`component.variable`, SSP 1.0's names of a system's parameters), the parameter set named by
/// the case's id. FMPy's `simulate_ssp` takes it as its `parameter_set`.
pub fn case_ssv_text(x: &Export, ki: usize) -> Result<String, String> {
    let k = &x.cases[ki];
    let mut used = UsedUnits::default();
    let mut values = Vec::new();
    for c in &x.components {
        values.extend(component_values(c, k, &format!("{}.", c.name), &mut used)?);
    }
    if values.len() != k.values.len() {
        let unplaced: Vec<&str> = k
            .values
            .iter()
            .map(|(n, _)| *n)
            .filter(|n| !x.components.iter().any(|c| n.strip_prefix(c.name).is_some_and(|r| r.starts_with('.'))))
            .collect();
        return Err(format!("case {}: values of no component: {}", k.id, unplaced.join(", ")));
    }
    Ok(parameter_set_text(k.id, &values, &used))
}

/// Writes the archive `x` to `out`: `SystemStructure.ssd`; each distinct FMU once under
/// `resources/`; `resources/<component>.ssv`, the bound case's values of each component with
/// values; `resources/cases/<case id>.ssv`, every case's values for the whole system. Written
/// under a temporary name and renamed when complete. Returns the notes on units the SSD could
/// not declare.
pub fn write(x: &Export, out: &Path) -> Result<Vec<String>, SspError> {
    let err = |message: String| SspError { path: out.to_path_buf(), message };
    // Each distinct FMU file once, under its own file name (numbered if two share one).
    let mut files: Vec<(&Path, String)> = Vec::new();
    let mut sources = Vec::new();
    for c in &x.components {
        if let Some((_, e)) = files.iter().find(|(q, _)| *q == c.fmu) {
            sources.push(e.clone());
            continue;
        }
        let base = c.fmu.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "component".into());
        let mut entry = format!("resources/{base}.fmu");
        let mut k = 2;
        while files.iter().any(|(_, e)| *e == entry) {
            entry = format!("resources/{base}_{k}.fmu");
            k += 1;
        }
        files.push((c.fmu, entry.clone()));
        sources.push(entry);
    }
    // Every text first: an error leaves no file behind.
    let (ssd, notes) = ssd_text(x, &sources).map_err(&err)?;
    let mut texts = vec![("SystemStructure.ssd".to_string(), ssd)];
    let bound = x.cases.get(x.bound);
    for (i, c) in x.components.iter().enumerate() {
        if bound.is_some_and(|k| !own(c.name, k.values.iter().map(|(n, _)| *n)).is_empty()) {
            texts.push((format!("resources/{}.ssv", c.name), ssv_text(x, i).map_err(&err)?));
        }
    }
    for (i, k) in x.cases.iter().enumerate() {
        texts.push((format!("resources/cases/{}.ssv", k.id), case_ssv_text(x, i).map_err(&err)?));
    }
    let tmp = crate::sim::case::temp_name(out);
    let r = (|| -> Result<(), String> {
        let f = std::fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
        let mut z = zip::ZipWriter::new(f);
        let opt = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let mut add = |name: &str, data: &[u8]| -> Result<(), String> {
            z.start_file(name, opt).map_err(|e| format!("cannot add {name}: {e}"))?;
            z.write_all(data).map_err(|e| format!("cannot write {name}: {e}"))
        };
        for (name, text) in &texts {
            add(name, text.as_bytes())?;
        }
        for (p, entry) in &files {
            let data = std::fs::read(p).map_err(|e| format!("cannot read the FMU {}: {e}", p.display()))?;
            add(entry, &data)?;
        }
        z.finish().map_err(|e| format!("cannot finish the archive: {e}"))?;
        std::fs::rename(&tmp, out).map_err(|e| format!("cannot rename {}: {e}", tmp.display()))
    })();
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    r.map_err(err)?;
    Ok(notes)
}

/// Writes a system scenario's plan as the SSP archive `out`: the instances as components, the
/// connections, every case's values (`resources/cases/<id>.ssv`), case `case`'s values as the
/// components' parameter bindings, the plan's grid as the DefaultExperiment and the OSP
/// fixed-step annotation. Returns what the archive cannot carry (events, input tables, the
/// algorithm, a unit two FMUs define differently), one line each, for the caller to tell.
pub fn export_plan(plan: &crate::scenario::Plan, case: usize, out: &Path) -> Result<Vec<String>, SspError> {
    let err = |message: String| SspError { path: out.to_path_buf(), message };
    let w = plan.model.wiring.as_ref().ok_or_else(|| {
        err(format!("{} runs one FMU, not a system: there is nothing to connect", plan.scenario_path.display()))
    })?;
    if plan.cases.get(case).is_none() {
        return Err(err(format!("the plan has no case {case} ({} cases)", plan.cases.len())));
    }
    let mut left_out = Vec::new();
    if !plan.events.is_empty() {
        left_out.push(format!("{} timed event(s): SSP has no timed events", plan.events.len()));
    }
    if !plan.inputs.is_empty() {
        left_out.push(format!("{} input table(s): SSP has no input signals", plan.inputs.len()));
    }
    if w.algorithm != super::Algorithm::Jacobi {
        left_out.push("the algorithm gauss-seidel: the OSP fixed-step master is Jacobi".into());
    }
    let x = Export {
        name: plan.scenario_path.file_stem().and_then(|s| s.to_str()).unwrap_or("system"),
        components: plan
            .model
            .members
            .iter()
            .zip(&w.instances)
            .map(|(m, i)| ExportComponent {
                name: m.name.as_str(),
                fmu: m.fmu.path.as_path(),
                step_multiple: i.step_multiple,
                description: &m.fmu.description,
                description_xml: &m.fmu.description_xml,
            })
            .collect(),
        connections: w.connections.iter().map(|k| (k.from.name.as_str(), k.to.name.as_str())).collect(),
        recorded: plan.recorded.iter().map(|r| r.name.as_str()).collect(),
        cases: plan
            .cases
            .iter()
            .map(|c| ExportCase {
                id: c.id.as_str(),
                values: c.assignments.iter().map(|a| (a.name.as_str(), a.value.clone())).collect(),
            })
            .collect(),
        bound: case,
        start_time: plan.start_time,
        stop_time: plan.stop_time,
        step: plan.step,
    };
    left_out.extend(write(&x, out)?);
    Ok(left_out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_are_written_so_truncating_readers_get_the_nanosecond() {
        for x in [0.0, 0.1, 0.5, 4.1, 0.3, 12.345678901, 86_400.0] {
            let y: f64 = ns_exact(x).parse().unwrap();
            assert_eq!((y * 1e9).trunc(), (x * 1e9).round(), "{x} written as {y}");
            assert!((y - x).abs() <= 4.0 * f64::EPSILON * x.max(1.0), "{x} moved to {y}");
        }
        // 4.1 * 1e9 truncates to 4099999999 as it stands.
        assert_eq!((4.1f64 * 1e9).trunc(), 4_099_999_999.0);
    }

    const SSD: &str = r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="s" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="a" source="resources/i.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="./resources/a.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="./resources/g.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding prefix="p_"><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="x"><ssv:Parameters>
            <ssv:Parameter name="p_k"><ssv:Real value="3.5"/></ssv:Parameter>
            <ssv:Parameter name="p_on"><ssv:Boolean value="true"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="x" endElement="b" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="1" stopTime="7.5"/>
</ssd:SystemStructureDescription>"#;

    const SSV: &str = r#"<ssv:ParameterSet version="1.0" name="a" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"><ssv:Parameters>
<ssv:Parameter name="x0"><ssv:Real value="-2.25"/></ssv:Parameter><ssv:Parameter name="n"><ssv:Integer value="4"/></ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet>"#;

    fn entries(name: &str) -> Result<Option<String>, String> {
        Ok((name == "resources/a.ssv").then(|| SSV.to_string()))
    }

    #[test]
    fn an_ssd_gives_its_components_connections_bindings_and_experiment() {
        let s = parse_ssd(SSD, &mut entries).unwrap();
        assert_eq!(s.name, "s");
        assert_eq!(
            s.components,
            [
                SspComponent { name: "a".into(), source: "resources/i.fmu".into() },
                SspComponent { name: "b".into(), source: "resources/g.fmu".into() }
            ]
        );
        assert_eq!(s.connections, [("a.x".to_string(), "b.u".to_string())]);
        assert_eq!(
            s.parameters,
            [
                ("a.x0".to_string(), Value::Real(-2.25)),
                ("a.n".to_string(), Value::Int(4)),
                ("b.k".to_string(), Value::Real(3.5)),
                ("b.on".to_string(), Value::Bool(true)),
            ]
        );
        assert_eq!((s.start_time, s.stop_time), (Some(1.0), Some(7.5)));
    }

    #[test]
    fn what_is_not_supported_is_named() {
        let cases = [
            (SSD.replace("<ssd:Elements>", "<ssd:Elements><ssd:System name=\"inner\"/>"), "nested ssd:System"),
            (
                SSD.replace(
                    "source=\"./resources/g.fmu\" type=\"application/x-fmu-sharedlibrary\"",
                    "source=\"g.ssd\" type=\"application/x-ssp-definition\"",
                ),
                "type application/x-ssp-definition",
            ),
            (SSD.replace("startElement=\"a\" ", ""), "connections to the system's own connectors"),
            (
                SSD.replace(
                    "endConnector=\"u\"/>",
                    "endConnector=\"u\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>",
                ),
                "LinearTransformation",
            ),
            (
                SSD.replace(
                    "<ssd:ParameterBinding source=\"./resources/a.ssv\"/>",
                    "<ssd:ParameterBinding source=\"./resources/missing.ssv\"/>",
                ),
                "'resources/missing.ssv' is not in the archive",
            ),
            (SSD.replace("<ssd:Connections>", "<ssd:Connections><ssd:Connection"), "malformed XML"),
            (SSD.replace("ssd:SystemStructureDescription", "ssd:Other"), "root element is Other"),
            (SSV.to_string(), "root element is ParameterSet"),
            (
                SSD.replace(
                    "<ssd:DefaultExperiment",
                    &format!("{}<ssd:DefaultExperiment", "<ssd:Annotations>".repeat(100)),
                ),
                "nested deeper than 64 levels",
            ),
        ];
        for (xml, want) in cases {
            let e = parse_ssd(&xml, &mut entries).unwrap_err();
            assert!(e.contains(want), "want {want:?} in {e}");
        }
        let bad = SSV.replace("-2.25", "fast");
        let e = parse_ssv(&bad).unwrap_err();
        assert!(e.contains("parameter 'x0': ssv:Real value=\"fast\" is not a valid Real"), "{e}");
    }

    /// A model description with units (one without a BaseUnit), a parameter, an input, an
    /// output, an Integer and a Boolean parameter and an Enumeration.
    const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="count"/>
  </UnitDefinitions>
  <TypeDefinitions><SimpleType name="Mode"><Enumeration><Item name="off" value="0"/><Item name="on" value="1"/></Enumeration></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="output"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input"><Real unit="m/s" start="0"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="3" causality="parameter" variability="fixed"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="5" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="6" causality="parameter" variability="fixed"><String start=""/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="7" causality="output"><Enumeration declaredType="Mode"/></ScalarVariable>
    <ScalarVariable name="pitch" valueReference="8" causality="output"><Real unit="deg"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="9" causality="parameter" variability="fixed"><Real unit="count" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="7"/><Unknown index="8"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    fn export<'a>(md: &'a ModelDescription, cases: Vec<ExportCase<'a>>, bound: usize) -> Export<'a> {
        let c = |name, fmu: &'static str, step_multiple| ExportComponent {
            name,
            fmu: Path::new(fmu),
            step_multiple,
            description: md,
            description_xml: MD,
        };
        Export {
            name: "chain & co",
            components: vec![c("a", "/f/m.fmu", 1), c("b", "/f/m.fmu", 3), c("c", "/g/m.fmu", 1)],
            connections: vec![("a.x", "b.u"), ("b.mode", "c.n")],
            recorded: vec!["a.x", "a.pitch", "a.u", "c.x"],
            cases,
            bound,
            start_time: 0.0,
            stop_time: 6.0,
            step: 0.5,
        }
    }

    fn cases() -> Vec<ExportCase<'static>> {
        vec![
            ExportCase {
                id: "c0000-aa",
                values: vec![
                    ("a.x0", Typed::Real(0.1)),
                    ("b.n", Typed::Integer(-3)),
                    ("c.label", Typed::String("<&>".into())),
                    ("c.on", Typed::Boolean(true)),
                    ("a.k", Typed::Real(2.0)),
                    ("a.u", Typed::Real(0.5)),
                ],
            },
            ExportCase {
                id: "c0001-bb",
                values: vec![
                    ("a.x0", Typed::Real(-7.25)),
                    ("b.n", Typed::Integer(5)),
                    ("c.label", Typed::String("z".into())),
                    ("c.on", Typed::Boolean(false)),
                    ("a.k", Typed::Real(3.0)),
                    ("a.u", Typed::Real(-0.5)),
                ],
            },
        ]
    }

    #[test]
    fn units_are_read_from_the_model_description_with_their_base_units() {
        let u = unit_definitions(MD).unwrap();
        assert_eq!(
            u,
            [
                UnitDef { name: "m".into(), base: vec![("m".into(), "1".into())] },
                UnitDef { name: "m/s".into(), base: vec![("m".into(), "1".into()), ("s".into(), "-1".into())] },
                UnitDef {
                    name: "deg".into(),
                    base: vec![("rad".into(), "1".into()), ("factor".into(), "0.017453292519943295".into())]
                },
            ]
        );
    }

    #[test]
    fn what_is_written_reads_back() {
        let md = ModelDescription::parse(MD, Path::new("m.xml")).unwrap();
        let x = export(&md, cases(), 1);
        let sources = vec!["resources/m.fmu".to_string(), "resources/m.fmu".into(), "resources/m_2.fmu".into()];
        let (ssd, notes) = ssd_text(&x, &sources).unwrap();
        assert!(notes.is_empty(), "{notes:?}");
        // A connector for every connected, recorded and set variable: its kind the variable's
        // causality, its type and unit the FMU's; the units declared once with their base units.
        for want in [
            r#"<ssd:Component name="a" source="resources/m.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="pitch" kind="output"><ssc:Real unit="deg"/></ssd:Connector>
          <ssd:Connector name="x0" kind="parameter"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="k" kind="parameter"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>"#,
            r#"<ssd:Connector name="u" kind="input"><ssc:Real unit="m/s"/></ssd:Connector>
          <ssd:Connector name="mode" kind="output"><ssc:Enumeration name="Mode"/></ssd:Connector>
          <ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector>"#,
            r#"<ssd:Connector name="label" kind="parameter"><ssc:String/></ssd:Connector>
          <ssd:Connector name="on" kind="parameter"><ssc:Boolean/></ssd:Connector>"#,
            r#"<ssd:Enumerations>
    <ssc:Enumeration name="Mode">
      <ssc:Item name="off" value="0"/>
      <ssc:Item name="on" value="1"/>
    </ssc:Enumeration>
  </ssd:Enumerations>
  <ssd:Units>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="deg"><ssc:BaseUnit rad="1" factor="0.017453292519943295"/></ssc:Unit>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment"#,
            r#"<ssd:ParameterBinding source="resources/a.ssv"/>"#,
            r#"<osp:StepSizeHint value="1.5"/>"#,
            r#"<osp:FixedStepAlgorithm baseStepSize="0.5"/>"#,
        ] {
            assert!(ssd.contains(want), "{want} missing from\n{ssd}");
        }
        // a's input u is set but not connected: bound, without a connector (FMPy would wire it).
        let a_connectors = &ssd[..ssd.find(r#"<ssd:Component name="b""#).unwrap()];
        assert!(!a_connectors.contains(r#"<ssd:Connector name="u""#), "{a_connectors}");
        assert!(!ssd.contains("name=\"count\""), "a unit without a BaseUnit is declared:\n{ssd}");
        // The bound case (1) in each component's file, named by its id (ecos --parameterSet).
        let a = ssv_text(&x, 0).unwrap();
        assert!(a.contains(r#"<ssv:ParameterSet version="1.0" name="c0001-bb""#), "{a}");
        assert!(a.contains(r#"<ssv:Parameter name="x0"><ssv:Real value="-7.25" unit="m"/></ssv:Parameter>"#), "{a}");
        assert!(a.contains(r#"<ssv:Parameter name="k"><ssv:Real value="3.0"/></ssv:Parameter>"#), "{a}");
        assert!(
            a.contains(
                "<ssv:Units>\n    <ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit>\n    \
                 <ssc:Unit name=\"m/s\"><ssc:BaseUnit m=\"1\" s=\"-1\"/></ssc:Unit>\n  </ssv:Units>"
            ),
            "{a}"
        );
        let mut files = |name: &str| -> Result<Option<String>, String> {
            let c = name.strip_prefix("resources/").and_then(|n| n.strip_suffix(".ssv")).unwrap();
            Ok(Some(ssv_text(&x, ["a", "b", "c"].iter().position(|k| *k == c).unwrap()).unwrap()))
        };
        let s = parse_ssd(&ssd, &mut files).unwrap();
        assert_eq!(s.name, "chain & co");
        assert_eq!(
            s.components.iter().map(|c| (c.name.as_str(), c.source.as_str())).collect::<Vec<_>>(),
            [("a", "resources/m.fmu"), ("b", "resources/m.fmu"), ("c", "resources/m_2.fmu")]
        );
        assert_eq!(s.connections, [("a.x".into(), "b.u".into()), ("b.mode".into(), "c.n".into())]);
        assert_eq!(
            s.parameters,
            [
                ("a.x0".into(), Value::Real(-7.25)),
                ("a.k".into(), Value::Real(3.0)),
                ("a.u".into(), Value::Real(-0.5)),
                ("b.n".into(), Value::Int(5)),
                ("c.label".into(), Value::Str("z".into())),
                ("c.on".into(), Value::Bool(false)),
            ]
        );
        assert_eq!((s.start_time, s.stop_time), (Some(0.0), Some(6.0)));
        // Every case for the whole system, with hierarchical names.
        for (i, want) in [(0, "0.1"), (1, "-7.25")] {
            let t = case_ssv_text(&x, i).unwrap();
            assert!(t.contains(&format!("name=\"{}\"", x.cases[i].id)), "{t}");
            assert!(t.contains(&format!(r#"<ssv:Parameter name="a.x0"><ssv:Real value="{want}" unit="m"/>"#)), "{t}");
            let set = parse_ssv(&t).unwrap();
            assert_eq!(set.len(), 6);
            assert!(set.iter().all(|(n, _)| n.contains('.')), "{set:?}");
        }
    }

    #[test]
    fn what_cannot_be_written_is_named() {
        let md = ModelDescription::parse(MD, Path::new("m.xml")).unwrap();
        let mut k = cases();
        k[0].values.push(("b.speed", Typed::Real(1.0)));
        let x = export(&md, k, 0);
        let e = ssd_text(&x, &["s".into(), "s".into(), "s".into()]).unwrap_err();
        assert!(e.contains("component 'b' (/f/m.fmu) has no variable 'speed'"), "{e}");
    }

    #[test]
    fn a_unit_two_fmus_define_differently_is_declared_once_and_named() {
        let md = ModelDescription::parse(MD, Path::new("m.xml")).unwrap();
        // c records x (in m): its FMU's m must be a's. Its m/s, which nothing of c uses, may
        // differ (the glider's and the ocean's degC once did).
        let sources = ["s".to_string(), "s".into(), "s".into()];
        let unused = MD.replace(r#"<BaseUnit m="1" s="-1"/>"#, r#"<BaseUnit m="1"/>"#);
        let mut x = export(&md, cases(), 0);
        x.components[2].description_xml = &unused;
        assert_eq!(ssd_text(&x, &sources).unwrap().1, Vec::<String>::new());
        let used =
            MD.replace(r#"<Unit name="m"><BaseUnit m="1"/>"#, r#"<Unit name="m"><BaseUnit m="1" factor="1000"/>"#);
        x.components[2].description_xml = &used;
        let (ssd, notes) = ssd_text(&x, &sources).unwrap();
        assert_eq!(
            notes,
            [
                r#"the unit of c's variables in 'm': /f/m.fmu defines it as [("m", "1")], /g/m.fmu as [("m", "1"), ("factor", "1000")]; the archive declares the first, and writes those variables of c without a unit"#
            ]
        );
        assert!(ssd.contains(r#"<ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>"#), "{ssd}");
        let c = &ssd[ssd.find(r#"<ssd:Component name="c""#).unwrap()..];
        assert!(c.contains(r#"<ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>"#), "{c}");
        assert!(!ssd.contains("factor=\"1000\""), "{ssd}");
    }
}
