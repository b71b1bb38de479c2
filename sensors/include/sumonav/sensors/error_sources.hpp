#pragma once
// The sensor error sources by name, as the error-source ablation (docs/monte-carlo.md,
// "Error-source ablation") switches them: which switches of ImuConfig, OdometerConfig and
// GnssConfig each name controls. Switching a source off keeps every random draw (the models'
// switches act after the draws), so two configurations that differ in one source share the
// numbers of all the others.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/imu_config.hpp"
#include "sumonav/sensors/odometer_config.hpp"

namespace sumonav::sensors {

enum class ErrorSource {
  turn_on,           ///< IMU turn-on biases (gyros and accelerometers)
  bias_instability,  ///< IMU in-run biases: flicker floor, extra Gauss-Markov, rate random walk
  arw,               ///< gyro white noise (angle random walk)
  vrw,               ///< accelerometer white noise (velocity random walk)
  temperature,       ///< IMU bias and scale factor over the warm-up
  g_sensitivity,     ///< gyro g-sensitivity
  scale_factor,      ///< IMU linear scale factor, asymmetry and quadratic nonlinearity
  misalignment,      ///< IMU sensing-axis misalignment
  quantisation,      ///< IMU output quantisation
  odometer,          ///< odometer scale factor, drift, white noise and slip
  gnss,              ///< every GNSS range error (GnssConfig::errors_enabled); blockage stays
};

/// Every source, in the order above.
const std::vector<ErrorSource>& error_sources();

/// The source's name as a scenario spells it ("turn_on", "g_sensitivity", ...).
std::string_view error_source_name(ErrorSource source);

/// The source called `name`, or nullopt.
std::optional<ErrorSource> error_source_named(std::string_view name);

/// The sensor configurations a study gives every vehicle.
struct SensorConfigs {
  ImuConfig* imu = nullptr;
  OdometerConfig* odometer = nullptr;
  GnssConfig* gnss = nullptr;
};

/// Switches `source` on or off in the configurations. Throws Error when one is not set.
void set_error_source(ErrorSource source, bool on, const SensorConfigs& configs);

/// Whether `source` is on in the configurations (Error when one is not set).
bool error_source_on(ErrorSource source, const SensorConfigs& configs);

}  // namespace sumonav::sensors
