#!/usr/bin/env bash
# observe through the image pipeline split into N jobs run by GNU parallel, then merged into
# exactly the output of one run. From docs/tutorials/splitting-long-jobs.md:
#   scripts/examples/parallel-observe.sh STUDY N OUT
# On several machines that share the folder, give parallel their names: PARALLEL="-S a,b,:".
set -euo pipefail
study="${1:?usage: parallel-observe.sh STUDY N OUT}"
shards="${2:?usage: parallel-observe.sh STUDY N OUT}"
out="${3:?usage: parallel-observe.sh STUDY N OUT}"
seq 0 $((shards - 1)) | parallel --will-cite --halt now,fail=1 -j "$shards" \
  throwcam observe "$study" --sensor image --shard {}/"$shards" --threads 1 --quiet \
  --out "$out.shards/{}"
throwcam merge "$out".shards/* --quiet --out "$out"
