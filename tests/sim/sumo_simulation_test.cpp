#include "sumonav/sim/sumo_simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/sim/route_validation.hpp"
#include "sumonav/sim/sumo_traci_simulation.hpp"
#include "traffic_step_equality.hpp"

namespace sumonav::sim {
namespace {

const std::string kGridDir = std::string(SUMONAV_SIM_DATA_DIR) + "/grid";

SumoConfig grid_config() {
  SumoConfig c;
  c.sumocfg = kGridDir + "/grid.sumocfg";
  c.end_s = 200.0;
  return c;
}

TEST(SumoSimulation, StepsVehiclesAppearAndLeave) {
  SumoSimulation sim(grid_config());
  TrafficStep step;
  std::set<std::string> departed;
  std::set<std::string> arrived;
  std::size_t max_vehicles = 0;
  int steps = 0;
  double last_t = -0.1;  // the first step's states are those of the begin time, 0 s (SUMO's clock)
  while (sim.step(step)) {
    ++steps;
    EXPECT_NEAR(step.t_s - last_t, 0.1, 1e-9);
    last_t = step.t_s;
    departed.insert(step.departed.begin(), step.departed.end());
    arrived.insert(step.arrived.begin(), step.arrived.end());
    max_vehicles = std::max(max_vehicles, step.vehicles.size());
    for (const VehicleState& v : step.vehicles) {
      ASSERT_GE(v.speed_mps, 0.0);
      ASSERT_GE(v.heading_rad, 0.0);
      ASSERT_LT(v.heading_rad, 2 * 3.14159266);
      ASSERT_FALSE(v.edge_id.empty());
    }
  }
  EXPECT_EQ(steps, 2000);
  EXPECT_TRUE(departed.count("probe"));
  EXPECT_TRUE(departed.count("probe2"));
  EXPECT_TRUE(arrived.count("probe2"));  // its 1.75 km route takes about 130 s
  EXPECT_FALSE(arrived.count("probe"));  // its route takes about 1070 s
  EXPECT_GT(max_vehicles, 10u);
}

TEST(SumoSimulation, GeoConversionEqualsTheNetworksOwn) {
  SumoSimulation sim(grid_config());
  TrafficStep step;
  int checked = 0;
  for (int k = 0; k < 300 && sim.step(step); ++k) {
    for (const VehicleState& v : step.vehicles) {
      const Geodetic s = sim.sumo_geo(v.x_m, v.y_m);
      ASSERT_NEAR(v.position.lat_rad, s.lat_rad, 1e-11);  // 0.06 mm
      ASSERT_NEAR(v.position.lon_rad, s.lon_rad, 1e-11);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(SumoSimulation, SubscriptionsGiveTheSameStatesAsGetters) {
  std::vector<TrafficStep> by_getters;
  {
    SumoSimulation sim(grid_config());
    TrafficStep s;
    for (int k = 0; k < 400 && sim.step(s); ++k) by_getters.push_back(s);
  }
  SumoConfig c = grid_config();
  c.extraction = StateExtraction::subscriptions;
  SumoSimulation sim(c);
  TrafficStep s;
  for (std::size_t k = 0; k < by_getters.size(); ++k) {
    ASSERT_TRUE(sim.step(s));
    test::expect_same_step(by_getters[k], s);
  }
}

TEST(SumoSimulation, OnlyOneSimulationPerProcess) {
  SumoSimulation sim(grid_config());
  EXPECT_THROW(SumoSimulation second(grid_config()), ConfigError);
}

TEST(SumoSimulation, SelectedVehiclesOnly) {
  SumoConfig c = grid_config();
  c.only_vehicles = {"probe"};
  SumoSimulation sim(c);
  TrafficStep s;
  for (int k = 0; k < 100 && sim.step(s); ++k) {
    ASSERT_EQ(s.vehicles.size(), 1u);
    EXPECT_EQ(s.vehicles[0].vehicle_id, "probe");
  }
}

// The step length is SUMO's own, read once loaded: 0.5 s is exact, and 0.1234 s, which SUMO's
// millisecond clock rounds to 0.123 s, is refused rather than run on a clock that is not the
// configuration's; the process can load SUMO again afterwards.
TEST(SumoSimulation, TheStepLengthIsSumosOwn) {
  SumoConfig half = grid_config();
  half.step_s = 0.5;
  {
    SumoSimulation sim(half);
    EXPECT_EQ(sim.step_length_s(), 0.5);
  }
  SumoConfig rounded = grid_config();
  rounded.step_s = 0.1234;
  try {
    SumoSimulation sim(rounded);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(
        std::string(e.what()).find("SUMO (libsumo): SUMO steps at 0.123 s, the sumonav configuration at 0.1234 s"),
        std::string::npos)
        << e.what();
  }
  SumoSimulation ok(grid_config());
  EXPECT_EQ(ok.step_length_s(), 0.1);
  TrafficStep s;
  EXPECT_TRUE(ok.step(s));
}

TEST(SumoSimulation, BrokenInputGivesSumosMessage) {
  SumoConfig c;
  c.net_file = kGridDir + "/grid.net.xml";
  c.route_files = {kGridDir + "/does-not-exist.rou.xml"};
  try {
    SumoSimulation sim(c);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("does-not-exist.rou.xml"), std::string::npos) << e.what();
  }
  // The process can load SUMO again afterwards.
  SumoSimulation ok(grid_config());
  TrafficStep s;
  EXPECT_TRUE(ok.step(s));
}

}  // namespace
}  // namespace sumonav::sim

namespace sumonav::sim {
namespace {

TEST(RouteValidation, NonFiniteValuesAndUnsortedDeparturesAreCaughtBeforeSumo) {
  const std::string dir = ::testing::TempDir();
  const std::string nan_file = dir + "/nan.rou.xml";
  write_file_atomically(nan_file,
                        "<routes>\n  <vType id=\"t\" accel=\"2.6\"/>\n  <vehicle id=\"a\" depart=\"0\" "
                        "departSpeed=\"nan\" route=\"r\"/>\n</routes>\n");
  try {
    validate_route_file(nan_file);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.rou.xml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("departSpeed"), std::string::npos) << e.what();
  }
  const std::string unsorted = dir + "/unsorted.rou.xml";
  write_file_atomically(unsorted,
                        "<routes>\n  <vehicle id=\"a\" depart=\"5\" route=\"r\"/>\n  <flow id=\"f\" "
                        "begin=\"0\" end=\"9\" period=\"2\" route=\"r\"/>\n</routes>\n");
  try {
    validate_route_file(unsorted);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("unsorted.rou.xml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'f' departs at 0"), std::string::npos) << e.what();
  }
  // Through the adapter: SUMO is never started on the bad file.
  SumoConfig c;
  c.net_file = kGridDir + "/grid.net.xml";
  c.route_files = {unsorted};
  EXPECT_THROW(SumoSimulation sim(c), DataError);
  EXPECT_NO_THROW(validate_route_file(kGridDir + "/grid.rou.xml"));
  EXPECT_EQ(route_files_of_sumocfg(kGridDir + "/grid.sumocfg"), std::vector<std::string>{kGridDir + "/grid.rou.xml"});
}

}  // namespace
}  // namespace sumonav::sim

