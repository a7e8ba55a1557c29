//! SSP 1.0 archives (System Structure and Parameterization): reading one as the system of a
//! scenario, and writing a scenario's system as one, so the same system runs in libcosim,
//! OMSimulator or fmpy.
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

use crate::scenario::Value;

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

/// What [`write`] writes: a system, its FMUs' files and one case's values.
pub struct Export<'a> {
    pub name: &'a str,
    /// (component name, FMU file on disk, step multiple).
    pub components: Vec<(&'a str, &'a Path, u64)>,
    /// (`from`, `to`, the type's SSP name: Real, Integer or Boolean).
    pub connections: Vec<(&'a str, &'a str, &'static str)>,
    /// (`component.variable`, value) set before initialisation.
    pub parameters: Vec<(&'a str, crate::scenario::Typed)>,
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

/// The `.ssd` text of `x`; `sources[i]` is component i's FMU entry in the archive. It is written
/// as libcosim reads it: the `ssd:`, `ssc:`, `ssv:` and `osp:` prefixes, a connector (with its
/// type) for every connected variable, the base step as the DefaultExperiment's
/// `osp:FixedStepAlgorithm` and a step multiple as the component's `osp:StepSizeHint`.
pub fn ssd_text(x: &Export, sources: &[String]) -> String {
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
    for (i, (c, _, multiple)) in x.components.iter().enumerate() {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" source=\"{}\" type=\"application/x-fmu-sharedlibrary\">\n",
            esc(c),
            esc(&sources[i])
        ));
        // A connector for each end of a connection at this component, each once.
        let mut connectors: Vec<(&str, &str, &str)> = Vec::new();
        for (from, to, ty) in &x.connections {
            for (end, kind) in [(from, "output"), (to, "input")] {
                if let Some((e, var)) = end.split_once('.') {
                    if e == *c && !connectors.iter().any(|k| k.0 == var) {
                        connectors.push((var, kind, ty));
                    }
                }
            }
        }
        if !connectors.is_empty() {
            s.push_str("        <ssd:Connectors>\n");
            for (var, kind, ty) in connectors {
                s.push_str(&format!(
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>\n",
                    esc(var)
                ));
            }
            s.push_str("        </ssd:Connectors>\n");
        }
        let prefix = format!("{c}.");
        if x.parameters.iter().any(|(n, _)| n.starts_with(&prefix)) {
            s.push_str(&format!(
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding source=\"resources/{}.ssv\"/>\n        </ssd:ParameterBindings>\n",
                esc(c)
            ));
        }
        if *multiple > 1 {
            s.push_str(&format!(
                "        <ssd:Annotations>\n          <ssc:Annotation type=\"com.opensimulationplatform\">\n            \
                 <osp:StepSizeHint value=\"{}\"/>\n          </ssc:Annotation>\n        </ssd:Annotations>\n",
                ns_exact(*multiple as f64 * x.step)
            ));
        }
        s.push_str("      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (from, to, _) in &x.connections {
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
    s.push_str("    </ssd:Connections>\n  </ssd:System>\n");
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
    s
}

/// The `.ssv` text of component `c`'s values.
pub fn ssv_text(c: &str, x: &Export) -> String {
    use crate::scenario::Typed;
    let prefix = format!("{c}.");
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssv:ParameterSet version=\"1.0\" name=\"{}\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n  <ssv:Parameters>\n",
        esc(c)
    ));
    for (name, v) in &x.parameters {
        let Some(local) = name.strip_prefix(&prefix) else { continue };
        let (t, text) = match v {
            Typed::Real(r) => ("Real", format!("{r:?}")),
            Typed::Integer(i) => ("Integer", i.to_string()),
            Typed::Boolean(b) => ("Boolean", b.to_string()),
            Typed::String(t) => ("String", t.clone()),
        };
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\"><ssv:{t} value=\"{}\"/></ssv:Parameter>\n",
            esc(local),
            esc(&text)
        ));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    s
}

