#!/usr/bin/env python3
"""The per-actuator mapping at the serial port: `washout live` on a crank rig writes SMC3-style
10-bit counts ([A hi lo] ... [F hi lo]) to a pseudo-terminal, each crank's stroke mapped onto
the window 100-923, cranks 2, 4 and 6 inverted, crank 3 offset by -12 counts, and crank 5
onto 0-1023 (docs/hosts.md, "Platform output formats"); the start string after the serial
delay, before the first packet.  Every captured packet is held to the counts this script
computes itself from the bridge's machine log (the crank angles of every packet sent, in
rad) and the mapping's definition: the stroke's fraction u of the window's width, rounded to
nearest, from the window's low end up (inverted: from its high end down), the offset added,
clamped to the window.  Where u is within 1e-6 of a tie either count is taken.  A second
run on report-gantry with Motion4Sim's frame: z counts the height (up positive); a third, a
Pololu Maestro on the 3-actuator seat mover (docs/hosts.md's example): each actuator's
stroke onto 1000-2000 us in quarter-us, actuator 3 inverted, in the compact protocol's Set
Target commands on channels 0-2.

    mapped_counts.py WASHOUT_CLI DATA_DIR TOOLS_DIR
    (MAPPED_KEEP=DIR keeps the machine logs there)

Python's standard library only (pty, threads); exit 0 if every packet matches.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import time

cli, data, tools = sys.argv[1:4]
port = 32100 + os.getpid() % 300 * 2  # below Linux's ephemeral range (32768-60999), apart from the others'
stream = os.path.join(data, "jsbsim", "steep-turn.udp.txt")


def run_bridge(tmp, name, machine, args, datagrams):
    """The bridge writing to a pty's slave; returns (the bytes read from the master, the
    machine log's rows as dicts)."""
    master, slave = os.openpty()
    path = os.ttyname(slave)
    got = bytearray()
    done = threading.Event()

    def read():
        while not done.is_set():
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: every writer has closed the slave
                time.sleep(0.01)
                continue
            got.extend(chunk)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    log = os.path.join(tmp, name + ".machine.csv")
    cmd = [cli, "live", "--listen", f"127.0.0.1:{port}", "--format", "jsbsim", "--machine", machine,
           "--preset", "landing-case1-stable", "--rate", "60", "--engage", "auto",
           "--max-time-factor", "1000", "--idle-timeout", "1.5", "--watchdog", "1",
           "--serial", path, "--machine-log", log] + args
    bridge = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(1.0)
    subprocess.run([sys.executable, os.path.join(tools, "udp", "replay.py"), stream,
                    f"127.0.0.1:{port}", "--rate", "600", "--stop-after", str(datagrams)],
                   check=True)
    out, err = bridge.communicate(timeout=60)
    time.sleep(0.3)
    done.set()
    os.close(slave)
    if bridge.returncode != 0:
        sys.exit(f"{name}: the bridge exited {bridge.returncode}:\n{err.decode()}")
    with open(log) as f:
        lines = [l for l in f.read().splitlines() if not l.startswith("#")]
    header = lines[0].split(",")
    rows = [dict(zip(header, l.split(","))) for l in lines[1:]]
    return bytes(got), rows


def count(value, lo, hi, w_lo, w_hi, invert, offset):
    """The mapping's definition; a set of the counts allowed (two at a near-tie)."""
    u = min(max((value - lo) / (hi - lo), 0.0), 1.0) * (w_hi - w_lo)
    options = {math.floor(u + 0.5)}
    if abs(u - math.floor(u) - 0.5) < 1e-6:
        options |= {math.floor(u), math.ceil(u)}
    return {min(max((w_hi - q if invert else w_lo + q) + offset, w_lo), w_hi) for q in options}


def check(name, capture, rows, start, packet_size, decode, expected, actuators=6):
    if not capture.startswith(start):
        sys.exit(f"{name}: the capture does not open with the start string: {capture[:16].hex()}")
    body = capture[len(start):]
    if len(body) != packet_size * len(rows):
        sys.exit(f"{name}: {len(body)} bytes after the start string, for {len(rows)} packets "
                 f"of {packet_size} bytes in the machine log")
    moving = 0
    for k, row in enumerate(rows):
        counts = decode(body[k * packet_size:(k + 1) * packet_size])
        for i in range(actuators):
            want = expected(i, float(row[f"actuator_{i + 1}"]))
            if counts[i] not in want:
                sys.exit(f"{name}: packet {k} (seq {row['seq']}), actuator {i + 1}: count "
                         f"{counts[i]}, the mapping gives {sorted(want)} (value {row[f'actuator_{i + 1}']})")
        moving += row["state"] == "2"  # MachineState::kRunning (pipeline.hpp)
    if moving < 100:
        sys.exit(f"{name}: only {moving} packets running: the mapping was not exercised")
    print(f"{name}: {len(rows)} packets ({moving} running) carry exactly the mapped counts")


