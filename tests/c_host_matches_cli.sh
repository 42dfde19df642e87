#!/usr/bin/env bash
# A C (and a Fortran) host over the C interface replay a task and a real flight and get
# the CLI's numbers, exactly: `washout replay INPUT --preset P --machine M --heading washout`;
# and the C hosts the classical washout (washout_config.algorithm), exactly `washout replay
# INPUT --algorithm classical [--preset P] --machine M --heading washout` (the Fortran
# host takes no algorithm argument: the quasi-optimum).  Then
# both, given the recommended preset files (data/presets/tuned-*.json, for each law and
# machine) through washout_config.preset_file, get `washout replay INPUT --preset-file
# FILE --machine M`'s numbers.
# Usage: c_host_matches_cli.sh CLI OUTDIR DATA HOST [HOST ...]
set -euo pipefail
cli=$1 out=$2 data=$3
shift 3
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
for run in "landing.csv landing-case2-stable report-gantry quasi-optimum" \
           "jsbsim/steep-turn.jsbsim.csv tracking-case4-stable hexapod-generic quasi-optimum" \
           "pullup.csv - report-gantry classical" \
           "jsbsim/steep-turn.jsbsim.csv landing-case1-T10 hexapod-generic classical"; do
  read -r input preset machine algorithm <<<"$run"
  path=$data/$input
  if [[ $input == *.jsbsim.csv ]]; then  # the hosts read the replay format: convert the log
    path=$out/$(basename "$input" .jsbsim.csv).replay.csv
    "$cli" convert "$data/$input" -o "$path" > /dev/null
  fi
  preset_option=()
  [ "$preset" = - ] || preset_option=(--preset "$preset")
  "$cli" replay "$path" "${preset_option[@]}" --algorithm "$algorithm" --machine "$machine" \
    --heading washout -o "$out/cli.csv" >/dev/null
  host_algorithm=()  # the quasi-optimum: the hosts' default, no argument
  [ "$algorithm" = quasi-optimum ] || host_algorithm=("$algorithm")
  for host in "$@"; do
    [ "$algorithm" = quasi-optimum ] || [[ $(basename "$host") == washout_c_host* ]] || continue
    "$host" "$path" "$preset" "$machine" "$out/host.csv" "${host_algorithm[@]}"
    echo -n "$(basename "$host") $input $preset $machine $algorithm: "
    python3 "$here/tools/compare_columns.py" "$out/cli.csv" "$out/host.csv"
  done
done
for machine in report-gantry hexapod-generic; do
  for algorithm in quasi-optimum classical; do
    file=$data/presets/tuned-$algorithm-$machine.json
    path=$out/steep-turn.replay.csv
    "$cli" replay "$path" --preset-file "$file" --machine "$machine" -o "$out/cli.csv" >/dev/null
    for host in "$@"; do
      "$host" "$path" "$file" "$machine" "$out/host.csv"
      echo -n "$(basename "$host") steep-turn $(basename "$file") $machine: "
      python3 "$here/tools/compare_columns.py" "$out/cli.csv" "$out/host.csv"
    done
  done
done
