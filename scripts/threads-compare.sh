#!/usr/bin/env bash
# Two threads against two processes (issue #13): a resumed copy of a run evolved G more
# generations (1) alone on 1 thread, (2) twice one after the other on 2 threads each,
# (3) twice side by side on 1 thread each. Pause anything else first (kill -STOP).
#
#   scripts/threads-compare.sh [RUN_DIR] [G] [ROUNDS] [MIMIC]
# Default RUN_DIR: the seed-2026 phase-2 run-00 from git history (commit ed322bc).
set -euo pipefail
cd "$(dirname "$0")/.."
T=$(mktemp -d)
SRC=${1:-}
if [ -z "$SRC" ]; then
  git archive ed322bc runs/replicate/phase2/run-00 | tar -x -C "$T"
  SRC=$T/runs/replicate/phase2/run-00
fi
G=${2:-20} ROUNDS=${3:-2} M=${4:-target/release/mimic}
g0=$(awk -F, 'END{print $1+1}' "$SRC/history.csv")
fresh() { rm -rf "$T/a" "$T/b"; cp -r "$SRC" "$T/a"; cp -r "$SRC" "$T/b"; }
go() { "$M" evolve --resume "$1" --generations $((g0 + G)) --threads "$2" --quiet; }
secs() { local s e; s=$(date +%s.%N); "$@"; e=$(date +%s.%N); echo "$e - $s" | bc; }
both_2() { go "$T/a" 2; go "$T/b" 2; }
side_by_side() { go "$T/a" 1 & go "$T/b" 1; wait; }
for r in $(seq "$ROUNDS"); do
  fresh; echo "round $r: one alone, 1 thread: $(secs go "$T/a" 1) s"
  fresh; echo "round $r: two one after the other, 2 threads each: $(secs both_2) s"
  fresh; echo "round $r: two side by side, 1 thread each: $(secs side_by_side) s"
done
rm -rf "$T"
