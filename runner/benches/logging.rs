//! What logging a step costs (bench binary): `cargo bench -p fmu-runner --bench logging [-- --steps N --repeat N]`
//!
//! The samples of a real glider case (the first case of scenarios/smoke-bench.yaml, every output
//! at every 1 s step, read through the FMU once beforehand) are written to an MCAP file by the
//! runner's own `CaseWriter` under each codec, message encoding and framing. Printed per setting:
//! the writing cost per message (best of `--repeat`, including `finish` and the write to the page cache, no fsync, as the runner), the
//! bytes per message in the finished file, and the ratios to the default setting. The file is
//! then read back through the mcap library with its CRCs checked, so a setting that does not
//! write a valid file fails the bench. `--keep DIR` keeps one file of each setting in DIR (named
//! after the setting) for other readers to check (scripts/test.d/42-foxglove.sh).
use std::path::PathBuf;
use std::time::Instant;

use fmu_runner::fmu::{Instance, VarType};
use fmu_runner::scenario::{Compression, Format, Plan};
use fmu_runner::sim::mcap_out::{CaseWriter, Framing};
use fmu_runner::sim::record::Sample;

/// The samples of the first case at every step (outputs in the plan's recorded order, by type).
fn glider_samples(plan: &Plan, steps: u64) -> Vec<(f64, Sample)> {
    let lib = plan.model.load().unwrap();
    let case = &plan.cases[0];
    let mut inst = Instance::new(lib.libraries[0].clone(), "samples", false).unwrap();
    inst.setup_experiment(None, plan.start_time, None).unwrap();
    fmu_runner::sim::case::set_values(&mut inst, plan, &case.assignments).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let by = |t: &[VarType]| -> Vec<u32> {
        plan.recorded.iter().filter(|r| t.contains(&r.var_type)).map(|r| r.value_reference).collect()
    };
    let (rv, iv, bv) = (by(&[VarType::Real]), by(&[VarType::Integer, VarType::Enumeration]), by(&[VarType::Boolean]));
    let mut out = Vec::with_capacity(steps as usize + 1);
    let mut read = |inst: &mut Instance, t: f64| {
        let mut s = Sample {
            reals: vec![0.0; rv.len()],
            ints: vec![0; iv.len()],
            bools: vec![false; bv.len()],
            strings: vec![],
        };
        inst.get_real(&rv, &mut s.reals).unwrap();
        inst.get_integer(&iv, &mut s.ints).unwrap();
        inst.get_boolean(&bv, &mut s.bools).unwrap();
        out.push((t, s));
    };
    read(&mut inst, plan.start_time);
    for k in 0..steps {
        let t = plan.start_time + k as f64 * plan.step;
        inst.do_step(t, plan.step).unwrap();
        read(&mut inst, t + plan.step);
    }
    inst.terminate().unwrap();
    out
}

/// Writes every sample into `path` with the runner's writer: (seconds, file bytes).
fn write(
    path: &std::path::Path,
    plan: &Plan,
    samples: &[(f64, Sample)],
    format: Format,
    compression: Compression,
    framing: Framing,
) -> (f64, u64) {
    let t0 = Instant::now();
    let file = std::fs::File::create(path).unwrap();
    let mut w = CaseWriter::with_framing(file, format, compression, framing, &plan.recorded, "Glider").unwrap();
    for (t, s) in samples {
        w.write_sample(*t, s).unwrap();
    }
    drop(w.finish().unwrap()); // no fsync, as the runner
    let dt = t0.elapsed().as_secs_f64();
    (dt, std::fs::metadata(path).unwrap().len())
}

