#include "sumonav/sensors/imu_config.hpp"

#include <cmath>
#include <string>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/bias_instability.hpp"

namespace sumonav::sensors {
namespace {

using namespace sumonav::units;

// User-unit conversion factors (multiply a user value to get SI).
constexpr double kPerRootHour = 1.0 / 60.0;                            // 1/sqrt(h) = (1/60) / sqrt(s)
constexpr double kDegPerRootHour = kDegToRad * kPerRootHour;           // deg/sqrt(h) -> rad/sqrt(s)
constexpr double kDegPerHourPerRootHour = kDegPerHour * kPerRootHour;  // deg/h/sqrt(h) -> rad/s/sqrt(s)
constexpr double kMpsPerRootHour = kPerRootHour;                       // m/s/sqrt(h) -> m/s^2/sqrt(Hz)
constexpr double kMilliGPerRootHour = kMilliG * kPerRootHour;          // mg/sqrt(h) -> m/s^2/sqrt(s)
constexpr double kPercent = 1e-2;
constexpr double kMilliRad = 1e-3;
constexpr double kFeet = 0.3048;

// Every number below is discussed, with its source, in docs/sensors.md ("Presets").

ImuConfig adi_mems() {
  ImuConfig c;
  InertialTriadSpec& g = c.gyro;
  g.range = 150.0 * kDegPerSecond;             // seed Table 1
  g.turn_on_bias_sigma = 0.5 * kDegPerSecond;  // seed Table 1 "bias instability < 0.5 deg/s"
  g.bias_instability = 0.007 * kDegPerSecond;  // ADIS16405: in-run bias stability 0.007 deg/s
  g.bias_instability_tau_min_s = 20.0;
  g.bias_instability_tau_max_s = 2000.0;
  g.white_noise_density = 2.0 * kDegPerRootHour;     // ADIS16405: ARW 2.0 deg/sqrt(h)
  g.scale_factor_sigma = 0.1 * kPercent;             // seed Table 1
  g.nonlinearity_quadratic_sigma = 0.1 * kPercent;   // ADIS16405: nonlinearity 0.1 % FS
  g.scale_factor_asymmetry_sigma = 0.05 * kPercent;  // assumption
  g.misalignment_sigma = 0.05 * kDegToRad;           // ADIS16405: axis-to-axis 0.05 deg
  g.bias_temp_coeff_sigma = 0.01 * kDegPerSecond;    // ADIS16405: 0.01 deg/s/degC
  g.scale_factor_temp_coeff_sigma = 40.0 * kPpm;     // ADIS16405: 40 ppm/degC
  g.quantisation = 0.025 * kDegPerSecond;            // ADIS16405 at the +-150 deg/s setting
  InertialTriadSpec& a = c.accel;
  a.range = 5.0 * kStandardGravity;      // seed Table 1
  a.turn_on_bias_sigma = 6.0 * kMilliG;  // seed Table 1 "bias instability 6 mg"
  a.bias_instability = 0.2 * kMilliG;    // ADIS16405: in-run bias stability 0.2 mg
  a.bias_instability_tau_min_s = 20.0;
  a.bias_instability_tau_max_s = 2000.0;
  a.white_noise_density = 0.2 * kMpsPerRootHour;                         // ADIS16405: VRW 0.2 m/s/sqrt(h)
  a.scale_factor_sigma = 0.2 * kPercent;                                 // seed Table 1
  a.nonlinearity_quadratic_sigma = 0.1 * kPercent;                       // ADIS16405: nonlinearity 0.1 % FS
  a.scale_factor_asymmetry_sigma = 0.05 * kPercent;                      // assumption
  a.misalignment_sigma = 0.2 * kDegToRad;                                // ADIS16405: axis-to-axis 0.2 deg
  a.bias_temp_coeff_sigma = 0.3 * kMilliG;                               // ADIS16405-class: 0.3 mg/degC (recalled)
  a.scale_factor_temp_coeff_sigma = 50.0 * kPpm;                         // ADIS16405-class: 50 ppm/degC (recalled)
  a.quantisation = 3.33 * kMilliG;                                       // ADIS16405: 3.33 mg/LSB
  c.gyro_g_sensitivity_sigma = 0.05 * kDegPerSecond / kStandardGravity;  // ADIS16405: 0.05 deg/s/g
  c.temperature = TemperatureProfile{15.0, 30.0, 900.0};                 // assumption: cabin warm-up
  c.temperature_sensor = TemperatureSensorSpec{0.1, 0.14};  // ADIS16405: TEMP_OUT 0.14 degC/LSB; noise assumed
  return c;
}

ImuConfig hg1700() {
  ImuConfig c;
  InertialTriadSpec& g = c.gyro;
  g.range = 1000.0 * kDegPerSecond;          // seed Table 1
  g.turn_on_bias_sigma = 1.0 * kDegPerHour;  // HG1700 AG58 brochure: bias 1 deg/h
  g.bias_instability = 1.0 * kDegPerHour;    // seed Table 1, taken as the Allan floor
  g.bias_instability_tau_min_s = 20.0;
  g.bias_instability_tau_max_s = 3000.0;
  g.white_noise_density = 0.125 * kDegPerRootHour;  // HG1700 AG58: ARW 0.125 deg/sqrt(h) max
  g.scale_factor_sigma = 150.0 * kPpm;              // seed Table 1
  g.misalignment_sigma = 0.5 * kMilliRad;           // assumption
  InertialTriadSpec& a = c.accel;
  a.range = 50.0 * kStandardGravity;     // seed Table 1
  a.turn_on_bias_sigma = 1.0 * kMilliG;  // seed Table 1 / AG58 brochure: bias 1 mg
  a.bias_instability = 0.02 * kMilliG;   // assumption (Allan floor; 1 mg is not one)
  a.bias_instability_tau_min_s = 20.0;
  a.bias_instability_tau_max_s = 3000.0;
  a.white_noise_density = 0.065 * kFeet * kMpsPerRootHour;    // AG58: VRW 0.065 ft/s/sqrt(h)
  a.scale_factor_sigma = 300.0 * kPpm;                        // seed Table 1
  a.misalignment_sigma = 0.5 * kMilliRad;                     // assumption
  c.temperature_sensor = TemperatureSensorSpec{0.1, 0.0625};  // assumption: a 1/16 degC digital sensor
  return c;
}

ImuConfig imu_cpt() {
  ImuConfig c;
  InertialTriadSpec& g = c.gyro;
  g.range = 375.0 * kDegPerSecond;            // seed Table 1
  g.turn_on_bias_sigma = 20.0 * kDegPerHour;  // IMU-CPT sheet: bias offset +-20 deg/h (recalled)
  g.bias_instability = 1.0 * kDegPerHour;     // seed Table 1 / sheet: +-1 deg/h
  g.bias_instability_tau_min_s = 20.0;
  g.bias_instability_tau_max_s = 3000.0;
  g.white_noise_density = 0.0667 * kDegPerRootHour;  // IMU-CPT sheet: ARW 0.0667 deg/sqrt(h) (recalled)
  g.scale_factor_sigma = 1500.0 * kPpm;              // seed Table 1
  g.misalignment_sigma = 0.5 * kMilliRad;            // assumption
  InertialTriadSpec& a = c.accel;
  a.range = 10.0 * kStandardGravity;      // seed Table 1
  a.turn_on_bias_sigma = 0.75 * kMilliG;  // seed Table 1: bias instability +-0.75 mg
  a.bias_instability = 0.05 * kMilliG;    // assumption (Allan floor; 0.75 mg is not one)
  a.bias_instability_tau_min_s = 20.0;
  a.bias_instability_tau_max_s = 3000.0;
  a.white_noise_density = 0.0413 * kMpsPerRootHour;           // IMU-CPT sheet: VRW 0.0413 m/s/sqrt(h) (recalled)
  a.scale_factor_sigma = 300.0 * kPpm;                        // seed Table 1
  a.misalignment_sigma = 0.5 * kMilliRad;                     // assumption
  c.temperature_sensor = TemperatureSensorSpec{0.1, 0.0625};  // assumption: a 1/16 degC digital sensor
  return c;
}

ImuConfig consumer() {
  ImuConfig c;
  InertialTriadSpec& g = c.gyro;
  g.range = 500.0 * kDegPerSecond;             // BMI160 range setting chosen for a car
  g.turn_on_bias_sigma = 3.0 * kDegPerSecond;  // BMI160: zero-rate offset +-3 deg/s
  g.bias_instability = 10.0 * kDegPerHour;     // assumption (phone-grade MEMS, not in sheet)
  g.bias_instability_tau_min_s = 5.0;
  g.bias_instability_tau_max_s = 500.0;
  g.white_noise_density = 0.007 * kDegPerSecond;       // BMI160: 0.007 deg/s/sqrt(Hz)
  g.rate_random_walk = 10.0 * kDegPerHourPerRootHour;  // assumption
  g.scale_factor_sigma = 1.0 * kPercent;               // BMI160: sensitivity tolerance +-1 %
  g.nonlinearity_quadratic_sigma = 0.1 * kPercent;     // BMI160: nonlinearity +-0.1 % FS
  g.scale_factor_asymmetry_sigma = 0.1 * kPercent;     // assumption
  g.misalignment_sigma = 0.01;                         // BMI160: cross-axis sensitivity +-1 %
  g.bias_temp_coeff_sigma = 0.05 * kDegPerSecond;      // BMI160: ZRO drift +-0.05 deg/s/K
  g.scale_factor_temp_coeff_sigma = 0.02 * kPercent;   // BMI160: sensitivity drift +-0.02 %/K
  g.quantisation = kDegPerSecond / 65.6;               // BMI160: 65.6 LSB/(deg/s) at +-500 deg/s
  InertialTriadSpec& a = c.accel;
  a.range = 8.0 * kStandardGravity;       // BMI160 range setting chosen for a car
  a.turn_on_bias_sigma = 40.0 * kMilliG;  // BMI160: zero-g offset +-40 mg
  a.bias_instability = 0.1 * kMilliG;     // assumption (not in sheet)
  a.bias_instability_tau_min_s = 5.0;
  a.bias_instability_tau_max_s = 500.0;
  a.white_noise_density = 180.0 * kMicroG;            // BMI160: 180 ug/sqrt(Hz)
  a.scale_factor_sigma = 0.5 * kPercent;              // BMI160: sensitivity tolerance +-0.5 % (recalled)
  a.nonlinearity_quadratic_sigma = 0.5 * kPercent;    // BMI160: nonlinearity +-0.5 % FS
  a.scale_factor_asymmetry_sigma = 0.1 * kPercent;    // assumption
  a.misalignment_sigma = 0.01;                        // BMI160: cross-axis sensitivity +-1 %
  a.bias_temp_coeff_sigma = 1.0 * kMilliG;            // BMI160: offset drift +-1 mg/K
  a.scale_factor_temp_coeff_sigma = 0.03 * kPercent;  // BMI160: sensitivity drift +-0.03 %/K
  a.quantisation = 8.0 * kStandardGravity / 32768.0;  // 16 bit over +-8 g
  c.gyro_g_sensitivity_sigma = 0.1 * kDegPerSecond / kStandardGravity;  // assumption
  c.temperature = TemperatureProfile{20.0, 30.0, 300.0};                // assumption: phone warm-up
  c.temperature_sensor = TemperatureSensorSpec{0.2, 0.0625};            // assumption: phone IMU die sensor
  return c;
}

void require(bool ok, const std::string& where, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw ConfigError(where, "imu." + field + " = " + format_number(value) + " (SI) " + rule);
}

void validate_triad(const InertialTriadSpec& t, const std::string& name, const std::string& where) {
  auto non_negative = [&](double v, const char* field) {
    require(std::isfinite(v) && v >= 0.0, where, name + "." + field, v, "must be finite and >= 0");
  };
  require(std::isfinite(t.range) && t.range > 0.0, where, name + ".range", t.range, "must be > 0");
  non_negative(t.turn_on_bias_sigma, "turn_on_bias_sigma");
  non_negative(t.bias_instability, "bias_instability");
  require(std::isfinite(t.bias_instability_tau_min_s) && t.bias_instability_tau_min_s > 0.0, where,
          name + ".bias_instability_tau_min_s", t.bias_instability_tau_min_s, "must be > 0");
  require(std::isfinite(t.bias_instability_tau_max_s) && t.bias_instability_tau_max_s >= t.bias_instability_tau_min_s &&
              t.bias_instability_tau_max_s <= kMaxFlickerBandRatio * t.bias_instability_tau_min_s,
          where, name + ".bias_instability_tau_max_s", t.bias_instability_tau_max_s,
          "must lie in [tau_min, 1e5 tau_min] with tau_min = " + format_number(t.bias_instability_tau_min_s));
  non_negative(t.bias_gm_sigma, "bias_gm_sigma");
  require(std::isfinite(t.bias_gm_tau_s) && t.bias_gm_tau_s > 0.0, where, name + ".bias_gm_tau_s", t.bias_gm_tau_s,
          "must be > 0");
  non_negative(t.white_noise_density, "white_noise_density");
  non_negative(t.rate_random_walk, "rate_random_walk");
  non_negative(t.scale_factor_sigma, "scale_factor_sigma");
  non_negative(t.nonlinearity_quadratic_sigma, "nonlinearity_quadratic_sigma");
  non_negative(t.scale_factor_asymmetry_sigma, "scale_factor_asymmetry_sigma");
  non_negative(t.misalignment_sigma, "misalignment_sigma");
  non_negative(t.bias_temp_coeff_sigma, "bias_temp_coeff_sigma");
  non_negative(t.scale_factor_temp_coeff_sigma, "scale_factor_temp_coeff_sigma");
  non_negative(t.quantisation, "quantisation");
  require(t.quantisation <= t.range, where, name + ".quantisation", t.quantisation,
          "must not exceed the range " + format_number(t.range));
}

// Key suffixes spell units with '_' (deg_h); the table shows them as written in datasheets.
std::string readable_unit(const std::string& suffix) {
  if (suffix == "deg_h") return "deg/h";
  if (suffix == "deg_h_rt_h") return "deg/h/sqrt(h)";
  if (suffix == "deg_h_k") return "deg/h/K";
  if (suffix == "mg_rt_h") return "mg/sqrt(h)";
  if (suffix == "mg_k") return "mg/K";
  return suffix;
}

// One row of the field table. `to_si` converts the user unit; `get`/`set` reach the SI field.
ImuField field(std::string key, std::string unit, double to_si, double min_user, double max_user,
               double& (*ref)(ImuConfig&), std::string doc) {
  return make_field<ImuConfig>(std::move(key), readable_unit(unit), to_si, min_user, max_user, ref, std::move(doc));
}

// The triad rows, written once for both triads through a member pointer.
template <InertialTriadSpec ImuConfig::*Triad>
void add_triad_fields(std::vector<ImuField>& out, const std::string& name, const std::string& rate_unit,
                      double rate_to_si, const std::string& noise_unit, double noise_to_si, const std::string& rrw_unit,
                      double rrw_to_si, const std::string& tc_unit, double tc_to_si) {
  constexpr double kBig = 1e12;
  const std::string p = name + ".";
  out.push_back(field(
      p + "range_" + (name == "gyro" ? "deg_s" : "g"), name == "gyro" ? "deg/s" : "g",
      name == "gyro" ? kDegPerSecond : kStandardGravity, 1e-6, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).range; }, "saturation limit of each axis"));
  out.push_back(field(
      p + "turn_on_bias_" + rate_unit, rate_unit, rate_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).turn_on_bias_sigma; },
      "1-sigma run-to-run bias, drawn once per unit"));
  out.push_back(field(
      p + "bias_instability_" + rate_unit, rate_unit, rate_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).bias_instability; }, "Allan deviation floor of the in-run bias"));
  out.push_back(field(
      p + "bias_instability_tau_min_s", "s", 1.0, 1e-6, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).bias_instability_tau_min_s; },
      "shortest cluster time of the flat Allan floor"));
  out.push_back(field(
      p + "bias_instability_tau_max_s", "s", 1.0, 1e-6, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).bias_instability_tau_max_s; },
      "longest cluster time of the flat Allan floor"));
  out.push_back(field(
      p + "bias_gm_sigma_" + rate_unit, rate_unit, rate_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).bias_gm_sigma; },
      "stationary sigma of an extra first-order Gauss-Markov bias"));
  out.push_back(field(
      p + "bias_gm_tau_s", "s", 1.0, 1e-6, kBig, [](ImuConfig& c) -> double& { return (c.*Triad).bias_gm_tau_s; },
      "correlation time of that Gauss-Markov bias"));
  out.push_back(field(
      p + (name == "gyro" ? "arw_deg_rt_h" : "vrw_mps_rt_h"), noise_unit, noise_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).white_noise_density; },
      "white noise: Allan deviation at tau = 1 s, times sqrt(1 h / 1 s)"));
  out.push_back(field(
      p + "rrw_" + rrw_unit, rrw_unit, rrw_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).rate_random_walk; },
      "bias random walk K (Allan deviation K sqrt(tau/3))"));
  out.push_back(field(
      p + "scale_factor_ppm", "ppm", kPpm, 0.0, 1e6,
      [](ImuConfig& c) -> double& { return (c.*Triad).scale_factor_sigma; },
      "1-sigma linear scale-factor error, drawn once"));
  out.push_back(field(
      p + "nonlinearity_ppm_fs", "ppm of full scale", kPpm, 0.0, 1e6,
      [](ImuConfig& c) -> double& { return (c.*Triad).nonlinearity_quadratic_sigma; },
      "1-sigma quadratic error at full-scale input, drawn once"));
  out.push_back(field(
      p + "asymmetry_ppm", "ppm", kPpm, 0.0, 1e6,
      [](ImuConfig& c) -> double& { return (c.*Triad).scale_factor_asymmetry_sigma; },
      "1-sigma scale-factor asymmetry (+ for x>0, - for x<0), drawn once"));
  out.push_back(field(
      p + "misalignment_mrad", "mrad", kMilliRad, 0.0, 1e3,
      [](ImuConfig& c) -> double& { return (c.*Triad).misalignment_sigma; },
      "1-sigma sensing-axis misalignment angle, drawn once"));
  out.push_back(field(
      p + "bias_temp_coeff_" + tc_unit, tc_unit, tc_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).bias_temp_coeff_sigma; },
      "1-sigma bias change per kelvin, drawn once"));
  out.push_back(field(
      p + "scale_factor_temp_coeff_ppm_k", "ppm/K", kPpm, 0.0, 1e6,
      [](ImuConfig& c) -> double& { return (c.*Triad).scale_factor_temp_coeff_sigma; },
      "1-sigma scale-factor change per kelvin, drawn once"));
  out.push_back(field(
      p + "quantisation_" + rate_unit, rate_unit, rate_to_si, 0.0, kBig,
      [](ImuConfig& c) -> double& { return (c.*Triad).quantisation; }, "output LSB (0 = continuous)"));
}

