#!/usr/bin/env bash
# The main job on the default scenario: build, plan the paper landing, fly the plan with the
# full, averaged and actuator models, compare planned with flown, and draw the plots into
# out/. Also reproduces the paper's own regulation run (Fig. 6 and 7) and, with the default
# scenario, the solid-motor landing and its landing window, a guided landing and the
# spatial lander's landing from out of the plane and its planned divert out of the plane.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh unthrottled
scenario=${1:-scenarios/paper_landing.yaml}
name=$(sed -n 's/^name: *//p' "$scenario")
build/unthrottled fly "$scenario" --out "out/$name/fly"
/usr/bin/python3 scripts/plot_compare.py "out/$name/fly"
echo
for model in full averaged actuator; do
  build/unthrottled simulate "$scenario" --model "$model" --out "out/$name/regulate/$model"
done
/usr/bin/python3 scripts/plot_simulation.py "out/$name/regulate/full" "out/$name/regulate/averaged" \
  "out/$name/regulate/actuator" --out "out/$name/regulate"
echo
echo "plots: out/$name/fly/{path,states,inputs}.png  out/$name/regulate/{states,inputs}.png"
if [ $# -eq 0 ]; then
  echo
  build/unthrottled fly scenarios/solid_landing.yaml --out out/solid_landing/fly
  /usr/bin/python3 scripts/plot_compare.py out/solid_landing/fly
  build/unthrottled window scenarios/solid_landing.yaml --out out/solid_landing/window
  /usr/bin/python3 scripts/plot_window.py out/solid_landing/window
  echo
  build/unthrottled fly scenarios/paper_landing_guided.yaml --dispersed-run 7 --seed 42 \
    --out out/paper_landing_guided/fly
  /usr/bin/python3 scripts/plot_guided.py out/paper_landing_guided/fly
  echo
  build/unthrottled simulate scenarios/spatial_landing.yaml --out out/spatial_landing
  /usr/bin/python3 scripts/plot_spatial.py out/spatial_landing/full out/spatial_landing/averaged \
    out/spatial_landing/actuator --out out/spatial_landing
  echo
  build/unthrottled fly scenarios/spatial_divert.yaml --out out/spatial_divert/fly
  /usr/bin/python3 scripts/plot_spatial.py out/spatial_divert/fly/full out/spatial_divert/fly/averaged \
    out/spatial_divert/fly/actuator --plan out/spatial_divert/fly/plan/reference.csv --out out/spatial_divert/fly
fi
