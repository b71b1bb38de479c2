#!/usr/bin/env python3
"""Run the full Kingston scenario once and print the figures quoted in README.md.

Usage: tools/measure_run.py [OUTDIR]     (default: a fresh folder under /tmp)

Runs `sumo -c kingston.sumocfg --no-step-log --duration-log.statistics` with
tripinfo, summary and statistic output plus FCD (0.1 s) for the three test vehicles,
all written to OUTDIR, then reports: wall and CPU time, teleports and collisions,
peak number of running vehicles, and per test vehicle the travel time, route length,
maximum speed, time spent at >= 90 km/h (and the longest such stretch), time spent
under the structures marked "underpass", and the number of stops.  A stop is counted
each time the speed falls below 0.1 m/s after having exceeded 1 m/s since the
previous stop; SUMO's tripinfo waitingCount is shown alongside.
"""

import os
import resource
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

TEST = ["rmc-downtown-loop", "highway-run", "west-end-arterials"]
HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="kingston-run.")
    os.makedirs(out, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("SUMO_HOME", "/usr/share/sumo")
    cmd = ["sumo", "-c", os.path.join(HERE, "kingston.sumocfg"), "--no-step-log",
           "--duration-log.statistics",
           "--tripinfo-output", os.path.join(out, "tripinfo.xml"),
           "--summary-output", os.path.join(out, "summary.xml"),
           "--statistic-output", os.path.join(out, "statistics.xml"),
           "--device.fcd.explicit", ",".join(TEST),
           "--fcd-output", os.path.join(out, "fcd.xml")]
    t0 = time.time()
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    with open(os.path.join(out, "sumo.log"), "w") as f:
        f.write(p.stdout + p.stderr)
    errors = [ln for ln in (p.stdout + p.stderr).splitlines() if "Error" in ln]
    warnings = [ln for ln in (p.stdout + p.stderr).splitlines() if "Warning" in ln]
    print("sumo exit code %d, wall %.1f s, cpu %.1f s, %d error lines, %d warning lines"
          % (p.returncode, wall, cpu, len(errors), len(warnings)))
    for ln in warnings[:10]:
        print("   ", ln)

    st = ET.parse(os.path.join(out, "statistics.xml")).getroot()
    tp, col, veh = st.find("teleports"), st.find("safety"), st.find("vehicles")
    print("vehicles loaded %s inserted %s; teleports %s (jam %s, yield %s, wrongLane %s); "
          "collisions %s, emergency stops %s" %
          (veh.get("loaded"), veh.get("inserted"), tp.get("total"), tp.get("jam"),
           tp.get("yield"), tp.get("wrongLane"), col.get("collisions"),
           col.get("emergencyStops")))

    peak, peak_t = 0, 0.0
    for s in ET.parse(os.path.join(out, "summary.xml")).getroot().iter("step"):
        n = int(s.get("running"))
        if n > peak:
            peak, peak_t = n, float(s.get("time"))
    print("peak running vehicles %d at t=%.1f s" % (peak, peak_t))

    net = ET.parse(os.path.join(HERE, "kingston.net.xml")).getroot()
    under = set()
    for e in net.iter("edge"):
        for prm in e.findall("param"):
            if prm.get("key") == "structure" and prm.get("value") in ("underpass",
                                                                     "tunnel"):
                under.add(e.get("id"))

    trips = {t.get("id"): t for t in ET.parse(os.path.join(out, "tripinfo.xml"))
             .getroot().iter("tripinfo")}
    track = {v: [] for v in TEST}
    for ts in ET.parse(os.path.join(out, "fcd.xml")).getroot().iter("timestep"):
        t = float(ts.get("time"))
        for v in ts.iter("vehicle"):
            if v.get("id") in track:
                track[v.get("id")].append((t, float(v.get("speed")),
                                           v.get("lane").rsplit("_", 1)[0]))
    for vid in TEST:
        ti = trips.get(vid)
        if ti is None:
            print("%s: DID NOT ARRIVE" % vid)
            continue
        tr = track[vid]
        dt = tr[1][0] - tr[0][0] if len(tr) > 1 else 0.1
        vmax = max(s for _, s, _ in tr)
        fast = [s >= 25.0 for _, s, _ in tr]
        best = run = 0
        for f in fast:
            run = run + 1 if f else 0
            best = max(best, run)
        stops, moved, stopped_t = 0, True, 0.0
        for _, s, _ in tr:
            if s < 0.1:
                stopped_t += dt
                if moved:
                    stops += 1
                    moved = False
            elif s > 1.0:
                moved = True
        t_under = sum(dt for _, _, ln in tr if ln in under)
        print("%-19s depart %7.1f arrive %7.1f travel %6.1f s  length %6.0f m  "
              "vmax %5.1f km/h  >=90 km/h %5.0f s (longest %4.0f s)  "
              "under structures %4.1f s  stops %2d (stopped %5.0f s, waitingCount %s)" %
              (vid, float(ti.get("depart")), float(ti.get("arrival")),
               float(ti.get("duration")), float(ti.get("routeLength")), vmax * 3.6,
               sum(fast) * dt, best * dt, t_under, stops, stopped_t,
               ti.get("waitingCount")))
    print("outputs in", out)


if __name__ == "__main__":
    main()
