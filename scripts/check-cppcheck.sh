#!/usr/bin/env bash
# cppcheck on the project's own sources: it finds a few things clang-tidy misses (useless
# calls, some portability issues). Any finding fails.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(cppcheck --enable=warning,performance,portability --std=c++20 --quiet --inline-suppr \
  --suppress=missingIncludeSystem --error-exitcode=1 -I include src apps bench python/src 2>&1) || { echo "$out"; exit 1; }
[ -z "$out" ] || { echo "$out"; exit 1; }
echo "check-cppcheck: no findings"
