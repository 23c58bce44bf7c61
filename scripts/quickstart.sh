#!/usr/bin/env bash
# Quick start: install what throwcam needs, build it, and run the default study.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
build/release/studies/throwcam simulate studies/paper/scene.yaml "$@"
