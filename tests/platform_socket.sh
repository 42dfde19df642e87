#!/usr/bin/env bash
# The platform's side of the live bridge's socket, held to the machine's limits at the
# platform's tick: for each host scenario of tools/udp/adversary.py (a 20-Hz host playing
# the recorded steep turn, data/jsbsim/steep-turn.udp.txt) and each built-in machine,
#   the capture (tools/udp/record.py --arrival) listens on Q,
#   `washout live --listen P ... --send Q --rate 60 --idle-timeout 2` bridges,
#   the adversary sends into P; the bridge parks once the host is gone and ends at its
#   idle timeout; then platform_check reads the capture: every packet inside the
#   machine's travel, velocity and acceleration at Δ = 1/rate, the actuators those of
#   the pose, SEQ without gap, parked at exact neutral first and last.
# First, platform_check is shown to fail on a hand-made capture with one velocity step
# over the limit and one sequence gap, and to pass the same capture without them.
#
# Usage: platform_socket.sh WASHOUT_CLI DATA_DIR TOOLS_DIR PLATFORM_CHECK
# Environment: PLATFORM_SECONDS (host seconds sent, default 20), PLATFORM_JOBS (runs at
# once, default 2: each run is mostly waiting on the wall clock), PLATFORM_KEEP=DIR (keep
# the captures there), PLATFORM_ONLY (a regular expression of run names to keep).
set -uo pipefail
cli=$1 data=$2 tools=$3 check=$4
stream="$data/jsbsim/steep-turn.udp.txt"
seconds=${PLATFORM_SECONDS:-20}
jobs_max=${PLATFORM_JOBS:-2}
if [[ -n ${PLATFORM_KEEP:-} ]]; then
  dir=$PLATFORM_KEEP
  mkdir -p "$dir"
else
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
fi
# Below Linux's ephemeral range (32768-60999): no other socket is given these ports.
port=$((10000 + $$ % 2000 * 2))

# --- The checker can fail. --------------------------------------------------------
# report-gantry at 60 Hz: parked at neutral, a 0.5-ft step of x at seq 10 (30 ft/s, the
# limit 10 ft/s), back; seq 15 missing; parked at neutral at the end.
handmade() {  # handmade FILE STEP GAP
  local file=$1 step=$2 gap=$3 seq x state
  : > "$file"
  for seq in $(seq 0 30); do
    [[ $gap == 1 && $seq == 15 ]] && continue
    x=0 state=parked
    if ((seq >= 10 && seq <= 12)); then state=running; fi
    if [[ $step == 1 && $seq == 10 ]]; then x=0.5; fi
    printf '%s washout,%d,%s,%s,0,%s,0,0,0,0,0,%s,0,0,0,0,0\n' \
      "$(awk -v s="$seq" 'BEGIN { printf "%.6f", 1000 + s / 60 }')" "$seq" "$((seq / 3))" \
      "$state" "$x" "$x" >> "$file"
  done
}
handmade "$dir/clean.cap" 0 0
handmade "$dir/bad.cap" 1 1
"$check" "$dir/clean.cap" --machine report-gantry --rate 60 > "$dir/clean.check"
rc=$?
cat "$dir/clean.check"
[[ $rc == 0 ]] || { echo "platform_check refused a clean hand-made capture (exit $rc)"; exit 1; }
"$check" "$dir/bad.cap" --machine report-gantry --rate 60 > "$dir/bad.check"
rc=$?
cat "$dir/bad.check"
[[ $rc == 1 ]] && grep -q "FAIL: seq 10: a1 x velocity 30 ft/s > 10" "$dir/bad.check" &&
  grep -q "sequence 1" "$dir/bad.check" ||
  { echo "platform_check did not fail the hand-made capture as it should (exit $rc)"; exit 1; }
echo "checker: passes the clean hand-made capture, fails the one with a velocity step and a gap"

# --- The bridge against each host. ------------------------------------------------
# shellcheck source=live_lib.sh
source "$(dirname "$0")/live_lib.sh"  # wait_for

run() {  # run NAME MACHINE RATE SCENARIO: writes $dir/NAME.result
  local name=$1 machine=$2 rate=$3 scenario=$4 p=$5 q=$6 sender capture rc
  rm -f "$dir/$name".*
  python3 "$tools/udp/record.py" "127.0.0.1:$q" "$dir/$name.cap" --arrival --idle 1.5 \
    --ready "$dir/$name.ready" 2> /dev/null &
  capture=$!
  wait_for 20 test -e "$dir/$name.ready" || { echo "$name: the capture did not start" > "$dir/$name.result"; return; }
  # The sender first, ready to go once the bridge's first packet is in the capture (the
  # bridge is bound and ticking): its idle timeout runs from its start.
  python3 "$tools/udp/adversary.py" "$stream" "127.0.0.1:$p" --scenario "$scenario" \
    --host-rate 20 --from-time 3 --seconds "$seconds" --log "$dir/$name.sent" \
    --wait-for "$dir/$name.cap" \
    > "$dir/$name.adversary" 2>&1 &
  sender=$!
  sleep 1
  "$cli" live --listen "127.0.0.1:$p" --format jsbsim --machine "$machine" --engage auto \
    --preset landing-case1-T10 --heading washout --send "127.0.0.1:$q" --rate "$rate" \
    --idle-timeout 2 > "$dir/$name.out" 2> "$dir/$name.err"
  rc=$?
  wait "$sender"
  wait "$capture"
  {
    printf '%-28s ' "$name"
    [[ $rc == 0 ]] || printf 'bridge exit %d; ' "$rc"
    "$check" "$dir/$name.cap" --machine "$machine" --rate "$rate" --sent "$dir/$name.sent" |
      sed "s|^$dir/||" | paste -sd ' ' -
    # A parked machine is trivially inside: every scenario must have engaged.
    grep -qE ",(engaging|running)," "$dir/$name.cap" || printf 'FAIL: the machine never engaged; '
    echo "  bridge: $(grep -o 'frames [0-9]*, .*starved [0-9]*' "$dir/$name.out")"
  } > "$dir/$name.result"
}

runs=()
for s in slow nominal first-gap burst jitter fast pause drop garbage silence; do
  runs+=("gantry-$s report-gantry 60 $s")
done
for s in nominal first-gap burst fast pause; do
  runs+=("hexapod-$s hexapod-generic 60 $s")
done
runs+=("gantry-nominal-1000Hz report-gantry 1000 nominal")

names=()
for r in "${runs[@]}"; do
  read -r name machine rate scenario <<< "$r"
  [[ -n ${PLATFORM_ONLY:-} && ! $name =~ $PLATFORM_ONLY ]] && continue
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n; done
  run "$name" "$machine" "$rate" "$scenario" "$port" "$((port + 1))" &
  port=$((port + 2))
  names+=("$name")
done
wait

failed=0
for name in "${names[@]}"; do
  cat "$dir/$name.result"
  grep -q "FAIL\|bridge exit\|did not start\|no packet" "$dir/$name.result" && failed=$((failed + 1))
done
echo "$failed of ${#names[@]} platform streams outside the machine or broken"
((failed == 0))
