#!/usr/bin/env python3
"""Sends a recorded host stream to the live bridge the way a misbehaving host would.

    tools/udp/adversary.py STREAM HOST:PORT --scenario NAME [--seed N] [--log SENT.txt]
                           [--host-rate HZ] [--seconds S] [--wait-for PATH]

STREAM is a stream recorded by tools/udp/record.py: JSBSim's socket text (a `<LABELS>`
line, then frames; data/jsbsim/steep-turn.udp.txt) or FlightGear's generic protocol
(data/flightgear/c172p-turn.udp.txt); `#` lines are not sent.  A frame's host time is
its first cell in both.  The labels go first; each frame is sent on the wall clock at
its host time after the first frame's (real time), the scenario changing what is sent
and when:

  nominal    as recorded
  first-gap  the first frame, then the stream from 1 s of host time later: the first
             two frames 1 s apart in host time and on the wall clock, as FlightGear's are
  burst      frames held and sent back to back in bursts of 4 to 6
  jitter     each send delayed by a random 0-30 ms, the order kept
  fast       host time runs at twice the wall clock
  slow       host time runs at half the wall clock
  pause      half way, the host's time stands still for 2 s of wall clock: the same
             frame (same time) sent again at the host's rate, as a paused JSBSim does;
             then the stream goes on from where it stopped
  drop       20 % of the frames left out at random (never the first two: they are
             the host's step)
  garbage    after about one frame in five, a datagram that is no frame: random bytes,
             a frame with a cell that is no number (x, empty, 1.2.3, nan, inf), a frame
             cut before its last cell, or an empty datagram
  silence    the stream stops half way, for good

--host-rate HZ decimates to a slower host by host time (20 on a 120-Hz stream sends
every 6th frame), --from-time T sends from host time T on, --seconds S keeps the first S s
of host time sent.  --seed seeds the
random scenarios (default 1).  --log writes one line per frame sent, `SEND_S HOST_T`:
time.monotonic() just before the send (CLOCK_MONOTONIC, the clock of
`tools/udp/record.py --arrival`) and the frame's time cell as sent; garbage is not
logged.  --wait-for PATH holds the first send until PATH is a file that is not empty
(a script starts the sender, then the bridge, and gives the capture's file: the bridge's
first packet in it says the bridge is bound), at most 60 s.
Python's standard library only.
"""
import argparse
import os
import random
import socket
import sys
import time

SCENARIOS = ("nominal", "first-gap", "burst", "jitter", "fast", "slow", "pause", "drop",
             "garbage", "silence")


def read_stream(path):
    labels, frames = [], []
    with open(path, "rb") as f:
        for line in f:
            if line.startswith(b"#") or not line.strip():
                continue
            if line.startswith(b"<LABELS>"):
                labels.append(line)
                continue
            cell = line.split(b",", 1)[0].strip()
            frames.append((float(cell), cell.decode(), line))
    if len(frames) < 2:
        sys.exit(f"{path}: fewer than two frames")
    return labels, frames


def native_step(frames):
    steps = sorted(b[0] - a[0] for a, b in zip(frames[:200], frames[1:201]))
    return steps[len(steps) // 2]


def decimate(frames, host_rate, step):
    # By host time, not by count: a frame is kept once a host period has passed since
    # the last one kept (half a recorded step early counts: the times are rounded).
    kept = [frames[0]]
    for fr in frames[1:]:
        if fr[0] - kept[-1][0] >= 1.0 / host_rate - 0.5 * step:
            kept.append(fr)
    return kept


def garbage(rng, line):
    kind = rng.randrange(5)
    if kind == 0:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200)))
    if kind == 1:
        cells = line.rstrip(b"\n").split(b",")
        cells[rng.randrange(len(cells))] = rng.choice([b"x", b"", b"1.2.3", b"nan", b"inf"])
        return b",".join(cells) + b"\n"
    if kind == 2:
        return line[: rng.randrange(1, line.rindex(b","))]
    if kind == 3:
        return b""
    return b"washout,this is not a frame\n"


