# Sourced by the tests that send real frames into lrodom: a network namespace and a veth pair
# whose far end is in it, so that tcpreplay onto the near end reaches a socket in the namespace
# as if from a wire (onto lo it would not). Exit codes of the tests: 0 pass, 1 fail, 77 skip.
#
#   veth_namespace_up PREFIX WORKDIR   sets VETH_NS, VETH_HOST_IF and VETH_NS_IF, or skips where
#                                      network namespaces or veth pairs are not available
#   veth_namespace_down                removes both (call it from the test's EXIT trap)

skip() {
  echo "SKIP: $*"
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

VETH_NS=""
VETH_HOST_IF=""
VETH_NS_IF=""

veth_namespace_up() {
  local prefix=$1 work=$2
  # Unique per run; interface names must stay within 15 characters (4 + at most 7 pid digits).
  VETH_NS=lrodom_${prefix}_$$
  VETH_HOST_IF=lr${prefix:0:1}h$$
  VETH_NS_IF=lr${prefix:0:1}n$$
  timeout 10 ip netns add "$VETH_NS" 2>"$work/err" ||
    skip "cannot create a network namespace: $(cat "$work/err")"
  timeout 10 ip link add "$VETH_HOST_IF" type veth peer name "$VETH_NS_IF" 2>"$work/err" ||
    skip "cannot create a veth pair: $(cat "$work/err")"
  timeout 10 ip link set "$VETH_NS_IF" netns "$VETH_NS" || fail "cannot move $VETH_NS_IF"
  # The simulator's LiDAR and the bundled capture send from 192.168.1.20x to the broadcast
  # address and MAC: an address on that network receives them.
  timeout 10 ip -n "$VETH_NS" addr add 192.168.1.77/24 dev "$VETH_NS_IF" || fail "no address"
  timeout 10 ip -n "$VETH_NS" link set "$VETH_NS_IF" up || fail "cannot raise $VETH_NS_IF"
  timeout 10 ip -n "$VETH_NS" link set lo up || fail "cannot raise lo in $VETH_NS"
  timeout 10 ip link set "$VETH_HOST_IF" up || fail "cannot raise $VETH_HOST_IF"
  # A veth end passes frames only once both ends are up; wait for the kernel to say so.
  local i
  for ((i = 0; i < 100; i++)); do
    ip -o link show dev "$VETH_HOST_IF" | grep -q 'state UP' &&
      ip -n "$VETH_NS" -o link show dev "$VETH_NS_IF" | grep -q 'state UP' && return 0
    sleep 0.05
  done
  fail "veth $VETH_HOST_IF did not come up"
}

veth_namespace_down() {
  if [[ -n $VETH_HOST_IF ]]; then timeout 10 ip link del "$VETH_HOST_IF" 2>/dev/null || true; fi
  if [[ -n $VETH_NS ]]; then timeout 10 ip netns del "$VETH_NS" 2>/dev/null || true; fi
}
