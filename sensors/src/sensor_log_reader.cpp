#include "sumonav/sensors/sensor_log_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string_view>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/sensors/atmosphere.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/kepler_ephemeris.hpp"
#include "sumonav/sensors/log_warnings.hpp"
#include "sumonav/sensors/satellite_sky.hpp"
#include "obs_from_nav.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "log_time_checks.hpp"

namespace sumonav::sensors {
namespace {

std::string row_where(const CsvFile& csv, std::size_t row, const std::string& column) {
  return csv.path() + " data row " + std::to_string(row) + ", column '" + column + "'";
}

// A value's plausible interval [lo, hi], its unit and why (log_bounds in the header).
struct Bound {
  double lo;
  double hi;
  const char* unit;
  const char* why;
};

namespace b = log_bounds;
const Bound kTime{-b::kMaxAbsTime_s, b::kMaxAbsTime_s, "s", "beyond, a double resolves time to worse than 0.5 us"};
const Bound kRate{-b::kMaxAbsRate_radps, b::kMaxAbsRate_radps, "rad/s",
                  "8000 deg/s: 4 x the +-2000 deg/s of the widest-range MEMS gyros"};
const Bound kForce{-b::kMaxAbsSpecificForce_mps2, b::kMaxAbsSpecificForce_mps2, "m/s^2",
                   "64 g: 4 x the +-16 g of the widest-range MEMS accelerometers"};
const Bound kSpeed{-b::kMaxAbsSpeed_mps, b::kMaxAbsSpeed_mps, "m/s", "540 km/h"};
const Bound kLatitude{-90.0, 90.0, "deg", "a latitude"};
const Bound kLongitude{-180.0, 180.0, "deg", "a longitude"};
const Bound kHeight{b::kMinHeight_m, b::kMaxHeight_m, "m", "a land vehicle's ellipsoidal height"};
const Bound kAngle{-90.0, 90.0, "deg", "an elevation, pitch or roll"};
const Bound kAzimuth{-360.0, 360.0, "deg", "an azimuth"};
const Bound kDop{0.0, 1000.0, "", "a dilution of precision"};
const Bound kSigma{1e-3, 1e4, "m", "an accuracy estimate: 1 mm .. 10 km"};
const Bound kSigmaRate{1e-4, 1e4, "m/s", "an accuracy estimate: 0.1 mm/s .. 10 km/s"};

std::string bound_number(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.6g", v);
  return buf.data();
}

void check_bound(const CsvFile& csv, std::size_t row, const std::string& column, double v, const Bound& bound) {
  if (v >= bound.lo && v <= bound.hi) return;
  const std::string unit = *bound.unit != '\0' ? std::string(" ") + bound.unit : "";
  throw DataError(row_where(csv, row, column), format_number(v) + unit + " is beyond the plausible " +
                                                   bound_number(bound.lo) + " .. " + bound_number(bound.hi) + unit +
                                                   " (" + bound.why + ")");
}

// Every row of m's columns [first, first + names.size()), named `names`.
void check_columns(const CsvFile& csv, const Eigen::MatrixXd& m, Eigen::Index first,
                   const std::vector<std::string>& names, const Bound& bound) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      check_bound(csv, static_cast<std::size_t>(i), names[k], m(i, first + static_cast<Eigen::Index>(k)), bound);
    }
  }
}

// A count or identifier: a whole number in [lo, hi] (checked before any conversion to int,
// which is undefined for a double beyond int's range).
int whole_in(const CsvFile& csv, std::size_t row, const std::string& column, double v, int lo, int hi,
             const char* what) {
  if (!(v >= lo && v <= hi && v == std::floor(v))) {
    throw DataError(row_where(csv, row, column), format_number(v) + " is not " + what + " (a whole number in " +
                                                     std::to_string(lo) + " .. " + std::to_string(hi) + ")");
  }
  return static_cast<int>(v);
}

// The median step of t (the column `column`), after the checks of detail::check_sample_times.
double check_times(const CsvFile& csv, const Eigen::VectorXd& t, const LogReadOptions& options, LogWarnings& warnings,
                   const std::string& column = "t_s") {
  const std::vector<double> times(t.data(), t.data() + t.size());
  return detail::check_sample_times(
      csv.path(), times, [&](std::size_t i) { return row_where(csv, i, column); }, options, warnings);
}

