//! The committed root modelDescription.xml is the contract: it must be exactly what the variable
//! table generates (names, references, types, causality, variability, initial, start, min, max,
//! units, structure, GUID). On drift, regenerate with
//! `cargo run -p glider --bin gen-model-description > modelDescription.xml`.

mod fmi_common;
use fmi2_export::types::*;
use fmi2_export::{Causality, Kind};
use fmi_common::*;

fn committed() -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription.xml");
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("reading {}: {e}", p.display()))
}

#[test]
fn committed_model_description_equals_the_table() {
    let want = model().xml();
    let got = committed();
    if got != want {
        let (i, (g, w)) = got
            .lines()
            .zip(want.lines())
            .enumerate()
            .find(|(_, (g, w))| g != w)
            .unwrap_or((got.lines().count().min(want.lines().count()), ("<end of file>", "<end of file>")));
        panic!(
            "modelDescription.xml drifted from the variable table at line {}:\n  committed: {g}\n  table:     {w}\n\
             regenerate: cargo run -p glider --bin gen-model-description > modelDescription.xml",
            i + 1
        );
    }
}

/// Per-variable check of the committed XML against the table, independent of formatting.
#[test]
fn every_variable_attribute_matches() {
    let xml = committed();
    let mut count = 0;
    for chunk in xml.split("<ScalarVariable ").skip(1) {
        let head = &chunk[..chunk.find("</ScalarVariable>").expect("closed ScalarVariable")];
        let attr = |name: &str| -> Option<String> {
            let key = format!(" {name}=\"");
            let s = format!(" {head}");
            let i = s.find(&key)? + key.len();
            Some(s[i..i + s[i..].find('"')?].to_string())
        };
        let name = attr("name").expect("name");
        let v = model().by_name(&name).unwrap_or_else(|| panic!("`{name}` is in the XML but not in the table"));
        assert_eq!(attr("valueReference").unwrap(), v.value_reference.to_string(), "{name}: valueReference");
        assert_eq!(attr("causality").unwrap(), v.causality.as_str(), "{name}: causality");
        assert_eq!(attr("variability").unwrap(), v.variability.as_str(), "{name}: variability");
        assert!(
            head.contains(&format!("<{} ", v.kind.base_type().as_str()))
                || head.contains(&format!("<{}/>", v.kind.base_type().as_str())),
            "{name}: type"
        );
        let d = glider::fmi::GliderSlave::new();
        let start = attr("start");
        match &v.kind {
            Kind::Real { get, .. } if v.has_start() => {
                assert_eq!(start.as_deref().map(|s| s.parse::<f64>().unwrap()), Some(get(&d)), "{name}: start")
            }
            Kind::Integer { get, .. } if v.has_start() => assert_eq!(start, Some(get(&d).to_string()), "{name}: start"),
            Kind::Boolean { get, .. } if v.has_start() => assert_eq!(start, Some(get(&d).to_string()), "{name}: start"),
            // (the glider's String starts have no character XML escapes)
            Kind::String { get, .. } if v.has_start() => assert_eq!(start.as_deref(), Some(get(&d)), "{name}: start"),
            _ => assert_eq!(start, None, "{name}: no start expected"),
        }
        count += 1;
    }
    assert_eq!(count, model().variables.len(), "the XML lists every variable of the table");
    println!("{count} variables, GUID {}", model().guid());
}

/// The start values the XML declares are what a fresh instance reports through the C ABI.
#[test]
fn start_values_are_what_the_instance_reports() {
    let mut h = Host::new("starts");
    unsafe {
        h.ok(fmi2_export::types::fmi2OK, "");
        h.ok(glider::fmi::fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "setup");
        h.ok(glider::fmi::fmi2EnterInitializationMode(h.c), "enter");
    }
    let d = glider::fmi::GliderSlave::new();
    for v in model().variables.iter().filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input)) {
        if let Kind::Real { get, .. } = v.kind {
            assert_eq!(h.real(&v.name).to_bits(), get(&d).to_bits(), "{}", v.name);
        }
        if let Kind::String { get, .. } = v.kind {
            assert_eq!(h.string(&v.name), get(&d), "{}", v.name);
        }
    }
    h.t = 0.0;
    assert_eq!(unsafe { glider::fmi::fmi2ExitInitializationMode(h.c) }, fmi2OK);
}

#[test]
fn the_interface_covers_issue_3() {
    for name in [
        "vehicle.preset",
        "vehicle.wing_case",
        "engine.kind",
        "engine.dive_ballast",
        "engine.climb_ballast",
        "engine.state_min",
        "engine.state_max",
        "autopilot.dive_pitch",
        "autopilot.climb_pitch",
        "autopilot.dive_depth",
        "autopilot.mode",
        "energy.sensor_power",
        "current.depth[1]",
        "current.cx[8]",
        "env.water_model",
        "env.constant_density",
        "solver.step",
        "control.movable_mass",
        "control.buoyancy",
        "current.added_x",
        "position.x",
        "depth",
        "attitude.pitch",
        "attitude.pitch_rate",
        "flow.speed",
        "flow.angle_of_attack",
        "flow.glide_angle",
        "velocity.vertical",
        "velocity.horizontal",
        "buoyancy.net",
        "engine.state",
        "movable_mass.position",
        "env.density",
        "env.temperature",
        "env.pressure",
        "current.x",
        "phase",
        "cycle.count",
        "energy.pump",
        "energy.valve",
        "energy.total",
        "range_per_energy",
    ] {
        assert!(model().by_name(name).is_some(), "missing {name}");
    }
    for v in &model().variables {
        assert!(!v.description.is_empty(), "{} has no description", v.name);
    }
    let x = model().xml();
    for must in [
        r#"canHandleVariableCommunicationStepSize="true""#,
        r#"canGetAndSetFMUstate="true""#,
        r#"canSerializeFMUstate="true""#,
        r#"needsExecutionTool="false""#,
        r#"<DisplayUnit name="deg" factor="57.29577951308232"/>"#,
        "<InitialUnknowns>",
        "<LogCategories>",
        r#"<DefaultExperiment startTime="0" stopTime="15000" stepSize="1"/>"#,
    ] {
        assert!(x.contains(must), "modelDescription lacks {must}");
    }
}
