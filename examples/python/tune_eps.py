#!/usr/bin/python3
"""Tunes the excursion weight eps of a preset on a task, in Python, and plots the trade.

For each eps on a log grid the task is replayed through the one pipeline on a machine
(washout.replay, the CLI's numbers); the RMS error of the sensed specific force falls as
eps falls, until the cab reaches the machine's limits.  The best eps is the one with the
smallest RMS beta error whose run the limit stage never touched.

Usage: tune_eps.py [TASK.csv] [PRESET] [MACHINE] [OUT.png]
(defaults: data/tracking.csv, tracking-case2-stable, report-gantry, tune_eps.png).
Needs the module on PYTHONPATH (build/release/python) and Debian's python3-matplotlib.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import washout  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
task = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "data", "tracking.csv")
preset = sys.argv[2] if len(sys.argv) > 2 else "tracking-case2-stable"
machine = sys.argv[3] if len(sys.argv) > 3 else "report-gantry"
out = sys.argv[4] if len(sys.argv) > 4 else "tune_eps.png"

d = np.genfromtxt(task, delimiter=",", skip_header=1, names=True)
samples = np.column_stack([d[c] for c in "t phi theta psi ax ay az p q r".split()])

grid = np.logspace(-2, 3, 26)
rms, limited = [], []
for eps in grid:
    r = washout.replay(samples, preset=preset, machine=machine, eps=eps)
    err = np.stack([r["beta_c" + a] - r["beta_A" + a] for a in "xyz"])
    rms.append(np.sqrt(np.mean(err ** 2)))
    limited.append(np.mean(r["limited"]))
rms, limited = np.array(rms), np.array(limited)
ok = limited == 0
best = grid[ok][np.argmin(rms[ok])] if ok.any() else None

fig, ax = plt.subplots(figsize=(6, 4))
ax.semilogx(grid, rms, "o-", label="RMS beta error")
ax.semilogx(grid[~ok], rms[~ok], "rx", label="limit stage acted")
if best is not None:
    ax.axvline(best, color="g", ls="--", label=f"best eps = {best:.3g}")
ax.set_xlabel("eps")
ax.set_ylabel("RMS |beta_c - beta_A|, ft/s^2")
ax.set_title(f"{preset} on {os.path.basename(task)}, {machine}")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"best eps {best} (RMS beta error {rms[ok].min() if ok.any() else float('nan'):.3f} ft/s^2); wrote {out}")
