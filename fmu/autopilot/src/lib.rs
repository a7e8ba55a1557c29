//! The glider's autopilot as an FMI 2.0 Co-Simulation FMU (model identifier `Autopilot`), built
//! with the project's export layer, for systems where the controller is its own model
//! (docs/systems.md): the plant runs in guided mode (`autopilot.mode = 4`) and this FMU gives it
//! the commands of each phase.
//!
//! It is the plant's own autopilot ([`glider_plant::autopilot`]): the same phase logic (CGSM, HGSM
//! and the steady glide of docs/physics.md §8), resolved from the same vehicle model and mission
//! (the trim feed-forwards, the engine targets) by [`autopilot_of`], so that one piece of code
//! serves the built-in autopilot and this FMU. What differs is where it runs:
//! - **sampled:** the built-in autopilot acts inside the plant's integrator, at the located
//!   crossing of a depth or a buoyancy sign; this FMU reads the plant at each communication point
//!   and its commands act from the next one. Its inputs, set before `fmi2DoStep(t, h)`, are taken
//!   as the plant at `t` (the standard's meaning of an input); the phase logic runs on them and
//!   the outputs, the commands from `t + h` on, follow.
//! - **the pitch loop stays in the plant:** under a pitch command the FMU sends the setpoint and
//!   the trim's feed-forward (`control.pitch_hold`, `control.pitch`, `control.movable_mass`),
//!   and the plant's loop, designed for the same mission in guided mode, closes it continuously
//!   (its poles, up to a few 1/s, are faster than a communication step could sample).
//! - **the surface hold and the release** are commands (`control.surface_hold`): the plant stops
//!   the vehicle when the hold starts and releases it at rest at the dive pitch when it ends.
//! - **cycles** are closed here, at the crossing interpolated between two samples, with the
//!   plant's `energy.total`; the plant's own cycle outputs stay 0 in guided mode.
//!
//! - **navigation** (docs/physics.md §18): along a route the FMU dead-reckons from the plant's
//!   velocity through the water (sampled, the trapezoidal rule between communication points)
//!   plus its current estimate, reads the plant's true position only at a GPS fix, and gives the
//!   plant the heading to hold (`control.heading_hold`, `control.heading`): the plant's heading
//!   loop closes it, as its pitch loop closes the pitch.
//!
//! Paper energy booking and the per-cycle attitude charge are the plant's built-in options only:
//! the plant books what it pumps, vents and moves.

use fmi2_export::{
    fmi2_export, Causality, DefaultExperiment, Deps, Fmi2Slave, Initial, InstantiateContext, Kind, Model, ModelCell,
    ModelInfo, StepError, StepOutcome, Unit, Variability, Variable,
};
use glider_plant::autopilot::CycleKind;
use glider_plant::autopilot::{Autopilot, AutopilotState, STATE_INTEGERS, STATE_LEG_REALS, STATE_REALS};
use glider_plant::config::{AutopilotMode, Config};
use glider_plant::model::{autopilot_of, vehicle_tag, Inputs};
use glider_plant::navigation::NavConfig;
use glider_plant::physics::dynamics::{Plant, ShifterCommand, State};
use glider_plant::vehicles::{Preset, Vehicle};

/// What the host sets: the vehicle and the mission. A value left unset is the preset's (and
/// reads as the preset's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mission {
    pub preset: Preset,
    pub wing_case: u8,
    pub mode: AutopilotMode,
    pub max_cycles: Option<u32>,
    pub count_kind: Option<CycleKind>,
    pub dive_pitch_rad: Option<f64>,
    pub climb_pitch_rad: Option<f64>,
    pub dive_depth_m: Option<f64>,
    pub pump_start_above_m: Option<f64>,
    pub surface_depth_m: Option<f64>,
    pub hgsm_top_depth_m: Option<f64>,
    pub hgsm_turn_margin_m: Option<f64>,
    pub hgsm_yoyos: Option<u32>,
    pub communication_energy_j: Option<f64>,
    pub communication_time_s: Option<f64>,
    /// The route, its GPS fixes and the current correction (the plant's `nav.*`, `gps.*`).
    pub nav: NavConfig,
}

impl Default for Mission {
    fn default() -> Self {
        Mission {
            preset: Preset::PetrelL,
            wing_case: 1,
            mode: AutopilotMode::Cgsm,
            max_cycles: None,
            count_kind: None,
            dive_pitch_rad: None,
            climb_pitch_rad: None,
            dive_depth_m: None,
            pump_start_above_m: None,
            surface_depth_m: None,
            hgsm_top_depth_m: None,
            hgsm_turn_margin_m: None,
            hgsm_yoyos: None,
            communication_energy_j: None,
            communication_time_s: None,
            nav: NavConfig::default(),
        }
    }
}

impl Mission {
    /// The preset's vehicle (wing case 1 where the case does not exist).
    fn vehicle(&self) -> Vehicle {
        Vehicle::preset(self.preset, self.wing_case)
            .or_else(|| Vehicle::preset(self.preset, 1))
            .expect("every preset resolves with wing case 1")
    }

    /// The plant's configuration of this mission, as a plant with the same parameters has it:
    /// the preset's, the mission's values set, starting at `start` (x, depth), m.
    pub fn config(&self, start: (f64, f64)) -> Config {
        let mut c = Config::for_preset(self.preset);
        c.vehicle.wing_case = self.wing_case;
        let a = &mut c.autopilot;
        a.mode = self.mode;
        a.max_cycles = self.max_cycles.unwrap_or(a.max_cycles);
        a.count_kind = self.count_kind.or(a.count_kind);
        a.dive_pitch_rad = self.dive_pitch_rad.or(a.dive_pitch_rad);
        a.climb_pitch_rad = self.climb_pitch_rad.or(a.climb_pitch_rad);
        a.dive_depth_m = self.dive_depth_m.or(a.dive_depth_m);
        a.pump_start_above_m = self.pump_start_above_m.or(a.pump_start_above_m);
        a.surface_depth_m = self.surface_depth_m.or(a.surface_depth_m);
        a.hgsm_top_depth_m = self.hgsm_top_depth_m.unwrap_or(a.hgsm_top_depth_m);
        a.hgsm_turn_margin_m = self.hgsm_turn_margin_m.unwrap_or(a.hgsm_turn_margin_m);
        a.hgsm_yoyos = self.hgsm_yoyos.unwrap_or(a.hgsm_yoyos);
        let e = &mut c.energy;
        e.communication_energy_j = self.communication_energy_j.unwrap_or(e.communication_energy_j);
        e.communication_time_s = self.communication_time_s.unwrap_or(e.communication_time_s);
        (c.init.start_x_m, c.init.start_depth_m) = start;
        c.nav = self.nav;
        c
    }
}

