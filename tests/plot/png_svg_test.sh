#!/usr/bin/env bash
# Every kind of figure the tool draws looks the same in PNG and in SVG: one run of each command
# that plots (on the shipped analysis/ configs, sized down), then tests/plot/png_svg_compare.py
# renders each SVG in headless Chromium and compares it with its PNG.
#   bash tests/plot/png_svg_test.sh SAILCONE_BINARY SOURCE_DIR WORK_DIR [PYTHON]
# Exit 77 (CTest: skipped) when Chromium or Pillow is missing.
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
work=$3
python=${4:-python3}
a="$src/analysis"
rm -rf "$work"
mkdir -p "$work/figures"
cd "$work/figures"
run() { "$bin" "$@" > /dev/null 2>&1 || { echo "FAIL: sailcone $*"; exit 1; }; }
run bifurcation --out bifurcation_cos_beta
run bifurcation --out bifurcation_beta --y beta --points 401
run bifurcation --config "$a/acs3.json" --out bifurcation_acs3 --points 401
run equilibria --spin -1.036 --out sphere
run min-gain --target III.A.2+ --beta 0.524 --out min_gain --points 201
run simulate "$a/fig7-potential-control.json" --out simulate_fig7
run simulate "$a/monte-carlo-fig8.json" --monte-carlo --runs 8 --threads 2 --out monte_carlo
run periodic "$a/fig8-robust-sun-offset-spin-error.json" --out periodic_fig8
run continue "$a/fig8-robust-sun-offset-spin-error.json" --parameter simulation.imperfections.sun_offset_deg \
    --from 40 --to 50 --out continue_fig8
run continue "$a/fig5-type-IA-acquisition.json" --parameter simulation.initial.spin_ratio --from -3 --to 1.5 \
    --all-branches --out all_branches
run continue "$a/fig7-misaligned-minus-6deg.json" --parameter simulation.controls.damping_gain --from 6e-3 --to 1e-3 \
    --start III.A.2+ --parameter2 simulation.imperfections.misalign_rotation_deg --follow hopf --from2 -8 --to2 -2 \
    --out hopf_curve
run min-damping "$a/fig7-potential-control.json" --rotation-from -6 --rotation-to 6 --points 3 --out min_damping
run season "$a/season-fig8-dawn-dusk.json" --step-days 30 --out season
run trade "$a/trade-paper-design.json" --threads 2 --out trade
run trade "$a/trade-season-sun-synchronous.json" --threads 2 --out trade_season
for m in season_stable_map season_raise_rate_map; do  # a season study maps its worst dates
  [ -s "trade_season/$m.png" ] && [ -s "trade_season/$m.svg" ] || { echo "FAIL: no trade_season/$m"; exit 1; }
done
run linearize "$a/fig7-potential-control.json" --out linearize
run root-locus "$a/fig7-potential-control.json" --gain damping_gain --from 1e-4 --to 1e-1 --points 60 --out root_locus
"$python" "$src/tests/plot/png_svg_compare.py" "$work/compare" "$work/figures"
