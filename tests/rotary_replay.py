#!/usr/bin/env python3
"""A rotary hexapod the test writes itself, replayed through the CLI (issue 40).

Usage: rotary_replay.py WASHOUT_CLI DATA_DIR OUT_DIR

The rig is no built-in (metric, its own layout, a head offset and a lowered park pose). For
every row of each replay: the crank angles crank_1 ... crank_6 equal issue 40's formula applied
here, apart from the library, to the output pose (x_c ... psi_c, the pilot's head, taken back to
the platform's reference point through the head offset) to 1e-9 rad; every crank is inside its
travel, rate and acceleration limits (first and second differences of the output divided by h
and h^2), every rod reaches and keeps the workspace's margin from the crank-rod alignment
(tau >= 0.35; the workspace keeps 0.4, not guaranteed for the poses sent); the first row is within one step's braking of the park pose's cranks.
Only the standard library: any python3.
"""
import csv
import json
import math
import os
import subprocess
import sys

M = 1 / 0.3048  # ft per m
DEG = math.pi / 180
# Well away from the crank-rod alignment (tau = 0): the workspace's 0.4 is not guaranteed for
# the poses sent (docs/machine.md, "Rotary hexapod"; the least here 0.398).
TAU_FLOOR = 0.35

# The rig, metric: pivots in pairs on a 0.5-m radius at 90, 210, 330 deg +- 9, cranks tangent
# and turning away from their pair's centre, platform joints on 0.3 m at the same angles
# +- 52, cranks 0.14 m, rods 0.42 m, the pivots 5 mm higher than would put the cranks
# horizontal at neutral (so that they are not).
CRANK, ROD = 0.14, 0.42
base, platform, planes = [], [], []
for centre in (90, 210, 330):
    for side in (-1, 1):
        b, p = centre + side * 9, centre + side * 52
        base.append([0.5 * math.cos(b * DEG), 0.5 * math.sin(b * DEG), 0.0])
        platform.append([0.3 * math.cos(p * DEG), 0.3 * math.sin(p * DEG), 0.0])
        planes.append((b + side * 90 + 180) % 360 - 180)
tip = [base[0][k] + CRANK * (math.cos(planes[0] * DEG), math.sin(planes[0] * DEG))[k] for k in range(2)]
DEPTH = math.sqrt(ROD ** 2 - sum((tip[k] - platform[0][k]) ** 2 for k in range(2))) - 0.005
for b in base:
    b[2] = DEPTH
RIG = {
    "name": "test-rotary-rig",
    "kind": "rotary-hexapod",
    "units": {"length": "m", "angle": "deg"},
    "source": "tests/rotary_replay.py",
    "head_offset": [0.1, -0.2, -0.8],
    "park_pose": {"z": 0.02},
    "base_joints": base,
    "platform_joints": platform,
    "crank_length": CRANK,
    "rod_length": ROD,
    "crank_plane": planes,
    "crank_min": -55,
    "crank_max": 65,
    "crank_velocity": 150,
    "crank_acceleration": 1500,
}


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(r, v):
    return [sum(r[i][k] * v[k] for k in range(3)) for i in range(3)]


def cab_to_machine(phi, theta, psi):
    """C(lambda)^T: the report's gimbals, pitch theta about y, then yaw psi, then roll phi."""
    return mul(mul(rot_y(theta), rot_z(psi)), rot_x(phi))


def cranks(position, attitude):
    """Issue 40's formula with l = P_i - B_i, its height up (-l_z: z is down here, up in the
    formula's sources); also the transmission tau = sqrt(e^2 + f^2 - g^2) / (2 a s)."""
    a, s = CRANK * M, ROD * M
    R = cab_to_machine(*attitude)
    out = []
    for i in range(6):
        p = apply(R, [x * M for x in platform[i]])
        l = [position[k] + p[k] - base[i][k] * M for k in range(3)]
        beta = planes[i] * DEG
        e = 2 * a * -l[2]
        f = 2 * a * (l[0] * math.cos(beta) + l[1] * math.sin(beta))
        g = sum(x * x for x in l) - (s * s - a * a)
        r2 = e * e + f * f
        if g * g > r2:
            out.append((math.nan, math.nan))
            continue
        out.append((math.asin(g / math.sqrt(r2)) - math.atan2(f, e), math.sqrt(r2 - g * g) / (2 * a * s)))
    return out


