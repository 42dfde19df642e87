#!/usr/bin/env bash
# Regenerates data/presets/tuned-{quasi-optimum,classical}-MACHINE.json for both built-in
# machines (and the rotary hexapod's quasi-optimum, at the end), each the same way: `washout tune` from landing-case2-stable (the classical from
# its defaults, with that row's index weights and heading stage) on the training flights
# (the report's three tasks, JSBSim's steep turn and turbulence: a manoeuvre and a disturbance,
# so that the tuning prices a quick tilt against the noise it passes), the held-out flights
# reported apart (the other JSBSim flights; the judge adds the FlightGear recording), the geometric
# mean of E/E_fixed minimised by BOBYQA from several starts.  The quasi-optimum's first
# start has docs/errata.md item 28's extensions on (the attitude's weight in the index with
# its tilt coordination, a floor on the γ gain, the rotation scaled to 0.2): the valley where
# they act together is one the other starts (a Halton sequence over 21 knobs) do not find.
# Its tilt target's specific force is low-passed at 0.1 s (item 28(f)), fixed, not a knob: the
# referee does not price a cab rate that follows the flight model's step-to-step noise, and
# without it the turbulence's cab rates reverse on half the steps (docs/comparison.md).
# hexapod-generic's first start is report-gantry's result, for both washouts: the machines
# differ only in their limits, and a washout tuned for the larger one that stays inside the
# smaller is a start BOBYQA from the row alone did not reach (0.851 against 0.892, session 17).
# Then report-gantry is tuned again from hexapod-generic's result, and that file is kept: in
# session 26 the classical's first pass on report-gantry reached 0.8533 on the training flights
# and 2.1471 on the held-out ones; its continuation 0.8743 and 0.8711 (docs/perception.md).

# Usage: tools/tune_presets.sh [WASHOUT_CLI] [EVALUATIONS] [STARTS] [ALGORITHMS]
# ALGORITHMS: "quasi-optimum classical" (the default), or one of them: regenerates that law's
# files only (the classical's were tuned again alone when its yaw_washout knob began to reach it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cli=${1:-$here/../build/release/src/washout}
evaluations=${2:-1600}
starts=${3:-4}
read -r -a algorithms <<<"${4:-quasi-optimum classical}"
data=$here/../data
train=("$data/tracking.csv" "$data/landing.csv" "$data/pullup.csv"
       "$data/jsbsim/steep-turn.jsbsim.csv" "$data/jsbsim/turbulence.jsbsim.csv")
hold=("$data/jsbsim/approach-touchdown.jsbsim.csv" "$data/jsbsim/holding.jsbsim.csv"
      "$data/jsbsim/stall.jsbsim.csv")
extensions=(--omega-floor-sq 0.1 --attitude-weight 1 --tilt-coordination 1 --rotation-scale 0.2
            --tilt-force-time 0.1)
previous=
for machine in report-gantry hexapod-generic report-gantry; do
  for algorithm in "${algorithms[@]}"; do
    out="$data/presets/tuned-$algorithm-$machine.json"
    start=(--preset landing-case2-stable --algorithm "$algorithm")
    [[ $algorithm == quasi-optimum ]] && start+=("${extensions[@]}")
    [[ -n $previous ]] && start=(--preset-file "$data/presets/tuned-$algorithm-$previous.json")
    echo "== $algorithm on $machine -> ${out#"$here/../"}"
    "$cli" tune "${train[@]}" --hold-out "${hold[@]}" --machine "$machine" "${start[@]}" \
      --evaluations "$evaluations" --starts "$starts" -o "$out" 2> /dev/null
  done
  previous=$machine
done
# The rotary hexapod (rotary-hexapod-diy, a home rig of 0.5-ft cranks): the quasi-optimum
# only, 1200 evaluations, 2 starts: the "fit to a new machine" of issue 40, a short tune
# from the nearest file.  That was hexapod-generic's the first time (a machine of the same
# freedoms and far more travel, whose file kept the small rig on its stops on most of the
# FlightGear turn's steps); since, it is the rig's own file, continued (from hexapod-generic's
# tuned after the host's start-up left the flights it stopped at a training objective of
# 0.955, from its own at 0.949).
if [[ " ${algorithms[*]} " == *" quasi-optimum "* ]]; then
  out="$data/presets/tuned-quasi-optimum-rotary-hexapod-diy.json"
  from=$out
  [[ -e $from ]] || from="$data/presets/tuned-quasi-optimum-hexapod-generic.json"
  echo "== quasi-optimum on rotary-hexapod-diy -> ${out#"$here/../"}"
  "$cli" tune "${train[@]}" --hold-out "${hold[@]}" --machine rotary-hexapod-diy \
    --preset-file "$from" --evaluations 1200 --starts 2 -o "$out" 2> /dev/null
fi
# The seat movers and the yaw turntable are not refitted here: their files are
# tools/fit_seat_preset.py's quick fit of hexapod-generic's quasi-optimum of commit ef85c7b
# ("fitted" in each).  Refitted from the file tuned after the host's start-up left the
# flights (hosts::in_startup), seat-2dof-diy was limited on 5.87 % of the stall's steps,
# against 4.34 % with its file as it is (`washout replay … --machine seat-2dof-diy`).
