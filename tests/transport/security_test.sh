#!/usr/bin/env bash
# DDS-Security with real processes (transport_probe), at each level of
# cluster.yaml transport.security: auth, access, encrypt. With the lab's PKI
# (deploy/security/make_pki.sh) a learner's weights reach an evaluator and
# an actor's transitions reach a replay. Intruders - a participant without
# security, one with a certificate of another CA, and (access, encrypt) one
# of the lab's CA in the wrong role - publish weights and transitions: the
# authorised readers take nothing. The first two also try to read the
# learner's weights: nothing reaches them. (At auth every identity of the
# lab's CA may publish anything: roles need access.) About a minute.
#   tests/transport/security_test.sh BUILD_DIR
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
probe=${1:?usage: security_test.sh BUILD_DIR}/tests/transport/transport_probe
tmp=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; wait 2>/dev/null; rm -rf "$tmp"' EXIT
"$root/deploy/security/make_pki.sh" "$tmp/pki" >/dev/null || exit 1
"$root/deploy/security/make_pki.sh" "$tmp/foreign" >/dev/null || exit 1
domain=$((150 + $$ % 40))

p() {  # p DOMAIN LEVEL DIR NAME MODE SECONDS: one probe, its output in the log
  local sec=(--security "$2")
  [ "$2" != off ] && sec+=(--security-dir "$3")
  "$probe" "$5" --name "$4" --domain "$1" "${sec[@]}" --seconds "$6" >>"$tmp/log" 2>&1
}
publish() { p "$@" & pids+=($!); }
expect() {  # expect RC WHAT PROBE-ARGS...
  local want=$1 what=$2; shift 2
  p "$@"
  local rc=$?
  local verdict="ok: $what"
  [ "$rc" != "$want" ] && verdict="FAILED: $what (exit $rc, expected $want)"
  echo "security_test: $verdict" | tee -a "$tmp/results"
}

for level in auth access encrypt; do
  d=$domain; domain=$((domain + 3))
  publish "$d" "$level" "$tmp/pki" learner0 publish 12
  publish "$d" "$level" "$tmp/pki" actor0 publish-transitions 12
  expect 0 "$level: the learner's weights reach the evaluator" "$d" "$level" "$tmp/pki" evaluator0 read 10
  expect 0 "$level: an actor's transitions reach the replay" "$d" "$level" "$tmp/pki" replay0 read-transitions 10

  # Intruders publish on d + 1, where no authorised writer is.
  i=$((d + 1))
  for mode in publish publish-transitions; do
    publish "$i" off - learner0 "$mode" 10
    publish "$i" "$level" "$tmp/foreign" learner0 "$mode" 10
  done
  if [ "$level" != auth ]; then
    publish "$i" "$level" "$tmp/pki" actor0 publish 10             # actors may not publish weights
    publish "$i" "$level" "$tmp/pki" evaluator0 publish-transitions 10
  fi
  expect 1 "$level: no intruder's weights reach the evaluator" "$i" "$level" "$tmp/pki" evaluator0 read 7 &
  expect 1 "$level: no intruder's transitions reach the replay" "$i" "$level" "$tmp/pki" replay0 read-transitions 7 &
  # Intruders read on d + 2, where the learner publishes.
  r=$((d + 2))
  publish "$r" "$level" "$tmp/pki" learner0 publish 10
  expect 1 "$level: a participant without security reads no weights" "$r" off - evaluator0 read 7 &
  expect 1 "$level: a certificate of another CA reads no weights" "$r" "$level" "$tmp/foreign" evaluator0 read 7 &
  wait
  pids=()
done
# Checks that ran in the background report through the results file.
if grep -q FAILED "$tmp/results"; then
  echo "--- probe log"; tail -n 30 "$tmp/log"
  exit 1
fi
echo "security_test: all $(wc -l <"$tmp/results") checks passed"
