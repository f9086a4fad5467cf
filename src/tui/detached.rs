//! Starting mimic itself as a process that outlives the lab: a run handed on at quit
//! (`evolution::detach`) or a battery finished in the background (`background::spawn`).

use mimic::{Error, Result};
use std::ffi::OsStr;
use std::fs::File;
use std::path::Path;

/// Starts this executable with `args`, in its own process group (a signal to the lab's
/// group does not reach it), stdin from /dev/null, stdout and stderr to `log` (at
/// `log_path`); `what` names the command in the error if it cannot start. Returns its pid.
pub fn spawn(args: &[&OsStr], log: File, log_path: &Path, what: &str) -> Result<u32> {
    use std::os::unix::process::CommandExt;
    use std::process::{Command, Stdio};
    let exe = std::env::current_exe().map_err(|e| Error::system(format!("cannot find the mimic executable: {e}")))?;
    let err = log.try_clone().map_err(|e| Error::io(log_path, e))?;
    let child = Command::new(exe)
        .args(args)
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(err)
        .process_group(0)
        .spawn()
        .map_err(|e| Error::system(format!("cannot start {what}: {e}")))?;
    Ok(child.id())
}
