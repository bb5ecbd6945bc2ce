#!/usr/bin/env python3
"""The longest functions of the crates, outside tests: lines from `fn` to its closing brace.

Usage: scripts/function_lengths.py [--top 10] crates/*/src
"""
import re
import sys
from pathlib import Path

FN = re.compile(r"^\s*(pub(\([a-z]+\))? )?(const )?(unsafe )?fn ([a-zA-Z0-9_]+)")


def functions(path):
    lines = path.read_text().splitlines()
    cut = next((k for k, l in enumerate(lines) if l.strip() == "#[cfg(test)]"), len(lines))
    k = 0
    while k < cut:
        m = FN.match(lines[k])
        if not m:
            k += 1
            continue
        depth, start, opened = 0, k, False
        for j in range(k, len(lines)):
            code = re.sub(r'"(\\.|[^"\\])*"|//.*', "", lines[j])
            depth += code.count("{") - code.count("}")
            opened |= "{" in code
            if opened and depth <= 0:
                break
            if not opened and code.rstrip().endswith(";"):
                break
        yield (j - start + 1, f"{path}:{start + 1}", m.group(5))
        k = j + 1


def main():
    args = sys.argv[1:]
    top = 10
    if "--top" in args:
        i = args.index("--top")
        top = int(args[i + 1])
        del args[i : i + 2]
    found = [f for root in args for p in sorted(Path(root).rglob("*.rs")) for f in functions(p)]
    found.sort(reverse=True)
    for length, where, name in found[:top]:
        print(f"{length:5d}  {name}  {where}")


if __name__ == "__main__":
    main()
