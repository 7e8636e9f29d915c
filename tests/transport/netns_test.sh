#!/usr/bin/env bash
# Two "hosts": network namespaces joined by a veth pair, one transport_probe
# in each, discovery "peers", shared memory off (/dev/shm is shared between
# namespaces, so shared memory would bypass the link). Passes when the reader
# receives a valid weights sample. Exit 77 (skipped) without root/netns.
#   tests/transport/netns_test.sh build/tests/transport/transport_probe
set -uo pipefail
probe=${1:?usage: netns_test.sh PATH_TO_transport_probe}
id=$$
a=fsA$id b=fsB$id
net=10.77.$((id % 250))
domain=$((1 + id % 232))
pub=
cleanup() {
  [ -n "$pub" ] && kill "$pub" 2>/dev/null && wait "$pub" 2>/dev/null
  ip netns del "$a" 2>/dev/null
  ip netns del "$b" 2>/dev/null
}
trap cleanup EXIT
if ! ip netns add "$a" 2>/dev/null; then
  echo "netns_test: 'ip netns add' failed (needs root and netns support); skipped"
  exit 77
fi
set -e
ip netns add "$b"
ip link add "va$id" type veth peer name "vb$id"
ip link set "va$id" netns "$a"
ip link set "vb$id" netns "$b"
ip -n "$a" addr add "$net.1/24" dev "va$id"
ip -n "$b" addr add "$net.2/24" dev "vb$id"
for ns in "$a" "$b"; do ip -n "$ns" link set lo up; done
ip -n "$a" link set "va$id" up
ip -n "$b" link set "vb$id" up
set +e
common=(--shm 0 --domain "$domain" --prefix "netns$id")
ip netns exec "$a" "$probe" publish --peers "$net.2" --listen "$net.1" "${common[@]}" --seconds 30 &
pub=$!
ip netns exec "$b" "$probe" read --peers "$net.1" --listen "$net.2" "${common[@]}" --seconds 25
rc=$?
echo "netns_test: reader exit $rc"
exit $rc
