#!/usr/bin/env bash
# Installs the build tree BUILD into a temporary prefix, builds tests/consumer against the
# installed package (find_package(unthrottled), nothing else), and lands SCENARIO with it.
# Usage: install_and_build.sh BUILD SCENARIO [CMake arguments for the consumer...]
set -euo pipefail
build=$1 scenario=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/unthrottled_consumer.XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
# Internal headers stay out of the installed tree.
if find "$work/prefix/include" -path '*kkt*' -o -name '*_detail.h' -o -name comm.h | grep .; then
  echo "internal headers were installed" >&2
  exit 1
fi
# Ipopt is a private dependency: no installed header may include one of its headers.
if grep -rlE '#include [<"](Ip[A-Za-z]*\.hpp|HSLLoader\.h|coin)' "$work/prefix/include"; then
  echo "installed headers include Ipopt's" >&2
  exit 1
fi
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" "$@" > "$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/build/land" "$scenario"
