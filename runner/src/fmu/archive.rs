//! Safe extraction of an `.fmu` (a zip archive) into a folder.
//!
//! Refused, each with its own error: entries that would land outside the destination
//! (`../`, absolute paths), symbolic links, and archives whose unpacked size or entry count is
//! absurd (a zip bomb). The declared sizes are checked first and the bytes actually written are
//! counted too, so a lying header cannot get past the limit.
use std::fs;
use std::io::{self, Read, Write};
use std::path::{Component, Path, PathBuf};

/// Limits on what an archive may unpack to. The defaults bound what a hostile archive can cost:
/// at most 1 GiB written to the temporary folder and 10,000 files, and an entry of more than
/// 64 MiB that inflates more than 200-fold (zeros do; machine code and XML inflate 2 to 20-fold)
/// is refused before a byte of it is written.
#[derive(Debug, Clone, Copy)]
pub struct ArchiveLimits {
    /// Largest total unpacked size, bytes.
    pub max_total_bytes: u64,
    /// Most entries.
    pub max_entries: usize,
    /// Largest inflation ratio (unpacked / packed size) of an entry above `ratio_from_bytes`.
    pub max_ratio: u64,
    pub ratio_from_bytes: u64,
}

impl Default for ArchiveLimits {
    fn default() -> Self {
        Self { max_total_bytes: 1 << 30, max_entries: 10_000, max_ratio: 200, ratio_from_bytes: 64 << 20 }
    }
}

