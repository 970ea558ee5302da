#!/usr/bin/env bash
# Whole commands, timed as a user runs them (issue 26): each one RUNS times (default 3), the
# median wall time printed. Google Benchmark times the library's parts (build/release/bench/
# sailcone_bench); this times the commands, output files and figures included.
#   bash bench/time-commands.sh [SAILCONE_BINARY] [RUNS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$root/build/release/sailcone}")
runs=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
a="$root/analysis"

# The 10^5-point study of BM_trade_command_1e5_points: 100 altitudes x 100 offsets x 10 areas.
python3 - "$a/paper-example.json" "$work/trade-1e5.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["environment"] = {"atmosphere": "harris_priester_orbit_average"}
d["trade"] = {"sweep": {"altitude": {"from": 500e3, "to": 1000e3, "count": 100},
                        "cm_offset": {"from": 0.01, "to": 0.2, "count": 100},
                        "sail_area": {"from": 20, "to": 80, "count": 10},
                        "spin_ratio": -1.0, "target_beta_deg": 30.0},
              "target": "III.A.2"}
json.dump(d, open(sys.argv[2], "w"))
PY

# Fig. 7 with the NRLMSISE-00 density along the orbit (the issue's 37 s case).
python3 - "$a/fig7-potential-control.json" "$work/fig7-nrlmsise00.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["environment"] = {"atmosphere": "nrlmsise00", "solar_activity": {"level": "mean"}, "solar_pressure": 4.56e-6}
json.dump(d, open(sys.argv[2], "w"))
PY

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

time_command() {
  local label=$1
  shift
  local times=()
  for ((i = 0; i < runs; ++i)); do
    rm -rf "$work/out"
    local t0 t1
    t0=$(date +%s.%N)
    "$bin" "$@" --out "$work/out" > /dev/null 2>&1 || { echo "$label: the command failed" >&2; return 1; }
    t1=$(date +%s.%N)
    times+=("$(echo "$t1 - $t0" | bc)")
  done
  printf '%-48s median %7.3f s over %d runs (%s)\n' "$label" "$(printf '%s\n' "${times[@]}" | median)" "$runs" \
    "$(printf '%s ' "${times[@]}")"
}

time_command "bifurcation (the README's main job)" bifurcation
time_command "periodic, Fig. 8" periodic "$a/fig8-robust-sun-offset-spin-error.json"
time_command "periodic, Fig. 10 (quasi-periodic: long simulation)" periodic "$a/fig10-torque-misalignment.json"
time_command "periodic, Fig. 7 with nrlmsise00" periodic "$work/fig7-nrlmsise00.json"
time_command "season, Fig. 8 dawn-dusk, a year daily" season "$a/season-fig8-dawn-dusk.json" --step-days 1
time_command "trade, 10^5 points, 2 threads" trade "$work/trade-1e5.json" --threads 2
