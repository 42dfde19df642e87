#!/usr/bin/env bash
# The live bridge over real UDP sockets on loopback, fed by the JSBSim stream recorded
# from a real run (data/jsbsim/steep-turn.udp.txt) through tools/udp/replay.py:
#   1. its log equals `washout replay --format jsbsim` of the same stream, to the byte;
#   2. random datagrams among the frames are counted and change nothing;
#   3. when the stream stops mid-flight the watchdog parks the machine;
#   4. SIGINT parks, then the bridge exits 0;
#   5. the FlightGear stream recorded from a real run (data/flightgear/c172p-turn.udp.txt)
#      gives the log of `washout replay --format flightgear` of the same file;
#   6. the controls: --engage command (the default) stays parked until the owner's engage
#      on its Unix socket (`washout control`); over UDP engage is refused, status answers,
#      estop stops; neither a UDP park nor engage then releases it; the owner's park does,
#      and SIGUSR1 parks the machine home.
# Runs 1-5 send recorded streams faster than real time (up to some 250x): --max-time-factor 1000.
# Usage: live_loopback.sh WASHOUT_CLI DATA_DIR TOOLS_DIR
set -euo pipefail
cli=$1 data=$2 tools=$3
stream="$data/jsbsim/steep-turn.udp.txt"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# Below Linux's ephemeral range (32768-60999), apart from the other live tests'.
port=$((18200 + $$ % 4000))
# --watchdog: the stream is sent faster than real time, and the sender may hiccup; a pause
# beyond the default watchdog would otherwise (rightly) park the machine, and the log would differ.
args=(--format jsbsim --machine report-gantry --preset landing-case1-stable --rate 60 --engage auto
      --max-time-factor 1000)

"$cli" replay "$stream" --format jsbsim --machine report-gantry --preset landing-case1-stable \
  -o "$dir/offline.csv" > /dev/null

live() {  # live NAME [options...]: the bridge in the background, its pid in $pid
  local name=$1; shift
  "$cli" live --listen "127.0.0.1:$port" "${args[@]}" --log "$dir/$name.csv" "$@" \
    > "$dir/$name.out" 2> "$dir/$name.err" &
  pid=$!
  sleep 0.5
}

# 1 and 2: the whole stream at 25x real time, with random datagrams among the frames.
live fuzzed --watchdog 2 --idle-timeout 2.5 --send "127.0.0.1:$((port + 1))"
python3 "$tools/udp/replay.py" "$stream" "127.0.0.1:$port" --rate 3000 --fuzz 7 > "$dir/fuzz.txt"
wait "$pid"
cat "$dir/fuzzed.out"
cmp "$dir/fuzzed.csv" "$dir/offline.csv" || { echo "live log differs from the offline replay"; exit 1; }
fuzz=$(awk '{ print $3 }' "$dir/fuzz.txt")
# 15122 frames: the first 360 (3 s at 120 Hz) the host's start-up, not flown (hosts.hpp).
grep -q "frames 14762, labels 1, garbage 0, truncated $fuzz," "$dir/fuzzed.out" &&
  grep -q "start-up 360, " "$dir/fuzzed.out" ||
  { echo "counts wrong: $fuzz fuzz datagrams sent"; exit 1; }
echo "1, 2: log equal to the offline replay; $fuzz random datagrams counted as truncated"

# 3: the stream stops 25 s into the turn; the bridge parks, then ends at its idle timeout.
port=$((port + 2))
live watchdog --idle-timeout 2.5 --watchdog 1
python3 "$tools/udp/replay.py" "$stream" "127.0.0.1:$port" --rate 3000 --stop-after 3001
wait "$pid"
grep -q "parking: host silent (watchdog)" "$dir/watchdog.err" || { cat "$dir/watchdog.err"; exit 1; }
grep -q "watchdog parks 1;" "$dir/watchdog.out" || { cat "$dir/watchdog.out"; exit 1; }
grep -q "parked" "$dir/watchdog.err"
echo "3: the watchdog parked the machine"

