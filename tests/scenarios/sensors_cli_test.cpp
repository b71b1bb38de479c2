// `sumonav sensors` end to end on the test grid (open sky: no buildings), and its refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";

class SensorsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sumonav_scli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  // A scenario on the grid with `extra` appended (YAML lines).
  std::string scenario(const std::string& extra) const {
    const std::string p = path("s.yaml");
    write_file_atomically(p,
                          "name: grid-sensors\n"
                          "seed: 5\n"
                          "start_time: 2021-06-16T14:00:00Z\n"
                          "duration_s: 200\n"
                          "traffic:\n"
                          "  sumocfg: " +
                              kGrid +
                              "\n"
                              "  equipped: {vehicles: [probe2]}\n" +
                              extra);
    return p;
  }
  test::CommandResult sensors(const std::string& yaml, const std::string& out) const {
    return test::sumonav("sensors " + yaml + " --out " + out);
  }
  fs::path dir_;
};

TEST_F(SensorsCli, WritesEveryFileWithDocumentedColumnsAndSameSeedSameBytes) {
  const std::string s = scenario("sensors:\n  imu: {preset: hg1700}\ngnss: {rate_hz: 2}\n");
  test::CommandResult r = sensors(s, path("a"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = sensors(s, path("b"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"imu_probe2.csv", "odo_probe2.csv", "gnss_obs_probe2.csv", "gnss_fix_probe2.csv",
                        "gnss_probe2.obs", "gnss_probe2.nmea", "gnss.nav", "sensors.json"}) {
    ASSERT_TRUE(fs::exists(path("a") + "/" + f)) << f;
    EXPECT_EQ(read_file(path("a") + "/" + f), read_file(path("b") + "/" + f)) << f;
  }
  const CsvFile imu = CsvFile::read(path("a") + "/imu_probe2.csv");
  EXPECT_EQ(imu.columns()[1], "w_x_radps");
  EXPECT_EQ(imu.columns()[7], "temp_c");  // the unit's temperature reading
  EXPECT_EQ(imu.columns()[8], "err_w_x_radps");
  const Eigen::MatrixXd t = imu.numeric({"t_s"}, {0, imu.rows()});
  EXPECT_NEAR(t(1, 0) - t(0, 0), 0.01, 1e-9);
  const CsvFile odo = CsvFile::read(path("a") + "/odo_probe2.csv");
  EXPECT_NEAR(static_cast<double>(odo.rows()), static_cast<double>(imu.rows()) / 10.0, 1.0);
  const CsvFile fix = CsvFile::read(path("a") + "/gnss_fix_probe2.csv");
  const Eigen::MatrixXd ft = fix.numeric({"t_s"}, {0, fix.rows()});
  EXPECT_NEAR(ft(1, 0) - ft(0, 0), 0.5, 1e-9);  // gnss.rate_hz: 2
  const std::string manifest = read_file(path("a") + "/sensors.json");
  EXPECT_NE(manifest.find("\"preset\": \"hg1700\""), std::string::npos) << manifest;
  EXPECT_NE(read_file(path("a") + "/gnss_probe2.obs").find("RINEX VERSION / TYPE"), std::string::npos);
  EXPECT_EQ(read_file(path("a") + "/gnss_probe2.nmea").rfind("$GPGGA", 0), 0u);
}

// RTKLIB's single-point solution from our RINEX files, for a moving vehicle in open sky with
// every error on, lands within a few metres of the truth (the fix file's error columns give the
// truth at each epoch: truth = fix - error).
TEST_F(SensorsCli, RnxToRtkpSolvesOurRinexWithinMetresOfTruth) {
  if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "sumonav-skip: rnx2rtkp not on PATH (Debian package rtklib; scripts/bootstrap.sh installs it)";
  }
  ASSERT_EQ(sensors(scenario(""), path("out")).code, 0);
  std::ofstream(path("single.conf")) << "pos1-posmode =single\npos1-ionoopt =brdc\npos1-tropopt =saas\n"
                                        "out-timeform =tow\n";
  const std::string cmd = "rnx2rtkp -k " + path("single.conf") + " -p 0 -e -sys G -o " + path("out.pos") + " " +
                          path("out/gnss_probe2.obs") + " " + path("out/gnss.nav") + " > " + path("rtk.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(path("rtk.log"));
  const CsvFile fix = CsvFile::read(path("out/gnss_fix_probe2.csv"));
  std::map<long long, Eigen::Vector3d> truth;  // by GPS time of week in ms
  for (std::size_t i = 0; i < fix.rows(); ++i) {
    if (fix.cell(i, fix.column_index("valid")) != "1") continue;
    const Eigen::MatrixXd row =
        fix.numeric({"gps_tow_s", "lat_deg", "lon_deg", "h_m", "err_east_m", "err_north_m", "err_up_m"}, {i, i + 1});
    const Geodetic p{units::deg_to_rad(row(0, 1)), units::deg_to_rad(row(0, 2)), row(0, 3)};
    const Eigen::Matrix3d c = rot_ecef_to_enu(p.lat_rad, p.lon_rad);
    truth[std::llround(row(0, 0) * 1000.0)] = geodetic_to_ecef(p) - c.transpose() * row.block<1, 3>(0, 4).transpose();
  }
  std::ifstream pos(path("out.pos"));
  std::vector<double> errors;
  for (std::string line; std::getline(pos, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    double week = 0.0, tow = 0.0, x = 0.0, y = 0.0, z = 0.0;
    in >> week >> tow >> x >> y >> z;
    const auto it = truth.find(std::llround(tow * 1000.0));
    if (it == truth.end()) continue;
    errors.push_back((Eigen::Vector3d(x, y, z) - it->second).norm());
  }
  ASSERT_GT(errors.size(), 100u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  std::printf("[ RTKLIB   ] %zu epochs: 3D error median %.2f m, 95th percentile %.2f m\n", errors.size(), median, p95);
  EXPECT_LT(median, 4.0);
  EXPECT_LT(p95, 10.0);
}

// An edge zone (a tunnel) takes every satellite away exactly while the vehicle is on it.
TEST_F(SensorsCli, EdgeZoneRemovesTheSatellitesOnItsEdgeOnly) {
  const test::CommandResult r =
      sensors(scenario("outages:\n  - {zone: tunnel, edges: [e31_32], visible: 0}\n"), path("zone"));
  ASSERT_EQ(r.code, 0) << r.output;
  const CsvFile fix = CsvFile::read(path("zone") + "/gnss_fix_probe2.csv");
  const std::size_t valid = fix.column_index("valid");
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < fix.rows(); ++i) invalid += fix.cell(i, valid) == "0" ? 1u : 0u;
  // One ~100 m block at up to 13.9 m/s: several seconds, but far from the whole drive.
  EXPECT_GE(invalid, 3u);
  EXPECT_LT(invalid, fix.rows() / 3);
  const std::string obs = read_file(path("zone") + "/gnss_obs_probe2.csv");
  EXPECT_NE(obs.find(",outage,"), std::string::npos);
}

struct BadScenario {
  const char* name;
  const char* yaml;
  const char* message;
};

class SensorsCliBad : public SensorsCli, public ::testing::WithParamInterface<BadScenario> {};

TEST_P(SensorsCliBad, ExitsTwoWithThePreciseMessageAndWritesNothing) {
  const BadScenario& b = GetParam();
  std::string yaml = b.yaml;
  if (yaml.find("BAD_NAV") != std::string::npos) {
    write_file_atomically(path("bad.rnx"),
                          "     3.04           N: GNSS NAV DATA    G: GPS              RINEX VERSION / TYPE\n"
                          "                                                            END OF HEADER\n"
                          "G05 2021 04 29 22 00 00 not-a-number\n");
    yaml.replace(yaml.find("BAD_NAV"), 7, path("bad.rnx"));
  }
  const test::CommandResult r = sensors(scenario(yaml), path("out"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("s.yaml:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("out"))) << "no output folder on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Table, SensorsCliBad,
    ::testing::Values(
        BadScenario{"UnknownPreset", "sensors:\n  imu: {preset: adi-mem}\n", "did you mean 'adi-mems'"},
        BadScenario{"NegativeSigma", "sensors:\n  imu: {gyro.arw_deg_rt_h: -1}\n", "gyro.arw_deg_rt_h = -1"},
        BadScenario{"UnknownImuField", "sensors:\n  imu: {gyro: {arw_deg_rt: 1}}\n", "gyro.arw_deg_rt"},
        BadScenario{"MaskOutOfRange", "gnss: {mask_deg: 95}\n", "mask_deg = 95"},
        BadScenario{"NavFileDoesNotParse", "gnss:\n  constellation: {rinex_nav: BAD_NAV}\n", "bad.rnx:3"},
        BadScenario{"OutagePastTheEnd", "outages:\n  - {start_s: 150, duration_s: 120, visible: 0}\n",
                    "ends after the scenario's duration_s"},
        BadScenario{"TooManyVisible", "outages:\n  - {start_s: 10, duration_s: 20, visible: 40}\n",
                    "more than the constellation's"},
        BadScenario{"UnknownNlosMode", "gnss:\n  canyon: {nlos: bounce}\n", "unknown key 'bounce'"},
        BadScenario{"UnknownZoneEdge", "outages:\n  - {zone: tunnel, edges: [no-such-edge], visible: 0}\n",
                    "unknown key 'no-such-edge' in the network's edges (zone 'tunnel')"},
        BadScenario{"CanyonWithoutBuildings", "gnss:\n  canyon: {enabled: true}\n", "names no 'buildings' file"}),
    [](const ::testing::TestParamInfo<BadScenario>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace sumonav
