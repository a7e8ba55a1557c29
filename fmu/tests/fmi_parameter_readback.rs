//! Every parameter reads back what was set and is what the plant uses: for every preset, every
//! engine kind and two variants of the enumerations (the models each one selects), every
//! parameter of the variable table — generated from the table, so a new one is covered or named
//! — is set to its own value, different from every other parameter's and from its default (the
//! preset's, the engine's), and after fmi2ExitInitializationMode
//! - its getter reads exactly that value, and
//! - the built plant (its `Plant`, engine, autopilot, water and current models, hull, solver
//!   limits, envelope and initial state) holds it, read through [`plant_value`], a map written
//!   from each parameter's documented meaning and independent of the binding.
//!
//! Two constants that every preset gives the same value (both 0 for an engine kind, say) are
//! told apart here: a setter or builder that reads one for the other passes where the values are
//! the presets', not here.

mod fmi_common;
use fmi2_export::{Causality, Fmi2Slave, Kind};
use fmi_common::*;
use glider::fmi::GliderSlave;
use glider::model::Glider;
use glider::physics::buoyancy_engine::Engine;
use glider::physics::currents::Current;
use glider::physics::hull::{seed003_hull_drag_ratio, Compression};
use glider::physics::roll_actuator::RollKind;
use glider::physics::seawater::Water;
use glider::vehicles::{EngineType, Preset, Vehicle};
use std::collections::BTreeMap;

/// The points of the TEOS-10 water model's depth grid (physics::seawater), less one.
const WATER_GRID_INTERVALS: f64 = 256.0;

/// Parameters the plant keeps no value of, with the reason and where they are checked instead.
const NOT_KEPT: [(&str, &str); 5] = [
    ("vehicle.preset", "it picks the defaults, and every one of them is set here; fmi_parameters.rs compares every default with each preset's"),
    ("vehicle.wing_case", "it picks the KMOU coefficient set, and every coefficient is set here; fmi_parameters.rs compares each case's"),
    ("autopilot.refuse_unstable", "a check at initialisation, not a value the plant keeps (set false here, so that no flight test runs); config_errors.rs checks the refusal"),
    ("nav.origin_latitude", "the origin of nav.waypoints' geographic waypoints: the plant keeps the waypoints it converts them to, in metres; a_text_route_reads_back_and_is_the_route_the_plant_flies checks them"),
    ("nav.origin_longitude", "as nav.origin_latitude"),
];

/// The String parameters, read back by [`a_text_route_reads_back_and_is_the_route_the_plant_flies`]
/// (the Real, Integer and Boolean ones by the table-wide test).
const STRING_PARAMETERS: [&str; 1] = ["nav.waypoints"];

/// What the plant holds for a parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Held {
    /// The value the plant uses, in the parameter's unit.
    Value(f64),
    /// The plant does not use this parameter in this configuration (another model is selected).
    Unused,
}
use Held::{Unused, Value};