# 4: SIGINT mid-stream.
port=$((port + 2))
live interrupted --watchdog 1
python3 "$tools/udp/replay.py" "$stream" "127.0.0.1:$port" --rate 1000 --stop-after 4000 &
sender=$!
sleep 2
kill -INT "$pid"
wait "$pid" || { echo "the bridge did not exit 0 after SIGINT"; exit 1; }
wait "$sender"
grep -q "parking: interrupted" "$dir/interrupted.err" && grep -q "^washout live: parked" "$dir/interrupted.err" ||
  { cat "$dir/interrupted.err"; exit 1; }
echo "4: SIGINT parked the machine, exit 0"

# 5: FlightGear's stream, its frames 7 to 120 flight-model steps apart.
port=$((port + 2))
fg="$data/flightgear/c172p-turn.udp.txt"
h=0.008333333333333333
"$cli" replay "$fg" --format flightgear --h $h --machine report-gantry \
  --preset landing-case1-stable -o "$dir/fg-offline.csv" > /dev/null
args=(--format flightgear --h $h --machine report-gantry --preset landing-case1-stable --watchdog 1.5
      --idle-timeout 2 --engage auto --max-time-factor 1000)
live flightgear
python3 "$tools/udp/replay.py" "$fg" "127.0.0.1:$port" --rate 1000
wait "$pid"
cmp "$dir/flightgear.csv" "$dir/fg-offline.csv" || { echo "FlightGear: live log differs"; exit 1; }
echo "5: FlightGear stream: log equal to the offline replay ($(($(wc -l < "$dir/fg-offline.csv") - 1)) steps)"

# 6: the controls.
port=$((port + 2))
ctl=$((port + 1))
owner="$dir/owner.sock"
args=(--format jsbsim --machine report-gantry --preset landing-case1-stable --rate 60)
ask() {  # ask WORD: one control datagram over UDP, its one-line answer
  python3 - "$ctl" "$1" << 'PY'
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.settimeout(2)
s.sendto(sys.argv[2].encode(), ("127.0.0.1", int(sys.argv[1])))
print(s.recv(4096).decode().strip())
PY
}
expect() {  # expect WORD PATTERN
  local answer
  answer=$(ask "$1")
  grep -q "$2" <<< "$answer" || { echo "control $1: '$answer' has no '$2'"; exit 1; }
}
live controls --control "127.0.0.1:$ctl" --owner "$owner" --watchdog 1 --idle-timeout 3
python3 "$tools/udp/replay.py" "$stream" "127.0.0.1:$port" --rate 120 --stop-after 840 &
sender=$!
sleep 1
[[ $(stat -c %a "$owner") == 600 ]] || { echo "the owner socket is not mode 0600"; exit 1; }
expect status "state=parked"
expect engage "^refused: engage needs the owner"
sleep 0.5
expect status "pipeline=parked"
"$cli" control "$owner" engage | grep -q "^ok engage" || { echo "owner engage failed"; exit 1; }
sleep 2.5
expect status "pipeline=\(engaging\|running\)"
expect estop "^ok estop"
sleep 1
expect status "state=stopped"
expect engage "^refused"
expect park "^refused: park needs the owner"
reply=$("$cli" control "$owner" engage) && { echo "owner engage while stopped: exit 0"; exit 1; }
grep -q "^refused: stopped" <<< "$reply" || { echo "engage while stopped: '$reply'"; exit 1; }
expect status "state=stopped"
"$cli" control "$owner" park | grep -q "^ok park" || { echo "owner park failed"; exit 1; }
kill -USR1 "$pid"
wait "$sender"
wait "$pid" || { echo "the bridge did not exit 0"; exit 1; }
[[ ! -e $owner ]] || { echo "the owner socket was left behind"; exit 1; }
for line in "engage commanded (owner socket)" "engaged at" "emergency stop (127.0.0.1:" "stopped: parking (owner socket)" "machine at its park pose" "control refused (127.0.0.1:"; do
  grep -qF "$line" "$dir/controls.err" || { cat "$dir/controls.err"; echo "no '$line'"; exit 1; }
done
echo "6: controls: the owner's engage and release on its socket (mode 0600), estop and status over UDP, engage and park over UDP refused, SIGUSR1 parks"