def reference(row, head):
    """The reference point's pose from the head's: r_ref = r_head - (C^T - I) head_offset."""
    attitude = (row["phi_c"], row["theta_c"], row["psi_c"])
    turned = apply(cab_to_machine(*attitude), head)
    return [row[k] - (turned[i] - head[i]) for i, k in enumerate(("x_c", "y_c", "z_c"))], attitude


def check(cli, flight, out_dir, rig_file, preset_kind):
    out, summary = os.path.join(out_dir, "rotary.csv"), os.path.join(out_dir, "rotary.json")
    # The preset the README recommends for the machine (for a rotary hexapod's file, the
    # linear hexapod's tuned one), and the report's stabilised tracking row, which keeps this
    # small rig on its stops.
    recommended = subprocess.run([cli, "presets", "--recommended", rig_file], check=True,
                                 capture_output=True, text=True).stdout.strip()
    preset = ["--preset-file", recommended] if preset_kind == "recommended" else ["--preset", preset_kind]
    subprocess.run([cli, "replay", flight, "--format", "jsbsim", *preset,
                    "--machine", rig_file, "-o", out, "--summary", summary], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out) as fh:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(l for l in fh if not l.startswith("#"))]
    h = (rows[-1]["t"] - rows[0]["t"]) / (len(rows) - 1)  # the step, past the times' printing
    head = [x * M for x in RIG["head_offset"]]
    lo, hi = RIG["crank_min"] * DEG, RIG["crank_max"] * DEG
    v_max, a_max = RIG["crank_velocity"] * DEG, RIG["crank_acceleration"] * DEG
    worst, least_tau, history = 0.0, 1.0, []
    for n, row in enumerate(rows):
        got = [row["crank_%d" % (i + 1)] for i in range(6)]
        want = cranks(*reference(row, head))
        for i in range(6):
            alpha, tau = want[i]
            where = "%s row %d crank %d" % (os.path.basename(flight), n, i + 1)
            assert math.isfinite(alpha), where + ": the rod cannot reach"
            worst = max(worst, abs(got[i] - alpha))
            assert abs(got[i] - alpha) <= 1e-9, "%s: %r in the output, %r by the formula" % (where, got[i], alpha)
            assert lo - 1e-9 <= alpha <= hi + 1e-9, "%s: %r outside [%r, %r]" % (where, alpha, lo, hi)
            assert tau >= TAU_FLOOR, "%s: tau %r nearer the alignment than %r" % (where, tau, TAU_FLOOR)
            least_tau = min(least_tau, tau)
        history.append([a for a, _ in want])
    for n in range(1, len(history)):
        for i in range(6):
            rate = abs(history[n][i] - history[n - 1][i]) / h
            assert rate <= v_max * (1 + 1e-9) + 1e-9, "row %d crank %d: %r rad/s" % (n, i + 1, rate)
            if n >= 2:
                acc = abs(history[n][i] - 2 * history[n - 1][i] + history[n - 2][i]) / (h * h)
                assert acc <= a_max * (1 + 1e-9) + 1e-6, "row %d crank %d: %r rad/s^2" % (n, i + 1, acc)
    # Engaged from the park pose, at rest: the first row one step's braking from it.
    park = [a for a, _ in cranks([0.0, 0.0, 0.02 * M], (0.0, 0.0, 0.0))]
    for i in range(6):
        assert abs(history[0][i] - park[i]) <= a_max * h * h + 1e-12, "first row crank %d" % (i + 1)
    with open(summary) as fh:
        s = json.load(fh)
    assert abs(s["crank_min"] - lo) < 1e-12 and abs(s["crank_max"] - hi) < 1e-12
    print("%s, %s: %d rows, cranks = formula to %.1e rad, least tau %.3f, limited %.1f %%, cranks %.1f to %.1f deg"
          % (os.path.basename(flight), preset_kind, len(rows), worst, least_tau, 100 * s["limited_fraction"],
             s["crank_commanded_min"] / DEG, s["crank_commanded_max"] / DEG))


def main():
    cli, data, out_dir = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    rig_file = os.path.join(out_dir, "test-rotary-rig.json")
    with open(rig_file, "w") as fh:
        json.dump(RIG, fh, indent=2)
    for name in ("steep-turn", "stall", "turbulence"):
        for preset in ("recommended", "tracking-case2-stable"):
            check(cli, os.path.join(data, "jsbsim", name + ".jsbsim.csv"), out_dir, rig_file, preset)


if __name__ == "__main__":
    main()
