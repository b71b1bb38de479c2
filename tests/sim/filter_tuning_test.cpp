// The filters' process models derived from the sensor models (sim/filter_tuning.hpp): every
// derived number against arithmetic done by hand for the adi-mems preset and the default
// odometer, the library defaults against that tuning, the inter-system bias from the receiver,
// floors for error-free sensors, and the scenario keys' units.

#include "sumonav/sim/filter_tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::sim {
namespace {

constexpr double kDeg = units::kDegToRad;

TEST(FilterTuning, AdiMemsGyroAndOdometerByHand) {
  const sensors::ImuConfig imu = sensors::imu_preset("adi-mems");
  const nav::Lc2dConfig c = lc2d_tuning(imu, sensors::OdometerConfig{});
  EXPECT_EQ(c.gyro_bias_model, nav::GyroBiasModel::constant_plus_gm);
  // Random constant: 0.5 deg/s turn-on and 0.05 deg/s/g at 1 g.
  EXPECT_NEAR(c.gyro_bias_initial_sigma_radps, std::hypot(0.5, 0.05) * kDeg, 1e-12);
  // In-run: 0.007 deg/s floor / 0.664, 0.01 deg/s/K over the 15 K warm-up, 0.05 deg/s/g x 2 m/s^2.
  const double bi = 0.007 / 0.664, warm = 0.01 * 15.0, man = 0.05 / 9.80665 * 2.0;
  const double var = bi * bi + warm * warm + man * man;
  EXPECT_NEAR(c.gyro_bias_gm_sigma_radps, std::sqrt(var) * kDeg, 1e-12);
  const double tau = (bi * bi * std::sqrt(20.0 * 2000.0) + warm * warm * 900.0 + man * man * 10.0) / var;
  EXPECT_NEAR(c.gyro_bias_gm_tau_s, tau, 1e-9);
  EXPECT_NEAR(c.gyro_bias_gm_tau_s, 893.0, 1.0);
  // White: 2 deg/sqrt(h) and the 0.025 deg/s LSB at 100 Hz.
  const double arw = 2.0 * kDeg / 60.0, lsb = 0.025 * kDeg;
  EXPECT_NEAR(c.gyro_arw_radpsqrts, std::sqrt(arw * arw + lsb * lsb / 1200.0), 1e-15);
  // Odometer: 2 pi 0.31 m / 48 ticks per 0.1 s, quantised, and 0.01 m/s noise.
  const double step = 2.0 * 3.14159265358979323846 * 0.31 / 48.0 / 0.1;
  EXPECT_NEAR(c.odo_speed_noise_mps, std::sqrt(step * step / 12.0 + 1e-4), 1e-12);
  EXPECT_DOUBLE_EQ(c.odo_period_s, 0.1);
}

TEST(FilterTuning, LibraryDefaultsAreTheAdiMemsTuning) {
  const nav::Lc2dConfig tuned = lc2d_tuning(sensors::imu_preset("adi-mems"), sensors::OdometerConfig{});
  const nav::Lc2dConfig lib;
  EXPECT_EQ(lib.gyro_bias_model, tuned.gyro_bias_model);
  for (const Lc2dFilterField& f : lc2d_filter_fields()) {
    EXPECT_NEAR(f.get_si(lib), f.get_si(tuned), 0.01 * std::abs(f.get_si(tuned))) << f.key;
  }
  const nav::Tc3dConfig tc = tc3d_tuning(sensors::imu_preset("adi-mems"), sensors::OdometerConfig{});
  const nav::Tc3dConfig tc_lib;
  for (const Tc3dFilterField& f : tc3d_filter_fields()) {
    // A receiver term, not the IMU's or the odometer's: InterSystemBiasIsTheReceiversInMetres.
    if (f.key == "initial.isb_sigma_m") continue;
    EXPECT_NEAR(f.get_si(tc_lib), f.get_si(tc), 0.01 * std::abs(f.get_si(tc))) << f.key;
  }
}

TEST(FilterTuning, AccelerometersAndOdometerScaleForTheTightFilter) {
  const sensors::ImuConfig imu = sensors::imu_preset("adi-mems");
  const nav::Tc3dConfig c = tc3d_tuning(imu, sensors::OdometerConfig{});
  const double mg = 1e-3 * 9.80665;
  EXPECT_NEAR(c.init_accel_bias_sigma_mps2, 6.0 * mg, 1e-12);
  const double bi = 0.2 / 0.664, warm = 0.3 * 15.0;
  EXPECT_NEAR(c.accel_bias_f_sigma_mps2, std::hypot(bi, warm) * mg, 1e-12);
  EXPECT_EQ(c.accel_bias_x_sigma_mps2, c.accel_bias_f_sigma_mps2);
  EXPECT_NEAR(c.odo_scale_sigma, std::hypot(0.005, 0.001), 1e-15);
  EXPECT_NEAR(c.odo_speed_psd_m2ps, c.odo_speed_white_sigma_mps * c.odo_speed_white_sigma_mps * 0.1, 1e-15);
  EXPECT_EQ(c.gyro_bias_sigma_radps, lc2d_tuning(imu, sensors::OdometerConfig{}).gyro_bias_gm_sigma_radps);
  // The pitch window: the shortest whose speed-slope noise is within the accelerometer's GM
  // sigma. Default odometer: 0.1176 m/s white at 10 Hz; 20 samples give 0.0456 m/s^2, above
  // the 0.0442 m/s^2 of adi-mems, 21 give 0.0424.
  const auto slope_noise = [&](int n) {
    return c.odo_speed_white_sigma_mps * std::sqrt(12.0 / (n * (n * n - 1.0))) / c.odo_period_s;
  };
  EXPECT_EQ(c.pitch_window, 21);
  EXPECT_GT(slope_noise(20), c.accel_bias_f_sigma_mps2);
  EXPECT_LE(slope_noise(21), c.accel_bias_f_sigma_mps2);
  EXPECT_EQ(c.odo_period_s, 0.1);
  // A fine encoder needs no more than the shortest window; a coarse one gets the longest.
  sensors::OdometerConfig fine;
  fine.ticks_per_rev = 100000;
  fine.noise_sigma_mps = 0.0;
  EXPECT_EQ(tc3d_tuning(imu, fine).pitch_window, 3);
  sensors::OdometerConfig coarse;
  coarse.ticks_per_rev = 4;
  EXPECT_EQ(tc3d_tuning(imu, coarse).pitch_window, 32);
}

TEST(FilterTuning, ErrorFreeSensorsGiveValidFilters) {
  sensors::ImuConfig imu;  // every error term 0
  sensors::OdometerConfig odo;
  odo.scale_factor_sigma = odo.scale_factor_drift_sigma = odo.noise_sigma_mps = 0.0;
  odo.ticks_per_rev = 1000000;
  const nav::Lc2dConfig lc = lc2d_tuning(imu, odo);
  EXPECT_NO_THROW(nav::validate(lc));
  EXPECT_GT(lc.gyro_arw_radpsqrts, 0.0);
  EXPECT_LT(lc.gyro_arw_radpsqrts, 1e-6);
  EXPECT_NO_THROW(nav::validate(tc3d_tuning(imu, odo)));
}

// The receiver draws each further system's bias from N(0, inter_system_bias_sigma) once per
// vehicle: the TC filter's prior on it is that sigma in metres, its walk stays small.
TEST(FilterTuning, InterSystemBiasIsTheReceiversInMetres) {
  const sensors::ImuConfig imu = sensors::imu_preset("adi-mems");
  const sensors::OdometerConfig odo;
  const sensors::GnssConfig receiver;
  ASSERT_EQ(receiver.inter_system_bias_sigma_s, 20e-9);
  EXPECT_NEAR(tc3d_tuning(imu, odo, &receiver).init_isb_sigma_m, 299792458.0 * 20e-9, 1e-12);
  EXPECT_NEAR(tc3d_tuning(imu, odo, &receiver).init_isb_sigma_m, 5.99584916, 1e-9);
  // No receiver (a replay of a real log): the library's wide prior, not a drawn receiver's.
  EXPECT_EQ(tc3d_tuning(imu, odo).init_isb_sigma_m, nav::Tc3dConfig{}.init_isb_sigma_m);
  sensors::GnssConfig wide;
  wide.inter_system_bias_sigma_s = 100e-9;
  EXPECT_NEAR(isb_sigma_m(wide), 29.9792458, 1e-9);
  EXPECT_NEAR(tc3d_tuning(imu, odo, &wide).init_isb_sigma_m, 29.9792458, 1e-9);
  EXPECT_EQ(tc3d_tuning(imu, odo, &wide).isb_psd_m2ps, nav::Tc3dConfig{}.isb_psd_m2ps);
  // A receiver without inter-system biases keeps a valid (positive) prior.
  sensors::GnssConfig none;
  none.inter_system_bias_sigma_s = 0.0;
  EXPECT_EQ(isb_sigma_m(none), 1e-3);
  EXPECT_NO_THROW(nav::validate(tc3d_tuning(imu, odo, &none)));
}

TEST(FilterTuning, ScenarioKeysConvertTheirUnits) {
  nav::Lc2dConfig c;
  const Lc2dFilterField* f = sensors::find_field(lc2d_filter_fields(), "gyro.bias_gm_sigma_deg_h");
  ASSERT_NE(f, nullptr);
  sensors::set_user_value(*f, c, 36.0, "test");
  EXPECT_NEAR(c.gyro_bias_gm_sigma_radps, 0.01 * kDeg, 1e-15);
  EXPECT_THROW(sensors::set_user_value(*f, c, -1.0, "test"), ConfigError);
  const Tc3dFilterField* mask = sensors::find_field(tc3d_filter_fields(), "gnss.elevation_mask_deg");
  ASSERT_NE(mask, nullptr);
  nav::Tc3dConfig t;
  sensors::set_user_value(*mask, t, 15.0, "test");
  EXPECT_NEAR(t.elevation_mask_rad, 15.0 * kDeg, 1e-15);
  const Tc3dFilterField* isb = sensors::find_field(tc3d_filter_fields(), "initial.isb_sigma_m");
  const Tc3dFilterField* walk = sensors::find_field(tc3d_filter_fields(), "clock.isb_psd_m2ps");
  ASSERT_NE(isb, nullptr);
  ASSERT_NE(walk, nullptr);
  sensors::set_user_value(*isb, t, 12.5, "test");
  sensors::set_user_value(*walk, t, 0.0, "test");
  EXPECT_EQ(t.init_isb_sigma_m, 12.5);
  EXPECT_EQ(t.isb_psd_m2ps, 0.0);
  EXPECT_THROW(sensors::set_user_value(*isb, t, 0.0, "test"), ConfigError);
  EXPECT_THROW(sensors::set_user_value(*walk, t, -1e-6, "test"), ConfigError);
}

}  // namespace
}  // namespace sumonav::sim
