//! Every output of the FMU, of every type, reads the quantity its name means, on a set of
//! missions that makes every output move: the FMU stepped through its C functions and the
//! library model (`glider::model::Glider`) with the same configuration and inputs side by side,
//! every output compared bit for bit at every communication point.
//!
//! The outputs come from the variable table (every variable of causality output); what each
//! means is the map [`meaning`], written from the documented names (docs/fmu/README.md and the
//! descriptions of modelDescription.xml), not taken from the binding. The test fails
//! - if an output has no entry in the map (a new output must be added to it), or the map names
//!   one the table does not have, or one of another type;
//! - if an output reads another quantity than its name means at any point of any mission;
//! - if an output never changes over any mission: two outputs that both stay at 0 can read each
//!   other's quantity unnoticed.

mod fmi_common;
use fmi2_export::types::*;
use fmi2_export::{BaseType, Causality};
use fmi_common::*;
use glider::fmi::*;
use glider::model::{AutopilotMode, Config, CycleKind, Glider, Inputs, Outputs};
use glider::vehicles::Preset;
use std::collections::BTreeMap;

/// The model quantity an output means, by type.
#[derive(Clone, Copy)]
enum Quantity {
    Real(fn(&Outputs) -> f64),
    Integer(fn(&Outputs) -> i32),
    Boolean(fn(&Outputs) -> bool),
}

impl Quantity {
    fn base_type(self) -> BaseType {
        match self {
            Quantity::Real(_) => BaseType::Real,
            Quantity::Integer(_) => BaseType::Integer,
            Quantity::Boolean(_) => BaseType::Boolean,
        }
    }
    /// The value as bits, for a bit-for-bit comparison (a Boolean as 0/1).
    fn bits(self, o: &Outputs) -> u64 {
        match self {
            Quantity::Real(q) => q(o).to_bits(),
            Quantity::Integer(q) => q(o) as u32 as u64,
            Quantity::Boolean(q) => q(o) as u64,
        }
    }
}

