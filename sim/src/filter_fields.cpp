// The scenario keys of the filters' settings (nav.lc2d, nav.tc3d), with user units.

#include <vector>

#include "sumonav/core/units.hpp"
#include "sumonav/sim/filter_tuning.hpp"

namespace sumonav::sim {

namespace {

constexpr double kDeg = units::kDegToRad;
constexpr double kDegPerHour = units::kDegToRad / 3600.0;
constexpr double kDegPerRootHour = units::kDegToRad / 60.0;
constexpr double kMilliG = 1e-3 * 9.80665;
constexpr double kMpsPerRootHour = 1.0 / 60.0;
constexpr double kBig = 1e12;

template <class Config, class Ref>
sensors::ConfigField<Config> field(const char* key, const char* unit, double to_si, double lo, double hi, Ref ref,
                                   const char* doc) {
  return sensors::make_field<Config>(key, unit, to_si, lo, hi, ref, doc);
}

template <class Config, class Ref>
sensors::ConfigField<Config> int_field(const char* key, double lo, double hi, Ref ref, const char* doc) {
  return sensors::make_field<Config>(key, "1", 1.0, lo, hi, ref, doc);
}

using L = nav::Lc2dConfig;
using T = nav::Tc3dConfig;

std::vector<Lc2dFilterField> lc2d_fields() {
  std::vector<Lc2dFilterField> f;
  f.push_back(field<L>(
      "gyro.arw_deg_rt_h", "deg/sqrt(h)", kDegPerRootHour, 1e-6, kBig,
      [](L& c) -> double& { return c.gyro_arw_radpsqrts; }, "gyro white noise (angle random walk)"));
  f.push_back(field<L>(
      "gyro.bias_initial_sigma_deg_h", "deg/h", kDegPerHour, 1e-9, kBig,
      [](L& c) -> double& { return c.gyro_bias_initial_sigma_radps; },
      "random-constant bias sigma (gauss_markov: the decaying bias's initial sigma)"));
  f.push_back(field<L>(
      "gyro.bias_gm_sigma_deg_h", "deg/h", kDegPerHour, 1e-9, kBig,
      [](L& c) -> double& { return c.gyro_bias_gm_sigma_radps; }, "steady-state sigma of the Gauss-Markov bias part"));
  f.push_back(field<L>(
      "gyro.bias_gm_tau_s", "s", 1.0, 1e-3, 1e9, [](L& c) -> double& { return c.gyro_bias_gm_tau_s; },
      "correlation time of the Gauss-Markov bias part"));
  f.push_back(field<L>(
      "odometer.speed_noise_mps", "m/s", 1.0, 1e-6, 100.0, [](L& c) -> double& { return c.odo_speed_noise_mps; },
      "white noise of one speed sample"));
  f.push_back(field<L>(
      "odometer.period_s", "s", 1.0, 1e-4, 10.0, [](L& c) -> double& { return c.odo_period_s; },
      "odometer sample interval (speed PSD = noise^2 period)"));
  f.push_back(field<L>(
      "odometer.accel_gm_sigma_mps2", "m/s^2", 1.0, 1e-9, 100.0,
      [](L& c) -> double& { return c.odo_accel_gm_sigma_mps2; }, "steady-state sigma of the speed-error rate"));
  f.push_back(field<L>(
      "odometer.accel_gm_tau_s", "s", 1.0, 1e-3, 1e9, [](L& c) -> double& { return c.odo_accel_gm_tau_s; },
      "its correlation time"));
  f.push_back(field<L>(
      "odometer.speed_initial_sigma_mps", "m/s", 1.0, 1e-9, 100.0,
      [](L& c) -> double& { return c.odo_speed_initial_sigma_mps; }, "initial speed-error uncertainty"));
  f.push_back(field<L>(
      "initial.position_sigma_m", "m", 1.0, 1e-3, 1e6, [](L& c) -> double& { return c.initial_position_sigma_m; },
      "per horizontal axis"));
  f.push_back(field<L>(
      "initial.azimuth_sigma_deg", "deg", kDeg, 1e-6, 180.0,
      [](L& c) -> double& { return c.initial_azimuth_sigma_rad; }, "initial azimuth uncertainty"));
  f.push_back(field<L>(
      "gnss.position_sigma_floor_m", "m", 1.0, 1e-3, 1e6, [](L& c) -> double& { return c.gnss_position_sigma_floor_m; },
      "floor on the fix's horizontal sigmas"));
  f.push_back(field<L>(
      "gnss.position_sigma_default_m", "m", 1.0, 1e-3, 1e6,
      [](L& c) -> double& { return c.gnss_position_sigma_default_m; }, "used when a fix reports none"));
  f.push_back(field<L>(
      "gnss.velocity_sigma_floor_mps", "m/s", 1.0, 1e-4, 1e3,
      [](L& c) -> double& { return c.gnss_velocity_sigma_floor_mps; }, "floor on the fix's sigma_v"));
  f.push_back(field<L>(
      "gnss.velocity_sigma_default_mps", "m/s", 1.0, 1e-4, 1e3,
      [](L& c) -> double& { return c.gnss_velocity_sigma_default_mps; }, "used when a fix reports none"));
  f.push_back(int_field<L>(
      "gnss.min_satellites", 4, 64, [](L& c) -> int& { return c.min_satellites; }, "fewer: an outage epoch"));
  f.push_back(field<L>(
      "gnss.gate_probability", "1", 1.0, 1e-6, 1.0 - 1e-12, [](L& c) -> double& { return c.gate_probability; },
      "chi-square gate of each 2-dof update"));
  f.push_back(int_field<L>(
      "reset.after_rejections", 0, 1000000, [](L& c) -> int& { return c.reset_after_rejections; },
      "consecutive rejected positions before a reset (0: never)"));
  f.push_back(field<L>(
      "reset.min_speed_mps", "m/s", 1.0, 0.0, 100.0, [](L& c) -> double& { return c.reset_min_speed_mps; },
      "azimuth reset from the GNSS course only above this"));
  f.push_back(field<L>(
      "covariance_rate_hz", "Hz", 1.0, 0.01, 10000.0, [](L& c) -> double& { return c.covariance_rate_hz; },
      "covariance propagation rate"));
  return f;
}

std::vector<Tc3dFilterField> tc3d_fields() {
  std::vector<Tc3dFilterField> f;
  f.push_back(field<T>(
      "gyro.arw_deg_rt_h", "deg/sqrt(h)", kDegPerRootHour, 1e-6, kBig,
      [](T& c) -> double& { return c.gyro_arw_radps_sqrthz; }, "gyro white noise (angle random walk)"));
  f.push_back(field<T>(
      "gyro.bias_initial_sigma_deg_h", "deg/h", kDegPerHour, 1e-9, kBig,
      [](T& c) -> double& { return c.init_gyro_bias_sigma_radps; }, "initial (turn-on) bias sigma"));
  f.push_back(field<T>(
      "gyro.bias_gm_sigma_deg_h", "deg/h", kDegPerHour, 1e-9, kBig,
      [](T& c) -> double& { return c.gyro_bias_sigma_radps; }, "steady-state Gauss-Markov sigma"));
  f.push_back(field<T>(
      "gyro.bias_gm_tau_s", "s", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.gyro_bias_tau_s; },
      "its correlation time"));
  f.push_back(field<T>(
      "accel.vrw_mps_rt_h", "m/s/sqrt(h)", kMpsPerRootHour, 1e-9, kBig,
      [](T& c) -> double& { return c.accel_vrw_mps2_sqrthz; }, "accelerometer white noise"));
  f.push_back(field<T>(
      "accel.bias_initial_sigma_mg", "mg", kMilliG, 1e-9, kBig,
      [](T& c) -> double& { return c.init_accel_bias_sigma_mps2; }, "initial (turn-on) bias sigma"));
  f.push_back(field<T>(
      "accel.bias_forward_gm_sigma_mg", "mg", kMilliG, 1e-9, kBig,
      [](T& c) -> double& { return c.accel_bias_f_sigma_mps2; }, "forward bias Gauss-Markov sigma"));
  f.push_back(field<T>(
      "accel.bias_forward_gm_tau_s", "s", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.accel_bias_f_tau_s; },
      "its correlation time"));
  f.push_back(field<T>(
      "accel.bias_transversal_gm_sigma_mg", "mg", kMilliG, 1e-9, kBig,
      [](T& c) -> double& { return c.accel_bias_x_sigma_mps2; }, "transversal bias Gauss-Markov sigma"));
  f.push_back(field<T>(
      "accel.bias_transversal_gm_tau_s", "s", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.accel_bias_x_tau_s; },
      "its correlation time"));
  f.push_back(field<T>(
      "odometer.scale_sigma", "1", 1.0, 1e-9, 1.0, [](T& c) -> double& { return c.odo_scale_sigma; },
      "scale-factor error Gauss-Markov sigma"));
  f.push_back(field<T>(
      "odometer.scale_tau_s", "s", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.odo_scale_tau_s; },
      "its correlation time"));
  f.push_back(field<T>(
      "odometer.speed_psd_m2ps", "m^2/s", 1.0, 1e-12, 1e3, [](T& c) -> double& { return c.odo_speed_psd_m2ps; },
      "white speed noise PSD"));
  f.push_back(field<T>(
      "odometer.speed_white_sigma_mps", "m/s", 1.0, 0.0, 100.0,
      [](T& c) -> double& { return c.odo_speed_white_sigma_mps; },
      "white speed error added to each rate update's variance"));
  f.push_back(int_field<T>(
      "odometer.diff_window", 2, 32, [](T& c) -> int& { return c.odo_diff_window; },
      "samples of the speed differentiator"));
  f.push_back(int_field<T>(
      "odometer.pitch_window", 2, 32, [](T& c) -> int& { return c.pitch_window; },
      "odometer samples over which the pitch's specific force and acceleration are taken"));
  f.push_back(field<T>(
      "clock.bias_psd_m2ps", "m^2/s", 1.0, 1e-12, 1e6, [](T& c) -> double& { return c.clock_bias_psd_m2ps; },
      "receiver clock white frequency noise"));
  f.push_back(field<T>(
      "clock.drift_psd_m2ps3", "m^2/s^3", 1.0, 1e-12, 1e6, [](T& c) -> double& { return c.clock_drift_psd_m2ps3; },
      "receiver clock random-walk frequency"));
  f.push_back(field<T>(
      "clock.isb_psd_m2ps", "m^2/s", 1.0, 0.0, 1e6, [](T& c) -> double& { return c.isb_psd_m2ps; },
      "random walk of each inter-system bias (multi-system receivers)"));
  f.push_back(field<T>(
      "gnss.pseudorange_sigma_floor_m", "m", 1.0, 1e-3, 1e6,
      [](T& c) -> double& { return c.pseudorange_sigma_floor_m; }, "floor on each pseudorange sigma"));
  f.push_back(field<T>(
      "gnss.rate_sigma_floor_mps", "m/s", 1.0, 1e-4, 1e3, [](T& c) -> double& { return c.rate_sigma_floor_mps; },
      "floor on each rate sigma"));
  f.push_back(field<T>(
      "gnss.gate_probability", "1", 1.0, 1e-6, 1.0, [](T& c) -> double& { return c.gate_probability; },
      "chi-square(1) gate; 1 disables it"));
  f.push_back(field<T>(
      "gnss.elevation_mask_deg", "deg", kDeg, 0.0, 90.0, [](T& c) -> double& { return c.elevation_mask_rad; },
      "satellites below are not used"));
  f.push_back(field<T>(
      "initial.position_sigma_m", "m", 1.0, 1e-3, 1e6, [](T& c) -> double& { return c.init_pos_sigma_m; },
      "per horizontal axis"));
  f.push_back(field<T>(
      "initial.up_sigma_m", "m", 1.0, 1e-3, 1e6, [](T& c) -> double& { return c.init_up_sigma_m; }, "vertical"));
  f.push_back(field<T>(
      "initial.azimuth_sigma_deg", "deg", kDeg, 1e-6, 180.0, [](T& c) -> double& { return c.init_azimuth_sigma_rad; },
      "initial azimuth uncertainty"));
  f.push_back(field<T>(
      "initial.clock_bias_sigma_m", "m", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.init_clock_bias_sigma_m; },
      "initial clock bias uncertainty"));
  f.push_back(field<T>(
      "initial.clock_drift_sigma_mps", "m/s", 1.0, 1e-6, 1e6,
      [](T& c) -> double& { return c.init_clock_drift_sigma_mps; }, "initial clock drift uncertainty"));
  f.push_back(field<T>(
      "initial.isb_sigma_m", "m", 1.0, 1e-3, 1e9, [](T& c) -> double& { return c.init_isb_sigma_m; },
      "each inter-system bias's uncertainty when its system first appears (default: the receiver's)"));
  f.push_back(int_field<T>(
      "reset.after_rejections", 0, 1000000, [](T& c) -> int& { return c.reset_after_rejections; },
      "consecutive mostly-rejected epochs before a reset (0: never)"));
  f.push_back(field<T>(
      "reset.min_speed_mps", "m/s", 1.0, 0.0, 100.0, [](T& c) -> double& { return c.reset_min_speed_mps; },
      "azimuth reset from the fix's course only above this"));
  f.push_back(field<T>(
      "covariance_rate_hz", "Hz", 1.0, 0.01, 10000.0, [](T& c) -> double& { return c.covariance_rate_hz; },
      "covariance propagation rate"));
  return f;
}

}  // namespace

const std::vector<Lc2dFilterField>& lc2d_filter_fields() {
  static const std::vector<Lc2dFilterField> fields = lc2d_fields();
  return fields;
}

const std::vector<Tc3dFilterField>& tc3d_filter_fields() {
  static const std::vector<Tc3dFilterField> fields = tc3d_fields();
  return fields;
}

}  // namespace sumonav::sim
