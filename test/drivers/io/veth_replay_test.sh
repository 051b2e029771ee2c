#!/usr/bin/env bash
# Replays a real HDL-32E capture into a network namespace over a veth pair and checks what
# udp_receive_probe (UdpSocketSource, inside the namespace) received.
#
# usage: veth_replay_test.sh PROBE PCAP
# exit:  0 pass, 1 fail, 2 usage, 77 skip (not root, a tool missing, no netns or veth support)
#
# The capture is sent by 192.168.1.200 to 255.255.255.255 with a broadcast MAC, so the namespace
# end gets an address on 192.168.1.0/24 and the probe binds 0.0.0.0. tcpreplay onto lo would not
# reach any socket; through a veth the frames enter the namespace's stack as if from a wire.
#
# Why a rewritten copy is replayed: the 16 position packets (UDP 8308) carry an IPv4 total length
# of 1234, the data packets' value, although their frames hold only 540 bytes of IP. Linux drops
# such packets in ip_rcv (counted as IpExtInTruncatedPkts), so the file as it is delivers only the
# 84 data packets. Their 512-byte payloads are intact, so the right expectation is all 100
# datagrams, and the test replays a copy whose IP lengths match the frames. tcprewrite 4.4 sets the
# total length of every unfragmented IPv4 packet from its frame length on any rewrite and then
# fixes the checksums; --fixlen does not help, as it only acts on records captured shorter than
# they were on the wire, and here every record is complete.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../support/veth_namespace.sh"

[[ $# -eq 2 ]] || { echo "usage: $0 PROBE PCAP" >&2; exit 2; }
probe=$1
pcap=$2
[[ $(id -u) -eq 0 ]] || skip "needs root to create a network namespace and a veth pair"
for tool in ip tcpreplay tcprewrite timeout; do
  command -v "$tool" >/dev/null || skip "$tool not found (packages iproute2, tcpreplay, coreutils)"
done
[[ -x $probe ]] || fail "probe $probe is not an executable"
[[ -r $pcap ]] || fail "capture $pcap is not readable"

work=$(mktemp -d)
probe_pid=""

cleanup() {
  if [[ -n $probe_pid ]]; then
    kill "$probe_pid" 2>/dev/null || true
    wait "$probe_pid" 2>/dev/null || true
  fi
  veth_namespace_down
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP  # exit runs the EXIT trap

# Every step is bounded, so the test can never hang.
run() { timeout 10 "$@" || fail "'$*' failed or timed out"; }

veth_namespace_up replay "$work"
ns=$VETH_NS
host_if=$VETH_HOST_IF

replay=$work/replay.pcap
run tcprewrite --fixcsum --infile="$pcap" --outfile="$replay"

ready=$work/ready
timeout 30 ip netns exec "$ns" "$probe" --port 2368 --port 8308 --idle-ms 1000 --max-ms 20000 \
  --ready-file "$ready" >"$work/probe.out" 2>"$work/probe.err" &
probe_pid=$!
for ((i = 0; i < 200; i++)); do
  [[ -s $ready ]] && break
  kill -0 "$probe_pid" 2>/dev/null || break
  sleep 0.05
done
[[ -s $ready ]] || fail "probe did not get ready: $(cat "$work/probe.err")"

timeout 20 tcpreplay --intf1="$host_if" --topspeed "$replay" >"$work/tcpreplay.out" 2>&1 ||
  fail "tcpreplay failed: $(cat "$work/tcpreplay.out")"

probe_status=0
wait "$probe_pid" || probe_status=$?
probe_pid=""
[[ $probe_status -eq 0 ]] || fail "probe exited with $probe_status: $(cat "$work/probe.err")"

expected="port=2368 length=1206 count=84
port=8308 length=512 count=16
total=100 truncated=0 without_kernel_timestamp=0 errors=0"
actual=$(cat "$work/probe.out")
if [[ $actual != "$expected" ]]; then
  fail "$(printf 'probe output differs\n--- expected\n%s\n--- actual\n%s\n--- tcpreplay\n%s' \
    "$expected" "$actual" "$(cat "$work/tcpreplay.out")")"
fi
echo "PASS: 84 data + 16 position datagrams received through $host_if into $ns"