/// The plant as the autopilot reads it at a communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Observation {
    pub x_m: f64,
    pub depth_m: f64,
    /// Ground vertical speed, positive down, m/s.
    pub vertical_speed_m_s: f64,
    /// Engine state as an offset from neutral at the surface, engine unit.
    pub engine_offset: f64,
    pub movable_mass_m: f64,
    /// Energy booked so far, J.
    pub energy_j: f64,
    /// East position, m; pitch, rad; horizontal velocity through the water (north, east), m/s.
    pub y_m: f64,
    pub pitch_rad: f64,
    pub water_m_s: [f64; 2],
}

/// The vehicle the plant says it flies (its `vehicle.*_flown` and `vehicle.tag` outputs);
/// negative: not connected, not checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantVehicle {
    pub preset: i32,
    pub wing_case: i32,
    pub tag: i32,
}

impl Default for PlantVehicle {
    fn default() -> Self {
        PlantVehicle { preset: -1, wing_case: -1, tag: -1 }
    }
}

/// The commands this FMU gives the plant (its `control.*` inputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Controls {
    pub movable_mass_m: f64,
    pub buoyancy: f64,
    pub pitch_hold: bool,
    pub pitch_rad: f64,
    pub surface_hold: bool,
    pub communication_power_w: f64,
    /// Along a route: the heading the plant's heading loop holds, rad.
    pub heading_hold: bool,
    pub heading_rad: f64,
}

/// The autopilot resolved for a mission: its parameters and the plant model it reads the net
/// buoyancy from.
#[derive(Clone, Debug)]
pub struct Resolved {
    pub autopilot: Autopilot,
    pub plant: Plant,
    /// The state the autopilot starts in (its phase from the start depth).
    pub start: AutopilotState,
    /// [`vehicle_tag`] of the vehicle it resolved.
    pub vehicle_tag: i32,
}

impl Resolved {
    /// Resolve `cfg` as the plant does ([`autopilot_of`]: the trims and their feed-forwards,
    /// the engine targets, with the same checks), but for the pitch loop: the guided plant
    /// designs and checks its own.
    pub fn new(cfg: &Config) -> Result<Resolved, String> {
        let (autopilot, plant, start) = autopilot_of(cfg).map_err(|e| e.to_string())?;
        let vehicle_tag = vehicle_tag(&plant);
        Ok(Resolved { autopilot, plant, start, vehicle_tag })
    }

    /// The plant's state as far as the autopilot's logic reads it from `o`: position, depth,
    /// pitch, engine, movable mass, and the energy (as one booked total), with the autopilot's
    /// own dead-reckoned position `dr_m`.
    pub fn state(&self, o: &Observation, dr_m: [f64; 2], path_m: f64) -> State {
        State {
            x_m: o.x_m,
            y_m: o.y_m,
            z_m: o.depth_m,
            theta_rad: o.pitch_rad,
            engine: self.autopilot.neutral_engine + o.engine_offset,
            r_p1_m: o.movable_mass_m,
            pump_j: o.energy_j,
            dr_north_m: dr_m[0],
            dr_east_m: dr_m[1],
            water_path_m: path_m,
            ..State::default()
        }
    }

    /// The commands of the phase of `aps` with the plant at `o` and the autopilot's own position
    /// at `dr_m`.
    pub fn controls(&self, aps: &AutopilotState, o: &Observation, dr_m: [f64; 2]) -> Controls {
        let ap = &self.autopilot;
        let s = self.state(o, dr_m, 0.0);
        let c = ap.commands(aps, &self.plant, &s, &Inputs::default());
        let heading = c.heading.and_then(|h| Some(h.route_heading_rad(&h.leg?, &s)));
        let (pitch_hold, pitch_rad, movable_mass_m) = match c.shifter {
            ShifterCommand::Fixed(r) => (false, 0.0, r),
            ShifterCommand::Pid { setpoint_rad, feedforward_m, .. } => (true, setpoint_rad, feedforward_m),
        };
        Controls {
            movable_mass_m,
            buoyancy: c.engine_target - ap.neutral_engine,
            pitch_hold,
            pitch_rad,
            surface_hold: c.hold,
            communication_power_w: c.communication_power_w,
            heading_hold: heading.is_some(),
            heading_rad: heading.unwrap_or(0.0),
        }
    }
}

/// One instance.
#[derive(Clone, Debug)]
pub struct AutopilotSlave {
    pub mission: Mission,
    /// The inputs: the plant now, and the vehicle it flies.
    pub observed: Observation,
    pub plant_vehicle: PlantVehicle,
    /// The last sample the logic ran on, and its time, s.
    pub last: Observation,
    pub last_time_s: f64,
    pub aps: AutopilotState,
    /// The dead-reckoned position (north, east) and the path through the water, m (docs/physics.md §18).
    pub dr_m: [f64; 2],
    pub path_m: f64,
    pub controls: Controls,
    /// The resolution and the configuration it was made from (kept while that is unchanged).
    pub resolved: Option<(Config, Resolved)>,
}

impl AutopilotSlave {
    fn new() -> AutopilotSlave {
        AutopilotSlave {
            mission: Mission::default(),
            observed: Observation::default(),
            plant_vehicle: PlantVehicle::default(),
            last: Observation::default(),
            last_time_s: 0.0,
            aps: AutopilotState::default(),
            dr_m: [0.0; 2],
            path_m: 0.0,
            controls: Controls::default(),
            resolved: None,
        }
    }

