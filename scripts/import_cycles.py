#!/usr/bin/env python3
"""List the cycles of imports between the files of a crate (`use crate::…` and `crate::…` paths
in code, outside comments and `#[cfg(test)]` modules).

Usage: scripts/import_cycles.py crates/capsim/src [crates/capsim3d/src ...]

A path `crate::a::b::Item` names the file a/b.rs (or a/b/mod.rs), else a.rs / a/mod.rs: the
longest module prefix that is a file. Exit status 1 when a crate has a cycle (each is printed).
"""
import re
import sys
from pathlib import Path

PATH = re.compile(r"crate::((?:[a-z_][a-z0-9_]*::)*[A-Za-z_][A-Za-z0-9_]*)")
GROUP = re.compile(r"use crate::((?:[a-z_][a-z0-9_]*::)*)\{([^;]*)\};", re.S)


def module_of(src, parts):
    """The file of the longest prefix of `parts` that is a module of `src`."""
    for k in range(len(parts), 0, -1):
        base = src.joinpath(*parts[:k])
        for candidate in (base.with_suffix(".rs"), base / "mod.rs"):
            if candidate.exists():
                return candidate
    return None


def code_of(path):
    text = path.read_text()
    cut = text.find("#[cfg(test)]")
    if cut >= 0:
        text = text[:cut]
    return "\n".join(l for l in text.splitlines() if not l.lstrip().startswith("//"))


def imports(src, path):
    code = code_of(path)
    paths = [m.group(1) for m in PATH.finditer(code)]
    for m in GROUP.finditer(code):
        prefix = m.group(1)
        for item in re.split(r"[,\s]+", re.sub(r"\{[^}]*\}", "", m.group(2))):
            if item and item != "self":
                paths.append(prefix + item)
    if path.name == "mod.rs":
        # A module's re-exports of its children (`pub use child::Item;`) lead to the child.
        for child in re.findall(r"pub use ([a-z_][a-z0-9_]*)::", code):
            paths.append("::".join(path.parent.relative_to(src).parts + (child, "_")))
    found = set()
    for p in paths:
        target = module_of(src, p.split("::"))
        if target is not None and target != path:
            found.add(target)
    return found


def cycles(graph):
    """Every elementary cycle's smallest form, by depth-first search from each node."""
    seen = set()
    out = []
    def walk(start, node, trail):
        for nxt in graph.get(node, ()):
            if nxt == start:
                cycle = trail[:]
                k = cycle.index(min(cycle))
                key = tuple(cycle[k:] + cycle[:k])
                if key not in seen:
                    seen.add(key)
                    out.append(key)
            elif nxt not in trail and nxt > start:
                walk(start, nxt, trail + [nxt])
    for node in sorted(graph):
        walk(node, node, [node])
    return out


def main():
    bad = False
    for root in map(Path, sys.argv[1:]):
        files = sorted(p for p in root.rglob("*.rs"))
        graph = {str(f.relative_to(root)): sorted(str(t.relative_to(root)) for t in imports(root, f)) for f in files}
        found = cycles(graph)
        for c in found:
            print(f"{root}: " + " -> ".join(c + (c[0],)))
        print(f"{root}: {len(found)} cycle(s) between {len(files)} files")
        bad |= bool(found)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
