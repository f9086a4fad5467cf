#!/usr/bin/env python3
"""Prints the kernel comparison that scripts/kernel-compare.sh measured: per genome the
fitness mean ± se under each kernel and their difference in standard errors; per agent
and cell the Table 1 / Table 2 rates under each kernel and their difference in
standard errors. A rate's se is the binomial one over its independent units — the
repetition groups of Table 1 (8 per rep and condition), the repetitions of Table 2 (a
repetition's 8 copy-trials share one demo, so they count as one unit: conservative)."""
import csv, json, math, sys

out, reps = sys.argv[1], int(sys.argv[2])
ka, kb = (sys.argv[3], sys.argv[4]) if len(sys.argv) > 4 else ("scalar", "batched")
ev = {}
for line in open(f"{out}/evals.txt"):
    kind, kernel, name, js = line.split(" ", 3)
    ev[(kind, kernel, name)] = json.loads(js)
print(f"| evaluation | {ka} mean ± se | {kb} mean ± se | difference / se |")
print("|---|---|---|---|")
for (kind, kernel, name), s in sorted(ev.items()):
    if kernel != ka:
        continue
    b = ev[(kind, kb, name)]
    d = (b["fitness_mean"] - s["fitness_mean"]) / math.hypot(s["fitness_se"], b["fitness_se"])
    print(f"| phase {kind[-1]}, {name}, {s['evaluations']} evals | {s['fitness_mean']:.4f} ± {s['fitness_se']:.4f} "
          f"| {b['fitness_mean']:.4f} ± {b['fitness_se']:.4f} | {d:+.2f} |")

def rows(path):
    return list(csv.DictReader(open(path)))

worst, n, over2 = 0.0, 0, 0
print()
print(f"| agent | table | row | cell | {ka} | {kb} | difference / se |")
print("|---|---|---|---|---|---|---|")
for a in range(4):
    for table, units in (("table1", 8 * reps), ("table2", reps)):
        s_rows, b_rows = rows(f"{out}/{table}-{ka}-agent-{a}.csv"), rows(f"{out}/{table}-{kb}-agent-{a}.csv")
        for s, b in zip(s_rows, b_rows):
            label = s.get("behaviour", "") + " " + s["condition"]
            for cell in s:
                if cell in ("behaviour", "condition") or cell.endswith(("_lo", "_hi")):
                    continue
                x, y = float(s[cell]), float(b[cell])
                p = (x + y) / 2
                se = math.sqrt(max(p * (1 - p), 1e-12) * 2 / units)
                z = (y - x) / se
                n += 1
                over2 += abs(z) > 2
                if abs(z) > abs(worst):
                    worst = z
                if cell in ("S", "S_control", "S_still"):
                    print(f"| {a} | {table} | {label.strip()} | {cell} | {x:.4f} | {y:.4f} | {z:+.2f} |")
print()
print(f"{n} cells compared (S, E and the controls; not the interval ends); the largest difference is {worst:+.2f} se; "
      f"{over2} ({100 * over2 / max(n, 1):.1f} %) beyond 2 se")
