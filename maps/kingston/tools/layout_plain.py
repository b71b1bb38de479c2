#!/usr/bin/env python3
"""Authoring aid that lays out the Kingston plain-XML network sources.

Writes ../kingston.nod.xml, ../kingston.edg.xml and ../kingston.con.xml (standard
library only, deterministic, no randomness).  build.sh does NOT run this script: the
plain XML files are the network sources that netconvert reads, and they may be edited
by hand.  Re-running this script overwrites such hand edits, so only do it when you
change the layout here on purpose (then run build.sh and review `git diff`).

Geometry.  Everything is laid out in a local east/north frame in metres around
Princess St & Ontario St (44.2314 N, 76.4800 W) and written as WGS84 lon/lat
(x=lon, y=lat, optional z in metres above the surrounding ground) with 7 decimals.
netconvert --proj.utm projects the nodes to UTM zone 18N.  The downtown grid follows
the real street orientation: Princess St runs at bearing 298 deg (WNW), the cross
streets (Ontario, King, ... Division) at bearing 28 deg (NNE).  Positions outside
downtown are approximate real coordinates of the junctions.

Edge ids: a street code plus a 1-based segment number, e.g. "pr3" is the third
segment of Princess St in its forward direction and "-pr3" the opposite direction.
Forward is the order in which a street's junctions are listed below: NE-bound for the
downtown cross streets, NW-bound (away from the lake) for the streets parallel to
Princess St, westbound for King St W / Front Rd / Bath Rd, northbound for the N-S
arterials, eastbound for Highway 401 ("hw"), Highway 2 and John Counter Blvd.  Ramps
are "<interchange>_ebo/_ebi/_wbo/_wbi" (eastbound off/on, westbound off/on).

Junction types: traffic_light (static) on the main downtown streets, the arterial
crossings and the ramp terminals; allway_stop at minor four-way downtown crossings;
priority everywhere else (no right-before-left, which Ontario does not use).

Edge params written here:
  frontage          land use on the right-hand side of the edge, read by
                    tools/make_buildings.py: downtown | residential | commercial |
                    campus | none
  structure         underpass | bridge | causeway (absent: open road at grade)
  structure.length  length in metres of the covered (underpass) or elevated portion
  structure.over    for an underpass: what passes overhead
  structure.under   for a bridge: what passes underneath
"""

import math
import os

LAT0, LON0 = 44.2314, -76.4800
_phi = math.radians(LAT0)
M_LAT = 111132.95 - 559.82 * math.cos(2 * _phi) + 1.175 * math.cos(4 * _phi)
M_LON = 111412.84 * math.cos(_phi) - 93.5 * math.cos(3 * _phi)

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)


def enu(lat, lon):
    return ((lon - LON0) * M_LON, (lat - LAT0) * M_LAT)


def geo(x, y):
    return (LON0 + x / M_LON, LAT0 + y / M_LAT)


# Downtown grid frame: u along Princess St (bearing 298), v along King St (bearing 28).
_bu, _bv = math.radians(298.0), math.radians(28.0)
U = (math.sin(_bu), math.cos(_bu))
V = (math.sin(_bv), math.cos(_bv))


def grid(u, v):
    return (u * U[0] + v * V[0], u * U[1] + v * V[1])


def kmh(v):
    return round(v / 3.6, 2)


nodes = {}   # id -> dict(x, y, z, type)
edges = []   # list of dicts
edge_by_pair = {}
connections = []


def node(nid, xy, z=0.0, tls=False, jtype=None):
    if nid in nodes:
        raise SystemExit("duplicate node " + nid)
    nodes[nid] = dict(x=xy[0], y=xy[1], z=z, tls=tls, jtype=jtype)
    return nid


def ll(nid, lat, lon, z=0.0, tls=False):
    return node(nid, enu(lat, lon), z, tls)


def add_edge(eid, a, b, name, speed_kmh, lanes, prio, width, frontage=None,
             shape=None, params=None):
    e = dict(id=eid, frm=a, to=b, name=name, speed=kmh(speed_kmh), lanes=lanes,
             prio=prio, width=width, shape=shape, params=dict(params or {}))
    if frontage:
        e["params"]["frontage"] = frontage
    edges.append(e)
    edge_by_pair[(a, b)] = e
    return e


