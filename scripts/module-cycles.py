#!/usr/bin/env python3
"""Module cycles in src/ (issue #16: no module imports one that imports it back).

Every file is a module (src/a/b.rs and src/a/b/mod.rs are a::b). A module uses another
when a line outside comments and outside its `#[cfg(test)] mod tests` names it through
`crate::…` or `super::…` (the longest module path that exists), a brace `use` tree
(`use super::{a, b::{c, d}};`) counting each of its leaves. A parent that re-exports a
child's item (`pub use child::Item;`) uses that child. A parent naming its own
children is not counted (that is how a module is made of files); a child naming its
parent's items is. The top-level modules (src/x.rs, src/x/) are then checked the same
way, each taken as a whole. Prints each cycle with the lines that make it, and exits 1 if there
is one. `python3 scripts/module-cycles.py` from the repository root; .ci/run calls it.
"""
import collections
import itertools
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


def split_top(body):
    """The comma-separated items of a brace group's inside, nested groups kept whole."""
    items, depth, cur = [], 0, ""
    for c in body:
        if c == "," and depth == 0:
            items.append(cur)
            cur = ""
            continue
        depth += (c == "{") - (c == "}")
        cur += c
    return [i.strip() for i in items + [cur] if i.strip()]


def expand(path):
    """`a::{b, c::{d, e as f}}` → a::b, a::c::d, a::c::e (a `use` tree's leaves)."""
    path = re.sub(r"\s+as\s+\w+$", "", path.strip())
    k = path.find("{")
    if k < 0:
        return [path]
    prefix, inner = path[:k], path[k + 1 : path.rfind("}")]
    out = []
    for item in split_top(inner):
        for leaf in expand(item):
            out.append(prefix.rstrip(":") if leaf == "self" else prefix + leaf)
    return out


uses = collections.defaultdict(dict)
for m, src in files.items():
    k = src.find("#[cfg(test)]\nmod tests")
    if k >= 0:
        src = src[:k]
    src = "\n".join("" if l.strip().startswith("//") else l for l in src.split("\n"))
    parent = m.rsplit("::", 1)[0] if "::" in m else ""
    # Paths named in code (`crate::a::b`, `super::c`), and every leaf of a `use` tree
    # with braces (`use super::{a, b::c};`, over several lines too).
    found = [(r, line) for line in src.split("\n") for r in re.findall(r"\b((?:crate|super)::(?:super::)*[a-z_0-9]+(?:::[a-z_0-9]+)*)", line)]
    for u in re.finditer(r"\buse\s+((?:crate|super)::[^;]*?\{[^;]*);", src):
        found += [(leaf, " ".join(u.group(0).split())) for leaf in expand(u.group(1))]
    # A re-export of a child (`pub use table::TablesView;` in views/mod.rs): whoever names
    # the parent's item uses the child.
    for u in re.finditer(r"\bpub(?:\([a-z]+\))?\s+use\s+([a-z_0-9]+)::[^;]*;", src):
        if u.group(1) not in ("crate", "super", "self") and (m + "::" + u.group(1)) in mods:
            found.append(("self::" + u.group(1), " ".join(u.group(0).split())))
    for path, line in found:
        segs = path.split("::")
        if segs[0] == "self":
            uses[m].setdefault(m + "::" + segs[1], line.strip())
            continue
        if segs[0] == "crate":
            ref = "::".join(segs[1:])
        else:  # super::…, super::super::…: one module up from m for each
            n = len(segs) - len(list(itertools.dropwhile(lambda x: x == "super", segs)))
            ref = "::".join(m.split("::")[:-n] + segs[n:])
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
    edges = uses if comp[0].startswith("all of ") else file_uses
    for a in comp:
        for b, line in sorted(edges[a].items()):
            if b in comp:
                print(f"    {a} -> {b}: {line[:100]}")
if cycles:
    sys.exit(1)
print(f"module-cycles: {len(mods)} modules, no cycle")
