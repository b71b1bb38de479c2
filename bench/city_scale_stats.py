#!/usr/bin/env python3
"""The traffic figures of docs/performance.md "City scale", from a run's summary.json and,
optionally, SUMO's own summary output of the same configuration.

Usage: bench/city_scale_stats.py RUN/summary.json [SUMO_SUMMARY.xml]
  RUN/summary.json   of `sumonav run scenarios/bench-city-grid.yaml` (e.g. KEEP=1 end_to_end.sh)
  SUMO_SUMMARY.xml   of `sumo -c maps/city-grid/canyon.sumocfg --no-step-log --summary-output F`

Prints the equipped drives (count, vehicle-seconds, how many SUMO's end cut, the durations of
the finished and the cut ones, their mean speed), the most equipped vehicles driving at once
and the most vehicle-seconds of drive held at once (both on a 5 s grid), and from SUMO's
summary the most and the mean vehicles in the network, the vehicle-steps and the mean share
of halted vehicles per step.
"""

import json
import re
import statistics
import sys


def drives(path):
    v = json.load(open(path))["vehicles"]
    end = max(x["end_s"] for x in v)
    span = [x["end_s"] - x["start_s"] for x in v]
    cut = [x["end_s"] - x["start_s"] for x in v if x["end_s"] >= end - 1.0]
    done = [x["end_s"] - x["start_s"] for x in v if x["end_s"] < end - 1.0]
    print(f"equipped drives: {len(v)}, {sum(span):.1f} vehicle-s, mean {statistics.mean(span):.1f} s; "
          f"mean speed {sum(x['distance_m'] for x in v) / sum(span):.2f} m/s")
    if done:
        print(f"  finished before the end: {len(done)}, {min(done):.1f}-{max(done):.1f} s, "
              f"mean {statistics.mean(done):.1f} s")
    if cut:
        print(f"  cut at the end ({end:.1f} s): {len(cut)}, {min(cut):.1f}-{max(cut):.1f} s driven")
    most, held = (0, 0.0), (0.0, 0.0)
    t = 0.0
    while t <= end:
        on = [x for x in v if x["start_s"] <= t <= x["end_s"]]
        if len(on) > most[0]:
            most = (len(on), t)
        s = sum(t - x["start_s"] for x in on)
        if s > held[0]:
            held = (s, t)
        t += 5.0
    print(f"  most driving at once: {most[0]} at t = {most[1]:.0f} s; most held: {held[0]:.0f} vehicle-s "
          f"of drive at t = {held[1]:.0f} s")


def sumo_summary(path):
    running, halted = [], []
    step = re.compile(r'<step time="([\d.]+)".*?running="(\d+)".*?halting="(\d+)"')
    for line in open(path):
        m = step.search(line)
        if m:
            t, r, h = float(m[1]), int(m[2]), int(m[3])
            running.append((r, t))
            halted.append(h / r if r else 0.0)
    if not running:
        sys.exit(f"city_scale_stats.py: no <step> in {path}")
    r_max = max(running)
    print(f"SUMO: {len(running)} steps, most in the network {r_max[0]} at t = {r_max[1]:.1f} s, "
          f"mean {statistics.mean(r for r, _ in running):.0f}, {sum(r for r, _ in running)} vehicle-steps, "
          f"mean halted share {statistics.mean(halted):.2f}")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    drives(sys.argv[1])
    if len(sys.argv) == 3:
        sumo_summary(sys.argv[2])
