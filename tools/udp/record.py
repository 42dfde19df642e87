#!/usr/bin/env python3
"""Records UDP datagrams, one per line, as they arrive: a host's stream for the tests.

    tools/udp/record.py HOST:PORT OUT.txt [--idle S]

Stops after S seconds (default 3) without a datagram, or on SIGINT.  A datagram that
does not end in a newline gets one (JSBSim's and FlightGear's text packets end in one).
Python's standard library only.
"""
import argparse
import socket
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("listen", help="HOST:PORT to bind")
    ap.add_argument("out")
    ap.add_argument("--idle", type=float, default=3.0, help="seconds of silence that end it")
    a = ap.parse_args()
    host, port = a.listen.rsplit(":", 1)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 24)
    s.bind((host, int(port)))
    s.settimeout(a.idle)
    n = 0
    with open(a.out, "wb") as out:
        try:
            while True:
                d = s.recv(65536)
                out.write(d if d.endswith(b"\n") else d + b"\n")
                n += 1
        except (socket.timeout, KeyboardInterrupt):
            pass
    print(f"{a.out}: {n} datagrams", file=sys.stderr)


if __name__ == "__main__":
    main()
