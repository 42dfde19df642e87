#!/usr/bin/env bash
# Instructions per stepper step and per pipeline frame, by callgrind (stable where wall time is not):
# (Ir at 11000 steps − Ir at 1000 steps) / 10000, for each mode.  Needs valgrind and
# the bench preset (cmake --workflow --preset bench).
set -euo pipefail
cd "$(dirname "$0")/.."
loop=./build/bench/tests/bench/step_loop
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$loop" "$@" 2>&1 >/dev/null |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
for mode in "corrected 0" "corrected 1" "listing 0" "listing 1"; do
  set -- $mode
  a=$(count 1000 "$1" "$2")
  b=$(count 11000 "$1" "$2")
  echo "$1, K $( [ "$2" = 1 ] && echo nonzero || echo zero ): $(( (b - a) / 10000 )) instructions per step"
done
for machine in report-gantry hexapod-generic; do
  a=$(count 1000 pipeline "$machine")
  b=$(count 11000 pipeline "$machine")
  echo "pipeline, $machine: $(( (b - a) / 10000 )) instructions per frame"
done
