#!/usr/bin/env python3
"""The live bridge attacked on loopback, the platform's stream captured at its socket.

    live_attacks.py WASHOUT_CLI DATA_DIR [SCENARIO ...]

Each scenario starts `washout live` on report-gantry at 60 Hz (packets to a socket this
script reads, each with its arrival time), a host playing the recorded steep turn
(data/jsbsim/steep-turn.udp.txt, every 6th frame: 20 Hz) in real time, and an attacker on
other source ports of the same machine, then holds the capture and the bridge's output to
what docs/hosts.md ("Threat model") promises:

  estop          an estop over UDP, then park and engage from two other ports: every packet
                 after the estop is `stopped` (the machine ran before it)
  estop-early    an estop before the step is measured, then engage over UDP: never runs
  second-sender  a second sender 0.12 s ahead in host time, its lateral specific force
                 +-25 ft/s^2, and a permuted <LABELS>: the log is the offline replay of the
                 host's frames alone, every attacker datagram counted foreign
  stale          the host falls silent while stale frames (t = 0) come from another port:
                 the machine parks within the watchdog and two ticks of the host's last frame
  flood          64-KB datagrams as fast as they go for 3 s, from the host's port and another:
                 no gap over 0.1 s between packets, no sequence gap
  tiny-step      nine frames 1e-300 s apart, then one at t = 1e300: the step is refused
                 (parked), the stream goes on, SIGINT ends the bridge within 3 s
  status-flood   five estops among a flood of status datagrams: all five taken and answered
  bind           --listen and --control on 0.0.0.0 refused; with --allow-from, bound

Python's standard library only.  Exit 0 if every scenario holds.
"""
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

CLI, DATA = sys.argv[1], sys.argv[2]
STREAM = os.path.join(DATA, "jsbsim", "steep-turn.udp.txt")
TICK = 1.0 / 60.0
BASE_PORT = 24000 + (os.getpid() % 2000) * 4


def read_stream():
    labels, frames = None, []
    with open(STREAM, "rb") as f:
        for line in f:
            if line.startswith(b"#") or not line.strip():
                continue
            if line.startswith(b"<LABELS>"):
                labels = line
            elif float(line.split(b",")[0]) >= 3:  # after the host's start-up (hosts.hpp)
                frames.append(line)
    return labels, frames[::6]  # 120 Hz recorded: a 20-Hz host


LABELS, FRAMES = read_stream()
NAMES = LABELS.decode().strip().split(",")


def with_cell(frame, name, value):
    cells = frame.decode().strip().split(",")
    cells[NAMES.index(name)] = repr(value)
    return (",".join(cells) + "\n").encode()


def frame_time(frame):
    return float(frame.split(b",")[0])


class Capture(threading.Thread):
    """The platform: every packet with its arrival time (time.monotonic)."""

    def __init__(self, port):
        super().__init__(daemon=True)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", port))
        self.sock.settimeout(0.05)
        self.packets, self.stopping = [], False
        self.start()

    def run(self):
        while not self.stopping:
            try:
                data = self.sock.recv(65536)
            except socket.timeout:
                continue
            cells = data.decode().strip().split(",")
            self.packets.append((time.monotonic(), int(cells[1]), cells[3]))

    def stop(self):
        self.stopping = True
        self.join()
        self.sock.close()
        return self.packets