std::vector<ImuField> build_fields() {
  std::vector<ImuField> out;
  out.push_back(field(
      "rate_hz", "Hz", 1.0, 1.0, 10000.0, [](ImuConfig& c) -> double& { return c.rate_hz; }, "output rate"));
  add_triad_fields<&ImuConfig::gyro>(out, "gyro", "deg_h", kDegPerHour, "deg/sqrt(h)", kDegPerRootHour, "deg_h_rt_h",
                                     kDegPerHourPerRootHour, "deg_h_k", kDegPerHour);
  add_triad_fields<&ImuConfig::accel>(out, "accel", "mg", kMilliG, "m/s/sqrt(h)", kMpsPerRootHour, "mg_rt_h",
                                      kMilliGPerRootHour, "mg_k", kMilliG);
  out.push_back(field(
      "gyro.g_sensitivity_deg_h_g", "deg/h/g", kDegPerHour / kStandardGravity, 0.0, 1e12,
      [](ImuConfig& c) -> double& { return c.gyro_g_sensitivity_sigma; },
      "1-sigma gyro bias per g of specific force, each of 9 elements drawn once"));
  out.push_back(field(
      "temperature.start_c", "degC", 1.0, -60.0, 125.0, [](ImuConfig& c) -> double& { return c.temperature.start_c; },
      "sensor temperature at switch-on"));
  out.push_back(field(
      "temperature.final_c", "degC", 1.0, -60.0, 125.0, [](ImuConfig& c) -> double& { return c.temperature.final_c; },
      "settled sensor temperature"));
  out.push_back(field(
      "temperature.warmup_tau_s", "s", 1.0, 1e-3, 1e9,
      [](ImuConfig& c) -> double& { return c.temperature.warmup_tau_s; }, "warm-up time constant"));
  out.push_back(field(
      "temperature_sensor.noise_c", "degC", 1.0, 0.0, 100.0,
      [](ImuConfig& c) -> double& { return c.temperature_sensor.noise_c; }, "white noise of the temperature reading"));
  out.push_back(field(
      "temperature_sensor.resolution_c", "degC", 1.0, 0.0, 100.0,
      [](ImuConfig& c) -> double& { return c.temperature_sensor.resolution_c; },
      "LSB of the temperature reading (0: continuous)"));
  return out;
}

}  // namespace

