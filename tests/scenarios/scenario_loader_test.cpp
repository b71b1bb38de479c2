#include "sumonav/scenarios/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::scenarios {
namespace {

namespace fs = std::filesystem;

class ScenarioLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sumonav_scn_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    fs::copy_file(std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg", dir_ / "grid.sumocfg",
                  fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string p = (dir_ / "s.yaml").string();
    write_file_atomically(p, text);
    return p;
  }
  std::string error_of(const std::string& text) {
    try {
      (void)load_scenario(write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no ConfigError";
  }
  static constexpr const char* kGood =
      "name: grid-test\n"
      "seed: 7\n"
      "start_time: 2021-06-16T14:00:00Z\n"
      "duration_s: 300\n"
      "traffic:\n"
      "  sumocfg: grid.sumocfg\n"
      "  step_s: 0.1\n"
      "  equipped: {vehicles: [probe, probe2], random: 2}\n"
      "truth: {rate_hz: 50}\n";
  fs::path dir_;
};

TEST_F(ScenarioLoader, ReadsAValidScenarioInSiUnits) {
  const Scenario s = load_scenario(write(kGood));
  EXPECT_EQ(s.name, "grid-test");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.duration_s, 300.0);
  EXPECT_EQ(s.traffic.end_s, 300.0);
  EXPECT_EQ(s.traffic.sumocfg, (dir_ / "grid.sumocfg").lexically_normal().string());
  EXPECT_EQ(s.equipped.vehicles, (std::vector<std::string>{"probe", "probe2"}));
  EXPECT_EQ(s.equipped.random, 2);
  EXPECT_EQ(s.truth.rate_hz, 50.0);
  // 2021-06-16 is a Wednesday of GPS week 2162; 14:00 UTC + 18 s.
  EXPECT_EQ(s.start_gps.week, 2162);
  EXPECT_DOUBLE_EQ(s.start_gps.tow_s, 3 * 86400.0 + 14 * 3600.0 + 18.0);
}

TEST_F(ScenarioLoader, UnknownKeyGetsFileLineColumnAndSuggestion) {
  const std::string msg = error_of(std::string(kGood) + "buidings: x.poly.xml\n");
  EXPECT_NE(msg.find("s.yaml:10:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'buidings'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'buildings'?"), std::string::npos) << msg;
  const std::string nested = error_of(
      "name: a\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 10\ntraffic:\n  sumocfg: grid.sumocfg\n"
      "  stepsize: 0.1\n  equipped: {vehicles: [probe]}\n");
  EXPECT_NE(nested.find("s.yaml:6:3"), std::string::npos) << nested;
  EXPECT_NE(nested.find("did you mean 'step_s'?"), std::string::npos) << nested;
}

TEST_F(ScenarioLoader, TypesRangesFilesAndTimesAreChecked) {
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = kGood;
    t.replace(t.find(from), from.size(), to);
    return error_of(t);
  };
  std::string msg = replace("duration_s: 300", "duration_s: soon");
  EXPECT_NE(msg.find("s.yaml:4:13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'duration_s' must be a number"), std::string::npos) << msg;
  msg = replace("step_s: 0.1", "step_s: 5");
  EXPECT_NE(msg.find("'step_s' must be in [0.001, 1]"), std::string::npos) << msg;
  msg = replace("sumocfg: grid.sumocfg", "sumocfg: nowhere.sumocfg");
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  EXPECT_NE(msg.find("s.yaml:6:12"), std::string::npos) << msg;
  msg = replace("2021-06-16T14:00:00Z", "2021-02-30T14:00:00Z");
  EXPECT_NE(msg.find("s.yaml:3:13"), std::string::npos) << msg;
  msg = replace("seed: 7", "seed: -1");
  EXPECT_NE(msg.find("'seed' must be in"), std::string::npos) << msg;
  msg = replace("  equipped: {vehicles: [probe, probe2], random: 2}\n", "");
  EXPECT_NE(msg.find("no vehicle is equipped"), std::string::npos) << msg;
  msg = error_of("name: [unclosed\n");
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  msg = error_of("start_time: 2021-06-16T14:00:00Z\n");
  EXPECT_NE(msg.find("missing required key 'name'"), std::string::npos) << msg;
  EXPECT_THROW(load_scenario((dir_ / "absent.yaml").string()), ConfigError);
}

}  // namespace
}  // namespace sumonav::scenarios
