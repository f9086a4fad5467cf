//! The crate's file IO, one way to do each thing. Every file is written to a temp file
//! in its directory and renamed (`write_atomic`), so a kill never leaves a half-written
//! file; RON is saved in one pretty form (`to_ron`, `save_ron`) and loaded with one error
//! form naming the file (`load_ron`, `read_text`: a missing, unreadable, irregular or
//! corrupt input is one line); exclusive advisory locks (`lock_file`) record their holder
//! and how it let go (`mark_lock_owner`, `mark_lock_end`, `LockNote`, `hostname`). It knows no model types and imports only `error`, so
//! any module may use it.

use crate::error::{Error, Result};
use serde::{de::DeserializeOwned, Serialize};
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temp file in the same directory and a rename, then
/// syncs the directory too, so that once it returns a power loss cannot undo the rename
/// (the file is synced before it). An error names `path`, the file the user knows, never
/// the temp file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("file");
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let written = (|| {
        let mut f = std::fs::File::create(&tmp).map_err(|e| Error::io(path, e))?;
        f.write_all(bytes).map_err(|e| Error::io(path, e))?;
        f.sync_all().map_err(|e| Error::io(path, e))?;
        drop(f);
        std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))?;
        sync_dir(dir).map_err(|e| Error::io(path, e))
    })();
    if written.is_err() {
        // Leave no temp file behind (e.g. when `path` is a directory).
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

/// Syncs a directory's entries (the names renamed into it) to the disk.
fn sync_dir(dir: &Path) -> std::io::Result<()> {
    std::fs::File::open(dir)?.sync_all()
}

pub(crate) fn to_ron<T: Serialize>(v: &T) -> String {
    let pretty = ron::ser::PrettyConfig::new().depth_limit(3).indentor("  ".to_string());
    let mut s = ron::ser::to_string_pretty(v, pretty).expect("mimic types serialise");
    s.push('\n');
    s
}

/// Writes `v` as RON to `path`, atomically (a temporary file renamed over it).
pub fn save_ron<T: Serialize>(path: &Path, v: &T) -> Result<()> {
    write_atomic(path, to_ron(v).as_bytes())
}

/// Refuses a path that exists but is not a regular file: reading a FIFO would wait for
/// a writer forever, a device or a directory is no input file.
pub(crate) fn check_regular(path: &Path, what: &str) -> Result<()> {
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() => Err(Error::input(format!(
            "{}: not a regular file (a directory, FIFO or device), so not a {what} file",
            path.display()
        ))),
        _ => Ok(()),
    }
}

/// Reads an input text file; a missing, unreadable or irregular one gets one line naming it.
pub fn read_text(path: &Path, what: &str) -> Result<String> {
    check_regular(path, what)?;
    std::fs::read_to_string(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => Error::input(format!("{}: no such {what} file", path.display())),
        _ => Error::input(format!("{}: cannot read {what}: {e}", path.display())),
    })
}

/// Reads a RON file; a missing, unreadable or corrupt file gets one line naming it.
pub fn load_ron<T: DeserializeOwned>(path: &Path, what: &str) -> Result<T> {
    let text = read_text(path, what)?;
    ron::from_str(&text).map_err(|e| ron_error(path, what, &e))
}

/// The one line for a RON file `path` (a `what`) that does not parse.
pub(crate) fn ron_error(path: &Path, what: &str, e: &ron::error::SpannedError) -> Error {
    Error::input(format!(
        "{}: not a valid {what} (line {}, column {}: {})",
        path.display(),
        e.span.start.line,
        e.span.start.col,
        e.code
    ))
}

/// An exclusive advisory lock on the file `p` (created if missing), released by the OS
/// when the process dies; held by another process, it is refused with `busy()` and the
/// lock's path.
pub(crate) fn lock_file(p: &Path, busy: impl FnOnce() -> String) -> Result<std::fs::File> {
    let f =
        std::fs::OpenOptions::new().create(true).truncate(false).write(true).open(p).map_err(|e| Error::io(p, e))?;
    match f.try_lock() {
        Ok(()) => Ok(f),
        Err(std::fs::TryLockError::WouldBlock) => Err(Error::input(format!("{} (it holds {})", busy(), p.display()))),
        Err(std::fs::TryLockError::Error(e)) => Err(Error::io(p, e)),
    }
}

