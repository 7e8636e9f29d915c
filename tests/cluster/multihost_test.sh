#!/usr/bin/env bash
# Two "hosts" joined by a veth pair (network namespaces), each started by
# deploy/run_host.sh from one lab file: the replay service and the learner
# on host A, two actors on host B, discovery by the static peer list the
# lab file gives each host (no multicast), UDP only. Passes when the
# learner has made 100 updates from the actors' transitions and both actors
# act on weights of version 3 or later (a monitor on host A sees every
# process's heartbeat across the link). Exit 77 (skipped) without netns.
#   tests/cluster/multihost_test.sh BUILD_DIR
set -uo pipefail
source "$(dirname "$0")/../netns_pair.sh"
build=${1:?usage: multihost_test.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
id=$$
a=fsmA$id b=fsmB$id
net=10.78.$((id % 250))
domain=$((1 + (id + 7) % 232))
dir=$(mktemp -d /tmp/flatslide_multihost.XXXXXX)
pids=()
cleanup() {
  # TERM, not INT: a background job of a non-interactive shell ignores INT,
  # and run_local.sh cannot trap what it was started ignoring.
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  # Until they have exited (kill -0 succeeds while any runs), at most 20 s.
  for _ in $(seq 200); do kill -0 "${pids[@]}" 2>/dev/null || break; sleep 0.1; done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  # Whatever of the run is left (its command lines name the run's folder).
  pkill -9 -f -- "$dir" 2>/dev/null
  netns_del "$a" "$b"
  rm -rf "$dir" "$root/runs/lab_$a.cluster.yaml" "$root/runs/lab_$b.cluster.yaml"
}
trap cleanup EXIT
netns_pair "$a" "$b" "$net" "m$id"
case $? in
  1) echo "multihost_test: 'ip netns add' failed (needs root and netns support); skipped"; exit 77 ;;
  2) echo "multihost_test: setting up the namespaces failed"; exit 1 ;;
esac

# The run's settings (small, quick) and the lab: which host runs what.
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {shared_memory: false}
replay: {demo_episodes: 4, demo_file: "", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
YAML
cat >"$dir/lab.yaml" <<YAML
cluster_config: $dir/cluster.yaml
domain_id: $domain
discovery: peers
hosts:
  - {name: $a, address: $net.1, roles: [replay, learner]}
  - {name: $b, address: $net.2, actors: 2}
YAML
set +e
export FLATSLIDE_BUILD_DIR=$build
ip netns exec "$a" "$root/deploy/run_host.sh" --lab "$dir/lab.yaml" --host "$a" --no-build \
  --run-dir "$dir/run_a" >"$dir/host_a.log" 2>&1 &
pids+=($!)
ip netns exec "$b" "$root/deploy/run_host.sh" --lab "$dir/lab.yaml" --host "$b" --no-build \
  --run-dir "$dir/run_b" >"$dir/host_b.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -f "$root/runs/lab_$a.cluster.yaml" ] && break; sleep 0.1; done
ip netns exec "$a" "$build/tools/monitor" --cluster-config "$root/runs/lab_$a.cluster.yaml" \
  --log-lines --until-updates 100 --until-weights 3 --actors 2 --timeout 150
rc=$?
for f in host_a host_b run_a/logs/replay run_a/logs/learner run_b/logs/actor0 run_b/logs/actor1; do
  echo "--- $f"; tail -n 4 "$dir/$f.log" 2>/dev/null
done
echo "multihost_test: monitor exit $rc"
exit $rc
