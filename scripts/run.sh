#!/usr/bin/env bash
# Quick start 1: install, build, and run the main job: the default Kingston scenario end to
# end (SUMO -> truth -> sensors -> KF and KF-PCI -> per-outage scores -> report.html), into
# results/runs/kingston-quickstart-<UTC time>/. Extra arguments go to 'sumonav run'
# (e.g. --seed 7, --threads 2, --out DIR, or another scenario: SCENARIO=scenarios/paper-lc2d.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/sumonav run "${SCENARIO:-scenarios/kingston-quickstart.yaml}" "$@"
