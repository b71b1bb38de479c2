// The Kingston map's test routes, driven by SUMO with the full background traffic: truth
// self-consistency and smoothness on real city, arterial and highway driving.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "kingston_tracks.hpp"
#include "strapdown_reference.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {
namespace {

TEST(KingstonDrives, TruthIsSelfConsistentAndSmoothOnEveryTestRoute) {
  const std::vector<std::string>& routes = test::kingston_test_routes();
  std::map<std::string, VehicleTrack> tracks = test::kingston_test_tracks();
  ASSERT_EQ(tracks.size(), routes.size());
  for (const std::string& id : routes) {
    ASSERT_TRUE(tracks.count(id)) << id;
    const VehicleTrack& track = tracks[id];
    const double duration = track.states.back().t_s - track.states.front().t_s;
    const TruthTrajectory truth(track, TruthConfig{});
    std::vector<TruthSample> samples = truth.sample_all();
    samples.resize(std::min<std::size_t>(samples.size(), 60001));  // the first 600 s
    const test::StrapdownState end = test::integrate(samples);
    const double error_m = LocalEnuFrame(samples.back().position).to_enu(end.position).norm();
    const TruthExtremes e = truth.extremes();
    std::cout << "[ KINGSTON ] " << id << ": " << duration << " s; strapdown error after 600 s " << error_m
              << " m; max speed " << e.max_speed_mps << " m/s, lateral " << e.max_lateral_accel_mps2
              << " m/s^2, longitudinal " << e.max_longitudinal_accel_mps2 << " m/s^2, yaw rate "
              << units::rad_to_deg(e.max_yaw_rate_radps) << " deg/s, path deviation " << e.max_path_deviation_m
              << " m\n";
    RecordProperty(id + "_strapdown_error_m", std::to_string(error_m));
    EXPECT_GT(duration, 2000.0) << id;
    EXPECT_LT(duration, 3000.0) << id;
    EXPECT_LT(error_m, 0.5) << id;
    EXPECT_LT(e.max_lateral_accel_mps2, 8.0) << id;
    EXPECT_LT(units::rad_to_deg(e.max_yaw_rate_radps), 60.0) << id;
    EXPECT_LT(e.max_path_deviation_m, 2.5) << id;
  }
}

}  // namespace
}  // namespace sumonav::sim
