#!/bin/bash
S="$(cd "$(dirname "$0")" && pwd)"; OLD_TREE=${OLD_TREE:?set OLD_TREE to a checkout of 73377e5 (its saved/ holds the agent files)}
# usage: proof-posteval.sh TAG BIN
set -u
TAG=$1; BIN=$2; D=/tmp/proof-$TAG/posteval; mkdir -p $D
G=${PROOF_AGENT:-$OLD_TREE/saved/champions/phase2/agent-0.ron}
for K in batched scalar; do
  for T in individual social social-control sweep; do
    case $T in
      individual) CMD="post-eval individual";;
      social) CMD="post-eval social";;
      social-control) CMD="post-eval social --control";;
      sweep) CMD="post-eval sweep";;
    esac
    start=$(date +%s.%N)
    nice -n 10 $BIN $CMD --genome $G --reps 200 --seed 2027 --threads 2 --kernel $K --quiet --csv $D/$T-$K.csv > $D/$T-$K.stdout 2> $D/$T-$K.stderr
    echo "$TAG $T $K rc=$? $(echo "$(date +%s.%N) - $start" | bc) s" >> $D/log.txt
  done
done
