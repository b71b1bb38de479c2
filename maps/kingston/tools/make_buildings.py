#!/usr/bin/env python3
"""Generate building footprints for the Kingston map from the built SUMO network.

Usage: tools/make_buildings.py NET.xml OUT.poly.xml [--seed N]

Standard library only; deterministic for a given net and seed (default 42).

Output: a SUMO additional file of <poly type="building"> elements whose shapes are in
NET coordinates (x, y metres of kingston.net.xml, i.e. UTM zone 18N minus the net's
netOffset; the net's <location> element is copied in).  Every polygon is a closed
rectangle (first point repeated), counter-clockwise, with
    <param key="levels" value="N"/>       storeys above ground
    <param key="height" value="METRES"/>  4.5 m ground floor + 3.2 m per upper storey
    <param key="zone" value="downtown|residential|commercial|campus"/>

How footprints are placed.  Each directed edge carries a "frontage" param (set in
kingston.edg.xml) naming the land use on its right-hand side; "none" (water, highway,
open land) gets no buildings.  Along the right-most lane of every other edge the
script walks the street and drops rectangles aligned with it: frontage width, gap,
setback from the kerb and depth are drawn from per-zone ranges (downtown: narrow,
deep, almost continuous street walls close to the kerb; residential: detached houses;
commercial: large low boxes behind parking; campus: RMC halls).  A candidate is kept
only if
  * every lane centre line of the whole net (normal and internal lanes) is at least
    lane width / 2 + 2 m away (so the footprint is >= 2 m off the road surface and
    >= half the road width + 2 m from the street centre line),
  * it is at least 2 m away from every junction shape,
  * it is at least 1 m away from every building already placed;
otherwise it is retried once with 60 % of the depth, then dropped.
Storeys: downtown 2-12 (weighted towards 3-5) plus a few towers of 15-25 storeys
chosen among the largest downtown footprints; 1-3 storeys everywhere else.
A final pass re-checks every footprint (clearances, overlaps, area, simplicity) and
the script exits non-zero if any check fails.
"""

import math
import random
import sys
import xml.etree.ElementTree as ET

GROUND_FLOOR_M = 4.5
STOREY_M = 3.2
ROAD_CLEAR_M = 2.0        # footprint to road surface
JUNCTION_CLEAR_M = 2.0    # footprint to junction shape
BUILDING_GAP_M = 1.0      # footprint to footprint
CELL = 40.0               # spatial hash cell size (m)

# zone: (frontage width, gap, setback from kerb, depth, start/end skip) ranges in m
ZONES = {
    "downtown":    dict(width=(8, 22), gap=(1.0, 3.0), setback=(2.5, 4.0),
                        depth=(14, 32), skip=8),
    "residential": dict(width=(9, 15), gap=(5, 12), setback=(5, 9), depth=(8, 13),
                        skip=15),
    "commercial":  dict(width=(25, 70), gap=(12, 35), setback=(12, 35),
                        depth=(20, 45), skip=30),
    "campus":      dict(width=(20, 50), gap=(10, 25), setback=(6, 12), depth=(12, 22),
                        skip=15),
}
LEVELS = {
    "downtown":    [(2, 18), (3, 22), (4, 18), (5, 12), (6, 8), (7, 6), (8, 5), (9, 4),
                    (10, 3), (11, 2), (12, 2)],
    "residential": [(1, 35), (2, 50), (3, 15)],
    "commercial":  [(1, 60), (2, 30), (3, 10)],
    "campus":      [(1, 10), (2, 40), (3, 50)],
}
N_TOWERS = 6
TOWER_LEVELS = (15, 25)
COLORS = {"downtown": "170,150,130", "residential": "205,185,160",
          "commercial": "180,180,190", "campus": "160,120,100"}


# --------------------------------------------------------------------------- geometry
def seg_dist(p, a, b):
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def _orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def seg_intersect(a, b, c, d):
    d1, d2 = _orient(c, d, a), _orient(c, d, b)
    d3, d4 = _orient(a, b, c), _orient(a, b, d)
    return ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 * d2 != 0 \
        and d3 * d4 != 0


def seg_seg_dist(a, b, c, d):
    if seg_intersect(a, b, c, d):
        return 0.0
    return min(seg_dist(a, c, d), seg_dist(b, c, d), seg_dist(c, a, b), seg_dist(d, a, b))


def inside(p, poly):
    x, y = p
    res = False
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            res = not res
    return res


def edges_of(poly):
    return [(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]


def poly_line_dist(poly, line):
    """Distance between a closed polygon (area) and an open polyline."""
    if inside(line[0], poly):
        return 0.0
    best = float("inf")
    for a, b in edges_of(poly):
        for c, d in zip(line, line[1:]):
            best = min(best, seg_seg_dist(a, b, c, d))
            if best == 0.0:
                return 0.0
    return best


def poly_poly_dist(p, q):
    if inside(p[0], q) or inside(q[0], p):
        return 0.0
    best = float("inf")
    for a, b in edges_of(p):
        for c, d in edges_of(q):
            best = min(best, seg_seg_dist(a, b, c, d))
            if best == 0.0:
                return 0.0
    return best


def area(poly):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in edges_of(poly))


