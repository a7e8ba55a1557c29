//! The glider as an FMI 2.0 Co-Simulation slave (model identifier `Glider`).
//!
//! [`GliderSlave`] holds the configuration and inputs the host sets (through the variable table
//! of [`crate::variables`]), the plant built from them at initialisation, and the outputs of the
//! last communication point. The generic machinery (C ABI, call-state machine, checks, logging,
//! FMU state) is the `fmi2-export` crate; the `glider` crate's `fmi2_export!` emits the `fmi2*`
//! symbols for it (this crate has none, so that other FMUs can link the plant).

use crate::model::{Config, Glider, Inputs, Outputs, SimError};
use fmi2_export::{BaseType, Fmi2Slave, InstantiateContext, Model, ModelCell, StepError, StepOutcome};

/// One FMU instance's model-side state. `Clone` = fmi2GetFMUstate.
#[derive(Clone)]
pub struct GliderSlave {
    pub config: Config,
    pub inputs: Inputs,
    pub glider: Option<Glider>,
    pub out: Outputs,
    /// FMI start time; the plant's own clock starts at 0.
    pub start_time_s: f64,
    /// The parameters the host set explicitly (by value reference): a change of `vehicle.preset`
    /// re-derives every other parameter and keeps these.
    pub explicit: HostSet,
    /// The configuration `glider` was built from in initialization mode (a host that reads
    /// outputs there, as a co-simulation master propagating its connections does, has it built
    /// before fmi2ExitInitializationMode): the same configuration at the exit keeps that plant,
    /// whose construction (the pitch-loop design) is most of an initialisation.
    pub built_from: Option<Config>,
}

/// A set of value references per base type (a bitset over the table's references).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HostSet {
    bits: [[u64; HOST_SET_WORDS]; HOST_SET_TYPES],
}

impl Default for HostSet {
    fn default() -> Self {
        HostSet { bits: [[0; HOST_SET_WORDS]; HOST_SET_TYPES] }
    }
}

/// The base types of a [`HostSet`] (Real, Integer, Boolean, String).
pub const HOST_SET_TYPES: usize = 4;

/// Words of a [`HostSet`]: value references below `64 * HOST_SET_WORDS`.
pub const HOST_SET_WORDS: usize = 64;

impl HostSet {
    fn slot(t: BaseType) -> usize {
        match t {
            BaseType::Real => 0,
            BaseType::Integer => 1,
            BaseType::Boolean => 2,
            BaseType::String => 3,
        }
    }
    pub fn insert(&mut self, t: BaseType, vr: u32) {
        let (w, b) = ((vr / 64) as usize, vr % 64);
        if let Some(word) = self.bits[Self::slot(t)].get_mut(w) {
            *word |= 1 << b;
        }
    }
    pub fn contains(&self, t: BaseType, vr: u32) -> bool {
        let (w, b) = ((vr / 64) as usize, vr % 64);
        self.bits[Self::slot(t)].get(w).is_some_and(|word| word & (1 << b) != 0)
    }
    fn to_bytes(self) -> Vec<u8> {
        self.bits.iter().flatten().flat_map(|w| w.to_le_bytes()).collect()
    }
    fn from_bytes(b: &[u8]) -> Option<HostSet> {
        if b.len() != HOST_SET_BYTES {
            return None;
        }
        let mut s = HostSet::default();
        for (i, c) in b.chunks(8).enumerate() {
            s.bits[i / HOST_SET_WORDS][i % HOST_SET_WORDS] = u64::from_le_bytes(c.try_into().ok()?);
        }
        Some(s)
    }
}

impl GliderSlave {
    pub fn new() -> GliderSlave {
        GliderSlave {
            config: Config::default(),
            inputs: Inputs::default(),
            glider: None,
            out: Outputs::default(),
            start_time_s: 0.0,
            explicit: HostSet::default(),
            built_from: None,
        }
    }

    /// Builds the plant from the configuration, unless it was built from the same one already.
    fn build(&mut self, start_time_s: f64) -> Result<(), String> {
        if self.glider.is_none() || self.built_from.as_ref() != Some(&self.config) {
            let g = Glider::new(&self.config).map_err(|e| e.to_string())?;
            self.out = g.outputs();
            self.glider = Some(g);
            self.built_from = Some(self.config.clone());
        }
        self.start_time_s = start_time_s;
        Ok(())
    }
}

impl Default for GliderSlave {
    fn default() -> Self {
        GliderSlave::new()
    }
}

/// Version byte of the slave's part of the serialised state (the explicit-parameter set and
/// the plant's bytes follow); 3 since the set has a word per String reference.
const SLAVE_STATE_VERSION: u8 = 3;
/// The bytes of a serialised [`HostSet`].
pub const HOST_SET_BYTES: usize = HOST_SET_TYPES * HOST_SET_WORDS * 8;

