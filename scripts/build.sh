#!/usr/bin/env bash
# Installs the dependencies (bootstrap.sh) and builds everything into build/ with warnings as
# errors. Used by run.sh and test.sh; safe to run repeatedly.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSUMONAV_WARNINGS_AS_ERRORS=ON
cmake --build build --parallel
