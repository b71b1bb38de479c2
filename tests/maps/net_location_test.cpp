// Reading a SUMO net's <location> and checking it is the UTM geo-reference of the grid.

#include "sumonav/maps/net_location.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sumonav/core/errors.hpp"

namespace sumonav::maps {
namespace {

// As netconvert 1.15 writes it for a 3x4 canyon around Kingston.
const std::string kNet =
    "<net version=\"1.9\">\n"
    "    <location netOffset=\"-381170.95,-4898423.23\" convBoundary=\"0.00,0.00,307.12,405.27\" "
    "origBoundary=\"-76.487878,44.229400,-76.484122,44.233000\" projParameter=\"+proj=utm "
    "+zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"/>\n"
    "    <edge id=\"x\"/>\n</net>\n";

TEST(NetLocation, ParsesEveryAttribute) {
  const NetLocation loc = parse_net_location(kNet, "canyon.net.xml");
  EXPECT_EQ(loc.net_offset_x_m, -381170.95);
  EXPECT_EQ(loc.net_offset_y_m, -4898423.23);
  EXPECT_EQ(loc.conv_boundary_m[2], 307.12);
  EXPECT_EQ(loc.conv_boundary_m[3], 405.27);
  EXPECT_EQ(loc.orig_boundary_deg[0], -76.487878);
  EXPECT_EQ(loc.orig_boundary_deg[3], 44.233);
  EXPECT_EQ(loc.utm_zone, 18);
  EXPECT_NO_THROW(check_utm_location(loc, -76.4878774, 44.2294001, -76.4841226, 44.2329999, 1e-6, "canyon.net.xml"));
}

TEST(NetLocation, RejectsMissingOrForeignGeoReference) {
  const auto message = [](const auto& f) {
    try {
      f();
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message([] { parse_net_location("<net>\n</net>\n", "a.net.xml"); }).find("a.net.xml: no <location> element"),
      std::string::npos);
  std::string bad = kNet;
  bad.replace(bad.find("307.12"), 6, "3o7.12");
  EXPECT_NE(message([&] { parse_net_location(bad, "a.net.xml"); }).find("convBoundary"), std::string::npos);
  std::string plain = kNet;
  plain.replace(plain.find("+proj=utm"), 9, "!");
  const NetLocation none = parse_net_location(plain, "a.net.xml");
  EXPECT_EQ(none.utm_zone, 0);
  EXPECT_NE(message([&] {
              check_utm_location(none, -76.487878, 44.2294, -76.484122, 44.233, 1e-6, "a.net.xml");
            }).find("is not UTM"),
            std::string::npos);
  // Nodes read as metres instead of lon/lat would leave a different origBoundary.
  const NetLocation loc = parse_net_location(kNet, "a.net.xml");
  EXPECT_NE(message([&] {
              check_utm_location(loc, -76.49, 44.2294, -76.484122, 44.233, 1e-6, "a.net.xml");
            }).find("does not match"),
            std::string::npos);
}

}  // namespace
}  // namespace sumonav::maps
