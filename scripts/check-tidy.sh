#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) on the project's own sources, using the compile database of
# a configured build (default build/release). Any finding fails. Checking every file, not
# only the changed ones, is a superset of "changed code" and takes about 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
[ -f "$build/compile_commands.json" ] || { echo "check-tidy: no $build/compile_commands.json; configure first" >&2; exit 2; }
jobs=$(nproc)
if ! run-clang-tidy -p "$build" -j "$jobs" -quiet "$(pwd)/(src|apps|tests|bench)/.*\.cpp" > "$build/clang-tidy.log" 2>&1; then
  grep -E 'error:|warning:' "$build/clang-tidy.log" | sort -u || true
  echo "check-tidy: findings above (full log: $build/clang-tidy.log)" >&2
  exit 1
fi
if grep -qE ' (error|warning): ' "$build/clang-tidy.log"; then
  grep -E ' (error|warning): ' "$build/clang-tidy.log" | sort -u
  echo "check-tidy: findings above" >&2
  exit 1
fi
echo "check-tidy: no findings"