def simple(poly):
    es = edges_of(poly)
    n = len(es)
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue
            if seg_intersect(es[i][0], es[i][1], es[j][0], es[j][1]):
                return False
    return True


def bbox(pts, pad=0.0):
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    return (min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad)


class Grid:
    def __init__(self):
        self.cells = {}

    def _keys(self, bb):
        for i in range(int(math.floor(bb[0] / CELL)), int(math.floor(bb[2] / CELL)) + 1):
            for j in range(int(math.floor(bb[1] / CELL)), int(math.floor(bb[3] / CELL)) + 1):
                yield (i, j)

    def add(self, bb, item):
        for k in self._keys(bb):
            self.cells.setdefault(k, []).append(item)

    def query(self, bb):
        seen, out = set(), []
        for k in self._keys(bb):
            for it in self.cells.get(k, ()):
                if id(it) not in seen:
                    seen.add(id(it))
                    out.append(it)
        return out


# --------------------------------------------------------------------------- net
def parse_shape(s):
    return [tuple(float(v) for v in p.split(",")[:2]) for p in s.split()]


def load_net(path):
    root = ET.parse(path).getroot()
    loc = root.find("location")
    lanes, frontage_lanes, junctions = [], [], []
    for e in root.iter("edge"):
        params = {p.get("key"): p.get("value") for p in e.findall("param")}
        ls = e.findall("lane")
        for ln in ls:
            lanes.append(dict(shape=parse_shape(ln.get("shape")),
                              half=float(ln.get("width", "3.2")) / 2.0,
                              id=ln.get("id")))
        if e.get("function"):
            continue
        zone = params.get("frontage", "none")
        if zone in ZONES:
            l0 = min(ls, key=lambda ln: int(ln.get("index")))
            frontage_lanes.append(dict(edge=e.get("id"), zone=zone,
                                       shape=parse_shape(l0.get("shape")),
                                       half=float(l0.get("width", "3.2")) / 2.0))
    for j in root.iter("junction"):
        if j.get("type") == "internal" or not j.get("shape"):
            continue
        shp = parse_shape(j.get("shape"))
        if len(shp) >= 3:
            junctions.append(dict(id=j.get("id"), shape=shp))
    frontage_lanes.sort(key=lambda f: f["edge"])
    return loc, lanes, frontage_lanes, junctions


# --------------------------------------------------------------------------- placement
class World:
    def __init__(self, lanes, junctions):
        self.road = Grid()
        for ln in lanes:
            for a, b in zip(ln["shape"], ln["shape"][1:]):
                self.road.add(bbox([a, b], ln["half"] + ROAD_CLEAR_M),
                              ("lane", a, b, ln["half"], ln["id"]))
        for j in junctions:
            self.road.add(bbox(j["shape"], JUNCTION_CLEAR_M),
                          ("junction", j["shape"], j["id"]))
        self.bld = Grid()
        self.buildings = []

    def road_distances(self, poly):
        """(distance to the nearest lane surface, to the nearest junction shape)."""
        lane_d, junc_d = float("inf"), float("inf")
        for it in self.road.query(bbox(poly, 12.0)):
            if it[0] == "lane":
                lane_d = min(lane_d, poly_line_dist(poly, [it[1], it[2]]) - it[3])
            else:
                junc_d = min(junc_d, poly_poly_dist(poly, it[1]))
        return lane_d, junc_d

    def road_clearance(self, poly):
        """Smallest (distance - required) over nearby lanes and junctions."""
        lane_d, junc_d = self.road_distances(poly)
        return min(lane_d - ROAD_CLEAR_M, junc_d - JUNCTION_CLEAR_M)

    def building_clearance(self, poly):
        worst = float("inf")
        for b in self.bld.query(bbox(poly, BUILDING_GAP_M + 1.0)):
            worst = min(worst, poly_poly_dist(poly, b["shape"]) - BUILDING_GAP_M)
        return worst

    def ok(self, poly):
        return (area(poly) >= 20.0 and self.road_clearance(poly) >= 0.0
                and self.building_clearance(poly) >= 0.0)

    def add(self, poly, zone):
        b = dict(shape=poly, zone=zone)
        self.buildings.append(b)
        self.bld.add(bbox(poly), b)


def rect(p0, t, n, s, w, off, d):
    """Rectangle along direction t from station s to s+w, offset off..off+d along n."""
    pts = []
    for (a, b) in ((s, off), (s + w, off), (s + w, off + d), (s, off + d)):
        pts.append((round(p0[0] + a * t[0] + b * n[0], 2),
                    round(p0[1] + a * t[1] + b * n[1], 2)))
    if area(pts) < 0:
        pts.reverse()
    return pts


