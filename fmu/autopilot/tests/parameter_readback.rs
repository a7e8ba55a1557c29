//! Every parameter and input of the Autopilot FMU reads back what was set and is what the
//! autopilot uses: for every preset and both mission modes that have parameters of their own
//! (HGSM, steady glide), each is set, from the variable table, to its own value (different from
//! every other parameter's and from its default), and after fmi2ExitInitializationMode its getter
//! reads that value and the resolved autopilot (its `Autopilot`, the plant it reads, the sample
//! it started on) holds it, read through [`autopilot_value`], a map written from each
//! parameter's documented meaning and independent of the binding.

use autopilot::AutopilotSlave;
use fmi2_export::{Causality, Fmi2Slave, InstantiateContext, Kind};
use glider_plant::config::AutopilotMode;
use glider_plant::vehicles::{Preset, Vehicle};
use std::collections::BTreeMap;

/// What the resolved autopilot uses for `name` (`Some(None)`: not used in this mode); `None`:
/// no entry (a new parameter, to be added here). `set` gives the value set for another
/// parameter, for the depths the autopilot keeps only combined.
fn autopilot_value(s: &AutopilotSlave, name: &str, set: &dyn Fn(&str) -> f64) -> Option<Option<f64>> {
    let r = &s.resolved.as_ref().expect("resolved at initialisation").1;
    let ap = &r.autopilot;
    let hgsm = ap.mode == AutopilotMode::Hgsm;
    let o = &s.last; // the sample the logic started on
    Some(Some(match name {
        // the vehicle the plant model is: the preset (and KMOU wing case) whose hull mass,
        // volume and lift and moment slopes it has
        "vehicle.preset" => (0..=4)
            .find(|&c| {
                let v = Vehicle::preset(Preset::from_code(c).unwrap(), 1).unwrap();
                (v.hull_mass_kg, v.hull_volume_m3) == (r.plant.m_h_kg, r.plant.hull.v0_m3)
            })
            .map_or(-1.0, f64::from),
        "vehicle.wing_case" if set("vehicle.preset") as i32 == Preset::Kmou.code() => (1..=8)
            .find(|&w| {
                let v = Vehicle::preset(Preset::Kmou, w).unwrap();
                (v.hydro.k_l, v.hydro.k_m) == (r.plant.hydro.k_l, r.plant.hydro.k_m)
            })
            .map_or(-1.0, f64::from),
        "vehicle.wing_case" => return Some(None),
        "autopilot.mode" => ap.mode as i32 as f64, // the FMI codes are the enum's order
        "autopilot.max_cycles" => ap.max_cycles as f64,
        "autopilot.cycle_kind" => ap.count_kind.map_or(0, |k| k.code()) as f64,
        "autopilot.hgsm_yoyos" => ap.hgsm_yoyos as f64,
        "autopilot.dive_pitch" => ap.dive_pitch_rad,
        "autopilot.climb_pitch" => ap.climb_pitch_rad,
        // the autopilot keeps the depth where the climb ballast is set: dive depth - the margin
        "autopilot.dive_depth" => ap.pump_start_depth_m + set("autopilot.pump_start_above"),
        "autopilot.pump_start_above" => set("autopilot.dive_depth") - ap.pump_start_depth_m,
        "autopilot.surface_depth" => ap.surface_depth_m,
        // ... and the depth where a yo-yo turns: the top depth + the turn margin
        "autopilot.hgsm_top_depth" if hgsm => ap.hgsm_turn_depth_m - set("autopilot.hgsm_turn_margin"),
        "autopilot.hgsm_turn_margin" if hgsm => ap.hgsm_turn_depth_m - set("autopilot.hgsm_top_depth"),
        "autopilot.hgsm_top_depth" | "autopilot.hgsm_turn_margin" => return Some(None),
        "energy.communication_energy" => ap.communication_energy_j,
        "energy.communication_time" => ap.communication_time_s,
        // the inputs: the plant as the logic read it at the start
        "position.x" => o.x_m,
        "depth" => o.depth_m,
        "velocity.vertical" => o.vertical_speed_m_s,
        "engine.offset" => o.engine_offset,
        "movable_mass.position" => o.movable_mass_m,
        "energy.total" => o.energy_j,
        "position.y" => o.y_m,
        "attitude.pitch" => o.pitch_rad,
        "velocity.water_north" => o.water_m_s[0],
        "velocity.water_east" => o.water_m_s[1],
        "vehicle.preset_flown" => s.plant_vehicle.preset as f64,
        "vehicle.wing_case_flown" => s.plant_vehicle.wing_case as f64,
        "vehicle.tag" => s.plant_vehicle.tag as f64,
        // the route
        "nav.count" => ap.route.n as f64,
        "nav.acceptance_radius" => ap.route.acceptance_radius_m,
        "nav.lookahead" => ap.route.lookahead_m,
        "nav.patience" => ap.route.patience_s,
        "nav.current_correction" => ap.route.current_correction as i32 as f64,
        "gps.fix_error" => ap.route.gps.fix_error_m,
        "gps.acquisition_time" => ap.route.gps.acquisition_time_s,
        "gps.power" => ap.route.gps.power_w,
        "gps.seed" => ap.route.gps.seed as f64,
        n if n.starts_with("nav.north[") || n.starts_with("nav.east[") => {
            let i: usize = n[n.find('[').unwrap() + 1..n.len() - 1].parse().unwrap();
            if n.starts_with("nav.north") {
                ap.route.north_m[i - 1]
            } else {
                ap.route.east_m[i - 1]
            }
        }
        _ => return None,
    }))
}

