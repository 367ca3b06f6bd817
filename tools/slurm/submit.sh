#!/usr/bin/env bash
# Runs a corridor-sim study on a Slurm cluster: a job array of N shards, then a merge job that
# starts only when every shard succeeded (and is cancelled, not left pending, when one fails).
#   tools/slurm/submit.sh [--parsable] STUDY N DIR [STUDY OPTIONS...]
# Shard K writes DIR/shard-K, the merge writes DIR/merged (what one unsharded run writes), logs go
# to DIR/logs. STUDY OPTIONS (e.g. --trials 100) go to every `corridor-sim study`. Prints the two
# job ids (--parsable: "ARRAY_ID MERGE_ID" alone). Cluster options come from sbatch's own
# environment variables, e.g. SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT; CPUs per shard
# from CORRIDOR_CPUS_PER_SHARD (default 1). CORRIDOR_SIM names the executable (default:
# corridor-sim on PATH, else this checkout's build/release or build/dev one); the compute nodes
# must see it, the study files and DIR at the same paths (a shared file system).
# tools/slurm/wait.sh MERGE_ID waits for the merge and exits 0 only if it completed.
set -euo pipefail

usage() {
  echo "usage: tools/slurm/submit.sh [--parsable] STUDY N DIR [STUDY OPTIONS...]" >&2
  exit 2
}
parsable=0
if [ "${1:-}" = --parsable ]; then
  parsable=1
  shift
fi
[ $# -ge 3 ] || usage
study=$1
shards=$2
dir=$3
shift 3

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: N must be a positive integer, got '$shards'" >&2
  exit 2
fi
if [ ! -f "$study" ]; then
  echo "submit.sh: no such study file: $study" >&2
  exit 2
fi
exe=${CORRIDOR_SIM:-}
if [ -z "$exe" ]; then
  for candidate in "$(command -v corridor-sim || true)" "$here/../../build/release/tools/corridor-sim" \
    "$here/../../build/dev/tools/corridor-sim"; do
    if [ -n "$candidate" ] && [ -x "$candidate" ]; then
      exe=$candidate
      break
    fi
  done
fi
if [ -z "$exe" ] || [ ! -x "$exe" ]; then
  echo "submit.sh: no corridor-sim executable (build it, or set CORRIDOR_SIM)" >&2
  exit 2
fi
# The jobs may start in another directory: hand them absolute paths.
exe=$(realpath "$exe")
study=$(realpath "$study")
mkdir -p "$dir/logs"
dir=$(realpath "$dir")
export CORRIDOR_SIM="$exe"

array_id=$(sbatch --parsable --array="0-$((shards - 1))" \
  --cpus-per-task="${CORRIDOR_CPUS_PER_SHARD:-1}" --output="$dir/logs/shard-%a.out" \
  "$here/study.sbatch" "$study" "$dir" "$@")
array_id=${array_id%%;*}  # --parsable prints "ID;CLUSTER" on a multi-cluster set-up
if ! merge_id=$(sbatch --parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$dir/logs/merge.out" "$here/merge.sbatch" "$shards" "$dir"); then
  echo "submit.sh: the study array job $array_id was submitted but its merge job was not;" \
    "merge by hand after it, or scancel $array_id" >&2
  exit 1
fi
merge_id=${merge_id%%;*}

if [ "$parsable" -eq 1 ]; then
  echo "$array_id $merge_id"
else
  echo "study array job $array_id: $shards shards into $dir/shard-{0..$((shards - 1))}"
  echo "merge job $merge_id: after every shard succeeds, into $dir/merged (logs in $dir/logs)"
fi