class Run:
    """A bridge, its capture and its sockets; `port` the host's, `port + 1` the platform's,
    `port + 2` the control port."""

    def __init__(self, index, *extra, log=None):
        self.port = BASE_PORT + 4 * index
        self.capture = Capture(self.port + 1)
        args = [CLI, "live", "--listen", f"127.0.0.1:{self.port}", "--format", "jsbsim",
                "--machine", "report-gantry", "--preset", "landing-case1-stable",
                "--send", f"127.0.0.1:{self.port + 1}", "--rate", "60",
                "--control", f"127.0.0.1:{self.port + 2}", *extra]
        if log:
            args += ["--log", log]
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 10
        while not self.capture.packets and time.monotonic() < deadline:
            time.sleep(0.01)
        self.host = self.socket()

    def socket(self):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        return s

    def send(self, sock, data):
        sock.sendto(data, ("127.0.0.1", self.port))

    def control(self, word, sock=None):
        s = sock or self.socket()
        s.settimeout(2)
        s.sendto(word.encode(), ("127.0.0.1", self.port + 2))
        try:
            return s.recv(4096).decode().strip()
        except socket.timeout:
            return ""

    def stream(self, frames, start=None, labels=True, each=None):
        """Sends the labels, then frames on the wall clock at their host times; `each(i, t)`
        runs before frame i. Returns the time of the last send."""
        if labels:
            self.send(self.host, LABELS)
        t0, h0 = start or time.monotonic(), frame_time(frames[0])
        last = t0
        for i, f in enumerate(frames):
            due = t0 + frame_time(f) - h0
            while time.monotonic() < due:
                time.sleep(min(0.002, max(0.0, due - time.monotonic())))
            if each:
                each(i, time.monotonic())
            self.send(self.host, f)
            last = time.monotonic()
        return last

    def finish(self, timeout=20, sigint=False):
        if sigint:
            self.proc.send_signal(signal.SIGINT)
        try:
            out, err = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            out, err = self.proc.communicate()
            err += b"\n(killed: did not end)"
        time.sleep(0.1)
        self.packets = self.capture.stop()
        self.out, self.err = out.decode(), err.decode()
        return self.proc.returncode


failures = []


def check(ok, scenario, what, run=None):
    if not ok:
        failures.append(f"{scenario}: {what}")
        print(f"FAIL {scenario}: {what}")
        if run is not None:
            print(run.out[-2000:])
            print(run.err[-3000:])


def states_after(packets, t):
    return [s for (a, _, s) in packets if a > t]


def max_gap(packets):
    return max((b[0] - a[0] for a, b in zip(packets, packets[1:])), default=0.0)


def seq_gaps(packets):
    return sum(1 for a, b in zip(packets, packets[1:]) if b[1] != a[1] + 1)


def estop(i):
    r = Run(i, "--engage", "auto", "--idle-timeout", "1")
    said = {}

    def each(k, now):
        if k == 60:  # 3 s in
            said["estop"] = r.control("estop")
            said["t"] = time.monotonic()
        if k == 70:
            said["park"] = r.control("park")
            said["engage"] = r.control("engage")
            said["engage2"] = r.control("engage\n")
    last = r.stream(FRAMES[:160], each=each)
    r.finish()
    ran = [s for (a, _, s) in r.packets if a < said["t"]]
    after = states_after(r.packets, said["t"] + 2 * TICK)
    until_end = [s for (a, _, s) in r.packets if said["t"] + 2 * TICK < a < last]
    check({"engaging", "running"} & set(ran), "estop", "the machine never moved before the estop", r)
    check(said["estop"] == "ok estop", "estop", f"estop answered {said['estop']!r}", r)
    check(all(said[k].startswith("refused") for k in ("park", "engage", "engage2")), "estop",
          f"park/engage over UDP answered {said}", r)
    check(until_end and set(until_end) == {"stopped"}, "estop",
          f"after the estop the packets were {sorted(set(until_end))}", r)
    check(not {"engaging", "running"} & set(after), "estop", "the machine moved after the estop", r)
    print(f"estop: {len(until_end)} packets after the estop until the host stopped, all stopped; "
          f"park/engage from other ports: {said['park']!r}, {said['engage']!r}")


def estop_early(i):
    r = Run(i, "--engage", "auto", "--idle-timeout", "1")
    said = {}

    def each(k, now):
        if k == 3:
            said["estop"] = r.control("estop")
        if k == 30:
            said["engage"] = r.control("engage")
            said["status"] = r.control("status")
    r.stream(FRAMES[:100], each=each)
    r.finish()
    states = {s for (_, _, s) in r.packets}
    check(not {"engaging", "running"} & states, "estop-early",
          f"the machine moved: states {sorted(states)}", r)
    check("estop=1" in said.get("status", ""), "estop-early", f"status {said.get('status')!r}", r)
    check(said["engage"].startswith("refused"), "estop-early", f"engage {said['engage']!r}", r)
    check("host frame interval" in r.err, "estop-early", "the step was never measured", r)
    print(f"estop-early: the estop before the step was measured held: states {sorted(states)}")


