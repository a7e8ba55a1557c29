//! Hostile inputs: each is refused with a clear error in bounded time (asserted here: seconds, on
//! a shared machine) and bounded memory (by construction; the bounds are in docs/reliability.md):
//! a zip bomb (one entry inflating 1000-fold, and a header that lies about the size), an archive
//! of many entries, an XML entity-expansion bomb, a deeply nested and an oversized
//! modelDescription.xml, and a YAML alias bomb.
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use fmu_runner::fmu::description::MAX_DESCRIPTION_BYTES;
use fmu_runner::fmu::{extract, ArchiveLimits, ModelDescription};
use zip::write::SimpleFileOptions;

const BOUND: Duration = Duration::from_secs(20);

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let r = f();
    assert!(t0.elapsed() < BOUND, "{what} took {:?}", t0.elapsed());
    r
}

fn zip_of(path: &Path, entries: impl IntoIterator<Item = (String, Vec<u8>)>) -> PathBuf {
    let mut w = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (n, d) in entries {
        w.start_file(n, opts).unwrap();
        w.write_all(&d).unwrap();
    }
    w.finish().unwrap();
    path.to_path_buf()
}

fn dir_size(d: &Path) -> u64 {
    walk(d).iter().map(|p| std::fs::metadata(p).map(|m| m.len()).unwrap_or(0)).sum()
}
fn walk(d: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(d).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

#[test]
fn a_zip_bomb_is_refused_before_it_inflates() {
    let d = tempfile::tempdir().unwrap();
    // 256 MiB of zeros deflate to about 250 kB.
    let z = zip_of(&d.path().join("bomb.fmu"), [("modelDescription.xml".to_string(), vec![0u8; 256 << 20])]);
    assert!(std::fs::metadata(&z).unwrap().len() < 1 << 20);
    let out = d.path().join("out");
    let e = timed("the bomb", || extract(&z, &out, ArchiveLimits::default())).unwrap_err().to_string();
    assert!(e.contains("inflates") && e.contains("zip bomb") && e.contains("modelDescription.xml"), "{e}");
    assert_eq!(dir_size(&out), 0, "nothing of the bomb was written");
}

#[test]
fn a_header_that_lies_about_the_size_is_caught_while_inflating() {
    let d = tempfile::tempdir().unwrap();
    let z = zip_of(&d.path().join("liar.fmu"), [("binaries/linux64/x.so".to_string(), vec![0u8; 128 << 20])]);
    // Patch the declared uncompressed size (local header offset 22, central directory offset 24)
    // to 1 kB: the archive now claims a small entry.
    let mut b = std::fs::read(&z).unwrap();
    let small = 1024u32.to_le_bytes();
    b[22..26].copy_from_slice(&small);
    let cd = b.windows(4).rposition(|w| w == [0x50, 0x4b, 0x01, 0x02]).unwrap();
    b[cd + 24..cd + 28].copy_from_slice(&small);
    std::fs::write(&z, &b).unwrap();
    let out = d.path().join("out");
    let e = timed("the liar", || extract(&z, &out, ArchiveLimits::default())).unwrap_err().to_string();
    eprintln!("lying header: {e}");
    assert!(e.contains("x.so"), "{e}");
    assert!(dir_size(&out) <= (64 << 20) + (1 << 20), "at most the ratio threshold was written: {}", dir_size(&out));
}

#[test]
fn an_archive_of_many_entries_is_refused_before_one_is_written() {
    let d = tempfile::tempdir().unwrap();
    let z = zip_of(&d.path().join("many.fmu"), (0..20_000).map(|i| (format!("resources/{i}"), Vec::new())));
    let out = d.path().join("out");
    let e = timed("many entries", || extract(&z, &out, ArchiveLimits::default())).unwrap_err().to_string();
    assert!(e.contains("20000 entries") && e.contains("10000"), "{e}");
    assert!(!out.exists() || walk(&out).is_empty());
}

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>"#;

#[test]
fn an_entity_expansion_bomb_is_not_expanded() {
    let mut dtd = String::from("<!DOCTYPE fmiModelDescription [\n<!ENTITY lol0 \"lol\">\n");
    for i in 1..10 {
        let refs: String = (0..10).map(|_| format!("&lol{};", i - 1)).collect();
        dtd += &format!("<!ENTITY lol{i} \"{refs}\">\n");
    }
    dtd += "]>\n";
    let xml = format!(
        "{HEAD}\n{dtd}<fmiModelDescription fmiVersion=\"2.0\" modelName=\"&lol9;\" guid=\"g\">\
         <CoSimulation modelIdentifier=\"m\"/><ModelVariables/><ModelStructure/></fmiModelDescription>"
    );
    let r = timed("the entity bomb", || ModelDescription::parse(&xml, Path::new("bomb.xml")));
    // quick-xml does not expand entities a DTD declares: the reference is refused (or kept
    // literally); 10⁹ "lol"s are never built.
    match r {
        Err(e) => {
            eprintln!("entity bomb: {e}");
            assert!(e.to_string().contains("bomb.xml"), "{e}")
        }
        Ok(md) => assert!(md.model_name.len() < 100, "expanded: {} bytes", md.model_name.len()),
    }
}

#[test]
fn deep_nesting_is_refused() {
    let depth = 100_000;
    let xml = format!(
        "{HEAD}<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\">{}{}</fmiModelDescription>",
        "<a>".repeat(depth),
        "</a>".repeat(depth)
    );
    let e = timed("deep nesting", || ModelDescription::parse(&xml, Path::new("deep.xml"))).unwrap_err().to_string();
    assert!(e.contains("nested deeper than 64"), "{e}");
}

#[test]
fn an_oversized_model_description_is_refused_unread() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("modelDescription.xml");
    let f = std::fs::File::create(&p).unwrap();
    f.set_len(100 << 20).unwrap(); // 100 MB (sparse)
    let e = timed("100 MB", || ModelDescription::from_file(&p)).unwrap_err().to_string();
    assert!(e.contains(&format!("larger than {MAX_DESCRIPTION_BYTES} bytes")), "{e}");
}

#[test]
fn a_yaml_alias_bomb_is_refused() {
    // One 1 MiB string anchored once and referenced 3,000 times: 3 GiB if the aliases were
    // expanded. The YAML reader's budget (64 MiB of scalars, 50,000 aliases, 1,000,000 events,
    // nesting 64: serde-saphyr's defaults) stops it while reading, before the FMU is opened.
    let d = tempfile::tempdir().unwrap();
    let big = "x".repeat(1 << 20);
    let refs = vec!["*a"; 3000].join(", ");
    let y = format!("fmu: none.fmu\nstop_time: 1\nstep: 0.1\noutputs: [&a {big}, {refs}]\n");
    let p = d.path().join("bomb.yaml");
    std::fs::write(&p, &y).unwrap();
    let r = timed("the YAML bomb", || fmu_runner::scenario::Plan::from_yaml_file(&p).err().map(|e| e.to_string()));
    let e = r.expect("the YAML bomb was accepted");
    assert!(e.contains("bomb.yaml") && e.contains("line 4") && e.contains("budget breached"), "{e}");
    assert!(!e.contains("none.fmu"), "refused while reading the YAML, before the FMU is opened: {e}");
}
