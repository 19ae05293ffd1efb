#!/usr/bin/env bash
# Instructions per Python binding call, counted by callgrind (stable on a shared machine,
# unlike wall time): u.lqr(s) on the paper landing, run 1 and 1 + N times in one process
# each; (Ir(1 + N) - Ir(1)) / N is the whole call from Python. A third run counts only the
# C++ work inside it (scenario_lqr and lqr_json, inclusive); the difference is what the
# binding adds (argument conversion, GIL release, dict building, the Record object).
#
#   bench/bench_bindings_callgrind.sh [build] [N]
set -euo pipefail
build=${1:-build}
n=${2:-100}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/calls.py" <<'PY'
import sys
import unthrottled as u
s = u.load_scenario(sys.argv[1])
u.lqr(s)
for _ in range(int(sys.argv[2])):
    u.lqr(s)
PY
total() {  # total instructions (Ir) of a callgrind output file
  awk '/^(summary|totals):/ {print $2; exit}' "$1"
}
run() {  # run OUT EXTRA_CALLS [callgrind options]
  local out=$1 calls=$2
  shift 2
  PYTHONPATH="$build/python" valgrind --tool=callgrind --callgrind-out-file="$out" "$@" \
    /usr/bin/python3 "$work/calls.py" "$root/scenarios/paper_landing.yaml" "$calls" > /dev/null 2>&1
}
run "$work/one" 0
run "$work/many" "$n"
run "$work/inner" "$n" --collect-atstart=no '--toggle-collect=*scenario_lqr*' '--toggle-collect=*lqr_json*'
one=$(total "$work/one"); many=$(total "$work/many"); inner=$(total "$work/inner")
per_call=$(( (many - one) / n ))
cpp=$(( inner / (n + 1) ))
echo "u.lqr(s): $per_call instructions per call from Python; C++ inside it $cpp; binding adds $((per_call - cpp))"
