// The route-file reader: named routes, vehicles and flows with inline routes or route
// references, in file order over several files; malformed input with its line; an unknown id
// with the closest known ids. And Kingston's own route files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/route_edges.hpp"

namespace sumonav::maps {
namespace {

namespace fs = std::filesystem;

class RouteEdges : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("sumonav_route_edges_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    write_file_atomically(p, text);
    return p;
  }
  fs::path dir_;
};

constexpr const char* kRoutes = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment with <route id="not-me" edges="x"/> inside -->
<routes>
    <vType id="car"/>
    <route id="loop" edges="a b  c"/>
    <vehicle id="v1" type="car" depart="0">
        <route edges="a -b"/>
        <stop lane="a_0" duration="5"/>
    </vehicle>
    <vehicle id="v2" depart="1" route="loop2"/>
    <trip id="t1" depart="2" from="a" to="c"/>
    <flow id="f1" begin="3" end="9" number="2">
        <route edges="c"/>
    </flow>
</routes>
)";

constexpr const char* kMore = R"(<routes>
    <route id="loop2" edges="c d"/>
</routes>
)";

TEST_F(RouteEdges, ReadsRoutesVehiclesAndFlowsInFileOrder) {
  const std::vector<NamedRoute> r = read_named_routes({write("a.rou.xml", kRoutes), write("b.rou.xml", kMore)});
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].id, "loop");
  EXPECT_EQ(r[0].kind, NamedRoute::Kind::route);
  EXPECT_EQ(r[0].edges, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r[0].line, 5u);
  EXPECT_EQ(r[1].id, "v1");
  EXPECT_EQ(r[1].kind, NamedRoute::Kind::vehicle);
  EXPECT_EQ(r[1].edges, (std::vector<std::string>{"a", "-b"}));
  EXPECT_EQ(r[1].line, 6u);
  EXPECT_EQ(r[2].id, "v2");
  EXPECT_EQ(r[2].edges, (std::vector<std::string>{"c", "d"}));  // from the other file's route
  EXPECT_EQ(r[3].id, "f1");
  EXPECT_EQ(r[3].kind, NamedRoute::Kind::flow);
  EXPECT_EQ(r[3].edges, (std::vector<std::string>{"c"}));
  EXPECT_EQ(r[4].id, "loop2");
  EXPECT_EQ(find_named_route(r, "v1", "--route").edges.size(), 2u);
  EXPECT_EQ(&find_named_route(r, "loop", "--route"), &r[0]);
}

TEST_F(RouteEdges, UnknownIdListsTheClosestOnes) {
  const std::vector<NamedRoute> r = read_named_routes({write("a.rou.xml", kRoutes), write("b.rou.xml", kMore)});
  try {
    find_named_route(r, "lopo", "--route");
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--route: no route, vehicle or flow 'lopo'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'loop'"), std::string::npos) << m;
    EXPECT_NE(m.find("'loop2'"), std::string::npos) << m;
  }
  EXPECT_EQ(closest_names({"abc", "xyz", "abd"}, "abe", 2), (std::vector<std::string>{"abc", "abd"}));
  EXPECT_TRUE(closest_names({}, "x", 3).empty());
}

TEST_F(RouteEdges, MalformedFilesFailWithTheirLine) {
  const auto fails = [&](const std::string& text, const std::string& want) {
    const std::string p = write("bad.rou.xml", text);
    try {
      read_named_routes({p});
      ADD_FAILURE() << "no error for: " << text;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p + ":"), std::string::npos) << e.what();
    }
  };
  fails("<routes>\n  <route id=\"r\" edges=\"a b\">\n</routes>\n", "bad.rou.xml:");  // unclosed <route>
  fails("<routes>\n\n  <route id=\"r\"/>\n</routes>\n", ":3: route 'r' has no 'edges'");
  fails("<routes>\n  <route id=\"r\" edges=\"  \"/>\n</routes>\n", ":2: route 'r' has an empty 'edges'");
  fails("<routes>\n  <route edges=\"a\"/>\n</routes>\n", ":2: <route> without an id");
  fails("<routes>\n  <vehicle id=\"v\" depart=\"0\">\n    <route/>\n  </vehicle>\n</routes>\n",
        ":3: route of 'v' has no 'edges'");
  fails("<routes>\n  <vehicle id=\"v\" depart=\"0\" route=\"nope\"/>\n</routes>\n",
        ":2: 'v' uses route 'nope', which none of the route files defines");
  fails("<routes>\n  <vehicle depart=\"0\"/>\n</routes>\n", ":2: <vehicle> without an id");
  fails("<routes>\n  <route id=r edges=\"a\"/>\n</routes>\n", ":2");  // unquoted attribute
  EXPECT_THROW(read_named_routes({(dir_ / "missing.rou.xml").string()}), Error);
}

TEST(KingstonRoutes, TheDowntownLoopIsThere) {
  const std::string dir = std::string(SUMONAV_MAPS_DIR) + "/kingston/routes/";
  const std::vector<NamedRoute> r = read_named_routes({dir + "test_routes.rou.xml", dir + "background.rou.xml"});
  const NamedRoute& loop = find_named_route(r, "rmc-downtown-loop", "--route");
  EXPECT_EQ(loop.kind, NamedRoute::Kind::vehicle);
  EXPECT_EQ(loop.edges.front(), "rm2");
  EXPECT_EQ(loop.edges.back(), "rm1");
  EXPECT_GT(loop.edges.size(), 100u);
  EXPECT_GT(r.size(), 1000u);
}

}  // namespace
}  // namespace sumonav::maps