namespace sumonav::sim {
namespace {

// TraCI mode: a separate sumo process, read over loopback, gives the embedded run's states.
TEST(SumoTraciSimulation, GivesTheEmbeddedRunsStates) {
  SumoConfig c = grid_config();
  c.end_s = 60.0;
  std::vector<TrafficStep> embedded;
  {
    SumoSimulation sim(c);
    TrafficStep s;
    while (sim.step(s)) embedded.push_back(s);
  }
  std::unique_ptr<SumoTraciSimulation> traci = SumoTraciSimulation::launch(c, "sumo");
  TrafficStep s;
  std::size_t k = 0;
  while (traci->step(s)) {
    ASSERT_LT(k, embedded.size());
    test::expect_same_step(embedded[k], s);
    ++k;
  }
  EXPECT_EQ(k, embedded.size());
}

TEST(SumoTraciSimulation, NoServerIsADataError) {
  EXPECT_THROW(SumoTraciSimulation(grid_config(), 1, "localhost", 0), DataError);
}

}  // namespace
}  // namespace sumonav::sim

namespace sumonav::sim {
namespace {

// Every spelling of a non-finite value SUMO's XML parser hands to std::stod (each of these made
// libsumo abort its host, or SUMO refuse the file, in the hostile-input battery of issue 20),
// in a route file or a vType of an additional file, is caught with its file, line and name.
TEST(RouteValidation, SeesValuesAsSumosXmlParserDoes) {
  const std::string dir = ::testing::TempDir();
  const std::vector<std::pair<std::string, std::string>> cases = {{"departSpeed='nan'", "nan"},
                                                                  {"departSpeed=\" nan\"", " nan"},
                                                                  {"departSpeed = \"nan\"", "nan"},
                                                                  {"departSpeed=\"&#110;an\"", "nan"},
                                                                  {"departSpeed=\"&#x6E;AN\"", "nAN"},
                                                                  {"departSpeed=\"nan(1)\"", "nan(1)"},
                                                                  {"departSpeed=\"1e999\"", "1e999"},
                                                                  {"departSpeed=\"-inf\"", "-inf"},
                                                                  {"departSpeed=\"Infinity \"", "Infinity "},
                                                                  {"departSpeed=\n    \"nan\"", "nan"}};
  int k = 0;
  for (const auto& [attribute, shown] : cases) {
    const std::string file = dir + "/hostile" + std::to_string(k++) + ".rou.xml";
    write_file_atomically(
        file, "<routes>\n  <vehicle id=\"nancy\" depart=\"0\" route=\"r\"\n    " + attribute + "/>\n</routes>\n");
    try {
      validate_route_file(file);
      ADD_FAILURE() << attribute << " passed";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file + ":3: attribute 'departSpeed' of <vehicle> is '" + shown + "'"), std::string::npos) << m;
    }
  }
  const std::string additional = dir + "/vtypes.add.xml";
  write_file_atomically(additional,
                        "<additional>\n  <vType id=\"t\" decel=\"4.5\"\n         accel=\"NaN\"/>\n</additional>\n");
  try {
    validate_route_file(additional);
    ADD_FAILURE() << "a NaN accel passed";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("vtypes.add.xml:3: attribute 'accel' of <vType> is 'NaN'"), std::string::npos)
        << e.what();
  }
  const std::string entities = dir + "/entities.rou.xml";
  write_file_atomically(entities,
                        "<!DOCTYPE routes [<!ENTITY v \"nan\">]>\n<routes>\n  <vehicle id=\"a\" depart=\"0\" "
                        "departSpeed=\"&v;\"/>\n</routes>\n");
  try {
    validate_route_file(entities);
    ADD_FAILURE() << "an entity declaration passed";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("entities.rou.xml:3: unknown entity '&v;'"), std::string::npos) << e.what();
  }
  // Names that begin like a non-finite number or are one (text attributes), and finite numbers
  // in any spelling, pass.
  const std::string fine = dir + "/fine.rou.xml";
  write_file_atomically(fine,
                        "<?xml version=\"1.0\"?>\n<routes>\n  <vType id=\"infantry\" accel=\" 2.6 \" "
                        "decel='0x1.2p2'/>\n  <vehicle id=\"nancy\" type=\"infantry\" depart=\"1e1\" "
                        "departSpeed=\"max\"/>\n  <vehicle id=\"Infinity\" type=\"infantry\" depart=\"11\" "
                        "route=\"NaN\"/>\n</routes>\n");
  EXPECT_NO_THROW(validate_route_file(fine));
  // SUMO loads an additional file whole: its vehicles need no order.
  const std::string unordered = dir + "/unordered.add.xml";
  write_file_atomically(unordered,
                        "<additional>\n  <vehicle id=\"b\" depart=\"9\"/>\n  <vehicle id=\"a\" "
                        "depart=\"1\"/>\n</additional>\n");
  EXPECT_NO_THROW(validate_sumo_input(unordered, SumoInput::additional));
  EXPECT_THROW(validate_sumo_input(unordered, SumoInput::routes), DataError);
  // Through the adapter: the additional files of the config are screened too.
  SumoConfig c = grid_config();
  c.additional_files = {additional};
  try {
    SumoSimulation sim(c);
    ADD_FAILURE() << "SUMO started on a NaN accel";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("vtypes.add.xml:3"), std::string::npos) << e.what();
  }
}

