#!/usr/bin/env bash
# The end-to-end fleet benchmark (docs/performance.md "End to end"): `sumonav run` of a fleet
# scenario (a) with SUMO stepping in its worker process and (b) from a recording made first
# with `sumonav record`, each with --threads 1 and --threads 2, under GNU time. Builds nothing.
#
# Usage: bench/end_to_end.sh SUMONAV [SCENARIO]
#   SUMONAV   the sumonav binary (e.g. build/apps/sumonav)
#   SCENARIO  default scenarios/bench-kingston-fleet.yaml (next to this script's folder)
# Environment:
#   REPEAT=3        runs of each configuration; the table gives the medians
#   THREADS="1 2"   thread counts to run
#   MODES="sumo replay"  add "mpi" for `mpirun -np T sumonav run --mpi --threads 1` (T ranks of
#                   one thread, each with its SUMO worker; T = 1 is skipped: the sumo row is it)
#   WORK=DIR        work folder (default: a fresh mktemp -d, removed at the end unless KEEP=1)
#   MAX_LOAD=1.2    if set, wait before each measured run until the 1-minute load is below it
#
# Prints, per run and as medians per configuration: equipped vehicle-seconds (sum over the
# drives of summary.json of end_s - start_s, and of the scored ones), wall s, user+sys CPU s
# (the SUMO worker included: GNU time counts the waited-for children), vehicle-seconds per
# core-second (vehicle-seconds / (user+sys)) and per wall second, the speed-up of 2 threads
# over 1 (wall), peak RSS of the process tree (GNU time: the larger of parent and worker) and
# of the parent and of the SUMO worker separately (VmHWM, sampled every 0.2 s).
set -euo pipefail

bin="${1:?usage: bench/end_to_end.sh SUMONAV [SCENARIO]}"
here="$(cd "$(dirname "$0")" && pwd)"
scenario="${2:-$here/../scenarios/bench-kingston-fleet.yaml}"
repeat="${REPEAT:-3}"
threads_list="${THREADS:-1 2}"
modes="${MODES:-sumo replay}"
[[ -x "$bin" ]] || { echo "end_to_end.sh: '$bin' is not an executable" >&2; exit 2; }
[[ -f "$scenario" ]] || { echo "end_to_end.sh: no scenario '$scenario'" >&2; exit 2; }
if [[ ! -x /usr/bin/time ]]; then
  echo "end_to_end.sh: /usr/bin/time is missing (GNU time: apt-get install time)" >&2
  exit 2
fi
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"
if [[ -n "${WORK:-}" ]]; then
  work="$WORK"
  mkdir -p "$work"
else
  work="$(mktemp -d /tmp/sumonav-e2e-XXXXXX)"
  [[ "${KEEP:-0}" == 1 ]] || trap 'rm -rf "$work"' EXIT
fi

# load1, wait_for_load, parse_time, sample_hwm, vehicle_seconds
source "$here/measure.sh"

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "binary: $bin"
echo "scenario: $scenario"
echo "work: $work"
echo

# The recording (every vehicle of the network, as `sumonav record` writes it).
recording="$work/traffic.trec"
if [[ " $modes " == *" replay "* ]]; then
  wait_for_load
  l="$(load1)"
  /usr/bin/time -v -o "$work/record.time" "$bin" record "$scenario" --out "$recording" > "$work/record.log" 2>&1 || {
    echo "end_to_end.sh: sumonav record failed; see $work/record.log" >&2
    tail -n 5 "$work/record.log" >&2
    exit 1
  }
  read -r w c m < <(parse_time "$work/record.time")
  echo "sumonav record: wall $w s, CPU $c s, peak RSS $((m / 1024)) MiB, $(du -m "$recording" | cut -f1) MB written (load $l)"
  echo "  $(grep -m1 '^recorded' "$work/record.log" || true)"
  echo
fi

