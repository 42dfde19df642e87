#!/usr/bin/env bash
# Flies FlightGear's c172p headless (Debian's flightgear package, under Xvfb) and records
# the UDP stream of data/flightgear/washout.xml, or with --live streams it into
# `washout live` instead.
#   tools/flightgear/record.sh OUT.txt [SECONDS]              record (tools/udp/record.py)
#   tools/flightgear/record.sh --live WASHOUT_CLI LOG.csv [SECONDS]
# FlightGear starts in the air at 11000 ft, 100 kt, with a little aileron held (a turn
# settling near 30 deg of bank in a slow descent: at 5000 ft with twice the aileron the
# spiral steepened and FlightGear stopped after 110-130 s, as if it had reached the
# ground); the first ~25 s are its start-up (frames with time 0 and gravity
# 0 until its flight model runs, which the bridge counts as garbage); the bridge waits
# 60 s for its first frame, and is interrupted 5 s after FlightGear stops.  The recipe (Xvfb,
# software GL, dbus, everything optional disabled) is the one that did not crash here.
# FG_ROOT is a folder of links to the installed one with our protocol added to Protocol/.
# Environment: WASHOUT_FG_RATE (the generic output's rate, default 120), and with --live
# WASHOUT_LIVE_ARGS (the bridge's options, default "--h 0.008333333333333333 --watchdog
# 1.5"; empty: its defaults) and WASHOUT_PLATFORM_CAPTURE (a file: the platform's packets
# recorded in CAPTURE.MACHINE with their arrival times, tools/udp/record.py --arrival) and
# WASHOUT_FG_MACHINES (default report-gantry: one bridge each, fed by a generic output of
# its own, the first one's log to LOG.csv).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
live=
if [ "${1:-}" = --live ]; then live=1; cli=$2; out=$3; shift 3; else out=$1; shift; fi
seconds="${1:-180}"
port="${WASHOUT_FG_PORT:-5600}"
fg=/usr/share/games/flightgear
command -v xvfb-run > /dev/null && [ -x /usr/games/fgfs ] ||
  { echo "needs Debian's flightgear and xvfb packages" >&2; exit 2; }
work="$(mktemp -d)"
trap '[ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT; echo "work $work" >&2
mkdir -p "$work/root/Protocol" "$work/home"
for e in "$fg"/*; do [ "$(basename "$e")" = Protocol ] || ln -s "$e" "$work/root/"; done
ln -s "$fg"/Protocol/* "$work/root/Protocol/"
cp "$here/../../data/flightgear/washout.xml" "$work/root/Protocol/"
rate="${WASHOUT_FG_RATE:-120}"
outputs=(--generic=socket,out,"$rate",127.0.0.1,"$port",udp,washout)
receivers=() bridges=()
if [ -n "$live" ]; then
  read -r -a live_args <<< "${WASHOUT_LIVE_ARGS---h 0.008333333333333333 --watchdog 1.5}"
  read -r -a machines <<< "${WASHOUT_FG_MACHINES:-report-gantry}"
  for i in "${!machines[@]}"; do
    m=${machines[$i]} p=$((port + 2 * i))
    ((i == 0)) || outputs+=(--generic=socket,out,"$rate",127.0.0.1,"$p",udp,washout)
    send=()
    if [ -n "${WASHOUT_PLATFORM_CAPTURE:-}" ]; then
      # (The bridge sends from its start, parked, until it has parked at its end.)
      "$here/../udp/record.py" "127.0.0.1:$((p + 1))" "$WASHOUT_PLATFORM_CAPTURE.$m" --arrival \
        --idle 5 --ready "$work/capture-$m.ready" 2> /dev/null &
      receivers+=($!)
      for _ in $(seq 100); do [ -e "$work/capture-$m.ready" ] && break; sleep 0.1; done
      send=(--send "127.0.0.1:$((p + 1))")
    fi
    log=("--log" "$out")
    ((i == 0)) || log=()
    "$cli" live --listen "127.0.0.1:$p" --format flightgear --machine "$m" --engage auto \
      --preset landing-case1-stable "${live_args[@]}" "${send[@]}" "${log[@]}" \
      --idle-timeout 60 > "$work/live-$m.out" 2> "$work/live-$m.err" &
    bridges+=($!)
  done
else
  "$here/../udp/record.py" "127.0.0.1:$port" "$out" --idle 60 &
  receivers+=($!)
fi
timeout "$seconds" xvfb-run -a -s "-screen 0 640x480x24" dbus-run-session -- \
  env LIBGL_ALWAYS_SOFTWARE=1 HOME="$work/home" /usr/games/fgfs --fg-root="$work/root" \
  --aircraft=c172p --in-air --altitude=11000 --vc=100 --heading=90 --timeofday=noon \
  --prop:/controls/flight/aileron=0.015 \
  --disable-sound --disable-terrasync --disable-real-weather-fetch --disable-ai-traffic \
  --disable-ai-models --disable-clouds --fog-disable --disable-panel --disable-hud \
  --geometry=320x240 --prop:/sim/rendering/shaders/quality-level=0 \
  --prop:/sim/rendering/random-vegetation=false --prop:/sim/rendering/random-buildings=false \
  --prop:/sim/rendering/random-objects=false \
  "${outputs[@]}" > "$work/fgfs.log" 2>&1 || true
# FlightGear has stopped: the bridges park (their watchdog, within seconds) and, interrupted
# then instead of waiting out their idle timeout, end once parked.
((${#bridges[@]} == 0)) || sleep 5
for b in "${bridges[@]}"; do kill -INT "$b" 2> /dev/null || true; done
for b in "${bridges[@]}"; do wait "$b" || true; done
for r in "${receivers[@]}"; do wait "$r"; done
if [ -n "$live" ]; then
  for m in "${machines[@]}"; do cat "$work/live-$m.err" "$work/live-$m.out"; done
fi