/// Every output's meaning, from its documented name.
fn meaning() -> Vec<(&'static str, Quantity)> {
    use Quantity::{Boolean as B, Integer as I, Real as R};
    vec![
        ("position.x", R(|o| o.x_m)),
        ("depth", R(|o| o.depth_m)),
        ("attitude.pitch", R(|o| o.pitch_rad)),
        ("attitude.pitch_rate", R(|o| o.pitch_rate_rad_s)),
        ("flow.speed", R(|o| o.speed_m_s)),
        ("flow.angle_of_attack", R(|o| o.alpha_rad)),
        ("flow.glide_angle", R(|o| o.glide_angle_rad)),
        ("velocity.vertical", R(|o| o.vertical_speed_m_s)),
        ("velocity.horizontal", R(|o| o.horizontal_speed_m_s)),
        ("buoyancy.net", R(|o| o.net_buoyancy_n)),
        ("engine.state", R(|o| o.engine_state)),
        ("engine.offset", R(|o| o.engine_offset)),
        ("movable_mass.position", R(|o| o.movable_mass_m)),
        ("movable_mass.command", R(|o| o.movable_mass_cmd_m)),
        ("env.density", R(|o| o.density_kg_m3)),
        ("env.temperature", R(|o| o.temperature_c)),
        ("env.pressure", R(|o| o.pressure_pa)),
        ("current.x", R(|o| o.current_x_m_s)),
        ("current.z", R(|o| o.current_z_m_s)),
        ("power.drag", R(|o| o.drag_power_w)),
        ("power.pump", R(|o| o.pump_power_w)),
        ("power.valve", R(|o| o.valve_power_w)),
        ("power.movable_mass", R(|o| o.movable_mass_power_w)),
        ("energy.pump", R(|o| o.energy_pump_j)),
        ("energy.valve", R(|o| o.energy_valve_j)),
        ("energy.movable_mass", R(|o| o.energy_movable_mass_j)),
        ("energy.hotel", R(|o| o.energy_hotel_j)),
        ("energy.communication", R(|o| o.energy_communication_j)),
        ("energy.total", R(|o| o.energy_total_j)),
        ("cycle.range", R(|o| o.cycle_range_m)),
        ("cycle.energy", R(|o| o.cycle_energy_j)),
        ("cycle.time", R(|o| o.cycle_time_s)),
        ("range_per_energy", R(|o| o.range_per_energy_m_j)),
        ("phase", I(|o| o.phase)),
        ("cycle.count", I(|o| o.cycle_count)),
        ("cycle.kind", I(|o| o.cycle_kind)),
        ("yoyo.range", R(|o| o.yoyo.range_m)),
        ("yoyo.energy", R(|o| o.yoyo.energy_j)),
        ("yoyo.time", R(|o| o.yoyo.time_s)),
        ("yoyo.range_per_energy", R(|o| o.yoyo_range_per_energy_m_j)),
        ("yoyo.count", I(|o| o.yoyo_count)),
        ("surfacing.range", R(|o| o.surfacing.range_m)),
        ("surfacing.energy", R(|o| o.surfacing.energy_j)),
        ("surfacing.time", R(|o| o.surfacing.time_s)),
        ("surfacing.range_per_energy", R(|o| o.surfacing_range_per_energy_m_j)),
        ("surfacing.count", I(|o| o.surfacing_count)),
        ("descent.range", R(|o| o.descent.range_m)),
        ("descent.energy", R(|o| o.descent.energy_j)),
        ("descent.time", R(|o| o.descent.time_s)),
        ("descent.range_per_energy", R(|o| o.descent_range_per_energy_m_j)),
        ("descent.count", I(|o| o.descent_count)),
        ("deployment.range_per_energy", R(|o| o.deployment_range_per_energy_m_j)),
        ("deployment.complete", B(|o| o.deployment_complete)),
        ("stalled", B(|o| o.stalled)),
        ("position.y", R(|o| o.y_m)),
        ("attitude.roll", R(|o| o.roll_rad)),
        ("attitude.heading", R(|o| o.heading_rad)),
        ("attitude.roll_rate", R(|o| o.roll_rate_rad_s)),
        ("attitude.yaw_rate", R(|o| o.yaw_rate_rad_s)),
        ("attitude.turn_rate", R(|o| o.turn_rate_rad_s)),
        ("flow.sideslip", R(|o| o.sideslip_rad)),
        ("flow.sway", R(|o| o.sway_m_s)),
        ("flow.side_force", R(|o| o.side_force_n)),
        ("velocity.over_ground", R(|o| o.speed_over_ground_m_s)),
        ("velocity.course", R(|o| o.course_over_ground_rad)),
        ("roll_actuator.position", R(|o| o.roll_actuator)),
        ("roll_actuator.command", R(|o| o.roll_cmd)),
        ("heading.gain", R(|o| o.heading_gain)),
        ("nav.active", I(|o| o.nav_active)),
        ("nav.distance", R(|o| o.nav_distance_m)),
        ("nav.cross_track", R(|o| o.nav_cross_track_m)),
        ("nav.dr_north", R(|o| o.nav_dr_north_m)),
        ("nav.dr_east", R(|o| o.nav_dr_east_m)),
        ("nav.current_north", R(|o| o.nav_current_north_m_s)),
        ("nav.current_east", R(|o| o.nav_current_east_m_s)),
        ("nav.fix_count", I(|o| o.nav_fix_count)),
        ("nav.fix_time", R(|o| o.nav_fix_time_s)),
        ("nav.worst_miss", R(|o| o.nav_worst_miss_m)),
        ("nav.course", R(|o| o.nav_course_rad)),
        ("nav.ferry_angle", R(|o| o.nav_ferry_angle_rad)),
        ("velocity.water_north", R(|o| o.water_north_m_s)),
        ("vehicle.preset_flown", I(|o| o.vehicle_preset)),
        ("vehicle.wing_case_flown", I(|o| o.vehicle_wing_case)),
        ("vehicle.tag", I(|o| o.vehicle_tag)),
        ("velocity.water_east", R(|o| o.water_east_m_s)),
        ("heading.turn_gain", R(|o| o.heading_turn_gain)),
        ("heading.time_constant", R(|o| o.heading_time_constant_s)),
        ("rudder.angle", R(|o| o.rudder_rad)),
        ("rudder.command", R(|o| o.rudder_cmd_rad)),
        ("current.y", R(|o| o.current_y_m_s)),
        ("power.roll_actuator", R(|o| o.roll_power_w)),
        ("power.rudder", R(|o| o.rudder_power_w)),
    ]
}