fn instance() -> AutopilotSlave {
    AutopilotSlave::instantiate(&InstantiateContext { instance_name: "readback".into(), resource_dir: None }).unwrap()
}

fn get(s: &AutopilotSlave, v: &fmi2_export::Variable<AutopilotSlave>) -> f64 {
    match v.kind {
        Kind::Real { get, .. } => get(s),
        Kind::Integer { get, .. } => get(s) as f64,
        Kind::Boolean { get, .. } => get(s) as i32 as f64,
        Kind::String { .. } => panic!("{}: the Autopilot has no String variables", v.name),
    }
}

fn put(s: &mut AutopilotSlave, v: &fmi2_export::Variable<AutopilotSlave>, x: f64) {
    match v.kind {
        Kind::Real { set: Some(set), .. } => set(s, x),
        Kind::Integer { set: Some(set), .. } => set(s, x as i32),
        Kind::Boolean { set: Some(set), .. } => set(s, x != 0.0),
        _ => panic!("{} is not settable", v.name),
    }
}

/// The integers: the preset, a wing case and mode, small counts none of them the default.
fn integer_value(name: &str, preset: Preset, mode: i32) -> f64 {
    match name {
        "vehicle.preset" => preset.code() as f64,
        "vehicle.wing_case" => {
            if preset == Preset::Kmou {
                6.0
            } else {
                1.0
            }
        }
        "autopilot.mode" => mode as f64,
        "autopilot.max_cycles" => 7.0,
        "autopilot.cycle_kind" => 3.0,
        "autopilot.hgsm_yoyos" => 5.0,
        "nav.count" => 3.0,
        "vehicle.preset_flown" => 2.0,
        "vehicle.wing_case_flown" => 4.0,
        "vehicle.tag" => 123_456.0,
        "gps.seed" => 42.0,
        n => panic!("{n}: no value chosen for this Integer"),
    }
}

/// A Real's value: its default moved by `(k + 1)·10⁻⁴` of itself (of 1 for a default of 0), `k`
/// its index in the table, inwards where that leaves the range.
fn real_value(k: usize, default: f64, max: Option<f64>) -> f64 {
    let eps = (k as f64 + 1.0) * 1e-4;
    let scale = if default != 0.0 { default.abs() } else { 1.0 };
    let up = default + eps * scale;
    if up <= max.unwrap_or(f64::INFINITY) {
        up
    } else {
        default - eps * scale
    }
}

