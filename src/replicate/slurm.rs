//! A replication as Slurm batch jobs: one sbatch script per stage (job arrays for the
//! per-run and per-agent stages), chained by dependencies. Every task is one
//! `mimic replicate --stage S --task K` call, which is idempotent and resumable, so a
//! requeued or resubmitted task continues where it stopped and a finished one does nothing.
//!
//! Stopping: 120 s before the time limit Slurm sends SIGTERM to the batch shell
//! (`--signal=B:TERM@120`); the script passes it on to mimic, which finishes the generation
//! under way, checkpoints and exits with 75 ("not done"). The script then requeues its own
//! task (`scontrol requeue`), so it runs again from the checkpoint and the jobs that wait
//! on it (`afterok`) keep waiting instead of starting on unfinished work. No Slurm library
//! is linked: the scripts read `SLURM_ARRAY_TASK_ID` and `SLURM_CPUS_PER_TASK`.

use super::pipeline::Stage;
use super::plan::Plan;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Where the scripts go, under the replication's directory.
pub const SLURM_DIR: &str = "slurm";

/// Resources and site settings of every job.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SlurmOptions {
    /// The mimic binary the jobs run (absolute).
    pub mimic: PathBuf,
    /// The replication's directory (absolute).
    pub out: PathBuf,
    /// The Slurm partition to submit to (`--partition`), if not the site's default.
    pub partition: Option<String>,
    /// The account to charge (`--account`), if not the user's default.
    pub account: Option<String>,
    /// CPUs per task (`--cpus-per-task`).
    pub cpus_per_task: u32,
    /// Most array tasks running at once (`--array=0-N%K`).
    pub max_parallel: Option<u32>,
    /// Wall-time limit per task (`--time`), e.g. `24:00:00`.
    pub time: Option<String>,
    /// Memory per node (`--mem`), e.g. `2G`.
    pub mem: Option<String>,
    /// Further `#SBATCH` options, verbatim (e.g. `--qos=long`).
    pub extra: Vec<String>,
}

/// One batch job of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Job {
    /// The stage the job runs.
    pub stage: Stage,
    /// Script file name in `DIR/slurm/`.
    pub file: String,
    /// Array tasks 0..n, or a single job.
    pub(crate) tasks: Option<u32>,
    /// The dependency on the job before it: `afterok`, or `aftercorr` (task k waits only for
    /// task k of the previous array).
    pub(crate) after: Option<&'static str>,
    /// The batch script's text.
    pub script: String,
}

/// A string as one single-quoted shell word.
pub(crate) fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn path_word(p: &Path) -> String {
    quote(&p.display().to_string())
}

/// The six jobs of a replication, in submission order.
pub fn jobs(plan: &Plan, o: &SlurmOptions) -> Vec<Job> {
    let spec: [(Stage, Option<u32>, Option<&'static str>, &str); 7] = [
        (Stage::Phase1, Some(plan.runs_1), None, "one task per phase-1 run"),
        (Stage::Select, None, Some("afterok"), "the seeding genomes from phase 1"),
        (Stage::Phase2, Some(plan.runs_2), Some("afterok"), "one task per phase-2 run"),
        (Stage::Choose, Some(plan.runs_2), Some("aftercorr"), "each phase-2 run's best agent (task k after run k)"),
        (Stage::Batteries, Some(plan.best_agents), Some("afterok"), "the full batteries, one task per best agent"),
        (
            Stage::Imitation,
            Some(plan.runs_2),
            Some("afterok"),
            "the shipping rule's test of every phase-2 run's agent, one task per run",
        ),
        (Stage::Report, None, Some("afterok"), "report/report.md from the stage files"),
    ];
    spec.iter()
        .enumerate()
        .map(|(i, &(stage, tasks, after, what))| Job {
            stage,
            file: format!("{}-{}.sbatch", i + 1, stage.name()),
            tasks,
            after,
            script: script(stage, tasks, what, o),
        })
        .collect()
}

fn script(stage: Stage, tasks: Option<u32>, what: &str, o: &SlurmOptions) -> String {
    let mut s = String::from("#!/bin/bash\n");
    let _ = writeln!(s, "# mimic replicate, stage {}: {what}.", stage.name());
    let _ = writeln!(s, "# Written by `mimic slurm replicate`; submit the chain with submit.sh (or --submit).");
    let mut sb = |line: String| {
        let _ = writeln!(s, "#SBATCH {line}");
    };
    sb(format!("--job-name=mimic-{}", stage.name()));
    let log = match tasks {
        Some(n) => {
            let limit = o.max_parallel.map(|k| format!("%{k}")).unwrap_or_default();
            sb(format!("--array=0-{}{limit}", n.saturating_sub(1)));
            "%x-%A_%a.out"
        }
        None => "%x-%j.out",
    };
    sb(format!("--cpus-per-task={}", o.cpus_per_task));
    sb("--ntasks=1".into());
    for (flag, v) in [("partition", &o.partition), ("account", &o.account), ("time", &o.time), ("mem", &o.mem)] {
        if let Some(v) = v {
            sb(format!("--{flag}={v}"));
        }
    }
    sb(format!("--output={}", o.out.join(SLURM_DIR).join("logs").join(log).display()));
    sb("--open-mode=append".into());
    sb("--signal=B:TERM@120".into());
    sb("--requeue".into());
    for e in &o.extra {
        sb(e.clone());
    }
    let task = if tasks.is_some() {
        "TASK=\"${SLURM_ARRAY_TASK_ID:?this script is a job array: submit it with sbatch}\"\nset -- --task \"$TASK\"\n"
    } else {
        "TASK=-\nset --\n"
    };
    let _ = write!(
        s,
        r#"
# SIGTERM (sent to this shell 120 s before the time limit, or on preemption) is passed on to
# mimic, which finishes the generation under way, checkpoints and exits with 75. Exit 75 is
# "not done": the task requeues itself and resumes from its checkpoint, and the jobs that
# wait on it (afterok) keep waiting. A finished task run again does nothing.
MIMIC={mimic}
OUT={out}
{task}THREADS="${{SLURM_CPUS_PER_TASK:-1}}"
echo "mimic: stage {stage} task $TASK, job ${{SLURM_JOB_ID:-?}} on $(hostname), start $(date -Is), restart ${{SLURM_RESTART_COUNT:-0}}"
"$MIMIC" replicate --out "$OUT" --stage {stage} "$@" --threads "$THREADS" &
child=$!
trap 'echo "mimic: SIGTERM, passing it on"; kill -TERM "$child" 2>/dev/null' TERM
# `wait` returns early when the trap runs: wait again until mimic has exited.
while :; do
    wait "$child"
    rc=$?
    kill -0 "$child" 2>/dev/null || break
done
echo "mimic: stage {stage} task $TASK exit $rc at $(date -Is)"
case "$rc" in
    75 | 130 | 143)
        # Stopped at a checkpoint (75), or by a second signal / before the handler (130, 143):
        # run again later from the last checkpoint.
        # An array task by its array id: the plain job id of the last task is also the
        # whole array's, and `scontrol requeue` of that requeues every task.
        if [ -n "${{SLURM_ARRAY_JOB_ID:-}}" ]; then me="${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}}"; else me="${{SLURM_JOB_ID:-}}"; fi
        if [ -n "$me" ] && scontrol requeue "$me"; then
            echo "mimic: requeued job $me"
        else
            echo "mimic: could not requeue; resubmit (finished tasks do nothing)"
        fi
        exit 75
        ;;
esac
exit "$rc"
"#,
        mimic = path_word(&o.mimic),
        out = path_word(&o.out),
        stage = stage.name(),
    );
    s
}

