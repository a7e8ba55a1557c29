//! The FMU state by behaviour: every field of the serialised state (fmi2SerializeFMUstate), from
//! the export layer's header through the slave's part to the plant's `save_state`, is listed in
//! [`HEADER`] or [`PLANT`] with a scenario that makes it act. For each scenario the state is saved at a point
//! where its fields matter, restored into a fresh instance in a fresh process (this test binary,
//! re-executed), and the run that follows must be the uninterrupted run's, observation for
//! observation: every variable, the step statuses, fmi2LastSuccessfulTime and fmi2Terminated.
//! That the scenario makes each field act is shown, not assumed: the field changed in the saved
//! bytes (the checksum recomputed) gives another run, or a refused restore where that is the
//! field's job. A field dropped from the restore then fails
//! [`a_restored_state_in_a_fresh_process_continues_as_the_uninterrupted_run`]; the few fields
//! nothing reads are listed as inert, with the reason.
//!
//! The listed fields must add up to the state's length: a field added to any layer fails
//! [`the_listed_fields_are_the_whole_state`] until it is listed here with its scenario.

mod fmi_common;
use fmi2_export::types::*;
use fmi2_export::BaseType;
use fmi_common::*;
use glider::fmi::*;
use glider::model::{AutopilotMode, Config, Glider};
use glider::vehicles::Preset;
use std::sync::OnceLock;

const CHILD_ENV: &str = "GLIDER_FMI_STATE_FIELDS_CHILD";
/// The route of the scenario "route" as the text of nav.waypoints.
const TEXT_ROUTE: &str = "1500,0; 1500,1500";
/// FNV-1a's 64-bit offset basis, the seed of the state's checksum (fmu/fmi2/src/serialize.rs).
const FNV_OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

// ---- the scenarios

/// A flight from a fresh instance to the point where the state is saved, and the run after it.
struct Scenario {
    name: &'static str,
    /// Parameters and the experiment, to the end of initialisation (or into initialization mode).
    start: fn(&mut Host),
    /// Before each step: the host's inputs; `first_after_save` is the first step after the save.
    before_step: fn(&mut Host, first_after_save: bool),
    /// The state is saved at the first communication point where this holds.
    save_at: fn(&Host) -> bool,
    step_s: f64,
    /// Steps after the save that the runs are compared over.
    after: usize,
    /// Saved in initialization mode, where the status queries are refused (and an fmi2Error
    /// ends the instance): none is made before the first step.
    in_initialization: bool,
}

fn no_inputs(_: &mut Host, _: bool) {}

fn int(h: &Host, name: &str) -> i32 {
    let r = vr(name);
    let mut v = i32::MIN;
    h.ok(unsafe { fmi2GetInteger(h.c, &r, 1, &mut v) }, "fmi2GetInteger");
    v
}
fn boolean(h: &Host, name: &str) -> bool {
    let r = vr(name);
    let mut v = -1;
    h.ok(unsafe { fmi2GetBoolean(h.c, &r, 1, &mut v) }, "fmi2GetBoolean");
    v != 0
}
fn terminated(h: &Host) -> bool {
    let mut b = 0;
    h.ok(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) }, "fmi2GetBooleanStatus");
    b != 0
}

/// Petrel-L on a shallow mission (150 m dives, 60 s of communication), a host-set parameter and
/// input, on an FMI clock that starts at 100 s.
fn shallow(h: &Host) {
    for (n, v) in [
        ("autopilot.dive_depth", 150.0),
        ("autopilot.pump_start_above", 20.0),
        ("energy.communication_time", 60.0),
        ("energy.sensor_power", 1.5),
        ("current.added_x", 0.05),
    ] {
        h.ok(h.set_real(n, v), n);
    }
}
fn experiment(h: &mut Host, stop_s: Option<f64>) {
    let (defined, stop) = (stop_s.is_some() as fmi2Boolean, stop_s.unwrap_or(0.0));
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 1, 1e-4, 100.0, defined, stop), "fmi2SetupExperiment");
        h.ok(fmi2EnterInitializationMode(h.c), "fmi2EnterInitializationMode");
    }
}
fn exit_init(h: &mut Host) {
    h.ok(unsafe { fmi2ExitInitializationMode(h.c) }, "fmi2ExitInitializationMode");
    h.t = 100.0;
}
fn cgsm_start(h: &mut Host, stop_s: Option<f64>, max_cycles: i32) {
    shallow(h);
    h.ok(h.set_int("autopilot.max_cycles", max_cycles), "max_cycles");
    h.ok(h.set_int("autopilot.cycle_kind", 1), "cycle_kind");
    experiment(h, stop_s);
    exit_init(h);
}

fn paper_start(h: &mut Host) {
    h.ok(h.set_int("energy.booking", 1), "booking");
    h.ok(h.set_int("energy.attitude", 1), "attitude");
    cgsm_start(h, None, 0)
}

fn hgsm_start(h: &mut Host) {
    shallow(h);
    for (n, v) in [("autopilot.mode", 2), ("autopilot.hgsm_yoyos", 3), ("autopilot.max_cycles", 1)] {
        h.ok(h.set_int(n, v), n);
    }
    h.ok(h.set_int("autopilot.cycle_kind", 4), "cycle_kind");
    h.ok(h.set_real("autopilot.hgsm_top_depth", 40.0), "top");
    h.ok(h.set_real("autopilot.hgsm_turn_margin", 10.0), "margin");
    experiment(h, None);
    exit_init(h);
}

