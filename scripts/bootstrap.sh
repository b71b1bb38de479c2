#!/usr/bin/env bash
# Installs every Debian package sumonav needs to build, test and run. Idempotent: packages
# already present are left alone and apt-get is only called when something is missing.
set -euo pipefail

packages=(
  # toolchain
  cmake g++ ninja-build pkg-config
  # traffic: libsumo (libsumocpp.so, /usr/include/libsumo), netconvert, netgenerate; randomTrips.py
  sumo sumo-tools
  # libraries (see DEVELOPERS.md "Chosen dependencies")
  libeigen3-dev libgeographiclib-dev libcxxopts-dev libyaml-cpp-dev libsqlite3-dev
  nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # GNSS export round trip: rnx2rtkp reads our RINEX files (tests/sensors/rtklib_round_trip_test)
  rtklib
  # the report test renders report.html in a real browser (tests/results/report_browser_test)
  chromium
  # distributed studies: sumonav run --mpi under mpirun (docs/cluster.md; a 2-rank loopback test)
  openmpi-bin libopenmpi-dev
  # bench/end_to_end.sh measures CPU time and peak memory with GNU time (/usr/bin/time -v)
  time
  # the code's layout (.clang-format), checked by the test clang_format
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

echo "bootstrap: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