impl Fmi2Slave for GliderSlave {
    fn model_cell() -> &'static ModelCell<GliderSlave> {
        static MODEL: ModelCell<GliderSlave> = ModelCell::new();
        &MODEL
    }

    fn build_model() -> Model<GliderSlave> {
        Model::new(crate::variables::model_info(), crate::variables::variables(), &GliderSlave::new())
            .unwrap_or_else(|e| panic!("the glider variable table is inconsistent: {e}"))
    }

    fn instantiate(_ctx: &InstantiateContext) -> Result<GliderSlave, String> {
        Ok(GliderSlave::new())
    }

    fn refresh(&mut self, start_time_s: f64) -> Result<(), String> {
        self.build(start_time_s)
    }

    fn exit_initialization(&mut self, start_time_s: f64) -> Result<(), String> {
        self.build(start_time_s)
    }

    fn do_step(&mut self, _t_s: f64, h_s: f64) -> Result<StepOutcome, StepError> {
        let g = self.glider.as_mut().ok_or_else(|| StepError::Error("the plant was not initialised".into()))?;
        let was_stalled = self.out.stalled;
        // A failed plant step may have advanced some substeps: the state is not kept (fmi2Error).
        // Leaving the flight envelope is such a failure: FMI 2.0's fmi2Error, "the simulation
        // cannot be continued with this FMU instance", with the breach as the logged message.
        let start = self.start_time_s;
        let report = g.step(h_s, &self.inputs).map_err(|e| StepError::Error(on_fmi_clock(e, start).to_string()))?;
        self.out = g.outputs();
        let stall = (report.stalled && !was_stalled).then(|| {
            format!(
                "the glider stalled (no vertical progress) at depth {:.1} m, phase {}",
                self.out.depth_m, self.out.phase
            )
        });
        // The end of the mission wins over a stall seen in the same step (which it mentions).
        Ok(match (report.finished, stall) {
            (true, stall) => StepOutcome::Finished(format!(
                "mission complete after {} cycles{}",
                self.out.cycle_count,
                stall.map(|s| format!("; during this step {s}")).unwrap_or_default()
            )),
            (false, Some(stall)) => StepOutcome::Warning(stall),
            (false, None) => StepOutcome::Continue,
        })
    }

    /// The plant's longest step ([`Glider::max_step_s`]); before initialisation, the absolute one.
    fn max_step_s(&self) -> f64 {
        self.glider.as_ref().map_or(crate::model::MAX_STEP_S, Glider::max_step_s)
    }

    fn host_set(&mut self, t: BaseType, vr: u32) {
        self.explicit.insert(t, vr);
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = vec![SLAVE_STATE_VERSION];
        b.extend_from_slice(&self.start_time_s.to_le_bytes());
        b.extend_from_slice(&self.explicit.to_bytes());
        match &self.glider {
            None => b.push(0),
            Some(g) => {
                b.push(1);
                b.extend_from_slice(&g.save_state());
            }
        }
        b
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() < 10 + HOST_SET_BYTES {
            return Err(format!("slave state is {} bytes, at least {} expected", bytes.len(), 10 + HOST_SET_BYTES));
        }
        if bytes[0] != SLAVE_STATE_VERSION {
            return Err(format!("slave state version {} is not supported (expected {SLAVE_STATE_VERSION})", bytes[0]));
        }
        let start = f64::from_le_bytes(bytes[1..9].try_into().unwrap());
        let explicit =
            HostSet::from_bytes(&bytes[9..9 + HOST_SET_BYTES]).ok_or("the explicit-parameter set is malformed")?;
        let bytes = &bytes[HOST_SET_BYTES..];
        match bytes[9] {
            0 => {
                self.glider = None;
                self.start_time_s = start;
                self.explicit = explicit;
                Ok(())
            }
            1 => {
                // Parameters were restored first, so the plant is rebuilt from the same config.
                let mut g = Glider::new(&self.config).map_err(|e| e.to_string())?;
                g.restore_state(&bytes[10..]).map_err(|e| e.to_string())?;
                self.out = g.outputs();
                self.glider = Some(g);
                // A restored plant is no plant of initialization mode: an exit rebuilds it.
                self.built_from = None;
                self.start_time_s = start;
                self.explicit = explicit;
                Ok(())
            }
            f => Err(format!("slave state plant flag {f} is not 0 or 1")),
        }
    }
}

/// `e` with its time on the FMI clock (the plant's own clock starts at 0 at `start_time_s`), so a
/// message's `t` is the host's time, like the rest of the log.
fn on_fmi_clock(e: SimError, start_time_s: f64) -> SimError {
    match e {
        SimError::Envelope { quantity, value, limit, time_s, phase } => {
            SimError::Envelope { quantity, value, limit, time_s: start_time_s + time_s, phase }
        }
        SimError::NonFinite { time_s, phase, what } => {
            SimError::NonFinite { time_s: start_time_s + time_s, phase, what }
        }
        SimError::StepTooSmall { time_s, phase, h_s, min_step_s, tolerance } => {
            SimError::StepTooSmall { time_s: start_time_s + time_s, phase, h_s, min_step_s, tolerance }
        }
        SimError::TooManySolverSteps { time_s, end_s, phase, tolerance } => SimError::TooManySolverSteps {
            time_s: start_time_s + time_s,
            end_s: start_time_s + end_s,
            phase,
            tolerance,
        },
        other => other,
    }
}

