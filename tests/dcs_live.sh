#!/usr/bin/env bash
# DCS World into the live bridge, through the shipped exporter itself: data/dcs/Export.lua
# runs under lua5.1 with LuaSocket (Debian's lua5.1 and lua-socket) against DCS's export
# functions stubbed to replay a committed flight (tests/dcs/stub.lua, data/tracking.csv,
# written from DCS's documented axes, not from washout's code), its destination set by
# WASHOUT_HOST and WASHOUT_PORT:
#   1. run once into tools/udp/record.py: the recording; once into `washout live --format
#      dcs`: the bridge's log is `washout replay --format dcs` of the recording, to the byte,
#      and within 1e-9 (relative above 1) of `washout replay` of the flight itself;
#   2. the platform's packets captured at their socket are inside the machine;
#   3. the exporter defined before it is chained (start, every frame, stop), and a frame
#      without an aircraft sends nothing (the stub checks both);
#   4. without WASHOUT_HOST and WASHOUT_PORT it sends to its default, 127.0.0.1:5610.
# Exit 77 (skipped) without lua5.1 or LuaSocket.
# Usage: dcs_live.sh WASHOUT_CLI DATA_DIR TOOLS_DIR PLATFORM_CHECK
set -euo pipefail
cli=$1 data=$2 tools=$3 check=$4
here=$(dirname "$0")
command -v lua5.1 > /dev/null && lua5.1 -e 'require("socket")' 2> /dev/null ||
  { echo "skipped: needs lua5.1 and lua-socket (tools/debian/optional-packages.txt)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# shellcheck source=live_lib.sh
source "$here/live_lib.sh"
# Below Linux's ephemeral range (32768-60999), apart from the other live tests'.
port=$((9000 + $$ % 300 * 3))
p=$port q=$((port + 1)) r=$((port + 2))
flight="$data/tracking.csv"
export_lua="$data/dcs/Export.lua"
args=(--machine report-gantry --preset landing-case1-stable --h 0.05)
flown_after_startup "$flight" "$dir/flown.csv"
"$cli" replay "$dir/flown.csv" "${args[@]}" -o "$dir/flight.csv" > /dev/null

# 1. The recording, then the bridge.
python3 "$tools/udp/record.py" "127.0.0.1:$r" "$dir/dcs.rec" --idle 1 --ready "$dir/rec.ready" 2> /dev/null &
recorder=$!
wait_for 20 test -e "$dir/rec.ready"
lua5.1 "$here/dcs/stub.lua" "$export_lua" "$flight" 200 127.0.0.1 "$r"
wait "$recorder"
start_capture dcs "$q"
# --watchdog 2: a sender that hiccups on a loaded machine would (rightly) park the machine
# beyond the default watchdog, and the log would differ from the replay (as live_loopback.sh).
"$cli" live --listen "127.0.0.1:$p" --format dcs "${args[@]}" --engage auto --rate 60 \
  --max-time-factor 10 --watchdog 2 --send "127.0.0.1:$q" --idle-timeout 3 --log "$dir/dcs.csv" \
  > "$dir/dcs.out" 2> "$dir/dcs.err" &
pid=$!
sleep 0.5
lua5.1 "$here/dcs/stub.lua" "$export_lua" "$flight" 50 127.0.0.1 "$p"
wait "$pid" || { cat "$dir/dcs.err"; exit 1; }
wait "$capture"
grep -o "datagrams [0-9]*: frames [0-9]*, [^;]*" "$dir/dcs.out"
same_as_replay dcs "$dir/dcs.rec" dcs "${args[@]}"
python3 "$tools/compare_columns.py" "$dir/dcs.csv" "$dir/flight.csv" --tolerance 1e-9 --relative |
  sed "s/^/against the flight's own replay: /"
# 2.
check_platform dcs report-gantry 60

# 4. The default destination (skipped if the port is taken).
head -n 5 "$flight" > "$dir/short.csv"
if python3 "$tools/udp/record.py" 127.0.0.1:5610 "$dir/default.rec" --idle 1 --first 5 \
     --ready "$dir/default.ready" 2> /dev/null & wait_for 10 test -e "$dir/default.ready"; then
  lua5.1 "$here/dcs/stub.lua" "$export_lua" "$dir/short.csv" 50 > /dev/null
  wait
  [[ $(grep -c '^washout-dcs,1,' "$dir/default.rec") == 3 ]] ||
    { echo "without WASHOUT_HOST and WASHOUT_PORT: not 3 frames at 127.0.0.1:5610"; exit 1; }
  echo "without WASHOUT_HOST and WASHOUT_PORT: the frames went to 127.0.0.1:5610"
else
  echo "127.0.0.1:5610 is taken here: the default destination not checked"
fi
echo "DCS's Export.lua under lua5.1 drives the bridge: log equal to the offline replay, platform stream inside the machine"