// Optional numeric cell: nan when empty; DataError when present but not a finite number.
double optional_cell(const CsvFile& csv, std::size_t row, const std::string& column) {
  const std::size_t c = csv.column_index(column);
  if (csv.cell(row, c).empty()) return std::nan("");
  return csv.numeric({column}, {row, row + 1})(0, 0);
}

bool has_column(const CsvFile& csv, const std::string& name) {
  return std::find(csv.columns().begin(), csv.columns().end(), name) != csv.columns().end();
}

// The header name of `key` in this log, or nullopt when the log has none: a native log (an
// empty map) uses sumonav's own column, present or not for optional keys; a user's map names
// the column, which must then be there.
std::optional<std::string> column_of(const CsvFile& csv, const ColumnMap& map, const std::vector<ColumnKey>& keys,
                                     std::string_view key) {
  const auto k = std::find_if(keys.begin(), keys.end(), [&](const ColumnKey& c) { return c.key == key; });
  if (map.names.empty()) {
    if (k->native.empty() || (!k->required && !has_column(csv, k->native))) return std::nullopt;
    return k->native;
  }
  const std::string* name = map.find(key);
  if (name == nullptr) return std::nullopt;
  if (!has_column(csv, *name)) {
    std::string columns;
    for (const std::string& c : csv.columns()) columns += (columns.empty() ? "'" : ", '") + c + "'";
    throw DataError(csv.path(), "has no column '" + *name + "', which " + map.source + " asks for as " +
                                    std::string(key) + " (" + k->what + "); its columns: " + columns);
  }
  return *name;
}

// A key every log of its kind must have (a native log's own column, or a user's map's).
std::string required_column(const CsvFile& csv, const ColumnMap& map, const std::vector<ColumnKey>& keys,
                            std::string_view key) {
  const std::optional<std::string> name = column_of(csv, map, keys, key);
  if (!name) throw DataError(csv.path(), map.source + " gives no column for " + std::string(key));
  return *name;
}

// The time column in seconds; whole numbers in ms, us or ns are converted exactly (time_cell_s).
Eigen::VectorXd time_column(const CsvFile& csv, const std::string& name, const Eigen::VectorXd& parsed, TimeUnit unit) {
  if (unit == TimeUnit::s) return parsed;
  Eigen::VectorXd t(parsed.size());
  const std::size_t c = csv.column_index(name);
  for (Eigen::Index i = 0; i < t.size(); ++i) t[i] = *time_cell_s(csv.cell(static_cast<std::size_t>(i), c), unit);
  return t;
}

}  // namespace

const std::vector<ColumnKey>& imu_column_keys() {
  static const std::vector<ColumnKey> keys = {
      {"t", "the sample time", true, "t_s"},
      {"gx", "the rate about the sensor's x axis", true, "w_x_radps"},
      {"gy", "the rate about the sensor's y axis", true, "w_y_radps"},
      {"gz", "the rate about the sensor's z axis", true, "w_z_radps"},
      {"ax", "the specific force along the sensor's x axis", true, "f_x_mps2"},
      {"ay", "the specific force along the sensor's y axis", true, "f_y_mps2"},
      {"az", "the specific force along the sensor's z axis", true, "f_z_mps2"},
      {"temp", "the unit's temperature reading [degC]", false, "temp_c"},
  };
  return keys;
}

const std::vector<ColumnKey>& odo_column_keys() {
  static const std::vector<ColumnKey> keys = {{"t", "the sample time", true, "t_s"},
                                              {"speed", "the vehicle's speed", true, "speed_mps"}};
  return keys;
}

