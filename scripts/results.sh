#!/usr/bin/env bash
# Regenerates the figures of docs/results.md that take minutes, not hours, and prints them
# as Markdown: the paper's gains and Floquet multiplier, the plans of the shipped scenarios,
# the flights of the paper landing, the solid motor's landing window and the Monte Carlo
# campaigns of the dispersed and guided scenarios: 5-8 minutes on the shared 2-core machine.
# Usage: scripts/results.sh [OUT]   (outputs in OUT, default out/results; the program is
# built first). Counts and statuses are deterministic; no solve time is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/results}
scripts/build.sh unthrottled > /dev/null
ut=build/unthrottled
mkdir -p "$out"
py=/usr/bin/python3

echo "## The paper reproduced"
echo
$ut lqr scenarios/paper_landing.yaml --json > "$out/lqr.json"
$ut controllability scenarios/paper_landing.yaml --json > "$out/controllability.json"
$ut floquet scenarios/paper_landing.yaml --json > "$out/floquet.json"
$ut simulate scenarios/paper_landing.yaml --model full --out "$out/regulate_full" > /dev/null
$py - "$out" <<'EOF'
import json, sys
d = sys.argv[1]
lqr = json.load(open(f"{d}/lqr.json"))
ctl = json.load(open(f"{d}/controllability.json"))
flq = json.load(open(f"{d}/floquet.json"))
sim = json.load(open(f"{d}/regulate_full/summary.json"))
fmt = lambda v: ", ".join(f"{x:.4f}" if abs(x) > 1e-12 else "0" for x in v)
td = sim["touchdown"]
print("| quantity | value |")
print("|---|---|")
print(f"| K_delta | {fmt(lqr['K_delta'])} |")
print(f"| K_dT | {fmt(lqr['K_dT'])} |")
print(f"| Kalman rank, Lie rank at hover | {ctl['kalman_rank']}, {ctl['lie_rank']} |")
print(f"| max abs(mu) at {flq['nu_hz']:g} Hz | {flq['max_abs_multiplier']:.4f} ({'stable' if flq['stable'] else 'unstable'}) |")
print(f"| hover offset of the full model at {flq['nu_hz']:g} Hz | {flq['hover_pz_offset_m']:.3f} m |")
print(f"| regulation, full model: touchdown | t = {td['t']:.3f} s, px = {td['px']:.3f} m, vz = {td['vz']:.3f} m/s, {sim['steps']} steps |")
EOF
echo

echo "## Plans of the shipped scenarios"
echo
echo "| scenario | status | solver | iterations | objective | tf [s] | max defect |"
echo "|---|---|---|---|---|---|---|"
for s in scenarios/*.yaml; do
  grep -q '^planner:' "$s" || continue
  name=$(basename "$s" .yaml)
  rc=0
  $ut plan "$s" --json --out "$out/plan/$name" > "$out/plan_$name.json" 2> /dev/null || rc=$?
  $py - "$out/plan_$name.json" "$name" "$rc" <<'EOF'
import json, sys
path, name, rc = sys.argv[1:]
try:
    p = json.load(open(path))
except ValueError:
    print(f"| {name} | exit {rc} | | | | | |")
    sys.exit()
print(f"| {name} | {p['status']} | {p['nlp_solver']} | {p['iterations']} | {p['objective']:.6g} | "
      f"{p['tf']:.3f} | {p['max_defect']:.1e} |")
EOF
done
echo

echo "## Flights of the paper landing's plan"
echo
$ut fly scenarios/paper_landing.yaml --json --out "$out/fly" > "$out/fly.json"
$py - "$out/fly.json" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))["compare"]
print("| model | touchdown time error [s] | position error [m] | vz [m/s] | max deviation [m] |")
print("|---|---|---|---|---|")
for model, r in c.items():
    print(f"| {model} | {r['touchdown_time_error_s']:+.4f} | {r['touchdown_position_error_m']:.4f} | "
          f"{r['touchdown_vz_mps']:.4f} | {r['max_position_deviation_m']:.4f} |")
EOF
echo

for name in solid_landing spatial_solid_landing; do
echo "## Landing window of $name.yaml"
echo
$ut window "scenarios/$name.yaml" --threads 0 --json --out "$out/window_$name" > "$out/window_$name.json"
$py - "$out/window_$name.json" <<'EOF'
import json, sys
w = json.load(open(sys.argv[1]))
print("| law | plan ignition [s] | landed cells | area [s] |")
print("|---|---|---|---|")
for law, r in w["laws"].items():
    print(f"| {law} | {r['plan_ignition_time_s']:.4f} | {r['landed_cells']} of {r['cells']} | {r['area_s']:.5f} |")
ratio = w["area_ratio"]
print(f"\narea ratio oscillatory / plain = " + (f"{ratio:.2f}" if ratio is not None else "none (plain lands nowhere)"))
EOF
echo
done

echo "## Monte Carlo campaigns (seed 42)"
echo
echo "| scenario | runs | law | success | landed | position error p50 / p95 [m] | speed p95 [m/s] | re-plans (failed), oracle plans |"
echo "|---|---|---|---|---|---|---|---|"
campaign() {  # scenario runs label [flags]
  local s=$1 runs=$2 label=$3
  shift 3
  local name
  name=$(basename "$s" .yaml)
  $ut montecarlo "$s" --runs "$runs" --seed 42 --threads 0 --json "$@" \
    --out "$out/mc/$name-$label" > "$out/mc_$name-$label.json"
  $py - "$out/mc_$name-$label.json" "$name" "$label" <<'EOF'
import json, sys
path, name, label = sys.argv[1:]
m = json.load(open(path))
g = m.get("guidance")
replans = f"{g['replans']} ({g['replan_failures']})" if g and "replans" in g else ""
if "oracle_plans_failed" in m:
    replans = f"{m['oracle_plans_failed']} truth plans failed"
e, v = m["touchdown_position_error_m"], m["touchdown_speed_m_s"]
print(f"| {name} | {m['runs']} | {label} | {100 * m['success_rate']:.2f} % | {m['successes']} | "
      f"{e['p50']:.3f} / {e['p95']:.3f} | {v['p95']:.3f} | {replans} |")
EOF
}
campaign scenarios/paper_landing_dispersed.yaml 1000 regulation
campaign scenarios/paper_landing_guided.yaml 1000 open-loop --no-guidance
campaign scenarios/paper_landing_guided.yaml 1000 guided
campaign scenarios/paper_landing_guided.yaml 1000 oracle --oracle
campaign scenarios/paper_landing_min_time_guided.yaml 200 open-loop --no-guidance
campaign scenarios/paper_landing_min_time_guided.yaml 200 guided
campaign scenarios/paper_landing_min_time_guided.yaml 200 oracle --oracle
campaign scenarios/solid_landing_guided.yaml 400 open-loop --no-guidance
campaign scenarios/solid_landing_guided.yaml 400 guided
