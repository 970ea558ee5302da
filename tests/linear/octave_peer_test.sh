#!/usr/bin/env bash
# linear.mat checked by a real peer: GNU Octave with its control package loads the MAT-file
# that `sailcone linearize` writes, builds ss(A, B, C, D) and each SISO loop from A_open, B
# and K itself, and compares eig, damp and margin with the numbers of linear.json to 1e-8
# relative (tests/linear/octave_peer_check.m). Skipped (exit 77, with the reason) only where
# Octave or its control package is not installed.
# usage: octave_peer_test.sh SAILCONE_CLI SOURCE_DIR WORK_DIR
set -euo pipefail
cli=$1
src=$2
work=$3
if ! command -v octave-cli >/dev/null 2>&1; then
  echo "skipped: GNU Octave is not installed (bash scripts/install-deps.sh --test-peers installs it)"
  exit 77
fi
if ! octave-cli --no-gui --norc -q --eval "pkg load control" >/dev/null 2>&1; then
  echo "skipped: Octave's control package is not installed (Debian octave-control)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
# Fig. 7 (damping + potential, two loops), and Fig. 10's controls with the sun on the normal
# and no tilt (spin control: three loops, the torque rotated 6 deg).
python3 - "$src" "$work" <<'PY'
import json, sys
src, work = sys.argv[1], sys.argv[2]
j = json.load(open(f"{src}/analysis/fig10-torque-misalignment.json"))
j["simulation"]["imperfections"] = {"misalign_rotation_deg": 6.0, "spin_setpoint_error": 0.0}
json.dump(j, open(f"{work}/spin-controlled.json", "w"))
PY
for c in "$src/analysis/fig7-potential-control.json" "$work/spin-controlled.json"; do
  name=$(basename "$c" .json)
  "$cli" linearize "$c" --out "$work/$name" --force >/dev/null
  (cd "$work/$name" && octave-cli --no-gui --norc -q --eval "addpath('$src/tests/linear'); octave_peer_check('linear.mat', 'linear.json')")
done
echo "octave peer: eig, damp and margin agree to 1e-8 relative"
