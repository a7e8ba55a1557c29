//! The variable table: one source of truth for the FMU's interface. The model description XML,
//! the GUID, the value-reference lookup and the set/get rules all come from it.

use std::collections::HashMap;
use std::fmt::Write as _;

pub use fmi2::{Causality, Initial, Variability};

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn as_str(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// Typed accessors and attributes. Getters and setters are plain `fn` pointers (non-capturing
/// closures), so the table is `'static` data with no interior state.
pub enum Kind<S> {
    Real {
        get: fn(&S) -> f64,
        set: Option<fn(&mut S, f64)>,
        min: Option<f64>,
        max: Option<f64>,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
    },
    Integer {
        get: fn(&S) -> i32,
        set: Option<fn(&mut S, i32)>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        get: fn(&S) -> bool,
        set: Option<fn(&mut S, bool)>,
    },
    /// A String variable (FMI 2.0 §2.2.7): the getter lends the slave's text; fmi2GetString
    /// copies it into storage the instance owns. A value the host sets has passed
    /// [`check_string_value`] (UTF-8, no NUL, at most [`STRING_MAX_BYTES`]).
    String {
        get: fn(&S) -> &str,
        set: Option<fn(&mut S, &str)>,
    },
}

/// The longest String value fmi2SetString accepts, in bytes of UTF-8 (64 KiB): a longer one is
/// refused naming this limit, and a host's string is never read beyond it.
pub const STRING_MAX_BYTES: usize = 64 * 1024;

/// Why `value` cannot be a String variable's value, or `None` when it can: it holds a NUL (C
/// strings end at the first), or is longer than [`STRING_MAX_BYTES`]. fmi2SetString, the
/// deserialiser and the table's start values apply it.
pub fn check_string_value(value: &str) -> Option<String> {
    if let Some(at) = value.find('\0') {
        return Some(format!("it holds a NUL character at byte {at} (a C string ends at the first NUL)"));
    }
    if value.len() > STRING_MAX_BYTES {
        return Some(format!("it is longer than the limit of {STRING_MAX_BYTES} bytes of UTF-8"));
    }
    None
}

impl<S> Kind<S> {
    pub fn base_type(&self) -> BaseType {
        match self {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
        }
    }
    fn has_setter(&self) -> bool {
        match self {
            Kind::Real { set, .. } => set.is_some(),
            Kind::Integer { set, .. } => set.is_some(),
            Kind::Boolean { set, .. } => set.is_some(),
            Kind::String { set, .. } => set.is_some(),
        }
    }
}

/// Which knowns an output depends on (FMI 2.0 ModelStructure `dependencies`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Deps {
    /// Not listed: depends on every known (conservative).
    All,
    /// Depends on the named variables only (`[]` = only on the states: no direct feedthrough).
    On(Vec<String>),
}

/// One scalar variable.
pub struct Variable<S> {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind<S>,
    /// For outputs: what it depends on (ModelStructure/Outputs).
    pub dependencies: Deps,
    /// Vendor annotations (FMI 2.0 §2.2.7, `<Annotations><Tool name="...">`): (tool name, the
    /// Tool element's content as XML), written after the type element.
    pub annotations: Vec<(&'static str, String)>,
}

impl<S> Variable<S> {
    /// True when the variable carries a `start` attribute (FMI 2.0 §2.2.7 rules).
    pub fn has_start(&self) -> bool {
        match self.causality {
            Causality::Parameter | Causality::Input => true,
            Causality::Independent => false,
            _ => {
                matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
                    || self.variability == Variability::Constant
            }
        }
    }

    /// The attributes that decide when the variable may be set.
    pub fn set_attributes(&self) -> fmi2::SetAttributes {
        fmi2::SetAttributes { causality: self.causality, variability: self.variability, initial: self.initial }
    }

    /// May `fmi2SetXXX` write this variable in `state`? Only if it has a setter and the rule of
    /// the standard ([`fmi2::SetAttributes::settable_in`]) allows it.
    pub fn settable_in(&self, state: crate::instance::MachineState) -> bool {
        self.kind.has_setter() && self.set_attributes().settable_in(state)
    }