/// KMOU's guided autopilot values, from the library (what an autopilot FMU would command).
fn kmou_guided() -> &'static glider::autopilot::Autopilot {
    static AP: OnceLock<glider::autopilot::Autopilot> = OnceLock::new();
    AP.get_or_init(|| {
        let mut c = Config::for_preset(Preset::Kmou);
        c.autopilot.mode = AutopilotMode::Guided;
        *Glider::new(&c).unwrap().autopilot()
    })
}
fn guided_start(h: &mut Host) {
    h.ok(h.set_int("vehicle.preset", 1), "preset");
    h.ok(h.set_int("autopilot.mode", 4), "mode");
    experiment(h, None);
    exit_init(h);
}
/// Held at the surface talking with the pitch loop on until 160 s (FMI clock), then a dive under
/// the pitch hold with its feed-forward and ballast, at 0.8 of the dive pitch: away from the
/// trim pitch held at the surface, so the release sets the pitch.
fn guided_inputs(h: &mut Host, _: bool) {
    let ap = kmou_guided();
    let hold = h.t < 160.0 - 1e-9;
    let _ = h.set_bool("control.surface_hold", hold);
    let _ = h.set_bool("control.pitch_hold", true);
    let _ = h.set_real("control.pitch", 0.8 * ap.dive_pitch_rad);
    let _ = h.set_real("control.communication_power", if hold { 4.0 } else { 0.0 });
    let _ = h.set_real("control.movable_mass", if hold { 0.0 } else { ap.ff_dive_m });
    let _ = h.set_real("control.buoyancy", if hold { 0.0 } else { ap.dive_target - ap.neutral_engine });
    let _ = h.set_real("current.added_z", if hold { 0.0 } else { 0.003 });
}

/// The guided dive with the engine commanded by `control.net_buoyancy` (kg, at the surface):
/// neutral until 160 s, then 0.3 kg heavy.
fn guided_kg_start(h: &mut Host) {
    h.ok(h.set_int("autopilot.buoyancy_command", 1), "buoyancy_command");
    guided_start(h);
}
fn guided_kg_inputs(h: &mut Host, first: bool) {
    guided_inputs(h, first);
    let _ = h.set_real("control.net_buoyancy", if h.t < 160.0 - 1e-9 { 0.0 } else { -0.3 });
}

/// Turning (docs/physics.md §15): the movable mass rotated 0.3 rad to port, the rudder (given
/// 0.3 rad of travel) at 0.1 rad, an east current added; every command within its travel, so a
/// changed command is a changed command in force.
fn turning_start(h: &mut Host) {
    h.ok(h.set_real("vehicle.rudder_travel", 0.3), "rudder_travel");
    cgsm_start(h, None, 0)
}
fn heading_inputs(h: &mut Host, _: bool) {
    let _ = h.set_bool("control.heading_hold", true);
    let _ = h.set_real("control.heading", 1.0);
}
fn turning_inputs(h: &mut Host, _: bool) {
    let _ = h.set_real("control.roll", 0.3);
    let _ = h.set_real("control.rudder", 0.1);
    let _ = h.set_real("current.added_y", 0.04);
}

