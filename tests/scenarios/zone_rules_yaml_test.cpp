// The `rule` of outage zones in scenario files: every key read and converted (degrees to
// radians, defaults), and each bad case rejected with file:line:column and the offending key
// or value.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario_yaml_fixture.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sensors/outage_schedule.hpp"

namespace sumonav::scenarios {
namespace {

// Lines 1-7; a test's zones follow from line 8.
std::string base() { return fixture::scenario_start("zones", "600") + "outages:\n"; }

// Scenario texts are the zones under base()'s `outages:`.
class ZoneRulesYaml : public fixture::ScenarioYamlTest {
 protected:
  ZoneRulesYaml() : ScenarioYamlTest("sumonav_zone_rules_") {}
  std::string write(const std::string& zones) const { return ScenarioYamlTest::write(base() + zones); }
  std::string error_of(const std::string& zones) const { return ScenarioYamlTest::error_of(base() + zones); }
};

TEST_F(ZoneRulesYaml, ReadsEveryRuleAndKey) {
  const Scenario s = load_scenario(write(
      "  - {zone: plaza, polygon: [[0, 0], [10, 0], [10, 10]], visible: 2}\n"
      "  - {zone: t1, edges: [-al1], rule: tunnel}\n"
      "  - {zone: deck, polygon: [[0, 0], [10, 0], [10, 10]], rule: underpass}\n"
      "  - {zone: deck2, polygon: [[0, 0], [10, 0], [10, 10]], rule: underpass, elevation_above_deg: 30, visible: 3}\n"
      "  - {zone: deep, polygon: [[0, 0], [10, 0], [10, 10]], rule: deep_canyon}\n"
      "  - {zone: deep2, edges: [-ba1], rule: deep_canyon, multipath_factor: 5, nlos_delay_factor: 2.5}\n"
      "  - {zone: jam, rule: jammer, position: [120, -40.5], power_db: 35}\n"
      "  - {zone: jam2, polygon: [[0, 0], [40, 0], [40, 20], [0, 20]], rule: jammer, power_db: 10,\n"
      "     reference_m: 20, radius_m: 75}\n"
      "  - {zone: old, edges: [-ba2], rule: visible}\n"));
  const std::vector<sensors::OutageZone>& z = s.outage_zones;
  ASSERT_EQ(z.size(), 9u);
  const sensors::OutageZone defaults;
  EXPECT_EQ(z[0].rule, sensors::ZoneRule::visible);
  EXPECT_EQ(z[0].visible, 2);
  EXPECT_EQ(z[1].rule, sensors::ZoneRule::tunnel);
  EXPECT_EQ(z[1].edges, (std::vector<std::string>{"-al1"}));
  EXPECT_EQ(z[1].visible, sensors::kNoVisibleLimit);
  EXPECT_EQ(z[2].rule, sensors::ZoneRule::underpass);
  EXPECT_EQ(z[2].elevation_above_rad, units::deg_to_rad(15.0));
  EXPECT_EQ(z[2].visible, sensors::kNoVisibleLimit);
  EXPECT_EQ(z[3].elevation_above_rad, units::deg_to_rad(30.0));
  EXPECT_EQ(z[3].visible, 3);
  EXPECT_EQ(z[4].rule, sensors::ZoneRule::deep_canyon);
  EXPECT_EQ(z[4].multipath_factor, 3.0);
  EXPECT_EQ(z[4].nlos_delay_factor, 1.5);
  EXPECT_EQ(z[5].multipath_factor, 5.0);
  EXPECT_EQ(z[5].nlos_delay_factor, 2.5);
  EXPECT_EQ(z[6].rule, sensors::ZoneRule::jammer);
  ASSERT_TRUE(z[6].position_m);
  EXPECT_EQ(z[6].position_m->x(), 120.0);
  EXPECT_EQ(z[6].position_m->y(), -40.5);
  EXPECT_EQ(z[6].power_db, 35.0);
  EXPECT_EQ(z[6].reference_m, defaults.reference_m);
  EXPECT_FALSE(z[6].radius_m);  // the schedule fills in the default
  EXPECT_TRUE(z[6].polygon_m.empty());
  EXPECT_TRUE(z[6].edges.empty());
  EXPECT_FALSE(z[7].position_m);  // the schedule fills in the centroid
  EXPECT_EQ(z[7].reference_m, 20.0);
  ASSERT_TRUE(z[7].radius_m);
  EXPECT_EQ(*z[7].radius_m, 75.0);
  EXPECT_EQ(z[8].rule, sensors::ZoneRule::visible);
  EXPECT_EQ(z[8].visible, 0);  // the old default: a visible zone without a count keeps none

  // The schedule the apps build from them resolves the jammers.
  const sensors::OutageSchedule sched({}, z, s.seed, s.source);
  EXPECT_DOUBLE_EQ(*sched.zones()[6].radius_m, 100.0 * std::pow(10.0, 35.0 / 20.0));
  EXPECT_NEAR(sched.zones()[7].position_m->x(), 20.0, 1e-9);
  EXPECT_NEAR(sched.zones()[7].position_m->y(), 10.0, 1e-9);
  EXPECT_TRUE(sched.effects(0.0, "-al1", {1e6, 1e6}).tunnel);
  EXPECT_NEAR(sched.effects(0.0, "", {130.0, -40.5}).cn0_drop_db, 35.0 + 20.0, 1e-9);
}

struct BadZone {
  const char* name;
  const char* yaml;   // from line 8
  const char* where;  // ":line:column"
  const char* message;
};

class BadZones : public ZoneRulesYaml, public ::testing::WithParamInterface<BadZone> {};

TEST_P(BadZones, AreRejectedWithTheirPlace) {
  const BadZone& b = GetParam();
  const std::string e = error_of(b.yaml);
  EXPECT_NE(e.find(std::string("s.yaml") + b.where + ": "), std::string::npos) << e;
  EXPECT_NE(e.find(b.message), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    ZoneRules, BadZones,
    ::testing::Values(
        BadZone{"UnknownRule", "  - {zone: z, edges: [-al1], rule: tunel}\n", ":8:36",
                "unknown key 'tunel' in the zone rules (zone 'z'); did you mean 'tunnel'?"},
        BadZone{"RuleNotText", "  - {zone: z, edges: [-al1], rule: [tunnel]}\n", ":8:36", "'rule'"},
        BadZone{"UnknownKey", "  - {zone: z, edges: [-al1], rule: tunnel, multipath_facter: 2}\n", ":8:44",
                "unknown key 'multipath_facter' in an outage zone; did you mean 'multipath_factor'?"},
        BadZone{"KeyOfAnotherRule", "  - {zone: z, edges: [-al1], rule: tunnel, multipath_factor: 2}\n", ":8:44",
                "'multipath_factor' belongs to rule: deep_canyon, but zone 'z' has rule: tunnel"},
        BadZone{"KeyWithoutRule", "  - {zone: z, edges: [-al1], power_db: 20}\n", ":8:30",
                "'power_db' belongs to rule: jammer, but zone 'z' has rule: visible"},
        BadZone{"ElevationOfACanyon", "  - {zone: z, edges: [-al1], rule: deep_canyon, elevation_above_deg: 20}\n",
                ":8:49", "'elevation_above_deg' belongs to rule: underpass"},
        BadZone{"RadiusOfADeck", "  - {zone: z, edges: [-al1], rule: underpass, radius_m: 20}\n", ":8:47",
                "'radius_m' belongs to rule: jammer"},
        BadZone{"ElevationTooHigh", "  - {zone: z, edges: [-al1], rule: underpass, elevation_above_deg: 95}\n", ":8:68",
                "'elevation_above_deg' must be in [0, 90], got 95"},
        BadZone{"ElevationNotANumber", "  - {zone: z, edges: [-al1], rule: underpass, elevation_above_deg: high}\n",
                ":8:68", "'elevation_above_deg' must be a number, got 'high'"},
        BadZone{"MultipathFactorOne", "  - {zone: z, edges: [-al1], rule: deep_canyon, multipath_factor: 1}\n", ":8:67",
                "'multipath_factor' must be > 1"},
        BadZone{"MultipathFactorBelowOne", "  - {zone: z, edges: [-al1], rule: deep_canyon, multipath_factor: 0.5}\n",
                ":8:67", "'multipath_factor' must be in [1, 100], got 0.5"},
        BadZone{"NlosFactorBelowOne", "  - {zone: z, edges: [-al1], rule: deep_canyon, nlos_delay_factor: 0.9}\n",
                ":8:68", "'nlos_delay_factor' must be in [1, 100], got 0.9"},
        BadZone{"JammerWithoutPower", "  - {zone: z, rule: jammer, position: [0, 0]}\n", ":8:5",
                "jammer zone 'z' needs 'power_db'"},
        BadZone{"JammerWithoutPlace", "  - {zone: z, rule: jammer, power_db: 20}\n", ":8:5",
                "jammer zone 'z' needs 'position: [x, y]'"},
        BadZone{"JammerOnEdgesWithoutPlace", "  - {zone: z, edges: [-al1], rule: jammer, power_db: 20}\n", ":8:5",
                "jammer zone 'z' needs 'position: [x, y]'"},
        BadZone{"JammerPowerTooHigh", "  - {zone: z, rule: jammer, position: [0, 0], power_db: 151}\n", ":8:57",
                "'power_db' must be in [0, 150], got 151"},
        BadZone{"JammerPositionShort", "  - {zone: z, rule: jammer, position: [0], power_db: 20}\n", ":8:39",
                "'position' must be [x, y] (network metres)"},
        BadZone{"JammerPositionText", "  - {zone: z, rule: jammer, position: [a, 0], power_db: 20}\n", ":8:40",
                "'x' must be a number, got 'a'"},
        BadZone{"JammerReferenceZero", "  - {zone: z, rule: jammer, position: [0, 0], power_db: 20, reference_m: 0}\n",
                ":8:74", "'reference_m' must be in [1, 1e+06], got 0"},
        BadZone{"JammerRadiusZero", "  - {zone: z, rule: jammer, position: [0, 0], power_db: 20, radius_m: 0}\n",
                ":8:71", "'radius_m' must be > 0, got 0"},
        BadZone{"TunnelWithoutBounds", "  - {zone: z, rule: tunnel}\n", ":8:5",
                "outage zone 'z' needs 'edges' or 'polygon'"},
        BadZone{"VisibleTooMany", "  - {zone: z, edges: [-al1], rule: tunnel, visible: 99}\n", ":8:53",
                "'visible' = 99 is more than the constellation's"}),
    [](const ::testing::TestParamInfo<BadZone>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace sumonav::scenarios
