//! `modelDescription.xml` (FMI 2.0) parsed with quick-xml: the variables with their types,
//! units, causality and start values, the type definitions, the DefaultExperiment, the
//! Co-Simulation capability flags and the ModelStructure outputs.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

#[derive(Debug, thiserror::Error)]
pub enum DescriptionError {
    #[error("cannot read model description {path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("model description {path}: malformed XML at byte {position}: {message}")]
    Xml { path: PathBuf, position: u64, message: String },
    #[error("model description {path}: {message}")]
    Invalid { path: PathBuf, message: String },
}

/// The largest modelDescription.xml read, bytes. The glider's is 78 kB; descriptions of large
/// models reach a few MB. A bigger file is refused before it is read into memory.
pub const MAX_DESCRIPTION_BYTES: u64 = 64 << 20;
/// The deepest element nesting accepted (an FMI 2.0 description needs 5).
pub const MAX_DEPTH: usize = 64;

/// Reads a model description of at most [`MAX_DESCRIPTION_BYTES`] from `file`; errors name `path`.
pub fn read_bounded(file: &Path, path: &Path) -> Result<String, DescriptionError> {
    use std::io::Read;
    let io = |source| DescriptionError::Io { path: path.to_path_buf(), source };
    let file = std::fs::File::open(file).map_err(io)?;
    let mut text = String::new();
    file.take(MAX_DESCRIPTION_BYTES + 1).read_to_string(&mut text).map_err(io)?;
    if text.len() as u64 > MAX_DESCRIPTION_BYTES {
        return Err(DescriptionError::Invalid {
            path: path.to_path_buf(),
            message: format!("larger than {MAX_DESCRIPTION_BYTES} bytes; refused as hostile"),
        });
    }
    Ok(text)
}

/// FMI 2.0 base types.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VarType {
    fn from_tag(tag: &[u8]) -> Option<Self> {
        Some(match tag {
            b"Real" => Self::Real,
            b"Integer" => Self::Integer,
            b"Boolean" => Self::Boolean,
            b"String" => Self::String,
            b"Enumeration" => Self::Enumeration,
            _ => return None,
        })
    }
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
            Self::Enumeration => "Enumeration",
        }
    }
}

pub use fmi2::{Causality, Initial, Variability};

#[derive(Debug, Clone)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// As written; `None` when the XML gives no `initial` (see [`ScalarVariable::set_attributes`]).
    pub initial: Option<Initial>,
    pub var_type: VarType,
    pub declared_type: Option<String>,
    /// Unit: the variable's own, or its declared type's.
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub start: Option<String>,
    /// The runner's annotation `<DefinedWhen variable="v"/>`: this output's value is defined
    /// only where the Integer, Enumeration or Boolean output `v` is non-zero (docs/fmu/README.md,
    /// "Undefined outputs and failed missions").
    pub defined_when: Option<String>,
    /// The runner's annotation `<FailsCase/>` on a Boolean output: when it is true, the case
    /// has failed (its mission cannot be completed).
    pub fails_case: bool,
    /// Declared `min` and `max` (the variable's own, or its declared type's), for Real, Integer
    /// and Enumeration variables.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The items (name, value) of an Enumeration variable's declared type; empty otherwise.
    pub items: Vec<(String, i64)>,
}

/// The runner's annotations refer to what they may: `DefinedWhen` to an Integer, Enumeration or
/// Boolean variable, `FailsCase` on a Boolean output.
fn check_annotations(variables: &[ScalarVariable]) -> Result<(), String> {
    for v in variables {
        if let Some(by) = &v.defined_when {
            match variables.iter().find(|w| &w.name == by) {
                None => {
                    return Err(format!(
                        "variable {:?}: <DefinedWhen variable={by:?}/> names no variable of the model",
                        v.name
                    ))
                }
                Some(w) if !matches!(w.var_type, VarType::Integer | VarType::Enumeration | VarType::Boolean) => {
                    return Err(format!(
                        "variable {:?}: <DefinedWhen variable={by:?}/> names a {} variable; allowed: Integer, \
                         Enumeration or Boolean",
                        v.name,
                        w.var_type.as_str()
                    ))
                }
                Some(_) => {}
            }
        }
        if v.fails_case && (v.var_type != VarType::Boolean || v.causality != Causality::Output) {
            return Err(format!(
                "variable {:?}: <FailsCase/> is allowed on a Boolean output only, not on a {} {}",
                v.name,
                v.var_type.as_str(),
                v.causality.as_str()
            ));
        }
    }
    Ok(())
}