/// What the plant uses for `name`, from its documented meaning; `None`: no entry (a new
/// parameter, to be added here). `set` gives the value set for another parameter, for the
/// quantities the plant keeps only combined (a depth difference, a sum, a scaled coefficient).
fn plant_value(g: &Glider, s: &GliderSlave, name: &str, set: &dyn Fn(&str) -> f64) -> Option<Held> {
    let p = g.plant();
    let h = &p.hydro;
    let ap = g.autopilot();
    let st = g.state();
    let b = |x: bool| Value(if x { 1.0 } else { 0.0 });
    if let Some(held) = engine_value(&p.engine, name) {
        return Some(held);
    }
    if let Some((array, i)) = indexed(name) {
        return table_value(g, array, i, set);
    }
    let shape_factor = || {
        let share = set("hull.drag_share");
        1.0 - share + share * seed003_hull_drag_ratio(set("hull.shape") as u8).unwrap()
    };
    let hgsm = ap.mode == glider::config::AutopilotMode::Hgsm;
    Some(match name {
        "vehicle.g" => Value(p.g_m_s2),
        "vehicle.hull_mass" => Value(p.m_h_kg),
        "vehicle.movable_mass" => Value(p.m_mm_kg),
        "vehicle.trim_mass" => Value(p.trim_mass.mass_kg),
        "vehicle.trim_mass_r1" => Value(p.trim_mass.r1_m),
        "vehicle.trim_mass_r3" => Value(p.trim_mass.r3_m),
        "vehicle.added_mass_x1" => Value(p.m_f1_kg),
        "vehicle.added_mass_x3" => Value(p.m_f3_kg),
        "vehicle.inertia" => Value(p.j2_kg_m2),
        "vehicle.r_p3" => Value(p.r_p3_m),
        "vehicle.hull_volume" => Value(p.hull.v0_m3),
        "vehicle.k_l0" => Value(h.k_l0),
        "vehicle.k_l" => Value(h.k_l),
        // the hull shape scales the hull's share of K_D0 (docs/physics.md §4)
        "vehicle.k_d0" => Value(h.k_d0 / shape_factor()),
        "vehicle.k_d" => Value(h.k_d),
        "vehicle.k_m0" => Value(h.k_m0),
        "vehicle.k_m" => Value(h.k_m),
        "vehicle.k_q1" => Value(h.k_q1),
        "vehicle.k_qv" => Value(h.k_qv),
        "vehicle.k_q2" => Value(h.k_q2),
        "vehicle.shifter_travel" => Value(p.shifter.travel_m),
        "vehicle.shifter_speed" => Value(p.shifter.speed_m_s),
        "vehicle.shifter_tau" => Value(p.shifter.tau_s),
        "vehicle.shifter_power" => Value(p.shifter.power_w),
        "vehicle.dynamics" => Value(p.dynamics as i32 as f64),
        // the lateral-directional constants, the roll actuator and the rudder (docs/physics.md §15)
        "vehicle.added_mass_x2" => Value(p.lateral.m_f2_kg),
        "vehicle.inertia_x1" => Value(p.lateral.j1_kg_m2),
        "vehicle.inertia_x3" => Value(p.lateral.j3_kg_m2),
        "vehicle.k_beta" => Value(p.lateral.k_beta),
        "vehicle.k_mr" => Value(p.lateral.k_mr),
        "vehicle.k_my" => Value(p.lateral.k_my),
        "vehicle.k_db" => Value(p.lateral.k_db),
        "vehicle.k_p1" => Value(p.lateral.k_p1),
        "vehicle.k_pv" => Value(p.lateral.k_pv),
        "vehicle.k_pv2" => Value(p.lateral.k_pv2),
        "vehicle.k_r1" => Value(p.lateral.k_r1),
        "vehicle.k_rv" => Value(p.lateral.k_rv),
        "vehicle.k_rv2" => Value(p.lateral.k_rv2),
        "vehicle.k_fs_delta" => Value(p.lateral.k_fs_delta),
        "vehicle.k_my_delta" => Value(p.lateral.k_my_delta),
        "vehicle.k_d_delta" => Value(p.lateral.k_d_delta),
        "vehicle.roll_kind" => Value(match p.roll.kind {
            RollKind::Rotation => 0.0,
            RollKind::Shift => 1.0,
        }),
        "vehicle.roll_travel" => Value(p.roll.servo.travel_m),
        "vehicle.roll_speed" => Value(p.roll.servo.speed_m_s),
        "vehicle.roll_tau" => Value(p.roll.servo.tau_s),
        "vehicle.roll_power" => Value(p.roll.servo.power_w),
        "vehicle.rudder_travel" => Value(p.rudder.travel_m),
        "vehicle.rudder_speed" => Value(p.rudder.speed_m_s),
        "vehicle.rudder_tau" => Value(p.rudder.tau_s),
        "vehicle.rudder_power" => Value(p.rudder.power_w),
        "vehicle.preset" | "vehicle.wing_case" | "autopilot.refuse_unstable" => Unused,
        "nav.origin_latitude" | "nav.origin_longitude" => Unused,
        "engine.kind" => Value(match p.engine {
            Engine::OilBladder(_) => 1.0,
            Engine::Piston(_) => 2.0,
            Engine::WaterPump(_) => 3.0,
        }),
        "engine.dive_ballast" => Value(ap.dive_amount),
        "engine.climb_ballast" => Value(ap.climb_amount),
        "engine.surfacing_ballast" if hgsm => Value(ap.surfacing_climb_amount),
        "engine.surfacing_ballast" => Unused,
        // hull: K_D0 = share of the preset K_D0 scaled by the shape's drag ratio
        "hull.shape" => {
            let share = set("hull.drag_share");
            let ratio = (h.k_d0 / set("vehicle.k_d0") - 1.0 + share) / share;
            Value((0..=2).find(|&c| (seed003_hull_drag_ratio(c).unwrap() - ratio).abs() < 1e-9).map_or(-1.0, f64::from))
        }
        "hull.drag_share" => {
            let ratio = seed003_hull_drag_ratio(set("hull.shape") as u8).unwrap();
            Value((h.k_d0 / set("vehicle.k_d0") - 1.0) / (ratio - 1.0))
        }
        "hull.compression" => Value(match p.hull.compression {
            Compression::None => 1.0,
            Compression::Fit { .. } => 2.0,
            Compression::Generic { .. } => 3.0,
        }),
        "hull.fit_r1" | "hull.fit_r2" | "hull.eps_p" | "hull.eps_t" | "hull.t0" => match (p.hull.compression, name) {
            (Compression::Fit { r1_ml_m2, .. }, "hull.fit_r1") => Value(r1_ml_m2),
            (Compression::Fit { r2_ml_m, .. }, "hull.fit_r2") => Value(r2_ml_m),
            (Compression::Generic { eps_p_per_pa, .. }, "hull.eps_p") => Value(eps_p_per_pa),
            (Compression::Generic { eps_t_per_k, .. }, "hull.eps_t") => Value(eps_t_per_k),
            (Compression::Generic { t0_c, .. }, "hull.t0") => Value(t0_c),
            _ => Unused,
        },
        // sea water
        "env.water_model" => Value(match p.water {
            Water::Constant { .. } => 0.0,
            Water::ScsFit { .. } => 1.0,
            Water::Teos10 { .. } => 2.0,
        }),
        "env.constant_density" | "env.constant_temperature" | "env.fit_valid_to" | "env.table.count" => {
            match (&p.water, name) {
                (Water::Constant { density_kg_m3, .. }, "env.constant_density") => Value(*density_kg_m3),
                (Water::Constant { temperature_c, .. }, "env.constant_temperature") => Value(*temperature_c),
                // the fit is held beyond its valid depth: the shallowest depth from which the
                // density no longer changes
                (Water::ScsFit { valid_to_m, .. }, "env.fit_valid_to") => Value(*valid_to_m),
                (Water::Teos10 { .. }, "env.table.count") => Value(teos10_rows(g, set) as f64),
                _ => Unused,
            }
        }
        // currents
        "current.kind" => Value(match p.current {
            Current::None => 0.0,
            Current::Uniform { .. } => 1.0,
            Current::Profile { .. } => 2.0,
        }),
        "current.uniform_x" | "current.uniform_y" | "current.uniform_z" | "current.count" => match (p.current, name) {
            (Current::Uniform { cx_m_s, .. }, "current.uniform_x") => Value(cx_m_s),
            (Current::Uniform { cy_m_s, .. }, "current.uniform_y") => Value(cy_m_s),
            (Current::Uniform { cz_m_s, .. }, "current.uniform_z") => Value(cz_m_s),
            (Current::Profile { n, .. }, "current.count") => Value(n as f64),
            _ => Unused,
        },
        // the autopilot and the mission
        "autopilot.mode" => Value(ap.mode as i32 as f64), // the FMI codes are the enum's order
        "autopilot.dive_pitch" => Value(ap.dive_pitch_rad),
        "autopilot.climb_pitch" => Value(ap.climb_pitch_rad),
        // the autopilot keeps the depth where the climb ballast is set: dive depth - the margin
        "autopilot.dive_depth" => Value(ap.pump_start_depth_m + set("autopilot.pump_start_above")),
        "autopilot.pump_start_above" => Value(set("autopilot.dive_depth") - ap.pump_start_depth_m),
        "autopilot.surface_depth" => Value(ap.surface_depth_m),
        // ... and the depth where a yo-yo turns: the top depth + the turn margin
        "autopilot.hgsm_top_depth" if hgsm => Value(ap.hgsm_turn_depth_m - set("autopilot.hgsm_turn_margin")),
        "autopilot.hgsm_turn_margin" if hgsm => Value(ap.hgsm_turn_depth_m - set("autopilot.hgsm_top_depth")),
        "autopilot.hgsm_top_depth" | "autopilot.hgsm_turn_margin" => Unused,
        "autopilot.hgsm_yoyos" => Value(ap.hgsm_yoyos as f64),
        "autopilot.cycle_kind" => Value(ap.count_kind.map_or(0, |k| k.code()) as f64),
        "autopilot.deployment_yoyos" => Value(ap.deployment_yoyos as f64),
        "autopilot.max_cycles" => Value(ap.max_cycles as f64),
        // the gains flown are the given ones (1) or designed (0)
        "autopilot.gains" => b([ap.kp_m_rad, ap.ki_m_rad_s, ap.kd_m_s_rad]
            == [set("autopilot.kp"), set("autopilot.ki"), set("autopilot.kd")]),
        "autopilot.kp" | "autopilot.ki" | "autopilot.kd" if set("autopilot.gains") == 0.0 => Unused,
        "autopilot.kp" => Value(ap.kp_m_rad),
        "autopilot.heading_gains" => b([ap.heading.k_dive, ap.heading.k_climb]
            == [set("autopilot.heading_k_dive"), set("autopilot.heading_k_climb")]),
        "autopilot.heading_k_dive" | "autopilot.heading_k_climb" if set("autopilot.heading_gains") == 0.0 => Unused,
        "autopilot.heading_k_dive" => Value(ap.heading.k_dive),
        "autopilot.heading_k_climb" => Value(ap.heading.k_climb),
        "autopilot.ki" => Value(ap.ki_m_rad_s),
        "autopilot.kd" => Value(ap.kd_m_s_rad),
        "autopilot.stall_speed" => Value(ap.stall_speed_m_s),
        "autopilot.stall_time" => Value(ap.stall_time_s),
        // a steady glide flies the climb's trim (positive pitch) or the dive's
        "autopilot.steady_glide_climb" if ap.mode == glider::config::AutopilotMode::SteadyGlide => {
            b(g.trim().theta_rad > 0.0)
        }
        "autopilot.steady_glide_climb" => Unused,
        // energy
        "energy.sensor_power" => Value(ap.hotel_power_w),
        "energy.communication_energy" => Value(ap.communication_energy_j),
        "energy.communication_time" => Value(ap.communication_time_s),
        "energy.booking" => Value(ap.booking as i32 as f64),
        "energy.attitude" => Value(ap.attitude as i32 as f64),
        "energy.attitude_per_cycle" => Value(ap.attitude_energy_per_cycle_j),
        // the initial state: released off the trim pitch, or at rest at that pitch
        "init.x" => Value(st.x_m),
        "init.depth" => Value(st.z_m),
        "init.on_trim" => b(st.v1_m_s != 0.0),
        "init.pitch_offset" => Value(if st.v1_m_s != 0.0 { st.theta_rad - g.trim().theta_rad } else { st.theta_rad }),
        "init.heading" => Value(st.psi_rad),
        "nav.count" => Value(g.autopilot().route.n as f64),
        "nav.acceptance_radius" => Value(g.autopilot().route.acceptance_radius_m),
        "nav.lookahead" => Value(g.autopilot().route.lookahead_m),
        "nav.patience" => Value(g.autopilot().route.patience_s),
        "nav.current_correction" => b(g.autopilot().route.current_correction),
        "gps.fix_error" => Value(g.autopilot().route.gps.fix_error_m),
        "gps.acquisition_time" => Value(g.autopilot().route.gps.acquisition_time_s),
        "gps.power" => Value(g.autopilot().route.gps.power_w),
        "gps.seed" => Value(g.autopilot().route.gps.seed as f64),
        // the integrator
        "solver.kind" => Value(g.config().solver.kind.code() as f64),
        "solver.step" => Value(g.step_s()),
        "solver.tolerance" => Value(g.solver_limits().tolerance),
        "solver.min_step" => Value(g.solver_limits().min_step_s),
        "solver.max_step" => Value(g.solver_limits().max_step_s),
        // the flight envelope
        "envelope.max_pitch" => Value(g.envelope().max_pitch_rad),
        "envelope.max_depth" => Value(g.envelope().max_depth_m),
        "envelope.max_speed" => Value(g.envelope().max_speed_m_s),
        "envelope.min_depth" => Value(g.envelope().min_depth_m),
        "envelope.max_roll" => Value(g.envelope().max_roll_rad),
        "envelope.max_turn_rate" => Value(g.envelope().max_turn_rate_rad_s),
        // the inputs: what the FMU passes to Glider::step
        "control.movable_mass" => Value(s.inputs.movable_mass_cmd_m),
        "control.buoyancy" => Value(s.inputs.buoyancy_cmd),
        "control.net_buoyancy" => Value(s.inputs.net_buoyancy_kg),
        "autopilot.buoyancy_command" => Value(ap.buoyancy_command as i32 as f64),
        "current.added_x" => Value(s.inputs.current_add_x_m_s),
        "current.added_z" => Value(s.inputs.current_add_z_m_s),
        "current.added_y" => Value(s.inputs.current_add_y_m_s),
        "control.roll" => Value(s.inputs.roll_cmd),
        "control.rudder" => Value(s.inputs.rudder_cmd_rad),
        "control.pitch_hold" => b(s.inputs.pitch_hold),
        "control.pitch" => Value(s.inputs.pitch_cmd_rad),
        "control.surface_hold" => b(s.inputs.surface_hold),
        "control.heading_hold" => b(s.inputs.heading_hold),
        "control.heading" => Value(s.inputs.heading_cmd_rad),
        "control.communication_power" => Value(s.inputs.communication_power_w),
        _ => return None,
    })
}