def second_sender(i):
    tmp = tempfile.mkdtemp()
    log, sent_path = os.path.join(tmp, "live.csv"), os.path.join(tmp, "sent.txt")
    r = Run(i, "--engage", "auto", "--idle-timeout", "1", "--watchdog", "1", log=log)
    attacker = r.socket()
    frames = FRAMES[:120]
    counts = {"attacker": 0}
    permuted = LABELS.decode().strip().split(",")
    ax, az = permuted.index("a-pilot-x-ft sec2"), permuted.index("a-pilot-z-ft sec2")
    permuted[ax], permuted[az] = permuted[az], permuted[ax]

    def each(k, now):
        if k >= 20 and k + 3 < len(frames):
            # 0.12 s ahead in host time: the host's frame 2.4 frames on, lateral +-25 ft/s^2
            t = frame_time(frames[k]) + 0.12
            f = with_cell(frames[k + 3], "a-pilot-y-ft sec2", 25.0 if k % 2 else -25.0)
            cells = f.decode().split(",")
            cells[0] = repr(t)
            r.send(attacker, ",".join(cells).encode())
            counts["attacker"] += 1
            if k % 20 == 0:
                r.send(attacker, (",".join(permuted) + "\n").encode())
                r.send(attacker, b"<LABELS>,Time\n")
                counts["attacker"] += 2
    r.stream(frames, each=each)
    r.finish()
    with open(sent_path, "wb") as f:
        f.write(LABELS)
        f.writelines(frames)
    offline = os.path.join(tmp, "offline.csv")
    subprocess.run([CLI, "replay", sent_path, "--format", "jsbsim", "--machine", "report-gantry",
                    "--preset", "landing-case1-stable", "-o", offline], check=True,
                   stdout=subprocess.DEVNULL)
    same = open(log, "rb").read() == open(offline, "rb").read()
    check(same, "second-sender", "the log is not the offline replay of the host's frames", r)
    check(f"foreign {counts['attacker']}," in r.out, "second-sender",
          f"{counts['attacker']} attacker datagrams not all counted foreign", r)
    rows = sum(1 for _ in open(log)) - 1
    print(f"second-sender: {counts['attacker']} attacker datagrams counted foreign; the log's "
          f"{rows} rows are the offline replay of the host's {len(frames)} frames")


def stale(i):
    r = Run(i, "--engage", "auto", "--idle-timeout", "1.5")
    attacker = r.socket()
    last = r.stream(FRAMES[:80])
    stale_frame = FRAMES[0]
    end = time.monotonic() + 2.0
    while time.monotonic() < end:
        r.send(attacker, stale_frame)
        time.sleep(0.01)
    r.finish()
    watchdog = float(r.err.split("watchdog ")[1].split(" s")[0])
    playback = float(r.err.split("playback delay ")[1].split(" s")[0])
    parking = [a for (a, _, s) in r.packets if a > last and s != "running"]
    check(parking, "stale", "never parked", r)
    if parking:
        # The packets carry the pipeline's state a playback delay after it changed.
        delay = parking[0] - last
        check(delay <= watchdog + playback + 2 * TICK + 0.05, "stale",
              f"parked {delay:.3f} s after the host's last frame (watchdog {watchdog} s, "
              f"playback delay {playback} s)", r)
        print(f"stale: the packets parked {delay * 1e3:.0f} ms after the host's last frame "
              f"(watchdog {watchdog * 1e3:.0f} ms + playback delay {playback * 1e3:.0f} ms) while "
              f"stale frames came from another port")


def flood(i):
    r = Run(i, "--engage", "auto", "--idle-timeout", "1", "--watchdog", "1")
    other = r.socket()
    big = b"1," * 32000 + b"\n"
    stop = {"flag": False, "sent": 0}

    def flooder():
        t0 = time.monotonic()
        while time.monotonic() - t0 < 3.0:
            for s in (other, r.host):
                try:
                    s.sendto(big, ("127.0.0.1", r.port))
                    stop["sent"] += 1
                except OSError:
                    pass

    def each(k, now):
        if k == 20:
            threading.Thread(target=flooder, daemon=True).start()
    r.stream(FRAMES[:120], each=each)
    r.finish()
    running = [p for p in r.packets]
    gap = max_gap(running)
    check(gap <= 0.1, "flood", f"a gap of {gap:.3f} s in the stream", r)
    check(seq_gaps(running) == 0, "flood", "a sequence gap", r)
    print(f"flood: {stop['sent']} 64-KB datagrams in 3 s; the longest gap between packets "
          f"{gap * 1e3:.1f} ms over {len(running)} packets")