def street(code, nodelist, name, speed, lanes, prio, width, front_fwd, front_rev,
           oneway=False, start=1, seg=None):
    """Two-way street through nodelist; seg(i, a, b) may return overrides."""
    ids = []
    for i in range(len(nodelist) - 1):
        a, b = nodelist[i], nodelist[i + 1]
        k = start + i
        attrs = dict(name=name, speed_kmh=speed, lanes=lanes, prio=prio, width=width,
                     ff=front_fwd, fr=front_rev, params={}, shape=None)
        if seg:
            attrs.update(seg(i, a, b) or {})
        eid = "%s%d" % (code, k)
        add_edge(eid, a, b, attrs["name"], attrs["speed_kmh"], attrs["lanes"],
                 attrs["prio"], attrs["width"], attrs["ff"], attrs["shape"],
                 attrs["params"])
        if not oneway:
            shp = list(reversed(attrs["shape"])) if attrs["shape"] else None
            add_edge("-" + eid, b, a, attrs["name"], attrs["speed_kmh"],
                     attrs["lanes"], attrs["prio"], attrs["width"], attrs["fr"], shp,
                     attrs["params"])
        ids.append(eid)
    return ids


# ---------------------------------------------------------------------------
# Downtown grid
# ---------------------------------------------------------------------------
COLS = [("on", 0.0), ("ki", 115.0), ("we", 230.0), ("ba", 345.0), ("mo", 460.0),
        ("cl", 620.0), ("di", 780.0)]
ROWS = [("qu", 115.0), ("pr", 0.0), ("br", -105.0), ("jo", -215.0), ("ea", -420.0),
        ("ws", -540.0)]
MAJOR = {"on", "ki", "di", "pr", "jo"}


def gid(c, r):
    if c == "mo" and r in ("br", "jo", "ea", "ws"):
        return "sy_" + r          # Sydenham St south of Princess, Montreal St north
    return c + "_" + r


for c, u in COLS:
    for r, v in ROWS:
        if r == "ws" and c == "on":
            continue              # Ontario St ends at Earl St
        corner = (c, r) in (("on", "ea"), ("di", "ws"))   # L-shaped corners
        tls = not corner and (c in MAJOR or r in MAJOR or
                              (c, r) in (("ba", "br"), ("ba", "ea")))
        # minor x minor four-way crossings are all-way stops (as in Ontario); all
        # other unsignalised junctions are priority junctions (no right-before-left)
        four_way = r in ("br", "ea") and not corner
        node(gid(c, r), grid(u, v), tls=tls,
             jtype=None if tls else ("allway_stop" if four_way else "priority"))
node("on_bk", grid(0.0, 235.0), tls=True)   # Ontario St / Place d'Armes, causeway

col_nodes = lambda c, rows: [gid(c, r) for r in rows]
S2N = ["ws", "ea", "jo", "br", "pr", "qu"]

street("on", ["on_ea", "on_jo", "on_br", "on_pr", "on_qu", "on_bk"], "Ontario Street",
       50, 2, 8, 3.2, "none", "downtown")
street("ki", col_nodes("ki", S2N), "King Street East", 50, 2, 8, 3.2, "downtown",
       "downtown")
street("we", col_nodes("we", S2N), "Wellington Street", 40, 1, 6, 3.2, "downtown",
       "downtown")
street("ba", col_nodes("ba", S2N), "Bagot Street", 40, 1, 6, 3.2, "downtown",
       "downtown")
street("sy", col_nodes("mo", S2N[:5]), "Sydenham Street", 40, 1, 6, 3.2, "downtown",
       "downtown")
street("cl", col_nodes("cl", S2N), "Clergy Street", 40, 1, 5, 3.2, "downtown",
       "downtown")

W2 = [c for c, _ in COLS]
street("qu", [gid(c, "qu") for c in W2], "Queen Street", 40, 1, 6, 3.2, "downtown",
       "downtown")
street("br", [gid(c, "br") for c in W2], "Brock Street", 40, 1, 6, 3.2, "downtown",
       "downtown")
street("ea", [gid(c, "ea") for c in W2], "Earl Street", 40, 1, 5, 3.2, "downtown",
       "downtown")
