#!/usr/bin/env python3
"""Compare two CSVs on the columns of the OLD one (by name, as raw strings). Prints the extra new columns."""
import csv, sys
o, n = sys.argv[1], sys.argv[2]
ro = list(csv.reader(open(o))); rn = list(csv.reader(open(n)))
ho, hn = ro[0], rn[0]
missing = [c for c in ho if c not in hn]
extra = [c for c in hn if c not in ho]
idx = [hn.index(c) for c in ho if c in hn]
bad = 0
if len(ro) != len(rn): print(f"ROWS differ {len(ro)} vs {len(rn)}"); bad += 1
for i, (a, b) in enumerate(zip(ro[1:], rn[1:]), 2):
    bb = [b[j] for j in idx]
    aa = [a[k] for k, c in enumerate(ho) if c in hn]
    if aa != bb:
        bad += 1
        if bad < 5: print(f"line {i}: {aa} != {bb}")
prefix = hn[:len(ho)] == ho
print(f"{o.split('/')[-1]}: rows={len(ro)-1} shared-cols={len(idx)} missing-in-new={missing} extra-in-new={extra} old-cols-are-prefix={prefix} mismatching-rows={bad} -> {'EQUAL on shared columns' if bad==0 and not missing else 'NOT EQUAL'}")
