#!/usr/bin/env bash
# The test command: installs missing Debian packages (as root), builds, runs every test.
#   scripts/test.sh             Release build in build/, the whole ctest suite
#   scripts/test.sh --sanitize  the sanitizer build (scripts/sanitize_build.sh: clang,
#                               AddressSanitizer + UndefinedBehaviorSanitizer) in build-sanitize/,
#                               the whole suite; any sanitizer report fails its test. Without
#                               the Python module: the bindings' tests run in the Release suite only
# JOBS=N limits the parallel jobs of the sanitize build and its ctest (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  scripts/sanitize_build.sh
  cd build-sanitize
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  ctest --output-on-failure -j"${JOBS:-$(nproc)}" --timeout 1200
  exit 0
fi
if [ $# -gt 0 ]; then echo "usage: scripts/test.sh [--sanitize]" >&2; exit 2; fi
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
