#!/usr/bin/env python3
"""The exports read in Python (issue #28; CI runs it after `cargo test`, with NumPy from pip).

    python3 scripts/export-check.py MIMIC_BINARY

Exports a shipped agent as JSON and NPZ and records a 3-robot trial as CSV and NPZ (in a
temp directory), then checks with json.load and numpy.load: the names and shapes of
docs/export.md, the NPZ's numbers against the JSON's, and values against the CSV's.
Prints one line and exits 0, or names what is wrong and exits 1.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy

mimic = os.path.abspath(sys.argv[1])
agent = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                     "saved/replications/seed-7021/champions/phase2/agent-1.ron")


def run(*args):
    subprocess.run([mimic, *args], check=True, stderr=subprocess.DEVNULL)


def check(ok, what):
    if not ok:
        sys.exit(f"export-check: FAILED: {what}")


with tempfile.TemporaryDirectory() as tmp:
    j, z, c, t = (os.path.join(tmp, n) for n in ("a.json", "a.npz", "t.csv", "t.npz"))
    run("export", "--genome", agent, "--format", "json", "--out", j)
    run("export", "--genome", agent, "--format", "npz", "--out", z)
    run("trial", "--genome", agent, "--robots", "3", "--seed", "7", "--csv", c, "--npz", t)

    doc = json.load(open(j))
    check(doc["format_version"] == 1, "format_version")
    check(len(doc["genome"]["genes"]) == 69, "69 genes")
    w = numpy.array(doc["controller"]["weights"]["matrix"])
    check(w.shape == (16, 16), f"weights {w.shape}")

    a = numpy.load(z)
    check(a["weights"].shape == (16, 16) and numpy.array_equal(a["weights"], w), "NPZ weights = JSON matrix")
    check(a["genes"].shape == (69,) and list(a["genes"]) == doc["genome"]["genes"], "NPZ genes = JSON genes")
    check(list(a["tau"]) == [n["tau_s"] for n in doc["controller"]["neuron"]], "NPZ tau = JSON tau_s")
    check(json.loads(str(a["controller_json"]))["controller"] == doc["controller"], "controller_json")

    tr = numpy.load(t)
    steps = tr["step"].shape[0]
    shapes = {"pose": (steps, 3, 3), "ir": (steps, 3, 8), "light": (steps, 3, 2), "sound": (steps, 3),
              "neurons": (steps, 3, 16), "motors": (steps, 3, 2), "distance": (steps,), "tone": (steps,)}
    for name, shape in shapes.items():
        check(tr[name].shape == shape, f"{name}: {tr[name].shape}, not {shape}")
    rows = list(csv.DictReader(open(c)))
    check(len(rows) == 3 * steps, f"{len(rows)} CSV rows for {steps} records of 3 robots")
    k = steps // 2
    row = rows[3 * k + 1]  # record k, robot 1
    check(int(row["step"]) == tr["step"][k], "step")
    check(float(row["y14"]) == tr["neurons"][k, 1, 14], f"y14 {row['y14']} vs {tr['neurons'][k, 1, 14]!r}")
    check(float(row["x"]) == tr["pose"][k, 1, 0], "x")
    check(float(row["ir3"]) == tr["ir"][k, 1, 3], "ir3")
    check(float(row["mr"]) == tr["motors"][k, 1, 1], "mr")
    print(f"export-check: JSON, controller NPZ and a {steps}-record trial NPZ read with numpy "
          f"{numpy.__version__}: shapes and values as the CSV and the JSON ({tr['verdict']})")
