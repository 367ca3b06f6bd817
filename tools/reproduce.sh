#!/usr/bin/env bash
# Re-runs the studies whose results the README reports and compares each with the files recorded
# in docs/results/: summary.csv byte for byte and trials.jsonl by its SHA-256. Exit 0 when every
# study gave the recorded bytes. Not part of the test suite: about 80 minutes on 2 cores.
#   tools/reproduce.sh [--exe CORRIDOR_SIM] [--threads N] [--record] [STUDY...]
# STUDY names are table1, table1_vga, table1_paper_strict, table1_paper_strict_vga, sun_sweep,
# sun_geometry_sweep, sun_geometry_sweep_followed_wall, speed_sweep, sun_mechanisms, ablation,
# ablation_vga, wall_follower_table1 (examples/python/: the example Python controller beside the
# paper's stack; default: all; sun_mechanisms about 15 minutes, ablation about 10, ablation_vga
# about 30, wall_follower_table1 about 6). --record writes the
# results as the new recorded ones (after a change that moves them on purpose; say why). Without
# --exe, builds and uses the Release preset, as tools/demo.sh does.
set -euo pipefail
cd "$(dirname "$0")/.."

exe=""
threads=2
record=0
studies=()
while [ $# -gt 0 ]; do
  case "$1" in
    --exe) exe=$(realpath "$2"); shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --record) record=1; shift ;;
    table1 | table1_vga | table1_paper_strict | table1_paper_strict_vga | sun_sweep | \
      sun_geometry_sweep | sun_geometry_sweep_followed_wall | speed_sweep | sun_mechanisms | \
      ablation | ablation_vga | wall_follower_table1) studies+=("$1"); shift ;;
    *) echo "tools/reproduce.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ ${#studies[@]} -gt 0 ] || studies=(table1 table1_vga table1_paper_strict table1_paper_strict_vga
  sun_sweep sun_geometry_sweep sun_geometry_sweep_followed_wall speed_sweep sun_mechanisms ablation
  ablation_vga wall_follower_table1)
if [ -z "$exe" ]; then
  source tools/deps.sh
  corridor_install_missing_packages
  export CCACHE_BASEDIR="$PWD"
  cmake --preset release >/dev/null
  cmake --build --preset release
  exe=$PWD/build/release/tools/corridor-sim
fi

# A study's file: the shipped studies, and the example controller's beside its controller.
study_file() {
  case "$1" in
    wall_follower_table1) echo examples/python/wall_follower_study.yaml ;;
    *) echo "scenarios/$1.yaml" ;;
  esac
}

failed=0
for name in "${studies[@]}"; do
  out=out/reproduce/$name
  start=$(date +%s)
  "$exe" study "$(study_file "$name")" --threads "$threads" --out "$out" --overwrite >"$out.log" 2>&1 ||
    { cat "$out.log"; echo "$name: the study did not run"; exit 1; }
  seconds=$(( $(date +%s) - start ))
  digest=$(sha256sum "$out/trials.jsonl" | cut -d' ' -f1)
  if [ "$record" -eq 1 ]; then
    cp "$out/summary.csv" "docs/results/$name.summary.csv"
    echo "$digest" >"docs/results/$name.trials.sha256"
    echo "$name: recorded ($seconds s)"
  elif cmp -s "$out/summary.csv" "docs/results/$name.summary.csv" &&
       [ "$digest" = "$(cat "docs/results/$name.trials.sha256")" ]; then
    echo "$name: the recorded bytes ($seconds s)"
  else
    echo "$name: DIFFERS from docs/results ($seconds s):"
    diff "docs/results/$name.summary.csv" "$out/summary.csv" || true
    failed=1
  fi
done
exit "$failed"
