#!/usr/bin/env bash
# Quick start 1: install, build, and run the main job (the PCI demo for now). Extra arguments
# go to 'sumonav demo' (e.g. --seed 7, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/sumonav demo "$@"
