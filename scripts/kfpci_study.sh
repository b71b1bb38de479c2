#!/usr/bin/env bash
# Reproduces the "Kingston study" tables of docs/lc2d.md and docs/tc3d.md: sensors of
# scenarios/kingston-kfpci-study.yaml, then LC 2D replays with eight 120 s outages per drive
# and TC 3D replays of the downtown loop with six 60 s outages at 3, 2, 1 and 0 satellites;
# prints the average over the outages of the 2D RMS per method. Needs a build (scripts/build.sh).
# Usage: bash scripts/kfpci_study.sh [OUT_DIR]   (default results/runs/kfpci-study)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results/runs/kfpci-study}"
bin="${SUMONAV:-build/apps/sumonav}"
rm -rf "$out"
mkdir -p "$out"
"$bin" sensors scenarios/kingston-kfpci-study.yaml --with-truth --out "$out/logs" > /dev/null
average() {  # outages.csv -> "KF x KF-PCI y"
  awk -F, 'NR > 1 && $10 != "" { s[$9] += $10; n[$9]++ } END { printf "KF %.2f m  KF-PCI %.2f m\n", s["kf"] / n["kf"], s["kf-pci"] / n["kf-pci"] }' "$1"
}
for v in rmc-downtown-loop highway-run west-end-arterials; do
  o=()
  for s in 500 750 1000 1250 1500 1750 2000 2200; do o+=(--outage "$s:120:0"); done
  "$bin" replay --imu "$out/logs/imu_$v.csv" --odo "$out/logs/odo_$v.csv" --gnss-fix "$out/logs/gnss_fix_$v.csv" \
    --truth "$out/logs/truth_$v.csv" --scheme lc2d "${o[@]}" --out "$out/lc2d_$v" > /dev/null
  echo "lc2d $v: $(average "$out/lc2d_$v/outages.csv")"
done
v=rmc-downtown-loop
for vis in 3 2 1 0; do
  o=()
  for s in 500 800 1100 1400 1700 2000; do o+=(--outage "$s:60:$vis"); done
  "$bin" replay --imu "$out/logs/imu_$v.csv" --odo "$out/logs/odo_$v.csv" --gnss-obs "$out/logs/gnss_obs_$v.csv" \
    --nav "$out/logs/gnss.nav" --truth "$out/logs/truth_$v.csv" --scheme tc3d "${o[@]}" --out "$out/tc3d_$vis" > /dev/null
  echo "tc3d $v, $vis satellites: $(average "$out/tc3d_$vis/outages.csv")"
done
