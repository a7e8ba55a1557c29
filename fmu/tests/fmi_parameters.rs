//! Parameters that tell the truth: every `vehicle.*` and `engine.*` constant reads the value the
//! plant uses — the preset's (for an engine of another kind, the fitted engine's) until the host
//! sets it, the host's (0 included) after — and a value the host set explicitly survives a later
//! change of `vehicle.preset`, whatever its value.

mod fmi_common;
use fmi2_export::types::*;
use fmi2_export::{Causality, Fmi2Slave, Kind};
use fmi_common::*;
use glider::fmi::GliderSlave;
use glider::physics::buoyancy_engine::Engine;
use glider::physics::dynamics::Plant;

/// The plant's value of each `vehicle.*` parameter (independent of the variable table).
fn plant_value(p: &Plant, name: &str) -> Option<f64> {
    let h = &p.hydro;
    Some(match name {
        "vehicle.g" => p.g_m_s2,
        "vehicle.hull_mass" => p.m_h_kg,
        "vehicle.movable_mass" => p.m_mm_kg,
        "vehicle.trim_mass" => p.trim_mass.mass_kg,
        "vehicle.trim_mass_r1" => p.trim_mass.r1_m,
        "vehicle.trim_mass_r3" => p.trim_mass.r3_m,
        "vehicle.added_mass_x1" => p.m_f1_kg,
        "vehicle.added_mass_x3" => p.m_f3_kg,
        "vehicle.inertia" => p.j2_kg_m2,
        "vehicle.r_p3" => p.r_p3_m,
        "vehicle.hull_volume" => p.hull.v0_m3,
        "vehicle.k_l0" => h.k_l0,
        "vehicle.k_l" => h.k_l,
        "vehicle.k_d0" => h.k_d0, // hull.shape 0: the preset hull, unscaled
        "vehicle.k_d" => h.k_d,
        "vehicle.k_m0" => h.k_m0,
        "vehicle.k_m" => h.k_m,
        "vehicle.k_q1" => h.k_q1,
        "vehicle.k_qv" => h.k_qv,
        "vehicle.k_q2" => h.k_q2,
        "vehicle.shifter_travel" => p.shifter.travel_m,
        "vehicle.shifter_speed" => p.shifter.speed_m_s,
        "vehicle.shifter_tau" => p.shifter.tau_s,
        "vehicle.shifter_power" => p.shifter.power_w,
        _ => return None,
    })
}

fn set_int(s: &mut GliderSlave, name: &str, v: i32) {
    let var = model().by_name(name).unwrap();
    match var.kind {
        Kind::Integer { set: Some(set), .. } => set(s, v),
        _ => panic!("{name} is not a settable Integer"),
    }
    s.host_set(var.kind.base_type(), var.value_reference);
}

fn set_real(s: &mut GliderSlave, name: &str, v: f64) {
    let var = model().by_name(name).unwrap();
    match var.kind {
        Kind::Real { set: Some(set), .. } => set(s, v),
        _ => panic!("{name} is not a settable Real"),
    }
    s.host_set(var.kind.base_type(), var.value_reference);
}

fn get_real(s: &GliderSlave, name: &str) -> f64 {
    match model().by_name(name).unwrap().kind {
        Kind::Real { get, .. } => get(s),
        _ => panic!("{name} is not a Real"),
    }
}

#[test]
fn every_vehicle_parameter_reads_the_value_the_plant_uses_for_every_preset() {
    let names: Vec<&str> = model()
        .variables
        .iter()
        .map(|v| v.name.as_str())
        .filter(|n| n.starts_with("vehicle.") && plant_value_names().contains(n))
        .collect();
    assert_eq!(names.len(), plant_value_names().len(), "every vehicle constant is a parameter");
    for (preset, wing, s) in every_preset_initialised() {
        let plant = s.glider.as_ref().unwrap().plant().clone();
        for n in &names {
            let (got, want) = (get_real(&s, n), plant_value(&plant, n).unwrap());
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "preset {preset} wing {wing}: {n} reads {got}, the plant uses {want}"
            );
        }
    }
}

