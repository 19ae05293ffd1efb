#!/usr/bin/env bash
# Configures and builds unthrottled (Release) into build/; the program is build/unthrottled.
# Arguments name CMake targets to build (default: everything, tests and benchmarks too).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
targets=()
# ccache, where installed, makes rebuilds of unchanged files (other work trees too) instant.
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
for t in "$@"; do targets+=(--target "$t"); done
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${launcher[@]+"${launcher[@]}"} > build.log 2>&1 || { cat build.log >&2; exit 1; }
cmake --build build -j"$(nproc)" "${targets[@]}" >> build.log 2>&1 || { tail -60 build.log >&2; exit 1; }
echo "built build/unthrottled (log: build.log)"