/// Writes the archive `x` to `out`: `SystemStructure.ssd`, each distinct FMU once under
/// `resources/`, one `.ssv` per component with values. Written under a temporary name and
/// renamed when complete.
pub fn write(x: &Export, out: &Path) -> Result<(), SspError> {
    let err = |message: String| SspError { path: out.to_path_buf(), message };
    // Each distinct FMU file once, under its own file name (numbered if two share one).
    let mut files: Vec<(&Path, String)> = Vec::new();
    let mut sources = Vec::new();
    for (_, p, _) in &x.components {
        if let Some((_, e)) = files.iter().find(|(q, _)| q == p) {
            sources.push(e.clone());
            continue;
        }
        let base = p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "component".into());
        let mut entry = format!("resources/{base}.fmu");
        let mut k = 2;
        while files.iter().any(|(_, e)| *e == entry) {
            entry = format!("resources/{base}_{k}.fmu");
            k += 1;
        }
        files.push((p, entry.clone()));
        sources.push(entry);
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
        add("SystemStructure.ssd", ssd_text(x, &sources).as_bytes())?;
        for (c, _, _) in &x.components {
            let prefix = format!("{c}.");
            if x.parameters.iter().any(|(n, _)| n.starts_with(&prefix)) {
                add(&format!("resources/{c}.ssv"), ssv_text(c, x).as_bytes())?;
            }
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
    r.map_err(err)
}

/// Writes case `case` of a system scenario's plan as the SSP archive `out`: the instances as
/// components, the connections, the case's values as parameter bindings, the plan's grid as the
/// DefaultExperiment and the OSP fixed-step annotation. Returns what the archive cannot carry
/// (events, input tables, a step multiple, the algorithm), one line each, for the caller to tell.
pub fn export_plan(plan: &crate::scenario::Plan, case: usize, out: &Path) -> Result<Vec<String>, SspError> {
    let err = |message: String| SspError { path: out.to_path_buf(), message };
    let w = plan.model.wiring.as_ref().ok_or_else(|| {
        err(format!("{} runs one FMU, not a system: there is nothing to connect", plan.scenario_path.display()))
    })?;
    let c =
        plan.cases.get(case).ok_or_else(|| err(format!("the plan has no case {case} ({} cases)", plan.cases.len())))?;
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
            .map(|(m, i)| (m.name.as_str(), m.fmu.path.as_path(), i.step_multiple))
            .collect(),
        connections: w
            .connections
            .iter()
            .map(|k| {
                let ty = match k.var_type {
                    crate::fmu::VarType::Real => "Real",
                    crate::fmu::VarType::Boolean => "Boolean",
                    _ => "Integer",
                };
                (k.from.name.as_str(), k.to.name.as_str(), ty)
            })
            .collect(),
        parameters: c.assignments.iter().map(|a| (a.name.as_str(), a.value.clone())).collect(),
        start_time: plan.start_time,
        stop_time: plan.stop_time,
        step: plan.step,
    };
    write(&x, out)?;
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

    #[test]
    fn what_is_written_reads_back() {
        use crate::scenario::Typed;
        let x = Export {
            name: "chain & co",
            components: vec![
                ("a", Path::new("/f/integrator.fmu"), 1),
                ("b", Path::new("/f/gain.fmu"), 1),
                ("c", Path::new("/f/integrator.fmu"), 3),
            ],
            connections: vec![("a.x", "b.u", "Real"), ("b.y", "c.u", "Real")],
            parameters: vec![
                ("a.u", Typed::Real(0.1)),
                ("b.n", Typed::Integer(-3)),
                ("c.label", Typed::String("<&>".into())),
            ],
            start_time: 0.0,
            stop_time: 6.0,
            step: 0.5,
        };
        let sources = vec![
            "resources/integrator.fmu".to_string(),
            "resources/gain.fmu".into(),
            "resources/integrator.fmu".into(),
        ];
        let ssd = ssd_text(&x, &sources);
        let mut files = |name: &str| -> Result<Option<String>, String> {
            let c = name.strip_prefix("resources/").and_then(|n| n.strip_suffix(".ssv")).unwrap();
            Ok(Some(ssv_text(c, &x)))
        };
        // libcosim's reading: a typed connector for each connected variable, the step multiple as
        // a step size hint, the base step on the DefaultExperiment.
        for want in [
            r#"<ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>"#,
            r#"<ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>"#,
            r#"<osp:StepSizeHint value="1.5"/>"#,
            r#"<osp:FixedStepAlgorithm baseStepSize="0.5"/>"#,
        ] {
            assert!(ssd.contains(want), "{want} missing from\n{ssd}");
        }
        let s = parse_ssd(&ssd, &mut files).unwrap();
        assert_eq!(s.name, "chain & co");
        assert_eq!(
            s.components.iter().map(|c| (c.name.as_str(), c.source.as_str())).collect::<Vec<_>>(),
            [("a", "resources/integrator.fmu"), ("b", "resources/gain.fmu"), ("c", "resources/integrator.fmu")]
        );
        assert_eq!(s.connections, [("a.x".into(), "b.u".into()), ("b.y".into(), "c.u".into())]);
        assert_eq!(
            s.parameters,
            [
                ("a.u".into(), Value::Real(0.1)),
                ("b.n".into(), Value::Int(-3)),
                ("c.label".into(), Value::Str("<&>".into()))
            ]
        );
        assert_eq!((s.start_time, s.stop_time), (Some(0.0), Some(6.0)));
    }
}
