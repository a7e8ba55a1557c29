//! Checks of scenario names, types and causalities against the model description. Each problem
//! names the YAML line and column, the variable, what it is and what is allowed, and for an
//! unknown name the nearest valid names.
use serde_saphyr::Spanned;

use super::model::Value;
use crate::fmu::{ModelDescription, ScalarVariable, VarType};

/// A value converted to the variable's FMI type.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Typed {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One problem found in the scenario, at a place in the file.
#[derive(Debug, Clone)]
pub struct Issue {
    pub line: u64,
    pub column: u64,
    pub message: String,
}

impl std::fmt::Display for Issue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(f, "line {}, column {}: {}", self.line, self.column, self.message)
        } else {
            write!(f, "{}", self.message)
        }
    }
}

pub fn issue_at<T>(s: &Spanned<T>, message: String) -> Issue {
    Issue { line: s.referenced.line(), column: s.referenced.column(), message }
}

/// Up to three names closest to `name` (Levenshtein, then Jaro-Winkler for ties), for a typo.
pub fn nearest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<&'a str> {
    let mut scored: Vec<(usize, i64, &str)> =
        candidates.map(|c| (strsim::levenshtein(name, c), -(strsim::jaro_winkler(name, c) * 1e6) as i64, c)).collect();
    scored.sort();
    let limit = (name.len() / 2).max(3);
    scored.into_iter().filter(|s| s.0 <= limit).take(3).map(|s| s.2).collect()
}

/// Looks `name` up; an unknown name gets the nearest valid ones in the message.
pub fn lookup<'m>(
    md: &'m ModelDescription,
    name: &Spanned<String>,
    role: &str,
) -> Result<(usize, &'m ScalarVariable), Issue> {
    if let Some(i) = md.variables.iter().position(|v| v.name == name.value) {
        return Ok((i, &md.variables[i]));
    }
    let near = nearest(&name.value, md.variables.iter().map(|v| v.name.as_str()));
    let hint = if near.is_empty() {
        String::from("no similar name exists")
    } else {
        format!("did you mean {}?", near.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", "))
    };
    Err(issue_at(
        name,
        format!(
            "unknown variable '{}' in {role}: the FMU '{}' has no such variable; {hint}",
            name.value, md.model_name
        ),
    ))
}

/// Converts a YAML value to the variable's type, or says what is allowed.
pub fn typed(var: &ScalarVariable, v: &Value) -> Result<Typed, String> {
    let bad = || {
        let allowed = match var.var_type {
            VarType::Real => "a real or integer number",
            VarType::Integer | VarType::Enumeration => "an integer",
            VarType::Boolean => "true or false",
            VarType::String => "a string",
        };
        format!(
            "wrong type for '{}': {} ({v}) given, but the variable is {} and takes {allowed}",
            var.name,
            v.kind(),
            var.var_type.as_str()
        )
    };
    Ok(match (var.var_type, v) {
        (VarType::Real, Value::Real(r)) => Typed::Real(*r),
        (VarType::Real, Value::Int(i)) => Typed::Real(*i as f64),
        (VarType::Integer | VarType::Enumeration, Value::Int(i)) => Typed::Integer(
            i32::try_from(*i)
                .map_err(|_| format!("value {i} for '{}' is outside the 32-bit integer range", var.name))?,
        ),
        (VarType::Boolean, Value::Bool(b)) => Typed::Boolean(*b),
        (VarType::String, Value::Str(s)) => Typed::String(s.clone()),
        _ => return Err(bad()),
    })
}

/// May `var` be given a value before initialisation (parameters, matrix, named cases)? The
/// runner sets them in the instantiated state, after fmi2SetupExperiment.
pub fn check_settable_at_start(var: &ScalarVariable) -> Result<(), String> {
    settable(var, fmi2::MachineState::Instantiated, "be given a value before initialisation")
}

/// May `var` be set during the run (timed events, in the stepComplete state)?
pub fn check_settable_in_run(var: &ScalarVariable) -> Result<(), String> {
    settable(var, fmi2::MachineState::StepComplete, "be set by an event during the run")
}

fn settable(var: &ScalarVariable, state: fmi2::MachineState, what: &str) -> Result<(), String> {
    match var.set_attributes().refusal(state) {
        None => Ok(()),
        Some(why) => Err(format!("'{}' cannot {what}: {why}", var.name)),
    }
}

/// Is `value` inside what the model description declares for `var`: its `min` and `max`, and
/// for an Enumeration the values of its type's items?
pub fn check_range(var: &ScalarVariable, value: &Typed) -> Result<(), String> {
    let x = match value {
        Typed::Real(r) => *r,
        Typed::Integer(i) => *i as f64,
        Typed::Boolean(_) | Typed::String(_) => return Ok(()),
    };
    let shown = crate::sim::case::value_text(value);
    if !var.items.is_empty() && !var.items.iter().any(|(_, v)| *v as f64 == x) {
        let items: Vec<String> = var.items.iter().map(|(n, v)| format!("{v} ({n})")).collect();
        return Err(format!(
            "'{}' = {shown} is not a value of its enumeration type '{}'; allowed: {}",
            var.name,
            var.declared_type.as_deref().unwrap_or(""),
            items.join(", ")
        ));
    }
    // Written so that a NaN is outside any declared bound.
    let below = var.min.is_some_and(|m| !(x >= m));
    let above = var.max.is_some_and(|m| !(x <= m));
    if below || above {
        let bound = |b: Option<f64>| b.map_or_else(|| "none".to_string(), |b| format!("{b}"));
        return Err(format!(
            "'{}' = {shown} is outside its declared range: min {}, max {} (the model description's)",
            var.name,
            bound(var.min),
            bound(var.max)
        ));
    }
    Ok(())
}
