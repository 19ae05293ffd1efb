#!/usr/bin/env bash
# Fuzzes the scenario and reference.csv loaders with libFuzzer (ASan + UBSan).
#   scripts/fuzz.sh [SECONDS]   (default 60)
# Builds the target fuzz_loaders of the sanitizer build (scripts/sanitize_build.sh; nothing
# to build after scripts/test.sh --sanitize), seeds the corpus from scenarios/*.yaml and a
# reference.csv made by `unthrottled plan` (when build/unthrottled exists), runs for SECONDS
# and fails on any crash, hang (> 10 s per input) or sanitizer report. Findings go to build-sanitize/fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
scripts/sanitize_build.sh fuzz_loaders
fuzz=build-sanitize/fuzz

corpus=$fuzz/corpus
mkdir -p "$corpus" "$fuzz/findings"
# Seeds: first byte 0 = scenario YAML, 1 = reference.csv, 2 = a spatial reference.csv (see
# fuzz/fuzz_loaders.cc).
for f in scenarios/*.yaml; do
  { printf '\0'; cat "$f"; } > "$corpus/scenario_$(basename "$f" .yaml)"
done
if [ -x build/unthrottled ] && build/unthrottled plan scenarios/paper_landing.yaml --out "$fuzz/plan" > /dev/null 2>&1; then
  { printf '\1'; head -c 60000 "$fuzz/plan/reference.csv"; } > "$corpus/reference_paper_landing"
else  # a small hand-made reference: hover at 1 m for one second
  { printf '\1'; echo "t,px,pz,vx,vz,theta,q,delta_bar,dT,A";
    echo "0,0,1,0,0,0,0,0,-0.8826,0.34296"; echo "1,0,1,0,0,0,0,0,-0.8826,0.34296"; } > "$corpus/reference_hover"
fi
if [ -x build/unthrottled ] && build/unthrottled plan scenarios/spatial_solid_landing.yaml --out "$fuzz/spatial_plan" > /dev/null 2>&1; then
  { printf '\2'; head -c 60000 "$fuzz/spatial_plan/reference.csv"; } > "$corpus/reference_spatial_solid_landing"
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$fuzz/fuzz_loaders" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$fuzz/findings/" -print_final_stats=1 "$corpus" 2>&1 | tail -25
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ]; then echo "fuzz: libFuzzer exited with $status (see $fuzz/findings/)" >&2; exit 1; fi
echo "fuzz: no findings in ${seconds} s"