def schedule(scenario, frames, rng, period):
    """Events (wall offset s, datagram, host time text or None), in sending order."""
    t0 = frames[0][0]
    speed = {"fast": 2.0, "slow": 0.5}.get(scenario, 1.0)
    ev = [((t - t0) / speed, line, text) for t, text, line in frames]
    half = len(ev) // 2
    if scenario == "first-gap":
        rest = [e for e, fr in zip(ev, frames) if fr[0] - t0 >= 1.0 - 0.5 * period]
        ev = [ev[0]] + rest
    elif scenario == "burst":
        out, i = [], 0
        while i < len(ev):
            group = ev[i: i + rng.randint(4, 6)]
            out += [(group[-1][0], line, text) for _, line, text in group]
            i += len(group)
        ev = out
    elif scenario == "jitter":
        out, last = [], 0.0
        for w, line, text in ev:
            last = max(last, w + rng.uniform(0.0, 0.030))
            out.append((last, line, text))
        ev = out
    elif scenario == "pause":
        w, line, text = ev[half]
        repeats = [(w + k * period, line, text) for k in range(1, int(round(2.0 / period)) + 1)]
        ev = ev[: half + 1] + repeats + [(x + 2.0, l, t) for x, l, t in ev[half + 1:]]
    elif scenario == "drop":
        ev = ev[:2] + [e for e in ev[2:] if rng.random() >= 0.2]
    elif scenario == "garbage":
        out = []
        for e in ev:
            out.append(e)
            if rng.random() < 0.2:
                out.append((e[0], garbage(rng, e[1]), None))
        ev = out
    elif scenario == "silence":
        ev = ev[:half]
    return ev


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("stream")
    ap.add_argument("send", help="HOST:PORT")
    ap.add_argument("--scenario", required=True, choices=SCENARIOS)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--log", help="SENT.txt: send time (monotonic) and host time per frame")
    ap.add_argument("--host-rate", type=float, default=0.0, help="decimate to this host rate")
    ap.add_argument("--seconds", type=float, default=0.0, help="send the first S s of host time")
    ap.add_argument("--wait-for", help="start once this file exists and is not empty")
    ap.add_argument("--from-time", type=float, default=0.0,
                    help="send from host time T on (3: after the host's start-up, which the "
                         "bridge does not fly)")
    a = ap.parse_args()
    labels, frames = read_stream(a.stream)
    step = native_step(frames)
    frames = [fr for fr in frames if fr[0] >= a.from_time]
    if a.seconds > 0:
        frames = [fr for fr in frames if fr[0] - frames[0][0] < a.seconds]
    if a.host_rate > 0:
        frames = decimate(frames, a.host_rate, step)
    period = 1.0 / a.host_rate if a.host_rate > 0 else step
    rng = random.Random(a.seed)
    events = schedule(a.scenario, frames, rng, period)
    host, port = a.send.rsplit(":", 1)
    to = (host, int(port))
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    log = open(a.log, "w") if a.log else None
    if log:
        log.write(f"# send_s host_t: {a.stream} --scenario {a.scenario} --seed {a.seed}\n")
    if a.wait_for:
        give_up = time.monotonic() + 60.0
        while not (os.path.exists(a.wait_for) and os.path.getsize(a.wait_for) > 0):
            if time.monotonic() > give_up:
                sys.exit(f"--wait-for {a.wait_for}: still empty after 60 s")
            time.sleep(0.01)
    for line in labels:
        s.sendto(line, to)
    start = time.monotonic() + 0.05  # the labels before the first frame
    sent = junk = 0
    for w, datagram, text in events:
        due = start + w
        while (now := time.monotonic()) < due:
            time.sleep(due - now)
        now = time.monotonic()
        s.sendto(datagram, to)
        if text is None:
            junk += 1
            continue
        sent += 1
        if log:
            log.write(f"{now:.6f} {text}\n")
    if log:
        log.close()
    print(f"adversary {a.scenario}: {sent} frames sent ({len(frames)} in the stream at "
          f"{1.0 / period:.4g} Hz), {junk} garbage datagrams, over "
          f"{time.monotonic() - start:.2f} s")


if __name__ == "__main__":
    main()
