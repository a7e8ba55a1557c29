//! Causality, variability and initial (FMI 2.0 §2.2.7), the state machine of a Co-Simulation
//! slave (§4.2.4) and the rule joining them: may `fmi2SetXXX` write a variable in a state.

use std::fmt;
use std::str::FromStr;

macro_rules! fmi_enum {
    ($(#[$doc:meta])* $name:ident { $($variant:ident = $text:literal),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $name { $($variant),* }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$variant),*];
            /// The attribute value as modelDescription.xml spells it.
            pub fn as_str(self) -> &'static str {
                match self { $($name::$variant => $text),* }
            }
        }
        impl FromStr for $name {
            type Err = UnknownAttribute;
            fn from_str(s: &str) -> Result<Self, UnknownAttribute> {
                $name::ALL.iter().copied().find(|v| v.as_str() == s).ok_or_else(|| UnknownAttribute {
                    attribute: stringify!($name),
                    value: s.to_string(),
                    allowed: $name::ALL.iter().map(|v| v.as_str()).collect::<Vec<_>>().join(", "),
                })
            }
        }
        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result { f.write_str(self.as_str()) }
        }
    };
}

fmi_enum!(
    /// `causality`.
    Causality {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
);
fmi_enum!(
    /// `variability`.
    Variability { Constant = "constant", Fixed = "fixed", Tunable = "tunable", Discrete = "discrete", Continuous = "continuous" }
);
fmi_enum!(
    /// `initial`.
    Initial { Exact = "exact", Approx = "approx", Calculated = "calculated" }
);
fmi_enum!(
    /// The states of a Co-Simulation slave (FMI 2.0 §4.2.4), plus the error and fatal states
    /// every function can lead to.
    MachineState {
        Instantiated = "instantiated",
        InitializationMode = "initializationMode",
        StepComplete = "stepComplete",
        StepFailed = "stepFailed",
        StepCanceled = "stepCanceled",
        Terminated = "terminated",
        Error = "error",
        Fatal = "fatal",
    }
);

impl MachineState {
    /// A stable one-byte code (the position in [`MachineState::ALL`]), for serialised states.
    pub fn code(self) -> u8 {
        self as u8
    }
    pub fn from_code(c: u8) -> Option<MachineState> {
        MachineState::ALL.get(c as usize).copied()
    }
}

/// The states in which each FMI 2.0 Co-Simulation function may be called (the state table of
/// FMI 2.0 §4.2.4; `fmi2SetXXX` further depends on the variable, see [`SetAttributes`]).
pub mod allowed {
    use super::MachineState::{self, *};
    pub const SET_DEBUG_LOGGING: &[MachineState] =
        &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const SETUP_EXPERIMENT: &[MachineState] = &[Instantiated];
    pub const ENTER_INIT: &[MachineState] = &[Instantiated];
    pub const EXIT_INIT: &[MachineState] = &[InitializationMode];
    pub const TERMINATE: &[MachineState] = &[StepComplete, StepFailed, StepCanceled];
    pub const RESET: &[MachineState] =
        &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const GET: &[MachineState] = &[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const SET: &[MachineState] = &[Instantiated, InitializationMode, StepComplete];
    pub const FMU_STATE: &[MachineState] =
        &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const DIRECTIONAL: &[MachineState] =
        &[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const SET_INPUT_DERIVATIVES: &[MachineState] = &[Instantiated, InitializationMode, StepComplete];
    pub const GET_OUTPUT_DERIVATIVES: &[MachineState] = &[StepComplete, StepFailed, StepCanceled, Terminated, Error];
    pub const DO_STEP: &[MachineState] = &[StepComplete];
    pub const CANCEL_STEP: &[MachineState] = &[];
    pub const STATUS: &[MachineState] = &[StepComplete, StepFailed, StepCanceled, Terminated];
    pub const FREE_INSTANCE: &[MachineState] =
        &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error, Fatal];

    /// Every function that takes an instance, with the states it may be called in.
    pub const FUNCTIONS: &[(&str, &[MachineState])] = &[
        ("fmi2SetDebugLogging", SET_DEBUG_LOGGING),
        ("fmi2FreeInstance", FREE_INSTANCE),
        ("fmi2SetupExperiment", SETUP_EXPERIMENT),
        ("fmi2EnterInitializationMode", ENTER_INIT),
        ("fmi2ExitInitializationMode", EXIT_INIT),
        ("fmi2Terminate", TERMINATE),
        ("fmi2Reset", RESET),
        ("fmi2GetReal", GET),
        ("fmi2GetInteger", GET),
        ("fmi2GetBoolean", GET),
        ("fmi2GetString", GET),
        ("fmi2SetReal", SET),
        ("fmi2SetInteger", SET),
        ("fmi2SetBoolean", SET),
        ("fmi2SetString", SET),
        ("fmi2GetFMUstate", FMU_STATE),
        ("fmi2SetFMUstate", FMU_STATE),
        ("fmi2FreeFMUstate", FMU_STATE),
        ("fmi2SerializedFMUstateSize", FMU_STATE),
        ("fmi2SerializeFMUstate", FMU_STATE),
        ("fmi2DeSerializeFMUstate", FMU_STATE),
        ("fmi2GetDirectionalDerivative", DIRECTIONAL),
        ("fmi2SetRealInputDerivatives", SET_INPUT_DERIVATIVES),
        ("fmi2GetRealOutputDerivatives", GET_OUTPUT_DERIVATIVES),
        ("fmi2DoStep", DO_STEP),
        ("fmi2CancelStep", CANCEL_STEP),
        ("fmi2GetStatus", STATUS),
        ("fmi2GetRealStatus", STATUS),
        ("fmi2GetIntegerStatus", STATUS),
        ("fmi2GetBooleanStatus", STATUS),
        ("fmi2GetStringStatus", STATUS),
    ];

    /// The states `function` may be called in; `None` for a name that is not an instance function.
    pub fn states_of(function: &str) -> Option<&'static [MachineState]> {
        FUNCTIONS.iter().find(|(f, _)| *f == function).map(|(_, s)| *s)
    }

    /// The table as Markdown: one row per function, one column per state.
    pub fn markdown() -> String {
        let mut s = String::from("| function |");
        for st in MachineState::ALL {
            s += &format!(" {st} |");
        }
        s += "\n|---|";
        s += &"---|".repeat(MachineState::ALL.len());
        s += "\n";
        for (f, states) in FUNCTIONS {
            s += &format!("| `{f}` |");
            for st in MachineState::ALL {
                s += if states.contains(st) { " ✓ |" } else { " — |" };
            }
            s += "\n";
        }
        s
    }
}

/// An attribute value the standard does not define.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownAttribute {
    pub attribute: &'static str,
    pub value: String,
    pub allowed: String,
}

