#!/usr/bin/env bash
# Configures and builds unthrottled (Release) into build/; the program is build/unthrottled.
# Arguments name CMake targets to build (default: everything, tests and benchmarks too).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log >&2; exit 1; }
cmake --build build -j"$(nproc)" "${targets[@]}" >> build.log 2>&1 || { tail -60 build.log >&2; exit 1; }
echo "built build/unthrottled (log: build.log)"