/// Writes who holds the lock `f` (host and pid) and since when into it, for `mimic status`
/// (on another machine of a cluster too); done once a run really evolves (a refused resume
/// changes no byte). The `started` line is the evidence that a process evolved it: one
/// that is gone without an end line ([`mark_lock_end`]) was killed.
pub(crate) fn mark_lock_owner(f: &mut std::fs::File) {
    use std::io::Seek;
    let _ = f.set_len(0);
    let _ = f.rewind();
    let host = hostname().unwrap_or_else(|| "?".into());
    let _ = write!(f, "{host} {}\nstarted {}\n", std::process::id(), unix_now());
    let _ = f.sync_data();
}

/// Appends how the holder of the lock `f` let it go — `stopped` (SIGTERM, SIGINT, the lab's
/// quit), `paused` (a pipeline's turn ended), `done` — with the time, before the lock is
/// released: the clean-stop record `mimic status` reads ([`LockNote`]).
pub(crate) fn mark_lock_end(f: &mut std::fs::File, how: &str) {
    use std::io::Seek;
    let _ = f.seek(std::io::SeekFrom::End(0));
    let _ = writeln!(f, "{how} {}", unix_now());
    let _ = f.sync_data();
}

/// Seconds since 1970 now (0 if the clock is before it).
pub fn unix_now() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs())
}

/// What a lock file says of its last holder: `host pid`, then `started T`, then
/// `stopped|paused|done T` if it let go cleanly (T: seconds since 1970). A lock written
/// before run states were judged from evidence has the first line only.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct LockNote {
    pub(crate) host: Option<String>,
    pub(crate) pid: Option<u32>,
    pub(crate) started: Option<u64>,
    /// How it ended and when (seconds since 1970).
    pub(crate) end: Option<(String, u64)>,
}

impl LockNote {
    /// The note in the lock file `p` (empty if there is none).
    pub(crate) fn read(p: &Path) -> LockNote {
        std::fs::read_to_string(p).map(|t| LockNote::parse(&t)).unwrap_or_default()
    }
    pub(crate) fn parse(text: &str) -> LockNote {
        let mut n = LockNote::default();
        let mut lines = text.lines();
        if let Some(first) = lines.next() {
            let mut w = first.split_whitespace();
            n.host = w.next().map(str::to_string);
            n.pid = w.next().and_then(|p| p.parse().ok());
        }
        for l in lines {
            let mut w = l.split_whitespace();
            let (Some(word), Some(t)) = (w.next(), w.next().and_then(|t| t.parse::<u64>().ok())) else { continue };
            match word {
                "started" => n.started = Some(t),
                "stopped" | "paused" | "done" => n.end = Some((word.to_string(), t)),
                _ => {}
            }
        }
        n
    }
}

/// This machine's host name (Linux: /proc/sys/kernel/hostname).
pub(crate) fn hostname() -> Option<String> {
    std::fs::read_to_string("/proc/sys/kernel/hostname").ok().map(|s| s.trim().to_string()).filter(|s| !s.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn a_failed_atomic_write_leaves_no_temp_file() {
        let tmp = tempfile::tempdir().unwrap();
        let target = tmp.path().join("adir");
        std::fs::create_dir(&target).unwrap();
        assert!(write_atomic(&target, b"x").is_err());
        let left: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left, vec![std::ffi::OsString::from("adir")]);
        write_atomic(&tmp.path().join("f.txt"), b"y").unwrap();
        assert_eq!(std::fs::read(tmp.path().join("f.txt")).unwrap(), b"y");
    }

    /// A lock marked by its owner, then let go cleanly, reads back as such; marking it
    /// again (a resume) forgets the old end; an older mimic's one-line lock has no start.
    #[test]
    fn lock_notes_record_the_start_and_the_clean_end() {
        let tmp = tempfile::tempdir().unwrap();
        let p = tmp.path().join("lock");
        let mut f = lock_file(&p, || "busy".into()).unwrap();
        mark_lock_owner(&mut f);
        let n = LockNote::read(&p);
        assert_eq!((n.pid, n.started.is_some(), n.end.clone()), (Some(std::process::id()), true, None));
        mark_lock_end(&mut f, "stopped");
        assert_eq!(LockNote::read(&p).end.map(|e| e.0).as_deref(), Some("stopped"));
        mark_lock_owner(&mut f);
        assert_eq!(LockNote::read(&p).end, None, "a new holder's note starts afresh");
        let old = LockNote::parse("node7 1234\n");
        assert_eq!((old.host.as_deref(), old.pid, old.started, old.end), (Some("node7"), Some(1234), None, None));
    }
}
