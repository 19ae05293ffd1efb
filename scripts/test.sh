#!/usr/bin/env bash
# The test command: installs missing Debian packages (as root), builds, runs every test.
#   scripts/test.sh             Release build in build/, the whole ctest suite
#   scripts/test.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in
#                               build-sanitize/ (RelWithDebInfo at -O1 -g1 with assertions, no benchmarks), the whole suite;
#                               any sanitizer report fails its test. Without the Python module:
#                               an instrumented extension needs libasan preloaded into python3,
#                               so the bindings' tests run in the Release suite only
# JOBS=N limits the parallel jobs of the sanitize build and its ctest (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  scripts/deps.sh
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  mkdir -p build-sanitize
  log=build-sanitize/build.log
  # -O1 -g1: quicker to build than -O2 -g, line tables for the reports, assertions on.
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DUNTHROTTLED_BUILD_BENCH=OFF \
    -DUNTHROTTLED_BUILD_PYTHON=OFF \
    > "$log" 2>&1 || { cat "$log" >&2; exit 1; }
  cmake --build build-sanitize -j"${JOBS:-$(nproc)}" >> "$log" 2>&1 || { tail -60 "$log" >&2; exit 1; }
  echo "built build-sanitize (log: $log)"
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