    /// Resolve the mission where the plant is now (kept if the configuration is unchanged), the
    /// autopilot at its start, the commands of its first phase.
    fn start(&mut self, start_time_s: f64) -> Result<(), String> {
        let cfg = self.mission.config((self.observed.x_m, self.observed.depth_m));
        if !matches!(&self.resolved, Some((c, _)) if *c == cfg) {
            let r = Resolved::new(&cfg)?;
            self.resolved = Some((cfg, r));
        }
        let r = &self.resolved.as_ref().expect("resolved above").1;
        self.aps = r.start;
        self.aps.cycle_start_time_s = start_time_s;
        self.aps.cycle_start_energy_j = self.observed.energy_j;
        self.last = self.observed;
        self.last_time_s = start_time_s;
        // the start position is known
        self.dr_m = [self.observed.x_m, self.observed.y_m];
        self.aps.last_fix_time_s = start_time_s;
        self.path_m = 0.0;
        self.aps.path_at_fix_m = 0.0;
        self.controls = r.controls(&self.aps, &self.observed, self.dr_m);
        Ok(())
    }
}

/// The dead-reckoned position `dr_m` and the path through the water `path_m` carried from the
/// sample `last` to `now`, `dt_s` later, by the trapezoidal rule: the velocity through the water
/// plus the current `c_m_s` the route's correction adds (north, east), and the speed through the
/// water, m.
fn dead_reckon(
    (dr_m, path_m): ([f64; 2], f64),
    last: &Observation,
    now: &Observation,
    c_m_s: [f64; 2],
    dt_s: f64,
) -> ([f64; 2], f64) {
    let (w0, w1) = (last.water_m_s, now.water_m_s);
    let dr = [0, 1].map(|i| dr_m[i] + 0.5 * (w0[i] + w1[i]) * dt_s + c_m_s[i] * dt_s);
    (dr, path_m + 0.5 * (w0[0].hypot(w0[1]) + w1[0].hypot(w1[1])) * dt_s)
}

impl Fmi2Slave for AutopilotSlave {
    fn model_cell() -> &'static ModelCell<Self> {
        static MODEL: ModelCell<AutopilotSlave> = ModelCell::new();
        &MODEL
    }
    fn build_model() -> Model<Self> {
        let defaults = AutopilotSlave::new();
        Model::new(model_info(), variables(), &defaults).unwrap_or_else(|e| panic!("the Autopilot variable table: {e}"))
    }
    fn instantiate(_: &InstantiateContext) -> Result<Self, String> {
        Ok(AutopilotSlave::new())
    }
    fn refresh(&mut self, start_time_s: f64) -> Result<(), String> {
        self.start(start_time_s)
    }
    fn exit_initialization(&mut self, start_time_s: f64) -> Result<(), String> {
        self.start(start_time_s)
    }
    fn do_step(&mut self, t_s: f64, _h_s: f64) -> Result<StepOutcome, StepError> {
        let Some((_, r)) = &self.resolved else {
            return Err(StepError::Error("the autopilot was not initialised".into()));
        };
        let ap = &r.autopilot;
        if let Some(why) = vehicle_mismatch(&self.mission, r.vehicle_tag, &self.plant_vehicle) {
            return Err(StepError::Error(why));
        }
        // the inputs of fmi2DoStep(t, h) are the plant at t: the sample is dated t
        let dt_s = t_s - self.last_time_s;
        let old = r.state(&self.last, self.dr_m, self.path_m);
        let c = ap.current_used_m_s(&self.aps);
        (self.dr_m, self.path_m) = dead_reckon((self.dr_m, self.path_m), &self.last, &self.observed, c, dt_s);
        let mut now = r.state(&self.observed, self.dr_m, self.path_m);
        let was_stalled = self.aps.stalled;
        // the state edits of the logic (the surface hold, the release) are the plant's, on the
        // commands below; a GPS fix resets the dead-reckoned position
        ap.update(&mut self.aps, &old, &mut now, self.observed.vertical_speed_m_s, dt_s, t_s);
        self.dr_m = [now.dr_north_m, now.dr_east_m];
        self.last = self.observed;
        self.last_time_s = t_s;
        self.controls = r.controls(&self.aps, &self.observed, self.dr_m);
        if let Some(e) = ap.route_failure(&self.aps, self.dr_m, t_s) {
            return Err(StepError::Error(e.to_string()));
        }
        if self.aps.finished {
            return Ok(StepOutcome::Finished(format!("mission complete after {} cycles", self.aps.cycle_count)));
        }
        if self.aps.stalled && !was_stalled {
            return Ok(StepOutcome::Warning(format!(
                "the glider stalled (no vertical progress) at depth {:.1} m, phase {}",
                self.observed.depth_m,
                self.aps.phase.code()
            )));
        }
        Ok(StepOutcome::Continue)
    }
    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::new();
        let o = |o: &Observation| {
            [
                o.x_m,
                o.depth_m,
                o.vertical_speed_m_s,
                o.engine_offset,
                o.movable_mass_m,
                o.energy_j,
                o.y_m,
                o.pitch_rad,
                o.water_m_s[0],
                o.water_m_s[1],
            ]
        };
        let reals = [self.last_time_s]
            .into_iter()
            .chain(o(&self.last))
            .chain(self.dr_m)
            .chain([self.path_m])
            .chain(self.aps.reals())
            .chain(self.aps.leg_reals());
        for v in reals {
            b.extend_from_slice(&v.to_le_bytes());
        }
        for v in self.aps.integers() {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        const N_OBSERVED: usize = 10;
        const N_REALS: usize = 1 + N_OBSERVED + 3 + STATE_REALS + STATE_LEG_REALS;
        let want = 8 * N_REALS + 4 * STATE_INTEGERS;
        if bytes.len() != want {
            return Err(format!("the Autopilot state is {want} bytes, got {}", bytes.len()));
        }
        let f: Vec<f64> = bytes[..8 * N_REALS].chunks(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
        let mut iv = [0i32; STATE_INTEGERS];
        for (v, c) in iv.iter_mut().zip(bytes[8 * N_REALS..].chunks(4)) {
            *v = i32::from_le_bytes(c.try_into().unwrap());
        }
        let (mut reals, mut legs) = ([0.0; STATE_REALS], [0.0; STATE_LEG_REALS]);
        let at = 1 + N_OBSERVED + 3;
        reals.copy_from_slice(&f[at..at + STATE_REALS]);
        legs.copy_from_slice(&f[at + STATE_REALS..]);
        let aps =
            AutopilotState::from_parts(&reals, &legs, &iv).ok_or("the Autopilot state has a bad phase or kind")?;
        self.last_time_s = f[0];
        self.last = Observation {
            x_m: f[1],
            depth_m: f[2],
            vertical_speed_m_s: f[3],
            engine_offset: f[4],
            movable_mass_m: f[5],
            energy_j: f[6],
            y_m: f[7],
            pitch_rad: f[8],
            water_m_s: [f[9], f[10]],
        };
        self.dr_m = [f[11], f[12]];
        self.path_m = f[13];
        self.aps = aps;
        // parameters and inputs were restored first: a fresh instance resolves the mission now
        if self.resolved.is_none() {
            let cfg = self.mission.config((self.last.x_m, self.last.depth_m));
            self.resolved = Some((cfg.clone(), Resolved::new(&cfg)?));
        }
        let r = &self.resolved.as_ref().expect("resolved above").1;
        self.controls = r.controls(&self.aps, &self.observed, self.dr_m);
        Ok(())
    }
}

