#!/usr/bin/env bash
# The prediction dataset of STUDY made by a Slurm job array, one shard per task, into
# OUT.shards/<task>; `throwcam merge OUT.shards/* --out OUT` then joins them into exactly the
# dataset of one run. From docs/tutorials/splitting-long-jobs.md:
#   jobs=$(sbatch --parsable --array=0-7 scripts/examples/slurm-dataset.sbatch STUDY OUT)
#   sbatch --dependency=afterok:${jobs%%;*} --wrap "throwcam merge OUT.shards/* --out OUT"
# Any array size works (up to one task per --checkpoint-every chunk of throws): each task reads
# its index and the array's size from Slurm. Options after OUT go to throwcam dataset.
#SBATCH --job-name=throwcam-dataset
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
set -euo pipefail
study="${1:?usage: sbatch --array=0-N slurm-dataset.sbatch STUDY OUT}"
out="${2:?usage: sbatch --array=0-N slurm-dataset.sbatch STUDY OUT}"
task="${SLURM_ARRAY_TASK_ID:?not a task of a Slurm job array (sbatch --array=0-N)}"
tasks="${SLURM_ARRAY_TASK_COUNT:?not a task of a Slurm job array (sbatch --array=0-N)}"
throwcam dataset "$study" --shard "$task/$tasks" --threads "${SLURM_CPUS_PER_TASK:-2}" \
  --quiet --out "$out.shards/$task" "${@:3}"