/// The tool name of the runner's own annotations of a ScalarVariable
/// (`<Annotations><Tool name="fmu-runner">`).
pub const RUNNER_TOOL: &str = "fmu-runner";

impl ScalarVariable {
    /// The attributes that decide when the variable may be set (FMI 2.0 §4.2.4).
    pub fn set_attributes(&self) -> fmi2::SetAttributes {
        fmi2::SetAttributes { causality: self.causality, variability: self.variability, initial: self.initial }
    }
}

#[derive(Debug, Clone, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

#[derive(Debug, Clone)]
pub struct SimpleType {
    pub name: String,
    pub base: VarType,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// An Enumeration type's items: (name, value).
    pub items: Vec<(String, i64)>,
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub co_simulation: CoSimulation,
    pub units: Vec<String>,
    pub types: BTreeMap<String, SimpleType>,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<ScalarVariable>,
    /// Indices (0-based) into `variables` of the ModelStructure outputs.
    pub outputs: Vec<usize>,
    /// For each of `outputs`, the indices (0-based) of the variables it depends on directly
    /// (its `dependencies` attribute), or `None` when the attribute is absent: then, by the
    /// standard, it may depend on every input.
    pub output_dependencies: Vec<Option<Vec<usize>>>,
}

fn attrs(e: &BytesStart) -> Result<BTreeMap<String, String>, String> {
    let mut m = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| e.to_string())?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a.unescape_value().map_err(|e| e.to_string())?.into_owned();
        m.insert(key, value);
    }
    Ok(m)
}

fn flag(a: &BTreeMap<String, String>, k: &str) -> bool {
    a.get(k).is_some_and(|v| v == "true" || v == "1")
}

impl ModelDescription {
    pub fn from_file(path: &Path) -> Result<Self, DescriptionError> {
        Self::parse(&read_bounded(path, path)?, path)
    }

