#!/bin/bash
S="$(cd "$(dirname "$0")" && pwd)"; OLD_TREE=${OLD_TREE:?set OLD_TREE to a checkout of 73377e5 (its saved/ holds the agent files)}
# usage: proof-compare.sh OLD_DIR NEW_DIR  -- prints one verdict per file (union of both trees)
O=$1; N=$2
strip_seal() { sed '/^  seal: Some((/,/^  )),$/d' "$1"; }
svg_prefix() { L=$(grep -n 'opacity="0.8" fill="#FFFFFF" stroke="none"' "$1" | tail -1 | cut -d: -f1); head -n $((L-1)) "$1"; }
svg_legend_norm() { L=$(grep -n 'opacity="0.8" fill="#FFFFFF" stroke="none"' "$1" | tail -1 | cut -d: -f1); sed -n "$L,\$p" "$1" | sed 's/[0-9]\+//g' | sort; }
( cd $O && find . -type f; cd $N && find . -type f ) | sort -u | while read f; do
  if [ ! -e "$O/$f" ]; then echo "NEW-ONLY        $f"; continue; fi
  if [ ! -e "$N/$f" ]; then echo "OLD-ONLY        $f"; continue; fi
  if cmp -s "$O/$f" "$N/$f"; then echo "IDENTICAL       $f"; continue; fi
  case "$f" in
    *checkpoint.ron) diff -q <(strip_seal "$N/$f") "$O/$f" >/dev/null && echo "EQ-minus-seal   $f" || echo "UNEXPLAINED     $f";;
    *history.csv|*/histories/*.csv) h=$(head -1 "$O/$f"); [ "$h" = "generation,best,mean,worst,seconds" ] && cmp -s <(cut -d, -f1-4 "$O/$f") <(cut -d, -f1-4 "$N/$f") && echo "EQ-minus-secs   $f" || echo "UNEXPLAINED     $f";;
    */lock|./lock) [ "$(sed 's/[0-9]*$//' "$O/$f")" = "$(sed 's/[0-9]*$//' "$N/$f")" ] && echo "pid-only        $f ($(cat $O/$f) / $(cat $N/$f))" || echo "UNEXPLAINED     $f";;
    *.csv) n=$(head -1 "$O/$f" | tr ',' '\n' | wc -l); cut -d, -f1-$n "$N/$f" | cmp -s - "$O/$f" && echo "EQ-first-${n}-cols $f (+ $(head -1 "$N/$f" | cut -d, -f$((n+1))- ))" || echo "UNEXPLAINED     $f";;
    */agent-*.ron) python3 $S/proof-strip-agent.py "$N/$f" | diff -q - "$O/$f" >/dev/null && echo "EQ-minus-fields $f" || echo "UNEXPLAINED     $f";;
    *.svg) cmp -s <(svg_prefix "$O/$f") <(svg_prefix "$N/$f") && diff -q <(svg_legend_norm "$O/$f") <(svg_legend_norm "$N/$f") >/dev/null && echo "legend-geometry $f" || echo "UNEXPLAINED     $f";;
    *) echo "DIFF(see notes) $f";;
  esac
done
