// Zone rules (tunnel, underpass, deep_canyon, jammer, visible) of the outage schedule, and how
// the receiver applies them: exactly within each zone's bounds, without changing the number of
// draws (a receiver or satellite outside every zone sees bit-identical measurements with and
// without the zones), and each effect against its formula.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/outage_schedule.hpp"
#include "sumonav/sensors/tracking_noise.hpp"

namespace sumonav::sensors {
namespace {

using units::deg_to_rad;

const Geodetic kOrigin{deg_to_rad(44.2312), deg_to_rad(-76.4860), 80.0};
const GpsTime kStart = gps_from_utc(UtcTime{2021, 6, 16, 14, 0, 0.0});

GnssConstellation nominal() {
  GnssConstellation c;
  c.gps = nominal_gps_constellation(kStart);
  c.ion_alpha = default_ion_alpha();
  c.ion_beta = default_ion_beta();
  c.source = "nominal-gps";
  return c;
}

const maps::NetProjection& projection() {
  static const maps::NetProjection p = maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin);
  return p;
}

// The antenna at network point (x, y) at time t, moving east at v_east.
TruthSample at(double x_m, double y_m, double t_s, double v_east = 0.0) {
  TruthSample s;
  s.t_s = t_s;
  s.position = projection().to_geodetic(x_m, y_m, kOrigin.h_m);
  s.v_enu = Eigen::Vector3d(v_east, 0.0, 0.0);
  return s;
}

std::vector<Eigen::Vector2d> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

OutageZone zone(const std::string& name, ZoneRule rule, std::vector<Eigen::Vector2d> polygon) {
  OutageZone z;
  z.name = name;
  z.rule = rule;
  z.polygon_m = std::move(polygon);
  z.visible = kNoVisibleLimit;
  return z;
}

std::map<int, GnssSatObservation> by_prn(const GnssEpoch& e) {
  std::map<int, GnssSatObservation> out;
  for (const GnssSatObservation& o : e.observations) out[o.prn] = o;
  return out;
}

std::map<int, NotReceivedReason> missing_by_prn(const GnssEpoch& e) {
  std::map<int, NotReceivedReason> out;
  for (const GnssSatMissing& m : e.missing) out[m.prn] = m.reason;
  return out;
}

void expect_same_observation(const GnssSatObservation& a, const GnssSatObservation& b) {
  EXPECT_EQ(a.prn, b.prn);
  EXPECT_EQ(a.pseudorange_m, b.pseudorange_m) << "PRN " << a.prn;
  EXPECT_EQ(a.pseudorange_rate_mps, b.pseudorange_rate_mps) << "PRN " << a.prn;
  EXPECT_EQ(a.cn0_dbhz, b.cn0_dbhz) << "PRN " << a.prn;
  EXPECT_EQ(a.sigma_m, b.sigma_m) << "PRN " << a.prn;
  EXPECT_EQ(a.sigma_rate_mps, b.sigma_rate_mps) << "PRN " << a.prn;
  EXPECT_EQ(a.true_error_m, b.true_error_m) << "PRN " << a.prn;
  EXPECT_EQ(a.true_rate_error_mps, b.true_rate_error_mps) << "PRN " << a.prn;
  EXPECT_EQ(a.nlos_delay_m, b.nlos_delay_m) << "PRN " << a.prn;
  EXPECT_EQ(a.path, b.path) << "PRN " << a.prn;
}

// Bit for bit: observations, labels, fix and clock.
void expect_same_epoch(const GnssEpoch& a, const GnssEpoch& b) {
  ASSERT_EQ(a.observations.size(), b.observations.size()) << "t = " << a.t_s;
  for (std::size_t i = 0; i < a.observations.size(); ++i) expect_same_observation(a.observations[i], b.observations[i]);
  ASSERT_EQ(a.missing.size(), b.missing.size()) << "t = " << a.t_s;
  for (std::size_t i = 0; i < a.missing.size(); ++i) {
    EXPECT_EQ(a.missing[i].prn, b.missing[i].prn);
    EXPECT_EQ(a.missing[i].reason, b.missing[i].reason);
  }
  // The fix's least squares starts from the previous fix, which differs after a zone took
  // the fix away: equal measurements give the same fix to the solver's convergence.
  EXPECT_EQ(a.fix.valid, b.fix.valid);
  if (a.fix.valid && b.fix.valid) {
    EXPECT_LT((geodetic_to_ecef(a.fix.position) - geodetic_to_ecef(b.fix.position)).norm(), 1e-6) << "t = " << a.t_s;
  }
  EXPECT_EQ(a.true_clock_bias_m, b.true_clock_bias_m);
}

// Only multipath: no code noise (DLL bandwidth 0), no space-segment or atmosphere residuals
// (the sky is built error free), so true_error_m = sigma_mp(el) M exactly.
GnssConfig multipath_only() {
  GnssConfig c;
  c.dll_bandwidth_hz = 0.0;
  c.fll_bandwidth_hz = 0.0;
  return c;
}

GnssConfig sky_config(const GnssConfig& rx) {
  GnssConfig c = rx;
  c.errors_enabled = false;
  return c;
}

double envelope_m(const GnssConfig& c, double el) {
  return c.mp_sigma_zenith_m + c.mp_sigma_horizon_m * std::exp(-el / c.mp_elevation_scale_rad);
}

// ---------------------------------------------------------------------------------------------
// The schedule alone.

TEST(ZoneRules, ScheduleReportsEachRuleOnlyInsideItsBounds) {
  std::vector<OutageZone> zones;
  zones.push_back(zone("tunnel", ZoneRule::tunnel, box(0, 0, 10, 10)));
  zones.push_back(zone("deck", ZoneRule::underpass, box(20, 0, 30, 10)));
  zones.back().elevation_above_rad = deg_to_rad(20.0);
  zones.push_back(zone("canyon", ZoneRule::deep_canyon, box(40, 0, 50, 10)));
  zones.back().multipath_factor = 4.0;
  zones.back().nlos_delay_factor = 2.0;
  zones.push_back(zone("canyon-2", ZoneRule::deep_canyon, box(45, 0, 55, 10)));  // overlaps: largest wins
  zones.back().multipath_factor = 2.0;
  zones.back().nlos_delay_factor = 3.0;
  OutageZone edge = zone("edge-tunnel", ZoneRule::tunnel, {});
  edge.edges = {"e1"};
  zones.push_back(edge);
  OutageZone plaza = zone("plaza", ZoneRule::visible, box(60, 0, 70, 10));
  plaza.visible = 3;
  zones.push_back(plaza);
  OutageZone deck2 = zone("deck-2", ZoneRule::underpass, box(60, 0, 70, 10));
  deck2.visible = 2;  // combines with the plaza's 3: 2 wins
  zones.push_back(deck2);
  const OutageSchedule s({}, zones, 1, "test");

  const OutageEffects none = s.effects(0.0, "", {-5.0, 5.0});
  EXPECT_TRUE(none.zones.empty());
  EXPECT_FALSE(none.limit);
  EXPECT_FALSE(none.tunnel);
  EXPECT_EQ(none.blocked_above_rad, std::numeric_limits<double>::infinity());
  EXPECT_EQ(none.multipath_factor, 1.0);
  EXPECT_EQ(none.nlos_delay_factor, 1.0);
  EXPECT_EQ(none.cn0_drop_db, 0.0);

  const OutageEffects t = s.effects(0.0, "", {5.0, 5.0});
  EXPECT_TRUE(t.tunnel);
  ASSERT_EQ(t.zones.size(), 1u);
  EXPECT_EQ(t.zones[0].zone, 0);
  EXPECT_EQ(t.zones[0].rule, ZoneRule::tunnel);
  // limit() keeps working: a tunnel keeps no satellite.
  ASSERT_TRUE(s.limit(0.0, "", {5.0, 5.0}));
  EXPECT_EQ(s.limit(0.0, "", {5.0, 5.0})->visible, 0);
  EXPECT_EQ(s.limit(0.0, "", {5.0, 5.0})->source, -1);

  const OutageEffects u = s.effects(0.0, "", {25.0, 5.0});
  EXPECT_FALSE(u.tunnel);
  EXPECT_FALSE(u.limit);  // no visible count on the deck
  EXPECT_EQ(u.blocked_above_rad, deg_to_rad(20.0));

  const OutageEffects c1 = s.effects(0.0, "", {42.0, 5.0});
  EXPECT_EQ(c1.multipath_factor, 4.0);
  EXPECT_EQ(c1.nlos_delay_factor, 2.0);
  const OutageEffects c2 = s.effects(0.0, "", {47.0, 5.0});
  EXPECT_EQ(c2.zones.size(), 2u);
  EXPECT_EQ(c2.multipath_factor, 4.0);
  EXPECT_EQ(c2.nlos_delay_factor, 3.0);
  const OutageEffects c3 = s.effects(0.0, "", {52.0, 5.0});
  EXPECT_EQ(c3.multipath_factor, 2.0);

  // The edge zone: on its edge anywhere, on another edge nowhere.
  EXPECT_TRUE(s.effects(0.0, "e1", {-500.0, -500.0}).tunnel);
  EXPECT_FALSE(s.effects(0.0, "e2", {-500.0, -500.0}).tunnel);
  EXPECT_FALSE(s.effects(0.0, "", {-500.0, -500.0}).tunnel);

  // Smallest N wins across rules.
  const OutageEffects both = s.effects(0.0, "", {65.0, 5.0});
  ASSERT_TRUE(both.limit);
  EXPECT_EQ(both.limit->visible, 2);
  EXPECT_EQ(both.limit->source, -1 - 6);
  EXPECT_EQ(both.blocked_above_rad, deg_to_rad(15.0));  // the default deck
}

TEST(ZoneRules, JammerDropFollowsTheFormulaAndItsRadius) {
  OutageZone j;
  j.name = "jam";
  j.rule = ZoneRule::jammer;
  j.visible = kNoVisibleLimit;
  j.position_m = Eigen::Vector2d(100.0, -50.0);
  j.power_db = 20.0;  // default reference 100 m: drop reaches 0 at 1000 m
  OutageZone boxed = zone("boxed-jam", ZoneRule::jammer, box(5000, 0, 5100, 40));  // centroid (5050, 20)
  boxed.power_db = 30.0;
  boxed.reference_m = 10.0;
  boxed.radius_m = 30.0;
  const OutageSchedule s({}, {j, boxed}, 1, "test");
  ASSERT_TRUE(s.zones()[0].radius_m);
  EXPECT_DOUBLE_EQ(*s.zones()[0].radius_m, 1000.0);
  ASSERT_TRUE(s.zones()[1].position_m);
  EXPECT_NEAR(s.zones()[1].position_m->x(), 5050.0, 1e-9);
  EXPECT_NEAR(s.zones()[1].position_m->y(), 20.0, 1e-9);
  EXPECT_EQ(*s.zones()[1].radius_m, 30.0);

  for (const double d : {0.0, 0.5, 1.0, 10.0, 50.0, 100.0, 300.0, 700.0, 999.0}) {
    const Eigen::Vector2d p = *j.position_m + d * Eigen::Vector2d(0.6, 0.8);
    const OutageEffects e = s.effects(0.0, "", p);
    const double want = std::max(0.0, 20.0 - 20.0 * std::log10(std::max(d, 1.0) / 100.0));
    EXPECT_NEAR(e.cn0_drop_db, want, 1e-9) << "d = " << d;
    ASSERT_EQ(e.zones.size(), 1u) << "d = " << d;
    EXPECT_NEAR(e.zones[0].distance_m, d, 1e-9);
    EXPECT_NEAR(e.cn0_drop_db, jammer_cn0_drop_db(20.0, 100.0, d), 1e-12);
  }
  EXPECT_NEAR(s.effects(0.0, "", {100.0, 50.0}).cn0_drop_db, 20.0, 1e-9);  // 100 m: power_db itself
  EXPECT_TRUE(s.effects(0.0, "", {100.0 + 1000.5, -50.0}).zones.empty());  // past the radius
  // The boxed jammer: within 30 m of its centroid and inside its box.
  EXPECT_NEAR(s.effects(0.0, "", {5050.0, 30.0}).cn0_drop_db, 30.0, 1e-9);  // 10 m away: power_db
  EXPECT_NEAR(s.effects(0.0, "", {5070.0, 20.0}).cn0_drop_db, 30.0 - 20.0 * std::log10(2.0), 1e-9);
  EXPECT_TRUE(s.effects(0.0, "", {5050.0, 45.0}).zones.empty());  // 25 m away, but outside the box
  EXPECT_TRUE(s.effects(0.0, "", {5085.0, 20.0}).zones.empty());  // inside the box, 35 m away
}

TEST(ZoneRules, CentroidOfPolygons) {
  const Eigen::Vector2d c = polygon_centroid({{0, 0}, {4, 0}, {4, 2}, {0, 2}, {0, 0}});  // closed ring
  EXPECT_NEAR(c.x(), 2.0, 1e-12);
  EXPECT_NEAR(c.y(), 1.0, 1e-12);
  const Eigen::Vector2d l = polygon_centroid({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 6}, {0, 6}});  // an L
  // Two rectangles: [0,6]x[0,2] (area 12, centre (3,1)) and [0,2]x[2,6] (area 8, centre (1,4)).
  EXPECT_NEAR(l.x(), (12.0 * 3.0 + 8.0 * 1.0) / 20.0, 1e-12);
  EXPECT_NEAR(l.y(), (12.0 * 1.0 + 8.0 * 4.0) / 20.0, 1e-12);
}

