#!/usr/bin/env bash
# Every built-in machine with its recommended preset (washout presets --recommended) on the
# four held-out flights (tools/held_out_ratios.sh's): a line per machine and flight with the
# share of steps the limit stage changed, E/E_fixed under the default referee (both floored
# at 0.01, judge.hpp's ratio), and the commanded actuator range against the machine's.
# Usage: tools/held_out_kinds.sh  (WASHOUT_CLI names another build's CLI)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${WASHOUT_CLI:-$here/../build/release/src/washout}
summary=$(mktemp)
trap 'rm -f "$summary"' EXIT
machines=$("$cli" machines | awk '/^[^ ]/ { print $1 }')
echo "| machine | flight | limited | E/E_fixed | actuators commanded (machine's range) |"
echo "|---|---|---|---|---|"
for machine in $machines; do
  preset=$("$cli" presets --recommended "$machine")
  for flight in jsbsim/approach-touchdown.jsbsim.csv jsbsim/holding.jsbsim.csv \
                jsbsim/stall.jsbsim.csv flightgear/c172p-turn.udp.txt; do
    format=(--format jsbsim)
    [[ $flight == flightgear/* ]] && format=(--format flightgear --h 0.008333333333333333)
    "$cli" replay "$here/../data/$flight" "${format[@]}" --preset-file "$preset" \
      --machine "$machine" -o /dev/null --summary "$summary" > /dev/null
    python3 - "$summary" "$machine" "$(basename "$flight" | sed 's/\..*//')" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
e = s["perceived_error"]
ratio = max(e["total"], 0.01) / max(e["fixed"], 0.01)
span = "-"
for kind, unit in (("leg", "ft"), ("crank", "rad"), ("actuator", "ft")):
    if kind + "_commanded_min" in s:
        span = "%.3f to %.3f %s (%.3f to %.3f)" % (
            s[kind + "_commanded_min"], s[kind + "_commanded_max"], unit,
            s[kind + "_min"], s[kind + "_max"])
print("| %s | %s | %.2f %% | %.3f | %s |" % (
    sys.argv[2], sys.argv[3], 100 * s["limited_fraction"], ratio, span))
EOF
  done
done