/// The engine's value of an `engine.*` constant where the engine in use has it, `Unused` for
/// the constants of the other kinds; `None` for a name that is not an engine constant.
fn engine_value(e: &Engine, name: &str) -> Option<Held> {
    const CONSTANTS: [&str; 15] = [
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
    ];
    if !CONSTANTS.contains(&name) {
        return None;
    }
    Some(engine_plant_value(e, name).map_or(Unused, Value))
}

/// `("env.table.depth", 2)` for `env.table.depth[3]`.
fn indexed(name: &str) -> Option<(&str, usize)> {
    let (array, rest) = name.split_once('[')?;
    Some((array, rest.strip_suffix(']')?.parse::<usize>().ok()? - 1))
}

/// The rows of the TEOS-10 table the plant's water holds: the breakpoints of its temperature
/// profile, found where the set temperatures are met (each row's, while they are met at the
/// set depths).
fn teos10_rows(g: &Glider, set: &dyn Fn(&str) -> f64) -> usize {
    (0..TABLE_ROWS)
        .take_while(|&i| {
            let z = set(&format!("env.table.depth[{}]", i + 1));
            close(g.plant().water.temperature_c(z), set(&format!("env.table.temperature[{}]", i + 1)))
        })
        .count()
}

const TABLE_ROWS: usize = glider::physics::seawater::TABLE_MAX;