/// Why the plant's vehicle `plant` is not the one this autopilot resolved for `mission` (tag
/// `own_tag`), naming both; `None` when it is, or when the plant's tag is not connected (a tag
/// is positive: 0, what a master may hold in an input before its first exchange, and the
/// default -1 are not checked). A mismatched pair would otherwise fly the autopilot's trims on
/// another vehicle, and fail in flight with no hint of the cause.
fn vehicle_mismatch(mission: &Mission, own_tag: i32, plant: &PlantVehicle) -> Option<String> {
    if plant.tag <= 0 || plant.tag == own_tag {
        return None;
    }
    let name = |code: i32| Preset::from_code(code).map_or("no preset".to_string(), |p| format!("{p:?}"));
    let own = mission.preset.code();
    let (plant_wing, own_wing) = (plant.wing_case, mission.wing_case as i32);
    let kmou = own == Preset::Kmou.code();
    Some(if plant.preset != own || kmou && plant_wing != own_wing {
        format!(
            "the plant flies vehicle.preset = {} ({}), wing case {plant_wing}; this autopilot is set for \
             vehicle.preset = {own} ({}), wing case {own_wing}: set the same vehicle on both (docs/systems.md, \
             \"One vehicle for plant and autopilot\")",
            plant.preset,
            name(plant.preset),
            name(own)
        )
    } else {
        format!(
            "the plant's vehicle (vehicle.tag = {}) is not the one this autopilot resolves from vehicle.preset = {own} \
             ({}), wing case {own_wing} (tag {own_tag}): the plant's vehicle is changed from its preset (a vehicle, \
             hull or engine parameter), and the autopilot takes the preset's trims (docs/systems.md, \"One vehicle \
             for plant and autopilot\")",
            plant.tag,
            name(own)
        )
    })
}

fmi2_export!(AutopilotSlave);

fn model_info() -> ModelInfo {
    ModelInfo {
        model_name: "Autopilot",
        model_identifier: "Autopilot",
        description: "The glider's autopilot (CGSM, HGSM, steady glide; docs/physics.md section 8) for the plant in \
                      guided mode: reads the plant at each communication point, gives the commands of its phase",
        author: "glider-suite",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT OR Apache-2.0",
        generation_tool: "glider-suite fmi2-export",
        units: vec![
            Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
            Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
            Unit::si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
            Unit::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
            Unit::si("J", [1, 2, -2, 0, 0, 0, 0, 0]),
            Unit::si("W", [1, 2, -3, 0, 0, 0, 0, 0]),
        ],
        log_categories: vec![],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20_000.0, tolerance: None, step_size: 1.0 },
    }
}

type S = AutopilotSlave;

fn var(name: &str, vr: u32, description: &str, causality: Causality, kind: Kind<S>) -> Variable<S> {
    let discrete = !matches!(kind, Kind::Real { .. });
    let (variability, initial, dependencies) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact), Deps::All),
        Causality::Input => (if discrete { Variability::Discrete } else { Variability::Continuous }, None, Deps::All),
        // the outputs change at communication points only and depend on no input directly
        _ => (Variability::Discrete, Some(Initial::Calculated), Deps::On(vec![])),
    };
    Variable {
        name: name.into(),
        value_reference: vr,
        description: description.into(),
        causality,
        variability,
        initial,
        kind,
        dependencies,
        annotations: Vec::new(),
    }
}

fn real(
    unit: &'static str,
    get: fn(&S) -> f64,
    set: Option<fn(&mut S, f64)>,
    range: (Option<f64>, Option<f64>),
) -> Kind<S> {
    Kind::Real { get, set, min: range.0, max: range.1, unit: Some(unit), display_unit: None }
}

fn integer(get: fn(&S) -> i32, set: fn(&mut S, i32), min: i32, max: i32) -> Kind<S> {
    Kind::Integer { get, set: Some(set), min: Some(min), max: Some(max) }
}

/// The preset's configuration of the mission's vehicle (where the unset values come from).
fn preset_config(s: &S) -> Config {
    s.mission.config((0.0, 0.0))
}

