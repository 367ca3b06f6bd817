#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs the default study: the paper's Table 1
# (daylight, direct sunlight, night; 30 trials each over the three corridors), writing its report
# folder (trials.jsonl, summary.csv, report.md, timing.json) to out/table1/, replacing the one an
# earlier demo left there.
#   tools/demo.sh [--trials N] [--threads N]   (fewer trials for a quick look)
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh
corridor_install_missing_packages
export CCACHE_BASEDIR="$PWD"
cmake --preset release
cmake --build --preset release

sim=build/release/tools/corridor-sim
"$sim" validate worlds/*.yaml worlds/robots/*.yaml scenarios/*.yaml scenarios/lighting/*.yaml
"$sim" study scenarios/table1.yaml --out out/table1 --overwrite "$@"
echo
cat out/table1/report.md