const std::vector<ColumnKey>& fix_column_keys() {
  static const std::vector<ColumnKey> keys = {
      {"t", "the fix time", true, "t_s"},
      {"valid", "1 for a fix, 0 for none", false, "valid"},
      {"lat", "the latitude [deg]", true, "lat_deg"},
      {"lon", "the longitude [deg]", true, "lon_deg"},
      {"h", "the ellipsoidal height [m]", true, "h_m"},
      {"ve", "the east velocity", false, "v_east_mps"},
      {"vn", "the north velocity", false, "v_north_mps"},
      {"vu", "the up velocity", false, "v_up_mps"},
      {"speed", "the speed over ground", false, ""},
      {"bearing", "the course over ground [deg, clockwise from true north]", false, ""},
      {"sats", "the number of satellites used", false, "satellites"},
      {"pdop", "the position dilution of precision", false, "pdop"},
      {"hdop", "the horizontal dilution of precision", false, "hdop"},
      {"sigma_e", "the east position's standard deviation [m]", false, "sigma_east_m"},
      {"sigma_n", "the north position's standard deviation [m]", false, "sigma_north_m"},
      {"sigma_u", "the up position's standard deviation [m]", false, "sigma_up_m"},
      {"sigma_v", "the horizontal velocity's standard deviation, per axis", false, "sigma_v_mps"},
  };
  return keys;
}

ImuLog read_imu_log(const std::string& path, const LogReadOptions& options) {
  return read_imu_log(path, ImuLogFormat{}, options);
}

ImuLog read_imu_log(const std::string& path, const ImuLogFormat& format, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  std::vector<std::string> names;
  for (const char* key : {"t", "gx", "gy", "gz", "ax", "ay", "az"}) {
    names.push_back(required_column(csv, format.columns, imu_column_keys(), key));
  }
  Eigen::MatrixXd m = csv.numeric(names, csv.all_rows());
  ImuLog log;
  LogWarnings warnings(path);
  const Eigen::VectorXd t = time_column(csv, names[0], m.col(0), format.units.time);
  log.step_s = check_times(csv, t, options, warnings, names[0]);
  m.middleCols(1, 3) *= format.units.gyro_to_radps;
  m.middleCols(4, 3) *= format.units.accel_to_mps2;
  check_columns(csv, m, 1, {names[1], names[2], names[3]}, kRate);
  check_columns(csv, m, 4, {names[4], names[5], names[6]}, kForce);
  log.samples.resize(static_cast<std::size_t>(m.rows()));
  // The unit's temperature reading is optional: a log without the column, or an empty cell,
  // is an IMU that reports none.
  const std::optional<std::string> temperature = column_of(csv, format.columns, imu_column_keys(), "temp");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ImuSample& s = log.samples[static_cast<std::size_t>(i)];
    s.t_s = t[i];
    const Eigen::Vector3d w_s = m.block<1, 3>(i, 1).transpose();
    const Eigen::Vector3d f_s = m.block<1, 3>(i, 4).transpose();
    s.w_ib_b = format.c_b_s * w_s;
    s.f_b = format.c_b_s * f_s;
    if (temperature) s.temp_c = optional_cell(csv, static_cast<std::size_t>(i), *temperature);
    // A MEMS unit's operating range; beyond it the reading is not a temperature.
    if (std::isfinite(s.temp_c) && !(s.temp_c >= -60.0 && s.temp_c <= 150.0)) {
      throw DataError(row_where(csv, static_cast<std::size_t>(i), *temperature),
                      "temperature " + format_number(s.temp_c) + " degC is outside -60 .. 150 degC");
    }
  }
  log.warnings = warnings.lines();
  return log;
}

OdoLog read_odo_log(const std::string& path, const LogReadOptions& options) {
  return read_odo_log(path, OdoLogFormat{}, options);
}

OdoLog read_odo_log(const std::string& path, const OdoLogFormat& format, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const std::string t_name = required_column(csv, format.columns, odo_column_keys(), "t");
  const std::string speed_name = required_column(csv, format.columns, odo_column_keys(), "speed");
  Eigen::MatrixXd m = csv.numeric({t_name, speed_name}, csv.all_rows());
  m.col(1) *= format.units.speed_to_mps;
  const Eigen::VectorXd t = time_column(csv, t_name, m.col(0), format.units.time);
  OdoLog log;
  LogWarnings warnings(path);
  log.step_s = check_times(csv, t, options, warnings, t_name);
  check_columns(csv, m, 1, {speed_name}, kSpeed);
  log.samples.resize(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) log.samples[static_cast<std::size_t>(i)] = {t[i], m(i, 1)};
  log.warnings = warnings.lines();
  return log;
}

