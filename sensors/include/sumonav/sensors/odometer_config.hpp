#pragma once
// Configuration of the synthetic wheel odometer (docs/sensors.md, "Odometer"). SI units.

#include <string>
#include <vector>

#include "sumonav/sensors/config_field.hpp"

namespace sumonav::sensors {

struct OdometerConfig {
  double rate_hz = 10.0;         ///< output rate [Hz]; the truth rate must be a multiple
  int ticks_per_rev = 48;        ///< encoder pulses per wheel revolution, >= 1
  double wheel_radius_m = 0.31;  ///< nominal radius the odometer converts pulses with [m]
  /// Run-to-run speed scale-factor error (effective rolling radius vs nominal), drawn once [1].
  double scale_factor_sigma = 0.005;
  /// Slow scale-factor drift (tyre pressure, temperature, load): first-order Gauss-Markov
  /// stationary sigma [1] and correlation time [s]; 0 sigma = off.
  double scale_factor_drift_sigma = 0.001;
  double scale_factor_drift_tau_s = 600.0;
  /// White speed noise at the output rate while the wheel turns (tyre vibration, pulse edge
  /// jitter) [m/s]; nothing is added to an interval in which the vehicle did not move.
  double noise_sigma_mps = 0.01;
  /// Longitudinal slip: above this |acceleration| [m/s^2] the wheel spins faster (driving) or
  /// slower (braking) than the ground moves ...
  double slip_accel_threshold_mps2 = 2.5;
  /// ... by this fraction of the speed per m/s^2 beyond the threshold [s^2/m] ...
  double slip_per_mps2 = 0.02;
  /// ... up to this fraction [1] (1 = a locked or freely spinning wheel).
  double slip_max = 0.3;
  /// false: no scale factor (run-to-run or drift), white noise or slip reach the output, which
  /// keeps only the pulse count's quantisation (how the sensor measures). Every number is
  /// drawn either way, so the switch leaves the stream of draws unchanged.
  bool errors_enabled = true;
};

/// Throws ConfigError(where, ...) naming the first out-of-range field and its value.
void validate(const OdometerConfig& config, const std::string& where);

using OdometerField = ConfigField<OdometerConfig>;

/// Every overridable OdometerConfig field ("rate_hz", "ticks_per_rev", "wheel_radius_m",
/// "scale_factor_ppm", ...), with user units.
const std::vector<OdometerField>& odometer_fields();

}  // namespace sumonav::sensors
