#!/usr/bin/env bash
# Peak memory of streaming drives (truth.streaming) against whole-track drives, with SUMO in its
# worker process (docs/performance.md, "Streaming drives"):
#   duration: a generated 16 x 16 grid whose 100 equipped vehicles drive from their departure
#             (2 s apart) to the end, cut at 600 / 2400 / 7200 s;
#   count:    generated 32 x 32 grids with 100 / 1,000 / 5,000 equipped vehicles departing over
#             the first 600 s on 600 s walks, 1200 s (whole-track drives up to WHOLE_MAX = 1,000).
# Every scenario has the same two explicit study outages (40 s keeping 3 satellites at 300 and
# 450 s, since a streaming drive cannot take auto-placed ones; each outage's results are held
# until the drive ends), canyon on, LC and TC, KF and KF-PCI
# (one row with KF only), no report and no tracks (the report's tracks and sky grow with the
# drives: 5 tracks of 32 B per second at 1 Hz).
# Per row: drives, equipped vehicle-seconds, most equipped vehicles driving at once, wall and
# CPU time, the parent's and the SUMO worker's peak RSS (VmHWM, sampled every 0.2 s), and the
# parent's peak above the one-vehicle run of the same map, duration and methods (the sky over
# the scenario, the buildings, the code: that run's resident memory at its end, printed as
# "base=") per further equipped vehicle driving at once.
# The 100-vehicle rows spread by tens of KB per vehicle from run to run (docs/performance.md):
# REPEAT=N runs every row but the one-vehicle baselines N times, one line per run ("#k").
#   bench/streaming_memory.sh build/apps/sumonav [WORK]     # TABLES="duration count" COUNTS="100 1000 5000" REPEAT=1
set -euo pipefail

bin="${1:?usage: bench/streaming_memory.sh SUMONAV [WORK]}"
here="$(cd "$(dirname "$0")" && pwd)"
[[ -x "$bin" ]] || { echo "streaming_memory.sh: '$bin' is not an executable" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "streaming_memory.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"
work="${2:-$(mktemp -d /tmp/sumonav-streaming-XXXXXX)}"
mkdir -p "$work"
threads="${THREADS:-2}"
tables="${TABLES:-duration count}"
counts="${COUNTS:-100 1000 5000}"
modes="${MODES:-whole streaming}"
repeat="${REPEAT:-1}"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "streaming_memory.sh: REPEAT must be a positive integer, not '$repeat'" >&2; exit 2; }
# load1, wait_for_load, parse_time, sample_hwm, vehicle_seconds
source "$here/measure.sh"

# map FOLDER BLOCKS VEHICLES BACKGROUND DURATION EQUIPPED_DRIVE: generated once per work folder.
map() {
  [[ -f "$1/canyon.sumocfg" ]] && return 0
  "$bin" map generate --out "$1" --blocks "$2" --block-size 100 --street-width 20 --aspect-ratio 1 --lanes 2 \
    --speed-kmh 50 --seed 11 --vehicles "$3" --background "$4" --duration "$5" --equipped-drive "$6" \
    > "$1.log" 2>&1 || { echo "streaming_memory.sh: map generate failed; see $1.log" >&2; exit 1; }
}

# scenario FILE MAP DURATION EQUIPPED STREAMING(true|false) METHODS
scenario() {
  python3 - "$@" <<'PY'
import sys
path, folder, duration, equipped, streaming, methods = sys.argv[1:]
duration, equipped = float(duration), int(equipped)
names = ", ".join(f"equipped_{k}" for k in range(equipped))
starts = [t for t in (300, 450) if t + 40 <= duration]
outages = "".join(f"  - {{start_s: {t}, duration_s: 40, visible: 3}}\n" for t in starts)
open(path, "w").write(f"""name: streaming-memory
seed: 42
start_time: 2021-06-16T14:00:00Z
duration_s: {duration:g}
traffic:
  sumocfg: {folder}/canyon.sumocfg
  step_s: 0.1
  equipped:
    vehicles: [{names}]
buildings: {folder}/buildings.poly.xml
truth: {{streaming: {streaming}}}
sensors:
  imu: {{preset: adi-mems, rate_hz: 100}}
gnss:
  constellation: {{source: nominal-gps}}
  canyon: {{enabled: true, nlos: reflect}}
outages:
{outages}nav:
  schemes: [lc2d, tc3d]
  methods: [{methods}]
outputs: {{report: false, tracks: false}}
""")
PY
}

