#pragma once
// What the study suites share: a scratch folder per test, and scenarios of the test grid's
// probe vehicle (a 200 s drive, by default with one GNSS outage of 30 s at 100 s).

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::study::test {

inline const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";

/// A scenario named `name` of the grid's probe, with the outage when `outage`, then `rest`
/// (YAML sections such as nav: or sensors:).
inline std::string grid_scenario(const std::string& name, const std::string& rest, bool outage = true) {
  return "name: " + name +
         "\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\ntraffic:\n  sumocfg: " + kGrid +
         "\n  equipped: {vehicles: [probe]}\n" +
         (outage ? "outages:\n  - {start_s: 100, duration_s: 30, visible: 0}\n" : "") + rest;
}

/// Hooks that raise `stop` once a unit is stored while the study of `s` is in its second
/// traffic seed (its progress is past the first's recording and replay).
inline StudyHooks stop_in_second_traffic(const scenarios::Scenario& s, std::atomic<bool>& stop) {
  StudyHooks hooks;
  hooks.progress = [&stop, duration_s = s.duration_s](double position_s, std::size_t stored) {
    if (position_s > 2.0 * duration_s + 10.0 && stored >= 1) stop.store(true);
  };
  return hooks;
}

/// A fixture whose dir_ is an empty folder of its own, removed after the test.
class ScratchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("sumonav-" + std::string(t->test_suite_name()) + "-" + std::to_string(::getpid()) + "-" + t->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// Writes `text` to `file` in the scratch folder; returns its path.
  std::string write(const std::string& file, const std::string& text) const {
    const std::string path = (dir_ / file).string();
    write_file_atomically(path, text);
    return path;
  }

  std::filesystem::path dir_;
};

}  // namespace sumonav::study::test
