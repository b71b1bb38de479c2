#!/usr/bin/env bash
# Quick start 2: install, build, and run every test (GoogleTest suites through ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# The bootstrap installs chromium, so the report tests must render in it rather than skip.
export SUMONAV_REQUIRE_BROWSER="${SUMONAV_REQUIRE_BROWSER:-1}"
# It installs OpenMPI too, so the two-rank loopback test must run rather than skip.
export SUMONAV_REQUIRE_MPI="${SUMONAV_REQUIRE_MPI:-1}"
# And clang-format 14, so the layout check must run rather than skip.
export SUMONAV_REQUIRE_CLANG_FORMAT="${SUMONAV_REQUIRE_CLANG_FORMAT:-1}"
ctest --test-dir build --output-on-failure --parallel 2
