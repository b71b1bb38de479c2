#include "sumonav/sim/truth_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "strapdown_reference.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::sim {
namespace {

const Geodetic kKingston{units::deg_to_rad(44.2312), units::deg_to_rad(-76.4860), 80.0};

// A vehicle driving clockwise (azimuth increasing) on a horizontal circle at constant speed.
VehicleTrack circle_track(double radius_m, double speed_mps, double duration_s, double step_s) {
  const LocalEnuFrame frame(kKingston);
  VehicleTrack t;
  t.vehicle_id = "circle";
  for (double time = 0.0; time <= duration_s + 1e-9; time += step_s) {
    const double a = speed_mps * time / radius_m;  // azimuth of travel
    VehicleState s;
    s.t_s = time;
    s.vehicle_id = "circle";
    // Centre at the origin; start west of it heading north, turning right.
    s.position = frame.to_geodetic(Eigen::Vector3d(-radius_m * std::cos(a), radius_m * std::sin(a), 0.0));
    s.heading_rad = a;
    s.speed_mps = speed_mps;
    t.states.push_back(s);
  }
  return t;
}

Eigen::Matrix3d c_b_n(const TruthSample& s) { return test::c_b_n_of(s); }

TEST(TruthBuilder, CircleHasRadiusVOverOmegaAndCentripetalForce) {
  const double r = 60.0, v = 12.0;
  const TruthTrajectory truth(circle_track(r, v, 120.0, 0.1), TruthConfig{});
  for (double t = 20.0; t <= 100.0; t += 7.3) {
    const TruthSample s = truth.at(t);
    const Eigen::Matrix3d cbn = c_b_n(s);
    const Eigen::Vector3d w_in =
        earth::w_ie_enu(s.position.lat_rad) + earth::w_en_enu(s.v_enu, s.position.lat_rad, s.position.h_m);
    const Eigen::Vector3d w_nb_b = s.w_ib_b - cbn.transpose() * w_in;
    EXPECT_NEAR(s.forward_speed_mps, v, 1e-3 * v) << t;
    EXPECT_NEAR(w_nb_b.z(), -v / r, 0.01 * v / r) << t;  // clockwise: negative about up
    EXPECT_NEAR(std::abs(w_nb_b.x()) + std::abs(w_nb_b.y()), 0.0, 1e-6) << t;
    EXPECT_NEAR(s.forward_speed_mps / std::abs(w_nb_b.z()), r, 0.01 * r) << t;
    EXPECT_NEAR(s.f_b.x(), v * v / r, 0.01 * v * v / r) << t;  // centripetal, to the right
    EXPECT_NEAR(s.f_b.y(), 0.0, 0.02) << t;
    EXPECT_NEAR(s.f_b.z(), -earth::gravity_enu(s.position.lat_rad, s.position.h_m).z(), 0.01) << t;
    EXPECT_NEAR(s.pitch_rad, 0.0, 1e-4);
  }
}

TEST(TruthBuilder, StandstillReadsGravityAndEarthRateOnly) {
  VehicleTrack t;
  t.vehicle_id = "parked";
  for (int k = 0; k < 50; ++k) {
    VehicleState s;
    s.t_s = 0.1 * k;
    s.position = kKingston;
    s.heading_rad = 1.0;
    t.states.push_back(s);
  }
  const TruthTrajectory truth(t, TruthConfig{});
  for (const TruthSample& s : truth.sample_all()) {
    const Eigen::Matrix3d cbn = c_b_n(s);
    const Eigen::Vector3d f_expected = -(cbn.transpose() * earth::gravity_enu(kKingston.lat_rad, kKingston.h_m));
    const Eigen::Vector3d w_expected = cbn.transpose() * earth::w_ie_enu(kKingston.lat_rad);
    ASSERT_LT((s.f_b - f_expected).norm(), 1e-12);
    ASSERT_LT((s.w_ib_b - w_expected).norm(), 1e-18);
    ASSERT_EQ(s.v_enu.norm(), 0.0);
    ASSERT_NEAR(s.azimuth_rad, 1.0, 1e-12);
    ASSERT_NEAR(s.position.lat_rad, kKingston.lat_rad, 1e-15);
  }
}

TEST(TruthBuilder, RejectsUnusableTracks) {
  VehicleTrack t;
  t.vehicle_id = "v";
  EXPECT_THROW(TruthTrajectory(t, TruthConfig{}), DataError);
  t = circle_track(50.0, 10.0, 10.0, 0.1);
  t.states[5].t_s += 0.05;
  EXPECT_THROW(TruthTrajectory(t, TruthConfig{}), DataError);
  t = circle_track(50.0, 10.0, 10.0, 0.1);
  t.states[3].position.lat_rad = std::nan("");
  EXPECT_THROW(TruthTrajectory(t, TruthConfig{}), DataError);
}

// The grid's probe: SUMO-driven, with turns at signalised junctions, queues and stops.
VehicleTrack grid_probe(double duration_s) {
  SumoConfig c;
  c.sumocfg = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
  c.end_s = duration_s;
  c.only_vehicles = {"probe"};
  SumoSimulation sim(c);
  VehicleTrack t;
  t.vehicle_id = "probe";
  TrafficStep step;
  while (sim.step(step)) {
    for (const VehicleState& v : step.vehicles) t.states.push_back(v);
  }
  return t;
}

TEST(TruthBuilder, CityDriveIsSelfConsistentSmoothAndStillWhenWaiting) {
  const VehicleTrack track = grid_probe(700.0);
  ASSERT_GT(track.states.size(), 6000u);
  const TruthTrajectory truth(track, TruthConfig{});
  std::vector<TruthSample> samples = truth.sample_all();
  // 600 s from the start.
  const std::size_t n600 = 60001;
  ASSERT_GT(samples.size(), n600);
  samples.resize(n600);
  const test::StrapdownState end = test::integrate(samples);
  const LocalEnuFrame frame(samples.back().position);
  const double error_m = frame.to_enu(end.position).norm();
  const TruthExtremes e = truth.extremes();
  int waiting = 0;
  for (const TruthSample& s : samples) {
    if (s.forward_speed_mps == 0.0) {
      ++waiting;
      const Eigen::Matrix3d cbn = c_b_n(s);
      ASSERT_LT((s.w_ib_b - cbn.transpose() * earth::w_ie_enu(s.position.lat_rad)).norm(), 1e-18);
      ASSERT_EQ(s.v_enu.norm(), 0.0);
    }
  }
  std::cout << "[ TRUTH    ] grid probe 600 s: strapdown position error " << error_m << " m; max speed "
            << e.max_speed_mps << " m/s, lateral accel " << e.max_lateral_accel_mps2 << " m/s^2, longitudinal accel "
            << e.max_longitudinal_accel_mps2 << " m/s^2, yaw rate " << units::rad_to_deg(e.max_yaw_rate_radps)
            << " deg/s, path deviation " << e.max_path_deviation_m << " m; " << waiting << " samples waiting\n";
  RecordProperty("strapdown_error_m", std::to_string(error_m));
  EXPECT_LT(error_m, 0.5);
  EXPECT_LT(e.max_lateral_accel_mps2, 8.0);
  EXPECT_LT(units::rad_to_deg(e.max_yaw_rate_radps), 60.0);
  // The path rounds the corners of SUMO's junction polylines; it stays within the junction.
  EXPECT_LT(e.max_path_deviation_m, 2.5);
  EXPECT_GT(waiting, 1000);  // the probe waits at red lights
}

}  // namespace
}  // namespace sumonav::sim

