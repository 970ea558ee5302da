#!/usr/bin/env bash
# Installs what is missing, builds Release and runs the main job on the embedded default
# (the paper's example): out/bifurcation.json, out/bifurcation.csv, out/bifurcation.png, out/bifurcation.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
./build/release/sailcone bifurcation --out out --force