/// Row `i` of a table as the plant holds it.
fn table_value(g: &Glider, array: &str, i: usize, set: &dyn Fn(&str) -> f64) -> Option<Held> {
    let p = g.plant();
    let route = &g.autopilot().route;
    match array {
        "nav.north" | "nav.east" if i >= route.n => return Some(Unused),
        "nav.north" => return Some(Value(route.north_m[i])),
        "nav.east" => return Some(Value(route.east_m[i])),
        _ => {}
    }
    Some(match (array, p.current, &p.water) {
        ("current.depth" | "current.cx" | "current.cy" | "current.cz", Current::Profile { n, .. }, _) if i >= n => {
            Unused
        }
        ("current.depth", Current::Profile { depth_m, .. }, _) => Value(depth_m[i]),
        ("current.cx", Current::Profile { cx_m_s, .. }, _) => Value(cx_m_s[i]),
        ("current.cy", Current::Profile { cy_m_s, .. }, _) => Value(cy_m_s[i]),
        ("current.cz", Current::Profile { cz_m_s, .. }, _) => Value(cz_m_s[i]),
        ("current.depth" | "current.cx" | "current.cy" | "current.cz", ..) => Unused,
        ("env.table.depth" | "env.table.temperature" | "env.table.salinity", _, Water::Teos10 { .. })
            if i >= set("env.table.count") as usize =>
        {
            Unused
        }
        // the table is gridded: the temperature is the row's at the row's depth, and the row's
        // depth is where the (monotone) temperature profile meets the row's temperature
        ("env.table.temperature", _, w @ Water::Teos10 { .. }) => {
            Value(w.temperature_c(set(&format!("env.table.depth[{}]", i + 1))))
        }
        ("env.table.depth", _, w @ Water::Teos10 { .. }) => {
            Value(depth_of_temperature(w, set(&format!("env.table.temperature[{}]", i + 1)), i == 0))
        }
        // the salinity that gives the plant's density at the row's depth, temperature and pressure
        ("env.table.salinity", _, w @ Water::Teos10 { .. }) => {
            let z = set(&format!("env.table.depth[{}]", i + 1));
            Value(salinity_of_density(w.density_kg_m3(z), w.temperature_c(z), w.gauge_pressure_pa(z) / 1e4))
        }
        ("env.table.depth" | "env.table.temperature" | "env.table.salinity", ..) => Unused,
        _ => return None,
    })
}

