#include "sumonav/sensors/sensor_log_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/sensors/atmosphere.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/gps_ephemeris.hpp"
#include "sumonav/sensors/satellite_sky.hpp"

namespace sumonav::sensors {
namespace {

std::string row_where(const CsvFile& csv, std::size_t row, const std::string& column) {
  return csv.path() + " data row " + std::to_string(row) + ", column '" + column + "'";
}

// The median step of t, after checking that t strictly increases and that no gap exceeds the
// limit; gaps beyond 1.5 median steps become warnings.
double check_times(const CsvFile& csv, const Eigen::VectorXd& t, const LogReadOptions& options,
                   std::vector<std::string>& warnings) {
  const auto n = static_cast<std::size_t>(t.size());
  if (n < 2) throw DataError(csv.path(), "needs at least two rows, has " + std::to_string(n));
  std::vector<double> steps;
  steps.reserve(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double d = t[static_cast<Eigen::Index>(i)] - t[static_cast<Eigen::Index>(i - 1)];
    if (!(d > 0.0)) {
      throw DataError(row_where(csv, i, "t_s"), "time " + format_number(t[static_cast<Eigen::Index>(i)]) +
                                                    " s does not follow " +
                                                    format_number(t[static_cast<Eigen::Index>(i - 1)]) + " s");
    }
    steps.push_back(d);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] <= 1.5 * median) continue;
    if (steps[i] > options.max_gap_s) {
      throw DataError(row_where(csv, i + 1, "t_s"), "gap of " + format_number(steps[i]) +
                                                        " s after the previous row exceeds the tolerated " +
                                                        format_number(options.max_gap_s) + " s");
    }
    warnings.push_back(csv.path() + " data row " + std::to_string(i + 1) + ": gap of " + format_number(steps[i]) +
                       " s (nominal step " + format_number(median) + " s), tolerated");
  }
  return median;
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

}  // namespace

ImuLog read_imu_log(const std::string& path, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const Eigen::MatrixXd m =
      csv.numeric({"t_s", "w_x_radps", "w_y_radps", "w_z_radps", "f_x_mps2", "f_y_mps2", "f_z_mps2"}, csv.all_rows());
  ImuLog log;
  log.step_s = check_times(csv, m.col(0), options, log.warnings);
  log.samples.resize(static_cast<std::size_t>(m.rows()));
  // The unit's temperature reading is optional: a log without the column, or an empty cell,
  // is an IMU that reports none.
  const bool temperature = has_column(csv, "temp_c");
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ImuSample& s = log.samples[static_cast<std::size_t>(i)];
    s.t_s = m(i, 0);
    s.w_ib_b = m.block<1, 3>(i, 1).transpose();
    s.f_b = m.block<1, 3>(i, 4).transpose();
    if (temperature) s.temp_c = optional_cell(csv, static_cast<std::size_t>(i), "temp_c");
    // A MEMS unit's operating range; beyond it the reading is not a temperature.
    if (std::isfinite(s.temp_c) && !(s.temp_c >= -60.0 && s.temp_c <= 150.0)) {
      throw DataError(row_where(csv, static_cast<std::size_t>(i), "temp_c"),
                      "temperature " + format_number(s.temp_c) + " degC is outside -60 .. 150 degC");
    }
  }
  return log;
}

OdoLog read_odo_log(const std::string& path, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const Eigen::MatrixXd m = csv.numeric({"t_s", "speed_mps"}, csv.all_rows());
  OdoLog log;
  log.step_s = check_times(csv, m.col(0), options, log.warnings);
  log.samples.resize(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) log.samples[static_cast<std::size_t>(i)] = {m(i, 0), m(i, 1)};
  return log;
}

