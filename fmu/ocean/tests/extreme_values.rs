//! Every parameter of the Ocean FMU at extreme values (±1e300, ±1e200, ±1e100, ±1e30, its
//! declared bounds), one at a time, through the C ABI: each initialisation and the first step
//! return within a few seconds, either OK or with a logged error; and a step that does not
//! advance time in doubles is refused (docs/fmu/README.md, "Step limits").

#[macro_use]
#[path = "../../tests/fmi_common/extreme.rs"]
mod extreme;

use ocean::*;

fn abi() -> extreme::Abi {
    abi_in_scope!()
}

fn resource_uri() -> String {
    extreme::temp_resource_uri("ocean")
}

#[test]
fn every_parameter_at_extreme_values_initialises_or_fails_within_seconds() {
    let reports = extreme::check_every_parameter::<OceanSlave>(abi(), &resource_uri(), 1.0);
    assert!(reports.iter().any(|r| r.outcome == extreme::Outcome::Stepped));
}

#[test]
fn a_step_that_does_not_advance_time_is_refused_with_the_resolution() {
    let r = extreme::step_below_resolution::<OceanSlave>(abi(), &resource_uri());
    assert!(r.contains("does not advance time") && r.contains("0.0001220703125"), "{r}");
}

/// The Ocean FMU has no longest step (its work per step is fixed), but a step whose end is not a
/// finite time is refused, not stored as the clock.
#[test]
fn a_step_whose_end_overflows_is_refused() {
    let (s, _, msg) = extreme::step_once::<OceanSlave>(abi(), &resource_uri(), &[], 1e308, 1e308);
    assert_eq!(s, fmi2_export::types::fmi2Error, "{msg}");
    assert!(msg.contains("1e308 + 1e308 is not a finite time"), "{msg}");
    let (s, _, msg) = extreme::step_once::<OceanSlave>(abi(), &resource_uri(), &[], 0.0, 1e300);
    assert_eq!(s, fmi2_export::types::fmi2OK, "{msg}");
}
