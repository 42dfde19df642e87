#!/usr/bin/env bash
# The live bridge's latency over loopback, frame received to command sent: JSBSim's
# recorded steep turn (data/jsbsim/steep-turn.udp.txt) sent at 120 Hz by tools/udp/replay.py
# to `washout live`, which steps the one pipeline on report-gantry and sends its commands
# at RATE Hz to a port nobody reads; the bridge prints its counts and p50, p99, max.
#
#   tools/udp/latency.sh WASHOUT_CLI [N_DATAGRAMS=3600] [RATE=120]
set -euo pipefail
cli="$1"; n="${2:-3600}"; rate="${3:-120}"
here="$(cd "$(dirname "$0")" && pwd)"; root="$here/../.."
"$cli" live --listen 127.0.0.1:5611 --format jsbsim --machine report-gantry --engage auto \
  --preset landing-case2-stable --send 127.0.0.1:5711 --rate "$rate" --idle-timeout 2 &
bridge=$!
sleep 0.5
python3 "$here/replay.py" "$root/data/jsbsim/steep-turn.udp.txt" 127.0.0.1:5611 --rate 120 \
  --stop-after "$n"
wait "$bridge"
