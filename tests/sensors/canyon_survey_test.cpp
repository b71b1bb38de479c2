// The canyon survey against a hand-made street: a north-south street 20 m wide between two
// 30 m tall, 1 km long buildings, antenna 1.5 m above the road in the middle. Across the
// street a satellite is blocked below the analytic cut-off atan((30 - 1.5) / (10 / |sin A|))
// and in view above it; the obstruction mask is that cut-off per azimuth and 0 along the
// street. Then PDOP, the LC fix / TC aiding thresholds, zones and whole-sky aggregates.

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/canyon_road_survey.hpp"
#include "sumonav/sensors/canyon_survey.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"

namespace sumonav::sensors {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

const Geodetic kOrigin{deg_to_rad(44.2312), deg_to_rad(-76.4860), 80.0};
constexpr double kWall_m = 30.0;
constexpr double kHalfWidth_m = 10.0;
constexpr double kAntenna_m = 1.5;

maps::BuildingMap street() {
  std::vector<maps::ExtrudedBuilding> b;
  b.push_back({"west", {{-40.0, -500.0}, {-10.0, -500.0}, {-10.0, 500.0}, {-40.0, 500.0}}, kWall_m});
  b.push_back({"east", {{10.0, -500.0}, {40.0, -500.0}, {40.0, 500.0}, {10.0, 500.0}}, kWall_m});
  return maps::BuildingMap(std::move(b));
}

// Analytic cut-off elevation across the street at azimuth az (the near wall, 10 / |sin az| away).
double cutoff_rad(double az) { return std::atan((kWall_m - kAntenna_m) * std::abs(std::sin(az)) / kHalfWidth_m); }

struct Direction {
  int prn;
  double az_deg, el_deg;
};

// A sky epoch whose satellites are seen from network point xy in exactly these directions.
SkyEpoch sky_of(const maps::NetProjection& projection, const Eigen::Vector2d& xy, const std::vector<Direction>& dirs) {
  const Geodetic g = projection.to_geodetic(xy.x(), xy.y(), 0.0);
  const Eigen::Vector3d r = geodetic_to_ecef(g);
  const Eigen::Matrix3d c = rot_ecef_to_enu(g.lat_rad, g.lon_rad);
  SkyEpoch e;
  for (const Direction& d : dirs) {
    const double az = deg_to_rad(d.az_deg), el = deg_to_rad(d.el_deg);
    const Eigen::Vector3d u(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
    SatelliteState s;
    s.prn = d.prn;
    s.r_ecef = r + c.transpose() * u * 2.0e7;
    e.satellites.push_back(s);
  }
  return e;
}

class CanyonSurveyTest : public ::testing::Test {
 protected:
  CanyonSurveyTest()
      : projection_(maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin)),
        map_(street()),
        canyon_(projection_, &map_) {
    cfg_.antenna_height_m = kAntenna_m;
    cfg_.mask_rad = deg_to_rad(5.0);
  }
  maps::NetProjection projection_;
  maps::BuildingMap map_;
  CanyonVisibility canyon_;
  GnssConfig cfg_;
};

TEST_F(CanyonSurveyTest, AcrossTheStreetBlockedBelowTheCutOffAndInViewAbove) {
  for (const bool reflect : {false, true}) {
    GnssConfig cfg = cfg_;
    cfg.nlos = reflect ? NlosMode::reflect : NlosMode::drop;
    const CanyonSurvey survey(projection_, canyon_, cfg, {});
    const SurveyPoint p{"", {0.0, 0.0}};
    for (const double az_deg : {90.0, 270.0, 60.0, 120.0, 230.0, 300.0}) {
      const double cut = rad_to_deg(cutoff_rad(deg_to_rad(az_deg)));
      const std::vector<SurveySatellite> sats = survey.satellites(
          p, sky_of(projection_, p.xy_m, {{1, az_deg, cut - 1.0}, {2, az_deg, cut + 1.0}, {3, az_deg, 3.0}}));
      ASSERT_EQ(sats.size(), 2u) << "the 3 deg satellite is under the 5 deg mask";
      EXPECT_NEAR(rad_to_deg(sats[0].azimuth_rad), az_deg, 1e-6);
      EXPECT_NEAR(rad_to_deg(sats[0].elevation_rad), cut - 1.0, 1e-6);
      if (reflect) {
        EXPECT_NE(sats[0].signal, SurveySignal::los) << az_deg;
      } else {
        EXPECT_EQ(sats[0].signal, SurveySignal::blocked) << az_deg;
      }
      EXPECT_EQ(sats[1].signal, SurveySignal::los) << az_deg;
    }
    // Along the street the sky is open down to the mask.
    const SurveyEpoch e = survey.epoch(p, sky_of(projection_, p.xy_m, {{1, 0.0, 6.0}, {2, 180.0, 6.0}}));
    EXPECT_EQ(e.los, 2);
  }
  // The image method: at 60 deg across the street the far wall's reflection clears the near
  // roof (1.5 + 30 tan 60 > 30) and arrives NLOS; at 30 deg it does not (blocked).
  GnssConfig cfg = cfg_;
  cfg.nlos = NlosMode::reflect;
  const CanyonSurvey survey(projection_, canyon_, cfg, {});
  const SurveyPoint p{"", {0.0, 0.0}};
  const std::vector<SurveySatellite> sats =
      survey.satellites(p, sky_of(projection_, p.xy_m, {{1, 90.0, 60.0}, {2, 90.0, 30.0}}));
  EXPECT_EQ(sats[0].signal, SurveySignal::nlos);
  EXPECT_EQ(sats[1].signal, SurveySignal::blocked);
  const SurveyEpoch e = survey.summarize(sats);
  EXPECT_EQ(e.nlos, 1);
  EXPECT_EQ(e.blocked, 1);
  EXPECT_EQ(e.received(), 1);
  EXPECT_TRUE(e.tc_aiding);
  EXPECT_FALSE(e.lc_fix);
  EXPECT_TRUE(std::isnan(e.pdop));
}

TEST_F(CanyonSurveyTest, ObstructionMaskIsTheAnalyticCutOffAndZeroAlongTheStreet) {
  const CanyonSurvey survey(projection_, canyon_, cfg_, {});
  const std::vector<MaskSample> mask = survey.obstruction_mask(survey.antenna({"", {0.0, 0.0}}), deg_to_rad(2.0));
  ASSERT_EQ(mask.size(), 180u);
  int checked = 0;
  for (const MaskSample& m : mask) {
    const double az = m.azimuth_rad;
    const double along = kHalfWidth_m / std::max(std::abs(std::tan(az)), 1e-12);  // where the ray meets the wall line
    if (std::abs(std::sin(az)) < 1e-9) {
      EXPECT_EQ(m.elevation_rad, 0.0) << rad_to_deg(az);
      ++checked;
    } else if (along < 490.0) {
      EXPECT_NEAR(rad_to_deg(m.elevation_rad), rad_to_deg(cutoff_rad(az)), 1.0) << rad_to_deg(az);
      EXPECT_NEAR(rad_to_deg(m.elevation_rad), rad_to_deg(cutoff_rad(az)), 0.02) << rad_to_deg(az);
      ++checked;
    }
  }
  EXPECT_GT(checked, 160);
  EXPECT_NEAR(rad_to_deg(mask[45].elevation_rad), 70.67, 0.01);  // az 90: atan(28.5 / 10)
  // Inside a building nothing is visible; on open ground (no map) nothing blocks.
  EXPECT_DOUBLE_EQ(survey.obstruction_mask(survey.antenna({"", {25.0, 0.0}}), deg_to_rad(90.0))[0].elevation_rad,
                   0.5 * units::kPi);
  const CanyonVisibility open(projection_, nullptr);
  const CanyonSurvey open_survey(projection_, open, cfg_, {});
  for (const MaskSample& m : open_survey.obstruction_mask(open_survey.antenna({"", {0.0, 0.0}}), deg_to_rad(30.0))) {
    EXPECT_EQ(m.elevation_rad, 0.0);
  }
  EXPECT_THROW(survey.obstruction_mask(survey.antenna({"", {0.0, 0.0}}), 0.0), ConfigError);
}

TEST_F(CanyonSurveyTest, InsideABuildingEverySatelliteIsBlocked) {
  const CanyonSurvey survey(projection_, canyon_, cfg_, {});
  const SurveyPoint p{"", {25.0, 0.0}};
  const SurveyEpoch e =
      survey.epoch(p, sky_of(projection_, p.xy_m, {{1, 0.0, 80.0}, {2, 90.0, 45.0}, {3, 200.0, 20.0}}));
  EXPECT_EQ(e.blocked, 3);
  EXPECT_EQ(e.received(), 0);
  EXPECT_FALSE(e.tc_aiding);
}

TEST(CanyonPdop, KnownGeometryAndTooFewSatellites) {
  // Zenith plus three on the horizon 120 deg apart: G^T G = diag(1.5, 1.5, [[1, -1], [-1, 4]]),
  // so PDOP = sqrt(1/1.5 + 1/1.5 + 4/3) = sqrt(8/3).
  const double h = 0.5 * units::kPi;
  EXPECT_NEAR(pdop_of({0.0, 0.3, 0.3 + 2.0 * units::kPi / 3.0, 0.3 + 4.0 * units::kPi / 3.0}, {h, 0.0, 0.0, 0.0}),
              std::sqrt(8.0 / 3.0), 1e-9);
  EXPECT_TRUE(std::isnan(pdop_of({0.0, 1.0, 2.0}, {0.5, 0.6, 0.7})));
  EXPECT_TRUE(std::isnan(pdop_of({}, {})));
  // Four satellites in one direction: singular.
  EXPECT_TRUE(std::isnan(pdop_of({1.0, 1.0, 1.0, 1.0}, {0.5, 0.5, 0.5, 0.5})));
  // More satellites never worsen the PDOP.
  const double four = pdop_of({0.0, 1.6, 3.1, 4.7}, {1.2, 0.4, 0.5, 0.3});
  const double five = pdop_of({0.0, 1.6, 3.1, 4.7, 2.3}, {1.2, 0.4, 0.5, 0.3, 0.8});
  EXPECT_LE(five, four);
  EXPECT_THROW(pdop_of({0.0}, {}), DataError);
}

TEST_F(CanyonSurveyTest, LcFixAndTcAidingThresholds) {
  GnssConfig cfg = cfg_;
  const double h = 0.5 * units::kPi;
  const auto sat = [](int prn, double az, double el, SurveySignal s) { return SurveySatellite{prn, az, el, s}; };
  const std::vector<SurveySatellite> four{sat(1, 0.0, h, SurveySignal::los), sat(2, 0.3, 0.0, SurveySignal::nlos),
                                          sat(3, 0.3 + 2.0 * units::kPi / 3.0, 0.0, SurveySignal::los),
                                          sat(4, 0.3 + 4.0 * units::kPi / 3.0, 0.0, SurveySignal::los)};
  cfg.max_pdop = 1.7;  // PDOP sqrt(8/3) = 1.633
  EXPECT_TRUE(CanyonSurvey(projection_, canyon_, cfg, {}).summarize(four).lc_fix);
  cfg.max_pdop = 1.6;
  const SurveyEpoch strict = CanyonSurvey(projection_, canyon_, cfg, {}).summarize(four);
  EXPECT_FALSE(strict.lc_fix);
  EXPECT_TRUE(strict.tc_aiding);
  EXPECT_NEAR(strict.pdop, std::sqrt(8.0 / 3.0), 1e-9);
  cfg.max_pdop = 25.0;
  const CanyonSurvey survey(projection_, canyon_, cfg, {});
  std::vector<SurveySatellite> three(four.begin(), four.begin() + 3);
  three.push_back(sat(9, 1.0, 1.0, SurveySignal::blocked));
  three.push_back(sat(10, 2.0, 1.0, SurveySignal::outage));
  const SurveyEpoch e3 = survey.summarize(three);
  EXPECT_EQ(e3.received(), 3);
  EXPECT_FALSE(e3.lc_fix);
  EXPECT_TRUE(e3.tc_aiding);
  EXPECT_TRUE(std::isnan(e3.pdop));
  const SurveyEpoch e1 = survey.summarize({sat(1, 0.0, 1.0, SurveySignal::nlos)});
  EXPECT_TRUE(e1.tc_aiding);
  const SurveyEpoch e0 = survey.summarize({sat(1, 0.0, 1.0, SurveySignal::blocked)});
  EXPECT_FALSE(e0.tc_aiding);
  EXPECT_FALSE(e0.lc_fix);
}

TEST_F(CanyonSurveyTest, ZonesApplyExactlyInsideTheirBounds) {
  const CanyonVisibility open(projection_, nullptr);
  OutageZone plaza;
  plaza.name = "plaza";
  plaza.polygon_m = {{100.0, 100.0}, {200.0, 100.0}, {200.0, 200.0}, {100.0, 200.0}};
  plaza.visible = 2;
  OutageZone tunnel;
  tunnel.name = "tunnel";
  tunnel.edges = {"e1"};
  tunnel.visible = 0;
  const CanyonSurvey survey(projection_, open, cfg_, {plaza, tunnel});
  const std::vector<Direction> dirs{{1, 0.0, 20.0},   {2, 45.0, 70.0},  {3, 90.0, 40.0},  {4, 135.0, 15.0},
                                    {5, 180.0, 55.0}, {6, 225.0, 30.0}, {7, 270.0, 85.0}, {8, 315.0, 10.0}};
  const auto at = [&](const SurveyPoint& p) { return survey.satellites(p, sky_of(projection_, p.xy_m, dirs)); };
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(100.0 + 1e-6, 150.0), Eigen::Vector2d(150.0, 200.0 - 1e-6),
                                    Eigen::Vector2d(150.0, 150.0), Eigen::Vector2d(200.0 - 1e-6, 100.0 + 1e-6)}) {
    const SurveyPoint p{"e7", xy};
    EXPECT_EQ(survey.zone_at(p), 0);
    const std::vector<SurveySatellite> sats = at(p);
    const SurveyEpoch e = survey.summarize(sats);
    EXPECT_EQ(e.received(), 2) << xy.transpose();
    EXPECT_EQ(e.outage, 6);
    // The two highest are kept: PRN 7 (85 deg) and PRN 2 (70 deg).
    EXPECT_EQ(sats[1].signal, SurveySignal::los);
    EXPECT_EQ(sats[6].signal, SurveySignal::los);
  }
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(100.0 - 1e-6, 150.0), Eigen::Vector2d(150.0, 200.0 + 1e-6),
                                    Eigen::Vector2d(50.0, 50.0), Eigen::Vector2d(200.0 + 1e-6, 150.0)}) {
    const SurveyPoint p{"e7", xy};
    EXPECT_EQ(survey.zone_at(p), -1);
    const SurveyEpoch e = survey.summarize(at(p));
    EXPECT_EQ(e.received(), 8) << xy.transpose();
    EXPECT_TRUE(e.lc_fix);
  }
  // The edge zone: on e1 anywhere, nothing; the smallest visible count wins inside both.
  const SurveyEpoch on_edge = survey.summarize(at({"e1", {0.0, 0.0}}));
  EXPECT_EQ(on_edge.received(), 0);
  EXPECT_EQ(on_edge.outage, 8);
  EXPECT_FALSE(on_edge.tc_aiding);
  EXPECT_EQ(survey.zone_at({"e1", {150.0, 150.0}}), 1);
  EXPECT_EQ(survey.summarize(at({"e1", {150.0, 150.0}})).received(), 0);
}

