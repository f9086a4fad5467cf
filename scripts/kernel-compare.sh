#!/usr/bin/env bash
# Two kernels are one model: fitness means over fresh evaluations and Tables 1 and 2
# of the four shipped agents, under two --kernel values side by side with the
# difference in standard errors (scripts/kernel-compare.py prints the table).
#
#   scripts/kernel-compare.sh [MIMIC] [OUT_DIR]      (defaults: target/release/mimic, /tmp/kernel-compare)
#   KERNELS="batched batched-f32" scripts/kernel-compare.sh     (default: "scalar batched")
#
# Under the scalar kernel the batteries must also equal the shipped CSVs byte for byte
# (saved/replications/seed-2026/batteries, seed 2027): the batched engine keeps the old bits.
set -euo pipefail
cd "$(dirname "$0")/.."
M=${1:-target/release/mimic}
OUT=${2:-/tmp/kernel-compare}
EVALS=${EVALS:-100}
REPS=${REPS:-1000}
KERNELS=${KERNELS:-scalar batched}
mkdir -p "$OUT"
# A random genome (69 genes, uniform, Python's seed 1).
python3 - "$OUT/random.ron" <<'PY'
import random, sys
r = random.Random(1)
genes = ",\n".join(f"    {r.random()!r}" for _ in range(69))
open(sys.argv[1], "w").write(f"(\n  genes: [\n{genes}\n  ],\n  note: \"uniform random genes (Python random, seed 1)\",\n)\n")
PY
for k in $KERNELS; do
  for g in "$OUT/random.ron" saved/replications/seed-2026/champions/phase1/seed-0.ron saved/replications/seed-2026/champions/phase1/seed-1.ron saved/replications/seed-2026/champions/phase1/seed-2.ron saved/replications/seed-2026/champions/phase2/agent-0.ron; do
    echo "eval1 $k $(basename "$g" .ron) $("$M" eval --phase 1 --genome "$g" --reps "$EVALS" --kernel "$k" --json)"
  done
  echo "eval2 $k agent-0 $("$M" eval --phase 2 --genome saved/replications/seed-2026/batteries/agent-0.ron --reps "$EVALS" --kernel "$k" --json)"
  for a in 0 1 2 3; do
    "$M" post-eval individual --genome saved/replications/seed-2026/batteries/agent-$a.ron --reps "$REPS" --seed 2027 --kernel "$k" --quiet --csv "$OUT/table1-$k-agent-$a.csv" > /dev/null
    "$M" post-eval social --genome saved/replications/seed-2026/batteries/agent-$a.ron --behaviour both --control --reps "$REPS" --seed 2027 --kernel "$k" --quiet --csv "$OUT/table2-$k-agent-$a.csv" > /dev/null
  done
done > "$OUT/evals.txt"
if [ "$REPS" = 1000 ] && [ "${KERNELS%% *}" = scalar ]; then
  for a in 0 1 2 3; do
    for t in table1 table2; do
      if cmp -s "$OUT/$t-scalar-agent-$a.csv" "saved/replications/seed-2026/batteries/$t-agent-$a.csv"; then
        echo "scalar $t agent-$a: the shipped CSV, byte for byte"
      else
        echo "scalar $t agent-$a: DIFFERS from saved/replications/seed-2026/batteries/$t-agent-$a.csv"
      fi
    done
  done
fi
python3 scripts/kernel-compare.py "$OUT" "$REPS" $KERNELS
