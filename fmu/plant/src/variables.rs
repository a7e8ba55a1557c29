//! The FMU's variable table: ONE source of truth for modelDescription.xml (generated from it by
//! `gen-model-description`; `fmu/tests/fmi_description.rs` fails on any drift), the value
//! references, the set/get bindings to [`Config`] /
//! [`Inputs`] / [`Outputs`], the bounds and the
//! units. The GUID is a hash of the generated description, so it changes with the interface.
//!
//! Value references: outputs from 1, inputs from 200, parameters from 1000, calculated
//! parameters from 3000, each in table order. Integer codes of enum-like parameters are listed in
//! each description. Optional values (`None` in the config) read the value the plant uses until
//! the host sets them; only `envelope.max_depth` keeps `0 = the mode's default depth`.

use crate::config::autopilot::BuoyancyCommand;
use crate::fmi::GliderSlave;
use crate::model::*;
use crate::physics::currents::PROFILE_MAX;
use crate::physics::roll_actuator::RollKind;
use crate::physics::seawater::TABLE_MAX;
use fmi2_export::*;

type S = GliderSlave;
type Get = fn(&S) -> f64;
type Set = fn(&mut S, f64);

const DEG: f64 = 180.0 / std::f64::consts::PI;
/// The tool name of the runner's annotations (docs/fmu/README.md, "Undefined outputs and failed
/// missions").
const RUNNER_TOOL: &str = "fmu-runner";

/// The largest roll-actuator travel the configuration accepts (a rotation of 3.2 rad; a shift
/// takes at most 1 m) and the largest rudder travel, rad ([`crate::config::lateral::resolve`]):
/// the range of `control.roll` and `control.rudder`, so that a command within any vehicle's
/// travel is taken and one beyond this vehicle's travel is clamped by the servo law.
const ROLL_TRAVEL_MAX: f64 = 3.2;
const RUDDER_TRAVEL_MAX: f64 = 0.8;

/// The units used in the table: SI, angles in rad with display unit deg.
fn units() -> Vec<Unit> {
    //            kg  m  s  A  K mol cd rad
    vec![
        Unit::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]).with_display("deg", DEG, 0.0),
        Unit::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]).with_display("deg/s", DEG, 0.0),
        Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
        Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
        Unit::si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
        Unit::si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
        Unit::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
        Unit::si("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
        Unit::si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
        Unit::si("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
        Unit::si("m3", [0, 3, 0, 0, 0, 0, 0, 0]).with_display("mL", 1e6, 0.0),
        Unit::si("m3/s", [0, 3, -1, 0, 0, 0, 0, 0]).with_display("mL/s", 1e6, 0.0),
        Unit::si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
        Unit::si("N.s2/m2", [1, -1, 0, 0, 0, 0, 0, 0]),
        Unit::si("N.m.s", [1, 2, -1, 0, 0, 0, 0, 0]),
        Unit::si("N.m.s2", [1, 2, 0, 0, 0, 0, 0, 0]),
        Unit::si("N.s2", [1, 1, 0, 0, 0, 0, 0, 0]),
        Unit::si("N.s2/m", [1, 0, 0, 0, 0, 0, 0, 0]),
        Unit::si("N.s3/m", [1, 0, 1, 0, 0, 0, 0, 0]),
        Unit::si("Pa", [1, -1, -2, 0, 0, 0, 0, 0]).with_display("MPa", 1e-6, 0.0).with_display("dbar", 1e-4, 0.0),
        Unit::si("1/Pa", [-1, 1, 2, 0, 0, 0, 0, 0]),
        Unit::si("1/K", [0, 0, 0, 0, -1, 0, 0, 0]),
        // kelvin = degC + 273.15, as the Ocean FMU declares it (a master converting units needs the offset)
        Unit { name: "degC", base: [0, 0, 0, 0, 1, 0, 0, 0], factor: 1.0, offset: 273.15, display: vec![] },
        Unit::si("W", [1, 2, -3, 0, 0, 0, 0, 0]),
        Unit::si("J", [1, 2, -2, 0, 0, 0, 0, 0]).with_display("kJ", 1e-3, 0.0),
        Unit::si("m/J", [-1, -1, 2, 0, 0, 0, 0, 0]),
        Unit::si("g/kg", [0, 0, 0, 0, 0, 0, 0, 0]),
        Unit::si("m/rad", [0, 1, 0, 0, 0, 0, 0, -1]),
        Unit::si("m/(rad.s)", [0, 1, -1, 0, 0, 0, 0, -1]),
        Unit::si("m.s/rad", [0, 1, 1, 0, 0, 0, 0, -1]),
        Unit::si("mL/m2", [0, -2, 0, 0, 0, 0, 0, 0]),
        Unit::si("mL/m", [0, -1, 0, 0, 0, 0, 0, 0]),
        // geographic coordinates, in degrees (1 deg = pi/180 rad)
        Unit { factor: 1.0 / DEG, ..Unit::si("deg", [0, 0, 0, 0, 0, 0, 0, 1]) },
    ]
}

pub fn model_info() -> ModelInfo {
    ModelInfo {
        model_name: "Glider",
        model_identifier: "Glider",
        description: "Underwater glider in three dimensions (Leonard-Graver equations with a servo-positioned movable mass \
                      that also rolls the vehicle, a rudder, lateral hydrodynamics), \
                      buoyancy engines (oil bladder, piston, water pump), depth-dependent sea water and hull compression, \
                      currents, built-in CGSM/HGSM autopilot and energy model. Default: Petrel-L, CGSM to 1000 m.",
        author: "glider-suite contributors",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT OR Apache-2.0",
        generation_tool: "glider gen-model-description (fmi2-export)",
        units: units(),
        log_categories: vec![],
        // One Petrel-L CGSM 1000 m cycle takes a little over 4 h with the physical sign of the
        // hull-compression buoyancy (docs/physics.md §2).
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 15000.0, tolerance: None, step_size: 1.0 },
    }
}

/// Table builder: assigns value references per group in table order.
struct T {
    vars: Vec<Variable<S>>,
    next_out: u32,
    next_in: u32,
    next_par: u32,
    next_calc: u32,
}

fn opt_get(v: Option<f64>) -> f64 {
    v.unwrap_or(0.0)
}
fn opt_set(v: f64) -> Option<f64> {
    (v != 0.0).then_some(v)
}

#[derive(Clone, Copy)]
struct R {
    unit: Option<&'static str>,
    display: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
}
const fn u(unit: &'static str) -> R {
    R { unit: Some(unit), display: None, min: None, max: None }
}
const NOUNIT: R = R { unit: None, display: None, min: None, max: None };
impl R {
    const fn disp(mut self, d: &'static str) -> R {
        self.display = Some(d);
        self
    }
    const fn range(mut self, min: f64, max: f64) -> R {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    const fn min(mut self, min: f64) -> R {
        self.min = Some(min);
        self
    }
    const fn max(mut self, max: f64) -> R {
        self.max = Some(max);
        self
    }
}

impl T {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: &str,
        vr: u32,
        desc: &str,
        c: Causality,
        var: Variability,
        init: Option<Initial>,
        kind: Kind<S>,
    ) {
        let deps = if c == Causality::Output { Deps::On(vec![]) } else { Deps::All };
        self.vars.push(Variable {
            name: name.to_string(),
            value_reference: vr,
            description: desc.to_string(),
            causality: c,
            variability: var,
            initial: init,
            kind,
            dependencies: deps,
            annotations: Vec::new(),
        });
    }
    /// The last variable's value is defined only where the Integer or Boolean output `by` is
    /// non-zero (the runner's convention, docs/fmu/README.md "Undefined outputs and failed missions").
    fn defined_when(&mut self, by: &str) {
        let v = self.vars.last_mut().expect("a variable to annotate");
        v.annotations.push((RUNNER_TOOL, format!(r#"<DefinedWhen variable="{by}"/>"#)));
    }
    /// The last variable, a Boolean output, is true when the mission cannot be completed: a
    /// master following the convention fails the case there.
    fn fails_case(&mut self) {
        let v = self.vars.last_mut().expect("a variable to annotate");
        v.annotations.push((RUNNER_TOOL, "<FailsCase/>".into()));
    }
    fn real_kind(r: R, get: Get, set: Option<Set>) -> Kind<S> {
        Kind::Real { get, set, min: r.min, max: r.max, unit: r.unit, display_unit: r.display }
    }
    /// A fixed Real parameter.
    fn par(&mut self, name: &str, desc: &str, r: R, get: Get, set: Set) {
        let vr = self.next_par;
        self.next_par += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Self::real_kind(r, get, Some(set)),
        );
    }
    fn ipar(&mut self, name: &str, desc: &str, min: i32, max: i32, get: fn(&S) -> i32, set: fn(&mut S, i32)) {
        let vr = self.next_par;
        self.next_par += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Kind::Integer { get, set: Some(set), min: Some(min), max: Some(max) },
        );
    }
    fn bpar(&mut self, name: &str, desc: &str, get: fn(&S) -> bool, set: fn(&mut S, bool)) {
        let vr = self.next_par;
        self.next_par += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Kind::Boolean { get, set: Some(set) },
        );
    }
    fn input(&mut self, name: &str, desc: &str, r: R, get: Get, set: Set) {
        let vr = self.next_in;
        self.next_in += 1;
        self.push(name, vr, desc, Causality::Input, Variability::Continuous, None, Self::real_kind(r, get, Some(set)));
    }
    fn binput(&mut self, name: &str, desc: &str, get: fn(&S) -> bool, set: fn(&mut S, bool)) {
        let vr = self.next_in;
        self.next_in += 1;
        self.push(name, vr, desc, Causality::Input, Variability::Discrete, None, Kind::Boolean { get, set: Some(set) });
    }
    fn out(&mut self, name: &str, desc: &str, r: R, get: Get) {
        let vr = self.next_out;
        self.next_out += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            Self::real_kind(r, get, None),
        );
    }
    fn iout(&mut self, name: &str, desc: &str, get: fn(&S) -> i32) {
        let vr = self.next_out;
        self.next_out += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
            Kind::Integer { get, set: None, min: None, max: None },
        );
    }
    fn bout(&mut self, name: &str, desc: &str, get: fn(&S) -> bool) {
        let vr = self.next_out;
        self.next_out += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
            Kind::Boolean { get, set: None },
        );
    }
    fn calc(&mut self, name: &str, desc: &str, r: R, get: Get) {
        let vr = self.next_calc;
        self.next_calc += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            Self::real_kind(r, get, None),
        );
    }
    fn icalc(&mut self, name: &str, desc: &str, get: fn(&S) -> i32) {
        let vr = self.next_calc;
        self.next_calc += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            Kind::Integer { get, set: None, min: None, max: None },
        );
    }
    fn bcalc(&mut self, name: &str, desc: &str, get: fn(&S) -> bool) {
        let vr = self.next_calc;
        self.next_calc += 1;
        self.push(
            name,
            vr,
            desc,
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            Kind::Boolean { get, set: None },
        );
    }
}

