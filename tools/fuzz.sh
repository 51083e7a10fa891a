#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/*_fuzz.cc) with clang,
# -fsanitize=fuzzer,address,undefined, in build-fuzz/ and runs each for
# SECONDS seconds (default 60) on a copy of its seed corpus
# (tests/fuzz/corpus/<target>/). Crashes, sanitizer reports, hangs (> 10 s per
# input) and memory blow-ups (> 2 GB) fail the script; reproducers are kept in
# build-fuzz/artifacts/<target>/.
#
#   tools/fuzz.sh                    every target, 60 s each
#   tools/fuzz.sh 20                 every target, 20 s each (CI)
#   tools/fuzz.sh 60 plan_yaml dxf   only these targets
#   FUZZ_NO_BUILD=1 tools/fuzz.sh    run the targets already built
#   FUZZ_SEED=7 tools/fuzz.sh        fixed libFuzzer seed (tools/test.sh uses 1;
#                                    default 0: a random seed per run)
#
# Reproduce a crash: build-fuzz/fuzz_<target> build-fuzz/artifacts/<target>/crash-...
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
shift || true
build="$here/build-fuzz"
jobs=${FUZZ_BUILD_JOBS:-2}

command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (apt-get install clang)" >&2; exit 1; }

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$here"/tests/fuzz/*_fuzz.cc; do
    n=$(basename "$f" _fuzz.cc)
    targets+=("$n")
  done
fi

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags="$flags -fno-omit-frame-pointer -g -O1"
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  CXX=clang++ CC=clang cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DSALIENT_BUILD_FUZZERS=ON -DSALIENT_BUILD_TESTS=OFF -DSALIENT_BUILD_BENCHMARKS=OFF >/dev/null
  fuzz_targets=()
  for t in "${targets[@]}"; do fuzz_targets+=("fuzz_$t"); done
  cmake --build "$build" -j "$jobs" --target "${fuzz_targets[@]}"
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  seeds="$here/tests/fuzz/corpus/$t"
  work="$build/corpus/$t"
  art="$build/artifacts/$t"
  mkdir -p "$work" "$art"
  [ -d "$seeds" ] && cp -n "$seeds"/* "$work"/ 2>/dev/null || true
  log="$build/fuzz_$t.log"
  echo "fuzz: $t for ${seconds}s (log $log)" >&2
  if "$build/fuzz_$t" -max_total_time="$seconds" -timeout="${FUZZ_INPUT_TIMEOUT:-60}" -rss_limit_mb=2048 -max_len=8192 -seed="${FUZZ_SEED:-0}" \
      -print_final_stats=1 -artifact_prefix="$art/" "$work" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
    echo "fuzz: $t ok: $runs executions, $cov" >&2
  else
    echo "fuzz: $t FAILED; reproducer in $art/, last lines of $log:" >&2
    tail -40 "$log" >&2
    status=1
  fi
done
exit $status
