#!/usr/bin/env bash
# X-Plane into the live bridge over loopback, in the packets X-Plane documents, from a
# committed flight (data/pullup.csv) written out by tools/xplane/send.py from X-Plane's own
# conventions (not from washout's code):
#   rref: the sender plays X-Plane; the bridge subscribes to the datarefs (--xplane), the
#         sender answers with RREF replies and checks that the bridge renews and, at the end,
#         ends the subscriptions;
#   data: the sender sends the Data Output screen's DATA rows 1, 4, 16, 17.
# For each: the bridge's log is `washout replay --format xplane` of the recording of the
# datagrams sent, to the byte; the same within 1e-4 (relative above 1) of `washout replay` of the flight itself
# (the load factors, angles and time went through X-Plane's 32-bit floats: nothing else
# differs); and the platform's packets captured at their socket are inside the machine.
# Usage: xplane_live.sh WASHOUT_CLI DATA_DIR TOOLS_DIR PLATFORM_CHECK
set -euo pipefail
cli=$1 data=$2 tools=$3 check=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# shellcheck source=live_lib.sh
source "$(dirname "$0")/live_lib.sh"
# Below Linux's ephemeral range (32768-60999), apart from the other live tests'.
port=$((6000 + $$ % 500 * 6))
flight="$data/pullup.csv"
args=(--machine report-gantry --preset landing-case1-stable --h 0.05)
flown_after_startup "$flight" "$dir/flown.csv"
"$cli" replay "$dir/flown.csv" "${args[@]}" -o "$dir/flight.csv" > /dev/null

for mode in rref data; do
  p=$port q=$((port + 1)) x=$((port + 2)); port=$((port + 3))
  start_capture "$mode" "$q"
  # --watchdog 2: a sender that hiccups on a loaded machine would (rightly) park the machine
  # beyond the default watchdog, and the log would differ from the replay (as live_loopback.sh).
  bridge=(live --listen "127.0.0.1:$p" --format xplane "${args[@]}" --engage auto --rate 60
          --max-time-factor 10 --watchdog 2 --send "127.0.0.1:$q" --idle-timeout 3
          --log "$dir/$mode.csv")
  if [[ $mode == rref ]]; then  # X-Plane first: it waits for the bridge's requests
    python3 "$tools/xplane/send.py" "$flight" --rref "127.0.0.1:$x" --rate 50 \
      --record "$dir/$mode.rec" > "$dir/$mode.sent" &
    sender=$!
    sleep 0.3
    "$cli" "${bridge[@]}" --xplane "127.0.0.1:$x" > "$dir/$mode.out" 2> "$dir/$mode.err"
  else
    "$cli" "${bridge[@]}" > "$dir/$mode.out" 2> "$dir/$mode.err" &
    pid=$!
    sleep 0.5
    python3 "$tools/xplane/send.py" "$flight" --data "127.0.0.1:$p" --rate 50 \
      --record "$dir/$mode.rec" > "$dir/$mode.sent" &
    sender=$!
    wait "$pid"
  fi
  wait "$sender" || { cat "$dir/$mode.sent" "$dir/$mode.err"; exit 1; }
  wait "$capture"
  cat "$dir/$mode.sent"
  grep -o "datagrams [0-9]*: frames [0-9]*, [^;]*" "$dir/$mode.out"
  if [[ $mode == rref ]]; then
    grep -q "renewals [1-9][0-9]*; subscriptions ended 10$" "$dir/$mode.sent" ||
      { echo "rref: the bridge did not renew and end its 10 subscriptions"; exit 1; }
  fi
  same_as_replay "$mode" "$dir/$mode.rec" xplane "${args[@]}"
  # Against the flight itself, to X-Plane's float32 rounding; not the false-cue flags, which
  # are sign tests: on the law's first steps after the settle the cab's cue is near 0 (the
  # fade's start), and the rounding can flip its sign (the cues themselves are compared).
  python3 "$tools/compare_columns.py" "$dir/$mode.csv" "$dir/flight.csv" --tolerance 1e-4 --relative \
    --skip false_cues_beta,false_cues_omega |
    sed "s/^/$mode, against the flight's own replay: /"
  check_platform "$mode" report-gantry 60
done
echo "X-Plane's RREF replies and DATA rows drive the bridge: logs equal to the offline replays, platform streams inside the machine"