fn variables() -> Vec<Variable<S>> {
    use Causality::{Input, Output, Parameter};
    let none = (None, None);
    let mut v = vec![
        // ---- inputs: the plant
        var("position.x", 0, "The plant's position.x", Input, real("m", |s| s.observed.x_m, Some(|s, v| s.observed.x_m = v), none)),
        var("depth", 1, "The plant's depth", Input, real("m", |s| s.observed.depth_m, Some(|s, v| s.observed.depth_m = v), none)),
        var(
            "velocity.vertical",
            2,
            "The plant's velocity.vertical (over ground, positive down)",
            Input,
            real("m/s", |s| s.observed.vertical_speed_m_s, Some(|s, v| s.observed.vertical_speed_m_s = v), none),
        ),
        var(
            "engine.offset",
            3,
            "The plant's engine.offset (engine state from neutral at the surface, the engine's unit)",
            Input,
            Kind::Real {
                get: |s| s.observed.engine_offset,
                set: Some(|s, v| s.observed.engine_offset = v),
                min: None,
                max: None,
                unit: None,
                display_unit: None,
            },
        ),
        var(
            "movable_mass.position",
            4,
            "The plant's movable_mass.position",
            Input,
            real("m", |s| s.observed.movable_mass_m, Some(|s, v| s.observed.movable_mass_m = v), none),
        ),
        var(
            "energy.total",
            5,
            "The plant's energy.total",
            Input,
            real("J", |s| s.observed.energy_j, Some(|s, v| s.observed.energy_j = v), none),
        ),
        var("position.y", 6, "The plant's position.y (read at a GPS fix only)", Input, real("m", |s| s.observed.y_m, Some(|s, v| s.observed.y_m = v), none)),
        var(
            "attitude.pitch",
            7,
            "The plant's attitude.pitch (which glide the ferry angle is for)",
            Input,
            real("rad", |s| s.observed.pitch_rad, Some(|s, v| s.observed.pitch_rad = v), none),
        ),
        var(
            "velocity.water_north",
            8,
            "The plant's velocity.water_north (its velocity through the water, which the dead reckoning integrates)",
            Input,
            real("m/s", |s| s.observed.water_m_s[0], Some(|s, v| s.observed.water_m_s[0] = v), none),
        ),
        var(
            "vehicle.preset_flown",
            40,
            "The plant's vehicle.preset_flown, named when vehicle.tag differs from this autopilot's vehicle",
            Input,
            Kind::Integer { get: |s| s.plant_vehicle.preset, set: Some(|s, v| s.plant_vehicle.preset = v), min: None, max: None },
        ),
        var(
            "vehicle.wing_case_flown",
            41,
            "The plant's vehicle.wing_case_flown, named when vehicle.tag differs",
            Input,
            Kind::Integer { get: |s| s.plant_vehicle.wing_case, set: Some(|s, v| s.plant_vehicle.wing_case = v), min: None, max: None },
        ),
        var(
            "vehicle.tag",
            42,
            "The plant's vehicle.tag: checked at every step against the tag of the vehicle this autopilot resolves, a mismatch fails the step naming both vehicles (0 or -1: not connected, not checked)",
            Input,
            Kind::Integer { get: |s| s.plant_vehicle.tag, set: Some(|s, v| s.plant_vehicle.tag = v), min: None, max: None },
        ),
        var(
            "velocity.water_east",
            9,
            "The plant's velocity.water_east",
            Input,
            real("m/s", |s| s.observed.water_m_s[1], Some(|s, v| s.observed.water_m_s[1] = v), none),
        ),
        // ---- outputs: the plant's control inputs
        var(
            "control.movable_mass",
            10,
            "Movable-mass position command; under control.pitch_hold the feed-forward of the plant's pitch loop (the trim of the glide)",
            Output,
            real("m", |s| s.controls.movable_mass_m, None, none),
        ),
        var(
            "control.buoyancy",
            11,
            "Buoyancy-engine target as an offset from neutral at the surface (the engine's unit)",
            Output,
            Kind::Real { get: |s| s.controls.buoyancy, set: None, min: None, max: None, unit: None, display_unit: None },
        ),
        var("control.pitch_hold", 12, "The plant's pitch loop holds control.pitch", Output, Kind::Boolean { get: |s| s.controls.pitch_hold, set: None }),
        var("control.pitch", 13, "Pitch setpoint under control.pitch_hold", Output, real("rad", |s| s.controls.pitch_rad, None, none)),
        var(
            "control.surface_hold",
            14,
            "Hold the vehicle at rest at the surface (communication, venting for the dive, mission complete)",
            Output,
            Kind::Boolean { get: |s| s.controls.surface_hold, set: None },
        ),
        var(
            "control.communication_power",
            15,
            "Communication load (energy.communication_energy over energy.communication_time while communicating)",
            Output,
            real("W", |s| s.controls.communication_power_w, None, none),
        ),
        var(
            "control.heading_hold",
            16,
            "Along a route: the plant's heading loop holds control.heading",
            Output,
            Kind::Boolean { get: |s| s.controls.heading_hold, set: None },
        ),
        var(
            "control.heading",
            17,
            "Along a route: the heading to hold, the line of sight from the dead-reckoned position corrected by the ferry angle (clockwise from north)",
            Output,
            real("rad", |s| s.controls.heading_rad, None, none),
        ),
        // ---- outputs: the mission
        var(
            "phase",
            20,
            "Phase: 1 communication, 2 vent, 3 dive, 4 pump, 5 climb, 6 finished, 7 steady glide, 8 waiting for the GPS fix at the surface of a route (the plant's codes)",
            Output,
            Kind::Integer { get: |s| s.aps.phase.code(), set: None, min: None, max: None },
        ),
        var("cycle.count", 21, "Completed cycles", Output, Kind::Integer { get: |s| s.aps.cycle_count as i32, set: None, min: None, max: None }),
        var(
            "cycle.kind",
            22,
            "Kind of the last completed cycle (1 surface to surface, 2 descent, 3 yo-yo, 4 surfacing)",
            Output,
            Kind::Integer { get: |s| s.aps.last_kind.code(), set: None, min: None, max: None },
        ),
        var("cycle.range", 23, "Range (signed) of the last completed cycle, between the interpolated crossings", Output, real("m", |s| s.aps.last_cycle_range_m, None, none)),
        var("cycle.energy", 24, "Energy of the last completed cycle (the plant's energy.total between the crossings)", Output, real("J", |s| s.aps.last_cycle_energy_j, None, none)),
        var("cycle.time", 25, "Duration of the last completed cycle", Output, real("s", |s| s.aps.last_cycle_time_s, None, none)),
        var("stalled", 26, "A stall (no vertical progress) has been detected", Output, Kind::Boolean { get: |s| s.aps.stalled, set: None }),
        var(
            "nav.active",
            27,
            "Route: the active waypoint, counted from 0 (nav.count once every one is reached)",
            Output,
            Kind::Integer { get: |s| s.aps.waypoint as i32, set: None, min: None, max: None },
        ),
        var("nav.dr_north", 28, "Route: the dead-reckoned position north (the GPS fix after a surfacing)", Output, real("m", |s| s.dr_m[0], None, none)),
        var("nav.dr_east", 29, "Route: the dead-reckoned position east", Output, real("m", |s| s.dr_m[1], None, none)),
        var(
            "nav.current_north",
            30,
            "Route: the depth-averaged current north estimated at the last GPS fix (0 before the first)",
            Output,
            real("m/s", |s| s.aps.current_estimate_m_s[0], None, none),
        ),
        var("nav.current_east", 31, "Route: the estimated depth-averaged current east", Output, real("m/s", |s| s.aps.current_estimate_m_s[1], None, none)),
        var("nav.fix_count", 32, "Route: GPS fixes taken", Output, Kind::Integer { get: |s| s.aps.fix_count as i32, set: None, min: None, max: None }),
        var(
            "nav.worst_miss",
            33,
            "Route: the largest true distance from a waypoint when the autopilot judged it reached by its own position (defined once nav.active > 0)",
            Output,
            real("m", |s| s.aps.worst_miss_m, None, none),
        ),
        // ---- parameters: the vehicle and the mission, the plant's names and meanings
        var(
            "vehicle.preset",
            100,
            "Vehicle preset, as the plant's (0 Petrel-L, 1 KMOU, 2 SJTU lab glider, 3 UTP, 4 Leonard-Graver reference): the autopilot resolves its trims, targets and pitch loop from the preset's vehicle model",
            Parameter,
            integer(|s| s.mission.preset.code(), |s, v| s.mission.preset = Preset::from_code(v).unwrap_or_default(), 0, 4),
        ),
        var(
            "vehicle.wing_case",
            101,
            "Seed-001 wing case 1..8 (KMOU preset)",
            Parameter,
            integer(|s| s.mission.wing_case as i32, |s, v| s.mission.wing_case = v as u8, 1, 8),
        ),
        var(
            "autopilot.mode",
            102,
            "Strategy, the plant's codes: 1 CGSM, 2 HGSM, 3 steady glide",
            Parameter,
            integer(
                |s| match s.mission.mode {
                    AutopilotMode::Hgsm => 2,
                    AutopilotMode::SteadyGlide => 3,
                    _ => 1,
                },
                |s, v| {
                    s.mission.mode = match v {
                        2 => AutopilotMode::Hgsm,
                        3 => AutopilotMode::SteadyGlide,
                        _ => AutopilotMode::Cgsm,
                    }
                },
                1,
                3,
            ),
        ),
        var(
            "autopilot.max_cycles",
            103,
            "Mission length in completed cycles of the kind autopilot.cycle_kind (0 = run on)",
            Parameter,
            integer(
                |s| s.mission.max_cycles.unwrap_or(preset_config(s).autopilot.max_cycles) as i32,
                |s, v| s.mission.max_cycles = Some(v.max(0) as u32),
                0,
                100_000,
            ),
        ),
        var(
            "autopilot.cycle_kind",
            104,
            "The cycle kind autopilot.max_cycles counts: 0 every completed cycle, else a cycle.kind code",
            Parameter,
            integer(
                |s| s.mission.count_kind.map_or(0, CycleKind::code),
                |s, v| s.mission.count_kind = CycleKind::from_code(v).filter(|k| *k != CycleKind::None),
                0,
                4,
            ),
        ),
        var(
            "autopilot.hgsm_yoyos",
            105,
            "HGSM: yo-yos between surfacings",
            Parameter,
            integer(
                |s| s.mission.hgsm_yoyos.unwrap_or(preset_config(s).autopilot.hgsm_yoyos) as i32,
                |s, v| s.mission.hgsm_yoyos = Some(v.max(0) as u32),
                1,
                1000,
            ),
        ),
        var(
            "nav.count",
            106,
            "Waypoint route (the plant's nav.count, docs/physics.md §18): waypoints nav.north[i], nav.east[i] in use; 0 no route",
            Parameter,
            integer(|s| s.mission.nav.count as i32, |s, v| s.mission.nav.count = v.max(0) as usize, 0, glider_plant::navigation::WAYPOINT_MAX as i32),
        ),
        var(
            "nav.current_correction",
            107,
            "Route: dead-reckon and steer with the current estimated at each GPS fix",
            Parameter,
            Kind::Boolean { get: |s| s.mission.nav.current_correction, set: Some(|s, v| s.mission.nav.current_correction = v) },
        ),
        var(
            "gps.seed",
            108,
            "Route: the seed of the GPS fix errors",
            Parameter,
            integer(|s| s.mission.nav.gps.seed as i32, |s, v| s.mission.nav.gps.seed = v.max(0) as u64, 0, i32::MAX),
        ),
    ];
    // What a master may not read as a number (docs/fmu/README.md, "Undefined outputs and failed
    // missions"): the cycle outputs before the first cycle, and a stall.
    for x in v.iter_mut() {
        match x.name.as_str() {
            "cycle.range" | "cycle.energy" | "cycle.time" => {
                x.annotations.push(("fmu-runner", r#"<DefinedWhen variable="cycle.count"/>"#.into()))
            }
            "stalled" => x.annotations.push(("fmu-runner", "<FailsCase/>".into())),
            "nav.worst_miss" => x.annotations.push(("fmu-runner", r#"<DefinedWhen variable="nav.active"/>"#.into())),
            _ => {}
        }
    }
    // name, description, unit, range, getter, setter
    type Row = (&'static str, &'static str, &'static str, (Option<f64>, Option<f64>), fn(&S) -> f64, fn(&mut S, f64));
    let reals: [Row; 9] = [
        (
            "autopilot.dive_pitch",
            "Dive pitch setpoint (negative; the preset's value until set)",
            "rad",
            (Some(-1.5), Some(-1e-3)),
            |s| s.mission.dive_pitch_rad.unwrap_or(-s.mission.vehicle().pitch_rad),
            |s, v| s.mission.dive_pitch_rad = Some(v),
        ),
        (
            "autopilot.climb_pitch",
            "Climb pitch setpoint (positive; the preset's value until set)",
            "rad",
            (Some(1e-3), Some(1.5)),
            |s| s.mission.climb_pitch_rad.unwrap_or(s.mission.vehicle().pitch_rad),
            |s, v| s.mission.climb_pitch_rad = Some(v),
        ),
        (
            "autopilot.dive_depth",
            "Target (bottom) depth of the dive (the preset's value until set)",
            "m",
            (Some(1.0), Some(11000.0)),
            |s| s.mission.dive_depth_m.unwrap_or(s.mission.vehicle().dive_depth_m),
            |s, v| s.mission.dive_depth_m = Some(v),
        ),
        (
            "autopilot.pump_start_above",
            "Start the climb ballast this far above the target depth (the preset's value until set)",
            "m",
            (Some(0.0), Some(11000.0)),
            |s| s.mission.pump_start_above_m.unwrap_or(s.mission.vehicle().pump_start_above_m),
            |s, v| s.mission.pump_start_above_m = Some(v),
        ),
        (
            "autopilot.surface_depth",
            "The climb ends at depth <= this (the preset's value until set)",
            "m",
            (Some(0.0), Some(100.0)),
            |s| s.mission.surface_depth_m.unwrap_or(s.mission.vehicle().surface_depth_m),
            |s, v| s.mission.surface_depth_m = Some(v),
        ),
        (
            "autopilot.hgsm_top_depth",
            "HGSM top depth",
            "m",
            (Some(0.0), Some(11000.0)),
            |s| s.mission.hgsm_top_depth_m.unwrap_or(preset_config(s).autopilot.hgsm_top_depth_m),
            |s, v| s.mission.hgsm_top_depth_m = Some(v),
        ),
        (
            "autopilot.hgsm_turn_margin",
            "HGSM: start the dive ballast this far below the top depth",
            "m",
            (Some(0.0), Some(1000.0)),
            |s| s.mission.hgsm_turn_margin_m.unwrap_or(preset_config(s).autopilot.hgsm_turn_margin_m),
            |s, v| s.mission.hgsm_turn_margin_m = Some(v),
        ),
        (
            "energy.communication_energy",
            "Communication energy per surfacing",
            "J",
            (Some(0.0), Some(1e7)),
            |s| s.mission.communication_energy_j.unwrap_or(preset_config(s).energy.communication_energy_j),
            |s, v| s.mission.communication_energy_j = Some(v),
        ),
        (
            "energy.communication_time",
            "Communication time at the surface",
            "s",
            (Some(0.0), Some(1e6)),
            |s| s.mission.communication_time_s.unwrap_or(preset_config(s).energy.communication_time_s),
            |s, v| s.mission.communication_time_s = Some(v),
        ),
    ];
    for (i, (name, description, unit, range, get, set)) in reals.into_iter().enumerate() {
        v.push(var(name, 110 + i as u32, description, Parameter, real(unit, get, Some(set), range)));
    }
    use glider_plant::navigation::{MAX_ACQUISITION_S, MAX_DISTANCE_M, MAX_FIX_ERROR_M, WAYPOINT_MAX};
    let nav: [Row; 6] = [
        (
            "nav.acceptance_radius",
            "Route: a waypoint is reached when the dead-reckoned position is within this horizontal distance of it",
            "m",
            (Some(0.0), None),
            |s| s.mission.nav.acceptance_radius_m,
            |s, v| s.mission.nav.acceptance_radius_m = v,
        ),
        (
            "nav.lookahead",
            "Route: line-of-sight lookahead along the leg",
            "m",
            (Some(0.0), None),
            |s| s.mission.nav.lookahead_m,
            |s, v| s.mission.nav.lookahead_m = v,
        ),
        (
            "nav.patience",
            "Route: the longest without coming closer to the active waypoint; then the step fails naming it",
            "s",
            (Some(0.0), None),
            |s| s.mission.nav.patience_s,
            |s, v| s.mission.nav.patience_s = v,
        ),
        (
            "gps.fix_error",
            "Route: the largest horizontal error of a GPS fix",
            "m",
            (Some(0.0), Some(MAX_FIX_ERROR_M)),
            |s| s.mission.nav.gps.fix_error_m,
            |s, v| s.mission.nav.gps.fix_error_m = v,
        ),
        (
            "gps.acquisition_time",
            "Route: the time from surfacing to the GPS fix",
            "s",
            (Some(0.0), Some(MAX_ACQUISITION_S)),
            |s| s.mission.nav.gps.acquisition_time_s,
            |s, v| s.mission.nav.gps.acquisition_time_s = v,
        ),
        (
            "gps.power",
            "Route: the GPS receiver's power while acquiring (the communication load then)",
            "W",
            (Some(0.0), Some(100.0)),
            |s| s.mission.nav.gps.power_w,
            |s, v| s.mission.nav.gps.power_w = v,
        ),
    ];
    for (i, (name, description, unit, range, get, set)) in nav.into_iter().enumerate() {
        v.push(var(name, 120 + i as u32, description, Parameter, real(unit, get, Some(set), range)));
    }
    // the waypoints, as the plant's indexed parameters (FMI 2.0 has no arrays)
    macro_rules! waypoint {
        ($i:expr) => {{
            let range = (Some(-MAX_DISTANCE_M), Some(MAX_DISTANCE_M));
            v.push(var(
                &format!("nav.north[{}]", $i + 1),
                200 + $i as u32,
                "Route: waypoint north of the origin of position.x",
                Parameter,
                real("m", |s| s.mission.nav.north_m[$i], Some(|s, x| s.mission.nav.north_m[$i] = x), range),
            ));
            v.push(var(
                &format!("nav.east[{}]", $i + 1),
                220 + $i as u32,
                "Route: waypoint east of the origin of position.y",
                Parameter,
                real("m", |s| s.mission.nav.east_m[$i], Some(|s, x| s.mission.nav.east_m[$i] = x), range),
            ));
        }};
    }
    const _: () = assert!(WAYPOINT_MAX == 16);
    waypoint!(0);
    waypoint!(1);
    waypoint!(2);
    waypoint!(3);
    waypoint!(4);
    waypoint!(5);
    waypoint!(6);
    waypoint!(7);
    waypoint!(8);
    waypoint!(9);
    waypoint!(10);
    waypoint!(11);
    waypoint!(12);
    waypoint!(13);
    waypoint!(14);
    waypoint!(15);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plant of a KMOU CGSM as the autopilot reads it: at the surface at rest, then
    /// diving at 0.3 m/s from `t = 600 s`, the engine at the dive target from then on.
    fn plant_at(s: &mut AutopilotSlave, t_s: f64) {
        let r = &s.resolved.as_ref().unwrap().1.autopilot;
        let dive = t_s >= 600.0;
        s.observed = Observation {
            x_m: if dive { 0.5 * (t_s - 600.0) } else { 0.0 },
            depth_m: if dive { 0.3 * (t_s - 600.0) } else { 0.0 },
            vertical_speed_m_s: if dive { 0.3 } else { 0.0 },
            engine_offset: if t_s >= 400.0 { r.dive_target - r.neutral_engine } else { 0.0 },
            movable_mass_m: r.ff_dive_m,
            energy_j: t_s,
            ..Observation::default()
        };
    }

    fn kmou() -> AutopilotSlave {
        let mut s = AutopilotSlave::new();
        s.mission.preset = Preset::Kmou;
        s.start(0.0).unwrap();
        s
    }

    #[test]
    fn the_phases_follow_the_plant_and_a_saved_state_goes_on_the_same() {
        let mut s = kmou();
        let comm = s.resolved.as_ref().unwrap().1.autopilot.communication_time_s;
        let mut phases = vec![s.aps.phase.code()];
        let mut saved = None;
        for k in 0..1300 {
            let t = k as f64;
            plant_at(&mut s, t);
            s.do_step(t, 1.0).unwrap();
            if *phases.last().unwrap() != s.aps.phase.code() {
                phases.push(s.aps.phase.code());
            }
            if k == 500 {
                saved = Some((s.save_state(), s.observed, s.mission));
            }
        }
        // communication, venting (the engine reaches the target at 400 s, after the
        // communication), the dive once released, the pump start 50 m above 200 m
        assert!(comm < 400.0, "{comm}");
        assert_eq!(phases, vec![1, 2, 3, 4], "{phases:?}");
        assert!(s.controls.pitch_hold && !s.controls.surface_hold);
        // a fresh instance restored from the state at 500 s flies on to the same commands
        let (bytes, observed, mission) = saved.unwrap();
        let mut f = AutopilotSlave::new();
        f.mission = mission;
        f.observed = observed;
        f.restore_state(&bytes).unwrap();
        for k in 501..1300 {
            let t = k as f64;
            plant_at(&mut f, t);
            f.do_step(t, 1.0).unwrap();
        }
        assert_eq!(f.aps, s.aps);
        assert_eq!(f.controls, s.controls);
        assert!(f.restore_state(&bytes[1..]).is_err());
    }

    /// The plant's vehicle is checked by its tag: another preset is named with both presets,
    /// a changed vehicle of the same preset with both tags; an input never exchanged (0, -1) is
    /// not checked; the same vehicle passes.
    #[test]
    fn a_plant_flying_another_vehicle_is_named_and_an_unconnected_one_is_not_checked() {
        let s = kmou();
        let own = s.resolved.as_ref().unwrap().1.vehicle_tag;
        assert!(own > 0);
        let m = &s.mission;
        assert_eq!(vehicle_mismatch(m, own, &PlantVehicle { preset: 1, wing_case: 1, tag: own }), None);
        for unconnected in [0, -1] {
            assert_eq!(vehicle_mismatch(m, own, &PlantVehicle { preset: 0, wing_case: 0, tag: unconnected }), None);
        }
        let e = vehicle_mismatch(m, own, &PlantVehicle { preset: 0, wing_case: 1, tag: own ^ 1 }).unwrap();
        assert!(e.contains("vehicle.preset = 0 (PetrelL)") && e.contains("vehicle.preset = 1 (Kmou)"), "{e}");
        let e = vehicle_mismatch(m, own, &PlantVehicle { preset: 1, wing_case: 5, tag: own ^ 1 }).unwrap();
        assert!(e.contains("wing case 5") && e.contains("wing case 1"), "{e}");
        let e = vehicle_mismatch(m, own, &PlantVehicle { preset: 1, wing_case: 1, tag: own ^ 1 }).unwrap();
        assert!(e.contains(&format!("vehicle.tag = {}", own ^ 1)) && e.contains(&format!("tag {own}")), "{e}");
    }

    #[test]
    fn the_committed_model_description_is_the_variable_table() {
        let committed = include_str!("../modelDescription.xml");
        assert!(
            committed == AutopilotSlave::model().xml(),
            "fmu/autopilot/modelDescription.xml differs from the variable table; regenerate it with\n  \
             cargo run -p glider-autopilot --bin gen-autopilot-description > fmu/autopilot/modelDescription.xml"
        );
    }
}
