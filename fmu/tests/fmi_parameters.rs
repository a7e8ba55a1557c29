//! Parameters that tell the truth: every `vehicle.*` constant reads the value the plant uses —
//! the preset's until the host sets it, the host's (0 included) after — and a value the host set
//! explicitly survives a later change of `vehicle.preset`, whatever its value.

mod fmi_common;
use fmi2_export::types::*;
use fmi2_export::{Fmi2Slave, Kind};
use fmi_common::*;
use glider::fmi::GliderSlave;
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
    for (preset, wings) in [(0, 1..=1), (1, 1..=8), (2, 1..=1), (3, 1..=1), (4, 1..=1)] {
        for wing in wings {
            let mut s = GliderSlave::new();
            set_int(&mut s, "vehicle.preset", preset);
            set_int(&mut s, "vehicle.wing_case", wing);
            // fly what the FMU would refuse too: this test is about the parameters
            s.config.autopilot.refuse_unstable = false;
            s.exit_initialization(0.0).unwrap_or_else(|e| panic!("preset {preset} wing {wing}: {e}"));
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