namespace {

// The columns of a fix log, resolved: nullopt where the log has none.
struct FixColumns {
  std::string t, lat, lon, h;
  std::optional<std::string> valid, ve, vn, vu, speed, bearing, sats;
  std::array<std::optional<std::string>, 6> extra;  // pdop, hdop, sigma_e, sigma_n, sigma_u, sigma_v
};

FixColumns fix_columns(const CsvFile& csv, const FixLogFormat& format) {
  const std::vector<ColumnKey>& keys = fix_column_keys();
  const auto optional = [&](const char* key) { return column_of(csv, format.columns, keys, key); };
  FixColumns c;
  c.t = required_column(csv, format.columns, keys, "t");
  c.lat = required_column(csv, format.columns, keys, "lat");
  c.lon = required_column(csv, format.columns, keys, "lon");
  c.h = required_column(csv, format.columns, keys, "h");
  c.valid = optional("valid");
  // The native log must say which rows are fixes (DataError naming the column otherwise).
  if (format.columns.names.empty() && !c.valid) c.valid = csv.columns().at(csv.column_index("valid"));
  c.ve = optional("ve");
  c.vn = optional("vn");
  c.vu = optional("vu");
  c.speed = optional("speed");
  c.bearing = optional("bearing");
  c.sats = optional("sats");
  const char* extra[] = {"pdop", "hdop", "sigma_e", "sigma_n", "sigma_u", "sigma_v"};
  for (std::size_t k = 0; k < c.extra.size(); ++k) c.extra[k] = optional(extra[k]);
  if ((c.ve && c.vn) || (c.speed && c.bearing)) return c;
  if (format.columns.names.empty()) {
    throw DataError(csv.path(), "has no column '" + std::string(c.ve ? "v_north_mps" : "v_east_mps") +
                                    "': the filters need the fixes' horizontal velocity (v_east_mps, v_north_mps)");
  }
  throw DataError(csv.path(), "no velocity: " + format.columns.source +
                                  " maps neither ve= and vn= nor speed= and bearing=; the filters need the fixes' "
                                  "horizontal velocity (they start from a moving fix's course)");
}

// The horizontal velocity of row r (nan where a cell is empty) and its up component (nan
// where the log has none).
Eigen::Vector3d fix_velocity(const CsvFile& csv, std::size_t r, const FixColumns& c, double to_mps) {
  const auto cell = [&](const std::optional<std::string>& name, const Bound& bound, double scale) {
    if (!name) return std::nan("");
    const double v = optional_cell(csv, r, *name) * scale;
    if (!std::isnan(v)) check_bound(csv, r, *name, v, bound);
    return v;
  };
  const double up = cell(c.vu, kSpeed, to_mps);
  if (c.ve && c.vn) return {cell(c.ve, kSpeed, to_mps), cell(c.vn, kSpeed, to_mps), up};
  const double speed = cell(c.speed, kSpeed, to_mps);
  const double bearing = units::deg_to_rad(cell(c.bearing, kAzimuth, 1.0));
  return {speed * std::sin(bearing), speed * std::cos(bearing), up};
}

}  // namespace

FixLog read_fix_log(const std::string& path, const LogReadOptions& options) {
  return read_fix_log(path, FixLogFormat{}, options);
}