/// Every preset (the KMOU one with each of its eight wing cases) through initialisation, as
/// (preset, wing case, slave). What the FMU would refuse is flown too: the tests using this are
/// about the parameters.
fn every_preset_initialised() -> impl Iterator<Item = (i32, i32, GliderSlave)> {
    [(0, 1..=1), (1, 1..=8), (2, 1..=1), (3, 1..=1), (4, 1..=1)].into_iter().flat_map(|(preset, wings)| {
        wings.map(move |wing| {
            let mut s = GliderSlave::new();
            set_int(&mut s, "vehicle.preset", preset);
            set_int(&mut s, "vehicle.wing_case", wing);
            s.config.autopilot.refuse_unstable = false;
            s.exit_initialization(0.0).unwrap_or_else(|e| panic!("preset {preset} wing {wing}: {e}"));
            (preset, wing, s)
        })
    })
}

fn plant_value_names() -> Vec<&'static str> {
    vec![
        "vehicle.g",
        "vehicle.hull_mass",
        "vehicle.movable_mass",
        "vehicle.trim_mass",
        "vehicle.trim_mass_r1",
        "vehicle.trim_mass_r3",
        "vehicle.added_mass_x1",
        "vehicle.added_mass_x3",
        "vehicle.inertia",
        "vehicle.r_p3",
        "vehicle.hull_volume",
        "vehicle.k_l0",
        "vehicle.k_l",
        "vehicle.k_d0",
        "vehicle.k_d",
        "vehicle.k_m0",
        "vehicle.k_m",
        "vehicle.k_q1",
        "vehicle.k_qv",
        "vehicle.k_q2",
        "vehicle.shifter_travel",
        "vehicle.shifter_speed",
        "vehicle.shifter_tau",
        "vehicle.shifter_power",
    ]
}

/// 0 is a value like any other: Petrel-L without its derived speed-proportional damping.
#[test]
fn zero_takes_effect() {
    let mut s = GliderSlave::new();
    assert!(get_real(&s, "vehicle.k_qv") < -100.0, "Petrel-L's derived K_qV");
    set_real(&mut s, "vehicle.k_qv", 0.0);
    set_real(&mut s, "vehicle.trim_mass_r1", 0.0);
    s.exit_initialization(0.0).unwrap();
    assert_eq!(s.glider.as_ref().unwrap().plant().hydro.k_qv, 0.0);
    assert_eq!(get_real(&s, "vehicle.k_qv"), 0.0);
}

/// A parameter set before `vehicle.preset` is kept — also when its value equals the start value —
/// and one the host did not set follows the new preset.
#[test]
fn explicit_parameters_survive_a_preset_change_whatever_their_value() {
    let mut h = Host::new("explicit");
    let start = get_real(&GliderSlave::new(), "vehicle.shifter_power");
    assert_eq!(start, 6.0, "Petrel-L's shifter power is the start value");
    assert_eq!(h.set_real("vehicle.shifter_power", start), fmi2OK);
    assert_eq!(h.set_int("vehicle.preset", 1), fmi2OK);
    h.init();
    assert_eq!(h.real("vehicle.shifter_power"), 6.0, "explicitly set to its start value: kept");
    assert_eq!(h.real("vehicle.shifter_speed"), 0.005, "not set: the KMOU preset's");
    assert_eq!(h.real("vehicle.hull_mass"), 60.0, "not set: the KMOU preset's");
    // and through the plant itself
    let mut s = GliderSlave::new();
    set_real(&mut s, "vehicle.shifter_power", 6.0);
    set_int(&mut s, "vehicle.preset", 1);
    s.exit_initialization(0.0).unwrap();
    assert_eq!(s.glider.as_ref().unwrap().plant().shifter.power_w, 6.0);
}

/// A value outside the declared range is refused by fmi2SetReal.
#[test]
fn values_outside_the_declared_range_are_refused() {
    let h = Host::new("range");
    assert_eq!(h.set_real("vehicle.g", 0.05), fmi2Error, "the plant needs g >= 0.1, and the XML says so");
    let h = Host::new("range2");
    assert_eq!(h.set_real("vehicle.g", 9.81), fmi2OK);
}

