#!/usr/bin/env bash
# washout tune writes a preset file that washout replay --preset-file reads: the held-out
# flight replayed with it has the perceived error the tuner reported for it, also where the
# law tuned has a parameter that is not a knob (attitude_horizon: the file records it).
# Usage: tune_cli.sh WASHOUT_CLI DATA_DIR OUT_DIR
set -euo pipefail
cli=$1 data=$2 out=$3
mkdir -p "$out"
"$cli" tune "$data/tracking.csv" "$data/landing.csv" --hold-out "$data/pullup.csv" \
  --machine report-gantry --preset landing-case2-stable --attitude-weight 2 --attitude-horizon 0.5 \
  --evaluations 30 -o "$out/tuned.json" \
  2> /dev/null > "$out/tune.txt"
reported=$(sed -n 's/^on the 1 held-out flights: [0-9.]* -> \([0-9.]*\)$/\1/p' "$out/tune.txt")
replayed=$("$cli" replay "$data/pullup.csv" --preset-file "$out/tuned.json" --machine report-gantry \
  -o "$out/pullup.csv" | sed -n 's/^perceived error \([0-9.]*\) thresholds.*/\1/p')
echo "held-out E reported by tune: $reported; by replay --preset-file: $replayed"
[ -n "$reported" ] && [ "$reported" = "$replayed" ]
