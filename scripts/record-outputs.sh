#!/usr/bin/env bash
# Runs every analysis/ config (and the default runs) through the command that reads it and
# stores what comes out under OUT_DIR: JSON, CSV, text on stdout, and the plots.
#   bash scripts/record-outputs.sh SAILCONE_BINARY OUT_DIR
# Used by scripts/compare-outputs.sh, which records two builds and compares them byte for byte.
# The lines of a run that are not reproducible (the trade study's and the season's wall-clock
# times) are dropped.
set -euo pipefail
# The design report states the date it was made: fixed here, so that two records compare.
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-1700000000}
bin=$(realpath "$1")
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
a="$root/analysis"
rm -rf "$out"
mkdir -p "$out"
cd "$out"

run() {  # run NAME ARGS...: stdout to NAME.txt, exit status to NAME.status
  local name=$1; shift
  set +e
  "$bin" "$@" > "$name.txt" 2> "$name.stderr"
  echo $? > "$name.status"
  set -e
}

# The default runs (the embedded paper example).
run params params
run params_json params --json
run equilibria equilibria --spin -1.036
run equilibria_json equilibria --spin -1.036 --json
run equilibria_verify_json equilibria --spin -1.036 --json --verify
run equilibria_zero equilibria --spin 0 --verify
run bifurcation bifurcation --out bifurcation --force
run bifurcation_verify bifurcation --out bifurcation_verify --points 201 --verify --y beta --force
run verify_grid verify --points 201 --json
run verify_text verify --points 101
run verify_random verify --random 20 --seed 7 --json
run min_gain min-gain --target III.A.2+ --beta 0.524 --json --out min_gain --points 201 --force
run min_gain_text min-gain --target III.A.2+ --beta 0.524 --unique-min 1e-6 --unique-max 1e-3
run min_gain_spin min-gain --target I.A --spin 1.5 --json
cat > uncertainty.json <<'EOF'
{"tau_am": {"relative": 0.1}, "tau_sm": {"relative": 0.1}, "spin": {"min_ratio": -1.05, "max_ratio": -1.02}}
EOF
run robust_gain min-gain --target III.A.2+ --beta 0.524 --uncertainty uncertainty.json --pointing-tol 5 --json

