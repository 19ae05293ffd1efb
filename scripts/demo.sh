#!/usr/bin/env bash
# The main job on the default scenario: builds, flies the paper landing with the full,
# averaged and actuator models, and draws the plots into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh unthrottled
scenario=${1:-scenarios/paper_landing.yaml}
build/unthrottled lqr "$scenario"
echo
build/unthrottled simulate "$scenario" --model full --out out/paper_landing/full
build/unthrottled simulate "$scenario" --model averaged --out out/paper_landing/averaged
build/unthrottled simulate "$scenario" --model actuator --out out/paper_landing/actuator
/usr/bin/python3 scripts/plot_simulation.py out/paper_landing/full out/paper_landing/averaged \
  out/paper_landing/actuator --out out/paper_landing
echo "plots: out/paper_landing/states.png out/paper_landing/inputs.png"