street("ws", [gid(c, "ws") for c in W2[1:]], "West Street", 40, 1, 5, 3.2, "downtown",
       "downtown")

# ---------------------------------------------------------------------------
# West end, arterials
# ---------------------------------------------------------------------------
node("al_pr", grid(1200.0, 0.0), tls=True)
node("al_jo", grid(1200.0, -215.0), tls=True)
KW_BEND = enu(44.2250, -76.4890)               # King St W bends at Murney Tower
ll("al_kw", 44.2240, -76.5026, tls=True)
ll("po_kw", 44.2252, -76.5110, tls=True)
ll("sj_kw", 44.2285, -76.5215, tls=True)
ll("ga_fr", 44.2330, -76.5620)
ll("fr_w", 44.2360, -76.5950)
ll("po_jo", 44.2385, -76.5100, tls=True)
ll("sj_ba", 44.2405, -76.5175, tls=True)
ll("ce_ba", 44.2425, -76.5460, tls=True)
ll("ga_ba", 44.2445, -76.5640, tls=True)
ll("bt_w", 44.2440, -76.5950)
ll("co_pr", 44.2397, -76.5045, tls=True)
ll("po_pr", 44.2410, -76.5090, tls=True)
ll("sj_pr", 44.2445, -76.5180, tls=True)
ll("jc_pr", 44.2492, -76.5380, tls=True)
ll("ce_pr", 44.2520, -76.5510, tls=True)
ll("ga_pr", 44.2555, -76.5670, tls=True)
ll("pr_w", 44.2580, -76.5960)
ll("sj_jc", 44.2530, -76.5290, tls=True)
ll("dn_co", 44.2420, -76.4914, tls=True)
ll("di_jc", 44.2540, -76.4979, tls=True)
ll("mo_jc", 44.2555, -76.4850, tls=True)

# ---------------------------------------------------------------------------
# Highway 2, LaSalle Causeway, RMC, Highway 15
# ---------------------------------------------------------------------------
ll("cw_a", 44.23345, -76.4770)
ll("cw_b", 44.23345, -76.4764)
ll("cw_e", 44.2331, -76.4722)
ll("rmc_g", 44.2330, -76.4690)
ll("h15_j", 44.2362, -76.4570, tls=True)
ll("h2_e", 44.2380, -76.4420)
ll("rmc1", 44.2312, -76.4684)
ll("rmc2", 44.2293, -76.4697)
ll("rmc3", 44.2276, -76.4676)
ll("rmc4", 44.2295, -76.4662)
ll("h15a", 44.2480, -76.4540)
ll("h15b", 44.2620, -76.4490)

# ---------------------------------------------------------------------------
# Highway 401 with diamond interchanges
# ---------------------------------------------------------------------------
HWY_KMH, HWY_W, RAMP_W = 100, 3.75, 4.0
BRIDGE_Z = 7.0


def on401(lon):
    """Highway 401 is laid out as a straight line through Kingston (WSW-ENE)."""
    return (44.2650 + (lon + 76.5700) * 0.076, lon)


IC = [  # code, road name, crossing lat/lon, north fringe lat/lon, highway on top?, tls
    ("gar", "Gardiners Road", on401(-76.5700), (44.2720, -76.5705), True, True),
    ("sja", "Sir John A. Macdonald Boulevard", on401(-76.5440), (44.2720, -76.5445),
     True, True),
    ("div", "Division Street", on401(-76.5045), (44.2750, -76.5062), True, True),
    ("mon", "Montreal Street", on401(-76.4855), (44.2770, -76.4857), True, True),
    ("h15", "Highway 15", on401(-76.4450), (44.2810, -76.4440), False, False),
]
W401, E401 = on401(-76.5960), on401(-76.4350)
ll("w401", *W401)
ll("e401", *E401)
ll("crb_w", *on401(-76.4712))      # Highway 401 bridge over the Cataraqui River
ll("crb_e", *on401(-76.4688))

ic_info = {}


