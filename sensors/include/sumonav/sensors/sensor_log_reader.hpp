#pragma once
// Readers of drive logs in the formats `sumonav sensors` writes (docs/formats.md "Sensor
// files"), so that users run the filters on their own drives: only the measurement columns
// are required, true-error columns are ignored. Every problem is a DataError naming the file,
// the data row and the column: a missing column, a non-numeric or non-finite cell, a value
// beyond its plausibility bound (log_bounds below; the table is in docs/formats.md,
// "Navigation replay"), time not strictly increasing, a gap longer than allowed. Shorter gaps
// are tolerated and reported in the log's warnings (one line per kind of warning, with the
// count and the first and last occurrence: log_warnings.hpp; the caller decides whether to
// print them).
//
// A user's log in another layout reads through a format (column map, units, IMU axes:
// log_columns.hpp, imu_frame.hpp; docs/formats.md "Logs in other layouts"); the native formats
// are the default maps. NMEA fixes: nmea_reader.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/log_columns.hpp"
#include "sumonav/sensors/rinex_nav.hpp"

namespace sumonav::sensors {

/// Plausibility bounds of replayed values: beyond them a cell is not a measurement of a land
/// vehicle (a corrupted or mislabelled file, a unit mix-up), and the reader refuses it.
namespace log_bounds {
/// |t_s| [s]: GPS seconds since 1980 and Unix time fit; beyond, a double resolves time more
/// coarsely than 0.5 us, and samples no longer pair with each other to the replay's 1 us.
inline constexpr double kMaxAbsTime_s = 4e9;
/// |w| per axis [rad/s]: 4 x the +-2000 deg/s of the widest-range MEMS gyros (every shipped
/// preset's range is within it: hg1700 +-1000 deg/s).
inline constexpr double kMaxAbsRate_radps = 4.0 * 2000.0 * units::kDegPerSecond;
/// |f| per axis [m/s^2]: 4 x the +-16 g of the widest-range consumer MEMS accelerometers
/// (hg1700's +-50 g is within it).
inline constexpr double kMaxAbsSpecificForce_mps2 = 4.0 * 16.0 * units::kStandardGravity;
/// |speed| [m/s] of the odometer and of every velocity component (540 km/h; a negative
/// odometer speed is a vehicle reversing).
inline constexpr double kMaxAbsSpeed_mps = 150.0;
/// Ellipsoidal height [m] of a fix or truth sample: the lowest road (by the Dead Sea) is about
/// 430 m below sea level, the highest below 6,000 m; the geoid is within 110 m of the ellipsoid.
inline constexpr double kMinHeight_m = -1000.0;
inline constexpr double kMaxHeight_m = 20000.0;
/// Pseudorange [m]: a GPS satellite is 20,000 to 26,000 km away, a receiver clock adds at most
/// a few hundred km (1 ms).
inline constexpr double kMinPseudorange_m = 1e7;
inline constexpr double kMaxPseudorange_m = 5e7;
/// Distance of a logged GPS satellite position from the Earth's centre [m] (orbit radius
/// 26,560 km, eccentricity below 0.03).
inline constexpr double kMinSatelliteRadius_m = 2e7;
inline constexpr double kMaxSatelliteRadius_m = 3e7;
}  // namespace log_bounds

struct LogReadOptions {
  /// Longest tolerated gap between consecutive samples [s]; a longer one is an error. IMU
  /// gaps beyond 1.5 nominal steps and GNSS gaps beyond 1.5 nominal epochs are warnings.
  double max_gap_s = 1.0;
  /// read_obs_log with a navigation file and a log that carries the satellites' positions: the
  /// largest tolerated distance between the log's position and the navigation file's [m]
  /// (docs/formats.md, "Navigation replay": what a consistent pair gives and why this value).
  double max_nav_disagreement_m = 1000.0;
  /// read_obs_log and read_rinex_obs_log: the systems whose observations are read; those of
  /// the others are skipped (counted in rows_skipped, without a warning: the caller chose).
  /// Empty: every system.
  std::vector<GnssSystem> systems;
  /// Whether observations of `s` are read.
  bool reads(GnssSystem s) const {
    return systems.empty() || std::find(systems.begin(), systems.end(), s) != systems.end();
  }
};

struct ImuLog {
  std::vector<ImuSample> samples;
  double step_s = 0.0;  ///< median sample spacing [s]
  std::vector<std::string> warnings;
};

struct OdoLog {
  std::vector<OdoSample> samples;
  double step_s = 0.0;
  std::vector<std::string> warnings;
};

/// One receiver fix with its time (t_s, scenario seconds).
struct TimedFix {
  double t_s = 0.0;
  GnssFix fix;
};

struct FixLog {
  std::vector<TimedFix> fixes;
  double step_s = 0.0;
  std::vector<std::string> warnings;
};

/// GNSS epochs with their observations (received satellites only).
struct ObsLog {
  std::vector<GnssEpoch> epochs;
  double step_s = 0.0;
  std::vector<std::string> warnings;
  std::size_t rows_skipped = 0;  ///< rows of other systems or without a pseudorange
  GpsTime gps_start;             ///< GPS time of t_s = 0 (from the first row)
};

/// The truth of one vehicle (truth_<id>.csv of `sumonav truth`): positions and velocities.
struct TruthLog {
  std::vector<TruthSample> samples;
  double step_s = 0.0;
};

/// The layout of a user's IMU log. Keys: t, gx, gy, gz (rates about the sensor's x, y, z),
/// ax, ay, az (specific forces), temp (optional, degC); units: time, gyro, accel. An empty
/// map is imu_<id>.csv's own columns.
struct ImuLogFormat {
  ColumnMap columns;
  LogUnits units;
  Eigen::Matrix3d c_b_s = Eigen::Matrix3d::Identity();  ///< sensor axes -> body (imu_frame.hpp)
};
/// The keys of ImuLogFormat::columns.
const std::vector<ColumnKey>& imu_column_keys();

/// The layout of a user's odometer log. Keys: t, speed; units: time, speed.
struct OdoLogFormat {
  ColumnMap columns;
  LogUnits units;
};
const std::vector<ColumnKey>& odo_column_keys();

/// The layout of a user's fix log. Keys: t, lat, lon [deg], h [m, ellipsoidal], a velocity as
/// ve, vn (and optionally vu) or as speed and bearing [deg, clockwise from true north];
/// optional valid (0/1; absent: every row is a fix), sats, pdop, hdop, sigma_e, sigma_n,
/// sigma_u [m], sigma_v. Units: time, speed (of ve, vn, vu, speed, sigma_v).
/// Without a vertical velocity (speed and bearing, or no vu, or an empty vu cell) v_up is 0:
/// fix logs feed the loosely coupled 2D filter only, which uses the horizontal velocity alone.
struct FixLogFormat {
  ColumnMap columns;
  LogUnits units;
};
const std::vector<ColumnKey>& fix_column_keys();

/// imu_<id>.csv: t_s, w_{x,y,z}_radps, f_{x,y,z}_mps2, and optionally temp_c (the unit's
/// temperature reading [degC]; empty or absent: none; DataError outside -60 .. 150 degC).
ImuLog read_imu_log(const std::string& path, const LogReadOptions& options = {});
/// A user's IMU log: the mapped columns, converted to SI and rotated into the body frame.
/// A mapped column the file lacks is a DataError naming the file, the column and the map.
ImuLog read_imu_log(const std::string& path, const ImuLogFormat& format, const LogReadOptions& options = {});
/// odo_<id>.csv: t_s, speed_mps.
OdoLog read_odo_log(const std::string& path, const LogReadOptions& options = {});
OdoLog read_odo_log(const std::string& path, const OdoLogFormat& format, const LogReadOptions& options = {});
/// gnss_fix_<id>.csv: t_s, valid (0/1), and for valid rows lat_deg, lon_deg, h_m and the
/// columns v_east_mps, v_north_mps, v_up_mps (empty cells: no velocity at that fix); optional
/// satellites (absent or empty: satellites_used = 0, "unknown"), pdop, hdop, sigma_east_m,
/// sigma_north_m, sigma_up_m, sigma_v_mps (empty cells of invalid rows are allowed).
/// A log in which no valid fix carries a horizontal velocity is a DataError naming the empty
/// columns (the filters start from a moving fix's course).
FixLog read_fix_log(const std::string& path, const LogReadOptions& options = {});
/// A user's fix log (FixLogFormat). A map without a velocity (ve and vn, or speed and
/// bearing) is a DataError naming the keys it lacks.
FixLog read_fix_log(const std::string& path, const FixLogFormat& format, const LogReadOptions& options = {});

/// gnss_obs_<id>.csv, or a user's log with at least t_s, gps_week, gps_tow_s, prn,
/// pseudorange_m (every row's GPS time must be the first row's minus its t_s plus t_s: one
/// time base, shared with the IMU and odometer logs) (optional: system, label, pseudorange_rate_mps, cn0_dbhz, sigma_m,
/// sigma_rate_mps). Rows of a system options.systems leaves out (with `nav`: of a system it has
/// no records of, GPS aside) and rows without a pseudorange are skipped (counted). With `nav`, the satellites' broadcast positions, velocities and clocks are
/// computed from it (transmit time t - p / c, as a receiver does), and elevation, azimuth,
/// Klobuchar and Saastamoinen delays at each epoch's own least-squares position (the last one
/// where fewer than four satellites); without it the log must carry them (sat_x_m ...
/// sat_clock_drift_mps, elevation_deg, azimuth_deg, iono_model_m, tropo_model_m), as
/// `sumonav sensors` writes. Missing sigmas become 1 m / sin(el) and 0.1 m/s / sin(el).
/// With `nav`: a satellite whose nearest ephemeris has a nonzero SV health is excluded (as
/// RTKLIB does; one warning per satellite), and where the log also carries sat_x_m, sat_y_m,
/// sat_z_m, a logged position farther than options.max_nav_disagreement_m from the navigation
/// file's (same transmit time, ECEF of transmit time) is a DataError naming the row, the
/// satellite, the epoch, the distance and nav->path.
ObsLog read_obs_log(const std::string& path, const RinexNav* nav, const LogReadOptions& options = {});

/// truth_<id>.csv: t_s, lat_deg, lon_deg, h_m, v_east_mps, v_north_mps, v_up_mps and, if
/// present, roll_deg, pitch_deg, azimuth_deg.
TruthLog read_truth_log(const std::string& path);

}  // namespace sumonav::sensors