// Zone rules other than a satellite count act on the survey as on the receiver: a deck cuts
// the sky above its elevation, a jammer the satellites its C/N0 drop pushes below the
// tracking threshold (the receiver's nominal C/N0, without noise), a tunnel everything.
TEST_F(CanyonSurveyTest, UnderpassJammerAndTunnelRules) {
  const CanyonVisibility open(projection_, nullptr);
  OutageZone deck;
  deck.name = "deck";
  deck.rule = ZoneRule::underpass;
  deck.visible = kNoVisibleLimit;
  deck.elevation_above_rad = deg_to_rad(30.0);
  deck.polygon_m = {{0.0, 0.0}, {50.0, 0.0}, {50.0, 50.0}, {0.0, 50.0}};
  OutageZone jam;
  jam.name = "jam";
  jam.rule = ZoneRule::jammer;
  jam.visible = kNoVisibleLimit;
  jam.position_m = Eigen::Vector2d(1000.0, 0.0);
  jam.power_db = 20.0;  // 20 dB at 100 m, 0 dB at 1000 m
  jam.reference_m = 100.0;
  OutageZone tunnel;
  tunnel.name = "bore";
  tunnel.rule = ZoneRule::tunnel;
  tunnel.visible = kNoVisibleLimit;
  tunnel.edges = {"t1"};
  const CanyonSurvey survey(projection_, open, cfg_, {deck, jam, tunnel});
  const std::vector<Direction> dirs{{1, 0.0, 10.0}, {2, 90.0, 25.0}, {3, 180.0, 35.0}, {4, 270.0, 80.0}};
  const auto at = [&](const SurveyPoint& p) {
    return survey.summarize(survey.satellites(p, sky_of(projection_, p.xy_m, dirs)));
  };
  const SurveyEpoch under = at({"e7", {25.0, 25.0}});
  EXPECT_EQ(under.received(), 2);  // 10 and 25 deg; 35 and 80 deg are above the deck
  EXPECT_EQ(under.blocked, 2);
  EXPECT_EQ(survey.zone_at({"e7", {25.0, 25.0}}), 0);
  // 100 m from the jammer: 20 dB off. Nominal C/N0 (defaults) 48 - 14 (1 - sin el)^2: at 10
  // and 25 deg 38.4 and 43.3 dB-Hz, 18.4 and 23.3 after the drop, below 25: cut; at 35 and
  // 80 deg 45.5 and 48.0, 25.5 and 28.0: kept.
  const double cn0_10 = cfg_.cn0_zenith_dbhz - (cfg_.cn0_zenith_dbhz - cfg_.cn0_horizon_dbhz) *
                                                   std::pow(1.0 - std::sin(deg_to_rad(10.0)), 2.0);
  ASSERT_LT(cn0_10 - 20.0, cfg_.tracking_threshold_dbhz);
  const SurveyEpoch jammed = at({"e7", {1100.0, 0.0}});
  EXPECT_EQ(jammed.outage, 2);
  EXPECT_EQ(jammed.received(), 2);
  EXPECT_EQ(survey.zone_at({"e7", {1100.0, 0.0}}), 1);
  EXPECT_EQ(at({"e7", {5000.0, 0.0}}).received(), 4);  // beyond the jammer's radius
  EXPECT_EQ(at({"t1", {5000.0, 0.0}}).received(), 0);
  EXPECT_EQ(survey.zone_at({"t1", {5000.0, 0.0}}), 2);
}

