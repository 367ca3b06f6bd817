#!/usr/bin/env bash
# Runs the golden study and compares its trials.jsonl (by SHA-256) and summary.csv with the
# files committed beside this script; on a difference, names the first trial and field that
# moved. The environment chooses the kernel paths (sensors/kernel_paths.h), so that CTest runs
# the same comparison on every path this CPU has: one committed answer for all of them.
#   tests/golden/golden_study_test.sh CORRIDOR_SIM SOURCE_DIR [VECTOR_ISA EMBREE_ISA]
# Exits 77 (skipped) when the CPU lacks an instruction set asked for.
set -euo pipefail
exe=$(realpath "$1")
golden=$(realpath "$2")/tests/golden
if [ $# -ge 4 ]; then
  export CORRIDOR_VECTOR_ISA=$3 CORRIDOR_EMBREE_ISA=$4
  if [ "$3" = avx512 ]; then
    # The AVX-512 path needs x86-64-v4's five extensions (sensors/kernel_paths.cpp).
    for flag in avx512f avx512vl avx512bw avx512dq avx512cd; do
      if ! grep -qw "$flag" /proc/cpuinfo; then
        echo "SKIPPED: this CPU lacks $flag, which the AVX-512 path needs"
        exit 77
      fi
    done
  fi
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/corridor-golden.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

if ! "$exe" study "$golden/golden_study.yaml" --out "$tmp/out" --threads 2 >"$tmp/log" 2>&1; then
  cat "$tmp/log"
  echo "FAIL: the golden study did not run"
  exit 1
fi
status=0
if ! (cd "$tmp/out" && echo "$(cat "$golden/trials.jsonl.sha256")  trials.jsonl" |
      sha256sum --check --status); then
  echo "FAIL: trials.jsonl differs from the golden study's (paths: ${CORRIDOR_VECTOR_ISA:-default}" \
       "vector, ${CORRIDOR_EMBREE_ISA:-default} Embree)"
  python3 "$golden/golden_fields.py" fields "$tmp/out/trials.jsonl" >"$tmp/fields.tsv"
  python3 "$golden/golden_fields.py" diff "$golden/trial_fields.tsv" "$tmp/fields.tsv" || true
  status=1
fi
if ! cmp -s "$golden/summary.csv" "$tmp/out/summary.csv"; then
  echo "FAIL: summary.csv differs from the golden study's:"
  diff "$golden/summary.csv" "$tmp/out/summary.csv" || true
  status=1
fi
[ "$status" -eq 0 ] && echo "the golden study gave the committed bytes"
exit "$status"
