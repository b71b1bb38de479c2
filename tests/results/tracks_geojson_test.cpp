// tracks.geojson parsed back with nlohmann::json.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/tracks_geojson.hpp"
#include "synthetic_results.hpp"

namespace sumonav::results {
namespace {

using nlohmann::json;

TEST(TracksGeojson, OneFeaturePerSegment) {
  const json g = json::parse(tracks_geojson(test::synthetic_results()));
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  const json& f = g.at("features");
  // 8 tracks, each: outside, outage 1, outside, outage 2, outside.
  ASSERT_EQ(f.size(), 40u);
  int in_outage = 0;
  for (const json& feature : f) {
    EXPECT_EQ(feature.at("type"), "Feature");
    EXPECT_EQ(feature.at("geometry").at("type"), "LineString");
    const json& p = feature.at("properties");
    const bool inside = p.at("in_outage").get<bool>();
    EXPECT_EQ(inside, p.at("outage").get<int>() != 0);
    in_outage += inside ? 1 : 0;
  }
  EXPECT_EQ(in_outage, 16);

  const json& second = f[1].at("properties");
  EXPECT_EQ(second.at("vehicle"), "veh1");
  EXPECT_TRUE(second.at("scheme").is_null());  // the truth
  EXPECT_EQ(second.at("method"), "truth");
  EXPECT_TRUE(second.at("visible_sats").is_null());
  EXPECT_EQ(second.at("outage"), 1);
  EXPECT_EQ(second.at("start_s"), 100.0);
  EXPECT_EQ(second.at("end_s"), 219.0);
  const json& nav = f[5].at("properties");
  EXPECT_EQ(nav.at("scheme"), "lc2d");
  EXPECT_EQ(nav.at("method"), "kf");
  EXPECT_EQ(nav.at("visible_sats"), 0);
  EXPECT_EQ(f[15].at("properties").at("vehicle"), test::kOddVehicle);
  EXPECT_EQ(f[35].at("properties").at("visible_sats"), 3);
}

TEST(TracksGeojson, SegmentsJoinAndCoordinatesAreLonLat) {
  const RunResults r = test::synthetic_results();
  const json f = json::parse(tracks_geojson(r)).at("features");
  const json& a = f[0].at("geometry").at("coordinates");
  const json& b = f[1].at("geometry").at("coordinates");
  EXPECT_EQ(a.size(), 100u);
  EXPECT_EQ(b.size(), 121u);  // the shared point, then outage 1's own 120 points
  EXPECT_EQ(a.back(), b.front());
  const TrackPoint& p = r.tracks[0].points[0];
  EXPECT_NEAR(a[0][0].get<double>(), p.lon_deg, 0.5e-7);
  EXPECT_NEAR(a[0][1].get<double>(), p.lat_deg, 0.5e-7);
}

TEST(TracksGeojson, SevenDecimals) {
  RunResults r;
  Track t;
  t.vehicle = "v";
  t.method = "truth";
  t.points = {{0.0, 44.123456789, -76.5, 0}, {1.0, 44.2, -76.400000049, 0}};
  r.tracks = {t};
  const std::string text = tracks_geojson(r);
  EXPECT_NE(text.find("[-76.5000000,44.1234568],[-76.4000000,44.2000000]"), std::string::npos) << text;
}

TEST(TracksGeojson, SinglePointTrackIsAPointAndEmptyTrackNothing) {
  RunResults r;
  Track one;
  one.vehicle = "v";
  one.method = "truth";
  one.points = {{0.0, 44.0, -76.0, 0}};
  Track none;
  none.method = "kf";
  r.tracks = {one, none};
  const json f = json::parse(tracks_geojson(r)).at("features");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].at("geometry").at("type"), "Point");
  EXPECT_EQ(f[0].at("geometry").at("coordinates"), json({-76.0, 44.0}));
}

TEST(TracksGeojson, RejectsNonFiniteCoordinates) {
  RunResults r = test::synthetic_results();
  r.tracks[2].points[7].lat_deg = std::nan("");
  try {
    (void)tracks_geojson(r);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("veh1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sumonav::results