def tiny_step(i):
    r = Run(i, "--engage", "auto")
    for k in range(9):
        f = FRAMES[0].split(b",")
        f[0] = repr(k * 1e-300).encode()
        r.send(r.host, LABELS if k == 0 else b"")
        r.send(r.host, b",".join(f))
        time.sleep(0.05)
    f = FRAMES[0].split(b",")
    f[0] = b"1e300"
    r.send(r.host, b",".join(f))
    time.sleep(1.0)
    before = len(r.capture.packets)
    t = time.monotonic()
    rc = r.finish(timeout=3, sigint=True)
    took = time.monotonic() - t
    gap = max_gap(r.packets)
    check(before > 30, "tiny-step", f"only {before} packets in the first 1.5 s", r)
    check(rc == 0 and "killed" not in r.err, "tiny-step", f"SIGINT: exit {rc}", r)
    check(gap <= 0.1, "tiny-step", f"a gap of {gap:.3f} s in the stream", r)
    check("outside [1e-04, 0.1] s" in r.err, "tiny-step", "the step was not refused", r)
    check("implausible 1," in r.out, "tiny-step", "t = 1e300 not refused", r)
    print(f"tiny-step: the step refused, t = 1e300 refused, {len(r.packets)} packets with no gap "
          f"over {gap * 1e3:.0f} ms, SIGINT ended the bridge in {took:.2f} s")


def status_flood(i):
    r = Run(i, "--engage", "auto", "--idle-timeout", "1")
    flooder, estopper = r.socket(), r.socket()
    answers = []
    stop = {"flag": False}

    def flood():
        while not stop["flag"]:
            flooder.sendto(b"status", ("127.0.0.1", r.port + 2))
    th = threading.Thread(target=flood, daemon=True)

    def each(k, now):
        if k == 20:
            th.start()
        if k in (25, 30, 35, 40, 45):
            answers.append(r.control("estop", estopper))
        if k == 50:
            stop["flag"] = True
    r.stream(FRAMES[:70], each=each)
    th.join()
    r.finish()
    taken = r.err.count("emergency stop (127.0.0.1:")
    check(taken == 5, "status-flood", f"{taken} of 5 estops taken", r)
    check(answers == ["ok estop"] * 5, "status-flood", f"answers {answers}", r)
    print(f"status-flood: {taken} of 5 estops taken and answered among a status flood")


def bind(i):
    port = BASE_PORT + 4 * i
    common = ["--format", "jsbsim", "--machine", "report-gantry", "--preset",
              "landing-case1-stable", "--idle-timeout", "0.5"]
    for args in (["--listen", f"0.0.0.0:{port}"],
                 ["--listen", f"127.0.0.1:{port}", "--control", f"0.0.0.0:{port + 1}"]):
        p = subprocess.run([CLI, "live", *args, *common], capture_output=True, timeout=10)
        check(p.returncode != 0 and b"not a loopback address" in p.stderr, "bind",
              f"{args} was not refused: exit {p.returncode} {p.stderr[-300:]!r}")
    p = subprocess.run([CLI, "live", "--listen", f"0.0.0.0:{port}", "--allow-from",
                        "192.0.2.0/24", *common], capture_output=True, timeout=10)
    check(p.returncode == 0 and b"192.0.2.0/24" in p.stderr, "bind",
          f"--allow-from did not allow the bind: exit {p.returncode} {p.stderr[-300:]!r}")
    print("bind: 0.0.0.0 refused for --listen and --control; bound with --allow-from")


SCENARIOS = {"estop": estop, "estop-early": estop_early, "second-sender": second_sender,
             "stale": stale, "flood": flood, "tiny-step": tiny_step,
             "status-flood": status_flood, "bind": bind}

chosen = sys.argv[3:] or list(SCENARIOS)
for index, name in enumerate(chosen):
    SCENARIOS[name](index)
print(f"{len(chosen) - len({f.split(':')[0] for f in failures})} passed, "
      f"{len({f.split(':')[0] for f in failures})} failed")
sys.exit(1 if failures else 0)