fn scenarios() -> Vec<Scenario> {
    vec![
        // A CGSM mission along a two-waypoint route, saved at its first surfacing.
        Scenario {
            name: "route",
            start: |h| {
                h.ok(h.set_int("nav.count", 2), "nav.count");
                h.ok(h.set_real("nav.north[1]", 1500.0), "north 1");
                h.ok(h.set_real("nav.north[2]", 1500.0), "north 2");
                h.ok(h.set_real("nav.east[2]", 1500.0), "east 2");
                h.ok(h.set_real("nav.acceptance_radius", 150.0), "radius");
                // a patience the 1250 s after the save outlast: a stalled route shows there
                h.ok(h.set_real("nav.patience", 1000.0), "patience");
                cgsm_start(h, None, 0)
            },
            before_step: no_inputs,
            // at the surface, where the vehicle is held and makes no progress
            save_at: |h| int(h, "phase") == 1 && h.t > 500.0,
            step_s: 5.0,
            after: 250,
            in_initialization: false,
        },
        // The same route as the text nav.waypoints (a String parameter the state carries).
        Scenario {
            name: "text route",
            start: |h| {
                h.ok(h.set_string("nav.waypoints", TEXT_ROUTE), "nav.waypoints");
                h.ok(h.set_real("nav.acceptance_radius", 150.0), "radius");
                h.ok(h.set_real("nav.patience", 1000.0), "patience");
                cgsm_start(h, None, 0)
            },
            before_step: no_inputs,
            save_at: |h| int(h, "phase") == 1 && h.t > 500.0,
            step_s: 5.0,
            after: 250,
            in_initialization: false,
        },
        // A CGSM dive steered by the heading loop toward 1 rad, saved while it turns.
        Scenario {
            name: "heading hold",
            start: |h| cgsm_start(h, None, 0),
            before_step: heading_inputs,
            save_at: |h| h.t >= 400.0,
            step_s: 5.0,
            after: 60,
            in_initialization: false,
        },
        // The second CGSM cycle heading east, to the mission's end: its range is along the
        // heading it began on, from where it began.
        Scenario {
            name: "cgsm heading east",
            start: |h| {
                h.ok(h.set_real("init.heading", std::f64::consts::FRAC_PI_2), "heading");
                cgsm_start(h, None, 2)
            },
            before_step: no_inputs,
            save_at: |h| int(h, "cycle.count") == 1 && int(h, "phase") == 3 && h.real("depth") > 20.0,
            step_s: 5.0,
            after: 520,
            in_initialization: false,
        },
        // The second CGSM cycle's dive to the mission's end (two surface-to-surface cycles) and
        // a step after it.
        Scenario {
            name: "cgsm",
            start: |h| cgsm_start(h, None, 2),
            before_step: no_inputs,
            save_at: |h| int(h, "cycle.count") == 1 && int(h, "phase") == 3 && h.real("depth") > 20.0,
            step_s: 5.0,
            after: 520,
            in_initialization: false,
        },
        // A stop time 100 s after the save: the 21st step of 5 s goes beyond it.
        Scenario {
            name: "stop time",
            start: |h| cgsm_start(h, Some(1100.0), 0),
            before_step: no_inputs,
            save_at: |h| h.t >= 1000.0,
            step_s: 5.0,
            after: 22,
            in_initialization: false,
        },
        // Saved in initialization mode: the host then sets the preset (the explicitly set
        // parameters are kept) and ends initialisation.
        Scenario {
            name: "initialization mode",
            start: |h| {
                shallow(h);
                experiment(h, None);
            },
            before_step: |h, first| {
                if first {
                    let _ = h.set_int("vehicle.preset", 3);
                    let _ = unsafe { fmi2ExitInitializationMode(h.c) };
                    h.t = 100.0;
                }
            },
            save_at: |_| true,
            step_s: 5.0,
            after: 40,
            in_initialization: true,
        },
        // After the mission's end (one cycle): terminated, no step continues.
        Scenario {
            name: "terminated",
            start: |h| cgsm_start(h, None, 1),
            before_step: no_inputs,
            save_at: terminated,
            step_s: 5.0,
            after: 2,
            in_initialization: false,
        },
        // HGSM between 40 m (turning at 50 m) and 150 m, saved after the first yo-yo: the
        // descent and yo-yo legs are on record, the second yo-yo and the surfacing follow.
        Scenario {
            name: "hgsm yo-yo",
            start: hgsm_start,
            before_step: no_inputs,
            save_at: |h| int(h, "yoyo.count") == 1,
            step_s: 5.0,
            after: 700,
            in_initialization: false,
        },
        // Saved at the surface after the surfacing climb, before its communication is done: the
        // surfacing leg is pending.
        Scenario {
            name: "hgsm surfacing",
            start: hgsm_start,
            before_step: no_inputs,
            save_at: |h| int(h, "yoyo.count") == 2 && int(h, "phase") == 1,
            step_s: 5.0,
            after: 30,
            in_initialization: false,
        },
        // Any glide is slower than 1 m/s vertically: saved 20 m into the dive, with the stall
        // timer running, and again once the stall is flagged.
        Scenario {
            name: "stall timer",
            start: |h| {
                h.ok(h.set_real("autopilot.stall_speed", 1.0), "stall_speed");
                h.ok(h.set_real("autopilot.stall_time", 300.0), "stall_time");
                cgsm_start(h, None, 0)
            },
            before_step: no_inputs,
            save_at: |h| int(h, "phase") == 3 && h.real("depth") > 20.0,
            step_s: 5.0,
            after: 100,
            in_initialization: false,
        },
        Scenario {
            name: "stalled",
            start: |h| {
                h.ok(h.set_real("autopilot.stall_speed", 1.0), "stall_speed");
                h.ok(h.set_real("autopilot.stall_time", 60.0), "stall_time");
                cgsm_start(h, None, 0)
            },
            before_step: no_inputs,
            save_at: |h| boolean(h, "stalled"),
            step_s: 5.0,
            after: 20,
            in_initialization: false,
        },
        // The seed-000 paper booking (the valve and the pump booked up to the cycle's amounts)
        // and the attitude charged per cycle: saved while venting, and while pumping.
        Scenario {
            name: "paper booking, vent",
            start: paper_start,
            before_step: no_inputs,
            save_at: |h| int(h, "phase") == 2,
            step_s: 1.0,
            after: 200,
            in_initialization: false,
        },
        Scenario {
            name: "paper booking, pump",
            start: paper_start,
            before_step: no_inputs,
            save_at: |h| int(h, "phase") == 4,
            step_s: 5.0,
            after: 100,
            in_initialization: false,
        },
        // The error-controlled integrator (solver.kind 1) mid-dive: its step proposal and
        // Jacobian carry on.
        Scenario {
            name: "error-controlled solver",
            start: |h| {
                h.ok(h.set_int("solver.kind", 1), "solver.kind");
                cgsm_start(h, None, 0)
            },
            before_step: no_inputs,
            save_at: |h| h.t >= 700.0,
            step_s: 5.0,
            after: 60,
            in_initialization: false,
        },
        // Guided, saved at the last point of the surface hold: the next step releases it.
        Scenario {
            name: "guided release",
            start: guided_start,
            before_step: guided_inputs,
            save_at: |h| h.t >= 160.0 - 1e-9,
            step_s: 5.0,
            after: 40,
            in_initialization: false,
        },
        // Guided mid-dive under the pitch hold.
        Scenario {
            name: "guided dive",
            start: guided_start,
            before_step: guided_inputs,
            save_at: |h| h.t >= 300.0,
            step_s: 5.0,
            after: 20,
            in_initialization: false,
        },
        // Guided mid-dive, the engine commanded in kg of net buoyancy.
        Scenario {
            name: "guided dive in kg",
            start: guided_kg_start,
            before_step: guided_kg_inputs,
            save_at: |h| h.t >= 300.0,
            step_s: 5.0,
            after: 20,
            in_initialization: false,
        },
        // CGSM turning in the dive, rolled, yawing and sideslipping.
        Scenario {
            name: "turning",
            start: turning_start,
            before_step: turning_inputs,
            save_at: |h| h.t >= 400.0,
            step_s: 5.0,
            after: 40,
            in_initialization: false,
        },
    ]
}

fn scenario(name: &str) -> Scenario {
    scenarios().into_iter().find(|s| s.name == name).unwrap_or_else(|| panic!("no scenario {name}"))
}

// ---- observing a run

/// Observations at the communication points of a run.
type Run = Vec<Vec<u64>>;