with tempfile.TemporaryDirectory() as tmp:
    tmp = os.environ.get("MAPPED_KEEP", tmp)
    # 1. SMC3-style on the crank rig.
    with open(os.path.join(data, "machines", "rotary-hexapod-diy.json")) as f:
        rig = json.load(f)
    lo, hi = math.radians(rig["crank_min"]), math.radians(rig["crank_max"])
    windows = [(100, 923)] * 4 + [(0, 1023), (100, 923)]
    inverted = [False, True, False, True, False, True]
    offsets = [0, 0, -12, 0, 0, 0]
    start = b"SMC3 start\r\n"
    template = "".join(f"[{chr(65 + i)}<Axis{i + 1}a>]" for i in range(6))
    capture, rows = run_bridge(
        tmp, "smc3-crank", "rotary-hexapod-diy",
        ["--platform-format", "template", "--template", template, "--bits", "10",
         "--start", "SMC3 start\\r\\n", "--serial-delay", "0.5",
         "--actuator-map", "all:window=100-923", "--actuator-map", "2:invert",
         "--actuator-map", "4:invert", "--actuator-map", "6:invert",
         "--actuator-map", "3:offset=-12", "--actuator-map", "5:window=0-1023"], 2400)

    def smc3(p):
        out = []
        for i in range(6):
            cell = p[5 * i:5 * i + 5]
            if cell[0:2] != b"[" + bytes([65 + i]) or cell[4:5] != b"]":
                sys.exit(f"smc3-crank: a packet's cell {i + 1} is {cell.hex()}")
            out.append(cell[2] << 8 | cell[3])
        return out

    check("smc3-crank", capture, rows, start, 30, smc3,
          lambda i, v: count(v, lo, hi, *windows[i], inverted[i], offsets[i]))

    # 2. Motion4Sim's frame on report-gantry: z counts the height, -z.
    port += 1
    with open(os.path.join(data, "machines", "report-gantry.json")) as f:
        gantry = json.load(f)
    capture, rows = run_bridge(tmp, "motion4sim-gantry", "report-gantry",
                               ["--platform-format", "motion4sim", "--baud", "250000"], 1800)
    top = (1 << 24) - 1

    def m4s(p):
        if p[0:2] != b"\xff\xff" or p[-8:] != b"000000\n\r":
            sys.exit(f"motion4sim-gantry: a frame is {p.hex()}")
        return [int.from_bytes(p[2 + 3 * i:5 + 3 * i], "big") for i in range(6)]

    names = ["x", "y", "z", "phi", "theta", "psi"]
    half = [gantry["axes"][n]["position"] * (1 if i < 3 else math.pi / 180)
            for i, n in enumerate(names)]
    sign = [1, 1, -1, 1, 1, 1]  # up positive: z counts -z

    def expected(i, v):
        return count(sign[i] * v, -half[i], half[i], 0, top, False, 0)

    check("motion4sim-gantry", capture, rows, b"", 28, m4s, expected)
    z = [float(r["actuator_3"]) for r in rows]
    if not (min(z) < -1e-3 or max(z) > 1e-3):
        sys.exit("motion4sim-gantry: z never left neutral: the height's sign was not exercised")

    # 3. A Pololu Maestro on the 3-actuator seat (docs/hosts.md's example): Set Target, compact
    # protocol (0x84, channel, target & 0x7F, target >> 7), channels 0-2, 1000-2000 us in
    # quarter-us, actuator 3 (the rear one) inverted.
    port += 1
    with open(os.path.join(data, "machines", "seat-3dof-diy.json")) as f:
        seat = json.load(f)["actuator"]
    capture, rows = run_bridge(tmp, "maestro-seat", "seat-3dof-diy",
                               ["--platform-format", "maestro", "--baud", "115200",
                                "--maestro-pulse", "1000,2000", "--actuator-map", "3:invert"],
                               1800)

    def maestro(p):
        out = []
        for i in range(3):
            cmd = p[4 * i:4 * i + 4]
            if cmd[0] != 0x84 or cmd[1] != i or cmd[2] > 0x7F or cmd[3] > 0x7F:
                sys.exit(f"maestro-seat: a packet's command {i + 1} is {cmd.hex()}")
            out.append(cmd[2] | cmd[3] << 7)
        return out

    check("maestro-seat", capture, rows, b"", 12, maestro,
          lambda i, v: count(v, seat["min"], seat["max"], 4000, 8000, i == 2, 0), actuators=3)
    parked = bytes.fromhex("8400702e8401702e8402702e")  # 1500 us on channels 0-2 (docs/hosts.md)
    if capture[:12] != parked:
        sys.exit(f"maestro-seat: the first (parked) packet is {capture[:12].hex()}, not {parked.hex()}")