TEST(ZoneRules, ScheduleRejectsBadRuleParameters) {
  const auto error_of = [](OutageZone z) -> std::string {
    try {
      const OutageSchedule s({}, {std::move(z)}, 1, "here");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no ConfigError";
  };
  OutageZone z = zone("z", ZoneRule::deep_canyon, box(0, 0, 1, 1));
  z.multipath_factor = 1.0;
  EXPECT_NE(error_of(z).find("here: outage zone 'z': multipath_factor must be in (1.000000, 100.000000], got 1.000000"),
            std::string::npos)
      << error_of(z);
  z.multipath_factor = 3.0;
  z.nlos_delay_factor = 0.5;
  EXPECT_NE(error_of(z).find("nlos_delay_factor"), std::string::npos) << error_of(z);
  OutageZone u = zone("u", ZoneRule::underpass, box(0, 0, 1, 1));
  u.elevation_above_rad = 2.0;
  EXPECT_NE(error_of(u).find("elevation_above_rad must be in [0.000000, 1.570796], got 2.000000"), std::string::npos)
      << error_of(u);
  OutageZone v = zone("v", ZoneRule::visible, box(0, 0, 1, 1));  // visible = kNoVisibleLimit
  EXPECT_NE(error_of(v).find("a 'visible' zone needs a satellite count"), std::string::npos) << error_of(v);
  v.visible = -2;
  EXPECT_NE(error_of(v).find("visible must be >= 0, got -2"), std::string::npos) << error_of(v);
  OutageZone j = zone("j", ZoneRule::jammer, {});
  j.power_db = 10.0;
  EXPECT_NE(error_of(j).find("a jammer needs a 'position'"), std::string::npos) << error_of(j);
  j.edges = {"e1"};  // edges alone place no jammer
  EXPECT_NE(error_of(j).find("a jammer without a polygon needs a 'position'"), std::string::npos) << error_of(j);
  j.position_m = Eigen::Vector2d(0.0, 0.0);
  j.radius_m = -1.0;
  EXPECT_NE(error_of(j).find("radius_m must be in (0.000000"), std::string::npos) << error_of(j);
  j.radius_m.reset();
  j.power_db = 200.0;
  EXPECT_NE(error_of(j).find("power_db must be in [0.000000, 150.000000], got 200.000000"), std::string::npos)
      << error_of(j);
  j.power_db = 10.0;
  j.reference_m = 0.5;
  EXPECT_NE(error_of(j).find("reference_m"), std::string::npos) << error_of(j);
  OutageZone t = zone("t", ZoneRule::tunnel, {{0, 0}, {1, 0}});
  EXPECT_NE(error_of(t).find("needs 'edges' or a 'polygon' of at least 3 points"), std::string::npos) << error_of(t);
}

// A jammer places itself in the network: the receiver needs the projection.
TEST(ZoneRules, JammerNeedsTheProjection) {
  OutageZone j;
  j.name = "jam";
  j.rule = ZoneRule::jammer;
  j.visible = kNoVisibleLimit;
  j.edges = {"e1"};
  j.position_m = Eigen::Vector2d(0.0, 0.0);
  j.power_db = 10.0;
  const OutageSchedule s({}, {j}, 1, "test");
  const GnssConfig cfg;
  const SatelliteSky sky(nominal(), cfg, kStart, 5.0, kOrigin, RngStream(1));
  EXPECT_THROW(GnssReceiver(cfg, sky, nullptr, &s, RngStream(2)), ConfigError);
}

// ---------------------------------------------------------------------------------------------
// The receiver walked across zone boundaries.

// Walks east along y = 5 at 10 m/s, 10 Hz (1 m a sample), x = -20.35 + k: the tunnel's west
// edge x = 0 falls between samples 20 (x = -0.35) and 21 (x = 0.65), its east edge x = 30
// between samples 50 (x = 29.65) and 51 (x = 30.65). Outside, every epoch is bit-identical to
// the receiver without zones, also after the tunnel (the draws went on inside).
TEST(ZoneRules, TunnelCutsEverySignalExactlyInsideThePolygon) {
  GnssConfig cfg;
  cfg.rate_hz = 10.0;
  const SatelliteSky sky(nominal(), cfg, kStart, 8.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  const OutageSchedule zones({}, {zone("tunnel", ZoneRule::tunnel, box(0, -10, 30, 10))}, 3, "test");
  GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(7));
  GnssReceiver cut(cfg, sky, &open, &zones, RngStream(7));
  int inside = 0;
  int outside = 0;
  for (std::size_t k = 0; k < 71; ++k) {
    const double t = sky.epoch(k).t_s;
    const double x = -20.35 + static_cast<double>(k);
    const TruthSample truth = at(x, 5.0, t, 10.0);
    const GnssEpoch a = plain.observe(k, truth, "");
    const GnssEpoch b = cut.observe(k, truth, "");
    const bool in = x > 0.0 && x < 30.0;
    if (k == 20 || k == 51) {  // the samples either side of each edge
      EXPECT_FALSE(in) << "x = " << x;
    }
    if (k == 21 || k == 50) {
      EXPECT_TRUE(in) << "x = " << x;
    }
    if (in) {
      ++inside;
      EXPECT_TRUE(b.observations.empty()) << "x = " << x;
      EXPECT_FALSE(b.fix.valid);
      EXPECT_EQ(b.missing.size(), a.observations.size() + a.missing.size());
      for (const GnssSatMissing& m : b.missing) EXPECT_EQ(m.reason, NotReceivedReason::no_signal) << "PRN " << m.prn;
      EXPECT_EQ(b.true_clock_bias_m, a.true_clock_bias_m);
    } else {
      ++outside;
      ASSERT_FALSE(a.observations.empty());
      expect_same_epoch(a, b);
    }
  }
  EXPECT_EQ(inside, 30);  // k = 21 .. 50
  EXPECT_EQ(outside, 41);
}

// An edge zone acts on its edge only, wherever the antenna is (no projection needed).
TEST(ZoneRules, EdgeTunnelActsOnItsEdgeOnly) {
  const GnssConfig cfg;
  const SatelliteSky sky(nominal(), cfg, kStart, 20.0, kOrigin, RngStream(1));
  OutageZone z = zone("tunnel", ZoneRule::tunnel, {});
  z.edges = {"e1", "-e1"};
  const OutageSchedule zones({}, {z}, 3, "test");
  GnssReceiver plain(cfg, sky, nullptr, nullptr, RngStream(7));
  GnssReceiver cut(cfg, sky, nullptr, &zones, RngStream(7));
  for (std::size_t k = 0; k < sky.epochs(); ++k) {
    const std::string edge = k < 5 ? "e0" : k < 10 ? "e1" : k < 15 ? "-e1" : "e2";
    const TruthSample truth = at(10.0 * static_cast<double>(k), 0.0, sky.epoch(k).t_s, 10.0);
    const GnssEpoch a = plain.observe(k, truth, edge);
    const GnssEpoch b = cut.observe(k, truth, edge);
    if (edge == "e1" || edge == "-e1") {
      EXPECT_TRUE(b.observations.empty()) << edge;
      for (const GnssSatMissing& m : b.missing) EXPECT_EQ(m.reason, NotReceivedReason::no_signal);
    } else {
      expect_same_epoch(a, b);
    }
  }
}

// Under a deck at 40 deg: inside, every satellite above 40 deg is blocked and every one below
// is received bit-identical to the open-sky receiver; outside nothing changes.
TEST(ZoneRules, UnderpassSplitsTheSkyAtItsElevation) {
  GnssConfig cfg;
  cfg.rate_hz = 10.0;
  const SatelliteSky sky(nominal(), cfg, kStart, 8.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  OutageZone deck = zone("deck", ZoneRule::underpass, box(0, -10, 30, 10));
  deck.elevation_above_rad = deg_to_rad(40.0);
  const OutageSchedule zones({}, {deck}, 3, "test");
  GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(7));
  GnssReceiver cut(cfg, sky, &open, &zones, RngStream(7));
  int above = 0;
  int below = 0;
  for (std::size_t k = 0; k < 71; ++k) {
    const double x = -20.35 + static_cast<double>(k);
    const TruthSample truth = at(x, 5.0, sky.epoch(k).t_s, 10.0);
    const GnssEpoch a = plain.observe(k, truth, "");
    const GnssEpoch b = cut.observe(k, truth, "");
    if (!(x > 0.0 && x < 30.0)) {
      expect_same_epoch(a, b);
      continue;
    }
    const std::map<int, GnssSatObservation> got = by_prn(b);
    const std::map<int, NotReceivedReason> lost = missing_by_prn(b);
    for (const GnssSatObservation& o : a.observations) {
      if (o.elevation_rad > deg_to_rad(40.0)) {
        ++above;
        ASSERT_EQ(lost.count(o.prn), 1u) << "PRN " << o.prn;
        EXPECT_EQ(lost.at(o.prn), NotReceivedReason::blocked);
      } else {
        ++below;
        ASSERT_EQ(got.count(o.prn), 1u) << "PRN " << o.prn;
        expect_same_observation(got.at(o.prn), o);
      }
    }
    EXPECT_EQ(b.observations.size() + b.missing.size(), a.observations.size() + a.missing.size());
  }
  EXPECT_GT(above, 30);
  EXPECT_GT(below, 30);
}

// A 45 deg deck with visible: 2: the two highest satellites under the deck stay.
TEST(ZoneRules, UnderpassCombinesWithAVisibleCount) {
  const GnssConfig cfg;
  const SatelliteSky sky(nominal(), cfg, kStart, 30.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  OutageZone deck = zone("deck", ZoneRule::underpass, box(-10, -10, 10, 10));
  deck.elevation_above_rad = deg_to_rad(45.0);
  deck.visible = 2;
  const OutageSchedule zones({}, {deck}, 3, "test");
  GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(7));
  GnssReceiver cut(cfg, sky, &open, &zones, RngStream(7));
  for (std::size_t k = 0; k < sky.epochs(); ++k) {
    const TruthSample truth = at(0.0, 0.0, sky.epoch(k).t_s);
    const GnssEpoch a = plain.observe(k, truth, "");
    const GnssEpoch b = cut.observe(k, truth, "");
    std::vector<double> under;
    for (const GnssSatObservation& o : a.observations) {
      if (o.elevation_rad <= deg_to_rad(45.0)) under.push_back(o.elevation_rad);
    }
    std::sort(under.rbegin(), under.rend());
    ASSERT_EQ(b.observations.size(), std::min<std::size_t>(2, under.size()));
    for (const GnssSatObservation& o : b.observations) {
      EXPECT_GE(o.elevation_rad, under[b.observations.size() - 1]);
      EXPECT_LE(o.elevation_rad, deg_to_rad(45.0));
    }
  }
}

// A deep canyon multiplies the multipath error of the same draw by its factor exactly (only
// multipath on: true_error_m = sigma_mp M), and the receiver's sigma_m by the same envelope;
// outside the zone the epochs stay bit-identical.
TEST(ZoneRules, DeepCanyonScalesTheMultipathOfTheSameDraw) {
  GnssConfig cfg = multipath_only();
  cfg.rate_hz = 10.0;
  const SatelliteSky sky(nominal(), sky_config(cfg), kStart, 8.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  OutageZone canyon = zone("canyon", ZoneRule::deep_canyon, box(0, -10, 30, 10));
  canyon.multipath_factor = 3.0;
  const OutageSchedule zones({}, {canyon}, 3, "test");
  GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(7));
  GnssReceiver deep(cfg, sky, &open, &zones, RngStream(7));
  int scaled = 0;
  for (std::size_t k = 0; k < 71; ++k) {
    const double x = -20.35 + static_cast<double>(k);
    const TruthSample truth = at(x, 5.0, sky.epoch(k).t_s, 10.0);
    const GnssEpoch a = plain.observe(k, truth, "");
    const GnssEpoch b = deep.observe(k, truth, "");
    if (!(x > 0.0 && x < 30.0)) {
      expect_same_epoch(a, b);
      continue;
    }
    ASSERT_EQ(a.observations.size(), b.observations.size());
    for (std::size_t i = 0; i < a.observations.size(); ++i) {
      const GnssSatObservation& p = a.observations[i];
      const GnssSatObservation& q = b.observations[i];
      ASSERT_EQ(p.prn, q.prn);
      ASSERT_NE(p.true_error_m, 0.0);
      EXPECT_DOUBLE_EQ(q.true_error_m, 3.0 * p.true_error_m) << "PRN " << p.prn;
      EXPECT_NEAR(q.pseudorange_m - p.pseudorange_m, 2.0 * p.true_error_m, 1e-6);
      EXPECT_EQ(q.cn0_dbhz, p.cn0_dbhz);
      // The budget: sigma_m^2 grows by (f^2 - 1) sigma_mp(el)^2.
      const double env = envelope_m(cfg, p.elevation_rad);
      EXPECT_NEAR(q.sigma_m * q.sigma_m - p.sigma_m * p.sigma_m, 8.0 * env * env, 1e-9);
      EXPECT_NEAR(q.sigma_rate_mps, 3.0 * p.sigma_rate_mps, 1e-12);  // FLL off: multipath rate only
      EXPECT_NEAR(q.true_rate_error_mps, 3.0 * p.true_rate_error_mps, 1e-12);
      ++scaled;
    }
  }
  EXPECT_GT(scaled, 100);
}

// Among buildings, a deep canyon lengthens each NLOS excess path (and its rate) by
// nlos_delay_factor; with every other error off the true error is that path.
TEST(ZoneRules, DeepCanyonScalesTheNlosDelay) {
  std::vector<maps::ExtrudedBuilding> b;
  b.push_back({"west", {{-40.0, -500.0}, {-10.0, -500.0}, {-10.0, 500.0}, {-40.0, 500.0}}, 30.0});
  b.push_back({"east", {{10.0, -500.0}, {40.0, -500.0}, {40.0, 500.0}, {10.0, 500.0}}, 30.0});
  const maps::BuildingMap map(std::move(b));
  const CanyonVisibility street(projection(), &map);
  GnssConfig cfg = multipath_only();
  cfg.mp_sigma_zenith_m = cfg.mp_sigma_horizon_m = 0.0;
  cfg.mp_rate_sigma_mps = 0.0;
  cfg.tracking_threshold_dbhz = 0.0;
  cfg.mask_rad = deg_to_rad(5.0);
  const SatelliteSky sky(nominal(), sky_config(cfg), kStart, 1200.0, kOrigin, RngStream(1));
  OutageZone canyon = zone("canyon", ZoneRule::deep_canyon, box(-10, -500, 10, 500));
  canyon.nlos_delay_factor = 1.5;
  const OutageSchedule zones({}, {canyon}, 3, "test");
  GnssReceiver plain(cfg, sky, &street, nullptr, RngStream(7));
  GnssReceiver deep(cfg, sky, &street, &zones, RngStream(7));
  int nlos = 0;
  for (std::size_t k = 0; k < sky.epochs(); k += 60) {
    // Across the street (east) at 1 m/s, so the excess path has a rate.
    const TruthSample truth = at(0.0, 0.0, sky.epoch(k).t_s, 1.0);
    const GnssEpoch a = plain.observe(k, truth, "");
    const GnssEpoch e = deep.observe(k, truth, "");
    ASSERT_EQ(a.observations.size(), e.observations.size());
    for (std::size_t i = 0; i < a.observations.size(); ++i) {
      const GnssSatObservation& p = a.observations[i];
      const GnssSatObservation& q = e.observations[i];
      if (p.path == SignalPath::los) {
        expect_same_observation(p, q);
        continue;
      }
      ++nlos;
      EXPECT_GT(p.nlos_delay_m, 0.0);
      EXPECT_DOUBLE_EQ(q.nlos_delay_m, 1.5 * p.nlos_delay_m);
      EXPECT_EQ(q.true_error_m, q.nlos_delay_m);
      EXPECT_EQ(p.true_error_m, p.nlos_delay_m);
      EXPECT_DOUBLE_EQ(q.true_rate_error_mps, 1.5 * p.true_rate_error_mps);
      EXPECT_EQ(q.sigma_m, p.sigma_m);  // no multipath envelope: the budget is unchanged
    }
  }
  EXPECT_GT(nlos, 3);
}

// A jammer 20 dB J/S at 100 m: at each distance the C/N0 of every satellite drops by the
// formula, satellites pushed under the threshold are `weak`, the code noise is the same unit
// draw times the DLL sigma at the lowered C/N0, and beyond the radius nothing changes.
TEST(ZoneRules, JammerLowersCn0ByTheFormula) {
  GnssConfig cfg;
  cfg.mp_sigma_zenith_m = cfg.mp_sigma_horizon_m = 0.0;  // true_error_m = sigma_code n_code
  const SatelliteSky sky(nominal(), sky_config(cfg), kStart, 20.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  OutageZone j;
  j.name = "jam";
  j.rule = ZoneRule::jammer;
  j.visible = kNoVisibleLimit;
  j.position_m = Eigen::Vector2d(0.0, 0.0);
  j.power_db = 20.0;
  const OutageSchedule zones({}, {j}, 3, "test");
  int weak = 0;
  int tracked = 0;
  for (const double d : {0.3, 50.0, 100.0, 300.0, 700.0, 999.0, 1500.0}) {
    const double drop = d > 1000.0 ? 0.0 : std::max(0.0, 20.0 - 20.0 * std::log10(std::max(d, 1.0) / 100.0));
    GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(7));
    GnssReceiver jammed(cfg, sky, &open, &zones, RngStream(7));
    for (std::size_t k = 0; k < sky.epochs(); ++k) {
      const TruthSample truth = at(0.8 * d, -0.6 * d, sky.epoch(k).t_s);
      const GnssEpoch a = plain.observe(k, truth, "");
      const GnssEpoch b = jammed.observe(k, truth, "");
      if (d > 1000.0) {
        expect_same_epoch(a, b);
        continue;
      }
      const std::map<int, GnssSatObservation> got = by_prn(b);
      const std::map<int, NotReceivedReason> lost = missing_by_prn(b);
      for (const GnssSatObservation& o : a.observations) {
        if (o.cn0_dbhz - drop < cfg.tracking_threshold_dbhz - 1e-9) {
          ++weak;
          ASSERT_EQ(lost.count(o.prn), 1u) << "d = " << d << " PRN " << o.prn;
          EXPECT_EQ(lost.at(o.prn), NotReceivedReason::weak);
          continue;
        }
        if (o.cn0_dbhz - drop < cfg.tracking_threshold_dbhz + 1e-9) continue;  // on the threshold
        ++tracked;
        ASSERT_EQ(got.count(o.prn), 1u) << "d = " << d << " PRN " << o.prn;
        const GnssSatObservation& q = got.at(o.prn);
        EXPECT_NEAR(o.cn0_dbhz - q.cn0_dbhz, drop, 1e-6) << "d = " << d;  // projection round trip
        const double s0 =
            dll_sigma_m(o.cn0_dbhz, cfg.dll_bandwidth_hz, cfg.correlator_spacing_chips, cfg.coherent_integration_s);
        const double s1 =
            dll_sigma_m(q.cn0_dbhz, cfg.dll_bandwidth_hz, cfg.correlator_spacing_chips, cfg.coherent_integration_s);
        if (drop > 0.5) {
          EXPECT_GT(s1, s0);
        }
        EXPECT_NEAR(q.true_error_m / s1, o.true_error_m / s0, 1e-9) << "d = " << d;  // the same unit draw
        const double f0 = fll_sigma_mps(o.cn0_dbhz, cfg.fll_bandwidth_hz, cfg.coherent_integration_s);
        const double f1 = fll_sigma_mps(q.cn0_dbhz, cfg.fll_bandwidth_hz, cfg.coherent_integration_s);
        EXPECT_NEAR(q.sigma_rate_mps * q.sigma_rate_mps - o.sigma_rate_mps * o.sigma_rate_mps, f1 * f1 - f0 * f0,
                    1e-12);
        EXPECT_NEAR(q.sigma_m * q.sigma_m - o.sigma_m * o.sigma_m, s1 * s1 - s0 * s0, 1e-9);
      }
      for (const GnssSatMissing& m : a.missing) {
        if (m.reason == NotReceivedReason::weak) {
          ASSERT_EQ(lost.count(m.prn), 1u);
          EXPECT_EQ(lost.at(m.prn), NotReceivedReason::weak);
        }
      }
      if (d < 1.0) {
        EXPECT_TRUE(b.observations.empty()) << "60 dB drop";
      }
    }
  }
  EXPECT_GT(weak, 50);
  EXPECT_GT(tracked, 50);
}

// Common random numbers across every rule: one receiver with all rules in force around it,
// the other without; the draws are the same, so back outside everything is bit-identical, and
// two receivers with the same zones and seed agree bit for bit inside too.
TEST(ZoneRules, AllRulesKeepTheDrawsAndAreDeterministic) {
  GnssConfig cfg;
  cfg.rate_hz = 2.0;
  const SatelliteSky sky(nominal(), cfg, kStart, 60.0, kOrigin, RngStream(1));
  const CanyonVisibility open(projection(), nullptr);
  std::vector<OutageZone> z;
  z.push_back(zone("tunnel", ZoneRule::tunnel, box(50, -10, 100, 10)));
  z.push_back(zone("deck", ZoneRule::underpass, box(150, -10, 200, 10)));
  z.push_back(zone("canyon", ZoneRule::deep_canyon, box(250, -10, 350, 10)));
  OutageZone j = zone("jam", ZoneRule::jammer, {});
  j.position_m = Eigen::Vector2d(450.0, 0.0);
  j.power_db = 15.0;
  j.radius_m = 60.0;
  z.push_back(j);
  OutageZone v = zone("plaza", ZoneRule::visible, box(520, -10, 560, 10));
  v.visible = 4;
  z.push_back(v);
  const OutageSchedule zones({}, z, 3, "test");
  GnssReceiver plain(cfg, sky, &open, nullptr, RngStream(11));
  GnssReceiver a(cfg, sky, &open, &zones, RngStream(11));
  GnssReceiver b(cfg, sky, &open, &zones, RngStream(11));
  int affected = 0;
  for (std::size_t k = 0; k < sky.epochs(); ++k) {
    const double x = 5.0 * static_cast<double>(k) * 2.0 + 0.25;  // 10 m/s at 2 Hz
    const TruthSample truth = at(x, 0.0, sky.epoch(k).t_s, 10.0);
    const GnssEpoch p = plain.observe(k, truth, "");
    const GnssEpoch q = a.observe(k, truth, "");
    const GnssEpoch r = b.observe(k, truth, "");
    expect_same_epoch(q, r);
    bool in = false;
    for (std::size_t i = 0; i < zones.zones().size(); ++i) in = in || zones.covers(i, "", {x, 0.0});
    if (in) {
      ++affected;
    } else {
      expect_same_epoch(p, q);
    }
  }
  EXPECT_GT(affected, 20);
}

}  // namespace
}  // namespace sumonav::sensors
