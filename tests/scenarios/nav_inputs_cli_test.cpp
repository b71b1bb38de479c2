// What the commands make of a navigation file and of the systems of an observation log
// (issue 18): the records a RINEX navigation file holds but the models leave out (SBAS, IRNSS,
// Galileo F/NAV) are each said in one warning with their count and the file, and the command
// goes on (exit 0), in `sumonav validate` and `sumonav replay --nav`; on the IGS/DLR merged
// file the counts are the file's own S and I records, counted here by a line scan.
// `sumonav replay --systems` drops the observations of the systems not listed before the fix
// and the filters: on a GPS+Galileo drive, `--systems gps` gives the very files a GPS-only copy
// of the log gives, and a system without records or observations exits 2.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "grid_drive_logs.hpp"
#include "rinex_nav_text.hpp"
#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kMixed = std::string(SUMONAV_GNSS_DATA_DIR) + "/BRDM00DLR_S_20230730000_01D_MN.rnx";

// The lines of `text` that contain `what`.
std::vector<std::string> lines_with(const std::string& text, const std::string& what) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(what) != std::string::npos) out.push_back(line);
  }
  return out;
}

// The records of each system letter after END OF HEADER: a record's first line starts with its
// letter, its continuation lines with blanks.
std::map<char, int> records_by_letter(const std::string& path) {
  std::ifstream in(path);
  std::map<char, int> out;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (header) {
      header = line.find("END OF HEADER") == std::string::npos;
      continue;
    }
    if (!line.empty() && line[0] != ' ') ++out[line[0]];
  }
  return out;
}

class NavInputsCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    logs_ = test::make_grid_drive_logs("sumonav_nav_inputs",
                                       test::grid_drive_scenario("grid-systems", "gnss: {systems: [gps, galileo]}\n"));
    // A GPS-only copy of the observation log (its system column is the fourth).
    std::ifstream in(log("gnss_obs_probe2.csv"));
    std::string gps, line;
    std::getline(in, line);
    gps = line + "\n";
    while (std::getline(in, line)) {
      std::size_t at = 0;
      for (int k = 0; k < 3; ++k) at = line.find(',', at) + 1;
      if (line.compare(at, 2, "G,") == 0) gps += line + "\n";
    }
    write_file_atomically(logs_.out("gnss_obs_gps.csv"), gps);
  }
  static void TearDownTestSuite() { fs::remove_all(logs_.root); }
  static std::string log(const std::string& name) { return logs_.log(name); }
  static std::string out(const std::string& name) { return logs_.out(name); }
  // A replay of the drive, loosely coupled with the KF alone, into out(tag).
  static test::CommandResult replay(const std::string& args, const std::string& tag) {
    return test::sumonav("replay --imu " + log("imu_probe2.csv") + " --odo " + log("odo_probe2.csv") +
                         " --scheme lc2d --method kf " + args + " --out " + out(tag));
  }
  static nlohmann::json summary(const std::string& tag) {
    return nlohmann::json::parse(read_file(out(tag) + "/summary.json"));
  }
  static std::string solutions(const std::string& tag) { return read_file(out(tag) + "/nav_lc2d_kf.csv"); }
  static test::GridDriveLogs logs_;
};
test::GridDriveLogs NavInputsCli::logs_;

TEST_F(NavInputsCli, ValidateWarnsOfEachKindOfRecordLeftOut) {
  // A GPS record, two SBAS records and a Galileo F/NAV record (data sources 258: bits 1 and 8).
  const std::string nav = out("mixed.rnx");
  write_file_atomically(nav, test::nav_header() + test::nav_kepler("G05", 2253) + test::nav_sbas("S22") +
                                 test::nav_kepler("E05", 2253, 258) + test::nav_sbas("S27"));
  const std::string yaml = out("mixed.yaml");
  write_file_atomically(yaml, "name: mixed\nstart_time: 2023-03-14T00:00:00Z\nduration_s: 60\ntraffic:\n  sumocfg: " +
                                  std::string(SUMONAV_SIM_DATA_DIR) +
                                  "/grid/grid.sumocfg\n  equipped: {vehicles: [probe2]}\n"
                                  "gnss:\n  constellation: {rinex_nav: mixed.rnx}\n");
  const test::CommandResult r = test::sumonav("validate " + yaml);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> sbas = lines_with(r.output, "SBAS");
  ASSERT_EQ(sbas.size(), 1u) << r.output;
  EXPECT_NE(sbas[0].find("warning: " + nav + ": 2 SBAS (S) records skipped (not modelled)"), std::string::npos)
      << sbas[0];
  const std::vector<std::string> fnav = lines_with(r.output, "F/NAV");
  ASSERT_EQ(fnav.size(), 1u) << r.output;
  EXPECT_NE(fnav[0].find("warning: " + nav +
                         ": 1 Galileo F/NAV record read but not used (the simulated signal is E1, whose group delay "
                         "is I/NAV's BGD(E5b,E1))"),
            std::string::npos)
      << fnav[0];
}

