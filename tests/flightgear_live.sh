#!/usr/bin/env bash
# End to end with a running FlightGear (Debian's flightgear and xvfb packages): the c172p
# flies headless for two minutes streaming data/flightgear/washout.xml into `washout live`
# on report-gantry (tools/flightgear/record.sh --live).  The bridge must engage on its
# frames, count its start-up frames as garbage, take no jump, and park at the end.
# Exit 77 (skipped) when FlightGear itself flew less than 50 frames (it did not start, or
# hung early: here it hung after 20 to 130 s of flight, run to run).
# Usage: flightgear_live.sh WASHOUT_CLI TOOLS_DIR
set -euo pipefail
cli=$1 tools=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
WASHOUT_FG_PORT=$((20000 + $$ % 20000)) "$tools/flightgear/record.sh" --live "$cli" \
  "$dir/live.csv" 150 > "$dir/out.txt" 2>&1 || true
cat "$dir/out.txt" | grep -v "^work " || true
frames=$(sed -n 's/.*: frames \([0-9]*\),.*/\1/p' "$dir/out.txt")
[ -n "$frames" ] && [ "$frames" -ge 50 ] ||
  { echo "FlightGear sent ${frames:-no} frames: skipped"; exit 77; }
grep -q "washout live: engaged" "$dir/out.txt"
grep -q "^washout live: parked" "$dir/out.txt"
grep -q "time jumps 0;" "$dir/out.txt" || { echo "host time jumped"; exit 1; }
[ "$(($(wc -l < "$dir/live.csv") - 1))" -gt "$frames" ] # the steps between its frames filled
echo "FlightGear streamed $frames frames into washout live: engaged, filled, parked"
