#!/usr/bin/env python3
"""The import graph of src/: which file imports which, its circles and its floors.

Reads every .rs file under src/ (the library's modules; src/main.rs and src/cli/ are the binary and are
left out), resolves each `crate::`, `super::` and `self::` path (in `use` items, brace groups expanded,
and inline in code) to the deepest module file it names, and prints:
- the strongly connected components of more than one file (import circles),
- the floors (each file one floor above the highest file it imports, circles collapsed),
- with --dot, the graph in Graphviz form.
Exit status 1 if there is a circle. Usage: tools/import-graph.py [--dot] [SRC_DIR]
"""
import os
import re
import sys

def module_files(src):
    mods = {}
    for root, _, files in os.walk(src):
        for f in files:
            if not f.endswith(".rs"):
                continue
            path = os.path.join(root, f)
            rel = os.path.relpath(path, src)[:-3].split(os.sep)
            if rel in (["main"],) or rel[0] == "cli":
                continue
            if rel == ["lib"]:
                mod = ()
            elif rel[-1] == "mod":
                mod = tuple(rel[:-1])
            else:
                mod = tuple(rel)
            mods[mod] = path
    return mods

def strip_comments(text):
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r'"(?:\\.|[^"\\])*"', '""', text)
    return text

def expand(tree):
    """`a::{b, c::{d, e}}` -> [a::b, a::c::d, a::c::e]."""
    tree = tree.replace(" ", "").replace("\n", "")
    out = []
    depth, start, i = 0, 0, 0
    # split the top level on commas
    parts = []
    for i, ch in enumerate(tree):
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(tree[start:i])
            start = i + 1
    parts.append(tree[start:])
    for p in parts:
        if not p:
            continue
        if "{" in p:
            head, rest = p.split("{", 1)
            inner = rest[: rest.rfind("}")]
            for sub in expand(inner):
                out.append(head + sub)
        else:
            out.append(p)
    return out

def paths_of(text):
    paths = []
    for m in re.finditer(r"\buse\s+([^;]+);", text):
        paths.extend(expand(m.group(1)))
    for m in re.finditer(r"\b(?:crate|super|self)(?:::\w+)+", text):
        paths.append(m.group(0))
    return paths

def resolve(mod, is_dir_mod, path, mods):
    segs = [s for s in re.split(r"::", path.split(" as ")[0]) if s]
    if not segs:
        return None
    base = list(mod) if is_dir_mod else list(mod[:-1]) if mod else []
    if segs[0] == "crate":
        cur, segs = [], segs[1:]
    elif segs[0] in ("super", "self"):
        cur = list(mod)
        while segs and segs[0] in ("super", "self"):
            if segs[0] == "super":
                cur = cur[:-1]
            segs = segs[1:]
    elif tuple(base + [segs[0]]) in mods or (is_dir_mod and tuple(list(mod) + [segs[0]]) in mods):
        # a path from the current module's own children (`use euler::Euler;` in rotation/mod.rs)
        cur = list(mod) if is_dir_mod else base
    else:
        return None
    best = tuple(cur)
    for s in segs:
        cand = tuple(cur + [s])
        if cand in mods:
            cur.append(s)
            best = cand
        else:
            break
    return best if best in mods else None

def graph(src):
    mods = module_files(src)
    edges = {m: set() for m in mods}
    for mod, path in mods.items():
        is_dir_mod = path.endswith("mod.rs") or path.endswith("lib.rs")
        text = strip_comments(open(path, encoding="utf-8").read())
        # a module's own `#[cfg(test)] mod tests` imports do not count: tests sit above everything
        cut = re.search(r"#\[cfg\(test\)\]\s*mod\s+tests", text)
        if cut:
            text = text[: cut.start()]
        for p in paths_of(text):
            target = resolve(mod, is_dir_mod, p, mods)
            if target is not None and target != mod and target != ():
                edges[mod].add(target)
    return mods, edges

def sccs(edges):
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]
    sys.setrecursionlimit(10000)
    def visit(v):
        index[v] = low[v] = counter[0]; counter[0] += 1
        stack.append(v); on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w); low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop(); on.discard(w); comp.append(w)
                if w == v:
                    break
            out.append(comp)
    for v in edges:
        if v not in index:
            visit(v)
    return out

def name(m):
    return "::".join(m) or "lib"

def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    src = args[0] if args else os.path.join(os.path.dirname(__file__), "..", "src")
    mods, edges = graph(src)
    comps = sccs(edges)
    circles = [c for c in comps if len(c) > 1]
    if "--dot" in sys.argv:
        print("digraph imports {")
        for a in sorted(edges):
            for b in sorted(edges[a]):
                print(f'  "{name(a)}" -> "{name(b)}";')
        print("}")
        return 0
    # floors by module area: an import from area A to area B where B's floor >= A's runs back up
    print(f"{len(mods)} files, {sum(len(e) for e in edges.values())} imports")
    for c in circles:
        print(f"circle of {len(c)} files: " + ", ".join(sorted(name(m) for m in c)))
    # floors on the condensed graph
    comp_of = {m: i for i, c in enumerate(comps) for m in c}
    floor = {}
    def fl(i):
        if i in floor:
            return floor[i]
        floor[i] = 0
        below = [comp_of[w] for m in comps[i] for w in edges[m] if comp_of[w] != i]
        floor[i] = 1 + max((fl(j) for j in below), default=-1)
        return floor[i]
    for i in range(len(comps)):
        fl(i)
    by = {}
    for m in mods:
        by.setdefault(floor[comp_of[m]], []).append(name(m))
    for f in sorted(by):
        print(f"floor {f}: " + ", ".join(sorted(by[f])))
    return 1 if circles else 0

if __name__ == "__main__":
    sys.exit(main())
