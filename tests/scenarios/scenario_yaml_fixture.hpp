#pragma once
// A test that writes scenario YAML into its own temporary folder and loads it: the start of a
// valid scenario on the Kingston map (lines 1-6; a test's YAML follows from line 7), and the
// ConfigError message a text gives.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::scenarios::fixture {

inline std::string kingston_sumocfg() {
  return (std::filesystem::path(SUMONAV_SCENARIOS_DIR).parent_path() / "maps" / "kingston" / "kingston.sumocfg")
      .lexically_normal()
      .string();
}

/// Lines 1-6 of a valid scenario named `name`.
inline std::string scenario_start(const std::string& name, const std::string& duration = "1000") {
  return "name: " + name + "\nstart_time: 2021-06-16T14:00:00Z\nduration_s: " + duration +
         "\ntraffic:\n  sumocfg: " + kingston_sumocfg() + "\n  equipped: {vehicles: [rmc-downtown-loop]}\n";
}

class ScenarioYamlTest : public ::testing::Test {
 protected:
  explicit ScenarioYamlTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           (prefix_ + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// Writes `text` as s.yaml in the test's folder; returns its path.
  std::string write(const std::string& text) const {
    const std::string p = (dir_ / "s.yaml").string();
    write_file_atomically(p, text);
    return p;
  }
  /// The message load_scenario throws for `text`, or "no ConfigError".
  std::string error_of(const std::string& text) const {
    try {
      (void)load_scenario(write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no ConfigError";
  }
  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace sumonav::scenarios::fixture
