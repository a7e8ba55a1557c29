//! Co-simulation systems: several FMU instances in one case, connected output to input, and the
//! master algorithm that steps them ([`master`]).
//!
//! A plan's model ([`Model`]) is one FMU or a system. A system is presented to the rest of the
//! runner as one model description, the *composite*: every variable of every instance under
//! the name `<instance>.<variable>`, with a value reference of its own (its index in the
//! composite). Scenario validation, recording, metrics, events and inputs therefore work on a
//! system exactly as on one FMU; only the master knows that a value reference stands for an
//! instance and one of its variables.
//!
//! The wiring ([`Wiring`]) is checked when the scenario is read ([`assemble`]): every name
//! against the instances' model descriptions, a connection from an output to an input of the
//! same type and unit, one source per input, and no algebraic loop among direct-feedthrough
//! connections ([`graph`]).
pub mod graph;
pub mod master;
pub mod ssp;

use std::sync::Arc;

use crate::fmu::{Causality, Fmu, FmuLibrary, LoadError, ModelDescription, ScalarVariable, VarType};

/// How the master steps the instances at each communication point.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Every instance steps from the values exchanged after the previous communication point;
    /// the outputs are exchanged when all have stepped (a connection delays by one step).
    #[default]
    Jacobi,
    /// The instances step one after the other in the dependency order ([`Wiring::order`]); each
    /// one's outputs reach the instances after it before they step.
    GaussSeidel,
}

impl Algorithm {
    /// The name a scenario gives it.
    pub fn as_str(self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel => "gauss-seidel",
        }
    }
}

/// What the master does with an algebraic loop among direct-feedthrough connections.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Loops {
    /// The scenario is refused, naming the loop's variables.
    #[default]
    Error,
    /// The loop is broken at one connection, which then carries the value of the previous
    /// exchange (at initialisation: the destination's start value); a warning names it.
    Break,
}

/// One end of a connection.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Port {
    /// Index of the instance in [`Wiring::instances`].
    pub instance: usize,
    /// The instance's own value reference of the variable.
    pub value_reference: u32,
    /// Index of the variable in its instance's model description.
    pub variable: usize,
    /// `<instance>.<variable>`.
    pub name: String,
}

/// An output of one instance driving an input of another (or of the same one).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Connection {
    pub from: Port,
    pub to: Port,
    pub var_type: VarType,
}

impl Connection {
    /// `a.y -> b.u`.
    pub fn label(&self) -> String {
        format!("{} -> {}", self.from.name, self.to.name)
    }
}

/// An instance of the system, without its FMU.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InstanceSpec {
    pub name: String,
    /// The instance steps at every `step_multiple`-th communication point, over that many
    /// communication steps (libcosim's decimation factor).
    pub step_multiple: u64,
}

/// Everything of a system but its FMUs: what a case worker receives to rebuild it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Wiring {
    pub algorithm: Algorithm,
    /// Jacobi only: the instances due at a communication point step on parallel threads.
    pub parallel: bool,
    pub instances: Vec<InstanceSpec>,
    pub connections: Vec<Connection>,
    /// The instances in dependency order: sources before the instances they feed, a cycle
    /// (through an output without direct feedthrough) entered at its first-declared instance.
    /// Gauss-Seidel steps in this order.
    pub order: Vec<usize>,
    /// The connections in the order initialisation propagates them: a connection whose source
    /// output depends directly on an input comes after the connection that sets that input.
    pub propagation: Vec<usize>,
    /// Loops broken under [`Loops::Break`], one line each.
    pub warnings: Vec<String>,
}

/// An instance of a system with its FMU.
pub struct Member {
    pub name: String,
    pub fmu: Fmu,
}

/// What a plan runs: one FMU, or a system of instances.
pub struct Model {
    /// One member (named after nothing) for a single FMU; the instances of a system.
    pub members: Vec<Member>,
    /// `None` for a single FMU.
    pub wiring: Option<Wiring>,
    /// The system's composite description (`None` for a single FMU, whose own is used).
    composite: Option<Composite>,
}

/// The composite description and, for each of its value references, the instance and the
/// instance's own value reference.
pub struct Composite {
    pub description: ModelDescription,
    pub targets: Vec<(usize, u32)>,
}

/// The FMUs' binaries, loaded: one per member.
pub struct Loaded {
    pub libraries: Vec<Arc<FmuLibrary>>,
}

impl Model {
    pub fn single(fmu: Fmu) -> Self {
        Model { members: vec![Member { name: String::new(), fmu }], wiring: None, composite: None }
    }

    /// A system of `members` wired by `wiring` (checked by [`assemble`]).
    pub fn system(members: Vec<Member>, wiring: Wiring) -> Self {
        let composite = Some(composite(&members));
        Model { members, wiring: Some(wiring), composite }
    }

    /// The model description scenarios are checked against: the FMU's own, or the composite.
    pub fn description(&self) -> &ModelDescription {
        match &self.composite {
            Some(c) => &c.description,
            None => &self.members[0].fmu.description,
        }
    }

