#!/usr/bin/env bash
# The LC KF's gyro-bias model and the LC KF-PCI output guard, on scenarios/paper-lc2d.yaml as
# a Monte Carlo study: for each filter bias model (constant_plus_gm: the default, derived from
# the sensors; gauss_markov: the older single decaying bias with its old tuning, 0.02 deg/s,
# 600 s, the filter of before the sensor-derived tuning) and each IMU (the full adi-mems preset; only its turn-on biases; only its gyro
# g-sensitivity), prints the mean per-outage RMS of KF and KF-PCI with their 95 % confidence
# intervals and the paired KF-PCI improvement with its interval (summary.json, monte_carlo).
# docs/lc2d.md quotes its output. Needs a build (scripts/build.sh) and python3.
# Usage: bash scripts/lc2d_bias_study.sh [RUNS] [OUT_DIR]   (defaults 10, results/runs/lc2d-bias-study)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-10}"
out="${2:-results/runs/lc2d-bias-study}"
bin="${SUMONAV:-build/apps/sumonav}"
source scripts/study_variants.sh
rm -rf "$out"
mkdir -p "$out/scenarios"

# The IMU with every error term off but the ones named.
only() {
  local keep="$1"
  local g="turn_on_bias_deg_h: 0, bias_instability_deg_h: 0, bias_gm_sigma_deg_h: 0, arw_deg_rt_h: 0,
           rrw_deg_h_rt_h: 0, scale_factor_ppm: 0, nonlinearity_ppm_fs: 0, asymmetry_ppm: 0,
           misalignment_mrad: 0, bias_temp_coeff_deg_h_k: 0, scale_factor_temp_coeff_ppm_k: 0,
           quantisation_deg_h: 0, g_sensitivity_deg_h_g: 0"
  local a="turn_on_bias_mg: 0, bias_instability_mg: 0, bias_gm_sigma_mg: 0, vrw_mps_rt_h: 0,
           rrw_mg_rt_h: 0, scale_factor_ppm: 0, nonlinearity_ppm_fs: 0, asymmetry_ppm: 0,
           misalignment_mrad: 0, bias_temp_coeff_mg_k: 0, scale_factor_temp_coeff_ppm_k: 0,
           quantisation_mg: 0"
  case "$keep" in
    turn_on) g="${g/turn_on_bias_deg_h: 0, /}"; a="${a/turn_on_bias_mg: 0, /}" ;;
    g_sensitivity) g="${g/, g_sensitivity_deg_h_g: 0/}" ;;
  esac
  printf '  imu:\n    preset: adi-mems\n    rate_hz: 100\n    gyro: {%s}\n    accel: {%s}\n' "$g" "$a"
}

scenario() {  # NAME IMU MODEL -> path of the variant of paper-lc2d.yaml
  local name="$1" imu="$2" model="$3" file="$out/scenarios/$1.yaml"
  local block="" nav=""
  [[ "$imu" != "full" ]] && block="$(only "$imu")"
  [[ "$model" == "gauss_markov" ]] && nav="$decaying_lc2d"
  scenario_variant paper-lc2d "$file" "$name" "$nav" "$block"
  echo "$file"
}

report() {  # summary.json -> one line
  python3 - "$1" <<'PY'
import json, sys
lc = json.load(open(sys.argv[1]))["schemes"]["lc2d"]
mc = lc["monte_carlo"]
kf, pci, imp = mc["kf"], mc["kf-pci"], mc["improvement_pct"]["kf-pci"]
f = lambda v: "-" if v is None else "%.2f" % v
# What the output guard did: KF-PCI corrections withheld and applied, over every outage.
guarded = sum(o["kf-pci"]["pci"]["corrections_guarded"] for o in lc["outages"])
applied = sum(o["kf-pci"]["pci"]["corrections_applied"] for o in lc["outages"])
print("KF %s m [%s, %s]  KF-PCI %s m [%s, %s]  KF-PCI vs KF %s %% [%s, %s]  (%d outages; %d corrections guarded, %d applied)" % (
    f(kf["mean"]), f(kf["ci95"][0]), f(kf["ci95"][1]), f(pci["mean"]), f(pci["ci95"][0]), f(pci["ci95"][1]),
    f(imp["value"]), f(imp["ci95"][0]), f(imp["ci95"][1]), kf["n"], guarded, applied))
PY
}

for model in constant_plus_gm gauss_markov; do
  for imu in full turn_on g_sensitivity; do
    name="lc2d-bias-$model-$imu"
    file="$(scenario "$name" "$imu" "$model")"
    "$bin" run "$file" --runs "$runs" --threads 2 --quiet --out "$out/$name" > /dev/null
    echo "$model, IMU $imu: $(report "$out/$name/summary.json")"
  done
done
