#!/usr/bin/env python3
"""The replications side by side, from their summary.json files (a Markdown table), and
the agent the lab opens on by the shipping rule of runs/replicate-7021-controls/PLAN.md:
across the replications, the phase-2 run whose agent passes the causal criterion in the
most conditions, ties broken by the largest minimum over the four conditions of
min(S - S_control, S - S_still, S - S_moving). Then the PLAN's loophole checks for every
run that passes in any condition: in a passed condition, phototaxis S below 0.5, or S_circle
(the probe trained against under `controls`) "much lower" than S_moving, which this script
reads as lower by 0.3 or more (fixed 2026-12-23, before the third replication's batteries ran).

    scripts/compare-replications.py saved/replications/seed-*/summary.json
"""
import json
import re
import sys
from pathlib import Path

# In the order of their directories' names (seed-7021 before seed-7021-controls), whatever
# order the shell's glob gives.
paths = sorted(sys.argv[1:], key=lambda p: Path(p).parent.name)
cols = [json.load(open(p)) for p in paths]
for c, p in zip(cols, paths):
    c["_dir"] = Path(p).parent
if not cols:
    sys.exit("usage: compare-replications.py SUMMARY.json...")


def four(v):
    return " / ".join(f"{x:.3f}" for x in v) if v is not None else "–"


def row(name, f):
    print(f"| {name} | " + " | ".join(f(c) for c in cols) + " |")


def head(c):
    fit = c.get("phase2_fitness", "paper")
    return f"seed {c['seed']}" + ("" if fit == "paper" else f" ({fit})")


print("| | " + " | ".join(head(c) for c in cols) + " |")
print("|---|" + "---|" * len(cols))
def count(c, k):
    n = c.get(k)
    if n is None:
        return "not measured"
    ci = c.get(k + "_ci")
    ci = f" [{ci[0]:.2f}, {ci[1]:.2f}]" if ci else ""
    return f"{n} of {c['phase2_runs']}{ci}"


row("phase-2 fitness", lambda c: c.get("phase2_fitness", "paper"))
row("phase 1: runs with best fitness > 0.8", lambda c: f"{c['phase1_runs_over_0_8']} of {c['phase1_runs']}")
row("phase 2: imitating runs, old rule (S − S_control ≥ 0.8 in FL FR BL BR), 95 % CI", lambda c: count(c, "phase2_runs_imitating"))
row(
    "phase 2: imitating runs, causal rule (also S − S_still ≥ 0.5, S − S_moving ≥ 0.5), 95 % CI",
    lambda c: count(c, "phase2_runs_imitating_causal"),
)
b = lambda c, k: c["best_agent"][k] if c["best_agent"] else None
row(
    "best agent (first of the batteries' ranking to pass the short-demo check, else rank 0): phase-2 run, battery rank",
    lambda c: f"run {b(c, 'run')}, rank {b(c, 'rank')}" if c["best_agent"] and "rank" in c["best_agent"] else f"run {b(c, 'run')}",
)
row("Table 1 S, F / B", lambda c: four(b(c, "table1_s")))
row("antiphototaxis S, FL / FR / BL / BR", lambda c: four(b(c, "anti_s")))
row("phototaxis S", lambda c: four(b(c, "photo_s")))
row("antiphototaxis S_control (ghost)", lambda c: four(b(c, "s_control")))
row("antiphototaxis S_still (still demonstrator)", lambda c: four(b(c, "s_still")))
row("antiphototaxis S_moving (random-walk probe)", lambda c: four(b(c, "s_moving")))
row("antiphototaxis after a 1–2-step demo", lambda c: four(b(c, "anti_s_short_demo")))


