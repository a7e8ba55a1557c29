//! The heading loop (docs/physics.md §17), designed per vehicle from its own spirals, flown:
//!
//! - a 90° heading change in the dive and in the climb, for every preset: the heading settles on
//!   its setpoint (within 1°, overshoot under 2°) in the time the design allows (the turn at the
//!   loop's limited rate, then eight time constants), inside a physical envelope on the way (the
//!   glide goes on, the roll stays moderate);
//! - the designed loop is stable and damped, and says which way the roll turns each vehicle in
//!   dive and climb;
//! - a vehicle the loop cannot be designed for (no roll travel) refuses the heading hold, naming
//!   why.

use glider_plant::model::{AutopilotMode, Config, Glider, Inputs, SimError};
use glider_plant::vehicles::Preset;
use std::f64::consts::FRAC_PI_2;

const PRESETS: [Preset; 4] = [Preset::PetrelL, Preset::Kmou, Preset::SjtuLab, Preset::LeonardGraver];

fn steady(preset: Preset, climb: bool) -> Glider {
    let mut cfg = Config::for_preset(preset);
    cfg.autopilot.mode = AutopilotMode::SteadyGlide;
    cfg.autopilot.steady_glide_climb = climb;
    if climb {
        // deep enough for the slowest turn and the fastest climb (KMOU: 0.6 m/s)
        cfg.autopilot.dive_depth_m = Some(3000.0);
        cfg.init.start_depth_m = 2500.0;
    }
    Glider::new(&cfg).unwrap_or_else(|e| panic!("{preset:?} climb {climb}: {e}"))
}

#[test]
fn every_preset_turns_ninety_degrees_in_dive_and_climb_and_settles() {
    for preset in PRESETS {
        for climb in [false, true] {
            let mut g = steady(preset, climb);
            let inputs = Inputs { heading_hold: true, heading_cmd_rad: FRAC_PI_2, ..Inputs::default() };
            g.step(1.0, &inputs).unwrap_or_else(|e| panic!("{preset:?}: {e}"));
            let h = g.autopilot().heading;
            assert!(h.max_real_eigenvalue_1_s < 0.0, "{preset:?}: {h:?}");
            let (gain, a_max) =
                if climb { (h.turn_gain_climb, h.a_max_climb) } else { (h.turn_gain_dive, h.a_max_dive) };
            // the turn at the limited rate, then the closing
            let allowed_s = FRAC_PI_2 / (gain.abs() * a_max) + 8.0 * h.time_constant_s;
            let (mut overshoot, mut max_roll) = (0.0f64, 0.0f64);
            let depth0 = g.outputs().depth_m;
            while g.time_s() < allowed_s {
                g.step(10.0, &inputs).unwrap_or_else(|e| panic!("{preset:?} climb {climb} at t = {}: {e}", g.time_s()));
                let o = g.outputs();
                overshoot = overshoot.max(o.heading_rad - FRAC_PI_2);
                max_roll = max_roll.max(o.roll_rad.abs());
                assert!(o.speed_m_s > 0.05, "{preset:?} climb {climb} t = {}: stalled", o.time_s);
                assert_eq!(
                    o.depth_m > depth0,
                    !climb,
                    "{preset:?} climb {climb} t = {}: the glide turned over",
                    o.time_s
                );
            }
            let o = g.outputs();
            assert!(
                (o.heading_rad - FRAC_PI_2).abs() < 1f64.to_radians(),
                "{preset:?} climb {climb}: heading {}° after {allowed_s:.0} s",
                o.heading_rad.to_degrees()
            );
            assert!(overshoot < 2f64.to_radians(), "{preset:?} climb {climb}: overshoot {}°", overshoot.to_degrees());
            assert!(max_roll < 60f64.to_radians(), "{preset:?} climb {climb}: roll {}°", max_roll.to_degrees());
            eprintln!(
                "{preset:?} {}: a positive roll setting turns it {} ({gain:+.5} rad/s per unit); loop gain {:+.3}, \
                 limit {a_max:.3}, tau {:.0} s; 90° settled within {allowed_s:.0} s, roll at most {:.1}°, overshoot {:.2}°",
                if climb { "climb" } else { "dive" },
                if gain > 0.0 { "to starboard" } else { "to port" },
                if climb { h.k_climb } else { h.k_dive },
                h.time_constant_s,
                max_roll.to_degrees(),
                overshoot.to_degrees()
            );
        }
    }
}

