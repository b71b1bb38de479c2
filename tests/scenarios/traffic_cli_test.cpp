// `sumonav truth` and `sumonav record` end to end on the test grid.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

using test::CommandResult;

CommandResult run(const std::string& args) { return test::sumonav(args); }

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";

class TrafficCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sumonav_tcli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

TEST_F(TrafficCli, TruthWritesCsvWithUnitsAndGeoJsonAndReplayMatchesLive) {
  CommandResult r = run("truth " + kGrid + " --vehicles probe2 --duration 200 --out " + path("live"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("maxima"), std::string::npos) << r.output;
  const CsvFile csv = CsvFile::read(path("live") + "/truth_probe2.csv");
  EXPECT_EQ(csv.columns().front(), "t_s");
  EXPECT_EQ(csv.columns()[1], "lat_deg");
  EXPECT_EQ(csv.columns()[13], "f_x_mps2");
  // 100 Hz over the vehicle's ~155 s trip.
  EXPECT_GT(csv.rows(), 14000u);
  const Eigen::MatrixXd t = csv.numeric({"t_s"}, {0, 3});
  EXPECT_NEAR(t(1, 0) - t(0, 0), 0.01, 1e-9);
  const std::string geo = read_file(path("live") + "/tracks.geojson");
  EXPECT_NE(geo.find("\"FeatureCollection\""), std::string::npos);
  EXPECT_NE(geo.find("\"probe2\""), std::string::npos);

  r = run("record " + kGrid + " --duration 200 --out " + path("traffic.bin"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("truth " + kGrid + " --vehicles probe2 --replay " + path("traffic.bin") + " --out " + path("replay"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_file(path("live") + "/truth_probe2.csv"), read_file(path("replay") + "/truth_probe2.csv"));
  // TraCI mode: a sumo process started for the purpose, read over loopback.
  r = run("truth " + kGrid + " --vehicles probe2 --duration 200 --launch sumo --out " + path("traci"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_file(path("live") + "/truth_probe2.csv"), read_file(path("traci") + "/truth_probe2.csv"));
  // A replay stops at --duration like a live run.
  r = run("truth " + kGrid + " --vehicles probe2 --duration 100 --replay " + path("traffic.bin") + " --out " +
          path("short"));
  ASSERT_EQ(r.code, 0) << r.output;
  const CsvFile short_csv = CsvFile::read(path("short") + "/truth_probe2.csv");
  EXPECT_LE(short_csv.numeric({"t_s"}, {short_csv.rows() - 1, short_csv.rows()})(0, 0), 100.0 + 1e-9);
}

// Paths with spaces reach SUMO intact in TraCI mode too (no shell in between).
TEST_F(TrafficCli, LaunchedSumoCopesWithSpacesInPaths) {
  const fs::path grid = dir_ / "my grid";
  fs::create_directories(grid);
  for (const char* f : {"grid.net.xml", "grid.rou.xml", "grid.sumocfg"}) {
    fs::copy_file(fs::path(SUMONAV_SIM_DATA_DIR) / "grid" / f, grid / f);
  }
  const std::string cfg = "\"" + (grid / "grid.sumocfg").string() + "\"";
  const CommandResult r = run("truth " + cfg + " --vehicles probe2 --duration 30 --launch sumo --out " + path("o"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("o") + "/truth_probe2.csv"));
}

TEST_F(TrafficCli, BadInputExitsTwoAndLeavesNothing) {
  struct Case {
    std::string args;
    std::string expect;
  };
  const std::string bad_cfg = path("bad.sumocfg");
  write_file_atomically(bad_cfg, "<configuration><input><net-file value=\"missing.net.xml\"/></input></configuration>");
  const std::vector<Case> cases = {
      {"truth " + kGrid + " --out " + path("o"), "no vehicle to follow"},
      {"truth " + path("nothing.sumocfg") + " --vehicles a --out " + path("o"), "does not exist"},
      {"truth " + path("x.txt") + " --vehicles a --out " + path("o"), "expected a scenario"},
      {"truth " + bad_cfg + " --vehicles a --out " + path("o"), "missing.net.xml"},
      {"truth " + kGrid + " --vehicles nobody --duration 20 --out " + path("o"),
       "1 equipped vehicle never appeared in the traffic: nobody"},
      {"truth " + kGrid + " --vehicles va,vb,vc,vd,ve,vf,vg,vh,vi,vj,vk,vl --duration 20 --out " + path("o"),
       "12 equipped vehicles never appeared in the traffic: va, vb, vc, vd, ve, vf, vg, vh, vi, vj and 2 more"},
      {"truth " + kGrid + " --vehicles probe --rate 0 --out " + path("o"), "--rate"},
      {"truth " + kGrid + " --vehicles probe --replay " + bad_cfg + " --out " + path("o"),
       "not a sumonav traffic recording"},
      {"record " + kGrid + " --out /nonexistent-dir/t.bin", "does not exist"},
      {"truth " + kGrid + " --vehicles probe --replay x.bin --launch sumo --out " + path("o"), "at most one of"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(path("o"))) << c.args;
  }
}

// Issue 20: one bit flipped in a step of a recording moved truth or split a drive in two;
// now the replay refuses the file before writing anything, naming the step and its byte.
TEST_F(TrafficCli, ADamagedRecordingExitsTwoNamingTheStep) {
  CommandResult r = run("record " + kGrid + " --duration 30 --out " + path("traffic.bin"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::string bytes = read_file(path("traffic.bin"));
  // Walk the blocks (12-byte prefix; u32 length, payload, u32 CRC) to step 100's.
  std::size_t at = 12;
  for (int k = 0; k < 100; ++k) {
    std::uint32_t n = 0;
    for (std::size_t i = 0; i < 4; ++i)
      n |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    at += 8 + n;
  }
  bytes[at + 9] = static_cast<char>(bytes[at + 9] ^ 0x01);  // a byte of its payload
  write_file_atomically(path("traffic.bin"), bytes);
  r = run("truth " + kGrid + " --vehicles probe --replay " + path("traffic.bin") + " --out " + path("o"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(path("traffic.bin") + " step 100 (byte " + std::to_string(at) +
                          "): checksum mismatch: the recording is damaged; record it again"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("o")));
}

}  // namespace
}  // namespace sumonav