/// Getter/setter pairs for element `I` of a fixed-size config array.
macro_rules! indexed {
    ($t:expr, $name:literal, $desc:literal, $r:expr, $max:expr, $($field:ident).+) => {
        indexed!($t, $name, $desc, $r, $max, "breakpoint", $($field).+)
    };
    ($t:expr, $name:literal, $desc:literal, $r:expr, $max:expr, $row:literal, $($field:ident).+) => {{
        fn get<const I: usize>(s: &S) -> f64 { s.config.$($field).+[I] }
        fn set<const I: usize>(s: &mut S, v: f64) { s.config.$($field).+[I] = v; }
        let pairs: [(Get, Set); 16] = [
            (get::<0>, set::<0>), (get::<1>, set::<1>), (get::<2>, set::<2>), (get::<3>, set::<3>),
            (get::<4>, set::<4>), (get::<5>, set::<5>), (get::<6>, set::<6>), (get::<7>, set::<7>),
            (get::<8>, set::<8>), (get::<9>, set::<9>), (get::<10>, set::<10>), (get::<11>, set::<11>),
            (get::<12>, set::<12>), (get::<13>, set::<13>), (get::<14>, set::<14>), (get::<15>, set::<15>),
        ];
        for (i, (g, s)) in pairs.into_iter().take($max).enumerate() {
            $t.par(&format!(concat!($name, "[{}]"), i + 1), &format!(concat!($desc, " (", $row, " {})"), i + 1), $r, g, s);
        }
    }};
}

/// `vehicle.preset`: the configuration becomes `Config::for_preset` (the preset's water model,
/// solver step and vehicle), then every parameter the host has set explicitly (tracked by value
/// reference, whatever its value) is applied again, through the same table.
fn set_preset(s: &mut S, code: i32) {
    let preset = Preset::from_code(code).unwrap_or_default();
    let mut fresh = s.clone();
    fresh.config = Config::for_preset(preset);
    for v in &<S as fmi2_export::Fmi2Slave>::model().variables {
        if v.causality != Causality::Parameter
            || v.name == "vehicle.preset"
            || !s.explicit.contains(v.kind.base_type(), v.value_reference)
        {
            continue;
        }
        match v.kind {
            Kind::Real { get, set: Some(set), .. } => set(&mut fresh, get(s)),
            Kind::Integer { get, set: Some(set), .. } => set(&mut fresh, get(s)),
            Kind::Boolean { get, set: Some(set) } => set(&mut fresh, get(s)),
            Kind::String { get, set: Some(set) } => set(&mut fresh, get(s)),
            _ => {}
        }
    }
    s.config = fresh.config;
}

/// The vehicle the preset (and wing case) of `s` resolves to, before the host's overrides.
fn preset_vehicle(s: &S) -> crate::vehicles::Vehicle {
    let v = &s.config.vehicle;
    crate::vehicles::Vehicle::preset(v.preset, v.wing_case)
        .or_else(|| crate::vehicles::Vehicle::preset(v.preset, 1))
        .expect("every preset resolves with wing case 1")
}

/// The lateral constants, roll actuator and rudder of the preset of `s`, before the host's
/// overrides.
fn preset_lateral(s: &S) -> crate::vehicles::lateral::Lateral {
    crate::vehicles::lateral::of(s.config.vehicle.preset, &preset_vehicle(s))
}

/// Every engine constant as the plant takes it from the configuration of `s`
/// ([`crate::config::engine::resolve`]).
fn engine_values(s: &S) -> crate::config::engine::EngineValues {
    crate::config::engine::values(&s.config)
}

