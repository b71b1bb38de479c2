// `sumonav map generate` end to end: the built binary, the real netconvert and sumo.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

using test::CommandResult;
using test::shell;
using test::sumonav;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

constexpr const char* kCanyonArgs =
    "--blocks 3x4 --block-size 80 --street-width 20 --height-mean 20 --height-sd 5 --seed 7 "
    "--lanes 2 --vehicles 3 --background 40 --duration 300";

const std::vector<std::string> kOwnFiles = {"canyon.nod.xml", "canyon.edg.xml", "buildings.poly.xml", "routes.rou.xml",
                                            "canyon.sumocfg"};

class MapGenerate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sumonav_map_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Nothing but the listed entries in the test folder: no output, no staging leftovers.
  void expect_only(const std::vector<std::string>& names) const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) found.push_back(e.path().filename().string());
    std::sort(found.begin(), found.end());
    std::vector<std::string> want = names;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(found, want);
  }
  fs::path dir_;
};

TEST_F(MapGenerate, HelpAndUsage) {
  CommandResult r = sumonav("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("map generate"), std::string::npos);
  r = sumonav("map --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("generate"), std::string::npos);
  r = sumonav("map generate --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--street-width"), std::string::npos);
  r = sumonav("map");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing subcommand"), std::string::npos) << r.output;
  r = sumonav("map frob");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown subcommand 'frob'"), std::string::npos) << r.output;
}

TEST_F(MapGenerate, WritesGeoReferencedNetThatSumoRuns) {
  const std::string out = path("canyon");
  const CommandResult r = sumonav("map generate --out " + out + " " + kCanyonArgs);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("20 junctions (16 with traffic lights), 62 edges"), std::string::npos) << r.output;
  for (const std::string& f : kOwnFiles) EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  ASSERT_TRUE(fs::exists(out + "/canyon.net.xml"));
  const std::string net = read_file(out + "/canyon.net.xml");
  const std::size_t loc = net.find("<location ");
  ASSERT_NE(loc, std::string::npos);
  const std::string location = net.substr(loc, net.find('>', loc) - loc);
  EXPECT_NE(location.find("projParameter=\"+proj=utm +zone=18 "), std::string::npos) << location;
  // Traffic lights at the 16 junctions that are not corners; two lanes each way.
  EXPECT_EQ(count(net, "<tlLogic "), 16u);
  EXPECT_NE(net.find("<lane id=\"J0_0-J1_0_1\""), std::string::npos);
  EXPECT_EQ(net.find("<lane id=\"J0_0-J1_0_2\""), std::string::npos);
  expect_only({"canyon"});

  const CommandResult s =
      shell("cd " + out + " && sumo -c canyon.sumocfg --no-step-log --end 60 --duration-log.statistics");
  EXPECT_EQ(s.code, 0) << s.output;
  EXPECT_EQ(s.output.find("Error"), std::string::npos) << s.output;
  EXPECT_EQ(s.output.find("No connection"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("Inserted: "), std::string::npos) << s.output;

  // With SUMO's schemas at hand, every file sumonav wrote must validate against them.
  if (fs::exists("/usr/share/sumo/data/xsd/additional_file.xsd")) {
    const CommandResult v = shell("cd " + out +
                                  " && SUMO_HOME=/usr/share/sumo sumo -c canyon.sumocfg "
                                  "--no-step-log --end 10 -X local --xml-validation.routes local");
    EXPECT_EQ(v.code, 0) << v.output;
    const CommandResult nc = shell("cd " + out +
                                   " && SUMO_HOME=/usr/share/sumo netconvert -X local "
                                   "--node-files canyon.nod.xml --edge-files canyon.edg.xml "
                                   "--proj.utm --output-file " +
                                   path("check.net.xml"));
    EXPECT_EQ(nc.code, 0) << nc.output;
  }
}

TEST_F(MapGenerate, SameSeedGivesIdenticalFiles) {
  ASSERT_EQ(sumonav("map generate --out " + path("a") + " " + kCanyonArgs).code, 0);
  ASSERT_EQ(sumonav("map generate --out " + path("b") + " " + kCanyonArgs).code, 0);
  for (const std::string& f : kOwnFiles) {
    EXPECT_EQ(read_file(path("a/" + f)), read_file(path("b/" + f))) << f;
  }
  // netconvert stamps its header with the date; the rest of the net must not differ.
  const auto undated = [](std::string s) {
    const std::size_t p = s.find("<!-- generated on ");
    if (p != std::string::npos) s.erase(p, s.find('\n', p) - p);
    return s;
  };
  EXPECT_EQ(undated(read_file(path("a/canyon.net.xml"))), undated(read_file(path("b/canyon.net.xml"))));
}

TEST_F(MapGenerate, AspectRatioSetsTheMeanHeightFromTheStreetWidth) {
  const std::string out = path("deep");
  const CommandResult r = sumonav("map generate --out " + out +
                                  " --blocks 2x2 --block-size 60 --street-width 15 --aspect-ratio 2 --seed 3 "
                                  "--vehicles 1 --background 0 --duration 60");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("aspect ratio H/W: requested mean 2.000"), std::string::npos) << r.output;
  // The file comment names the derived parameters: mean 30 m, sd 0.2 x 30 = 6 m.
  const std::string poly = read_file(out + "/buildings.poly.xml");
  EXPECT_NE(poly.find("heights normal(30, 6) m"), std::string::npos) << poly.substr(0, 400);
  const std::string bad_base = " --blocks 2x2 --block-size 60 --street-width 15 --seed 3 --out " + path("x");
  struct Case {
    std::string args;
    std::string expect;
  };
  for (const Case& c : std::vector<Case>{
           {"--aspect-ratio 2 --height-mean 20" + bad_base, "mutually exclusive"},
           {"--aspect-ratio 0.1" + bad_base, "--aspect-ratio: 0.1 x street width 15 m gives a mean height of 1.5 m"},
           {"--aspect-ratio 0" + bad_base, "--aspect-ratio: building height over street width must be in (0, 20]"},
           {"--aspect-ratio deep" + bad_base, "--aspect-ratio: expected a number, got 'deep'"},
           {"--aspect-ratio 1 --height-sd -2" + bad_base, "--height-sd: must be in [0, 1000] m, got -2"},
           {"--height-sd 2" + bad_base, "missing required option --height-mean"},
       }) {
    const CommandResult b = sumonav("map generate " + c.args);
    EXPECT_EQ(b.code, 2) << c.args << "\n" << b.output;
    EXPECT_NE(b.output.find(c.expect), std::string::npos) << c.args << "\n" << b.output;
  }
  expect_only({"deep"});
}

