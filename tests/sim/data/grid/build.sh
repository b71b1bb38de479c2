#!/usr/bin/env bash
# Rebuilds the test grid network from its plain-XML sources (nodes in lon/lat, UTM zone 18).
set -euo pipefail
cd "$(dirname "$0")"
netconvert --node-files grid.nod.xml --edge-files grid.edg.xml --proj.utm \
  --output-file grid.net.xml --no-turnarounds.except-deadend true \
  --junctions.limit-turn-speed 5.5 >/dev/null
