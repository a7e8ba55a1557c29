//! Temporary names, and which of them a live run still writes.
//!
//! Every file the runner writes goes to `<name>.tmp-<owner>` first and is then renamed into
//! place. `<owner>` is `<host>-<pid>`: unique among the live processes that share an output
//! folder, also across machines (pids repeat from machine to machine, and in containers the
//! runner is often pid 1 everywhere), so two runs never write the same temporary file.
//!
//! A run that writes case files into a folder holds `<out>/.owner-<owner>.lock`, an exclusive
//! `flock` taken before its first temporary and kept until it ends ([`OwnerLock`]). A rerun of a
//! shard clears what a killed run left of its cases ([`remove_stale`]), and removes a temporary
//! only if the lock of its owner is free: the owner is gone. A live run of the same cases (a
//! shard running twice after a requeue, a stalled node that resumes) keeps its files and renames
//! them into place as usual; both runs write the same bytes. On a cluster file system this needs
//! locks that every node sees (NFS with its lock service, Lustre mounted with `flock`). Where the
//! file system has no locks at all, a run goes on without one, and a remover, unable to lock a
//! lock file, counts its owner as alive: what killed runs left there stays, inert.
use std::collections::{HashMap, HashSet};
use std::fs::{self, File};
use std::os::unix::fs::MetadataExt;
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// `<host>-<pid>` of this process (the host name with anything but `[A-Za-z0-9.-]` as `_`).
pub fn owner() -> &'static str {
    static OWNER: OnceLock<String> = OnceLock::new();
    OWNER.get_or_init(|| {
        let mut buf = [0u8; 256];
        // SAFETY: the buffer is valid for its length; gethostname NUL-terminates or truncates.
        let host = if unsafe { libc::gethostname(buf.as_mut_ptr().cast(), buf.len()) } == 0 {
            let n = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
            String::from_utf8_lossy(&buf[..n])
                .replace(|c: char| !c.is_ascii_alphanumeric() && c != '-' && c != '.', "_")
        } else {
            "host".into()
        };
        format!("{host}-{}", std::process::id())
    })
}

/// `<path>.tmp-<host>-<pid>`: the temporary name a file is written under before its rename.
pub fn temp_name(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(format!(".tmp-{}", owner()));
    PathBuf::from(s)
}

fn lock_path(out: &Path, owner: &str) -> PathBuf {
    out.join(format!(".owner-{owner}.lock"))
}

fn try_lock(f: &File) -> bool {
    // SAFETY: a valid open descriptor.
    unsafe { libc::flock(f.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) == 0 }
}

/// This process's claim on its temporaries in one output folder; released (and its file
/// removed) when dropped, or by the kernel when the process dies.
#[derive(Debug)]
pub struct OwnerLock {
    path: PathBuf,
    _file: File,
}

impl OwnerLock {
    /// Takes `<out>/.owner-<host>-<pid>.lock`. A remover may be holding a dead predecessor's file of
    /// the same name for a moment (same host, a reused pid): wait for it, and start again if it
    /// removed the file meanwhile, so the lock held is always the one on the name.
    pub fn take(out: &Path) -> std::io::Result<Self> {
        let path = lock_path(out, owner());
        loop {
            let file = fs::OpenOptions::new().create(true).truncate(false).write(true).open(&path)?;
            // SAFETY: a valid open descriptor.
            if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX) } != 0 {
                let e = std::io::Error::last_os_error();
                match e.raw_os_error() {
                    Some(libc::EINTR) => continue,
                    // A file system without locks (e.g. NFSv3 without its lock service): run
                    // unprotected rather than not at all. Removers cannot lock this file either
                    // and so leave these temporaries alone while it exists.
                    Some(libc::ENOLCK | libc::EOPNOTSUPP | libc::ENOSYS | libc::EINVAL) => {
                        return Ok(Self { path, _file: file })
                    }
                    _ => return Err(e),
                }
            }
            let held = file.metadata()?;
            match fs::metadata(&path) {
                Ok(m) if m.dev() == held.dev() && m.ino() == held.ino() => return Ok(Self { path, _file: file }),
                Ok(_) => continue,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
                Err(e) => return Err(e),
            }
        }
    }
}

impl Drop for OwnerLock {
    fn drop(&mut self) {
        // Removed while still locked: a remover that opened it meanwhile finds it free after the
        // close, and this process has no temporary left by then.
        let _ = fs::remove_file(&self.path);
    }
}