/// Reads `path` back with every CRC checked; the count of messages.
fn read_back(path: &std::path::Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary section");
    let n = mcap::MessageStream::new(&bytes).unwrap().inspect(|m| assert!(m.is_ok(), "{m:?}")).count();
    assert_eq!(summary.stats.map(|s| s.message_count as usize), Some(n));
    n
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if !args.iter().any(|a| a == "--bench") {
        println!("logging benchmark: run it with `cargo bench -p fmu-runner --bench logging`");
        return;
    }
    let opt = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let steps: u64 = opt("--steps").map(|s| s.parse().unwrap()).unwrap_or(20_000);
    let repeat: usize = opt("--repeat").map(|s| s.parse().unwrap()).unwrap_or(5);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let plan = Plan::from_yaml_file(&root.join("scenarios/smoke-bench.yaml")).unwrap_or_else(|e| panic!("{e}"));
    let all = glider_samples(&plan, steps);
    let dir = tempfile::tempdir().unwrap();
    let keep_dir = opt("--keep").map(PathBuf::from);
    if let Some(k) = &keep_dir {
        std::fs::create_dir_all(k).unwrap();
    }
    table(&plan, &all, repeat, dir.path(), "all outputs", keep_dir.as_deref());
    // The same steps with two outputs: what a message costs whatever it holds.
    let mut two = Plan::from_yaml_file(&root.join("scenarios/smoke-bench.yaml")).unwrap();
    let keep: Vec<usize> =
        two.recorded.iter().enumerate().filter(|(_, r)| r.var_type == VarType::Real).map(|(k, _)| k).take(2).collect();
    two.recorded = keep.iter().map(|&k| two.recorded[k].clone()).collect();
    let small: Vec<(f64, Sample)> = all
        .iter()
        .map(|(t, s)| (*t, Sample { reals: s.reals[..2].to_vec(), ints: vec![], bools: vec![], strings: vec![] }))
        .collect();
    table(&two, &small, repeat, dir.path(), "two outputs", keep_dir.as_deref());
}

/// Writes `samples` under every setting, interleaved, and prints the table.
fn table(
    plan: &Plan,
    samples: &[(f64, Sample)],
    repeat: usize,
    dir: &std::path::Path,
    what: &str,
    keep: Option<&std::path::Path>,
) {
    println!(
        "\n{} samples of {} outputs ({what}: the first glider case of scenarios/smoke-bench.yaml, 1 s steps); best of {repeat}",
        samples.len(),
        plan.recorded.len()
    );
    let kib = |k: u64| k * 1024;
    let d = Framing::default();
    let mut settings: Vec<(String, Format, Compression, Framing)> = Vec::new();
    for (name, c) in [("zstd", Compression::Zstd), ("lz4", Compression::Lz4), ("none", Compression::None)] {
        settings.push((format!("ros2msg {name}"), Format::Ros2msg, c, d));
        settings.push((
            format!("ros2msg {name}, no chunk CRCs"),
            Format::Ros2msg,
            c,
            Framing { chunk_crcs: false, ..d },
        ));
        settings.push((
            format!("ros2msg {name}, no message indexes"),
            Format::Ros2msg,
            c,
            Framing { message_indexes: false, ..d },
        ));
        settings.push((
            format!("ros2msg {name}, neither"),
            Format::Ros2msg,
            c,
            Framing { chunk_crcs: false, message_indexes: false, ..d },
        ));
        settings.push((
            format!("ros2msg {name}, 64 KiB chunks"),
            Format::Ros2msg,
            c,
            Framing { chunk_size: kib(64), ..d },
        ));
        settings.push((
            format!("ros2msg {name}, 4 MiB chunks"),
            Format::Ros2msg,
            c,
            Framing { chunk_size: kib(4096), ..d },
        ));
    }
    settings.push(("json zstd".into(), Format::Json, Compression::Zstd, d));
    settings.push(("json none".into(), Format::Json, Compression::None, d));
    let mut best = vec![(f64::INFINITY, 0u64); settings.len()];
    // Interleaved: every setting once per round, so a slow moment of the machine hits them all.
    for round in 0..repeat {
        for (k, (_, format, compression, framing)) in settings.iter().enumerate() {
            let path = dir.join(format!("{k}-{round}.mcap"));
            let (dt, bytes) = write(&path, plan, samples, *format, *compression, *framing);
            if round == 0 {
                assert_eq!(read_back(&path), samples.len(), "{}", settings[k].0);
                if let Some(keep) = keep {
                    let name: String = format!("{what} {}", settings[k].0)
                        .chars()
                        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
                        .collect::<String>()
                        .replace("--", "-");
                    std::fs::copy(&path, keep.join(format!("{name}.mcap"))).unwrap();
                }
            }
            std::fs::remove_file(&path).unwrap();
            best[k] = (best[k].0.min(dt), bytes);
        }
    }
    let n = samples.len() as f64;
    let (t_default, b_default) = (best[0].0, best[0].1 as f64);
    println!("| setting | ns per message | bytes per message | time / default | size / default |");
    println!("|---|---|---|---|---|");
    for ((label, ..), (t, b)) in settings.iter().zip(&best) {
        println!(
            "| {label} | {:.0} | {:.1} | {:.2} | {:.2} |",
            t / n * 1e9,
            *b as f64 / n,
            t / t_default,
            *b as f64 / b_default
        );
    }
}