/// `submit.sh`: the chain submitted by hand (what `--submit` does).
pub fn submit_script(jobs: &[Job]) -> String {
    let mut s = String::from(
        "#!/bin/bash\n# Submits the replication's jobs in order, each depending on the one before.\n\
         # Safe to run again: finished tasks exit at once.\nset -euo pipefail\ncd \"$(dirname \"$0\")\"\nprev=\n",
    );
    for j in jobs {
        let dep = match j.after {
            Some(kind) => format!("--dependency={kind}:$prev --kill-on-invalid-dep=yes "),
            None => String::new(),
        };
        let _ = writeln!(s, "id=$(sbatch --parsable {dep}{})", j.file);
        let _ = writeln!(s, "prev=${{id%%;*}}\necho \"{} $prev\" | tee -a jobs.txt", j.stage.name());
    }
    s
}

/// The sbatch arguments of job `i`, given the id of the job before it.
pub fn sbatch_args(job: &Job, prev: Option<&str>) -> Vec<String> {
    let mut v = vec!["--parsable".to_string()];
    if let (Some(kind), Some(id)) = (job.after, prev) {
        v.push(format!("--dependency={kind}:{id}"));
        v.push("--kill-on-invalid-dep=yes".into());
    }
    v.push(job.file.clone());
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_and_arrays() {
        assert_eq!(quote("a'b c"), r"'a'\''b c'");
        let plan = test_plan();
        let o = SlurmOptions {
            mimic: "/opt/mimic".into(),
            out: "/scratch/rep".into(),
            cpus_per_task: 4,
            max_parallel: Some(3),
            partition: Some("long".into()),
            ..Default::default()
        };
        let j = jobs(&plan, &o);
        assert_eq!(j.len(), 7);
        assert_eq!(j[5].file, "6-imitation.sbatch");
        assert!(j[5].script.contains("#SBATCH --array=0-11%3\n"), "one task per phase-2 run: {}", j[5].script);
        assert!(j[0].script.contains("#SBATCH --array=0-11%3\n"), "{}", j[0].script);
        assert!(j[0].script.contains("#SBATCH --partition=long\n"));
        assert!(j[0].script.contains("--signal=B:TERM@120"));
        assert!(j[1].tasks.is_none() && !j[1].script.contains("--array"));
        assert_eq!(j[3].after, Some("aftercorr"));
        assert_eq!(
            sbatch_args(&j[2], Some("17")),
            ["--parsable", "--dependency=afterok:17", "--kill-on-invalid-dep=yes", "3-phase2.sbatch"]
        );
        assert!(submit_script(&j).contains("sbatch --parsable --dependency=aftercorr:$prev"));
    }

    fn test_plan() -> Plan {
        Plan {
            format: 1,
            mimic_version: "0".into(),
            seed: 1,
            runs_1: 12,
            generations_1: 10,
            seeding: 3,
            select_threshold: 0.8,
            check_reps: 1,
            check_min_s: 0.9,
            runs_2: 12,
            generations_2: 10,
            choose_reps: 1,
            choose_by: Default::default(),
            best_agents: 4,
            final_reps: 1,
            sweep_max_len: 3,
            sweep_reps: 1,
            chunk: 5,
            config: Default::default(),
            config_2: None,
            phase1_from: None,
        }
    }
}
