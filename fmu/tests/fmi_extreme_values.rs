//! Every parameter of the Glider FMU at extreme values (±1e300, ±1e200, ±1e100, ±1e30, its
//! declared bounds), one at a time, through the C ABI: each initialisation and the first step
//! return within a few seconds, either OK or with a logged error (docs/fmu/README.md,
//! "Parameter limits"; docs/reliability.md).

#[macro_use]
#[path = "fmi_common/extreme.rs"]
mod extreme;
mod fmi_common;

use glider::fmi::*;

fn abi() -> extreme::Abi {
    abi_in_scope!()
}

#[test]
fn every_parameter_at_extreme_values_initialises_or_fails_within_seconds() {
    let uri = format!("file://{}", fmi_common::resource_dir().display());
    let reports = extreme::check_every_parameter::<GliderSlave>(abi(), &uri, 1.0);
    // the property means something only if the table's parameters reach the plant: most extreme
    // values are refused, and a fair number of the declared bounds fly
    let n = |o: extreme::Outcome| reports.iter().filter(|r| r.outcome == o).count();
    assert!(n(extreme::Outcome::RefusedAtInitialisation) > 100, "{}", n(extreme::Outcome::RefusedAtInitialisation));
    assert!(n(extreme::Outcome::Stepped) > 50, "{}", n(extreme::Outcome::Stepped));
}

/// The reported hang: `vehicle.k_m0` or `vehicle.k_m` at 1e200 or more (or -1e308) was accepted by
/// fmi2SetReal and fmi2ExitInitializationMode never returned (nalgebra's eigenvalue iteration
/// on the trim's non-finite linearisation). Now the coefficient is refused, naming it and the
/// limit, at once.
#[test]
fn a_huge_pitch_moment_coefficient_is_refused_naming_it() {
    for (name, v) in [("vehicle.k_m0", 1e200), ("vehicle.k_m", 1e200), ("vehicle.k_m", -1e308), ("vehicle.k_m0", 1e100)]
    {
        let h = fmi_common::Host::new("k_m");
        assert_eq!(h.set_real(name, v), fmi2_export::types::fmi2OK);
        let t0 = std::time::Instant::now();
        let s = unsafe {
            fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(h.c);
            fmi2ExitInitializationMode(h.c)
        };
        assert!(t0.elapsed().as_secs_f64() < extreme::CALL_LIMIT_S);
        assert_eq!(s, fmi2_export::types::fmi2Error);
        h.log.assert_has(&[&format!("`{name}`"), "is out of range: allowed |x| <= 1e5"]);
    }
}

fn glider_step(params: &[(&str, f64)], start_s: f64, h_s: f64) -> (fmi2_export::types::fmi2Status, f64, String) {
    let ps: Vec<(u32, f64)> = params.iter().map(|(n, v)| (fmi_common::vr(n), *v)).collect();
    let uri = format!("file://{}", fmi_common::resource_dir().display());
    extreme::step_once::<GliderSlave>(abi(), &uri, &ps, start_s, h_s)
}

/// fmi2DoStep had no bound on its step: 1e8 s took over 15 s and 1e308 s never returned. A step
/// above the longest (1e6 s) is refused at once with fmi2Error, the step and the limit logged,
/// and so is a step that does not advance time in doubles, or one that is not finite and
/// positive.
#[test]
fn a_step_beyond_the_longest_or_below_the_resolution_is_refused_at_once() {
    use fmi2_export::types::fmi2Error;
    for h in [1e308, 1e8, 1e6 * (1.0 + 1e-15)] {
        let (s, dt, msg) = glider_step(&[], 0.0, h);
        assert_eq!(s, fmi2Error, "{h}: {msg}");
        assert!(dt < 0.1, "{h}: {dt} s");
        assert!(
            msg.contains(&format!("communicationStepSize = {h:?}")) && msg.contains("longest step 1000000.0 s"),
            "{msg}"
        );
    }
    for h in [f64::NAN, f64::INFINITY, -1.0, 0.0] {
        let (s, _, msg) = glider_step(&[], 0.0, h);
        assert_eq!(s, fmi2Error, "{h}: {msg}");
        assert!(msg.contains("must be a finite number > 0"), "{msg}");
    }
    let uri = format!("file://{}", fmi_common::resource_dir().display());
    let msg = extreme::step_below_resolution::<GliderSlave>(abi(), &uri);
    assert!(msg.contains("does not advance time") && msg.contains("0.0001220703125"), "{msg}");
}

/// With RK4 the longest step is also 1e7 substeps: at solver.step = 1e-3 s, 1e4 s (a step of
/// 2e4 s would take about 8 s).
#[test]
fn with_rk4_the_longest_step_is_a_bounded_number_of_substeps() {
    let mut h = fmi_common::Host::new("rk4 bound");
    assert_eq!(h.set_int("solver.kind", 0), fmi2_export::types::fmi2OK);
    assert_eq!(h.set_real("solver.step", 1e-3), fmi2_export::types::fmi2OK);
    h.init();
    let t0 = std::time::Instant::now();
    assert_eq!(h.step(2e4), fmi2_export::types::fmi2Error);
    assert!(t0.elapsed().as_secs_f64() < 0.1);
    h.log.assert_has(&["communicationStepSize = 20000.0", "longest step 10000.0 s"]);
}

/// A vanishing shifter speed made the pitch loop's flight tests last `10 travel / speed`
/// seconds (at 1e-12 m/s, some 1e12 substeps: initialisation never returned); they now stop at
/// their substep budget, and the error names the vehicle and the computation.
#[test]
fn flight_tests_beyond_their_budget_are_refused_naming_the_computation() {
    let h = fmi_common::Host::new("slow shifter");
    assert_eq!(h.set_real("vehicle.shifter_speed", 1e-12), fmi2_export::types::fmi2OK);
    let t0 = std::time::Instant::now();
    let s = unsafe {
        fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(h.c);
        fmi2ExitInitializationMode(h.c)
    };
    assert!(t0.elapsed().as_secs_f64() < extreme::CALL_LIMIT_S);
    assert_eq!(s, fmi2_export::types::fmi2Error);
    h.log.assert_has(&["`vehicle.preset`", "the flight tests of the pitch loop", "did not finish", "substeps"]);
}
