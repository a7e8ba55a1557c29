//! Cost of one fmi2DoStep of 1 s through the C ABI vs the plain Rust `Glider::step`, side by side
//! in one run: `cargo bench -p glider --bench fmi`. Both sides do the same work per step:
//! `Glider::step` + `Glider::outputs` (the slave refreshes its outputs after every step).
use criterion::{criterion_group, Criterion};
use fmi2_export::fmi2::host::HostLog;
use fmi2_export::types::*;
use fmi2_export::Fmi2Slave;
use glider::fmi::*;
use glider::model::{Config, Glider, Inputs};
use std::ffi::CString;
use std::hint::black_box;

/// Steps before the measured window is restarted (stays inside one dive/climb cycle).
const WINDOW: usize = 3000;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("step_1s");
    g.sample_size(30);

    // Plain Rust.
    let cfg = Config::default();
    let fresh = Glider::new(&cfg).unwrap();
    let inputs = Inputs::default();
    let mut plant = fresh.clone();
    let mut n = 0usize;
    g.bench_function("rust Glider::step", |b| {
        b.iter(|| {
            if n == WINDOW {
                plant = fresh.clone();
                n = 0;
            }
            n += 1;
            black_box(plant.step(black_box(1.0), &inputs).unwrap());
            black_box(plant.outputs().depth_m)
        })
    });

    // The copy the layer takes before each step to roll a failed step back (fmi2Discard).
    let mut slave = GliderSlave::new();
    slave.glider = Some(fresh.clone());
    g.bench_function("GliderSlave clone (rollback copy)", |b| b.iter(|| black_box(black_box(&slave).clone())));

    // Through the exported C functions (same code the cdylib exports).
    let log = HostLog::default();
    let cb = log.callbacks();
    let dir = std::env::temp_dir();
    let name = CString::new("bench").unwrap();
    let guid = CString::new(GliderSlave::model().guid()).unwrap();
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    let depth_vr = GliderSlave::model().by_name("depth").unwrap().value_reference;
    unsafe {
        let inst = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), uri.as_ptr(), &cb, 0, 0);
        assert!(!inst.is_null());
        fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(inst);
        fmi2ExitInitializationMode(inst);
        let mut start: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(inst, &mut start), fmi2OK);
        let mut t = 0.0;
        let mut k = 0usize;
        g.bench_function("C ABI fmi2DoStep", |b| {
            b.iter(|| {
                if k == WINDOW {
                    fmi2SetFMUstate(inst, start);
                    t = 0.0;
                    k = 0;
                }
                k += 1;
                let s = fmi2DoStep(inst, t, 1.0, 1);
                assert!(s == fmi2OK || s == fmi2Warning);
                t += 1.0;
                black_box(s)
            })
        });
        // The cost of reading one output back through the C ABI.
        g.bench_function("C ABI fmi2GetReal(1 value)", |b| {
            b.iter(|| {
                let mut d = 0.0;
                fmi2GetReal(inst, &depth_vr, 1, &mut d);
                black_box(d)
            })
        });
        // Every Real output at once (as a master logging all outputs reads them each step).
        let outputs: Vec<u32> = GliderSlave::model()
            .variables
            .iter()
            .filter(|v| {
                v.causality == fmi2_export::Causality::Output && v.kind.base_type() == fmi2_export::BaseType::Real
            })
            .map(|v| v.value_reference)
            .collect();
        let mut values = vec![0.0; outputs.len()];
        g.bench_function(format!("C ABI fmi2GetReal({} outputs)", outputs.len()), |b| {
            b.iter(|| {
                fmi2GetReal(inst, outputs.as_ptr(), outputs.len(), values.as_mut_ptr());
                black_box(values[0])
            })
        });
        fmi2FreeFMUstate(inst, &mut start);
        fmi2FreeInstance(inst);
    }
    g.finish();
}

/// Interleaved side-by-side blocks (robust to load on a shared machine): the minimum over many
/// alternating blocks of 1000 steps of each, and the ratio.
fn interleaved() {
    const BLOCK: usize = 1000;
    let cfg = Config::default();
    let fresh = Glider::new(&cfg).unwrap();
    let inputs = Inputs::default();
    let log = HostLog::default();
    let cb = log.callbacks();
    let name = CString::new("bench2").unwrap();
    let guid = CString::new(GliderSlave::model().guid()).unwrap();
    let uri = CString::new(format!("file://{}", std::env::temp_dir().display())).unwrap();
    let (mut best_rust, mut best_c) = (f64::INFINITY, f64::INFINITY);
    unsafe {
        let inst = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), uri.as_ptr(), &cb, 0, 0);
        fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(inst);
        fmi2ExitInitializationMode(inst);
        let mut start: fmi2FMUstate = std::ptr::null_mut();
        fmi2GetFMUstate(inst, &mut start);
        for _ in 0..60 {
            let mut plant = fresh.clone();
            let t0 = std::time::Instant::now();
            for _ in 0..BLOCK {
                black_box(plant.step(1.0, &inputs).unwrap());
                black_box(plant.outputs());
            }
            best_rust = best_rust.min(t0.elapsed().as_secs_f64() / BLOCK as f64);
            fmi2SetFMUstate(inst, start);
            let t0 = std::time::Instant::now();
            for k in 0..BLOCK {
                black_box(fmi2DoStep(inst, k as f64, 1.0, 1));
            }
            best_c = best_c.min(t0.elapsed().as_secs_f64() / BLOCK as f64);
        }
        fmi2FreeFMUstate(inst, &mut start);
        fmi2FreeInstance(inst);
    }
    println!(
        "interleaved (min of 60 blocks of {BLOCK} steps of 1 s): Glider::step+outputs {:.3} us, fmi2DoStep {:.3} us, overhead {:.0} ns per call, ratio {:.3}",
        best_rust * 1e6,
        best_c * 1e6,
        (best_c - best_rust) * 1e9,
        best_c / best_rust
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    if !std::env::args().any(|a| a == "--test" || a == "--list") {
        interleaved();
    }
    Criterion::default().configure_from_args().final_summary();
}
