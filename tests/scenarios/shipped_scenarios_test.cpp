// Every scenario shipped under scenarios/ loads.

#include <gtest/gtest.h>

#include <filesystem>

#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::scenarios {
namespace {

TEST(ShippedScenarios, AllLoad) {
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(SUMONAV_SCENARIOS_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(e.path().string());
    EXPECT_FALSE(s.name.empty()) << e.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 1);
}

}  // namespace
}  // namespace sumonav::scenarios
