//! Drives a packed Glider.fmu through its C ABI (dlopen of binaries/linux64/Glider.so) over the
//! DefaultExperiment, exactly as fmpy's `simulate_fmu` does for co-simulation, and writes every
//! output at every communication point as CSV with round-trip precision:
//! `drive-fmu target/fmu/Glider.fmu out.csv [stop_time_s [step_s]]`.
//! The reference the fmpy conformance test compares against (tests/python/test_fmpy.py).
use anyhow::{bail, Context, Result};
use fmi2_export::fmi2::host::HostLog;
use fmi2_export::types::*;
use fmi2_export::{BaseType, Causality, Fmi2Slave};
use glider::fmi::GliderSlave;
use std::ffi::CString;
use std::io::Write;

type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type Unary = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type GetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
type GetBool = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut fmi2Boolean) -> fmi2Status;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        bail!("usage: drive-fmu FMU OUT.csv [stop_time_s [step_s]]");
    }
    let model = GliderSlave::model();
    let ex = model.info.default_experiment;
    let stop: f64 = args.get(3).map(|s| s.parse()).transpose().context("stop_time_s")?.unwrap_or(ex.stop_time);
    let step: f64 = args.get(4).map(|s| s.parse()).transpose().context("step_s")?.unwrap_or(ex.step_size);

    let dir = std::env::temp_dir().join(format!("drive-fmu-{}", std::process::id()));
    let f = std::fs::File::open(&args[1]).with_context(|| format!("opening {}", args[1]))?;
    zip::ZipArchive::new(f).context("reading the FMU zip")?.extract(&dir).context("extracting the FMU")?;
    let so = dir.join(format!("binaries/linux64/{}.so", model.info.model_identifier));
    let res = (|| -> Result<()> {
        let lib = unsafe { libloading::Library::new(&so) }.with_context(|| format!("dlopen {}", so.display()))?;
        let sym = |n: &str| n.as_bytes().to_vec();
        unsafe {
            let inst: libloading::Symbol<fmi2InstantiateTYPE> = lib.get(&sym("fmi2Instantiate"))?;
            let setup: libloading::Symbol<Setup> = lib.get(&sym("fmi2SetupExperiment"))?;
            let enter: libloading::Symbol<Unary> = lib.get(&sym("fmi2EnterInitializationMode"))?;
            let exit: libloading::Symbol<Unary> = lib.get(&sym("fmi2ExitInitializationMode"))?;
            let term: libloading::Symbol<Unary> = lib.get(&sym("fmi2Terminate"))?;
            let free: libloading::Symbol<fmi2FreeInstanceTYPE> = lib.get(&sym("fmi2FreeInstance"))?;
            let do_step: libloading::Symbol<DoStep> = lib.get(&sym("fmi2DoStep"))?;
            let get_real: libloading::Symbol<GetReal> = lib.get(&sym("fmi2GetReal"))?;
            let get_int: libloading::Symbol<GetInt> = lib.get(&sym("fmi2GetInteger"))?;
            let get_bool: libloading::Symbol<GetBool> = lib.get(&sym("fmi2GetBoolean"))?;

            let log = HostLog::default();
            let cb = log.callbacks();
            let name = CString::new("drive")?;
            let guid = CString::new(model.guid())?;
            let uri = CString::new(format!("file://{}", dir.join("resources").display()))?;
            let c = inst(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), uri.as_ptr(), &cb, 0, 0);
            let check = |s: fmi2Status, what: &str| -> Result<()> {
                for l in log.take() {
                    eprintln!("[{:?}] {}", l.status, l.message);
                }
                if s > fmi2Warning {
                    bail!("{what} returned {s:?}");
                }
                Ok(())
            };
            if c.is_null() {
                check(fmi2Error, "fmi2Instantiate")?;
            }
            let outs: Vec<_> = model.variables.iter().filter(|v| v.causality == Causality::Output).collect();
            let reals: Vec<u32> =
                outs.iter().filter(|v| v.kind.base_type() == BaseType::Real).map(|v| v.value_reference).collect();
            let ints: Vec<u32> =
                outs.iter().filter(|v| v.kind.base_type() == BaseType::Integer).map(|v| v.value_reference).collect();
            let bools: Vec<u32> =
                outs.iter().filter(|v| v.kind.base_type() == BaseType::Boolean).map(|v| v.value_reference).collect();
            let mut csv = std::io::BufWriter::new(
                std::fs::File::create(&args[2]).with_context(|| format!("creating {}", args[2]))?,
            );
            let mut header = vec!["time".to_string()];
            header.extend(outs.iter().filter(|v| v.kind.base_type() == BaseType::Real).map(|v| v.name.clone()));
            header.extend(outs.iter().filter(|v| v.kind.base_type() == BaseType::Integer).map(|v| v.name.clone()));
            header.extend(outs.iter().filter(|v| v.kind.base_type() == BaseType::Boolean).map(|v| v.name.clone()));
            writeln!(csv, "{}", header.join(","))?;
            let mut rv = vec![0.0; reals.len()];
            let mut iv = vec![0i32; ints.len()];
            let mut bv: Vec<fmi2Boolean> = vec![0; bools.len()];
            let mut record = |t: f64, csv: &mut dyn Write| -> Result<()> {
                check(get_real(c, reals.as_ptr(), reals.len(), rv.as_mut_ptr()), "fmi2GetReal")?;
                check(get_int(c, ints.as_ptr(), ints.len(), iv.as_mut_ptr()), "fmi2GetInteger")?;
                check(get_bool(c, bools.as_ptr(), bools.len(), bv.as_mut_ptr()), "fmi2GetBoolean")?;
                let mut row = vec![format!("{t:?}")];
                row.extend(rv.iter().map(|x| format!("{x:?}")));
                row.extend(iv.iter().map(|x| x.to_string()));
                row.extend(bv.iter().map(|x| if *x != 0 { "1".to_string() } else { "0".to_string() }));
                writeln!(csv, "{}", row.join(","))?;
                Ok(())
            };
            check(setup(c, 0, 0.0, ex.start_time, 1, stop), "fmi2SetupExperiment")?;
            check(enter(c), "fmi2EnterInitializationMode")?;
            check(exit(c), "fmi2ExitInitializationMode")?;
            let mut t = ex.start_time;
            record(t, &mut csv)?;
            // The same time grid as fmpy 0.3's simulateCS: next = start + (n + 1) * interval,
            // clipped to the stop time; h = next - t; stop when t is (close to) the stop time.
            let isclose = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
            let mut n = 0u64;
            loop {
                if t > stop || isclose(t, stop) {
                    break;
                }
                let mut next = ex.start_time + (n + 1) as f64 * step;
                if next > stop && !isclose(next, stop) {
                    next = stop;
                }
                check(do_step(c, t, next - t, 1), "fmi2DoStep")?;
                n += 1;
                t = next;
                record(t, &mut csv)?;
            }
            check(term(c), "fmi2Terminate")?;
            free(c);
            csv.flush()?;
        }
        Ok(())
    })();
    let _ = std::fs::remove_dir_all(&dir);
    res
}
