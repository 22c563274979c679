#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) on every source file of the project (src, apps, tests, bench,
# fuzz). Any finding fails.
#
# Most of clang-tidy's time goes into walking the AST of what a file includes (Eigen, the
# standard library, GoogleTest), again for every file. So it runs on unity sources: a build
# tree configured (never built) with CMAKE_UNITY_BUILD and one batch per target, where each
# target's .cpp files are #included into one translation unit. Diagnostics still name the
# original files and lines. That is 4-5x faster than file by file on 2 cores, and it makes the
# sources unity-safe (no two files of a target may define the same internal name), which the
# sanitizer presets' unity builds rely on. What unity hides, an `#include "x.cpp"` of our own
# (bugprone-suspicious-include, which every unity file would trip), is checked with grep here.
#
#   scripts/check-tidy.sh [BUILD_DIR]    (default build/tidy; configured if it is not)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/tidy}
start=$(date +%s)

if own=$(grep -rnE '^\s*#\s*include\s*[<"][^">]*\.(c|cc|cpp|cxx)[">]' src apps tests bench fuzz); then
  echo "$own"
  echo "check-tidy: a source file includes a .cpp file (bugprone-suspicious-include)" >&2
  exit 1
fi

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=0 -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DFREEFLOAT_BUILD_FUZZ=ON >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }

# clang-tidy 22 leaves the declarations of system headers alone (Eigen, the standard library,
# GoogleTest: most of each unit), which 14 walked with every check: 4 minutes against 10.
tidy=clang-tidy-22
run_tidy=run-clang-tidy-22
command -v "$tidy" >/dev/null || { echo "check-tidy: $tidy not found (scripts/setup.sh installs it)" >&2; exit 1; }
jobs=$(nproc)
log="$build/clang-tidy.log"
# Unity sources live in the build tree (.../Unity/unity_N_cxx.cxx); files a target keeps out
# of its unity source (SKIP_UNITY_BUILD_INCLUSION) are checked as they are.
status=0
# -w: compiler warnings are the release build's to report (clang 14, -Werror); 22 knows newer ones.
"$run_tidy" -clang-tidy-binary "$(command -v "$tidy")" -p "$build" -j "$jobs" -quiet \
  -checks='-bugprone-suspicious-include' -extra-arg=-w \
  "($(pwd)/$build/.*/Unity/unity_[0-9]+_cxx\.cxx|$(pwd)/(src|apps|tests|bench|fuzz)/.*\.cpp)$" >"$log" 2>&1 || status=$?
sed -i 's/\x1b\[[0-9;]*m//g' "$log"  # run-clang-tidy always asks for colour
if [ "$status" -ne 0 ] || grep -qE ' (error|warning): ' "$log"; then
  grep -E ' (error|warning): ' "$log" | sort -u || tail -n 40 "$log"
  echo "check-tidy: findings above (full log: $log)" >&2
  exit 1
fi
files=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))))" "$build/compile_commands.json")
echo "check-tidy: no findings ($files translation units, $(($(date +%s) - start)) s)"