/// `documentation/index.html` of the FMU: the variable list and the physics references.
pub fn documentation_html() -> String {
    crate::variables::documentation_html(GliderSlave::model())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plant built in initialization mode is kept at the exit when the configuration is the
    /// same, and rebuilt when a parameter changed in between.
    #[test]
    fn the_plant_built_in_initialization_mode_is_rebuilt_only_for_a_changed_configuration() {
        let mut s = GliderSlave::new();
        s.refresh(0.0).unwrap();
        assert_eq!(s.built_from.as_ref(), Some(&s.config));
        let depth0 = s.out.depth_m;
        s.config.init.start_depth_m = depth0 + 40.0;
        s.exit_initialization(0.0).unwrap();
        assert_eq!(s.out.depth_m, depth0 + 40.0, "the changed initial depth reached the plant");
        assert_eq!(s.built_from.as_ref(), Some(&s.config));
        // Unchanged: the same plant, not a new one (a stepped plant stays where it is).
        s.do_step(0.0, 100.0).unwrap();
        let t = s.out.time_s;
        s.build(0.0).unwrap();
        assert_eq!(s.out.time_s, t);
    }

    /// The plant refuses a step over its longest itself (for callers outside the FMI layer, which
    /// refuses it first), before any work: the state stays where it was.
    #[test]
    fn the_plant_refuses_a_step_over_its_longest_unchanged() {
        let mut g = Glider::new(&Config::default()).unwrap();
        assert_eq!(g.max_step_s(), crate::model::MAX_STEP_S);
        let before = *g.state();
        let e = g.step(1e308, &Inputs::default()).unwrap_err();
        assert!(matches!(e, SimError::StepTooLong { dt_s, max_s, .. } if dt_s == 1e308 && max_s == 1e6), "{e}");
        assert!(e.to_string().contains("step size dt = 1e308 s is longer than the longest step 1e6 s"), "{e}");
        assert_eq!((g.time_s(), *g.state()), (0.0, before));
        // RK4 at 1e-3 s: 1e7 substeps are 1e4 s
        let mut cfg = Config::default();
        cfg.solver.kind = crate::model::SolverKind::Rk4;
        cfg.solver.step_s = 1e-3;
        let g = Glider::new(&cfg).unwrap();
        assert!((g.max_step_s() - 1e4).abs() < 1e-9, "{}", g.max_step_s());
    }

    /// Leaving the flight envelope fails the step (fmi2Error) with the breach as its message;
    /// the outputs stay at the last communication point.
    #[test]
    fn leaving_the_envelope_fails_the_step_with_the_breach() {
        let mut s = GliderSlave::new();
        s.config.envelope.max_depth_m = Some(5.0);
        // on the FMI clock, which here starts at 10000 s
        s.exit_initialization(10_000.0).unwrap();
        let mut t = 10_000.0;
        let msg = loop {
            match s.do_step(t, 10.0) {
                Ok(_) => t += 10.0,
                Err(StepError::Error(msg)) => break msg,
                Err(e) => panic!("{e:?}"),
            }
        };
        assert!(
            msg.starts_with("flight envelope left at t = ") && msg.contains("exceeds envelope.max_depth = 5 m"),
            "{msg}"
        );
        let t_breach: f64 = msg["flight envelope left at t = ".len()..].split(' ').next().unwrap().parse().unwrap();
        assert!(t_breach > t && t_breach <= t + 10.0, "{msg} (step from {t})");
        assert_eq!(s.out.time_s + 10_000.0, t, "outputs of the last good communication point");
        assert!(s.out.depth_m <= 5.0);
    }

    /// A step that both detects a stall and ends the mission reports the end (fmi2Discard with
    /// fmi2Terminated), not only the stall warning: the host would otherwise step on past the end.
    #[test]
    fn a_step_that_stalls_and_finishes_reports_the_finish() {
        let mut s = GliderSlave::new();
        s.config.autopilot.max_cycles = 1;
        // Any climb is slower than 1 m/s: the stall flag is set during the climb, which still
        // reaches the surface.
        s.config.autopilot.stall_speed_m_s = 1.0;
        s.config.autopilot.stall_time_s = 60.0;
        s.exit_initialization(0.0).unwrap();
        let outcome = s.do_step(0.0, 40_000.0).unwrap();
        assert!(s.out.stalled, "the test needs a stall in the step");
        match outcome {
            StepOutcome::Finished(msg) => {
                assert!(msg.contains("mission complete") && msg.contains("stalled"), "{msg}")
            }
            other => panic!("expected the mission end, got {other:?}"),
        }
    }
}