#[test]
fn a_vehicle_without_roll_travel_refuses_the_heading_hold_naming_why() {
    let mut cfg = Config::for_preset(Preset::PetrelL);
    cfg.autopilot.mode = AutopilotMode::SteadyGlide;
    cfg.vehicle.lateral.roll_travel = Some(0.0);
    let mut g = Glider::new(&cfg).unwrap();
    g.step(10.0, &Inputs::default()).unwrap();
    match g.step(10.0, &Inputs { heading_hold: true, heading_cmd_rad: 1.0, ..Inputs::default() }) {
        Err(e @ SimError::NoHeadingLoop { .. }) => assert!(e.to_string().contains("does not turn"), "{e}"),
        other => panic!("{other:?}"),
    }
    // and it flies on straight without the hold
    g.step(10.0, &Inputs::default()).unwrap();
}

/// The host's heading gains are accepted and checked at initialisation, as its pitch gains are:
/// the designed gains given back fly the same turn bit for bit; half of them is stable and
/// damped, and closes slower (twice the time constant); a gain of the wrong sign (the roll
/// turning the vehicle away from the setpoint) is refused at initialisation, naming the gain, its
/// closed loop's largest real part and the designed gain.
#[test]
fn given_heading_gains_are_checked_and_flown() {
    use glider_plant::config::autopilot::GainSource;
    let preset = Preset::PetrelL;
    let mut designed = steady(preset, false);
    let turn = Inputs { heading_hold: true, heading_cmd_rad: FRAC_PI_2, ..Inputs::default() };
    designed.step(1.0, &turn).unwrap();
    let h = designed.autopilot().heading;
    let base = designed.config().clone();
    let with = |k: (f64, f64)| {
        let mut cfg = base.clone();
        cfg.autopilot.heading_gains = GainSource::Given;
        (cfg.autopilot.heading_k_dive, cfg.autopilot.heading_k_climb) = k;
        Glider::new(&cfg)
    };
    // the designed gains, given: the same flight
    let mut same = with((h.k_dive, h.k_climb)).unwrap();
    same.step(1.0, &turn).unwrap();
    for _ in 0..100 {
        designed.step(10.0, &turn).unwrap();
        same.step(10.0, &turn).unwrap();
        assert_eq!(designed.outputs(), same.outputs());
    }
    // half the gains: stable, damped, the time constant doubled
    let half = with((0.5 * h.k_dive, 0.5 * h.k_climb)).unwrap();
    let hh = half.autopilot().heading;
    assert!(hh.max_real_eigenvalue_1_s < 0.0 && hh.min_damping >= 0.5f64.min(h.min_damping), "{hh:?}");
    assert!(
        (hh.time_constant_s / h.time_constant_s - 2.0).abs() < 1e-9,
        "{} vs {}",
        hh.time_constant_s,
        h.time_constant_s
    );
    // the wrong sign in the dive: refused naming it
    let e = with((-h.k_dive, h.k_climb)).map(|_| ()).unwrap_err().to_string();
    assert!(
        e.contains("autopilot.heading_k_dive") && e.contains("largest real part +") && e.contains("designed gain"),
        "{e}"
    );
    let e = with((h.k_dive, -h.k_climb)).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("autopilot.heading_k_climb"), "{e}");
    let e = with((f64::NAN, h.k_climb)).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("autopilot.heading_k_dive"), "{e}");
    eprintln!("{e}\n{:?}", with((-h.k_dive, h.k_climb)).map(|_| ()).unwrap_err().to_string());
}
