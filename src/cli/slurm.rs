//! `mimic slurm replicate`: a replication as chained Slurm job arrays (see
//! `mimic::replicate::slurm`): writes replicate.ron and the sbatch scripts, and submits
//! them with `--submit`.

use super::replicate::PlanArgs;
use mimic::io::write_atomic;
use mimic::replicate::plan::Plan;
use mimic::replicate::slurm::{jobs, sbatch_args, submit_script, SlurmOptions, SLURM_DIR};
use mimic::{Error, Result};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    what: What,
}

#[derive(clap::Subcommand)]
enum What {
    /// `mimic replicate` as job arrays: phase 1, select, phase 2, choose, batteries, report.
    Replicate(ReplicateArgs),
}

#[derive(clap::Args)]
struct ReplicateArgs {
    #[command(flatten)]
    plan: PlanArgs,
    /// Slurm partition of every job.
    #[arg(long)]
    partition: Option<String>,
    /// Slurm account to charge.
    #[arg(long)]
    account: Option<String>,
    /// Cores per task; mimic runs that many threads.
    #[arg(long, default_value_t = 1)]
    cpus_per_task: u32,
    /// Most tasks of an array running at once.
    #[arg(long)]
    max_parallel: Option<u32>,
    /// Wall-time limit per task (sbatch --time), e.g. 24:00:00. A task that reaches it
    /// checkpoints and requeues itself, so runs may be longer than the limit.
    #[arg(long)]
    time: Option<String>,
    /// Memory per task (sbatch --mem), e.g. 1G.
    #[arg(long)]
    mem: Option<String>,
    /// Another #SBATCH option for every job, verbatim (repeatable), e.g. --sbatch-arg=--qos=long.
    #[arg(long = "sbatch-arg", allow_hyphen_values = true)]
    sbatch_arg: Vec<String>,
    /// Submit the chain now (sbatch --parsable, each job depending on the one before).
    #[arg(long, conflicts_with = "dry_run")]
    submit: bool,
    /// Print the scripts; write and submit nothing.
    #[arg(long)]
    dry_run: bool,
}

pub fn main(a: Args) -> Result<()> {
    match a.what {
        What::Replicate(r) => replicate(r),
    }
}

fn absolute(p: &Path) -> Result<PathBuf> {
    std::path::absolute(p).map_err(|e| Error::io(p, e))
}

fn replicate(a: ReplicateArgs) -> Result<()> {
    if a.cpus_per_task == 0 || a.cpus_per_task > 1024 {
        return Err(Error::input(format!("--cpus-per-task must be in 1..=1024, not {}", a.cpus_per_task)));
    }
    if a.max_parallel == Some(0) {
        return Err(Error::input("--max-parallel must be ≥ 1"));
    }
    let exe = std::env::current_exe()
        .and_then(|p| p.canonicalize())
        .map_err(|e| Error::system(format!("cannot find the mimic binary's path: {e}")))?;
    let out = absolute(&a.plan.out)?;
    // The logs' `#SBATCH --output=PATH` line cannot be quoted portably across Slurm
    // versions, so a path with white space is refused before anything is written.
    if out.to_string_lossy().chars().any(char::is_whitespace) {
        return Err(Error::input(format!(
            "--out {}: Slurm's #SBATCH --output line cannot hold a path with spaces; use a directory path without them",
            out.display()
        )));
    }
    let fresh = a.plan.plan()?;
    // A plan the flags get wrong is refused before anything is made, not even --out.
    fresh.check()?;
    let plan = if a.dry_run {
        fresh
    } else {
        std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
        Plan::open(&out, fresh)?
    };
    let o = SlurmOptions {
        mimic: exe,
        out: out.clone(),
        partition: a.partition,
        account: a.account,
        cpus_per_task: a.cpus_per_task,
        max_parallel: a.max_parallel,
        time: a.time,
        mem: a.mem,
        extra: a.sbatch_arg,
    };
    let js = jobs(&plan, &o);
    let dir = out.join(SLURM_DIR);
    let submit = submit_script(&js);
    if a.dry_run {
        for j in &js {
            println!("==> {} <==\n{}", dir.join(&j.file).display(), j.script);
        }
        println!("==> {} <==\n{submit}", dir.join("submit.sh").display());
        return Ok(());
    }
    let logs = dir.join("logs");
    std::fs::create_dir_all(&logs).map_err(|e| Error::io(&logs, e))?;
    for j in &js {
        write_atomic(&dir.join(&j.file), j.script.as_bytes())?;
    }
    let sub = dir.join("submit.sh");
    write_atomic(&sub, submit.as_bytes())?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let _ = std::fs::set_permissions(&sub, std::fs::Permissions::from_mode(0o755));
    }
    eprintln!("wrote {} and {} scripts in {}", out.join("replicate.ron").display(), js.len() + 1, dir.display());
    if !a.submit {
        eprintln!("submit with: {}", sub.display());
        return Ok(());
    }
    let mut prev: Option<String> = None;
    let mut record = String::new();
    for j in &js {
        let args = sbatch_args(j, prev.as_deref());
        let res = std::process::Command::new("sbatch")
            .args(&args)
            .current_dir(&dir)
            .output()
            .map_err(|e| Error::system(format!("cannot run sbatch (is Slurm installed here?): {e}")))?;
        if !res.status.success() {
            return Err(Error::system(format!(
                "sbatch {}: {}{}",
                args.join(" "),
                String::from_utf8_lossy(&res.stderr).trim(),
                if record.is_empty() { String::new() } else { format!(" (submitted so far: {})", record.trim()) }
            )));
        }
        let text = String::from_utf8_lossy(&res.stdout);
        let id = text.trim().split(';').next().unwrap_or("").to_string();
        if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
            return Err(Error::system(format!("sbatch {}: unexpected reply {:?}", args.join(" "), text.trim())));
        }
        println!("{} {id}", j.stage.name());
        record.push_str(&format!("{} {id}\n", j.stage.name()));
        prev = Some(id);
    }
    let jobs_file = dir.join("jobs.txt");
    let mut all = std::fs::read_to_string(&jobs_file).unwrap_or_default();
    all.push_str(&record);
    write_atomic(&jobs_file, all.as_bytes())
}