/// The boundary on `[lo, hi]` between where `inside` holds (at `lo`) and where it does not.
fn bisect(inside: impl Fn(f64) -> bool, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if inside(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// The depth of row `i` of a temperature profile falling with depth and held beyond its ends:
/// the deepest depth still at the row's temperature (the first row), the shallowest depth at it
/// (every other row).
fn depth_of_temperature(w: &Water, t_c: f64, first_row: bool) -> f64 {
    if first_row {
        bisect(|z| w.temperature_c(z) >= t_c, 0.0, 11000.0)
    } else {
        bisect(|z| w.temperature_c(z) > t_c, 0.0, 11000.0)
    }
}

fn salinity_of_density(rho: f64, ct_c: f64, p_dbar: f64) -> f64 {
    bisect(|sa| gsw::volume::rho(sa, ct_c, p_dbar).unwrap() < rho, 0.0, 42.0)
}

/// Equal to the last few digits: the values reached through a unit, a grid or an inversion.
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-3)
}

// ---------------------------------------------------------------------------------------------
// The values set
// ---------------------------------------------------------------------------------------------

/// The models a configuration selects: two variants between them select every one that has
/// parameters of its own (the water, current, compression and solver models, the modes).
#[derive(Clone, Copy, Debug)]
enum Variant {
    /// HGSM, TEOS-10 table, current profile, generic compression, a start at rest below the
    /// surface. Both variants fly RK4 (the error-controlled integrator is the default), the
    /// given gains, the simplified dynamics, the paper booking and the per-cycle attitude charge,
    /// with `autopilot.refuse_unstable` off (no flight test runs: the test takes milliseconds).
    A,
    /// Steady glide (of the climb), constant or SCS-fit water (the one the preset does not
    /// use), uniform current, the compression fit, a start at rest near the surface.
    B,
}

/// The value of every Integer and Boolean parameter (and the enumerations) in `variant`, none
/// its default; the Real ones follow [`real_value`].
fn discrete_value(name: &str, preset: Preset, variant: Variant) -> Option<f64> {
    let a = matches!(variant, Variant::A);
    let pick = |x: f64, y: f64| Some(if a { x } else { y });
    match name {
        "vehicle.dynamics" => pick(1.0, 1.0),
        // A the other kind than the preset's, B the preset's (Leonard-Graver's shift, else rotation)
        "vehicle.roll_kind" => {
            let own = if preset == Preset::LeonardGraver { 1.0 } else { 0.0 };
            pick(1.0 - own, own)
        }
        "hull.shape" => pick(1.0, 2.0),
        "hull.compression" => pick(3.0, 2.0),
        "env.water_model" => pick(2.0, if preset == Preset::PetrelL { 0.0 } else { 1.0 }),
        "env.table.count" => pick(TABLE_ROWS as f64, 7.0),
        "current.kind" => pick(2.0, 1.0),
        "current.count" => pick(glider::physics::currents::PROFILE_MAX as f64, 5.0),
        "autopilot.mode" => pick(2.0, 3.0),
        "autopilot.hgsm_yoyos" => pick(4.0, 6.0),
        "autopilot.cycle_kind" => pick(3.0, 1.0),
        "autopilot.deployment_yoyos" => pick(13.0, 17.0),
        "autopilot.max_cycles" => pick(9.0, 11.0),
        "autopilot.gains" => pick(1.0, 1.0),
        "autopilot.buoyancy_command" => pick(1.0, 1.0),
        // designed: a given gain near 0 would leave the heading neutral, and be refused
        "autopilot.heading_gains" => pick(0.0, 0.0),
        "autopilot.refuse_unstable" => pick(0.0, 0.0),
        "autopilot.steady_glide_climb" => pick(1.0, 1.0),
        "energy.booking" => pick(1.0, 1.0),
        "energy.attitude" => pick(1.0, 1.0),
        "init.on_trim" => pick(0.0, 0.0),
        "solver.kind" => pick(0.0, 0.0),
        "control.pitch_hold" => pick(1.0, 1.0),
        "control.surface_hold" => pick(1.0, 1.0),
        "control.heading_hold" => pick(1.0, 1.0),
        "nav.count" => pick(glider::navigation::WAYPOINT_MAX as f64, 3.0),
        "nav.current_correction" => pick(0.0, 0.0),
        "gps.seed" => pick(7.0, 12345.0),
        _ => None,
    }
}

/// A Real parameter's value: its default moved by about `(k + 1)·10⁻⁵` of itself (of its scale for a
/// default of 0), `k` its index in the table, inwards where that leaves the declared range: no
/// two parameters share a value and none keeps its default, and the configuration stays valid.
fn real_value(k: usize, default: f64, min: Option<f64>, max: Option<f64>) -> f64 {
    // not proportional to k: two defaults of 0 with scales in a ratio of small integers would
    // otherwise meet at some pair of indices
    let eps = (k as f64 + 1.0) * 1e-5 * (1.0 + (k as f64 + 1.0) * 1e-4);
    let (lo, hi) = (min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY));
    let scale = if default != 0.0 { default.abs() } else { hi.abs().min(lo.abs()).min(1.0).max(hi.min(1.0)) };
    let up = default + eps * scale;
    if up <= hi && up != default {
        up
    } else {
        default - eps * scale
    }
}