def unit(a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = math.hypot(dx, dy)
    return (dx / n, dy / n)


hwy_pts = [enu(*ic[2]) for ic in IC]
for k, (code, rname, cll, nll, hwy_top, tls) in enumerate(IC):
    C = enu(*cll)
    prev = enu(*W401) if k == 0 else hwy_pts[k - 1]
    nxt = enu(*E401) if k == len(IC) - 1 else hwy_pts[k + 1]
    eh = unit(prev, nxt)
    nh = (-eh[1], eh[0])                # left normal of eastbound = north side
    ll(code + "_n", *nll)               # north fringe of the crossing road
    er = unit(C, enu(*nll))             # crossing road direction, towards north

    def P(a, b=0.0, C=C, eh=eh, nh=nh):  # along highway (a), towards north (b)
        return (C[0] + a * eh[0] + b * nh[0], C[1] + a * eh[1] + b * nh[1])

    def R(s, C=C, er=er):               # along the crossing road
        return (C[0] + s * er[0], C[1] + s * er[1])

    node(code + "_hww", P(-620))
    node(code + "_hw", P(-380))
    node(code + "_he", P(380))
    node(code + "_hee", P(620))
    node(code + "_rs", R(-170), tls=tls)
    node(code + "_rn", R(170), tls=tls)
    if hwy_top:
        node(code + "_bw", P(-45), z=BRIDGE_Z)
        node(code + "_be", P(45), z=BRIDGE_Z)
        node(code + "_us", R(-20))
        node(code + "_un", R(20))
        hwy_chain = [code + s for s in ("_hww", "_hw", "_bw", "_be", "_he", "_hee")]
        road_chain = [code + s for s in ("_rs", "_us", "_un", "_rn")]
    else:
        node(code + "_uw", P(-20))
        node(code + "_ue", P(20))
        node(code + "_bs", R(-40), z=BRIDGE_Z)
        node(code + "_bn", R(40), z=BRIDGE_Z)
        hwy_chain = [code + s for s in ("_hww", "_hw", "_uw", "_ue", "_he", "_hee")]
        road_chain = [code + s for s in ("_rs", "_bs", "_bn", "_rn")]
    ic_info[code] = dict(name=rname, hwy=hwy_chain, road=road_chain, top=hwy_top, P=P,
                         R=R)

hw_nodes = ["w401"]
for code, *_ in IC:
    hw_nodes += ic_info[code]["hwy"]
    if code == "mon":
        hw_nodes += ["crb_w", "crb_e"]
hw_nodes.append("e401")

structures = {}   # (a, b) -> params, applied to both directions


def mark(a, b, **kw):
    structures[(a, b)] = {k.replace("_", "."): str(v) for k, v in kw.items()}


for code, info in ic_info.items():
    h, r = info["hwy"], info["road"]
    if info["top"]:
        mark(h[2], h[3], structure="bridge", structure_length=90,
             structure_under=info["name"])
        mark(r[1], r[2], structure="underpass", structure_length=40,
             structure_over="Highway 401")
    else:
        mark(h[2], h[3], structure="underpass", structure_length=40,
             structure_over=info["name"] + " bridge")
        mark(r[1], r[2], structure="bridge", structure_length=80,
             structure_under="Highway 401")
mark("crb_w", "crb_e", structure="bridge", structure_length=195,
     structure_under="Cataraqui River")


for i in range(len(hw_nodes) - 1):
    a, b = hw_nodes[i], hw_nodes[i + 1]
    p = dict(structures.get((a, b), {}))
    eb_lanes = 3 if (a.endswith("_he") and b.endswith("_hee")) else 2
    wb_lanes = 3 if (a.endswith("_hww") and b.endswith("_hw")) else 2
    eid = "hw%d" % (i + 1)
    add_edge(eid, a, b, "Highway 401", HWY_KMH, eb_lanes, 13, HWY_W, "none", None, p)
    add_edge("-" + eid, b, a, "Highway 401", HWY_KMH, wb_lanes, 13, HWY_W, "none", None,
             p)

# ramps
for code, info in ic_info.items():
    P, h, r = info["P"], info["hwy"], info["road"]
    hw, he, rs, rn = h[1], h[4], r[0], r[3]

    def shp(a, b, pts):
        pa = (nodes[a]["x"], nodes[a]["y"])
        pb = (nodes[b]["x"], nodes[b]["y"])
        return [pa] + pts + [pb]

    nm = "Highway 401 ramp (%s)" % info["name"]
    add_edge(code + "_ebo", hw, rs, nm, 50, 1, 7, RAMP_W, "none",
             shp(hw, rs, [P(-240, -22), P(-110, -95)]))
    add_edge(code + "_ebi", rs, he, nm, 50, 1, 7, RAMP_W, "none",
             shp(rs, he, [P(110, -95), P(240, -22)]))
    add_edge(code + "_wbo", he, rn, nm, 50, 1, 7, RAMP_W, "none",
             shp(he, rn, [P(240, 22), P(110, 95)]))
    add_edge(code + "_wbi", rn, hw, nm, 50, 1, 7, RAMP_W, "none",
             shp(rn, hw, [P(-110, 95), P(-240, 22)]))


def hwid(a, b):
    return edge_by_pair[(a, b)]["id"]


def conn(a, b, c, fl, tl):
    connections.append((hwid(a, b), hwid(b, c), fl, tl))


for i, (code, info) in enumerate(ic_info.items()):
    hww, hw, x1, x2, he, hee = info["hwy"]
    k = hw_nodes.index(hww)
    west, east = hw_nodes[k - 1], hw_nodes[k + 6]
    rs, rn = info["road"][0], info["road"][3]
    # EB: diverge at hw, merge at he, lane drop at hee
    conn(west, hww, hw, 0, 0); conn(west, hww, hw, 1, 1)
    conn(hww, hw, rs, 0, 0); conn(hww, hw, x1, 0, 0); conn(hww, hw, x1, 1, 1)
    conn(x2, he, hee, 0, 1); conn(x2, he, hee, 1, 2); conn(rs, he, hee, 0, 0)
    conn(he, hee, east, 1, 0); conn(he, hee, east, 2, 1)
    # WB: diverge at he, merge at hw, lane drop at hww
    conn(east, hee, he, 0, 0); conn(east, hee, he, 1, 1)
    conn(hee, he, rn, 0, 0); conn(hee, he, x2, 0, 0); conn(hee, he, x2, 1, 1)
    conn(x1, hw, hww, 0, 1); conn(x1, hw, hww, 1, 2); conn(rn, hw, hww, 0, 0)
    conn(hw, hww, west, 1, 0); conn(hw, hww, west, 2, 1)


def bezier(a, ctrl, b, n=10):
    """Quadratic Bezier from node a via control point ctrl to node b (ENU points)."""
    pa, pb = (nodes[a]["x"], nodes[a]["y"]), (nodes[b]["x"], nodes[b]["y"])
    pts = []
    for k in range(n + 1):
        t = k / n
        pts.append(((1 - t) ** 2 * pa[0] + 2 * t * (1 - t) * ctrl[0] + t * t * pb[0],
                    (1 - t) ** 2 * pa[1] + 2 * t * (1 - t) * ctrl[1] + t * t * pb[1]))
    return pts


def structure_seg(i, a, b):
    p = structures.get((a, b))
    return {"params": dict(p)} if p else None


def road_with_ic(code, pre, post):
    return pre + ic_info[code]["road"] + post


# Princess St: downtown (1 lane each way), west of Division 2 lanes, 60 then 70 km/h
PR = [gid(c, "pr") for c in W2] + ["al_pr", "co_pr", "po_pr", "sj_pr", "jc_pr",
                                   "ce_pr", "ga_pr", "pr_w"]


def pr_seg(i, a, b):
    if i < 6:
        return None
    fr = "commercial" if i >= 9 else "residential"
    return dict(speed_kmh=60 if i < 9 else 70, lanes=2, prio=10, width=3.5, ff=fr, fr=fr)


street("pr", PR, "Princess Street", 50, 1, 9, 3.2, "downtown", "downtown", seg=pr_seg)

JO = [gid(c, "jo") for c in W2] + ["al_jo", "po_jo"]


def jo_seg(i, a, b):
    if i < 6:
        return None
    return dict(speed_kmh=50, ff="residential", fr="residential")


street("jo", JO, "Johnson Street", 50, 1, 7, 3.2, "downtown", "downtown", seg=jo_seg)
street("bt", ["po_jo", "sj_ba", "ce_ba", "ga_ba", "bt_w"], "Bath Road", 60, 2, 9, 3.5,
       "residential", "residential",
       seg=lambda i, a, b: dict(ff="commercial", fr="commercial") if i in (1, 2) else None)
street("kw", ["ki_ws", "al_kw", "po_kw", "sj_kw"], "King Street West", 50, 1,
       8, 3.3, "residential", "none",
       seg=lambda i, a, b: {"shape": bezier(a, KW_BEND, b)} if i == 0 else None)
street("fr", ["sj_kw", "ga_fr", "fr_w"], "Front Road", 60, 1, 7, 3.3, "residential",
       "none")
street("al", ["al_kw", "al_jo", "al_pr"], "Alfred Street", 40, 1, 5, 3.2, "residential",
       "residential")
street("po", ["po_kw", "po_jo", "po_pr"], "Portsmouth Avenue", 50, 1, 7, 3.3,
       "residential", "residential")
street("ce", ["ce_ba", "ce_pr"], "Centennial Drive", 50, 1, 6, 3.3, "residential",
       "residential")
street("co", ["dn_co", "co_pr"], "Concession Street", 50, 1, 7, 3.3, "residential",
       "residential")
def sj_seg(i, a, b):
    o = dict(structure_seg(i, a, b) or {})
    if i >= 3:
        o.update(ff="none", fr="none")
    if i == 3:   # curve from the NW-running boulevard into the N-S interchange
        rs, er = nodes["sja_rs"], ic_info["sja"]["R"](1.0)
        C = ic_info["sja"]["R"](0.0)
        d = (er[0] - C[0], er[1] - C[1])
        o["shape"] = bezier(a, (rs["x"] - 600 * d[0], rs["y"] - 600 * d[1]), b)
    return o


street("sj", road_with_ic("sja", ["sj_kw", "sj_ba", "sj_pr", "sj_jc"], ["sja_n"]),
       "Sir John A. Macdonald Boulevard", 70, 2, 10, 3.5, "commercial", "commercial",
       seg=sj_seg)
street("jc", ["jc_pr", "sj_jc", "di_jc", "mo_jc"], "John Counter Boulevard", 60, 2, 9,
       3.5, "commercial", "residential")
street("ga", road_with_ic("gar", ["ga_fr", "ga_ba", "ga_pr"], ["gar_n"]),
       "Gardiners Road", 60, 2, 9, 3.5, "commercial", "commercial",
       seg=lambda i, a, b: dict(structure_seg(i, a, b) or {},
                                **({"ff": "none", "fr": "none"} if i >= 2 else {})))
DI = [gid("di", r) for r in S2N] + ["dn_co", "di_jc"] + ic_info["div"]["road"] + ["div_n"]


def di_seg(i, a, b):
    o = dict(structure_seg(i, a, b) or {})
    if i >= 5:
        o.update(speed_kmh=60, width=3.5, prio=10, ff="residential", fr="residential")
    if i >= 7:
        o.update(ff="none", fr="none")
    return o


street("di", DI, "Division Street", 50, 2, 9, 3.2, "downtown", "downtown", seg=di_seg)
MO = [gid("mo", r) for r in ("pr", "qu")] + ["mo_jc"] + ic_info["mon"]["road"] + ["mon_n"]


def mo_seg(i, a, b):
    o = dict(structure_seg(i, a, b) or {})
    if i >= 1:
        o.update(speed_kmh=60, lanes=2, width=3.5, prio=9, ff="residential",
                 fr="residential")
    if i >= 2:
        o.update(ff="none", fr="none")
    return o


street("mo", MO, "Montreal Street", 50, 1, 8, 3.2, "downtown", "downtown", seg=mo_seg)


def h2_seg(i, a, b):
    if i < 3:
        o = dict(name="LaSalle Causeway", speed_kmh=50, ff="none", fr="none",
                 params={"structure": "causeway", "structure.length": "0"})
        if (a, b) == ("cw_a", "cw_b"):
            o["params"] = {"structure": "bridge", "structure.length": "48",
                           "structure.under": "Cataraqui River (bascule span)"}
        return o
    if i == 3:
        return dict(ff="campus", fr="none")
    if i == 5:
        return dict(speed_kmh=80, ff="residential", fr="residential")
    return None


street("h2", ["on_bk", "cw_a", "cw_b", "cw_e", "rmc_g", "h15_j", "h2_e"], "Highway 2",
       60, 1, 9, 3.5, "residential", "residential", seg=h2_seg)
street("rg", ["rmc_g", "rmc1"], "Royal Military College Gate Road", 30, 1, 4, 3.2,
       "campus", "campus")
street("rm", ["rmc1", "rmc2", "rmc3", "rmc4", "rmc1"], "Point Frederick Drive", 30, 1,
       3, 3.2, "campus", "campus")
street("hs", road_with_ic("h15", ["h15_j", "h15a", "h15b"], ["h15_n"]), "Highway 15",
       80, 1, 9, 3.6, "none", "none", seg=structure_seg)

# fix the causeway's structure.length: length of the landfill portions in metres
for e in edges:
    if e["params"].get("structure") == "causeway":
        a, b = nodes[e["frm"]], nodes[e["to"]]
        e["params"]["structure.length"] = "%d" % round(math.hypot(a["x"] - b["x"],
                                                                  a["y"] - b["y"]))

# ---------------------------------------------------------------------------
# output
# ---------------------------------------------------------------------------


def fmt_geo(x, y, z=None):
    lon, lat = geo(x, y)
    s = "%.7f,%.7f" % (lon, lat)
    return s if z is None else s + ",%.2f" % z


HEADER = ("<!-- Kingston, Ontario-like network, SUMO plain XML, WGS84 lon/lat "
          "(x=lon y=lat z=m).\n     Laid out by tools/layout_plain.py; see README.md. -->\n")

JUNCTION_RADIUS = {"ce_pr": 12.0, "mo_qu": 12.0, "sj_pr": 4.0}

with open(os.path.join(OUT, "kingston.nod.xml"), "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
    f.write('<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">\n')
    for nid, n in nodes.items():
        lon, lat = geo(n["x"], n["y"])
        z = ' z="%.2f"' % n["z"] if n["z"] else ""
        t = ' type="traffic_light" tlType="static"' if n["tls"] else (
            ' type="%s"' % n["jtype"] if n["jtype"] else "")
        # Wider corners where the default 7 m radius makes turns SUMO drives at the turn-speed
        # limit too tight for a car (truth yaw rate); sj_pr keeps 4 m so its signal plan fits
        # the 90 s cycle.
        rad = JUNCTION_RADIUS.get(nid, 12.0 if nid.endswith(("_rn", "_rs")) else None)
        r = ' radius="%g"' % rad if rad else ""
        f.write('    <node id="%s" x="%.7f" y="%.7f"%s%s%s/>\n' % (nid, lon, lat, z, t, r))
    f.write("</nodes>\n")

with open(os.path.join(OUT, "kingston.edg.xml"), "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
    f.write('<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">\n')
    for e in edges:
        shape = ""
        if e["shape"]:
            shape = ' shape="%s"' % " ".join(fmt_geo(p[0], p[1]) for p in e["shape"])
        f.write('    <edge id="%s" from="%s" to="%s" name="%s" priority="%d" '
                'numLanes="%d" speed="%.2f" width="%.2f"%s' %
                (e["id"], e["frm"], e["to"], e["name"], e["prio"], e["lanes"],
                 e["speed"], e["width"], shape))
        if e["params"]:
            f.write(">\n")
            for k in sorted(e["params"]):
                f.write('        <param key="%s" value="%s"/>\n' % (k, e["params"][k]))
            f.write("    </edge>\n")
        else:
            f.write("/>\n")
    f.write("</edges>\n")

with open(os.path.join(OUT, "kingston.con.xml"), "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    f.write("<!-- Highway 401 lane connections: off-ramps leave from the right lane, "
            "on-ramps feed a\n     240 m acceleration lane (lane 0 of the 3-lane edge) "
            "that ends without a connection. -->\n")
    f.write('<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
            'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">\n')
    for fe, te, fl, tl in connections:
        f.write('    <connection from="%s" to="%s" fromLane="%d" toLane="%d"/>\n' %
                (fe, te, fl, tl))
    f.write("    <!-- Centennial Dr meets Princess St at an acute angle: the 127 degree right "
            "turn is taken slowly. -->\n")
    f.write('    <connection from="ce1" to="-pr12" fromLane="0" toLane="0" speed="5.00"/>\n')
    f.write("</connections>\n")

print("nodes %d, edges %d, connections %d, tls nodes %d" %
      (len(nodes), len(edges), len(connections), sum(n["tls"] for n in nodes.values())))
