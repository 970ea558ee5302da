#!/usr/bin/env bash
# Lint.ClangTidy: the checks of .clang-tidy on src/internal/ and src/config/, from a compile
# database configured file by file (no unity batches, no precompiled header) in a scratch
# directory. Any finding fails (WarningsAsErrors).
#   bash tests/lint/clang_tidy.sh SOURCE_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work" -DSAILCONE_UNITY=OFF -DSAILCONE_PCH=OFF -DSAILCONE_BUILD_TESTS=OFF \
  -DSAILCONE_BUILD_BENCHMARKS=OFF -DSAILCONE_PYTHON=OFF > "$work/configure.log"
cd "$src"
ls src/internal/*.cpp src/config/*.cpp | xargs -P "$(nproc)" -n 3 clang-tidy -p "$work" --quiet
