#!/usr/bin/env bash
# The TC KF-PCI's defaults and the filter tuning, on scenarios/paper-tc3d.yaml as a Monte Carlo
# study: the scenario as shipped (sensor-derived tuning with its 21-sample pitch window, PCI
# linear and memoryless, inputs clamped), the same with the earlier 3-sample pitch window, the
# same with the earlier PCI default (memory 4, degree 3), and the earlier PCI default with the
# earlier filter tuning and pitch window (the TC filter's defaults before the sensor-derived
# tuning).
# Prints per number of satellites kept the mean per-outage RMS of KF, KF-PCI and the ceiling
# kf-oracle with their 95 % confidence intervals and the paired improvements with theirs
# (summary.json, monte_carlo). docs/tc3d.md quotes its output. Needs a build and python3.
# Usage: bash scripts/tc3d_pci_study.sh [RUNS] [OUT_DIR]   (defaults 10, results/runs/tc3d-pci-study)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-10}"
out="${2:-results/runs/tc3d-pci-study}"
bin="${SUMONAV:-build/apps/sumonav}"
source scripts/study_variants.sh
rm -rf "$out"
mkdir -p "$out/scenarios"

earlier_pci="  tc3d_pci: {memory: 4, degree: 3}"
short_pitch="  tc3d: {odometer: {pitch_window: 3}}"
# Tc3dConfig's defaults before the sensor-derived tuning.
earlier_filter="  tc3d:
    gyro: {bias_gm_sigma_deg_h: 30, bias_gm_tau_s: 600, arw_deg_rt_h: 0.3, bias_initial_sigma_deg_h: 1800}
    accel: {bias_forward_gm_sigma_mg: 2.0394, bias_forward_gm_tau_s: 600, bias_transversal_gm_sigma_mg: 2.0394,
            bias_transversal_gm_tau_s: 600, vrw_mps_rt_h: 0.06}
    odometer: {scale_sigma: 0.01, speed_psd_m2ps: 0.0001, speed_white_sigma_mps: 0.12, pitch_window: 3}"

variant() {  # NAME EXTRA-NAV-LINES -> path of the variant of paper-tc3d.yaml
  local file="$out/scenarios/$1.yaml"
  scenario_variant paper-tc3d "$file" "$1" "$2"
  echo "$file"
}

report() {  # summary.json -> one line per satellite count
  python3 - "$1" <<'PY'
import json, sys
mc = json.load(open(sys.argv[1]))["schemes"]["tc3d"]["monte_carlo"]
f = lambda v: "-" if v is None else "%.2f" % v
ci = lambda c: "[%s, %s]" % (f(c[0]), f(c[1]))
for g in mc["by_visible_sats"]:
    line = "  %d satellites:" % g["visible_sats"]
    for m in ("kf", "kf-pci", "kf-oracle"):
        line += "  %s %s m %s" % (m, f(g[m]["mean"]), ci(g[m]["ci95"]))
    for m in ("kf-pci", "kf-oracle"):
        p = g["improvement_pct"][m]
        line += "  %s vs kf %s %% %s" % (m, f(p["value"]), ci(p["ci95"]))
    print(line)
PY
}

for spec in "shipped|" "pitch-window-3|$short_pitch" "earlier-pci|$earlier_pci" "earlier-pci-and-filter|$earlier_pci
$earlier_filter"; do
  name="tc3d-pci-${spec%%|*}"
  file="$(variant "$name" "${spec#*|}")"
  "$bin" run "$file" --runs "$runs" --threads 2 --quiet --out "$out/$name" > /dev/null
  echo "${spec%%|*}:"
  report "$out/$name/summary.json"
done
