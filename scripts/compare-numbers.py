#!/usr/bin/env python3
"""Compares two output records (scripts/record-outputs.sh) number by number.

    python3 scripts/compare-numbers.py OLD_DIR NEW_DIR [--ignore KEY ...]

For a change meant to move results only within their tolerances (a new Jacobian, another
integrator), where scripts/compare-outputs.sh cannot be byte-identical: every file that
differs is read as text, split into numbers and the rest; the rest must be equal, and for
the numbers it prints the largest difference relative to max(|old|, 1e-300) (and absolute,
for values near zero). Files that are not text (PNG) are listed only. Exit status 1 when a
file's non-numeric text differs, or a file exists on one side only."""
import argparse
import filecmp
import os
import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def split(text):
    numbers = [float(m.group()) for m in NUMBER.finditer(text)]
    return NUMBER.sub("#", text), numbers


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--ignore", action="append", default=["manifest.json", "sha256", ".png", ".svg", ".html"],
                    help="skip files whose path contains this (default: manifests, hashes, figures)")
    a = ap.parse_args()
    bad = 0
    rows = []
    for root, _, files in os.walk(a.old):
        for f in sorted(files):
            p_old = os.path.join(root, f)
            rel = os.path.relpath(p_old, a.old)
            p_new = os.path.join(a.new, rel)
            if not os.path.exists(p_new):
                print(f"only in {a.old}: {rel}")
                bad = 1
                continue
            if filecmp.cmp(p_old, p_new, shallow=False) or any(s in rel for s in a.ignore):
                continue
            try:
                t_old = open(p_old, encoding="utf-8").read()
                t_new = open(p_new, encoding="utf-8").read()
            except UnicodeDecodeError:
                print(f"binary, differs: {rel}")
                continue
            s_old, n_old = split(t_old)
            s_new, n_new = split(t_new)
            if s_old != s_new or len(n_old) != len(n_new):
                print(f"text differs: {rel}")
                bad = 1
                continue
            rel_max = max((abs(x - y) / max(abs(x), 1e-300) for x, y in zip(n_old, n_new) if x != y), default=0.0)
            abs_max = max((abs(x - y) for x, y in zip(n_old, n_new)), default=0.0)
            changed = sum(1 for x, y in zip(n_old, n_new) if x != y)
            rows.append((rel_max, abs_max, changed, len(n_old), rel))
    for rel_max, abs_max, changed, total, rel in sorted(rows, reverse=True):
        print(f"{rel_max:10.3g} rel {abs_max:10.3g} abs  {changed:6d}/{total:<6d} numbers  {rel}")
    for root, _, files in os.walk(a.new):
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), a.new)
            if not os.path.exists(os.path.join(a.old, rel)):
                print(f"only in {a.new}: {rel}")
                bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
