#!/usr/bin/env bash
# Lint.ClangFormat: every tracked C++ file is formatted as .clang-format says (the generated
# NRLMSISE-00 coefficient table excepted).
#   bash tests/lint/clang_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  files=$(git ls-files '*.cpp' '*.hpp')
else
  files=$(find app bench fuzz include python src tests -name '*.cpp' -o -name '*.hpp')
fi
echo "$files" | grep -v 'src/atmosphere/nrlmsise00_coefficients.cpp$' | xargs clang-format --dry-run --Werror
