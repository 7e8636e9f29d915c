#!/usr/bin/env bash
# Fuzzes every reader of outside bytes with libFuzzer (clang, AddressSanitizer,
# UndefinedBehaviorSanitizer): the YAML configs, scene and suite files, the
# bridge's robot config and object catalogue, the weights
# topic's decoder, the weights files of models/, one network's weights (the checkpoints' agent/*.bin), the
# replay snapshot reader, every DDS message as a reader receives it (CDR,
# conversion, validate), the checkpoints' text files (curriculum state,
# learner.txt, trainer.txt). Builds fuzz/ in build-fuzz/ (clang,
# FLATSLIDE_FUZZ), writes the binary seeds with make_fuzz_seeds (the text
# seeds of fuzz/corpus/<harness>/ are read beside them), then runs each
# harness for SECONDS (default 60) or, with --runs N, for N inputs. Crash
# inputs land in build-fuzz/artifacts/<harness>/. The last line is JSON:
#   {"<harness>": {"execs": N, "crashes": N}, ...}
# and the exit status is 1 when any harness crashed (deploy/test.sh runs it
# for a bounded number of inputs after the suite).
#
#   deploy/fuzz.sh [SECONDS] [--runs N] [--only NAME]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${FLATSLIDE_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=60 runs="" only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) [[ "$1" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: unknown argument '$1' (see --help)" >&2; exit 2; }
       seconds=$1; shift ;;
  esac
done
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is missing (deploy/setup.sh installs it)" >&2; exit 1; }
harnesses=(config weights_packet weights_file network_weights replay_snapshot idl_messages checkpoint_text)
[ -n "$only" ] && harnesses=("$only")

# -O1 -g: the sanitizers' reports name lines; FLATSLIDE_NATIVE off: the
# harnesses need no speed of the networks, and clang's warnings are not
# kept at zero (FLATSLIDE_WERROR off).
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFLATSLIDE_FUZZ=ON -DFLATSLIDE_WERROR=OFF -DFLATSLIDE_NATIVE=OFF >"$build/configure.log" 2>&1 \
  || { tail -n 20 "$build/configure.log" >&2; exit 1; }
ninja -C "$build" fuzz >"$build/build.log" 2>&1 || { grep -m 20 -B 2 -A 8 'error' "$build/build.log" >&2; exit 1; }

corpus=$build/corpus
"$build/fuzz/make_fuzz_seeds" "$corpus"
json="{" sep="" found=0
for h in "${harnesses[@]}"; do
  rm -rf "$build/artifacts/$h"  # the last run's crash inputs were reported by it
  mkdir -p "$corpus/$h" "$build/artifacts/$h"
  limit=(-max_total_time="$seconds")
  [ -n "$runs" ] && limit=(-runs="$runs" -seed=1)  # bounded runs are repeatable (CI)
  log=$build/$h.log
  seeds=()  # the committed seeds: read, never written (new inputs go to $corpus/$h)
  [ -d "$root/fuzz/corpus/$h" ] && seeds=("$root/fuzz/corpus/$h")
  set +e
  ASAN_OPTIONS=detect_leaks=1 "$build/fuzz/${h}_fuzz" "${limit[@]}" -print_final_stats=1 \
    -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$h/" "$corpus/$h" "${seeds[@]}" >"$log" 2>&1
  status=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1)
  crashes=$(find "$build/artifacts/$h" -type f | wc -l)
  echo "fuzz.sh: $h: ${execs:-0} inputs, $crashes crash inputs, exit $status (log $log)" >&2
  [ "$status" = 0 ] || [ "$crashes" -gt 0 ] || { tail -n 20 "$log" >&2; crashes=1; }
  [ "$crashes" = 0 ] || found=1
  json+="$sep\"$h\": {\"execs\": ${execs:-0}, \"crashes\": $crashes}"
  sep=", "
done
echo "$json}"
[ "$found" = 0 ]  # a crash in any harness fails the run