    pub fn composite(&self) -> Option<&Composite> {
        self.composite.as_ref()
    }

    /// The single FMU of a plan that is not a system.
    pub fn single_fmu(&self) -> Option<&Fmu> {
        if self.wiring.is_none() {
            Some(&self.members[0].fmu)
        } else {
            None
        }
    }

    /// dlopens every member's binary.
    pub fn load(&self) -> Result<Loaded, LoadError> {
        let libraries = self.members.iter().map(|m| m.fmu.load()).collect::<Result<_, _>>()?;
        Ok(Loaded { libraries })
    }

    /// The connection driving composite variable `var`, if one does.
    pub fn driven_by(&self, var: usize) -> Option<&Connection> {
        let (c, w) = (self.composite.as_ref()?, self.wiring.as_ref()?);
        let (instance, vr) = c.targets[var];
        let ty = exchanged_type(c.description.variables[var].var_type);
        w.connections.iter().find(|k| k.to.instance == instance && k.to.value_reference == vr && k.var_type == ty)
    }
}

/// The composite model description of `members` (see the module's documentation).
fn composite(members: &[Member]) -> Composite {
    let first = &members[0].fmu.description;
    let mut variables = Vec::new();
    let mut targets = Vec::new();
    let mut outputs = Vec::new();
    let mut output_dependencies = Vec::new();
    let mut units: Vec<String> = Vec::new();
    for (i, m) in members.iter().enumerate() {
        let md = &m.fmu.description;
        let base = variables.len();
        for v in &md.variables {
            targets.push((i, v.value_reference));
            variables.push(ScalarVariable {
                name: format!("{}.{}", m.name, v.name),
                value_reference: variables.len() as u32,
                defined_when: v.defined_when.as_ref().map(|d| format!("{}.{d}", m.name)),
                ..v.clone()
            });
        }
        outputs.extend(md.outputs.iter().map(|o| base + o));
        output_dependencies
            .extend(md.output_dependencies.iter().map(|d| d.as_ref().map(|d| d.iter().map(|x| base + x).collect())));
        for u in &md.units {
            if !units.contains(u) {
                units.push(u.clone());
            }
        }
    }
    let guids: Vec<&str> = members.iter().map(|m| m.fmu.description.guid.as_str()).collect();
    let mut co_simulation = first.co_simulation.clone();
    co_simulation.model_identifier = "system".into();
    co_simulation.can_handle_variable_communication_step_size =
        members.iter().all(|m| m.fmu.description.co_simulation.can_handle_variable_communication_step_size);
    let description = ModelDescription {
        fmi_version: "2.0".into(),
        model_name: format!("system of {}", members.iter().map(|m| m.name.as_str()).collect::<Vec<_>>().join(", ")),
        guid: guids.join("+"),
        description: None,
        generation_tool: None,
        co_simulation,
        units,
        types: Default::default(),
        default_experiment: first.default_experiment.clone(),
        variables,
        outputs,
        output_dependencies,
    };
    Composite { description, targets }
}

/// A connection as written: two `<instance>.<variable>` names (with their YAML places, kept by
/// the caller for its messages).
pub struct ConnectionText<'a> {
    pub from: &'a str,
    pub to: &'a str,
}

/// A problem with the wiring: its message and the connection (index into the written list)
/// or instance it concerns, for the caller to locate.
#[derive(Debug, Clone, PartialEq)]
pub struct WiringIssue {
    pub connection: Option<usize>,
    /// 0: the `from` end, 1: the `to` end (for an unknown name).
    pub end: u8,
    pub message: String,
}

