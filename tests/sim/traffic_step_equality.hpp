#pragma once
// Bit-for-bit comparison of traffic steps, for the tests that hold two traffic sources to the
// same states (getters vs subscriptions, embedded vs TraCI, live vs replay).

#include <gtest/gtest.h>

#include "sumonav/sim/traffic_source.hpp"

namespace sumonav::sim::test {

inline void expect_same_step(const TrafficStep& a, const TrafficStep& b) {
  ASSERT_EQ(a.t_s, b.t_s);
  ASSERT_EQ(a.departed, b.departed);
  ASSERT_EQ(a.arrived, b.arrived);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size()) << "t = " << a.t_s;
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleState& x = a.vehicles[i];
    const VehicleState& y = b.vehicles[i];
    ASSERT_EQ(x.vehicle_id, y.vehicle_id);
    ASSERT_EQ(x.t_s, y.t_s);
    ASSERT_EQ(x.x_m, y.x_m);
    ASSERT_EQ(x.y_m, y.y_m);
    ASSERT_EQ(x.z_m, y.z_m);
    ASSERT_EQ(x.speed_mps, y.speed_mps);
    ASSERT_EQ(x.accel_mps2, y.accel_mps2);
    ASSERT_EQ(x.heading_rad, y.heading_rad);
    ASSERT_EQ(x.slope_rad, y.slope_rad);
    ASSERT_EQ(x.edge_id, y.edge_id);
    ASSERT_EQ(x.lane_index, y.lane_index);
    ASSERT_EQ(x.position.lat_rad, y.position.lat_rad);
    ASSERT_EQ(x.position.lon_rad, y.position.lon_rad);
    ASSERT_EQ(x.position.h_m, y.position.h_m);
  }
}

}  // namespace sumonav::sim::test
