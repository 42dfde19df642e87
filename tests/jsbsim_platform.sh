#!/usr/bin/env bash
# The platform's stream from the real host: Debian's JSBSim flies the steep turn in real
# time (--realtime) streaming its socket output at RATE Hz into `washout live` with the
# defaults a new user has (--preset landing-case1-T10 --machine M --heading washout, the
# platform at 60 Hz); the platform's packets are captured at their socket with their
# arrival times (tools/udp/record.py --arrival) and held to the machine at the tick by
# platform_check: travel, velocity, acceleration (gantry axes or hexapod legs), the
# actuators those of the pose, SEQ without a gap, parked at exact neutral first and last.
# Usage: jsbsim_platform.sh WASHOUT_CLI TOOLS_DIR PLATFORM_CHECK [SECONDS=25]
# Runs JSBSim at 20 and 120 Hz on report-gantry, and at 20 Hz on hexapod-generic.
# Exits 77 (skipped) without Debian's flightgear package.
set -uo pipefail
cli=$1 tools=$2 check=$3 seconds=${4:-25}
[ -x /usr/games/JSBSim ] && [ -d /usr/share/games/flightgear/Aircraft/c172p ] ||
  { echo "skipped: needs Debian's flightgear package (JSBSim, the c172p)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$tools/jsbsim/root.sh" "$dir/root" || exit 1
# Below Linux's ephemeral range (32768-60999), apart from the other live tests'.
port=$((14100 + $$ % 2000 * 2))
failed=0
for run in "20 report-gantry" "120 report-gantry" "20 hexapod-generic"; do
  read -r rate machine <<< "$run"
  name="jsbsim-${rate}Hz-$machine"
  p=$port q=$((port + 1)); port=$((port + 2))
  sed "s|PORT|$p|; s|rate=\"120\"|rate=\"$rate\"|" "$tools/jsbsim/socket.xml" > "$dir/root/socket-$name.xml"
  python3 "$tools/udp/record.py" "127.0.0.1:$q" "$dir/$name.cap" --arrival --idle 3 \
    --ready "$dir/$name.ready" 2> /dev/null &
  capture=$!
  for _ in $(seq 100); do [ -e "$dir/$name.ready" ] && break; sleep 0.1; done
  "$cli" live --listen "127.0.0.1:$p" --format jsbsim --machine "$machine" --engage auto \
    --preset landing-case1-T10 --heading washout --send "127.0.0.1:$q" --idle-timeout 2 \
    > "$dir/$name.out" 2> "$dir/$name.err" &
  bridge=$!
  sleep 0.5
  (cd "$dir/root" && /usr/games/JSBSim --root=. --script=scripts/steep-turn.xml \
     --logdirectivefile="socket-$name.xml" --realtime --end="$seconds" --nohighlight \
     > "$dir/$name.jsbsim.log" 2>&1) || { tail -5 "$dir/$name.jsbsim.log"; failed=$((failed + 1)); }
  wait "$bridge" || { echo "$name: the bridge exited $?"; cat "$dir/$name.err"; failed=$((failed + 1)); }
  wait "$capture"
  result=$("$check" "$dir/$name.cap" --machine "$machine" --rate 60)
  rc=$?
  echo "$name: $(echo "$result" | sed "s|^$dir/||" | paste -sd ' ' -)"
  grep -o "frames [0-9]*,.*" "$dir/$name.out" | head -1 | sed 's/^/  bridge: /'
  grep "^latency" "$dir/$name.out" | sed 's/^/  bridge /'
  grep -E "host frame interval|real time" "$dir/$name.err" | sed 's/^/  /'
  ((rc == 0)) || failed=$((failed + 1))
done
echo "$failed of 3 JSBSim platform streams outside the machine or broken"
((failed == 0))
