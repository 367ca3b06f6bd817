#!/usr/bin/env bash
# Installs what is missing, configures, builds with -j2 and runs every test.
#   tools/test.sh            warnings as errors, RelWithDebInfo (preset "dev")
#   tools/test.sh --sanitize AddressSanitizer + UndefinedBehaviorSanitizer (preset "asan")
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh

preset=dev
case "${1:-}" in
  "") ;;
  --sanitize) preset=asan ;;
  *) echo "tools/test.sh: unknown option '$1' (use --sanitize or nothing)" >&2; exit 2 ;;
esac

corridor_install_missing_packages
# Hash sources by their path inside the checkout, so that a fresh clone reuses the cache.
export CCACHE_BASEDIR="$PWD"
cmake --preset "$preset"
cmake --build --preset "$preset"
if [ "$preset" = asan ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
ctest --preset "$preset" -j2
