#!/usr/bin/env python3
"""Compare two `capsim reproduce` output directories number by number.

Usage: scripts/compare_reports.py OLD_DIR NEW_DIR [--rtol 1e-9] [--atol 1e-14]

Every CSV cell, every number in the SVG figures (the plotted data) and every number of
report.md outside its provenance and wall times is compared; two numbers agree when
|a - b| <= rtol * max(|a|, |b|) + atol. Differences are listed with their file, row and column
(or line). Text cells must be identical. Exit status 1 when anything differs.
"""
import csv
import math
import re
import sys
from pathlib import Path

NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def as_float(text):
    try:
        return float(text)
    except ValueError:
        return None


ATOL = 1e-14

# report.md lines that carry the provenance or the wall times, not results (with the whole
# section of the items' wall times).
PROVENANCE = re.compile(r"commit|computed in|wall time", re.I)
TIMES_SECTION = "## Cost of each item"


def close(a, b, rtol):
    if math.isnan(a) and math.isnan(b):
        return True
    return abs(a - b) <= rtol * max(abs(a), abs(b)) + ATOL


def compare_csv(old, new, rtol):
    """Cells compared by column name; added or removed columns are listed."""
    out = []
    def rows(path):
        return list(csv.DictReader(l for l in path.open() if not l.startswith("#")))
    a = rows(old)
    b = rows(new)
    ca = list(a[0].keys()) if a else []
    cb = list(b[0].keys()) if b else []
    for c in cb:
        if c not in ca:
            out.append(f"{old.name}: new column {c}")
    for c in ca:
        if c not in cb:
            out.append(f"{old.name}: column {c} removed")
    if len(a) != len(b):
        out.append(f"{old.name}: {len(a)} rows vs {len(b)}")
    for i, (ra, rb) in enumerate(zip(a, b), start=1):
        for col in ca:
            if col not in rb:
                continue
            x, y = ra[col], rb[col]
            fx, fy = as_float(x), as_float(y)
            same = close(fx, fy, rtol) if fx is not None and fy is not None else x == y
            if not same:
                out.append(f"{old.name} row {i} {col}: {x} -> {y}")
    return out


def compare_svg(old, new, rtol):
    a = NUMBER.findall(old.read_text())
    b = NUMBER.findall(new.read_text())
    if len(a) != len(b):
        return [f"{old.name}: {len(a)} numbers vs {len(b)}"]
    bad = [(x, y) for x, y in zip(a, b) if not close(float(x), float(y), rtol)]
    return [f"{old.name}: {len(bad)} of {len(a)} numbers differ, e.g. {bad[:3]}"] if bad else []


def compare_markdown(old, new, rtol):
    """Numbers of report.md line by line, the provenance and wall-time lines left out."""
    def lines(path):
        kept, skipping = [], False
        for l in path.read_text().splitlines():
            if l.startswith("## "):
                skipping = l.startswith(TIMES_SECTION)
            if not skipping and not PROVENANCE.search(l):
                kept.append(l)
        return kept
    a, b = lines(old), lines(new)
    if len(a) != len(b):
        return [f"{old.name}: {len(a)} lines vs {len(b)}"]
    out = []
    for i, (la, lb) in enumerate(zip(a, b), start=1):
        na, nb = NUMBER.findall(la), NUMBER.findall(lb)
        if len(na) != len(nb) or not all(close(float(x), float(y), rtol) for x, y in zip(na, nb)):
            out.append(f"{old.name} line {i}: {la[:80]!r} -> {lb[:80]!r}")
    return out


def option(args, name, default):
    if name not in args:
        return default
    k = args.index(name)
    value = float(args[k + 1])
    del args[k : k + 2]
    return value


def main():
    global ATOL
    args = sys.argv[1:]
    rtol = option(args, "--rtol", 1e-9)
    ATOL = option(args, "--atol", ATOL)
    old_dir, new_dir = map(Path, args)
    problems = []
    for old in sorted(old_dir.iterdir()):
        new = new_dir / old.name
        if not new.exists():
            problems.append(f"{old.name}: missing in {new_dir}")
        elif old.suffix == ".csv":
            problems += compare_csv(old, new, rtol)
        elif old.suffix == ".svg":
            problems += compare_svg(old, new, rtol)
        elif old.suffix == ".md":
            problems += compare_markdown(old, new, rtol)
    for p in problems:
        print(p)
    print(f"{len(problems)} difference(s) at rtol {rtol}, atol {ATOL}")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
