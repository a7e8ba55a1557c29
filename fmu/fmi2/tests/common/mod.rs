//! The toy slave of the export layer's tests: a first-order plant `x' = k (u - x)` (exact
//! exponential step) with switches that make a step fail (`mode` 1: error, 2: discard) or panic
//! (`boom`), exported through `fmi2_export!`, and a host that instantiates it. Its String
//! variables: the parameter `label`, the input `note` and the output `echo` (the note as the
//! last step or initialisation saw it, after the label).
#![allow(dead_code)]

use fmi2_export::fmi2::host::HostLog;
use fmi2_export::types::*;
use fmi2_export::*;
use std::ffi::CString;

#[derive(Clone)]
pub struct Toy {
    k: f64,
    x0: f64,
    u: f64,
    x: f64,
    boom: bool,
    mode: i32,
    label: String,
    note: String,
    echo: String,
}

/// The String value references of the toy.
pub const VR_LABEL: u32 = 1;
pub const VR_NOTE: u32 = 2;
pub const VR_ECHO: u32 = 3;
/// The start value of `label`: every character XML escapes.
pub const LABEL_START: &str = "toy <&\"> label\ttab\nline";

impl Toy {
    fn echo(&mut self) {
        self.echo = format!("{}: {}", self.label, self.note);
    }
}

impl Fmi2Slave for Toy {
    fn model_cell() -> &'static ModelCell<Toy> {
        static M: ModelCell<Toy> = ModelCell::new();
        &M
    }
    fn build_model() -> Model<Toy> {
        {
            let real = |get: fn(&Toy) -> f64, set: Option<fn(&mut Toy, f64)>, min, max| Kind::Real {
                get,
                set,
                min,
                max,
                unit: None,
                display_unit: None,
            };
            let v = |name: &str, vr, c, var, initial, kind, deps| Variable {
                name: name.into(),
                value_reference: vr,
                description: format!("toy {name}"),
                causality: c,
                variability: var,
                initial,
                kind,
                dependencies: deps,
                annotations: Vec::new(),
            };
            let vars = vec![
                v(
                    "k",
                    1,
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                    real(|s| s.k, Some(|s, x| s.k = x), Some(0.01), Some(100.0)),
                    Deps::All,
                ),
                v(
                    "x0",
                    2,
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                    real(|s| s.x0, Some(|s, x| s.x0 = x), None, None),
                    Deps::All,
                ),
                v(
                    "u",
                    3,
                    Causality::Input,
                    Variability::Continuous,
                    None,
                    real(|s| s.u, Some(|s, x| s.u = x), Some(-10.0), Some(10.0)),
                    Deps::All,
                ),
                v(
                    "x",
                    4,
                    Causality::Output,
                    Variability::Continuous,
                    Some(Initial::Calculated),
                    real(|s| s.x, None, None, None),
                    Deps::On(vec![]),
                ),
                v(
                    "boom",
                    1,
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                    Kind::Boolean { get: |s| s.boom, set: Some(|s, b| s.boom = b) },
                    Deps::All,
                ),
                v(
                    "mode",
                    1,
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                    Kind::Integer { get: |s| s.mode, set: Some(|s, b| s.mode = b), min: Some(0), max: Some(3) },
                    Deps::All,
                ),
                v(
                    "label",
                    VR_LABEL,
                    Causality::Parameter,
                    Variability::Fixed,
                    Some(Initial::Exact),
                    Kind::String { get: |s| &s.label, set: Some(|s, x| s.label = x.to_string()) },
                    Deps::All,
                ),
                v(
                    "note",
                    VR_NOTE,
                    Causality::Input,
                    Variability::Discrete,
                    None,
                    Kind::String { get: |s| &s.note, set: Some(|s, x| s.note = x.to_string()) },
                    Deps::All,
                ),
                v(
                    "echo",
                    VR_ECHO,
                    Causality::Output,
                    Variability::Discrete,
                    Some(Initial::Calculated),
                    Kind::String { get: |s| &s.echo, set: None },
                    Deps::On(vec![]),
                ),
            ];
            let info = ModelInfo {
                model_name: "Toy",
                model_identifier: "Toy",
                description: "first-order lag",
                author: "t",
                version: "1",
                license: "MIT",
                generation_tool: "test",
                units: vec![],
                log_categories: vec![],
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 1.0,
                    tolerance: None,
                    step_size: 0.1,
                },
            };
            Model::new(
                info,
                vars,
                &Toy::instantiate(&InstantiateContext { instance_name: String::new(), resource_dir: None }).unwrap(),
            )
            .unwrap()
        }
    }
    fn instantiate(_: &InstantiateContext) -> Result<Toy, String> {
        Ok(Toy {
            k: 1.0,
            x0: 2.0,
            u: 0.0,
            x: 2.0,
            boom: false,
            mode: 0,
            label: LABEL_START.into(),
            note: String::new(),
            echo: String::new(),
        })
    }
    fn refresh(&mut self, _: f64) -> Result<(), String> {
        self.x = self.x0;
        self.echo();
        Ok(())
    }
    fn exit_initialization(&mut self, t: f64) -> Result<(), String> {
        self.refresh(t)
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<StepOutcome, StepError> {
        if self.boom {
            panic!("boom requested");
        }
        if self.mode == 1 {
            self.x = f64::NAN;
            return Err(StepError::Error("mode 1 corrupts the state".into()));
        }
        if self.mode == 2 {
            return Err(StepError::Discard("mode 2 always fails".into()));
        }
        self.x = self.u + (self.x - self.u) * (-self.k * h).exp();
        self.echo();
        if self.mode == 3 {
            return Ok(StepOutcome::Warning("mode 3 warns at every step".into()));
        }
        Ok(StepOutcome::Continue)
    }
    fn save_state(&self) -> Vec<u8> {
        let mut b = self.x.to_le_bytes().to_vec();
        b.extend_from_slice(self.echo.as_bytes());
        b
    }
    fn restore_state(&mut self, b: &[u8]) -> Result<(), String> {
        let (x, echo) = b.split_at_checked(8).ok_or("need 8 bytes")?;
        self.x = f64::from_le_bytes(x.try_into().unwrap());
        self.echo = String::from_utf8(echo.to_vec()).map_err(|e| e.to_string())?;
        Ok(())
    }
}

fmi2_export!(Toy);

pub struct Host {
    pub c: fmi2Component,
    pub log: Box<HostLog>,
    _cb: Box<fmi2CallbackFunctions>,
}

pub fn instantiate(guid: Option<&str>, res: Option<&str>, kind: i32) -> Host {
    let log = Box::new(HostLog::default());
    let cb = Box::new(log.callbacks());
    let name = CString::new("toy1").unwrap();
    let g = CString::new(guid.unwrap_or(Toy::model().guid())).unwrap();
    let dir = std::env::temp_dir();
    let uri = CString::new(res.map(|s| s.to_string()).unwrap_or(format!("file://{}", dir.display()))).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            g.as_ptr(),
            if res == Some("NULL") { std::ptr::null() } else { uri.as_ptr() },
            &*cb,
            0,
            0,
        )
    };
    Host { c, log, _cb: cb }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

pub fn init(h: &Host) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
    }
}
