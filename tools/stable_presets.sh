#!/usr/bin/env bash
# The stabilised presets (issue 11; docs/errata.md items 23-26) measured on report-gantry:
#  1. what each option costs and buys in cue error, added one at a time to a report row
#     on its task;
#  2. every stabilised preset and the classical washout on the tasks and the JSBSim
#     flights: the fraction of steps the limit stage acted on, and the RMS cue errors.
# Run after `cmake --workflow --preset release`; prints markdown tables (docs/validation.md).
set -euo pipefail
cd "$(dirname "$0")/.."
W=./build/release/src/washout
PY=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One replay on report-gantry; prints "| limited % | RMS beta x y z | RMS omega x y z |".
row() {
  local input=$1 format=$2
  shift 2
  "$W" replay "$input" --format "$format" --machine report-gantry "$@" -o "$tmp/o.csv" \
    --summary "$tmp/s.json" >/dev/null
  "$PY" -c '
import json, sys
s = json.load(open(sys.argv[1]))
f = lambda v, p: " ".join("%.*f" % (p, x) for x in v)
print("| %.2f | %s | %s |" % (100 * s["limited_fraction"], f(s["rms_beta_error"], 2),
                              f(s["rms_omega_error"], 4)))' "$tmp/s.json"
}

for base in tracking-case2-T2 landing-case2-T2; do
  task=${base%%-*}
  T=2
  echo "### Options added one at a time: $base on data/$task.csv"
  echo
  echo "| options | limited % | RMS beta error x y z, ft/s^2 | RMS omega error x y z, rad/s |"
  echo "|---|---|---|---|"
  opts=()
  for step in "report's law:" \
              "+ yaw washout:--heading washout" \
              "+ attitude return 4 s:--attitude-return 4" \
              "+ gamma leak T:--gamma-leak $T" \
              "+ gamma gain <= 1/2 limit:--tilt-gain-fraction 0.5" \
              "+ tilt rate <= 3 deg/s:--tilt-rate-max 3" \
              "+ trim return 1.5 rad/s:--trim-return 1.5" \
              "+ law limits 25 deg, 15 ft/s^2, 100 deg/s^2:--attitude-limit 25 --accel-limit 15 --attitude-accel-limit 100"; do
    label=${step%%:*}
    add=${step#*:}
    # shellcheck disable=SC2206
    [[ -n $add ]] && opts+=($add)
    echo "| $label $(row "data/$task.csv" replay --preset "$base" "${opts[@]}")"
  done
  echo
done

echo "### The stabilised presets and the classical washout, --heading washout, on report-gantry"
echo
echo "| law | flight | limited % | RMS beta error x y z, ft/s^2 | RMS omega error x y z, rad/s |"
echo "|---|---|---|---|---|"
laws=$("$W" presets | awk '/-stable /{print $1}')
for law in $laws classical; do
  task=${law%%-*}
  for input in data/tracking.csv data/landing.csv data/pullup.csv data/jsbsim/*.jsbsim.csv; do
    # Each preset on its own task and on every real flight; the classical on everything.
    case $input in
      data/jsbsim/*) format=jsbsim ;;
      data/$task.csv) format=replay ;;
      *) [[ $law == classical ]] || continue; format=replay ;;
    esac
    if [[ $law == classical ]]; then a=(--algorithm classical); else a=(--preset "$law"); fi
    echo "| $law | $(basename "$input" .csv) $(row "$input" "$format" "${a[@]}" --heading washout)"
  done
done
