#!/usr/bin/env bash
# Two "hosts": network namespaces joined by a veth pair, one transport_probe
# in each, discovery "peers", shared memory off (/dev/shm is shared between
# namespaces, so shared memory would bypass the link). Passes when the reader
# receives a valid weights sample. Exit 77 (skipped) without root/netns.
#   tests/transport/netns_test.sh build/tests/transport/transport_probe
set -uo pipefail
source "$(dirname "$0")/../netns_pair.sh"
probe=${1:?usage: netns_test.sh PATH_TO_transport_probe}
id=$$
a=fsA$id b=fsB$id
net=10.77.$((id % 250))
domain=$((1 + id % 232))
pub=
cleanup() {
  [ -n "$pub" ] && kill "$pub" 2>/dev/null && wait "$pub" 2>/dev/null
  netns_del "$a" "$b"
}
trap cleanup EXIT
netns_pair "$a" "$b" "$net" "v$id"
case $? in
  1) echo "netns_test: 'ip netns add' failed (needs root and netns support); skipped"; exit 77 ;;
  2) echo "netns_test: setting up the namespaces failed"; exit 1 ;;
esac
set +e
common=(--shm 0 --domain "$domain" --prefix "netns$id")
ip netns exec "$a" "$probe" publish --peers "$net.2" --listen "$net.1" "${common[@]}" --seconds 30 &
pub=$!
ip netns exec "$b" "$probe" read --peers "$net.1" --listen "$net.2" "${common[@]}" --seconds 25
rc=$?
echo "netns_test: reader exit $rc"
exit $rc
