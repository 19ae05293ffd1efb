#!/usr/bin/env bash
# Configures and builds the sanitizer build in build-sanitize/: clang, AddressSanitizer +
# UndefinedBehaviorSanitizer, RelWithDebInfo at -O1 -g1 with assertions, no benchmarks, no
# Python module (an instrumented extension needs libasan preloaded into python3), and the
# loaders' libFuzzer target. One build for the sanitizer suite (scripts/test.sh --sanitize)
# and the fuzz run (scripts/fuzz.sh).
#   scripts/sanitize_build.sh [TARGET...]   (default: everything)
# JOBS=N limits the parallel jobs (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cxx="$(command -v clang++-14 || command -v clang++ || true)"
if [ -z "$cxx" ]; then echo "sanitize_build.sh: clang++ not found (Debian package clang)" >&2; exit 1; fi
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()  # as in build.sh: ccache, where installed, for rebuilds of unchanged files
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
mkdir -p build-sanitize
log=build-sanitize/build.log
# -O1 -g1: quicker to build than -O2 -g, line tables for the reports, assertions on.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DUNTHROTTLED_BUILD_BENCH=OFF \
  -DUNTHROTTLED_BUILD_PYTHON=OFF -DUNTHROTTLED_BUILD_FUZZ=ON ${launcher[@]+"${launcher[@]}"} \
  > "$log" 2>&1 || { cat "$log" >&2; exit 1; }
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build-sanitize -j"${JOBS:-$(nproc)}" "${targets[@]}" >> "$log" 2>&1 || { tail -60 "$log" >&2; exit 1; }
echo "built build-sanitize (log: $log)"