def pooled(k):
    n = sum(c["phase2_runs"] for c in cols)
    got = [c.get(k) for c in cols]
    if any(g is None for g in got):
        return "not measured"
    y = sum(got)
    z = 1.959963984540054
    p = y / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * (p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5
    lo = 0.0 if y == 0 else max(0.0, centre - half)
    hi = 1.0 if y == n else min(1.0, centre + half)
    return f"{y} of {n} [{lo:.2f}, {hi:.2f}]"


if len(cols) > 1:
    print()
    print(f"Pooled over the {len(cols)}: imitating runs, old rule {pooled('phase2_runs_imitating')}; "
          f"causal rule {pooled('phase2_runs_imitating_causal')} (Wilson 95 % intervals).")


def passes(r, i):
    s = r["anti_s"][i]
    return s - r["s_control"][i] >= 0.8 and s - r["s_still"][i] >= 0.5 and s - r["s_moving"][i] >= 0.5


def margin(r):
    return min(min(r["anti_s"][i] - r[k][i] for k in ("s_control", "s_still", "s_moving")) for i in range(4))


ranked = []
for c in cols:
    for r in c.get("runs") or []:
        if all(r.get(k) is not None for k in ("anti_s", "s_control", "s_still", "s_moving")):
            ranked.append((sum(passes(r, i) for i in range(4)), margin(r), c, r))
if ranked:
    ranked.sort(key=lambda x: (-x[0], -x[1]))
    print()
    print("By the shipping rule (causal criterion, conditions passed, then the worst margin):")
    for n, m, c, r in ranked[:3]:
        which = [cd for i, cd in enumerate(["FL", "FR", "BL", "BR"]) if passes(r, i)]
        fit = c.get("phase2_fitness", "paper")
        print(f"- seed {c['seed']} ({fit}) run {r['run']}: passes in {n} of 4 ({' '.join(which) or 'none'}), "
              f"worst margin {m:.3f}")




def learnt(c, rank):
    """The "What it learnt" sentence of battery agent `rank`'s decision table, if shipped."""
    f = c["_dir"] / "batteries" / f"decision-agent-{rank}.txt"
    if not f.is_file():
        return None
    for line in f.read_text().splitlines():
        if line.startswith("What it learnt: "):
            return line[len("What it learnt: "):]
    return None


def battery_rank(c, run):
    """The battery rank of phase-2 run `run`'s agent, if it is one of the battery agents."""
    for k in range(8):
        f = c["_dir"] / "batteries" / f"agent-{k}.ron"
        if f.is_file() and re.search(r"agent: \(\s*run: (\d+),", f.read_text()).group(1) == str(run):
            return k
    return None


lines = []
for c in cols:
    b = c.get("best_agent") or {}
    if "rank" in b and (t := learnt(c, b["rank"])):
        lines.append(f"- {head(c)}, best agent (run {b['run']}, battery rank {b['rank']}): {t}")
if ranked:
    n, m, c, r = ranked[0]
    k = battery_rank(c, r["run"])
    if k is not None and (t := learnt(c, k)):
        lines.append(f"- {head(c)}, the shipping rule's agent (run {r['run']}, battery rank {k}): {t}")
if lines:
    print()
    print("What the decision tables say (batteries/decision-agent-K.txt, 1,000 reps):")
    print("\n".join(lines))


# The PLAN's loophole checks, on every run that passes in at least one condition.
flagged = []
for n, m, c, r in ranked:
    if n == 0:
        continue
    for i, cd in enumerate(["FL", "FR", "BL", "BR"]):
        if not passes(r, i):
            continue
        why = []
        photo = (r.get("photo_s") or [None] * 4)[i]
        if photo is not None and photo < 0.5:
            why.append(f"phototaxis S {photo:.3f} < 0.5")
        circle = (r.get("s_circle") or [None] * 4)[i]
        if circle is not None and r["s_moving"][i] - circle >= 0.3:
            trained = c.get("phase2_fitness", "paper") != "paper"
            note = "recognises the trained probe?" if trained else "no probe in its training: a baseline, not a loophole"
            why.append(f"S_circle {circle:.3f} vs S_moving {r['s_moving'][i]:.3f} ({note})")
        if why:
            flagged.append(f"- {head(c)} run {r['run']} {cd}: " + "; ".join(why))
if ranked:
    print()
    print("Loophole checks (passed conditions with phototaxis S < 0.5, or S_circle ≥ 0.3 below S_moving):")
    print("\n".join(flagged) if flagged else "- none")