FixLog read_fix_log(const std::string& path, const FixLogFormat& format, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const FixColumns c = fix_columns(csv, format);
  const Eigen::MatrixXd tp = csv.numeric({c.t}, csv.all_rows());
  FixLog log;
  LogWarnings warnings(path);
  const Eigen::VectorXd t = time_column(csv, c.t, tp.col(0), format.units.time);
  log.step_s = check_times(csv, t, options, warnings, c.t);
  const WarningKind no_up{
      "fix without a vertical velocity (taken as 0 m/s: the loosely coupled filter uses the "
      "horizontal velocity only)",
      "fixes without a vertical velocity (taken as 0 m/s: the loosely coupled filter uses the "
      "horizontal velocity only)",
      ""};
  bool any_valid = false;
  bool any_velocity = false;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    TimedFix f;
    f.t_s = t[static_cast<Eigen::Index>(r)];
    const double valid = c.valid ? csv.numeric({*c.valid}, {r, r + 1})(0, 0) : 1.0;
    if (valid != 0.0 && valid != 1.0) {
      throw DataError(row_where(csv, r, *c.valid), "must be 0 or 1, got " + format_number(valid));
    }
    if (c.sats) {
      const double n = optional_cell(csv, r, *c.sats);
      f.fix.satellites_used = std::isnan(n) ? 0 : whole_in(csv, r, *c.sats, n, 0, 200, "a satellite count");
    }
    if (valid == 1.0) {
      const Eigen::MatrixXd p = csv.numeric({c.lat, c.lon, c.h}, {r, r + 1});
      check_bound(csv, r, c.lat, p(0, 0), kLatitude);
      check_bound(csv, r, c.lon, p(0, 1), kLongitude);
      check_bound(csv, r, c.h, p(0, 2), kHeight);
      f.fix.valid = true;
      any_valid = true;
      f.fix.position = {units::deg_to_rad(p(0, 0)), units::deg_to_rad(p(0, 1)), p(0, 2)};
      // A fix without a velocity (its rate solution failed) leaves the velocity cells empty.
      Eigen::Vector3d v_enu = fix_velocity(csv, r, c, format.units.speed_to_mps);
      f.fix.velocity_valid = std::isfinite(v_enu.x()) && std::isfinite(v_enu.y());
      if (f.fix.velocity_valid && std::isnan(v_enu.z())) {
        v_enu.z() = 0.0;
        // Speed and bearing carry no vertical velocity by design; an empty column is news.
        if (c.vu) warnings.add(no_up, f.t_s, r);
      }
      if (f.fix.velocity_valid) f.fix.v_enu = v_enu;
      any_velocity = any_velocity || f.fix.velocity_valid;
      double* targets[] = {&f.fix.pdop,          &f.fix.hdop,       &f.fix.sigma_east_m,
                           &f.fix.sigma_north_m, &f.fix.sigma_up_m, &f.fix.sigma_v_mps};
      for (std::size_t k = 0; k < c.extra.size(); ++k) {
        if (!c.extra[k]) continue;
        const double v = optional_cell(csv, r, *c.extra[k]) * (k == 5 ? format.units.speed_to_mps : 1.0);
        if (std::isnan(v)) continue;
        check_bound(csv, r, *c.extra[k], v, k < 2 ? kDop : k < 5 ? kSigma : kSigmaRate);
        *targets[k] = v;
      }
    }
    log.fixes.push_back(f);
  }
  if (any_valid && !any_velocity) {
    const std::string columns =
        c.ve && c.vn ? "'" + *c.ve + "', '" + *c.vn + "'" : "'" + *c.speed + "', '" + *c.bearing + "'";
    throw DataError(path, "no valid fix carries a horizontal velocity: the columns " + columns +
                              " are empty in every valid row; the filters start from a moving fix's course");
  }
  log.warnings = warnings.lines();
  return log;
}

}  // namespace sumonav::sensors

