#!/usr/bin/env bash
# Builds the Debian package (throwcam_<version>_amd64.deb: Release, for /usr, without tests or
# benchmarks), installs it with apt-get, and uses it as a user would, outside the source and
# build trees: `throwcam plan` on a study copied elsewhere, `predict` through throwcam-predict,
# a C++ project built against the installed CMake package (find_package(throwcam)), and
# `import throwcam` in Debian's python3. The package is removed again at the end.
#   scripts/package.sh [build dir]      (default build/package)
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir="$PWD"
dir="${1:-build/package}"
if [ ! -f "$dir/build.ninja" ]; then
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTHROWCAM_UNITY=ON \
    -DTHROWCAM_BENCH=OFF -DTHROWCAM_TESTS=OFF -DCMAKE_INSTALL_PREFIX=/usr >/dev/null
fi
cmake --build "$dir" -- -j"$(nproc)"
rm -f "$dir"/throwcam_*.deb
(cd "$dir" && cpack -G DEB >/dev/null)
deb="$(ls "$dir"/throwcam_*_amd64.deb)"
echo "package: $deb ($(du -h "$deb" | cut -f1)); depends on: $(dpkg-deb -f "$deb" Depends)"

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
work="$(mktemp -d)"
cleanup() {
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq throwcam >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  "$(realpath "$deb")" >/dev/null

cd "$work"
# Not the build tree's: the installed executable, on PATH.
[ "$(command -v throwcam)" = /usr/bin/throwcam ] || { echo "package: throwcam is not /usr/bin/throwcam"; exit 1; }
throwcam --version
cp /usr/share/throwcam/studies/paper/scene.yaml /usr/share/throwcam/studies/paper/lab.yaml .
throwcam plan scene.yaml --cameras 2 --quiet --out plan
python3 -c 'import json; s = json.load(open("plan/summary.json")); assert s["validated"], s; print("package: plan of", s["cameras"], "cameras, validated at", round(s["validation"]["measured_error_mm"], 2), "mm")'
throwcam simulate scene.yaml --quiet --out sim
# The first 12 frames of throw 0 as observed positions.
python3 - <<'PY'
import csv
rows = [r for r in csv.DictReader(open("sim/trajectory.csv")) if r["throw"] == "0"][:12]
with open("observed.csv", "w") as f:
    f.write("frame,t_s,x_m,y_m,z_m\n")
    for r in rows:
        f.write("%s,%s,%s,%s,%s\n" % (r["frame"], r["t_s"], r["x_m"], r["y_m"], r["z_m"]))
PY
throwcam predict scene.yaml --observed observed.csv --models physics --quiet --out predict
[ -f predict/summary.json ] || { echo "package: predict wrote nothing"; exit 1; }
echo "package: predict (throwcam-predict) ran"
# A C++ consumer of the installed CMake package.
cmake -S "$source_dir/tests/install/consumer" -B consumer -G Ninja >/dev/null
cmake --build consumer >/dev/null
./consumer/fly_first_throw scene.yaml
# The Python module, from Debian's dist-packages.
/usr/bin/python3 -c 'import throwcam; print("package: import throwcam", throwcam.__version__, "from", throwcam.__file__)'
