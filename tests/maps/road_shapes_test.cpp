// read_road_shapes on the Kingston network (every normal edge, edge shape before lane shape)
// and on malformed networks (DataError with the file and line).

#include "sumonav/maps/road_shapes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::maps {
namespace {

namespace fs = std::filesystem;

const std::string kKingstonNet = std::string(SUMONAV_MAPS_DIR) + "/kingston/kingston.net.xml";

const RoadShape* find(const std::vector<RoadShape>& roads, const std::string& id) {
  for (const RoadShape& r : roads) {
    if (r.edge_id == id) return &r;
  }
  return nullptr;
}

TEST(RoadShapes, KingstonHasEveryNormalEdgeWithItsShape) {
  const std::vector<RoadShape> roads = read_road_shapes(kKingstonNet);
  // As `grep -c '<edge '` minus the internal ones (id=":...").
  const std::string text = read_file(kKingstonNet);
  std::size_t edges = 0;
  std::size_t internal = 0;
  for (std::size_t at = text.find("<edge "); at != std::string::npos; at = text.find("<edge ", at + 6)) {
    ++edges;
    if (text.compare(at, 11, "<edge id=\":") == 0) ++internal;
  }
  ASSERT_GT(internal, 0u);
  EXPECT_EQ(roads.size(), edges - internal);
  std::set<std::string> ids;
  for (const RoadShape& r : roads) {
    EXPECT_FALSE(r.edge_id.empty());
    EXPECT_NE(r.edge_id.front(), ':');
    EXPECT_GE(r.shape_m.size(), 2u) << r.edge_id;
    ids.insert(r.edge_id);
  }
  EXPECT_EQ(ids.size(), roads.size()) << "edge ids are unique";
  // No edge shape: the first lane's.
  const RoadShape* al1 = find(roads, "-al1");
  ASSERT_NE(al1, nullptr);
  ASSERT_EQ(al1->shape_m.size(), 2u);
  EXPECT_DOUBLE_EQ(al1->shape_m[0].x(), 8046.71);
  EXPECT_DOUBLE_EQ(al1->shape_m[0].y(), 1174.94);
  EXPECT_DOUBLE_EQ(al1->shape_m[1].x(), 7391.81);
  EXPECT_DOUBLE_EQ(al1->shape_m[1].y(), 12.33);
  // An edge shape wins over its lanes'.
  const RoadShape* kw1 = find(roads, "-kw1");
  ASSERT_NE(kw1, nullptr);
  ASSERT_EQ(kw1->shape_m.size(), 11u);
  EXPECT_DOUBLE_EQ(kw1->shape_m.front().x(), 7386.70);
  EXPECT_DOUBLE_EQ(kw1->shape_m.front().y(), 0.0);
  EXPECT_DOUBLE_EQ(kw1->shape_m.back().x(), 8844.07);
  EXPECT_DOUBLE_EQ(kw1->shape_m.back().y(), 372.94);
}

class RoadShapesBad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sumonav_roads_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The DataError message of reading `xml`, or "no DataError".
  std::string error_of(const std::string& xml) const {
    const std::string p = (dir_ / "bad.net.xml").string();
    write_file_atomically(p, xml);
    try {
      (void)read_road_shapes(p);
    } catch (const DataError& e) {
      return e.what();
    }
    return "no DataError";
  }
  fs::path dir_;
};

TEST_F(RoadShapesBad, MalformedNetsNameTheFileAndLine) {
  const std::string head = "<?xml version=\"1.0\"?>\n<net>\n";
  std::string m = error_of(head + "  <edge id=\"a\">\n    <lane id=\"a_0\" shape=\"0,0 10,x\"/>\n  </edge>\n</net>\n");
  EXPECT_NE(m.find("bad.net.xml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("'10,x'"), std::string::npos) << m;
  m = error_of(head + "  <edge id=\"a\" shape=\"5,5\">\n  </edge>\n</net>\n");
  EXPECT_NE(m.find("bad.net.xml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("fewer than two points"), std::string::npos) << m;
  m = error_of(head + "  <edge id=\"a\">\n  </edge>\n</net>\n");
  EXPECT_NE(m.find("bad.net.xml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("neither a shape nor a lane"), std::string::npos) << m;
  m = error_of(head + "  <edge id=\"a\">\n    <lane id=\"a_0\" shape=\"0,0 1,1\"/>\n</net>\n");
  EXPECT_NE(m.find("bad.net.xml:5"), std::string::npos) << m;  // </net> does not close <edge>
  m = error_of(head + "  <edge from=\"x\"/>\n</net>\n");
  EXPECT_NE(m.find("bad.net.xml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("without an id"), std::string::npos) << m;
  m = error_of(head + "  <edge id=\"a\"\n</net>\n");  // an unterminated tag, found at the next '<'
  EXPECT_NE(m.find("bad.net.xml:4"), std::string::npos) << m;
  EXPECT_THROW((void)read_road_shapes((dir_ / "missing.net.xml").string()), DataError);
}

TEST_F(RoadShapesBad, InternalEdgesAreSkippedAndLanesAfterTheFirstIgnored) {
  const std::string p = (dir_ / "ok.net.xml").string();
  write_file_atomically(p,
                        "<net>\n"
                        "  <edge id=\":j_0\" function=\"internal\">\n"
                        "    <lane id=\":j_0_0\" shape=\"0,0 1,1\"/>\n"
                        "  </edge>\n"
                        "  <edge id=\"b\">\n"
                        "    <lane id=\"b_0\" shape=\"0,0 10,0,2\"/>\n"
                        "    <lane id=\"b_1\" shape=\"0,3 10,3\"/>\n"
                        "  </edge>\n"
                        "  <edge id=\"c\" shape=\"1,1 2,2 3,3\"/>\n"
                        "</net>\n");
  const std::vector<RoadShape> roads = read_road_shapes(p);
  ASSERT_EQ(roads.size(), 2u);
  EXPECT_EQ(roads[0].edge_id, "b");
  ASSERT_EQ(roads[0].shape_m.size(), 2u);
  EXPECT_EQ(roads[0].shape_m[1], Eigen::Vector2d(10.0, 0.0));
  EXPECT_EQ(roads[1].edge_id, "c");
  EXPECT_EQ(roads[1].shape_m.size(), 3u);
}

}  // namespace
}  // namespace sumonav::maps
