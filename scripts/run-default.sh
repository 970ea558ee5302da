#!/usr/bin/env bash
# Installs what is missing, builds the Release command line (only it: the tests, benchmarks and
# Python module are scripts/test.sh's) and runs the main job on the embedded default (the
# paper's example): out/bifurcation.json, out/bifurcation.csv, out/bifurcation.png, out/bifurcation.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target sailcone_cli
./build/release/sailcone bifurcation --out out --force
