#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; only the fuzz targets and the libraries
# they link) and fuzzes each for a while.
#   scripts/fuzz.sh [seconds per target]     (default 60; CI runs 30; the documented long run
#                                              is 600 per target)
# Targets run side by side, one per core.
# Seeds: the committed study files (study loader), fuzz/corpus/<target>/ (the others). The
# growing corpora live in build/fuzz/corpus/<target>; a crash leaves its input in
# build/fuzz/artifacts/ and fails the script: turn it into a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
dir=build/fuzz
if [ ! -f "$dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
    -DTHROWCAM_FUZZ=ON -DTHROWCAM_WERROR=OFF -DTHROWCAM_BENCH=OFF -DTHROWCAM_PYTHON=OFF \
    -DTHROWCAM_UNITY=ON >/dev/null
fi
cmake --build "$dir" --target study_loader_fuzz calibration_fuzz detector_fuzz image_header_fuzz csv_fuzz \
  plan_file_fuzz observed_track_fuzz recordings_fuzz -- -j"$(nproc)"

mkdir -p "$dir/artifacts"
# One target per core at a time (libFuzzer runs one process per target): each still gets its
# full time on a core of its own.
fuzz_one() {
  local target="$1" corpus="$dir/corpus/$1"
  mkdir -p "$corpus"
  if [ "$target" = study_loader ]; then
    find studies examples -name '*.yaml' -exec cp {} "$corpus/" \; 2>/dev/null || true
  else
    cp fuzz/corpus/"$target"/* "$corpus/"
  fi
  local inputs
  inputs=$(ls "$corpus" | wc -l)
  local status=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$dir/fuzz/${target}_fuzz" "$corpus" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
    -max_len=65536 -artifact_prefix="$dir/artifacts/${target}-" -print_final_stats=1 \
    2>"$dir/${target}.log" || status=$?
  {
    echo "== fuzzed $target for ${seconds} s (corpus: $inputs inputs)"
    if [ "$status" -ne 0 ]; then tail -50 "$dir/${target}.log"; fi
    grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added" \
      "$dir/${target}.log" | tr '\n' ' ' || true
    echo "corpus now $(ls "$corpus" | wc -l) inputs"
  } >"$dir/${target}.summary"
  return "$status"
}
targets=(study_loader calibration detector image_header csv plan_file observed_track recordings)
pids=()
for target in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  fuzz_one "$target" &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  wait "${pids[$i]}" || status=1
  cat "$dir/${targets[$i]}.summary"
done
exit "$status"
