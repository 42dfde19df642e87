#!/usr/bin/env bash
# washout optimum writes a trajectory the referee scores as the optimiser did: washout
# score of its command file (the cab's motion rebuilt from the poses alone) gives its E,
# no pose outside the machine, a normalised score of 0; a replay with --optimum carries
# (E − E_opt)/(E_fixed − E_opt) from its own E and E_fixed; another flight's optimum is
# refused.
# Usage: optimum_cli.sh WASHOUT_CLI DATA_DIR OUT_DIR
set -euo pipefail
cli=$1 data=$2 out=$3
mkdir -p "$out"
"$cli" optimum "$data/pullup.csv" --machine report-gantry -o "$out/opt.csv" \
  --summary "$out/opt.json" 2> /dev/null | tee "$out/opt.txt"
grep -q "; 0 rows limited" "$out/opt.txt"
"$cli" score "$data/pullup.csv" "$out/opt.csv" --machine report-gantry --optimum "$out/opt.json" \
  --summary "$out/score.json" > /dev/null
"$cli" replay "$data/pullup.csv" --preset pullup-case2-stable --machine report-gantry \
  -o "$out/replay.csv" --summary "$out/replay.json" --optimum "$out/opt.json" > /dev/null
if "$cli" replay "$data/landing.csv" --preset landing-case2-stable --machine report-gantry \
  -o "$out/other.csv" --optimum "$out/opt.json" 2> "$out/other.txt"; then
  echo "another flight's optimum was taken"; exit 1
fi
grep -q "rows, this run" "$out/other.txt"
/usr/bin/env python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
opt, score, rep = (json.load(open(f"{d}/{n}.json")) for n in ("opt", "score", "replay"))
E_opt = opt["perceived_error"]["total"]
assert opt["optimum"]["warm_start"] is False and opt["optimum"]["violation"] <= 0
assert abs(score["perceived_error"]["total"] - E_opt) <= 1e-9 * E_opt, (score, E_opt)
assert score["outside_limits"] == 0
assert abs(score["normalised_score"]) <= 1e-9
E, E_fixed = rep["perceived_error"]["total"], rep["perceived_error"]["fixed"]
n = (E - E_opt) / (E_fixed - E_opt)
assert abs(rep["normalised_score"] - n) <= 1e-12 * abs(n) and rep["perceived_error"]["optimum"] == E_opt
assert E > E_opt
print(f"optimum E {E_opt:.4f}, scored from its poses {score['perceived_error']['total']:.4f}; "
      f"pullup-case2-stable E {E:.4f}, normalised {rep['normalised_score']:.3f}")
PY
