#pragma once
// Synthetic wheel odometer: counts encoder pulses of a wheel rolling with the truth's forward
// speed (scale-factor error and its slow drift, slip under strong acceleration or braking,
// white noise) and reports the counted distance over each output interval as a speed. The
// speed resolution is one pulse per interval: 2 pi r / (ticks_per_rev * interval). A vehicle
// that does not move turns no pulses, so its reading is exactly 0.

#include <cstdint>
#include <optional>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/gauss_markov.hpp"
#include "sumonav/sensors/odometer_config.hpp"

namespace sumonav::sensors {

/// The true error of the last output.
struct OdoTrueError {
  double t_s = 0.0;
  double true_speed_mps = 0.0;   ///< true distance over the interval / interval [m/s]
  double speed_error_mps = 0.0;  ///< measured - true_speed_mps [m/s]
  double scale_factor = 0.0;     ///< run-to-run + drift, during the interval [1]
  double slip_speed_mps = 0.0;   ///< slip's share of the wheel's speed over the interval [m/s]
  double noise_speed_mps = 0.0;  ///< white noise added this interval [m/s]
  std::int64_t pulses = 0;       ///< pulses counted this interval (signed: reversing < 0)
};

class OdometerModel {
 public:
  /// Fed truth at truth_rate_hz (the IMU rate), which must be an integer multiple of
  /// config.rate_hz (ConfigError, where "odometer", otherwise). Draws the run-to-run scale
  /// factor and the encoder's initial phase from `rng`, which the model then owns.
  OdometerModel(const OdometerConfig& config, double truth_rate_hz, RngStream rng);

  /// Integrates one truth sample; returns an output when one is due (every
  /// truth_rate_hz / rate_hz samples after the first, stamped with that sample's time).
  /// Samples must be 1 / truth_rate_hz apart (DataError otherwise).
  std::optional<OdoSample> measure(const TruthSample& truth);

  /// True error of the last output.
  const OdoTrueError& last_error() const noexcept { return error_; }
  /// Speed resolution: one pulse per output interval [m/s].
  double speed_resolution_mps() const noexcept { return metres_per_pulse_ * config_.rate_hz; }
  const OdometerConfig& config() const noexcept { return config_; }

 private:
  OdometerConfig config_;
  RngStream rng_;
  double dt_s_ = 0.0;  // truth step
  int samples_per_output_ = 1;
  double metres_per_pulse_ = 0.0;  // nominal 2 pi r / ticks
  double scale_factor_on_ = 0.0;   // run-to-run
  GaussMarkov drift_;
  double phase_pulses_ = 0.0;      // encoder position within the current pulse, [0, 1)
  double interval_true_m_ = 0.0;   // true distance since the last output
  double interval_wheel_m_ = 0.0;  // wheel's rolled distance (with slip) since the last output
  int count_ = 0;
  bool started_ = false;
  double last_t_s_ = 0.0;
  double last_speed_mps_ = 0.0;
  std::uint64_t samples_ = 0;
  OdoTrueError error_;
};

}  // namespace sumonav::sensors