def place(world, fl, rng):
    z = ZONES[fl["zone"]]
    U = lambda r: rng.uniform(r[0], r[1])
    shape = fl["shape"]
    for a, b in zip(shape, shape[1:]):
        L = math.hypot(b[0] - a[0], b[1] - a[1])
        if L < z["skip"] * 2 + z["width"][0]:
            continue
        t = ((b[0] - a[0]) / L, (b[1] - a[1]) / L)
        n = (t[1], -t[0])                       # right-hand normal
        s = z["skip"] + U((0, z["gap"][1]))
        while True:
            w = U(z["width"])
            if s + w > L - z["skip"]:
                break
            off = fl["half"] + ROAD_CLEAR_M + U(z["setback"])
            d = U(z["depth"])
            for dd in (d, 0.6 * d):
                poly = rect(a, t, n, s, w, off, dd)
                if world.ok(poly):
                    world.add(poly, fl["zone"])
                    break
            s += w + U(z["gap"])


def pick_levels(rng, zone):
    table = LEVELS[zone]
    r = rng.uniform(0, sum(wt for _, wt in table))
    for lv, wt in table:
        r -= wt
        if r <= 0:
            return lv
    return table[-1][0]


def main():
    args = sys.argv[1:]
    seed = 42
    if "--seed" in args:
        k = args.index("--seed")
        seed = int(args[k + 1])
        del args[k:k + 2]
    net, out = args
    rng = random.Random(seed)
    loc, lanes, frontage_lanes, junctions = load_net(net)
    world = World(lanes, junctions)
    for fl in frontage_lanes:
        place(world, fl, rng)

    for b in world.buildings:
        b["levels"] = pick_levels(rng, b["zone"])
    # towers: among the largest downtown footprints, chosen at random
    dt = sorted((b for b in world.buildings if b["zone"] == "downtown"),
                key=lambda b: -area(b["shape"]))[:40]
    dt.sort(key=lambda b: (b["shape"][0][0], b["shape"][0][1]))
    for b in rng.sample(dt, min(N_TOWERS, len(dt))):
        b["levels"] = rng.randint(*TOWER_LEVELS)

    # independent final check
    bad = 0
    min_lane, min_junc, min_bld = float("inf"), float("inf"), float("inf")
    checker = World(lanes, junctions)
    for b in world.buildings:
        p = b["shape"]
        ld, jd = checker.road_distances(p)
        bc = checker.building_clearance(p) + BUILDING_GAP_M
        min_lane, min_junc, min_bld = min(min_lane, ld), min(min_junc, jd), min(min_bld, bc)
        if (ld < ROAD_CLEAR_M or jd < JUNCTION_CLEAR_M or bc < BUILDING_GAP_M
                or area(p) <= 0 or not simple(p)):
            bad += 1
        checker.add(p, b["zone"])
    if bad:
        sys.exit("make_buildings: %d footprints failed the final check" % bad)

    with open(out, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write("<!-- Kingston building footprints, generated by tools/make_buildings.py "
                "(seed %d) from kingston.net.xml; do not edit.\n"
                "     Shapes in net coordinates (m); height = %.1f m + %.1f m per storey "
                "above the first. -->\n" % (seed, GROUND_FLOOR_M, STOREY_M))
        f.write('<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">\n')
        f.write('    <location netOffset="%s" convBoundary="%s" origBoundary="%s" '
                'projParameter="%s"/>\n' % (loc.get("netOffset"), loc.get("convBoundary"),
                                            loc.get("origBoundary"),
                                            loc.get("projParameter")))
        for i, b in enumerate(world.buildings):
            p = b["shape"] + [b["shape"][0]]
            h = GROUND_FLOOR_M + STOREY_M * (b["levels"] - 1)
            f.write('    <poly id="bldg%05d" type="building" color="%s" fill="1" '
                    'layer="-1.00" shape="%s">\n' %
                    (i, COLORS[b["zone"]], " ".join("%.2f,%.2f" % q for q in p)))
            f.write('        <param key="height" value="%.1f"/>\n' % h)
            f.write('        <param key="levels" value="%d"/>\n' % b["levels"])
            f.write('        <param key="zone" value="%s"/>\n' % b["zone"])
            f.write("    </poly>\n")
        f.write("</additional>\n")

    zones = {}
    for b in world.buildings:
        zones.setdefault(b["zone"], []).append(b["levels"])
    print("make_buildings: %d footprints; min distance to a lane surface %.2f m, "
          "to a junction %.2f m, between buildings %.2f m" %
          (len(world.buildings), min_lane, min_junc, min_bld))
    for zn in sorted(zones):
        lv = zones[zn]
        print("  %-11s %5d  storeys %d-%d" % (zn, len(lv), min(lv), max(lv)))


if __name__ == "__main__":
    main()