/// Everything a host can observe at a communication point: every variable of every type (as
/// bits; a refused read gives its status instead), the time of the last successful step and the
/// terminated status.
fn observe(h: &Host, status: bool) -> Vec<u64> {
    let vars = &model().variables;
    let mut o = Vec::with_capacity(vars.len() + 8);
    for t in [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String] {
        let vrs: Vec<u32> = vars.iter().filter(|v| v.kind.base_type() == t).map(|v| v.value_reference).collect();
        let n = vrs.len();
        let (s, bits): (fmi2Status, Vec<u64>) = match t {
            BaseType::Real => {
                let mut v = vec![0.0; n];
                (unsafe { fmi2GetReal(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, v.iter().map(|x| x.to_bits()).collect())
            }
            BaseType::Integer => {
                let mut v = vec![0; n];
                (unsafe { fmi2GetInteger(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, v.iter().map(|x| *x as u64).collect())
            }
            BaseType::Boolean => {
                let mut v = vec![0; n];
                (unsafe { fmi2GetBoolean(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) }, v.iter().map(|x| *x as u64).collect())
            }
            // each text as its FNV-1a hash
            BaseType::String => {
                let mut v: Vec<fmi2String> = vec![std::ptr::null(); n];
                let s = unsafe { fmi2GetString(h.c, vrs.as_ptr(), n, v.as_mut_ptr()) };
                let text = |p: &fmi2String| unsafe { std::ffi::CStr::from_ptr(*p) }.to_bytes();
                let hashes = if s == fmi2OK {
                    v.iter().map(|p| fmi2_export::model::fnv1a64(FNV_OFFSET_BASIS, text(p))).collect()
                } else {
                    Vec::new()
                };
                (s, hashes)
            }
        };
        o.push(s.0 as u64);
        if s == fmi2OK {
            o.extend(bits);
        }
    }
    if !status {
        return o;
    }
    let mut t = f64::NAN;
    o.push(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }.0 as u64);
    o.push(t.to_bits());
    let mut b = -1;
    o.push(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) }.0 as u64);
    o.push(b as u64);
    o
}

/// The run after the save: an observation, then per step its status and an observation.
fn run_after(h: &mut Host, sc: &Scenario) -> Vec<Vec<u64>> {
    let mut tr = vec![observe(h, !sc.in_initialization)];
    for k in 0..sc.after {
        (sc.before_step)(h, k == 0);
        let s = h.step(sc.step_s);
        let mut o = observe(h, true);
        o.extend([s.0 as u64, h.t.to_bits()]);
        tr.push(o);
    }
    tr
}

/// Flies `sc` from a fresh instance to its save point: the serialised state there and the
/// uninterrupted run after it.
fn saved(sc: &Scenario) -> (Vec<u8>, Vec<Vec<u64>>) {
    let mut h = Host::new(sc.name);
    (sc.start)(&mut h);
    let mut k = 0;
    while !(sc.save_at)(&h) {
        assert!(k < 20_000, "{}: the save point was not reached in {k} steps", sc.name);
        (sc.before_step)(&mut h, false);
        let s = h.step(sc.step_s);
        if s == fmi2Discard {
            h.t += sc.step_s;
        } else {
            h.ok(s, &format!("{}: fmi2DoStep", sc.name));
        }
        k += 1;
    }
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    h.ok(unsafe { fmi2GetFMUstate(h.c, &mut st) }, "fmi2GetFMUstate");
    let mut n = 0usize;
    h.ok(unsafe { fmi2SerializedFMUstateSize(h.c, st, &mut n) }, "fmi2SerializedFMUstateSize");
    let mut buf = vec![0 as fmi2Byte; n];
    h.ok(unsafe { fmi2SerializeFMUstate(h.c, st, buf.as_mut_ptr(), n) }, "fmi2SerializeFMUstate");
    h.ok(unsafe { fmi2FreeFMUstate(h.c, &mut st) }, "fmi2FreeFMUstate");
    let bytes = buf.into_iter().map(|b| b as u8).collect();
    (bytes, run_after(&mut h, sc))
}

/// Restores `bytes` into a fresh instance: the run after it, or the log of a refused restore.
fn restored(sc: &Scenario, bytes: &[u8]) -> Result<Vec<Vec<u64>>, String> {
    let mut h = Host::new("restored");
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let s = unsafe { fmi2DeSerializeFMUstate(h.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut st) };
    if s != fmi2OK {
        return Err(format!("{:?}", h.log.take()));
    }
    let s = unsafe { fmi2SetFMUstate(h.c, st) };
    unsafe { fmi2FreeFMUstate(h.c, &mut st) };
    if s != fmi2OK {
        return Err(format!("{:?}", h.log.take()));
    }
    // the host continues from the last successful time (none in initialization mode)
    if !sc.in_initialization {
        let mut t = 0.0;
        h.ok(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }, "fmi2GetRealStatus");
        h.t = t;
    }
    Ok(run_after(&mut h, sc))
}

/// The first observation where two runs differ, as "step k, observation i".
fn first_difference(a: &[Vec<u64>], b: &[Vec<u64>]) -> Option<String> {
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if x != y {
            let i = x.iter().zip(y).position(|(p, q)| p != q).unwrap_or(x.len().min(y.len()));
            let (p, q) = (x.get(i).copied().unwrap_or(0), y.get(i).copied().unwrap_or(0));
            return Some(format!(
                "step {k} after the save, observation {i} ({}): {p:#x} ({}) against {q:#x} ({})",
                what(i),
                f64::from_bits(p),
                f64::from_bits(q)
            ));
        }
    }
    (a.len() != b.len()).then(|| format!("{} against {} observations", a.len(), b.len()))
}

/// The name of observation `i` of [`observe`] (for the messages).
fn what(i: usize) -> String {
    let vars = &model().variables;
    let mut at = 0;
    for t in [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String] {
        if i == at {
            return format!("the {} getter's status", t.as_str());
        }
        at += 1;
        for v in vars.iter().filter(|v| v.kind.base_type() == t) {
            if i == at {
                return format!("`{}`", v.name);
            }
            at += 1;
        }
    }
    ["fmi2LastSuccessfulTime's status", "fmi2LastSuccessfulTime", "fmi2Terminated's status", "fmi2Terminated"]
        .get(i - at)
        .map_or_else(|| ["the step's status", "the host's time"][(i - at - 4).min(1)].to_string(), |s| s.to_string())
}

// ---- the fields

/// How a field is encoded.
#[derive(Clone, Copy)]
enum Enc {
    /// Format bytes that are no state (magic, versions, the GUID's and the plant's lengths).
    Format(usize),
    /// The GUID: u32 length and the bytes.
    Guid,
    U8,
    I32,
    U64,
    F64,
    /// u8 flag and f64.
    OptF64,
    /// n f64.
    F64s(usize),
    /// The host-set variables: u32 count, then (u8 type, u32 value reference, value) each.
    HostSet,
    Bytes(usize),
}

/// How a field is changed to show it acts.
#[derive(Clone, Copy)]
enum Change {
    Real(fn(f64) -> f64),
    Int(fn(i32) -> i32),
    Byte(fn(u8) -> u8),
    Word(fn(u64) -> u64),
    Optional(fn(Option<f64>) -> Option<f64>),
    Raw(fn(&mut [u8])),
    /// The Real host-set variables of these names.
    HostReals(&'static [&'static str], fn(f64) -> f64),
}