/// Every variable of the FMU, in the order of modelDescription.xml.
pub fn variables() -> Vec<Variable<S>> {
    let mut t = T { vars: Vec::new(), next_out: 1, next_in: 200, next_par: 1000, next_calc: 3000 };
    let t = &mut t;

    // ---- independent variable
    t.vars.push(Variable {
        name: "time".into(),
        value_reference: 0,
        description: "Simulation time".into(),
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            get: |s| s.start_time_s + s.out.time_s,
            set: None,
            min: None,
            max: None,
            unit: Some("s"),
            display_unit: None,
        },
        dependencies: Deps::All,
        annotations: Vec::new(),
    });

    // ---- outputs
    t.out(
        "position.x",
        "North position over ground (inertial x; the position along the track while the glider flies in the vertical plane)",
        u("m"),
        |s| s.out.x_m,
    );
    t.out("depth", "Depth z (positive down)", u("m"), |s| s.out.depth_m);
    t.out("attitude.pitch", "Pitch angle theta (positive nose up)", u("rad").disp("deg"), |s| s.out.pitch_rad);
    t.out("attitude.pitch_rate", "Pitch rate q", u("rad/s").disp("deg/s"), |s| s.out.pitch_rate_rad_s);
    t.out("flow.speed", "Speed relative to the water |v|", u("m/s"), |s| s.out.speed_m_s);
    t.out("flow.angle_of_attack", "Angle of attack alpha = atan2(v3, v1)", u("rad").disp("deg"), |s| s.out.alpha_rad);
    t.out(
        "flow.glide_angle",
        "Glide-path angle relative to the water xi = theta - alpha (negative in a dive)",
        u("rad").disp("deg"),
        |s| s.out.glide_angle_rad,
    );
    t.out("velocity.vertical", "dz/dt over ground (positive down)", u("m/s"), |s| s.out.vertical_speed_m_s);
    t.out("velocity.horizontal", "dx/dt over ground (north)", u("m/s"), |s| s.out.horizontal_speed_m_s);
    t.out("buoyancy.net", "Net buoyancy -m0 g (positive = buoyant)", u("N"), |s| s.out.net_buoyancy_n);
    t.out("engine.state", "Buoyancy-engine state in the engine unit: oil bladder m3 of external oil, piston m of displacement, water pump kg of ballast water", NOUNIT, |s| s.out.engine_state);
    t.out("engine.offset", "Buoyancy-engine state relative to surface neutral, engine unit", NOUNIT, |s| {
        s.out.engine_offset
    });
    t.out("movable_mass.position", "Movable-mass position r_p1 (body x1)", u("m"), |s| s.out.movable_mass_m);
    t.out("movable_mass.command", "Movable-mass position command in force", u("m"), |s| s.out.movable_mass_cmd_m);
    t.out("env.density", "Sea-water density at the glider's depth", u("kg/m3"), |s| s.out.density_kg_m3);
    t.out("env.temperature", "Sea-water temperature at the glider's depth", u("degC"), |s| s.out.temperature_c);
    t.out("env.pressure", "Absolute pressure at the glider's depth", u("Pa").disp("dbar"), |s| s.out.pressure_pa);
    t.out("current.x", "Water current at the glider, inertial x north (profile + input)", u("m/s"), |s| {
        s.out.current_x_m_s
    });
    t.out("current.z", "Water current at the glider, inertial z (positive down; profile + input)", u("m/s"), |s| {
        s.out.current_z_m_s
    });
    t.out("power.drag", "Drag power D*V", u("W"), |s| s.out.drag_power_w);
    t.out("power.pump", "Electrical power of the pump (oil-bladder pump, piston motor or water pump)", u("W"), |s| {
        s.out.pump_power_w
    });
    t.out("power.valve", "Electrical power of the solenoid valve", u("W"), |s| s.out.valve_power_w);
    t.out("power.movable_mass", "Electrical power of the movable-mass shifter (along x1)", u("W"), |s| {
        s.out.movable_mass_power_w
    });
    t.out("energy.pump", "Energy used by the pump since the start", u("J").disp("kJ"), |s| s.out.energy_pump_j);
    t.out("energy.valve", "Energy used by the valve since the start", u("J").disp("kJ"), |s| s.out.energy_valve_j);
    t.out(
        "energy.movable_mass",
        "Attitude energy since the start: the movable-mass shifter's, the roll actuator's and the rudder's (power.movable_mass + power.roll_actuator + power.rudder), or energy.attitude_per_cycle per cycle",
        u("J").disp("kJ"),
        |s| s.out.energy_movable_mass_j,
    );
    t.out("energy.hotel", "Energy used by sensors and control (hotel load) since the start", u("J").disp("kJ"), |s| {
        s.out.energy_hotel_j
    });
    t.out(
        "energy.communication",
        "Energy used by communication at the surface since the start",
        u("J").disp("kJ"),
        |s| s.out.energy_communication_j,
    );
    t.out("energy.total", "Total energy used since the start", u("J").disp("kJ"), |s| s.out.energy_total_j);
    t.out(
        "cycle.range",
        "Horizontal range of the last completed cycle: the signed displacement along the track (negative when a current sets the glider back), surface drift included",
        u("m"),
        |s| s.out.cycle_range_m,
    );
    t.defined_when("cycle.count");
    t.out("cycle.energy", "Energy of the last completed cycle", u("J").disp("kJ"), |s| s.out.cycle_energy_j);
    t.defined_when("cycle.count");
    t.out("cycle.time", "Duration of the last completed cycle", u("s"), |s| s.out.cycle_time_s);
    t.defined_when("cycle.count");
    t.out(
        "range_per_energy",
        "Figure of merit range/energy of the last completed cycle (seed 000 objective), signed like cycle.range",
        u("m/J"),
        |s| s.out.range_per_energy_m_j,
    );
    t.defined_when("cycle.count");
    t.iout("phase", "Autopilot phase: 0 external, 1 communication, 2 vent, 3 dive, 4 pump, 5 climb, 6 mission complete, 7 steady glide, 8 waiting for the GPS fix at the surface of a route", |s| s.out.phase);
    t.iout("cycle.count", "Completed cycles of every kind", |s| s.out.cycle_count);
    t.iout(
        "cycle.kind",
        "Kind of the last completed cycle: 0 none yet, 1 surface to surface (CGSM), 2 HGSM descent (surface -> bottom -> top depth), 3 HGSM yo-yo (top -> bottom -> top), 4 HGSM surfacing (top -> bottom -> surface, with the communication there)",
        |s| s.out.cycle_kind,
    );
    for (kind, what, rng, en, tm, rpe) in [
        (
            "yoyo",
            "the last completed HGSM yo-yo (top -> bottom -> top depth)",
            (|s: &S| s.out.yoyo.range_m) as Get,
            (|s: &S| s.out.yoyo.energy_j) as Get,
            (|s: &S| s.out.yoyo.time_s) as Get,
            (|s: &S| s.out.yoyo_range_per_energy_m_j) as Get,
        ),
        (
            "surfacing",
            "the last completed HGSM surfacing leg (top -> bottom -> surface, communication included)",
            |s: &S| s.out.surfacing.range_m,
            |s: &S| s.out.surfacing.energy_j,
            |s: &S| s.out.surfacing.time_s,
            |s: &S| s.out.surfacing_range_per_energy_m_j,
        ),
        (
            "descent",
            "the last completed HGSM descent leg (surface -> bottom -> top depth)",
            |s: &S| s.out.descent.range_m,
            |s: &S| s.out.descent.energy_j,
            |s: &S| s.out.descent.time_s,
            |s: &S| s.out.descent_range_per_energy_m_j,
        ),
    ] {
        let count = format!("{kind}.count");
        t.out(&format!("{kind}.range"), &format!("Range (signed) of {what}"), u("m"), rng);
        t.defined_when(&count);
        t.out(&format!("{kind}.energy"), &format!("Energy of {what}"), u("J").disp("kJ"), en);
        t.defined_when(&count);
        t.out(&format!("{kind}.time"), &format!("Duration of {what}"), u("s"), tm);
        t.defined_when(&count);
        t.out(&format!("{kind}.range_per_energy"), &format!("Range per energy of {what}"), u("m/J"), rpe);
        t.defined_when(&count);
    }
    t.out(
        "deployment.range_per_energy",
        "Range per energy of one deployment: CGSM the last cycle; HGSM a descent leg, autopilot.deployment_yoyos yo-yos and a surfacing leg, from the last completed leg of each kind (defined once each has been flown: deployment.complete)",
        u("m/J"),
        |s| s.out.deployment_range_per_energy_m_j,
    );
    t.defined_when("deployment.complete");
    t.bout("stalled", "A stall (no vertical progress) has been detected: the mission cannot be completed", |s| {
        s.out.stalled
    });
    t.fails_case();
    t.iout("descent.count", "Completed HGSM descent legs (the descent.* outputs are defined from the first)", |s| {
        s.out.descent_count
    });
    t.iout("yoyo.count", "Completed HGSM yo-yos (the yoyo.* outputs are defined from the first)", |s| s.out.yoyo_count);
    t.iout(
        "surfacing.count",
        "Completed HGSM surfacing legs (the surfacing.* outputs are defined from the first)",
        |s| s.out.surfacing_count,
    );
    t.bout(
        "deployment.complete",
        "Every leg of one deployment has been flown (deployment.range_per_energy is defined)",
        |s| s.out.deployment_complete,
    );
    // three-dimensional flight (appended: the value references of the vertical plane's stay)
    t.out("position.y", "East position over ground (inertial y)", u("m"), |s| s.out.y_m);
    t.out("attitude.roll", "Roll angle phi (positive starboard wing down)", u("rad").disp("deg"), |s| s.out.roll_rad);
    t.out(
        "attitude.heading",
        "Heading psi, clockwise from north; accumulates over turns (not wrapped)",
        u("rad").disp("deg"),
        |s| s.out.heading_rad,
    );
    t.out("attitude.roll_rate", "Roll rate p (body x1)", u("rad/s").disp("deg/s"), |s| s.out.roll_rate_rad_s);
    t.out("attitude.yaw_rate", "Yaw rate r (body x3)", u("rad/s").disp("deg/s"), |s| s.out.yaw_rate_rad_s);
    t.out(
        "attitude.turn_rate",
        "Rate of change of the heading dpsi/dt (positive turning to starboard)",
        u("rad/s").disp("deg/s"),
        |s| s.out.turn_rate_rad_s,
    );
    t.out(
        "flow.sideslip",
        "Sideslip angle beta = asin(v2 / |v|) (positive: the water comes from starboard)",
        u("rad").disp("deg"),
        |s| s.out.sideslip_rad,
    );
    t.out("flow.sway", "Sway velocity v2 relative to the water (body x2, toward starboard)", u("m/s"), |s| {
        s.out.sway_m_s
    });
    t.out(
        "flow.side_force",
        "Hydrodynamic side force (sideslip and rudder), along the flow frame's side axis",
        u("N"),
        |s| s.out.side_force_n,
    );
    t.out("velocity.over_ground", "Horizontal speed over ground |(dx/dt, dy/dt)|", u("m/s"), |s| {
        s.out.speed_over_ground_m_s
    });
    t.out(
        "velocity.course",
        "Course over ground atan2(dy/dt, dx/dt), clockwise from north, in (-pi, pi] (0 at rest)",
        u("rad").disp("deg"),
        |s| s.out.course_over_ground_rad,
    );
    t.out(
        "roll_actuator.position",
        "Roll-actuator position: rotation of the movable mass about x1 in rad (vehicle.roll_kind = 0; positive carries the mass to port, rolling port wing down) or its lateral shift r_p2 in m (vehicle.roll_kind = 1; positive to starboard)",
        NOUNIT,
        |s| s.out.roll_actuator,
    );
    t.out(
        "roll_actuator.command",
        "Roll-actuator command in force: control.roll of the last step clamped to +-vehicle.roll_travel (unit as roll_actuator.position); it differs from control.roll when the command is beyond the travel",
        NOUNIT,
        |s| s.out.roll_cmd,
    );
    t.out("rudder.angle", "Rudder angle (positive turns the nose to starboard)", u("rad").disp("deg"), |s| {
        s.out.rudder_rad
    });
    t.out(
        "rudder.command",
        "Rudder command in force: control.rudder of the last step clamped to +-vehicle.rudder_travel (0 on a vehicle without a rudder)",
        u("rad").disp("deg"),
        |s| s.out.rudder_cmd_rad,
    );
    t.out("current.y", "Water current at the glider, inertial y east (profile + input)", u("m/s"), |s| {
        s.out.current_y_m_s
    });
    t.out(
        "power.roll_actuator",
        "Electrical power of the roll actuator (booked in energy.movable_mass)",
        u("W"),
        |s| s.out.roll_power_w,
    );
    t.out("power.rudder", "Electrical power of the rudder servo (booked in energy.movable_mass)", u("W"), |s| {
        s.out.rudder_power_w
    });
    t.out(
        "heading.gain",
        "Heading loop (designed when control.heading_hold is first set, docs/physics.md §17): roll-actuator command per rad of heading error in the glide flown (dive: nose down), in the roll actuator's unit per rad; 0 before the design",
        NOUNIT,
        |s| s.out.heading_gain,
    );
    t.out(
        "heading.turn_gain",
        "Heading loop: the steady turn rate per unit of roll setting at the straight glide flown (dive or climb), the plant's own spirals; its sign says which way the roll turns the vehicle; 0 before the design",
        NOUNIT,
        |s| s.out.heading_turn_gain,
    );
    t.iout(
        "nav.active",
        "Route: the active waypoint, counted from 0 (nav.count once every one is reached; 0 without a route)",
        |s| s.out.nav_active,
    );
    t.out(
        "nav.distance",
        "Route: horizontal distance to the active waypoint (0 without a route or once it is done)",
        u("m"),
        |s| s.out.nav_distance_m,
    );
    t.out(
        "nav.cross_track",
        "Route: signed distance from the leg to the active waypoint, positive to starboard of it (0 without a route or once it is done)",
        u("m"),
        |s| s.out.nav_cross_track_m,
    );
    t.out(
        "heading.time_constant",
        "Heading loop: the time constant the heading closes on its setpoint with; 0 before the design",
        u("s"),
        |s| s.out.heading_time_constant_s,
    );
    t.out(
        "nav.dr_north",
        "Route: the vehicle's own position north (dead-reckoned under water from its velocity through the water and its current estimate; the GPS fix after a surfacing), docs/physics.md §18",
        u("m"),
        |s| s.out.nav_dr_north_m,
    );
    t.out("nav.dr_east", "Route: the vehicle's own position east (see nav.dr_north)", u("m"), |s| s.out.nav_dr_east_m);
    t.out(
        "nav.current_north",
        "Route: the depth-averaged current north estimated at the last GPS fix, from how far the fix was from the dead reckoning; 0 before the first fix",
        u("m/s"),
        |s| s.out.nav_current_north_m_s,
    );
    t.out(
        "nav.current_east",
        "Route: the estimated depth-averaged current east (see nav.current_north)",
        u("m/s"),
        |s| s.out.nav_current_east_m_s,
    );
    t.iout(
        "vehicle.preset_flown",
        "The vehicle flown: its preset's code (vehicle.preset as resolved), for a controller to check it is configured for the same vehicle",
        |s| s.out.vehicle_preset,
    );
    t.iout("vehicle.wing_case_flown", "The vehicle flown: its wing case (KMOU's seed-001 cases)", |s| {
        s.out.vehicle_wing_case
    });
    t.iout(
        "vehicle.tag",
        "The vehicle flown: a tag of its resolved constants (31 bits of FNV-1a over masses, hull, hydrodynamic and lateral coefficients, engine, shifter, roll actuator, rudder); the same vehicle, the same tag, as the Autopilot FMU resolves it from its preset",
        |s| s.out.vehicle_tag,
    );
    t.iout("nav.fix_count", "Route: GPS fixes taken (one at each surfacing, after gps.acquisition_time)", |s| {
        s.out.nav_fix_count
    });
    t.out("nav.fix_time", "Route: when the position was last known (the last GPS fix, or the start)", u("s"), |s| {
        s.out.nav_fix_time_s
    });
    t.out(
        "nav.worst_miss",
        "Route: the largest true horizontal distance from a waypoint at the moment the vehicle judged it reached by its own position (defined once nav.active > 0): the acceptance radius with exact navigation, more by the navigation's error",
        u("m"),
        |s| s.out.nav_worst_miss_m,
    );
    t.defined_when("nav.active");
    t.out(
        "nav.course",
        "Route: the course the line of sight asks for from the vehicle's own position (clockwise from north); 0 without a route or once it is done",
        u("rad").disp("deg"),
        |s| s.out.nav_course_rad,
    );
    t.out(
        "nav.ferry_angle",
        "Route: the course less the heading steered, the correction for the estimated current (0 with nav.current_correction false)",
        u("rad").disp("deg"),
        |s| s.out.nav_ferry_angle_rad,
    );
    t.out(
        "velocity.water_north",
        "Horizontal velocity through the water, north (the ground velocity less the current; 0 held at the surface): what a dead reckoning integrates",
        u("m/s"),
        |s| s.out.water_north_m_s,
    );
    t.out(
        "velocity.water_east",
        "Horizontal velocity through the water, east (see velocity.water_north)",
        u("m/s"),
        |s| s.out.water_east_m_s,
    );

    // ---- inputs
    t.input(
        "control.movable_mass",
        "Movable-mass position command r_p1, used in autopilot.mode = 0 (external) or 4 (guided); clamped to the travel",
        u("m").range(-1.0, 1.0),
        |s| s.inputs.movable_mass_cmd_m,
        |s, v| s.inputs.movable_mass_cmd_m = v,
    );
    t.input("control.buoyancy", "Buoyancy-engine command as offset from neutral at the surface in the engine's own unit and sense (oil bladder m3, + = buoyant; piston m, + = heavier; water pump kg, + = heavier; engine.kind_used says which), used in autopilot.mode = 0 or 4 with autopilot.buoyancy_command = 0; clamped to the engine limits. control.net_buoyancy is the same command in kg, one sign for every engine", NOUNIT, |s| s.inputs.buoyancy_cmd, |s, v| s.inputs.buoyancy_cmd = v);
    t.input(
        "current.added_x",
        "Current added on top of the profile, inertial x (all modes)",
        u("m/s").range(-5.0, 5.0),
        |s| s.inputs.current_add_x_m_s,
        |s, v| s.inputs.current_add_x_m_s = v,
    );
    t.input(
        "current.added_z",
        "Current added on top of the profile, inertial z positive down (all modes)",
        u("m/s").range(-1.0, 1.0),
        |s| s.inputs.current_add_z_m_s,
        |s, v| s.inputs.current_add_z_m_s = v,
    );
    t.binput(
        "control.pitch_hold",
        "The plant's pitch loop holds control.pitch on the movable mass, control.movable_mass its feed-forward (autopilot.mode = 0 or 4; the loop is designed for the mission in mode 4, autopilot.kp/ki/kd in mode 0)",
        |s| s.inputs.pitch_hold,
        |s, v| s.inputs.pitch_hold = v,
    );
    t.input(
        "control.pitch",
        "Pitch setpoint under control.pitch_hold (autopilot.mode = 0 or 4)",
        u("rad").range(-1.5, 1.5),
        |s| s.inputs.pitch_cmd_rad,
        |s, v| s.inputs.pitch_cmd_rad = v,
    );
    t.binput(
        "control.surface_hold",
        "Hold the vehicle at rest at the surface (autopilot.mode = 0 or 4): set, it stops the vehicle; cleared, it releases it at rest, at control.pitch under control.pitch_hold",
        |s| s.inputs.surface_hold,
        |s, v| s.inputs.surface_hold = v,
    );
    t.input(
        "control.communication_power",
        "Communication load, booked as communication energy (autopilot.mode = 0 or 4)",
        u("W").range(0.0, 1000.0),
        |s| s.inputs.communication_power_w,
        |s, v| s.inputs.communication_power_w = v,
    );
    // three-dimensional flight (appended). One roll input whose unit is the actuator's: the
    // plant has one roll actuator, of the kind vehicle.roll_kind, and one command for it.
    t.input(
        "control.roll",
        "Roll-actuator command in the actuator's unit: vehicle.roll_kind = 0 rotation of the movable mass in rad (positive carries it to port: port wing down), 1 lateral shift in m (positive to starboard: starboard wing down); all modes; clamped to +-vehicle.roll_travel (roll_actuator.command shows the command in force)",
        NOUNIT.range(-ROLL_TRAVEL_MAX, ROLL_TRAVEL_MAX),
        |s| s.inputs.roll_cmd,
        |s, v| s.inputs.roll_cmd = v,
    );
    t.input(
        "control.rudder",
        "Rudder command (positive turns the nose to starboard); all modes; clamped to +-vehicle.rudder_travel (rudder.command shows the command in force; a vehicle without a rudder has travel 0)",
        u("rad").disp("deg").range(-RUDDER_TRAVEL_MAX, RUDDER_TRAVEL_MAX),
        |s| s.inputs.rudder_cmd_rad,
        |s, v| s.inputs.rudder_cmd_rad = v,
    );
    t.input(
        "current.added_y",
        "Current added on top of the profile, inertial y east (all modes)",
        u("m/s").range(-5.0, 5.0),
        |s| s.inputs.current_add_y_m_s,
        |s, v| s.inputs.current_add_y_m_s = v,
    );
    t.binput(
        "control.heading_hold",
        "The plant's heading loop steers the roll actuator toward control.heading, in place of control.roll (all modes; designed for the vehicle when first set; refused with fmi2Error where no loop can be designed)",
        |s| s.inputs.heading_hold,
        |s, v| s.inputs.heading_hold = v,
    );
    t.input(
        "control.heading",
        "Heading setpoint under control.heading_hold (clockwise from north)",
        u("rad").disp("deg").range(-std::f64::consts::TAU, std::f64::consts::TAU),
        |s| s.inputs.heading_cmd_rad,
        |s, v| s.inputs.heading_cmd_rad = v,
    );

    // ---- parameters: vehicle
    t.ipar("vehicle.preset", "Vehicle preset: 0 Petrel-L (seed 000), 1 KMOU (seed 001), 2 SJTU lab glider (seed 002), 3 UTP (seed 004), 4 Leonard-Graver reference. Setting it applies the preset's natural water, solver step and constants; every parameter the host has set explicitly is kept, the others follow the preset", 0, 4,
        |s| s.config.vehicle.preset.code(), set_preset);
    t.ipar(
        "vehicle.wing_case",
        "Seed-001 wing case 1..8 (KMOU preset: hydrodynamic coefficient set)",
        1,
        8,
        |s| s.config.vehicle.wing_case as i32,
        |s, v| s.config.vehicle.wing_case = v as u8,
    );
    t.ipar(
        "vehicle.dynamics",
        "Equations of motion: 0 full (with the shifter's r_p1'' terms), 1 simplified (seed 001 eqs 22-24)",
        0,
        1,
        |s| s.config.dynamics as i32,
        |s, v| s.config.dynamics = if v == 1 { DynamicsKind::Simplified } else { DynamicsKind::Full },
    );
    // Vehicle constants: what a host reads is the value the plant uses — the override the host
    // set (any value, 0 included), else the preset's (docs/fmu/README.md, "Parameters").
    macro_rules! ov {
        ($name:literal, $desc:literal, $r:expr, $f:ident) => {
            ov!($name, $desc, $r, $f, |v: crate::vehicles::Vehicle| v.$f);
        };
        ($name:literal, $desc:literal, $r:expr, $f:ident, $pick:expr) => {
            t.par(
                concat!("vehicle.", $name),
                concat!($desc, " (the preset's value until set)"),
                $r,
                |s| s.config.vehicle.overrides.$f.unwrap_or_else(|| ($pick)(preset_vehicle(s))),
                |s, v| s.config.vehicle.overrides.$f = Some(v),
            );
        };
    }
    macro_rules! ovh {
        ($name:literal, $desc:literal, $r:expr, $f:ident) => {
            ov!($name, $desc, $r, $f, |v: crate::vehicles::Vehicle| v.hydro.$f);
        };
    }
    ov!("g", "Gravitational acceleration", u("m/s2").range(0.1, 30.0), g_m_s2);
    ov!("hull_mass", "Hull mass m_h", u("kg").range(0.0, 1e4), hull_mass_kg);
    ov!("movable_mass", "Movable mass m_mm", u("kg").range(0.0, 1e3), movable_mass_kg);
    ov!("trim_mass", "Fixed trim mass m_w", u("kg").range(0.0, 1e3), trim_mass_kg);
    ov!("trim_mass_r1", "Trim-mass position, body x1", u("m").range(-5.0, 5.0), trim_mass_r1_m);
    ov!("trim_mass_r3", "Trim-mass position, body x3", u("m").range(-1.0, 1.0), trim_mass_r3_m);
    ov!("added_mass_x1", "Added mass m_f1", u("kg").range(0.0, 1e4), added_mass_x1_kg);
    ov!("added_mass_x3", "Added mass m_f3", u("kg").range(0.0, 1e4), added_mass_x3_kg);
    ov!("inertia", "Pitch inertia J2 (hull + added)", u("kg.m2").range(0.0, 1e4), inertia_kg_m2);
    ov!("r_p3", "Movable-mass vertical offset r_p3", u("m").range(-1.0, 1.0), r_p3_m);
    ov!("hull_volume", "Hull volume at the surface V0", u("m3").disp("mL").range(0.0, 10.0), hull_volume_m3);
    ovh!("k_l0", "Lift coefficient K_L0", u("N.s2/m2"), k_l0);
    ovh!("k_l", "Lift coefficient K_L per rad", u("N.s2/m2"), k_l);
    ovh!(
        "k_d0",
        "Drag coefficient K_D0 of the preset hull (hull.shape scales its hull share)",
        u("N.s2/m2").min(0.0),
        k_d0
    );
    ovh!("k_d", "Drag coefficient K_D per rad2", u("N.s2/m2").min(0.0), k_d);
    ovh!("k_m0", "Pitch-moment coefficient K_M0", u("N.s2/m"), k_m0);
    ovh!("k_m", "Pitch-moment coefficient K_M per rad (stable hull: negative)", u("N.s2/m"), k_m);
    ovh!("k_q1", "Linear pitch damping K_q1 (constant part)", u("N.m.s"), k_q1);
    ovh!(
        "k_qv",
        "Speed-proportional pitch damping K_qV: moment K_qV V q (lifting surfaces, -K_L l^2)",
        u("N.s2"),
        k_qv
    );
    ovh!("k_q2", "Quadratic pitch damping K_q2", u("N.m.s2"), k_q2);
    ov!("shifter_travel", "Movable-mass travel (+-)", u("m").range(1e-4, 2.0), shifter_travel_m);
    ov!("shifter_speed", "Movable-mass maximum speed v_mm", u("m/s").range(0.0, 1.0), shifter_speed_m_s);
    ov!("shifter_tau", "Movable-mass smoothing time constant", u("s").range(0.0, 1e3), shifter_tau_s);
    ov!("shifter_power", "Movable-mass motor power while moving at v_mm", u("W").range(0.0, 1e3), shifter_power_w);

    // ---- parameters: buoyancy engine
    t.ipar(
        "engine.kind",
        "Buoyancy engine: 0 the preset's, 1 oil bladder (volume-varied), 2 piston ballast tank, 3 water ballast pump",
        0,
        3,
        |s| s.config.engine.kind as i32,
        |s, v| {
            s.config.engine.kind = match v {
                1 => EngineKind::OilBladder,
                2 => EngineKind::Piston,
                3 => EngineKind::WaterPump,
                _ => EngineKind::Preset,
            }
        },
    );
    // Engine constants: what a host reads is the value the plant uses — the host's once set (any
    // value the plant accepts, 0 included), else the vehicle's for the engine in use: its own
    // engine's, or the fitted engine's for an engine.kind of another kind (docs/physics.md §7).
    macro_rules! en {
        ($name:literal, $desc:literal, $r:expr, $f:ident) => {
            t.par(
                concat!("engine.", $name),
                concat!($desc, " (the vehicle's value for the engine in use until set)"),
                $r,
                |s| engine_values(s).$f,
                |s, v| s.config.engine.$f = Some(v),
            );
        };
    }
    // The ballast amounts read what the autopilot uses: the host's once set, else the preset's
    // (the surfacing climb: the climb ballast's).
    t.par(
        "engine.dive_ballast",
        "Dive ballast from neutral (seed 000 m_b1), engine unit: oil bladder m3 (1 g of seed-000 oil = 1e-6 m3), piston m, water pump kg (the preset's value until set)",
        NOUNIT.min(0.0),
        |s| s.config.engine.dive_ballast.unwrap_or_else(|| preset_vehicle(s).dive_ballast),
        |s, v| s.config.engine.dive_ballast = Some(v),
    );
    t.par(
        "engine.climb_ballast",
        "Climb ballast from neutral (seed 000 m_b2), engine unit as engine.dive_ballast (the preset's value until set)",
        NOUNIT.min(0.0),
        |s| s.config.engine.climb_ballast.unwrap_or_else(|| preset_vehicle(s).climb_ballast),
        |s, v| s.config.engine.climb_ballast = Some(v),
    );
    t.par(
        "engine.surfacing_ballast",
        "HGSM: ballast of the climb that surfaces, lighter than neutral at the surface by this amount (engine.climb_ballast until set); the yo-yo climbs are referenced to neutral at the top depth; negative leaves the glider heavy at the surface",
        NOUNIT,
        |s| {
            let climb = s.config.engine.climb_ballast.unwrap_or_else(|| preset_vehicle(s).climb_ballast);
            s.config.engine.surfacing_ballast.unwrap_or(climb)
        },
        |s, v| s.config.engine.surfacing_ballast = Some(v),
    );
    en!(
        "state_min",
        "Lower engine-state limit, engine unit (absolute; the piston's is -engine.state_max)",
        NOUNIT,
        state_min
    );
    en!("state_max", "Upper engine-state limit, engine unit (absolute; the piston's stroke)", NOUNIT, state_max);
    en!(
        "valve_flow",
        "Oil-bladder valve flow (seed 000: 24 mL/s)",
        u("m3/s").disp("mL/s").range(0.0, 1.0),
        valve_flow_m3_s
    );
    en!("valve_power", "Oil-bladder valve power (seed 000: 5 W)", u("W").range(0.0, 1e3), valve_power_w);
    en!("pump_flow", "Water-pump flow", u("m3/s").disp("mL/s").range(0.0, 1.0), pump_flow_m3_s);
    en!(
        "pump_power",
        "Water-pump fixed power P_0 (at full flow, no head), or on a piston its motor power at full speed",
        u("W").range(0.0, 1e4),
        pump_power_w
    );
    en!("piston_speed", "Piston speed", u("m/s").range(0.0, 1.0), piston_speed_m_s);
    en!(
        "piston_mass_per_stroke",
        "Piston tank rho*pi*r^2 (seed 001: 17.67 kg/m)",
        u("kg/m").range(0.0, 1e3),
        piston_mass_per_stroke_kg_m
    );
    en!("piston_mass", "Piston mass m_p", u("kg").range(0.0, 1e3), piston_mass_kg);
    en!("piston_r1", "Piston rest position r_pi, body x1", u("m").range(-5.0, 5.0), piston_r1_m);
    en!(
        "piston_efficiency",
        "Piston drive efficiency of expelling water against the sea pressure",
        NOUNIT.range(0.01, 1.0),
        piston_efficiency
    );
    t.par(
        "engine.pump_efficiency",
        "Water-pump efficiency eta in (0, 1]: draining against the sea pressure draws P = P_0 + p Q / eta, taking water in only P_0 (designer: 0.5)",
        NOUNIT.range(0.0, 1.0),
        |s| s.config.engine.pump_efficiency,
        |s, v| s.config.engine.pump_efficiency = v,
    );
    en!("ballast_r1", "Ballast-water centre, body x1 (weight-varied engines)", u("m").range(-5.0, 5.0), ballast_r1_m);
    en!("ballast_r3", "Ballast-water centre, body x3 (weight-varied engines)", u("m").range(-5.0, 5.0), ballast_r3_m);
    en!("tau", "Smoothing time constant of the engine rate law", u("s").range(0.0, 1e4), tau_s);

    // ---- parameters: hull
    t.ipar("hull.shape", "Seed-003 hull shape: 0 Slocum-like, 1 exponents 1.7/1.7 (-6.8 % hull drag), 2 exponents 1.5/1.5 (-7.2 %); displacement is not re-derived", 0, 2,
        |s| s.config.hull.shape as i32, |s, v| s.config.hull.shape = v as u8);
    t.par(
        "hull.drag_share",
        "Share of K_D0 due to the hull alone (scaled by the shape's drag ratio)",
        NOUNIT.range(0.0, 1.0),
        |s| s.config.hull.hull_drag_share,
        |s, v| s.config.hull.hull_drag_share = v,
    );
    t.ipar("hull.compression", "Hull compression: 0 the preset's, 1 rigid, 2 seed-000 fit dV = r1 z^2 + r2 z, 3 generic V0 (1 - eps_p p + eps_T (T - T0))", 0, 3,
        |s| s.config.hull.compression as i32,
        |s, v| s.config.hull.compression = match v { 1 => CompressionKind::None, 2 => CompressionKind::Fit, 3 => CompressionKind::Generic, _ => CompressionKind::Preset });
    t.par(
        "hull.fit_r1",
        "Compression fit r1 (seed 000: -1.384e-4 mL/m2)",
        u("mL/m2"),
        |s| s.config.hull.fit_r1_ml_m2,
        |s, v| s.config.hull.fit_r1_ml_m2 = v,
    );
    t.par(
        "hull.fit_r2",
        "Compression fit r2 (seed 000: 0.386675 mL/m)",
        u("mL/m"),
        |s| s.config.hull.fit_r2_ml_m,
        |s, v| s.config.hull.fit_r2_ml_m = v,
    );
    t.par(
        "hull.eps_p",
        "Generic compressibility eps_p",
        u("1/Pa").range(-1e-8, 1e-8),
        |s| s.config.hull.eps_p_per_pa,
        |s, v| s.config.hull.eps_p_per_pa = v,
    );
    t.par(
        "hull.eps_t",
        "Generic thermal expansion eps_T",
        u("1/K").range(-1e-3, 1e-3),
        |s| s.config.hull.eps_t_per_k,
        |s, v| s.config.hull.eps_t_per_k = v,
    );
    t.par(
        "hull.t0",
        "Generic reference temperature T0",
        u("degC").range(-5.0, 50.0),
        |s| s.config.hull.t0_c,
        |s, v| s.config.hull.t0_c = v,
    );

    // ---- parameters: sea water
    t.ipar("env.water_model", "Sea water: 0 constant (env.constant_density, env.constant_temperature), 1 seed-000 South China Sea fits, 2 TEOS-10 depth table (env.table.*)", 0, 2,
        |s| s.config.water.kind as i32,
        |s, v| s.config.water.kind = match v { 0 => WaterKind::Constant, 2 => WaterKind::Teos10Table, _ => WaterKind::ScsFit });
    t.par(
        "env.constant_density",
        "Density of the constant water model",
        u("kg/m3").range(950.0, 1100.0),
        |s| s.config.water.density_kg_m3,
        |s, v| s.config.water.density_kg_m3 = v,
    );
    t.par(
        "env.constant_temperature",
        "Temperature of the constant water model",
        u("degC").range(-3.0, 40.0),
        |s| s.config.water.temperature_c,
        |s, v| s.config.water.temperature_c = v,
    );
    t.par(
        "env.fit_valid_to",
        "SCS fit: depth beyond which the fit is held (the fit's density peaks at 1000 m)",
        u("m").range(0.0, 1000.0),
        |s| s.config.water.fit_valid_to_m,
        |s, v| s.config.water.fit_valid_to_m = v,
    );
    t.ipar(
        "env.table.count",
        "TEOS-10 table: number of rows in use",
        0,
        TABLE_MAX as i32,
        |s| s.config.water.table_count as i32,
        |s, v| s.config.water.table_count = v.max(0) as usize,
    );
    indexed!(
        t,
        "env.table.depth",
        "TEOS-10 table depth (increasing)",
        u("m").range(0.0, 11000.0),
        TABLE_MAX,
        water.table_depth_m
    );
    indexed!(
        t,
        "env.table.temperature",
        "TEOS-10 table Conservative Temperature",
        u("degC").range(-3.0, 40.0),
        TABLE_MAX,
        water.table_temperature_c
    );
    indexed!(
        t,
        "env.table.salinity",
        "TEOS-10 table Absolute Salinity",
        u("g/kg").range(0.0, 42.0),
        TABLE_MAX,
        water.table_salinity_g_kg
    );

    // ---- parameters: currents
    t.ipar("current.kind", "Current model: 0 none, 1 uniform (current.uniform_*), 2 depth profile (current.depth[i], current.cx[i], current.cy[i], current.cz[i])", 0, 2,
        |s| s.config.current.kind as i32,
        |s, v| s.config.current.kind = match v { 1 => CurrentKind::Uniform, 2 => CurrentKind::Profile, _ => CurrentKind::None });
    t.par(
        "current.uniform_x",
        "Uniform current, inertial x (north)",
        u("m/s").range(-5.0, 5.0),
        |s| s.config.current.uniform_x_m_s,
        |s, v| s.config.current.uniform_x_m_s = v,
    );
    t.par(
        "current.uniform_z",
        "Uniform current, inertial z (positive down)",
        u("m/s").range(-1.0, 1.0),
        |s| s.config.current.uniform_z_m_s,
        |s, v| s.config.current.uniform_z_m_s = v,
    );
    t.ipar(
        "current.count",
        "Current profile: number of breakpoints in use",
        0,
        PROFILE_MAX as i32,
        |s| s.config.current.profile_count as i32,
        |s, v| s.config.current.profile_count = v.max(0) as usize,
    );
    indexed!(
        t,
        "current.depth",
        "Current profile depth (increasing)",
        u("m").range(0.0, 11000.0),
        PROFILE_MAX,
        current.profile_depth_m
    );
    indexed!(
        t,
        "current.cx",
        "Current profile inertial x (north) component",
        u("m/s").range(-5.0, 5.0),
        PROFILE_MAX,
        current.profile_cx_m_s
    );
    indexed!(
        t,
        "current.cz",
        "Current profile inertial z component (positive down)",
        u("m/s").range(-1.0, 1.0),
        PROFILE_MAX,
        current.profile_cz_m_s
    );

    // ---- parameters: autopilot and mission
    t.ipar("autopilot.mode", "Autopilot: 0 external (actuators follow control.*), 1 CGSM (seed 000), 2 HGSM (seed 000), 3 steady glide at the trim, 4 guided (actuators follow control.*, the plant set up for the mission as in CGSM: its pitch loop designed, a start at rest at neutral at the surface; for an autopilot FMU)", 0, 4,
        |s| match s.config.autopilot.mode { AutopilotMode::External => 0, AutopilotMode::Cgsm => 1, AutopilotMode::Hgsm => 2, AutopilotMode::SteadyGlide => 3, AutopilotMode::Guided => 4 },
        |s, v| s.config.autopilot.mode = match v { 0 => AutopilotMode::External, 2 => AutopilotMode::Hgsm, 3 => AutopilotMode::SteadyGlide, 4 => AutopilotMode::Guided, _ => AutopilotMode::Cgsm });
    // Mission amounts a preset carries: what a host reads is what the autopilot flies — the
    // host's value (any value the plant accepts) once set, else the preset's.
    macro_rules! ap {
        ($name:literal, $desc:literal, $r:expr, $f:ident, $pick:expr) => {
            t.par(
                concat!("autopilot.", $name),
                concat!($desc, " (the preset's value until set)"),
                $r,
                |s| s.config.autopilot.$f.unwrap_or_else(|| ($pick)(preset_vehicle(s))),
                |s, v| s.config.autopilot.$f = Some(v),
            );
        };
    }
    use crate::vehicles::Vehicle as V;
    ap!(
        "dive_pitch",
        "Dive pitch setpoint (negative)",
        u("rad").disp("deg").range(-1.5, -1e-3),
        dive_pitch_rad,
        |v: V| -v.pitch_rad
    );
    ap!(
        "climb_pitch",
        "Climb pitch setpoint (positive)",
        u("rad").disp("deg").range(1e-3, 1.5),
        climb_pitch_rad,
        |v: V| v.pitch_rad
    );
    ap!("dive_depth", "Target (bottom) depth of the dive", u("m").range(1.0, 11000.0), dive_depth_m, |v: V| v
        .dive_depth_m);
    ap!(
        "pump_start_above",
        "Start the climb ballast this far above the target depth (seed 000: 50 m)",
        u("m").range(0.0, 11000.0),
        pump_start_above_m,
        |v: V| v.pump_start_above_m
    );
    ap!("surface_depth", "The climb ends at depth <= this", u("m").range(0.0, 100.0), surface_depth_m, |v: V| v
        .surface_depth_m);
    t.par(
        "autopilot.hgsm_top_depth",
        "HGSM top depth (Petrel-L: 331 m, neutral there)",
        u("m").range(0.0, 11000.0),
        |s| s.config.autopilot.hgsm_top_depth_m,
        |s, v| s.config.autopilot.hgsm_top_depth_m = v,
    );
    t.par(
        "autopilot.hgsm_turn_margin",
        "HGSM: start the dive ballast this far below the top depth",
        u("m").range(0.0, 1000.0),
        |s| s.config.autopilot.hgsm_turn_margin_m,
        |s, v| s.config.autopilot.hgsm_turn_margin_m = v,
    );
    t.ipar(
        "autopilot.hgsm_yoyos",
        "HGSM: yo-yos between surfacings",
        1,
        1000,
        |s| s.config.autopilot.hgsm_yoyos as i32,
        |s, v| s.config.autopilot.hgsm_yoyos = v.max(0) as u32,
    );
    t.ipar(
        "autopilot.cycle_kind",
        "The cycle kind autopilot.max_cycles counts: 0 every completed cycle, else a cycle.kind code (1 surface to surface, 2 descent, 3 yo-yo, 4 surfacing)",
        0,
        4,
        |s| s.config.autopilot.count_kind.map_or(0, CycleKind::code),
        |s, v| s.config.autopilot.count_kind = CycleKind::from_code(v).filter(|k| *k != CycleKind::None),
    );
    t.ipar(
        "autopilot.deployment_yoyos",
        "Yo-yos of one HGSM deployment between surfacings, for deployment.range_per_energy (designer: 10)",
        0,
        100000,
        |s| s.config.autopilot.deployment_yoyos as i32,
        |s, v| s.config.autopilot.deployment_yoyos = v.max(0) as u32,
    );
    t.ipar(
        "autopilot.max_cycles",
        "Mission length in completed cycles of the kind autopilot.cycle_kind (0 = run on); the run ends where the last one ends, at the surface or at a yo-yo turn",
        0,
        100000,
        |s| s.config.autopilot.max_cycles as i32,
        |s, v| s.config.autopilot.max_cycles = v.max(0) as u32,
    );
    t.ipar(
        "autopilot.gains",
        "Pitch-PID gains: 0 designed for the vehicle from its linearised plant at initialisation (see pitch.kp etc.), 1 the given autopilot.kp/ki/kd",
        0,
        1,
        |s| s.config.autopilot.gains as i32,
        |s, v| {
            s.config.autopilot.gains = if v == 1 { GainSource::Given } else { GainSource::Designed }
        },
    );
    t.bpar(
        "autopilot.refuse_unstable",
        "Refuse at initialisation what the autopilot cannot fly (an unstable or non-recovering pitch loop; an open-loop unstable steady glide); false flies it anyway and the flight envelope ends the run",
        |s| s.config.autopilot.refuse_unstable,
        |s, v| s.config.autopilot.refuse_unstable = v,
    );
    t.par(
        "autopilot.kp",
        "Pitch PID proportional gain on the movable mass (used with autopilot.gains = 1)",
        u("m/rad").range(0.0, 10.0),
        |s| s.config.autopilot.kp_m_rad,
        |s, v| s.config.autopilot.kp_m_rad = v,
    );
    t.par(
        "autopilot.ki",
        "Pitch PID integral gain (used with autopilot.gains = 1)",
        u("m/(rad.s)").range(0.0, 10.0),
        |s| s.config.autopilot.ki_m_rad_s,
        |s, v| s.config.autopilot.ki_m_rad_s = v,
    );
    t.par(
        "autopilot.kd",
        "Pitch PID derivative gain (used with autopilot.gains = 1)",
        u("m.s/rad").range(0.0, 100.0),
        |s| s.config.autopilot.kd_m_s_rad,
        |s, v| s.config.autopilot.kd_m_s_rad = v,
    );
    t.par(
        "autopilot.stall_speed",
        "Stall detection: vertical speed below this...",
        u("m/s").range(0.0, 1.0),
        |s| s.config.autopilot.stall_speed_m_s,
        |s, v| s.config.autopilot.stall_speed_m_s = v,
    );
    t.par(
        "autopilot.stall_time",
        "...for longer than this",
        u("s").range(0.0, 1e6),
        |s| s.config.autopilot.stall_time_s,
        |s, v| s.config.autopilot.stall_time_s = v,
    );
    t.bpar(
        "autopilot.steady_glide_climb",
        "Steady-glide mode glides the climb instead of the dive",
        |s| s.config.autopilot.steady_glide_climb,
        |s, v| s.config.autopilot.steady_glide_climb = v,
    );

    // ---- parameters: energy
    t.par(
        "energy.sensor_power",
        "Hotel load: sensors + control (seed 000: 0.75 W sea trial, 0.2-3.4 W sweep)",
        u("W").range(0.0, 1000.0),
        |s| s.config.energy.sensor_power_w,
        |s, v| s.config.energy.sensor_power_w = v,
    );
    t.par(
        "energy.communication_energy",
        "Communication energy per surfacing (seed 000: 1.244 kJ)",
        u("J").disp("kJ").range(0.0, 1e7),
        |s| s.config.energy.communication_energy_j,
        |s, v| s.config.energy.communication_energy_j = v,
    );
    t.par(
        "energy.communication_time",
        "Communication time at the surface",
        u("s").range(0.0, 1e6),
        |s| s.config.energy.communication_time_s,
        |s, v| s.config.energy.communication_time_s = v,
    );
    t.ipar("energy.booking", "Buoyancy-engine energy booking: 0 physical (what is pumped and vented), 1 paper (seed 000: m_b1 through the valve, m_b2 through the pump)", 0, 1,
        |s| s.config.energy.booking as i32, |s, v| s.config.energy.booking = if v == 1 { EnergyBooking::Paper } else { EnergyBooking::Physical });
    t.ipar("energy.attitude", "Attitude (movable-mass) energy: 0 motor power from the dynamics, 1 a fixed charge per cycle (energy.attitude_per_cycle)", 0, 1,
        |s| s.config.energy.attitude as i32, |s, v| s.config.energy.attitude = if v == 1 { AttitudeEnergy::PerCycle } else { AttitudeEnergy::Motor });
    t.par(
        "energy.attitude_per_cycle",
        "Attitude energy per completed cycle (seed 000: 3.08 kJ per 1000 m cycle)",
        u("J").disp("kJ").range(0.0, 1e8),
        |s| s.config.energy.attitude_energy_per_cycle_j,
        |s, v| s.config.energy.attitude_energy_per_cycle_j = v,
    );

    // ---- parameters: initial state and solver
    t.par(
        "init.x",
        "Initial horizontal position",
        u("m"),
        |s| s.config.init.start_x_m,
        |s, v| s.config.init.start_x_m = v,
    );
    t.par(
        "init.depth",
        "Initial depth",
        u("m").range(0.0, 11000.0),
        |s| s.config.init.start_depth_m,
        |s, v| s.config.init.start_depth_m = v,
    );
    t.bpar(
        "init.on_trim",
        "Start on the trim of the first glide (else at rest)",
        |s| s.config.init.on_trim,
        |s, v| s.config.init.on_trim = v,
    );
    t.par(
        "init.pitch_offset",
        "Release this far off the trim pitch",
        u("rad").disp("deg").range(-0.5, 0.5),
        |s| s.config.init.pitch_offset_rad,
        |s, v| s.config.init.pitch_offset_rad = v,
    );
    t.ipar(
        "solver.kind",
        "Integrator: 0 classical RK4 with fixed substeps (solver.step); 1 ROS34PW2, a Rosenbrock W-method with error-controlled steps (solver.tolerance, solver.min_step, solver.max_step) and the autopilot's switches located as events",
        0,
        1,
        |s| s.config.solver.kind.code(),
        |s, v| s.config.solver.kind = SolverKind::from_code(v).unwrap_or_default(),
    );
    t.par(
        "solver.step",
        "RK4: largest internal substep (each communication step is split into equal substeps no longer than this)",
        u("s").range(1e-4, 60.0),
        |s| s.config.solver.step_s,
        |s, v| s.config.solver.step_s = v,
    );
    t.par(
        "solver.tolerance",
        "Error-controlled integrator: local error tolerance, relative for large state components and absolute in units of each component's scale (1 m, 0.1 rad, 0.1 m/s, 1 cm, the engine's range, 1 J) for small ones; events are located to 1000 s times this",
        NOUNIT.range(1e-12, 1e-2),
        |s| s.config.solver.tolerance,
        |s, v| s.config.solver.tolerance = v,
    );
    t.par(
        "solver.min_step",
        "Error-controlled integrator: smallest step the error control may take (at most solver.max_step; a step to a communication point or an event may be shorter); needing a shorter one ends the run with fmi2Error",
        u("s").range(1e-12, 1e4),
        |s| s.config.solver.min_step_s,
        |s, v| s.config.solver.min_step_s = v,
    );
    t.par(
        "solver.max_step",
        "Error-controlled integrator: largest step",
        u("s").range(1e-3, 1e4),
        |s| s.config.solver.max_step_s,
        |s, v| s.config.solver.max_step_s = v,
    );

    // ---- parameters: flight envelope (leaving it ends the run with fmi2Error)
    t.par(
        "envelope.max_pitch",
        "Flight envelope: |pitch| limit (wrapped pitch), 0 < limit <= pi; leaving the envelope ends the run with fmi2Error",
        u("rad").disp("deg").range(0.0, std::f64::consts::PI),
        |s| s.config.envelope.max_pitch_rad,
        |s, v| s.config.envelope.max_pitch_rad = v,
    );
    t.par(
        "envelope.max_depth",
        "Flight envelope: deepest allowed depth (0 = 1.25 x the dive depth in CGSM/HGSM, 11000 m in the external and steady-glide modes)",
        u("m").min(0.0),
        |s| opt_get(s.config.envelope.max_depth_m),
        |s, v| s.config.envelope.max_depth_m = opt_set(v),
    );
    t.par(
        "envelope.max_speed",
        "Flight envelope: speed limit through the water",
        u("m/s").min(0.0),
        |s| s.config.envelope.max_speed_m_s,
        |s, v| s.config.envelope.max_speed_m_s = v,
    );
    t.par(
        "envelope.min_depth",
        "Flight envelope: shallowest allowed depth, < 0 (above the surface; shallower is out of the water)",
        u("m").max(0.0),
        |s| s.config.envelope.min_depth_m,
        |s, v| s.config.envelope.min_depth_m = v,
    );

    // ---- parameters: three-dimensional flight (appended: the value references of the vertical
    // plane's stay). The lateral constants read the value the plant uses: the host's once set,
    // else the preset's (docs/physics.md §15, §16).
    macro_rules! lat {
        ($name:literal, $desc:literal, $r:expr, $f:ident, $pick:expr) => {
            t.par(
                concat!("vehicle.", $name),
                concat!($desc, " (the preset's value until set)"),
                $r,
                |s| s.config.vehicle.lateral.$f.unwrap_or_else(|| ($pick)(preset_lateral(s))),
                |s, v| s.config.vehicle.lateral.$f = Some(v),
            );
        };
    }
    use crate::vehicles::lateral::Lateral as L;
    lat!("added_mass_x2", "Added mass m_f2 (sway)", u("kg").range(0.0, 1e4), added_mass_x2_kg, |l: L| l.coeffs.m_f2_kg);
    lat!(
        "inertia_x1",
        "Roll inertia J1 (hull + added; the movable and offset masses apart)",
        u("kg.m2").range(1e-3, 1e4),
        inertia_x1_kg_m2,
        |l: L| l.coeffs.j1_kg_m2
    );
    lat!(
        "inertia_x3",
        "Yaw inertia J3 (hull + added; the movable and offset masses apart)",
        u("kg.m2").range(1e-3, 1e4),
        inertia_x3_kg_m2,
        |l: L| l.coeffs.j3_kg_m2
    );
    lat!(
        "k_beta",
        "Side-force coefficient K_beta per rad of sideslip: side force K_beta beta V^2",
        u("N.s2/m2"),
        k_beta,
        |l: L| l.coeffs.k_beta
    );
    lat!(
        "k_mr",
        "Roll-moment coefficient K_MR per rad of sideslip: moment K_MR beta V^2",
        u("N.s2/m"),
        k_mr,
        |l: L| l.coeffs.k_mr
    );
    lat!("k_my", "Yaw-moment coefficient K_MY per rad of sideslip: moment K_MY beta V^2", u("N.s2/m"), k_my, |l: L| l
        .coeffs
        .k_my);
    lat!("k_db", "Drag coefficient K_Db per rad2 of sideslip: drag K_Db beta^2 V^2", u("N.s2/m2"), k_db, |l: L| l
        .coeffs
        .k_db);
    lat!("k_p1", "Roll damping, constant part K_p1: moment (K_p1 + K_pV V + K_pV2 V^2) p", u("N.m.s"), k_p1, |l: L| l
        .coeffs
        .k_p1);
    lat!("k_pv", "Roll damping, speed-proportional part K_pV", u("N.s2"), k_pv, |l: L| l.coeffs.k_pv);
    lat!("k_pv2", "Roll damping, speed-squared part K_pV2", u("N.s3/m"), k_pv2, |l: L| l.coeffs.k_pv2);
    lat!("k_r1", "Yaw damping, constant part K_r1: moment (K_r1 + K_rV V + K_rV2 V^2) r", u("N.m.s"), k_r1, |l: L| l
        .coeffs
        .k_r1);
    lat!("k_rv", "Yaw damping, speed-proportional part K_rV", u("N.s2"), k_rv, |l: L| l.coeffs.k_rv);
    lat!("k_rv2", "Yaw damping, speed-squared part K_rV2", u("N.s3/m"), k_rv2, |l: L| l.coeffs.k_rv2);
    lat!(
        "k_fs_delta",
        "Rudder side-force coefficient K_FSd per rad: side force K_FSd delta V^2",
        u("N.s2/m2"),
        k_fs_delta,
        |l: L| l.coeffs.k_fs_delta
    );
    lat!(
        "k_my_delta",
        "Rudder yaw-moment coefficient K_MYd per rad: moment K_MYd delta V^2",
        u("N.s2/m"),
        k_my_delta,
        |l: L| l.coeffs.k_my_delta
    );
    lat!(
        "k_d_delta",
        "Rudder drag coefficient K_Dd per rad2: drag K_Dd delta^2 V^2",
        u("N.s2/m2").min(0.0),
        k_d_delta,
        |l: L| l.coeffs.k_d_delta
    );
    t.ipar(
        "vehicle.roll_kind",
        "How the movable mass rolls the vehicle: 0 rotation about the hull axis (an eccentric mass, r_p = (r_p1, -r_p3 sin a, r_p3 cos a); the roll unit rad), 1 lateral shift r_p2 (the roll unit m). The roll unit is that of control.roll, roll_actuator.*, vehicle.roll_travel and vehicle.roll_speed; set vehicle.roll_travel and vehicle.roll_speed with it (the preset's value until set)",
        0,
        1,
        |s| s.config.vehicle.lateral.roll_kind.unwrap_or_else(|| preset_lateral(s).roll.kind).code(),
        |s, v| s.config.vehicle.lateral.roll_kind = RollKind::from_code(v),
    );
    lat!(
        "roll_travel",
        "Roll-actuator travel (+-), roll unit: rad (at most 3.2) for vehicle.roll_kind = 0, m (at most 1) for 1",
        NOUNIT.range(0.0, ROLL_TRAVEL_MAX),
        roll_travel,
        |l: L| l.roll.servo.travel_m
    );
    lat!(
        "roll_speed",
        "Roll-actuator maximum speed, roll unit per s (rad/s or m/s)",
        NOUNIT.min(0.0),
        roll_speed,
        |l: L| l.roll.servo.speed_m_s
    );
    lat!("roll_tau", "Roll-actuator smoothing time constant", u("s").range(0.0, 1e3), roll_tau_s, |l: L| l
        .roll
        .servo
        .tau_s);
    lat!(
        "roll_power",
        "Roll-actuator motor power while moving at vehicle.roll_speed",
        u("W").range(0.0, 1e3),
        roll_power_w,
        |l: L| l.roll.servo.power_w
    );
    lat!(
        "rudder_travel",
        "Rudder travel (+-); 0 = no rudder",
        u("rad").disp("deg").range(0.0, RUDDER_TRAVEL_MAX),
        rudder_travel_rad,
        |l: L| l.rudder.travel_m
    );
    lat!("rudder_speed", "Rudder maximum rate", u("rad/s").disp("deg/s").min(0.0), rudder_speed_rad_s, |l: L| l
        .rudder
        .speed_m_s);
    lat!("rudder_tau", "Rudder smoothing time constant", u("s").range(0.0, 1e3), rudder_tau_s, |l: L| l.rudder.tau_s);
    lat!(
        "rudder_power",
        "Rudder servo power while moving at vehicle.rudder_speed",
        u("W").range(0.0, 1e3),
        rudder_power_w,
        |l: L| l.rudder.power_w
    );
    t.par(
        "current.uniform_y",
        "Uniform current, inertial y (east)",
        u("m/s").range(-5.0, 5.0),
        |s| s.config.current.uniform_y_m_s,
        |s, v| s.config.current.uniform_y_m_s = v,
    );
    t.par(
        "envelope.max_roll",
        "Flight envelope: |roll| limit (wrapped roll), 0 < limit <= pi; leaving the envelope ends the run with fmi2Error",
        u("rad").disp("deg").range(0.0, std::f64::consts::PI),
        |s| s.config.envelope.max_roll_rad,
        |s, v| s.config.envelope.max_roll_rad = v,
    );
    t.par(
        "envelope.max_turn_rate",
        "Flight envelope: |heading rate| limit; leaving the envelope ends the run with fmi2Error",
        u("rad/s").disp("deg/s").min(0.0),
        |s| s.config.envelope.max_turn_rate_rad_s,
        |s, v| s.config.envelope.max_turn_rate_rad_s = v,
    );
    indexed!(
        t,
        "current.cy",
        "Current profile inertial y (east) component",
        u("m/s").range(-5.0, 5.0),
        PROFILE_MAX,
        current.profile_cy_m_s
    );
    t.ipar(
        "nav.count",
        "Waypoint route (docs/physics.md §18): number of waypoints nav.north[i], nav.east[i] in use, flown in order by a CGSM or HGSM mission on the heading loop; 0 no route. The mission ends at the surfacing after the last is reached",
        0,
        crate::navigation::WAYPOINT_MAX as i32,
        |s| s.config.nav.count as i32,
        |s, v| s.config.nav.count = v.max(0) as usize,
    );
    indexed!(
        t,
        "nav.north",
        "Waypoint north of the origin of position.x",
        u("m").range(-crate::navigation::MAX_DISTANCE_M, crate::navigation::MAX_DISTANCE_M),
        crate::navigation::WAYPOINT_MAX,
        "waypoint",
        nav.north_m
    );
    indexed!(
        t,
        "nav.east",
        "Waypoint east of the origin of position.y",
        u("m").range(-crate::navigation::MAX_DISTANCE_M, crate::navigation::MAX_DISTANCE_M),
        crate::navigation::WAYPOINT_MAX,
        "waypoint",
        nav.east_m
    );
    t.par(
        "nav.acceptance_radius",
        "A waypoint is reached when the vehicle passes within this horizontal distance of it",
        u("m").min(0.0),
        |s| s.config.nav.acceptance_radius_m,
        |s, v| s.config.nav.acceptance_radius_m = v,
    );
    t.par(
        "nav.lookahead",
        "Line-of-sight guidance: the vehicle steers at the point this far along the leg beyond its own projection onto it",
        u("m").min(0.0),
        |s| s.config.nav.lookahead_m,
        |s, v| s.config.nav.lookahead_m = v,
    );
    t.par(
        "nav.patience",
        "Route: at a GPS fix no closer (by 1 m) to the active waypoint than at a fix longer than this before, the step fails with fmi2Error, naming the waypoint (a current it cannot stem, a waypoint it circles)",
        u("s").min(0.0),
        |s| s.config.nav.patience_s,
        |s, v| s.config.nav.patience_s = v,
    );
    t.par(
        "init.heading",
        "Initial heading (clockwise from north); a cycle's range is measured along the heading it began on",
        u("rad").disp("deg").range(-std::f64::consts::TAU, std::f64::consts::TAU),
        |s| s.config.init.heading_rad,
        |s, v| s.config.init.heading_rad = v,
    );
    t.par(
        "gps.fix_error",
        "Route: the largest horizontal error of a GPS fix; each fix is off the true position by a point drawn uniformly from the disc of this radius (0: exact fixes), docs/physics.md §18",
        u("m").range(0.0, crate::navigation::MAX_FIX_ERROR_M),
        |s| s.config.nav.gps.fix_error_m,
        |s, v| s.config.nav.gps.fix_error_m = v,
    );
    t.par(
        "gps.acquisition_time",
        "Route: the time from surfacing to the GPS fix, held at the surface and drifting, before the communication",
        u("s").range(0.0, crate::navigation::MAX_ACQUISITION_S),
        |s| s.config.nav.gps.acquisition_time_s,
        |s, v| s.config.nav.gps.acquisition_time_s = v,
    );
    t.par(
        "gps.power",
        "Route: the GPS receiver's power while acquiring a fix (booked as communication energy)",
        u("W").range(0.0, 100.0),
        |s| s.config.nav.gps.power_w,
        |s, v| s.config.nav.gps.power_w = v,
    );
    t.ipar(
        "gps.seed",
        "Route: the seed of the GPS fix errors (the same seed, the same errors)",
        0,
        i32::MAX,
        |s| s.config.nav.gps.seed as i32,
        |s, v| s.config.nav.gps.seed = v.max(0) as u64,
    );
    t.bpar(
        "nav.current_correction",
        "Route: dead-reckon and steer with the current estimated at each GPS fix (the heading corrected by the ferry angle); false: as if there were no current",
        |s| s.config.nav.current_correction,
        |s, v| s.config.nav.current_correction = v,
    );
    t.ipar(
        "autopilot.buoyancy_command",
        "The input that commands the buoyancy engine in autopilot.mode = 0 or 4: 0 control.buoyancy (the engine's own unit and sense), 1 control.net_buoyancy (kg of net buoyancy at the surface, + = buoyant, for every engine)",
        0,
        1,
        |s| s.config.autopilot.buoyancy_command as i32,
        |s, v| {
            s.config.autopilot.buoyancy_command =
                if v == 1 { BuoyancyCommand::NetBuoyancyKg } else { BuoyancyCommand::EngineUnit }
        },
    );
    t.input(
        "control.net_buoyancy",
        "Buoyancy-engine command with autopilot.buoyancy_command = 1 (autopilot.mode = 0 or 4): the net buoyancy at the surface, + = buoyant, the same sign for every engine; the engine is driven to the state that gives it (clamped to its limits). 0 is neutral at the surface",
        u("kg").range(-100.0, 100.0),
        |s| s.inputs.net_buoyancy_kg,
        |s, v| s.inputs.net_buoyancy_kg = v,
    );
    t.icalc(
        "engine.kind_used",
        "The buoyancy engine flown: 1 oil bladder, 2 piston ballast tank, 3 water ballast pump (engine.kind resolved: 0 there means the preset's)",
        |s| s.out.engine_kind_used,
    );
    t.ipar(
        "autopilot.heading_gains",
        "Heading-loop gains (docs/physics.md §17): 0 designed for the vehicle when first needed (see heading.gain), 1 the given autopilot.heading_k_dive/heading_k_climb, checked at initialisation (the closed loop stable and damped at the dive and climb trims) and refused naming the gain if not",
        0,
        1,
        |s| s.config.autopilot.heading_gains as i32,
        |s, v| {
            s.config.autopilot.heading_gains = if v == 1 { GainSource::Given } else { GainSource::Designed }
        },
    );
    t.par(
        "autopilot.heading_k_dive",
        "Heading loop: roll-actuator command per rad of heading error in the dive (the actuator's unit per rad; used with autopilot.heading_gains = 1); its sign must be the turn gain's (heading.turn_gain)",
        NOUNIT.range(-1e3, 1e3),
        |s| s.config.autopilot.heading_k_dive,
        |s, v| s.config.autopilot.heading_k_dive = v,
    );
    t.par(
        "autopilot.heading_k_climb",
        "Heading loop: roll-actuator command per rad of heading error in the climb (used with autopilot.heading_gains = 1)",
        NOUNIT.range(-1e3, 1e3),
        |s| s.config.autopilot.heading_k_climb,
        |s, v| s.config.autopilot.heading_k_climb = v,
    );

    // ---- calculated parameters: the trim of the first glide
    t.calc("trim.movable_mass", "Trim of the first glide: movable-mass position r_p1", u("m"), |s| s.out.trim_r_p1_m);
    t.calc("trim.ballast", "Trim of the first glide: engine state, engine unit", NOUNIT, |s| s.out.trim_ballast);
    t.calc("trim.pitch", "Trim of the first glide: pitch theta", u("rad").disp("deg"), |s| s.out.trim_theta_rad);
    t.calc("trim.angle_of_attack", "Trim of the first glide: angle of attack alpha", u("rad").disp("deg"), |s| {
        s.out.trim_alpha_rad
    });
    t.calc("trim.speed", "Trim of the first glide: speed through the water", u("m/s"), |s| s.out.trim_speed_m_s);
    t.calc(
        "trim.max_real_eigenvalue",
        "Trim of the first glide: largest real part of the linearisation's eigenvalues (> 0: unstable)",
        NOUNIT,
        |s| s.out.trim_max_real_eigenvalue,
    );
    t.bcalc("trim.stable", "Trim of the first glide is stable (all eigenvalues in the left half-plane)", |s| {
        s.out.trim_stable
    });
    t.calc("pitch.kp", "Pitch PID flown: proportional gain (designed, or autopilot.kp)", u("m/rad"), |s| {
        s.out.pitch_kp_m_rad
    });
    t.calc("pitch.ki", "Pitch PID flown: integral gain", u("m/(rad.s)"), |s| s.out.pitch_ki_m_rad_s);
    t.calc("pitch.kd", "Pitch PID flown: derivative gain", u("m.s/rad"), |s| s.out.pitch_kd_m_s_rad);
    t.calc(
        "pitch.loop_max_real_eigenvalue",
        "Pitch loop flown: largest real part of its closed-loop eigenvalues at the dive and climb trims (< 0: stable), 1/s",
        NOUNIT,
        |s| s.out.pitch_loop_max_real_eigenvalue,
    );
    t.calc(
        "solver.step_used",
        "Solver step: RK4's substep (solver.step, or less where the fastest mode of the trims and the pitch loop needs it for RK4's stability); the error-controlled integrator's last step",
        u("s"),
        |s| s.out.solver_step_s,
    );

    // ---- appended after the table above, so that no earlier reference or index moves
    route_text(t);

    std::mem::take(&mut t.vars)
}

