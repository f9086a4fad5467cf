//! The crate's file IO, one way to do each thing. Every file is written to a temp file
//! in its directory and renamed (`write_atomic`), so a kill never leaves a half-written
//! file; RON is saved in one pretty form (`to_ron`, `save_ron`) and loaded with one error
//! form naming the file (`load_ron`, `read_text`: a missing, unreadable, irregular or
//! corrupt input is one line); exclusive advisory locks (`lock_file`) record their holder
//! (`mark_lock_owner`, `hostname`). It knows no model types and imports only `error`, so
//! any module may use it.

use crate::error::{Error, Result};
use serde::{de::DeserializeOwned, Serialize};
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temp file in the same directory and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("file");
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let written = (|| {
        let mut f = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        f.write_all(bytes).map_err(|e| Error::io(&tmp, e))?;
        f.sync_all().map_err(|e| Error::io(&tmp, e))?;
        drop(f);
        std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
    })();
    if written.is_err() {
        // Leave no temp file behind (e.g. when `path` is a directory).
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

pub fn to_ron<T: Serialize>(v: &T) -> String {
    let pretty = ron::ser::PrettyConfig::new().depth_limit(3).indentor("  ".to_string());
    let mut s = ron::ser::to_string_pretty(v, pretty).expect("mimic types serialise");
    s.push('\n');
    s
}

pub fn save_ron<T: Serialize>(path: &Path, v: &T) -> Result<()> {
    write_atomic(path, to_ron(v).as_bytes())
}

/// Refuses a path that exists but is not a regular file: reading a FIFO would wait for
/// a writer forever, a device or a directory is no input file.
pub fn check_regular(path: &Path, what: &str) -> Result<()> {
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
pub fn ron_error(path: &Path, what: &str, e: &ron::error::SpannedError) -> Error {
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
pub fn lock_file(p: &Path, busy: impl FnOnce() -> String) -> Result<std::fs::File> {
    let f =
        std::fs::OpenOptions::new().create(true).truncate(false).write(true).open(p).map_err(|e| Error::io(p, e))?;
    match f.try_lock() {
        Ok(()) => Ok(f),
        Err(std::fs::TryLockError::WouldBlock) => Err(Error::input(format!("{} (it holds {})", busy(), p.display()))),
        Err(std::fs::TryLockError::Error(e)) => Err(Error::io(p, e)),
    }
}

/// Writes who holds the lock `f` (host and pid) into it, for `mimic status` on another
/// machine of a cluster; done once a run really evolves (a refused resume changes no byte).
pub fn mark_lock_owner(f: &mut std::fs::File) {
    let _ = f.set_len(0);
    let _ = writeln!(f, "{} {}", hostname().unwrap_or_else(|| "?".into()), std::process::id());
}

/// This machine's host name (Linux: /proc/sys/kernel/hostname).
pub fn hostname() -> Option<String> {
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
}
