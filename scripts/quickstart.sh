#!/usr/bin/env bash
# Quick start: install what throwcam needs, build it, and run the planner's paper study:
# three freely aimed cameras for the paper's throw, validated through the image pipeline.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
build/release/app/throwcam plan studies/paper/scene.yaml --cameras 3 --aim free \
  --strategy greedy --global-evaluations 1500 --local-evaluations 600 "$@"
