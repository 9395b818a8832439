#!/usr/bin/env bash
# Formats every C++ file of the tree with .clang-format (clang-format 14, from
# scripts/install-deps.sh); with --check, changes nothing and fails when a
# file is not formatted (the style test runs that).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find . -path ./build\* -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print)
if [[ "${1:-}" == "--check" ]]; then
  exec clang-format --dry-run -Werror "${files[@]}"
fi
clang-format -i "${files[@]}"
