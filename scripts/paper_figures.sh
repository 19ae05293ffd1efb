#!/usr/bin/env bash
# Redraws the figures of the paper's results from the program's own outputs, one PNG per
# figure named after it, into one folder (default out/paper_figures):
#   fig2_approximations.png   cos(A sin tau), sin(A sin tau) and eqs. (23), (24) at A = delta_max
#   fig3_mean_thrust.png      least mean thrust T a(A): eq. (25) and the full integral (22)
#   fig4_relative_error.png   relative error of (25) against (22)
#   fig6_states.png           the landing (Sec. 3.2): states, full / averaged / actuator models
#   fig7_inputs.png           the landing: delta, dT and delta_sf with their parts
#   fig8_perturbed_orbits.png vx, vz of the hover orbit and its perturbed orbits (eps = 0.1)
#   fig9_multipliers.png      Floquet multipliers at 3 Hz (the paper's monodromy)
#   fig10_max_multiplier.png  max |mu| against nu
#   fig11_multipliers.png     every |mu| against nu
# The numbers behind them are kept in OUT/data/. Usage:
#   scripts/paper_figures.sh [OUT]
# UNTHROTTLED=path/to/unthrottled uses that program; otherwise scripts/build.sh builds it.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper_figures}
bin=${UNTHROTTLED:-}
if [ -z "$bin" ]; then
  scripts/build.sh unthrottled
  bin=build/unthrottled
fi
python=/usr/bin/python3  # Debian's, with matplotlib and numpy
scenario=scenarios/paper_landing.yaml
data="$out/data"
rm -rf "$data"
mkdir -p "$data"

# Fig. 2-4: the thrust factor of the oscillation (Sec. 2.3.1).
"$bin" thrust-factor "$scenario" --out "$data/thrust_factor.csv"
"$bin" thrust-factor "$scenario" --waveform --out "$data/waveform.csv"
"$python" scripts/plot_thrust_factor.py --table "$data/thrust_factor.csv" \
  --waveform "$data/waveform.csv" --out-dir "$out"

# Fig. 6, 7: the paper's landing with its three models (Sec. 3.2).
for model in full averaged actuator; do
  "$bin" simulate "$scenario" --model "$model" --out "$data/landing/$model"
done
"$python" scripts/plot_simulation.py "$data/landing/full" "$data/landing/averaged" \
  "$data/landing/actuator" --out "$data/landing"
mv "$data/landing/states.png" "$out/fig6_states.png"
mv "$data/landing/inputs.png" "$out/fig7_inputs.png"

# Fig. 8-11: the hover periodic orbit at 3 Hz, its perturbed orbits and multipliers by the
# paper's monodromy (Sec. 3.3), and the sweep over nu.
"$bin" floquet "$scenario" --method paper --json --perturbed "$data/perturbed_orbits.csv" \
  --periods 20 > "$data/floquet_3hz.json"
"$bin" floquet "$scenario" --method paper --sweep 0.3:5:0.01 --out "$data/floquet_sweep.csv" \
  > "$data/floquet_sweep.txt"
"$python" scripts/plot_floquet.py --floquet "$data/floquet_3hz.json" \
  --perturbed "$data/perturbed_orbits.csv" --sweep "$data/floquet_sweep.csv" --out-dir "$out"

missing=0
for fig in fig2_approximations fig3_mean_thrust fig4_relative_error fig6_states fig7_inputs \
           fig8_perturbed_orbits fig9_multipliers fig10_max_multiplier fig11_multipliers; do
  if [ ! -s "$out/$fig.png" ]; then echo "paper_figures.sh: $out/$fig.png was not drawn" >&2; missing=1; fi
done
[ "$missing" = 0 ] || exit 1
echo "paper figures 2-4, 6-11 in $out/ (numbers in $data/)"