/// Checks the written connections against the members' descriptions and orders the system.
pub fn assemble(
    members: &[Member],
    step_multiples: &[u64],
    written: &[ConnectionText],
    algorithm: Algorithm,
    parallel: bool,
    loops: Loops,
) -> Result<Wiring, Vec<WiringIssue>> {
    let mut issues = Vec::new();
    let mut connections: Vec<Connection> = Vec::new();
    let mut at: Vec<usize> = Vec::new(); // written index of each connection
    for (k, c) in written.iter().enumerate() {
        let from = resolve(members, c.from);
        let to = resolve(members, c.to);
        let (from, to) = match (from, to) {
            (Ok(f), Ok(t)) => (f, t),
            (f, t) => {
                for (end, r) in [(0u8, f.err()), (1u8, t.err())] {
                    if let Some(message) = r {
                        issues.push(WiringIssue { connection: Some(k), end, message });
                    }
                }
                continue;
            }
        };
        let (fv, tv) = (var(members, &from), var(members, &to));
        let label = format!("{} -> {}", from.name, to.name);
        let mut bad = |m: String| issues.push(WiringIssue { connection: Some(k), end: 0, message: m });
        if fv.causality != Causality::Output {
            bad(format!(
                "connection {label}: the source '{}' has causality {}; a connection starts at an output",
                from.name,
                fv.causality.as_str()
            ));
            continue;
        }
        if tv.causality != Causality::Input {
            bad(format!(
                "connection {label}: the destination '{}' has causality {}; a connection ends at an input",
                to.name,
                tv.causality.as_str()
            ));
            continue;
        }
        let base = exchanged_type;
        if base(fv.var_type) != base(tv.var_type) || fv.var_type == VarType::String {
            bad(format!(
                "connection {label}: types differ or are not exchanged: '{}' is {}, '{}' is {}; a connection joins two Real, two Integer or two Boolean variables",
                from.name,
                fv.var_type.as_str(),
                to.name,
                tv.var_type.as_str()
            ));
            continue;
        }
        if fv.var_type == VarType::Real && fv.unit != tv.unit {
            let u = |u: &Option<String>| u.as_ref().map_or("no unit".to_string(), |u| format!("unit '{u}'"));
            bad(format!(
                "connection {label}: units differ: '{}' has {}, '{}' has {}; the runner converts no units",
                from.name,
                u(&fv.unit),
                to.name,
                u(&tv.unit)
            ));
            continue;
        }
        if let Some(j) = connections.iter().position(|o| o.to == to) {
            bad(format!(
                "input '{}' has two sources: '{}' (connection {}) and '{}' (connection {}); an input takes one",
                to.name,
                connections[j].from.name,
                at[j] + 1,
                from.name,
                k + 1
            ));
            continue;
        }
        connections.push(Connection { from, to, var_type: base(fv.var_type) });
        at.push(k);
    }
    if !issues.is_empty() {
        return Err(issues);
    }
    let feedthrough = |c: &Connection, input: &Port| {
        graph::depends(&members[c.from.instance].fmu.description, c.from.variable, input.variable)
    };
    let (propagation, loops_found) = graph::order(connections.len(), |a, b| {
        // Connection b's source depends directly on the input connection a sets.
        connections[a].to.instance == connections[b].from.instance && feedthrough(&connections[b], &connections[a].to)
    });
    let mut warnings = Vec::new();
    for cycle in &loops_found {
        let names: Vec<String> = cycle.iter().map(|&c| connections[c].label()).collect();
        let message = format!(
            "algebraic loop among direct-feedthrough connections: {} (each source output depends directly on the \
             input the connection before it sets)",
            names.join(", ")
        );
        match loops {
            Loops::Error => issues.push(WiringIssue {
                connection: Some(at[cycle[0]]),
                end: 0,
                message: format!(
                    "{message}; a fixed-step master does not iterate it: put an instance without direct \
                     feedthrough in the loop, or set `system.loops: break` to delay connection {} by one exchange",
                    names[names.len() - 1]
                ),
            }),
            Loops::Break => warnings.push(format!(
                "{message}: broken at {}, which carries the value of the previous exchange",
                names[names.len() - 1]
            )),
        }
    }
    if !issues.is_empty() {
        return Err(issues);
    }
    let order = graph::instance_order(members.len(), &connections);
    let instances = members
        .iter()
        .zip(step_multiples)
        .map(|(m, &step_multiple)| InstanceSpec { name: m.name.clone(), step_multiple })
        .collect();
    Ok(Wiring { algorithm, parallel, instances, connections, order, propagation, warnings })
}

/// The type a value is exchanged as: an Enumeration as the Integer it is (its value references
/// are Integer ones).
fn exchanged_type(t: VarType) -> VarType {
    if t == VarType::Enumeration {
        VarType::Integer
    } else {
        t
    }
}

fn var<'m>(members: &'m [Member], p: &Port) -> &'m ScalarVariable {
    &members[p.instance].fmu.description.variables[p.variable]
}

/// `<instance>.<variable>` to a port, or a message with the nearest names.
fn resolve(members: &[Member], name: &str) -> Result<Port, String> {
    let Some((inst, rest)) = name.split_once('.') else {
        return Err(format!("'{name}' is not <instance>.<variable>"));
    };
    let Some(i) = members.iter().position(|m| m.name == inst) else {
        let near = crate::scenario::validate::nearest(inst, members.iter().map(|m| m.name.as_str()));
        return Err(format!(
            "unknown instance '{inst}' in '{name}'; the instances are {}{}",
            names(members),
            hint(&near)
        ));
    };
    let md = &members[i].fmu.description;
    match md.variables.iter().position(|v| v.name == rest) {
        Some(v) => {
            Ok(Port { instance: i, value_reference: md.variables[v].value_reference, variable: v, name: name.into() })
        }
        None => {
            let near = crate::scenario::validate::nearest(rest, md.variables.iter().map(|v| v.name.as_str()));
            Err(format!("instance '{inst}' (FMU '{}') has no variable '{rest}'{}", md.model_name, hint(&near)))
        }
    }
}

fn names(members: &[Member]) -> String {
    members.iter().map(|m| format!("'{}'", m.name)).collect::<Vec<_>>().join(", ")
}

fn hint(near: &[&str]) -> String {
    if near.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", near.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", "))
    }
}
