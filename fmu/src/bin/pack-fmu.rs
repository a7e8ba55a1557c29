//! Builds `Glider.fmu`: `cargo run --release -p glider --bin pack-fmu [-- OUT.fmu]`
//! (default `target/fmu/Glider.fmu`). Packs the root modelDescription.xml (refusing to pack if it
//! drifted from the variable table), the release cdylib as binaries/linux64/Glider.so, the
//! generated documentation and resources/. Writes to a temporary name and renames when complete.
//! The packed binary carries no debug info; it is kept beside the FMU (`Glider.so.debug`).
use anyhow::{bail, Context, Result};
use fmi2_export::Fmi2Slave;
use glider::fmi::GliderSlave;
use std::io::Write;
use std::path::PathBuf;

fn main() -> Result<()> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = std::env::args().nth(1).map(PathBuf::from).unwrap_or_else(|| root.join("target/fmu/Glider.fmu"));
    let model = GliderSlave::model();

    let xml_path = root.join("modelDescription.xml");
    let committed = std::fs::read_to_string(&xml_path).with_context(|| format!("reading {}", xml_path.display()))?;
    if committed != model.xml() {
        bail!(
            "{} differs from the variable table; regenerate it with\n  cargo run -p glider --bin gen-model-description > modelDescription.xml",
            xml_path.display()
        );
    }
    let so = find_cdylib()?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let so = stripped(&so, &out)?;
    check_binary(&so, model.guid())?;
    let so_bytes = std::fs::read(&so).with_context(|| format!("reading {}", so.display()))?;

    let tmp = out.with_extension("fmu.partial");
    // Whatever fails after the temporary file exists removes it: no half-written FMU is left.
    let packed = (|| -> Result<()> {
        let f = std::fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        let mut z = zip::ZipWriter::new(f);
        let opt = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let id = model.info.model_identifier;
        let files: Vec<(String, Vec<u8>)> = vec![
            ("modelDescription.xml".into(), committed.into_bytes()),
            (format!("binaries/linux64/{id}.so"), so_bytes),
            ("documentation/index.html".into(), glider::fmi::documentation_html().into_bytes()),
            ("resources/README.txt".into(), format!("{id}.fmu resources directory (GUID {}). The model needs no resource files; fmi2Instantiate checks that this directory exists.\n", model.guid()).into_bytes()),
        ];
        for (name, data) in files {
            z.start_file(name.as_str(), opt).with_context(|| format!("adding {name}"))?;
            z.write_all(&data).with_context(|| format!("writing {name}"))?;
        }
        z.finish().context("finishing the zip")?;
        std::fs::rename(&tmp, &out).with_context(|| format!("renaming {} to {}", tmp.display(), out.display()))
    })();
    if packed.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    packed?;
    println!(
        "wrote {} (GUID {}, {} variables, binary {})",
        out.display(),
        model.guid(),
        model.variables.len(),
        so.display()
    );
    Ok(())
}

/// The binary to pack: the cdylib without its debug info (`objcopy --strip-debug`), written beside
/// the FMU as `<fmu>.so`; the debug info is kept beside it as `<fmu>.so.debug` for those who
/// want it. Without `objcopy` the cdylib is packed as it is, with a warning.
fn stripped(so: &std::path::Path, out: &std::path::Path) -> Result<PathBuf> {
    let bin = out.with_extension("so");
    let dbg = out.with_extension("so.debug");
    let objcopy = |args: &[&std::ffi::OsStr]| std::process::Command::new("objcopy").args(args).status();
    let keep = objcopy(&[std::ffi::OsStr::new("--only-keep-debug"), so.as_os_str(), dbg.as_os_str()]);
    let strip = objcopy(&[std::ffi::OsStr::new("--strip-debug"), so.as_os_str(), bin.as_os_str()]);
    match (keep, strip) {
        (Ok(k), Ok(s)) if k.success() && s.success() => Ok(bin),
        _ => {
            eprintln!("warning: objcopy could not strip {}; packing it with its debug info", so.display());
            let _ = std::fs::remove_file(&bin);
            let _ = std::fs::remove_file(&dbg);
            Ok(so.to_path_buf())
        }
    }
}

/// The cdylib of the same profile as this binary, (re)built now: `cargo run --bin pack-fmu`
/// compiles the library but does not refresh `target/<profile>/libglider.so`, so building the
/// lib target explicitly is what keeps a stale binary out of the FMU.
fn find_cdylib() -> Result<PathBuf> {
    if let Ok(p) = std::env::var("GLIDER_CDYLIB") {
        return Ok(PathBuf::from(p));
    }
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("binary has no directory")?.to_path_buf();
    let mut cmd = std::process::Command::new(std::env::var("CARGO").unwrap_or("cargo".into()));
    cmd.args(["build", "-p", "glider", "--lib"]);
    if !cfg!(debug_assertions) {
        cmd.arg("--release");
    }
    if let Some(target) = dir.parent() {
        cmd.env("CARGO_TARGET_DIR", target);
    }
    let st = cmd.status().context("running cargo build for the cdylib")?;
    if !st.success() {
        bail!("cargo build -p glider --lib failed");
    }
    let cand = dir.join("libglider.so");
    if !cand.exists() {
        bail!("cdylib {} not found after cargo build", cand.display());
    }
    if cfg!(debug_assertions) {
        eprintln!("warning: packing the debug cdylib {}; use --release for the real FMU", cand.display());
    }
    Ok(cand)
}

/// Loads the binary and instantiates it with the description's GUID: a stale or foreign binary
/// is refused here instead of in the importer.
fn check_binary(so: &std::path::Path, guid: &str) -> Result<()> {
    use fmi2_export::types::*;
    let res = std::env::temp_dir().join(format!("pack-fmu-check-{}", std::process::id()));
    std::fs::create_dir_all(&res)?;
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = std::ffi::CString::new("pack-check")?;
    let g = std::ffi::CString::new(guid)?;
    let uri = std::ffi::CString::new(format!("file://{}", res.display()))?;
    // SAFETY: the library is this crate's own cdylib; the symbols have the FMI 2.0 signatures.
    let ok = (|| unsafe {
        let lib = libloading::Library::new(so).with_context(|| format!("dlopen {}", so.display()))?;
        let inst: libloading::Symbol<fmi2InstantiateTYPE> = lib.get(b"fmi2Instantiate")?;
        let free: libloading::Symbol<fmi2FreeInstanceTYPE> = lib.get(b"fmi2FreeInstance")?;
        let c = inst(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), &cb, 0, 0);
        let ok = !c.is_null();
        free(c);
        anyhow::Ok(ok)
    })();
    // Removed on every path, a failed dlopen included.
    let _ = std::fs::remove_dir_all(&res);
    if !ok? {
        bail!("{} does not accept GUID {guid}: the binary is stale or not built from this table", so.display());
    }
    Ok(())
}
