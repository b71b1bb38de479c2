#!/usr/bin/env bash
# Streaming drives against whole-track drives on the same traffic (docs/truth.md, "Streaming
# drives"): records scenarios/bench-kingston-fleet-streaming.yaml's traffic once, runs the
# scenario from it with truth.streaming on (at LOOKAHEAD_M, default: the scenario's) and off,
# and compares every outage error (outages.csv rms_2d_m): the distribution of the differences,
# and the mean per scheme and method with its 95 % confidence interval in both runs.
#   bench/streaming_agreement.sh build/apps/sumonav [SCENARIO]      # LOOKAHEAD_M=44 THREADS=2
set -euo pipefail
bin="${1:?usage: bench/streaming_agreement.sh SUMONAV [SCENARIO]}"
here="$(cd "$(dirname "$0")" && pwd)"
scenario="${2:-$here/../scenarios/bench-kingston-fleet-streaming.yaml}"
[[ -x "$bin" ]] || { echo "streaming_agreement.sh: '$bin' is not an executable" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "streaming_agreement.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
grep -q "^truth: {streaming: true}$" "$scenario" ||
  { echo "streaming_agreement.sh: $scenario has no line 'truth: {streaming: true}'" >&2; exit 2; }
work="${WORK:-$(mktemp -d /tmp/sumonav-agreement-XXXXXX)}"
mkdir -p "$work"
scenario_dir="$(cd "$(dirname "$scenario")" && pwd)"
# Copies in the work folder, their relative paths made absolute.
streaming="$work/streaming.yaml"
whole="$work/whole.yaml"
sed "s#\.\./#$scenario_dir/../#g" "$scenario" > "$work/scenario.yaml"
truth="truth: {streaming: true}"
[[ -n "${LOOKAHEAD_M:-}" ]] && truth="truth: {streaming: true, lookahead_m: $LOOKAHEAD_M}"
sed "s/^truth: {streaming: true}$/$truth/" "$work/scenario.yaml" > "$streaming"
sed "s/^truth: {streaming: true}$/truth: {streaming: false}/" "$work/scenario.yaml" > "$whole"
"$bin" record "$whole" --out "$work/traffic.trec" > "$work/record.log" 2>&1 ||
  { echo "streaming_agreement.sh: sumonav record failed; see $work/record.log" >&2; exit 1; }
for mode in whole streaming; do
  file="$whole"
  [[ "$mode" == streaming ]] && file="$streaming"
  rm -rf "$work/$mode"
  /usr/bin/time -f "$mode: %e s wall, %U s user, %M KB peak RSS" \
    "$bin" run "$file" --replay "$work/traffic.trec" --threads "${THREADS:-2}" --quiet --out "$work/$mode" \
    > "$work/$mode.log" 2>&1 || { echo "streaming_agreement.sh: $mode run failed; see $work/$mode.log" >&2; exit 1; }
  tail -n 1 "$work/$mode.log"
done
python3 - "$work/whole/outages.csv" "$work/streaming/outages.csv" <<'PY'
import csv, math, statistics as st, sys
def load(path):
    return {(r["scheme"], r["vehicle"], r["outage"], r["method"], r["visible_sats"], r["run"]): r["rms_2d_m"]
            for r in csv.DictReader(open(path))}
a, b = load(sys.argv[1]), load(sys.argv[2])
if set(a) != set(b):
    sys.exit("the two runs score different outages")
scored_apart = [k for k in a if (a[k] == "") != (b[k] == "")]
pairs = [(float(a[k]), float(b[k]), k) for k in a if a[k] != "" and b[k] != ""]
if not pairs:
    sys.exit("no outage is scored in both runs")
d = sorted(abs(x - y) for x, y, _ in pairs)
rel = sorted(abs(x - y) / x for x, y, _ in pairs if x > 0)
q = lambda v, p: v[min(len(v) - 1, int(p * len(v)))]
print(f"{len(pairs)} outage errors scored in both runs, {len(scored_apart)} scored in one only")
print(f"|rms_2d difference|: median {st.median(d):.2e} m, 95th percentile {q(d, 0.95):.2e} m, max {d[-1]:.3g} m; "
      f"relative median {st.median(rel):.2e}, max {rel[-1]:.3g}")
print(f"{'scheme':6} {'method':7} {'n':>4} {'whole mean +- 95% CI':>22} {'streaming mean +- 95% CI':>26}")
for scheme in sorted({k[0] for _, _, k in pairs}):
    for method in sorted({k[3] for _, _, k in pairs}):
        xs = [x for x, _, k in pairs if k[0] == scheme and k[3] == method]
        ys = [y for _, y, k in pairs if k[0] == scheme and k[3] == method]
        if len(xs) < 2:
            continue
        ci = lambda v: 1.96 * st.stdev(v) / math.sqrt(len(v))
        print(f"{scheme:6} {method:7} {len(xs):4} {st.mean(xs):14.3f} +- {ci(xs):.3f} m {st.mean(ys):16.3f} +- {ci(ys):.3f} m")
PY