    /// Parses the XML text; `path` is only used in error messages.
    pub fn parse(xml: &str, path: &Path) -> Result<Self, DescriptionError> {
        let invalid = |message: String| DescriptionError::Invalid { path: path.to_path_buf(), message };
        let mut reader = Reader::from_str(xml);
        let mut stack: Vec<Vec<u8>> = Vec::new();
        let mut root: Option<BTreeMap<String, String>> = None;
        let mut cs: Option<CoSimulation> = None;
        let mut units = Vec::new();
        let mut types = BTreeMap::new();
        let mut pending_type: Option<String> = None;
        // The Enumeration type whose items are being read.
        let mut enumeration: Option<String> = None;
        let mut default_experiment = DefaultExperiment::default();
        let mut variables: Vec<ScalarVariable> = Vec::new();
        let mut pending_var: Option<BTreeMap<String, String>> = None;
        let mut output_indices: Vec<usize> = Vec::new();
        let mut output_deps: Vec<Option<Vec<usize>>> = Vec::new();
        // The name of the `Tool` element open in a ScalarVariable's `Annotations`.
        let mut tool: Option<String> = None;
        loop {
            let pos = reader.buffer_position();
            let ev = reader.read_event().map_err(|e| DescriptionError::Xml {
                path: path.to_path_buf(),
                position: pos,
                message: e.to_string(),
            })?;
            let (e, empty) = match ev {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(_) => {
                    let closed = stack.pop();
                    if closed.as_deref() == Some(b"Tool".as_slice()) {
                        tool = None;
                    }
                    if closed.as_deref() == Some(b"ScalarVariable".as_slice()) && pending_var.take().is_some() {
                        return Err(invalid("a ScalarVariable has no type element (Real, Integer, ...)".into()));
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = e.name().as_ref().to_vec();
            let a = attrs(&e).map_err(|m| invalid(format!("bad attribute: {m}")))?;
            let parent = stack.last().map(|v| v.as_slice());
            let num = |k: &str| -> Result<Option<f64>, DescriptionError> {
                a.get(k)
                    .map(|v| v.trim().parse::<f64>().map_err(|_| invalid(format!("{k}={v:?} is not a number"))))
                    .transpose()
            };
            match (parent, name.as_slice()) {
                (None, b"fmiModelDescription") => root = Some(a.clone()),
                (Some(b"fmiModelDescription"), b"CoSimulation") => {
                    cs = Some(CoSimulation {
                        model_identifier: a
                            .get("modelIdentifier")
                            .cloned()
                            .ok_or_else(|| invalid("CoSimulation has no modelIdentifier".into()))?,
                        needs_execution_tool: flag(&a, "needsExecutionTool"),
                        can_handle_variable_communication_step_size: flag(&a, "canHandleVariableCommunicationStepSize"),
                        can_interpolate_inputs: flag(&a, "canInterpolateInputs"),
                        max_output_derivative_order: a
                            .get("maxOutputDerivativeOrder")
                            .and_then(|v| v.parse().ok())
                            .unwrap_or(0),
                        can_run_asynchronuously: flag(&a, "canRunAsynchronuously"),
                        can_be_instantiated_only_once_per_process: flag(&a, "canBeInstantiatedOnlyOncePerProcess"),
                        can_not_use_memory_management_functions: flag(&a, "canNotUseMemoryManagementFunctions"),
                        can_get_and_set_fmu_state: flag(&a, "canGetAndSetFMUstate"),
                        can_serialize_fmu_state: flag(&a, "canSerializeFMUstate"),
                        provides_directional_derivative: flag(&a, "providesDirectionalDerivative"),
                    })
                }
                (Some(b"UnitDefinitions"), b"Unit") => {
                    if let Some(n) = a.get("name") {
                        units.push(n.clone());
                    }
                }
                (Some(b"TypeDefinitions"), b"SimpleType") => pending_type = a.get("name").cloned(),
                (Some(b"SimpleType"), tag) => {
                    if let (Some(n), Some(base)) = (pending_type.take(), VarType::from_tag(tag)) {
                        types.insert(
                            n.clone(),
                            SimpleType {
                                name: n.clone(),
                                base,
                                unit: a.get("unit").cloned(),
                                display_unit: a.get("displayUnit").cloned(),
                                min: num("min")?,
                                max: num("max")?,
                                items: Vec::new(),
                            },
                        );
                        enumeration = (base == VarType::Enumeration).then_some(n);
                    }
                }
                (Some(b"Enumeration"), b"Item") if stack.len() >= 2 && stack[stack.len() - 2] == b"SimpleType" => {
                    let item = a.get("name").cloned().unwrap_or_default();
                    let value = a
                        .get("value")
                        .and_then(|v| v.trim().parse::<i64>().ok())
                        .ok_or_else(|| invalid(format!("enumeration item {item:?} has no integer value")))?;
                    if let Some(t) = enumeration.as_ref().and_then(|n| types.get_mut(n)) {
                        t.items.push((item, value));
                    }
                }
                (Some(b"fmiModelDescription"), b"DefaultExperiment") => {
                    default_experiment = DefaultExperiment {
                        start_time: num("startTime")?,
                        stop_time: num("stopTime")?,
                        tolerance: num("tolerance")?,
                        step_size: num("stepSize")?,
                    }
                }
                (Some(b"ModelVariables"), b"ScalarVariable") => {
                    if empty {
                        return Err(invalid(format!(
                            "ScalarVariable {:?} has no type element",
                            a.get("name").cloned().unwrap_or_default()
                        )));
                    }
                    pending_var = Some(a.clone());
                }
                (Some(b"ScalarVariable"), tag) => {
                    if let (Some(va), Some(var_type)) = (pending_var.as_ref(), VarType::from_tag(tag)) {
                        let vname =
                            va.get("name").cloned().ok_or_else(|| invalid("a ScalarVariable has no name".into()))?;
                        let vr = va
                            .get("valueReference")
                            .and_then(|v| v.trim().parse::<u32>().ok())
                            .ok_or_else(|| invalid(format!("variable {vname:?} has no valid valueReference")))?;
                        let causality = match va.get("causality") {
                            None => Causality::Local,
                            Some(c) => c.parse().map_err(|e| invalid(format!("variable {vname:?}: {e}")))?,
                        };
                        let variability = match va.get("variability") {
                            None if var_type == VarType::Real => Variability::Continuous,
                            None => Variability::Discrete,
                            Some(c) => c.parse().map_err(|e| invalid(format!("variable {vname:?}: {e}")))?,
                        };
                        let initial = match va.get("initial") {
                            None => None,
                            Some(c) => Some(c.parse().map_err(|e| invalid(format!("variable {vname:?}: {e}")))?),
                        };
                        let declared_type = a.get("declaredType").cloned();
                        let dt = declared_type.as_ref().and_then(|t| types.get(t));
                        variables.push(ScalarVariable {
                            name: vname,
                            value_reference: vr,
                            description: va.get("description").cloned(),
                            causality,
                            variability,
                            initial,
                            var_type,
                            unit: a.get("unit").cloned().or_else(|| dt.and_then(|t| t.unit.clone())),
                            display_unit: a
                                .get("displayUnit")
                                .cloned()
                                .or_else(|| dt.and_then(|t| t.display_unit.clone())),
                            min: num("min")?.or_else(|| dt.and_then(|t| t.min)),
                            max: num("max")?.or_else(|| dt.and_then(|t| t.max)),
                            items: match (var_type, dt) {
                                (VarType::Enumeration, Some(t)) => t.items.clone(),
                                _ => Vec::new(),
                            },
                            declared_type,
                            start: a.get("start").cloned(),
                            defined_when: None,
                            fails_case: false,
                        });
                        pending_var = None;
                    }
                }
                (Some(b"Annotations"), b"Tool")
                    if stack.len() >= 2 && stack[stack.len() - 2] == b"ScalarVariable" && !empty =>
                {
                    tool = a.get("name").cloned();
                }
                (Some(b"Tool"), tag) if tool.as_deref() == Some(RUNNER_TOOL) => {
                    if let Some(v) = variables.last_mut() {
                        match tag {
                            b"DefinedWhen" => {
                                let by = a.get("variable").cloned().ok_or_else(|| {
                                    invalid(format!("variable {:?}: DefinedWhen has no variable attribute", v.name))
                                })?;
                                v.defined_when = Some(by);
                            }
                            b"FailsCase" => v.fails_case = true,
                            other => {
                                return Err(invalid(format!(
                                "variable {:?}: the {RUNNER_TOOL} annotation <{}> is unknown; allowed: DefinedWhen, \
                                     FailsCase",
                                v.name,
                                String::from_utf8_lossy(other)
                            )))
                            }
                        }
                    }
                }
                (Some(b"Outputs"), b"Unknown") => {
                    let i = a
                        .get("index")
                        .and_then(|v| v.trim().parse::<usize>().ok())
                        .filter(|&i| i >= 1)
                        .ok_or_else(|| invalid("ModelStructure/Outputs/Unknown without a valid index".into()))?;
                    output_indices.push(i - 1);
                    let deps = match a.get("dependencies") {
                        None => None,
                        Some(list) => Some(
                            list.split_whitespace()
                                .map(|d| d.parse::<usize>().ok().filter(|&d| d >= 1).map(|d| d - 1))
                                .collect::<Option<Vec<usize>>>()
                                .ok_or_else(|| {
                                    invalid(format!(
                                        "ModelStructure/Outputs/Unknown index=\"{i}\": dependencies=\"{list}\" is not a \
                                         list of variable indices from 1"
                                    ))
                                })?,
                        ),
                    };
                    output_deps.push(deps);
                }
                _ => {}
            }
            if !empty {
                stack.push(name);
                if stack.len() > MAX_DEPTH {
                    return Err(invalid(format!(
                        "elements nested deeper than {MAX_DEPTH} levels (at byte {}); an FMI 2.0 model description \
                         needs 5, refused as hostile",
                        reader.buffer_position()
                    )));
                }
            }
        }
        let root = root.ok_or_else(|| invalid("no fmiModelDescription root element".into()))?;
        let fmi_version = root.get("fmiVersion").cloned().unwrap_or_default();
        if fmi_version != "2.0" {
            return Err(invalid(format!("fmiVersion is {fmi_version:?}; only FMI 2.0 is supported")));
        }
        let co_simulation =
            cs.ok_or_else(|| invalid("the FMU does not support Co-Simulation (no CoSimulation element)".into()))?;
        for &i in output_indices.iter().chain(output_deps.iter().flatten().flatten()) {
            if i >= variables.len() {
                return Err(invalid(format!(
                    "ModelStructure output index or dependency {} is past the {} variables",
                    i + 1,
                    variables.len()
                )));
            }
        }
        check_annotations(&variables).map_err(invalid)?;
        Ok(Self {
            fmi_version,
            model_name: root.get("modelName").cloned().unwrap_or_default(),
            guid: root.get("guid").cloned().ok_or_else(|| invalid("no guid attribute".into()))?,
            description: root.get("description").cloned(),
            generation_tool: root.get("generationTool").cloned(),
            co_simulation,
            units,
            types,
            default_experiment,
            variables,
            outputs: output_indices,
            output_dependencies: output_deps,
        })
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Variables with causality output, in model-description order.
    pub fn output_variables(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables.iter().filter(|v| v.causality == Causality::Output)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m_id" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Length"><Real unit="m"/></SimpleType></TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="output"><Real declaredType="Length"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"><Real start="1.5"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="input"><Integer start="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_types_and_flags() {
        let md = ModelDescription::parse(XML, Path::new("t.xml")).unwrap();
        assert_eq!(md.co_simulation.model_identifier, "m_id");
        assert!(md.co_simulation.can_handle_variable_communication_step_size);
        assert_eq!(md.variables.len(), 3);
        assert_eq!(md.variable("x").unwrap().unit.as_deref(), Some("m"));
        assert_eq!(md.variable("k").unwrap().start.as_deref(), Some("1.5"));
        assert_eq!(md.variable("n").unwrap().var_type, VarType::Integer);
        assert_eq!(md.variable("n").unwrap().variability, Variability::Discrete);
        assert_eq!(md.outputs, vec![0]);
        assert_eq!(md.default_experiment.step_size, Some(0.1));
    }

    #[test]
    fn rejects_non_cs_and_bad_xml() {
        let e = ModelDescription::parse(
            &XML.replace(
                "<CoSimulation modelIdentifier=\"m_id\" canHandleVariableCommunicationStepSize=\"true\"/>",
                "",
            ),
            Path::new("t"),
        )
        .unwrap_err();
        assert!(e.to_string().contains("Co-Simulation"), "{e}");
        let e = ModelDescription::parse("<fmiModelDescription fmiVersion=\"2.0\"><a></b>", Path::new("t")).unwrap_err();
        assert!(matches!(e, DescriptionError::Xml { .. }), "{e}");
    }
    /// The runner's annotations (docs/fmu/README.md, "Undefined outputs and failed missions"):
    /// read from a variable's `fmu-runner` Tool only, after its type element, and checked.
    #[test]
    fn reads_and_checks_the_runners_annotations() {
        let annotate = |x: &str, n: &str| {
            XML.replace(
                r#"<Real declaredType="Length"/></ScalarVariable>"#,
                &format!(r#"<Real declaredType="Length"/><Annotations>{x}</Annotations></ScalarVariable>"#),
            )
            .replace(
                r#"<Integer start="2"/></ScalarVariable>"#,
                &format!(r#"<Integer start="2"/></ScalarVariable>{n}"#),
            )
        };
        let flag = r#"<ScalarVariable name="bad" valueReference="4" causality="output"><Boolean/><Annotations><Tool name="fmu-runner"><FailsCase/></Tool></Annotations></ScalarVariable>"#;
        let ok = annotate(
            r#"<Tool name="other"><DefinedWhen variable="nope"/></Tool><Tool name="fmu-runner"><DefinedWhen variable="n"/></Tool>"#,
            flag,
        );
        let md = ModelDescription::parse(&ok, Path::new("t")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            md.variable("x").unwrap().defined_when.as_deref(),
            Some("n"),
            "another tool's annotation is ignored"
        );
        assert!(md.variable("bad").unwrap().fails_case && !md.variable("x").unwrap().fails_case);
        assert_eq!(md.variable("k").unwrap().defined_when, None);

        let err = |xml: String| ModelDescription::parse(&xml, Path::new("t")).unwrap_err().to_string();
        let e = err(annotate(r#"<Tool name="fmu-runner"><DefinedWhen variable="nope"/></Tool>"#, ""));
        assert!(e.contains(r#"variable "x": <DefinedWhen variable="nope"/> names no variable"#), "{e}");
        let e = err(annotate(r#"<Tool name="fmu-runner"><DefinedWhen variable="k"/></Tool>"#, ""));
        assert!(e.contains("names a Real variable; allowed: Integer, Enumeration or Boolean"), "{e}");
        let e = err(annotate(r#"<Tool name="fmu-runner"><FailsCase/></Tool>"#, ""));
        assert!(
            e.contains(r#"variable "x": <FailsCase/> is allowed on a Boolean output only, not on a Real output"#),
            "{e}"
        );
        let e = err(annotate(r#"<Tool name="fmu-runner"><DefinedWhen/></Tool>"#, ""));
        assert!(e.contains("DefinedWhen has no variable attribute"), "{e}");
        let e = err(annotate(r#"<Tool name="fmu-runner"><Mystery/></Tool>"#, ""));
        assert!(e.contains("the fmu-runner annotation <Mystery> is unknown; allowed: DefinedWhen, FailsCase"), "{e}");
    }
}
