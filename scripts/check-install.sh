#!/usr/bin/env bash
# Checks the installed package (docs/install.md) of a built BUILD_DIR (default build/release):
# installs it to a temporary prefix; builds tests/install/consumer against it (a copy, outside
# the source tree, without -march=native) and runs it; runs the installed freefloat from outside
# the source tree on its shipped data, then without it; fails if the installed binary or the
# package's CMake files name the source tree. About 20 s on 2 cores, most of it the consumer's
# compile. The temporary prefix is removed at exit.
set -euo pipefail
start=$(date +%s.%N)
cd "$(dirname "$0")/.."
src=$(pwd -P)
build=${1:-build/release}
[ -f "$build/CMakeCache.txt" ] || {
  echo "check-install: $build is not a configured build; usage: scripts/check-install.sh [BUILD_DIR]" >&2
  exit 2
}
build=$(cd "$build" && pwd -P)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case "$tmp/" in "$src"/*)
  echo "check-install: the temporary folder $tmp is inside the source tree; set TMPDIR" >&2
  exit 2 ;;
esac
prefix=$tmp/prefix
ok() { printf 'check-install: ok  %s\n' "$*"; }
fail() { printf 'check-install: FAILED: %s\n' "$*" >&2; exit 1; }
# Runs "$@" with its output to $tmp/log, shown when it fails.
quiet() { "$@" > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; fail "$*"; }; }

echo "check-install: $build -> a temporary prefix ($prefix)"
quiet cmake --install "$build" --prefix "$prefix"
config=$(find "$prefix" -name freefloatConfig.cmake -path '*/cmake/freefloat/*')
[ -n "$config" ] || fail "no PREFIX/.../cmake/freefloat/freefloatConfig.cmake installed"
config_dir=$(dirname "$config")
for f in bin/freefloat include/freefloat/io/urdf_loader.hpp include/freefloat/multibody/aba.hpp \
  share/freefloat/models/space_robot_spatial.urdf share/freefloat/scenarios/planar_space_robot.yaml \
  share/freefloat/experiments/spatial_campaign.yaml "${config_dir#"$prefix"/}/freefloatConfigVersion.cmake" \
  "${config_dir#"$prefix"/}/freefloatTargets.cmake"; do
  [ -e "$prefix/$f" ] || fail "not installed: PREFIX/$f"
done
libraries=$(find "$prefix" -name 'libfreefloat_*' | wc -l)
headers=$(find "$prefix/include/freefloat" -name '*.hpp' | wc -l)
ok "installed: $libraries libraries, $headers headers, bin/freefloat, share/freefloat/{models,scenarios,experiments}, ${config_dir#"$prefix"/}/freefloat{Config,ConfigVersion,Targets}.cmake"

# No source-tree path in what is installed: the binary finds its data from where it is.
if strings -a "$prefix/bin/freefloat" | grep -F "$src" > "$tmp/leaks"; then
  head -5 "$tmp/leaks" >&2
  fail "strings PREFIX/bin/freefloat names the source tree $src"
fi
ok "strings PREFIX/bin/freefloat: no $src"
if grep -rlF -e "$src" -e "$build" "$config_dir" > "$tmp/leaks"; then
  cat "$tmp/leaks" >&2
  fail "the package's CMake files name the source or build tree"
fi
grep -q -- '-march' "$config_dir"/freefloatTargets*.cmake && fail "the exported targets carry -march"
grep -q 'EIGEN_MAX_ALIGN_BYTES=64;EIGEN_MAX_STATIC_ALIGN_BYTES=64' "$config_dir/freefloatTargets.cmake" ||
  fail "freefloat::multibody does not export EIGEN_MAX_ALIGN_BYTES=64;EIGEN_MAX_STATIC_ALIGN_BYTES=64"
ok "the package's CMake files: no source or build path, no -march, EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64"

# A user's project, copied out of the tree so that nothing of the tree can be found from it.
cp -r "$src/tests/install/consumer" "$tmp/consumer-src"
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
quiet env -u CXXFLAGS -u CPPFLAGS cmake -S "$tmp/consumer-src" -B "$tmp/consumer" "${generator[@]}" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
quiet cmake --build "$tmp/consumer"
commands=$tmp/consumer/compile_commands.json
grep -q -- '-march' "$commands" && fail "the consumer was compiled with -march"
grep -qF "$src" "$commands" && fail "the consumer's compile names the source tree"
ok "consumer: find_package(freefloat) from CMAKE_PREFIX_PATH=PREFIX, built with $(basename "$cxx"), no -march, no build type (Eigen's asserts on)"
(cd "$tmp" && env -u FREEFLOAT_DATA_DIR "$tmp/consumer/consumer") > "$tmp/consumer.out" 2>&1 ||
  { cat "$tmp/consumer.out" >&2; fail "the consumer"; }
sed 's/^/    /' "$tmp/consumer.out"
ok "consumer: ABA against RNEA on the installed space_robot_spatial.urdf (free flyer) to 1e-9, a scenario run"

# The installed binary, from a folder outside the source tree, with no FREEFLOAT_DATA_DIR.
freefloat=$prefix/bin/freefloat
mkdir "$tmp/run"
cd "$tmp/run"
unset FREEFLOAT_DATA_DIR
quiet "$freefloat" --help
quiet "$freefloat" campaign spatial --no-figures --out spatial --set duration=0.2
[ -f spatial/summary.json ] || fail "campaign spatial wrote no summary.json"
ok "PREFIX/bin/freefloat --help; campaign spatial --no-figures --set duration=0.2 in $tmp/run: its default campaign from PREFIX/share/freefloat, summary.json written"
quiet "$freefloat" campaign montecarlo --run 2 --set overrides.duration=0.2 --out montecarlo
[ -f montecarlo/runs.csv ] || fail "campaign montecarlo --run 2 wrote no runs.csv"
ok "PREFIX/bin/freefloat campaign montecarlo --run 2: its default file (and the campaign it names) from PREFIX/share/freefloat"
(cd "$prefix/share/freefloat" && quiet "$freefloat" validate scenarios/planar_testbed.yaml)
ok "PREFIX/bin/freefloat validate scenarios/planar_testbed.yaml in PREFIX/share/freefloat: a typed path is relative to the current folder"

# Without its data, it must say what it looked for (and not find the source tree); then
# FREEFLOAT_DATA_DIR points it at the data.
mv "$prefix/share/freefloat" "$tmp/data"
status=0
"$freefloat" campaign spatial --no-figures --out none --set duration=0.05 > "$tmp/log" 2>&1 || status=$?
[ "$status" = 1 ] || { cat "$tmp/log" >&2; fail "without PREFIX/share/freefloat, campaign spatial exited $status, not 1"; }
if ! grep -q 'share/freefloat' "$tmp/log" || ! grep -q 'FREEFLOAT_DATA_DIR' "$tmp/log"; then
  cat "$tmp/log" >&2
  fail "the error without data should name PREFIX/share/freefloat and FREEFLOAT_DATA_DIR"
fi
ok "without PREFIX/share/freefloat: exit 1 and: $(cat "$tmp/log")"
FREEFLOAT_DATA_DIR=$tmp/data quiet "$freefloat" campaign spatial --no-figures --out moved --set duration=0.05
ok "FREEFLOAT_DATA_DIR=$tmp/data: campaign spatial runs"

awk -v start="$start" -v end="$(date +%s.%N)" 'BEGIN { printf "check-install: all passed in %.1f s wall\n", end - start }'
