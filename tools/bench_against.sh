#!/usr/bin/env bash
# Times this tree's corridor-bench against another commit's, built beside it, in one run: the
# machines differ by 2x from day to day, so only ratios measured side by side mean anything.
#   tools/bench_against.sh REV [FILTER] [ROUNDS]
# REV is any commit (e.g. 4c2fe91), FILTER a --benchmark_filter regex (default BM_Trial), ROUNDS
# how many times each side runs, alternating old and new (default 3). The commit is checked out
# as a git worktree in build/against/REV/src and built there with the dev preset's settings
# (RelWithDebInfo, benchmarks only; ccache makes the files they share cheap); this tree's dev
# build gets corridor-bench too. Prints, for each benchmark, the fastest round of each side and
# new/old (below 1: this tree is faster), and keeps every round's JSON in build/against/REV/.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  echo "usage: tools/bench_against.sh REV [FILTER] [ROUNDS]" >&2
  exit 2
}
[ $# -ge 1 ] && [ $# -le 3 ] || usage
rev="$1"
filter="${2:-BM_Trial}"
rounds="${3:-3}"
case "$rounds" in
  "" | *[!0-9]* | 0) echo "tools/bench_against.sh: ROUNDS must be a whole number >= 1, got '$rounds'" >&2; exit 2 ;;
esac
commit=$(git rev-parse --verify --quiet "$rev^{commit}") ||
  { echo "tools/bench_against.sh: '$rev' is not a commit of this repository" >&2; exit 2; }
short=$(git rev-parse --short "$commit")

source tools/deps.sh
corridor_install_missing_packages

here="$PWD"
out="$here/build/against/$short"
src="$out/src"
mkdir -p "$out"
if [ ! -d "$src" ]; then
  git worktree add --detach "$src" "$commit" > /dev/null
fi

echo "corridor-sim: building corridor-bench at $short (build/against/$short) and here (build/dev)"
(
  export CCACHE_BASEDIR="$src"
  cmake -S "$src" -B "$out/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCORRIDOR_BUILD_TESTS=OFF \
    -DCORRIDOR_BUILD_BENCHMARKS=ON > "$out/configure.log"
  cmake --build "$out/build" --target corridor-bench -j2 > "$out/build.log"
)
(
  export CCACHE_BASEDIR="$here"
  cmake --preset dev > /dev/null
  cmake --build --preset dev --target corridor-bench > /dev/null
)
old_bench="$out/build/tools/corridor-bench"
new_bench="$here/build/dev/tools/corridor-bench"

for round in $(seq 1 "$rounds"); do
  for side in old new; do
    bench="$old_bench"
    [ "$side" = new ] && bench="$new_bench"
    echo "corridor-sim: round $round of $rounds, $side"
    "$bench" --benchmark_filter="$filter" --benchmark_format=console \
      --benchmark_out="$out/$side.$round.json" --benchmark_out_format=json > /dev/null
  done
done

python3 - "$out" "$rounds" "$short" <<'EOF'
import json
import sys

out, rounds, short = sys.argv[1], int(sys.argv[2]), sys.argv[3]

def fastest(side):
    best = {}
    for r in range(1, rounds + 1):
        with open(f"{out}/{side}.{r}.json") as f:
            for b in json.load(f)["benchmarks"]:
                if b.get("run_type") == "aggregate":
                    continue
                t = b["real_time"]
                if b["name"] not in best or t < best[b["name"]][0]:
                    best[b["name"]] = (t, b["time_unit"])
    return best

old, new = fastest("old"), fastest("new")
print(f"| benchmark | {short} | this tree | new / old |")
print("|---|---|---|---|")
for name in sorted(set(old) | set(new)):
    o, n = old.get(name), new.get(name)
    cell = lambda v: f"{v[0]:.3g} {v[1]}" if v else "absent"
    ratio = f"{n[0] / o[0]:.3f}" if o and n and o[1] == n[1] else ""
    print(f"| `{name}` | {cell(o)} | {cell(n)} | {ratio} |")
EOF