TEST_F(MapGenerate, BadArgumentsExitTwoWithPreciseMessageAndWriteNothing) {
  const std::string base = "--height-mean 20 --height-sd 5 --seed 1 --out " + path("out");
  struct Case {
    std::string args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"--blocks 3by4 --block-size 80 --street-width 20 " + base, "--blocks: expected NxM"},
      {"--blocks 3x --block-size 80 --street-width 20 " + base, "got '3x'"},
      {"--blocks 0x4 --block-size 80 --street-width 20 " + base, "positive integers"},
      {"--blocks 3x4 --block-size -5 --street-width 20 " + base,
       "--block-size: must be a positive length in metres, got -5"},
      {"--blocks 3x4 --block-size abc --street-width 20 " + base, "--block-size: expected a number, got 'abc'"},
      {"--blocks 3x4 --block-size 80 --street-width 0 " + base, "--street-width: must be a positive length"},
      {"--blocks 3x4 --block-size 80 --street-width 15 --lanes 2 " + base,
       "--street-width: 15 m is too narrow for 2 lane(s) per direction"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --lanes 0 " + base, "--lanes"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --height-mean 20 --height-sd -1 --seed 1 --out " + path("out"),
       "--height-sd: must be in [0, 1000] m, got -1"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --origin 44.2 " + base, "--origin: expected LAT,LON"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --origin 85,10 " + base, "latitude must be within"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --speed-kmh 0 " + base, "--speed-kmh"},
      {"--blocks 3x4 --block-size 80 --street-width 20 --height-mean 20 --height-sd 5 --out " + path("out"),
       "missing required option --seed"},
      {"--blocks 3x4 --block-size 80 --street-width 20 " + base + " --bogus 1", "bogus"},
  };
  for (const Case& c : cases) {
    const CommandResult r = sumonav("map generate " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  expect_only({});
}

TEST_F(MapGenerate, RefusesNonEmptyOutFolder) {
  fs::create_directories(path("full"));
  std::ofstream(path("full/keep.txt")) << "x";
  const CommandResult r = sumonav("map generate --out " + path("full") + " " + kCanyonArgs);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out: output folder '" + path("full") + "' already exists and is not empty"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(read_file(path("full/keep.txt")), "x");
  expect_only({"full"});
  // An existing empty folder is filled.
  fs::create_directories(path("empty"));
  EXPECT_EQ(sumonav("map generate --out " + path("empty") + " " + kCanyonArgs).code, 0);
  EXPECT_TRUE(fs::exists(path("empty/canyon.net.xml")));
}

TEST_F(MapGenerate, FailingNetconvertIsExitOneWithItsMessageAndNoOutput) {
  fs::create_directories(path("bin"));
  {
    std::ofstream script(path("bin/netconvert"));
    script << "#!/bin/sh\necho 'Error: projection failed for test' >&2\necho 'Quitting (on error).' >&2\nexit 1\n";
  }
  fs::permissions(path("bin/netconvert"), fs::perms::owner_all);
  CommandResult r =
      sumonav("map generate --out " + path("out") + " " + kCanyonArgs, "PATH=" + path("bin") + ":/usr/bin:/bin");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("netconvert failed (exit code 1): Error: projection failed for test"), std::string::npos)
      << r.output;
  expect_only({"bin"});
  // No netconvert at all.
  r = sumonav("map generate --out " + path("out") + " " + kCanyonArgs, "PATH=" + path("nowhere"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot run 'netconvert': No such file or directory"), std::string::npos) << r.output;
  expect_only({"bin"});
}

}  // namespace
}  // namespace sumonav