#[test]
fn every_autopilot_parameter_reads_back_and_is_what_the_autopilot_uses() {
    let model = AutopilotSlave::model();
    let settable: Vec<_> =
        model.variables.iter().filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input)).collect();
    let mut compared: BTreeMap<&str, usize> = settable.iter().map(|v| (v.name.as_str(), 0)).collect();
    for preset in [Preset::PetrelL, Preset::Kmou, Preset::SjtuLab, Preset::Utp, Preset::LeonardGraver] {
        for mode in [2, 3] {
            let what = format!("{preset:?}, mode {mode}");
            let mut s = instance();
            let mut values: BTreeMap<&str, f64> = BTreeMap::new();
            for v in settable.iter().filter(|v| matches!(v.kind, Kind::Integer { .. })) {
                let x = integer_value(&v.name, preset, mode);
                put(&mut s, v, x);
                values.insert(&v.name, x);
            }
            // the Booleans: each the other way from its default
            for v in settable.iter().filter(|v| matches!(v.kind, Kind::Boolean { .. })) {
                let x = 1.0 - get(&s, v);
                put(&mut s, v, x);
                values.insert(&v.name, x);
            }
            let defaults = s.clone();
            for (k, v) in model
                .variables
                .iter()
                .enumerate()
                .filter(|(_, v)| matches!(v.causality, Causality::Parameter | Causality::Input))
            {
                let Kind::Real { max, .. } = v.kind else { continue };
                let x = real_value(k, get(&defaults, v), max);
                put(&mut s, v, x);
                values.insert(&v.name, x);
            }
            let by_name = |n: &str| *settable.iter().find(|v| v.name == n).unwrap();
            // valid depths: the HGSM's top and margin between the surface and the pump start
            // where the defaults (Petrel-L's) do not fit the dive, the plant at the surface
            let (dive, above) = (values["autopilot.dive_depth"], values["autopilot.pump_start_above"]);
            if values["autopilot.hgsm_top_depth"] + values["autopilot.hgsm_turn_margin"] >= dive - above {
                for (n, x) in [
                    ("autopilot.hgsm_top_depth", 0.3 * (dive - above)),
                    ("autopilot.hgsm_turn_margin", 0.1 * (dive - above)),
                ] {
                    put(&mut s, by_name(n), x);
                    values.insert(n, x);
                }
            }
            let depth = 0.5 * values["autopilot.surface_depth"];
            put(&mut s, by_name("depth"), depth);
            values.insert("depth", depth);
            for (n, x) in &values {
                let default = get(&defaults, by_name(n));
                if matches!(by_name(n).kind, Kind::Real { .. }) {
                    assert_ne!(*x, default, "{what}: {n} keeps its default");
                    assert!(values.iter().all(|(m, y)| m == n || y != x), "{what}: {n} = {x} is another's value");
                }
            }
            s.exit_initialization(0.0).unwrap_or_else(|e| panic!("{what}: {e}"));
            let set = |n: &str| values[n];
            for v in &settable {
                let x = values[v.name.as_str()];
                assert_eq!(get(&s, v).to_bits(), x.to_bits(), "{what}: {} set to {x} reads {}", v.name, get(&s, v));
                let used = autopilot_value(&s, &v.name, &set)
                    .unwrap_or_else(|| panic!("{} has no entry in autopilot_value: add what it uses for it", v.name));
                if let Some(used) = used {
                    let close = (used - x).abs() <= 1e-9 * x.abs().max(1.0);
                    assert!(close, "{what}: {} set to {x}, the autopilot uses {used}", v.name);
                    *compared.get_mut(v.name.as_str()).unwrap() += 1;
                }
            }
        }
    }
    let never: Vec<_> = compared.iter().filter(|(_, c)| **c == 0).map(|(n, _)| *n).collect();
    assert!(never.is_empty(), "never compared with the autopilot: {never:?}");
}
