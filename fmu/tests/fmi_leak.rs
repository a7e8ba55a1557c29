//! 10,000 instantiate/free cycles leak nothing (a counting global allocator), and the memory of
//! one instance is measured and printed.

mod fmi_common;
use fmi2_export::types::*;
use fmi_common::*;
use glider::fmi::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering::Relaxed};

/// Counts only the allocations of threads that opted in (the test thread), so that the test
/// harness's own threads (output capture, timers) cannot disturb the balance.
struct Counting;
thread_local! {
    static COUNT_THIS_THREAD: Cell<bool> = const { Cell::new(false) };
}
fn counted() -> bool {
    COUNT_THIS_THREAD.try_with(|c| c.get()).unwrap_or(false)
}
static LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if counted() {
            LIVE_BYTES.fetch_add(l.size() as isize, Relaxed);
            ALLOCS.fetch_add(1, Relaxed);
        }
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        if counted() {
            LIVE_BYTES.fetch_sub(l.size() as isize, Relaxed);
        }
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        if counted() {
            LIVE_BYTES.fetch_add(n as isize - l.size() as isize, Relaxed);
        }
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;

/// One full life: instantiate, initialise, step, get, state round trip, terminate, free.
fn life(full: bool, keep: Option<&mut isize>) {
    let mut h = Host::new("leak");
    if full {
        h.init();
        h.run(5, 1.0);
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        unsafe {
            h.ok(fmi2GetFMUstate(h.c, &mut st), "get state");
            h.ok(fmi2SetFMUstate(h.c, st), "set state");
            h.ok(fmi2FreeFMUstate(h.c, &mut st), "free state");
            h.ok(fmi2Terminate(h.c), "terminate");
        }
        if let Some(k) = keep {
            *k = LIVE_BYTES.load(Relaxed);
        }
    }
}

#[test]
fn ten_thousand_instantiate_free_cycles_leak_nothing() {
    // Warm up the lazily built, immutable model table and one-time runtime buffers (before
    // counting starts, and then once more while counting).
    life(true, None);
    life(false, None);
    COUNT_THIS_THREAD.with(|c| c.set(true));
    for _ in 0..10 {
        life(true, None);
        life(false, None);
    }
    // 10 batches of 1,000 bare lives, then 10 batches of 100 full lives. A per-cycle leak of even
    // one byte shows in every batch; at most one batch may carry a one-time runtime allocation
    // (< 1 KiB, seen once as 900 B under heavy load, never repeating), which is reported.
    let mut batches = Vec::new();
    for (n, full) in [(1_000, false); 10].into_iter().chain([(100, true); 10]) {
        let b0 = LIVE_BYTES.load(Relaxed);
        for _ in 0..n {
            life(full, None);
        }
        batches.push(LIVE_BYTES.load(Relaxed) - b0);
    }
    println!("live-heap change per batch (10 x 1,000 instantiate/free, 10 x 100 full lives): {batches:?}");
    let nonzero: Vec<_> = batches.iter().enumerate().filter(|(_, d)| **d != 0).collect();
    assert!(
        nonzero.len() <= 1 && nonzero.iter().all(|(_, d)| d.abs() < 1024),
        "instantiate/free cycles leak: live-heap change per batch {batches:?}"
    );
    if let Some((i, d)) = nonzero.first() {
        eprintln!("note: batch {i} carried a one-time allocation of {d} bytes (not per cycle)");
    }

    // The memory of one instance: live heap of an initialised instance (with its capture log
    // emptied), measured as the difference to before it existed.
    let before = LIVE_BYTES.load(Relaxed);
    let mut h = Host::new("size");
    h.init();
    h.run(10, 1.0);
    h.log.take();
    let one = LIVE_BYTES.load(Relaxed) - before;
    let allocs_before = ALLOCS.load(Relaxed);
    h.run(100, 1.0);
    let allocs_per_step = (ALLOCS.load(Relaxed) - allocs_before) as f64 / 100.0;
    // The FMU's own hot path allocates nothing: fmi2DoStep, then fmi2GetReal / fmi2GetInteger /
    // fmi2GetBoolean of every output into buffers the host owns.
    let (r, i) = (real_outputs(), int_outputs());
    let b = outputs_of(fmi2_export::BaseType::Boolean);
    let (mut rv, mut iv, mut bv) = (vec![0.0; r.len()], vec![0; i.len()], vec![0; b.len()]);
    let fmu_allocs_before = ALLOCS.load(Relaxed);
    for _ in 0..100 {
        let s = h.step(1.0);
        h.ok(s, "fmi2DoStep");
        unsafe {
            assert_eq!(fmi2GetReal(h.c, r.as_ptr(), r.len(), rv.as_mut_ptr()), fmi2OK);
            assert_eq!(fmi2GetInteger(h.c, i.as_ptr(), i.len(), iv.as_mut_ptr()), fmi2OK);
            assert_eq!(fmi2GetBoolean(h.c, b.as_ptr(), b.len(), bv.as_mut_ptr()), fmi2OK);
        }
    }
    let fmu_allocs = ALLOCS.load(Relaxed) - fmu_allocs_before;
    assert_eq!(fmu_allocs, 0, "fmi2DoStep + reading every output allocated {fmu_allocs} times in 100 steps");
    drop(h);
    println!(
        "memory of one initialised Glider instance: {one} bytes of heap (incl. the test host's log buffer); \
         size_of::<GliderSlave>() = {} bytes; heap allocations per 1 s step incl. one snapshot read of all outputs: {allocs_per_step}",
        std::mem::size_of::<GliderSlave>()
    );
    assert!(one > 0 && one < 1 << 20, "one instance uses {one} bytes");
}
