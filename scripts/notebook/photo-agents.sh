#!/usr/bin/env bash
# Phototaxis S and E3 of every agent the two replications chose (issue #17 item 6;
# docs/notebook.md, "Why phototaxis fails: the E3 repetitions"):
#   - seed 2026, at each phase-2 length (1,000, 2,000, 3,000 = shipped, 4,000 generations):
#     the 12 runs' chosen agents and the 4 battery agents, from commit ed322bc's
#     runs/replicate/ (earlier/generations-2000-G/{agents,batteries}/ and, for 4,000,
#     phase2/run-NN/agent.ron and batteries/), at the shipped battery seed 2027;
#   - seed 7021: the runs' agents of imitation/run-NN.ron and batteries/agent-K.ron, at
#     its seed 7022.
# One line per agent: label, photo S FL FR BL BR, E3 FL FR BL BR, mean S, mean E3.
# Usage: scripts/notebook/photo-agents.sh [REPS (default 1000)] [what: all|2026|7021 (default all)]
# Runs `mimic post-eval social --behaviour photo` under nice -n 10 with --threads 1
# (about 3 s per agent at 1,000 reps).
set -euo pipefail
cd "$(dirname "$0")/../.."
REPS=${1:-1000}
WHAT=${2:-all}
MIMIC=${MIMIC:-target/release/mimic}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

one() { # label genome config seed
  nice -n 10 "$MIMIC" post-eval social --genome "$2" --config "$3" --seed "$4" --reps "$REPS" \
    --behaviour photo --threads 1 --quiet --csv "$TMP/t.csv" >/dev/null
  awk -F, -v label="$1" 'NR > 1 { s[NR-1] = $3; e[NR-1] = $4; ms += $3; me += $4 }
    END { printf "%-34s S %.3f %.3f %.3f %.3f  E3 %.3f %.3f %.3f %.3f  mean S %.3f E3 %.3f\n",
          label, s[1], s[2], s[3], s[4], e[1], e[2], e[3], e[4], ms / 4, me / 4 }' "$TMP/t.csv"
}

echo "# photo battery, $REPS reps"
if [ "$WHAT" != 7021 ]; then
  git archive ed322bc runs/replicate/batteries runs/replicate/earlier \
    $(for r in 00 01 02 03 04 05 06 07 08 09 10 11; do echo runs/replicate/phase2/run-$r/agent.ron; done) |
    tar -x -C "$TMP"
  R=$TMP/runs/replicate
  C=saved/replications/seed-2026/config-2.ron
  for g in 1000 2000 3000; do
    for k in 0 1 2 3; do one "2026 g$g battery agent-$k" "$R/earlier/generations-2000-$g/batteries/agent-$k.ron" "$C" 2027; done
    for r in 00 01 02 03 04 05 06 07 08 09 10 11; do
      one "2026 g$g run-$r" "$R/earlier/generations-2000-$g/agents/run-$r.ron" "$C" 2027
    done
  done
  for k in 0 1 2 3; do one "2026 g4000 battery agent-$k" "$R/batteries/agent-$k.ron" "$C" 2027; done
  for r in 00 01 02 03 04 05 06 07 08 09 10 11; do one "2026 g4000 run-$r" "$R/phase2/run-$r/agent.ron" "$C" 2027; done
fi
if [ "$WHAT" != 2026 ]; then
  D=saved/replications/seed-7021
  for k in 0 1 2 3; do one "7021 battery agent-$k" "$D/batteries/agent-$k.ron" "$D/config-2.ron" 7022; done
  for r in 00 01 02 03 04 05 06 07 08 09 10 11; do
    # The run's chosen agent: the genome inside imitation/run-NN.ron (the shipping rule's
    # record of it), written out as a plain genome file.
    python3 -c 'import re, sys; t = open(sys.argv[1]).read()
print("[" + re.search(r"genes: \[([^\]]*)\]", t).group(1) + "]")' "$D/imitation/run-$r.ron" >"$TMP/run-$r.ron"
    one "7021 run-$r" "$TMP/run-$r.ron" "$D/config-2.ron" 7022
  done
fi
