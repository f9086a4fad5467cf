//! Stopping a run another process evolves on this machine, as SIGTERM from a shell would:
//! the process that holds the run's lock (its pid as /proc/locks and the lock's own note
//! agree on it) gets SIGTERM, finishes the generation under way, checkpoints, records a
//! clean stop and exits 75; then SIGCONT, so that a SIGSTOPped (`stalled`) one wakes to
//! do so. The lab's Runs pane calls it after asking.

use super::status::lock_holder;
use crate::error::{Error, Result};
use crate::io::LockNote;
use std::path::Path;

/// Who evolves the run in `dir`: the pid holding its lock, and its command line (to name
/// it in a question: a whole `mimic replicate` pipeline stops with it). An error if no
/// process here holds it, or the lock's note names another process.
pub fn holder(dir: &Path) -> Result<(u32, String)> {
    let Some(pid) = lock_holder(dir).filter(|&p| p != 0) else {
        return Err(Error::input(format!("{}: no process on this machine is evolving it", dir.display())));
    };
    let note = LockNote::read(&dir.join("lock"));
    if note.pid != Some(pid) {
        return Err(Error::input(format!(
            "{}: its lock is held by pid {pid}, but its note names {}: not stopping a process it cannot be sure of",
            dir.display(),
            note.pid.map_or("no process".to_string(), |p| format!("pid {p}"))
        )));
    }
    let cmd = std::fs::read(format!("/proc/{pid}/cmdline"))
        .map(|b| {
            b.split(|&c| c == 0)
                .filter(|a| !a.is_empty())
                .map(|a| String::from_utf8_lossy(a).into_owned())
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
    let shown = match cmd.split_first() {
        Some((exe, rest)) => {
            let exe = Path::new(exe).file_name().map_or(exe.clone(), |n| n.to_string_lossy().into_owned());
            std::iter::once(exe).chain(rest.iter().cloned()).collect::<Vec<_>>().join(" ")
        }
        None => String::new(),
    };
    Ok((pid, shown))
}

/// Sends SIGTERM (then SIGCONT) to `pid` if it still holds the run's lock in `dir` (the
/// question was answered a moment after it was asked: the run may have ended or another
/// process taken it over since).
pub fn stop(dir: &Path, pid: u32) -> Result<()> {
    let (now, _) = holder(dir)?;
    if now != pid {
        return Err(Error::input(format!("{}: now evolved by pid {now}, not {pid}: not stopped", dir.display())));
    }
    #[cfg(unix)]
    {
        // SAFETY: kill(2) with a pid read from the kernel's lock table and a valid signal.
        let r = unsafe { libc::kill(pid as libc::pid_t, libc::SIGTERM) };
        if r != 0 {
            return Err(Error::system(format!("cannot signal pid {pid}: {}", std::io::Error::last_os_error())));
        }
        // SAFETY: as above.
        unsafe { libc::kill(pid as libc::pid_t, libc::SIGCONT) };
        Ok(())
    }
    #[cfg(not(unix))]
    Err(Error::system("stopping another process needs a Unix system"))
}