/// The value set for every parameter (and input) of one configuration, in table order.
struct Settings {
    values: BTreeMap<String, f64>,
}

impl Settings {
    fn put(&mut self, s: &mut GliderSlave, name: &str, v: f64) {
        set_value(s, name, v);
        self.values.insert(name.to_string(), v);
    }
    fn get(&self, name: &str) -> f64 {
        self.values[name]
    }
}

fn set_value(s: &mut GliderSlave, name: &str, v: f64) {
    let var = model().by_name(name).unwrap();
    match var.kind {
        Kind::Real { set: Some(set), .. } => set(s, v),
        Kind::Integer { set: Some(set), .. } => set(s, v as i32),
        Kind::Boolean { set: Some(set), .. } => set(s, v != 0.0),
        _ => panic!("{name} is not settable"),
    }
    s.host_set(var.kind.base_type(), var.value_reference);
}

fn get_value(s: &GliderSlave, name: &str) -> f64 {
    match model().by_name(name).unwrap().kind {
        Kind::Real { get, .. } => get(s),
        Kind::Integer { get, .. } => get(s) as f64,
        Kind::Boolean { get, .. } => get(s) as i32 as f64,
        Kind::String { .. } => panic!("{name} is a String parameter (see STRING_PARAMETERS)"),
    }
}

fn settable(v: &fmi2_export::Variable<GliderSlave>) -> bool {
    matches!(v.causality, Causality::Parameter | Causality::Input)
        && matches!(
            v.kind,
            Kind::Real { set: Some(_), .. } | Kind::Integer { set: Some(_), .. } | Kind::Boolean { set: Some(_), .. }
        )
}

