#!/usr/bin/env bash
# The still cab's Σẽ² (E_fixed² × the samples counted) on every JSBSim flight from its first
# frame under the default referee, with no engage window (a replay without a machine) and
# with windows of 3, 5 and 10 s (report-gantry with its engage_time set so): where a host's
# start-up ends, and so hosts::kHostStartup (docs/perception.md, "A host's start-up").  Each
# log is read from a copy whose Time is 1000 s later, so that no frame of it is a start-up's
# (a replay of the log itself begins after the start-up).
# Usage: tools/engage_window.sh  (WASHOUT_CLI names another build's CLI)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${WASHOUT_CLI:-$here/../build/release/src/washout}
data=$here/../data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sum_e2() {  # the summary's E_fixed² × rows
  python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["perceived_error"]; print("%.0f" % (p["fixed"]**2 * p["rows"]))' "$1"
}
for window in 3 5 10; do
  sed "s/\"engage_time\": [0-9.]*/\"engage_time\": $window/" "$data/machines/report-gantry.json" \
    > "$work/gantry-$window.json"
done
echo "| flight | none | 3 s | 5 s | 10 s |"
echo "|---|---|---|---|---|"
for log in "$data"/jsbsim/*.jsbsim.csv; do
  name=$(basename "$log" .jsbsim.csv)
  flight=$work/$name.jsbsim.csv
  awk -F, -v OFS=, -v CONVFMT=%.12g -v OFMT=%.12g 'NR > 1 { $1 = $1 + 1000 } { print }' "$log" \
    > "$flight"
  row="| $name"
  "$cli" replay "$flight" --format jsbsim --preset landing-case2-stable -o "$work/out.csv" \
    --summary "$work/none.json" > /dev/null
  row="$row | $(sum_e2 "$work/none.json")"
  for window in 3 5 10; do
    "$cli" replay "$flight" --format jsbsim --preset landing-case2-stable \
      --machine "$work/gantry-$window.json" -o "$work/out.csv" --summary "$work/w.json" > /dev/null
    row="$row | $(sum_e2 "$work/w.json")"
  done
  echo "$row |"
done
