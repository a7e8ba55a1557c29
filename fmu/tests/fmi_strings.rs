//! The glider's String parameter `nav.waypoints` through the C ABI: set before and in
//! initialization mode and read back, refused after it (a fixed parameter), and a malformed
//! route refused at fmi2ExitInitializationMode with fmi2Error, the log naming the parameter and
//! the character position (docs/physics.md §18.2).

mod fmi_common;
use fmi2_export::types::*;
use fmi_common::*;
use glider::fmi::*;

fn enter_init(h: &Host) {
    unsafe {
        h.ok(fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
        h.ok(fmi2EnterInitializationMode(h.c), "fmi2EnterInitializationMode");
    }
}

#[test]
fn the_route_text_is_set_read_back_and_flown() {
    let h = Host::new("text route");
    h.ok(h.set_string("nav.waypoints", "900,0"), "nav.waypoints before initialisation");
    h.ok(h.set_real("autopilot.dive_depth", 200.0), "dive depth");
    enter_init(&h);
    assert_eq!(h.string("nav.waypoints"), "900,0");
    h.ok(h.set_string("nav.waypoints", " 2000,0 ; 2000, 800"), "nav.waypoints in initialization mode");
    assert_eq!(h.string("nav.waypoints"), " 2000,0 ; 2000, 800");
    h.ok(unsafe { fmi2ExitInitializationMode(h.c) }, "fmi2ExitInitializationMode");
    // a fixed parameter: not after initialisation, and the refusal names it and the state
    assert_eq!(h.set_string("nav.waypoints", "1,1"), fmi2Error);
    h.log.assert_has(&["fmi2SetString", "`nav.waypoints`", "cannot be set in state stepComplete"]);
    // (the instance is in state error now: gets are still allowed)
    assert_eq!(h.string("nav.waypoints"), " 2000,0 ; 2000, 800");
    let mut h = Host::new("text route flown");
    h.ok(h.set_string("nav.waypoints", "2000,0; 2000,800"), "nav.waypoints");
    h.ok(h.set_real("autopilot.dive_depth", 200.0), "dive depth");
    h.init();
    let active = vr("nav.active");
    let mut first = -1;
    unsafe { fmi2GetInteger(h.c, &active, 1, &mut first) };
    assert_eq!(first, 0, "the first waypoint is active");
    // the mission ends at the surfacing after the last waypoint: fmi2Discard, fmi2Terminated
    let mut status = fmi2OK;
    while status == fmi2OK && h.t < 100_000.0 {
        status = h.step(30.0);
    }
    assert_eq!(status, fmi2Discard, "the mission ends by t = {}", h.t);
    h.log.assert_has(&["mission complete"]);
    let mut reached = -1;
    unsafe { fmi2GetInteger(h.c, &active, 1, &mut reached) };
    assert_eq!(reached, 2, "both waypoints of the text were reached");
    assert!(h.real("position.y") > 400.0, "the second waypoint is east: y = {}", h.real("position.y"));
}

#[test]
fn a_malformed_route_is_refused_at_the_exit_of_initialization_mode_naming_the_position() {
    for (text, words) in [
        ("2000,0; 2000,x", &["at character 14", "expected an east coordinate after ','", "found 'x'"][..]),
        ("2000,0;;1,1", &["at character 8", "empty entry"][..]),
        ("2000,0 junk", &["at character 8", "expected ';' or the end of the text after waypoint 1"][..]),
    ] {
        let h = Host::new("malformed");
        h.ok(h.set_string("nav.waypoints", text), "nav.waypoints");
        enter_init(&h);
        assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error, "{text}");
        h.log.assert_has(&[&["fmi2ExitInitializationMode", "`nav.waypoints`"][..], words].concat());
    }
    // both ways at once
    let h = Host::new("both");
    h.ok(h.set_string("nav.waypoints", "2000,0"), "nav.waypoints");
    h.ok(h.set_int("nav.count", 1), "nav.count");
    enter_init(&h);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error);
    h.log.assert_has(&["fmi2ExitInitializationMode", "nav.waypoints", "nav.count = 1"]);
    // a geographic route needs an origin where the flat earth holds: refused beyond it
    let h = Host::new("geo");
    h.ok(h.set_real("nav.origin_latitude", 60.0), "origin");
    h.ok(h.set_string("nav.waypoints", "geo: 60.01,0; 60.1,0"), "nav.waypoints");
    enter_init(&h);
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error);
    h.log.assert_has(&["`nav.waypoints`", "at character 15", "waypoint 2", "farther than the 2399 m"]);
}