/// Set every parameter and input of `s` for `preset`, engine `kind` and `variant`: the preset
/// and engine kind first, then the models of the variant, then every value (the tables, the
/// engine limits and ballast amounts and the mission depths chosen to stay valid, as said at
/// each), and return what was set.
fn configure(s: &mut GliderSlave, preset: Preset, kind: EngineType, variant: Variant) -> Settings {
    let wing = if preset == Preset::Kmou { 3.0 } else { 1.0 };
    let kind_code = match kind {
        EngineType::OilBladder => 1.0,
        EngineType::Piston => 2.0,
        EngineType::WaterPump => 3.0,
    };
    let mut st = Settings { values: BTreeMap::new() };
    st.put(s, "vehicle.preset", preset.code() as f64);
    st.put(s, "vehicle.wing_case", wing);
    st.put(s, "engine.kind", kind_code);
    for v in model().variables.iter().filter(|v| settable(v)) {
        if let Some(x) = discrete_value(&v.name, preset, variant) {
            st.put(s, &v.name, x);
        }
    }
    // every Real from its default as the preset, engine and models now give it
    for (k, v) in model().variables.iter().enumerate().filter(|(_, v)| settable(v)) {
        let Kind::Real { min, max, .. } = v.kind else { continue };
        // (the engine's limits follow the water, set first)
        if st.values.contains_key(&v.name) || v.name.starts_with("engine.state_") {
            continue;
        }
        let x = real_value(k, get_value(s, &v.name), min, max);
        st.put(s, &v.name, x);
    }
    let vehicle = Vehicle::preset(preset, 1).unwrap();
    // the mission's depths: the HGSM top and margin between the surface and the pump start, the
    // envelope below the dive, the start below the surface in variant A
    let dive = st.get("autopilot.dive_depth");
    let above = st.get("autopilot.pump_start_above").min(0.2 * dive);
    st.put(s, "autopilot.pump_start_above", above);
    let surface = st.get("autopilot.surface_depth").min(0.05 * dive);
    st.put(s, "autopilot.surface_depth", surface);
    // (the defaults, Petrel-L's 331 m and 20 m, where they fit the dive; the ballast is
    // referenced to neutral at the top depth)
    if st.get("autopilot.hgsm_top_depth") + st.get("autopilot.hgsm_turn_margin") >= dive - above {
        st.put(s, "autopilot.hgsm_top_depth", 0.3 * (dive - above) + 1.1e-4);
        st.put(s, "autopilot.hgsm_turn_margin", 0.1 * (dive - above) + 1.3e-4);
    }
    st.put(s, "envelope.max_depth", 1.3 * dive);
    st.put(s, "init.depth", if matches!(variant, Variant::A) { surface + 0.2 * dive } else { 0.01 * surface + 3e-4 });
    // RK4's substep: a tenth of the default, so that the fastest mode does not shorten it
    st.put(s, "solver.step", 0.1 * st.get("solver.step"));
    st.put(s, "solver.min_step", 1e-6 * (1.0 + 3.3e-5));
    st.put(s, "solver.max_step", 0.5 * st.get("solver.max_step"));
    // the tables: depths strictly increasing on the water model's grid (the dive depth over
    // 256), the temperature falling with depth, each column's own values
    let dz = dive.max(10.0) / WATER_GRID_INTERVALS;
    for i in 0..TABLE_ROWS {
        let r = |n: &str| format!("env.table.{n}[{}]", i + 1);
        st.put(s, &r("depth"), (3 + 11 * i) as f64 * dz);
        st.put(s, &r("temperature"), 24.5 - 1.3 * i as f64 - 0.01 * (i * i) as f64);
        st.put(s, &r("salinity"), 34.1 + 0.07 * i as f64 + 0.003 * (i * i) as f64);
    }
    for i in 0..glider::physics::currents::PROFILE_MAX {
        let r = |n: &str| format!("current.{n}[{}]", i + 1);
        st.put(s, &r("depth"), 1.5 + 37.0 * i as f64);
        st.put(s, &r("cx"), 0.011 + 0.0031 * i as f64);
        st.put(s, &r("cy"), -0.021 + 0.0027 * i as f64);
        st.put(s, &r("cz"), -0.0013 - 0.00017 * i as f64);
    }
    // the roll travel in the unit of the kind set: a shift of a rotating preset's mass moves it
    // Leonard-Graver's 2 cm (a rotation's 1.57 rad would be 1.57 m)
    if st.get("vehicle.roll_kind") == 1.0 && st.get("vehicle.roll_travel") > 1.0 {
        st.put(s, "vehicle.roll_travel", 0.02 * (1.0 + 3.7e-5));
    }
    // the engine: the ballast amounts the preset's own, converted to the engine's unit (the
    // same buoyancy); the limits widened where they leave less than 1.5 times the amounts around
    // neutral (at the HGSM top depth, and at the surface), the piston stroke symmetric
    for name in ["engine.state_min", "engine.state_max"] {
        let (k, v) = model().variables.iter().enumerate().find(|(_, v)| v.name == name).unwrap();
        let Kind::Real { min, max, .. } = v.kind else { unreachable!() };
        st.put(s, name, real_value(k, get_value(s, name), min, max));
    }
    if kind == EngineType::Piston {
        st.put(s, "engine.state_min", -st.get("engine.state_max"));
        // a hull that displaces the vehicle with its piston and 1 % more (a vehicle built for an
        // oil bladder has the oil's displacement outside the hull)
        let at = glider::config::surface(&s.config).expect("the vehicle, hull and water are valid");
        if at.piston_tank_water_kg(st.get("engine.piston_mass")) < 0.0 {
            let v0 = 1.01 * (at.m_fixed_kg + st.get("engine.piston_mass")) / at.rho0_kg_m3;
            st.put(s, "vehicle.hull_volume", v0);
        }
    }
    let (plant, _) = glider::config::build_plant(&s.config).expect("the plant builds");
    let rho0 = plant.water.surface_density_kg_m3();
    let to_kg = match vehicle.engine {
        EngineType::OilBladder => rho0,
        EngineType::Piston => vehicle.engines.piston.mass_per_stroke_kg_m,
        EngineType::WaterPump => 1.0,
    };
    let from_kg = match kind {
        EngineType::OilBladder => 1.0 / rho0,
        EngineType::Piston => 1.0 / st.get("engine.piston_mass_per_stroke"),
        EngineType::WaterPump => 1.0,
    };
    let (dive_b, climb_b) = (vehicle.dive_ballast * to_kg * from_kg, vehicle.climb_ballast * to_kg * from_kg);
    let (dive_b, climb_b, surfacing_b) = (dive_b * (1.0 + 2.1e-5), climb_b * (1.0 - 2.3e-5), 0.9 * climb_b);
    let reference = if matches!(variant, Variant::A) { st.get("autopilot.hgsm_top_depth") } else { 0.0 };
    let (n_ref, n_surface) = (plant.neutral_engine_state(reference), plant.neutral_engine_state(0.0));
    let hs = plant.engine.heavier_sign();
    let targets = [n_ref + 1.5 * hs * dive_b, n_ref - 1.5 * hs * climb_b, n_surface - 1.5 * hs * surfacing_b];
    let (mut lo, mut hi) = (st.get("engine.state_min"), st.get("engine.state_max"));
    for t in targets {
        (lo, hi) = (lo.min(t), hi.max(t));
    }
    if kind == EngineType::Piston {
        hi = hi.max(-lo);
        lo = -hi;
    }
    st.put(s, "engine.state_min", lo);
    st.put(s, "engine.state_max", hi);
    st.put(s, "engine.dive_ballast", dive_b);
    st.put(s, "engine.climb_ballast", climb_b);
    st.put(s, "engine.surfacing_ballast", surfacing_b);
    st
}

/// Every value set differs from every other one (the Booleans and enumerations, small
/// integers, aside) and from the parameter's default.
fn assert_distinct(what: &str, settings: &Settings, defaults: &BTreeMap<String, f64>) {
    let mut seen: BTreeMap<u64, &str> = BTreeMap::new();
    for (name, &v) in &settings.values {
        let var = model().by_name(name).unwrap();
        if !matches!(var.kind, Kind::Real { .. }) {
            continue;
        }
        assert_ne!(v, defaults[name], "{what}: {name} = {v} is its default");
        if let Some(other) = seen.insert(v.to_bits(), name) {
            panic!("{what}: {name} and {other} are both set to {v}");
        }
    }
}