FixLog read_fix_log(const std::string& path, const LogReadOptions& options) {
  const CsvFile csv = CsvFile::read(path);
  const Eigen::MatrixXd tv = csv.numeric({"t_s", "valid"}, csv.all_rows());
  FixLog log;
  log.step_s = check_times(csv, tv.col(0), options, log.warnings);
  const bool sats = has_column(csv, "satellites");
  const std::vector<std::string> extra = {"pdop", "hdop", "sigma_east_m", "sigma_north_m", "sigma_up_m", "sigma_v_mps"};
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    TimedFix f;
    f.t_s = tv(static_cast<Eigen::Index>(r), 0);
    const double valid = tv(static_cast<Eigen::Index>(r), 1);
    if (valid != 0.0 && valid != 1.0) {
      throw DataError(row_where(csv, r, "valid"), "must be 0 or 1, got " + format_number(valid));
    }
    if (sats) {
      const double n = optional_cell(csv, r, "satellites");
      f.fix.satellites_used = std::isnan(n) ? 0 : static_cast<int>(n);
    }
    if (valid == 1.0) {
      const Eigen::MatrixXd p = csv.numeric({"lat_deg", "lon_deg", "h_m"}, {r, r + 1});
      if (std::abs(p(0, 0)) > 90.0 || std::abs(p(0, 1)) > 180.0) {
        throw DataError(row_where(csv, r, "lat_deg"), "latitude/longitude " + format_number(p(0, 0)) + ", " +
                                                          format_number(p(0, 1)) + " deg out of range");
      }
      f.fix.valid = true;
      f.fix.position = {units::deg_to_rad(p(0, 0)), units::deg_to_rad(p(0, 1)), p(0, 2)};
      // A fix without a velocity (its rate solution failed) leaves the velocity cells empty.
      const Eigen::Vector3d v_enu(optional_cell(csv, r, "v_east_mps"), optional_cell(csv, r, "v_north_mps"),
                                  optional_cell(csv, r, "v_up_mps"));
      f.fix.velocity_valid = v_enu.allFinite();
      if (f.fix.velocity_valid) f.fix.v_enu = v_enu;
      double* targets[] = {&f.fix.pdop,          &f.fix.hdop,       &f.fix.sigma_east_m,
                           &f.fix.sigma_north_m, &f.fix.sigma_up_m, &f.fix.sigma_v_mps};
      for (std::size_t k = 0; k < extra.size(); ++k) {
        if (!has_column(csv, extra[k])) continue;
        const double v = optional_cell(csv, r, extra[k]);
        if (!std::isnan(v)) *targets[k] = v;
      }
    }
    log.fixes.push_back(f);
  }
  return log;
}

}  // namespace sumonav::sensors

