#!/usr/bin/env bash
# Waits until every given Slurm job (an array job id covers all its tasks) has ended, prints
# "JOB STATE" for each, and exits 0 only if all COMPLETED, 1 otherwise. Needed because
# `sbatch --wait` exits 0 for a job that was cancelled, e.g. a merge whose shard failed.
# Reads `scontrol show job`, so it must run within MinJobAge (300 s by default) of the end.
#   tools/slurm/wait.sh [--poll SECONDS] JOB...
set -euo pipefail

poll=2
if [ "${1:-}" = --poll ]; then
  poll=$2
  shift 2
fi
if [ $# -eq 0 ]; then
  echo "usage: tools/slurm/wait.sh [--poll SECONDS] JOB..." >&2
  exit 2
fi

# One "JOB STATE" line per job record; an array task is named ARRAYJOB_TASK as squeue does (a
# record of still pending tasks ARRAYJOB_FIRST-LAST).
states() {
  scontrol show job -o "$1" | awk '{
    id = ""; array = ""; task = ""; state = ""
    for (i = 1; i <= NF; ++i) {
      eq = index($i, "=")
      key = substr($i, 1, eq - 1); value = substr($i, eq + 1)
      if (key == "JobId") id = value
      else if (key == "ArrayJobId") array = value
      else if (key == "ArrayTaskId") task = value
      else if (key == "JobState") state = value
    }
    if (array != "") id = array "_" task
    if (id != "" && state != "") print id, state
  }'
}

status=0
for job in "$@"; do
  while :; do
    if ! lines=$(states "$job" 2>/dev/null) || [ -z "$lines" ]; then
      echo "$job UNKNOWN (not known to slurmctld: finished more than MinJobAge ago?)"
      status=1
      break
    fi
    if ! grep -Eqv ' (COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|BOOT_FAIL|DEADLINE|OUT_OF_MEMORY)$' <<<"$lines"; then
      echo "$lines"
      grep -Eqv ' COMPLETED$' <<<"$lines" && status=1
      break
    fi
    sleep "$poll"
  done
done
exit "$status"
