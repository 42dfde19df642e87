#!/usr/bin/env python3
"""Sends a recorded stream (tools/udp/record.py: one datagram per line) to HOST:PORT.

    tools/udp/replay.py IN.txt HOST:PORT [--rate HZ] [--stop-after N] [--fuzz SEED]

At HZ datagrams per second (default 120, a JSBSim stream's own rate; faster replays a
flight in less time, and the bridge's log does not change, as it runs on the host's
frame times).  --fuzz adds, after about one datagram in ten, a datagram of random bytes
without a comma (never a frame: the bridge counts it as truncated) and prints how many.
Python's standard library only.
"""
import argparse
import random
import socket
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("input")
    ap.add_argument("send", help="HOST:PORT")
    ap.add_argument("--rate", type=float, default=120.0)
    ap.add_argument("--stop-after", type=int, default=0, help="send only the first N datagrams")
    ap.add_argument("--fuzz", type=int, default=None, help="seed of the random datagrams")
    a = ap.parse_args()
    host, port = a.send.rsplit(":", 1)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    with open(a.input, "rb") as f:
        lines = [l for l in f.readlines() if not l.startswith(b"#")]  # comments are not sent
    if a.stop_after > 0:
        lines = lines[: a.stop_after]
    rng = random.Random(a.fuzz) if a.fuzz is not None else None
    fuzz = 0
    start = time.monotonic()
    for i, line in enumerate(lines):
        due = start + i / a.rate
        while (now := time.monotonic()) < due:
            time.sleep(min(due - now, 0.01))
        s.sendto(line, (host, int(port)))
        if rng and rng.random() < 0.1:
            junk = bytes(rng.choice([b for b in range(256) if b != ord(",")])
                         for _ in range(rng.randrange(1, 200)))
            s.sendto(junk, (host, int(port)))
            fuzz += 1
    if rng:
        print(f"fuzz datagrams {fuzz}")


if __name__ == "__main__":
    main()