impl fmt::Display for UnknownAttribute {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {:?} is not one of {}", self.attribute.to_lowercase(), self.value, self.allowed)
    }
}
impl std::error::Error for UnknownAttribute {}

/// The `initial` a variable has when modelDescription.xml gives none (FMI 2.0 §2.2.7, the table
/// of default values): exact for parameters and constants, calculated for calculated parameters
/// and for discrete or continuous outputs and locals; inputs and the independent variable have no
/// `initial` at all (`None`).
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    match (causality, variability) {
        (C::Input | C::Independent, _) => None,
        (_, Variability::Constant) | (C::Parameter, _) => Some(Initial::Exact),
        (C::CalculatedParameter, _) => Some(Initial::Calculated),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
    }
}

/// The attributes that decide when a variable may be set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SetAttributes {
    pub causality: Causality,
    pub variability: Variability,
    /// As written in the XML; `None` means the default of [`default_initial`].
    pub initial: Option<Initial>,
}

impl SetAttributes {
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial.or_else(|| default_initial(self.causality, self.variability))
    }

    /// May `fmi2SetXXX` write this variable in `state`? The Co-Simulation state table of
    /// FMI 2.0 §4.2.4:
    /// - instantiated: not constant, and initial exact or approx, or an input;
    /// - initializationMode: not constant, and initial exact, or an input;
    /// - stepComplete: a tunable parameter or an input;
    /// - no other state.
    pub fn settable_in(&self, state: MachineState) -> bool {
        let input = self.causality == Causality::Input;
        let initial = self.effective_initial();
        if self.variability == Variability::Constant {
            return false;
        }
        match state {
            MachineState::Instantiated => input || matches!(initial, Some(Initial::Exact | Initial::Approx)),
            MachineState::InitializationMode => input || initial == Some(Initial::Exact),
            MachineState::StepComplete => {
                input || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    /// The states in which the variable may be set, for error messages.
    pub fn settable_states(&self) -> Vec<MachineState> {
        MachineState::ALL.iter().copied().filter(|s| self.settable_in(*s)).collect()
    }

    /// Why the variable may not be set in `state` (for a message that names the variable and
    /// the function), or `None` when it may.
    pub fn refusal(&self, state: MachineState) -> Option<String> {
        if self.settable_in(state) {
            return None;
        }
        let states = self.settable_states();
        let initial = self.effective_initial().map_or("none".to_string(), |i| i.as_str().to_string());
        Some(format!(
            "it has causality {}, variability {} and initial {initial}, so it cannot be set in state {state}; {}",
            self.causality,
            self.variability,
            if states.is_empty() {
                "it cannot be set in any state".to_string()
            } else {
                format!("it can be set in: {}", states.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", "))
            }
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Causality as C;
    use MachineState as M;
    use Variability as V;

    fn a(causality: C, variability: V, initial: Option<Initial>) -> SetAttributes {
        SetAttributes { causality, variability, initial }
    }

    // Rows of the FMI 2.0 §4.2.4 Co-Simulation call table, written out from the standard.
    #[test]
    fn the_call_table_has_the_standards_rows() {
        assert_eq!(allowed::states_of("fmi2DoStep"), Some(&[M::StepComplete][..]));
        assert_eq!(allowed::states_of("fmi2SetupExperiment"), Some(&[M::Instantiated][..]));
        assert_eq!(allowed::states_of("fmi2ExitInitializationMode"), Some(&[M::InitializationMode][..]));
        assert_eq!(allowed::states_of("fmi2Terminate"), Some(&[M::StepComplete, M::StepFailed, M::StepCanceled][..]));
        let get = allowed::states_of("fmi2GetReal").unwrap();
        assert!(!get.contains(&M::Instantiated) && get.contains(&M::Error) && !get.contains(&M::Fatal));
        assert!(!allowed::states_of("fmi2Reset").unwrap().contains(&M::Fatal));
        assert_eq!(allowed::states_of("fmi2FreeInstance").unwrap().len(), M::ALL.len());
        assert_eq!(allowed::states_of("fmi2Instantiate"), None);
        assert_eq!(allowed::FUNCTIONS.len(), 31, "every fmi2 function that takes an instance");
    }

    #[test]
    fn machine_state_codes_round_trip_and_differ() {
        let codes: Vec<u8> = M::ALL.iter().map(|s| s.code()).collect();
        assert_eq!(codes, (0..M::ALL.len() as u8).collect::<Vec<_>>());
        for s in M::ALL {
            assert_eq!(M::from_code(s.code()), Some(*s));
        }
        assert_eq!(M::from_code(M::ALL.len() as u8), None);
    }

    #[test]
    fn the_call_table_in_markdown() {
        let md = allowed::markdown();
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines.len(), 2 + allowed::FUNCTIONS.len());
        assert!(
            lines[0].starts_with("| function | instantiated | initializationMode | stepComplete |"),
            "{}",
            lines[0]
        );
        assert!(md.contains("| `fmi2DoStep` | — | — | ✓ | — | — | — | — | — |"), "{md}");
    }

    #[test]
    fn attributes_parse_as_the_xml_spells_them() {
        for c in C::ALL {
            assert_eq!(c.as_str().parse::<C>(), Ok(*c));
        }
        assert_eq!("calculatedParameter".parse::<C>(), Ok(C::CalculatedParameter));
        let e = "Parameter".parse::<C>().unwrap_err();
        assert!(e.to_string().contains("\"Parameter\" is not one of parameter, calculatedParameter"), "{e}");
        assert_eq!("tunable".parse::<V>(), Ok(V::Tunable));
        assert_eq!("approx".parse::<Initial>(), Ok(Initial::Approx));
    }

    // The rows of the FMI 2.0 §4.2.4 state table, checked one by one (not through the rule's
    // own structure).
    #[test]
    fn the_set_rule_is_the_standards_table() {
        let fixed_par = a(C::Parameter, V::Fixed, None);
        assert!(fixed_par.settable_in(M::Instantiated));
        assert!(fixed_par.settable_in(M::InitializationMode));
        assert!(!fixed_par.settable_in(M::StepComplete));
        let tunable_par = a(C::Parameter, V::Tunable, None);
        assert!(tunable_par.settable_in(M::StepComplete));
        let approx_par = a(C::Parameter, V::Fixed, Some(Initial::Approx));
        assert!(approx_par.settable_in(M::Instantiated));
        assert!(!approx_par.settable_in(M::InitializationMode), "approx: only before initialisation");
        let input = a(C::Input, V::Continuous, None);
        for s in [M::Instantiated, M::InitializationMode, M::StepComplete] {
            assert!(input.settable_in(s), "{s}");
        }
        for s in [M::StepFailed, M::StepCanceled, M::Terminated, M::Error, M::Fatal] {
            assert!(!input.settable_in(s), "{s}");
            assert!(!tunable_par.settable_in(s), "{s}");
        }
        let constant = a(C::Output, V::Constant, None);
        assert!(constant.settable_states().is_empty());
        let calculated = a(C::CalculatedParameter, V::Fixed, None);
        assert!(calculated.settable_states().is_empty());
        let output = a(C::Output, V::Continuous, None);
        assert!(output.settable_states().is_empty());
        let output_with_start = a(C::Output, V::Continuous, Some(Initial::Exact));
        assert_eq!(output_with_start.settable_states(), vec![M::Instantiated, M::InitializationMode]);
        let m = fixed_par.refusal(M::StepComplete).unwrap();
        assert!(
            m.contains("cannot be set in state stepComplete; it can be set in: instantiated, initializationMode"),
            "{m}"
        );
    }
}
