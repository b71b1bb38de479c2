#include "sumonav/sim/net_projection.hpp"

#include <gtest/gtest.h>


#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sim {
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

TEST(SumoFiles, XmlAttributeAndSumocfgNetFile) {
  EXPECT_EQ(xml_attribute("<a><location netOffset=\"1,2\" x=\"3\"/></a>", "location", "x"), "3");
  EXPECT_EQ(xml_attribute("<locationx y=\"1\"/><location y=\"2\"/>", "location", "y"), "2");
  EXPECT_FALSE(xml_attribute("<location/>", "location", "y").has_value());
  EXPECT_EQ(net_file_of_sumocfg(std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg"), kGrid);
}

}  // namespace
}  // namespace sumonav::sim
