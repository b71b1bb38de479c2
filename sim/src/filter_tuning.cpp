#include "sumonav/sim/filter_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sumonav/core/units.hpp"

namespace sumonav::sim {

namespace {

constexpr double kStandardGravity = 9.80665;
// The flat floor of a flicker bias's Allan deviation is 0.664 of its coefficient
// (sensors/imu_config.hpp); the Gauss-Markov sigma stands for the coefficient.
constexpr double kAllanFloorPerFlicker = 0.664;

// Floors that keep a filter for an error-free sensor well defined (the filters need positive
// sigmas): far below any real sensor's terms (a navigation-grade gyro's ARW is ~6e-7 rad/sqrt(s)).
constexpr double kMinGyroRadps = 1e-8;     // bias sigmas [rad/s]
constexpr double kMinGyroDensity = 1e-8;   // [rad/sqrt(s)]
constexpr double kMinAccelMps2 = 1e-7;     // bias sigmas [m/s^2]
constexpr double kMinAccelDensity = 1e-7;  // [m/s/sqrt(s)]
constexpr double kMinSpeedMps = 1e-4;      // odometer white noise [m/s]
constexpr double kMinScale = 1e-9;         // odometer scale sigma [1]
constexpr double kMinIsbM = 1e-3;          // inter-system bias sigma [m]

struct GaussMarkov {
  double sigma = 0.0;
  double tau_s = 0.0;
};

// The in-run part of a triad's bias as one Gauss-Markov process: instability, warm-up drift
// and (for gyros) the manoeuvre part of g-sensitivity, variances added, taus weighted by them.
GaussMarkov in_run_bias(const sensors::InertialTriadSpec& t, const sensors::TemperatureProfile& temp,
                        double g_sensitivity) {
  const double instability = t.bias_instability / kAllanFloorPerFlicker;
  const double warmup = t.bias_temp_coeff_sigma * std::abs(temp.final_c - temp.start_c);
  const double manoeuvre = g_sensitivity * kManoeuvreSpecificForce_mps2;
  const double band_tau = std::sqrt(t.bias_instability_tau_min_s * t.bias_instability_tau_max_s);
  const double v1 = instability * instability;
  const double v2 = warmup * warmup;
  const double v3 = manoeuvre * manoeuvre;
  GaussMarkov gm;
  gm.sigma = std::sqrt(v1 + v2 + v3);
  // A sensor without any in-run term: the caller floors the sigma; the band's time.
  if (!(gm.sigma > 0.0)) return {0.0, band_tau};
  gm.tau_s = (v1 * band_tau + v2 * temp.warmup_tau_s + v3 * kManoeuvreTau_s) / (v1 + v2 + v3);
  return gm;
}

// White noise density [u/sqrt(Hz)] of the output: the datasheet density plus quantisation at
// the output rate.
double white_density(const sensors::InertialTriadSpec& t, double rate_hz) {
  const double q = t.quantisation * t.quantisation / (12.0 * rate_hz);
  return std::sqrt(t.white_noise_density * t.white_noise_density + q);
}

// One odometer sample's white speed error [m/s]: pulse quantisation and noise.
double odometer_white_mps(const sensors::OdometerConfig& o) {
  const double step_mps = 2.0 * std::numbers::pi * o.wheel_radius_m / o.ticks_per_rev * o.rate_hz;
  return std::sqrt(step_mps * step_mps / 12.0 + o.noise_sigma_mps * o.noise_sigma_mps);
}

// The TC pitch's window: the shortest whose least-squares speed slope noise,
// white sqrt(12 / (N (N^2 - 1))) / T, is within the forward accelerometer's Gauss-Markov sigma,
// the error the model carries there (docs/tc3d.md; tests/sim/composite_nees_tc_test.cpp: with
// the default odometer a window of 3 was overconfident by a factor 14).
int pitch_window(double white_mps, double period_s, double accel_sigma_mps2) {
  for (int n = 3; n < nav::OdometerDifferentiator::kMaxWindow; ++n) {
    const double nd = static_cast<double>(n);
    if (white_mps * std::sqrt(12.0 / (nd * (nd * nd - 1.0))) / period_s <= accel_sigma_mps2) return n;
  }
  return nav::OdometerDifferentiator::kMaxWindow;
}

double turn_on_gyro(const sensors::ImuConfig& imu) {
  const double g = imu.gyro_g_sensitivity_sigma * kStandardGravity;
  return std::hypot(imu.gyro.turn_on_bias_sigma, g);
}

}  // namespace

nav::Lc2dConfig lc2d_tuning(const sensors::ImuConfig& imu, const sensors::OdometerConfig& odo) {
  nav::Lc2dConfig c;
  c.gyro_bias_model = nav::GyroBiasModel::constant_plus_gm;
  c.gyro_arw_radpsqrts = std::max(white_density(imu.gyro, imu.rate_hz), kMinGyroDensity);
  c.gyro_bias_initial_sigma_radps = std::max(turn_on_gyro(imu), kMinGyroRadps);
  const GaussMarkov gm = in_run_bias(imu.gyro, imu.temperature, imu.gyro_g_sensitivity_sigma);
  c.gyro_bias_gm_sigma_radps = std::max(gm.sigma, kMinGyroRadps);
  c.gyro_bias_gm_tau_s = gm.tau_s;
  c.odo_speed_noise_mps = std::max(odometer_white_mps(odo), kMinSpeedMps);
  c.odo_period_s = 1.0 / odo.rate_hz;
  return c;
}

double isb_sigma_m(const sensors::GnssConfig& receiver) {
  return std::max(units::kSpeedOfLight * receiver.inter_system_bias_sigma_s, kMinIsbM);
}

nav::Tc3dConfig tc3d_tuning(const sensors::ImuConfig& imu, const sensors::OdometerConfig& odo,
                            const sensors::GnssConfig* receiver) {
  nav::Tc3dConfig c;
  if (receiver != nullptr) c.init_isb_sigma_m = isb_sigma_m(*receiver);
  c.gyro_arw_radps_sqrthz = std::max(white_density(imu.gyro, imu.rate_hz), kMinGyroDensity);
  c.init_gyro_bias_sigma_radps = std::max(turn_on_gyro(imu), kMinGyroRadps);
  const GaussMarkov g = in_run_bias(imu.gyro, imu.temperature, imu.gyro_g_sensitivity_sigma);
  c.gyro_bias_sigma_radps = std::max(g.sigma, kMinGyroRadps);
  c.gyro_bias_tau_s = g.tau_s;
  const GaussMarkov a = in_run_bias(imu.accel, imu.temperature, 0.0);
  c.accel_bias_f_sigma_mps2 = std::max(a.sigma, kMinAccelMps2);
  c.accel_bias_f_tau_s = a.tau_s;
  c.accel_bias_x_sigma_mps2 = c.accel_bias_f_sigma_mps2;
  c.accel_bias_x_tau_s = a.tau_s;
  c.accel_vrw_mps2_sqrthz = std::max(white_density(imu.accel, imu.rate_hz), kMinAccelDensity);
  c.init_accel_bias_sigma_mps2 = std::max(imu.accel.turn_on_bias_sigma, kMinAccelMps2);
  const double white = std::max(odometer_white_mps(odo), kMinSpeedMps);
  c.odo_speed_white_sigma_mps = white;
  c.odo_speed_psd_m2ps = white * white / odo.rate_hz;
  c.odo_period_s = 1.0 / odo.rate_hz;
  c.pitch_window = pitch_window(white, c.odo_period_s, c.accel_bias_f_sigma_mps2);
  c.odo_scale_sigma = std::max(std::hypot(odo.scale_factor_sigma, odo.scale_factor_drift_sigma), kMinScale);
  return c;
}

}  // namespace sumonav::sim
