#!/usr/bin/env bash
# Installs every build and test dependency of throwcam from Debian 12's packages.
# Does nothing (and needs no network) when they are already present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libsundials-dev libnlopt-cxx-dev libopencv-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev libtorch-dev libopenblas0-pthread gnuplot-nox
  libembree-dev libassimp-dev libceres-dev
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
  parallel hyperfine mkdocs mkdocs-material
  libjs-three chromium python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
