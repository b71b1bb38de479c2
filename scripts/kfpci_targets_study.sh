#!/usr/bin/env bash
# Reproduces the "KF-PCI targets" figures of docs/lc2d.md and docs/tc3d.md and the README:
#   1. kfpci-warmup.yaml and kfpci-negative-control.yaml as shipped;
#   2. paper-lc2d with each LC target (posterior_residual, the seed's; prior_residual;
#      pseudo_outage with the inputs of kfpci-warmup) and paper-tc3d with each TC target;
#   3. which target learns which error source: the error-source ablation of the cold-start
#      drive for each (target, inputs) row.
# Prints every figure with its 95 % Monte Carlo interval. Needs a build (scripts/build.sh).
# Usage: bash scripts/kfpci_targets_study.sh [RUNS] [ABLATION_RUNS] [OUT_DIR]
#   (defaults 20, 10, results/runs/kfpci-targets; about 25 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-20}"
ablation_runs="${2:-10}"
out="${3:-results/runs/kfpci-targets}"
bin="${SUMONAV:-build/apps/sumonav}"
source scripts/study_variants.sh
rm -rf "$out"
mkdir -p "$out"

# run NAME SCENARIO_FILE RUNS: one study, its summary kept
run() { "$bin" run "$2" --runs "$3" --threads 2 --quiet --out "$out/$1" > /dev/null; }

# table FOLDER...: the mean outage RMS of each method and KF-PCI's paired improvement, per
# scheme and satellite count, from each run's summary.json
table() {
  python3 - "$@" <<'PY'
import json, sys
def ci(x): return f"[{x['ci95'][0]:.1f}, {x['ci95'][1]:.1f}]"
for folder in sys.argv[1:]:
    j = json.load(open(folder + "/summary.json"))
    for scheme, s in j["schemes"].items():
        for b in s["monte_carlo"]["by_visible_sats"]:
            m = {k: v for k, v in b.items() if isinstance(v, dict) and "mean" in v}
            imp = b["improvement_pct"]
            cells = "  ".join(f"{k.upper()} {v['mean']:.2f} m {ci(v)}" for k, v in m.items())
            gains = "  ".join(f"{k.upper()} vs KF {imp[k]['value']:.1f} % {ci(imp[k])}" for k in imp)
            print(f"{folder.split('/')[-1]:<28} {scheme} {b['visible_sats']} sats  {cells}  {gains}")
PY
}

# ablation_table FOLDER LABEL: one line per group of an error-source ablation
ablation_table() {
  python3 - "$1" "$2" <<'PY'
import json, sys
folder, label = sys.argv[1:3]
j = json.load(open(folder + "/summary.json"))
for sl in j["ablation"]:
    for row in sl["rows"]:
        r, imp = row["rms_2d_m"], row["improvement_pct"]
        p = imp["kf-pci"]
        print(f"{label:<44} {row['group']:<26} KF {r['kf']['mean']:6.2f} m  KF-PCI {r['kf-pci']['mean']:6.2f} m  "
              f"KF-ORACLE {r['kf-oracle']['mean']:5.2f} m  KF-PCI vs KF {p['value']:6.1f} % "
              f"[{p['ci95'][0]:.1f}, {p['ci95'][1]:.1f}]  KF-ORACLE vs KF {imp['kf-oracle']['value']:.1f} %")
PY
}

echo "== 1. the two questions, $runs runs each"
for s in kfpci-warmup kfpci-negative-control; do
  scenario_variant "$s" "$out/$s.yaml" "$s"
  run "$s" "$out/$s.yaml" "$runs"
done
table "$out/kfpci-warmup" "$out/kfpci-negative-control"

# The pseudo-outage LC KF-PCI of kfpci-warmup.yaml, as nav lines.
pseudo="  pci:
    target: pseudo_outage
    pseudo_outage: {every_s: 10, reference: posterior}
    inputs: [time_since_outage, temperature_change, temperature_integral]
    memory: 0
    window_s: 600
    validation_s: 60
    validation_max_ratio: 0.7"
echo "== 2. the seed's drives with each target, $runs runs each"
scenario_variant paper-lc2d "$out/lc2d-posterior.yaml" "paper-lc2d [posterior_residual]"
scenario_variant paper-lc2d "$out/lc2d-prior.yaml" "paper-lc2d [prior_residual]" "  pci: {target: prior_residual}"
scenario_variant paper-lc2d "$out/lc2d-pseudo.yaml" "paper-lc2d [pseudo_outage]" "$pseudo"
scenario_variant paper-tc3d "$out/tc3d-posterior.yaml" "paper-tc3d [posterior_residual]"
scenario_variant paper-tc3d "$out/tc3d-prior.yaml" "paper-tc3d [prior_residual]" "  tc3d_pci: {target: prior_residual}"
for v in lc2d-posterior lc2d-prior lc2d-pseudo tc3d-posterior tc3d-prior; do run "$v" "$out/$v.yaml" "$runs"; done
table "$out/lc2d-posterior" "$out/lc2d-prior" "$out/lc2d-pseudo" "$out/tc3d-posterior" "$out/tc3d-prior"

echo "== 3. which target learns which error source: the cold-start drive, every source, $ablation_runs runs per group"
cold="  imu:
    preset: adi-mems
    rate_hz: 100
    temperature: {start_c: -5, final_c: 30, warmup_tau_s: 900}"
sources="study:
  ablation: [turn_on, bias_instability, arw, vrw, temperature, g_sensitivity, scale_factor, misalignment, quantisation, odometer, gnss]"
scenario_variant paper-lc2d "$out/abl-posterior.yaml" "cold start [posterior_residual]" "" "$cold" "$sources"
scenario_variant paper-lc2d "$out/abl-pseudo-time.yaml" "cold start [pseudo_outage, time]" \
  "  pci: {target: pseudo_outage, inputs: [time_since_outage], memory: 0, window_s: 600, validation_s: 60, validation_max_ratio: 0.7}" \
  "$cold" "$sources"
scenario_variant paper-lc2d "$out/abl-pseudo-temp.yaml" "cold start [pseudo_outage, time + temperature]" "$pseudo" \
  "$cold" "$sources"
scenario_variant paper-lc2d "$out/abl-pseudo-nogate.yaml" "cold start [pseudo_outage, no gate]" \
  "  pci: {target: pseudo_outage, inputs: [time_since_outage, temperature_change, temperature_integral], memory: 0, window_s: 600}" \
  "$cold" "$sources"
for v in posterior pseudo-time pseudo-temp pseudo-nogate; do
  run "abl-$v" "$out/abl-$v.yaml" "$ablation_runs"
done
ablation_table "$out/abl-posterior" "posterior_residual, kf_azimuth_correction"
ablation_table "$out/abl-pseudo-time" "pseudo_outage, time_since_outage"
ablation_table "$out/abl-pseudo-temp" "pseudo_outage, time + temperature"
ablation_table "$out/abl-pseudo-nogate" "pseudo_outage, time + temperature, no gate"
