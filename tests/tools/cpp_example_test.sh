#!/usr/bin/env bash
# Installs this build into a temporary prefix, builds examples/cpp_controller against it as a
# user would (find_package(CorridorSim)), and runs its study for one trial per condition.
#   cpp_example_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/lib/cmake/CorridorSim/CorridorSimConfig.cmake"
test -f "$work/prefix/include/corridor-sim/nav/controller.h"
test -f "$work/prefix/share/corridor-sim/scenarios/table1.yaml"
cmake -S "$source/examples/cpp_controller" -B "$work/example" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" -j2 >/dev/null
"$work/example/cpp_controller" "$source/examples/cpp_controller/study.yaml" 1 2 | tee "$work/out"
grep -Eq '^paper: [01]/1$' "$work/out"
grep -Eq '^gap_seeker: [01]/1$' "$work/out"
grep -q '^Fisher p against paper: ' "$work/out"
# A study naming a controller the program did not register is refused, located.
sed -e 's/cpp: gap_seeker/cpp: nobody/' -e "s|\.\./\.\./|$source/|g" \
  "$source/examples/cpp_controller/study.yaml" >"$work/unregistered.yaml"
status=0
"$work/example/cpp_controller" "$work/unregistered.yaml" 1 2>"$work/err" || status=$?
test "$status" -eq 2
grep -q "unregistered.yaml:[0-9]*:[0-9]*: conditions\[1\].controller: no C++ controller named 'nobody'" \
  "$work/err"
echo "cpp_example_test: ok"
