// The scenario's YAML read strictly (scenarios/src/yaml_document.hpp, yaml_reader.cpp): what
// yaml-cpp's YAML 1.1 would accept silently is refused with file:line:column and the reason.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenario_yaml_fixture.hpp"

namespace sumonav::scenarios {
namespace {

namespace fs = std::filesystem;

std::string base() { return fixture::scenario_start("strict"); }

class StrictYaml : public fixture::ScenarioYamlTest {
 protected:
  StrictYaml() : ScenarioYamlTest("sumonav_strict_") {}
};

TEST_F(StrictYaml, ADuplicateKeyNamesBothPlaces) {
  // An override appended at the end used to be dropped silently (yaml-cpp keeps the first).
  const std::string top = error_of(base() + "seed: 1\nseed: 2\n");
  EXPECT_NE(top.find("s.yaml:8:1"), std::string::npos) << top;
  EXPECT_NE(top.find("duplicate key 'seed' (first at line 7, column 1)"), std::string::npos) << top;
  const std::string nested = error_of(base() + "nav:\n  pci: {memory: 3, memory: 4}\n");
  EXPECT_NE(nested.find("s.yaml:8:20"), std::string::npos) << nested;
  EXPECT_NE(nested.find("duplicate key 'memory'"), std::string::npos) << nested;
  // The same key in two mappings is no duplicate.
  EXPECT_NO_THROW(load_scenario(write(base() + "nav:\n  pci: {memory: 3}\n  tc3d_pci: {memory: 0}\n")));
}

TEST_F(StrictYaml, IntegersAreDecimal) {
  const std::string octal = error_of(base() + "seed: 010\n");
  EXPECT_NE(octal.find("s.yaml:7:7"), std::string::npos) << octal;
  EXPECT_NE(octal.find("without leading zeros, got '010'"), std::string::npos) << octal;
  EXPECT_NE(error_of(base() + "seed: 08\n").find("without leading zeros"), std::string::npos);
  EXPECT_NE(error_of(base() + "seed: 0x2A\n").find("must be a decimal integer, got '0x2A'"), std::string::npos);
  // An integer too large for its range says so (not "must be an integer").
  const std::string big = error_of(base() + "seed: 99999999999999999999\n");
  EXPECT_NE(big.find("'seed' must be in 0..9223372036854775807, got 99999999999999999999"), std::string::npos) << big;
  EXPECT_EQ(load_scenario(write(base() + "seed: 0\n")).seed, 0u);
  EXPECT_EQ(load_scenario(write(base() + "seed: 42\n")).seed, 42u);
}

TEST_F(StrictYaml, AnAliasBombIsRefusedBeforeItExpands) {
  std::string bomb = base() + "x0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i <= 9; ++i) {
    bomb += "x" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) bomb += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  const std::string e = error_of(bomb);
  EXPECT_NE(e.find("expands to more than 1000000 nodes"), std::string::npos) << e;
  // Twenty levels: 9^20 nodes, beyond any integer; the count saturates.
  for (int i = 10; i <= 20; ++i) {
    bomb += "x" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) bomb += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  EXPECT_NE(error_of(bomb).find("expands to more than 1000000 nodes"), std::string::npos);
  // Flow lists of mappings are fine; a truncated one is a syntax error, reported as such.
  EXPECT_NO_THROW(load_scenario(write(base() + "outages: [{start_s: 10, duration_s: 20, visible: 0}]\n")));
  EXPECT_NE(error_of(base() + "outages: [{start_s: 10\n").find("not valid YAML"), std::string::npos);
  // A modest anchor is fine (and then an unknown key like any other).
  const std::string small = error_of(base() + "x: &a [1, 2]\ny: *a\n");
  EXPECT_NE(small.find("unknown key 'x'"), std::string::npos) << small;
}

TEST_F(StrictYaml, NulBytesSecondDocumentsFoldersAndSizeAreRefused) {
  const std::string nul = error_of(base() + std::string("seed: 4\0 2\n", 11));
  EXPECT_NE(nul.find("s.yaml:7:8"), std::string::npos) << nul;
  EXPECT_NE(nul.find("a NUL byte"), std::string::npos) << nul;
  const std::string two = error_of(base() + "---\nname: other\n");
  EXPECT_NE(two.find("one YAML document"), std::string::npos) << two;
  const std::string folder = [&] {
    try {
      (void)load_scenario(dir_.string());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no ConfigError");
  }();
  EXPECT_NE(folder.find("is a folder, not a scenario file"), std::string::npos) << folder;
  const std::string huge = error_of(base() + "# " + std::string(5u << 20, 'x') + "\n");
  EXPECT_NE(huge.find("a scenario is at most 4194304 bytes"), std::string::npos) << huge;
}

}  // namespace
}  // namespace sumonav::scenarios
