#!/usr/bin/env bash
# Another vendor's DDS on a running cluster: replay, learner and one actor
# (Fast DDS) under ROS 2 style topic names ("rt/..."), then cyclone_probe
# (Cyclone DDS, types from the same IDL by Cyclone's idlc) joins late.
# Passes when the probe
#  - decodes the current weights (checksum and protocol version checked) and
#    curriculum, published before it joined (transient local), and status
#    reports of each process kind;
#  - publishes a checkpoint command that the replay obeys (it writes a
#    snapshot and logs the command's id), then a stop command on which the
#    replay exits cleanly.
#   tests/interop/interop_test.sh BUILD_DIR
set -uo pipefail
build=${1:?usage: interop_test.sh BUILD_DIR}
id=$$
domain=$((1 + (id + 89) % 232))
dir=$(mktemp -d /tmp/flatslide_interop.XXXXXX)
name=interop_test
prefix="rt/interop$id"
probe=$build/tests/interop/cyclone_probe
# shellcheck source=../cluster/lib.sh
source "$(dirname "$0")/../cluster/lib.sh"
cat >"$dir/cluster.yaml" <<YAML
run_dir: "$dir/run"
transport: {domain_id: $domain, topic_prefix: "$prefix"}
replay: {demo_episodes: 4, demo_file: "$dir/b_d.replay", samples_per_insert: 8, tolerance: 256, min_size_to_sample: 64}
learner: {batch_size: 32, publish_every_updates: 10, checkpoint_every_updates: 0}
YAML
# Cyclone picks its interface as it would on a lab machine; where that
# cannot multicast (a host with only loopback) it still finds the Fast DDS
# participants by unicast to this host's well-known ports.
export CYCLONEDDS_URI='<Discovery><Peers><Peer address="127.0.0.1"/></Peers></Discovery>'

start replay "$build/replay/replay"
start learner "$build/learner/learner"
start actor0 "$build/actor/actor" --id 0
monitor --until-updates 50 --until-weights 3 --actors 1 || fail "training did not advance"

"$probe" "$domain" "$prefix" read weights 1 30 >"$dir/probe_weights.txt" 2>&1 \
  || { cat "$dir/probe_weights.txt"; fail "Cyclone decoded no weights"; }
version=$(grep -o 'version=[0-9]*' "$dir/probe_weights.txt" | head -n 1 | grep -o '[0-9]*$')
[ "${version:-0}" -ge 3 ] || fail "the late Cyclone reader got weights v${version:-none}, not the current ones"
echo "interop_test: $(head -n 1 "$dir/probe_weights.txt")"

"$probe" "$domain" "$prefix" read curriculum 1 30 >"$dir/probe_curriculum.txt" 2>&1 \
  || { cat "$dir/probe_curriculum.txt"; fail "Cyclone decoded no curriculum"; }
echo "interop_test: $(head -n 1 "$dir/probe_curriculum.txt")"

"$probe" "$domain" "$prefix" read status 12 30 >"$dir/probe_status.txt" 2>&1 \
  || { cat "$dir/probe_status.txt"; fail "Cyclone decoded too few status reports"; }
for kind in replay learner actor; do
  grep -q "process=$kind " "$dir/probe_status.txt" || fail "no status report of the $kind decoded"
done
echo "interop_test: status reports of replay, learner and actor decoded"

"$probe" "$domain" "$prefix" command checkpoint 7 20 "$dir/run/checkpoint" || fail "the checkpoint command was not acknowledged"
wait_for 30 "the replay's snapshot" grep -q 'snapshot written to .*(learner checkpoint 7)' "$dir/replay.log" \
  || fail "the replay did not obey the checkpoint command"
echo "interop_test: $(grep -o 'snapshot written to .*(learner checkpoint 7)' "$dir/replay.log")"

"$probe" "$domain" "$prefix" command stop 8 20 || fail "the stop command was not acknowledged"
wait_exit 30 "${pid[replay]}" || fail "the replay did not stop on the command"
wait "${pid[replay]}"
rc=$?
unset "pid[replay]"
[ "$rc" = 0 ] || fail "the replay exited with $rc on the stop command"
echo "interop_test: the replay stopped on the command (exit 0)"
echo "interop_test: passed"