namespace sumonav::sensors {
namespace {

const Bound kPseudorange{b::kMinPseudorange_m, b::kMaxPseudorange_m, "m",
                         "a GPS satellite's range plus a receiver clock's"};
const Bound kRangeRate{-1e4, 1e4, "m/s", "a range rate plus a receiver clock's drift"};
const Bound kCn0{0.0, 100.0, "dB-Hz", "a carrier-to-noise density"};
const Bound kSatRadius{b::kMinSatelliteRadius_m, b::kMaxSatelliteRadius_m, "m",
                       "a GPS satellite's distance from the Earth's centre"};
const Bound kSatSpeed{0.0, 1e4, "m/s", "a GPS satellite's speed"};
const Bound kSatClock{-1e6, 1e6, "m", "c x a broadcast clock offset (at most 1 ms)"};
const Bound kSatClockDrift{-100.0, 100.0, "m/s", "c x a broadcast clock drift"};
const Bound kIono{0.0, 300.0, "m", "a Klobuchar delay"};
const Bound kTropo{0.0, 3000.0, "m", "a tropospheric delay"};

// The satellite states a log carries (sumonav sensors' columns), checked for plausibility.
const std::vector<std::string> kSatColumns = {"sat_x_m",       "sat_y_m",     "sat_z_m",      "sat_vx_mps",
                                              "sat_vy_mps",    "sat_vz_mps",  "sat_clock_m",  "sat_clock_drift_mps",
                                              "elevation_deg", "azimuth_deg", "iono_model_m", "tropo_model_m"};

// A vector of three columns starting at `column` (x, y, z), bounded in length.
void check_norm(const CsvFile& csv, std::size_t r, const std::string& column, const Eigen::Vector3d& v,
                const Bound& bound) {
  const double n = v.norm();
  if (n >= bound.lo && n <= bound.hi) return;
  throw DataError(row_where(csv, r, column), "(" + format_number(v.x()) + ", " + format_number(v.y()) + ", " +
                                                 format_number(v.z()) + ") " + bound.unit + " has the length " +
                                                 bound_number(n) + " " + bound.unit + ", beyond the plausible " +
                                                 bound_number(bound.lo) + " .. " + bound_number(bound.hi) + " " +
                                                 bound.unit + " (" + bound.why + ")");
}

void logged_state(const CsvFile& csv, std::size_t r, GnssSatObservation& o) {
  const Eigen::MatrixXd s = csv.numeric(kSatColumns, {r, r + 1});
  o.r_sat_ecef = s.block<1, 3>(0, 0).transpose();
  o.v_sat_ecef = s.block<1, 3>(0, 3).transpose();
  check_norm(csv, r, "sat_x_m", o.r_sat_ecef, kSatRadius);
  check_norm(csv, r, "sat_vx_mps", o.v_sat_ecef, kSatSpeed);
  const Bound* bounds[] = {&kSatClock, &kSatClockDrift, &kAngle, &kAzimuth, &kIono, &kTropo};
  for (Eigen::Index k = 6; k < 12; ++k) {
    check_bound(csv, r, kSatColumns[static_cast<std::size_t>(k)], s(0, k), *bounds[k - 6]);
  }
  o.sat_clock_m = s(0, 6);
  o.sat_clock_drift_mps = s(0, 7);
  o.elevation_rad = units::deg_to_rad(s(0, 8));
  o.azimuth_rad = units::deg_to_rad(s(0, 9));
  o.iono_model_m = s(0, 10);
  o.tropo_model_m = s(0, 11);
}

// A log that carries the satellites' positions and a navigation file must agree: a navigation
// file of another day, or a tampered one, puts the satellites hundreds of km away.
void check_against_nav(const CsvFile& csv, std::size_t r, const RinexNav& nav, double t_s, const GpsTime& t_gps,
                       const GnssSatObservation& o, const LogReadOptions& options) {
  const Eigen::Vector3d logged(optional_cell(csv, r, "sat_x_m"), optional_cell(csv, r, "sat_y_m"),
                               optional_cell(csv, r, "sat_z_m"));
  if (!logged.allFinite()) return;
  const double d = (logged - o.r_sat_ecef).norm();
  if (d <= options.max_nav_disagreement_m) return;
  throw DataError(row_where(csv, r, "sat_x_m"),
                  std::string(1, rinex_system_letter(o.system)) + std::to_string(o.prn) +
                      " at the epoch t_s = " + format_number(t_s) + " s (GPS week " + std::to_string(t_gps.week) +
                      ", " + format_number(t_gps.tow_s) + " s): the logged satellite position is " +
                      bound_number(d / 1000.0) + " km from the navigation file's (" + nav.path +
                      ", same transmit time, ECEF of transmit time); "
                      "the tolerance is " +
                      bound_number(options.max_nav_disagreement_m) +
                      " m: the navigation file does not belong to these observations");
}

}  // namespace

ObsLog read_obs_log(const std::string& path, const RinexNav* nav, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const Eigen::MatrixXd base = csv.numeric({"t_s", "gps_week", "gps_tow_s", "prn"}, csv.all_rows());
  const std::size_t pr_col = csv.column_index("pseudorange_m");
  const bool has_system = has_column(csv, "system");
  const bool has_label = has_column(csv, "label");
  const auto optional = [&](std::size_t r, const char* name) {
    return has_column(csv, name) ? optional_cell(csv, r, name) : std::nan("");
  };
  if (nav == nullptr) {
    for (const std::string& c : kSatColumns) {
      if (!has_column(csv, c)) {
        throw DataError(
            path, "has no column '" + c + "': give the navigation file (--nav) or a log with the satellites' states");
      }
    }
  }
  const bool logged_positions =
      nav != nullptr && has_column(csv, "sat_x_m") && has_column(csv, "sat_y_m") && has_column(csv, "sat_z_m");
  ObsLog log;
  LogWarnings warnings(path);
  std::vector<double> times;
  std::optional<detail::ObsFromNav> from_nav;
  if (nav != nullptr) from_nav.emplace(*nav, path);
  for (std::size_t r = 0; r < csv.rows();) {
    const double t = base(static_cast<Eigen::Index>(r), 0);
    if (!times.empty() && !(t > times.back())) {
      throw DataError(row_where(csv, r, "t_s"),
                      "epoch time " + format_number(t) + " s does not follow " + format_number(times.back()) + " s");
    }
    check_bound(csv, r, "t_s", t, kTime);
    GnssEpoch epoch;
    epoch.t_s = t;
    const int week = whole_in(csv, r, "gps_week", base(static_cast<Eigen::Index>(r), 1), 0, 9999, "a GPS week");
    const double tow = base(static_cast<Eigen::Index>(r), 2);
    if (!(tow >= 0.0 && tow < 604800.0)) {
      throw DataError(row_where(csv, r, "gps_tow_s"), format_number(tow) + " s is not a time of week (0 .. 604800 s)");
    }
    const GpsTime t_gps{week, tow};
    if (r == 0) log.gps_start = t_gps.plus(-t);
    if (std::abs(t_gps.minus(log.gps_start) - t) > 1e-3) {
      throw DataError(row_where(csv, r, "gps_tow_s"),
                      "GPS time " + format_number(t_gps.tow_s) + " s of week " + std::to_string(t_gps.week) +
                          " does not match t_s = " + format_number(t) + " s on the first row's time base");
    }
    const std::size_t epoch_row = r;  // the epoch's first row, for its warnings
    for (; r < csv.rows() && base(static_cast<Eigen::Index>(r), 0) == t; ++r) {
      const std::string label = has_label ? csv.cell(r, csv.column_index("label")) : "los";
      // Every system's rows (RINEX letters) the caller reads; with a navigation file, those of
      // the systems it has records of (GPS always).
      const std::string letter = has_system ? csv.cell(r, csv.column_index("system")) : "G";
      const std::optional<GnssSystem> system =
          letter.size() == 1 ? system_from_rinex_letter(letter[0]) : std::optional<GnssSystem>();
      if (!system || !options.reads(*system) || (from_nav && !from_nav->has_records(*system)) ||
          csv.cell(r, pr_col).empty() || (label != "los" && label != "nlos")) {
        ++log.rows_skipped;
        continue;
      }
      GnssSatObservation o;
      o.system = *system;
      o.prn = *system == GnssSystem::gps
                  ? whole_in(csv, r, "prn", base(static_cast<Eigen::Index>(r), 3), 1, 63, "a GPS PRN")
                  : whole_in(csv, r, "prn", base(static_cast<Eigen::Index>(r), 3), 1, 99, "a satellite number");
      o.pseudorange_m = csv.numeric({"pseudorange_m"}, {r, r + 1})(0, 0);
      check_bound(csv, r, "pseudorange_m", o.pseudorange_m, kPseudorange);
      const double rate = optional(r, "pseudorange_rate_mps");
      const bool has_rate = !std::isnan(rate);
      if (has_rate) check_bound(csv, r, "pseudorange_rate_mps", rate, kRangeRate);
      o.pseudorange_rate_mps = has_rate ? rate : 0.0;
      o.sigma_m = optional(r, "sigma_m");  // nan: from the elevation below
      if (!std::isnan(o.sigma_m)) check_bound(csv, r, "sigma_m", o.sigma_m, kSigma);
      o.sigma_rate_mps = has_rate ? optional(r, "sigma_rate_mps") : detail::kNoRateSigma_mps;
      if (has_rate && !std::isnan(o.sigma_rate_mps))
        check_bound(csv, r, "sigma_rate_mps", o.sigma_rate_mps, kSigmaRate);
      const double cn0 = optional(r, "cn0_dbhz");
      if (!std::isnan(cn0)) check_bound(csv, r, "cn0_dbhz", cn0, kCn0);
      o.cn0_dbhz = std::isnan(cn0) ? 0.0 : cn0;
      o.path = label == "nlos" ? SignalPath::nlos : SignalPath::los;
      if (from_nav) {
        if (!from_nav->satellite(o, t_gps, t, r, warnings)) continue;
        if (logged_positions) check_against_nav(csv, r, *nav, t, t_gps, o, options);
      } else {
        logged_state(csv, r, o);
      }
      epoch.observations.push_back(o);
    }
    if (from_nav) from_nav->complete_epoch(epoch, t_gps, epoch_row, warnings);
    detail::default_sigmas(epoch);
    times.push_back(t);
    log.epochs.push_back(std::move(epoch));
  }
  if (times.size() >= 2) {
    Eigen::VectorXd tv(static_cast<Eigen::Index>(times.size()));
    for (std::size_t i = 0; i < times.size(); ++i) tv[static_cast<Eigen::Index>(i)] = times[i];
    // Rows are per satellite, so the gap check speaks of epochs.
    LogReadOptions epoch_options = options;
    epoch_options.max_gap_s = std::max(options.max_gap_s, 30.0);
    try {
      log.step_s = check_times(csv, tv, epoch_options, warnings);
    } catch (const DataError& e) {
      throw DataError(path, std::string("epochs: ") + e.what());
    }
  }
  log.warnings = warnings.lines();
  if (from_nav) from_nav->finish(log.warnings);
  return log;
}

TruthLog read_truth_log(const std::string& path) {
  const CsvFile csv = CsvFile::read(path);
  const Eigen::MatrixXd m =
      csv.numeric({"t_s", "lat_deg", "lon_deg", "h_m", "v_east_mps", "v_north_mps", "v_up_mps"}, csv.all_rows());
  const bool attitude = has_column(csv, "azimuth_deg") && has_column(csv, "pitch_deg") && has_column(csv, "roll_deg");
  const Eigen::MatrixXd a =
      attitude ? csv.numeric({"roll_deg", "pitch_deg", "azimuth_deg"}, csv.all_rows()) : Eigen::MatrixXd();
  TruthLog log;
  LogWarnings unused(path);
  LogReadOptions options;
  options.max_gap_s = 1e9;
  log.step_s = check_times(csv, m.col(0), options, unused);
  check_columns(csv, m, 1, {"lat_deg"}, kLatitude);
  check_columns(csv, m, 2, {"lon_deg"}, kLongitude);
  check_columns(csv, m, 3, {"h_m"}, kHeight);
  check_columns(csv, m, 4, {"v_east_mps", "v_north_mps", "v_up_mps"}, kSpeed);
  if (attitude) {
    check_columns(csv, a, 0, {"roll_deg", "pitch_deg"}, kAngle);
    check_columns(csv, a, 2, {"azimuth_deg"}, kAzimuth);
  }
  log.samples.resize(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    TruthSample& s = log.samples[static_cast<std::size_t>(i)];
    s.t_s = m(i, 0);
    s.position = {units::deg_to_rad(m(i, 1)), units::deg_to_rad(m(i, 2)), m(i, 3)};
    s.v_enu = m.block<1, 3>(i, 4).transpose();
    if (attitude) {
      s.roll_rad = units::deg_to_rad(a(i, 0));
      s.pitch_rad = units::deg_to_rad(a(i, 1));
      s.azimuth_rad = units::deg_to_rad(a(i, 2));
    }
  }
  return log;
}

}  // namespace sumonav::sensors