/// The engine constants (every `engine.*` Real parameter but the mission's ballast amounts).
fn engine_constant_names() -> Vec<&'static str> {
    vec![
        "engine.state_min",
        "engine.state_max",
        "engine.valve_flow",
        "engine.valve_power",
        "engine.pump_flow",
        "engine.pump_power",
        "engine.piston_speed",
        "engine.piston_mass_per_stroke",
        "engine.piston_mass",
        "engine.piston_r1",
        "engine.piston_efficiency",
        "engine.pump_efficiency",
        "engine.ballast_r1",
        "engine.ballast_r3",
        "engine.tau",
    ]
}

fn assert_engine_reads_the_plant(s: &GliderSlave, e: &Engine, what: &str, checked: &mut Vec<&'static str>) {
    for n in engine_constant_names() {
        if let Some(want) = engine_plant_value(e, n) {
            let got = get_real(s, n);
            assert_eq!(got.to_bits(), want.to_bits(), "{what}: {n} reads {got}, the plant uses {want}");
            if !checked.contains(&n) {
                checked.push(n);
            }
        }
    }
}

/// Every engine constant reads what the plant's engine uses, for every preset (every KMOU wing
/// case) with its own engine through the FMU's initialisation, and with each engine kind fitted
/// (the plant as built from the configuration: a preset's ballast amounts are in its own
/// engine's unit, so a mission is not flown there).
#[test]
fn every_engine_parameter_reads_the_value_the_plant_uses_for_every_preset_and_engine_kind() {
    let names: Vec<&str> = model()
        .variables
        .iter()
        .filter(|v| v.causality == fmi2_export::Causality::Parameter)
        .map(|v| v.name.as_str())
        .filter(|n| n.starts_with("engine.") && !n.ends_with("_ballast") && *n != "engine.kind")
        .collect();
    assert_eq!(names, engine_constant_names(), "every engine constant is checked");
    let mut checked = Vec::new();
    for (preset, wing, s) in every_preset_initialised() {
        let engine = s.glider.as_ref().unwrap().plant().engine;
        assert_engine_reads_the_plant(&s, &engine, &format!("preset {preset} wing {wing}"), &mut checked);
        for kind in 1..=3 {
            let mut s = s.clone();
            set_int(&mut s, "engine.kind", kind);
            let (plant, _) = glider::config::build_plant(&s.config)
                .unwrap_or_else(|e| panic!("preset {preset} engine kind {kind}: {e}"));
            let what = format!("preset {preset} wing {wing} engine kind {kind}");
            assert_engine_reads_the_plant(&s, &plant.engine, &what, &mut checked);
        }
    }
    checked.sort();
    let mut all = engine_constant_names();
    all.sort();
    assert_eq!(checked, all, "every engine constant was compared with a plant");
}

/// 0 is a value like any other where the plant accepts it: a valve and a piston motor that draw
/// nothing.
#[test]
fn an_engine_zero_takes_effect() {
    let mut s = GliderSlave::new();
    assert_eq!(get_real(&s, "engine.valve_power"), 5.0, "Petrel-L's valve (seed 000)");
    set_real(&mut s, "engine.valve_power", 0.0);
    s.exit_initialization(0.0).unwrap();
    match s.glider.as_ref().unwrap().plant().engine {
        Engine::OilBladder(o) => assert_eq!(o.valve_power_w, 0.0),
        e => panic!("Petrel-L carries an oil bladder, not {e:?}"),
    }
    assert_eq!(get_real(&s, "engine.valve_power"), 0.0);

    let mut s = GliderSlave::new();
    set_int(&mut s, "vehicle.preset", 1);
    assert_eq!(get_real(&s, "engine.pump_power"), 5.0, "the KMOU piston motor");
    set_real(&mut s, "engine.pump_power", 0.0);
    s.exit_initialization(0.0).unwrap();
    match s.glider.as_ref().unwrap().plant().engine {
        Engine::Piston(p) => assert_eq!(p.motor_power_w, 0.0),
        e => panic!("KMOU carries a piston tank, not {e:?}"),
    }
    assert_eq!(get_real(&s, "engine.pump_power"), 0.0);
}