    /// Is this variable part of the state that serialisation carries (its value is set by the host)?
    pub fn is_host_set(&self) -> bool {
        self.kind.has_setter() && matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

/// A `<Unit>` of `<UnitDefinitions>`: SI exponents plus optional display units.
#[derive(Debug, Clone)]
pub struct Unit {
    pub name: &'static str,
    /// (kg, m, s, A, K, mol, cd, rad) exponents.
    pub base: [i32; 8],
    pub factor: f64,
    pub offset: f64,
    /// (name, factor, offset): value_display = factor * value + offset.
    pub display: Vec<(&'static str, f64, f64)>,
}

impl Unit {
    pub fn si(name: &'static str, base: [i32; 8]) -> Unit {
        Unit { name, base, factor: 1.0, offset: 0.0, display: vec![] }
    }
    pub fn with_display(mut self, name: &'static str, factor: f64, offset: f64) -> Unit {
        self.display.push((name, factor, offset));
        self
    }
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: f64,
}

/// Everything of the model description except the variables' values.
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    pub generation_tool: &'static str,
    pub units: Vec<Unit>,
    pub log_categories: Vec<(&'static str, &'static str)>,
    pub default_experiment: DefaultExperiment,
}

/// The standard log categories this layer itself emits (added to the model's own).
pub const LAYER_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logCalls", "Every FMI function call with its arguments (debug)"),
    ("logStatusWarning", "Messages of calls that return fmi2Warning"),
    ("logStatusDiscard", "Messages of calls that return fmi2Discard"),
    ("logStatusError", "Messages of calls that return fmi2Error"),
    ("logStatusFatal", "Messages of calls that return fmi2Fatal"),
];

/// An unused value reference in [`Model`]'s lookup tables.
const NONE: u32 = u32::MAX;
/// The largest value reference a table may use (the lookup tables are dense).
pub const MAX_VALUE_REFERENCE: u32 = 1 << 20;

#[inline]
fn base_index(t: BaseType) -> usize {
    match t {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

/// The complete, immutable model: info + variables + lookup maps + GUID.
pub struct Model<S> {
    pub info: ModelInfo,
    pub variables: Vec<Variable<S>>,
    /// Value reference → index into `variables`, one dense table per base type (`NONE` where a
    /// reference is unused): a lookup is one bounds check, no hashing.
    by_ref: [Vec<u32>; 4],
    by_name: HashMap<String, usize>,
    guid: String,
    xml: String,
}

/// A problem found while building the table (duplicate names, bad dependencies...).
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("variable table: duplicate name `{0}`")]
    DuplicateName(String),
    #[error("variable table: duplicate {0:?} value reference {1} (`{2}`)")]
    DuplicateReference(BaseType, u32, String),
    #[error(
        "variable table: value reference {0} of `{1}` is beyond {MAX_VALUE_REFERENCE} (references index a dense table)"
    )]
    ReferenceTooLarge(u32, String),
    #[error("variable table: `{output}` depends on unknown variable `{dep}`")]
    UnknownDependency { output: String, dep: String },
    #[error("variable table: `{0}` is an output with no dependencies entry allowed / or a non-output with one")]
    BadDependency(String),
    #[error("variable table: `{0}` uses undeclared unit `{1}`")]
    UnknownUnit(String, String),
    #[error("variable table: `{name}` start value {start} is outside [{min}, {max}]")]
    StartOutOfRange { name: String, start: String, min: String, max: String },
    #[error("variable table: `{name}` String start value {start:?} cannot be a value: {why}")]
    BadStartString { name: String, start: String, why: String },
    #[error("variable table: `{0}` is a String with variability continuous (FMI 2.0 §2.2.7 allows it for Real only)")]
    ContinuousString(String),
}