TEST_F(CanyonSurveyTest, PointAggregatesTheEpochsOfARealSky) {
  const GpsTime start = gps_from_utc(UtcTime{2021, 6, 16, 14, 0, 0.0});
  GnssConstellation c;
  c.gps = nominal_gps_constellation(start);
  c.ion_alpha = default_ion_alpha();
  c.ion_beta = default_ion_beta();
  GnssConfig cfg = cfg_;
  const SatelliteSky sky(c, cfg, start, 600.0, kOrigin, RngStream(1));
  const CanyonSurvey survey(projection_, canyon_, cfg, {});
  std::vector<std::size_t> epochs;
  for (std::size_t k = 0; k < sky.epochs(); k += 60) epochs.push_back(k);
  for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(200.0, 0.0)}) {
    const SurveyPoint p{"", xy};
    const PointSurvey s = survey.point(p, sky, epochs);
    double received = 0.0;
    double lc = 0.0;
    for (const std::size_t k : epochs) {
      const SurveyEpoch e = survey.epoch(p, sky.epoch(k));
      received += e.received();
      lc += e.lc_fix ? 1.0 : 0.0;
      EXPECT_EQ(e.los + e.nlos + e.blocked + e.outage, static_cast<int>(survey.satellites(p, sky.epoch(k)).size()));
    }
    EXPECT_NEAR(s.mean_received, received / static_cast<double>(epochs.size()), 1e-12);
    EXPECT_NEAR(s.lc_fix_fraction, lc / static_cast<double>(epochs.size()), 1e-12);
    EXPECT_FALSE(s.inside_building);
    if (xy.x() > 100.0) {
      // Out of the street (200 m east of the buildings' outer wall... still shadowed low in the west).
      EXPECT_DOUBLE_EQ(s.lc_fix_fraction, 1.0);
      EXPECT_DOUBLE_EQ(s.tc_aiding_fraction, 1.0);
      EXPECT_TRUE(std::isfinite(s.median_pdop));
    }
  }
  // The street sees fewer satellites than the open ground beside it.
  EXPECT_LT(survey.point({"", {0.0, 0.0}}, sky, epochs).mean_los,
            survey.point({"", {200.0, 0.0}}, sky, epochs).mean_los);
  EXPECT_THROW(survey.point({"", {0.0, 0.0}}, sky, {}), DataError);
  EXPECT_THROW(survey.point({"", {0.0, 0.0}}, sky, {sky.epochs()}), DataError);
}

