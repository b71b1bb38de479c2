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
source scripts/study_variants.sh
rm -rf "$out"
mkdir -p "$out/scenarios"

sources="turn_on, bias_instability, arw, vrw, temperature, g_sensitivity, scale_factor, misalignment, quantisation, odometer, gnss"

scenario() {  # SOURCE NAME MODEL -> path of the ablation variant of scenarios/SOURCE.yaml
  local file="$out/scenarios/$2.yaml" nav=""
  [[ "$3" == "gauss_markov" ]] && nav="$decaying_lc2d"
  scenario_variant "$1" "$file" "$2" "$nav" "" "study:
  ablation: [$sources]
"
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