/// An engine constant set before `vehicle.preset` is kept, also at its start value; one not set
/// follows the new preset.
#[test]
fn explicit_engine_parameters_survive_a_preset_change() {
    let mut s = GliderSlave::new();
    assert_eq!(get_real(&s, "engine.tau"), 2.0, "Petrel-L's engine time constant is the start value");
    set_real(&mut s, "engine.tau", 2.0);
    set_int(&mut s, "vehicle.preset", 2);
    assert_eq!(get_real(&s, "engine.tau"), 2.0, "explicitly set to its start value: kept");
    assert_eq!(get_real(&s, "engine.state_max"), 0.6, "not set: the SJTU water tank's");
    s.exit_initialization(0.0).unwrap();
    match s.glider.as_ref().unwrap().plant().engine {
        Engine::WaterPump(w) => assert_eq!((w.tau_s, w.max_kg), (2.0, 0.6)),
        e => panic!("SJTU carries a water pump, not {e:?}"),
    }
}

/// The engine's XML bounds are the plant's: an efficiency below the piston's 0.01 is refused by
/// fmi2SetReal.
#[test]
fn engine_values_outside_the_plants_range_are_refused() {
    let h = Host::new("engine-range");
    assert_eq!(h.set_real("engine.piston_efficiency", 0.005), fmi2Error);
    let h = Host::new("engine-range2");
    assert_eq!(h.set_real("engine.piston_efficiency", 0.01), fmi2OK);
}

/// Every Integer parameter (the enumerations among them: engine kind, autopilot mode, current
/// kind, …) takes every value its modelDescription allows (the ends and the middle of a count)
/// and reads it back through the variable table: a value the setter maps to another one (a lost
/// match arm) reads back as that other value. And a Real parameter whose unset value is
/// documented as 0 (`envelope.max_depth`: 0 means 1.25 × the dive depth) reads what was set.
#[test]
fn every_integer_parameter_reads_back_every_allowed_value() {
    let mut checked = 0;
    for v in &model().variables {
        let Kind::Integer { get, set: Some(set), min, max } = v.kind else { continue };
        if v.causality != Causality::Parameter {
            continue;
        }
        let (lo, hi) = (min.unwrap_or(0), max.unwrap_or(3));
        let values: Vec<i32> = if hi - lo <= 8 { (lo..=hi).collect() } else { vec![lo, lo + (hi - lo) / 2, hi] };
        for value in values {
            let mut s = GliderSlave::new();
            set(&mut s, value);
            s.host_set(v.kind.base_type(), v.value_reference);
            assert_eq!(get(&s), value, "{} set to {value} reads {}", v.name, get(&s));
            checked += 1;
        }
    }
    assert!(checked >= 60, "only {checked} values checked");
    let mut s = GliderSlave::new();
    set_real(&mut s, "envelope.max_depth", 500.0);
    assert_eq!(get_real(&s, "envelope.max_depth"), 500.0);
}

/// The integrator's settings through the FMI: a tolerance of 0, a negative one or NaN is refused
/// by fmi2SetReal, naming it; a smallest step above the largest passes fmi2SetReal (each is inside
/// its own range) and fails fmi2ExitInitializationMode, naming both and the value.
#[test]
fn bad_integrator_settings_are_refused_through_the_fmi() {
    for v in [0.0, -1e-6, f64::NAN] {
        let h = Host::new("tolerance");
        assert_eq!(h.set_real("solver.tolerance", v), fmi2Error, "{v}");
        h.log.assert_has(&["solver.tolerance"]);
    }
    let h = Host::new("steps");
    assert_eq!(h.set_real("solver.max_step", 5.0), fmi2OK);
    assert_eq!(h.set_real("solver.min_step", 10.0), fmi2OK);
    unsafe {
        assert_eq!(glider::fmi::fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(glider::fmi::fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(glider::fmi::fmi2ExitInitializationMode(h.c), fmi2Error);
    }
    h.log.assert_has(&["solver.min_step", "10", "solver.max_step = 5 s"]);
}
