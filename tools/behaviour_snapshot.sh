#!/usr/bin/env bash
# The CLI's outputs on a fixed set of commands, into OUT (one file per command, and what it
# printed): run it before and after a change that must not change behaviour, then
#   diff -r BEFORE AFTER
# The commands run in OUT and name their outputs relative to it, so that two snapshots
# differ only where the outputs do.  Every law, every option of the parameter table, preset files, the machines, heading
# modes, the fits, a sweep, the OMCT, the referee and the report.  About a minute.
# Usage: tools/behaviour_snapshot.sh WASHOUT_CLI OUT
set -euo pipefail
cli=$(realpath "$1") out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
ln -sfn "$root/data" "$out/data"  # so that the outputs name data/... wherever the tree is
data=data
n=0
run() {  # run NAME ARGS...: the CLI with ARGS, stdout+stderr into OUT/NAME.txt
  local name=$1; shift
  n=$((n + 1))
  (cd "$out" && "$cli" "$@" > "$name.txt" 2>&1) || echo "exit $?" >> "$out/$name.txt"
}
turn=$data/jsbsim/steep-turn.jsbsim.csv
run replay-report replay "$data/landing.csv" -o "replay-report.csv" --preset landing-case1-T10
run replay-listing replay "$data/tracking.csv" -o "replay-listing.csv" --preset tracking-case2-T40 --mode listing
run replay-explicit replay "$data/landing.csv" -o "replay-explicit.csv" --T 10 --eps 0.085 --k 130 \
  --d 15,10,15 --k-beta 0.3 --k-omega 2 --beta-max-sq 300 --g 32.174 --beta-floor-sq 0.5 \
  --omega-floor-sq 1e-4 --heading initial --yaw-washout 0.03Hz
run replay-stable replay "$turn" --format jsbsim -o "replay-stable.csv" --preset landing-case2-stable \
  --machine report-gantry --heading washout --summary "replay-stable.json"
run replay-options replay "$turn" --format jsbsim -o "replay-options.csv" --preset landing-case1-T10 \
  --machine hexapod-generic --heading washout --yaw-washout 0.3 --attitude-return 4 --gamma-leak 5 \
  --tilt-rate-max 2.5 --tilt-gain-fraction 0.4 --attitude-limit 12 --accel-limit 6 \
  --attitude-accel-limit 40 --trim-return 0.4 --h 0.05
run replay-classical replay "$turn" --format jsbsim -o "replay-classical.csv" --algorithm classical \
  --preset landing-case2-stable --machine report-gantry --heading washout --summary "replay-classical.json"
run replay-classical-options replay "$data/pullup.csv" -o "replay-classical-options.csv" \
  --algorithm classical --classical-scale 0.5 --classical-force-limit 12 --classical-hp-omega 1.1 \
  --classical-hp-zeta 0.9 --classical-hp-break 0.2 --classical-tilt-omega 1.5 --classical-tilt-rate 4 \
  --classical-rotation-scale 0.7 --classical-rotation-break 0.4 --attitude-limit 15 --accel-limit 5 \
  --attitude-accel-limit 30 --machine hexapod-generic
run replay-file-quasi replay "$turn" --format jsbsim -o "replay-file-quasi.csv" \
  --preset-file "$data/presets/tuned-quasi-optimum-hexapod-generic.json" --machine hexapod-generic --heading washout
run replay-file-classical replay "$turn" --format jsbsim -o "replay-file-classical.csv" --algorithm classical \
  --preset-file "$data/presets/tuned-classical-hexapod-generic.json" --machine hexapod-generic --heading washout
run replay-fg replay "$data/flightgear/c172p-turn.udp.txt" --format flightgear --h 0.008333333333333333 \
  --machine report-gantry --preset landing-case1-stable -o "replay-fg.csv"
run replay-fit replay "$data/landing.csv" -o "replay-fit.csv" --preset landing-case1-T10 --fit-eps 6
run sweep sweep "$data/landing.csv" "$data/pullup.csv" -o "sweep.csv" --preset landing-case1-T10 \
  --vary eps=0.01,0.1 --vary T=2:20:3 --vary d_x=8,12 --threads 2
run compare compare --out "compare" --no-figures
run omct omct --machine hexapod-generic --preset landing-case2-stable --out "omct" --no-figures
run omct-classical omct --machine report-gantry --algorithm classical --preset landing-case2-stable \
  --out "omct-classical" --no-figures
run score score "$data/landing.csv" "replay-report.csv" --machine report-gantry --summary "score.json"
run tune-quasi tune "$data/landing.csv" "$data/pullup.csv" --machine hexapod-generic \
  --preset landing-case2-stable -o "tune-quasi.json" --evaluations 6 --threads 2
run tune-classical tune "$data/landing.csv" "$data/pullup.csv" --machine hexapod-generic --algorithm classical \
  --preset landing-case2-stable -o "tune-classical.json" --evaluations 6 --threads 2
run report report --out "report" --no-figures
run presets presets
run machines machines
echo "$n commands into $out"