TEST_F(NavInputsCli, TheMergedFilesSkippedRecordsAreCountedInTheWarnings) {
  if (!fs::exists(kMixed)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << kMixed;
  const std::map<char, int> letters = records_by_letter(kMixed);
  ASSERT_GT(letters.count('S'), 0u);
  ASSERT_GT(letters.count('I'), 0u);
  const std::string yaml = out("brdm.yaml");
  write_file_atomically(yaml, "name: brdm\nstart_time: 2023-03-14T00:00:00Z\nduration_s: 60\ntraffic:\n  sumocfg: " +
                                  std::string(SUMONAV_SIM_DATA_DIR) +
                                  "/grid/grid.sumocfg\n  equipped: {vehicles: [probe2]}\n"
                                  "gnss:\n  constellation: {rinex_nav: " +
                                  kMixed + "}\n");
  const test::CommandResult r = test::sumonav("validate " + yaml);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string file = fs::path(kMixed).lexically_normal().string();  // as the scenario loader names it
  for (const auto& [letter, name] : {std::pair{'S', "SBAS"}, std::pair{'I', "IRNSS/NavIC"}}) {
    const std::vector<std::string> said = lines_with(r.output, std::string(name) + " (" + letter + ")");
    ASSERT_EQ(said.size(), 1u) << r.output;
    EXPECT_NE(said[0].find("warning: " + file + ": " + std::to_string(letters.at(letter)) + " " + name + " (" + letter +
                           ") records skipped (not modelled)"),
              std::string::npos)
        << said[0];
  }
  EXPECT_EQ(lines_with(r.output, "F/NAV").size(), 0u) << r.output;  // its Galileo records are all I/NAV
}

TEST_F(NavInputsCli, ReplayWarnsOfSkippedNavigationRecords) {
  // The drive's own navigation file with an SBAS record appended.
  const std::string nav = out("with_sbas.nav");
  write_file_atomically(nav, read_file(log("gnss.nav")) + test::nav_sbas());
  const test::CommandResult r = replay("--gnss-obs " + log("gnss_obs_probe2.csv") + " --nav " + nav, "sbas");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> said = lines_with(r.output, "SBAS");
  ASSERT_EQ(said.size(), 1u) << r.output;
  EXPECT_EQ(said[0], "warning: " + nav + ": 1 SBAS (S) record skipped (not modelled)");
}

TEST_F(NavInputsCli, SystemsGpsGivesTheGpsOnlyLogsSolutions) {
  const std::string mixed = log("gnss_obs_probe2.csv");
  const std::string gps = out("gnss_obs_gps.csv");
  const std::string nav = " --nav " + log("gnss.nav");
  // Satellite states from the log, then computed from the navigation file.
  for (const std::string& with_nav : {std::string(), nav}) {
    const std::string tag = with_nav.empty() ? "logged" : "nav";
    for (const auto& [args, name] : {std::pair{"--gnss-obs " + mixed, tag + "-all"},
                                     std::pair{"--gnss-obs " + mixed + " --systems gps", tag + "-gps"},
                                     std::pair{"--gnss-obs " + gps, tag + "-gps-only"}}) {
      const test::CommandResult r = replay(args + with_nav, name);
      ASSERT_EQ(r.code, 0) << name << ": " << r.output;
    }
    EXPECT_EQ(summary(tag + "-all").at("gnss_systems"), nlohmann::json({"gps", "galileo"}));
    // One system: no key, as a GPS-only replay had none before --systems existed.
    EXPECT_FALSE(summary(tag + "-gps").contains("gnss_systems"));
    EXPECT_FALSE(summary(tag + "-gps-only").contains("gnss_systems"));
    EXPECT_EQ(summary(tag + "-gps"), summary(tag + "-gps-only")) << tag;
    EXPECT_EQ(solutions(tag + "-gps"), solutions(tag + "-gps-only")) << tag;
    // Galileo changes the solutions: the option is not a no-op.
    EXPECT_NE(solutions(tag + "-all"), solutions(tag + "-gps")) << tag;
  }
}

TEST_F(NavInputsCli, SystemsWithoutRecordsOrObservationsAreRefused) {
  struct Case {
    std::string name;
    std::string args;
    std::string says;
  };
  const std::string mixed = log("gnss_obs_probe2.csv");
  const std::string nav = log("gnss.nav");
  for (const Case& c : {
           Case{"no-records", "--gnss-obs " + mixed + " --nav " + nav + " --systems gps,glonass",
                "--systems: lists glonass, but the navigation file " + nav + " has no glonass records"},
           Case{
               "no-observations", "--gnss-obs " + out("gnss_obs_gps.csv") + " --systems gps,galileo",
               "--systems: lists galileo, but " + out("gnss_obs_gps.csv") + " has no galileo observation that is used"},
           Case{"unknown", "--gnss-obs " + mixed + " --systems gps,compass",
                "--systems: no system 'compass' (systems: gps, galileo, beidou, glonass, qzss)"},
           Case{"repeated", "--gnss-obs " + mixed + " --systems gps,gps", "--systems names 'gps' twice"},
           Case{"fix-log", "--gnss-fix " + log("gnss_fix_probe2.csv") + " --systems gps",
                "--systems selects observations: it needs --gnss-obs"},
       }) {
    const test::CommandResult r = replay(c.args, "bad-" + c.name);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out("bad-" + c.name))) << c.name << ": an output folder was left";
  }
}

}  // namespace
}  // namespace sumonav
