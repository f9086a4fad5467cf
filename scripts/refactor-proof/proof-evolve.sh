#!/bin/bash
S="$(cd "$(dirname "$0")" && pwd)"; OLD_TREE=${OLD_TREE:?set OLD_TREE to a checkout of 73377e5 (its saved/ holds the agent files)}
set -u
TAG=$1; BIN=$2; D=/tmp/proof-$TAG/evolve; rm -rf $D; mkdir -p $D
nice -n 10 $BIN evolve --phase 1 --seed 31 --generations 5 --out $D/p1 --config $S/proof-cfg.ron --kernel batched --threads 2 --quiet > $D/p1.stdout 2> $D/p1.stderr; echo "p1 rc=$?" >> $D/log.txt
nice -n 10 $BIN evolve --phase 2 --seed 32 --generations 3 --seed-genome ${PROOF_SEED:-$OLD_TREE/saved/champions/phase1/seed-0.ron} --out $D/p2 --config $S/proof-cfg.ron --kernel batched --threads 2 --quiet > $D/p2.stdout 2> $D/p2.stderr; echo "p2 rc=$?" >> $D/log.txt
# resume p1 to 7 generations with 1 thread (thread count must not matter)
nice -n 10 $BIN evolve --resume $D/p1 --generations 7 --threads 1 --quiet > $D/p1r.stdout 2> $D/p1r.stderr; echo "p1 resume rc=$?" >> $D/log.txt