namespace sumonav::sensors {
namespace {

// A log without rates: the rate carries no information (the filters weigh it to nothing).
constexpr double kNoRateSigma_mps = 1e6;

// Broadcast satellite state at the transmit time a receiver infers from its own pseudorange:
// t_tx = t_rx - p / c, corrected by the satellite clock.
bool broadcast_state(const std::vector<GpsEphemeris>& gps, int prn, const GpsTime& t_rx, double pseudorange_m,
                     GnssSatObservation& o) {
  const GpsEphemeris* eph = nearest_ephemeris(gps, prn, t_rx);
  if (eph == nullptr) return false;
  GpsTime t_tx = t_rx.plus(-pseudorange_m / units::kSpeedOfLight);
  const double dt_sv = gps_clock_correction_l1(*eph, t_tx);
  t_tx = t_tx.plus(-dt_sv);
  o.r_sat_ecef = gps_satellite_position(*eph, t_tx);
  o.v_sat_ecef = gps_satellite_velocity(*eph, t_tx);
  o.sat_clock_m = units::kSpeedOfLight * gps_clock_correction_l1(*eph, t_tx);
  o.sat_clock_drift_mps = units::kSpeedOfLight * gps_clock_drift(*eph, t_tx);
  return true;
}

// Elevation, azimuth and the receiver's model delays at a receiver position.
void geometry_at(const Eigen::Vector3d& r_rx, const RinexNav& nav, const GpsTime& t, GnssSatObservation& o) {
  const Geodetic p = ecef_to_geodetic(r_rx);
  const Eigen::Matrix3d c = rot_ecef_to_enu(p.lat_rad, p.lon_rad);
  const Eigen::Vector3d e = c * (o.r_sat_ecef - r_rx).normalized();
  o.elevation_rad = std::asin(std::clamp(e.z(), -1.0, 1.0));
  o.azimuth_rad = std::atan2(e.x(), e.y());
  if (o.azimuth_rad < 0.0) o.azimuth_rad += 2.0 * units::kPi;
  const std::array<double, 4> alpha = nav.has_klobuchar ? nav.ion_alpha : default_ion_alpha();
  const std::array<double, 4> beta = nav.has_klobuchar ? nav.ion_beta : default_ion_beta();
  o.iono_model_m = klobuchar_delay_l1_m(alpha, beta, p.lat_rad, p.lon_rad, o.azimuth_rad, o.elevation_rad, t.tow_s);
  o.tropo_model_m = saastamoinen_delay_m(p.lat_rad, p.h_m, o.elevation_rad, 0.7);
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
    for (const char* c : {"sat_x_m", "sat_y_m", "sat_z_m", "sat_vx_mps", "sat_vy_mps", "sat_vz_mps", "sat_clock_m",
                          "sat_clock_drift_mps", "elevation_deg", "azimuth_deg", "iono_model_m", "tropo_model_m"}) {
      if (!has_column(csv, c)) {
        throw DataError(path, std::string("has no column '") + c +
                                  "': give the navigation file (--nav) or a log with the satellites' states");
      }
    }
  }
  ObsLog log;
  std::vector<double> times;
  Eigen::Vector3d last_fix = Eigen::Vector3d::Zero();
  for (std::size_t r = 0; r < csv.rows();) {
    const double t = base(static_cast<Eigen::Index>(r), 0);
    if (!times.empty() && !(t > times.back())) {
      throw DataError(row_where(csv, r, "t_s"),
                      "epoch time " + format_number(t) + " s does not follow " + format_number(times.back()) + " s");
    }
    GnssEpoch epoch;
    epoch.t_s = t;
    const GpsTime t_gps{static_cast<int>(base(static_cast<Eigen::Index>(r), 1)), base(static_cast<Eigen::Index>(r), 2)};
    if (r == 0) log.gps_start = t_gps.plus(-t);
    if (std::abs(t_gps.minus(log.gps_start) - t) > 1e-3) {
      throw DataError(row_where(csv, r, "gps_tow_s"),
                      "GPS time " + format_number(t_gps.tow_s) + " s of week " + std::to_string(t_gps.week) +
                          " does not match t_s = " + format_number(t) + " s on the first row's time base");
    }
    for (; r < csv.rows() && base(static_cast<Eigen::Index>(r), 0) == t; ++r) {
      const std::string label = has_label ? csv.cell(r, csv.column_index("label")) : "los";
      if ((has_system && csv.cell(r, csv.column_index("system")) != "G") || csv.cell(r, pr_col).empty() ||
          (label != "los" && label != "nlos")) {
        ++log.rows_skipped;
        continue;
      }
      GnssSatObservation o;
      o.prn = static_cast<int>(base(static_cast<Eigen::Index>(r), 3));
      o.pseudorange_m = csv.numeric({"pseudorange_m"}, {r, r + 1})(0, 0);
      const double rate = optional(r, "pseudorange_rate_mps");
      const bool has_rate = !std::isnan(rate);
      o.pseudorange_rate_mps = has_rate ? rate : 0.0;
      o.sigma_m = optional(r, "sigma_m");  // nan: from the elevation below
      o.sigma_rate_mps = has_rate ? optional(r, "sigma_rate_mps") : kNoRateSigma_mps;
      const double cn0 = optional(r, "cn0_dbhz");
      o.cn0_dbhz = std::isnan(cn0) ? 0.0 : cn0;
      o.path = label == "nlos" ? SignalPath::nlos : SignalPath::los;
      if (nav != nullptr) {
        if (!broadcast_state(nav->gps, o.prn, t_gps, o.pseudorange_m, o)) {
          log.warnings.push_back(path + " data row " + std::to_string(r) + ": no ephemeris for G" +
                                 std::to_string(o.prn) + " within 4 h; skipped");
          continue;
        }
      } else {
        const Eigen::MatrixXd s =
            csv.numeric({"sat_x_m", "sat_y_m", "sat_z_m", "sat_vx_mps", "sat_vy_mps", "sat_vz_mps", "sat_clock_m",
                         "sat_clock_drift_mps", "elevation_deg", "azimuth_deg", "iono_model_m", "tropo_model_m"},
                        {r, r + 1});
        o.r_sat_ecef = s.block<1, 3>(0, 0).transpose();
        o.v_sat_ecef = s.block<1, 3>(0, 3).transpose();
        o.sat_clock_m = s(0, 6);
        o.sat_clock_drift_mps = s(0, 7);
        o.elevation_rad = units::deg_to_rad(s(0, 8));
        o.azimuth_rad = units::deg_to_rad(s(0, 9));
        o.iono_model_m = s(0, 10);
        o.tropo_model_m = s(0, 11);
      }
      epoch.observations.push_back(o);
    }
    if (nav != nullptr) {
      // Geometry and model delays at this epoch's own fix: first without the models, then
      // with them (they move the fix by metres, the geometry by nothing that matters).
      std::vector<GnssSatObservation> unit = epoch.observations;
      for (GnssSatObservation& o : unit) o.sigma_m = 1.0;
      for (int pass = 0; pass < 2; ++pass) {
        const GnssFix fix = receiver_fix(unit, last_fix);
        if (fix.valid) last_fix = geodetic_to_ecef(fix.position);
        if (last_fix.norm() == 0.0) break;
        for (std::size_t i = 0; i < unit.size(); ++i) {
          geometry_at(last_fix, *nav, t_gps, unit[i]);
          geometry_at(last_fix, *nav, t_gps, epoch.observations[i]);
        }
      }
    }
    if (nav != nullptr && last_fix.norm() == 0.0 && !epoch.observations.empty()) {
      // No position yet (fewer than four satellites so far): no elevation or model delays to
      // give these satellites, so the epoch carries none (reported).
      log.warnings.push_back(path + ": epoch at t = " + format_number(t) + " s precedes the first fix; its " +
                             std::to_string(epoch.observations.size()) + " observations are not used");
      epoch.observations.clear();
    }
    for (GnssSatObservation& o : epoch.observations) {
      const double s_el = std::max(std::sin(o.elevation_rad), 0.1);
      if (std::isnan(o.sigma_m)) o.sigma_m = 1.0 / s_el;
      if (std::isnan(o.sigma_rate_mps)) o.sigma_rate_mps = 0.1 / s_el;
    }
    times.push_back(t);
    log.epochs.push_back(std::move(epoch));
  }
  if (times.size() >= 2) {
    Eigen::VectorXd tv(static_cast<Eigen::Index>(times.size()));
    for (std::size_t i = 0; i < times.size(); ++i) tv[static_cast<Eigen::Index>(i)] = times[i];
    std::vector<std::string> gap_warnings;
    // Rows are per satellite, so the gap check speaks of epochs.
    LogReadOptions epoch_options = options;
    epoch_options.max_gap_s = std::max(options.max_gap_s, 30.0);
    try {
      log.step_s = check_times(csv, tv, epoch_options, gap_warnings);
    } catch (const DataError& e) {
      throw DataError(path, std::string("epochs: ") + e.what());
    }
    log.warnings.insert(log.warnings.end(), gap_warnings.begin(), gap_warnings.end());
  }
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
  std::vector<std::string> unused;
  LogReadOptions options;
  options.max_gap_s = 1e9;
  log.step_s = check_times(csv, m.col(0), options, unused);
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
