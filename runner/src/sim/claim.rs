//! Claims: one runner at a time computes a case of a study folder.
//!
//! Before it runs a case, a run takes `<out>/.claim-<id>.lock`: an exclusive `flock` on it,
//! with the holder (`<host>-<pid>`, [`super::temps::owner`]) written inside for others' messages.
//! It holds the claim until the case's files are in place, then removes the file. A run that
//! finds a case claimed by another (a second runner on the same folder, a shard run twice after a
//! requeue) takes its other cases first and comes back to that one: once the claim is free it
//! keeps the other run's row if the case passed, and runs it otherwise. The kernel releases a
//! claim when its holder dies, so a killed run's claims are free at once; a file it left is
//! claimed and removed like any other. A holder that neither finishes nor dies (a stopped process,
//! a node cut off whose lock the file server has not yet released) is waited for a bounded time
//! ([`wait_bound`]), then its case is run here too: both runs write the same bytes (every file
//! goes through a temporary and a rename), so the cost is the work, never the result.
//!
//! Different cases never block each other, so shards of one study never do. On a cluster file
//! system the claims work across nodes where `flock` does (NFSv4, Lustre mounted with `flock`);
//! where the file system refuses locks, a run goes on without claims (two runs then both compute
//! a case, as without this module).
use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::os::unix::fs::MetadataExt;
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::temps::owner;

/// A case this process holds; released (and its file removed) when dropped, or by the kernel
/// when the process dies.
#[derive(Debug)]
pub struct Claim {
    path: PathBuf,
    _file: File,
}

impl Drop for Claim {
    fn drop(&mut self) {
        // Removed while still locked: a run that opened the file meanwhile finds, once it has
        // the lock, that the name is gone, and tries again on a fresh file.
        let _ = fs::remove_file(&self.path);
    }
}

/// How a try at a claim ended.
#[derive(Debug)]
pub enum Try {
    Claimed(Claim),
    /// Another run holds it: its `<host>-<pid>` as it wrote it (empty if it has not yet).
    Held {
        holder: String,
        path: PathBuf,
    },
    /// The file system has no locks: run without a claim.
    NoLocks,
}

/// `<out>/.claim-<id>.lock`.
pub fn claim_path(out: &Path, id: &str) -> PathBuf {
    out.join(format!(".claim-{id}.lock"))
}

/// Tries to claim case `id` in `out`, without waiting.
pub fn try_claim(out: &Path, id: &str) -> std::io::Result<Try> {
    let path = claim_path(out, id);
    loop {
        let mut file = OpenOptions::new().create(true).truncate(false).read(true).write(true).open(&path)?;
        // SAFETY: a valid open descriptor.
        if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } != 0 {
            let e = std::io::Error::last_os_error();
            return match e.raw_os_error() {
                Some(libc::EINTR) => continue,
                Some(libc::EWOULDBLOCK) => {
                    let mut holder = String::new();
                    let _ = file.read_to_string(&mut holder);
                    Ok(Try::Held { holder: holder.trim().to_string(), path })
                }
                Some(libc::ENOLCK | libc::EOPNOTSUPP | libc::ENOSYS | libc::EINVAL) => Ok(Try::NoLocks),
                _ => Err(e),
            };
        }
        // The lock is the claim only if the name still is this file (a holder removes it before
        // it lets go).
        let held = file.metadata()?;
        match fs::metadata(&path) {
            Ok(m) if m.dev() == held.dev() && m.ino() == held.ino() => {
                let mut claim = Claim { path, _file: file };
                // A holder's name that cannot be written (a full disk): no claim, and no file
                // left (the claim's drop removes it).
                claim._file.set_len(0)?;
                claim._file.write_all(owner().as_bytes())?;
                return Ok(Try::Claimed(claim));
            }
            Ok(_) => continue,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(e),
        }
    }
}

/// Removes the claim file of case `id` if one is there and nobody holds it: a run killed between
/// a case's last rename and the claim's removal left it beside a complete case, which no run
/// claims again.
pub fn clear_left(out: &Path, id: &str) {
    if claim_path(out, id).exists() {
        if let Ok(Try::Claimed(c)) = try_claim(out, id) {
            drop(c);
        }
    }
}

/// `<host>-<pid>` told as "pid <pid> on <host>".
pub fn describe(holder: &str) -> String {
    match holder.rsplit_once('-') {
        Some((host, pid)) if !host.is_empty() && pid.parse::<u64>().is_ok() => format!("pid {pid} on {host}"),
        _ if holder.is_empty() => "a runner that has not yet written its name".into(),
        _ => holder.to_string(),
    }
}

/// How long a run waits for a case another run holds, once it has run its own: four times
/// the longest case it has seen in this study (run here or kept), at least [`MIN_WAIT`].
pub fn wait_bound(longest_case_s: f64) -> Duration {
    let s = if longest_case_s.is_finite() { (4.0 * longest_case_s).min(86_400.0) } else { 0.0 };
    MIN_WAIT.max(Duration::from_secs_f64(s.max(0.0)))
}

/// The least wait for another run's case.
pub const MIN_WAIT: Duration = Duration::from_secs(10);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_claim_excludes_others_names_its_holder_and_goes_with_its_file() {
        let d = tempfile::tempdir().unwrap();
        let Try::Claimed(c) = try_claim(d.path(), "c0").unwrap() else { panic!("not claimed") };
        // A second open file description (as another process has) finds it held, by us.
        match try_claim(d.path(), "c0").unwrap() {
            Try::Held { holder, path } => {
                assert_eq!(holder, owner());
                assert_eq!(path, claim_path(d.path(), "c0"));
                assert_eq!(
                    describe(&holder),
                    format!("pid {} on {}", std::process::id(), holder.rsplit_once('-').unwrap().0)
                );
            }
            other => panic!("{other:?}"),
        }
        // Another case is free.
        assert!(matches!(try_claim(d.path(), "c1").unwrap(), Try::Claimed(_)));
        drop(c);
        assert!(!claim_path(d.path(), "c0").exists());
        assert!(matches!(try_claim(d.path(), "c0").unwrap(), Try::Claimed(_)));
    }

    #[test]
    fn a_file_a_dead_holder_left_is_free() {
        let d = tempfile::tempdir().unwrap();
        fs::write(claim_path(d.path(), "c0"), "nodeb-42").unwrap();
        assert!(matches!(try_claim(d.path(), "c0").unwrap(), Try::Claimed(_)));
        // Left beside a complete case: removed, unless it is held.
        fs::write(claim_path(d.path(), "c1"), "nodeb-42").unwrap();
        clear_left(d.path(), "c1");
        assert!(!claim_path(d.path(), "c1").exists());
        let Try::Claimed(held) = try_claim(d.path(), "c2").unwrap() else { panic!("not claimed") };
        clear_left(d.path(), "c2");
        assert!(claim_path(d.path(), "c2").exists(), "a held claim was removed");
        drop(held);
    }

    #[test]
    fn the_wait_grows_with_the_longest_case() {
        assert_eq!(wait_bound(0.5), MIN_WAIT);
        assert_eq!(wait_bound(f64::NAN), MIN_WAIT);
        assert_eq!(wait_bound(30.0), Duration::from_secs(120));
    }
}
