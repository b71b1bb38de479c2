// Reading a SUMO net's <location> and checking it is the UTM geo-reference of the grid.

#include "sumonav/maps/net_location.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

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

// What parse_net_location makes of the whole file, or its message.
std::string parsed_whole(const std::string& path) {
  try {
    const NetLocation l = parse_net_location(read_file(path), path);
    return l.proj_parameter + " " + std::to_string(l.net_offset_x_m) + " " + std::to_string(l.conv_boundary_m[3]);
  } catch (const DataError& e) {
    return e.what();
  }
}

std::string read_from_file(const std::string& path) {
  try {
    const NetLocation l = read_net_location(path);
    return l.proj_parameter + " " + std::to_string(l.net_offset_x_m) + " " + std::to_string(l.conv_boundary_m[3]);
  } catch (const DataError& e) {
    return e.what();
  }
}

TEST(NetLocation, ReadFromTheFileEqualsTheWholeTextsWhereverTheElementStands) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sumonav_netloc_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.net.xml").string();
  const std::size_t chunk = 65536;
  const std::size_t at = kNet.find("<location ");
  const std::size_t close = kNet.find('>', at);
  // The element's key and its closing '>' on every side of read_net_location's chunk
  // boundaries, and far beyond the first 64 KiB (a long comment before it).
  std::vector<std::size_t> offsets;
  for (std::size_t k = 0; k <= 12; ++k) offsets.push_back(chunk - at - k);
  offsets.push_back(chunk - close);
  offsets.push_back(chunk - close - 1);
  offsets.push_back(chunk - close + 1);
  offsets.push_back(3 * chunk + 17);
  for (const std::size_t pad : offsets) {
    const std::string text = "<!--" + std::string(pad - 7, ' ') + "-->" + kNet;
    write_file_atomically(path, text);
    const std::string whole = parsed_whole(path);
    EXPECT_NE(whole.find("+zone=18"), std::string::npos) << pad;
    EXPECT_EQ(read_from_file(path), whole) << "padding " << pad;
  }
  // A "<location " that is not closed, or none at all: the same messages.
  write_file_atomically(path, std::string(chunk + 5, ' ') + "<location netOffset=\"0,0\"");
  EXPECT_NE(read_from_file(path).find("not closed"), std::string::npos);
  EXPECT_EQ(read_from_file(path), parsed_whole(path));
  write_file_atomically(path, std::string(2 * chunk, ' ') + "<net></net>");
  EXPECT_NE(read_from_file(path).find("no <location> element"), std::string::npos);
  EXPECT_EQ(read_from_file(path), parsed_whole(path));
  // The real Kingston net.
  const std::string kingston = std::string(SUMONAV_MAPS_DIR) + "/kingston/kingston.net.xml";
  EXPECT_EQ(read_from_file(kingston), parsed_whole(kingston));
  EXPECT_NE(read_from_file(kingston).find("+proj=utm"), std::string::npos);
  const std::string missing = (dir / "missing.net.xml").string();
  EXPECT_EQ(read_from_file(missing).find(missing + ": cannot open file"), 0u);
  EXPECT_EQ(read_from_file(dir.string()), dir.string() + ": is a folder, not a file");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sumonav::maps
