#pragma once
// What the composite-NEES tests share (composite_nees_lc_test.cpp, composite_nees_tc_test.cpp):
// the truth sample the sensor models take, and the NEES average and its report.

#include <cmath>
#include <cstdio>

#include "riss_test_support.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/imu_model.hpp"

namespace sumonav::sim::test {

inline constexpr int kNeesRuns = 50;
inline constexpr double kImuDt = 0.01;  // 100 Hz, the preset's rate

inline TruthSample truth_sample(const nav::test::TruthPoint& p) {
  TruthSample t;
  t.t_s = p.t_s;
  t.position = p.position;
  t.v_enu = p.v_enu;
  t.w_ib_b = p.w_ib_b;
  t.f_b = p.f_b;
  t.forward_speed_mps = p.input.odo_speed_mps;
  return t;
}

/// The error an IMU axis made at `truth` without its white noise and quantisation: the bias
/// (additive terms), plus misalignment, scale factor, asymmetry and nonlinearity acting on the
/// true input - what a filter's bias state has to follow. `gyro` picks the triad.
inline double effective_bias(const sensors::ImuModel& imu, const TruthSample& truth, bool gyro, int axis) {
  const sensors::TriadRealisation& r = gyro ? imu.realisation().gyro : imu.realisation().accel;
  const sensors::ImuTrueError& e = imu.last_error();
  const Eigen::Vector3d x = gyro ? truth.w_ib_b : truth.f_b;
  const Eigen::Vector3d xm = r.misalignment * x;
  const double sf = gyro ? e.gyro_scale_factor[axis] : e.accel_scale_factor[axis];
  const double v = xm[axis];
  const double bias = gyro ? e.gyro_bias[axis] : e.accel_bias[axis];
  return (v - x[axis]) + sf * v + r.asymmetry[axis] * std::abs(v) + r.quadratic[axis] * v * v + bias;
}

/// Metres per radian of latitude and of longitude at `p`.
struct LocalScale {
  double m_lat = 0.0;
  double n_lon = 0.0;
};
inline LocalScale local_scale(const Geodetic& p) {
  return {earth::r_meridian(p.lat_rad) + p.h_m, (earth::r_normal(p.lat_rad) + p.h_m) * std::cos(p.lat_rad)};
}

/// The filter's start: the truth at `p0` with horizontal position and azimuth errors drawn at
/// the filter's initial sigmas (north, east, then azimuth from `rng`).
inline NavSolution perturbed_start(const nav::test::TruthPoint& p0, double position_sigma_m, double azimuth_sigma_rad,
                                   RngStream& rng) {
  const LocalScale k = local_scale(p0.position);
  NavSolution start;
  start.t_s = p0.t_s;
  start.position = p0.position;
  start.position.lat_rad += position_sigma_m * rng.normal() / k.m_lat;
  start.position.lon_rad += position_sigma_m * rng.normal() / k.n_lon;
  start.azimuth_rad = p0.azimuth_rad + azimuth_sigma_rad * rng.normal();
  return start;
}

struct NeesAverage {
  double sum = 0.0;
  int count = 0;
  double value() const { return sum / count; }
};

inline void report_nees(const char* name, const NeesAverage& a, int dof) {
  std::printf(
      "%s NEES vs the adi-mems composite errors, %d runs, epochs 10 s on: time-averaged %.2f (%d dof, ratio %.2f)\n",
      name, kNeesRuns, a.value(), dof, a.value() / dof);
}

}  // namespace sumonav::sim::test