// Along roads: the street (200 m, 8 points of 25 m) and open ground east of the buildings
// (100 m, 4 points), surveyed over a real sky; every share is the length-weighted mean of the
// points' own surveys, computed here from CanyonSurvey::point.
TEST_F(CanyonSurveyTest, RoadsAreSurveyedPointByPointAndWeightedByLength) {
  const GpsTime start = gps_from_utc(UtcTime{2021, 6, 16, 14, 0, 0.0});
  GnssConstellation c;
  c.gps = nominal_gps_constellation(start);
  c.ion_alpha = default_ion_alpha();
  c.ion_beta = default_ion_beta();
  const SatelliteSky sky(c, cfg_, start, 300.0, kOrigin, RngStream(1));
  const CanyonSurvey survey(projection_, canyon_, cfg_, {});
  const std::vector<std::size_t> epochs = {0, 100, 200};
  const maps::RoadShape street{"street", {{0.0, -100.0}, {0.0, 100.0}}};
  const maps::RoadShape open{"open", {{150.0, 0.0}, {250.0, 0.0}}};
  const RoadSurvey r = survey_roads(survey, projection_, sky, epochs, {&open, &street}, 25.0, "test");
  ASSERT_EQ(r.samples.size(), 12u);
  ASSERT_EQ(r.edges.size(), 2u);
  EXPECT_EQ(r.edges[0].edge_id, "open");  // in the order given
  EXPECT_EQ(r.edges[1].edge_id, "street");
  double length = 0.0, lc = 0.0, received = 0.0;
  double street_lc = 0.0;
  for (const RoadSample& x : r.samples) {
    const PointSurvey p = survey.point(x.point, sky, epochs);
    EXPECT_EQ(x.survey.lc_fix_fraction, p.lc_fix_fraction);
    EXPECT_DOUBLE_EQ(x.length_m, 25.0);
    const Geodetic g = projection_.to_geodetic(x.point.xy_m.x(), x.point.xy_m.y(), 0.0);
    EXPECT_EQ(x.geo.lat_rad, g.lat_rad);
    length += 25.0;
    lc += 25.0 * p.lc_fix_fraction;
    received += 25.0 * p.mean_received;
    if (x.point.edge_id == "street") street_lc += 25.0 * p.lc_fix_fraction;
  }
  EXPECT_DOUBLE_EQ(r.total.length_m, 300.0);
  EXPECT_EQ(r.total.points, 12);
  EXPECT_NEAR(r.total.lc_fix_share(), lc / length, 1e-15);
  EXPECT_NEAR(r.total.mean_received(), received / length, 1e-12);
  EXPECT_EQ(r.edges[1].points, 8);
  EXPECT_NEAR(r.edges[1].lc_fix_share(), street_lc / 200.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.edges[0].lc_fix_share(), 1.0);  // open ground: a fix at every epoch
  EXPECT_LT(r.edges[1].mean_received(), r.edges[0].mean_received());
  // Roads of no length leave nothing to sample.
  const maps::RoadShape dot{"dot", {{5.0, 5.0}, {5.0, 5.0}}};
  try {
    (void)survey_roads(survey, projection_, sky, epochs, {&dot}, 25.0, "edges dot");
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("edges dot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no road length to sample"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sumonav::sensors