/// A parameter the host sets before initialisation.
#[derive(Clone, Copy, Debug)]
enum Par {
    R(&'static str, f64),
    I(&'static str, i32),
    B(&'static str, bool),
}

/// One mission: the parameters as the host sets them and the same configuration for the
/// library, the inputs of every step, the communication step and the end.
struct Mission {
    name: &'static str,
    params: Vec<Par>,
    config: Config,
    /// The inputs of the step that starts at `t_s`, from the plant's resolved autopilot.
    inputs: fn(t_s: f64, g: &Glider) -> Inputs,
    dt_s: f64,
    end_s: f64,
}

fn no_inputs(_: f64, _: &Glider) -> Inputs {
    Inputs::default()
}

/// Petrel-L (the default vehicle) on a shallow mission: 150 m dives, pumping from 130 m, 60 s
/// of communication at the surface.
fn shallow(params: &mut Vec<Par>) -> Config {
    let mut c = Config::default();
    c.autopilot.dive_depth_m = Some(150.0);
    c.autopilot.pump_start_above_m = Some(20.0);
    c.energy.communication_time_s = 60.0;
    params.extend([
        Par::R("autopilot.dive_depth", 150.0),
        Par::R("autopilot.pump_start_above", 20.0),
        Par::R("energy.communication_time", 60.0),
    ]);
    c
}

fn missions() -> Vec<Mission> {
    let mut v = Vec::new();

    // CGSM (the default mode): two surface-to-surface cycles; the run ends at the mission's end.
    let mut p = vec![Par::I("autopilot.max_cycles", 2)];
    let mut c = shallow(&mut p);
    c.autopilot.max_cycles = 2;
    v.push(Mission { name: "cgsm", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 20_000.0 });

    // HGSM: a descent leg, two yo-yos and a surfacing leg between 40 m (turning at 50 m) and
    // 150 m, to the end of the surfacing; one yo-yo a deployment, so the deployment completes.
    let mut p = vec![
        Par::I("autopilot.mode", 2),
        Par::R("autopilot.hgsm_top_depth", 40.0),
        Par::R("autopilot.hgsm_turn_margin", 10.0),
        Par::I("autopilot.hgsm_yoyos", 3),
        Par::I("autopilot.deployment_yoyos", 1),
        Par::I("autopilot.max_cycles", 1),
        Par::I("autopilot.cycle_kind", 4),
    ];
    let mut c = shallow(&mut p);
    c.autopilot.mode = AutopilotMode::Hgsm;
    c.autopilot.hgsm_top_depth_m = 40.0;
    c.autopilot.hgsm_turn_margin_m = 10.0;
    c.autopilot.hgsm_yoyos = 3;
    c.autopilot.deployment_yoyos = 1;
    c.autopilot.max_cycles = 1;
    c.autopilot.count_kind = Some(CycleKind::Surfacing);
    v.push(Mission { name: "hgsm", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 40_000.0 });

    // A steady climb at the climb trim from 100 m.
    let p =
        vec![Par::I("autopilot.mode", 3), Par::B("autopilot.steady_glide_climb", true), Par::R("init.depth", 100.0)];
    let mut c = Config::default();
    c.autopilot.mode = AutopilotMode::SteadyGlide;
    c.autopilot.steady_glide_climb = true;
    c.init.start_depth_m = 100.0;
    v.push(Mission { name: "steady climb", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 400.0 });

    // Guided (KMOU, wing case 2): held at the surface talking, then a dive and a climb under the
    // pitch hold, with a current added through the inputs.
    let p = vec![Par::I("vehicle.preset", 1), Par::I("vehicle.wing_case", 2), Par::I("autopilot.mode", 4)];
    let mut c = Config::for_preset(Preset::Kmou);
    c.vehicle.wing_case = 2;
    c.autopilot.mode = AutopilotMode::Guided;
    fn guided(t_s: f64, g: &Glider) -> Inputs {
        let ap = g.autopilot();
        let base = Inputs { pitch_hold: true, current_add_x_m_s: 0.05, current_add_z_m_s: 0.002, ..Inputs::default() };
        if t_s < 60.0 {
            Inputs { surface_hold: true, pitch_cmd_rad: ap.dive_pitch_rad, communication_power_w: 4.0, ..base }
        } else if t_s < 300.0 {
            Inputs {
                pitch_cmd_rad: ap.dive_pitch_rad,
                movable_mass_cmd_m: ap.ff_dive_m,
                buoyancy_cmd: ap.dive_target - ap.neutral_engine,
                ..base
            }
        } else {
            Inputs {
                pitch_cmd_rad: ap.climb_pitch_rad,
                movable_mass_cmd_m: ap.ff_climb_m,
                buoyancy_cmd: ap.climb_target - ap.neutral_engine,
                ..base
            }
        }
    }
    v.push(Mission { name: "guided", params: p, config: c, inputs: guided, dt_s: 5.0, end_s: 480.0 });

    // CGSM dives under a uniform current and under a depth profile.
    let mut p = vec![
        Par::I("current.kind", 1),
        Par::R("current.uniform_x", -0.1),
        Par::R("current.uniform_y", 0.04),
        Par::R("current.uniform_z", 0.01),
    ];
    let mut c = shallow(&mut p);
    c.current.kind = glider::config::current::CurrentKind::Uniform;
    c.current.uniform_x_m_s = -0.1;
    c.current.uniform_y_m_s = 0.04;
    c.current.uniform_z_m_s = 0.01;
    v.push(Mission { name: "uniform current", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 300.0 });
    let profile = [(0.0, 0.2, -0.05, 0.0), (50.0, 0.0, 0.03, 0.005), (150.0, -0.1, 0.0, -0.002)];
    let mut p = vec![Par::I("current.kind", 2), Par::I("current.count", profile.len() as i32)];
    let mut c = shallow(&mut p);
    c.current.kind = glider::config::current::CurrentKind::Profile;
    c.current.profile_count = profile.len();
    const DEPTH: [&str; 3] = ["current.depth[1]", "current.depth[2]", "current.depth[3]"];
    const CX: [&str; 3] = ["current.cx[1]", "current.cx[2]", "current.cx[3]"];
    const CY: [&str; 3] = ["current.cy[1]", "current.cy[2]", "current.cy[3]"];
    const CZ: [&str; 3] = ["current.cz[1]", "current.cz[2]", "current.cz[3]"];
    for (i, (d, x, y, z)) in profile.into_iter().enumerate() {
        c.current.profile_depth_m[i] = d;
        c.current.profile_cx_m_s[i] = x;
        c.current.profile_cy_m_s[i] = y;
        c.current.profile_cz_m_s[i] = z;
        p.extend([Par::R(DEPTH[i], d), Par::R(CX[i], x), Par::R(CY[i], y), Par::R(CZ[i], z)]);
    }
    v.push(Mission { name: "profile current", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 600.0 });

    // A stall: any glide is slower than 1 m/s vertically, so the stall is flagged 60 s into the
    // dive.
    let mut p = vec![Par::R("autopilot.stall_speed", 1.0), Par::R("autopilot.stall_time", 60.0)];
    let mut c = shallow(&mut p);
    c.autopilot.stall_speed_m_s = 1.0;
    c.autopilot.stall_time_s = 60.0;
    v.push(Mission { name: "stall", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 600.0 });

    // Turning (docs/physics.md §15): a CGSM dive with the movable mass rotated to port and then
    // to starboard, once beyond its travel (0.4 rad here), a rudder (0.3 rad of travel, 1 W) to
    // either side, once beyond its travel, and an east current added through the inputs.
    let mut p = vec![
        Par::R("vehicle.roll_travel", 0.4),
        Par::R("vehicle.rudder_travel", 0.3),
        Par::R("vehicle.rudder_power", 1.0),
    ];
    let mut c = shallow(&mut p);
    c.vehicle.lateral.roll_travel = Some(0.4);
    c.vehicle.lateral.rudder_travel_rad = Some(0.3);
    c.vehicle.lateral.rudder_power_w = Some(1.0);
    fn turning(t_s: f64, _: &Glider) -> Inputs {
        let (roll_cmd, rudder_cmd_rad) = match t_s {
            t if t < 200.0 => (0.3, 0.2),
            t if t < 400.0 => (0.6, -0.5),
            _ => (-0.25, 0.0),
        };
        // from 700 s the heading loop steers to 1 rad (designed then)
        let (heading_hold, heading_cmd_rad) = (t_s >= 700.0, 1.0);
        Inputs { roll_cmd, rudder_cmd_rad, current_add_y_m_s: 0.05, heading_hold, heading_cmd_rad, ..Inputs::default() }
    }
    v.push(Mission { name: "turning", params: p, config: c, inputs: turning, dt_s: 5.0, end_s: 1000.0 });
    // A route (docs/physics.md §18): two waypoints 1.5 km north, then 1.5 km east of it, reached
    // within 150 m, the shallow CGSM steering along them (the vehicle turns on some 250 m at its
    // limited roll: a shorter leg it would circle)
    let mut p = vec![
        Par::I("nav.count", 2),
        Par::R("nav.north[1]", 1500.0),
        Par::R("nav.north[2]", 1500.0),
        Par::R("nav.east[2]", 1500.0),
        Par::R("nav.acceptance_radius", 150.0),
    ];
    let mut c = shallow(&mut p);
    c.nav.count = 2;
    c.nav.north_m[..2].copy_from_slice(&[1500.0, 1500.0]);
    c.nav.east_m[1] = 1500.0;
    c.nav.acceptance_radius_m = 150.0;
    v.push(Mission { name: "route", params: p, config: c, inputs: no_inputs, dt_s: 5.0, end_s: 12_000.0 });
    v
}

/// The outputs of the table, each with its meaning; fails naming every output without one.
fn bound_outputs() -> Vec<(&'static str, u32, Quantity)> {
    let map: BTreeMap<&str, Quantity> = meaning().into_iter().collect();
    assert_eq!(map.len(), meaning().len(), "a name twice in the meaning map");
    let table: Vec<_> = model().variables.iter().filter(|v| v.causality == Causality::Output).collect();
    let missing: Vec<&str> =
        table.iter().filter(|v| !map.contains_key(v.name.as_str())).map(|v| v.name.as_str()).collect();
    assert!(
        missing.is_empty(),
        "outputs without a meaning in fmu/tests/fmi_outputs.rs `meaning()`: add them: {missing:?}"
    );
    for name in map.keys() {
        assert!(table.iter().any(|v| v.name == *name), "`{name}` in the meaning map is not an output of the table");
    }
    table
        .iter()
        .map(|v| {
            let (name, q) = map.get_key_value(v.name.as_str()).map(|(n, q)| (*n, *q)).unwrap();
            assert_eq!(v.kind.base_type(), q.base_type(), "`{name}`: the table's type is not the meaning's");
            (name, v.value_reference, q)
        })
        .collect()
}

/// Every output through the C ABI, as bits in the order of `outputs` (one call per type).
fn read_all(h: &Host, outputs: &[(&str, u32, Quantity)]) -> Vec<u64> {
    let mut bits = vec![0u64; outputs.len()];
    for t in [BaseType::Real, BaseType::Integer, BaseType::Boolean] {
        let at: Vec<usize> = (0..outputs.len()).filter(|&i| outputs[i].2.base_type() == t).collect();
        let vrs: Vec<u32> = at.iter().map(|&i| outputs[i].1).collect();
        let n = vrs.len();
        let got: Vec<u64> = match t {
            BaseType::Real => {
                let mut v = vec![f64::NAN; n];
                h.ok(unsafe { fmi2GetReal(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, "fmi2GetReal");
                v.into_iter().map(f64::to_bits).collect()
            }
            BaseType::Integer => {
                let mut v = vec![i32::MIN; n];
                h.ok(unsafe { fmi2GetInteger(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, "fmi2GetInteger");
                v.into_iter().map(|x| x as u32 as u64).collect()
            }
            BaseType::Boolean => {
                let mut v = vec![-1; n];
                h.ok(unsafe { fmi2GetBoolean(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, "fmi2GetBoolean");
                v.into_iter().map(|x| x as u32 as u64).collect()
            }
            BaseType::String => unreachable!("the loop asks for Real, Integer and Boolean outputs"),
        };
        for (i, b) in at.into_iter().zip(got) {
            bits[i] = b;
        }
    }
    bits
}

fn set_param(h: &Host, p: Par) {
    let s = match p {
        Par::R(n, v) => h.set_real(n, v),
        Par::I(n, v) => h.set_int(n, v),
        Par::B(n, v) => h.set_bool(n, v),
    };
    h.ok(s, &format!("setting {p:?}"));
}

fn set_inputs(h: &Host, i: &Inputs) {
    for (name, v) in [
        ("control.movable_mass", i.movable_mass_cmd_m),
        ("control.buoyancy", i.buoyancy_cmd),
        ("current.added_x", i.current_add_x_m_s),
        ("current.added_z", i.current_add_z_m_s),
        ("control.pitch", i.pitch_cmd_rad),
        ("control.communication_power", i.communication_power_w),
        ("control.roll", i.roll_cmd),
        ("control.rudder", i.rudder_cmd_rad),
        ("current.added_y", i.current_add_y_m_s),
        ("control.heading", i.heading_cmd_rad),
    ] {
        h.ok(h.set_real(name, v), name);
    }
    h.ok(h.set_bool("control.pitch_hold", i.pitch_hold), "control.pitch_hold");
    h.ok(h.set_bool("control.surface_hold", i.surface_hold), "control.surface_hold");
    h.ok(h.set_bool("control.heading_hold", i.heading_hold), "control.heading_hold");
}

fn describe(q: Quantity, bits: u64) -> String {
    match q {
        Quantity::Real(_) => format!("{:?}", f64::from_bits(bits)),
        _ => format!("{}", bits as u32 as i32),
    }
}

/// Flies `m` through the C ABI and in the library side by side, comparing every output at every
/// communication point; gives, per output, whether it changed over the run, and the steps taken.
fn fly(m: &Mission, outputs: &[(&str, u32, Quantity)], trace: &mut [Vec<u64>]) -> (Vec<bool>, usize) {
    let mut h = Host::new(m.name);
    for &p in &m.params {
        set_param(&h, p);
    }
    h.init();
    let mut g = Glider::new(&m.config).unwrap_or_else(|e| panic!("{}: {e}", m.name));
    let mut moved = vec![false; outputs.len()];
    let mut first = Vec::new();
    let mut steps = 0;
    loop {
        let o = g.outputs();
        let abi = read_all(&h, outputs);
        assert_eq!(h.real("time").to_bits(), (h.t).to_bits(), "{}: time", m.name);
        assert_eq!(o.time_s.to_bits(), h.t.to_bits(), "{}: the library's time", m.name);
        for (i, (name, _, q)) in outputs.iter().enumerate() {
            let lib = q.bits(&o);
            assert!(
                abi[i] == lib,
                "{}: `{name}` at t = {} s: the FMU says {}, the model's quantity is {}",
                m.name,
                h.t,
                describe(*q, abi[i]),
                describe(*q, lib)
            );
        }
        for (t, b) in trace.iter_mut().zip(&abi) {
            t.push(*b);
        }
        if first.is_empty() {
            first = abi;
        } else {
            for (i, b) in abi.iter().enumerate() {
                moved[i] |= *b != first[i];
            }
        }
        if h.t >= m.end_s {
            break;
        }
        let inputs = (m.inputs)(h.t, &g);
        set_inputs(&h, &inputs);
        let report = g.step(m.dt_s, &inputs).unwrap_or_else(|e| panic!("{}: the library's step: {e}", m.name));
        let s = h.step(m.dt_s);
        steps += 1;
        if report.finished {
            assert_eq!(s, fmi2Discard, "{}: the mission's end is fmi2Discard", m.name);
            h.t += m.dt_s;
            let o = g.outputs();
            let abi = read_all(&h, outputs);
            for (i, (name, _, q)) in outputs.iter().enumerate() {
                assert!(abi[i] == q.bits(&o), "{}: `{name}` at the mission's end", m.name);
                moved[i] |= abi[i] != first[i];
                trace[i].push(abi[i]);
            }
            break;
        }
        h.ok(s, "fmi2DoStep");
    }
    (moved, steps)
}

#[test]
fn every_output_reads_the_quantity_its_name_means_on_missions_that_move_it() {
    let outputs = bound_outputs();
    let missions = missions();
    let mut movers: Vec<Vec<&str>> = vec![Vec::new(); outputs.len()];
    let mut trace: Vec<Vec<u64>> = vec![Vec::new(); outputs.len()];
    for m in &missions {
        let t0 = std::time::Instant::now();
        let (moved, steps) = fly(m, &outputs, &mut trace);
        eprintln!("{}: {steps} steps of {} s, {:.2} s", m.name, m.dt_s, t0.elapsed().as_secs_f64());
        for i in 0..outputs.len() {
            if moved[i] {
                movers[i].push(m.name);
            }
        }
    }
    // The vehicle's identity is constant over a run: it must differ between missions of
    // different vehicles instead.
    let constant_of_the_run = ["vehicle.preset_flown", "vehicle.wing_case_flown", "vehicle.tag"];
    let mut never = Vec::new();
    for (i, (name, _, _)) in outputs.iter().enumerate() {
        eprintln!("{name:30} moves in {:?}", movers[i]);
        if constant_of_the_run.contains(name) {
            let seen: std::collections::BTreeSet<u64> = trace[i].iter().copied().collect();
            assert!(movers[i].is_empty(), "`{name}` changes during a run: {:?}", movers[i]);
            if seen.len() < 2 {
                never.push(*name);
            }
        } else if movers[i].is_empty() {
            never.push(*name);
        }
    }
    assert!(never.is_empty(), "outputs that never change in any mission (add a mission that moves them): {never:?}");
    // Two outputs of one type with the same values at every point of every mission could read
    // each other's quantity unnoticed: every pair differs somewhere.
    let mut alike = Vec::new();
    for i in 0..outputs.len() {
        for j in i + 1..outputs.len() {
            if outputs[i].2.base_type() == outputs[j].2.base_type() && trace[i] == trace[j] {
                alike.push((outputs[i].0, outputs[j].0));
            }
        }
    }
    assert!(alike.is_empty(), "outputs the missions do not tell apart (add a mission where they differ): {alike:?}");
}
