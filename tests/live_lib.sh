# What the live bridge's socket tests share (sourced, not run): the capture of the
# platform's packets at their socket and the checks on it and on the bridge's log.
# Needs $cli (the CLI), $tools (tools/), $check (platform_check) and $dir (a scratch folder).

wait_for() {  # wait_for SECONDS TEST...: poll until the test holds
  local until=$((SECONDS + $1)); shift
  until "$@"; do
    ((SECONDS < until)) || return 1
    sleep 0.05
  done
}

flown_after_startup() {  # flown_after_startup IN OUT: a flight file's rows from t = 3 s on
  # (hosts::kHostStartup): what the bridge flies of a host that streams the flight from
  # host time 0, as a replay of the host's recording does (the host's start-up is not flown).
  awk -F, '/^#/ || !header { print; if (!/^#/) header = 1; next } $1 >= 3 { print }' "$1" > "$2"
}

start_capture() {  # start_capture NAME PORT: the platform's packets into $dir/NAME.cap; pid in $capture
  python3 "$tools/udp/record.py" "127.0.0.1:$2" "$dir/$1.cap" --arrival --idle 1.5 \
    --ready "$dir/$1.ready" 2> /dev/null &
  capture=$!
  wait_for 20 test -e "$dir/$1.ready" || { echo "$1: the capture did not start"; return 1; }
}

check_platform() {  # check_platform NAME MACHINE RATE: every packet captured inside the machine
  "$check" "$dir/$1.cap" --machine "$2" --rate "$3" | sed "s|^$dir/||" || return 1
  # A parked machine is trivially inside: the bridge must have engaged.
  grep -qE ",(engaging|running)," "$dir/$1.cap" || { echo "$1: the machine never engaged"; return 1; }
}

same_as_replay() {  # same_as_replay NAME RECORDING FORMAT [replay options...]: the bridge's log
  # $dir/NAME.csv is `washout replay` of the recording of what the host sent, to the byte
  local name=$1 recording=$2 format=$3; shift 3
  "$cli" replay "$recording" --format "$format" "$@" -o "$dir/$name.offline.csv" > /dev/null || return 1
  cmp "$dir/$name.csv" "$dir/$name.offline.csv" ||
    { echo "$name: the bridge's log differs from the offline replay"; return 1; }
  echo "$name: the bridge's log is the offline replay of the recording ($(($(wc -l < "$dir/$name.csv") - 1)) rows)"
}