impl ArchiveLimits {
    /// Is `unpacked` bytes from `packed` an inflation this archive may not have?
    fn bomb_ratio(&self, unpacked: u64, packed: u64) -> bool {
        unpacked > self.ratio_from_bytes && unpacked / packed.max(1) > self.max_ratio
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    #[error("FMU file {path} not found")]
    Missing { path: PathBuf },
    #[error("FMU {path} is a folder, not an .fmu file (a zip archive); give the path of the .fmu file")]
    Folder { path: PathBuf },
    #[error("FMU {path} is a {kind}, not an .fmu file (a zip archive)")]
    NotAFile { path: PathBuf, kind: &'static str },
    #[error("FMU {path} cannot exist: {file} is a file, not a folder")]
    UnderAFile { path: PathBuf, file: PathBuf },
    #[error("cannot read FMU {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error("FMU {path} is not a valid zip archive: {source}")]
    Corrupt { path: PathBuf, source: zip::result::ZipError },
    #[error("FMU {path}: entry {entry:?} escapes the extraction folder (absolute path or `..`); refused")]
    Escapes { path: PathBuf, entry: String },
    #[error("FMU {path}: entry {entry:?} is a symbolic link; links are refused")]
    Symlink { path: PathBuf, entry: String },
    #[error("FMU {path} unpacks to more than {limit} bytes (entry {entry:?}); refused as absurd")]
    TooLarge { path: PathBuf, entry: String, limit: u64 },
    #[error("FMU {path}: entry {entry:?} inflates {unpacked} bytes from {packed} ({}-fold, more than the allowed {limit}-fold for entries over 64 MiB); refused as a zip bomb", unpacked / packed.max(&1))]
    Ratio { path: PathBuf, entry: String, unpacked: u64, packed: u64, limit: u64 },
    #[error("FMU {path} has {count} entries, more than the allowed {limit}")]
    TooManyEntries { path: PathBuf, count: usize, limit: usize },
}

/// Only plain relative components: no `..`, no root, no prefix.
fn safe_relative(name: &str) -> Option<PathBuf> {
    if name.contains('\0') || name.contains('\\') {
        return None;
    }
    let p = Path::new(name);
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::Normal(s) => out.push(s),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if out.as_os_str().is_empty() {
        None
    } else {
        Some(out)
    }
}

fn is_symlink_mode(mode: Option<u32>) -> bool {
    mode.is_some_and(|m| m & 0o170000 == 0o120000)
}

/// Is `fmu` a regular file (after symbolic links)? A folder, a device, a pipe or a socket is
/// refused by what it is (a pipe is never opened: that could block), a path under a file by the
/// file.
fn check_regular_file(fmu: &Path) -> Result<(), ArchiveError> {
    use std::os::unix::fs::FileTypeExt;
    let path = fmu.to_path_buf();
    let meta = match fs::metadata(fmu) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Err(ArchiveError::Missing { path }),
        Err(e) if e.kind() == io::ErrorKind::NotADirectory => {
            let file = fmu.ancestors().skip(1).find(|a| a.is_file()).unwrap_or(fmu).to_path_buf();
            return Err(ArchiveError::UnderAFile { path, file });
        }
        Err(source) => return Err(ArchiveError::Io { path, source }),
    };
    let t = meta.file_type();
    let kind = if t.is_file() {
        return Ok(());
    } else if t.is_dir() {
        return Err(ArchiveError::Folder { path });
    } else if t.is_block_device() || t.is_char_device() {
        "device"
    } else if t.is_fifo() {
        "named pipe"
    } else if t.is_socket() {
        "socket"
    } else {
        "special file"
    };
    Err(ArchiveError::NotAFile { path, kind })
}

/// Extracts `fmu` into `dest` (created if missing). On error, what was extracted stays in `dest`
/// (the caller owns that folder and removes it).
pub fn extract(fmu: &Path, dest: &Path, limits: ArchiveLimits) -> Result<(), ArchiveError> {
    let io_err = |source| ArchiveError::Io { path: fmu.to_path_buf(), source };
    check_regular_file(fmu)?;
    let file = match fs::File::open(fmu) {
        Ok(f) => f,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Err(ArchiveError::Missing { path: fmu.to_path_buf() }),
        Err(e) => return Err(io_err(e)),
    };
    let mut zip = zip::ZipArchive::new(io::BufReader::new(file))
        .map_err(|source| ArchiveError::Corrupt { path: fmu.to_path_buf(), source })?;
    if zip.len() > limits.max_entries {
        return Err(ArchiveError::TooManyEntries {
            path: fmu.to_path_buf(),
            count: zip.len(),
            limit: limits.max_entries,
        });
    }
    // First pass: names, links and declared sizes, before anything is written.
    let mut declared: u64 = 0;
    for i in 0..zip.len() {
        let entry = zip.by_index_raw(i).map_err(|source| ArchiveError::Corrupt { path: fmu.to_path_buf(), source })?;
        let name = entry.name().to_string();
        if safe_relative(&name).is_none() {
            return Err(ArchiveError::Escapes { path: fmu.to_path_buf(), entry: name });
        }
        if entry.is_symlink() || is_symlink_mode(entry.unix_mode()) {
            return Err(ArchiveError::Symlink { path: fmu.to_path_buf(), entry: name });
        }
        if limits.bomb_ratio(entry.size(), entry.compressed_size()) {
            return Err(ArchiveError::Ratio {
                path: fmu.to_path_buf(),
                entry: name,
                unpacked: entry.size(),
                packed: entry.compressed_size(),
                limit: limits.max_ratio,
            });
        }
        declared = declared.saturating_add(entry.size());
        if declared > limits.max_total_bytes {
            return Err(ArchiveError::TooLarge { path: fmu.to_path_buf(), entry: name, limit: limits.max_total_bytes });
        }
    }
    fs::create_dir_all(dest).map_err(io_err)?;
    let mut written: u64 = 0;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|source| ArchiveError::Corrupt { path: fmu.to_path_buf(), source })?;
        let name = entry.name().to_string();
        let rel = safe_relative(&name).expect("checked in the first pass");
        let target = dest.join(rel);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io_err)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(io_err)?;
        }
        let mut out = fs::File::create(&target).map_err(io_err)?;
        let packed = entry.compressed_size();
        let mut entry_written: u64 = 0;
        let budget = limits.max_total_bytes - written;
        let mut limited = (&mut entry).take(budget + 1);
        let mut buf = [0u8; 64 * 1024];
        loop {
            let n = match limited.read(&mut buf) {
                Ok(0) => break,
                Ok(n) => n,
                Err(e) => {
                    return Err(ArchiveError::Corrupt { path: fmu.to_path_buf(), source: zip::result::ZipError::Io(e) })
                }
            };
            written += n as u64;
            entry_written += n as u64;
            // A header that lies about the size: the ratio is checked on what actually inflates.
            if limits.bomb_ratio(entry_written, packed) {
                return Err(ArchiveError::Ratio {
                    path: fmu.to_path_buf(),
                    entry: name,
                    unpacked: entry_written,
                    packed,
                    limit: limits.max_ratio,
                });
            }
            if written > limits.max_total_bytes {
                return Err(ArchiveError::TooLarge {
                    path: fmu.to_path_buf(),
                    entry: name,
                    limit: limits.max_total_bytes,
                });
            }
            out.write_all(&buf[..n]).map_err(io_err)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use zip::write::SimpleFileOptions;

    fn make_zip(dir: &Path, entries: &[(&str, &[u8])]) -> PathBuf {
        let p = dir.join("t.fmu");
        let mut w = zip::ZipWriter::new(fs::File::create(&p).unwrap());
        for (n, d) in entries {
            w.start_file(*n, SimpleFileOptions::default()).unwrap();
            w.write_all(d).unwrap();
        }
        w.finish().unwrap();
        p
    }

    #[test]
    fn relative_names() {
        assert!(safe_relative("a/b.txt").is_some());
        assert!(safe_relative("./a").is_some());
        assert!(safe_relative("../a").is_none());
        assert!(safe_relative("a/../../b").is_none());
        assert!(safe_relative("/etc/passwd").is_none());
        assert!(safe_relative("").is_none());
    }

    #[test]
    fn extracts_plain_archive() {
        let d = tempfile::tempdir().unwrap();
        let z = make_zip(d.path(), &[("modelDescription.xml", b"<x/>"), ("binaries/linux64/a.so", b"1")]);
        extract(&z, &d.path().join("out"), ArchiveLimits::default()).unwrap();
        assert_eq!(fs::read(d.path().join("out/binaries/linux64/a.so")).unwrap(), b"1");
    }

    #[test]
    fn refuses_escape_and_size() {
        let d = tempfile::tempdir().unwrap();
        let z = make_zip(d.path(), &[("ok", b"1"), ("../evil", b"2")]);
        let e = extract(&z, &d.path().join("out"), ArchiveLimits::default()).unwrap_err();
        assert!(matches!(e, ArchiveError::Escapes { .. }), "{e}");
        assert!(!d.path().join("evil").exists());
        let z = make_zip(d.path(), &[("big", &[0u8; 5000])]);
        let lim = ArchiveLimits { max_total_bytes: 1000, max_entries: 10, ..ArchiveLimits::default() };
        let e = extract(&z, &d.path().join("out2"), lim).unwrap_err();
        assert!(matches!(e, ArchiveError::TooLarge { .. }), "{e}");
    }

    #[test]
    fn missing_and_corrupt() {
        let d = tempfile::tempdir().unwrap();
        let e = extract(&d.path().join("nope.fmu"), d.path(), ArchiveLimits::default()).unwrap_err();
        assert!(matches!(e, ArchiveError::Missing { .. }));
        fs::write(d.path().join("bad.fmu"), b"not a zip at all").unwrap();
        let e = extract(&d.path().join("bad.fmu"), d.path(), ArchiveLimits::default()).unwrap_err();
        assert!(matches!(e, ArchiveError::Corrupt { .. }));
    }
}
