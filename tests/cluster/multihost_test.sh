#!/usr/bin/env bash
# Two "hosts" joined by a veth pair (network namespaces): the replay service
# and the learner on host A, two actors on host B, discovery by a static peer
# list (no multicast), UDP only. Passes when the learner has made 100 updates
# from the actors' transitions and both actors act on weights of version 3 or
# later (monitor --until-updates/--until-weights on host A sees every
# process's heartbeat across the link). Exit 77 (skipped) without netns.
#   tests/cluster/multihost_test.sh BUILD_DIR
set -uo pipefail
source "$(dirname "$0")/../netns_pair.sh"
build=${1:?usage: multihost_test.sh BUILD_DIR}
id=$$
a=fsmA$id b=fsmB$id
net=10.78.$((id % 250))
domain=$((1 + (id + 7) % 232))
dir=$(mktemp -d /tmp/flatslide_multihost.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  # Until they have exited (kill -0 succeeds while any runs), at most 2 s.
  for _ in $(seq 20); do kill -0 "${pids[@]}" 2>/dev/null || break; sleep 0.1; done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  netns_del "$a" "$b"
  rm -rf "$dir"
}
trap cleanup EXIT
netns_pair "$a" "$b" "$net" "m$id"
case $? in
  1) echo "multihost_test: 'ip netns add' failed (needs root and netns support); skipped"; exit 77 ;;
  2) echo "multihost_test: setting up the namespaces failed"; exit 1 ;;
esac

# One cluster file per host: the same run, this host's listen address.
host_config() {  # host_config LISTEN_ADDRESS FILE
  cat >"$2" <<YAML
run_dir: "$dir/run"
transport:
  domain_id: $domain
  discovery: peers
  peers: ["$net.1", "$net.2"]
  listen_address: "$1"
  shared_memory: false
replay: {demo_episodes: 4, demo_file: "", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
YAML
}
host_config "$net.1" "$dir/host_a.yaml"
host_config "$net.2" "$dir/host_b.yaml"
set +e
export OMP_NUM_THREADS=1
run() {  # run NAMESPACE CONFIG LOG PROGRAM ARGS...
  local ns=$1 cfg=$2 log=$3; shift 3
  ip netns exec "$ns" "$@" --cluster-config "$cfg" >"$dir/$log.log" 2>&1 &
  pids+=($!)
}
run "$a" "$dir/host_a.yaml" replay "$build/replay/replay"
run "$a" "$dir/host_a.yaml" learner "$build/learner/learner"
run "$b" "$dir/host_b.yaml" actor0 "$build/actor/actor" --id 0
run "$b" "$dir/host_b.yaml" actor1 "$build/actor/actor" --id 1
ip netns exec "$a" "$build/tools/monitor" --cluster-config "$dir/host_a.yaml" --log-lines \
  --until-updates 100 --until-weights 3 --actors 2 --timeout 150
rc=$?
for log in replay learner actor0 actor1; do echo "--- $log"; tail -n 4 "$dir/$log.log"; done
echo "multihost_test: monitor exit $rc"
exit $rc