std::vector<std::string> imu_preset_names() { return {"adi-mems", "hg1700", "imu-cpt", "consumer"}; }

ImuConfig imu_preset(const std::string& name) {
  if (name == "adi-mems") return adi_mems();
  if (name == "hg1700") return hg1700();
  if (name == "imu-cpt") return imu_cpt();
  if (name == "consumer") return consumer();
  std::string known;
  for (const std::string& n : imu_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("imu.preset", "unknown IMU preset '" + name + "'; known presets: " + known);
}

void validate(const ImuConfig& config, const std::string& where) {
  require(std::isfinite(config.rate_hz) && config.rate_hz > 0.0, where, "rate_hz", config.rate_hz, "must be > 0");
  validate_triad(config.gyro, "gyro", where);
  validate_triad(config.accel, "accel", where);
  require(std::isfinite(config.gyro_g_sensitivity_sigma) && config.gyro_g_sensitivity_sigma >= 0.0, where,
          "gyro_g_sensitivity_sigma", config.gyro_g_sensitivity_sigma, "must be finite and >= 0");
  require(std::isfinite(config.temperature.start_c), where, "temperature.start_c", config.temperature.start_c,
          "must be finite");
  require(std::isfinite(config.temperature.final_c), where, "temperature.final_c", config.temperature.final_c,
          "must be finite");
  require(std::isfinite(config.temperature.warmup_tau_s) && config.temperature.warmup_tau_s > 0.0, where,
          "temperature.warmup_tau_s", config.temperature.warmup_tau_s, "must be > 0");
  require(std::isfinite(config.temperature_sensor.noise_c) && config.temperature_sensor.noise_c >= 0.0, where,
          "temperature_sensor.noise_c", config.temperature_sensor.noise_c, "must be finite and >= 0");
  require(std::isfinite(config.temperature_sensor.resolution_c) && config.temperature_sensor.resolution_c >= 0.0, where,
          "temperature_sensor.resolution_c", config.temperature_sensor.resolution_c, "must be finite and >= 0");
}

const std::vector<ImuField>& imu_fields() {
  static const std::vector<ImuField> fields = build_fields();
  return fields;
}

}  // namespace sumonav::sensors
