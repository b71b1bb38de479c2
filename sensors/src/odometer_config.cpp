#include "sumonav/sensors/odometer_config.hpp"

#include <cmath>
#include <string>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {
namespace {

void require(bool ok, const std::string& where, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw ConfigError(where, "odometer." + field + " = " + format_number(value) + " " + rule);
}

OdometerField field(std::string key, std::string unit, double to_si, double min_user, double max_user,
                    double& (*ref)(OdometerConfig&), std::string doc) {
  return make_field<OdometerConfig>(std::move(key), std::move(unit), to_si, min_user, max_user, ref, std::move(doc));
}

std::vector<OdometerField> build_fields() {
  using units::kPpm;
  std::vector<OdometerField> out;
  out.push_back(field(
      "rate_hz", "Hz", 1.0, 0.01, 1000.0, [](OdometerConfig& c) -> double& { return c.rate_hz; }, "output rate"));
  out.push_back(make_field<OdometerConfig>(
      "ticks_per_rev", "1", 1.0, 1.0, 1e6, [](OdometerConfig& c) -> int& { return c.ticks_per_rev; },
      "encoder pulses per wheel revolution"));
  out.push_back(field(
      "wheel_radius_m", "m", 1.0, 0.01, 10.0, [](OdometerConfig& c) -> double& { return c.wheel_radius_m; },
      "nominal wheel radius used to convert pulses"));
  out.push_back(field(
      "scale_factor_ppm", "ppm", kPpm, 0.0, 1e6, [](OdometerConfig& c) -> double& { return c.scale_factor_sigma; },
      "1-sigma run-to-run speed scale-factor error, drawn once"));
  out.push_back(field(
      "scale_factor_drift_ppm", "ppm", kPpm, 0.0, 1e6,
      [](OdometerConfig& c) -> double& { return c.scale_factor_drift_sigma; },
      "stationary sigma of the Gauss-Markov scale-factor drift"));
  out.push_back(field(
      "scale_factor_drift_tau_s", "s", 1.0, 1e-3, 1e9,
      [](OdometerConfig& c) -> double& { return c.scale_factor_drift_tau_s; },
      "correlation time of the scale-factor drift"));
  out.push_back(field(
      "noise_mps", "m/s", 1.0, 0.0, 100.0, [](OdometerConfig& c) -> double& { return c.noise_sigma_mps; },
      "white speed noise at the output rate while moving"));
  out.push_back(field(
      "slip_accel_threshold_mps2", "m/s^2", 1.0, 0.0, 100.0,
      [](OdometerConfig& c) -> double& { return c.slip_accel_threshold_mps2; },
      "longitudinal |acceleration| above which the wheel slips"));
  out.push_back(field(
      "slip_per_mps2", "1/(m/s^2)", 1.0, 0.0, 10.0, [](OdometerConfig& c) -> double& { return c.slip_per_mps2; },
      "slip fraction per m/s^2 beyond the threshold"));
  out.push_back(field(
      "slip_max", "1", 1.0, 0.0, 1.0, [](OdometerConfig& c) -> double& { return c.slip_max; },
      "largest slip fraction"));
  return out;
}

}  // namespace

void validate(const OdometerConfig& c, const std::string& where) {
  require(std::isfinite(c.rate_hz) && c.rate_hz > 0.0, where, "rate_hz", c.rate_hz, "must be > 0");
  require(c.ticks_per_rev >= 1, where, "ticks_per_rev", c.ticks_per_rev, "must be >= 1");
  require(std::isfinite(c.wheel_radius_m) && c.wheel_radius_m > 0.0, where, "wheel_radius_m", c.wheel_radius_m,
          "must be > 0");
  auto non_negative = [&](double v, const char* name) {
    require(std::isfinite(v) && v >= 0.0, where, name, v, "must be finite and >= 0");
  };
  non_negative(c.scale_factor_sigma, "scale_factor_sigma");
  non_negative(c.scale_factor_drift_sigma, "scale_factor_drift_sigma");
  require(std::isfinite(c.scale_factor_drift_tau_s) && c.scale_factor_drift_tau_s > 0.0, where,
          "scale_factor_drift_tau_s", c.scale_factor_drift_tau_s, "must be > 0");
  non_negative(c.noise_sigma_mps, "noise_sigma_mps");
  non_negative(c.slip_accel_threshold_mps2, "slip_accel_threshold_mps2");
  non_negative(c.slip_per_mps2, "slip_per_mps2");
  require(std::isfinite(c.slip_max) && c.slip_max >= 0.0 && c.slip_max <= 1.0, where, "slip_max", c.slip_max,
          "must lie in [0, 1]");
}

const std::vector<OdometerField>& odometer_fields() {
  static const std::vector<OdometerField> fields = build_fields();
  return fields;
}

}  // namespace sumonav::sensors
