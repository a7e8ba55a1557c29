//! The check that keeps the cross-crate tests off a stale packed FMU (tests/packed): what each
//! FMU is built from, and that a source changed after the FMU was packed is named.
mod packed;
use packed::{check_fresh, inputs, root};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

fn relative(files: &[PathBuf]) -> Vec<String> {
    let root = std::fs::canonicalize(root()).unwrap();
    files
        .iter()
        .map(|p| {
            let p = std::fs::canonicalize(p).unwrap();
            p.strip_prefix(&root).unwrap().display().to_string()
        })
        .collect()
}

#[test]
fn each_fmu_is_built_from_its_crates_and_their_path_dependencies() {
    let glider = relative(&inputs(root(), "Glider.fmu"));
    for f in [
        "fmu/src/lib.rs",
        "fmu/plant/src/lib.rs",
        "fmu/plant/Cargo.toml",
        "fmu/fmi2/src/lib.rs",
        "fmi2/src/lib.rs",
        "fmi2/build.rs",
        "workspace-hack/Cargo.toml",
        "Cargo.lock",
        "modelDescription.xml",
        "fmu/src/bin/pack-fmu.rs",
    ] {
        assert!(glider.iter().any(|g| g == f), "Glider.fmu is built from {f}; the inputs: {glider:?}");
    }
    // Tests and benches are not built into the FMU: changing them needs no repack.
    assert!(!glider.iter().any(|g| g.starts_with("fmu/tests/") || g.starts_with("fmu/benches/")), "{glider:?}");
    let ocean = relative(&inputs(root(), "Ocean.fmu"));
    assert!(
        ocean.iter().any(|g| g == "fmu/ocean/modelDescription.xml") && ocean.iter().any(|g| g == "fmu/fmi2/src/lib.rs")
    );
    assert!(!ocean.iter().any(|g| g.starts_with("fmu/plant/")), "the ocean does not link the plant: {ocean:?}");
    let autopilot = relative(&inputs(root(), "Autopilot.fmu"));
    assert!(autopilot.iter().any(|g| g == "fmu/plant/src/lib.rs"), "the autopilot links the plant: {autopilot:?}");
}

fn touch(p: &Path, at: SystemTime) {
    std::fs::write(p, b"x").unwrap();
    std::fs::File::options().write(true).open(p).unwrap().set_modified(at).unwrap();
}

#[test]
fn a_source_changed_after_packing_is_named() {
    let d = tempfile::tempdir().unwrap();
    let now = SystemTime::now();
    let (fmu, old, new) = (d.path().join("Glider.fmu"), d.path().join("old.rs"), d.path().join("new.rs"));
    touch(&old, now - Duration::from_secs(60));
    touch(&fmu, now - Duration::from_secs(30));
    touch(&new, now - Duration::from_secs(40));
    assert_eq!(check_fresh(&fmu, &[old.clone(), new.clone()]), Ok(()));
    touch(&new, now);
    let e = check_fresh(&fmu, &[old, new.clone()]).unwrap_err();
    assert!(e.contains(&format!("{} is stale: {} changed after it was packed", fmu.display(), new.display())), "{e}");
    assert!(e.contains("scripts/test.d/10-pack-fmu.sh"), "{e}");
}
