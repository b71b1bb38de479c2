# Measuring helpers shared by bench/end_to_end.sh and bench/streaming_memory.sh (sourced).

load1() { cut -d' ' -f1 /proc/loadavg; }
wait_for_load() {
  [[ -n "${MAX_LOAD:-}" ]] || return 0
  while awk -v l="$(load1)" -v m="$MAX_LOAD" 'BEGIN { exit !(l >= m) }'; do sleep 10; done
}

# GNU time -v report -> "wall_s cpu_s maxrss_kb"
parse_time() {
  awk -F': ' '
    /User time \(seconds\)/ { u = $2 }
    /System time \(seconds\)/ { s = $2 }
    /Maximum resident set size/ { m = $2 }
    /Elapsed \(wall clock\)/ {
      n = split($2, p, ":"); w = 0
      for (i = 1; i <= n; i++) w = w * 60 + p[i]
    }
    END { printf "%.2f %.2f %d\n", w, u + s, m }' "$1"
}

# Largest VmHWM [kB] of the process under GNU time ($1 = time's pid) and of its first child
# (the SUMO worker), and the parent's last VmRSS sample (its resident memory at the end, after
# the set-up's transients went back to the system), sampled until time exits; written to $2 as
# "parent_kb worker_kb parent_last_rss_kb".
sample_hwm() {
  local tpid="$1" out="$2" main="" worker="" pm=0 wm=0 rss=0 k v rest
  while kill -0 "$tpid" 2>/dev/null; do
    [[ -n "$main" ]] || main="$(pgrep -P "$tpid" | head -n1 || true)"
    if [[ -n "$main" ]]; then
      if [[ -r /proc/$main/status ]]; then
        while read -r k v rest; do
          [[ "$k" == VmHWM: ]] && (( v > pm )) && pm=$v
          [[ "$k" == VmRSS: ]] && rss=$v
        done < "/proc/$main/status" || true
      fi
      [[ -n "$worker" ]] || worker="$(pgrep -P "$main" | head -n1 || true)"
      if [[ -n "$worker" && -r /proc/$worker/status ]]; then
        while read -r k v rest; do [[ "$k" == VmHWM: ]] && (( v > wm )) && wm=$v; done < "/proc/$worker/status" || true
      fi
    fi
    sleep 0.2
  done
  echo "$pm $wm $rss" > "$out"
}

# summary.json -> "vehicles all_vehicle_s scored_vehicles scored_vehicle_s"
vehicle_seconds() {
  python3 -c '
import json, sys
v = json.load(open(sys.argv[1]))["vehicles"]
ok = [x for x in v if x["skipped_reason"] == ""]
span = lambda xs: sum(x["end_s"] - x["start_s"] for x in xs)
print(len(v), span(v), len(ok), span(ok))' "$1"
}
