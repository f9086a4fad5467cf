#!/bin/bash
S="$(cd "$(dirname "$0")" && pwd)"; OLD_TREE=${OLD_TREE:?set OLD_TREE to a checkout of 73377e5 (its saved/ holds the agent files)}
# Mechanical checks of the files proof-compare.sh marks "DIFF(see notes)".
S=$S; O=/tmp/proof-old; N=/tmp/proof-new
for w in replicate replicate-scalar replicate-t1; do
  python3 $S/proof-report-revert.py $N/$w/report/report.md | cmp -s - $O/$w/report/report.md && echo "OK $w/report/report.md == old after reverting 321b40a aa9cd04 23fa200 fe08f4e 9259e87 f743007 5b82e02 437dcae" || echo "FAIL $w/report/report.md"
done
for f in $O/posteval/*.stdout $O/merge/*.stdout; do r=${f#$O/}; python3 $S/proof-report-revert.py $N/$r | cmp -s - $f && echo "OK $r == old after removing interval lines (f743007) and S_still (5b82e02)" || echo "FAIL $r"; done
for f in $O/trial/*.out; do r=${f#$O/}; sed 's#/tmp/proof-new/#/tmp/proof-old/#' $N/$r | cmp -s - $f && echo "OK $r == old except the output path (/tmp/proof-new vs /tmp/proof-old)" || echo "FAIL $r"; done
for f in $O/eval/*; do r=${f#$O/}; m() { sed -E 's/[0-9.]+ s\)/T s)/; s/"seconds": [0-9.]+/"seconds": T/' "$1"; }; cmp -s <(m $f) <(m $N/$r) && echo "OK $r == old except seconds" || echo "FAIL $r"; done
for f in $O/merge/*-part*.ron; do r=${f#$O/}; python3 $S/proof-strip-agent.py $N/$r | python3 -c "
import re,sys; t=sys.stdin.read(); t=re.sub(r'(?ms)^    still: \[\n.*?^    \],\n','',t); sys.stdout.write(t)" | cmp -s - $f && echo "OK $r == old after removing runs/reps+sq sums (f743007) and the still: counts (5b82e02)" || echo "FAIL $r"; done
m() { sed -E 's/ [0-9.]+ s$/ T s/' "$1"; }; cmp -s <(m $O/posteval/log.txt | sed 's/^old/X/') <(m $N/posteval/log.txt | sed 's/^new/X/') && echo "OK posteval/log.txt (my timing log) == old except tag and seconds" || echo "FAIL posteval/log.txt"
