#!/usr/bin/env python3
"""Module cycles in src/ (issue #16: no module imports one that imports it back).

Every file is a module (src/a/b.rs and src/a/b/mod.rs are a::b). A module uses another
when a line outside comments and outside its `#[cfg(test)] mod tests` names it through
`crate::…` or `super::…` (the longest module path that exists). A parent naming its own
children is not counted (that is how a module is made of files); a child naming its
parent's items is. The top-level modules (src/x.rs, src/x/) are then checked the same
way, each taken as a whole. Prints each cycle with the lines that make it, and exits 1 if there
is one. `python3 scripts/module-cycles.py` from the repository root; .ci/run calls it.
"""
import collections
import os
import re
import sys

files = {}
for root, _, names in os.walk("src"):
    for f in names:
        if f.endswith(".rs"):
            p = os.path.join(root, f)
            mod = re.sub(r"::mod$", "", p[4:-3].replace("/", "::"))
            files["" if mod in ("main", "lib") else mod] = open(p, encoding="utf-8").read()
mods = set(files)


def resolve(path):
    parts = path.split("::")
    for i in range(len(parts), 0, -1):
        m = "::".join(parts[:i])
        if m in mods:
            return m
    return None


uses = collections.defaultdict(dict)
for m, src in files.items():
    k = src.find("#[cfg(test)]\nmod tests")
    if k >= 0:
        src = src[:k]
    parent = m.rsplit("::", 1)[0] if "::" in m else ""
    for line in src.split("\n"):
        if line.strip().startswith("//"):
            continue
        refs = re.findall(r"\bcrate::([a-z_0-9]+(?:::[a-z_0-9]+)*)", line)
        refs += [(parent + "::" + r) if parent else r for r in re.findall(r"\bsuper::([a-z_0-9]+(?:::[a-z_0-9]+)*)", line)]
        for ref in refs:
            r = resolve(ref)
            if r is None or r == m or not m or r.startswith(m + "::"):
                continue  # itself, the crate root, or a parent naming its children
            uses[m].setdefault(r, line.strip())

# Strongly connected components (Tarjan).
sys.setrecursionlimit(10000)
index, low, stack, on, cycles, n = {}, {}, [], set(), [], [0]


def visit(v):
    index[v] = low[v] = n[0]
    n[0] += 1
    stack.append(v)
    on.add(v)
    for w in uses[v]:
        if w not in index:
            visit(w)
            low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop()
            on.discard(w)
            comp.append(w)
            if w == v:
                break
        if len(comp) > 1:
            cycles.append(sorted(comp))


for v in sorted(mods):
    if v not in index:
        visit(v)
# The same for the crate's top-level modules (src/x.rs or src/x/), each taken whole.
file_uses = uses
uses = collections.defaultdict(dict)
for a, bs in file_uses.items():
    for b, line in bs.items():
        ta, tb = a.split("::")[0], b.split("::")[0]
        if ta and tb and ta != tb:
            uses["all of " + ta].setdefault("all of " + tb, f"({a} -> {b}) {line}")
index, low, stack, on = {}, {}, [], set()
for v in sorted(uses):
    if v not in index:
        visit(v)
for comp in cycles:
    print("module cycle:", " ".join(comp))
    for a in comp:
        for b, line in sorted(uses[a].items()):
            if b in comp:
                print(f"    {a} -> {b}: {line[:100]}")
if cycles:
    sys.exit(1)
print(f"module-cycles: {len(mods)} modules, no cycle")