/// The FMU's documentation page: the physics references and the variable list from the table.
pub fn documentation_html(model: &Model<S>) -> String {
    use std::fmt::Write;
    let esc = |s: &str| s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Glider FMU</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border-bottom:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}}</style></head><body>\n\
         <h1>Glider FMU (FMI 2.0 Co-Simulation)</h1>\n<p>{}</p>\n<p>GUID <code>{}</code>, {} variables. Default experiment: {} s to {} s, communication step {} s.</p>\n",
        esc(model.info.description),
        model.guid(),
        model.variables.len(),
        model.info.default_experiment.start_time,
        model.info.default_experiment.stop_time,
        model.info.default_experiment.step_size
    );
    h.push_str(
        "<h2>Physics and sources</h2><ul>\n\
         <li>Equations of motion in three dimensions with a servo-positioned movable mass that also rolls the vehicle (by rotation or lateral shift) and a rudder: Leonard &amp; Graver (2001), the model the sources build on; the lateral coefficients of Mahmoudian, Geisbert &amp; Woolsey (2007); the rotating mass of Zhang et al. (2013).</li>\n\
         <li>Seed 000 &mdash; Yang et al. 2019: Petrel-L, buoyancy change with depth (hull compression fit), oil-bladder pump and valve energy, CGSM/HGSM gliding strategies, range per energy.</li>\n\
         <li>Seed 001 &mdash; Huang et al. 2022: six wing positions and wing shapes (eight coefficient sets, converted from per-degree), piston ballast tank, pitch PID.</li>\n\
         <li>Seed 002 &mdash; Cao et al. 2016: weight-varied lab glider with a water pump.</li>\n\
         <li>Seed 003 &mdash; CFD hull study: Slocum-like hull and two reshaped hulls (hull drag ratios).</li>\n\
         <li>Seed 004 &mdash; Javaid et al. 2016: water currents (UTP glider coefficients).</li>\n\
         <li>Sea water: constant, seed-000 South China Sea fits, or TEOS-10 through a depth table.</li>\n\
         </ul>\n<p>All quantities are SI (angles in rad, shown in deg). Vehicle, engine and mission parameters read the value the plant uses: the preset's until set.</p>\n",
    );
    h.push_str("<h2>Variables</h2><table><tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>min</th><th>max</th><th>description</th></tr>\n");
    let d = GliderSlave::new();
    for v in &model.variables {
        let (ty, start, unit, min, max) = match &v.kind {
            Kind::Real { get, unit, min, max, .. } => (
                "Real",
                v.has_start().then(|| format!("{}", get(&d))),
                unit.unwrap_or(""),
                min.map(|x| x.to_string()),
                max.map(|x| x.to_string()),
            ),
            Kind::Integer { get, min, max, .. } => (
                "Integer",
                v.has_start().then(|| get(&d).to_string()),
                "",
                min.map(|x| x.to_string()),
                max.map(|x| x.to_string()),
            ),
            Kind::Boolean { get, .. } => ("Boolean", v.has_start().then(|| get(&d).to_string()), "", None, None),
            Kind::String { get, .. } => ("String", v.has_start().then(|| format!("{:?}", get(&d))), "", None, None),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{ty}</td><td>{}</td><td>{}</td><td>{}</td><td>{unit}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.value_reference,
            v.causality.as_str(),
            v.variability.as_str(),
            start.unwrap_or_default(),
            min.unwrap_or_default(),
            max.unwrap_or_default(),
            esc(&v.description)
        );
    }
    h.push_str("</table></body></html>\n");
    h
}

