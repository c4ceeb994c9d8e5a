#!/usr/bin/env python3
"""File-level import graph of the Rust workspace: which source file refers to which module
file of its own crate (`crate::a::b`, `super::x`, `self::x`, `use crate::{a, b}`; `mod x;`
declarations are not imports), and every cycle in it (strongly connected components of more
than one file). Crates cannot import each other in a circle (Cargo refuses), so the file
graph within each crate is what can have one.

usage: python3 scripts/import_cycles.py [ROOT]   (exit status 1 if there is a cycle)"""
import os, re, sys, itertools
root = sys.argv[1] if len(sys.argv) > 1 else "."
crates = {}
for dirpath, dirs, files in os.walk(root):
    if "/target" in dirpath or "/.git" in dirpath or "/fuzz/target" in dirpath:
        continue
    if "Cargo.toml" in files and os.path.isdir(os.path.join(dirpath, "src")):
        crates[dirpath] = os.path.join(dirpath, "src")
def module_files(src):
    out = {}
    for dp, ds, fs in os.walk(src):
        for f in fs:
            if f.endswith(".rs"):
                p = os.path.join(dp, f)
                rel = os.path.relpath(p, src)[:-3].split(os.sep)
                if rel[-1] in ("mod", "lib", "main"):
                    rel = rel[:-1]
                out[tuple(rel)] = p
    return out
edges = set()
for crate, src in crates.items():
    mods = module_files(src)
    for path_mod, path in mods.items():
        text = open(path).read()
        # drop comments and strings roughly
        text = re.sub(r"//[^\n]*", "", text)
        refs = set()
        for m in re.finditer(r"\b(crate|super|self)((?:::\w+)+)", text):
            head, tail = m.group(1), m.group(2).split("::")[1:]
            if head == "crate":
                base = []
            elif head == "super":
                is_dir_mod = os.path.basename(path) in ("mod.rs",)
                base = list(path_mod[:-1]) if not is_dir_mod else list(path_mod[:-1])
            else:
                base = list(path_mod)
            full = base + tail
            # the longest prefix that is a module file
            for k in range(len(full), -1, -1):
                if tuple(full[:k]) in mods:
                    tgt = mods[tuple(full[:k])]
                    if tgt != path:
                        refs.add(tgt)
                    break
        # `use super::{a, b}` groups
        for m in re.finditer(r"\b(crate|super)::\{([^}]*)\}", text):
            head = m.group(1)
            base = [] if head == "crate" else list(path_mod[:-1])
            for item in m.group(2).split(","):
                name = item.strip().split("::")[0].split(" ")[0]
                if tuple(base + [name]) in mods:
                    tgt = mods[tuple(base + [name])]
                    if tgt != path:
                        refs.add(tgt)
        for r in refs:
            edges.add((os.path.relpath(path, root), os.path.relpath(r, root)))
pairs = sorted({tuple(sorted((a, b))) for a, b in edges if (b, a) in edges})
for a, b in pairs:
    print(f"circle: {a} <-> {b}")
# longer cycles: strongly connected components
graph = {}
for a, b in edges:
    graph.setdefault(a, set()).add(b)
index = {}; low = {}; stack = []; on = set(); sccs = []; counter = [0]
sys.setrecursionlimit(10000)
def strong(v):
    index[v] = low[v] = counter[0]; counter[0] += 1; stack.append(v); on.add(v)
    for w in graph.get(v, ()):
        if w not in index:
            strong(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v: break
        if len(comp) > 1: sccs.append(sorted(comp))
for v in list(graph):
    if v not in index: strong(v)
for c in sccs:
    print("cycle of", len(c), "files:", ", ".join(c))
print(f"{len(edges)} file-level imports, {len(pairs)} mutual pairs, {len(sccs)} cycles")
sys.exit(1 if sccs else 0)
