#!/usr/bin/env bash
# The error-source ablation (study: {ablation: [...]}, docs/monte-carlo.md) of the seed's two
# experiments, as Monte Carlo studies on common random numbers:
#  - paper-lc2d with the LC filter's default gyro-bias model (constant_plus_gm, tuned from
#    the sensors) and with the older decaying model and its old tuning (gauss_markov,
#    0.02 deg/s, 600 s: the filter before the sensor-derived tuning);
#  - paper-tc3d with its default filter.
# Every IMU, odometer and GNSS source is ablated, so "none" is an error-free vehicle. Prints
# each group's mean per-outage RMS for KF, KF-PCI and KF-ORACLE with 95 % intervals, and the
# source's paired effect on the KF (only-x minus none). docs/lc2d.md and docs/tc3d.md quote
# its output. Needs a build (scripts/build.sh) and python3.
# Usage: bash scripts/ablation_study.sh [RUNS] [OUT_DIR]   (defaults 10, results/runs/ablation-study)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-10}"
out="${2:-results/runs/ablation-study}"
bin="${SUMONAV:-build/apps/sumonav}"
root="$PWD"
rm -rf "$out"
mkdir -p "$out/scenarios"

sources="turn_on, bias_instability, arw, vrw, temperature, g_sensitivity, scale_factor, misalignment, quantisation, odometer, gnss"

scenario() {  # SOURCE NAME MODEL -> path of the ablation variant of scenarios/SOURCE.yaml
  local src="$1" name="$2" model="$3" file="$out/scenarios/$2.yaml"
  python3 - "scenarios/$src.yaml" "$file" "$root" "$name" "$model" "$sources" <<'PY'
import sys
src, dst, root, name, model, sources = sys.argv[1:7]
out = []
for line in open(src).read().split("\n"):
    line = line.replace("../maps/", root + "/maps/")
    if line.startswith("name:"):
        line = "name: " + name
    elif line.startswith("  output_rate_hz:") and model == "gauss_markov":
        line += ("\n  lc2d:\n    gyro_bias_model: gauss_markov\n"
                 "    gyro: {bias_gm_sigma_deg_h: 72.19, bias_gm_tau_s: 600, bias_initial_sigma_deg_h: 1794.5,"
                 " arw_deg_rt_h: 1.9939}\n    odometer: {speed_noise_mps: 0.1}")
    out.append(line)
out.append("study:\n  ablation: [%s]\n" % sources)
open(dst, "w").write("\n".join(out))
PY
  echo "$file"
}

table() {  # summary.json of an ablation -> its table
  python3 - "$1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = lambda v: "-" if v is None else "%.2f" % v
ci = lambda x: "%s [%s, %s]" % (f(x["mean"]), f(x["ci95"][0]), f(x["ci95"][1]))
for sl in s["ablation"]:
    sats = "every outage" if sl["visible_sats"] is None else "%d satellites kept" % sl["visible_sats"]
    print("  %s, %s (%d outages per group)" % (sl["scheme"], sats, sl["rows"][0]["outages_scored"]))
    print("  | group | KF (m) | KF-PCI (m) | KF-ORACLE (m) | KF-PCI vs KF (%) | effect on KF (m) |")
    print("  |---|---|---|---|---|---|")
    for r in sl["rows"]:
        m = r["rms_2d_m"]
        imp = r["improvement_pct"]["kf-pci"]
        eff = ci(r["kf_effect_m"]) + (" vs none" if r.get("kf_effect_reference") == "none" else " from all") \
            if "kf_effect_m" in r else "-"
        print("  | %s | %s | %s | %s | %s [%s, %s] | %s |" % (r["group"], ci(m["kf"]), ci(m["kf-pci"]),
              ci(m["kf-oracle"]), f(imp["value"]), f(imp["ci95"][0]), f(imp["ci95"][1]), eff))
PY
}

for case in "paper-lc2d constant_plus_gm" "paper-lc2d gauss_markov" "paper-tc3d default"; do
  read -r src model <<< "$case"
  name="ablation-$src-$model"
  file="$(scenario "$src" "$name" "$model")"
  "$bin" run "$file" --runs "$runs" --threads 2 --quiet --out "$out/$name" > /dev/null
  echo "$src, filter $model, $runs runs:"
  table "$out/$name/summary.json"
done
