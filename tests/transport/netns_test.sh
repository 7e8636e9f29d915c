#!/usr/bin/env bash
# Two "hosts": network namespaces joined by a veth pair, one transport_probe
# in each, shared memory off (/dev/shm is shared between namespaces, so
# shared memory would bypass the link), multicast never crossing the link.
# Two discovery modes in turn: "peers" (each names the other's address) and
# "server" (both are clients of `fastdds discovery` running in the first
# namespace; Debian's fastdds-tools, which setup.sh installs). Passes when
# the reader receives a valid weights sample in each mode. Exit 77
# (skipped) without root/netns.
#   tests/transport/netns_test.sh build/tests/transport/transport_probe
set -uo pipefail
source "$(dirname "$0")/../netns_pair.sh"
probe=${1:?usage: netns_test.sh PATH_TO_transport_probe}
command -v fastdds >/dev/null || { echo "netns_test: no 'fastdds' tool (deploy/setup.sh installs fastdds-tools)"; exit 1; }
id=$$
a=fsA$id b=fsB$id
net=10.77.$((id % 250))
domain=$((1 + id % 232))
pids=()
stop_all() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null && wait "$p" 2>/dev/null; done
  pids=()
}
cleanup() {
  stop_all
  netns_del "$a" "$b"
}
trap cleanup EXIT
netns_pair "$a" "$b" "$net" "v$id"
case $? in
  1) echo "netns_test: 'ip netns add' failed (needs root and netns support); skipped"; exit 77 ;;
  2) echo "netns_test: setting up the namespaces failed"; exit 1 ;;
esac
set +e

# One mode: a publisher in $a, a reader in $b; the reader's exit status.
# $1 = a name for the log; the rest: each probe's discovery options as
# "A-side options" -- "B-side options".
run_mode() {
  local mode=$1; shift
  local side_a=() side_b=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do side_a+=("$1"); shift; done
  shift
  side_b=("$@")
  local common=(--shm 0 --domain "$domain" --prefix "netns$mode$id")
  ip netns exec "$a" "$probe" publish "${side_a[@]}" "${common[@]}" --seconds 30 &
  pids+=($!)
  ip netns exec "$b" "$probe" read "${side_b[@]}" "${common[@]}" --seconds 25
  local rc=$?
  echo "netns_test: $mode discovery, reader exit $rc"
  stop_all
  return $rc
}

run_mode peers --peers "$net.2" --listen "$net.1" -- --peers "$net.1" --listen "$net.2"
peers_rc=$?

port=$((11811 + id % 1000))
ip netns exec "$a" fastdds discovery -i 0 -l "$net.1" -p "$port" >/dev/null 2>&1 &
server_pid=$!
run_mode server --server "$net.1:$port" --listen "$net.1" -- --server "$net.1:$port" --listen "$net.2"
server_rc=$?
kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null
# the python front end runs the server as a child: stop whatever is left in $a
ip netns pids "$a" 2>/dev/null | xargs -r kill 2>/dev/null
[ "$peers_rc" = 0 ] && [ "$server_rc" = 0 ]
