#!/usr/bin/env bash
# Re-records the golden study after a change that moves results on purpose; say why in the
# commit. Builds nothing: give the corridor-sim to use.
#   tests/golden/update.sh [CORRIDOR_SIM]   (default build/dev/tools/corridor-sim)
set -euo pipefail
golden=$(cd "$(dirname "$0")" && pwd)
exe=$(realpath "${1:-$golden/../../build/dev/tools/corridor-sim}")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/corridor-golden.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$exe" study "$golden/golden_study.yaml" --out "$tmp/out" --threads 2 >"$tmp/log" 2>&1 || {
  cat "$tmp/log"
  exit 1
}
sha256sum "$tmp/out/trials.jsonl" | cut -d' ' -f1 >"$golden/trials.jsonl.sha256"
cp "$tmp/out/summary.csv" "$golden/summary.csv"
python3 "$golden/golden_fields.py" fields "$tmp/out/trials.jsonl" >"$golden/trial_fields.tsv"
echo "recorded the golden study: $(cat "$golden/trials.jsonl.sha256")"
