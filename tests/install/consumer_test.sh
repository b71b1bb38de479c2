#!/bin/sh
# The installed package as a user meets it: installs the build tree into a prefix, checks that
# the installed CMake files name no path of this source or build tree, builds
# examples/lc_from_log against the prefix alone (warnings as errors), simulates a short drive
# with the installed CLI and runs the example on its logs.
#
#   consumer_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER GENERATOR LIBDIR
#
# Works in BUILD_DIR/install-consumer-test (a fixed path, so the compiler cache serves reruns),
# removed when the test passes and kept for inspection when it fails.
set -eu

build=$1
source=$2
cxx=$3
generator=$4
libdir=$5
work="$build/install-consumer-test"
prefix="$work/prefix"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# Runs a step quietly; on failure shows its output.
step() {
  name=$1
  shift
  if ! "$@" >"$work/$name.log" 2>&1; then
    cat "$work/$name.log" >&2
    fail "$name: $*"
  fi
}

rm -rf "$work"
mkdir -p "$work"

step install cmake --install "$build" --prefix "$prefix"
config_dir="$prefix/$libdir/cmake/sumonav"
for f in sumonavConfig.cmake sumonavConfigVersion.cmake sumonavTargets.cmake; do
  [ -f "$config_dir/$f" ] || fail "not installed: $config_dir/$f"
done
[ -x "$prefix/bin/sumonav" ] || fail "not installed: $prefix/bin/sumonav"
[ -f "$prefix/include/sumonav/nav/lc2d_filter.hpp" ] || fail "public headers not installed"
# The build tree lies inside the source tree here, and the prefix inside the build tree, so
# the source path catches all three: a relocatable package names none of them.
if grep -lF "$source" "$config_dir"/*.cmake >&2; then
  fail "installed CMake files name paths of this tree (above)"
fi

step configure cmake -S "$source/examples/lc_from_log" -B "$work/example" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_FLAGS="-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror"
step build cmake --build "$work/example"

# A 120 s drive on the test grid with a 20 s GNSS outage, from the installed CLI.
cat >"$work/drive.yaml" <<EOF
name: install-consumer
seed: 7
start_time: 2021-06-16T14:00:00Z
duration_s: 120
traffic:
  sumocfg: $source/tests/sim/data/grid/grid.sumocfg
  equipped: {vehicles: [probe2]}
outages:
  - {start_s: 70, duration_s: 20, visible: 0}
EOF
step sensors "$prefix/bin/sumonav" sensors "$work/drive.yaml" --out "$work/drive"

d="$work/drive"
step example "$work/example/lc_from_log" "$d/imu_probe2.csv" "$d/odo_probe2.csv" "$d/gnss_fix_probe2.csv"
out="$work/example.log"
cat "$out"
grep -q '^read [1-9][0-9]* IMU samples' "$out" || fail "no 'read N IMU samples' line"
grep -q '^started at t = ' "$out" || fail "the filter did not start"
grep -q '^final t = 1[0-9][0-9]\.[0-9]* s: lat 44\.[0-9]* deg' "$out" || fail "no final position near the end of the drive"
# The outage ends with the first fix at or after 90 s; a MEMS IMU with an odometer drifts a
# few metres in 20 s on the grid, so 30 m means the filter, not the sensors, went wrong.
drift=$(sed -n 's/^outage 70\.00-9[0-9.]* s: \([0-9.]*\) m from the first fix after it$/\1/p' "$out")
[ -n "$drift" ] || fail "no line for the 70-90 s outage"
awk -v d="$drift" 'BEGIN { exit !(d < 30.0) }' || fail "drift over the outage $drift m >= 30 m"

rm -rf "$work"
echo "PASS"
