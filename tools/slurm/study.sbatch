#!/usr/bin/env bash
# One shard of a corridor-sim study as one task of a Slurm job array; tools/slurm/submit.sh
# submits it (with the merge job after it). By hand:
#   sbatch --array=0-(N-1) tools/slurm/study.sbatch STUDY DIR [STUDY OPTIONS...]
# Task K of N runs `corridor-sim study STUDY --shard K/N --out DIR/shard-K [STUDY OPTIONS...]`.
# CORRIDOR_SIM names the executable (default: corridor-sim on PATH); the task runs as many trials
# in parallel as it has CPUs (--cpus-per-task, 1 by default) unless the options say --threads.
#SBATCH --job-name=corridor-study
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "study.sbatch: usage: sbatch --array=0-(N-1) study.sbatch STUDY DIR [STUDY OPTIONS...]" >&2
  exit 2
fi
# The shard is K/N with K the task id, so the array must be exactly 0..N-1 (a step or an offset
# would leave trials out or run them twice).
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "study.sbatch: not a job array task (submit with --array=0-(N-1))" >&2
  exit 2
fi
if [ "${SLURM_ARRAY_TASK_MIN:-0}" -ne 0 ] ||
  [ "${SLURM_ARRAY_TASK_MAX:--1}" -ne $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  echo "study.sbatch: the array must be 0-$((SLURM_ARRAY_TASK_COUNT - 1)), got" \
    "${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?}" >&2
  exit 2
fi

study=$1
dir=$2
shift 2
threads=()
case " $* " in
  *" --threads "* | *" --threads="*) ;;
  *) threads=(--threads "${SLURM_CPUS_PER_TASK:-1}") ;;
esac
exec "${CORRIDOR_SIM:-corridor-sim}" study "$study" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" "${threads[@]}" \
  --out "$dir/shard-$SLURM_ARRAY_TASK_ID" "$@"