#[test]
fn every_parameter_reads_back_and_is_what_the_plant_uses_for_every_preset_engine_and_model() {
    let names: Vec<&str> = model().variables.iter().filter(|v| settable(v)).map(|v| v.name.as_str()).collect();
    let mut compared: BTreeMap<&str, usize> = names.iter().map(|n| (*n, 0)).collect();
    let mut runs = 0;
    let presets = [Preset::PetrelL, Preset::Kmou, Preset::SjtuLab, Preset::Utp, Preset::LeonardGraver];
    for preset in presets {
        for kind in [EngineType::OilBladder, EngineType::Piston, EngineType::WaterPump] {
            for variant in [Variant::A, Variant::B] {
                let what = format!("{preset:?}, {kind:?}, variant {variant:?}");
                let mut s = GliderSlave::new();
                let mut fresh = GliderSlave::new();
                let settings = configure(&mut s, preset, kind, variant);
                // the defaults: the same preset, engine kind and models, nothing else set
                for n in ["vehicle.preset", "vehicle.wing_case", "engine.kind"] {
                    set_value(&mut fresh, n, settings.values[n]);
                }
                for n in &names {
                    if discrete_value(n, preset, variant).is_some() {
                        set_value(&mut fresh, n, settings.values[*n]);
                    }
                }
                let defaults: BTreeMap<String, f64> =
                    names.iter().map(|n| (n.to_string(), get_value(&fresh, n))).collect();
                assert_distinct(&what, &settings, &defaults);
                s.exit_initialization(0.0).unwrap_or_else(|e| panic!("{what}: {e}"));
                runs += 1;
                let g = s.glider.as_ref().unwrap();
                let set = |n: &str| settings.values[n];
                for n in &names {
                    let want = settings.values[*n];
                    let got = get_value(&s, n);
                    assert_eq!(got.to_bits(), want.to_bits(), "{what}: {n} set to {want} reads {got}");
                    let held = plant_value(g, &s, n, &set)
                        .unwrap_or_else(|| panic!("{n} has no entry in plant_value: add what the plant uses for it"));
                    if let Value(p) = held {
                        assert!(close(p, want), "{what}: {n} set to {want}, the plant uses {p}");
                        *compared.get_mut(n).unwrap() += 1;
                    }
                }
            }
        }
    }
    assert_eq!(runs, 30);
    // The given heading gains need a vehicle they fly (checked at initialisation): Petrel-L's,
    // near its designed -1.878 and +1.594, each with its glide's sign.
    let given =
        [("autopilot.heading_gains", 1.0), ("autopilot.heading_k_dive", -1.7), ("autopilot.heading_k_climb", 1.5)];
    let mut s = GliderSlave::new();
    for (n, v) in given {
        set_value(&mut s, n, v);
    }
    s.exit_initialization(0.0).unwrap_or_else(|e| panic!("given heading gains: {e}"));
    let g = s.glider.as_ref().unwrap();
    let set = |n: &str| given.iter().find(|(m, _)| *m == n).map_or_else(|| get_value(&s, n), |(_, v)| *v);
    for (n, v) in given {
        assert_eq!(get_value(&s, n), v, "{n} reads back");
        let Some(Value(p)) = plant_value(g, &s, n, &set) else { panic!("{n}: no value the plant uses") };
        assert!(close(p, v), "{n} set to {v}, the plant uses {p}");
        *compared.get_mut(n).unwrap() += 1;
    }
    let never: Vec<&str> =
        compared.iter().filter(|(n, c)| **c == 0 && !NOT_KEPT.iter().any(|(k, _)| k == *n)).map(|(n, _)| *n).collect();
    assert!(never.is_empty(), "never compared with the plant: {never:?}");
}

/// nav.waypoints reads back the text set, through the table, and the route the plant flies is
/// its waypoints: in metres as written, and geographic ones converted about the origin (1111.32 m
/// north for 0.01° of latitude at 45°N, 1576.94 m east for 0.02° of longitude there: M and N cos φ
/// of WGS-84 at 45°, 6 367 381.8 m and 4 517 590.9 m). Every String parameter of the table is
/// one read back here.
#[test]
fn a_text_route_reads_back_and_is_the_route_the_plant_flies() {
    let strings: Vec<&str> = model()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && matches!(v.kind, Kind::String { .. }))
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(strings, STRING_PARAMETERS, "every String parameter is read back here");
    let var = model().by_name("nav.waypoints").unwrap();
    let Kind::String { get, set: Some(set) } = var.kind else { panic!("nav.waypoints is a settable String") };
    let fly = |text: &str, origin: [f64; 2]| {
        let mut s = GliderSlave::new();
        set(&mut s, text);
        s.host_set(var.kind.base_type(), var.value_reference);
        set_value(&mut s, "nav.origin_latitude", origin[0]);
        set_value(&mut s, "nav.origin_longitude", origin[1]);
        s.exit_initialization(0.0).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert_eq!(get(&s), text, "reads back");
        assert_eq!(
            (get_value(&s, "nav.origin_latitude"), get_value(&s, "nav.origin_longitude")),
            (origin[0], origin[1])
        );
        let r = s.glider.as_ref().unwrap().autopilot().route;
        (0..r.n).map(|i| r.waypoint(i)).collect::<Vec<_>>()
    };
    assert_eq!(
        fly(" 1500.25,0; 1500,-1499.75 ; 3e3,2 ", [0.0, 0.0]),
        [[1500.25, 0.0], [1500.0, -1499.75], [3000.0, 2.0]]
    );
    let geo = fly("geo: 45.01,-5; 45.01,-4.98", [45.0, -5.0]);
    let want = [[1111.318, 0.0], [1111.318, 1576.937]];
    for (g, w) in geo.iter().zip(want) {
        assert!((g[0] - w[0]).abs() < 1e-3 && (g[1] - w[1]).abs() < 1e-3, "{geo:?}");
    }
    assert_eq!(geo.len(), 2);
    // a preset chosen after the route keeps it (it was set explicitly)
    let mut s = GliderSlave::new();
    set(&mut s, "2000,0");
    s.host_set(var.kind.base_type(), var.value_reference);
    set_value(&mut s, "vehicle.preset", Preset::Kmou.code() as f64);
    assert_eq!(get(&s), "2000,0", "kept across vehicle.preset");
}
