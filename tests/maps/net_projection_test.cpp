#include "sumonav/maps/net_projection.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::maps {
namespace {

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.net.xml";

// The grid's node n00 was authored at lon -76.4860, lat 44.2312; the net file gives its x/y
// (to 1 cm).
TEST(NetProjection, UtmNetworkPutsAuthoredNodeBackAtItsLonLat) {
  const NetProjection p = NetProjection::from_net_file(kGrid);
  EXPECT_TRUE(p.projected());
  const std::string text = read_file(kGrid);
  const std::string element = text.substr(text.find("<junction id=\"n00\""));
  const double x = std::stod(*xml_attribute(element, "junction", "x"));
  const double y = std::stod(*xml_attribute(element, "junction", "y"));
  const Geodetic g = p.to_geodetic(x, y, 12.0);
  EXPECT_NEAR(units::rad_to_deg(g.lat_rad), 44.2312, 2e-7);
  EXPECT_NEAR(units::rad_to_deg(g.lon_rad), -76.4860, 2e-7);
  EXPECT_EQ(g.h_m, 12.0);
  const Eigen::Vector2d back = p.to_net(p.to_geodetic(123.4, 234.5, 0.0));
  EXPECT_NEAR(back.x(), 123.4, 1e-6);
  EXPECT_NEAR(back.y(), 234.5, 1e-6);
}

// A net whose <location> follows 100 KB of comments (it used to be looked for in the first
// 64 KiB only) gives the same projection.
TEST(NetProjection, LocationAfterALongHeaderIsFound) {
  const std::string text = read_file(kGrid);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sumonav_longhead_" + std::to_string(::getpid()) + ".net.xml"))
          .string();
  write_file_atomically(path, "<!--" + std::string(100000, ' ') + "-->\n" + text);
  const NetProjection a = NetProjection::from_net_file(kGrid);
  const NetProjection b = NetProjection::from_net_file(path);
  std::filesystem::remove(path);
  const Geodetic ga = a.to_geodetic(123.4, 234.5, 0.0);
  const Geodetic gb = b.to_geodetic(123.4, 234.5, 0.0);
  EXPECT_EQ(ga.lat_rad, gb.lat_rad);
  EXPECT_EQ(ga.lon_rad, gb.lon_rad);
}

TEST(NetProjection, UnprojectedNetworkNeedsAnOrigin) {
  EXPECT_THROW(NetProjection::from_location("0,0", "!", "x.net.xml"), DataError);
  const Geodetic origin{units::deg_to_rad(44.0), units::deg_to_rad(-76.0), 80.0};
  const NetProjection p = NetProjection::from_location("10,20", "!", "x.net.xml", origin);
  const Geodetic g = p.to_geodetic(10.0, 20.0, 0.0);
  EXPECT_NEAR(g.lat_rad, origin.lat_rad, 1e-15);
  EXPECT_NEAR(g.lon_rad, origin.lon_rad, 1e-15);
}

TEST(NetProjection, RejectsUnsupportedAndMissingLocation) {
  EXPECT_THROW(NetProjection::from_location("0,0", "+proj=merc +lon_0=0", "x"), DataError);
  EXPECT_THROW(NetProjection::from_location("zero", "+proj=utm +zone=18", "x"), DataError);
  EXPECT_THROW(NetProjection::from_net_file("/nonexistent.net.xml"), DataError);
}

// Kingston's net: UTM 18N (central meridian 75 W) shifted by netOffset.
NetProjection kingston() {
  return NetProjection::from_location("-372597.45,-4897850.27", "+proj=utm +zone=18 +ellps=WGS84", "kingston");
}

TEST(NetProjection, GridConvergenceAndScaleMatchTransverseMercator) {
  const NetProjection p = kingston();
  const GeographicLib::TransverseMercator& tm = GeographicLib::TransverseMercator::UTM();
  for (const auto& [x, y] :
       {std::pair{0.0, 0.0}, std::pair{6400.0, 3100.0}, std::pair{12885.6, 6247.2}, std::pair{-150000.0, 20000.0}}) {
    double lat = 0.0;
    double lon = 0.0;
    double gamma_deg = 0.0;
    double k = 0.0;
    // UTM: false easting 500 km, no false northing in the north, central meridian 6 zone - 183.
    tm.Reverse(-75.0, x + 372597.45 - 500000.0, y + 4897850.27, lat, lon, gamma_deg, k);
    EXPECT_NEAR(p.grid_convergence_rad(x, y), units::deg_to_rad(gamma_deg), 1e-12) << x << "," << y;
    EXPECT_NEAR(p.grid_scale(x, y), k, 1e-12) << x << "," << y;
  }
  // On the central meridian grid north is true north and the scale is k0.
  const Eigen::Vector2d cm = p.to_net(Geodetic{units::deg_to_rad(44.25), units::deg_to_rad(-75.0), 0.0});
  EXPECT_NEAR(p.grid_convergence_rad(cm.x(), cm.y()), 0.0, 1e-12);
  EXPECT_NEAR(p.grid_scale(cm.x(), cm.y()), 0.9996, 1e-12);
}

// Independent of GeographicLib's gamma and k: step 1 m along true north and along a geodesic,
// and see where the step lands on the grid.
TEST(NetProjection, GridConvergenceIsTheGridBearingOfTrueNorth) {
  const NetProjection p = kingston();
  const double x = 6400.0;
  const double y = 3100.0;
  const Geodetic g = p.to_geodetic(x, y, 0.0);
  double lat2 = 0.0;
  double lon2 = 0.0;
  GeographicLib::Geodesic::WGS84().Direct(units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad), 0.0, 1.0, lat2,
                                          lon2);
  const Eigen::Vector2d step =
      p.to_net(Geodetic{units::deg_to_rad(lat2), units::deg_to_rad(lon2), 0.0}) - Eigen::Vector2d(x, y);
  const double gamma = p.grid_convergence_rad(x, y);
  // True north points at grid bearing -gamma; grid distance = k x true distance.
  EXPECT_NEAR(std::atan2(step.x(), step.y()), -gamma, 1e-7);
  EXPECT_NEAR(step.norm(), p.grid_scale(x, y), 1e-7);
  // West of the central meridian the convergence is negative, about (lon - lon0) sin(lat).
  const double dlon = g.lon_rad - units::deg_to_rad(-75.0);
  EXPECT_LT(gamma, 0.0);
  EXPECT_NEAR(gamma, dlon * std::sin(g.lat_rad), std::pow(std::abs(dlon), 3));
}

TEST(NetProjection, UnprojectedNetworkHasNoConvergence) {
  const Geodetic origin{units::deg_to_rad(44.0), units::deg_to_rad(-76.0), 80.0};
  const NetProjection p = NetProjection::from_location("0,0", "!", "x.net.xml", origin);
  EXPECT_EQ(p.grid_convergence_rad(500.0, -300.0), 0.0);
  EXPECT_EQ(p.grid_scale(500.0, -300.0), 1.0);
}

TEST(SumoFiles, XmlAttributeAndSumocfgNetFile) {
  EXPECT_EQ(xml_attribute("<a><location netOffset=\"1,2\" x=\"3\"/></a>", "location", "x"), "3");
  EXPECT_EQ(xml_attribute("<locationx y=\"1\"/><location y=\"2\"/>", "location", "y"), "2");
  EXPECT_FALSE(xml_attribute("<location/>", "location", "y").has_value());
  EXPECT_EQ(net_file_of_sumocfg(std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg"), kGrid);
}

}  // namespace
}  // namespace sumonav::maps
