#!/usr/bin/env bash
# Fuzzes the YAML loaders with libFuzzer for SECONDS (default 60), then the journal's failing
# writes for a third as long (at least 10 s), and fails on any finding.
#   tools/fuzz.sh [SECONDS]
# Builds tests/fuzz/yaml_loaders_fuzz and line_journal_fuzz with clang, ASan and UBSan (preset
# "fuzz", build/fuzz), seeds the first with worlds/, scenarios/ and past findings
# (tests/fuzz/regressions/), keeps the inputs each learns from in build/fuzz/corpus and
# build/fuzz/journal_corpus (so a second run starts where the first stopped) and writes a failing
# input to build/fuzz/findings/. Replay one with:
#   build/fuzz/tests/fuzz/yaml_loaders_fuzz FILE   (or line_journal_fuzz FILE)
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh

seconds="${1:-60}"
case "$seconds" in
  "" | *[!0-9]*) echo "tools/fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;;
esac

corridor_install_missing_packages
# libFuzzer comes with clang; a machine set up for the other builds may lack both.
corridor_install_missing_packages clang-14 libclang-rt-14-dev
export CCACHE_BASEDIR="$PWD"
cmake --preset fuzz
cmake --build --preset fuzz

out=build/fuzz
mkdir -p "$out/corpus" "$out/journal_corpus" "$out/findings"
# The dictionary: YAML syntax, then every quoted key the loaders read (regenerated each run),
# with the keys of the parameter structs' field lists (nav/param_fields.h), which the scenario
# loader reads through those lists.
{
  cat tests/fuzz/yaml_syntax.dict
  grep -ohE '"[a-z][a-z0-9_]*"' sim/spec/*_loader.cpp sim/spec/spec_file.cpp nav/*.h sensors/kinect.h |
    sort -u
} > "$out/yaml_loaders.dict"

log="$out/fuzz.log"
echo "corridor-sim: fuzzing the YAML loaders for ${seconds} s (log: $log)"
if ! "$out/tests/fuzz/yaml_loaders_fuzz" "$out/corpus" worlds scenarios tests/fuzz/regressions \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -dict="$out/yaml_loaders.dict" -artifact_prefix="$out/findings/" -print_final_stats=1 \
    > "$log" 2>&1; then
  tail -n 60 "$log"
  echo "tools/fuzz.sh: a finding; the input is in $out/findings/" >&2
  exit 1
fi
grep -E "^(Done|stat::number_of_executed_units|stat::new_units_added)" "$log" || tail -n 5 "$log"

journal_seconds=$(( seconds / 3 > 10 ? seconds / 3 : 10 ))
journal_log="$out/journal_fuzz.log"
echo "corridor-sim: fuzzing the journal's failing writes for ${journal_seconds} s (log: $journal_log)"
if ! "$out/tests/fuzz/line_journal_fuzz" "$out/journal_corpus" \
    -max_total_time="$journal_seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -artifact_prefix="$out/findings/" -print_final_stats=1 > "$journal_log" 2>&1; then
  tail -n 60 "$journal_log"
  echo "tools/fuzz.sh: a finding in the journal; the input is in $out/findings/" >&2
  exit 1
fi
grep -E "^(Done|stat::number_of_executed_units|stat::new_units_added)" "$journal_log" ||
  tail -n 5 "$journal_log"
