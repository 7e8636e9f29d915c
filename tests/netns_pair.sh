# Two network namespaces joined by a veth pair: the "two hosts" of the netns
# tests (tests/transport/netns_test.sh, tests/cluster/multihost_test.sh).
# Source it, then
#   netns_pair A B NET IF
# creates namespaces A and B, A with address NET.1/24 on interface IFa, B with
# NET.2/24 on IFb (NET: three octets, e.g. 10.77.3), loopback and link up.
# Returns 1 when `ip netns add` fails (not root, no netns support: the caller
# skips), 2 when a later step fails. `netns_del A B` removes both; the veth
# pair goes with them.
netns_pair() {
  local a=$1 b=$2 net=$3 ifa=${4}a ifb=${4}b
  ip netns add "$a" 2>/dev/null || return 1
  ip netns add "$b" &&
    ip link add "$ifa" type veth peer name "$ifb" &&
    ip link set "$ifa" netns "$a" && ip link set "$ifb" netns "$b" &&
    ip -n "$a" addr add "$net.1/24" dev "$ifa" &&
    ip -n "$b" addr add "$net.2/24" dev "$ifb" &&
    ip -n "$a" link set lo up && ip -n "$b" link set lo up &&
    ip -n "$a" link set "$ifa" up && ip -n "$b" link set "$ifb" up || return 2
}
netns_del() {
  ip netns del "$1" 2>/dev/null
  ip netns del "$2" 2>/dev/null
  return 0
}
