#!/usr/bin/env bash
# One setting changed: phase-2 runs 0-3 of the replication (seeding genome 0, the same
# run seeds, so the same generation-0 population) under the SPEC default C-14 (every
# demo-trial 600 steps) instead of C-16 (U{300..600}). Resumable: rerun to continue.
# Usage: nohup nice -n 10 bash run.sh >> run.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")"
M=../../../bin/mimic
G=1000
SEEDS=(2525744249485380368 14977386092978084014 13261574471594197990 10276305854451717353)
for k in 0 1 2 3; do
    d=run-0$k
    if [ -f $d/run.ron ]; then
        $M evolve --resume $d --generations $G --threads 2 --quiet
    else
        $M evolve --phase 2 --seed-genome ../../seeding/seed-0.ron --seed ${SEEDS[$k]} \
            --generations $G --out $d --threads 2 --quiet
    fi
done
echo "done $(date)"
