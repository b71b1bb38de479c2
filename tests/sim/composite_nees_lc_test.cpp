// NEES of the LC and TC filters against the `adi-mems` preset's own composite errors: the IMU
// and the odometer are sensors::ImuModel and sensors::OdometerModel (turn-on biases, flicker
// instability, warm-up, g-sensitivity, scale factors, misalignment, quantisation, pulse
// counting), not the filters' error models, and each filter runs the tuning sim/filter_tuning
// derives from those sensors, as every scenario does. The GNSS errors here are white at the
// sigmas the receiver reports (the receiver's time-correlated errors are a separate mismatch,
// measured by the NIS in docs/kalman.md). 50 runs; the NEES averaged over runs and over the
// epochs from 10 s on must stay within a factor 2 of its dimension (docs/kalman.md,
// "Consistency against the sensors"). The states with a truth: LC latitude, longitude,
// azimuth and the whole gyro bias (its two parts added); TC all ten.

#include <gtest/gtest.h>

#include <cmath>

#include "composite_nees.hpp"
#include "lc_test_support.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/sensors/imu_model.hpp"
#include "sumonav/sensors/odometer_model.hpp"
#include "sumonav/sim/filter_tuning.hpp"

namespace sumonav::sim {
namespace {

TEST(CompositeNees, LcWithinAFactorTwoOfItsDimension) {
  using S = nav::Lc2dStates;
  const sensors::ImuConfig imu_cfg = sensors::imu_preset("adi-mems");
  const sensors::OdometerConfig odo_cfg;
  const nav::Lc2dConfig cfg = lc2d_tuning(imu_cfg, odo_cfg);
  static const nav::test::Drive d = nav::test::make_drive(300.0, test::kImuDt);
  constexpr double kFixSigmaM = 1.5;
  constexpr double kFixSigmaVMps = 0.1;
  test::NeesAverage nees;
  for (int run = 0; run < test::kNeesRuns; ++run) {
    sensors::ImuModel imu(imu_cfg, RngStream::derive(2024, static_cast<std::uint64_t>(run), 0, "imu"));
    sensors::OdometerModel odo(odo_cfg, 1.0 / test::kImuDt,
                               RngStream::derive(2024, static_cast<std::uint64_t>(run), 0, "odo"));
    RngStream rng = RngStream::derive(2024, static_cast<std::uint64_t>(run), 0, "gnss");
    const nav::test::TruthPoint& p0 = d.points.front();
    const NavSolution start =
        test::perturbed_start(p0, cfg.initial_position_sigma_m, cfg.initial_azimuth_sigma_rad, rng);
    const test::LocalScale scale = test::local_scale(p0.position);
    nav::Lc2dFilter f{cfg};
    f.initialize(start, p0.input.odo_speed_mps);
    for (std::size_t k = 0; k < d.points.size(); ++k) {
      const nav::test::TruthPoint& p = d.points[k];
      const TruthSample t = test::truth_sample(p);
      if (const std::optional<OdoSample> o = odo.measure(t)) f.on_odometer(*o);
      const ImuSample m = imu.measure(t);
      const double gyro_bias_z = test::effective_bias(imu, t, true, 2);
      f.on_imu(m);
      if (k == 0 || k % 100 != 0) continue;
      GnssFix fix;
      fix.valid = true;
      fix.velocity_valid = true;
      fix.satellites_used = 8;
      fix.position = p.position;
      fix.position.lat_rad += kFixSigmaM * rng.normal() / scale.m_lat;
      fix.position.lon_rad += kFixSigmaM * rng.normal() / scale.n_lon;
      fix.v_enu = p.v_enu + Eigen::Vector3d(kFixSigmaVMps * rng.normal(), kFixSigmaVMps * rng.normal(), 0.0);
      fix.sigma_east_m = fix.sigma_north_m = kFixSigmaM;
      fix.sigma_v_mps = kFixSigmaVMps;
      f.on_gnss_fix(p.t_s, fix);
      if (p.t_s < 10.0 - 1e-9) continue;
      const nav::Riss2dState& nom = f.nominal();
      const nav::Lc2dSensorEstimates& se = f.sensor_estimates();
      Eigen::Vector4d x;
      x << p.position.lat_rad - nom.position.lat_rad, p.position.lon_rad - nom.position.lon_rad,
          nav::test::angle_difference(p.azimuth_rad, nom.azimuth_rad),
          gyro_bias_z - (se.gyro_bias_radps + se.gyro_bias_gm_radps);
      Eigen::Matrix<double, 4, S::size> t_sub = Eigen::Matrix<double, 4, S::size>::Zero();
      t_sub(0, S::lat) = 1.0;
      t_sub(1, S::lon) = 1.0;
      t_sub(2, S::azimuth) = 1.0;
      t_sub(3, S::gyro_bias) = 1.0;
      t_sub(3, S::gyro_bias_gm) = 1.0;
      const Eigen::Matrix4d p_sub = t_sub * f.covariance_now() * t_sub.transpose();
      nees.sum += x.dot(p_sub.ldlt().solve(x));
      ++nees.count;
    }
  }
  test::report_nees("LC", nees, 4);
  EXPECT_GT(nees.value(), 4.0 / 2.0);
  EXPECT_LT(nees.value(), 4.0 * 2.0);
}

}  // namespace
}  // namespace sumonav::sim
