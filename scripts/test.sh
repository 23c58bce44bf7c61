#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the Release build, the check that the
# fast sections of results/ regenerate byte for byte, the docs site built with --strict (a
# broken link or a command without its page fails it), and the Debian package built, installed
# with apt-get and used outside the tree (scripts/package.sh); then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer, then the multi-threaded paths (observe,
# dataset, grid and its shards, plan, track; the command-line tests) under ThreadSanitizer,
# then a short fuzz run of each libFuzzer target. Each stage builds only the binaries it runs
# (scripts/build.sh); the wall time of each stage and ccache's hits are printed at the end.
#   scripts/test.sh            everything (what CI runs)
#   scripts/test.sh --fast     the Release stages only (tests, results check, docs site)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

stages=()
stage_start=0
stage_stats=""
# ccache's hits and misses so far (cacheable compilations only).
ccache_counts() {
  command -v ccache >/dev/null || { echo "0 0"; return; }
  ccache --print-stats 2>/dev/null | awk -F'\t' '
    $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" { hit += $2 }
    $1 == "cache_miss" { miss += $2 }
    END { print hit + 0, miss + 0 }'
}
begin() {
  echo "== $1"
  stage_name="$1"
  stage_start=$(date +%s)
  stage_stats=$(ccache_counts)
}
end() {
  local now hits misses h0 m0
  now=$(date +%s)
  read -r h0 m0 <<<"$stage_stats"
  read -r hits misses <<<"$(ccache_counts)"
  stages+=("$(printf '%-46s %6d s   ccache %5d hits %5d misses' "$stage_name" \
    $((now - stage_start)) $((hits - h0)) $((misses - m0)))")
  stage_name=""
}
report() {
  local status=$?
  [ -n "${stage_name:-}" ] && end && stages[-1]="${stages[-1]}   (failed)"
  echo "== stages (wall time, ccache)"
  printf '%s\n' "${stages[@]}"
  echo "total $(( $(date +%s) - run_start )) s"
  exit "$status"
}
run_start=$(date +%s)
stage_name=""
trap report EXIT

begin "setup (Debian packages)"
scripts/setup.sh
end

begin "release: build"
scripts/build.sh release
end
begin "release: tests"
ctest --test-dir build/release --output-on-failure -j"$jobs"
end
# The results check keeps about 1.3 of the 2 cores busy: the docs site and the package are
# built beside it, and its output is shown when it ends.
mkdir -p build
results_log=build/results-check.log
results_start=$(date +%s)
(
  status=0
  scripts/check-results.sh build/release >"$results_log" 2>&1 || status=$?
  echo "$status $(($(date +%s) - results_start))" >build/results-check.status
) &
results_pid=$!
wait_results() {
  local status seconds
  wait "$results_pid" || true
  read -r status seconds <build/results-check.status
  echo "== release: results/ regenerated and compared (beside the stages above)"
  cat "$results_log"
  stages+=("$(printf '%-46s %6d s   (beside docs and package)' \
    "release: results/ regenerated and compared" "$seconds")")
  [ "$status" -eq 0 ] || { echo "the results check failed" >&2; exit "$status"; }
}

begin "docs: the site built with mkdocs --strict"
scripts/docs.sh build/release
end

if [ "${1:-}" = "--fast" ]; then wait_results; exit 0; fi

begin "package: the .deb built, installed and used"
scripts/package.sh
end
wait_results

begin "asan+ubsan: build (tests and throwcam)"
scripts/build.sh asan
end
# TrackCentres renders and tracks six throws end to end (35 s under ASan), CalibrateRigEndToEnd five
# (the command's path, with the renderer and tracker), CalibrationThrowsNeeded refines a rig
# seven times, NetworkEndToEnd renders its validation: they run in Release; the centre-only
# paths run here through FuzzCorpus and the reader's tests, calibrate-rig's through the
# workflow's own tests (CalibrateRig.*), network's through Network.*. The parts' statistical
# tests (a pose fit's 120 fits against its model per shape, the estimator's 200 throws, the
# cold start over 36 poses) run in Release too; their code runs here through the parts' other
# tests (PartPose.*, PartFilter.*, PartsCli.*: check-model starts each track cold); the mesh
# part's check-model (73 s under ASan) too, its drawing and pose running here through
# PartImage.* and PartsCli.View*.
begin "asan+ubsan: tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -E '^(TrackCentres|CalibrateRigEndToEnd|CalibrationThrowsNeeded|NetworkEndToEnd)\.|^PartFilter\.CatchPose|^PartPose\.(A(Cylinders|Boxs|Meshs)Fit|ColdStart|ABlurredFrame)|^PartsCli\.CheckModelTracksAMeshPart' --output-on-failure -j"$jobs"
end

# The threaded paths: the command-line tests (throwcam's workflows on 1 and 2 threads), the
# grid search's and the pose search's parallel evaluations. Only their binaries are built.
tsan_tests='Cli\.|GridSearch\.SameResult|PoseSearch'
begin "tsan: build (throwcam, app_test, planner_test)"
scripts/build.sh tsan throwcam app_test planner_test
end
begin "tsan: tests"
TSAN_OPTIONS="halt_on_error=1 suppressions=$PWD/scripts/tsan.supp" \
  ctest --test-dir build/tsan -R "$tsan_tests" --output-on-failure -j"$jobs"
end

begin "fuzz: build and 30 s per target"
scripts/fuzz.sh 30
end
