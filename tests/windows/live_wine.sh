#!/usr/bin/env bash
# The Windows live bridge under wine (its sockets Asio's), fed over UDP loopback the JSBSim
# stream recorded from a real run (data/jsbsim/steep-turn.udp.txt, tools/udp/replay.py), its
# platform packets captured at their socket (tools/udp/record.py) and held to the machine by
# the Linux build's platform_check (tests/live_lib.sh):
#   1. every packet captured is inside report-gantry at the 60 Hz tick, and the machine engaged;
#   2. the bridge's log is the Windows CLI's own offline replay of the stream, to the byte;
#   3. and the Linux CLI's offline replay within 1e-9 (replay_matches_linux.sh: libm's last bit).
# Usage: live_wine.sh LINUX_CLI PLATFORM_CHECK WINE WINDOWS_CLI DATA_DIR TOOLS_DIR
set -euo pipefail
linux=$1 check=$2 wine=$3 windows=$4 data=$5 tools=$6
for f in "$linux" "$check"; do
  [ -x "$f" ] || { echo "no $f: build the release preset's washout-cli and platform_check first"; exit 77; }
done
cli=$linux
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# shellcheck source=../live_lib.sh
. "$(dirname "$0")/../live_lib.sh"
stream="$data/jsbsim/steep-turn.udp.txt"
port=$((22200 + $$ % 4000))
replay=(--format jsbsim --machine report-gantry --preset landing-case1-stable)

start_capture platform $((port + 1))
"$wine" "$windows" live --listen "127.0.0.1:$port" "${replay[@]}" --rate 60 --engage auto \
  --max-time-factor 1000 --watchdog 2 --idle-timeout 2.5 --send "127.0.0.1:$((port + 1))" \
  --log "$dir/live.csv" > "$dir/live.out" 2> "$dir/live.err" &
bridge=$!
# wine takes a second or more to start: the bridge is listening once it says so.
wait_for 60 grep -q "^washout live: listening" "$dir/live.err" ||
  { cat "$dir/live.err"; echo "the bridge did not start"; exit 1; }
python3 "$tools/udp/replay.py" "$stream" "127.0.0.1:$port" --rate 3000 > /dev/null
wait "$bridge" || { cat "$dir/live.err"; echo "the bridge did not exit 0"; exit 1; }
wait "$capture"
tr -d '\r' < "$dir/live.out"
# 15122 frames: the first 360 (3 s at 120 Hz) the host's start-up, not flown (hosts.hpp).
grep -q "frames 14762, labels 1, garbage 0" "$dir/live.out" && grep -q "start-up 360, " "$dir/live.out" ||
  { echo "the bridge did not take the stream's 15122 frames (14762 flown)"; exit 1; }

check_platform platform report-gantry 60
echo "1: $(wc -l < "$dir/platform.cap") platform packets captured, inside report-gantry"

"$wine" "$windows" replay "$stream" "${replay[@]}" -o "$dir/windows-offline.csv" > /dev/null
cmp "$dir/live.csv" "$dir/windows-offline.csv" ||
  { echo "the bridge's log differs from the Windows CLI's offline replay"; exit 1; }
echo "2: the bridge's log is washout.exe replay of the stream ($(($(wc -l < "$dir/live.csv") - 1)) rows)"

"$linux" replay "$stream" "${replay[@]}" -o "$dir/linux-offline.csv" > /dev/null
python3 "$tools/compare_columns.py" "$dir/linux-offline.csv" "$dir/live.csv" --tolerance 1e-9 \
  --relative > /dev/null || { echo "the bridge's log differs from the Linux replay beyond 1e-9"; exit 1; }
echo "3: and the Linux CLI's replay within 1e-9"
