#!/bin/bash
S="$(cd "$(dirname "$0")" && pwd)"; OLD_TREE=${OLD_TREE:?set OLD_TREE to a checkout of 73377e5 (its saved/ holds the agent files)}
set -u
TAG=$1; BIN=$2; D=/tmp/proof-$TAG/replicate; rm -rf $D; mkdir -p /tmp/proof-$TAG
s=$(date +%s)
nice -n 10 $BIN replicate --out $D --seed 11 --runs 2 --runs-2 2 --generations-1 4 --generations-2 3 --seeding 1 --select-threshold 0 --check-min-s 0 --check-reps 5 --choose-reps 5 --best-agents 1 --reps 20 --sweep-max-len 3 --sweep-reps 5 --config $S/proof-cfg.ron --threads 2 --quiet > /tmp/proof-$TAG/replicate.stdout 2> /tmp/proof-$TAG/replicate.stderr
echo "replicate rc=$? $(( $(date +%s) - s )) s" > /tmp/proof-$TAG/replicate.log
