#include "sumonav/sensors/error_sources.hpp"

#include <array>
#include <string>
#include <utility>

#include "sumonav/core/errors.hpp"

namespace sumonav::sensors {
namespace {

constexpr std::array<std::pair<ErrorSource, std::string_view>, 11> kNames{{
    {ErrorSource::turn_on, "turn_on"},
    {ErrorSource::bias_instability, "bias_instability"},
    {ErrorSource::arw, "arw"},
    {ErrorSource::vrw, "vrw"},
    {ErrorSource::temperature, "temperature"},
    {ErrorSource::g_sensitivity, "g_sensitivity"},
    {ErrorSource::scale_factor, "scale_factor"},
    {ErrorSource::misalignment, "misalignment"},
    {ErrorSource::quantisation, "quantisation"},
    {ErrorSource::odometer, "odometer"},
    {ErrorSource::gnss, "gnss"},
}};

// The switch a source controls.
bool& switch_of(ErrorSource source, const SensorConfigs& c) {
  if (c.imu == nullptr || c.odometer == nullptr || c.gnss == nullptr) {
    throw Error("error source '" + std::string(error_source_name(source)) +
                "': SensorConfigs needs the IMU, odometer and GNSS configurations");
  }
  ImuErrorSwitches& imu = c.imu->errors;
  switch (source) {
    case ErrorSource::turn_on:
      return imu.turn_on;
    case ErrorSource::bias_instability:
      return imu.bias_instability;
    case ErrorSource::arw:
      return imu.arw;
    case ErrorSource::vrw:
      return imu.vrw;
    case ErrorSource::temperature:
      return imu.temperature;
    case ErrorSource::g_sensitivity:
      return imu.g_sensitivity;
    case ErrorSource::scale_factor:
      return imu.scale_factor;
    case ErrorSource::misalignment:
      return imu.misalignment;
    case ErrorSource::quantisation:
      return imu.quantisation;
    case ErrorSource::odometer:
      return c.odometer->errors_enabled;
    case ErrorSource::gnss:
      return c.gnss->errors_enabled;
  }
  return c.gnss->errors_enabled;  // unreachable: every enumerator is handled above
}

}  // namespace

const std::vector<ErrorSource>& error_sources() {
  static const std::vector<ErrorSource> all = [] {
    std::vector<ErrorSource> v;
    for (const auto& [source, name] : kNames) v.push_back(source);
    return v;
  }();
  return all;
}

std::string_view error_source_name(ErrorSource source) {
  for (const auto& [s, name] : kNames) {
    if (s == source) return name;
  }
  return "?";
}

std::optional<ErrorSource> error_source_named(std::string_view name) {
  for (const auto& [s, n] : kNames) {
    if (n == name) return s;
  }
  return std::nullopt;
}

void set_error_source(ErrorSource source, bool on, const SensorConfigs& configs) { switch_of(source, configs) = on; }

bool error_source_on(ErrorSource source, const SensorConfigs& configs) { return switch_of(source, configs); }

}  // namespace sumonav::sensors
