#!/usr/bin/env python3
"""Compares two CSV files on the columns they share (by name), row by row, as numbers.

Usage: compare_columns.py A.csv B.csv [--tolerance T] [--relative] [--skip C1,C2]   (default T = 0: exactly equal)
--relative: a difference is over max(1, |a|, |b|) (ratios such as M_omega reach 1e24).
--skip: columns not compared (a flag that is a sign test, where the inputs are rounded).
Lines starting with '#' are skipped; a value empty in both (undefined) is equal.  Exit status 1 on the first difference beyond T.
Standard library only, so any python3 runs it.
"""
import csv
import math
import sys


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(argv):
    tol = 0.0
    if "--tolerance" in argv:
        i = argv.index("--tolerance")
        tol = float(argv[i + 1])
        argv = argv[:i] + argv[i + 2:]
    skip = set()
    if "--skip" in argv:
        i = argv.index("--skip")
        skip = set(argv[i + 1].split(","))
        argv = argv[:i] + argv[i + 2:]
    relative = "--relative" in argv
    argv = [x for x in argv if x != "--relative"]
    a, b = rows(argv[1]), rows(argv[2])
    shared = [c for c in a[0].keys() if c in b[0] and c not in skip]
    if len(a) != len(b):
        print(f"{len(a)} rows against {len(b)}")
        return 1
    worst = 0.0
    for k, (ra, rb) in enumerate(zip(a, b)):
        for c in shared:
            if ra[c] == "" and rb[c] == "":  # undefined in both (replay's empty fields)
                continue
            d = math.inf
            if ra[c] != "" and rb[c] != "":
                x, y = float(ra[c]), float(rb[c])
                d = abs(x - y) / (max(1.0, abs(x), abs(y)) if relative else 1.0)
            worst = max(worst, d)
            if d > tol:
                print(f"row {k + 1}, {c}: {ra[c]} against {rb[c]}")
                return 1
    print(f"{len(a)} rows, columns {', '.join(shared)}: largest difference {worst:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
