#!/usr/bin/env bash
# The merge after a study's job array (tools/slurm/submit.sh submits it with
# --dependency=afterok on the array): joins DIR/shard-0 .. DIR/shard-(N-1) into DIR/merged, which
# then holds what one unsharded `corridor-sim study` run writes. Every shard is named, so a
# missing one fails the merge instead of shrinking the study.
#   sbatch --dependency=afterok:ARRAY_JOB --kill-on-invalid-dep=yes merge.sbatch N DIR
#SBATCH --job-name=corridor-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "merge.sbatch: usage: sbatch merge.sbatch N DIR" >&2
  exit 2
fi
shards=$1
dir=$2
folders=()
for ((k = 0; k < shards; ++k)); do folders+=("$dir/shard-$k"); done
exec "${CORRIDOR_SIM:-corridor-sim}" merge "${folders[@]}" --out "$dir/merged"
