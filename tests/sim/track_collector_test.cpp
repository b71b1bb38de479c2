#include "sumonav/sim/track_collector.hpp"

#include <gtest/gtest.h>

namespace sumonav::sim {
namespace {

VehicleState state(const std::string& id, double t) {
  VehicleState s;
  s.vehicle_id = id;
  s.t_s = t;
  return s;
}

// "Random" equipping is decided in departure order, whatever order the states come in, so a
// replay picks the same vehicles as the live run did.
TEST(TrackCollector, RandomEquippingFollowsDepartureOrder) {
  std::uint64_t seed = 0;
  while (!(equipped_by_draw(seed, "veh0") && equipped_by_draw(seed, "veh1"))) ++seed;
  std::vector<std::string> got;
  TrackCollector c({}, 1, seed, [&](VehicleTrack&& t) { got.push_back(t.vehicle_id); });
  for (int k = 1; k <= 3; ++k) {
    TrafficStep s;
    s.t_s = 0.1 * k;
    if (k == 1) s.departed = {"veh1", "veh0"};
    s.vehicles = {state("veh0", s.t_s), state("veh1", s.t_s)};  // not departure order
    c.add(s);
  }
  c.finish();
  EXPECT_EQ(got, std::vector<std::string>{"veh1"});
}

TEST(TrackCollector, GapStartsANewSegmentAndArrivalEndsTheTrack) {
  std::vector<VehicleTrack> got;
  TrackCollector c({"a"}, 0, 1, [&](VehicleTrack&& t) { got.push_back(std::move(t)); });
  const auto step = [&](double t, bool present, bool arrives) {
    TrafficStep s;
    s.t_s = t;
    if (present) s.vehicles = {state("a", t)};
    if (arrives) s.arrived = {"a"};
    c.add(s);
  };
  step(0.1, true, false);
  step(0.2, true, false);
  step(0.3, false, false);  // teleporting
  step(0.4, true, false);
  step(0.5, true, true);
  c.finish();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].vehicle_id, "a");
  EXPECT_EQ(got[0].states.size(), 2u);
  EXPECT_EQ(got[1].vehicle_id, "a#2");
  EXPECT_EQ(got[1].states.size(), 2u);
  EXPECT_TRUE(c.missing_named().empty());
}

}  // namespace
}  // namespace sumonav::sim
