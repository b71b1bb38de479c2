#!/usr/bin/env python3
"""Write routes/test_routes.rou.xml: the named drives of the equipped test vehicles.

Usage: tools/make_test_routes.py NET.xml OUT.rou.xml

Each test route is authored below as a start edge followed by waypoints (junction ids
or, prefixed with "edge:", edge ids that must be driven next).  Between consecutive
waypoints the route follows the fastest free-flow path (length / speed limit) over the
net's connections, so the edge lists stay valid when the net is rebuilt.  Routes may
revisit edges (loops).  Standard library only, deterministic.
"""

import heapq
import sys
import xml.etree.ElementTree as ET

VTYPE = ('    <vType id="test-car" vClass="passenger" length="4.70" width="1.85" '
         'minGap="2.50" accel="2.60" decel="4.50" emergencyDecel="9.00" '
         'sigma="0.30" tau="1.00" speedFactor="1.00" speedDev="0.00" maxSpeed="50.00" '
         'carFollowModel="Krauss" laneChangeModel="LC2013" color="1,0,0" '
         'guiShape="passenger/sedan"/>\n')

# id, depart (s), description, start edge, waypoints
ROUTES = [
    ("rmc-downtown-loop", 300,
     "RMC (Point Frederick) -> LaSalle Causeway -> serpentine through every downtown "
     "street (columns, then rows), Alfred St loop, two block loops -> causeway -> RMC",
     "rm2", ["rmc1", "rmc_g", "on_bk",
             # columns, alternately south and north
             "on_ea", "ki_ea", "ki_qu", "we_qu", "we_ws", "ba_ws", "ba_qu", "mo_qu",
             "sy_ws", "cl_ws", "cl_qu", "di_qu", "di_ws",
             # rows, alternately east and west
             "di_ea", "on_ea", "on_jo", "di_jo", "di_br", "on_br", "on_pr", "di_pr",
             # west of Division: Princess St, Alfred St, Johnson St; then Queen St
             "al_pr", "al_jo", "di_jo", "di_qu", "on_qu",
             # last loops: Ontario St, Johnson St, Bagot St, Queen St; Ontario St,
             # Earl St, King St, Queen St
             "on_jo", "ba_jo", "ba_qu", "on_qu", "on_ea", "ki_ea", "ki_qu", "on_qu",
             "on_bk",
             # back over the causeway to RMC
             "rmc_g", "rmc1", "rmc2"]),
    ("highway-run", 315,
     "RMC -> Highway 2 -> Highway 15 north (over Highway 401) -> Highway 401 "
     "westbound, Highway 15 to Gardiners Rd (10 km at 100 km/h) -> Gardiners Rd south "
     "(under Highway 401) -> Bath Rd -> Sir John A. Macdonald Blvd -> Highway 401 "
     "eastbound to Montreal St -> Montreal St -> Princess St, Division St, Johnson St "
     "-> causeway -> RMC",
     "rm3", ["rmc1", "rmc_g", "h15_j", "h15_rn", "edge:h15_wbi", "gar_he",
             "edge:gar_wbo", "gar_rs", "ga_ba", "sj_ba", "sja_rs", "edge:sja_ebi",
             "mon_hw", "edge:mon_ebo", "mon_rs", "mo_qu", "mo_pr", "di_pr", "di_jo",
             "on_jo", "on_bk", "rmc_g", "rmc1", "rmc2"]),
    ("west-end-arterials", 360,
     "Princess St from Ontario St to Gardiners Rd, then the west-end arterials: "
     "Gardiners Rd, Front Rd, Sir John A. Macdonald Blvd, Bath Rd, Centennial Dr, "
     "Princess St, John Counter Blvd, Montreal St, Queen St, Division St, "
     "Concession St, Portsmouth Ave, "
     "King St W, Alfred St, Johnson St back downtown",
     "pr1", ["di_pr", "ga_pr", "ga_ba", "ga_fr", "sj_kw", "sj_ba", "ce_ba", "ce_pr",
             "jc_pr", "sj_jc", "di_jc", "mo_jc", "mo_qu", "di_qu", "dn_co", "co_pr", "po_pr", "po_jo", "po_kw",
             "al_kw", "al_jo", "di_jo", "on_jo"]),
]


def load(net):
    root = ET.parse(net).getroot()
    edges, succ = {}, {}
    for e in root.iter("edge"):
        if e.get("function"):
            continue
        lane = e.find("lane")
        edges[e.get("id")] = dict(frm=e.get("from"), to=e.get("to"),
                                  t=float(lane.get("length")) / float(lane.get("speed")))
        succ[e.get("id")] = set()
    for c in root.iter("connection"):
        f, t = c.get("from"), c.get("to")
        if f in edges and t in edges:
            succ[f].add(t)
    return edges, {k: sorted(v) for k, v in succ.items()}


def shortest(edges, succ, start, goal):
    """Fastest edge sequence after `start` whose last edge satisfies goal(edge)."""
    dist, prev = {start: 0.0}, {}
    heap = [(0.0, start)]
    while heap:
        d, e = heapq.heappop(heap)
        if d > dist[e]:
            continue
        if e != start and goal(e):
            path = [e]
            while path[-1] in prev and prev[path[-1]] != start:
                path.append(prev[path[-1]])
            return list(reversed(path))
        for n in succ[e]:
            nd = d + edges[n]["t"]
            if nd < dist.get(n, float("inf")):
                dist[n], prev[n] = nd, e
                heapq.heappush(heap, (nd, n))
    raise SystemExit("no path from %s" % start)


def build(edges, succ, start, waypoints):
    route = [start]
    for w in waypoints:
        if w.startswith("edge:"):
            target = w[5:]
            if target not in edges:
                raise SystemExit("unknown edge " + target)
            route += shortest(edges, succ, route[-1], lambda e: e == target)
        else:
            if edges[route[-1]]["to"] == w:
                continue
            route += shortest(edges, succ, route[-1], lambda e, w=w: edges[e]["to"] == w)
    return route


def main():
    net, out = sys.argv[1], sys.argv[2]
    edges, succ = load(net)
    with open(out, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write("<!-- Test routes for the equipped vehicles. Generated by "
                "tools/make_test_routes.py from kingston.net.xml (build.sh); "
                "do not edit. -->\n")
        f.write('<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">\n')
        f.write(VTYPE)
        for vid, depart, desc, start, wps in sorted(ROUTES, key=lambda r: r[1]):
            r = build(edges, succ, start, wps)
            free = sum(edges[e]["t"] for e in r)
            f.write('    <vehicle id="%s" type="test-car" depart="%.2f" departLane="best" '
                    'departSpeed="0.00">\n' % (vid, depart))
            f.write('        <route edges="%s"/>\n' % " ".join(r))
            f.write('        <param key="description" value="%s"/>\n' % desc)
            f.write("    </vehicle>\n")
            print("%-20s %4d edges, free-flow %6.0f s" % (vid, len(r), free))
        f.write("</routes>\n")


if __name__ == "__main__":
    main()
