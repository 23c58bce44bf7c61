#!/usr/bin/env bash
# The real rig's error budget against the image pipeline, one source at a time: each study of
# studies/rig-budget/ observed by C1, C2, C3 through rendered frames of 20 drawn true rigs and
# reconstructed with the believed rig; the measured total error beside the model's prediction.
#   scripts/examples/rig-budget.sh [OUT] [SEED]     (default runs/rig-budget, the studies' seed)
set -euo pipefail
cd "$(dirname "$0")/../.."
exe="${THROWCAM:-build/release/app/throwcam}"
out="${1:-runs/rig-budget}"
seed="${2:-}"
printf '%-11s %12s %13s %9s %5s\n' source measured_mm predicted_mm ratio lost
for source in pixel extrinsics intrinsics clock jitter object rolling allgs all; do
  study="studies/rig-budget/$source.yaml"
  if [ -n "$seed" ]; then
    mkdir -p "$out"
    sed "s/^seed: .*/seed: $seed/" "$study" > "$out/$source-seed-$seed.yaml"
    cp studies/rig-budget/../paper/lab.yaml "$out/lab.yaml" 2>/dev/null || true
    sed -i "s|^plant_file: .*|plant_file: lab.yaml|" "$out/$source-seed-$seed.yaml"
    study="$out/$source-seed-$seed.yaml"
  fi
  "$exe" observe "$study" --cameras C1,C2,C3 --rigs 20 --quiet --out "$out/$source${seed:+-$seed}"
  python3 - "$out/$source${seed:+-$seed}/summary.json" "$source" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
m, p = s["total_error_mm"], s["predicted_total_error_mm"]
print(f"{sys.argv[2]:<11} {m:12.2f} {p:13.2f} {m / p:9.3f} {s['lost_frames']:5d}")
PY
done
