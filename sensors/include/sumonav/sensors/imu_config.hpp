#pragma once
// Configuration of the synthetic IMU (docs/sensors.md gives the equations and every preset
// number's source). Plain structs, SI units. A triad's unit u is rad/s for the gyros and m/s^2
// for the accelerometers; "sigma" fields describe the population of units, and ImuModel draws
// one unit's constants from them once, at construction.

#include <string>
#include <vector>

#include "sumonav/sensors/config_field.hpp"

namespace sumonav::sensors {

/// Error budget of one sensor triad (three gyros or three accelerometers), per axis.
struct InertialTriadSpec {
  double range = 1e9;               ///< output saturates at +-range [u], > 0
  double turn_on_bias_sigma = 0.0;  ///< run-to-run bias, drawn once [u]
  /// In-run bias instability: the flat floor of the Allan deviation of this term, as
  /// datasheets quote it (the minimum of the Allan curve, = 0.664 B of a flicker process of
  /// coefficient B) [u]. Synthesised as a sum of Gauss-Markov processes whose Allan deviation
  /// stays within +-3 % of this value for cluster times in [tau_min_s, tau_max_s].
  double bias_instability = 0.0;
  double bias_instability_tau_min_s = 10.0;    ///< lower end of the flat Allan floor [s]
  double bias_instability_tau_max_s = 1000.0;  ///< upper end of the flat Allan floor [s]
  /// An extra first-order Gauss-Markov bias (what a KF bias state models): stationary sigma
  /// [u] and correlation time [s]. 0 sigma = off.
  double bias_gm_sigma = 0.0;
  double bias_gm_tau_s = 3600.0;
  double white_noise_density = 0.0;  ///< ARW (gyro) / VRW (accel) [u/sqrt(Hz)] = [u sqrt(s)]
  double rate_random_walk = 0.0;     ///< bias random walk K [u/sqrt(s)]; ADEV = K sqrt(tau/3)
  double scale_factor_sigma = 0.0;   ///< linear scale-factor error, drawn once [1]
  /// Quadratic nonlinearity, drawn once: the error it adds at a full-scale input, as a
  /// fraction of full scale [1]; the term is (sigma-drawn q / range) x^2.
  double nonlinearity_quadratic_sigma = 0.0;
  /// Scale-factor asymmetry, drawn once [1]: the scale factor is s + a for x > 0 and s - a
  /// for x < 0 (the term a |x|).
  double scale_factor_asymmetry_sigma = 0.0;
  double misalignment_sigma = 0.0;             ///< each off-diagonal sensing-axis angle, drawn once [rad]
  double bias_temp_coeff_sigma = 0.0;          ///< bias per kelvin from switch-on [u/K]
  double scale_factor_temp_coeff_sigma = 0.0;  ///< scale factor per kelvin [1/K]
  double quantisation = 0.0;                   ///< output LSB [u]; 0 = continuous output
};

/// Sensor temperature during warm-up: T(t) = T_final + (T_start - T_final) exp(-t / tau), t
/// from the first sample. Temperature-dependent terms act through T(t) - T_start, so at switch-on
/// the bias is the turn-on bias.
struct TemperatureProfile {
  double start_c = 20.0;        ///< at switch-on [degC]
  double final_c = 20.0;        ///< settled [degC]
  double warmup_tau_s = 600.0;  ///< warm-up time constant [s], > 0
};

/// The unit's temperature reading (imu_<id>.csv column temp_c, ImuSample::temp_c): the
/// sensor temperature plus white noise, rounded to the resolution. Not an error source of the
/// inertial output: the ablation leaves it on.
struct TemperatureSensorSpec {
  double noise_c = 0.1;        ///< white noise of one reading [degC], >= 0
  double resolution_c = 0.14;  ///< LSB of the reading [degC]; 0 = continuous
};

/// Which of the error sources reach the output; all by default. A source switched off still
/// draws every number it would draw, so switching one off never changes the values of another
/// (the error-source ablation's common random numbers, docs/monte-carlo.md).
struct ImuErrorSwitches {
  bool turn_on = true;           ///< the turn-on biases of both triads
  bool bias_instability = true;  ///< the in-run biases: flicker floor, extra Gauss-Markov, rate random walk
  bool arw = true;               ///< the gyros' white noise
  bool vrw = true;               ///< the accelerometers' white noise
  bool temperature = true;       ///< bias and scale factor over the warm-up (both triads)
  bool g_sensitivity = true;     ///< the gyros' g-sensitivity
  bool scale_factor = true;      ///< linear scale factor, asymmetry, quadratic nonlinearity (both triads)
  bool misalignment = true;      ///< the sensing axes' misalignment (both triads)
  bool quantisation = true;      ///< off: continuous output (the range still clamps)

  bool operator==(const ImuErrorSwitches&) const = default;
};

struct ImuConfig {
  double rate_hz = 100.0;   ///< output rate [Hz]; truth must arrive at this rate
  InertialTriadSpec gyro;   ///< u = rad/s
  InertialTriadSpec accel;  ///< u = m/s^2
  /// Gyro bias per unit specific force ("g-sensitivity"), each element of the 3x3 matrix drawn
  /// once [(rad/s) / (m/s^2)].
  double gyro_g_sensitivity_sigma = 0.0;
  TemperatureProfile temperature;
  TemperatureSensorSpec temperature_sensor;
  ImuErrorSwitches errors;
};

/// The named presets (docs/sensors.md): "adi-mems", "hg1700", "imu-cpt", "consumer".
std::vector<std::string> imu_preset_names();

/// The preset of this name; throws ConfigError("imu.preset", ...) listing the known names.
ImuConfig imu_preset(const std::string& name);

/// Throws ConfigError(where, ...) naming the first field that is out of range (a negative
/// sigma, a non-positive rate or range, an empty Allan floor band, ...) and its value.
void validate(const ImuConfig& config, const std::string& where);

using ImuField = ConfigField<ImuConfig>;

/// Every overridable ImuConfig field with its user key and unit ("rate_hz",
/// "gyro.bias_instability_deg_h", "accel.vrw_mps_rt_h", "temperature.start_c", ...).
const std::vector<ImuField>& imu_fields();

}  // namespace sumonav::sensors
