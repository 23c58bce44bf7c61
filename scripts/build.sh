#!/usr/bin/env bash
# Configures and builds one flavour of throwcam: release (default), asan or tsan.
#   scripts/build.sh [release|asan|tsan] [ninja targets...]
# The sanitizer flavours build at -O1 with line tables only (-g1: what the sanitizers'
# reports need), as unity builds (THROWCAM_UNITY), without benchmarks or the Python module;
# CI=true (or THROWCAM_UNITY=ON) makes the release build a unity build too. A CI run's builds
# start from a cold cache: these halve them.
set -euo pipefail
cd "$(dirname "$0")/.."
flavour="${1:-release}"
shift || true
sanitizer=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
           -DTHROWCAM_BENCH=OFF -DTHROWCAM_PYTHON=OFF -DTHROWCAM_UNITY=ON)
case "$flavour" in
  release)
    unity="${THROWCAM_UNITY:-$([ "${CI:-}" = true ] && echo ON || echo OFF)}"
    flags=(-DCMAKE_BUILD_TYPE=Release -DTHROWCAM_UNITY="$unity") ;;
  asan) flags=("${sanitizer[@]}" -DTHROWCAM_SANITIZE=ON) ;;
  tsan) flags=("${sanitizer[@]}" -DTHROWCAM_TSAN=ON) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release, asan, tsan)" >&2; exit 2 ;;
esac
dir="build/$flavour"
if [ ! -f "$dir/build.ninja" ]; then
  cmake -S . -B "$dir" -G Ninja "${flags[@]}" >/dev/null
fi
cmake --build "$dir" -- -j"$(nproc)" "$@"
