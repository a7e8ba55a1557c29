//! A small FMI host over the glider's exported `fmi2*` functions (linked from the rlib), for the
//! fmi_* tests. Value references come from the variable table by name.
#![allow(dead_code)]

use fmi2_export::fmi2::host::HostLog;
use fmi2_export::types::fmi2Status;
use fmi2_export::types::*;
use fmi2_export::{BaseType, Causality, Fmi2Slave, Kind};
use glider::fmi::*;
use std::ffi::CString;

pub fn model() -> &'static fmi2_export::Model<GliderSlave> {
    GliderSlave::model()
}

pub fn vr(name: &str) -> u32 {
    model().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

/// Every output of base type `t`: its value references, in table order.
pub fn outputs_of(t: BaseType) -> Vec<u32> {
    model()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind.base_type() == t)
        .map(|v| v.value_reference)
        .collect()
}
/// Every Real output's value reference, in table order.
pub fn real_outputs() -> Vec<u32> {
    outputs_of(BaseType::Real)
}
pub fn int_outputs() -> Vec<u32> {
    outputs_of(BaseType::Integer)
}

pub fn resource_dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join("glider-fmi-tests-resources");
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub struct Host {
    pub c: fmi2Component,
    pub log: Box<HostLog>,
    _cb: Box<fmi2CallbackFunctions>,
    pub t: f64,
}

unsafe impl Send for Host {}

impl Host {
    pub fn try_new(name: &str, guid: &str, resources: Option<&str>) -> Host {
        let log = Box::new(HostLog::default());
        let cb = Box::new(log.callbacks());
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let uri = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2Instantiate(
                n.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &*cb,
                0,
                0,
            )
        };
        Host { c, log, _cb: cb, t: 0.0 }
    }
    pub fn new(name: &str) -> Host {
        let uri = format!("file://{}", resource_dir().display());
        let h = Host::try_new(name, model().guid(), Some(&uri));
        assert!(!h.c.is_null(), "fmi2Instantiate failed: {:?}", h.log.take());
        h
    }
    pub fn ok(&self, s: fmi2Status, what: &str) {
        assert!(s == fmi2OK || s == fmi2Warning, "{what} returned {s:?}; log: {:#?}", self.log.take());
    }
    pub fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &v) }
    }
    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &v) }
    }
    #[allow(dead_code)]
    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let r = vr(name);
        let b: fmi2Boolean = v.into();
        unsafe { fmi2SetBoolean(self.c, &r, 1, &b) }
    }
    pub fn set_string(&self, name: &str, v: &str) -> fmi2Status {
        let r = vr(name);
        let text = CString::new(v).unwrap();
        let p = text.as_ptr();
        unsafe { fmi2SetString(self.c, &r, 1, &p) }
    }
    pub fn string(&self, name: &str) -> String {
        let r = vr(name);
        let mut p: fmi2String = std::ptr::null();
        self.ok(unsafe { fmi2GetString(self.c, &r, 1, &mut p) }, "fmi2GetString");
        unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap().to_string()
    }
    pub fn real(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut v = f64::NAN;
        self.ok(unsafe { fmi2GetReal(self.c, &r, 1, &mut v) }, "fmi2GetReal");
        v
    }
    pub fn init(&mut self) {
        unsafe {
            self.ok(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
            self.ok(fmi2EnterInitializationMode(self.c), "fmi2EnterInitializationMode");
            self.ok(fmi2ExitInitializationMode(self.c), "fmi2ExitInitializationMode");
        }
        self.t = 0.0;
    }
    pub fn step(&mut self, h: f64) -> fmi2Status {
        let s = unsafe { fmi2DoStep(self.c, self.t, h, 1) };
        if s == fmi2OK || s == fmi2Warning {
            self.t += h;
        }
        s
    }
    /// All outputs as raw bits (Reals then Integers).
    pub fn snapshot(&self) -> Vec<u64> {
        let r = real_outputs();
        let i = int_outputs();
        let mut rv = vec![0.0; r.len()];
        let mut iv = vec![0; i.len()];
        self.ok(unsafe { fmi2GetReal(self.c, r.as_ptr(), r.len(), rv.as_mut_ptr()) }, "fmi2GetReal");
        self.ok(unsafe { fmi2GetInteger(self.c, i.as_ptr(), i.len(), iv.as_mut_ptr()) }, "fmi2GetInteger");
        rv.iter().map(|x| x.to_bits()).chain(iv.iter().map(|x| *x as u64)).collect()
    }
    /// Runs `n` steps of `h`, recording all outputs after each.
    pub fn run(&mut self, n: usize, h: f64) -> Vec<Vec<u64>> {
        (0..n)
            .map(|_| {
                let s = self.step(h);
                self.ok(s, "fmi2DoStep");
                self.snapshot()
            })
            .collect()
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// A parameter with declared bounds (for range tests): (name, min, max).
pub fn bounded_real_parameter() -> (String, f64, f64) {
    model()
        .variables
        .iter()
        .find_map(|v| match (&v.causality, &v.kind) {
            (Causality::Parameter, Kind::Real { min: Some(a), max: Some(b), .. }) => Some((v.name.clone(), *a, *b)),
            _ => None,
        })
        .expect("a bounded Real parameter")
}

pub fn first_real_input() -> String {
    model()
        .variables
        .iter()
        .find(|v| v.causality == Causality::Input && v.kind.base_type() == BaseType::Real)
        .expect("a Real input")
        .name
        .clone()
}

/// The plant's value of an engine parameter, where the plant's engine has that constant
/// (independent of the variable table).
pub fn engine_plant_value(e: &glider::physics::buoyancy_engine::Engine, name: &str) -> Option<f64> {
    Some(match (e, name) {
        (glider::physics::buoyancy_engine::Engine::OilBladder(o), "engine.state_min") => o.min_m3,
        (glider::physics::buoyancy_engine::Engine::OilBladder(o), "engine.state_max") => o.max_m3,
        (glider::physics::buoyancy_engine::Engine::OilBladder(o), "engine.valve_flow") => o.valve_flow_m3_s,
        (glider::physics::buoyancy_engine::Engine::OilBladder(o), "engine.valve_power") => o.valve_power_w,
        (glider::physics::buoyancy_engine::Engine::OilBladder(o), "engine.tau") => o.tau_s,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.state_min") => -p.stroke_m,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.state_max") => p.stroke_m,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.piston_mass_per_stroke") => {
            p.mass_per_stroke_kg_m
        }
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.piston_mass") => p.m_p_kg,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.piston_r1") => p.r_pi1_m,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.piston_speed") => p.speed_m_s,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.pump_power") => p.motor_power_w,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.piston_efficiency") => p.efficiency,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.ballast_r1") => p.r_bi1_m,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.ballast_r3") => p.r_b3_m,
        (glider::physics::buoyancy_engine::Engine::Piston(p), "engine.tau") => p.tau_s,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.state_min") => w.min_kg,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.state_max") => w.max_kg,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.pump_flow") => w.flow_m3_s,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.pump_power") => w.power_w,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.pump_efficiency") => w.efficiency,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.ballast_r1") => w.r_b1_m,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.ballast_r3") => w.r_b3_m,
        (glider::physics::buoyancy_engine::Engine::WaterPump(w), "engine.tau") => w.tau_s,
        _ => return None,
    })
}

/// Runs this test binary again as a child process running only the test `test`, with `env` set to
/// `dir` (the tests that restore a state in a fresh process); fails with the child's output if it
/// fails.
pub fn run_child_test(test: &str, env: &str, dir: &std::path::Path) {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", test, "--nocapture", "--test-threads=1"])
        .env(env, dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child failed: {}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
