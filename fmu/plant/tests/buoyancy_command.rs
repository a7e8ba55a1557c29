//! The engine-independent buoyancy command (`autopilot.buoyancy_command` = 1,
//! `control.net_buoyancy`, kg of net buoyancy at the surface, positive buoyant): on every engine
//! kind the same command gives the same net buoyancy, read back from the plant's own
//! `buoyancy.net` (N, `-m0 g`), while the engine's own offset (`engine.offset`, in its unit and
//! sense) takes the engine's sign; 0 is neutral; `engine.kind_used` names the engine flown.

use glider_plant::config::autopilot::BuoyancyCommand;
use glider_plant::config::engine::EngineKind;
use glider_plant::model::{AutopilotMode, Config, Glider, Inputs};
use glider_plant::vehicles::Preset;

/// Held at the surface in external mode with the command `kg`, long enough for the engine to
/// settle: the net buoyancy (N) and the engine offset (engine unit).
fn settle(preset: Preset, kind: EngineKind, kg: f64) -> (f64, f64, i32, f64) {
    let mut cfg = Config::for_preset(preset);
    cfg.engine.kind = kind;
    cfg.autopilot.mode = AutopilotMode::External;
    cfg.autopilot.buoyancy_command = BuoyancyCommand::NetBuoyancyKg;
    let mut g = Glider::new(&cfg).unwrap_or_else(|e| panic!("{preset:?} {kind:?}: {e}"));
    let inputs = Inputs { surface_hold: true, net_buoyancy_kg: kg, ..Inputs::default() };
    for _ in 0..200 {
        g.step(10.0, &inputs).unwrap_or_else(|e| panic!("{preset:?} {kind:?}: {e}"));
    }
    let o = g.outputs();
    (o.net_buoyancy_n, o.engine_offset, o.engine_kind_used, g.plant().g_m_s2)
}

#[test]
fn a_net_buoyancy_command_means_the_same_on_every_engine() {
    let mut senses = vec![];
    for (preset, kind, code) in [
        (Preset::PetrelL, EngineKind::OilBladder, 1),
        (Preset::Kmou, EngineKind::Piston, 2),
        (Preset::SjtuLab, EngineKind::WaterPump, 3),
    ] {
        for kg in [0.15, -0.15, 0.0] {
            let (n, offset, used, g) = settle(preset, kind, kg);
            assert_eq!(used, code, "{preset:?}: engine.kind_used");
            // the plant's net buoyancy at the surface is the command, within the engine's settling
            assert!((n - kg * g).abs() <= 1e-3 * 0.15 * g, "{preset:?} {kind:?} {kg} kg: buoyancy.net = {n} N");
            if kg == 0.0 {
                assert!(offset.abs() < 1e-9, "{preset:?}: 0 kg is neutral, offset {offset}");
            } else {
                senses.push((kind, kg.signum(), offset.signum()));
            }
            eprintln!("{preset:?} {kind:?}: {kg:+} kg -> buoyancy.net {n:+.4} N, engine.offset {offset:+.6e}");
        }
    }
    // the engine's own unit keeps its sense: + buoyant is + oil out, but - piston and - water
    let sense = |k: EngineKind| senses.iter().find(|s| s.0 == k && s.1 > 0.0).unwrap().2;
    assert_eq!(
        (sense(EngineKind::OilBladder), sense(EngineKind::Piston), sense(EngineKind::WaterPump)),
        (1.0, -1.0, -1.0)
    );
}