// The file lists of a .sumocfg are read as SUMO reads them: a commented-out option is no
// option, and either quote holds a value.
TEST(RouteValidation, TheSumocfgsFileListsAreReadAsSumoReadsThem) {
  const std::string dir = ::testing::TempDir();
  const std::string cfg = dir + "/lists.sumocfg";
  write_file_atomically(cfg,
                        "<configuration>\n  <!-- <additional-files value=\"old.add.xml\"/> -->\n  <input>\n"
                        "    <route-files value = 'a.rou.xml, b.rou.xml'/>\n    <additional-files "
                        "value=\"new.add.xml\"/>\n  </input>\n</configuration>\n");
  const auto in_dir = [&dir](const char* f) { return (std::filesystem::path(dir) / f).lexically_normal().string(); };
  EXPECT_EQ(route_files_of_sumocfg(cfg), (std::vector<std::string>{in_dir("a.rou.xml"), in_dir("b.rou.xml")}));
  EXPECT_EQ(additional_files_of_sumocfg(cfg), std::vector<std::string>{in_dir("new.add.xml")});
}

TEST(RouteValidation, CommentedOutDemandIsIgnored) {
  const std::string file = ::testing::TempDir() + "/commented.rou.xml";
  write_file_atomically(file,
                        "<routes>\n  <!-- <vehicle id=\"old\" depart=\"50\" departSpeed=\"nan\"/> -->\n"
                        "  <!--\n  <vehicle id=\"older\" depart=\"90\"/>\n  -->\n"
                        "  <vehicle id=\"a\" depart=\"10\" route=\"r\"/>\n</routes>\n");
  EXPECT_NO_THROW(validate_route_file(file));
}

TEST(SumoConfigFile, SettingsOfTheSumocfgAreKept) {
  const std::string file = ::testing::TempDir() + "/settings.sumocfg";
  write_file_atomically(file,
                        "<configuration><input><net-file value=\"x.net.xml\"/></input>"
                        "<time><begin value=\"20\"/><step-length value=\"0.5\"/></time>"
                        "<processing><lanechange.duration value=\"2\"/></processing>"
                        "<random_number><seed value=\"7\"/></random_number></configuration>");
  SumoConfig c;
  c.sumocfg = file;
  adopt_sumocfg_settings(c);
  EXPECT_EQ(c.begin_s, 20.0);
  EXPECT_EQ(c.step_s, 0.5);
  EXPECT_EQ(c.lanechange_duration_s, 2.0);
  EXPECT_EQ(c.seed, 7u);
}

}  // namespace
}  // namespace sumonav::sim