/// Removes the temporaries of the cases `ids` in `out` and `out/cases` (`<id>.mcap.tmp-<owner>`,
/// `<id>.log.tmp-<owner>`, `<id>.json.tmp-<owner>`) whose owner is gone: no lock file, or one
/// whose lock is free. Lock files of gone owners are removed too. One pass over the folders.
pub fn remove_stale(out: &Path, ids: &HashSet<&str>) {
    let mut by_owner: HashMap<String, Vec<PathBuf>> = HashMap::new();
    for dir in [out.to_path_buf(), out.join("cases")] {
        let Ok(rd) = fs::read_dir(&dir) else { continue };
        for e in rd.flatten() {
            let name = e.file_name();
            let name = name.to_string_lossy();
            if dir == out {
                if let Some(o) = name.strip_prefix(".owner-").and_then(|n| n.strip_suffix(".lock")) {
                    by_owner.entry(o.to_string()).or_default();
                    continue;
                }
            }
            let Some((stem, owner)) = name.split_once(".tmp-") else { continue };
            let id =
                stem.strip_suffix(".mcap").or_else(|| stem.strip_suffix(".log")).or_else(|| stem.strip_suffix(".json"));
            if id.is_some_and(|id| ids.contains(id)) {
                by_owner.entry(owner.to_string()).or_default().push(e.path());
            }
        }
    }
    for (o, temps) in by_owner {
        if o == owner() {
            continue; // this process: nothing of it is stale
        }
        let lock = lock_path(out, &o);
        // Held while removing, so an owner of the same name that starts meanwhile waits (take).
        let held = match File::open(&lock) {
            Ok(f) if try_lock(&f) => Some(f),
            Ok(_) => continue, // alive: its files are being written
            Err(_) => None,    // no lock file: an owner that is gone (or a runner that had none)
        };
        for t in temps {
            let _ = fs::remove_file(t);
        }
        if held.is_some() {
            let _ = fs::remove_file(&lock);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temp_names_carry_host_and_pid() {
        let t = temp_name(Path::new("/x/c0001-ab.mcap"));
        let s = t.to_string_lossy();
        assert!(s.starts_with("/x/c0001-ab.mcap.tmp-"), "{s}");
        assert!(s.ends_with(&format!("-{}", std::process::id())), "{s}");
        assert!(s.len() > "/x/c0001-ab.mcap.tmp-".len() + std::process::id().to_string().len() + 1, "no host in {s}");
    }

    #[test]
    fn a_live_owners_temporaries_stay_a_gone_owners_go() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path();
        fs::create_dir(out.join("cases")).unwrap();
        let ids: HashSet<&str> = ["c0", "c1"].into_iter().collect();
        // A live owner on another host: its lock file is locked (here by an open descriptor of
        // this process, which flock treats as another holder).
        let live = lock_path(out, "nodeb-42");
        let lf = File::create(&live).unwrap();
        assert!(try_lock(&lf));
        // A gone owner with a lock file nobody holds, and one with none at all.
        File::create(lock_path(out, "nodec-7")).unwrap();
        let files = [
            ("c0.mcap.tmp-nodeb-42", true),
            ("cases/c0.json.tmp-nodeb-42", true),
            ("c0.mcap.tmp-nodec-7", false),
            ("c1.log.tmp-nodec-7", false),
            ("c1.mcap.tmp-99999", false),
            ("cases/c1.json.tmp-host-1", false),
            ("c2.mcap.tmp-nodec-7", true), // not one of the cases to clear
        ];
        for (f, _) in files {
            fs::write(out.join(f), b"partial").unwrap();
        }
        remove_stale(out, &ids);
        for (f, stays) in files {
            assert_eq!(out.join(f).exists(), stays, "{f}");
        }
        assert!(live.exists(), "a live owner's lock file was removed");
        assert!(!lock_path(out, "nodec-7").exists(), "a gone owner's lock file stayed");
        // Once the owner is gone, its files go too.
        drop(lf);
        remove_stale(out, &ids);
        assert!(!out.join("c0.mcap.tmp-nodeb-42").exists() && !live.exists());
    }

    #[test]
    fn the_owner_lock_protects_this_process_and_is_removed_on_drop() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path();
        let lock = OwnerLock::take(out).unwrap();
        let path = lock_path(out, owner());
        assert!(path.exists());
        let other = File::open(&path).unwrap();
        assert!(!try_lock(&other), "the owner lock is not held");
        drop(other);
        drop(lock);
        assert!(!path.exists());
    }
}
