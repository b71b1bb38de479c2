#!/usr/bin/env python3
"""Validate route files against the net: exit 1 on the first class of error found.

Usage: tools/check_demand.py NET.xml ROUTES.rou.xml [ROUTES2.rou.xml ...]

Checks, per file: vehicles are sorted by depart time; every numeric attribute of
vType/vehicle/route elements is finite (no NaN or inf); every vehicle references a
known vType; every route edge exists in the net and each consecutive pair of edges is
joined by a connection of the net (so every route is connected).  Prints a summary.
"""

import math
import sys
import xml.etree.ElementTree as ET

NUMERIC = ("depart", "length", "minGap", "accel", "decel", "emergencyDecel", "sigma",
           "tau", "maxSpeed", "width")


def main():
    net = ET.parse(sys.argv[1]).getroot()
    edges = {e.get("id") for e in net.iter("edge") if not e.get("function")}
    conns = {(c.get("from"), c.get("to")) for c in net.iter("connection")}
    errors = []
    for path in sys.argv[2:]:
        root = ET.parse(path).getroot()
        vtypes = {t.get("id") for t in root.iter("vType")} | {"DEFAULT_VEHTYPE"}
        last, n, n_edges, unsorted = -math.inf, 0, 0, 0
        for el in root.iter():
            for k in NUMERIC:
                v = el.get(k)
                if v is None:
                    continue
                try:
                    x = float(v)
                except ValueError:
                    continue          # distributions such as normc(...) are not numbers
                if not math.isfinite(x):
                    errors.append("%s: %s %s=%s is not finite" %
                                  (path, el.get("id"), k, v))
        for veh in root.iter("vehicle"):
            n += 1
            vid, dep = veh.get("id"), float(veh.get("depart"))
            if dep < last:
                unsorted += 1
                errors.append("%s: vehicle %s departs at %.2f before %.2f" %
                              (path, vid, dep, last))
            last = dep
            if veh.get("type", "DEFAULT_VEHTYPE") not in vtypes:
                errors.append("%s: vehicle %s has unknown type" % (path, vid))
            route = veh.find("route")
            if route is None:
                errors.append("%s: vehicle %s has no embedded route" % (path, vid))
                continue
            r = route.get("edges").split()
            n_edges += len(r)
            for e in r:
                if e not in edges:
                    errors.append("%s: vehicle %s: unknown edge %s" % (path, vid, e))
            for a, b in zip(r, r[1:]):
                if (a, b) not in conns:
                    errors.append("%s: vehicle %s: no connection %s -> %s" %
                                  (path, vid, a, b))
        print("%s: %d vehicles, %d route edges, departs sorted %s, last depart %.1f s" %
              (path, n, n_edges, "no" if unsorted else "yes", last))
    if errors:
        for e in errors[:20]:
            print("ERROR", e)
        print("%d errors" % len(errors))
        sys.exit(1)
    print("check_demand: OK")


if __name__ == "__main__":
    main()