impl<S> Model<S> {
    /// Builds the model; `defaults` is a freshly instantiated slave whose getters give the start values.
    pub fn new(info: ModelInfo, variables: Vec<Variable<S>>, defaults: &S) -> Result<Model<S>, ModelError> {
        let mut by_ref: [Vec<u32>; 4] = Default::default();
        let mut by_name = HashMap::new();
        for (i, v) in variables.iter().enumerate() {
            if by_name.insert(v.name.clone(), i).is_some() {
                return Err(ModelError::DuplicateName(v.name.clone()));
            }
            if v.value_reference > MAX_VALUE_REFERENCE {
                return Err(ModelError::ReferenceTooLarge(v.value_reference, v.name.clone()));
            }
            let table = &mut by_ref[base_index(v.kind.base_type())];
            let vr = v.value_reference as usize;
            if table.len() <= vr {
                table.resize(vr + 1, NONE);
            }
            if table[vr] != NONE {
                return Err(ModelError::DuplicateReference(v.kind.base_type(), v.value_reference, v.name.clone()));
            }
            table[vr] = i as u32;
        }
        for v in &variables {
            if let Deps::On(deps) = &v.dependencies {
                for d in deps {
                    if !by_name.contains_key(d) {
                        return Err(ModelError::UnknownDependency { output: v.name.clone(), dep: d.clone() });
                    }
                }
            }
            if let Kind::Real { unit: Some(u), display_unit, .. } = &v.kind {
                let unit = info.units.iter().find(|x| x.name == *u);
                match unit {
                    None => return Err(ModelError::UnknownUnit(v.name.clone(), u.to_string())),
                    Some(unit) => {
                        if let Some(du) = display_unit {
                            if !unit.display.iter().any(|d| d.0 == *du) {
                                return Err(ModelError::UnknownUnit(v.name.clone(), du.to_string()));
                            }
                        }
                    }
                }
            }
            if v.has_start() {
                match &v.kind {
                    Kind::Real { get, min, max, .. } => {
                        let s = get(defaults);
                        if min.is_some_and(|m| s < m) || max.is_some_and(|m| s > m) || !s.is_finite() {
                            return Err(ModelError::StartOutOfRange {
                                name: v.name.clone(),
                                start: s.to_string(),
                                min: format!("{min:?}"),
                                max: format!("{max:?}"),
                            });
                        }
                    }
                    Kind::Integer { get, min, max, .. } => {
                        let s = get(defaults);
                        if min.is_some_and(|m| s < m) || max.is_some_and(|m| s > m) {
                            return Err(ModelError::StartOutOfRange {
                                name: v.name.clone(),
                                start: s.to_string(),
                                min: format!("{min:?}"),
                                max: format!("{max:?}"),
                            });
                        }
                    }
                    Kind::Boolean { .. } => {}
                    Kind::String { get, .. } => {
                        let s = get(defaults);
                        if let Some(why) = check_string_value(s).or_else(|| xml_unwritable(s)) {
                            return Err(ModelError::BadStartString { name: v.name.clone(), start: s.into(), why });
                        }
                    }
                }
            }
            if matches!(v.kind, Kind::String { .. }) && v.variability == Variability::Continuous {
                return Err(ModelError::ContinuousString(v.name.clone()));
            }
        }
        let mut m = Model { info, variables, by_ref, by_name, guid: String::new(), xml: String::new() };
        // The GUID is a hash of the whole description with a placeholder GUID: any interface
        // change (a name, a reference, a start value, a unit, a flag) gives a new GUID.
        let draft = m.render_xml("{GUID}", defaults);
        m.guid = guid_of(&draft);
        m.xml = m.render_xml(&m.guid.clone(), defaults);
        Ok(m)
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }
    /// The `modelDescription.xml` text.
    pub fn xml(&self) -> &str {
        &self.xml
    }
    #[inline]
    pub fn lookup(&self, t: BaseType, vr: u32) -> Option<&Variable<S>> {
        match self.by_ref[base_index(t)].get(vr as usize) {
            Some(&i) if i != NONE => Some(&self.variables[i as usize]),
            _ => None,
        }
    }
    pub fn by_name(&self, name: &str) -> Option<&Variable<S>> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }
    /// 1-based index in ModelVariables (what ModelStructure refers to).
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).map(|i| i + 1)
    }
    /// All log categories: the layer's and the model's.
    pub fn log_categories(&self) -> Vec<(&'static str, &'static str)> {
        let mut c: Vec<_> = LAYER_LOG_CATEGORIES.to_vec();
        c.extend(self.info.log_categories.iter().copied());
        c
    }

    fn render_xml(&self, guid: &str, d: &S) -> String {
        let i = &self.info;
        let mut x = String::new();
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" license="{}" generationTool="{}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
            esc(i.model_name),
            esc(guid),
            esc(i.description),
            esc(i.author),
            esc(i.version),
            esc(i.license),
            esc(i.generation_tool)
        );
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
            esc(i.model_identifier)
        );
        let _ = writeln!(x, "  <UnitDefinitions>");
        for u in &i.units {
            let names = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
            let mut base = String::new();
            for (n, e) in names.iter().zip(u.base) {
                if e != 0 {
                    let _ = write!(base, r#" {n}="{e}""#);
                }
            }
            if u.factor != 1.0 {
                let _ = write!(base, r#" factor="{}""#, num(u.factor));
            }
            if u.offset != 0.0 {
                let _ = write!(base, r#" offset="{}""#, num(u.offset));
            }
            let _ = writeln!(x, r#"    <Unit name="{}">"#, esc(u.name));
            let _ = writeln!(x, r#"      <BaseUnit{base}/>"#);
            for (dn, f, o) in &u.display {
                let mut a = String::new();
                if *f != 1.0 {
                    let _ = write!(a, r#" factor="{}""#, num(*f));
                }
                if *o != 0.0 {
                    let _ = write!(a, r#" offset="{}""#, num(*o));
                }
                let _ = writeln!(x, r#"      <DisplayUnit name="{}"{a}/>"#, esc(dn));
            }
            let _ = writeln!(x, "    </Unit>");
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
        let _ = writeln!(x, "  <LogCategories>");
        for (n, desc) in self.log_categories() {
            let _ = writeln!(x, r#"    <Category name="{}" description="{}"/>"#, esc(n), esc(desc));
        }
        let _ = writeln!(x, "  </LogCategories>");
        let e = &i.default_experiment;
        let tol = e.tolerance.map(|t| format!(r#" tolerance="{}""#, num(t))).unwrap_or_default();
        let _ = writeln!(
            x,
            r#"  <DefaultExperiment startTime="{}" stopTime="{}"{tol} stepSize="{}"/>"#,
            num(e.start_time),
            num(e.stop_time),
            num(e.step_size)
        );
        let _ = writeln!(x, "  <ModelVariables>");
        for (k, v) in self.variables.iter().enumerate() {
            let _ = writeln!(x, "    <!-- {} -->", k + 1);
            let initial = v.initial.map(|i| format!(r#" initial="{}""#, i.as_str())).unwrap_or_default();
            let _ = writeln!(
                x,
                r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{initial}>"#,
                esc(&v.name),
                v.value_reference,
                esc(&v.description),
                v.causality.as_str(),
                v.variability.as_str()
            );
            let mut a = String::new();
            match &v.kind {
                Kind::Real { get, min, max, unit, display_unit, .. } => {
                    if let Some(u) = unit {
                        let _ = write!(a, r#" unit="{}""#, esc(u));
                    }
                    if let Some(u) = display_unit {
                        let _ = write!(a, r#" displayUnit="{}""#, esc(u));
                    }
                    if let Some(m) = min {
                        let _ = write!(a, r#" min="{}""#, num(*m));
                    }
                    if let Some(m) = max {
                        let _ = write!(a, r#" max="{}""#, num(*m));
                    }
                    if v.has_start() {
                        let _ = write!(a, r#" start="{}""#, num(get(d)));
                    }
                    let _ = writeln!(x, "      <Real{a}/>");
                }
                Kind::Integer { get, min, max, .. } => {
                    if let Some(m) = min {
                        let _ = write!(a, r#" min="{m}""#);
                    }
                    if let Some(m) = max {
                        let _ = write!(a, r#" max="{m}""#);
                    }
                    if v.has_start() {
                        let _ = write!(a, r#" start="{}""#, get(d));
                    }
                    let _ = writeln!(x, "      <Integer{a}/>");
                }
                Kind::Boolean { get, .. } => {
                    if v.has_start() {
                        let _ = write!(a, r#" start="{}""#, get(d));
                    }
                    let _ = writeln!(x, "      <Boolean{a}/>");
                }
                Kind::String { get, .. } => {
                    if v.has_start() {
                        let _ = write!(a, r#" start="{}""#, esc(get(d)));
                    }
                    let _ = writeln!(x, "      <String{a}/>");
                }
            }
            if !v.annotations.is_empty() {
                let _ = writeln!(x, "      <Annotations>");
                for (tool, content) in &v.annotations {
                    let _ = writeln!(x, r#"        <Tool name="{}">{content}</Tool>"#, esc(tool));
                }
                let _ = writeln!(x, "      </Annotations>");
            }
            let _ = writeln!(x, "    </ScalarVariable>");
        }
        let _ = writeln!(x, "  </ModelVariables>");
        let _ = writeln!(x, "  <ModelStructure>");
        let deps_attr = |v: &Variable<S>| -> String {
            match &v.dependencies {
                Deps::All => String::new(),
                Deps::On(list) => {
                    let mut idx: Vec<usize> = list.iter().filter_map(|n| self.index_of(n)).collect();
                    idx.sort_unstable();
                    let s: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
                    format!(r#" dependencies="{}""#, s.join(" "))
                }
            }
        };
        let outputs: Vec<(usize, &Variable<S>)> =
            self.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
        if !outputs.is_empty() {
            let _ = writeln!(x, "    <Outputs>");
            for (k, v) in &outputs {
                let _ = writeln!(x, r#"      <Unknown index="{}"{}/>"#, k + 1, deps_attr(v));
            }
            let _ = writeln!(x, "    </Outputs>");
        }
        // InitialUnknowns (FMI 2.0 §2.2.8): outputs with initial approx/calculated and every
        // calculatedParameter. Their initial values depend on the parameters: listed without a
        // dependencies attribute, i.e. on every known.
        let iu: Vec<usize> = self
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                (v.causality == Causality::Output
                    && matches!(v.initial, Some(Initial::Approx) | Some(Initial::Calculated)))
                    || v.causality == Causality::CalculatedParameter
            })
            .map(|(k, _)| k + 1)
            .collect();
        if !iu.is_empty() {
            let _ = writeln!(x, "    <InitialUnknowns>");
            for k in iu {
                let _ = writeln!(x, r#"      <Unknown index="{k}"/>"#);
            }
            let _ = writeln!(x, "    </InitialUnknowns>");
        }
        let _ = writeln!(x, "  </ModelStructure>");
        let _ = writeln!(x, "</fmiModelDescription>");
        x
    }
}

/// Shortest text that parses back to the same f64 (Rust's `{}` is round-trip exact).
pub fn num(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{v:.1}").trim_end_matches(".0").to_string()
    } else {
        format!("{v}")
    }
}

/// `s` as the text of an XML attribute value in double quotes: the markup characters as entities,
/// and tab, line feed and carriage return as character references (a parser would normalise
/// them to spaces otherwise, XML 1.0 §3.3.3).
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

/// Why `s` cannot be written into modelDescription.xml, or `None`: XML 1.0 (§2.2, `Char`) has no
/// control characters but tab, line feed and carriage return, not even as references.
fn xml_unwritable(s: &str) -> Option<String> {
    let bad = |c: char| (c < ' ' && !matches!(c, '\t' | '\n' | '\r')) || matches!(c, '\u{FFFE}' | '\u{FFFF}');
    s.char_indices()
        .find(|(_, c)| bad(*c))
        .map(|(at, c)| format!("it holds the character U+{:04X} at byte {at}, which XML 1.0 cannot carry", c as u32))
}

pub use fmi2::fnv1a64;

/// A UUID-shaped GUID from two FNV-1a hashes of `text` (deterministic across builds and machines).
pub fn guid_of(text: &str) -> String {
    let a = fnv1a64(fmi2::FNV_OFFSET_BASIS, text.as_bytes());
    let b = fnv1a64(0x84222325_cbf29ce4, text.as_bytes()).rotate_left(17) ^ a.rotate_right(29);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        a as u16,
        (b >> 48) as u16,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn real(causality: Causality, settable: bool) -> Variable<f64> {
        Variable {
            name: "v".into(),
            value_reference: 0,
            description: String::new(),
            causality,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real {
                get: |s| *s,
                set: if settable { Some(|s, x| *s = x) } else { None },
                min: None,
                max: None,
                unit: None,
                display_unit: None,
            },
            dependencies: Deps::All,
            annotations: Vec::new(),
        }
    }

    /// ModelStructure refers to variables by their 1-based index in ModelVariables (FMI 2.0
    /// §2.2.8): an output that depends on the second and fourth variables lists "2 4", in order,
    /// whatever order its table gives them in.
    #[test]
    fn output_dependencies_are_the_one_based_indices_of_the_knowns() {
        let var = |name: &str, vr: u32, causality: Causality, deps: Deps| Variable {
            name: name.into(),
            value_reference: vr,
            dependencies: deps,
            initial: (causality == Causality::Output).then_some(Initial::Calculated),
            ..real(causality, matches!(causality, Causality::Input | Causality::Parameter))
        };
        let mut p = var("p", 4, Causality::Parameter, Deps::All);
        p.variability = Variability::Fixed;
        p.initial = Some(Initial::Exact);
        let vars = vec![
            var("y", 1, Causality::Output, Deps::On(vec!["b".into(), "a".into()])),
            var("a", 2, Causality::Input, Deps::All),
            p,
            var("b", 3, Causality::Input, Deps::All),
        ];
        let info = ModelInfo {
            model_name: "Deps",
            model_identifier: "Deps",
            description: "",
            author: "",
            version: "1",
            license: "",
            generation_tool: "test",
            units: vec![],
            log_categories: vec![],
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: None, step_size: 0.1 },
        };
        let m = Model::new(info, vars, &0.0).unwrap();
        assert_eq!(
            (m.index_of("y"), m.index_of("a"), m.index_of("b"), m.index_of("zz")),
            (Some(1), Some(2), Some(4), None)
        );
        assert!(m.xml().contains(r#"<Unknown index="1" dependencies="2 4"/>"#), "{}", m.xml());
        // the calculated output is an initial unknown, by the same index
        assert!(
            m.xml().contains("<InitialUnknowns>\n      <Unknown index=\"1\"/>\n    </InitialUnknowns>"),
            "{}",
            m.xml()
        );
    }

    /// A String start value that modelDescription.xml or a C string cannot carry, and a
    /// continuous String, are refused when the table is built, naming the variable.
    #[test]
    fn string_starts_the_description_cannot_carry_are_refused() {
        fn table(start: &'static str, variability: Variability) -> Result<Model<&'static str>, ModelError> {
            let v: Variable<&'static str> = Variable {
                name: "s".into(),
                value_reference: 1,
                description: String::new(),
                causality: Causality::Parameter,
                variability,
                initial: Some(Initial::Exact),
                kind: Kind::String { get: |s: &&'static str| -> &str { s }, set: Some(|_, _| {}) },
                dependencies: Deps::All,
                annotations: Vec::new(),
            };
            let info = ModelInfo {
                model_name: "S",
                model_identifier: "S",
                description: "",
                author: "",
                version: "1",
                license: "",
                generation_tool: "test",
                units: vec![],
                log_categories: vec![],
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 1.0,
                    tolerance: None,
                    step_size: 0.1,
                },
            };
            Model::new(info, vec![v], &start)
        }
        assert!(table("tab\tand\nline", Variability::Fixed).is_ok());
        let e = table("a\u{1}b", Variability::Fixed).err().unwrap().to_string();
        assert!(e.contains("`s`") && e.contains("U+0001 at byte 1"), "{e}");
        let e = table("a\0b", Variability::Fixed).err().unwrap().to_string();
        assert!(e.contains("`s`") && e.contains("NUL character at byte 1"), "{e}");
        let long: &'static str = "x".repeat(STRING_MAX_BYTES + 1).leak();
        assert!(table(long, Variability::Fixed).err().unwrap().to_string().contains("65536"));
        let e = table("", Variability::Continuous).err().unwrap().to_string();
        assert!(e.contains("`s`") && e.contains("continuous"), "{e}");
    }

    #[test]
    fn the_host_sets_parameters_and_inputs_that_have_a_setter_only() {
        use Causality as C;
        for c in [C::Parameter, C::CalculatedParameter, C::Input, C::Output, C::Local, C::Independent] {
            for settable in [false, true] {
                let want = settable && matches!(c, C::Parameter | C::Input);
                assert_eq!(real(c, settable).is_host_set(), want, "{c} with a setter: {settable}");
            }
        }
    }
}
