#!/usr/bin/env bash
# Flies the flights of data/jsbsim/ with Debian's standalone JSBSim and FlightGear's
# c172p flight model (package `flightgear`); the tests and the judge read the logs as JSBSim
# wrote them (`--format jsbsim`; `washout convert` gives the replay format).
#   tools/jsbsim/regenerate.sh [WASHOUT_CLI] [OUT_DIR]
# With WASHOUT_LIVE_LOG=FILE the steep turn's UDP stream goes into `washout live` (its
# log to FILE) instead of being recorded (tests/jsbsim_live.sh).
# The root JSBSim wants is built in a temporary folder from the installed package
# (tools/jsbsim/root.sh).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${1:-$here/../../build/release/src/washout}"
out="${2:-$here/../../data/jsbsim}"
jsbsim=/usr/games/JSBSim
port="${WASHOUT_RECORD_PORT:-5521}"
root="$(mktemp -d)"
trap '[ -n "${KEEP_ROOT:-}" ] || rm -rf "$root"' EXIT; echo "root $root" >&2
"$here/root.sh" "$root"
mkdir -p "$out"
for script in "$here"/scripts/*.xml; do
  name="$(basename "$script" .xml)"
  sed "s|OUTPUT_NAME|$name.csv|" "$here/output.xml" > "$root/output-$name.xml"
  directives=(--logdirectivefile="output-$name.xml")
  recorder=
  if [ "$name" = steep-turn ]; then
    # The same run also streams over UDP, recorded as the host sent it: the live
    # bridge's test data (tests/live_loopback.sh).
    sed "s|PORT|$port|" "$here/socket.xml" > "$root/socket.xml"
    directives+=(--logdirectivefile=socket.xml)
    if [ -n "${WASHOUT_LIVE_LOG:-}" ]; then
      # End to end: the stream into the live bridge instead of the recorder.  JSBSim runs
      # here as fast as it can, far ahead of the wall clock: --max-time-factor lets it.
      "$cli" live --listen "127.0.0.1:$port" --format jsbsim --machine report-gantry --engage auto \
        --preset landing-case1-stable --log "$WASHOUT_LIVE_LOG" --idle-timeout 3 --watchdog 1 \
        --max-time-factor 10000 & recorder=$!
    else
      "$here/../udp/record.py" "127.0.0.1:$port" "$out/$name.udp.txt" --idle 3 & recorder=$!
    fi
    sleep 0.5
  fi
  (cd "$root" && "$jsbsim" --root=. --script="scripts/$name.xml" "${directives[@]}" \
     --nohighlight > "$name.log" 2>&1) || { tail -5 "$root/$name.log" >&2; exit 1; }
  [ -z "$recorder" ] || wait "$recorder"
  cp "$root/$name.csv" "$out/$name.jsbsim.csv"
  echo "$name: $(($(wc -l < "$out/$name.jsbsim.csv") - 1)) frames"
done
