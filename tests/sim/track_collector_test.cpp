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

// A shard keeps the states of its own tracks only; the others are handed over at the same
// moments, in the same order and with the same start indices, without states (one state is
// still too short to hand over, kept or not).
TEST(TrackCollector, KeepOnlyDropsTheStatesOfOtherTracksAndKeepsTheirOrder) {
  const auto collect = [](bool keep_odd_out) {
    std::vector<VehicleTrack> got;
    TrackCollector c({}, 0, 1, [&](VehicleTrack&& t) { got.push_back(std::move(t)); });
    if (keep_odd_out) c.keep_only([](std::int64_t k) { return k % 2 == 0; });
    // b starts first, a second; c shows once only; a leaves for a step (a#2 is track 3).
    const std::vector<std::vector<std::string>> present = {{"b"}, {"b", "a", "c"}, {"b", "a"},
                                                           {"b"}, {"b", "a"},      {"a"}};
    for (std::size_t k = 0; k < present.size(); ++k) {
      TrafficStep s;
      s.t_s = 0.1 * static_cast<double>(k + 1);
      for (const std::string& id : present[k]) s.vehicles.push_back(state(id, s.t_s));
      if (k == 4) s.arrived = {"b"};
      c.add(s);
    }
    c.finish();
    return got;
  };
  const std::vector<VehicleTrack> all = collect(false);
  const std::vector<VehicleTrack> even = collect(true);
  ASSERT_EQ(all.size(), 3u);
  ASSERT_EQ(even.size(), all.size());
  const std::vector<std::string> ids = {"a", "b", "a#2"};  // hand-over order
  const std::vector<std::int64_t> starts = {1, 0, 3};      // c (track 2) had one state
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].vehicle_id, ids[k]);
    EXPECT_EQ(even[k].vehicle_id, ids[k]);
    EXPECT_EQ(all[k].start_index, starts[k]);
    EXPECT_EQ(even[k].start_index, starts[k]);
    EXPECT_GE(all[k].states.size(), 2u);
    EXPECT_EQ(even[k].states.size(), starts[k] % 2 == 0 ? all[k].states.size() : 0u) << ids[k];
  }
}

// Streamed, the kept tracks' states go to the stream as they arrive, every track is handed over
// at the same moment with no states, and a kept track of one state is reported dropped.
TEST(TrackCollector, StreamedStatesArriveAsTheyComeAndTracksAreHandedOverEmpty) {
  std::vector<std::string> events;
  TrackCollector c({}, 0, 1, [&](VehicleTrack&& t) {
    EXPECT_TRUE(t.states.empty()) << t.vehicle_id;
    events.push_back("end " + t.vehicle_id + " " + std::to_string(t.start_index));
  });
  c.keep_only([](std::int64_t k) { return k != 1; });
  c.stream_states({[&](std::int64_t k, const std::string& id, const VehicleState& s) {
                     events.push_back("state " + id + " " + std::to_string(k) + " " + std::to_string(s.t_s));
                   },
                   [&](std::int64_t k) { events.push_back("dropped " + std::to_string(k)); }});
  // a (track 0) drives three steps, b (track 1, not kept) two, c (track 2) one.
  const std::vector<std::vector<std::string>> present = {{"a", "b"}, {"a", "b", "c"}, {"a"}, {}};
  for (std::size_t k = 0; k < present.size(); ++k) {
    TrafficStep s;
    s.t_s = 0.5 * static_cast<double>(k + 1);
    for (const std::string& id : present[k]) s.vehicles.push_back(state(id, s.t_s));
    c.add(s);
  }
  c.finish();
  // The tracks absent from a step end after its states.
  const std::vector<std::string> expected = {"state a 0 0.500000",
                                             "state a 0 1.000000",
                                             "state c 2 1.000000",
                                             "state a 0 1.500000",
                                             "end b 1",
                                             "dropped 2",
                                             "end a 0"};
  EXPECT_EQ(events, expected);
}

}  // namespace
}  // namespace sumonav::sim
