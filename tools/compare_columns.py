#!/usr/bin/env python3
"""Compares two CSV files on the columns they share (by name), row by row, as numbers.

Usage: compare_columns.py A.csv B.csv [--tolerance T]   (default T = 0: exactly equal)
Lines starting with '#' are skipped.  Exit status 1 on the first difference beyond T.
Standard library only, so any python3 runs it.
"""
import csv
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
    a, b = rows(argv[1]), rows(argv[2])
    shared = [c for c in a[0].keys() if c in b[0]]
    if len(a) != len(b):
        print(f"{len(a)} rows against {len(b)}")
        return 1
    worst = 0.0
    for k, (ra, rb) in enumerate(zip(a, b)):
        for c in shared:
            d = abs(float(ra[c]) - float(rb[c]))
            worst = max(worst, d)
            if d > tol:
                print(f"row {k + 1}, {c}: {ra[c]} against {rb[c]}")
                return 1
    print(f"{len(a)} rows, columns {', '.join(shared)}: largest difference {worst:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
