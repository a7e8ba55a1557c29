//! The packed FMUs the cross-crate tests open (`target/fmu/{Glider,Ocean,Autopilot}.fmu`), checked
//! to be built from the current source: an FMU older than any file it is built from is refused,
//! naming that file and how to repack, instead of testing yesterday's model. The inputs of an FMU
//! are its crate and every crate it depends on through `path` dependencies (followed from the
//! Cargo.toml files, so a new dependency is covered without a list here): their `src/`,
//! `Cargo.toml` and `build.rs`; the workspace's Cargo.toml and Cargo.lock; the committed model
//! description; and the packer, fmu/src/bin/pack-fmu.rs. Checking costs a few hundred file
//! times; packing here instead would cost a release link of each cdylib in every test binary.
//!
//! `GLIDER_FMU` (the glider only) names an FMU to test instead, as it is: it is not checked.
#![allow(dead_code)]
use std::path::{Path, PathBuf};
use std::time::SystemTime;

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The crate an FMU is built from and its committed model description, relative to the root.
fn source_of(fmu_file: &str) -> (&'static str, &'static str) {
    match fmu_file {
        "Glider.fmu" => ("fmu", "modelDescription.xml"),
        "Ocean.fmu" => ("fmu/ocean", "fmu/ocean/modelDescription.xml"),
        "Autopilot.fmu" => ("fmu/autopilot", "fmu/autopilot/modelDescription.xml"),
        other => panic!("no packed FMU {other}; allowed: Glider.fmu, Ocean.fmu, Autopilot.fmu"),
    }
}

/// The `path` dependencies (normal and build, of any target) of the crate at `dir`, as folders.
fn path_dependencies(dir: &Path) -> Vec<PathBuf> {
    let manifest = dir.join("Cargo.toml");
    let text = std::fs::read_to_string(&manifest).unwrap_or_else(|e| panic!("{}: {e}", manifest.display()));
    let mut in_deps = false;
    let mut out = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line.ends_with("dependencies]") && !line.ends_with("dev-dependencies]");
            continue;
        }
        if !in_deps {
            continue;
        }
        if let Some(rest) = line.split("path = \"").nth(1) {
            let rel = rest.split('"').next().unwrap();
            out.push(dir.join(rel));
        }
    }
    out
}

/// Every file under `dir`, recursively.
fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            walk(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// The files the FMU `fmu_file` is built from, under `root` (see the module docs).
pub fn inputs(root: &Path, fmu_file: &str) -> Vec<PathBuf> {
    let (krate, description) = source_of(fmu_file);
    let mut crates: Vec<PathBuf> = vec![root.join(krate)];
    let mut i = 0;
    while i < crates.len() {
        for d in path_dependencies(&crates[i]) {
            let d = std::fs::canonicalize(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
            if !crates.contains(&d) {
                crates.push(d);
            }
        }
        i += 1;
    }
    let mut files = Vec::new();
    for c in &crates {
        walk(&c.join("src"), &mut files);
        files.extend(["Cargo.toml", "build.rs"].map(|f| c.join(f)).into_iter().filter(|p| p.is_file()));
    }
    files.extend(["Cargo.toml", "Cargo.lock", description, "fmu/src/bin/pack-fmu.rs"].map(|f| root.join(f)));
    files
}

fn modified(p: &Path) -> SystemTime {
    std::fs::metadata(p).and_then(|m| m.modified()).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// `Err` naming the newest of `inputs` if it was changed after `fmu` was written.
pub fn check_fresh(fmu: &Path, inputs: &[PathBuf]) -> Result<(), String> {
    let packed = modified(fmu);
    let newest = inputs.iter().map(|p| (modified(p), p)).max().expect("an FMU is built from some files");
    if newest.0 > packed {
        return Err(format!(
            "{} is stale: {} changed after it was packed. Repack it with scripts/test.d/10-pack-fmu.sh \
             (cargo run --release -p glider --bin pack-fmu -- [--model ocean|autopilot] target/fmu/<Name>.fmu)",
            fmu.display(),
            newest.1.display()
        ));
    }
    Ok(())
}

/// `target/fmu/<fmu_file>`, packed from the current source (panics otherwise, saying how to repack).
pub fn packed(fmu_file: &str) -> PathBuf {
    let p = root().join("target/fmu").join(fmu_file);
    assert!(p.is_file(), "{} is missing: pack it with scripts/test.d/10-pack-fmu.sh", p.display());
    if let Err(e) = check_fresh(&p, &inputs(root(), fmu_file)) {
        panic!("{e}");
    }
    std::fs::canonicalize(p).unwrap()
}

/// The glider FMU to test: `GLIDER_FMU` as it is, or the checked `target/fmu/Glider.fmu`.
pub fn glider_fmu() -> PathBuf {
    match std::env::var_os("GLIDER_FMU") {
        Some(p) => {
            let p = PathBuf::from(p);
            assert!(p.is_file(), "GLIDER_FMU={} is not a file", p.display());
            std::fs::canonicalize(p).unwrap()
        }
        None => packed("Glider.fmu"),
    }
}