# Every analysis/ config through what reads it.
for f in "$a"/*.json; do
  n=$(basename "$f" .json)
  if grep -q '"trade"' "$f"; then
    run "$n" trade "$f" --out "$n" --threads 2 --force
    sed -i '/^evaluated [0-9]* points in /d' "$n.txt"
  elif grep -q '"monte_carlo"' "$f"; then
    run "$n" simulate "$f" --monte-carlo --runs 16 --threads 2 --out "$n" --force
  elif grep -q '"simulation"' "$f"; then
    run "$n" simulate "$f" --out "$n" --force
    if grep -q '"epoch"' "$f"; then  # a placed orbit: its season, monthly
      run "${n}_season" season "$f" --step-days 30 --out "${n}_season" --force
      sed -i '/^season computed in /d' "${n}_season.txt"
    fi
  else
    run "${n}_params" params --config "$f" --json
    run "${n}_equilibria" equilibria --config "$f" --spin -0.5 --json --verify
    run "${n}_bifurcation" bifurcation --config "$f" --out "${n}_bifurcation" --points 401 --force
  fi
done
# Periodic responses, continuation and the minimum damping gain (the sun off the normal,
# misaligned controls); the tilt of Fig. 10 is refused (exit 2).
run periodic_fig8 periodic "$a/fig8-robust-sun-offset-spin-error.json" --json --out periodic_fig8 --force
run periodic_fig10 periodic "$a/fig10-torque-misalignment.json" --out periodic_fig10 --force
run continue_fig8 continue "$a/fig8-robust-sun-offset-spin-error.json" --parameter simulation.imperfections.sun_offset_deg \
    --from 40 --to 50 --json --out continue_fig8 --force
run all_branches_fig5 continue "$a/fig5-type-IA-acquisition.json" --parameter simulation.initial.spin_ratio --from -3 \
    --to 1.5 --all-branches --json --out all_branches_fig5 --force
run all_branches_fold continue "$a/fold-target-off-plane.json" --parameter sailcraft.cm_offset --from 0.3 --to 0.1 \
    --all-branches --out all_branches_fold --force
run hopf_curve_fig7 continue "$a/fig7-misaligned-minus-6deg.json" --parameter simulation.controls.damping_gain \
    --from 6e-3 --to 1e-3 --start III.A.2+ --parameter2 simulation.imperfections.misalign_rotation_deg --follow hopf \
    --from2 -8 --to2 -2 --json --out hopf_curve_fig7 --force
run fold_curve continue "$a/fold-target-off-plane.json" --parameter sailcraft.cm_offset --from 0.22 --to 0.18 \
    --parameter2 simulation.controls.target.phi --follow fold --from2 2.9 --to2 3.4 --json --out fold_curve --force
run nonsmooth_fold_curve continue "$a/fold-target-off-plane.json" --parameter simulation.imperfections.misalign_rotation_deg \
    --from 0 --to -40 --parameter2 sailcraft.cm_offset --follow nonsmooth_fold --from2 0.1 --to2 0.6 --json \
    --out nonsmooth_fold_curve --force
run periodic_fig10_rotation periodic "$a/fig10-rotation-only.json" --json --out periodic_fig10_rotation --force
run ns_curve_fig10 continue "$a/fig10-rotation-only.json" --parameter simulation.controls.damping_gain --from 1e-2 \
    --to 1e-3 --parameter2 simulation.imperfections.misalign_rotation_deg --follow neimark_sacker --from2 -9 --to2 -3 \
    --json --out ns_curve_fig10 --force
run cycle_fold_fig8 continue "$a/fig8-robust-sun-offset-spin-error.json" --parameter \
    simulation.imperfections.spin_setpoint_error --from 2.0 --to 2.4 --parameter2 simulation.imperfections.sun_offset_deg \
    --follow fold --from2 39.5 --to2 40.5 --json --out cycle_fold_fig8 --force
run periodic_pd periodic "$a/period-doubling-slow-spin.json" --json --out periodic_pd --force
run continue_pd continue "$a/period-doubling-slow-spin.json" --parameter simulation.controls.damping_gain --from 1e-3 \
    --to 2e-4 --switch-at-period-doubling --json --out continue_pd --force
run pd_curve continue "$a/period-doubling-slow-spin.json" --parameter simulation.controls.damping_gain --from 1e-3 \
    --to 2e-4 --parameter2 simulation.imperfections.sun_offset_deg --follow period_doubling --from2 35 --to2 42 \
    --json --out pd_curve --force
run bp_curve continue "$a/fig7-potential-control.json" --parameter sailcraft.cm_offset --from 0.3 --to 0.1 --start 5 \
    --parameter2 simulation.controls.potential_gain --follow branch_point --from2 2e-5 --to2 5e-4 --json --out bp_curve \
    --force
run min_damping_fig7 min-damping "$a/fig7-potential-control.json" --rotation-from -6 --rotation-to 6 --points 3 --json \
    --out min_damping_fig7 --force
run min_damping_fig7_single min-damping "$a/fig7-potential-control.json" --gain-to 1e-2 --out min_damping_fig7_single --force
# The invariant torus of Fig. 10's full misalignment followed in k_d, and its loss.
run torus_continue_fig10 continue "$a/fig10-torque-misalignment.json" --parameter simulation.controls.damping_gain \
    --from 5e-3 --to 5e-4 --points 10 --json --out torus_continue_fig10 --force
run torus_folds_fig8 continue "$a/fold-of-tori-fig8-tilt.json" --parameter simulation.imperfections.spin_setpoint_error \
    --from 2.13 --to 2.21 --points 3 --json --out torus_folds_fig8 --force
run torus_min_damping_fig10 min-damping "$a/fig10-torque-misalignment.json" --gain-from 1e-3 --gain-to 2e-3 --json \
    --out torus_min_damping_fig10 --force
# Anti-sun: the numerical engine's diagram and verification.
python3 - "$a/paper-example.json" > anti_sun.json <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); d["sun_direction"] = "anti_orbit_normal"; print(json.dumps(d))
EOF
run anti_sun_bifurcation bifurcation --config anti_sun.json --points 41 --out anti_sun_bifurcation --force
run anti_sun_equilibria equilibria --config anti_sun.json --spin 0.3 --json
run anti_sun_verify verify --config anti_sun.json --points 21 --json
# The equilibrium sphere, the templates and the design report.
run sphere equilibria --spin -1.036 --out sphere --force
for k in case coefficients simulation monte-carlo trade; do run "init_$k" init "$k"; done
run report_fig7 report "$a/fig7-potential-control.json" --out report_fig7 --force
run simulate_fig7_log simulate "$a/fig7-potential-control.json" --out simulate_fig7_log --path-view full --log-scale --force
# The outputs name the config files by path; make them relative so two checkouts compare.
grep -rlF "$root/" . | xargs -r sed -i "s#$root/#ROOT/#g"