namespace sumonav::sim {
namespace {

VehicleTrack straight_north(double speed_mps, double duration_s) {
  const LocalEnuFrame frame(kKingston);
  VehicleTrack t;
  t.vehicle_id = "straight";
  for (int k = 0; k * 0.1 <= duration_s + 1e-9; ++k) {
    VehicleState s;
    s.t_s = 0.1 * k;
    s.position = frame.to_geodetic(Eigen::Vector3d(0.0, speed_mps * s.t_s, 0.0));
    t.states.push_back(s);
  }
  return t;
}

// Every speed-knot spacing the scenario loader accepts keeps the end of the track exact.
TEST(TruthBuilder, StraightLineIsExactToTheEndForEverySpeedKnot) {
  const VehicleTrack track = straight_north(10.0, 10.0);
  const LocalEnuFrame frame(track.states.front().position);
  for (const double knot : {0.5, 0.1, 0.05}) {
    TruthConfig c;
    c.speed_knot_s = knot;
    const TruthTrajectory truth(track, c);
    double worst = 0.0;
    for (const TruthSample& s : truth.sample_all()) {
      worst = std::max(worst, std::abs(frame.to_enu(s.position).y() - 10.0 * s.t_s));
    }
    EXPECT_LT(worst, 1e-3) << "speed knot " << knot;
  }
}

TEST(TruthBuilder, RejectsNonFiniteTimesAndQueriesOutsideTheTrack) {
  VehicleTrack t = straight_north(10.0, 5.0);
  t.states[20].t_s = std::nan("");
  EXPECT_THROW(TruthTrajectory(t, TruthConfig{}), DataError);
  t = straight_north(10.0, 5.0);
  t.states.back().t_s = std::nan("");
  EXPECT_THROW(TruthTrajectory(t, TruthConfig{}), DataError);
  const TruthTrajectory truth(straight_north(10.0, 5.0), TruthConfig{});
  EXPECT_THROW(truth.at(-1.0), DataError);
  EXPECT_THROW(truth.at(5.5), DataError);
  EXPECT_NO_THROW(truth.at(5.0));
}

}  // namespace
}  // namespace sumonav::sim