/// What shows a field at work.
#[derive(Clone, Copy)]
enum Shown {
    /// Not state: checked by the restore itself (fmi_state.rs refuses a corrupted state).
    NotState,
    /// Changed by `Change`, the run after the save in the scenario differs.
    Acts(&'static str, Change),
    /// Changed, the restore is refused (the scenario's state): the field's job is a check.
    Refused(&'static str, Change),
    /// Carried, but nothing the FMU does depends on it (the reason).
    Inert(&'static str),
}

struct Field {
    name: &'static str,
    enc: Enc,
    shown: Shown,
}

const fn f(name: &'static str, enc: Enc, shown: Shown) -> Field {
    Field { name, enc, shown }
}

fn bump(v: f64) -> f64 {
    if v == 0.0 {
        1.0
    } else {
        v * 1.25
    }
}
fn flip(b: i32) -> i32 {
    1 - b
}
fn plus_one(c: i32) -> i32 {
    c + 1
}

use Change::*;
use Enc::*;
use Shown::*;

/// The export layer's header (fmu/fmi2/src/serialize.rs) and the slave's part
/// (fmu/plant/src/fmi.rs), up to the plant's flag.
const HEADER: &[Field] = &[
    f("magic", Format(8), NotState),
    f("layout version", Format(4), NotState),
    f("GUID", Guid, NotState),
    f("machine state", U8, Acts("initialization mode", Byte(|c| c + 1))),
    f("terminated", U8, Acts("terminated", Byte(|b| 1 - b))),
    f("time", F64, Acts("cgsm", Real(|t| t + 5.0))),
    f("start time", F64, Acts("initialization mode", Real(|t| t + 50.0))),
    f("stop time", OptF64, Acts("stop time", Optional(|s| s.map(|s| s + 50.0)))),
    f(
        "tolerance",
        OptF64,
        Inert("fmi2SetupExperiment's tolerance is kept, but the plant's integrator takes its tolerance from solver.tolerance"),
    ),
    f(
        "host-set variables",
        HostSet,
        // an input: a changed parameter is refused instead, by the configuration tag
        Acts("cgsm", HostReals(&["current.added_x"], |v| v * 1.25)),
    ),
    f("plant state length", Format(4), NotState),
    f("slave version", Format(1), NotState),
    f("slave start time", F64, Acts("cgsm", Real(|t| t + 50.0))),
    f("explicitly set parameters", Bytes(glider::fmi::HOST_SET_BYTES), Acts("initialization mode", Raw(|b| b.fill(0)))),
    f("plant flag", U8, Acts("cgsm", Byte(|b| 1 - b))),
];

/// The plant's `save_state` (fmu/plant/src/model.rs), present when the plant flag is 1.
const PLANT: &[Field] = &[
    f("plant magic", Format(8), NotState),
    f("plant version", Format(4), NotState),
    f("configuration tag", U64, Refused("cgsm", Word(|t| t ^ 1))),
    f("plant time", F64, Acts("cgsm", Real(bump))),
    // the state vector (physics::dynamics::State::to_array)
    f("x", F64, Acts("cgsm", Real(|x| x + 10.0))),
    f("z", F64, Acts("cgsm", Real(bump))),
    f("theta", F64, Acts("cgsm", Real(bump))),
    f("q", F64, Acts("cgsm", Real(bump))),
    f("v1", F64, Acts("cgsm", Real(bump))),
    f("v3", F64, Acts("cgsm", Real(bump))),
    f("r_p1", F64, Acts("cgsm", Real(bump))),
    f("engine", F64, Acts("cgsm", Real(bump))),
    f("pitch integral", F64, Acts("cgsm", Real(bump))),
    f("pump energy", F64, Acts("cgsm", Real(bump))),
    f("valve energy", F64, Acts("cgsm", Real(bump))),
    f("movable-mass energy", F64, Acts("cgsm", Real(bump))),
    f("hotel energy", F64, Acts("cgsm", Real(bump))),
    f("communication energy", F64, Acts("cgsm", Real(bump))),
    f("y", F64, Acts("turning", Real(|y| y + 10.0))),
    f("phi", F64, Acts("turning", Real(bump))),
    f("psi", F64, Acts("turning", Real(|p| p + 0.5))),
    f("v2", F64, Acts("turning", Real(bump))),
    f("p", F64, Acts("turning", Real(bump))),
    f("r", F64, Acts("turning", Real(bump))),
    f("roll actuator", F64, Acts("turning", Real(|a| a + 0.05))),
    f("rudder", F64, Acts("turning", Real(|d| d + 0.05))),
    // the dead-reckoned position: the line of sight is steered from it
    f("dead-reckoned north", F64, Acts("route", Real(|x| x + 300.0))),
    f("dead-reckoned east", F64, Acts("route", Real(|y| y + 300.0))),
    f("path through the water", F64, Inert("read at the next GPS fix only (the interval's mean speed), after the scenario's run")),
    // the autopilot's reals (autopilot::AutopilotState::reals)
    f("phase time", F64, Acts("hgsm surfacing", Real(|t| t + 30.0))),
    f("cycle start x", F64, Acts("cgsm", Real(|x| x + 10.0))),
    f("cycle start time", F64, Acts("cgsm", Real(|t| t - 10.0))),
    f("cycle start energy", F64, Acts("cgsm", Real(bump))),
    f("last cycle range", F64, Acts("cgsm", Real(bump))),
    f("last cycle energy", F64, Acts("cgsm", Real(bump))),
    f("last cycle time", F64, Acts("cgsm", Real(bump))),
    f("stall timer", F64, Acts("stall timer", Real(|t| t + 100.0))),
    f("vented", F64, Acts("paper booking, vent", Real(|v| v + 1.0))),
    f("pumped", F64, Acts("paper booking, pump", Real(|v| v + 1.0))),
    f("attitude charged", F64, Acts("paper booking, pump", Real(bump))),
    f("cycle start y", F64, Acts("cgsm heading east", Real(|y| y + 10.0))),
    f("cycle heading", F64, Acts("cgsm heading east", Real(|h| h - 0.3))),
    // the record a fix must beat: read at the next fix only
    f("waypoint closest", F64, Inert("read at the next GPS fix only (the record it must beat), after the scenario's run")),
    // the time of the closest approach moved back past the patience: the next step fails
    f("waypoint closest time", F64, Acts("route", Real(|t| t - 20_000.0))),
    // a current estimate the dead reckoning adds and the ferry angle corrects for
    f("current estimate north", F64, Acts("route", Real(|c| c + 0.05))),
    f("current estimate east", F64, Acts("route", Real(|c| c + 0.05))),
    f("last fix time", F64, Acts("route", Real(|t| t - 100.0))),
    f("worst miss", F64, Acts("route", Real(|m| m + 10.0))),
    // where the interval's water speed is measured from, and that speed: read at the next fix,
    // which the route scenario's run after the save does not reach
    f("path at the last fix", F64, Inert("read at the next GPS fix only (the interval's mean speed), after the scenario's run")),
    f("water speed", F64, Inert("written at each fix, read only in the message of a current too strong")),
    // the last inputs the plant stepped with
    f("input movable mass", F64, Acts("guided dive", Real(|v| v + 0.01))),
    f("input buoyancy", F64, Acts("guided dive", Real(bump))),
    f("input current x", F64, Acts("cgsm", Real(bump))),
    f("input current z", F64, Acts("guided dive", Real(bump))),
    f("input pitch", F64, Acts("guided dive", Real(bump))),
    f(
        "input communication power",
        F64,
        Inert("the last inputs' communication power: no output reads it, and the next step takes the host's (restored with the host-set variables)"),
    ),
    f("input current y", F64, Acts("turning", Real(bump))),
    f("input roll", F64, Acts("turning", Real(|v| v + 0.02))),
    f("input rudder", F64, Acts("turning", Real(|v| v + 0.02))),
    // (the heading error is still large at the save, the command at its limit: a setpoint on the
    // other side shows in the command in force)
    f("input heading", F64, Acts("heading hold", Real(|v| v - 2.0))),
    f("input net buoyancy", F64, Acts("guided dive in kg", Real(|v| v - 0.2))),
    // the last leg of each cycle kind (autopilot::AutopilotState::leg_reals), by kind code
    f("leg 0 range", F64, Inert(KIND_0)),
    f("leg 0 energy", F64, Inert(KIND_0)),
    f("leg 0 time", F64, Inert(KIND_0)),
    f("surface-to-surface leg range", F64, Acts("cgsm", Real(bump))),
    f("surface-to-surface leg energy", F64, Acts("cgsm", Real(bump))),
    f(
        "surface-to-surface leg time",
        F64,
        Inert("cycle.time is the autopilot's last cycle time; the deployment figure reads this leg's range and energy only"),
    ),
    f("descent leg range", F64, Acts("hgsm yo-yo", Real(bump))),
    f("descent leg energy", F64, Acts("hgsm yo-yo", Real(bump))),
    f("descent leg time", F64, Acts("hgsm yo-yo", Real(bump))),
    f("yo-yo leg range", F64, Acts("hgsm yo-yo", Real(bump))),
    f("yo-yo leg energy", F64, Acts("hgsm yo-yo", Real(bump))),
    f("yo-yo leg time", F64, Acts("hgsm yo-yo", Real(bump))),
    f("surfacing leg range", F64, Acts("hgsm surfacing", Real(bump))),
    f("surfacing leg energy", F64, Acts("hgsm surfacing", Real(bump))),
    f("surfacing leg time", F64, Acts("hgsm surfacing", Real(bump))),
    // the error-controlled integrator
    f("step proposal", F64, Acts("error-controlled solver", Real(|h| h * 1e-3))),
    f("last step", F64, Acts("error-controlled solver", Real(|h| h * 0.5))),
    f(
        "Jacobian",
        F64s(glider::physics::dynamics::STATE_LEN * glider::solver::rosenbrock::CORE),
        Acts("error-controlled solver", Real(bump)),
    ),
    // the autopilot's integers (autopilot::AutopilotState::integers)
    f("phase", I32, Acts("cgsm", Int(|p| if p == 3 { 5 } else { 3 }))),
    f("cycle count", I32, Acts("cgsm", Int(plus_one))),
    f("yo-yo count", I32, Acts("hgsm yo-yo", Int(plus_one))),
    f("stalled", I32, Acts("stalled", Int(flip))),
    f("finished", I32, Acts("cgsm", Int(flip))),
    f("last cycle kind", I32, Acts("cgsm", Int(|k| (k + 1) % 5))),
    f("surfacing pending", I32, Acts("hgsm surfacing", Int(flip))),
    f("count of kind 0", I32, Inert(KIND_0)),
    // one fewer: the mission's end (autopilot.max_cycles of this kind) moves a cycle on
    f("surface-to-surface count", I32, Acts("cgsm", Int(|c| c - 1))),
    f("descent count", I32, Acts("hgsm yo-yo", Int(plus_one))),
    f("yo-yo kind count", I32, Acts("hgsm yo-yo", Int(plus_one))),
    f("surfacing count", I32, Acts("hgsm surfacing", Int(plus_one))),
    f("active waypoint", I32, Acts("route", Int(plus_one))),
    f("fix count", I32, Acts("route", Int(plus_one))),
    // marked: the next step fails, the current cannot be stemmed
    f("current unstemmable", I32, Acts("route", Int(flip))),
    // the integrator's Jacobian flag and age, the inputs' Booleans
    f("Jacobian present", I32, Acts("error-controlled solver", Int(flip))),
    f("Jacobian age", I32, Acts("error-controlled solver", Int(|a| a + 50))),
    f("input pitch hold", I32, Acts("guided dive", Int(flip))),
    f("input surface hold", I32, Acts("guided release", Int(flip))),
    f("input heading hold", I32, Acts("heading hold", Int(flip))),
    f("heading loop designed", I32, Acts("heading hold", Int(flip))),
];

/// Why the slots of cycle kind 0 act on nothing.
const KIND_0: &str = "cycle kind 0 is \"no cycle yet\": no cycle is booked under it";

const CHECKSUM: Field = f("checksum", Format(8), NotState);

/// A field's place in a serialised state.
struct Located {
    field: &'static Field,
    at: usize,
    len: usize,
}

/// Walks `bytes` along the listed fields; fails naming the lengths if they are not the whole
/// state.
fn locate(bytes: &[u8]) -> Vec<Located> {
    let wrong = |at: usize| -> ! {
        panic!(
            "the FMU state is {} bytes and does not follow the fields listed in fmu/tests/fmi_state_fields.rs \
             (HEADER, PLANT; off at byte {at}): a field was added to or removed from the state \
             (fmu/fmi2/src/serialize.rs, fmu/plant/src/fmi.rs or Glider::save_state): list it there with a \
             scenario that shows it acting",
            bytes.len()
        )
    };
    let byte = |at: usize| *bytes.get(at).unwrap_or_else(|| wrong(at));
    let u32_at = |at: usize| {
        let b = bytes.get(at..at + 4).unwrap_or_else(|| wrong(at));
        u32::from_le_bytes(b.try_into().unwrap()) as usize
    };
    let mut out = Vec::new();
    let mut at = 0;
    let mut plant_flag = None;
    for field in HEADER.iter().chain(PLANT).chain([&CHECKSUM]) {
        if plant_flag == Some(0) && PLANT.iter().any(|p| std::ptr::eq(p, field)) {
            // no plant: the checksum follows the flag
            continue;
        }
        if std::ptr::eq(field, &PLANT[0]) && bytes.get(at..at + 8) != Some(&glider::model::STATE_MAGIC[..]) {
            wrong(at);
        }
        let len = match field.enc {
            Format(n) | Bytes(n) => n,
            Guid => 4 + u32_at(at),
            U8 => 1,
            I32 => 4,
            U64 | F64 => 8,
            OptF64 => 9,
            F64s(n) => 8 * n,
            HostSet => {
                let mut len = 4;
                for _ in 0..u32_at(at) {
                    len += 5 + match byte(at + len) {
                        0 => 8,
                        1 => 4,
                        2 => 1,
                        3 => 4 + u32_at(at + len + 5),
                        _ => wrong(at + len),
                    };
                }
                len
            }
        };
        if at + len > bytes.len() {
            wrong(at);
        }
        if field.name == "plant state length" && u32_at(at) + at + 4 + 8 != bytes.len() {
            wrong(at);
        }
        if field.name == "plant flag" {
            plant_flag = Some(byte(at));
        }
        out.push(Located { field, at, len });
        at += len;
    }
    if at != bytes.len() {
        wrong(at);
    }
    out
}

/// `bytes` with the field at `loc` changed by `change`, the checksum recomputed.
fn changed(bytes: &[u8], loc: &Located, change: Change) -> Vec<u8> {
    let mut b = bytes.to_vec();
    let s = &mut b[loc.at..loc.at + loc.len];
    match change {
        Real(c) => {
            for x in s.chunks_mut(8) {
                x.copy_from_slice(&c(f64::from_le_bytes((&*x).try_into().unwrap())).to_le_bytes());
            }
        }
        Int(c) => s.copy_from_slice(&c(i32::from_le_bytes((&*s).try_into().unwrap())).to_le_bytes()),
        Byte(c) => s[0] = c(s[0]),
        Word(c) => s.copy_from_slice(&c(u64::from_le_bytes((&*s).try_into().unwrap())).to_le_bytes()),
        Optional(c) => {
            let v = (s[0] != 0).then(|| f64::from_le_bytes(s[1..9].try_into().unwrap()));
            let w = c(v);
            s[0] = w.is_some() as u8;
            s[1..9].copy_from_slice(&w.unwrap_or(0.0).to_le_bytes());
        }
        Raw(c) => c(s),
        HostReals(names, c) => {
            let mut p = 4;
            let mut found = 0;
            while p < s.len() {
                let (tag, r) = (s[p], u32::from_le_bytes(s[p + 1..p + 5].try_into().unwrap()));
                let n = match tag {
                    0 => 8,
                    1 => 4,
                    3 => 4 + u32::from_le_bytes(s[p + 5..p + 9].try_into().unwrap()) as usize,
                    _ => 1,
                };
                let v = model().lookup(BaseType::Real, r).filter(|_| tag == 0);
                if v.is_some_and(|v| names.contains(&v.name.as_str())) {
                    let x = f64::from_le_bytes(s[p + 5..p + 13].try_into().unwrap());
                    s[p + 5..p + 13].copy_from_slice(&c(x).to_le_bytes());
                    found += 1;
                }
                p += 5 + n;
            }
            assert_eq!(found, names.len(), "host-set variables {names:?} in the state");
        }
    }
    let body = b.len() - 8;
    let sum = fmi2_export::model::fnv1a64(FNV_OFFSET_BASIS, &b[..body]);
    b[body..].copy_from_slice(&sum.to_le_bytes());
    b
}

fn dir() -> std::path::PathBuf {
    std::env::temp_dir().join(format!("glider-fmi-state-fields-{}", std::process::id()))
}

fn file(dir: &std::path::Path, scenario: &str, what: &str) -> std::path::PathBuf {
    dir.join(format!("{}.{what}", scenario.replace(' ', "-")))
}

fn flat(rows: &[Vec<u64>]) -> Vec<u8> {
    rows.iter()
        .flat_map(|r| (r.len() as u64).to_le_bytes().into_iter().chain(r.iter().flat_map(|x| x.to_le_bytes())))
        .collect()
}

/// Every listed scenario is used, and every field's scenario exists.
#[test]
fn the_listed_fields_are_the_whole_state() {
    if std::env::var_os(CHILD_ENV).is_some() {
        return;
    }
    let names: Vec<&str> = scenarios().iter().map(|s| s.name).collect();
    for field in HEADER.iter().chain(PLANT) {
        if let Acts(s, _) | Refused(s, _) = field.shown {
            assert!(names.contains(&s), "field `{}`: no scenario `{s}`", field.name);
        }
    }
    // with and without the plant (initialization mode before any output is read)
    for sc in ["cgsm", "initialization mode"] {
        let (bytes, _) = saved(&scenario(sc));
        let located = locate(&bytes);
        let plant =
            located.iter().filter(|l| PLANT.iter().any(|p| std::ptr::eq(p, l.field))).map(|l| l.len).sum::<usize>();
        assert!(plant == 0 || plant == glider::model::STATE_BYTES, "{sc}: the plant's fields are {plant} bytes");
    }
    // the layout's own count of its host-set variables: every parameter and input
    let settable = model().variables.iter().filter(|v| v.is_host_set()).count();
    let (bytes, _) = saved(&scenario("cgsm"));
    let l = locate(&bytes);
    let hs = l.iter().find(|l| l.field.name == "host-set variables").unwrap();
    assert_eq!(u32::from_le_bytes(bytes[hs.at..hs.at + 4].try_into().unwrap()) as usize, settable);
}

/// The state of every scenario restored in a fresh process continues as the uninterrupted run.
#[test]
fn a_restored_state_in_a_fresh_process_continues_as_the_uninterrupted_run() {
    if std::env::var_os(CHILD_ENV).is_some() {
        return; // the child runs child_runs_the_restored_states only
    }
    let dir = dir();
    std::fs::create_dir_all(&dir).unwrap();
    let mut expected = Vec::new();
    for sc in scenarios() {
        let (bytes, after) = saved(&sc);
        std::fs::write(file(&dir, sc.name, "state"), &bytes).unwrap();
        expected.push((sc.name, after));
    }
    run_child_test("child_runs_the_restored_states", CHILD_ENV, &dir);
    let mut wrong = Vec::new();
    for (name, after) in expected {
        let child = std::fs::read(file(&dir, name, "run")).expect("the child wrote its run");
        if child != flat(&after) {
            // the same run in this process, for the message
            let (bytes, _) = saved(&scenario(name));
            let here = restored(&scenario(name), &bytes);
            let why = match &here {
                Ok(r) => first_difference(&after, r).unwrap_or("the same in this process".into()),
                Err(e) => format!("the restore was refused: {e}"),
            };
            wrong.push(format!("{name}: {why}"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        wrong.is_empty(),
        "restored in a fresh process, the run differs from the uninterrupted one:\n{}",
        wrong.join("\n")
    );
}

/// Runs only in the child process started by the test above.
#[test]
fn child_runs_the_restored_states() {
    let Some(dir) = std::env::var_os(CHILD_ENV) else { return };
    let dir = std::path::PathBuf::from(dir);
    for sc in scenarios() {
        let bytes = std::fs::read(file(&dir, sc.name, "state")).unwrap();
        let run = restored(&sc, &bytes).unwrap_or_else(|e| panic!("{}: restore refused: {e}", sc.name));
        std::fs::write(file(&dir, sc.name, "run"), flat(&run)).unwrap();
    }
}

/// Each field, changed in its scenario's saved state, changes the run (or is refused): each
/// scenario makes its fields act, so a field the restore dropped would show.
#[test]
fn every_field_of_the_state_acts_in_its_scenario() {
    if std::env::var_os(CHILD_ENV).is_some() {
        return;
    }
    let mut saved_by: Vec<(&str, Vec<u8>, Run)> = Vec::new();
    let mut idle = Vec::new();
    for field in HEADER.iter().chain(PLANT) {
        let (sc, change, refused) = match field.shown {
            Acts(sc, c) => (sc, c, false),
            Refused(sc, c) => (sc, c, true),
            NotState => continue,
            Inert(why) => {
                eprintln!("{:32} carried, inert: {why}", field.name);
                continue;
            }
        };
        if !saved_by.iter().any(|(n, _, _)| *n == sc) {
            let (b, r) = saved(&scenario(sc));
            saved_by.push((sc, b, r));
        }
        let (_, bytes, uninterrupted) = saved_by.iter().find(|(n, _, _)| *n == sc).unwrap();
        let loc = locate(bytes)
            .into_iter()
            .find(|l| std::ptr::eq(l.field, field))
            .unwrap_or_else(|| panic!("field `{}` is not in the state of scenario `{sc}`", field.name));
        let outcome = restored(&scenario(sc), &changed(bytes, &loc, change));
        let verdict = match (&outcome, refused) {
            (Err(e), true) => Ok(format!("refused: {}", e.chars().take(160).collect::<String>())),
            (Ok(r), false) => first_difference(uninterrupted, r).ok_or("the run is the same".to_string()),
            (Ok(_), true) => Err("the restore was accepted".to_string()),
            (Err(e), false) => Err(format!("the restore was refused: {e}")),
        };
        match verdict {
            Ok(how) => eprintln!("{:32} acts in {sc:24}: {how}", field.name),
            Err(why) => idle.push(format!("`{}` in scenario `{sc}`: {why}", field.name)),
        }
    }
    assert!(idle.is_empty(), "fields whose change the scenario does not show:\n{}", idle.join("\n"));
}

/// String host-set variables are part of the state: the text route's state restores to the
/// uninterrupted run (in this process; in a fresh one above), and the text changed in the saved bytes (a waypoint moved 100 m, the checksum recomputed)
/// gives another plant, which the configuration tag refuses.
#[test]
fn a_text_route_is_carried_by_the_state() {
    if std::env::var_os(CHILD_ENV).is_some() {
        return;
    }
    let sc = scenario("text route");
    let (bytes, after) = saved(&sc);
    let here = restored(&sc, &bytes).unwrap_or_else(|e| panic!("refused: {e}"));
    assert_eq!(first_difference(&after, &here), None);
    let at = bytes.windows(TEXT_ROUTE.len()).position(|w| w == TEXT_ROUTE.as_bytes()).expect("the text in the state");
    let mut moved = bytes.clone();
    moved[at + TEXT_ROUTE.len() - 3] = b'4'; // "1500,1500" -> "1500,1400"
    let body = moved.len() - 8;
    let sum = fmi2_export::model::fnv1a64(FNV_OFFSET_BASIS, &moved[..body]);
    moved[body..].copy_from_slice(&sum.to_le_bytes());
    let e = restored(&sc, &moved).expect_err("another route, another plant");
    assert!(e.contains("configuration"), "{e}");
}
