#!/usr/bin/env bash
# The splitting tutorial's sharding examples, run as written: the Slurm job array (each task run with the
# variables Slurm gives it) and GNU parallel. Each merged folder must hold the files of one run,
# byte for byte (summary.json's wall time aside), and the splitting tutorial must show the commands run.
#   sharding_examples_test.sh THROWCAM_DIR SOURCE_DIR
set -euo pipefail
export PATH="$1:$PATH"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
sed -e 's/throws: 50/throws: 9/' -e "s|plant_file: lab.yaml|plant_file: $src/studies/paper/lab.yaml|" \
  "$src/studies/paper/scene.yaml" > study.yaml
printf 'prediction:\n  throws: 20\n  test_sets: [10]\n  sensor: analytic\n' >> study.yaml

same() {  # same ONE MERGED: every file equal, and no more files
  [ "$(ls "$1")" = "$(ls "$2")" ] || { echo "FAIL: $1 and $2 hold other files"; exit 1; }
  for f in "$1"/*; do
    name="$(basename "$f")"
    if [ "$name" = summary.json ]; then
      diff <(grep -v '"wall_s"' "$f") <(grep -v '"wall_s"' "$2/$name") ||
        { echo "FAIL: $name differs"; exit 1; }
    else
      cmp "$f" "$2/$name" || { echo "FAIL: $name differs"; exit 1; }
    fi
  done
}

# Slurm: the array's three tasks, then the merge job's command.
throwcam dataset study.yaml --checkpoint-every 5 --quiet --out one-dataset
for task in 2 0 1; do
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 \
    bash "$src/scripts/examples/slurm-dataset.sbatch" study.yaml runs/dataset --checkpoint-every 5
done
throwcam merge runs/dataset.shards/* --out runs/dataset
same one-dataset runs/dataset
echo "slurm example: merged dataset is the dataset of one run"

# GNU parallel.
throwcam observe study.yaml --sensor image --threads 1 --quiet --out one-observe
bash "$src/scripts/examples/parallel-observe.sh" study.yaml 3 runs/observe
same one-observe runs/observe
echo "GNU parallel example: merged observe is the observe of one run"

# The tutorial (docs/tutorials/splitting-long-jobs.md) shows these commands.
for line in 'jobs=$(sbatch --parsable --array=0-7 scripts/examples/slurm-dataset.sbatch' \
            'sbatch --dependency=afterok:${jobs%%;*} --wrap "throwcam merge' \
            'scripts/examples/parallel-observe.sh studies/paper/scene.yaml'; do
  grep -qF -- "$line" "$src/docs/tutorials/splitting-long-jobs.md" || { echo "FAIL: docs/tutorials/splitting-long-jobs.md does not show: $line"; exit 1; }
done
echo "PASS"
