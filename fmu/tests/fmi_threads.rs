//! No global mutable state: 8 instances stepped on 8 threads give bit-identical results to the
//! same 8 cases run one after another.

mod fmi_common;
use fmi2_export::types::*;
use fmi_common::*;

const STEPS: usize = 2000;

fn case(k: usize) -> Vec<Vec<u64>> {
    let mut h = Host::new(&format!("case{k}"));
    // Eight different runs: sensor power, dive depth and pitch vary per case.
    assert_eq!(h.set_real("energy.sensor_power", 0.2 + 0.4 * k as f64), fmi2OK);
    assert_eq!(h.set_real("autopilot.dive_depth", 200.0 + 100.0 * k as f64), fmi2OK);
    assert_eq!(h.set_real("autopilot.dive_pitch", -(0.30 + 0.02 * k as f64)), fmi2OK);
    h.init();
    h.run(STEPS, 1.0)
}

#[test]
fn eight_threads_equal_eight_sequential_runs_bit_for_bit() {
    let sequential: Vec<_> = (0..8).map(case).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || case(k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..8 {
        assert_eq!(sequential[k].len(), STEPS);
        assert!(sequential[k] == parallel[k], "case {k} differs between threaded and sequential runs");
    }
    // The cases really differ (the comparison is not vacuous).
    for k in 1..8 {
        assert!(sequential[k] != sequential[0], "case {k} equals case 0");
    }
}
