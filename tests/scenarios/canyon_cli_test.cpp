// `sumonav canyon` end to end: the test grid (no buildings: open sky, an edge zone and a
// polygon zone) and Kingston's downtown loop among its buildings; bad --edges / --time / --route
// exit 2 and write nothing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
const std::string kKingston = std::string(SUMONAV_SCENARIOS_DIR) + "/kingston-sensors.yaml";

class CanyonCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(::testing::TempDir()) / ("sumonav_canyon_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    write_file_atomically(
        path("grid.yaml"),
        "name: grid-canyon\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 600\n"
        "traffic:\n  sumocfg: " +
            kGrid +
            "\n  equipped: {vehicles: [probe]}\n"
            "outages:\n  - {zone: tunnel, edges: [e11_12], visible: 0}\n"
            "  - {zone: plaza, polygon: [[-20, -20], [120, -20], [120, 120], [-20, 120]], visible: 2}\n");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string path(const std::string& name) { return (root_ / name).string(); }
  static fs::path root_;
};
fs::path CanyonCli::root_;

double number(const CsvFile& csv, std::size_t row, const std::string& column) {
  return std::stod(csv.cell(row, csv.column_index(column)));
}

TEST_F(CanyonCli, GridOpenSkyWithZones) {
  const test::CommandResult r = test::sumonav("canyon " + path("grid.yaml") + " --step 20 --out " + path("grid"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("road with an LC fix"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(path("grid") + "/canyon.html"), std::string::npos) << r.output;
  for (const char* f : {"canyon.csv", "canyon.json", "canyon.html"})
    EXPECT_TRUE(fs::is_regular_file(path("grid/") + f)) << f;
  const CsvFile csv = CsvFile::read(path("grid/canyon.csv"));
  ASSERT_GT(csv.rows(), 50u);
  std::size_t tunnel = 0, plaza = 0, open = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const std::string zone = csv.cell(i, csv.column_index("in_zone"));
    const double received = number(csv, i, "received");
    EXPECT_EQ(number(csv, i, "blocked"), 0.0);  // no buildings
    EXPECT_EQ(number(csv, i, "nlos"), 0.0);
    if (zone == "tunnel") {
      ++tunnel;
      EXPECT_EQ(csv.cell(i, csv.column_index("edge")), "e11_12");
      EXPECT_EQ(received, 0.0);
      EXPECT_EQ(number(csv, i, "tc_aiding_pct"), 0.0);
    } else if (zone == "plaza") {
      ++plaza;
      EXPECT_EQ(received, 2.0);
      EXPECT_EQ(number(csv, i, "lc_fix_pct"), 0.0);
      EXPECT_EQ(number(csv, i, "tc_aiding_pct"), 100.0);
      EXPECT_TRUE(csv.cell(i, csv.column_index("pdop")).empty());
    } else {
      ++open;
      EXPECT_GE(received, 5.0);
      EXPECT_EQ(number(csv, i, "lc_fix_pct"), 100.0);
      EXPECT_LT(number(csv, i, "pdop"), 6.0);
    }
  }
  EXPECT_GT(tunnel, 3u);
  EXPECT_GT(plaza, 3u);
  EXPECT_GT(open, 30u);
  const nlohmann::json j = nlohmann::json::parse(read_file(path("grid/canyon.json")));
  EXPECT_EQ(j["points"].get<std::size_t>(), csv.rows());
  EXPECT_GT(j["lc_fix_share"].get<double>(), 0.5);
  EXPECT_LT(j["lc_fix_share"].get<double>(), 1.0);
  EXPECT_GT(j["tc_aiding_share"].get<double>(), j["lc_fix_share"].get<double>());
  EXPECT_EQ(j["epochs"]["count"], 1);
  EXPECT_EQ(j["worst_edges"][0]["edge"], "e11_12");
  const std::string html = read_file(path("grid/canyon.html"));
  for (const char* id : {"fig-canyon-map", "fig-canyon-sky-1", "fig-canyon-sky-2"}) {
    EXPECT_NE(html.find(std::string("figure id=\"") + id + "\""), std::string::npos) << id;
  }
  EXPECT_NE(html.find("tunnel (0 satellites)"), std::string::npos);
  for (const char* fetch : {"src=\"http", "href=\"http", "url(http", "@import"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
}

TEST_F(CanyonCli, SpanAndEdgesAndRoute) {
  test::CommandResult r =
      test::sumonav("canyon " + path("grid.yaml") + " --edges e00_01,e01_11 --span 0:120 --out " + path("span"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read_file(path("span/canyon.json")));
  EXPECT_EQ(j["epochs"]["count"], 121);
  EXPECT_EQ(j["edges"], 2);
  const CsvFile csv = CsvFile::read(path("span/canyon.csv"));
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const std::string e = csv.cell(i, csv.column_index("edge"));
    EXPECT_TRUE(e == "e00_01" || e == "e01_11") << e;
  }
  // A named route and a vehicle's inline route of the grid's route file.
  r = test::sumonav("canyon " + path("grid.yaml") + " --route probe_loop --out " + path("route1"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(path("route1/canyon.json")))["edges"], 8);
  r = test::sumonav("canyon " + path("grid.yaml") + " --route probe2 --out " + path("route2"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(path("route2/canyon.json")))["edges"], 12);
}

TEST_F(CanyonCli, BadInputExitsTwoAndWritesNothing) {
  const auto bad = [&](const std::string& args, const std::string& name, const std::string& want) {
    const test::CommandResult r = test::sumonav("canyon " + path("grid.yaml") + " " + args + " --out " + path(name));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(want), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path(name))) << args;
  };
  bad("--edges e00_01,e99_98", "bad-edges", "e99_98");
  bad("--edges e00_0l", "bad-edges2", "did you mean 'e00_01'");
  bad("--time 601", "bad-time", "--time");
  bad("--time=-1", "bad-time2", "--time");
  bad("--span 100:50", "bad-span", "--span");
  bad("--route prob", "bad-route", "did you mean 'probe'");
  bad("--time 5 --span 0:10", "both", "exclude");
  bad("--step 0", "bad-step", "--step");
  for (const auto& e : fs::directory_iterator(root_)) {
    EXPECT_EQ(e.path().filename().string().find(".staging"), std::string::npos) << e.path();
  }
}

TEST_F(CanyonCli, KingstonDowntownHasFewerFixesThanTheOpenPart) {
  test::CommandResult r =
      test::sumonav("canyon " + kKingston + " --route rmc-downtown-loop --span 0:600 --out " + path("kingston"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::cout << r.output;
  const CsvFile csv = CsvFile::read(path("kingston/canyon.csv"));
  // Downtown: the block of docs/buildings.md's benchmark (x 8300-9300, y 300-1300 m).
  double down = 0.0, open = 0.0, down_nlos = 0.0;
  std::size_t n_down = 0, n_open = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const double x = number(csv, i, "x_m"), y = number(csv, i, "y_m");
    const bool downtown = x > 8300.0 && x < 9300.0 && y > 300.0 && y < 1300.0;
    (downtown ? down : open) += number(csv, i, "lc_fix_pct");
    if (downtown) down_nlos += number(csv, i, "nlos");
    ++(downtown ? n_down : n_open);
  }
  ASSERT_GT(n_down, 50u);
  ASSERT_GT(n_open, 10u);
  down /= static_cast<double>(n_down);
  open /= static_cast<double>(n_open);
  std::cout << "LC fix: downtown " << down << " % of epochs (" << n_down << " points), elsewhere " << open << " % ("
            << n_open << " points); NLOS downtown " << down_nlos / static_cast<double>(n_down) << "\n";
  EXPECT_LT(down, open - 5.0);
  EXPECT_GT(down_nlos, 0.0);
  const nlohmann::json j = nlohmann::json::parse(read_file(path("kingston/canyon.json")));
  EXPECT_EQ(j["buildings"]["buildings"], 3476);
  EXPECT_LT(j["lc_fix_share"].get<double>(), 1.0);
  const std::string html = read_file(path("kingston/canyon.html"));
  for (const char* id : {"fig-canyon-map", "fig-canyon-sky-1", "fig-canyon-sky-4"}) {
    EXPECT_NE(html.find(std::string("figure id=\"") + id + "\""), std::string::npos) << id;
  }
  EXPECT_NE(html.find("fill-rule=\"evenodd\""), std::string::npos);  // an obstruction mask
  // Bad input on the real map: exit 2, nothing written.
  r = test::sumonav("canyon " + kKingston + " --edges nope --out " + path("kingston-bad"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(path("kingston-bad")));
  r = test::sumonav("canyon " + kKingston + " --time 901 --out " + path("kingston-late"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(path("kingston-late")));
}

TEST_F(CanyonCli, ReportRendersInChromium) {
  if (test::shell("command -v chromium").code != 0) {
    const char* need = std::getenv("SUMONAV_REQUIRE_BROWSER");
    if (need != nullptr && std::string(need) == "1") FAIL() << "SUMONAV_REQUIRE_BROWSER=1 but chromium is missing";
    GTEST_SKIP() << "sumonav-skip: chromium is not installed (scripts/bootstrap.sh installs it)";
  }
  const std::string out = path("browser");
  if (!fs::exists(out + "/canyon.html")) {
    const test::CommandResult r = test::sumonav("canyon " + path("grid.yaml") + " --span 0:60 --out " + out);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const test::CommandResult r = test::shell(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run "
      "--user-data-dir=" +
      path("chromium-profile") +
      " --window-size=1200,3000 --virtual-time-budget=10000 "
      "--dump-dom file://" +
      out + "/canyon.html");
  EXPECT_NE(r.output.find("<title>report-ok</title>"), std::string::npos) << r.output.substr(0, 2000);
}

}  // namespace
}  // namespace sumonav
