#!/usr/bin/env bash
# lrodomd live: a simulated run's pcap sent by tcpreplay, at its recorded pace, onto a veth pair
# into a network namespace where lrodomd listens on the LiDAR's UDP port; its candump log played
# as the live CAN bus (--can-from-candump: this kernel has no SocketCAN). Poses must come out at
# the LiDAR's rate once the filter has initialised, and SIGTERM must stop it with exit 0 and a
# whole TUM file.
#
# usage: live_veth_test.sh LRODOMD LRODOM_SIM
# exit:  0 pass, 1 fail, 2 usage, 77 skip (not root, a tool missing, no netns or veth support)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../support/veth_namespace.sh"

[[ $# -eq 2 ]] || { echo "usage: $0 LRODOMD LRODOM_SIM" >&2; exit 2; }
lrodomd=$1
sim=$2
[[ $(id -u) -eq 0 ]] || skip "needs root to create a network namespace and a veth pair"
for tool in ip tcpreplay timeout; do
  command -v "$tool" >/dev/null || skip "$tool not found (packages iproute2, tcpreplay, coreutils)"
done

# lrodomd publishes on DDS: loopback only (the namespace's own lo), a Discovery Tag of its own.
export CYCLONEDDS_URI="file://$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)/config/cyclonedds.xml"
export LRODOM_DDS_TAG="lrodom-live-veth-$$"

work=$(mktemp -d)
daemon_pid=""
cleanup() {
  if [[ -n $daemon_pid ]]; then
    kill -KILL "$daemon_pid" 2>/dev/null || true
    wait "$daemon_pid" 2>/dev/null || true
  fi
  veth_namespace_down
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
run() { timeout 60 "$@" || fail "'$*' failed or timed out"; }

# 9 s of `carpark`: 5 s standing (the filter initialises in the first), then driving off.
run "$sim" --scenario carpark --seed 4 --duration 9 --out "$work/run" >/dev/null

veth_namespace_up live "$work"
ns=$VETH_NS
host_if=$VETH_HOST_IF

timeout 60 ip netns exec "$ns" "$lrodomd" --config "$work/run/lrodomd.yaml" \
  --can-from-candump "$work/run/can.log" --tum-out "$work/live.tum" >"$work/daemon.log" 2>&1 &
daemon_pid=$!
for ((i = 0; i < 200; i++)); do
  grep -q "running: live" "$work/daemon.log" && break
  kill -0 "$daemon_pid" 2>/dev/null || fail "lrodomd exited: $(cat "$work/daemon.log")"
  sleep 0.02
done
grep -q "running: live" "$work/daemon.log" || fail "lrodomd did not start: $(cat "$work/daemon.log")"

# At the recorded pace, as the sensor sends.
run tcpreplay --intf1="$host_if" "$work/run/lidar.pcap" >"$work/tcpreplay.out" 2>&1
sleep 0.5
kill -TERM "$daemon_pid"
status=0
for ((i = 0; i < 100; i++)); do
  kill -0 "$daemon_pid" 2>/dev/null || break
  sleep 0.02
done
kill -0 "$daemon_pid" 2>/dev/null && fail "lrodomd did not stop within 2 s of SIGTERM"
wait "$daemon_pid" || status=$?
daemon_pid=""
[[ $status -eq 0 ]] || fail "lrodomd exited with $status: $(cat "$work/daemon.log")"
grep -q "stopping on SIGTERM" "$work/daemon.log" || fail "no clean stop: $(cat "$work/daemon.log")"

# 9 s at 10 Hz, less the initialisation second and the start: at least 60 poses, every line
# eight finite numbers, the last one ended.
poses=$(wc -l <"$work/live.tum")
[[ $poses -ge 60 ]] || fail "$poses poses: $(cat "$work/daemon.log")"
awk 'NF != 8 { exit 1 } { for (i = 1; i <= 8; i++) if ($i != $i + 0) exit 1 }' "$work/live.tum" ||
  fail "a TUM line is not eight numbers"
[[ $(tail -c1 "$work/live.tum" | od -An -c | tr -d ' ') == '\n' ]] || fail "the TUM file is cut"
# In time order, a LiDAR revolution (0.1 s) apart in the median. Not every gap: tcpreplay on a
# busy machine sends in bursts, which the clock mapping counts as delayed packets (and after a
# long stall restarts from), so single gaps move.
awk 'NR > 1 { if ($1 <= t) exit 1; print $1 - t } { t = $1 }' "$work/live.tum" | sort -g >"$work/gaps" ||
  fail "poses out of time order"
median=$(awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }' "$work/gaps")
awk -v m="$median" 'BEGIN { exit !(m > 0.095 && m < 0.105) }' ||
  fail "median spacing of poses $median s, not 0.1 s: $(cat "$work/daemon.log")"
echo "PASS: $poses poses from a live UDP stream through $host_if into $ns"
grep -E "scans|core time" "$work/daemon.log" || true
