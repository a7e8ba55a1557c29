//! Plant speed: one derivative evaluation, one RK4 step, one flight-envelope check, one full
//! Petrel-L 1000 m CGSM cycle at the default accuracy (`cargo bench -p glider --bench plant`),
//! initialisation (trims, the pitch-loop design and its flight tests) included and benched
//! alone. Then the same cycle's stepping alone, side by side: RK4 at its 0.5 s substep (about
//! 29 000 substeps, the envelope checked after each) and the default error-controlled integrator
//! at communication steps of 10 s and 100 s (its steps are as long as the tolerance allows, up
//! to the communication step).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use glider::model::{Config, Glider, Inputs, SolverKind};
use glider::physics::dynamics::{Commands, ShifterCommand};
use glider::solver::rk4_step;

fn dive_glider() -> Glider {
    let mut cfg = Config::default();
    cfg.init.start_depth_m = 500.0; // on the dive trim at 500 m
    Glider::new(&cfg).unwrap()
}

fn commands(g: &Glider) -> Commands {
    let ap = g.autopilot();
    Commands {
        shifter: ShifterCommand::Pid {
            setpoint_rad: ap.dive_pitch_rad,
            feedforward_m: ap.ff_dive_m,
            kp_m_rad: ap.kp_m_rad,
            ki_m_rad_s: ap.ki_m_rad_s,
            kd_m_s_rad: ap.kd_m_s_rad,
        },
        engine_target: ap.dive_target,
        hold: false,
        hotel_power_w: 0.75,
        communication_power_w: 0.0,
        book_pump: 1.0,
        book_valve: 1.0,
        current_add_m_s: [0.0; 3],
        roll_cmd: 0.0,
        rudder_cmd_rad: 0.0,
        heading: None,
        current_estimate_m_s: [0.0; 2],
    }
}

fn bench(c: &mut Criterion) {
    let g = dive_glider();
    let cmd = commands(&g);
    let s = *g.state();
    let p = g.plant();
    c.bench_function("derivative", |b| b.iter(|| p.derivative(black_box(&s), black_box(&cmd))));
    c.bench_function("rk4_step", |b| b.iter(|| rk4_step(p, black_box(&s), black_box(&cmd), 0.5)));
    let envelope = *g.envelope();
    c.bench_function("envelope_check", |b| b.iter(|| envelope.check(black_box(&s))));
    let mut cfg = Config::default();
    cfg.autopilot.max_cycles = 1;
    // initialisation alone: trims, the pitch-loop design and its flight tests
    c.bench_function("petrel_initialisation", |b| b.iter(|| Glider::new(black_box(&cfg)).unwrap()));
    let mut group = c.benchmark_group("cycle");
    group.sample_size(20);
    group.bench_function("petrel_cgsm_1000m_cycle", |b| {
        b.iter(|| {
            let mut g = Glider::new(&cfg).unwrap();
            loop {
                if g.step(10.0, &Inputs::default()).unwrap().finished {
                    break;
                }
            }
            black_box(g.outputs().cycle_range_m)
        })
    });
    // the same cycle from an initialised glider: the stepping alone, with each integrator and
    // at two communication steps (the error-controlled one's steps end at each)
    let mut rk4 = cfg.clone();
    rk4.solver.kind = SolverKind::Rk4;
    for (name, c, dt_s) in [("rk4", &rk4, 10.0), ("rosenbrock", &cfg, 10.0), ("rosenbrock", &cfg, 100.0)] {
        let initialised = Glider::new(c).unwrap();
        group.bench_function(format!("petrel_cgsm_1000m_cycle_stepping_{name}_dt{dt_s}"), |b| {
            b.iter(|| {
                let mut g = initialised.clone();
                loop {
                    if g.step(dt_s, &Inputs::default()).unwrap().finished {
                        break;
                    }
                }
                black_box(g.outputs().cycle_range_m)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