/// Is `name` (as a `ConfigError` names it) one of the FMU's parameters, or an array of them
/// (`current.depth` for `current.depth[1]` …)? Every configuration error names the FMI parameter
/// the host set; a test holds every error to that.
pub fn is_fmi_parameter(name: &str) -> bool {
    let model = <S as fmi2_export::Fmi2Slave>::model();
    model
        .by_name(name)
        .or_else(|| model.by_name(&format!("{name}[1]")))
        .is_some_and(|v| v.causality == Causality::Parameter)
}

/// The route as text and the origin of its geographic waypoints (docs/physics.md §18.2).
fn route_text(t: &mut T) {
    let vr = t.next_par;
    t.next_par += 1;
    t.push(
        crate::route_text::PARAMETER,
        vr,
        "Waypoint route as text (docs/physics.md §18.2), in place of nav.count and nav.north[i], nav.east[i] (both at once are refused): \
         waypoints separated by ';', each 'north,east' in metres about the origin of position.x, position.y \
         (e.g. '2000,0; 2000,1500'), or after the prefix 'geo:' each 'latitude,longitude' in decimal degrees \
         converted on the flat earth at nav.origin_latitude, nav.origin_longitude (e.g. 'geo: 45.01,-5; 45.01,-4.98'); \
         whitespace allowed around numbers and separators; at most 16 waypoints; empty: no route",
        Causality::Parameter,
        Variability::Fixed,
        Some(Initial::Exact),
        Kind::String { get: |s| &s.config.route_text.waypoints, set: Some(|s, v| s.config.route_text.waypoints = v.into()) },
    );
    t.par(
        "nav.origin_latitude",
        "Latitude of the origin of position.x, position.y, in degrees north, for geographic waypoints of nav.waypoints",
        u("deg").range(-90.0, 90.0),
        |s| s.config.route_text.origin_latitude_deg,
        |s, v| s.config.route_text.origin_latitude_deg = v,
    );
    t.par(
        "nav.origin_longitude",
        "Longitude of the origin of position.x, position.y, in degrees east, for geographic waypoints of nav.waypoints",
        u("deg").range(-180.0, 180.0),
        |s| s.config.route_text.origin_longitude_deg,
        |s, v| s.config.route_text.origin_longitude_deg = v,
    );
}
