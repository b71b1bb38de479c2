#!/usr/bin/env bash
# Quick start 2: install, build, and run every test (GoogleTest suites through ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure --parallel 2
