#!/usr/bin/env bash
# The test command: installs missing Debian packages (as root), builds, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
