#!/usr/bin/env bash
# The network search against an exhaustive search on the small catalogue
# (studies/paper/network-small.yaml: three bodies, two lenses, at most three cameras), over
# seeds: for each, the cheapest network for the target by both, its price, its error and the
# evaluations each took. Prints a CSV; the last line says on how many seeds they agree.
#   scripts/network-vs-exhaustive.sh [SEEDS] [BUILD]   (default: 1..10, build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-10}
build=${2:-$root/build/release}
exe=$build/app/throwcam
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "seed,search_price,search_error_mm,search_evaluations,exhaustive_price,exhaustive_error_mm,exhaustive_evaluations,same_price,error_within_2pct,evaluation_share"
agree=0
for s in $(seq 1 "$seeds"); do
  sed -e "s/^seed: .*/seed: $s/" \
      -e "s|catalogue: small-catalogue.yaml|catalogue: $root/studies/paper/small-catalogue.yaml|" \
      -e "s|plant_file: lab.yaml|plant_file: $root/studies/paper/lab.yaml|" \
      "$root/studies/paper/network-small.yaml" > "$work/s$s.yaml"
  "$exe" network "$work/s$s.yaml" --validate-throws 0 --no-view --quiet --out "$work/g$s" || true
  "$exe" network "$work/s$s.yaml" --validate-throws 0 --no-view --exhaustive --quiet --out "$work/e$s" || true
  python3 - "$s" "$work/g$s/summary.json" "$work/e$s/summary.json" <<'PY'
import json, sys
seed, g, e = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
def target(j):
    for n in j["networks"]:
        if n["role"] == "target":
            return n["price"], n["error_mm"]
    return float("nan"), float("nan")
gp, ge = target(g)
ep, ee = target(e)
same = abs(gp - ep) < 1e-6
close = abs(ge - ee) <= 0.02 * ee
share = g["evaluations"] / e["evaluations"]
print(f"{seed},{gp:.2f},{ge:.4f},{g['evaluations']},{ep:.2f},{ee:.4f},{e['evaluations']},"
      f"{int(same)},{int(close)},{share:.4f}")
PY
done | tee "$work/table.csv"
python3 - "$work/table.csv" <<'PY'
import csv, sys
rows = [r for r in csv.reader(open(sys.argv[1]))]
ok = sum(1 for r in rows if r[7] == "1" and r[8] == "1")
shares = sorted(float(r[9]) for r in rows)
print(f"# agree (same price, error within 2 %) on {ok} of {len(rows)} seeds; evaluation share "
      f"median {shares[len(shares)//2]:.3f}, at most {shares[-1]:.3f}")
PY
