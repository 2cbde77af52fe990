#!/usr/bin/env python3
"""Checks that the files of crates/dustagg/src/growth use each other without a cycle.

Each file's dependencies are the growth modules it names (`super::x`, `crate::growth::x`) or
whose re-exported items it imports through `use super::{...}`; test modules are ignored.
Prints the dependency list and exits 1 on a cycle.
"""
import glob
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(__file__), "..", "crates", "dustagg", "src", "growth")
sources = {os.path.basename(f)[:-3]: open(f).read() for f in glob.glob(os.path.join(root, "*.rs"))}
modules = set(sources) - {"mod"}
reexported = {}
for child, items in re.findall(r"pub use (\w+)::\{?([^;]*?)\}?;", sources.get("mod", ""), re.S):
    for item in re.findall(r"\w+", items):
        reexported[item] = child
edges = {}
for name in sorted(modules):
    code = sources[name].split("#[cfg(test)]")[0]
    deps = {m for m in re.findall(r"(?:super|crate::growth)::(\w+)", code) if m in modules}
    for group in re.findall(r"use super::\{([^}]*)\}", code) + re.findall(r"use super::(\w+);", code):
        deps |= {reexported[i] for i in re.findall(r"\w+", group) if i in reexported}
    deps.discard(name)
    edges[name] = deps
    print(f"{name:13} -> {', '.join(sorted(deps)) or '-'}")
state = {}


def cycle_from(node, path):
    state[node] = "open"
    path.append(node)
    for dep in sorted(edges[node]):
        if state.get(dep) == "open":
            return path[path.index(dep):] + [dep]
        if dep not in state:
            found = cycle_from(dep, path)
            if found:
                return found
    state[node] = "done"
    path.pop()
    return None


for name in sorted(edges):
    if name not in state:
        found = cycle_from(name, [])
        if found:
            print("import cycle among growth modules: " + " -> ".join(found))
            sys.exit(1)
print("growth modules: no import cycle")
