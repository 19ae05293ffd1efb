#!/usr/bin/env bash
# The exported law (`unthrottled export`) on a flight computer: cross-compiled for a
# Cortex-M4F (-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os) where Debian's
# gcc-arm-none-eabi is installed, with its code and data size (arm-none-eabi-size) as an
# object and linked with newlib's libm behind a minimal main; and the instructions of one
# ut_law_step on this machine's build of the same C (-O2) by valgrind --tool=callgrind,
# averaged over calls spread across the flight.
# Usage: bench/export_cortex_m4.sh [SCENARIO...]   (default: the paper and solid landings,
# each tracking its own plan; needs build/unthrottled)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/unthrottled
[ -x "$bin" ] || { echo "build $bin first (scripts/build.sh unthrottled)" >&2; exit 1; }
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(scenarios/paper_landing.yaml scenarios/solid_landing.yaml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags="-std=c99 -Wall -Wextra -Werror -pedantic"
m4="-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os"
calls=2000

# A main that calls the law `calls` times over [0, t_end] s from a state that moves, so the
# reference and gain lookups visit the whole table; no printf (its size is not the law's).
bench_main() {
  cat <<C
#include "unthrottled_law.h"
volatile ut_real sink;
int main(void) {
  ut_law_state state;
  int n, i;
  ut_law_init(&state);
  for (n = 0; n < $calls; ++n) {
    const ut_real t = (ut_real)n * (ut_real)$1 / (ut_real)$calls;
    ut_real y[UT_STATE_DIM];
    ut_command c;
    for (i = 0; i < UT_STATE_DIM; ++i) y[i] = (ut_real)0.01 * (ut_real)(i + 1) * t;
    ut_law_step(&state, t, y, &c);
    sink = c.delta;
  }
  return 0;
}
C
}

printf "%-16s %-6s %10s %8s %8s %12s %12s %14s\n" scenario real "text [B]" "data" "bss" "linked text" "linked data" "Ir per call"
for scenario in "${scenarios[@]}"; do
  name=$(basename "$scenario" .yaml)
  "$bin" plan "$scenario" --out "$work/$name/plan" > /dev/null
  t_end=$(awk -F, 'NR > 1 { t = $1 } END { print t }' "$work/$name/plan/reference.csv")
  for real in double float; do
    dir="$work/$name/$real"
    extra=(); [ "$real" = float ] && extra=(--float)
    "$bin" export "$scenario" --out "$dir" --reference "$work/$name/plan/reference.csv" "${extra[@]}" > /dev/null
    bench_main "$t_end" > "$dir/bench_main.c"
    text=-; data=-; bss=-; ltext=-; ldata=-
    if command -v arm-none-eabi-gcc > /dev/null; then
      arm-none-eabi-gcc $flags $m4 -c "$dir/unthrottled_law.c" -o "$dir/law.o"
      read -r text data bss _ < <(arm-none-eabi-size "$dir/law.o" | tail -1)
      arm-none-eabi-gcc $flags $m4 --specs=nano.specs --specs=nosys.specs -I"$dir" \
        "$dir/bench_main.c" "$dir/unthrottled_law.c" -lm -o "$dir/law.elf"
      read -r ltext ldata _ < <(arm-none-eabi-size "$dir/law.elf" | tail -1)
    fi
    cc $flags -O2 -g -I"$dir" "$dir/bench_main.c" "$dir/unthrottled_law.c" -lm -o "$dir/host"
    ir=-
    if command -v valgrind > /dev/null; then
      valgrind --tool=callgrind --callgrind-out-file="$dir/cg.out" "$dir/host" > /dev/null 2>&1
      total=$(callgrind_annotate --inclusive=yes "$dir/cg.out" 2>/dev/null |
              awk '/ut_law_step/ && !found { gsub(",", "", $1); print $1; found = 1 }')
      [ -n "$total" ] && ir=$((total / calls))
    fi
    printf "%-16s %-6s %10s %8s %8s %12s %12s %14s\n" "$name" "$real" "$text" "$data" "$bss" "$ltext" "$ldata" "$ir"
  done
done
