#!/usr/bin/env bash
# Regenerates the fast sections of results/ (all but prediction) into build/results-check
# and checks that they equal the committed ones byte for byte, timings aside (the wall_s and
# latency_ms fields of summary.json) and a table's numbers to their last printed digit (a CPU's
# libm can move one; scripts/csv-close.py), and that every committed CSV has no blank lines.
#   scripts/check-results.sh [build dir]     (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${1:-build/release}/app/throwcam"
out=build/results-check
rm -rf "$out"
"$exe" report --fast --quiet --out "$out"
status=0
for section in table3 table4 plan view drag flights calibration; do
  while IFS= read -r -d '' file; do
    rel="${file#results/}"
    if [ ! -f "$out/$rel" ]; then
      echo "check-results: $rel is committed but no longer generated"; status=1; continue
    fi
    if [[ "$file" == *.json ]]; then
      same() { diff -q <(grep -vE '"(wall_s|latency_ms)"' "$1") \
                       <(grep -vE '"(wall_s|latency_ms)"' "$2") >/dev/null; }
    elif [[ "$file" == *.csv ]]; then
      # Byte for byte, or every number within its last printed digit: glibc's libm differs
      # across CPUs in the last bit (scripts/csv-close.py).
      same() { cmp -s "$1" "$2" || python3 scripts/csv-close.py "$1" "$2" >/dev/null; }
    else
      same() { cmp -s "$1" "$2"; }
    fi
    if ! same "$file" "$out/$rel"; then
      echo "check-results: $rel differs from what throwcam report generates now"
      # (a long diff cut by head must not end the script under pipefail)
      [[ "$file" == *.png ]] || { diff "$file" "$out/$rel" | grep -vE '"(wall_s|latency_ms)"' | head -10; } || true

      status=1
    fi
  done < <(find "results/$section" -type f -print0)
  while IFS= read -r -d '' file; do
    rel="${file#"$out"/}"
    [ -f "results/$rel" ] || { echo "check-results: $rel is generated but not committed"; status=1; }
  done < <(find "$out/$section" -type f -print0)
done
# Every published table reads as CSV: a header and one line per row, no blank lines.
while IFS= read -r -d '' file; do
  if grep -qn '^$' "$file"; then echo "check-results: $file has blank lines"; status=1; fi
done < <(find results -name '*.csv' -print0)
if [ "$status" -ne 0 ]; then
  echo "check-results: regenerate with 'build/release/app/throwcam report' and commit results/"
fi
exit "$status"