rows="$work/rows.txt"
: > "$rows"
printf '%-7s %3s %3s %6s %9s %9s %8s %8s %8s %8s %8s %8s %8s %5s\n' mode thr rep drives veh_s scored_s wall_s cpu_s vs/core vs/wall rss_MiB par_MiB wrk_MiB load
for mode in $modes; do
  for t in $threads_list; do
    for ((r = 1; r <= repeat; r++)); do
      out="$work/run-$mode-t$t-r$r"
      rm -rf "$out" "$out.partial"
      extra=()
      [[ "$mode" == replay ]] && extra=(--replay "$recording")
      launch=("$bin" run "$scenario" --threads "$t")
      if [[ "$mode" == mpi ]]; then
        (( t > 1 )) || continue
        launch=(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp
          OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
          mpirun --oversubscribe -np "$t" "$bin" run "$scenario" --threads 1 --mpi)
      fi
      wait_for_load
      l="$(load1)"
      /usr/bin/time -v -o "$out.time" "${launch[@]}" --quiet --out "$out" "${extra[@]}" > "$out.log" 2>&1 &
      tpid=$!
      sample_hwm "$tpid" "$out.hwm" &
      spid=$!
      status=0
      wait "$tpid" || status=$?
      wait "$spid" || true
      if (( status != 0 )); then
        echo "end_to_end.sh: sumonav run ($mode, $t threads) failed with status $status; see $out.log" >&2
        tail -n 5 "$out.log" >&2
        exit 1
      fi
      read -r w c m < <(parse_time "$out.time")
      read -r pm wm _ < "$out.hwm"
      # Under mpirun the sampled parent is mpirun itself: GNU time's peak (the largest rank or
      # worker) is the figure there.
      [[ "$mode" == mpi ]] && pm=0 wm=0
      read -r n vs ns vss < <(vehicle_seconds "$out/summary.json")
      vpc="$(awk -v a="$vs" -v b="$c" 'BEGIN { printf "%.0f", a / b }')"
      vpw="$(awk -v a="$vs" -v b="$w" 'BEGIN { printf "%.0f", a / b }')"
      printf '%-7s %3s %3s %6s %9.0f %9.0f %8.2f %8.2f %8s %8s %8.1f %8.1f %8.1f %5s\n' "$mode" "$t" "$r" "$n/$ns" "$vs" "$vss" \
        "$w" "$c" "$vpc" "$vpw" "$(awk -v k="$m" 'BEGIN { print k / 1024 }')" "$(awk -v k="$pm" 'BEGIN { print k / 1024 }')" \
        "$(awk -v k="$wm" 'BEGIN { print k / 1024 }')" "$l"
      echo "$mode $t $vs $w $c $vpc $vpw $m $pm $wm" >> "$rows"
      [[ "${KEEP:-0}" == 1 ]] || rm -rf "$out"
    done
  done
done

echo
echo "medians of $repeat run(s):"
printf '%-7s %3s %9s %8s %8s %8s %8s %8s %8s %8s %8s\n' mode thr veh_s wall_s cpu_s vs/core vs/wall speedup rss_MiB par_MiB wrk_MiB
for mode in $modes; do
  wall1=""
  # Ranks are compared with one thread of SUMO mode, the one-process run.
  if [[ "$mode" == mpi ]]; then
    wall1=none
    if awk '$1 == "sumo" && $2 == 1 { n++ } END { exit !n }' "$rows"; then
      wall1="$(awk '$1 == "sumo" && $2 == 1 { print $4 }' "$rows" | median)"
    fi
  fi
  for t in $threads_list; do
    col() { awk -v m="$mode" -v t="$t" -v c="$1" '$1 == m && $2 == t { print $c }' "$rows" | median; }
    awk -v m="$mode" -v t="$t" '$1 == m && $2 == t { n++ } END { exit !n }' "$rows" || continue
    vs="$(col 3)"; w="$(col 4)"; c="$(col 5)"; vpc="$(col 6)"; vpw="$(col 7)"; m="$(col 8)"; pm="$(col 9)"; wm="$(col 10)"
    [[ -n "$wall1" ]] || wall1="$w"
    speedup="n/a"
    [[ "$wall1" == none ]] || speedup="$(awk -v a="$wall1" -v b="$w" 'BEGIN { printf "%.2fx", a / b }')"
    printf '%-7s %3s %9.0f %8.2f %8.2f %8.0f %8.0f %8s %8.1f %8.1f %8.1f\n' "$mode" "$t" "$vs" "$w" "$c" "$vpc" "$vpw" \
      "$speedup" "$(awk -v k="$m" 'BEGIN { print k / 1024 }')" \
      "$(awk -v k="$pm" 'BEGIN { print k / 1024 }')" "$(awk -v k="$wm" 'BEGIN { print k / 1024 }')"
  done
done
echo "(speedup: wall time of the first thread count over this one, for mpi of sumo with one thread; thr is"
echo " the rank count for mpi; rss: GNU time's peak of the process"
echo " tree, i.e. the larger of parent and worker; par/wrk: VmHWM of the parent and of the SUMO worker,"
echo " sampled every 0.2 s; wrk is 0 for replays, which have no worker)"