# summary.json -> most drives running at once
at_once() {
  python3 -c '
import json, sys
v = json.load(open(sys.argv[1]))["vehicles"]
ev = sorted([(x["start_s"], 1) for x in v] + [(x["end_s"], -1) for x in v], key=lambda e: (e[0], e[1]))
n = best = 0
for _, d in ev:
    n += d
    best = max(best, n)
print(best)' "$1"
}

echo "machine: $(nproc) cores; binary: $bin; threads: $threads; work: $work"
base_kb=""
printf '%-11s %5s %6s %-9s %6s %10s %7s %8s %8s %9s %9s %9s\n' table N dur_s mode drives veh_s at_once wall_s cpu_s parent_MiB worker_MiB KB/veh
# row TABLE MAP N DURATION MODE [METHODS]: REPEAT runs (one for a baseline), one line each.
row() {
  local runs="$repeat" k
  [[ "$1" == baseline ]] && runs=1
  for ((k = 1; k <= runs; ++k)); do run_once "$k" "$runs" "$@"; done
}

# run_once K RUNS TABLE MAP N DURATION MODE [METHODS]: one run; KB/veh is its parent's peak
# above base_kb (the one-vehicle run of the same map, duration and methods) per drive running
# at once.
run_once() {
  local k="$1" runs="$2"
  shift 2
  local table="$1" folder="$2" n="$3" dur="$4" mode="$5" methods="${6:-kf, kf-pci}" streaming=false
  [[ "$mode" == streaming ]] && streaming=true
  local name="$table-n$n-d$dur-$mode" out label="$table"
  [[ "$methods" == "kf, kf-pci" ]] || name="$name-kf-only"
  if ((runs > 1)); then
    name="$name-r$k"
    label="$table#$k"
  fi
  out="$work/$name"
  scenario "$work/$name.yaml" "$folder" "$dur" "$n" "$streaming" "$methods"
  rm -rf "$out" "$out.partial"
  wait_for_load
  /usr/bin/time -v -o "$out.time" "$bin" run "$work/$name.yaml" --threads "$threads" --quiet --out "$out" \
    > "$out.log" 2>&1 &
  local tpid=$!
  sample_hwm "$tpid" "$out.hwm" &
  local spid=$!
  if ! wait "$tpid"; then
    wait "$spid" || true
    echo "streaming_memory.sh: $name failed; see $out.log" >&2
    tail -n 5 "$out.log" >&2
    exit 1
  fi
  wait "$spid" || true
  local w c m pm wm drives vs once per
  read -r w c m < <(parse_time "$out.time")
  local rss
  read -r pm wm rss < "$out.hwm"
  read -r drives vs _ _ < <(vehicle_seconds "$out/summary.json")
  once="$(at_once "$out/summary.json")"
  if [[ "$table" == baseline ]]; then
    # Its resident memory at the end, not its peak: a set-up transient would be given back
    # before the drives, and a run of many vehicles peaks in its drives, not in its set-up
    # (before 2026-12-25 reading the net whole for its <location> put 33 MB of set-up peak
    # on the 32 x 32 grid's one-vehicle run).
    base_kb="$rss"
    per="base=$((rss / 1024))MiB"
  else
    per="$(( (pm - base_kb) / (once > 1 ? once - 1 : 1) ))"
  fi
  printf '%-11s %5s %6s %-9s %6s %10.0f %7s %8s %8s %9s %9s %9s\n' "$label" "$n" "$dur" "$mode" "$drives" "$vs" \
    "$once" "$w" "$c" "$((pm / 1024))" "$((wm / 1024))" "$per"
}

long="$work/map-long"
map "$long" 16x16 100 500 7300 0
if [[ " $tables " == *" duration "* ]]; then
  for d in 600 2400 7200; do
    row baseline "$long" 1 "$d" streaming
    for mode in $modes; do row duration "$long" 100 "$d" "$mode"; done
  done
  # Without KF-PCI: what the PCI training windows hold.
  row baseline "$long" 1 2400 streaming kf
  row duration "$long" 100 2400 streaming kf
fi
if [[ " $tables " == *" count "* ]]; then
  for n in $counts; do
    folder="$work/map-count-$n"
    map "$folder" 32x32 "$n" 1000 1200 600
    row baseline "$folder" 1 1200 streaming
    for mode in $modes; do
      # Whole-track drives of 5,000 vehicles would hold about 7 GB: compared up to WHOLE_MAX.
      [[ "$mode" == whole && "$n" -gt "${WHOLE_MAX:-1000}" ]] && continue
      row count "$folder" "$n" 1200 "$mode"
    done
  done
fi
