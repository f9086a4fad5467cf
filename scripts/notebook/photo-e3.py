#!/usr/bin/env python3
"""Why the learner loses a phototaxis demonstrator: the E3 repetitions of Table 2.

One command (issue #17 item 6; docs/notebook.md, "Why phototaxis fails"):

    python3 scripts/notebook/photo-e3.py --genome saved/replications/seed-2026/batteries/agent-0.ron \\
        --config saved/replications/seed-2026/config-2.ron --seed 2027

1. runs the phototaxis battery with `--per-rep` (which repetitions are E3);
2. records every E3 repetition, and the first --successes all-success repetitions of each
   condition for contrast, with `mimic trial --social photo` (the very episodes the
   battery scores);
3. reads each demo-trial and prints, per condition and over all, for E3 and successes:
   when contact is lost, how far apart the robots are, who moved away, where the light
   is, whether the demonstrator reached the light, and what the learner senses and does.

Definitions (per demo-trial of 600 steps, robot centres; standard library only):
- the light's position is not in the CSV; it is recovered by least squares from the
  learner's (x, y, light distance) rows (exact: the residual is printed);
- "in IR reach": centre distance <= 12 cm (a 5 cm gap, where the IR table ends);
- "loss step": the first step after which the robots are never again in IR reach
  (none if they are in reach at the demo's last step);
- "gone step": the first step after which the centre distance stays > 20 cm (C-11);
- who moved away, from the loss step to the gone step: the growth of the distance,
  split into the demonstrator's motion along the learner->demonstrator line and the
  learner's motion against it (the two add up to the growth);
- "IR signal": the learner's largest IR reading > 0.2, the noise's bound (§3);
- "switch step": the first step after which the learner's --latch inter-neuron (y13 for
  seed 2026's agent 0) keeps the sign it ends the demo with (< 0: the learner has
  turned to antiphototaxis, > 0: it stays in phototaxis).
Everything needs python3 only; mimic is run under `nice -n 10` with `--threads 1`.
"""

import argparse
import csv
import math
import os
import statistics
import subprocess
import sys

CONDITIONS = ["FL", "FR", "BL", "BR"]
REACH = 12.0
FOLLOW = 20.0
NOISE = 0.2


