#include "sumonav/sensors/odometer_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {

OdometerModel::OdometerModel(const OdometerConfig& config, double truth_rate_hz, RngStream rng)
    : config_(config), rng_(rng) {
  validate(config_, "odometer");
  const double ratio = truth_rate_hz / config_.rate_hz;
  const double whole = std::round(ratio);
  if (!std::isfinite(truth_rate_hz) || truth_rate_hz <= 0.0 || whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) {
    std::ostringstream s;
    s << "odometer.rate_hz = " << config_.rate_hz << " must divide the truth (IMU) rate " << truth_rate_hz
      << " Hz a whole number of times";
    throw ConfigError("odometer", s.str());
  }
  samples_per_output_ = static_cast<int>(whole);
  dt_s_ = 1.0 / truth_rate_hz;
  metres_per_pulse_ = 2.0 * units::kPi * config_.wheel_radius_m / static_cast<double>(config_.ticks_per_rev);
  // Fixed draw order: run-to-run scale factor, encoder phase, drift start.
  scale_factor_on_ = config_.scale_factor_sigma * rng_.normal();
  phase_pulses_ = rng_.uniform();
  drift_ = GaussMarkov(config_.scale_factor_drift_sigma, config_.scale_factor_drift_tau_s,
                       static_cast<double>(samples_per_output_) * dt_s_);
  drift_.start(rng_);
}

std::optional<OdoSample> OdometerModel::measure(const TruthSample& truth) {
  const double v = truth.forward_speed_mps;
  if (!std::isfinite(truth.t_s) || !std::isfinite(v)) {
    throw DataError("odometer", "truth sample " + std::to_string(samples_) + " is not finite");
  }
  if (started_ && std::abs(truth.t_s - (last_t_s_ + dt_s_)) > 1e-3 * dt_s_) {
    std::ostringstream s;
    s.precision(12);
    s << "truth sample " << samples_ << " has t_s = " << truth.t_s << ", expected " << last_t_s_ + dt_s_;
    throw DataError("odometer", s.str());
  }
  ++samples_;
  if (!started_) {
    // The first sample fixes where counting starts.
    started_ = true;
    last_t_s_ = truth.t_s;
    last_speed_mps_ = v;
    return std::nullopt;
  }
  const double accel_mps2 = (v - last_speed_mps_) / dt_s_;
  const double mean_speed = 0.5 * (v + last_speed_mps_);
  const double step_m = mean_speed * dt_s_;
  double slip = 0.0;
  const double excess = std::abs(accel_mps2) - config_.slip_accel_threshold_mps2;
  if (config_.errors_enabled && excess > 0.0 && mean_speed != 0.0) {
    // Driving: the wheel spins faster than the ground passes; braking: slower.
    const double magnitude = std::min(config_.slip_max, config_.slip_per_mps2 * excess);
    slip = accel_mps2 * mean_speed > 0.0 ? magnitude : -magnitude;
  }
  interval_true_m_ += step_m;
  interval_wheel_m_ += step_m * (1.0 + slip);
  last_t_s_ = truth.t_s;
  last_speed_mps_ = v;
  if (++count_ < samples_per_output_) return std::nullopt;

  const double interval_s = static_cast<double>(samples_per_output_) * dt_s_;
  const double scale_factor = config_.errors_enabled ? scale_factor_on_ + drift_.value() : 0.0;
  double noise_m = 0.0;
  // Drawn whenever the vehicle moved, so that slip (which can stop the wheel) and the errors'
  // switch never change which numbers are drawn; added only while the wheel turned.
  if (interval_true_m_ != 0.0 && config_.noise_sigma_mps > 0.0) {
    noise_m = config_.noise_sigma_mps * interval_s * rng_.normal();
    if (interval_wheel_m_ == 0.0 || !config_.errors_enabled) noise_m = 0.0;
  }
  phase_pulses_ += (interval_wheel_m_ * (1.0 + scale_factor) + noise_m) / metres_per_pulse_;
  const double pulses = std::floor(phase_pulses_);
  phase_pulses_ -= pulses;

  OdoSample out;
  out.t_s = truth.t_s;
  out.speed_mps = pulses * metres_per_pulse_ / interval_s;

  error_.t_s = truth.t_s;
  error_.true_speed_mps = interval_true_m_ / interval_s;
  error_.speed_error_mps = out.speed_mps - error_.true_speed_mps;
  error_.scale_factor = scale_factor;
  error_.slip_speed_mps = (interval_wheel_m_ - interval_true_m_) / interval_s;
  error_.noise_speed_mps = noise_m / interval_s;
  error_.pulses = static_cast<std::int64_t>(pulses);

  drift_.step(rng_);
  interval_true_m_ = 0.0;
  interval_wheel_m_ = 0.0;
  count_ = 0;
  return out;
}

}  // namespace sumonav::sensors
