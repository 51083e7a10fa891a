#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the whole test suite,
# then the hardening passes: the suite again under ASan + UBSan
# (tools/sanitize.sh, build-asan/) and a short bounded fuzz run of every
# libFuzzer target (tools/fuzz.sh, build-fuzz/, CI_FUZZ_SECONDS per target,
# default 20).
# This is the README's test command; .ci/run calls it verbatim.
#   SALIENT_SKIP_SANITIZE=1 / SALIENT_SKIP_FUZZ=1 skip a pass (local use).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/tools/setup.sh"
start=$(date +%s)
(cd "$here/build" && ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)")
echo "test: Release suite $(( $(date +%s) - start )) s" >&2
if [ "${SALIENT_SKIP_SANITIZE:-0}" != 1 ]; then
  start=$(date +%s)
  bash "$here/tools/sanitize.sh"
  echo "test: sanitizer build + suite $(( $(date +%s) - start )) s" >&2
fi
if [ "${SALIENT_SKIP_FUZZ:-0}" != 1 ]; then
  start=$(date +%s)
  FUZZ_SEED=${FUZZ_SEED:-1} bash "$here/tools/fuzz.sh" "${CI_FUZZ_SECONDS:-20}"
  echo "test: fuzz pass $(( $(date +%s) - start )) s" >&2
fi