def run(cmd):
    subprocess.run(["nice", "-n", "10"] + cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def light_position(rows):
    """Least squares for (lx, ly) from |p_i - l| = d_i (rows: x, y, d), and the rms error."""
    x0, y0, d0 = rows[0]
    a11 = a12 = a22 = b1 = b2 = 0.0
    for x, y, d in rows[1:]:
        # (x - lx)^2 + (y - ly)^2 = d^2 minus the same for row 0: linear in lx, ly.
        ax, ay = 2 * (x - x0), 2 * (y - y0)
        b = (x * x + y * y - d * d) - (x0 * x0 + y0 * y0 - d0 * d0)
        a11 += ax * ax
        a12 += ax * ay
        a22 += ay * ay
        b1 += ax * b
        b2 += ay * b
    det = a11 * a22 - a12 * a12
    lx, ly = (b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det
    rms = math.sqrt(sum((math.hypot(x - lx, y - ly) - d) ** 2 for x, y, d in rows) / len(rows))
    return lx, ly, rms


def angle_between(ax, ay, bx, by):
    """Unsigned angle between two vectors, degrees."""
    a = math.atan2(ax * by - ay * bx, ax * bx + ay * by)
    return abs(math.degrees(a))


def analyse(path, latch):
    """One repetition's demo-trial: a dict of the measures of the module docstring."""
    learner, demo = [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["segment"] != "demo":
                continue
            (learner if r["role"] == "learner" else demo).append(r)
    n = len(learner)
    num = lambda r, k: float(r[k])  # noqa: E731
    lx, ly, rms = light_position([(num(r, "x"), num(r, "y"), num(r, "distance")) for r in learner])
    dd, dl, dD, ir = [], [], [], []
    for rl, rd in zip(learner, demo):
        xl, yl, xd, yd = num(rl, "x"), num(rl, "y"), num(rd, "x"), num(rd, "y")
        dd.append(math.hypot(xd - xl, yd - yl))
        dl.append(num(rl, "distance"))
        dD.append(math.hypot(xd - lx, yd - ly))
        ir.append(max(num(rl, "ir%d" % k) for k in range(8)))
    in_reach = [d <= REACH for d in dd]
    last_in = max((i for i in range(n) if in_reach[i]), default=None)
    loss = None if last_in == n - 1 else (0 if last_in is None else last_in + 1)
    last_close = max((i for i in range(n) if dd[i] <= FOLLOW), default=None)
    gone = None if last_close == n - 1 else (0 if last_close is None else last_close + 1)
    y = [num(r, "y%d" % latch) for r in learner]
    sign = y[-1] < 0
    switch = next(i for i in range(n) if all((v < 0) == sign for v in y[i:]))
    last_signal = max((i for i in range(n) if ir[i] > NOISE), default=None)
    # The decision window, steps 10..40: the learner's mean IR per sensor, and the
    # demonstrator's bearing in the learner's frame (deg, + = left).
    win = range(10, min(40, n))
    ir_win = [statistics.mean(num(learner[t], "ir%d" % k) for t in win) for k in range(8)]
    def bearing(t):
        b = math.atan2(num(demo[t], "y") - num(learner[t], "y"), num(demo[t], "x") - num(learner[t], "x"))
        return b - num(learner[t], "theta")

    # The circular mean: 0° = ahead of the learner's heading, ±180° = behind it.
    b_win = math.degrees(math.atan2(sum(math.sin(bearing(t)) for t in win), sum(math.cos(bearing(t)) for t in win)))
    out = {
        "ir_window": ir_win,
        "bearing_window": b_win,
        "dd_window": statistics.mean(dd[t] for t in win),
        "light_rms": rms,
        "latch_end_negative": sign,
        "switch": switch,
        "dd_switch": dd[switch],
        "latch_max_before_switch": max(y[: switch + 1]),
        "last_ir_signal": last_signal,
        "loss": loss,
        "gone": gone,
        "end_dd": dd[-1],
        "d0_learner": dl[0],
        "end_learner_light": dl[-1],
        "end_demo_light": dD[-1],
        "demo_reached": next((i for i in range(n) if dD[i] < 5.0), None),
        "ir_signal_share": sum(v > NOISE for v in ir) / n,
        "inter_end": [num(learner[-1], "y%d" % k) for k in (11, 12, 13)],
        "min_learner_light": min(dl),
    }
    if loss is not None:
        i = loss
        out["dd_loss"] = dd[i]
        out["learner_light_loss"] = dl[i]
        out["demo_light_loss"] = dD[i]
        xl, yl, xd, yd = (num(learner[i], "x"), num(learner[i], "y"), num(demo[i], "x"), num(demo[i], "y"))
        # The light seen from the learner, against the demonstrator seen from it: 0° = the
        # demonstrator is on the way to the light.
        out["light_vs_demo_deg"] = angle_between(xd - xl, yd - yl, lx - xl, ly - yl)
        # The learner's IR in the 20 steps before the loss.
        w = ir[max(0, i - 20) : i]
        out["ir_before_loss"] = statistics.mean(w) if w else float("nan")
        j = gone if gone is not None and gone > i else n - 1
        by_demo = by_learner = 0.0
        for t in range(i, j):
            ux, uy = num(demo[t], "x") - num(learner[t], "x"), num(demo[t], "y") - num(learner[t], "y")
            norm = math.hypot(ux, uy) or 1.0
            ux, uy = ux / norm, uy / norm
            vdx, vdy = num(demo[t + 1], "x") - num(demo[t], "x"), num(demo[t + 1], "y") - num(demo[t], "y")
            vlx, vly = num(learner[t + 1], "x") - num(learner[t], "x"), num(learner[t + 1], "y") - num(learner[t], "y")
            by_demo += vdx * ux + vdy * uy
            by_learner -= vlx * ux + vly * uy
        tot = by_demo + by_learner
        out["demo_share"] = by_demo / tot if tot > 0 else float("nan")
        # The learner's mean wheel command around the loss (forward > 0), and its speed.
        lw = learner[max(0, i - 20) : i + 20]
        out["learner_speed_loss"] = statistics.mean((num(r, "ml") + num(r, "mr")) / 2 for r in lw)
        dw = demo[max(0, i - 20) : i + 20]
        out["demo_speed_loss"] = statistics.mean((num(r, "ml") + num(r, "mr")) / 2 for r in dw)
    return out


def fmt_dist(vals, digits=0):
    vals = [v for v in vals if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if not vals:
        return "—"
    q = statistics.quantiles(vals, n=4) if len(vals) > 1 else [vals[0]] * 3
    f = "%." + str(digits) + "f"
    return ("median " + f + " [" + f + ", " + f + "], range " + f + "–" + f + " (n %d)") % (
        q[1],
        q[0],
        q[2],
        min(vals),
        max(vals),
        len(vals),
    )


def report(label, res):
    print("## %s: %d repetitions" % (label, len(res)))
    if not res:
        return
    lost = [r for r in res if r["loss"] is not None]
    print("  lose IR reach for good: %d of %d" % (len(lost), len(res)))
    neg = sum(r["latch_end_negative"] for r in res)
    print("  latch neuron < 0 at the demo's end: %d of %d" % (neg, len(res)))
    print("  switch step:               ", fmt_dist([r["switch"] for r in res]))
    print("  centre distance at switch: ", fmt_dist([r["dd_switch"] for r in res], 1))
    print("  latch's largest value up to the switch:", fmt_dist([r["latch_max_before_switch"] for r in res], 2))
    print("  switch before the loss: %d of %d lost" % (sum(r["switch"] < r["loss"] for r in lost), len(lost)))
    print("  last IR signal step:       ", fmt_dist([r["last_ir_signal"] for r in res]))
    print("  loss step:                 ", fmt_dist([r["loss"] for r in lost]))
    print("  gone (> 20 cm for good):   ", fmt_dist([r["gone"] for r in res if r["gone"] is not None]))
    print("  centre distance at the end:", fmt_dist([r["end_dd"] for r in res], 1))
    print("  demonstrator's share of the separation (loss → gone):", fmt_dist([r.get("demo_share") for r in lost], 2))
    print("  light vs demonstrator seen from the learner at loss, deg:", fmt_dist([r.get("light_vs_demo_deg") for r in lost]))
    print("  learner–light at loss, cm: ", fmt_dist([r.get("learner_light_loss") for r in lost], 1))
    print("  demonstrator–light at loss:", fmt_dist([r.get("demo_light_loss") for r in lost], 1))
    reached = [r["demo_reached"] for r in res if r["demo_reached"] is not None]
    print("  demonstrator reaches the light (< 5 cm): %d of %d, at step %s" % (len(reached), len(res), fmt_dist(reached)))
    print("  learner's closest to the light in the demo:", fmt_dist([r["min_learner_light"] for r in res], 1))
    print("  learner–light at the demo's end:", fmt_dist([r["end_learner_light"] for r in res], 1))
    print("  learner's IR signal (> 0.2) share of demo steps:", fmt_dist([r["ir_signal_share"] for r in res], 2))
    print("  learner's mean largest IR, 20 steps before loss:", fmt_dist([r.get("ir_before_loss") for r in lost], 2))
    print("  wheel command (ml+mr)/2 ±20 steps of loss: learner", fmt_dist([r.get("learner_speed_loss") for r in lost]))
    print("                                      demonstrator", fmt_dist([r.get("demo_speed_loss") for r in lost]))
    for k in range(3):
        print("  learner's y%d at the demo's end:" % (11 + k), fmt_dist([r["inter_end"][k] for r in res], 2))
    for k in range(8):
        print("  learner's mean ir%d in steps 10-40:" % k, fmt_dist([r["ir_window"][k] for r in res], 3))
    print("  demonstrator's bearing from the learner's heading (circular mean, steps 10-40; 0 ahead, ±180 behind, + left), deg:",
          fmt_dist([r["bearing_window"] for r in res]))
    print("  centre distance, mean over steps 10-40:", fmt_dist([r["dd_window"] for r in res], 1))
    print("  light fit rms (cm): max %.2g" % max(r["light_rms"] for r in res))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--genome", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--reps", type=int, default=1000)
    ap.add_argument("--successes", type=int, default=10, help="all-success repetitions traced per condition")
    ap.add_argument("--out", default="/tmp/photo-e3", help="where the per-rep CSV and the traces go")
    ap.add_argument("--mimic", default="target/release/mimic")
    ap.add_argument("--latch", type=int, default=13, help="the learner's decision inter-neuron (11, 12 or 13)")
    ap.add_argument("--keep", action="store_true", help="keep the trace CSVs (about 1.5 MB each)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    per_rep = os.path.join(a.out, "per-rep.csv")
    common = ["--genome", a.genome, "--config", a.config, "--seed", str(a.seed)]
    run([a.mimic, "post-eval", "social"] + common + ["--reps", str(a.reps), "--behaviour", "photo", "--threads", "1",
        "--quiet", "--per-rep", per_rep])
    with open(per_rep) as f:
        reps = list(csv.DictReader(f))
    e3 = [r for r in reps if r["class"] == "E3"]
    ok = []
    for c in CONDITIONS:
        ok += [r for r in reps if r["condition"] == c and r["class"] == "none"][: a.successes]
    print("# %s, seed %d, %d reps: E3 repetitions per condition %s" % (
        a.genome, a.seed, a.reps, " ".join("%s %d" % (c, sum(r["condition"] == c for r in e3)) for c in CONDITIONS)))
    print("# E3 repetitions:", " ".join("%s/%s" % (r["condition"], r["rep"]) for r in e3))
    results = {}
    for kind, sample in (("E3", e3), ("success", ok)):
        for r in sample:
            trace = os.path.join(a.out, "trace-%s-%s.csv" % (r["condition"], r["rep"]))
            run([a.mimic, "trial"] + common + ["--social", "photo", "--condition", r["condition"], "--rep", r["rep"],
                "--csv", trace])
            res = analyse(trace, a.latch)
            if not a.keep:
                os.remove(trace)
            results.setdefault((kind, r["condition"]), []).append(res)
            results.setdefault((kind, "all"), []).append(res)
    for kind in ("E3", "success"):
        report("%s, all conditions" % kind, results.get((kind, "all"), []))
    for kind in ("E3", "success"):
        for c in CONDITIONS:
            if results.get((kind, c)):
                report("%s, %s" % (kind, c), results[(kind, c)])


if __name__ == "__main__":
    sys.exit(main())
