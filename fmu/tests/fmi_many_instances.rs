//! A thousand glider instances alive at once in one process, each initialised and stepped
//! through the C ABI, with what each costs in memory; every instance flies the same first minute
//! bit for bit (no instance sees another's state), and the memory of freed instances is used
//! again (a second thousand, after the first is freed, does not grow the process).
mod fmi_common;
use fmi_common::*;

/// Resident set size of this process, bytes (Linux /proc/self/statm, in pages of 4 KiB).
fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    statm.split_whitespace().nth(1).unwrap().parse::<u64>().unwrap() * 4096
}

#[test]
fn a_thousand_instances_alive_at_once() {
    const N: usize = 1000;
    // One instance first, so the shared variable table and the allocator's first arenas are
    // not counted per instance.
    let mut first = Host::new("first");
    first.init();
    let reference = first.run(60, 1.0);
    let before = rss_bytes();
    let mut hosts: Vec<Host> = (0..N).map(|k| Host::new(&format!("g{k}"))).collect();
    for h in &mut hosts {
        h.init();
    }
    for h in &mut hosts {
        assert!(h.run(60, 1.0) == reference, "instance {:?} flew differently", h.c);
    }
    let alive = rss_bytes();
    let per_instance_kib = (alive.saturating_sub(before)) as f64 / N as f64 / 1024.0;
    eprintln!(
        "{N} glider instances alive: {:.1} MiB in all, {per_instance_kib:.1} KiB each",
        (alive - before) as f64 / 1048576.0
    );
    // A glider instance holds its plant, its autopilot and its pitch-loop design: tens of kB.
    assert!(per_instance_kib < 256.0, "{per_instance_kib:.1} KiB per instance");
    drop(hosts);
    let mut again: Vec<Host> = (0..N).map(|k| Host::new(&format!("h{k}"))).collect();
    for h in &mut again {
        h.init();
        h.run(5, 1.0);
    }
    let second = rss_bytes();
    eprintln!(
        "a second thousand after freeing the first: {:.1} MiB more",
        second.saturating_sub(alive) as f64 / 1048576.0
    );
    assert!(second.saturating_sub(alive) < (alive - before) / 10, "freed instances' memory is not reused");
}
