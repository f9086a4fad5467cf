#!/usr/bin/env bash
# A real single-node Slurm, and a small replication through it: `mimic slurm replicate
# --submit` must give exactly the files `mimic replicate` gives on one machine (all stage
# files byte for byte; only the timing columns and the wall-time line may differ). One
# phase-1 task is also sent SIGTERM mid-run, the way Slurm warns a task before its time
# limit, and must requeue itself and still give the same files.
#
# Installs Debian's slurmctld, slurmd, slurm-client and munge (root or sudo), writes a
# slurm.conf for localhost (no cgroups, no systemd: the daemons are started by hand on
# their own ports and stopped at the end). Exit 0: identical; 1: a difference or a
# failure; 77: skipped (Slurm cannot be installed or started here, e.g. no root).
#
#   scripts/slurm-test.sh [path/to/mimic]      (default: target/release/mimic, built if missing)
#   KEEP=1 scripts/slurm-test.sh               keep the daemons and the work directory
set -uo pipefail
cd "$(dirname "$0")/.."
t_start=$(date +%s)
skip() { echo "slurm-test: SKIP: $*" >&2; exit 77; }
fail() { echo "slurm-test: FAIL: $*" >&2; exit 1; }
say() { echo "slurm-test: $*" >&2; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then SUDO="sudo"; else skip "needs root or passwordless sudo"; fi
fi

# --- the binary --------------------------------------------------------------------------
MIMIC="${1:-target/release/mimic}"
if [ ! -x "$MIMIC" ]; then
    say "building $MIMIC"
    cargo build --release -q || fail "cargo build --release"
fi
MIMIC="$(realpath "$MIMIC")"

# --- Slurm and munge -----------------------------------------------------------------------
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null \
    || ! command -v munged >/dev/null; then
    command -v apt-get >/dev/null || skip "Slurm is not installed and there is no apt-get"
    say "installing slurmctld slurmd slurm-client munge"
    { $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends \
        slurmctld slurmd slurm-client munge; } >/tmp/slurm-test-apt.log 2>&1 \
        || skip "apt-get could not install Slurm (see /tmp/slurm-test-apt.log)"
fi


W="$(mktemp -d /tmp/mimic-slurm-test.XXXXXX)"
chmod 755 "$W"
mkdir -p "$W/etc" "$W/state" "$W/spool" "$W/log" "$W/run"
STARTED=()
cleanup() {
    if [ "${KEEP:-0}" = 1 ]; then
        say "KEEP=1: daemons (pids ${STARTED[*]:-none}) and $W are left; SLURM_CONF=$W/etc/slurm.conf"
        return
    fi
    for pid in "${STARTED[@]}"; do $SUDO kill "$pid" 2>/dev/null; done
    sleep 1
    rm -rf "$W"
}
trap cleanup EXIT

# munged: use a running one, else start our own (it needs a key and runs as user munge).
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    if [ ! -s /etc/munge/munge.key ]; then
        $SUDO mungekey --create 2>/dev/null || $SUDO /usr/sbin/create-munge-key -f >/dev/null 2>&1 \
            || skip "cannot create /etc/munge/munge.key"
        $SUDO chown munge:munge /etc/munge/munge.key && $SUDO chmod 400 /etc/munge/munge.key
    fi
    $SUDO mkdir -p /run/munge /var/log/munge /var/lib/munge
    $SUDO chown munge:munge /run/munge /var/log/munge /var/lib/munge
    $SUDO runuser -u munge -- /usr/sbin/munged || skip "munged does not start"
    sleep 1
    STARTED+=("$($SUDO cat /run/munge/munged.pid)")
    munge -n | unmunge >/dev/null || skip "munge does not work"
fi

CPUS=2
[ "$(nproc)" -lt 2 ] && CPUS="$(nproc)"
export SLURM_CONF="$W/etc/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=mimictest
SlurmctldHost=localhost
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/run/slurmctld.pid
SlurmdPidFile=$W/run/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=3600
# A requeued job may start again after cred_expire seconds (default 120): short, for the test.
AuthInfo=cred_expire=10
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
$SUDO slurmctld -f "$SLURM_CONF" || skip "slurmctld does not start (see $W/log/slurmctld.log)"
$SUDO slurmd -f "$SLURM_CONF" -N localhost || skip "slurmd does not start (see $W/log/slurmd.log)"
sleep 2
STARTED+=("$(cat "$W/run/slurmctld.pid")" "$(cat "$W/run/slurmd.pid")")
for _ in $(seq 30); do
    sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && break
    sleep 1
done
sinfo -h -o %t | grep -qE '^(idle|mix|alloc)' || skip "the node does not come up: $(sinfo -h 2>&1) (see $W/log/)"
say "slurm up ($(sinfo --version)): $(sinfo -h -o '%P %D %t %c cpus')"

# --- the replication, both ways ------------------------------------------------------------
PLAN=(--runs 2 --generations-1 3 --runs-2 2 --generations-2 2 --seeding 2 --best-agents 2
    --select-threshold 0 --check-min-s 0 --check-reps 2 --choose-reps 2 --reps 2 --sweep-reps 2
    --sweep-max-len 3 --seed 7)
t0=$(date +%s)
"$MIMIC" replicate --out "$W/local" "${PLAN[@]}" --threads 2 --quiet || fail "one-machine replicate"
t_local=$(($(date +%s) - t0))
say "one machine: ${t_local}s"

t0=$(date +%s)
"$MIMIC" slurm replicate --out "$W/slurm" "${PLAN[@]}" --cpus-per-task 1 --max-parallel 2 --time 10 --submit \
    >"$W/jobs" || fail "mimic slurm replicate --submit"
cat "$W/jobs" >&2
P1=$(awk '$1=="phase1"{print $2}' "$W/jobs")
REPORT=$(awk '$1=="report"{print $2}' "$W/jobs")

# SIGTERM to the batch shell of phase-1 task 1 once it has a generation done (what
# --signal=B:TERM@120 does before the time limit): it must checkpoint and requeue itself.
for _ in $(seq 120); do
    [ -s "$W/slurm/phase1/run-01/history.csv" ] && [ "$(wc -l <"$W/slurm/phase1/run-01/history.csv")" -ge 2 ] && break
    sleep 0.5
done
if squeue -h -j "${P1}_1" -o %T 2>/dev/null | grep -q RUNNING; then
    scancel --batch --signal=TERM "${P1}_1" && say "sent SIGTERM to phase-1 task 1 (job ${P1}_1)"
else
    say "phase-1 task 1 finished before it could be signalled; the requeue path is not exercised"
fi

# Wait for the chain (squeue empties) with a timeout.
deadline=$(($(date +%s) + ${SLURM_TEST_TIMEOUT:-900}))
while [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do
    [ "$(date +%s)" -gt "$deadline" ] && { squeue >&2; fail "timeout waiting for the jobs"; }
    sleep 2
done
t_slurm=$(($(date +%s) - t0))
say "slurm chain: ${t_slurm}s"
for f in "$W"/slurm/slurm/logs/*.out; do echo "--- $(basename "$f")"; grep '^mimic:' "$f"; done >&2
state=$(scontrol show job "$REPORT" 2>/dev/null | grep -o 'JobState=[A-Z]*')
[ "$state" = "JobState=COMPLETED" ] || fail "report job $REPORT: $state (logs in $W/slurm/slurm/logs)"
restarts=$(scontrol show job "${P1}_1" 2>/dev/null | grep -o 'Restarts=[0-9]*')
say "phase-1 task 1: $restarts"

# --- compare -----------------------------------------------------------------------------
norm() { # a file without its timings
    case "$1" in
    *history.csv | */histories/*.csv) cut -d, -f1-4 "$1" ;;
    */report.md) grep -v '^Evaluation time' "$1" ;;
    *) cat "$1" ;;
    esac
}
diffs=0
n=0
while IFS= read -r rel; do
    n=$((n + 1))
    if [ ! -f "$W/slurm/$rel" ]; then
        say "missing under slurm: $rel"; diffs=$((diffs + 1)); continue
    fi
    if ! cmp -s <(norm "$W/local/$rel") <(norm "$W/slurm/$rel"); then
        say "differs: $rel"; diffs=$((diffs + 1))
    fi
done < <(cd "$W/local" && find . -type f ! -name lock | sort)
extra=$(cd "$W/slurm" && find . -type f ! -name lock ! -path './slurm/*' | sort | comm -13 <(cd "$W/local" && find . -type f ! -name lock | sort) -)
[ -n "$extra" ] && { say "only under slurm: $extra"; diffs=$((diffs + 1)); }
[ "$diffs" -eq 0 ] || fail "$diffs differences between one machine and Slurm ($n files)"
say "identical: $n files (checkpoints, best.ron, selection.ron, agent.ron, batteries/*.ron, report …)"
say "OK in $(($(date +%s) - t_start))s (one machine ${t_local}s, slurm chain ${t_slurm}s)"
