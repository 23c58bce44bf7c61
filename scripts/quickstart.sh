#!/usr/bin/env bash
# Quick start: install what throwcam needs, build it, and run the planner's paper study:
# three freely aimed cameras for the paper's throw, validated through the image pipeline.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# Only what the plan runs: the throwcam executable and its libraries (no tests, benchmarks,
# Python module or LibTorch code), as a unity build.
THROWCAM_UNITY="${THROWCAM_UNITY:-ON}" scripts/build.sh release throwcam
build/release/app/throwcam plan studies/paper/scene.yaml --cameras 3 --aim free \
  --strategy greedy --global-evaluations 1500 --local-evaluations 600 "$@"
