#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the Release build and the check that
# the fast sections of results/ regenerate byte for byte, then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer, then the multi-threaded paths (observe,
# dataset, grid and its shards, plan, track; the command-line tests) under ThreadSanitizer,
# then a short fuzz run of each libFuzzer target.
#   scripts/test.sh            everything (what CI runs)
#   scripts/test.sh --fast     the Release build only
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
jobs="$(nproc)"

echo "== release build and tests"
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j"$jobs"
echo "== results/ regenerated (fast sections) and compared"
scripts/check-results.sh build/release

if [ "${1:-}" = "--fast" ]; then exit 0; fi

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
scripts/build.sh asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j"$jobs"

echo "== ThreadSanitizer build and the multi-threaded tests"
scripts/build.sh tsan
TSAN_OPTIONS="halt_on_error=1 suppressions=$PWD/scripts/tsan.supp" \
  ctest --test-dir build/tsan -R 'Cli\.|GridSearch\.SameResult|PoseSearch' --output-on-failure -j"$jobs"

echo "== fuzzing: 30 s per target (the documented long run: scripts/fuzz.sh 600)"
scripts/fuzz.sh 30
